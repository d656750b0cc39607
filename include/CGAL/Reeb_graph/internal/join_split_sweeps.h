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

// The graph the sweeps run on. Nodes [0, n) are the input vertices numbered by rank in the vertex
// order (`by_rank` gives their input indices), with their rows in `rows`; nodes n + i are virtual
// nodes at the level of the vertex of rank `virtual_level[i]` (sorted), with rows
// `virtual_rows[i]`. Absent nodes (vertices on no face, the saddles replaced by virtual nodes)
// are not swept and are no one's neighbour. The link of a vertex that is not a saddle has one
// run below it and one above (or none): all its swept neighbours are in one component, which the
// first of them tells. Numbered by rank, a sweep reads the rows in memory order, and the
// neighbours of a vertex, close to it in value, have ranks close to its own.
struct Sweep_graph
{
  Vertex_adjacency rows;
  const std::vector<std::uint32_t>* by_rank = nullptr;
  std::vector<char> absent, saddle;   // by rank
  std::vector<std::uint32_t> virtual_level;
  std::vector<std::vector<std::uint32_t> > virtual_rows;

  std::uint32_t input_size() const { return std::uint32_t(rows.size()); }
  std::size_t size() const { return rows.size() + virtual_level.size(); }
  std::uint32_t level(std::uint32_t v) const { return v < input_size() ? v : virtual_level[v - input_size()]; }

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
  void before_union(std::uint32_t, const std::vector<std::uint32_t>&, const Find&) {}
  void after_union(std::uint32_t, std::uint32_t) {}
};

// The union-find sets of a sweep, by rank (so that finds stay short), each with its top: the
// node swept last, where its component grows from.
struct Sweep_sets
{
  std::vector<std::uint32_t> parent, top;
  std::vector<unsigned char> rank;

  void reset(std::size_t n) { parent.resize(n); top.resize(n); rank.assign(n, 0); }
  std::uint32_t find(std::uint32_t x)
  {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  std::uint32_t unite(std::uint32_t a, std::uint32_t b)
  {
    if(rank[a] < rank[b]) std::swap(a, b);
    parent[b] = a;
    if(rank[a] == rank[b]) ++rank[a];
    return a;
  }
};

// Sweeps `g` upward (join tree) or downward (split tree). At each node v, `roots` are the
// distinct components of its swept neighbours, whose tops become its children; they join v.
// The visitor is told before (`roots`, and `find` for any swept node) and after (the root of
// the joined component).
template <bool upward, class Visitor>
Merge_tree sweep_merge_tree(const Sweep_graph& g, Sweep_sets& sets, Visitor&& visit)
{
  const std::uint32_t n = g.input_size();
  Merge_tree t;
  t.parent.assign(g.size(), no_node);
  t.children.assign(g.size(), 0);
  t.child_xor.assign(g.size(), 0);
  sets.reset(g.size());
  auto find = [&sets](std::uint32_t x) { return sets.find(x); };
  const std::uint32_t* offset = g.rows.offset.data();
  const std::uint32_t* neighbour = g.rows.neighbour.data();
  std::vector<std::uint32_t> roots;
  auto meet = [&](std::uint32_t u, std::uint32_t lv) {
    const std::uint32_t lu = u < n ? u : g.virtual_level[u - n];
    if(upward ? lu >= lv : lu <= lv) return;
    const std::uint32_t r = sets.find(u);
    for(std::uint32_t x : roots) if(x == r) return;
    roots.push_back(r);
  };
  g.for_each_in_order<upward>([&](std::uint32_t v) {
    roots.clear();
    if(v < n && !g.saddle[v]) {
      for(std::uint32_t k = offset[v], end = offset[v + 1]; k != end && roots.empty(); ++k) meet(neighbour[k], v);
    } else if(v < n) {
      for(std::uint32_t k = offset[v], end = offset[v + 1]; k != end; ++k) meet(neighbour[k], v);
    } else {
      const std::uint32_t lv = g.virtual_level[v - n];
      for(std::uint32_t u : g.virtual_rows[v - n]) meet(u, lv);
    }
    visit.before_union(v, roots, find);
    sets.parent[v] = v;
    std::uint32_t root = v;
    for(std::uint32_t r : roots) {
      const std::uint32_t top = sets.top[r];
      t.parent[top] = v;
      t.child_xor[v] ^= top;
      root = sets.unite(root, r);
    }
    t.children[v] = std::uint32_t(roots.size());
    sets.top[root] = v;
    visit.after_union(v, root);
  });
  return t;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
