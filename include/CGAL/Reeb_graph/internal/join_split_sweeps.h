// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of the loop-saddle path: union-find sweeps over the vertices in the vertex order,
// upward (the join tree: how the components of the sublevel sets merge) and downward (the
// split tree, for the superlevel sets). Each sweep builds its augmented merge tree, and can
// tell, at every saddle, which components its sectors meet.

#ifndef CGAL_REEB_GRAPH_INTERNAL_JOIN_SPLIT_SWEEPS_H
#define CGAL_REEB_GRAPH_INTERNAL_JOIN_SPLIT_SWEEPS_H

#include <CGAL/Reeb_graph/internal/vertex_adjacency.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

constexpr std::uint32_t no_node = std::uint32_t(-1);

// The graph the sweeps run on. Nodes [0, n) are the input vertices by rank in the vertex order
// (their rows in `rows`); nodes n + i are virtual nodes at the level of the vertex of rank
// `virtual_level[i]` (sorted), with rows `virtual_rows[i]`. Absent nodes (vertices on no face,
// the saddles replaced by virtual nodes) are not swept and are no one's neighbour.
struct Sweep_graph
{
  Vertex_adjacency rows;
  std::vector<char> absent;
  std::vector<std::uint32_t> virtual_level;
  std::vector<std::vector<std::uint32_t> > virtual_rows;

  std::uint32_t input_size() const { return std::uint32_t(rows.size()); }
  std::size_t size() const { return rows.size() + virtual_level.size(); }
  std::uint32_t level(std::uint32_t v) const { return v < input_size() ? v : virtual_level[v - input_size()]; }

  template <class F>
  void for_each_neighbour(std::uint32_t v, const F& f) const
  {
    if(v < input_size()) {
      for(std::uint32_t k = rows.offset[v], end = rows.offset[v + 1]; k != end; ++k) f(rows.neighbour[k]);
    } else {
      for(std::uint32_t u : virtual_rows[v - input_size()]) f(u);
    }
  }

  // Calls f(v) for every present node in increasing (upward) or decreasing level; the virtual
  // nodes of one level come together, in the place of their (absent) vertex.
  template <bool upward, class F>
  void for_each_in_order(const F& f) const
  {
    const std::uint32_t n = input_size(), nv = std::uint32_t(virtual_level.size());
    for(std::uint32_t step = 0, k = 0; step < n; ++step) {
      const std::uint32_t r = upward ? step : n - 1 - step;
      for(; k < nv && virtual_level[upward ? k : nv - 1 - k] == r; ++k) f(n + (upward ? k : nv - 1 - k));
      if(!absent[r]) f(r);
    }
  }
};

// The augmented merge tree of one sweep: every node but the last one of its component has a
// parent, the node at which its component grows next (above it in the join tree, below it in
// the split tree). The children are kept as a count and a xor, which is the child when there is
// one: all that the merge of the two trees needs.
struct Merge_tree
{
  std::vector<std::uint32_t> parent, children, child_xor;
};

// A sweep that only builds the tree.
struct No_sweep_visitor
{
  template <class Find>
  void operator()(std::uint32_t, const std::vector<std::uint32_t>&, const Find&) {}
};

// Sweeps `g` upward (join tree) or downward (split tree). The root of a union-find set is always
// its last swept node, so the roots met by a node are the tops of the components it joins.
// `visit(v, roots, find)` is called at each node before it joins `roots`, the distinct
// components of its swept neighbours; `find` gives the component of any swept node.
template <bool upward, class Visitor>
Merge_tree sweep_merge_tree(const Sweep_graph& g, std::vector<std::uint32_t>& set, Visitor&& visit)
{
  Merge_tree t;
  t.parent.assign(g.size(), no_node);
  t.children.assign(g.size(), 0);
  t.child_xor.assign(g.size(), 0);
  set.resize(g.size());
  auto find = [&set](std::uint32_t x) {
    while(set[x] != x) x = set[x] = set[set[x]];
    return x;
  };
  std::vector<std::uint32_t> roots;
  g.for_each_in_order<upward>([&](std::uint32_t v) {
    const std::uint32_t lv = g.level(v);
    roots.clear();
    g.for_each_neighbour(v, [&](std::uint32_t u) {
      const std::uint32_t lu = g.level(u);
      if(upward ? lu < lv : lu > lv) {
        const std::uint32_t r = find(u);
        if(std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
      }
    });
    visit(v, roots, find);
    set[v] = v;
    for(std::uint32_t r : roots) {
      t.parent[r] = v;
      ++t.children[v];
      t.child_xor[v] ^= r;
      set[r] = v;
    }
  });
  return t;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
