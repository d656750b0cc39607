// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the loop-saddle path: the saddles that the join and split sweeps settle, the
// others, the loop saddles, whose contours are traced, and those of them along whose contours
// the mesh is cut.
//
// At a saddle s, a lower sectors' side curves (the level-set components just below f(s)
// touching s) are the down-arcs of the graph, b upper ones its up-arcs. The join sweep counts
// j, the distinct components of {f < f(s)} that the lower sectors meet, the split sweep m, the
// same above; j <= a <= (lower sectors), m <= b <= (upper sectors). A deficit j < a or m < b
// means that s is the highest or the lowest node of a cycle of the graph. s is settled, j = a
// and m = b, when
// - j and m equal the numbers of lower and upper sectors (then so do a and b), or
// - s is inside the surface, j + m = k + 2 (k its multiplicity), and its contour cannot reach
//   the border: a contour made of closed loops has a + b = k + 2. A contour that reaches the
//   border along a direction of s joins, across the border edge where it ends, the components
//   of the two sectors beside that direction: each then holds a border edge that crosses the
//   level of s. A simple saddle needs all four directions open for a + b = 4 (two open ones
//   leave a + b = 3); a multiple saddle is traced when any direction may be open.
// Every cycle of the graph has a highest node with a deficit, so cutting along the contours of
// the saddles that are not settled leaves pieces whose Reeb graphs are trees.
//
// Half of them are enough when the traced saddles are simple and their contours loops: every
// cycle has a highest node with a deficit below (j < a) and a lowest one with a deficit above
// (m < b), so cutting at the saddles of one kind alone leaves no cycle (`saddles_to_cut`).

#ifndef CGAL_REEB_GRAPH_INTERNAL_LOOP_SADDLES_H
#define CGAL_REEB_GRAPH_INTERNAL_LOOP_SADDLES_H

#include <CGAL/Reeb_graph/internal/classify_critical_points.h>
#include <CGAL/Reeb_graph/internal/join_split_sweeps.h>
#include <CGAL/Reeb_graph/internal/trace_critical_contours.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// What the two sweeps saw at one saddle: per side (0 below, 1 above) its sectors and the
// components they meet, and which sectors (bit = rotation index) meet a component holding a
// border edge across the level of the saddle.
struct Saddle_sweep
{
  std::uint32_t sectors[2] = {0, 0}, components[2] = {0, 0};
  std::uint64_t border_sides = 0;
};

// Whether the contour of an inner saddle of multiplicity k may reach the border: a direction
// can only be open when the sectors on both sides of it meet the border.
inline bool may_reach_border(int k, std::size_t sectors, std::uint64_t border_sides)
{
  auto at = [&](std::size_t i) { return (border_sides >> (i % sectors)) & 1u; };
  if(k == 1) return border_sides == 0xF;
  for(std::size_t i = 0; i < sectors; ++i)
    if(at(i) && at(i + 1)) return true;
  return false;
}

inline bool is_settled(const Vertex_class& c, const Saddle_sweep& s)
{
  if(s.components[0] == s.sectors[0] && s.components[1] == s.sectors[1]) return true;
  if(c.on_border || s.components[0] + s.components[1] != std::uint32_t(c.multiplicity) + 2) return false;
  return !may_reach_border(c.multiplicity, s.sectors[0] + s.sectors[1], s.border_sides);
}

// The visitor of the sweeps over the input vertices (nodes = ranks, the saddles the nodes with a
// row): it records, at every saddle, what its sectors meet, and keeps per component the number
// of border edges from it to vertices not swept yet (the border edges across the current level).
// `out` has one entry per saddle, in rank order: upward they are met in that order.
template <bool upward, class Mesh, class Order>
class Saddle_sweep_visitor
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

public:
  Saddle_sweep_visitor(const Mesh& m, const Order& order, const Sweep_graph& g, const std::vector<Vertex_class>& classes,
                       bool has_border, std::vector<Saddle_sweep>& out)
    : m_(m), order_(order), g_(g), by_rank_(*g.by_rank), has_border_(has_border), out_(out),
      next_(upward ? 0 : out.size())
  {
    if(!has_border) return;
    across_.assign(by_rank_.size(), 0);
    on_border_.resize(by_rank_.size());   // read in sweep order, unlike the classes
    for(std::size_t r = 0; r < by_rank_.size(); ++r) on_border_[r] = classes[by_rank_[r]].on_border;
  }

  template <class Find>
  void before_union(std::uint32_t v, const std::uint32_t* roots, std::size_t count, const Find& find)
  {
    if(g_.has_row(v)) record(v, count, find, out_[upward ? next_++ : --next_]);
    if(!has_border_) return;
    across_here_ = 0;
    for(std::size_t i = 0; i < count; ++i) across_here_ += across_[roots[i]];
    if(on_border_[v]) {
      const std::size_t iv = by_rank_[v];
      for(auto h : halfedges_around_target(halfedge(vertex_descriptor(typename Mesh::size_type(iv)), m_), m_))
        if(is_border(h, m_) || is_border(opposite(h, m_), m_))
          across_here_ += is_swept(source(h, m_), iv) ? -1 : 1;
    }
  }

  void after_union(std::uint32_t, std::uint32_t root) { if(has_border_) across_[root] = across_here_; }

private:
  bool is_swept(std::size_t u, std::size_t v) const { return order_.less(u, v) == upward; }

  // The row of saddle v holds one vertex per sector, in rotation order; the sweep found the
  // `components` distinct roots of those already swept.
  template <class Find>
  void record(std::uint32_t v, std::size_t components, const Find& find, Saddle_sweep& s)
  {
    const std::uint32_t row = g_.row_of(v);
    const int side = upward ? 0 : 1;
    s.components[side] = std::uint32_t(components);
    for(std::uint32_t i = 0; i < g_.row_start[row + 1] - g_.row_start[row]; ++i) {
      const std::uint32_t u = g_.row_nodes[g_.row_start[row] + i];
      if((u < v) != upward) continue;
      ++s.sectors[side];
      if(has_border_ && across_[find(u)] > 0) s.border_sides |= i < 64 ? std::uint64_t(1) << i : ~std::uint64_t(0);
    }
  }

  const Mesh& m_;
  const Order& order_;
  const Sweep_graph& g_;
  const std::vector<std::uint32_t>& by_rank_;
  const bool has_border_;
  std::vector<Saddle_sweep>& out_;
  std::size_t next_;
  std::vector<char> on_border_;        // by rank
  std::vector<std::int32_t> across_;   // per root
  std::int32_t across_here_ = 0;
};

// The number of down-arcs of a simple saddle s inside the surface whose contour `c` is a loop,
// or 0 when the loop does not tell it. Its contour is a figure eight: each loop leaves s by a
// germ and comes back by a neighbouring one (on an orientable surface the loops do not cross,
// since a + b = 3), enclosing the sector between them, whose side the level curve next to the
// loop keeps. Two lower sectors enclosed make two curves below s, and one above it.
template <class Mesh, class Order>
std::uint32_t down_arcs_of_simple_saddle(const Critical_contour<Mesh>& c, const Mesh& m, const Order& order)
{
  auto after = [&](typename boost::graph_traits<Mesh>::halfedge_descriptor h) { return opposite(next(h, m), m); };
  std::size_t between = 0;   // germs met turning from the first germ to the last one
  for(auto h = after(c.first_germ); h != c.last_germ; h = after(h)) between += is_germ(h, m, order);
  if(between == 1) return 0;   // the loops would cross
  // The link vertex after a germ is in the sector that follows it.
  const auto first_of_sector = target(next(between == 0 ? c.first_germ : c.last_germ, m), m);
  return order.less(std::size_t(first_of_sector), c.saddle) ? 2 : 1;
}

// What cutting along one crossed edge costs, in vertices of a sweep (1.9 us against 17 ns on
// the noisy 1M torus).
constexpr std::size_t swept_vertices_per_cut_crossing = 100;

// The traced saddles (in rank order, their sweep records in `sweeps` and their contours, saddle
// after saddle, in `contours`) along whose contours the mesh must be cut, in rank order. When
// each of them is a simple saddle inside the surface with two loops, a and b are known, and only
// the saddles with a deficit below (`j < a`), or only those with one above (`m < b`), are cut:
// the kind that costs less to sweep again, since the sweeps of the cut surface restart at the
// lowest cut saddle upward and at the highest one downward, plus what its contours cost to cut.
// Otherwise they are all cut.
template <class Mesh, class Order>
std::vector<std::size_t> saddles_to_cut(const std::vector<std::size_t>& traced, const std::vector<Saddle_sweep>& sweeps,
                                        const std::vector<Critical_contour<Mesh> >& contours,
                                        const std::vector<Vertex_class>& classes, const std::vector<std::uint32_t>& rank,
                                        const Mesh& m, const Order& order)
{
  std::vector<std::size_t> kind[2];   // deficit below (highest nodes of cycles), above (lowest)
  std::size_t cost[2] = {0, 0}, c = 0;
  for(std::size_t i = 0; i < traced.size(); ++i) {
    const std::size_t s = traced[i], first = c;
    while(c < contours.size() && contours[c].saddle == s) ++c;
    if(classes[s].on_border || classes[s].multiplicity != 1 || c - first != 2 ||
       !contours[first].closed || !contours[first + 1].closed) return traced;
    const std::uint32_t a = down_arcs_of_simple_saddle(contours[first], m, order);
    if(a == 0 || down_arcs_of_simple_saddle(contours[first + 1], m, order) != a) return traced;
    const bool below = sweeps[i].components[0] < a, above = sweeps[i].components[1] < 3 - a;
    if(below == above) continue;   // no deficit (a contour that could have reached the border)
    const int k = below ? 0 : 1;
    kind[k].push_back(s);
    cost[k] += swept_vertices_per_cut_crossing * (contours[first].crossed.size() + contours[first + 1].crossed.size());
  }
  if(kind[0].empty() != kind[1].empty()) return traced;   // (every cycle has both)
  for(int k : {0, 1})
    if(!kind[k].empty()) cost[k] += (rank.size() - rank[kind[k].front()]) + rank[kind[k].back()];
  return std::move(kind[cost[1] < cost[0] ? 1 : 0]);
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
