// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An independent Reeb graph for testing: a sweep over the vertices in (value, index)
// order that tracks the contours (connected sets of crossed edges) explicitly.
// It uses only the standard library and shares no code with the package, so that the
// tests compare two computations that cannot share a bug.
//
// Definition implemented (the Reeb graph as a quotient space of the PL function):
// * Vertices are ordered by "simulation of simplicity": a < b iff
//   values[a] < values[b], or values[a] == values[b] and a < b.
// * The level set between two consecutive vertices is the set of crossed edges
//   {(a,b) : a below, b above}; two crossed edges are connected when they lie in a
//   common triangle. Its connected components are the contours.
// * At vertex v, D = the contours just below v that contain an edge (a,v), U = the
//   contours just above v that contain an edge (v,b). If |D| == |U| == 1, v is not a
//   node. Otherwise v is a node, every contour of D gives an arc (its last node, v),
//   and every contour of U gets v as its last node.
// Any triangle soup is accepted: boundaries, non-manifold edges and vertices, several
// components, unused vertices (never nodes), triangles with a repeated vertex (skipped).

#ifndef REEB_GRAPH_TEST_REFERENCE_REEB_GRAPH_H
#define REEB_GRAPH_TEST_REFERENCE_REEB_GRAPH_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace reference {

// The Reeb graph with every node named by the input vertex it stands for.
struct Labelled_multigraph
{
  std::set<std::size_t> nodes;                             // input vertex ids of the nodes
  std::multiset<std::pair<std::size_t, std::size_t>> arcs; // (lower id, upper id), with multiplicity

  bool operator==(const Labelled_multigraph& o) const { return nodes == o.nodes && arcs == o.arcs; }
  bool operator!=(const Labelled_multigraph& o) const { return !(*this == o); }

  // Connected components of the graph (a node without arcs is one component).
  std::size_t components() const
  {
    std::vector<std::size_t> ids(nodes.begin(), nodes.end()); // sorted
    for(const auto& a : arcs) { ids.push_back(a.first); ids.push_back(a.second); } // tolerate stray ends
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    auto index = [&](std::size_t v) { return std::size_t(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin()); };
    std::vector<std::size_t> parent(ids.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while(parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    std::size_t count = ids.size();
    for(const auto& a : arcs) {
      const std::size_t ra = find(index(a.first)), rb = find(index(a.second));
      if(ra != rb) { parent[ra] = rb; --count; }
    }
    return count;
  }

  // First Betti number: arcs - nodes + connected components.
  std::size_t loops() const { return arcs.size() + components() - nodes.size(); }

  // Number of arc ends at node v (a self-loop would count twice).
  std::size_t degree(std::size_t v) const
  {
    std::size_t d = 0;
    for(const auto& a : arcs) d += (a.first == v) + (a.second == v);
    return d;
  }
};

inline std::ostream& operator<<(std::ostream& os, const Labelled_multigraph& g)
{
  os << g.nodes.size() << " nodes {";
  const char* sep = "";
  for(std::size_t v : g.nodes) { os << sep << v; sep = " "; }
  os << "}, " << g.arcs.size() << " arcs {";
  sep = "";
  for(auto it = g.arcs.begin(); it != g.arcs.end(); it = g.arcs.upper_bound(*it)) {
    os << sep << it->first << "->" << it->second;
    const std::size_t m = g.arcs.count(*it);
    if(m > 1) os << " x" << m;
    sep = ", ";
  }
  return os << "}";
}

// A graph of the package (a Boost graph whose node bundles have `vertex_index`) in the same
// form, to compare with the reference.
template <class ReebGraph>
Labelled_multigraph labelled(const ReebGraph& rg)
{
  Labelled_multigraph g;
  for(auto v = vertices(rg).first; v != vertices(rg).second; ++v) g.nodes.insert(rg[*v].vertex_index);
  for(auto e = edges(rg).first; e != edges(rg).second; ++e)
    g.arcs.insert({rg[source(*e, rg)].vertex_index, rg[target(*e, rg)].vertex_index});
  return g;
}

// A short description of the first difference between a and b, "" when equal.
inline std::string first_difference(const Labelled_multigraph& a, const Labelled_multigraph& b)
{
  std::ostringstream os;
  std::vector<std::size_t> only_a, only_b;
  std::set_difference(a.nodes.begin(), a.nodes.end(), b.nodes.begin(), b.nodes.end(), std::back_inserter(only_a));
  std::set_difference(b.nodes.begin(), b.nodes.end(), a.nodes.begin(), a.nodes.end(), std::back_inserter(only_b));
  if(!only_a.empty()) { os << "node " << only_a.front() << " only in the first graph"; return os.str(); }
  if(!only_b.empty()) { os << "node " << only_b.front() << " only in the second graph"; return os.str(); }
  std::set<std::pair<std::size_t, std::size_t>> all(a.arcs.begin(), a.arcs.end());
  all.insert(b.arcs.begin(), b.arcs.end());
  for(const auto& arc : all) {
    const std::size_t ma = a.arcs.count(arc), mb = b.arcs.count(arc);
    if(ma != mb) {
      os << "arc " << arc.first << "->" << arc.second << " has multiplicity " << ma
         << " in the first graph and " << mb << " in the second";
      return os.str();
    }
  }
  return "";
}

namespace internal {

constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

// Compressed adjacency lists: the items of key k are items[offsets[k] .. offsets[k+1]).
struct Csr
{
  std::vector<std::size_t> offsets, items;

  // pairs = (key, item); keys < n_keys
  void build(std::size_t n_keys, const std::vector<std::pair<std::size_t, std::size_t>>& pairs)
  {
    offsets.assign(n_keys + 1, 0);
    for(const auto& p : pairs) ++offsets[p.first + 1];
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    items.resize(pairs.size());
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for(const auto& p : pairs) items[fill[p.first]++] = p.second;
  }
  const std::size_t* begin(std::size_t k) const { return items.data() + offsets[k]; }
  const std::size_t* end(std::size_t k) const { return items.data() + offsets[k + 1]; }
};

// The edges and triangles of the soup, with every vertex replaced by its rank in the
// sweep order, so that "a below b" is simply a < b from here on.
struct Ranked_complex
{
  std::vector<std::size_t> vertex_of_rank;            // inverse of the ranking
  std::vector<std::array<std::size_t, 3>> triangles;  // ranks, sorted ascending
  std::vector<std::array<std::size_t, 3>> tri_edges;  // tri_edges[t][k]: edge opposite triangles[t][k]
  std::vector<std::array<std::size_t, 2>> edges;      // (lower rank, upper rank)
  Csr edge_triangles;                                 // triangles containing each edge
  Csr vertex_edges;                                   // edges incident to each rank

  std::size_t opposite_edge(std::size_t t, std::size_t rank) const
  {
    const auto& tri = triangles[t];
    return tri_edges[t][rank == tri[0] ? 0 : rank == tri[1] ? 1 : 2];
  }
  std::size_t third_vertex(std::size_t t, std::size_t e) const
  {
    const auto& tri = triangles[t];
    for(std::size_t r : tri)
      if(r != edges[e][0] && r != edges[e][1]) return r;
    return none; // unreachable: every edge of a triangle misses one of its vertices
  }
};

inline std::vector<std::size_t> sweep_ranks(const std::vector<double>& values)
{
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  // (value, index) is a strict total order: this is the simulation of simplicity.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return values[a] < values[b] || (values[a] == values[b] && a < b);
  });
  std::vector<std::size_t> rank(values.size());
  for(std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = r;
  return rank;
}

inline Ranked_complex build_complex(std::size_t n,
                                    const std::vector<std::array<std::size_t, 3>>& input,
                                    const std::vector<double>& values)
{
  if(values.size() != n) throw std::invalid_argument("reference::reeb_graph: values.size() != n_vertices");
  for(double x : values)
    if(x != x) throw std::invalid_argument("reference::reeb_graph: NaN value");

  Ranked_complex c;
  const std::vector<std::size_t> rank = sweep_ranks(values);
  c.vertex_of_rank.resize(n);
  for(std::size_t v = 0; v < n; ++v) c.vertex_of_rank[rank[v]] = v;

  for(const auto& t : input) {
    for(std::size_t v : t)
      if(v >= n) throw std::invalid_argument("reference::reeb_graph: triangle vertex out of range");
    std::array<std::size_t, 3> r = {rank[t[0]], rank[t[1]], rank[t[2]]};
    std::sort(r.begin(), r.end());
    if(r[0] == r[1] || r[1] == r[2]) continue; // a repeated vertex: no area, skipped
    c.triangles.push_back(r);
  }

  // Number the distinct edges by sorting the (edge, triangle, opposite corner) records.
  struct Record { std::size_t lo, hi, t, corner; };
  std::vector<Record> records;
  records.reserve(3 * c.triangles.size());
  for(std::size_t t = 0; t < c.triangles.size(); ++t) {
    const auto& r = c.triangles[t];
    records.push_back({r[1], r[2], t, 0});
    records.push_back({r[0], r[2], t, 1});
    records.push_back({r[0], r[1], t, 2});
  }
  std::sort(records.begin(), records.end(), [](const Record& a, const Record& b) {
    return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
  });
  c.tri_edges.resize(c.triangles.size());
  std::vector<std::pair<std::size_t, std::size_t>> edge_tri, vertex_edge;
  for(std::size_t i = 0; i < records.size(); ++i) {
    const Record& rec = records[i];
    if(i == 0 || rec.lo != records[i - 1].lo || rec.hi != records[i - 1].hi) {
      c.edges.push_back({rec.lo, rec.hi});
      vertex_edge.push_back({rec.lo, c.edges.size() - 1});
      vertex_edge.push_back({rec.hi, c.edges.size() - 1});
    }
    c.tri_edges[rec.t][rec.corner] = c.edges.size() - 1;
    edge_tri.push_back({c.edges.size() - 1, rec.t});
  }
  c.edge_triangles.build(c.edges.size(), edge_tri);
  c.vertex_edges.build(n, vertex_edge);
  return c;
}

// Union-find over contour labels. A label is created for every new contour; merging
// contours at a vertex unions their labels instead of relabelling their edges.
struct Labels
{
  std::vector<std::size_t> parent, last_node;

  std::size_t create(std::size_t node)
  {
    parent.push_back(parent.size());
    last_node.push_back(node);
    return parent.size() - 1;
  }
  std::size_t find(std::size_t x)
  {
    std::size_t root = x;
    while(parent[root] != root) root = parent[root];
    while(parent[x] != root) { const std::size_t next = parent[x]; parent[x] = root; x = next; }
    return root;
  }
};

// The sweep state: for every edge crossed at the current level, a label whose root
// identifies its contour.
class Sweep
{
public:
  explicit Sweep(const Ranked_complex& c)
    : c_(c), label_(c.edges.size(), none), stamp_(c.edges.size(), none), owner_(c.edges.size(), none), local_(c.edges.size(), none) {}

  Labelled_multigraph run()
  {
    const std::size_t n = c_.vertex_of_rank.size();
    for(std::size_t v = 0; v < n; ++v)
      if(c_.vertex_edges.begin(v) != c_.vertex_edges.end(v)) // unused vertices are never nodes
        step(v);
    return std::move(graph_);
  }

private:
  const Ranked_complex& c_;
  std::vector<std::size_t> label_;  // label of each crossed edge (stale once uncrossed)
  std::vector<std::size_t> stamp_;  // vertex whose flood fill last visited the edge
  std::vector<std::size_t> owner_;  // which of that vertex's fills visited it
  std::vector<std::size_t> local_;  // scratch: position of an edge among v's up-edges
  Labels labels_;
  Labelled_multigraph graph_;
  std::vector<std::size_t> down_, up_, D_;

  void step(std::size_t v)
  {
    std::vector<std::size_t>& down = down_; // scratch vectors, reused to save allocations
    std::vector<std::size_t>& up = up_;
    std::vector<std::size_t>& D = D_;
    down.clear(); up.clear(); D.clear();
    for(const std::size_t* e = c_.vertex_edges.begin(v); e != c_.vertex_edges.end(v); ++e)
      (c_.edges[*e][1] == v ? down : up).push_back(*e);

    for(std::size_t e : down) D.push_back(labels_.find(label_[e]));
    std::sort(D.begin(), D.end());
    D.erase(std::unique(D.begin(), D.end()), D.end());

    const std::vector<std::size_t> U = contours_above(v, up, D);

    if(D.size() == 1 && U.size() == 1) { // the contour passes through v
      labels_.last_node[U[0]] = labels_.last_node[D[0]];
      return;
    }
    const std::size_t vertex = c_.vertex_of_rank[v];
    graph_.nodes.insert(vertex);
    for(std::size_t d : D) graph_.arcs.insert({c_.vertex_of_rank[labels_.last_node[d]], vertex});
    for(std::size_t u : U) labels_.last_node[u] = v;
  }

  // Labels the up-edges of v (and whatever else changed contour) and returns the roots
  // of the contours just above v that contain an up-edge of v.
  std::vector<std::size_t> contours_above(std::size_t v, const std::vector<std::size_t>& up,
                                          const std::vector<std::size_t>& D)
  {
    if(up.empty()) return {};
    const std::vector<std::vector<std::size_t>> groups = local_groups(v, up);
    if(groups.size() == 1) {
      // All up-edges are linked inside the star of v, so just above v there is one
      // contour touching v: the up-edges plus what survives of the contours in D
      // (a surviving part always links to an up-edge). Merge by union, no relabelling.
      const std::size_t root = labels_.create(v);
      for(std::size_t d : D) labels_.parent[d] = root;
      for(std::size_t e : up) label_[e] = root;
      return {root};
    }
    // Up-edges in several local groups: only a flood fill over the level set tells
    // which groups are one contour.
    return separate_contours(v, groups, D);
  }

  // Flood fills from all groups at once, one edge per fill in turn, merging fills that
  // meet. A fill that runs out of edges has found a whole contour, which keeps its
  // fresh labels. Once a single fill is left it must be the remaining contour: it stops
  // and takes over the labels of D by union. So each step costs about the size of all
  // contours but the largest, not of all of them (the "smaller half" trick).
  std::vector<std::size_t> separate_contours(std::size_t v, const std::vector<std::vector<std::size_t>>& groups,
                                             const std::vector<std::size_t>& D)
  {
    const std::size_t k = groups.size();
    std::vector<std::vector<std::size_t>> queue(k);
    std::vector<std::size_t> head(k, 0), root(k), fill_class(k), active(k, 1);
    auto find = [&](std::size_t i) {
      while(fill_class[i] != i) i = fill_class[i] = fill_class[fill_class[i]];
      return i;
    };
    for(std::size_t i = 0; i < k; ++i) {
      fill_class[i] = i;
      root[i] = labels_.create(v);
      for(std::size_t e : groups[i]) visit(v, e, i, root[i], queue[i]); // all up-edges get a label
    }
    std::size_t unfinished = k;
    while(unfinished > 1) {
      for(std::size_t i = 0; i < k && unfinished > 1; ++i) {
        if(head[i] == queue[i].size()) continue;
        const std::size_t e = queue[i][head[i]++];
        for(const std::size_t* t = c_.edge_triangles.begin(e); t != c_.edge_triangles.end(e); ++t) {
          const std::size_t other = crossed_partner(v, *t, e);
          if(stamp_[other] != v) { visit(v, other, i, root[i], queue[i]); continue; }
          const std::size_t a = find(i), b = find(owner_[other]);
          if(a == b) continue;
          fill_class[b] = a; // two fills met: one contour
          active[a] += active[b];
          --unfinished;
        }
        if(head[i] == queue[i].size() && --active[find(i)] == 0) --unfinished;
      }
    }
    // One label root per contour: union the fills of each class; the unfinished class
    // also absorbs D, whose edges it has not relabelled.
    std::vector<std::size_t> roots;
    for(std::size_t i = 0; i < k; ++i) {
      const std::size_t c = find(i);
      if(c == i) roots.push_back(root[i]);
      else labels_.parent[root[i]] = root[c];
    }
    for(std::size_t i = 0; i < k; ++i)
      if(find(i) == i && active[i] > 0)
        for(std::size_t d : D) labels_.parent[d] = root[i];
    return roots;
  }

  void visit(std::size_t v, std::size_t e, std::size_t fill, std::size_t root, std::vector<std::size_t>& queue)
  {
    stamp_[e] = v;
    owner_[e] = fill;
    label_[e] = root;
    queue.push_back(e);
  }

  // The up-edges of v grouped by the links made by the triangles of the star of v whose
  // two other vertices are both above v.
  std::vector<std::vector<std::size_t>> local_groups(std::size_t v, const std::vector<std::size_t>& up)
  {
    std::vector<std::size_t> parent(up.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while(parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for(std::size_t i = 0; i < up.size(); ++i) local_[up[i]] = i;
    for(std::size_t i = 0; i < up.size(); ++i) {
      const std::size_t e = up[i];
      for(const std::size_t* t = c_.edge_triangles.begin(e); t != c_.edge_triangles.end(e); ++t) {
        const std::size_t w = c_.third_vertex(*t, e);
        if(w < v) continue; // the triangle links (v,b) to (w,b), not to another up-edge
        const std::size_t other = c_.opposite_edge(*t, c_.edges[e][1]); // the edge (v,w)
        parent[find(i)] = find(local_[other]);
      }
    }
    std::vector<std::vector<std::size_t>> groups;
    std::vector<std::size_t> group_of(up.size(), none);
    for(std::size_t i = 0; i < up.size(); ++i) {
      const std::size_t r = find(i);
      if(group_of[r] == none) { group_of[r] = groups.size(); groups.emplace_back(); }
      groups[group_of[r]].push_back(up[i]);
      local_[up[i]] = none;
    }
    return groups;
  }

  // The other crossed edge of triangle t at the level just above v, e being crossed
  // (e = (x,y), x <= v < y). With w the third vertex: if w is below the level the
  // crossed pair is (x,y),(w,y), i.e. the edge opposite x; otherwise (x,y),(x,w).
  std::size_t crossed_partner(std::size_t v, std::size_t t, std::size_t e) const
  {
    const std::size_t w = c_.third_vertex(t, e);
    return c_.opposite_edge(t, w <= v ? c_.edges[e][0] : c_.edges[e][1]);
  }
};

} // namespace internal

// The Reeb graph of the PL function 'values' (indexed by vertex id) on the triangle soup.
inline Labelled_multigraph reeb_graph(std::size_t n_vertices,
                                      const std::vector<std::array<std::size_t, 3>>& triangles,
                                      const std::vector<double>& values)
{
  const internal::Ranked_complex complex = internal::build_complex(n_vertices, triangles, values);
  return internal::Sweep(complex).run();
}

} // namespace reference

#endif
