// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The segmentation of the mesh into the patches of the Reeb graph arcs as a coloured PLY
// (ASCII, or binary little-endian for large meshes), the critical points as coloured PLY
// vertices, and the palette all writers share.

#ifndef CGAL_REEB_GRAPH_IO_WRITE_SEGMENTATION_PLY_H
#define CGAL_REEB_GRAPH_IO_WRITE_SEGMENTATION_PLY_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/Reeb_graph_builder.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/Iterator_range.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// An 8-bit RGB colour.
struct Reeb_graph_color
{
  /// @{
  /// the red, green and blue components, in `[0, 255]`
  unsigned char r = 0, g = 0, b = 0;
  /// @}
  /// `"#rrggbb"`
  std::string hex() const
  {
    char s[8];
    std::snprintf(s, sizeof s, "#%02x%02x%02x", unsigned(r), unsigned(g), unsigned(b));
    return s;
  }
  friend bool operator==(const Reeb_graph_color& a, const Reeb_graph_color& c)
  { return a.r == c.r && a.g == c.g && a.b == c.b; }
  friend bool operator!=(const Reeb_graph_color& a, const Reeb_graph_color& c) { return !(a == c); }
};

/*!
\ingroup PkgReebGraphRef
The colour of patch (arc) `i` in all the pictures of this package: hue `0.08 + i φ` (mod 1)
with `φ` the golden ratio conjugate, so that consecutive ids get far-apart hues and no two of
the first hundreds are close; saturation and value alternate over two levels each to separate
the few hues that do come close. `no_reeb_arc` gets grey. Deterministic.
*/
inline Reeb_graph_color reeb_graph_patch_color(std::size_t i)
{
  if(i == no_reeb_arc) return {160, 160, 160};
  const double golden = 0.6180339887498949;
  double h = 0.08 + golden * double(i % 100003);
  h = 6. * (h - std::floor(h));
  const double s = (i % 2 == 0) ? 0.60 : 0.42, v = ((i / 2) % 2 == 0) ? 0.96 : 0.82;
  const int k = int(h) % 6;
  const double f = h - std::floor(h), p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double rgb[3];
  switch(k) {
    case 0: rgb[0] = v; rgb[1] = t; rgb[2] = p; break;
    case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
    case 2: rgb[0] = p; rgb[1] = v; rgb[2] = t; break;
    case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
    case 4: rgb[0] = t; rgb[1] = p; rgb[2] = v; break;
    default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
  }
  auto byte = [](double x) { return (unsigned char)(std::lround(255. * (x < 0 ? 0 : x > 1 ? 1 : x))); };
  return {byte(rgb[0]), byte(rgb[1]), byte(rgb[2])};
}

/// \ingroup PkgReebGraphRef
/// The colour of a critical point in all the pictures of this package: minimum blue, saddle
/// green, maximum red (regular grey).
inline Reeb_graph_color reeb_graph_node_color(Critical_point_type t)
{
  switch(t) {
    case Critical_point_type::minimum: return {32, 80, 230};
    case Critical_point_type::saddle:  return {20, 165, 50};
    case Critical_point_type::maximum: return {225, 30, 30};
    default:                           return {128, 128, 128};
  }
}

/// \ingroup PkgReebGraphRef
/// The encoding of the PLY files written by `write_reeb_graph_segmentation_ply()`.
enum class Reeb_graph_ply_encoding
{
  /// ASCII below `reeb_graph_binary_ply_faces` faces, binary little-endian from there
  automatic,
  /// always ASCII
  ascii,
  /// always binary little-endian
  binary_little_endian
};

/// \ingroup PkgReebGraphRef
/// The number of faces from which `Reeb_graph_ply_encoding::automatic` writes binary: one
/// million. Below, an ASCII file is small enough to read and compare as text; above, ASCII is
/// about 3 times larger (64 MB for 1M faces) and much slower to write and to read.
constexpr std::size_t reeb_graph_binary_ply_faces = 1000000;

namespace Reeb_graph_ply_internal {

// little-endian, whatever the host
template <class T>
void put_little_endian(std::string& out, T value)
{
  unsigned char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  if(first != 1) std::reverse(b, b + sizeof(T));
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

} // namespace Reeb_graph_ply_internal

/*!
\ingroup PkgReebGraphRef
writes the mesh of the last computation of `builder`, cut along its critical loops
(`builder.cut_mesh()`), as a PLY file (ASCII, or binary little-endian: see `encoding`, by
default binary from `reeb_graph_binary_ply_faces` faces): `element vertex` with `float x y z`, and
`element face` with `list uchar int vertex_indices`, the colour of the face's arc
(`uchar red green blue`, see `reeb_graph_patch_color()`) and that arc's `int patch` id
(-1 for none). This is the per-face colour layout MeshLab and ParaView show directly.

With `per_patch_vertices`, each patch gets its own copy of the vertices it uses, and the
vertices carry the patch colour too (`uchar red green blue`): the patches are then separate
pieces, and readers that only show vertex colours (Blender) show the segmentation as well.
*/
template <class TriangleMesh, class Traits, class ConcurrencyTag>
void write_reeb_graph_segmentation_ply(std::ostream& os, const Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>& builder,
                                       bool per_patch_vertices = false,
                                       Reeb_graph_ply_encoding encoding = Reeb_graph_ply_encoding::automatic)
{
  typedef typename Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>::Cut_mesh Mesh;
  typedef typename Mesh::Vertex_index Vertex;
  typedef typename Mesh::Face_index Face;
  const Mesh& m = builder.cut_mesh();
  const std::size_t none = std::size_t(-1);

  // With per-patch vertices, the output vertices are (mesh vertex, patch) pairs, and the faces
  // are visited patch by patch so that one pair needs a single slot per vertex. Otherwise the
  // output is the cut mesh as it is, written as it is visited (nothing is copied).
  std::vector<std::pair<Vertex, std::size_t> > out_vertices;
  std::vector<Face> order;
  std::vector<std::size_t> last_patch, last_id;
  if(per_patch_vertices) {
    order.assign(m.faces().begin(), m.faces().end());
    std::stable_sort(order.begin(), order.end(), [&](Face a, Face b) { return builder.arc_of_face(a) < builder.arc_of_face(b); });
    last_patch.assign(m.num_vertices(), none);
    last_id.assign(m.num_vertices(), none);
    for(Face f : order)
      for(Vertex v : vertices_around_face(m.halfedge(f), m))
        if(last_patch[std::size_t(v)] != builder.arc_of_face(f)) {
          last_patch[std::size_t(v)] = builder.arc_of_face(f);
          out_vertices.push_back({v, builder.arc_of_face(f)});
        }
    last_patch.assign(m.num_vertices(), none);
  }
  // shared vertices are numbered in the order of m.vertices() (the index, unless m has garbage)
  std::vector<std::size_t> shared_id;
  if(!per_patch_vertices && m.has_garbage()) {
    shared_id.assign(m.num_vertices(), none);
    std::size_t i = 0;
    for(Vertex v : m.vertices()) shared_id[std::size_t(v)] = i++;
  }
  const std::size_t vertex_count = per_patch_vertices ? out_vertices.size() : m.number_of_vertices();
  const std::size_t face_count = m.number_of_faces();

  const bool binary = encoding == Reeb_graph_ply_encoding::binary_little_endian ||
                      (encoding == Reeb_graph_ply_encoding::automatic && face_count >= reeb_graph_binary_ply_faces);
  const auto precision = os.precision(9);
  os << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment Reeb graph segmentation: the mesh cut along the critical loops, "
        "one colour per arc (patch)\n"
     << "element vertex " << vertex_count << "\nproperty float x\nproperty float y\nproperty float z\n";
  if(per_patch_vertices) os << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  os << "element face " << face_count
     << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
        "property int patch\nend_header\n";

  // binary values are collected in a chunk of 1 MB written at once
  std::string chunk;
  if(binary) chunk.reserve(std::size_t(1) << 20);
  auto flush = [&](bool all) {
    if(all || chunk.size() >= (std::size_t(1) << 20) - 64) { os.write(chunk.data(), std::streamsize(chunk.size())); chunk.clear(); }
  };
  auto write_vertex = [&](Vertex v, std::size_t patch) {
    namespace P = Reeb_graph_ply_internal;
    const auto& q = m.point(v);
    const float x = float(to_double(q.x())), y = float(to_double(q.y())), z = float(to_double(q.z()));
    const Reeb_graph_color c = reeb_graph_patch_color(patch);
    if(binary) {
      P::put_little_endian(chunk, x); P::put_little_endian(chunk, y); P::put_little_endian(chunk, z);
      if(per_patch_vertices) { chunk += char(c.r); chunk += char(c.g); chunk += char(c.b); }
      flush(false);
      return;
    }
    os << x << ' ' << y << ' ' << z;
    if(per_patch_vertices) os << ' ' << unsigned(c.r) << ' ' << unsigned(c.g) << ' ' << unsigned(c.b);
    os << '\n';
  };
  auto write_face = [&](const std::array<std::size_t, 3>& tri, std::size_t patch) {
    namespace P = Reeb_graph_ply_internal;
    const Reeb_graph_color c = reeb_graph_patch_color(patch);
    const long id = patch == no_reeb_arc ? -1 : long(patch);
    if(binary) {
      chunk += char(3);
      for(std::size_t k = 0; k < 3; ++k) P::put_little_endian(chunk, std::int32_t(tri[k]));
      chunk += char(c.r); chunk += char(c.g); chunk += char(c.b);
      P::put_little_endian(chunk, std::int32_t(id));
      flush(false);
      return;
    }
    os << "3 " << tri[0] << ' ' << tri[1] << ' ' << tri[2] << ' ' << unsigned(c.r) << ' ' << unsigned(c.g) << ' '
       << unsigned(c.b) << ' ' << id << '\n';
  };

  if(per_patch_vertices) for(const auto& [v, p] : out_vertices) write_vertex(v, p);
  else for(Vertex v : m.vertices()) write_vertex(v, none);
  std::size_t next_id = 0;
  auto face_of = [&](Face f) {
    const std::size_t p = builder.arc_of_face(f);
    std::array<std::size_t, 3> tri{};
    int k = 0;
    for(Vertex v : vertices_around_face(m.halfedge(f), m)) {
      if(k == 3) break;
      if(!per_patch_vertices) { tri[k++] = shared_id.empty() ? std::size_t(v) : shared_id[std::size_t(v)]; continue; }
      if(last_patch[std::size_t(v)] != p) { last_patch[std::size_t(v)] = p; last_id[std::size_t(v)] = next_id++; }
      tri[k++] = last_id[std::size_t(v)];
    }
    write_face(tri, p);
  };
  if(per_patch_vertices) for(Face f : order) face_of(f);
  else for(Face f : m.faces()) face_of(f);
  if(binary) flush(true);
  os.precision(precision);
}

/*!
\ingroup PkgReebGraphRef
writes the nodes of `rg` as the vertices of an ASCII PLY point cloud: `float x y z`, the
colour of their type (`uchar red green blue`, see `reeb_graph_node_color()`: minimum blue,
saddle green, maximum red), `uchar type` (0 minimum, 1 saddle, 2 maximum, 3 regular) and
`double value`, in node order.
*/
template <class ReebGraph>
void write_reeb_graph_critical_points_ply(std::ostream& os, const ReebGraph& rg)
{
  os << "ply\nformat ascii 1.0\ncomment Reeb graph nodes: minimum blue, saddle green, maximum red\n"
     << "element vertex " << num_vertices(rg)
     << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nproperty uchar type\nproperty double value\nend_header\n";
  const auto precision = os.precision(9);
  for(auto v : make_range(vertices(rg))) {
    const auto& n = rg[v];
    const Reeb_graph_color c = reeb_graph_node_color(n.type);
    os << float(to_double(n.point.x())) << ' ' << float(to_double(n.point.y())) << ' ' << float(to_double(n.point.z()))
       << ' ' << unsigned(c.r) << ' ' << unsigned(c.g) << ' ' << unsigned(c.b) << ' ' << int(n.type) << ' ';
    os.precision(17);
    os << to_double(n.value) << '\n';
    os.precision(9);
  }
  os.precision(precision);
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_WRITE_SEGMENTATION_PLY_H
