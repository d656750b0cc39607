// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scalar functions for Reeb graphs: geodesic distance from a set of source vertices,
// estimated with the heat method of CGAL's Heat_method_3 package.

#ifndef CGAL_REEB_GRAPH_GEODESIC_DISTANCE_FUNCTION_H
#define CGAL_REEB_GRAPH_GEODESIC_DISTANCE_FUNCTION_H

#include <CGAL/Reeb_graph/height_function.h>

#ifndef CGAL_EIGEN3_ENABLED
#error "CGAL/Reeb_graph/geodesic_distance_function.h needs Eigen: link the target with CGAL::Eigen3_support (it defines CGAL_EIGEN3_ENABLED)."
#endif

#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/exceptions.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <exception>
#include <sstream>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
The variant of the heat method used by `compute_geodesic_distance_function()`.
*/
enum class Geodesic_mode
{
  /// the heat method runs on an intrinsic Delaunay triangulation of the mesh
  /// (`CGAL::Heat_method_3::Intrinsic_Delaunay`): more accurate on meshes with obtuse
  /// triangles; needs an internal `vertex_point` property of the mesh
  intrinsic_delaunay,
  /// the heat method runs on the input triangulation (`CGAL::Heat_method_3::Direct`)
  direct
};

namespace Reeb_graph_functions_internal {

template <class Mode, class TriangleMesh, class VertexPointMap, class GeomTraits, class VertexValueMap,
          class VertexRange>
void run_heat_method(const TriangleMesh& tm, VertexPointMap vpm, VertexValueMap f,
                     const VertexRange& sources, const char* function)
{
  typedef Heat_method_3::Surface_mesh_geodesic_distances_3<TriangleMesh, Mode, VertexPointMap,
                                                          Default, GeomTraits> Heat_method;
  try {
    Heat_method hm(tm, vpm);
    for(auto s : sources) hm.add_source(s);
    hm.estimate_geodesic_distances(f);
  }
  catch(const Reeb_graph_error&) { throw; }
  catch(const std::exception& e) {
    fail(function, std::string("the heat method failed (") + e.what() + ")");
  }
}

} // namespace Reeb_graph_functions_internal

/*!
\ingroup PkgReebGraphRef

\brief fills `f` with an estimate of the geodesic distance from the nearest vertex of `sources`,
computed with the heat method (`CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3`).

The distance is 0 at the sources and grows away from them; its maxima mark the protrusions
of the shape seen from the sources. On a closed surface, its Reeb graph typically has one
minimum per source, so compute the function with one source to get the fewest critical points.
The computation is deterministic (a sparse Cholesky factorization, no randomness).

The function builds and factorizes the heat-method matrices on every call; to compute distances
from many different source sets on the same mesh, use `Surface_mesh_geodesic_distances_3` directly.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexValueMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `double` as value type
\tparam VertexRange a model of `ConstRange` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
        as value type
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh; every connected component must contain a source
\param f the property map that receives the distances
\param sources the source vertices (at least one)
\param mode whether the heat method runs on an intrinsic Delaunay triangulation (default) or on `tm` itself
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamExtra{with `Geodesic_mode::intrinsic_delaunay`, `TriangleMesh` must also have an internal
                    `vertex_point` property with the same value type (a requirement of `Heat_method_3`)}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the traits class of the heat method}
    \cgalParamType{a model of `HeatMethodTraits_3`; it is default constructed by `Heat_method_3`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws CGAL::Reeb_graph_error if `tm` is empty, has a face that is not a triangle, a degenerate
        (zero-area) face or a vertex on no face, if `sources` is empty, if a connected component of
        `tm` contains no source, or if the heat method fails or yields non-finite values.
*/
template <class TriangleMesh, class VertexValueMap, class VertexRange,
          class NamedParameters = parameters::Default_named_parameters>
void compute_geodesic_distance_function(const TriangleMesh& tm, VertexValueMap f,
                                        const VertexRange& sources,
                                        Geodesic_mode mode = Geodesic_mode::intrinsic_delaunay,
                                        const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace RGI = Reeb_graph_functions_internal;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vertex_point_map;
  const char* fn = "compute_geodesic_distance_function";

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
  const Vertex_point_map vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(vertex_point, tm));
  const auto vim = get_initialized_vertex_index_map(tm, np);

  const auto by_index = RGI::vertices_by_index(tm, vim, fn);
  RGI::check_triangle_faces(tm, fn);
  RGI::check_no_isolated_vertices(tm, vim, fn);
  RGI::check_no_degenerate_faces(tm, vpm, vim, gt, fn);

  const std::size_t n = by_index.size();
  std::vector<std::size_t> component;
  const std::size_t nc = RGI::vertex_components(RGI::vertex_adjacency(tm, vim, n), component);
  std::vector<char> has_source(nc, 0);
  std::size_t ns = 0;
  for(auto s : sources) {
    const std::size_t i = static_cast<std::size_t>(get(vim, s));
    if(i >= n || by_index[i] != s) {
      std::ostringstream os;
      os << "source " << ns << " is not a vertex of the mesh";
      RGI::fail(fn, os.str());
    }
    has_source[component[i]] = 1;
    ++ns;
  }
  if(ns == 0)
    RGI::fail(fn, "no source vertex given");
  for(std::size_t i = 0; i < n; ++i)
    if(!has_source[component[i]]) {
      std::ostringstream os;
      os << "the connected component of vertex " << i << " contains no source vertex";
      RGI::fail(fn, os.str());
    }

  // The heat method writes into a private array, so that `f` only needs to be writable and is
  // left untouched when the computation fails.
  std::vector<double> distance(n, 0.);
  auto dmap = boost::make_iterator_property_map(distance.begin(), vim);
  if(mode == Geodesic_mode::direct)
    RGI::run_heat_method<Heat_method_3::Direct, TriangleMesh, Vertex_point_map, Geom_traits>(tm, vpm, dmap, sources, fn);
  else
    RGI::run_heat_method<Heat_method_3::Intrinsic_Delaunay, TriangleMesh, Vertex_point_map, Geom_traits>(tm, vpm, dmap, sources, fn);

  for(std::size_t i = 0; i < n; ++i)
    if(!std::isfinite(distance[i])) {
      std::ostringstream os;
      os << "the heat method produced a non-finite distance at vertex " << i;
      RGI::fail(fn, os.str());
    }
  for(std::size_t i = 0; i < n; ++i)
    put(f, by_index[i], distance[i]);
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_GEODESIC_DISTANCE_FUNCTION_H
