// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scalar functions for Reeb graphs: removal of the extrema of low persistence before the graph
// is computed (the paper's pruning of clustered saddles before their processing, section 4.2).

#ifndef CGAL_REEB_GRAPH_FUNCTION_SIMPLIFICATION_H
#define CGAL_REEB_GRAPH_FUNCTION_SIMPLIFICATION_H

#include <CGAL/Reeb_graph/height_function.h>
#include <CGAL/Reeb_graph/internal/sort_in_vertex_order.h>
#include <CGAL/Reeb_graph_traits.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// What `simplify_scalar_function()` removed.
struct Scalar_function_simplification
{
  std::size_t minima_removed = 0;   ///< minima whose persistence is below the threshold
  std::size_t maxima_removed = 0;   ///< maxima whose persistence is below the threshold
  std::size_t passes = 0;           ///< flooding passes (0 when nothing was removed)
};

namespace Reeb_graph_functions_internal {

// The work is done on the vertices renumbered by rank in the order of f: a sweep is then a
// loop over the numbers, and the neighbours of a vertex have nearby numbers, which keeps the
// sweeps in cache (by vertex index, a sweep in the order of f jumps across the whole mesh).
// `id[r]` is the vertex index of rank r; `f[r]` its current value.
template <class Less>
struct Sweep_order
{
  const std::vector<double>& f;
  const std::vector<std::uint32_t>& id;
  Less less;
  bool upward;
  bool operator()(std::size_t a, std::size_t b) const
  { return upward ? less(f[a], id[a], f[b], id[b]) : less(f[b], id[b], f[a], id[a]); }
};

using Reeb_graph_internal::sort_indices_by_value;

// The extrema (of rank-numbered vertices, swept upward for minima, downward for maxima) whose
// persistence (elder rule: of two merging components, the one of the younger extremum dies)
// reaches `threshold`; the oldest extremum of each connected component lives forever. The
// root of each union-find tree is its oldest extremum, the first of its vertices in the sweep.
// Returns the number of extrema left out.
template <bool upward>
std::size_t persistent_extrema(const Vertex_adjacency& adj, const std::vector<double>& f, double threshold,
                               std::vector<char>& keep)
{
  const std::uint32_t n = std::uint32_t(adj.size());
  std::vector<std::uint32_t> parent(n);
  auto find = [&parent](std::uint32_t i) {
    while(parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  auto older = [](std::uint32_t a, std::uint32_t b) { return upward ? a < b : a > b; };
  std::vector<std::uint32_t> swept;
  keep.assign(n, 0);
  std::size_t removed = 0;
  for(std::uint32_t step = 0; step < n; ++step) {
    const std::uint32_t v = upward ? step : n - 1 - step;
    const std::uint32_t first = adj.offset[v], degree = adj.offset[v + 1] - first;
    if(swept.size() < degree) swept.resize(degree);
    // The swept neighbours first, without a branch: for noisy values, whether a neighbour was
    // swept is a coin toss, which the branch predictor would miss half the time.
    std::uint32_t m = 0;
    for(std::uint32_t k = 0; k < degree; ++k) {
      const std::uint32_t u = adj.neighbour[first + k];
      swept[m] = u;
      m += older(u, v);   // not swept yet (or v itself): overwritten
    }
    std::uint32_t root = v;   // while v meets no swept neighbour, it is an extremum
    for(std::uint32_t k = 0; k < m; ++k) {
      const std::uint32_t a = find(swept[k]);
      if(root == v) { root = a; continue; }
      if(a == root) continue;
      const std::uint32_t elder = older(a, root) ? a : root, younger = elder == a ? root : a;
      if(std::abs(f[v] - f[younger]) < threshold) { keep[younger] = 0; ++removed; }
      parent[younger] = elder;
      root = elder;
    }
    parent[v] = root;
    if(root == v) keep[v] = 1;
  }
  return removed;
}

// One flooding pass from the kept extrema in the sweep order: every other vertex is reached
// from one visited before it, so it is no extremum of this kind. Values are changed only where
// a vertex comes before the last visited one: it then gets the next double after it.
// `sweep` lists the vertices in the order `before` of the current values; `visited` receives
// the order of the visits, which is that of the new values. The sweep visits the vertices in
// its order when they are reached; only those reached after the sweep has passed them (the
// removed basins) wait in a priority queue, so that the visits are in the order of a full
// priority flood at the cost of a scan. `position` is the inverse of `sweep`.
// Returns whether the extrema of the new values are exactly the kept ones: a vertex none of
// whose neighbours was visited before it is an extremum of this pass's kind (`keep`), one all of
// whose neighbours were is an extremum of the other kind (`keep_other`).
template <class Order>
bool flood(const Vertex_adjacency& adj, const std::vector<char>& keep, const std::vector<char>& keep_other,
           std::vector<double>& g, const Order& before, const std::vector<std::uint32_t>& sweep,
           const std::vector<std::uint32_t>& position, std::vector<std::uint32_t>& visited)
{
  const std::size_t n = adj.size();
  // A reached vertex keeps its value until it is visited: the queue holds it with its value,
  // so that its comparisons read no other array.
  struct Waiting { double value; std::uint32_t id, vertex; };
  auto later = [&before](const Waiting& a, const Waiting& b) {
    return before.upward ? before.less(b.value, b.id, a.value, a.id) : before.less(a.value, a.id, b.value, b.id);
  };
  std::priority_queue<Waiting, std::vector<Waiting>, decltype(later)> passed(later);
  enum : char { unreached = 0, reached = 1, done = 2 };
  std::vector<char> state(keep);   // the kept extrema are reached from the start
  const double towards = before.upward ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  visited.clear();
  bool only_kept = true;
  std::size_t i = 0;
  auto visit = [&](std::uint32_t v) {
    if(!visited.empty() && !before(visited.back(), v)) g[v] = std::nextafter(g[visited.back()], towards);
    visited.push_back(v);
    state[v] = done;
    std::size_t done_before = 0;
    for(std::size_t k = adj.offset[v]; k < adj.offset[v + 1]; ++k) {
      const std::uint32_t u = adj.neighbour[k];
      done_before += state[u] == done;
      if(state[u] == unreached) {
        state[u] = reached;
        if(position[u] < i) passed.push({g[u], before.id[u], u});
      }
    }
    const bool first = done_before == 0, last = done_before == adj.offset[v + 1] - adj.offset[v];
    only_kept = only_kept && first == bool(keep[v]) && last == bool(keep_other[v]);
  };
  while(true) {
    if(!passed.empty()) { const std::uint32_t v = passed.top().vertex; passed.pop(); visit(v); continue; }
    while(i < n && state[sweep[i]] == unreached) ++i;
    if(i == n) break;
    visit(sweep[i]);
    ++i;
  }
  CGAL_assertion(visited.size() == n);
  return only_kept;
}

} // namespace Reeb_graph_functions_internal

/*!
\ingroup PkgReebGraphRef

\brief fills `simplified` with a function close to `f` whose minima and maxima are those of
`f` of persistence at least `persistence_threshold`: the paper's pruning of clustered saddles
before contouring (section 4.2), so that only the saddles of the remaining features are
contoured.

The persistence of a minimum is the difference between its value and the value at which its
component of the sublevel sets merges into that of an older (lower) minimum; the lowest minimum
of each connected component is kept; likewise for maxima and superlevel sets. The other extrema
are removed by flooding (Tierny and Pascucci, 2012): a sweep from the kept minima raises the
values of each removed basin just above the level where the sweep enters it, a sweep from the
kept maxima lowers the removed peaks, and the two alternate until only the kept extrema are
left. Values outside the removed basins and peaks are unchanged; changed values exceed the
original range by a few units in the last place at most. The saddles that paired with the
removed extrema disappear with them; the saddles of loops are paired with no extremum and stay,
though a loop can still be lost where the flooding leaves a multiple saddle (the benchmark shows
one such case: 7 of the 8 handles of a genus-8 mesh).
The order of the vertices is that of the Reeb graph (`Traits::Less_in_vertex_order`), so ties
in `f` are broken by vertex index here too; with other traits, that order must be by value
first (it may break ties in any way).

`compute_reeb_graph()` on `simplified` costs what the remaining saddles cost, which makes
noisy functions cheap; simplifying the graph afterwards (`simplify_reeb_graph()`) gives a
graph of the same shape but pays for contouring every saddle first.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexScalarMap a model of `ReadablePropertyMap` from the vertices to a number type
        convertible to `double`
\tparam VertexValueMap a model of `WritablePropertyMap` from the vertices to `double`; it may
        be the same map as `f`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh
\param f the function to simplify
\param simplified the property map that receives the simplified function
\param persistence_threshold extrema of persistence below it are removed; 0 keeps them all
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
    \cgalParamExtra{it breaks ties in `f`, as in `compute_reeb_graph()`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a model of `ReebGraphTraits`, for its vertex order}
    \cgalParamDefault{`Default_reeb_graph_traits<TriangleMesh>::%type()`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the number of minima and maxima removed and of flooding passes
\throws Reeb_graph_error if the mesh is empty, `f` is not finite at a vertex, the threshold
        is negative or not finite, or the vertex order of the traits does not order by value
*/
template <class TriangleMesh, class VertexScalarMap, class VertexValueMap,
          class NamedParameters = parameters::Default_named_parameters>
Scalar_function_simplification
simplify_scalar_function(const TriangleMesh& tm, VertexScalarMap f, VertexValueMap simplified,
                         double persistence_threshold, const NamedParameters& np = parameters::default_values())
{
  namespace RF = Reeb_graph_functions_internal;
  typedef typename internal_np::Lookup_named_param_def<internal_np::geom_traits_t, NamedParameters,
                                                       typename Default_reeb_graph_traits<TriangleMesh>::type>::type Traits;
  const char* fn = "simplify_scalar_function";
  if(!(persistence_threshold >= 0) || !std::isfinite(persistence_threshold))
    RF::fail(fn, "the persistence threshold must be a finite non-negative number");
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto by_index = RF::vertices_by_index(tm, vim, fn);
  const std::size_t n = by_index.size();
  std::vector<double> g(n);
  for(std::size_t i = 0; i < n; ++i) {
    g[i] = CGAL::to_double(get(f, by_index[i]));
    if(!std::isfinite(g[i])) {
      std::ostringstream os;
      os << "the scalar function is not finite at vertex " << i;
      RF::fail(fn, os.str());
    }
  }
  const Traits traits = parameters::choose_parameter<Traits>(parameters::get_parameter(np, internal_np::geom_traits));
  const auto less = traits.less_in_vertex_order_object();
  std::vector<std::uint32_t> id;   // by rank
  if(!RF::sort_indices_by_value(g, less, id)) RF::fail(fn, "the vertex order of the traits does not order the vertices by value");
  std::vector<std::uint32_t> rank(n);
  std::vector<double> h(n);          // the values by rank
  for(std::size_t r = 0; r < n; ++r) {
    h[r] = g[id[r]];
    rank[id[r]] = std::uint32_t(r);
  }
  std::vector<double>().swap(g);   // frees it (`g = {}` would keep its capacity)
  const RF::Vertex_adjacency adj =
      Reeb_graph_internal::numbered_vertex_adjacency(tm, [&](auto v) { return rank[static_cast<std::size_t>(get(vim, v))]; }, n);
  std::vector<std::uint32_t>().swap(rank);
  const RF::Sweep_order<decltype(less)> up{h, id, less, true}, down{h, id, less, false};
  Scalar_function_simplification result;
  std::vector<char> keep_min, keep_max;
  result.minima_removed = RF::persistent_extrema<true>(adj, h, persistence_threshold, keep_min);
  result.maxima_removed = RF::persistent_extrema<false>(adj, h, persistence_threshold, keep_max);
  // Each pass leaves only the kept extrema of its kind but may create extrema of the other
  // kind (a flooded basin's last vertex can become a peak): the kinds alternate until a pass
  // finds both right. The visits of a pass are in the order of the new values: reversed, they
  // are the sweep of the next pass.
  const std::size_t max_passes = 100;
  if(result.minima_removed + result.maxima_removed > 0) {
    std::vector<std::uint32_t> sweep(n), visited;
    std::iota(sweep.begin(), sweep.end(), std::uint32_t(0));
    std::vector<std::uint32_t> position(n);
    std::iota(position.begin(), position.end(), std::uint32_t(0));
    bool upward = true, only_kept = false;
    while(!only_kept) {
      if(result.passes == max_passes) RF::fail(fn, "the flooding did not converge");
      only_kept = RF::flood(adj, upward ? keep_min : keep_max, upward ? keep_max : keep_min, h, upward ? up : down,
                            sweep, position, visited);
      std::reverse(visited.begin(), visited.end());
      sweep.swap(visited);
      for(std::size_t i = 0; i < n; ++i) position[sweep[i]] = std::uint32_t(i);
      upward = !upward;
      ++result.passes;
    }
  }
  for(std::size_t r = 0; r < n; ++r) put(simplified, by_index[id[r]], h[r]);
  return result;
}

} // namespace CGAL

#endif
