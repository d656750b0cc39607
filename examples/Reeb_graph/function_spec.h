// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The --function SPEC option of the reeb_graph tool: parses a short text naming one of the
// package's scalar functions and fills a vertex map with it.
//
//   height:X,Y,Z                         height along the direction (X,Y,Z)
//   geodesic:V[,V...][:direct]           heat-method geodesic distance from the vertices V
//                                        (intrinsic Delaunay unless ":direct")
//   harmonic[:min=V,...;max=V,...][:weights=cot|mean_value|uniform]
//                                        harmonic function, 0 at the minima, 1 at the maxima;
//                                        without min/max, between two far vertices picked
//                                        automatically; default weights: mean_value
//   eigen:K[:standard][:mixed_voronoi]   K-th non-trivial Laplacian eigenfunction (K >= 1):
//                                        cotangent Laplacian with lumped mass, or with mixed
//                                        Voronoi mass, or (":standard") the graph Laplacian
//
// Vertex indices V are 0-based indices in the vertex index map of the mesh (the file order for
// a Surface_mesh read from a file).

#ifndef REEB_GRAPH_EXAMPLES_FUNCTION_SPEC_H
#define REEB_GRAPH_EXAMPLES_FUNCTION_SPEC_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/height_function.h>
#include <CGAL/Reeb_graph/geodesic_distance_function.h>
#include <CGAL/Reeb_graph/harmonic_function.h>
#if defined(REEB_GRAPH_HAS_SPECTRA)
#include <CGAL/Reeb_graph/laplacian_eigenfunctions.h>
#endif

#include <boost/graph/graph_traits.hpp>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace function_spec_internal {

inline std::vector<std::string> split(const std::string& s, char sep)
{
  std::vector<std::string> out;
  std::string::size_type b = 0;
  for(;;) {
    const std::string::size_type e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if(e == std::string::npos) break;
    b = e + 1;
  }
  return out;
}

[[noreturn]] inline void bad(const std::string& spec, const std::string& why)
{
  throw CGAL::Reeb_graph_error("bad function spec \"" + spec + "\": " + why +
      " (expected height:X,Y,Z | geodesic:V[,V...] | harmonic[:min=V,...;max=V,...][:weights=cot|mean_value|uniform]"
      " | eigen:K[:standard])");
}

inline double parse_double(const std::string& spec, const std::string& s)
{
  const char* b = s.c_str();
  char* e = nullptr;
  errno = 0;
  const double x = std::strtod(b, &e);
  if(s.empty() || e != b + s.size() || errno == ERANGE || !std::isfinite(x))
    bad(spec, "\"" + s + "\" is not a number");
  return x;
}

inline std::size_t parse_index(const std::string& spec, const std::string& s, std::size_t n)
{
  if(s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    bad(spec, "\"" + s + "\" is not a vertex index");
  errno = 0;
  const unsigned long long i = std::strtoull(s.c_str(), nullptr, 10);
  if(errno == ERANGE || i >= n) {
    std::ostringstream os;
    os << "vertex " << s << " does not exist (the mesh has " << n << " vertices)";
    bad(spec, os.str());
  }
  return std::size_t(i);
}

template <class Mesh>
std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>
parse_vertices(const std::string& spec, const std::string& list,
               const std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor>& by_index)
{
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> out;
  for(const std::string& t : split(list, ','))
    out.push_back(by_index[parse_index(spec, t, by_index.size())]);
  return out;
}

template <class Mesh, class VertexIndexMap, class Range>
std::string index_list(const Range& vs, VertexIndexMap vim)
{
  std::ostringstream os;
  bool first = true;
  for(auto v : vs) { os << (first ? "" : ",") << get(vim, v); first = false; }
  return os.str();
}

} // namespace function_spec_internal

/// Fills `f` with the scalar function named by `spec` (grammar at the top of this file) and
/// returns a one-line description of what was computed, e.g.
/// "harmonic, mean_value weights, min at vertex 12, max at vertex 873, residual 3e-12".
/// Throws CGAL::Reeb_graph_error naming the problem if `spec` is malformed or names a vertex
/// that does not exist, and passes on the errors of the scalar functions.
template <class Mesh, class VertexMap>
std::string fill_function_from_spec(const std::string& spec, const Mesh& mesh, VertexMap f)
{
  namespace FS = function_spec_internal;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

  const auto vim = CGAL::get_initialized_vertex_index_map(mesh);
  const std::vector<vertex_descriptor> by_index =
      CGAL::Reeb_graph_functions_internal::vertices_by_index(mesh, vim, "function spec");

  const std::vector<std::string> part = FS::split(spec, ':');
  const std::string& kind = part[0];
  std::ostringstream out;

  if(kind == "height") {
    if(part.size() != 2) FS::bad(spec, "height takes one argument X,Y,Z");
    const std::vector<std::string> c = FS::split(part[1], ',');
    if(c.size() != 3) FS::bad(spec, "height needs three coordinates X,Y,Z");
    const double x = FS::parse_double(spec, c[0]), y = FS::parse_double(spec, c[1]),
                 z = FS::parse_double(spec, c[2]);
    typedef typename CGAL::GetGeomTraits<Mesh>::type::Vector_3 Vector_3;
    CGAL::compute_height_function(mesh, f, Vector_3(x, y, z));
    out << "height along (" << x << ", " << y << ", " << z << ")";
    return out.str();
  }

  if(kind == "geodesic") {
    if(part.size() < 2 || part.size() > 3 || part[1].empty())
      FS::bad(spec, "geodesic takes a list of source vertices V[,V...]");
    CGAL::Geodesic_mode mode = CGAL::Geodesic_mode::intrinsic_delaunay;
    if(part.size() == 3) {
      if(part[2] == "direct") mode = CGAL::Geodesic_mode::direct;
      else if(part[2] != "idt" && part[2] != "intrinsic_delaunay") FS::bad(spec, "unknown geodesic option \"" + part[2] + "\"");
    }
    const std::vector<vertex_descriptor> sources = FS::parse_vertices<Mesh>(spec, part[1], by_index);
    CGAL::compute_geodesic_distance_function(mesh, f, sources, mode);
    double dmax = 0;
    for(vertex_descriptor v : by_index) dmax = (std::max)(dmax, double(get(f, v)));
    out << "geodesic distance (heat method, "
        << (mode == CGAL::Geodesic_mode::direct ? "direct" : "intrinsic Delaunay") << ") from "
        << (sources.size() > 1 ? "vertices " : "vertex ") << FS::index_list<Mesh>(sources, vim) << ", max " << dmax;
    return out.str();
  }

  if(kind == "harmonic") {
    CGAL::Laplacian_weights weights = CGAL::Laplacian_weights::mean_value;
    std::vector<vertex_descriptor> minima, maxima;
    bool has_constraints = false, has_weights = false;
    for(std::size_t k = 1; k < part.size(); ++k) {
      const std::string& p = part[k];
      if(p.compare(0, 8, "weights=") == 0) {
        if(has_weights) FS::bad(spec, "weights given twice");
        has_weights = true;
        const std::string w = p.substr(8);
        if(w == "cot" || w == "cotangent") weights = CGAL::Laplacian_weights::cotangent;
        else if(w == "mean_value" || w == "mv") weights = CGAL::Laplacian_weights::mean_value;
        else if(w == "uniform") weights = CGAL::Laplacian_weights::uniform;
        else FS::bad(spec, "unknown weights \"" + w + "\"");
      }
      else if(p.compare(0, 4, "min=") == 0 || p.compare(0, 4, "max=") == 0) {
        if(has_constraints) FS::bad(spec, "min/max given twice");
        has_constraints = true;
        bool seen_min = false, seen_max = false;
        for(const std::string& group : FS::split(p, ';')) {
          if(group.compare(0, 4, "min=") == 0 && !seen_min) {
            seen_min = true;
            minima = FS::parse_vertices<Mesh>(spec, group.substr(4), by_index);
          }
          else if(group.compare(0, 4, "max=") == 0 && !seen_max) {
            seen_max = true;
            maxima = FS::parse_vertices<Mesh>(spec, group.substr(4), by_index);
          }
          else FS::bad(spec, "expected min=V,...;max=V,... and got \"" + group + "\"");
        }
        if(!seen_min || !seen_max) FS::bad(spec, "harmonic constraints need both min=... and max=...");
      }
      else FS::bad(spec, "unknown harmonic option \"" + p + "\"");
    }
    out << "harmonic, " << CGAL::to_string(weights) << " weights, ";
    if(has_constraints) {
      const CGAL::Harmonic_function_result r =
          CGAL::compute_harmonic_function_between(mesh, f, minima, maxima, weights);
      out << "min at " << (minima.size() > 1 ? "vertices " : "vertex ") << FS::index_list<Mesh>(minima, vim)
          << ", max at " << (maxima.size() > 1 ? "vertices " : "vertex ") << FS::index_list<Mesh>(maxima, vim)
          << ", residual " << r.relative_residual;
    }
    else {
      const auto r = CGAL::compute_harmonic_function_between_far_vertices(mesh, f, weights);
      out << "min at vertex " << r.minimum_index << ", max at vertex " << r.maximum_index
          << " (far pair, edge path " << r.edge_path_length << "), residual " << r.relative_residual;
    }
    return out.str();
  }

  if(kind == "eigen") {
    if(part.size() < 2) FS::bad(spec, "eigen needs the index K of the eigenfunction");
    if(part[1].empty() || part[1].find_first_not_of("0123456789") != std::string::npos)
      FS::bad(spec, "\"" + part[1] + "\" is not an eigenfunction index");
#if defined(REEB_GRAPH_HAS_SPECTRA)
    CGAL::Laplacian_eigen_options options;
    for(std::size_t k = 2; k < part.size(); ++k) {
      if(part[k] == "standard") options.problem = CGAL::Laplacian_eigenproblem::uniform;
      else if(part[k] == "mixed_voronoi") options.mass = CGAL::Mass_matrix::mixed_voronoi;
      else if(part[k] == "lumped") options.mass = CGAL::Mass_matrix::lumped;
      else FS::bad(spec, "unknown eigen option \"" + part[k] + "\"");
    }
    errno = 0;
    const unsigned long long k = std::strtoull(part[1].c_str(), nullptr, 10);
    if(errno == ERANGE || k == 0 || k + 2 > by_index.size()) {
      std::ostringstream os;
      os << "the eigenfunction index must be between 1 and " << (by_index.size() >= 3 ? by_index.size() - 2 : 0);
      FS::bad(spec, os.str());
    }
    const CGAL::Laplacian_eigenfunction_result r =
        CGAL::compute_laplacian_eigenfunction(mesh, f, std::size_t(k), options);
    out << "Laplacian eigenfunction " << k << ", "
        << (options.problem == CGAL::Laplacian_eigenproblem::uniform
              ? "graph Laplacian (L f = lambda f)"
              : (options.mass == CGAL::Mass_matrix::lumped ? "cotangent Laplacian, lumped mass"
                                                           : "cotangent Laplacian, mixed Voronoi mass"))
        << ", eigenvalue " << r.eigenvalue << (r.repeated ? " (repeated: the eigenfunction is one of its eigenspace)" : "");
    return out.str();
#else
    FS::bad(spec, "this build has no Spectra library, so eigenfunctions are not available");
#endif
  }

  FS::bad(spec, "unknown function \"" + kind + "\"");
}

#endif // REEB_GRAPH_EXAMPLES_FUNCTION_SPEC_H
