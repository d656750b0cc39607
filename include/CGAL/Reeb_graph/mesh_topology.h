// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Counts that describe the topology of a triangle mesh: components, border loops, genus.

#ifndef CGAL_REEB_GRAPH_MESH_TOPOLOGY_H
#define CGAL_REEB_GRAPH_MESH_TOPOLOGY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// Topological counts of a mesh; isolated vertices are not counted.
struct Mesh_topology
{
  /// @{
  /// the numbers of vertices on a face, of edges and of faces
  std::size_t vertices = 0, edges = 0, faces = 0;
  /// @}
  std::size_t components = 0;      ///< connected components of faces
  std::size_t boundary_loops = 0;  ///< cycles of border halfedges
  long euler_characteristic = 0;   ///< V - E + F over the non-isolated vertices
  /// Sum over the components of (2 - chi - b) / 2: the genus of an orientable surface.
  long genus = 0;
};

/// \ingroup PkgReebGraphRef
/// computes the `Mesh_topology` of a triangle mesh `tm` (a model of `FaceListGraph`).
template <class TriangleMesh>
Mesh_topology compute_mesh_topology(const TriangleMesh& tm)
{
  Mesh_topology t;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge()) ++t.vertices;
  t.edges = num_edges(tm);
  t.faces = num_faces(tm);
  if(t.faces > 0) {
    std::vector<std::size_t> component(num_faces(tm));
    auto fim = get_initialized_face_index_map(tm);
    t.components = Polygon_mesh_processing::connected_components(
        tm, make_property_map(component), parameters::face_index_map(fim));
  }
  std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor> border_cycles;
  Polygon_mesh_processing::extract_boundary_cycles(tm, std::back_inserter(border_cycles));
  t.boundary_loops = border_cycles.size();
  t.euler_characteristic = long(t.vertices) - long(t.edges) + long(t.faces);
  t.genus = (2 * long(t.components) - t.euler_characteristic - long(t.boundary_loops)) / 2;
  return t;
}

} // namespace CGAL

#endif
