// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the data flow: insert the critical contours into a private copy of the mesh with
// Euler operations, so that every contour becomes a chain of edges marked as constrained.

#ifndef CGAL_REEB_GRAPH_INTERNAL_CUT_ALONG_CONTOURS_H
#define CGAL_REEB_GRAPH_INTERNAL_CUT_ALONG_CONTOURS_H

#include <CGAL/Reeb_graph/internal/trace_critical_contours.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/number_utils.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// The mesh cut along the critical contours. Vertex and face indices of the input are kept;
// inserted vertices come after them and take the key vertex (the saddle) of their contour.
template <class Point_3>
struct Cut_mesh
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;

  Mesh mesh;
  std::size_t input_vertices = 0;
  std::vector<std::size_t> inserted_key;                 // key vertex of vertex input_vertices + i
  typename Mesh::template Property_map<typename Mesh::Edge_index, bool> is_contour;
  std::vector<std::vector<vertex_descriptor> > contour_vertices; // per contour, its crossing points
  // Where each crossing point sits: on the input edge from `lower` to `upper`, at parameter t.
  struct Edge_crossing { std::size_t lower, upper; double t; };
  std::vector<std::vector<Edge_crossing> > contour_crossings;
  std::vector<halfedge_descriptor> first_chord;          // per contour, halfedge saddle -> first point

  std::size_t key(vertex_descriptor v) const
  {
    const std::size_t i = v;
    return i < input_vertices ? i : inserted_key[i - input_vertices];
  }
};

template <class Traits, class Order>
class Contour_cutter
{
  typedef typename Traits::Point_3 Point_3;
  typedef typename Traits::FT FT;
  typedef Cut_mesh<Point_3> Cut;
  typedef typename Cut::Mesh Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;
  typedef typename Mesh::Face_index face_descriptor;

  struct Crossing { std::uint32_t edge, contour, position; };
  struct Chord { std::uint32_t face, contour; vertex_descriptor from, to; };

public:
  Contour_cutter(const Mesh& input, const Order& order, const Traits& traits)
    : input_(input), order_(order), traits_(traits) {}

  // `cut` starts as a copy of the input mesh (its buffers are reused between calls).
  void operator()(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    cut.mesh = input_;
    cut.input_vertices = num_vertices(input_);
    cut.inserted_key.clear();
    cut.is_contour = cut.mesh.template add_property_map<typename Mesh::Edge_index, bool>("e:contour", false).first;
    cut.contour_vertices.assign(contours.size(), {});
    cut.contour_crossings.assign(contours.size(), {});
    cut.first_chord.assign(contours.size(), Mesh::null_halfedge());
    split_crossed_edges(contours, cut);
    split_crossed_faces(contours, cut);
  }

private:
  std::size_t saddle_of(const std::vector<Critical_contour<Mesh> >& contours, std::uint32_t c) const
  { return contours[c].saddle; }

  // Inserts, on every crossed edge, one vertex per contour, ordered upward along the edge.
  void split_crossed_edges(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    std::vector<Crossing> crossings;
    for(std::uint32_t c = 0; c < contours.size(); ++c) {
      cut.contour_vertices[c].resize(contours[c].crossed.size());
      cut.contour_crossings[c].resize(contours[c].crossed.size());
      for(std::uint32_t j = 0; j < contours[c].crossed.size(); ++j)
        crossings.push_back({std::uint32_t(edge(contours[c].crossed[j], input_)), c, j});
    }
    std::sort(crossings.begin(), crossings.end(), [&](const Crossing& a, const Crossing& b) {
      if(a.edge != b.edge) return a.edge < b.edge;
      return order_.less(saddle_of(contours, a.contour), saddle_of(contours, b.contour));
    });
    typename Traits::Construct_point_at_level at_level = traits_.construct_point_at_level_object();
    for(std::size_t i = 0; i < crossings.size();) {
      const auto e = typename Mesh::Edge_index(crossings[i].edge);
      halfedge_descriptor h = halfedge(e, cut.mesh);
      if(!order_.less(source(h, cut.mesh), target(h, cut.mesh))) h = opposite(h, cut.mesh);
      const std::size_t a = source(h, cut.mesh), b = target(h, cut.mesh);
      const Point_3& pa = input_.point(vertex_descriptor(a));
      const Point_3& pb = input_.point(vertex_descriptor(b));
      for(; i < crossings.size() && crossings[i].edge == std::uint32_t(e); ++i) {
        const std::size_t s = saddle_of(contours, crossings[i].contour);
        const halfedge_descriptor hnew = Euler::split_edge(h, cut.mesh);   // h now starts at the new vertex
        const vertex_descriptor x = target(hnew, cut.mesh);
        const FT fa(order_.value(a)), fb(order_.value(b)), fs(order_.value(s));
        cut.mesh.point(x) = at_level(pa, fa, pb, fb, fs);
        cut.inserted_key.push_back(s);
        cut.contour_vertices[crossings[i].contour][crossings[i].position] = x;
        cut.contour_crossings[crossings[i].contour][crossings[i].position] =
            {a, b, fa == fb ? 0.5 : to_double((fs - fa) / (fb - fa))};
      }
    }
  }

  // Collects the contour segments face by face, then splits each crossed face along them and
  // triangulates what is left.
  void split_crossed_faces(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    std::vector<Chord> chords;
    for(std::uint32_t c = 0; c < contours.size(); ++c) {
      const Critical_contour<Mesh>& k = contours[c];
      const auto& pts = cut.contour_vertices[c];
      const vertex_descriptor s(k.saddle);
      for(std::size_t j = 0; j < pts.size(); ++j) {
        const vertex_descriptor from = j == 0 ? s : pts[j - 1];
        chords.push_back({std::uint32_t(face(k.crossed[j], input_)), c, from, pts[j]});
      }
      if(k.closed)
        chords.push_back({std::uint32_t(face(k.last_germ, input_)), c, pts.back(), s});
    }
    // Within a face, the chords of different saddles are disjoint and parallel: split them
    // in the order of their levels so that each one lies in a single current sub-face.
    std::sort(chords.begin(), chords.end(), [&](const Chord& a, const Chord& b) {
      if(a.face != b.face) return a.face < b.face;
      return order_.less(saddle_of(contours, a.contour), saddle_of(contours, b.contour));
    });
    std::vector<face_descriptor> pieces;
    for(std::size_t i = 0; i < chords.size();) {
      pieces.assign(1, face_descriptor(chords[i].face));
      for(const std::uint32_t f = chords[i].face; i < chords.size() && chords[i].face == f; ++i) {
        const halfedge_descriptor h = insert_chord(chords[i].from, chords[i].to, pieces, cut);
        if(chords[i].from == vertex_descriptor(contours[chords[i].contour].saddle))
          cut.first_chord[chords[i].contour] = h;
      }
      for(face_descriptor p : pieces) triangulate_convex_piece(p, cut.mesh);
    }
  }

  // Splits the piece holding both ends of the chord; returns the chord halfedge from -> to.
  halfedge_descriptor insert_chord(vertex_descriptor from, vertex_descriptor to,
                                   std::vector<face_descriptor>& pieces, Cut& cut)
  {
    Mesh& m = cut.mesh;
    for(face_descriptor p : pieces) {
      halfedge_descriptor h_from = Mesh::null_halfedge(), h_to = Mesh::null_halfedge();
      for(halfedge_descriptor h : halfedges_around_face(halfedge(p, m), m)) {
        if(target(h, m) == from) h_from = h;
        if(target(h, m) == to) h_to = h;
      }
      if(h_from == Mesh::null_halfedge() || h_to == Mesh::null_halfedge()) continue;
      halfedge_descriptor chord;
      if(next(h_from, m) == h_to) chord = h_to;                       // already an edge
      else if(next(h_to, m) == h_from) chord = opposite(h_from, m);
      else {
        chord = Euler::split_face(h_from, h_to, m);
        pieces.push_back(face(opposite(chord, m), m));
      }
      cut.is_contour[edge(chord, m)] = true;
      return chord;
    }
    throw Reeb_graph_error("internal error: a contour segment does not fit in its face");
  }

  // The pieces of a triangle cut by parallel chords are convex with at most five corners,
  // some of them on one line. Among the fans of the piece, take the one whose worst
  // triangle is the least flat, so that no zero-area triangle is created where avoidable.
  static void triangulate_convex_piece(face_descriptor p, Mesh& m)
  {
    std::vector<halfedge_descriptor> cycle;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(p, m), m)) cycle.push_back(h);
    const std::size_t k = cycle.size();
    if(k <= 3) return;
    std::size_t best = 0;
    double best_quality = -1;
    for(std::size_t apex = 0; apex < k; ++apex) {
      double worst = 1e300;
      for(std::size_t j = 1; j + 1 < k; ++j)
        worst = (std::min)(worst, flatness_quality(m, target(cycle[apex], m),
                                                   target(cycle[(apex + j) % k], m),
                                                   target(cycle[(apex + j + 1) % k], m)));
      if(worst > best_quality) { best_quality = worst; best = apex; }
    }
    // Each split cuts the triangle (apex, next, next-next) off; `h` keeps pointing to the apex.
    const halfedge_descriptor h = cycle[best];
    for(std::size_t j = 3; j < k; ++j)
      Euler::split_face(h, next(next(h, m), m), m);
  }

  // Twice the area over the sum of squared edge lengths: 0 for a flat triangle.
  static double flatness_quality(const Mesh& m, vertex_descriptor a, vertex_descriptor b, vertex_descriptor c)
  {
    const auto& pa = m.point(a); const auto& pb = m.point(b); const auto& pc = m.point(c);
    const double ux = to_double(pb.x() - pa.x()), uy = to_double(pb.y() - pa.y()), uz = to_double(pb.z() - pa.z());
    const double vx = to_double(pc.x() - pa.x()), vy = to_double(pc.y() - pa.y()), vz = to_double(pc.z() - pa.z());
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    const double wx = vx - ux, wy = vy - uy, wz = vz - uz;
    const double sum = ux * ux + uy * uy + uz * uz + vx * vx + vy * vy + vz * vz + wx * wx + wy * wy + wz * wz;
    return sum > 0 ? std::sqrt(cx * cx + cy * cy + cz * cz) / sum : 0;
  }

  const Mesh& input_;
  const Order& order_;
  const Traits& traits_;
};

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
