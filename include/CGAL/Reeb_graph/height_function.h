// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scalar functions for Reeb graphs: the height function along a direction.
// This header also holds the input checks shared by all scalar-function headers
// (namespace CGAL::Reeb_graph_functions_internal).

#ifndef CGAL_REEB_GRAPH_HEIGHT_FUNCTION_H
#define CGAL_REEB_GRAPH_HEIGHT_FUNCTION_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/vertex_adjacency.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/Origin.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Reeb_graph_functions_internal {

// Throws `Reeb_graph_error("<function>: <what>")`.
[[noreturn]] inline void fail(const char* function, const std::string& what)
{
  throw Reeb_graph_error(std::string(function) + ": " + what);
}

// The vertices of `tm` listed by their index in `vim`, after checking that the mesh has
// faces and that `vim` is a bijection onto [0, num_vertices(tm)).
template <class TriangleMesh, class VertexIndexMap>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
vertices_by_index(const TriangleMesh& tm, VertexIndexMap vim, const char* function)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  if(n == 0 || faces(tm).first == faces(tm).second)
    fail(function, "the mesh is empty (it has no vertices or no faces)");
  std::vector<vertex_descriptor> by_index(n);
  std::vector<char> seen(n, 0);
  for(vertex_descriptor v : vertices(tm)) {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= n || seen[i]) {
      std::ostringstream os;
      os << "the vertex index map is not a bijection onto [0, " << n << ") (index " << i
         << (i >= n ? " is out of range" : " appears twice")
         << "; for a Surface_mesh with removed elements, call collect_garbage() first)";
      fail(function, os.str());
    }
    seen[i] = 1;
    by_index[i] = v;
  }
  return by_index;
}

// Throws unless every face of `tm` is a triangle.
template <class TriangleMesh>
void check_triangle_faces(const TriangleMesh& tm, const char* function)
{
  std::size_t fi = 0;
  for(auto f : faces(tm)) {
    const std::size_t d = static_cast<std::size_t>(degree(f, tm));
    if(d != 3) {
      std::ostringstream os;
      os << "the mesh is not a triangle mesh (face " << fi << " has " << d << " vertices)";
      fail(function, os.str());
    }
    ++fi;
  }
}

// Throws if a face has three collinear corners (zero area; exact predicate), which the
// cotangent and mean-value weights and the heat method cannot handle.
template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class GeomTraits>
void check_no_degenerate_faces(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                               const GeomTraits& gt, const char* function)
{
  typename GeomTraits::Collinear_3 collinear = gt.collinear_3_object();
  std::size_t fi = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    if(collinear(get(vpm, a), get(vpm, b), get(vpm, c))) {
      std::ostringstream os;
      os << "face " << fi << " (vertices " << get(vim, a) << ", " << get(vim, b) << ", "
         << get(vim, c) << ") is degenerate (zero area); remove degenerate faces first, e.g. with "
         << "CGAL::Polygon_mesh_processing::remove_degenerate_faces()";
      fail(function, os.str());
    }
    ++fi;
  }
}

// Throws if a vertex lies on no face (its row of any Laplacian would be empty).
template <class TriangleMesh, class VertexIndexMap>
void check_no_isolated_vertices(const TriangleMesh& tm, VertexIndexMap vim, const char* function)
{
  for(auto v : vertices(tm)) {
    const auto h = halfedge(v, tm);
    bool isolated = (h == boost::graph_traits<TriangleMesh>::null_halfedge());
    if(!isolated) {
      isolated = true;
      for(auto hh : halfedges_around_target(h, tm))
        if(!is_border(hh, tm) || !is_border(opposite(hh, tm), tm)) { isolated = false; break; }
    }
    if(isolated) {
      std::ostringstream os;
      os << "vertex " << get(vim, v) << " lies on no face; remove isolated vertices first, e.g. "
         << "with CGAL::Polygon_mesh_processing::remove_isolated_vertices()";
      fail(function, os.str());
    }
  }
}

// The adjacency lists, shared with the graph's sweeps.
using Reeb_graph_internal::Vertex_adjacency;
using Reeb_graph_internal::vertex_adjacency;
using Reeb_graph_internal::vertex_components;

} // namespace Reeb_graph_functions_internal

/*!
\ingroup PkgReebGraphRef

\brief fills `f` with the height of the vertices of `tm` along `direction`:
\f$ f(v) = \langle p(v) - O, d \rangle / \|d\| \f$, where \f$ O \f$ is the origin.

The function is linear on the mesh; its Reeb graph on a closed surface is that of the
classical height function. The values are computed in double precision from the coordinates
converted with `CGAL::to_double()`, so the result is the same for every call with the same input.

\tparam TriangleMesh a model of `FaceListGraph`
\tparam VertexValueMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `double` as value type
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh
\param f the property map that receives the function values
\param direction the direction along which the height is measured; it must not be the null vector
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
    \cgalParamExtra{only used to name vertices in error messages}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws CGAL::Reeb_graph_error if `tm` is empty, has a face that is not a triangle, or if
        `direction` is the null vector.
*/
template <class TriangleMesh, class VertexValueMap,
          class NamedParameters = parameters::Default_named_parameters>
void compute_height_function(
    const TriangleMesh& tm, VertexValueMap f,
    const typename GetGeomTraits<TriangleMesh, NamedParameters>::type::Vector_3& direction,
    const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  const char* fn = "compute_height_function";

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(vertex_point, tm));
  const auto vim = get_initialized_vertex_index_map(tm, np);

  Reeb_graph_functions_internal::vertices_by_index(tm, vim, fn);
  Reeb_graph_functions_internal::check_triangle_faces(tm, fn);

  const double dx = CGAL::to_double(direction.x()), dy = CGAL::to_double(direction.y()),
               dz = CGAL::to_double(direction.z());
  const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
  if(!(len > 0) || !std::isfinite(len))
    Reeb_graph_functions_internal::fail(fn, "the direction must be a finite, non-null vector");
  const double ux = dx / len, uy = dy / len, uz = dz / len;

  typename Geom_traits::Construct_vector_3 vector = gt.construct_vector_3_object();
  for(auto v : vertices(tm)) {
    const auto pv = vector(ORIGIN, get(vpm, v));
    const double h = CGAL::to_double(pv.x()) * ux + CGAL::to_double(pv.y()) * uy
                   + CGAL::to_double(pv.z()) * uz;
    put(f, v, h);
  }
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_HEIGHT_FUNCTION_H
