// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Setup of the data flow: a copy of a mesh's connectivity, element by element with indices
// kept, into a Surface_mesh whose buffers are reused from one copy to the next; or of a part
// of it, with indices renumbered.

#ifndef CGAL_REEB_GRAPH_INTERNAL_COPY_SURFACE_MESH_H
#define CGAL_REEB_GRAPH_INTERNAL_COPY_SURFACE_MESH_H

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// Makes `to` a copy of `from` (a Surface_mesh without removed elements) whose vertex v is at
// `point_of(v)`, with room for `extra_vertices` more vertices (and the edges and faces that a
// cut adds with them). Much cheaper than add_face(), which searches and relinks around every
// vertex, and than operator=, which clones every property of `from` and leaves no room to
// grow. The property maps of `to` are kept, their values reset to their defaults.
template <class SourceMesh, class P, class PointOf>
void copy_surface_mesh(const SourceMesh& from, Surface_mesh<P>& to, PointOf point_of,
                       std::size_t extra_vertices = 0, std::size_t extra_edges = 0, std::size_t extra_faces = 0)
{
  typedef Surface_mesh<P> Mesh;
  typedef typename Mesh::size_type size_type;
  const std::size_t nv = num_vertices(from), ne = num_edges(from), nf = num_faces(from);
  to.resize(0, 0, 0);   // keeps the capacity; the values below are written anew
  to.reserve(size_type(nv + extra_vertices), size_type(ne + extra_edges), size_type(nf + extra_faces));
  to.resize(size_type(nv), size_type(ne), size_type(nf));
  for(auto h : halfedges(from)) {
    const typename Mesh::Halfedge_index g{size_type(h)};
    to.set_target(g, typename Mesh::Vertex_index(size_type(target(h, from))));
    to.set_next(g, typename Mesh::Halfedge_index(size_type(next(h, from))));
    to.set_face(g, is_border(h, from) ? Mesh::null_face() : typename Mesh::Face_index(size_type(face(h, from))));
  }
  for(auto v : vertices(from)) {
    const typename Mesh::Vertex_index w{size_type(v)};
    const auto h = halfedge(v, from);
    to.set_halfedge(w, h == SourceMesh::null_halfedge() ? Mesh::null_halfedge()
                                                         : typename Mesh::Halfedge_index(size_type(h)));
    to.point(w) = point_of(v);
  }
  for(auto f : faces(from))
    to.set_halfedge(typename Mesh::Face_index(size_type(f)), typename Mesh::Halfedge_index(size_type(halfedge(f, from))));
}

// A subset of the indices [0, n) of a mesh's elements, numbered in the order they are added.
// Membership is a bitmap, calloc'ed: n / 8 bytes of which only the touched pages cost anything.
// The numbers are in a hash table the size of the subset: a table indexed by element would
// take a page fault for almost every member of a subset scattered over the mesh (a contour
// crosses every row of a grid), which cost more than the cut of a short contour itself.
class Index_subset
{
  struct Free { void operator()(std::uint64_t* p) const { std::free(p); } };
  struct Slot { std::uint32_t index_plus_one, number; };   // index_plus_one == 0: empty

public:
  Index_subset() = default;
  Index_subset(Index_subset&&) = default;
  Index_subset& operator=(Index_subset&&) = default;
  Index_subset(const Index_subset& other) { *this = other; }
  Index_subset& operator=(const Index_subset& other)
  {
    if(this == &other) return *this;
    reset(other.size_);
    for(std::uint32_t i : other.members_) insert(i);
    return *this;
  }

  // Empties the subset, of indices below `n` from now on.
  void reset(std::size_t n)
  {
    for(std::uint32_t i : members_) bits_[i >> 6] &= ~(std::uint64_t(1) << (i & 63));
    members_.clear();
    std::fill(slots_.begin(), slots_.end(), Slot{0, 0});
    if(n == size_) return;
    const std::size_t words = (n + 63) / 64;
    bits_.reset(n == 0 ? nullptr : static_cast<std::uint64_t*>(std::calloc(words, sizeof(std::uint64_t))));
    if(n != 0 && !bits_) throw std::bad_alloc();
    size_ = n;
  }
  // Adds index i if it is not in the subset yet.
  void insert(std::size_t i)
  {
    if(contains(i)) return;
    bits_[i >> 6] |= std::uint64_t(1) << (i & 63);
    members_.push_back(std::uint32_t(i));
    if(2 * members_.size() > slots_.size()) rehash();
    else place(std::uint32_t(i), std::uint32_t(members_.size() - 1));
  }
  bool contains(std::size_t i) const { return (bits_[i >> 6] >> (i & 63)) & 1; }
  std::size_t number(std::size_t i) const   // i must be in the subset
  {
    for(std::size_t k = slot_of(std::uint32_t(i));; k = (k + 1) & (slots_.size() - 1))
      if(slots_[k].index_plus_one == i + 1) return slots_[k].number;
  }
  std::size_t size() const { return members_.size(); }
  const std::vector<std::uint32_t>& members() const { return members_; }   // by number

private:
  std::size_t slot_of(std::uint32_t i) const { return std::size_t((i * 2654435769u) >> shift_); }
  void place(std::uint32_t i, std::uint32_t number)
  {
    std::size_t k = slot_of(i);
    while(slots_[k].index_plus_one != 0) k = (k + 1) & (slots_.size() - 1);
    slots_[k] = {i + 1, number};
  }
  // At most half full: twice the room, and every member placed again.
  void rehash()
  {
    std::size_t capacity = 64;
    shift_ = 26;
    while(capacity < 4 * members_.size()) { capacity *= 2; --shift_; }
    slots_.assign(capacity, Slot{0, 0});
    for(std::size_t k = 0; k < members_.size(); ++k) place(members_[k], std::uint32_t(k));
  }

  std::unique_ptr<std::uint64_t[], Free> bits_;
  std::size_t size_ = 0;
  std::vector<std::uint32_t> members_;
  std::vector<Slot> slots_;
  int shift_ = 26;   // 32 - log2(slots_.size())
};

// Makes `to` the part of `from` (a Surface_mesh without removed elements) made of the faces
// in `faces`, with room for `extra_*` more elements. Its vertices, edges and faces are
// numbered as in the subsets `vertices` and `edges` (filled here) and `faces`; halfedge 2k + j
// of `to` is halfedge 2e + j of `from`, with e edge k of the part. Halfedges of `from` whose
// face is not in the part become border halfedges, linked around their vertex to the next
// one: a vertex of the part may then have several fans, a vertex whose faces are all in the
// part (e.g. a critical vertex) has the same one as in `from`.
template <class P>
void copy_surface_mesh_part(const Surface_mesh<P>& from, const Index_subset& faces, Index_subset& vertices,
                            Index_subset& edges, Surface_mesh<P>& to, std::size_t extra_vertices = 0,
                            std::size_t extra_edges = 0, std::size_t extra_faces = 0)
{
  typedef Surface_mesh<P> Mesh;
  typedef typename Mesh::size_type size_type;
  typedef typename Mesh::Halfedge_index Halfedge;
  vertices.reset(num_vertices(from));
  edges.reset(num_edges(from));
  for(std::uint32_t f : faces.members())
    for(Halfedge h : halfedges_around_face(halfedge(typename Mesh::Face_index(f), from), from)) {
      edges.insert(edge(h, from));
      vertices.insert(target(h, from));
    }
  auto in_part = [&](Halfedge h) { return !is_border(h, from) && faces.contains(face(h, from)); };
  auto part_halfedge = [&](Halfedge h) { return Halfedge(size_type(2 * edges.number(edge(h, from)) + (std::size_t(h) & 1))); };
  auto part_vertex = [&](typename Mesh::Vertex_index v) { return typename Mesh::Vertex_index(size_type(vertices.number(v))); };
  to.resize(0, 0, 0);
  to.reserve(size_type(vertices.size() + extra_vertices), size_type(edges.size() + extra_edges),
             size_type(faces.size() + extra_faces));
  to.resize(size_type(vertices.size()), size_type(edges.size()), size_type(faces.size()));
  for(std::size_t k = 0; k < edges.size(); ++k)
    for(std::size_t j = 0; j < 2; ++j) {
      const Halfedge h(size_type(2 * std::size_t(edges.members()[k]) + j)), g(size_type(2 * k + j));
      to.set_target(g, part_vertex(target(h, from)));
      if(in_part(h)) {
        to.set_face(g, typename Mesh::Face_index(size_type(faces.number(face(h, from)))));
        to.set_next(g, part_halfedge(next(h, from)));
        continue;
      }
      to.set_face(g, Mesh::null_face());
      Halfedge out = next(h, from);   // the next border halfedge: turn around target(h)
      while(!in_part(opposite(out, from))) out = next(opposite(out, from), from);
      to.set_next(g, part_halfedge(out));
    }
  for(std::size_t k = 0; k < vertices.size(); ++k) {
    const typename Mesh::Vertex_index v{size_type(vertices.members()[k])}, w{size_type(k)};
    const Halfedge h = halfedge(v, from);
    if(in_part(h) || in_part(opposite(h, from))) to.set_halfedge(w, part_halfedge(h));
    to.point(w) = from.point(v);
  }
  // Euler operations expect a border halfedge at every border vertex.
  for(std::size_t k = 0; k < edges.size(); ++k)
    for(std::size_t j = 0; j < 2; ++j) {
      const Halfedge g(size_type(2 * k + j));
      const auto v = target(g, to);
      if(to.is_border(g) && (halfedge(v, to) == Mesh::null_halfedge() || !to.is_border(halfedge(v, to))))
        to.set_halfedge(v, g);
    }
  for(std::size_t k = 0; k < faces.size(); ++k)
    to.set_halfedge(typename Mesh::Face_index(size_type(k)),
                    part_halfedge(halfedge(typename Mesh::Face_index(size_type(faces.members()[k])), from)));
  CGAL_assertion(to.is_valid(false));
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
