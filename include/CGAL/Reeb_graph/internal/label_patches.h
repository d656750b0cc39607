// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the data flow: the patches (the paper's shells) are the connected components of
// the cut mesh that do not cross a contour edge.

#ifndef CGAL_REEB_GRAPH_INTERNAL_LABEL_PATCHES_H
#define CGAL_REEB_GRAPH_INTERNAL_LABEL_PATCHES_H

#include <CGAL/Reeb_graph/internal/cut_along_contours.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>

namespace CGAL {
namespace Reeb_graph_internal {

// The contour edges, for the search of the patches. They were all added by the cut, after the
// edges of the input, so the index settles almost every edge without a look at the bits of
// "e:contour" (PMP::connected_components asks once per halfedge).
template <class Point_3>
struct Contour_edge_map
{
  typedef typename Cut_mesh<Point_3>::Mesh::Edge_index key_type;
  typedef bool value_type;
  typedef bool reference;
  typedef boost::readable_property_map_tag category;
  const Cut_mesh<Point_3>* cut;
  friend bool get(const Contour_edge_map& m, key_type e)
  { return std::size_t(e) >= m.cut->input_edges && m.cut->is_contour[e]; }
};

// Fills the face property "f:patch" of the cut mesh and returns the number of patches.
template <class Point_3>
std::size_t label_patches(Cut_mesh<Point_3>& cut)
{
  typedef typename Cut_mesh<Point_3>::Mesh Mesh;
  auto patch = cut.mesh.template add_property_map<typename Mesh::Face_index, std::size_t>("f:patch", 0).first;
  return Polygon_mesh_processing::connected_components(
      cut.mesh, patch, parameters::edge_is_constrained_map(Contour_edge_map<Point_3>{&cut}));
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
