// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of the loop-saddle path: union-find sweeps over the vertices in the vertex order,
// upward (the join tree: how the components of the sublevel sets merge) and downward (the
// split tree, for the superlevel sets). Each sweep builds its augmented merge tree, and can
// tell, at every saddle, which components its sectors meet.

#ifndef CGAL_REEB_GRAPH_INTERNAL_JOIN_SPLIT_SWEEPS_H
#define CGAL_REEB_GRAPH_INTERNAL_JOIN_SPLIT_SWEEPS_H

#include <CGAL/Reeb_graph/internal/classify_critical_points.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Iterator_range.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

constexpr std::uint32_t no_node = std::uint32_t(-1);
// Node numbers (ranks, then the virtual nodes) stay below this bit, so that the steps can tag a
// number with it: a row in the sweep graph, a root in the sweeps' sets, a node in the glue.
constexpr std::uint32_t tag_bit = std::uint32_t(1) << 31;

// Whether the node numbers of a mesh of n vertices, and of `virtual_nodes` more once it is cut,
// stay below the tag bit.
inline bool fits_node_numbers(std::size_t n, std::size_t virtual_nodes = 0)
{
  return n < tag_bit && virtual_nodes < tag_bit - n;
}

// The error of a mesh too big for the loop-saddle path's node numbers.
inline Reeb_graph_error too_many_nodes_for_loop_saddles(std::size_t nodes)
{
  return Reeb_graph_error("the loop-saddle path numbers its nodes below 2^31, and this mesh needs " +
                          std::to_string(nodes) + ": compute the graph by all saddles "
                          "(Reeb_graph_contouring::all_saddles)");
}

// The graph the sweeps run on. Nodes [0, n) are the input vertices numbered by rank in the vertex
// order (`by_rank` gives their input indices); nodes n + i are virtual nodes at the level of the
// vertex of rank `virtual_level[i]` (sorted). Absent nodes (vertices on no face, the saddles
// replaced by virtual nodes) are not swept and are no one's neighbour.
// The link of a vertex that is not a saddle has one run below it and one above (or none): all
// its swept neighbours are in one component, which one of them tells. So such a vertex only keeps
// one neighbour below and one above (`below`, `above`); the others (saddles, vertices next to a
// cut) and the virtual nodes have a row of all their neighbours. Numbered by rank, a sweep reads
// these in memory order, and the neighbours of a vertex, close to it in value, have ranks close
// to its own.
struct Sweep_graph
{
  static constexpr std::uint32_t with_row = tag_bit;   // in `Links`: a row number
  static constexpr std::uint32_t absent_node = no_node - 1;

  // A neighbour below and one above (ranks, or no_node), or both with_row | the row, or both
  // absent_node: one place to read per node and sweep.
  struct Links { std::uint32_t below, above; };

  const std::vector<std::uint32_t>* by_rank = nullptr;
  std::vector<Links> links;   // by rank
  std::vector<std::uint32_t> virtual_level, virtual_row;
  std::vector<std::uint32_t> row_start{0}, row_nodes;
  std::vector<char> row_is_full;   // all the neighbours (else one per sector of a saddle)

  std::uint32_t input_size() const { return std::uint32_t(links.size()); }
  std::size_t size() const { return links.size() + virtual_level.size(); }
  std::uint32_t level(std::uint32_t v) const { return v < input_size() ? v : virtual_level[v - input_size()]; }
  static bool is_row(std::uint32_t x) { return x < absent_node && (x & with_row) != 0; }
  bool has_row(std::uint32_t r) const { return is_row(links[r].below); }
  bool is_absent(std::uint32_t r) const { return links[r].below == absent_node; }

  // Appends a row; returns its number.
  template <class Range>
  std::uint32_t add_row(const Range& nodes, bool full = false)
  {
    row_nodes.insert(row_nodes.end(), nodes.begin(), nodes.end());
    row_start.push_back(std::uint32_t(row_nodes.size()));
    row_is_full.push_back(full);
    return std::uint32_t(row_start.size() - 2);
  }
  std::uint32_t row_of(std::uint32_t r) const { return links[r].below & ~with_row; }
  void give_row(std::uint32_t r, std::uint32_t row) { links[r].below = links[r].above = with_row | row; }
  std::uint32_t* row_begin(std::uint32_t row) { return row_nodes.data() + row_start[row]; }
  std::uint32_t* row_end(std::uint32_t row) { return row_nodes.data() + row_start[row + 1]; }

  // Calls f(v) for every present node in increasing (upward) or decreasing level, from level
  // `first` on; the virtual nodes of one level come together, in the place of their (absent)
  // vertex.
  template <bool upward, class F>
  void for_each_in_order(std::uint32_t first, const F& f) const
  {
    const std::uint32_t n = input_size(), nv = std::uint32_t(virtual_level.size());
    std::uint32_t k = 0;
    while(k < nv && (upward ? virtual_level[k] < first : virtual_level[nv - 1 - k] > first)) ++k;
    for(std::uint32_t step = upward ? first : n - 1 - first; step < n; ++step) {
      const std::uint32_t r = upward ? step : n - 1 - step;
      for(; k < nv && virtual_level[upward ? k : nv - 1 - k] == r; ++k) f(n + (upward ? k : nv - 1 - k));
      if(!is_absent(r)) f(r);
    }
  }
};

// The graph of the input vertices, numbered by rank (`rank` is the inverse of `by_rank`), from
// their classes and links (whose sectors it numbers by rank): a saddle's row holds one vertex of
// each of its sectors (which are all its swept neighbours need), in rotation order.
inline void make_sweep_graph(const std::vector<Vertex_class>& classes, Vertex_links& links,
                             const std::vector<std::uint32_t>& by_rank, const std::vector<std::uint32_t>& rank,
                             Sweep_graph& g)
{
  const std::size_t n = by_rank.size();
  g = Sweep_graph();
  g.by_rank = &by_rank;
  g.links.resize(n);
  auto rank_of = [&rank](std::uint32_t v) { return v == std::uint32_t(-1) ? no_node : rank[v]; };
  std::uint32_t saddle = 0;   // the saddles come in index order, as in `links`
  // By index: the classes and the links are read in memory order. A saddle's entry holds, for
  // now, its number in `links`.
  for(std::size_t v = 0; v < n; ++v) {
    const Vertex_class& c = classes[v];
    const std::uint32_t r = rank[v];
    if(c.isolated)
      g.links[r] = {Sweep_graph::absent_node, Sweep_graph::absent_node};
    else if(c.type != Critical_point_type::saddle)
      g.links[r] = {rank_of(links.ends[v].lower), rank_of(links.ends[v].upper)};
    else
      g.give_row(r, saddle++);
  }
  // The sectors' vertices by rank, in place: the links are not needed any more.
  for(std::uint32_t& x : links.sectors) x = rank[x];
  // The rows by rank, as the sweeps read them.
  g.row_nodes.reserve(links.sectors.size());
  g.row_start.reserve(saddle + 1);
  g.row_is_full.reserve(saddle);
  for(std::uint32_t r = 0; r < n; ++r) {
    if(!g.has_row(r)) continue;
    const std::uint32_t k = g.row_of(r);
    g.give_row(r, g.add_row(CGAL::make_range(links.sectors.data() + links.sector_start[k],
                                             links.sectors.data() + links.sector_start[k + 1])));
  }
}

// The augmented merge tree of one sweep: every node but the last one of its component has a
// parent, the node at which its component grows next (above it in the join tree, below it in
// the split tree). The children are kept as a count and a xor, which is the child when there is
// one: all that the merge of the two trees needs.
// One array per field, of 4 bytes per node like the ranks, rather than one of 12-byte nodes: malloc
// keeps them wherever it keeps the other arrays by node, which at millions of vertices is its heap,
// where the glue and the output reuse their pages once they are freed. (A block of three times that
// size can be mapped apart and its pages given back to the system when it is freed: on the noisy 2M
// torus of the benchmark, 53.5k page faults against 46.3k, and 5% of the time.)
struct Merge_tree
{
  std::vector<std::uint32_t> parent, children, child_xor;

  std::uint32_t size() const { return std::uint32_t(parent.size()); }
  // n nodes without parent or children, with room for the virtual nodes of a cut
  void reset(std::size_t n, std::size_t capacity)
  {
    for(auto* a : {&parent, &children, &child_xor}) a->reserve(capacity);
    parent.assign(n, no_node);
    children.assign(n, 0);
    child_xor.assign(n, 0);
  }
  void resize(std::size_t n) { for(auto* a : {&parent, &children, &child_xor}) a->resize(n); }
  // Clears the nodes [first, last).
  void clear(std::size_t first, std::size_t last)
  {
    std::fill(parent.begin() + first, parent.begin() + last, no_node);
    std::fill(children.begin() + first, children.begin() + last, 0);
    std::fill(child_xor.begin() + first, child_xor.begin() + last, 0);
  }
};

// The capacity to reserve for the nodes of a sweep of n nodes, so that the sweeps of the cut
// surface (n nodes and the virtual ones) do not move the arrays: reserved memory that is not
// written costs no page.
inline std::size_t with_room_for_cut(std::size_t n) { return n + n / 16 + 64; }

// A sweep that only builds the tree.
struct No_sweep_visitor
{
  template <class Find>
  void before_union(std::uint32_t, const std::uint32_t*, std::size_t, const Find&) {}
  void after_union(std::uint32_t, std::uint32_t) {}
};

// The union-find sets of a sweep, by rank (so that finds stay short). A root's entry holds, in
// place of itself, the top of its set (the node swept last, where its component grows from),
// marked with `root_bit`: the find that reaches a root reads its top with it.
struct Sweep_sets
{
  static constexpr std::uint32_t root_bit = tag_bit;
  std::vector<std::uint32_t> parent;
  std::vector<unsigned char> rank;

  void reset(std::size_t n)
  {
    if(parent.capacity() < n) {   // with room for the virtual nodes of a cut, not touched before
      parent.reserve(with_room_for_cut(n));
      rank.reserve(with_room_for_cut(n));
    }
    parent.resize(n);
    rank.assign(n, 0);
  }
  bool is_root(std::uint32_t x) const { return (parent[x] & root_bit) != 0; }
  std::uint32_t top(std::uint32_t root) const { return parent[root] & ~root_bit; }
  void set_top(std::uint32_t root, std::uint32_t v) { parent[root] = root_bit | v; }
  std::uint32_t find(std::uint32_t x)
  {
    while(!is_root(x)) {
      const std::uint32_t p = parent[x];
      if(is_root(p)) return p;
      x = parent[x] = parent[p];
    }
    return x;
  }
  // Unites two roots; the caller sets the top of the root returned.
  std::uint32_t unite(std::uint32_t a, std::uint32_t b)
  {
    if(rank[a] < rank[b]) std::swap(a, b);
    parent[b] = a;
    if(rank[a] == rank[b]) ++rank[a];
    return a;
  }
};

// Makes `t` and `sets` what a sweep of `g` has made once it has swept the input nodes before
// level `first` (below it upward, above it downward), from `t`, the tree of a sweep of a graph
// that was the same up to there: its nodes there keep their children, their components are read
// from their parents, and everything later is cleared.
template <bool upward>
void restart_sweep(const Sweep_graph& g, std::uint32_t first, Sweep_sets& sets, Merge_tree& t)
{
  const std::uint32_t n = g.input_size();
  auto swept = [&](std::uint32_t v) { return v < n && (upward ? v < first : v > first); };
  sets.reset(g.size());
  t.resize(g.size());
  // The nodes not swept (the virtual ones among them) are cleared.
  t.clear(upward ? first : 0, upward ? n : first + 1);
  t.clear(n, g.size());
  // Each swept node's parent was swept after it: going back from the last one, the parent's
  // root is known first. The top of each component (its parent not swept) is its root.
  for(std::uint32_t step = upward ? n - first : first + 1; step < n; ++step) {
    const std::uint32_t v = upward ? n - 1 - step : step;
    const std::uint32_t p = t.parent[v];
    if(!swept(p)) {
      t.parent[v] = no_node;
      sets.set_top(v, v);
    } else {
      sets.parent[v] = sets.find(p);   // one step at most: p points at its root
    }
  }
}

// Sweeps `g` upward (join tree) or downward (split tree). At each node v, the roots of the
// distinct components of its swept neighbours are found; their tops become its children and
// they join v. The visitor is told before (the roots, and `find` for any swept node) and after
// (the root of the joined component). Most nodes meet one component, through one neighbour.
// The tree goes into `t`, whose memory is reused. With `first`, the sweep goes on from
// there after `restart_sweep`.
template <bool upward, class Visitor>
void sweep_merge_tree(const Sweep_graph& g, Sweep_sets& sets, Visitor&& visit, Merge_tree& t,
                      std::uint32_t first = no_node)
{
  const std::uint32_t n = g.input_size();
  if(first == no_node) {
    first = upward ? 0 : n - 1;
    t.reset(g.size(), with_room_for_cut(g.size()));
    sets.reset(g.size());
  }
  auto find = [&sets](std::uint32_t x) { return sets.find(x); };
  const Sweep_graph::Links* links = g.links.data();
  std::vector<std::uint32_t> roots;
  auto meet = [&](std::uint32_t u, std::uint32_t lv) {
    const std::uint32_t lu = u < n ? u : g.virtual_level[u - n];
    if(upward ? lu >= lv : lu <= lv) return;
    const std::uint32_t r = sets.find(u);
    for(std::uint32_t x : roots) if(x == r) return;
    roots.push_back(r);
  };
  // A node with a row (or none below) meets several components (or none); apart from the
  // common case, so that the sweep's loop keeps that one inline.
  auto join_several = [&](std::uint32_t v, std::uint32_t x) {
    roots.clear();
    if(x != no_node) {
      const std::uint32_t row = x & ~Sweep_graph::with_row, lv = g.level(v);
      for(std::uint32_t k = g.row_start[row]; k != g.row_start[row + 1]; ++k) meet(g.row_nodes[k], lv);
    }
    visit.before_union(v, roots.data(), roots.size(), find);
    sets.set_top(v, v);
    std::uint32_t root = v;
    for(std::uint32_t r : roots) {
      const std::uint32_t top = sets.top(r);   // before the union, which may overwrite it
      t.parent[top] = v;
      t.child_xor[v] ^= top;
      root = sets.unite(root, r);
    }
    t.children[v] = std::uint32_t(roots.size());
    sets.set_top(root, v);
    visit.after_union(v, root);
  };
  g.for_each_in_order<upward>(first, [&](std::uint32_t v) {
    const std::uint32_t x = v < n ? (upward ? links[v].below : links[v].above) : Sweep_graph::with_row | g.virtual_row[v - n];
    if(x == no_node || (x & Sweep_graph::with_row)) return join_several(v, x);
    // v joins the component of x
    const std::uint32_t r = sets.find(x), top = sets.top(r);
    visit.before_union(v, &r, 1, find);
    t.parent[top] = v;
    t.child_xor[v] = top;
    t.children[v] = 1;
    sets.parent[v] = r;
    sets.set_top(r, v);
    visit.after_union(v, r);
  });
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
