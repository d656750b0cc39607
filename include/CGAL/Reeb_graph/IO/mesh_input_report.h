// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What reading a mesh file found and repaired.

#ifndef CGAL_REEB_GRAPH_IO_MESH_INPUT_REPORT_H
#define CGAL_REEB_GRAPH_IO_MESH_INPUT_REPORT_H

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
What `read_mesh_for_reeb_graph()` found in a file and what it repaired.
Face and vertex numbers in the warnings are 0-based positions in the file.
*/
struct Mesh_input_report
{
  /// number of vertices in the file, used or not
  std::size_t file_vertices = 0;
  /// number of faces (polygons) in the file
  std::size_t file_faces = 0;
  /// polygons with more than 3 vertices, split into triangles by a fan from one of their
  /// corners, in their orientation; the first corner whose diagonals are not already edges of
  /// the soup is chosen (corner 0 for polygons of more than 64 vertices or if there is none).
  /// The fan is right for the topology; on a non-convex polygon its triangles may overlap
  std::size_t triangulated_polygons = 0;
  /// faces that use the same vertex twice or more; dropped
  std::size_t faces_with_repeated_vertex = 0;
  /// triangles with the same three vertices as an earlier triangle, whatever the
  /// orientation; dropped (counted after triangulation)
  std::size_t duplicate_faces = 0;
  /// triangles whose three points are collinear (exact predicate); kept, they only carry
  /// topology
  std::size_t zero_area_faces = 0;
  /// file vertices used by no kept face (also those whose faces were all dropped); dropped
  /// from the mesh, the remaining vertices keep their file order and `"v:input_id"` gives
  /// their file index
  std::size_t unused_vertices = 0;
  /// vertex copies made by `orient_polygon_soup()` so that the surface is manifold and
  /// oriented: at non-manifold vertices, along non-manifold edges, and along the cut that
  /// makes a non-orientable surface orientable; each copy keeps the `"v:input_id"` of its
  /// original
  std::size_t split_non_manifold_vertices = 0;
  /// whether some faces were flipped to orient the surface consistently
  bool reoriented = false;
  /// `false` if a connected component (through edges with two faces) cannot be oriented;
  /// it is then cut open along the edges where the orientation conflicts, and the mesh, so
  /// the Reeb graph, is that of the cut surface
  bool orientable = true;
  /// one human-readable line per repair
  std::vector<std::string> warnings;
};

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_MESH_INPUT_REPORT_H
