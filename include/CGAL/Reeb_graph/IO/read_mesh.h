// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading meshes for the Reeb graph: the entry point that chooses the reader of the format and
// decides whether the soup needs the repair path; checking a mesh that a user passes directly.

#ifndef CGAL_REEB_GRAPH_IO_READ_MESH_H
#define CGAL_REEB_GRAPH_IO_READ_MESH_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/IO/mesh_input_report.h>
#include <CGAL/Reeb_graph/IO/parse_text.h>
#include <CGAL/Reeb_graph/IO/read_off.h>
#include <CGAL/Reeb_graph/IO/read_obj.h>
#include <CGAL/Reeb_graph/IO/read_ply.h>
#include <CGAL/Reeb_graph/IO/read_scalars.h>
#include <CGAL/Reeb_graph/IO/build_surface_mesh.h>
#include <CGAL/Reeb_graph/IO/repair_soup.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

/*!
\file read_mesh.h

Reading a mesh file into a `CGAL::Surface_mesh` that the Reeb graph functions accept, reading a
file of per-vertex scalars, and checking a mesh that a user passes directly.

<b>How a file is read.</b> `read_mesh_for_reeb_graph()` accepts `.off`, `.obj` and `.ply` files
(the extension decides the format, letter case does not matter):

1. The file is read by this package in one streaming pass (`read_off.h`, `read_obj.h`,
   `read_ply.h`: ASCII and binary OFF and PLY, OBJ), by chunks of a few megabytes, with
   numbers parsed by `std::from_chars`, straight into arrays of points and face corners;
   nothing is allocated from a count written in the file. The reader rejects, with the line
   number, every malformation it finds: missing or wrong header, counts that disagree with
   the content (truncated file, data after the declared elements), tokens that are not
   numbers, vertex indices out of range, faces with fewer than 3 vertices, NaN or infinite
   coordinates, OFF texture coordinates (`ST...OFF`), and in color OFF files (`COFF`,
   `CNOFF`, ...) lines whose colors CGAL's reader could not read safely: a count other than
   0, 1, 3 or 4 values after the coordinates and normals (or the indices of a face), a line
   without a color after a colored one, a negative color map index, values out of [0, 255]
   (integers) or [0, 1] (fractions). The files it accepts are those that the checks in front
   of CGAL's 5.5 readers accepted, read to the same points and faces (`float` PLY coordinates
   rounded once to `float`, as CGAL does, and `4OFF` points divided by `w`); a file is only
   opened for reading.
2. When the soup is already a manifold, consistently oriented triangle mesh (every face a
   triangle on three distinct vertices, every vertex used, no oriented edge twice, no
   triangle twice, one fan of faces around every vertex), found in linear time with a
   per-vertex list of outgoing halfedges, the `Surface_mesh` is built directly from it
   (`build_surface_mesh.h`): with the same vertex, face, edge and halfedge indices that
   `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` would give.
3. Otherwise the soup is repaired (`repair_soup.h`) without merging or reordering the vertices
   of the file (unlike `CGAL::Polygon_mesh_processing::repair_polygon_soup()`, which merges
   coincident points and renumbers): faces with a repeated vertex are dropped, polygons are
   fan-triangulated, duplicate triangles are dropped, unused vertices are dropped, then
   `CGAL::Polygon_mesh_processing::orient_polygon_soup()` orients the faces and duplicates the
   vertices where the surface is not manifold (or not orientable), and
   `CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh()` builds the mesh. Zero-area
   faces and coincident points are kept: the Reeb graph only needs the topology. Both paths
   count the zero-area faces.

<b>Vertex numbering.</b> The mesh has the file vertices used by some kept face, in file order,
followed by the copies made to repair the surface. File vertices used by no face are dropped
(`CGAL::is_valid_polygon_mesh()` rejects isolated vertices). When nothing is dropped or
copied, vertex `i` of the mesh is vertex `i` of the file. In every case the vertex property
map `"v:input_id"` (`std::size_t`) gives, for every mesh vertex, the index of the file vertex
it comes from (a copy has the id of its original), so results computed on the mesh can be
reported with file ids, and a scalar file written for the input file (one value per file
vertex, see `read_scalars()` with `report.file_vertices`) applies to the mesh through
`"v:input_id"`.

Every error is a `CGAL::Reeb_graph_error` whose message is one line of the form
`"<path>: <problem>"`.
*/

namespace CGAL {
namespace Reeb_graph_io_internal {

// The checks on the file itself, before any format: exists, regular, known extension, not empty.
inline std::string checked_extension(const std::string& path)
{
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if(ec || !std::filesystem::exists(st)) fail(path, "cannot open the file: no such file");
  if(!std::filesystem::is_regular_file(st)) fail(path, "not a regular file");
  const std::string ext = lower_extension(path);
  if(ext != "off" && ext != "obj" && ext != "ply")
    fail(path, "unsupported file extension " + quote_token(ext.empty() ? std::string("(none)") : "." + ext) +
               " (supported: .off, .obj, .ply)");
  Line_reader probe(path);
  if(probe.only_space_left())
    fail(path, std::filesystem::file_size(path) == 0 ? "the file is empty" : "the file is empty (only white space)");
  return ext;
}

// Reads the file into a soup indexed like the file. Throws on any malformation.
template <class Point_3>
void read_checked_soup(const std::string& path, Indexed_soup<Point_3>& soup,
                       const Reeb_graph_read_progress& progress = {})
{
  const std::string ext = checked_extension(path);
  if(ext == "off") read_off(path, soup, progress);
  else if(ext == "obj") read_obj(path, soup, progress);
  else read_ply(path, soup, progress);
}

} // namespace Reeb_graph_io_internal

/*!
\ingroup PkgReebGraphRef
Reads the mesh file `path` (`.off`, `.obj` or `.ply`) into `mesh`, repairing it into a valid,
oriented, manifold triangle mesh, or throws `CGAL::Reeb_graph_error` with a one-line message
`"<path>: <problem>"`.

`mesh` is cleared first (with its property maps). Afterwards `mesh` holds the file vertices
used by some kept face, in file order, then the copies made by the repair; the vertex property
map `"v:input_id"` (`std::size_t`) holds, for every vertex, the index of the file vertex it
comes from. The result satisfies `CGAL::is_valid_polygon_mesh()`, `CGAL::is_triangle_mesh()`
and has no non-manifold vertex, so `check_reeb_graph_input()` accepts it.

Errors (the file is rejected): no such file, not a regular file, unsupported extension, empty
file, wrong or missing header, truncated file, counts in the header that disagree with the
data, anything that is not a number where a number is expected, a face with fewer than 3
vertices, a vertex index out of range, a NaN or infinite coordinate, no vertices, no faces, no
face left after dropping the faces with a repeated vertex and the duplicate faces.

Repairs (counted in the report, with one warning line each): polygons triangulated, faces with
a repeated vertex dropped, duplicate triangles dropped, zero-area triangles kept, unused
vertices dropped, faces flipped to a consistent orientation (in each connected component the
orientation of the majority of the faces is kept), vertices duplicated at non-manifold
vertices and edges, non-orientable components cut open. A file that needs none of them (the
usual case) is built into the mesh directly, in linear time.

`progress`, when not empty, is called while the file is read (step `"reading"`, the fraction
of the bytes read) and then once with `"building the mesh"` (fraction 0) and `"repairing"` if
the soup needs repairs.

\tparam Point_3 the point type of the mesh, e.g. `Exact_predicates_inexact_constructions_kernel::Point_3`
*/
template <class Point_3>
Mesh_input_report read_mesh_for_reeb_graph(const std::string& path, CGAL::Surface_mesh<Point_3>& mesh,
                                           const Reeb_graph_read_progress& progress = {})
{
  namespace I = Reeb_graph_io_internal;
  Mesh_input_report report;
  I::Indexed_soup<Point_3> soup;
  I::read_checked_soup(path, soup, progress);
  report.file_vertices = soup.points.size();
  report.file_faces = soup.faces;
  if(progress) progress("building the mesh", 0);
  if(I::build_clean_surface_mesh(soup, mesh)) {
    std::size_t first_zero_area = I::count_zero_area_triangles(soup.points, soup.corners, report.zero_area_faces);
    if(report.zero_area_faces) report.warnings.push_back(I::zero_area_warning(report.zero_area_faces, first_zero_area));
    typedef typename CGAL::Surface_mesh<Point_3>::Vertex_index Vertex_index;
    auto ids = mesh.template add_property_map<Vertex_index, std::size_t>("v:input_id", 0).first;
    for(Vertex_index v : mesh.vertices()) ids[v] = std::size_t(v);
    return report;
  }
  if(progress) progress("repairing", 0);
  I::repair_soup_into_mesh(path, soup, mesh, report);
  return report;
}

/*!
\ingroup PkgReebGraphRef
Checks a mesh given directly to the Reeb graph functions (not read with
`read_mesh_for_reeb_graph()`): it must have a face, be a valid polygon mesh
(`CGAL::is_valid_polygon_mesh()`, checked only when the mesh has no isolated vertex since that
function rejects them), be a pure triangle mesh (`CGAL::is_triangle_mesh()`) and have no
non-manifold vertex (`CGAL::Polygon_mesh_processing::is_non_manifold_vertex()`; the vertices
are found with the linear-time `non_manifold_vertices()`). Isolated vertices (on no face) are
allowed: they belong to no arc of the Reeb graph. Throws `CGAL::Reeb_graph_error` otherwise; the message names
the first offending face or vertex by its index in the mesh's vertex (face) index map.
The cost is linear in the size of the mesh.

\tparam Mesh a model of `FaceListGraph` and `HalfedgeListGraph`
*/
template <class Mesh>
void check_reeb_graph_input(const Mesh& mesh)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  const std::string what = "invalid Reeb graph input: ";

  if(num_vertices(mesh) == 0) throw Reeb_graph_error(what + "the mesh is empty");
  if(num_faces(mesh) == 0) throw Reeb_graph_error(what + "the mesh has no faces");
  // CGAL::is_valid_polygon_mesh() rejects isolated vertices, which the Reeb graph allows
  bool has_isolated_vertex = false;
  for(vertex_descriptor v : vertices(mesh))
    if(halfedge(v, mesh) == GT::null_halfedge()) { has_isolated_vertex = true; break; }
  if(!has_isolated_vertex && !CGAL::is_valid_polygon_mesh(mesh))
    throw Reeb_graph_error(what + "the mesh is not a valid polygon mesh (CGAL::is_valid_polygon_mesh() fails)");
  if(!CGAL::is_triangle_mesh(mesh)) {
    auto fim = CGAL::get_initialized_face_index_map(mesh);
    std::size_t first = (std::numeric_limits<std::size_t>::max)(), degree = 0;
    for(face_descriptor f : faces(mesh)) {
      std::size_t d = 0;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) { (void)h; ++d; }
      const std::size_t i = std::size_t(get(fim, f));
      if(d != 3 && i < first) { first = i; degree = d; }
    }
    throw Reeb_graph_error(what + "the mesh is not a pure triangle mesh (face " + std::to_string(first) + " has " +
                           std::to_string(degree) + " vertices)");
  }
  std::vector<halfedge_descriptor> umbrellas;
  PMP::non_manifold_vertices(mesh, std::back_inserter(umbrellas));
  if(!umbrellas.empty()) {
    auto vim = CGAL::get_initialized_vertex_index_map(mesh);
    std::vector<std::size_t> indices;
    vertex_descriptor first_v = target(umbrellas.front(), mesh);
    for(halfedge_descriptor h : umbrellas) {
      indices.push_back(std::size_t(get(vim, target(h, mesh))));
      if(indices.back() < indices.front()) { std::swap(indices.front(), indices.back()); first_v = target(h, mesh); }
    }
    // the linear search above finds the candidates, the documented predicate confirms the first
    CGAL_assertion(PMP::is_non_manifold_vertex(first_v, mesh));
    (void)first_v;
    std::sort(indices.begin(), indices.end());
    const std::size_t distinct = std::size_t(std::unique(indices.begin(), indices.end()) - indices.begin());
    throw Reeb_graph_error(what + "vertex " + std::to_string(indices.front()) + " is non-manifold (" +
                           std::to_string(distinct) + " non-manifold " + (distinct == 1 ? "vertex" : "vertices") +
                           " in all)");
  }
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_READ_MESH_H
