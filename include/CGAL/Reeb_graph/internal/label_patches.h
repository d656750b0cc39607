// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the data flow: the patches (the paper's shells) are the connected components of
// the cut mesh that do not cross a contour edge.

#ifndef CGAL_REEB_GRAPH_INTERNAL_LABEL_PATCHES_H
#define CGAL_REEB_GRAPH_INTERNAL_LABEL_PATCHES_H

#include <CGAL/Reeb_graph/internal/cut_along_contours.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <cstddef>

namespace CGAL {
namespace Reeb_graph_internal {

// Fills the face property "f:patch" of the cut mesh and returns the number of patches.
template <class Point_3>
std::size_t label_patches(Cut_mesh<Point_3>& cut)
{
  typedef typename Cut_mesh<Point_3>::Mesh Mesh;
  auto patch = cut.mesh.template add_property_map<typename Mesh::Face_index, std::size_t>("f:patch", 0).first;
  return Polygon_mesh_processing::connected_components(
      cut.mesh, patch, parameters::edge_is_constrained_map(cut.is_contour));
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
