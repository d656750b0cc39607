// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 5 of the loop-saddle path: the augmented contour tree of every piece of the cut surface,
// by merging its join and split trees (Carr, Snoeyink and Axen, "Computing contour trees in all
// dimensions", 2003). A node that is a leaf of one tree and has one child in the other is a leaf
// of the contour tree: its arc goes to its parent in the first tree; it is then removed from
// both trees, and the process repeats. Every node gets the arc by which it was removed.

#ifndef CGAL_REEB_GRAPH_INTERNAL_CONTOUR_TREE_H
#define CGAL_REEB_GRAPH_INTERNAL_CONTOUR_TREE_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/join_split_sweeps.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// The arcs of the augmented contour trees, one per node removed: from node v to `other[v]`,
// upward when `lower[v]`. The last node of each component, and absent nodes, have no arc.
struct Contour_tree_arcs
{
  std::vector<std::uint32_t> other;
  std::vector<char> lower;
};

[[noreturn]] inline void throw_disagreeing_trees()
{
  throw Reeb_graph_error("internal error: the join and split trees of a piece disagree");
}

// Merges `join` and `split` (both consumed), the trees of the sweeps of `g`, into the arcs of
// the contour trees. Throws when they do not make a tree, which a piece with a loop would cause.
inline Contour_tree_arcs merge_join_split_trees(const Sweep_graph& g, Merge_tree& join, Merge_tree& split)
{
  const std::uint32_t n = join.size();
  auto present = [&](std::uint32_t v) { return v >= g.input_size() || !g.is_absent(v); };
  Contour_tree_arcs arcs;
  arcs.other.assign(n, no_node);
  arcs.lower.assign(n, 0);
  std::vector<std::uint32_t> leaves;
  auto is_leaf = [&](std::uint32_t v) { return join.children[v] + split.children[v] == 1; };
  std::size_t components = 0, removed = 0, nodes = 0;
  for(std::uint32_t v = 0; v < n; ++v) {
    if(!present(v)) continue;
    ++nodes;
    components += join.parent[v] == no_node;
    if(is_leaf(v)) leaves.push_back(v);
  }
  // Removes leaf v of tree `a` (where its parent w loses it) and splices it out of tree `b`,
  // where its only child takes its place under its parent.
  auto remove = [&](std::uint32_t v, Merge_tree& a, Merge_tree& b) {
    const std::uint32_t w = a.parent[v];
    if(w == no_node) throw_disagreeing_trees();
    arcs.other[v] = w;
    ++removed;
    --a.children[w];
    a.child_xor[w] ^= v;
    const std::uint32_t c = b.child_xor[v], p = b.parent[v];
    b.parent[c] = p;
    if(p != no_node) b.child_xor[p] ^= v ^ c;
    if(is_leaf(w)) leaves.push_back(w);
  };
  while(!leaves.empty()) {
    const std::uint32_t v = leaves.back();
    leaves.pop_back();
    // A lowest node goes up the join tree, a highest one down the split tree; else v is the last
    // node of its component. (One call of `remove`, which the compiler then inlines.)
    const bool lowest = join.children[v] == 0 && split.children[v] == 1;
    if(!lowest && !(split.children[v] == 0 && join.children[v] == 1)) continue;
    arcs.lower[v] = lowest;
    remove(v, lowest ? join : split, lowest ? split : join);
  }
  // Each component keeps its last node: one fewer removed means a node left in a cycle.
  if(nodes - removed != components) throw Reeb_graph_error("internal error: a piece of the cut surface has a loop");
  return arcs;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
