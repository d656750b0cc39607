// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A soup that is already a manifold, consistently oriented triangle mesh goes straight into a
// Surface_mesh: linear time, flat arrays, no repair. Any defect sends it to the repair path.

#ifndef CGAL_REEB_GRAPH_IO_BUILD_SURFACE_MESH_H
#define CGAL_REEB_GRAPH_IO_BUILD_SURFACE_MESH_H

#include <CGAL/Reeb_graph/IO/parse_text.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Kernel/global_functions_3.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Reeb_graph_io_internal {

const std::uint32_t no_halfedge = (std::numeric_limits<std::uint32_t>::max)();

// The halfedges of a triangle soup: halfedge 3 f + j of face f runs from corner j to corner
// j + 1, and its opposite is the halfedge of another face that runs the other way. Built with a
// per-vertex list of outgoing halfedges (compressed rows), in linear time.
class Soup_halfedges
{
public:
  // false if the soup is not a clean mesh: a face with a repeated vertex, a vertex used by no
  // face, two faces with the same oriented edge (inconsistent orientation, or an edge with
  // more than two faces), or two faces on the same three vertices
  bool match(const std::vector<std::uint32_t>& corners, std::size_t vertices)
  {
    corners_ = &corners;
    const std::size_t halfedges = corners.size();
    if(halfedges >= no_halfedge) return false;
    for(std::size_t h = 0; h < halfedges; h += 3)
      if(corners[h] == corners[h + 1] || corners[h + 1] == corners[h + 2] || corners[h] == corners[h + 2]) return false;
    out_start_.assign(vertices + 1, 0);
    for(std::uint32_t v : corners) ++out_start_[v + 1];
    for(std::size_t v = 0; v < vertices; ++v) {
      if(out_start_[v + 1] == 0) return false;   // unused vertex
      out_start_[v + 1] += out_start_[v];
    }
    out_.resize(halfedges);
    // the targets next to the halfedges: the searches below then stay in one row
    std::vector<std::uint32_t> out_target(halfedges);
    {
      std::vector<std::uint32_t> fill(out_start_.begin(), out_start_.end() - 1);
      for(std::size_t h = 0; h < halfedges; ++h) {
        const std::uint32_t i = fill[corners[h]]++;
        out_[i] = std::uint32_t(h);
        out_target[i] = target(std::uint32_t(h));
      }
    }
    for(std::size_t v = 0; v < vertices; ++v)
      for(std::uint32_t i = out_start_[v]; i < out_start_[v + 1]; ++i)
        for(std::uint32_t k = i + 1; k < out_start_[v + 1]; ++k)
          if(out_target[i] == out_target[k]) return false;   // the same oriented edge twice
    opposite_.resize(halfedges);
    for(std::size_t h = 0; h < halfedges; ++h) opposite_[h] = find(out_target, target(std::uint32_t(h)), corners[h]);
    for(std::size_t h = 0; h < halfedges; h += 3) {
      const std::uint32_t a = opposite_[h], b = opposite_[h + 1], c = opposite_[h + 2];
      if(a != no_halfedge && b != no_halfedge && c != no_halfedge && a / 3 == b / 3 && b / 3 == c / 3)
        return false;   // the same triangle twice, in both orientations
    }
    return true;
  }

  // whether the faces around every vertex form one fan (open or closed), as they must in a
  // manifold; walks around each vertex through the opposite halfedges
  bool every_vertex_is_manifold() const
  {
    const std::size_t vertices = out_start_.size() - 1;
    for(std::size_t v = 0; v < vertices; ++v)
      if(faces_in_first_fan(out_[out_start_[v]]) != out_start_[v + 1] - out_start_[v]) return false;
    return true;
  }

  std::uint32_t target(std::uint32_t h) const { return (*corners_)[next(h)]; }
  static std::uint32_t next(std::uint32_t h) { return h % 3 == 2 ? h - 2 : h + 1; }
  static std::uint32_t prev(std::uint32_t h) { return h % 3 == 0 ? h + 2 : h - 1; }

  std::vector<std::uint32_t> opposite_;

private:
  // the halfedge from a to b, if any
  std::uint32_t find(const std::vector<std::uint32_t>& out_target, std::uint32_t a, std::uint32_t b) const
  {
    for(std::uint32_t i = out_start_[a]; i < out_start_[a + 1]; ++i)
      if(out_target[i] == b) return out_[i];
    return no_halfedge;
  }

  // the faces reached from the face of h0 (which leaves its vertex) turning both ways
  std::size_t faces_in_first_fan(std::uint32_t h0) const
  {
    std::size_t count = 1;
    std::uint32_t h = h0;
    for(;;) {   // turning one way: the next outgoing halfedge is the opposite of prev(h)
      const std::uint32_t o = opposite_[prev(h)];
      if(o == no_halfedge) break;
      if(o == h0) return count;   // a closed fan
      h = o;
      ++count;
    }
    h = h0;
    for(;;) {   // the other way, from the border: the opposite of h comes in, its next leaves
      const std::uint32_t o = opposite_[h];
      if(o == no_halfedge) break;
      h = next(o);
      ++count;
    }
    return count;
  }

  const std::vector<std::uint32_t>* corners_ = nullptr;
  std::vector<std::uint32_t> out_start_, out_;
};

// Builds `mesh` from a triangle soup with matched halfedges, with the same elements and the
// same indices (vertices, faces, halfedges, edges, the halfedge of each vertex and face) that
// CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh() gives: vertex i is point i,
// face f is triangle f, edges are numbered in the order they first appear in the faces and
// halfedge 2 e runs as in that first face; a face's halfedge is its last one (corner 2 to 0),
// a border vertex's halfedge is its incoming border halfedge, an inner vertex's halfedge is
// the one that comes in through the last face around it. Consumes `halfedges`.
template <class Point_3>
void link_surface_mesh(const std::vector<Point_3>& points, const std::vector<std::uint32_t>& corners,
                       Soup_halfedges& halfedges, Surface_mesh<Point_3>& mesh)
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Face_index Face;
  typedef typename Mesh::size_type Index;
  const std::size_t nh = corners.size(), nf = nh / 3;

  // the mesh halfedge of every soup halfedge, in place of its opposite
  std::vector<std::uint32_t>& mesh_halfedge = halfedges.opposite_;
  std::vector<bool> border(nh, false);
  std::uint32_t edges = 0;
  for(std::size_t h = 0; h < nh; ++h) {
    const std::uint32_t o = mesh_halfedge[h];
    if(o != no_halfedge && o < h) { mesh_halfedge[h] = mesh_halfedge[o] ^ 1u; continue; }
    border[h] = (o == no_halfedge);
    mesh_halfedge[h] = 2 * edges++;
  }

  mesh.clear();
  mesh.reserve(Index(points.size()), Index(edges), Index(nf));
  for(const Point_3& p : points) mesh.add_vertex(p);
  for(std::uint32_t e = 0; e < edges; ++e) mesh.add_edge();
  for(std::size_t f = 0; f < nf; ++f) mesh.add_face();

  std::vector<std::uint32_t> border_out(points.size(), no_halfedge);   // the border halfedge leaving a vertex
  for(std::size_t h = 0; h < nh; ++h) {
    const Halfedge mh{Index(mesh_halfedge[h])};
    const Vertex to{Index(halfedges.target(std::uint32_t(h)))}, from{Index(corners[h])};
    mesh.set_target(mh, to);
    mesh.set_face(mh, Face(Index(h / 3)));
    mesh.set_next(mh, Halfedge(Index(mesh_halfedge[Soup_halfedges::next(std::uint32_t(h))])));
    mesh.set_halfedge(to, mh);   // the last face around an inner vertex wins, as in add_face()
    if(border[h]) {
      mesh.set_target(mesh.opposite(mh), from);
      mesh.set_face(mesh.opposite(mh), Mesh::null_face());
      border_out[std::size_t(to)] = mesh_halfedge[h] ^ 1u;
    }
  }
  for(std::size_t f = 0; f < nf; ++f)
    mesh.set_halfedge(Face(Index(f)), Halfedge(Index(mesh_halfedge[3 * f + 2])));
  // border halfedges: each vertex has at most one border gap, so the next one is determined
  for(std::size_t h = 0; h < nh; ++h) {
    if(!border[h]) continue;
    const Halfedge b = mesh.opposite(Halfedge(Index(mesh_halfedge[h])));
    const Vertex to{Index(corners[h])};
    mesh.set_next(b, Halfedge(Index(border_out[std::size_t(to)])));
    mesh.set_halfedge(to, b);
  }
}

// Counts the collinear (zero-area) triangles, exactly; returns the first one.
template <class Point_3>
std::size_t count_zero_area_triangles(const std::vector<Point_3>& points, const std::vector<std::uint32_t>& corners,
                                      std::size_t& count)
{
  std::size_t first = 0;
  count = 0;
  for(std::size_t h = 0; h < corners.size(); h += 3)
    if(CGAL::collinear(points[corners[h]], points[corners[h + 1]], points[corners[h + 2]]))
      if(count++ == 0) first = h / 3;
  return first;
}

// Builds `mesh` from `soup` if the soup is a manifold, consistently oriented triangle mesh
// without unused vertices, duplicate faces or faces with a repeated vertex; returns false
// (and leaves `mesh` alone) otherwise.
template <class Point_3>
bool build_clean_surface_mesh(const Indexed_soup<Point_3>& soup, Surface_mesh<Point_3>& mesh)
{
  if(!soup.all_triangles() || soup.faces == 0) return false;
  Soup_halfedges halfedges;
  if(!halfedges.match(soup.corners, soup.points.size())) return false;
  if(!halfedges.every_vertex_is_manifold()) return false;
  link_surface_mesh(soup.points, soup.corners, halfedges, mesh);
  return true;
}

} // namespace Reeb_graph_io_internal
} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_BUILD_SURFACE_MESH_H
