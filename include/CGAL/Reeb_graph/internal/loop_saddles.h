// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 4 of the loop-saddle path: the saddles that the join and split sweeps settle, and the
// others, the loop saddles, whose contours are traced and cut.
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

#ifndef CGAL_REEB_GRAPH_INTERNAL_LOOP_SADDLES_H
#define CGAL_REEB_GRAPH_INTERNAL_LOOP_SADDLES_H

#include <CGAL/Reeb_graph/internal/classify_critical_points.h>
#include <CGAL/Reeb_graph/internal/join_split_sweeps.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// A maximal run of the link of a saddle on one side of its level: one of its link vertices.
struct Sector { std::size_t vertex; bool lower; };

// The sectors of `v` in rotation order. A border vertex's link is a path, from the link vertex
// after the border to the one before it; a closed link starts at a change of side.
template <class Mesh, class Order>
void saddle_sectors(typename boost::graph_traits<Mesh>::vertex_descriptor v, const Mesh& m,
                    const Order& order, std::vector<Sector>& link, std::vector<Sector>& sectors)
{
  const std::size_t iv = v;
  link.clear();
  for(auto h : halfedges_around_target(last_incoming_halfedge(v, m), m)) {
    const std::size_t u = source(h, m);
    link.push_back({u, order.less(u, iv)});
  }
  std::size_t start = 1 % link.size();   // after the border halfedge, which comes first
  if(!is_border(last_incoming_halfedge(v, m), m))
    for(start = 0; start < link.size() && link[start].lower == link[(start + link.size() - 1) % link.size()].lower; ++start) {}
  sectors.clear();
  for(std::size_t i = 0; i < link.size(); ++i) {
    const Sector& x = link[(start + i) % link.size()];
    if(sectors.empty() || sectors.back().lower != x.lower) sectors.push_back(x);
  }
}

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

// The visitor of the sweeps over the input vertices (nodes = ranks): it records, at every
// saddle, what its sectors meet, and keeps per component the number of border edges from it
// to vertices not swept yet (the border edges across the current level). The saddles are met
// in the order of `saddles` (by rank) upward, in the reverse order downward.
template <bool upward, class Mesh, class Order>
class Saddle_sweep_visitor
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

public:
  Saddle_sweep_visitor(const Mesh& m, const Order& order, const std::vector<Vertex_class>& classes,
                       const std::vector<std::uint32_t>& by_rank, const std::vector<std::uint32_t>& rank,
                       bool has_border, std::vector<Saddle_sweep>& out)
    : m_(m), order_(order), classes_(classes), by_rank_(by_rank), rank_(rank), has_border_(has_border),
      out_(out), next_(upward ? 0 : out.size())
  {
    if(has_border) across_.assign(by_rank.size(), 0);
  }

  template <class Find>
  void operator()(std::uint32_t v, const std::vector<std::uint32_t>& roots, const Find& find)
  {
    const std::size_t iv = by_rank_[v];
    const Vertex_class& c = classes_[iv];
    if(c.type == Critical_point_type::saddle) record(iv, find, out_[upward ? next_++ : --next_]);
    if(!has_border_) return;
    std::int32_t across = 0;
    for(std::uint32_t r : roots) across += across_[r];
    if(c.on_border)
      for(auto h : halfedges_around_target(halfedge(vertex_descriptor(typename Mesh::size_type(iv)), m_), m_))
        if(is_border(h, m_) || is_border(opposite(h, m_), m_))
          across += is_swept(source(h, m_), iv) ? -1 : 1;
    across_[v] = across;
  }

private:
  bool is_swept(std::size_t u, std::size_t v) const { return order_.less(u, v) == upward; }

  template <class Find>
  void record(std::size_t iv, const Find& find, Saddle_sweep& s)
  {
    saddle_sectors(vertex_descriptor(typename Mesh::size_type(iv)), m_, order_, link_, sectors_);
    const int side = upward ? 0 : 1;
    roots_.clear();
    for(std::size_t i = 0; i < sectors_.size(); ++i) {
      if(sectors_[i].lower != upward) continue;
      ++s.sectors[side];
      const std::uint32_t r = find(rank_[sectors_[i].vertex]);
      if(std::find(roots_.begin(), roots_.end(), r) == roots_.end()) roots_.push_back(r);
      if(has_border_ && across_[r] > 0) s.border_sides |= i < 64 ? std::uint64_t(1) << i : ~std::uint64_t(0);
    }
    s.components[side] = std::uint32_t(roots_.size());
  }

  const Mesh& m_;
  const Order& order_;
  const std::vector<Vertex_class>& classes_;
  const std::vector<std::uint32_t>& by_rank_;
  const std::vector<std::uint32_t>& rank_;
  const bool has_border_;
  std::vector<Saddle_sweep>& out_;
  std::size_t next_;
  std::vector<std::int32_t> across_;   // per root
  std::vector<Sector> link_, sectors_;
  std::vector<std::uint32_t> roots_;
};

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
