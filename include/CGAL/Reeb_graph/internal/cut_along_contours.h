// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the data flow: insert the critical contours into a private copy of the mesh with
// Euler operations, so that every contour becomes a chain of edges marked as constrained.
// The graph needs the copy of a part of the mesh only: the faces the contours cross and the
// stars of the critical vertices; the whole cut mesh is made the same way when asked for.

#ifndef CGAL_REEB_GRAPH_INTERNAL_CUT_ALONG_CONTOURS_H
#define CGAL_REEB_GRAPH_INTERNAL_CUT_ALONG_CONTOURS_H

#include <CGAL/Reeb_graph/internal/trace_critical_contours.h>
#include <CGAL/Reeb_graph/internal/copy_surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/number_utils.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// The mesh cut along the critical contours: the whole input with its vertex, edge and face
// indices, or (`is_part`) a part of it, numbered by the subsets `part_*`. The elements copied
// from the input come first; inserted vertices come after them and take the key vertex (the
// saddle) of their contour. Cutting the whole mesh and cutting a part make the same Euler
// operations in the same order, so element `input_* + i` of both is the same added element.
template <class Point_3>
struct Cut_mesh
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::size_type size_type;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;
  typedef typename Mesh::Edge_index edge_descriptor;
  typedef typename Mesh::Face_index face_descriptor;

  Mesh mesh;
  bool is_part = false;
  Index_subset part_vertices, part_edges, part_faces;
  std::size_t input_vertices = 0, input_edges = 0, input_faces = 0;   // the elements copied from the input
  std::vector<std::size_t> inserted_key;                 // key vertex of vertex input_vertices + i
  typename Mesh::template Property_map<typename Mesh::Edge_index, bool> is_contour;
  std::vector<std::vector<vertex_descriptor> > contour_vertices; // per contour, its crossing points
  // Where each crossing point sits: on the input edge from `lower` to `upper`, at parameter t.
  struct Edge_crossing { std::size_t lower, upper; double t; };
  std::vector<std::vector<Edge_crossing> > contour_crossings;
  std::vector<halfedge_descriptor> first_chord;          // per contour, halfedge saddle -> first point
  // The input whose cut `mesh` holds (null while a cut is being made), and the input faces
  // it split: undoing the cut there is cheaper than copying the whole input again.
  const Mesh* cut_of = nullptr;
  std::vector<std::uint32_t> split_faces;

  vertex_descriptor vertex_of_input(std::size_t v) const { return vertex_descriptor(size_type(is_part ? part_vertices.number(v) : v)); }
  edge_descriptor edge_of_input(std::size_t e) const { return edge_descriptor(size_type(is_part ? part_edges.number(e) : e)); }
  face_descriptor face_of_input(std::size_t f) const { return face_descriptor(size_type(is_part ? part_faces.number(f) : f)); }

  // The input vertex of a copied vertex, the saddle of an inserted one.
  std::size_t key(vertex_descriptor v) const
  {
    const std::size_t i = v;
    if(i >= input_vertices) return inserted_key[i - input_vertices];
    return is_part ? part_vertices.members()[i] : i;
  }
};

// Keeps of `cut` only what its contours' accessors read: the crossing points (as isolated
// vertices) and the crossings. For a cut whose graph has been made; a later cut starts anew.
template <class Point_3>
void keep_contour_points_only(Cut_mesh<Point_3>& cut)
{
  Cut_mesh<Point_3> points;
  points.contour_crossings = std::move(cut.contour_crossings);
  points.contour_vertices.resize(cut.contour_vertices.size());
  for(std::size_t i = 0; i < cut.contour_vertices.size(); ++i)
    for(auto x : cut.contour_vertices[i])
      points.contour_vertices[i].push_back(points.mesh.add_vertex(cut.mesh.point(x)));
  cut = std::move(points);
}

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

  // A crossing of an edge, a chord of a face (`element`: its number in the cut mesh); from/to:
  // point positions on the contour.
  struct Crossing { std::uint32_t element, contour, position; };
  struct Chord { std::uint32_t element, contour, from, to; };
  // The two halfedges that end at an inserted vertex along its edge, and the face on the
  // side of the first one.
  struct Ends { halfedge_descriptor left, right; std::uint32_t left_face; };

public:
  Contour_cutter(const Mesh& input, const Order& order, const Traits& traits)
    : input_(input), order_(order), traits_(traits) {}

  // Cuts the whole input. `cut` starts as a copy of it, or as the cut of the previous call with
  // that cut undone; its buffers are reused between calls.
  void cut_whole_mesh(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    const Room room(contours);
    if(cut.cut_of == &input_) {
      undo_cut(cut);
      cut.mesh.reserve(typename Mesh::size_type(num_vertices(input_) + room.vertices),
                       typename Mesh::size_type(num_edges(input_) + room.edges),
                       typename Mesh::size_type(num_faces(input_) + room.faces));
    } else {
      copy_surface_mesh(input_, cut.mesh, [this](vertex_descriptor v) { return input_.point(v); },
                        room.vertices, room.edges, room.faces);
    }
    cut.is_part = false;
    cut.input_vertices = num_vertices(input_);
    cut.input_edges = num_edges(input_);
    cut.input_faces = num_faces(input_);
    cut.cut_of = nullptr;
    insert_contours(contours, cut);
    cut.cut_of = &input_;
  }

  // Cuts the part of the input that the cut changes or the assembly reads: the faces the
  // contours cross and the faces around the `critical` vertices (input indices).
  void cut_part(const std::vector<Critical_contour<Mesh> >& contours, const std::vector<std::size_t>& critical, Cut& cut)
  {
    const Room room(contours);
    cut.part_faces.reset(num_faces(input_));
    for(const auto& c : contours) {
      for(halfedge_descriptor h : c.crossed) cut.part_faces.insert(face(h, input_));
      if(c.closed) cut.part_faces.insert(face(c.last_germ, input_));
    }
    for(std::size_t v : critical)
      for(halfedge_descriptor h : halfedges_around_target(halfedge(vertex_descriptor(typename Mesh::size_type(v)), input_), input_))
        if(!is_border(h, input_)) cut.part_faces.insert(face(h, input_));
    copy_surface_mesh_part(input_, cut.part_faces, cut.part_vertices, cut.part_edges, cut.mesh,
                           room.vertices, room.edges, room.faces);
    cut.is_part = true;
    cut.input_vertices = cut.part_vertices.size();
    cut.input_edges = cut.part_edges.size();
    cut.input_faces = cut.part_faces.size();
    insert_contours(contours, cut);
  }

private:
  // Each crossing adds a vertex and an edge, and (with the triangulation of the pieces) about
  // two faces and two more edges: room for them is made once.
  struct Room
  {
    std::size_t vertices = 0, edges, faces;
    explicit Room(const std::vector<Critical_contour<Mesh> >& contours)
    {
      for(const auto& c : contours) vertices += c.crossed.size();
      edges = 3 * vertices + contours.size();
      faces = 2 * vertices + contours.size();
    }
  };

  void insert_contours(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    cut.split_faces.clear();
    cut.inserted_key.clear();
    cut.is_contour = cut.mesh.template add_property_map<typename Mesh::Edge_index, bool>("e:contour", false).first;
    cut.contour_vertices.assign(contours.size(), {});
    cut.contour_crossings.assign(contours.size(), {});
    cut.first_chord.assign(contours.size(), Mesh::null_halfedge());
    sort_contours_by_level(contours);
    split_crossed_edges(contours, cut);
    split_crossed_faces(contours, cut);
  }

  // The contours in the order of the levels of their saddles (only the saddles are sorted).
  void sort_contours_by_level(const std::vector<Critical_contour<Mesh> >& contours)
  {
    by_level_.resize(contours.size());
    std::iota(by_level_.begin(), by_level_.end(), std::uint32_t(0));
    std::sort(by_level_.begin(), by_level_.end(), [&](std::uint32_t a, std::uint32_t b) {
      return order_.less(contours[a].saddle, contours[b].saddle);
    });
  }

  // Puts the items of each element together, the elements in the order of their first item
  // and the items of one element in the order they come in (a counting sort). Made in the
  // order of the levels, the crossings of an edge and the chords of a face are then in the
  // order of the levels too; and the order does not depend on the numbering of the elements,
  // so that a cut of a part and of the whole mesh make their Euler operations in one order.
  template <class Item>
  void group_by_element(std::vector<Item>& items, std::size_t elements)
  {
    const std::uint32_t unseen = std::uint32_t(-1);
    group_of_.assign(elements, unseen);
    group_start_.clear();
    for(const Item& x : items) {
      std::uint32_t& g = group_of_[x.element];
      if(g == unseen) { g = std::uint32_t(group_start_.size()); group_start_.push_back(0); }
      ++group_start_[g];
    }
    std::uint32_t start = 0;
    for(std::uint32_t& g : group_start_) { const std::uint32_t size = g; g = start; start += size; }
    std::vector<Item> grouped(items.size());
    for(const Item& x : items) grouped[group_start_[group_of_[x.element]]++] = x;
    items.swap(grouped);
  }

  // Inserts, on every crossed edge, one vertex per contour, ordered upward along the edge.
  void split_crossed_edges(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    std::vector<Crossing> crossings;
    ends_.assign(contours.size(), {});
    for(std::uint32_t c : by_level_) {
      const std::size_t n = contours[c].crossed.size();
      cut.contour_vertices[c].resize(n);
      cut.contour_crossings[c].resize(n);
      ends_[c].resize(n);
      for(std::uint32_t j = 0; j < n; ++j)
        crossings.push_back({std::uint32_t(cut.edge_of_input(edge(contours[c].crossed[j], input_))), c, j});
    }
    group_by_element(crossings, cut.input_edges);
    typename Traits::Construct_point_at_level at_level = traits_.construct_point_at_level_object();
    for(std::size_t i = 0; i < crossings.size();) {
      const std::uint32_t e_index = crossings[i].element;
      halfedge_descriptor h = halfedge(typename Mesh::Edge_index(e_index), cut.mesh);
      if(!order_.less(cut.key(source(h, cut.mesh)), cut.key(target(h, cut.mesh)))) h = opposite(h, cut.mesh);
      const std::size_t a = cut.key(source(h, cut.mesh)), b = cut.key(target(h, cut.mesh));
      const std::uint32_t left_face = is_border(h, cut.mesh) ? std::uint32_t(-1) : std::uint32_t(face(h, cut.mesh));
      const Point_3 pa = cut.mesh.point(source(h, cut.mesh)), pb = cut.mesh.point(target(h, cut.mesh));
      const FT fa(order_.value(a)), fb(order_.value(b));
      Ends* previous = nullptr;
      for(; i < crossings.size() && crossings[i].element == e_index; ++i) {
        const Crossing& x = crossings[i];
        const FT fs(order_.value(contours[x.contour].saddle));
        const halfedge_descriptor hnew = Euler::split_edge(h, cut.mesh);   // h now starts at the new vertex
        const vertex_descriptor v = target(hnew, cut.mesh);
        cut.mesh.point(v) = at_level(pa, fa, pb, fb, fs);
        cut.inserted_key.push_back(contours[x.contour].saddle);
        cut.contour_vertices[x.contour][x.position] = v;
        cut.contour_crossings[x.contour][x.position] = {a, b, level_parameter(fa, fb, fs)};
        if(previous) previous->right = opposite(hnew, cut.mesh);
        previous = &ends_[x.contour][x.position];
        *previous = {hnew, Mesh::null_halfedge(), left_face};
      }
      previous->right = opposite(h, cut.mesh);
    }
  }

  // Where level fs sits between fa (0) and fb (1); robust to overflowing differences.
  static double level_parameter(const FT& fa, const FT& fb, const FT& fs)
  {
    if(fa == fb) return 0.5;
    double t = to_double((fs - fa) / (fb - fa));
    if(!(t == t)) t = to_double((fs / 2 - fa / 2) / (fb / 2 - fa / 2));
    return t >= 0 ? (t <= 1 ? t : 1.) : 0.;   // 0 for a NaN left too
  }

  // Collects the contour segments face by face, then splits each crossed face along them and
  // triangulates what is left.
  void split_crossed_faces(const std::vector<Critical_contour<Mesh> >& contours, Cut& cut)
  {
    const std::uint32_t at_saddle = std::uint32_t(-1);
    std::vector<Chord> chords;
    auto face_number = [&cut, this](halfedge_descriptor h) { return std::uint32_t(cut.face_of_input(face(h, input_))); };
    for(std::uint32_t c : by_level_) {
      const Critical_contour<Mesh>& k = contours[c];
      const std::uint32_t n = std::uint32_t(k.crossed.size());
      for(std::uint32_t j = 0; j < n; ++j)
        chords.push_back({face_number(k.crossed[j]), c, j == 0 ? at_saddle : j - 1, j});
      if(k.closed)
        chords.push_back({face_number(k.last_germ), c, n - 1, at_saddle});
    }
    // Within a face, the chords of different saddles are disjoint and parallel: split them
    // in the order of their levels; each end of a chord is then reached through one halfedge.
    group_by_element(chords, cut.input_faces);
    new_face_origin_.clear();
    std::vector<face_descriptor> pieces;
    for(std::size_t i = 0; i < chords.size();) {
      const face_descriptor f(typename Mesh::size_type(chords[i].element));
      if(!cut.is_part) cut.split_faces.push_back(std::uint32_t(f));   // for undo_cut
      pieces.assign(1, f);
      for(; i < chords.size() && chords[i].element == std::uint32_t(f); ++i) {
        const Chord& ch = chords[i];
        const vertex_descriptor s = cut.vertex_of_input(contours[ch.contour].saddle);
        const halfedge_descriptor h_from = ch.from == at_saddle ? into_corner(s, f, cut) : into_point(ch.contour, ch.from, f);
        const halfedge_descriptor h_to = ch.to == at_saddle ? into_corner(s, f, cut) : into_point(ch.contour, ch.to, f);
        const halfedge_descriptor h = Euler::split_face(h_from, h_to, cut.mesh);
        pieces.push_back(face(opposite(h, cut.mesh), cut.mesh));
        new_face_origin_.push_back(std::uint32_t(f));
        cut.is_contour[edge(h, cut.mesh)] = true;
        if(ch.from == at_saddle) cut.first_chord[ch.contour] = h;
      }
      for(face_descriptor p : pieces) triangulate_convex_piece(p, std::uint32_t(f), cut.mesh);
    }
  }

  // Makes `cut.mesh`, a cut of the whole input, the input again: drops the elements the cut added (they come after those
  // of the input) and restores the connectivity around the split faces, the only input
  // elements the Euler operations changed: their halfedges, the opposite ones and their border
  // neighbours, their corners. Properties of input elements are untouched (contour edges and
  // patch labels are set on added elements or rewritten by every call).
  void undo_cut(Cut& cut) const
  {
    Mesh& m = cut.mesh;
    m.resize(typename Mesh::size_type(num_vertices(input_)), typename Mesh::size_type(num_edges(input_)),
             typename Mesh::size_type(num_faces(input_)));
    auto restore = [&](halfedge_descriptor h) {
      m.set_target(h, target(h, input_));
      m.set_face(h, face(h, input_));
      m.set_next(h, next(h, input_));
      m.set_next(prev(h, input_), h);
      m.set_halfedge(target(h, input_), halfedge(target(h, input_), input_));
    };
    for(std::uint32_t f_index : cut.split_faces) {
      const face_descriptor f{typename Mesh::size_type(f_index)};
      for(halfedge_descriptor h : halfedges_around_face(halfedge(f, input_), input_)) {
        const halfedge_descriptor o = opposite(h, input_);
        restore(h);
        restore(o);
        if(is_border(o, input_)) { restore(prev(o, input_)); restore(next(o, input_)); }
        else m.set_halfedge(face(o, input_), halfedge(face(o, input_), input_));
      }
      m.set_halfedge(f, halfedge(f, input_));
    }
    CGAL_assertion(m.is_valid(false));
  }

  // The halfedge that ends at crossing point j of contour c inside (a piece of) face f.
  halfedge_descriptor into_point(std::uint32_t c, std::uint32_t j, face_descriptor f) const
  {
    const Ends& e = ends_[c][j];
    return std::uint32_t(f) == e.left_face ? e.left : e.right;
  }

  // The halfedge that ends at the saddle corner s inside a piece of face f (the saddle has
  // no chord in f yet, so there is exactly one).
  halfedge_descriptor into_corner(vertex_descriptor s, face_descriptor f, const Cut& cut) const
  {
    const Mesh& m = cut.mesh;
    for(halfedge_descriptor h : halfedges_around_target(halfedge(s, m), m)) {
      if(is_border(h, m)) continue;
      const std::size_t g = face(h, m);
      if(g == std::size_t(f) || (g >= cut.input_faces && new_face_origin_[g - cut.input_faces] == std::uint32_t(f)))
        return h;
    }
    throw Reeb_graph_error("internal error: a critical contour misses its saddle");
  }

  // The pieces of a triangle cut by parallel chords are convex with at most five corners,
  // some of them on one line. Among the fans of the piece, take the one whose worst
  // triangle is the least flat, so that no zero-area triangle is created where avoidable.
  void triangulate_convex_piece(face_descriptor p, std::uint32_t origin, Mesh& m)
  {
    std::vector<halfedge_descriptor>& cycle = piece_cycle_;
    cycle.clear();
    for(halfedge_descriptor h : halfedges_around_face(halfedge(p, m), m)) cycle.push_back(h);
    const std::size_t k = cycle.size();
    if(k <= 3) return;
    piece_points_.clear();
    for(halfedge_descriptor h : cycle) piece_points_.push_back(&m.point(target(h, m)));
    auto corner = [&](std::size_t i) -> const Point_3& { return *piece_points_[i % k]; };
    std::size_t best = 0;
    double best_quality = -1;
    // The fans of a quadrilateral from opposite corners are the same triangulation.
    for(std::size_t apex = 0; apex < (k == 4 ? 2 : k); ++apex) {
      double worst = 1e300;
      for(std::size_t j = 1; j + 1 < k; ++j)
        worst = (std::min)(worst, squared_flatness_quality(corner(apex), corner(apex + j), corner(apex + j + 1)));
      if(worst > best_quality) { best_quality = worst; best = apex; }
    }
    // Each split cuts the triangle (apex, next, next-next) off; `h` keeps pointing to the apex.
    const halfedge_descriptor h = cycle[best];
    for(std::size_t j = 3; j < k; ++j) {
      Euler::split_face(h, next(next(h, m), m), m);
      new_face_origin_.push_back(origin);
    }
  }

  // The square of twice the area over the sum of squared edge lengths: 0 for a flat triangle.
  static double squared_flatness_quality(const Point_3& pa, const Point_3& pb, const Point_3& pc)
  {
    const double ux = to_double(pb.x() - pa.x()), uy = to_double(pb.y() - pa.y()), uz = to_double(pb.z() - pa.z());
    const double vx = to_double(pc.x() - pa.x()), vy = to_double(pc.y() - pa.y()), vz = to_double(pc.z() - pa.z());
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    const double wx = vx - ux, wy = vy - uy, wz = vz - uz;
    const double sum = ux * ux + uy * uy + uz * uz + vx * vx + vy * vy + vz * vz + wx * wx + wy * wy + wz * wz;
    return sum > 0 ? (cx * cx + cy * cy + cz * cz) / (sum * sum) : 0;
  }

  const Mesh& input_;
  const Order& order_;
  const Traits& traits_;
  std::vector<std::uint32_t> by_level_;              // contours in the order of their levels
  std::vector<std::uint32_t> group_of_, group_start_;  // buffers of group_by_element
  std::vector<std::vector<Ends> > ends_;             // per contour crossing
  std::vector<std::uint32_t> new_face_origin_;       // copied face of each face made by a chord
  std::vector<halfedge_descriptor> piece_cycle_;     // buffers of triangulate_convex_piece
  std::vector<const Point_3*> piece_points_;
};

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
