// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's scalar functions on NumPy meshes: height, geodesic distance, harmonic
// function, Laplacian eigenfunction (when the package was built with Spectra).

#include "bindings.h"
#include "mesh_arrays.h"

#include <CGAL/Reeb_graph/height_function.h>
#include <CGAL/Reeb_graph/geodesic_distance_function.h>
#include <CGAL/Reeb_graph/harmonic_function.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>
#if defined(REEB_GRAPH_HAS_SPECTRA)
#include <CGAL/Reeb_graph/laplacian_eigenfunctions.h>
#endif

#include <boost/property_map/property_map.hpp>

#include <stdexcept>
#include <vector>

namespace reeb_graph_python {
namespace {

// Runs fill(mesh, f) on the mesh of the arrays, without the GIL, and returns f.
template <class Fill>
py::array_t<double> values_of(const Mesh_arrays& arrays, const Fill& fill)
{
  std::vector<double> values(arrays.number_of_vertices(), 0.);
  {
    py::gil_scoped_release release;
    const Mesh mesh = build_mesh(arrays);
    fill(mesh, boost::make_iterator_property_map(values.begin(), get(boost::vertex_index, mesh)));
  }
  return values_to_numpy(values);
}

// The solvers walk the fans of the vertices: a non-manifold vertex (several fans) is refused
// with the message of the Reeb graph input check. The functions check emptiness themselves.
void check_manifold(const Mesh& mesh)
{
  if(num_faces(mesh) > 0) CGAL::check_reeb_graph_input(mesh);
}

std::vector<Vertex> vertices_at(const std::vector<std::size_t>& indices)
{
  std::vector<Vertex> out;
  out.reserve(indices.size());
  for(std::size_t i : indices) out.push_back(Vertex(Mesh::size_type(i)));
  return out;
}

[[noreturn]] void bad_choice(const char* argument, const std::string& value, const char* choices)
{
  throw CGAL::Reeb_graph_error(std::string(argument) + " must be " + choices + ", not '" + value + "'");
}

CGAL::Laplacian_weights weights_named(const std::string& name)
{
  if(name == "mean_value") return CGAL::Laplacian_weights::mean_value;
  if(name == "cotangent") return CGAL::Laplacian_weights::cotangent;
  if(name == "uniform") return CGAL::Laplacian_weights::uniform;
  bad_choice("weights", name, "'mean_value', 'cotangent' or 'uniform'");
}

} // namespace

py::array_t<double> height(const py::handle& V, const py::handle& F, const py::handle& direction)
{
  const Mesh_arrays arrays = mesh_arrays_from_numpy(V, F);
  const Kernel::Vector_3 d = vector_from_numpy(direction, "direction");
  return values_of(arrays, [&d](const Mesh& mesh, auto f) { CGAL::compute_height_function(mesh, f, d); });
}

py::array_t<double> geodesic(const py::handle& V, const py::handle& F, const py::handle& sources,
                             const std::string& mode_name)
{
  const Mesh_arrays arrays = mesh_arrays_from_numpy(V, F);
  const std::vector<Vertex> from = vertices_at(vertex_indices_from_numpy(sources, arrays.number_of_vertices(), "sources"));
  CGAL::Geodesic_mode mode = CGAL::Geodesic_mode::intrinsic_delaunay;
  if(mode_name == "direct") mode = CGAL::Geodesic_mode::direct;
  else if(mode_name != "intrinsic_delaunay") bad_choice("mode", mode_name, "'intrinsic_delaunay' or 'direct'");
  return values_of(arrays, [&](const Mesh& mesh, auto f) {
    check_manifold(mesh);
    CGAL::compute_geodesic_distance_function(mesh, f, from, mode);
  });
}

py::array_t<double> harmonic(const py::handle& V, const py::handle& F, const py::handle& minima,
                             const py::handle& maxima, const std::string& weights_name)
{
  const Mesh_arrays arrays = mesh_arrays_from_numpy(V, F);
  const CGAL::Laplacian_weights weights = weights_named(weights_name);
  if(minima.is_none() != maxima.is_none())
    throw CGAL::Reeb_graph_error("harmonic: give both minima and maxima, or neither (two far vertices are then picked)");
  if(minima.is_none())
    return values_of(arrays, [&](const Mesh& mesh, auto f) {
      check_manifold(mesh);
      CGAL::compute_harmonic_function_between_far_vertices(mesh, f, weights);
    });
  const std::size_t n = arrays.number_of_vertices();
  const std::vector<Vertex> low = vertices_at(vertex_indices_from_numpy(minima, n, "minima"));
  const std::vector<Vertex> high = vertices_at(vertex_indices_from_numpy(maxima, n, "maxima"));
  return values_of(arrays, [&](const Mesh& mesh, auto f) {
    check_manifold(mesh);
    CGAL::compute_harmonic_function_between(mesh, f, low, high, weights);
  });
}

py::array_t<double> eigenfunction(const py::handle& V, const py::handle& F, long long k, bool generalized,
                                  const std::string& mass_name)
{
#if defined(REEB_GRAPH_HAS_SPECTRA)
  const Mesh_arrays arrays = mesh_arrays_from_numpy(V, F);
  CGAL::Laplacian_eigen_options options;
  options.problem = generalized ? CGAL::Laplacian_eigenproblem::cotangent : CGAL::Laplacian_eigenproblem::uniform;
  if(mass_name == "mixed_voronoi") options.mass = CGAL::Mass_matrix::mixed_voronoi;
  else if(mass_name != "lumped") bad_choice("mass", mass_name, "'lumped' or 'mixed_voronoi'");
  const std::size_t n = arrays.number_of_vertices();
  if(k < 1) // the package's message, for the indices a size_t cannot hold
    throw CGAL::Reeb_graph_error("compute_laplacian_eigenfunction: k = " + std::to_string(k) +
                                 " is out of range: it must be between 1 and " + std::to_string(n >= 3 ? n - 2 : 0) +
                                 " (number of vertices - 2)");
  return values_of(arrays, [&](const Mesh& mesh, auto f) {
    check_manifold(mesh);
    CGAL::compute_laplacian_eigenfunction(mesh, f, std::size_t(k), options);
  });
#else
  (void)V; (void)F; (void)k; (void)generalized; (void)mass_name;
  throw std::runtime_error("eigenfunction: this reeb_graph module was built without the Spectra library "
                           "(Debian: libspectra-dev), so Laplacian eigenfunctions are not available");
#endif
}

} // namespace reeb_graph_python
