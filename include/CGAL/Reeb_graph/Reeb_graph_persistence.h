// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Persistence pairs of a Reeb graph and its simplification by persistence (paper, section 4.2).

#ifndef CGAL_REEB_GRAPH_REEB_GRAPH_PERSISTENCE_H
#define CGAL_REEB_GRAPH_REEB_GRAPH_PERSISTENCE_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/Reeb_graph_segmentation.h>
#include <CGAL/Reeb_graph/internal/patch_topology.h>
#include <CGAL/number_utils.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <queue>
#include <sstream>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// The kind of a persistence pair of a Reeb graph.
enum class Reeb_graph_pair_kind
{
  branch_min,   ///< a minimum and the join saddle where its sublevel component dies (elder rule)
  branch_max,   ///< a maximum and the split saddle where its superlevel component dies
  loop,         ///< an essential 1-cycle: the up-fork saddle that opens it and the down-fork saddle that closes it
  essential     ///< the global minimum and the global maximum of one connected component
};

/// \ingroup PkgReebGraphRef
/// Name of a pair kind: "branch_min", "branch_max", "loop" or "essential".
inline const char* to_string(Reeb_graph_pair_kind k)
{
  switch(k) {
    case Reeb_graph_pair_kind::branch_min: return "branch_min";
    case Reeb_graph_pair_kind::branch_max: return "branch_max";
    case Reeb_graph_pair_kind::loop: return "loop";
    default: return "essential";
  }
}

/*!
\ingroup PkgReebGraphRef
One persistence pair of a Reeb graph.

| `kind`       | `birth`                       | `death`                          |
|--------------|-------------------------------|----------------------------------|
| `branch_min` | a minimum                     | the join saddle where it dies    |
| `branch_max` | a maximum                     | the split saddle where it dies   |
| `loop`       | the up-fork saddle (lower end of the cycle) | the down-fork saddle that closes the cycle |
| `essential`  | the lowest node of a component| the highest node of the component|

`persistence` is the absolute difference of the two node values.
*/
template <class ReebGraph>
struct Reeb_graph_persistence_pair
{
  /// the node type of the Reeb graph
  typedef typename boost::graph_traits<ReebGraph>::vertex_descriptor node_descriptor;
  /// the node that creates the feature
  node_descriptor birth;
  /// the node that destroys it
  node_descriptor death;
  /// the kind of the pair
  Reeb_graph_pair_kind kind = Reeb_graph_pair_kind::essential;
  /// the absolute difference of the values of the two nodes
  double persistence = 0;
};

namespace Reeb_graph_internal {

// The strict order of the nodes used everywhere here: (value, vertex_index), then the
// descriptor (only for graphs with repeated vertex indices).
template <class ReebGraph>
std::vector<std::size_t> node_ranks(const ReebGraph& rg)
{
  const std::size_t n = num_vertices(rg);
  std::vector<std::size_t> by_rank(n);
  std::iota(by_rank.begin(), by_rank.end(), std::size_t(0));
  std::sort(by_rank.begin(), by_rank.end(), [&rg](std::size_t a, std::size_t b) {
    if(rg[a].value < rg[b].value) return true;
    if(rg[b].value < rg[a].value) return false;
    if(rg[a].vertex_index != rg[b].vertex_index) return rg[a].vertex_index < rg[b].vertex_index;
    return a < b;
  });
  std::vector<std::size_t> rank(n);
  for(std::size_t i = 0; i < n; ++i) rank[by_rank[i]] = i;
  return rank;
}

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n = 0) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
};

template <class ReebGraph>
double node_value_difference(const ReebGraph& rg, std::size_t lower, std::size_t upper)
{
  return std::abs(CGAL::to_double(rg[upper].value - rg[lower].value));
}

// The neighbours of every node by arc (parallel arcs repeated), split by rank.
struct Rank_adjacency
{
  std::vector<std::vector<std::size_t> > lower, upper;

  template <class ReebGraph>
  Rank_adjacency(const ReebGraph& rg, const std::vector<std::size_t>& rank)
    : lower(num_vertices(rg)), upper(num_vertices(rg))
  {
    for(auto [e, end] = edges(rg); e != end; ++e) {
      std::size_t a = source(*e, rg), b = target(*e, rg);
      if(a == b) continue;
      if(rank[b] < rank[a]) std::swap(a, b);
      upper[a].push_back(b);
      lower[b].push_back(a);
    }
  }
};

} // namespace Reeb_graph_internal

/*!
\ingroup PkgReebGraphRef

computes the persistence pairs of the Reeb graph `rg`, with the node `value`s as function and
ties broken by node `vertex_index` (the strict order used to build the graph):

- `branch_min`: a sweep of the nodes in increasing order with a union-find of the sublevel
  components; at a node whose lower arcs reach several components, every component but the
  oldest (lowest minimum) dies, and its minimum is paired with the node (elder rule);
- `branch_max`: the symmetric sweep in decreasing order pairs maxima with split saddles;
- `loop` (extended persistence of the 1-cycles): a node whose lower arcs reach `c` components
  through `d` arcs closes `d - c` cycles (a down-fork `j`). Each one is paired with an up-fork
  `s`: sweeping down from `j` the subgraph of the nodes with values in `[f(s), f(j))`, `s` is a
  node at which two groups of lower arcs of `j` become connected. This is the highest up-fork
  whose cycle through `j` has `s` as lowest point; a node merging `k + 1` groups gives `k` pairs.
  Each down-fork costs one sweep of the graph: `O(N (N + E))` in total for N nodes, E arcs;
- `essential`: the lowest and the highest node of every connected component.

Only the graph structure and the node values are used: arcs may point either way, node
types are not read. A node appears in as many pairs as it has extra arcs (a monkey saddle in
two). On every graph: number of `loop` pairs = `number_of_loops(rg)`; number of `essential`
pairs = number of components; number of `branch_min` (resp. `branch_max`) pairs = number of
nodes without lower (resp. upper) arcs minus the number of components.

The pairs are sorted by increasing persistence; ties are broken by the vertex indices of the
two nodes (the symbolic perturbation of the node order), then by kind.

\tparam ReebGraph a `Reeb_graph<TriangleMesh, Traits>` (any `boost::adjacency_list` with
        `vecS` vertices, `bidirectionalS`, and a node bundle with `value` and `vertex_index`)
*/
template <class ReebGraph>
std::vector<Reeb_graph_persistence_pair<ReebGraph> > compute_persistence_pairs(const ReebGraph& rg)
{
  typedef Reeb_graph_persistence_pair<ReebGraph> Pair;
  using Reeb_graph_internal::Union_find;
  const std::size_t n = num_vertices(rg);
  std::vector<Pair> pairs;
  if(n == 0) return pairs;
  const std::vector<std::size_t> rank = Reeb_graph_internal::node_ranks(rg);
  std::vector<std::size_t> by_rank(n);
  for(std::size_t v = 0; v < n; ++v) by_rank[rank[v]] = v;
  const Reeb_graph_internal::Rank_adjacency adj(rg, rank);

  auto add_pair = [&](std::size_t birth, std::size_t death, Reeb_graph_pair_kind kind) {
    Pair p;
    p.birth = birth;
    p.death = death;
    p.kind = kind;
    p.persistence = Reeb_graph_internal::node_value_difference(rg, birth, death);
    pairs.push_back(p);
  };

  // One sweep: `neighbours` are the nodes met before (lower arcs for the upward sweep);
  // `older(a, b)` whether birth a is older than birth b. Returns the union-find of the final
  // components, the surviving birth of each root, and the number of cycles closed at each node.
  auto sweep = [&](const std::vector<std::vector<std::size_t> >& neighbours, bool upward,
                   Reeb_graph_pair_kind kind, std::vector<std::size_t>& oldest, Union_find& uf,
                   std::vector<std::size_t>& closed) {
    oldest.assign(n, 0);
    closed.assign(n, 0);
    uf = Union_find(n);
    std::vector<std::size_t> roots;
    for(std::size_t i = 0; i < n; ++i) {
      const std::size_t v = by_rank[upward ? i : n - 1 - i];
      oldest[v] = v;
      roots.clear();
      for(std::size_t w : neighbours[v]) roots.push_back(uf.find(w));
      std::sort(roots.begin(), roots.end());
      roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
      if(roots.empty()) continue;
      // The oldest component survives: lowest birth rank upward, highest downward.
      std::sort(roots.begin(), roots.end(), [&](std::size_t a, std::size_t b) {
        return upward ? rank[oldest[a]] < rank[oldest[b]] : rank[oldest[a]] > rank[oldest[b]];
      });
      for(std::size_t k = 1; k < roots.size(); ++k) add_pair(oldest[roots[k]], v, kind);
      closed[v] = neighbours[v].size() - roots.size();
      const std::size_t survivor = oldest[roots[0]];
      for(std::size_t r : roots) uf.parent[r] = v;
      oldest[v] = survivor;
    }
  };

  std::vector<std::size_t> oldest_up, oldest_down, closed_up, closed_down;
  Union_find uf_up, uf_down;
  sweep(adj.lower, true, Reeb_graph_pair_kind::branch_min, oldest_up, uf_up, closed_up);
  sweep(adj.upper, false, Reeb_graph_pair_kind::branch_max, oldest_down, uf_down, closed_down);

  // Essential pairs: one per component (both sweeps end with the same components).
  std::vector<bool> seen(n, false);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t r = uf_up.find(by_rank[i]);
    if(seen[r]) continue;
    seen[r] = true;
    add_pair(oldest_up[r], oldest_down[uf_down.find(by_rank[i])], Reeb_graph_pair_kind::essential);
  }

  // Loop pairs: for each down-fork j, sweep down from j through the nodes below it. Every
  // lower arc of j is a token; a node at which two components holding tokens meet is an
  // up-fork paired with j.
  std::vector<std::size_t> parent(n), stamp(n, std::size_t(-1));
  std::vector<char> has_token(n, 0);
  auto find = [&parent](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(std::size_t j = 0; j < n; ++j) {
    if(closed_up[j] == 0) continue;
    std::size_t found = 0;
    for(std::size_t i = rank[j]; i-- > 0 && found < closed_up[j];) {
      const std::size_t u = by_rank[i];
      stamp[u] = j;
      parent[u] = u;
      has_token[u] = 0;
      for(std::size_t w : adj.upper[u]) {
        if(w == j) {
          const std::size_t ru = find(u);
          if(has_token[ru]) { add_pair(u, j, Reeb_graph_pair_kind::loop); ++found; }
          has_token[ru] = 1;
        } else if(stamp[w] == j && rank[w] < rank[j]) {
          const std::size_t ru = find(u), rw = find(w);
          if(ru == rw) continue;
          if(has_token[ru] && has_token[rw]) { add_pair(u, j, Reeb_graph_pair_kind::loop); ++found; }
          parent[rw] = ru;
          has_token[ru] = has_token[ru] || has_token[rw];
        }
      }
    }
    CGAL_assertion(found == closed_up[j]);
  }

  std::sort(pairs.begin(), pairs.end(), [&](const Pair& a, const Pair& b) {
    if(a.persistence != b.persistence) return a.persistence < b.persistence;
    const auto key = [&](const Pair& p) {
      std::size_t lo = p.birth, hi = p.death;
      if(rank[hi] < rank[lo]) std::swap(lo, hi);
      return std::make_tuple(static_cast<long long>(rg[hi].vertex_index) - static_cast<long long>(rg[lo].vertex_index),
                             rank[lo], rank[hi], int(p.kind));
    };
    return key(a) < key(b);
  });
  return pairs;
}

/// \ingroup PkgReebGraphRef
/// The difference between the largest and the smallest node value of `rg` (0 if it is empty),
/// to give a simplification threshold as a fraction of the range:
/// `simplify_reeb_graph(rg, 0.05 * value_range(rg))`.
template <class ReebGraph>
double value_range(const ReebGraph& rg)
{
  const std::size_t n = num_vertices(rg);
  if(n == 0) return 0;
  std::size_t lo = 0, hi = 0;
  for(std::size_t v = 1; v < n; ++v) {
    if(rg[v].value < rg[lo].value) lo = v;
    if(rg[hi].value < rg[v].value) hi = v;
  }
  return CGAL::to_double(rg[hi].value - rg[lo].value);
}

namespace Reeb_graph_internal {

struct No_segmentation {};

// Simplification on a private copy of the graph: nodes keep their index, arcs are kept in
// a list with the original arcs (and so patches) they are made of.
template <class ReebGraph, class Segmentation>
class Persistence_simplifier
{
  typedef typename boost::graph_traits<ReebGraph>::edge_descriptor edge_descriptor;
  typedef typename std::remove_reference<decltype(std::declval<ReebGraph&>()[std::declval<edge_descriptor>()])>::type Arc_bundle;

  enum Kind { branch_min = 0, branch_max = 1, loop = 2 };
  static constexpr bool has_segmentation = !std::is_same<Segmentation, No_segmentation>::value;

  struct Work_arc
  {
    std::size_t lo, hi;
    Arc_bundle bundle;                     // patch is the smallest original patch of the group
    std::vector<std::size_t> members;      // original arcs
    bool alive = true;
  };

  struct Candidate
  {
    double persistence;
    long long index_difference;
    std::size_t lo_index, hi_index;
    int kind;
    std::size_t lo, hi;
    auto key() const { return std::make_tuple(persistence, index_difference, lo_index, hi_index, kind, lo, hi); }
    bool operator>(const Candidate& o) const { return key() > o.key(); }
  };

public:
  Persistence_simplifier(ReebGraph& rg, Segmentation* seg) : rg_(rg), seg_(seg) {}

  std::size_t run(double epsilon, std::vector<std::size_t>* new_patch_of_old)
  {
    const std::size_t n = num_vertices(rg_);
    rank_ = node_ranks(rg_);
    in_.assign(n, {});
    out_.assign(n, {});
    alive_.assign(n, true);
    for(auto [e, end] = edges(rg_); e != end; ++e) {
      Work_arc a;
      a.lo = source(*e, rg_);
      a.hi = target(*e, rg_);
      a.bundle = rg_[*e];
      if(rank_[a.hi] < rank_[a.lo]) {
        std::swap(a.lo, a.hi);
        std::reverse(a.bundle.embedding.begin(), a.bundle.embedding.end());
      }
      a.members.push_back(arcs_.size());
      out_[a.lo].push_back(arcs_.size());
      in_[a.hi].push_back(arcs_.size());
      original_patch_.push_back(rg_[*e].patch);
      arcs_.push_back(std::move(a));
    }
    arc_of_member_.resize(arcs_.size());
    std::iota(arc_of_member_.begin(), arc_of_member_.end(), std::size_t(0));
    const bool need_patches = seg_ != nullptr || new_patch_of_old != nullptr;
    if(need_patches) index_patches();
    if constexpr(has_segmentation) if(seg_ != nullptr) check_segmentation();

    std::size_t removed = 0;
    if(epsilon > 0) {
      for(std::size_t v = 0; v < n; ++v) push_candidates(v);
      while(!queue_.empty()) {
        const Candidate c = queue_.top();
        queue_.pop();
        if(!(c.persistence < epsilon)) break;
        if(!valid(c)) continue;
        touched_.clear();
        apply(c);
        ++removed;
        std::vector<std::size_t> around = touched_;
        for(std::size_t v : touched_) {
          if(!alive_[v]) continue;
          for(std::size_t a : in_[v]) around.push_back(arcs_[a].lo);
          for(std::size_t a : out_[v]) around.push_back(arcs_[a].hi);
        }
        std::sort(around.begin(), around.end());
        around.erase(std::unique(around.begin(), around.end()), around.end());
        for(std::size_t v : around) push_candidates(v);
      }
    }
    if(removed == 0) {
      if(new_patch_of_old != nullptr) {
        new_patch_of_old->assign(patch_to_arc_.size(), no_reeb_arc);
        for(std::size_t p = 0; p < patch_to_arc_.size(); ++p)
          if(patch_to_arc_[p] != no_reeb_arc) (*new_patch_of_old)[p] = p;
      }
      return 0;
    }
    rebuild(new_patch_of_old);
    return removed;
  }

private:
  // ---- candidates

  bool is_saddle(std::size_t v) const { return rg_[v].type == Critical_point_type::saddle; }
  bool is_min_leaf(std::size_t v) const
  { return alive_[v] && rg_[v].type == Critical_point_type::minimum && in_[v].empty() && out_[v].size() == 1; }
  bool is_max_leaf(std::size_t v) const
  { return alive_[v] && rg_[v].type == Critical_point_type::maximum && out_[v].empty() && in_[v].size() == 1; }

  void push(int kind, std::size_t lo, std::size_t hi)
  {
    Candidate c;
    c.persistence = node_value_difference(rg_, lo, hi);
    c.lo_index = rg_[lo].vertex_index;
    c.hi_index = rg_[hi].vertex_index;
    c.index_difference = (long long)(c.hi_index) - (long long)(c.lo_index);
    c.kind = kind;
    c.lo = lo;
    c.hi = hi;
    queue_.push(c);
  }

  void push_candidates(std::size_t v)
  {
    if(!alive_[v]) return;
    if(is_min_leaf(v)) {
      const std::size_t s = arcs_[out_[v][0]].hi;
      if(is_saddle(s) && in_[s].size() >= 2) push(branch_min, v, s);
    }
    if(is_max_leaf(v)) {
      const std::size_t s = arcs_[in_[v][0]].lo;
      if(is_saddle(s) && out_[s].size() >= 2) push(branch_max, s, v);
    }
    if(!is_saddle(v)) return;
    if(in_[v].size() >= 2)
      for(std::size_t a : in_[v])
        if(is_min_leaf(arcs_[a].lo)) push(branch_min, arcs_[a].lo, v);
    if(out_[v].size() >= 2)
      for(std::size_t a : out_[v])
        if(is_max_leaf(arcs_[a].hi)) push(branch_max, v, arcs_[a].hi);
    // Parallel arcs from v up to another saddle, or down to v from another saddle.
    std::vector<std::size_t> ends;
    for(std::size_t a : out_[v]) ends.push_back(arcs_[a].hi);
    for(std::size_t w : repeated(ends)) if(is_saddle(w)) push(loop, v, w);
    ends.clear();
    for(std::size_t a : in_[v]) ends.push_back(arcs_[a].lo);
    for(std::size_t w : repeated(ends)) if(is_saddle(w)) push(loop, w, v);
  }

  static std::vector<std::size_t> repeated(std::vector<std::size_t>& ends)
  {
    std::sort(ends.begin(), ends.end());
    std::vector<std::size_t> out;
    for(std::size_t i = 1; i < ends.size(); ++i)
      if(ends[i] == ends[i - 1] && (out.empty() || out.back() != ends[i])) out.push_back(ends[i]);
    return out;
  }

  bool valid(const Candidate& c) const
  {
    if(!alive_[c.lo] || !alive_[c.hi]) return false;
    switch(c.kind) {
      case branch_min:
        return is_min_leaf(c.lo) && arcs_[out_[c.lo][0]].hi == c.hi && is_saddle(c.hi) && in_[c.hi].size() >= 2;
      case branch_max:
        return is_max_leaf(c.hi) && arcs_[in_[c.hi][0]].lo == c.lo && is_saddle(c.lo) && out_[c.lo].size() >= 2;
      default:
        return is_saddle(c.lo) && is_saddle(c.hi) && parallel_arcs(c.lo, c.hi).size() >= 2;
    }
  }

  // The arcs from lo up to hi, by smallest patch (the order does not depend on the arc order).
  std::vector<std::size_t> parallel_arcs(std::size_t lo, std::size_t hi) const
  {
    std::vector<std::size_t> out;
    for(std::size_t a : out_[lo]) if(arcs_[a].hi == hi) out.push_back(a);
    std::sort(out.begin(), out.end(), [this](std::size_t a, std::size_t b) { return arc_key(a) < arc_key(b); });
    return out;
  }

  // A key of an arc that depends on the graph, not on the order of its arcs.
  std::tuple<std::size_t, std::size_t, std::size_t, std::size_t> arc_key(std::size_t a) const
  {
    return std::make_tuple(rank_[arcs_[a].lo], rank_[arcs_[a].hi], smallest_patch(a), a);
  }

  std::size_t smallest_patch(std::size_t a) const
  {
    std::size_t p = no_reeb_arc;
    for(std::size_t m : arcs_[a].members) p = (std::min)(p, original_patch_[m]);
    return p;
  }

  // ---- operations

  void apply(const Candidate& c)
  {
    if(c.kind == branch_min) {
      const std::size_t leaf = out_[c.lo][0];
      remove_leaf(leaf, c.lo, c.hi, absorber(leaf, c.hi, true));
      contract_if_regular(c.hi);
    } else if(c.kind == branch_max) {
      const std::size_t leaf = in_[c.hi][0];
      remove_leaf(leaf, c.hi, c.lo, absorber(leaf, c.lo, false));
      contract_if_regular(c.lo);
    } else {
      const std::vector<std::size_t> arcs = parallel_arcs(c.lo, c.hi);
      merge_members(arcs[0], arcs[1]);
      unlink(arcs[1]);
      touched_.push_back(c.lo);
      touched_.push_back(c.hi);
      contract_if_regular(c.lo);
      contract_if_regular(c.hi);
    }
  }

  // The arc on the other side of saddle s that receives the patch of the leaf arc: across a
  // critical loop of s from the leaf's patch when the segmentation tells, else the first arc
  // in the arc order.
  std::size_t absorber(std::size_t leaf, std::size_t s, bool leaf_below) const
  {
    std::vector<std::size_t> side = leaf_below ? out_[s] : in_[s];
    if(side.empty()) {   // not a proper saddle: stay on the leaf's side
      side = leaf_below ? in_[s] : out_[s];
      side.erase(std::find(side.begin(), side.end(), leaf));
      if(side.empty()) return leaf;
    }
    if constexpr(has_segmentation) if(seg_ != nullptr) {
      auto it = loops_of_saddle_.find(rg_[s].vertex_index);
      if(it != loops_of_saddle_.end())
        for(std::size_t l : it->second) {
          const auto& loop = seg_->loops[l];
          const std::size_t mine = leaf_below ? loop.patch_below : loop.patch_above;
          const std::size_t other = leaf_below ? loop.patch_above : loop.patch_below;
          if(mine >= patch_to_arc_.size() || other >= patch_to_arc_.size()) continue;
          if(arc_of_member_[patch_to_arc_[mine]] != leaf) continue;
          const std::size_t target = arc_of_member_[patch_to_arc_[other]];
          if(std::find(side.begin(), side.end(), target) != side.end()) return target;
        }
    }
    return *std::min_element(side.begin(), side.end(),
                             [this](std::size_t a, std::size_t b) { return arc_key(a) < arc_key(b); });
  }

  void remove_leaf(std::size_t leaf, std::size_t extremum, std::size_t saddle, std::size_t target)
  {
    merge_members(target, leaf);
    unlink(leaf);
    alive_[extremum] = false;
    touched_.push_back(saddle);
  }

  // Moves the members of arc b into arc a (b's embedding is dropped).
  void merge_members(std::size_t a, std::size_t b)
  {
    for(std::size_t m : arcs_[b].members) { arcs_[a].members.push_back(m); arc_of_member_[m] = a; }
    arcs_[b].members.clear();
  }

  void unlink(std::size_t a)
  {
    auto drop = [a](std::vector<std::size_t>& v) { v.erase(std::find(v.begin(), v.end(), a)); };
    drop(out_[arcs_[a].lo]);
    drop(in_[arcs_[a].hi]);
    arcs_[a].alive = false;
  }

  // A saddle left with one arc below and one above: its two arcs become one.
  void contract_if_regular(std::size_t x)
  {
    if(!alive_[x] || !is_saddle(x) || in_[x].size() != 1 || out_[x].size() != 1) return;
    const std::size_t a = in_[x][0], b = out_[x][0];
    const std::size_t w = arcs_[b].hi;
    auto& emb = arcs_[a].bundle.embedding;
    const auto& tail = arcs_[b].bundle.embedding;
    if(!emb.empty() && !tail.empty()) emb.insert(emb.end(), tail.begin() + 1, tail.end());
    else if(emb.empty()) emb = tail;
    merge_members(a, b);
    unlink(b);
    out_[x].clear();
    in_[x].clear();
    alive_[x] = false;
    arcs_[a].hi = w;
    in_[w].push_back(a);
    touched_.push_back(arcs_[a].lo);
    touched_.push_back(w);
  }

  // ---- patches and segmentation

  void index_patches()
  {
    std::size_t largest = 0;
    for(std::size_t p : original_patch_) largest = (std::max)(largest, p);
    if(!original_patch_.empty() && largest >= arcs_.size())
      throw Reeb_graph_error("simplify_reeb_graph: arc patch ids are not in [0, num_edges(rg))");
    patch_to_arc_.assign(arcs_.size(), no_reeb_arc);
    for(std::size_t a = 0; a < arcs_.size(); ++a) {
      if(patch_to_arc_[original_patch_[a]] != no_reeb_arc)
        throw Reeb_graph_error("simplify_reeb_graph: two arcs have the same patch id");
      patch_to_arc_[original_patch_[a]] = a;
    }
  }

  void check_segmentation()
  {
    if(seg_->face_patch.size() != num_faces(seg_->mesh))
      throw Reeb_graph_error("simplify_reeb_graph: the segmentation does not have one patch per face");
    for(std::size_t p : seg_->face_patch)
      if(p >= arcs_.size())
        throw Reeb_graph_error("simplify_reeb_graph: the segmentation does not belong to this graph (patch id out of range)");
    for(std::size_t l = 0; l < seg_->loops.size(); ++l) loops_of_saddle_[seg_->loops[l].saddle].push_back(l);
  }

  void rebuild(std::vector<std::size_t>* new_patch_of_old)
  {
    const std::size_t n = num_vertices(rg_);
    ReebGraph out;
    std::vector<std::size_t> new_node(n, no_reeb_arc);
    for(std::size_t v = 0; v < n; ++v)
      if(alive_[v]) new_node[v] = add_vertex(rg_[v], out);
    std::vector<std::size_t> kept;
    for(std::size_t a = 0; a < arcs_.size(); ++a)
      if(arcs_[a].alive) kept.push_back(a);
    std::sort(kept.begin(), kept.end(), [&](std::size_t a, std::size_t b) {
      return std::make_tuple(new_node[arcs_[a].lo], new_node[arcs_[a].hi], smallest_patch(a))
           < std::make_tuple(new_node[arcs_[b].lo], new_node[arcs_[b].hi], smallest_patch(b));
    });
    std::vector<std::size_t> new_patch(arcs_.size(), no_reeb_arc);   // by original arc
    for(std::size_t i = 0; i < kept.size(); ++i) {
      Work_arc& a = arcs_[kept[i]];
      a.bundle.patch = i;
      add_edge(new_node[a.lo], new_node[a.hi], a.bundle, out);
      for(std::size_t m : a.members) new_patch[m] = i;
    }
    rg_ = std::move(out);
    if(!patch_to_arc_.empty() || seg_ != nullptr) {
      std::vector<std::size_t> by_old(patch_to_arc_.size(), no_reeb_arc);
      for(std::size_t p = 0; p < patch_to_arc_.size(); ++p)
        if(patch_to_arc_[p] != no_reeb_arc) by_old[p] = new_patch[patch_to_arc_[p]];
      if constexpr(has_segmentation) if(seg_ != nullptr) {
        std::vector<std::pair<std::size_t, std::size_t> > ends;   // vertex indices of the arc ends, by new patch
        for(std::size_t a : kept) ends.push_back({rg_[new_node[arcs_[a].lo]].vertex_index, rg_[new_node[arcs_[a].hi]].vertex_index});
        update_segmentation(by_old, ends);
      }
      if(new_patch_of_old != nullptr) *new_patch_of_old = std::move(by_old);
    }
  }

  void update_segmentation(const std::vector<std::size_t>& by_old,
                           const std::vector<std::pair<std::size_t, std::size_t> >& ends)
  {
    const std::size_t patches = ends.size();
    typedef typename Segmentation::Mesh Mesh;
    for(std::size_t& p : seg_->face_patch) p = by_old[p];
    for(auto& l : seg_->loops) {
      if(l.patch_below < by_old.size()) l.patch_below = by_old[l.patch_below];
      if(l.patch_above < by_old.size()) l.patch_above = by_old[l.patch_above];
    }
    const auto contour = seg_->mesh.template property_map<typename Mesh::Edge_index, bool>("e:contour");
    const std::vector<std::size_t>& label = seg_->face_patch;
    const auto topology = compute_region_topology(
        seg_->mesh, patches, [&label](typename Mesh::Face_index f) { return label[std::size_t(f)]; },
        [&contour](typename Mesh::Edge_index e) { return contour.second ? bool(contour.first[e]) : true; });
    seg_->patches = std::vector<typename Segmentation::Patch>(topology.begin(), topology.end());
    // The loops at the ends of each arc: the loops of its lower (upper) node that still
    // separate it from another patch. (A leaf patch merged across a saddle of multiplicity 2
    // or more can bring a loop of the lower node whose lower side is in the patch.)
    for(std::size_t c = 0; c < seg_->loops.size(); ++c) {
      const auto& l = seg_->loops[c];
      if(l.patch_below == l.patch_above || l.patch_below >= patches || l.patch_above >= patches) continue;
      for(std::size_t p : {l.patch_below, l.patch_above}) {
        if(l.saddle == ends[p].first) seg_->patches[p].lower_loops.push_back(c);
        else if(l.saddle == ends[p].second) seg_->patches[p].upper_loops.push_back(c);
      }
    }
  }

  ReebGraph& rg_;
  Segmentation* seg_;
  std::vector<std::size_t> rank_;
  std::vector<std::vector<std::size_t> > in_, out_;   // arcs from below / to above
  std::vector<bool> alive_;
  std::vector<Work_arc> arcs_;
  std::vector<std::size_t> original_patch_;            // by original arc
  std::vector<std::size_t> patch_to_arc_;              // original arc of each original patch id
  std::vector<std::size_t> arc_of_member_;             // current arc of each original arc
  std::unordered_map<std::size_t, std::vector<std::size_t> > loops_of_saddle_;
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate> > queue_;
  std::vector<std::size_t> touched_;
};

} // namespace Reeb_graph_internal

/*!
\ingroup PkgReebGraphRef

simplifies the Reeb graph `rg` by persistence: removes, in increasing order of persistence,
the features whose persistence is smaller than `epsilon` (strictly), and keeps the
segmentation `seg`, if given, consistent with the graph. At each step, among the features
that are currently removable, the one with the smallest persistence goes first:

- a *branch*: a leaf arc from a minimum up to a saddle that has another arc below (or from a
  saddle with another arc above up to a maximum); persistence = value difference of its two
  nodes. The extremum and its arc are removed, and the arc's patch joins the patch across the
  saddle's critical loop (from the segmentation; without it, the first arc on the other side);
- a *loop*: two parallel arcs between two saddles; persistence = value difference of the two
  saddles. The two arcs become one arc whose patch is the union of theirs (`number_of_loops`
  decreases by one).

After each removal, a saddle left with one arc below and one above is contracted: its two
arcs become one (embeddings concatenated, patches merged). Removing a feature can make
others removable (a loop whose paths lose their side branches becomes two parallel arcs), so
the order is by persistence among the removable features, ties broken by the vertex indices
of the two nodes, deterministically: the result depends on the graph, the node values and
vertex indices only, not on the order of nodes and arcs in `rg`.

Not removed: a branch whose saddle has no other arc on its side (e.g. a minimum below a split
saddle: it becomes a leaf of a join once the split's other branch is gone), and a loop whose
two paths from its lower to its upper saddle are not single arcs once the smaller features are
gone (e.g. a path through a saddle that carries a branch of persistence at least `epsilon`, or
two loops sharing a path): such features stay. The components' essential pairs (global minimum
and maximum) are never removed. A merged loop whose saddles remain nodes leaves a patch pinched
at these saddles; its `genus` and boundary counts are those of the region with the saddle
vertices split, not meaningful for such a patch.

Afterwards, the nodes kept are in their previous relative order with unchanged bundles, and the
arcs are sorted by (lower node, upper node, smallest previous patch id) with `patch` renumbered to
`[0, num_edges(rg))`. There is no node with one arc in and one out; minima have one arc out,
maxima one arc in, saddles at least one of each and three in all (if that held before);
`number_of_loops(rg)` has decreased by the number of removed loops. `epsilon <= 0` changes
nothing.

With `seg`: `seg->face_patch` is relabelled, `seg->patches` recomputed
(`compute_region_topology` on `seg->mesh`, whose `"e:contour"` edges still mark every critical
loop, also those now inside a patch: only boundaries between different patches count), and the
`patch_below`/`patch_above` of `seg->loops` remapped (a loop of a removed or contracted saddle
has the same patch on both sides and is in no patch's `lower_loops`/`upper_loops`).

\param new_patch_of_old if not null, receives for each previous patch id its new patch id (to
       update the output of the `vertex_arc_map` parameter of `compute_reeb_graph()`; the input
       vertices of removed nodes now lie in the patch of the arc their node was merged into).
\returns the number of removed features (branches and loops; contractions are not counted).
\throws Reeb_graph_error if `seg` or `new_patch_of_old` is given and the arc patch ids are not
        a permutation of `[0, num_edges(rg))`, or `seg` does not match `rg`.
*/
template <class ReebGraph, class Point_3>
std::size_t simplify_reeb_graph(ReebGraph& rg, double epsilon, Reeb_graph_segmentation<Point_3>* seg,
                                std::vector<std::size_t>* new_patch_of_old = nullptr)
{
  return Reeb_graph_internal::Persistence_simplifier<ReebGraph, Reeb_graph_segmentation<Point_3> >(rg, seg)
      .run(epsilon, new_patch_of_old);
}

/// \ingroup PkgReebGraphRef
/// `simplify_reeb_graph()` without a segmentation.
template <class ReebGraph>
std::size_t simplify_reeb_graph(ReebGraph& rg, double epsilon, std::nullptr_t = nullptr,
                                std::vector<std::size_t>* new_patch_of_old = nullptr)
{
  return Reeb_graph_internal::Persistence_simplifier<ReebGraph, Reeb_graph_internal::No_segmentation>(rg, nullptr)
      .run(epsilon, new_patch_of_old);
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_REEB_GRAPH_PERSISTENCE_H
