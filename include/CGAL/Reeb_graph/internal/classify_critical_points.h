// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of the data flow: classification of every vertex from its link (Banchoff).

#ifndef CGAL_REEB_GRAPH_INTERNAL_CLASSIFY_CRITICAL_POINTS_H
#define CGAL_REEB_GRAPH_INTERNAL_CLASSIFY_CRITICAL_POINTS_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/parallel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

struct Vertex_class
{
  Critical_point_type type = Critical_point_type::regular;
  bool on_border = false;
  bool isolated = false;   // no incident face: not part of the surface
  // For the manifold check: whether two halfedges around the vertex are on the border (its
  // faces then form several fans).
  bool several_borders = false;
  int multiplicity = 0;
};

// One link vertex below v and one above (-1 when there is none), for the sweeps of the
// loop-saddle path: when v is not a saddle, all its link below (above) is one run. Kept apart
// from the classes, which the builder keeps, since only the sweep graph reads them.
struct Link_ends
{
  std::uint32_t lower = std::uint32_t(-1), upper = std::uint32_t(-1);
};

// What the walks around the vertices met: their halfedges (each one once when every vertex is
// manifold), whether a face they crossed is not a triangle, and whether a vertex met the border
// twice.
struct Vertex_walks
{
  std::size_t halfedges = 0;
  bool non_triangle = false, several_borders = false;
};

// The incoming halfedge of `v` that ends its rotation: for a border vertex the one on the
// border, so that walking around `v` from the next one visits the link as a path.
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor
last_incoming_halfedge(typename boost::graph_traits<Mesh>::vertex_descriptor v, const Mesh& m)
{
  const auto h0 = halfedge(v, m);
  for(auto h : halfedges_around_target(h0, m))
    if(is_border(h, m)) return h;
  return h0;
}

// One rotation around v. The halfedges h around v come in link order, and the link edge in
// face(h) joins source(h) to the source of the next halfedge: a sign change when the level of
// v separates them. A border halfedge has no face, so for a border vertex the link is a path
// (the count does not depend on where the rotation starts). Adds what the walk met to `walks`.
template <class Mesh, class Order>
Vertex_class classify_vertex(typename boost::graph_traits<Mesh>::vertex_descriptor v,
                             const Mesh& m, const Order& order, Vertex_walks& walks, Link_ends& ends)
{
  Vertex_class c;
  const auto h0 = halfedge(v, m);
  if(h0 == boost::graph_traits<Mesh>::null_halfedge()) { c.isolated = true; return c; }
  const std::size_t iv = v;
  int changes = 0;
  bool first_lower = false, any_face = false;
  auto h = h0;
  bool h_lower = order.less(std::size_t(source(h, m)), iv);
  do {
    const auto g = next(h, m), h_next = opposite(g, m);
    const bool next_lower = order.less(std::size_t(source(h_next, m)), iv);
    (h_lower ? ends.lower : ends.upper) = std::uint32_t(source(h, m));
    ++walks.halfedges;
    if(is_border(h, m)) {
      if(c.on_border) c.several_borders = walks.several_borders = true;
      c.on_border = true;
    } else {
      if(next(next(g, m), m) != h) walks.non_triangle = true;
      if(!any_face) { first_lower = h_lower; any_face = true; }
      if(h_lower != next_lower) ++changes;
    }
    h = h_next;
    h_lower = next_lower;
  } while(h != h0);
  if(!any_face) { c.isolated = true; return c; }
  if(changes == 0) {
    c.type = first_lower ? Critical_point_type::maximum : Critical_point_type::minimum;
    c.multiplicity = 1;
  } else if(!c.on_border) {
    // A closed link with 2k sign changes: k lower and k upper sectors.
    if(changes > 2) { c.type = Critical_point_type::saddle; c.multiplicity = changes / 2 - 1; }
  } else if(changes >= 2) {
    // A path link with r = changes + 1 runs; the larger side has ceil(r / 2) of them.
    c.type = Critical_point_type::saddle;
    c.multiplicity = (changes + 2) / 2 - 1;
  }
  return c;
}

// Classification of all vertices, indexed by vertex index, and their link ends when `ends` is
// given; each vertex depends on its star only, and the walks' sums do not depend on the
// ranges, so the parallel version gives the same result.
template <class ConcurrencyTag, class Mesh, class Order>
Vertex_walks classify_vertices(const Mesh& m, const Order& order, std::vector<Vertex_class>& classes,
                               std::vector<Link_ends>* ends = nullptr)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  classes.resize(num_vertices(m));   // every entry is written below
  if(ends) ends->resize(num_vertices(m));
  std::atomic<std::size_t> halfedges(0);
  std::atomic<bool> non_triangle(false), several_borders(false);
  for_each_range<ConcurrencyTag>(classes.size(), [&](std::size_t begin, std::size_t end) {
    Vertex_walks walks;
    for(std::size_t i = begin; i != end; ++i) {
      Link_ends e;
      classes[i] = classify_vertex(vertex_descriptor(typename Mesh::size_type(i)), m, order, walks, e);
      if(ends) (*ends)[i] = e;
    }
    halfedges += walks.halfedges;
    if(walks.non_triangle) non_triangle = true;
    if(walks.several_borders) several_borders = true;
  });
  Vertex_walks walks;
  walks.halfedges = halfedges;
  walks.non_triangle = non_triangle;
  walks.several_borders = several_borders;
  return walks;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
