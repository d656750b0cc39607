// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Steps 4 and 6 of the loop-saddle path: the pieces of the surface cut along the contours of
// the loop saddles, as a graph for the sweeps; and their contour trees glued back into the
// Reeb graph.
//
// The cut boundary is one value: every point of a cut contour sits at the level of its saddle.
// So each boundary curve that the cut makes is one virtual node at that level, a minimum of the
// piece above it or a maximum of the piece below. The faces along one side of a curve, the
// sectors of its saddle included, are connected inside the cut part, so a virtual node is a
// (saddle, component of the part) pair: the rest of the mesh is not labelled. When every traced
// saddle is cut, a piece of the cut surface meets each of them along one curve at most (two
// below the saddle would close a cycle whose lowest node is inside the piece, two above it one
// whose highest node is, but such nodes have a deficit and were cut), so the components of the
// part tell the curves apart. When only the highest (or the lowest) nodes of the cycles are
// cut, a piece can meet a saddle along two curves, and the builder checks that the part still
// tells them apart (`curves_at`).
// The glue identifies all the virtual nodes of a saddle with it; the nodes of the graph are then
// the vertices whose arcs are not one below and one above.

#ifndef CGAL_REEB_GRAPH_INTERNAL_GLUE_PIECES_H
#define CGAL_REEB_GRAPH_INTERNAL_GLUE_PIECES_H

#include <CGAL/Reeb_graph/internal/contour_tree.h>
#include <CGAL/Reeb_graph/internal/label_patches.h>
#include <CGAL/Reeb_graph/internal/trace_critical_contours.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// Turns `g`, the graph of the input vertices, into the graph of the cut surface: the traced saddles
// become absent, each crossed edge and each edge to a traced saddle ends, on the side of each
// input vertex, at the virtual node of its piece; the virtual nodes get the edges of the cut
// part that leave them (halves of crossed edges, diagonals, edges from the saddle).
template <class Point_3>
class Cut_graph_maker
{
  typedef Surface_mesh<Point_3> Mesh;
  typedef typename Mesh::size_type size_type;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef std::pair<std::uint32_t, std::size_t> Key;   // (saddle rank, piece)
  struct Key_rank_less
  {
    bool operator()(const Key& k, std::uint32_t r) const { return k.first < r; }
    bool operator()(std::uint32_t r, const Key& k) const { return r < k.first; }
  };

public:
  // `part` is the cut of the part around the contours, its "f:patch" the components of the part.
  Cut_graph_maker(const Mesh& input, const Cut_mesh<Point_3>& part,
                  const std::vector<char>& traced, const std::vector<std::uint32_t>& rank)
    : input_(input), part_(part), traced_(traced), rank_(rank),
      patch_(part.mesh.template property_map<typename Mesh::Face_index, std::size_t>("f:patch").first)
  {
    collect_virtual_nodes();
  }

  // The number of curves that the cut makes at the saddle of rank r, told apart by the pieces
  // of the part: one per arc of the graph at r, unless a piece of the part joins two of them.
  std::size_t curves_at(std::uint32_t saddle_rank) const
  {
    const auto at = std::equal_range(keys_.begin(), keys_.end(), saddle_rank, Key_rank_less());
    return std::size_t(at.second - at.first);
  }

  void operator()(const std::vector<Critical_contour<Mesh> >& contours, Sweep_graph& g)
  {
    n_ = g.input_size();
    if(!fits_node_numbers(n_, keys_.size())) throw too_many_nodes_for_loop_saddles(std::size_t(n_) + keys_.size());
    g.virtual_level.clear();
    for(const Key& k : keys_) g.virtual_level.push_back(k.first);
    link_virtual_nodes(g);
    end_crossed_edges(contours, g);
    end_edges_at_traced_saddles(contours, g);
    for(std::size_t v = 0; v < traced_.size(); ++v)
      if(traced_[v]) g.links[rank_[v]] = {Sweep_graph::absent_node, Sweep_graph::absent_node};
  }

private:
  std::size_t piece_of_edge(typename Mesh::Edge_index e) const
  {
    const auto h = halfedge(e, part_.mesh);
    return patch_[face(is_border(h, part_.mesh) ? opposite(h, part_.mesh) : h, part_.mesh)];
  }

  // The piece of the part edge from a to b.
  std::size_t piece_of_edge(vertex_descriptor a, vertex_descriptor b) const
  {
    const auto h = halfedge(a, b, part_.mesh);
    if(!h.second) throw Reeb_graph_error("internal error: an edge of the cut part is missing");
    return piece_of_edge(edge(h.first, part_.mesh));
  }

  bool is_cut_vertex(vertex_descriptor z) const
  { return std::size_t(z) >= part_.input_vertices || traced_[part_.key(z)]; }

  std::uint32_t virtual_node(std::uint32_t saddle_rank, std::size_t piece) const
  {
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), Key(saddle_rank, piece));
    CGAL_assertion(it != keys_.end() && *it == Key(saddle_rank, piece));
    return n_ + std::uint32_t(it - keys_.begin());
  }

  // The node of an end of a part edge in the piece of the edge.
  std::uint32_t node(vertex_descriptor z, std::size_t piece) const
  {
    const std::uint32_t r = rank_[part_.key(z)];
    return is_cut_vertex(z) ? virtual_node(r, piece) : r;
  }

  // Every non-contour edge of the part with a cut end meets the curve of that end in its piece.
  template <class F>
  void for_each_edge_at_cut(const F& f) const
  {
    for(auto e : edges(part_.mesh)) {
      if(part_.is_contour[e]) continue;
      const auto h = halfedge(e, part_.mesh);
      const vertex_descriptor a = source(h, part_.mesh), b = target(h, part_.mesh);
      if(is_cut_vertex(a) || is_cut_vertex(b)) f(a, b, piece_of_edge(e));
    }
  }

  void collect_virtual_nodes()
  {
    keys_.clear();
    for_each_edge_at_cut([&](vertex_descriptor a, vertex_descriptor b, std::size_t piece) {
      for(vertex_descriptor z : {a, b})
        if(is_cut_vertex(z)) keys_.emplace_back(rank_[part_.key(z)], piece);
    });
    std::sort(keys_.begin(), keys_.end());
    keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  }

  void link_virtual_nodes(Sweep_graph& g) const
  {
    std::vector<std::vector<std::uint32_t> > rows(keys_.size());
    for_each_edge_at_cut([&](vertex_descriptor a, vertex_descriptor b, std::size_t piece) {
      const std::uint32_t x = node(a, piece), y = node(b, piece);
      if(x == y) return;
      if(x >= n_) rows[x - n_].push_back(y);
      if(y >= n_) rows[y - n_].push_back(x);
    });
    g.virtual_row.clear();
    for(const auto& row : rows) g.virtual_row.push_back(g.add_row(row, true));
  }

  // In the row of input vertex u (made first if u has none), the neighbour `from` becomes `to`.
  void redirect(Sweep_graph& g, std::size_t u, std::size_t from, std::uint32_t to) const
  {
    const std::uint32_t r = rank_[u], old = rank_[from];
    if(!g.has_row(r) || !g.row_is_full[g.row_of(r)]) {
      row_.clear();
      for(auto h : halfedges_around_target(halfedge(vertex_descriptor(size_type(u)), input_), input_))
        row_.push_back(rank_[std::size_t(source(h, input_))]);
      g.give_row(r, g.add_row(row_, true));
    }
    const std::uint32_t row = g.row_of(r);
    for(std::uint32_t* x = g.row_begin(row); x != g.row_end(row); ++x)
      if(*x == old) { *x = to; return; }
    throw Reeb_graph_error("internal error: a crossed edge is missing from the vertex adjacency");
  }

  // A crossed edge ends, on each side, at the curve of the nearest contour that crosses it.
  void end_crossed_edges(const std::vector<Critical_contour<Mesh> >& contours, Sweep_graph& g)
  {
    struct Crossed { std::size_t lower, upper; std::uint32_t saddle_rank; vertex_descriptor point; };
    std::vector<Crossed> crossed;
    for(std::size_t c = 0; c < part_.contour_crossings.size(); ++c) {
      const std::uint32_t s = rank_[contours[c].saddle];
      for(std::size_t j = 0; j < part_.contour_crossings[c].size(); ++j) {
        const auto& x = part_.contour_crossings[c][j];
        crossed.push_back({x.lower, x.upper, s, part_.contour_vertices[c][j]});
      }
    }
    std::sort(crossed.begin(), crossed.end(), [](const Crossed& a, const Crossed& b) {
      return a.lower != b.lower ? a.lower < b.lower : a.upper != b.upper ? a.upper < b.upper : a.saddle_rank < b.saddle_rank;
    });
    crossed_edges_.clear();
    for(std::size_t i = 0; i < crossed.size();) {
      std::size_t j = i;
      while(j + 1 < crossed.size() && crossed[j + 1].lower == crossed[i].lower && crossed[j + 1].upper == crossed[i].upper) ++j;
      const std::size_t a = crossed[i].lower, b = crossed[i].upper;
      crossed_edges_.emplace_back(std::min(a, b), std::max(a, b));
      if(!traced_[a])
        redirect(g, a, b, virtual_node(crossed[i].saddle_rank, piece_of_edge(part_.vertex_of_input(a), crossed[i].point)));
      if(!traced_[b])
        redirect(g, b, a, virtual_node(crossed[j].saddle_rank, piece_of_edge(crossed[j].point, part_.vertex_of_input(b))));
      i = j + 1;
    }
    std::sort(crossed_edges_.begin(), crossed_edges_.end());
  }

  // An uncrossed edge from a traced saddle s ends at the curve of s in the piece of its other end.
  void end_edges_at_traced_saddles(const std::vector<Critical_contour<Mesh> >& contours, Sweep_graph& g) const
  {
    std::vector<std::size_t> saddles;
    for(const auto& c : contours) saddles.push_back(c.saddle);
    std::sort(saddles.begin(), saddles.end());
    saddles.erase(std::unique(saddles.begin(), saddles.end()), saddles.end());
    for(std::size_t s : saddles)
      for(auto h : halfedges_around_target(halfedge(vertex_descriptor(size_type(s)), input_), input_)) {
        const std::size_t u = source(h, input_);
        if(traced_[u] || std::binary_search(crossed_edges_.begin(), crossed_edges_.end(),
                                            std::make_pair(std::min(u, s), std::max(u, s)))) continue;
        redirect(g, u, s, virtual_node(rank_[s], piece_of_edge(part_.vertex_of_input(u), part_.vertex_of_input(s))));
      }
  }

  const Mesh& input_;
  const Cut_mesh<Point_3>& part_;
  const std::vector<char>& traced_;
  const std::vector<std::uint32_t>& rank_;
  typename Mesh::template Property_map<typename Mesh::Face_index, std::size_t> patch_;
  std::uint32_t n_ = 0;
  std::vector<Key> keys_;
  std::vector<std::pair<std::size_t, std::size_t> > crossed_edges_;
  mutable std::vector<std::uint32_t> row_;
};

// The Reeb graph glued from the contour trees of the pieces: its nodes (input vertex indices,
// in the vertex order), its arcs sorted by their ends and then by their smallest input vertex,
// the arc of every vertex that is not a node, and the embeddings.
struct Glued_graph
{
  struct Arc
  {
    std::uint32_t lower, upper;        // node numbers
    std::uint32_t smallest_vertex;     // input index; no_node for an arc without vertices
    std::uint32_t first, last;         // its vertices: members[first, last), upward
  };
  std::vector<std::uint32_t> nodes;    // input vertex indices
  std::vector<Arc> arcs;
  std::vector<std::uint32_t> members;  // input vertex indices, arc by arc, each arc upward
};

// Sorts `arcs` by lower node, upper node and smallest vertex: by counting on the lower nodes
// (numbered densely), then each node's few arcs up. Arcs with the same ends and no vertices are
// alike: which comes first does not matter.
inline void sort_by_ends(std::vector<Glued_graph::Arc>& arcs, std::size_t nodes)
{
  std::vector<std::uint32_t> end(nodes + 1, 0);   // of the arcs from each node, once placed
  for(const auto& a : arcs) ++end[a.lower + 1];
  std::partial_sum(end.begin(), end.end(), end.begin());
  std::vector<Glued_graph::Arc> sorted(arcs.size());
  for(const auto& a : arcs) sorted[end[a.lower]++] = a;
  for(std::size_t v = 0, first = 0; v < nodes; first = end[v++])
    std::sort(sorted.begin() + first, sorted.begin() + end[v], [](const Glued_graph::Arc& a, const Glued_graph::Arc& b) {
      return a.upper != b.upper ? a.upper < b.upper : a.smallest_vertex < b.smallest_vertex;
    });
  arcs.swap(sorted);
}

// Glues the arcs of the contour trees of the pieces of `g`: the virtual nodes of a saddle
// become the saddle. Fills `arc_of_vertex` (by input index: the arc number, or no_node for the
// nodes and the vertices on no face).
inline Glued_graph glue_contour_trees(const Sweep_graph& g, const Contour_tree_arcs& ct,
                                      std::vector<std::uint32_t>& arc_of_vertex)
{
  const std::uint32_t n = g.input_size();
  const std::vector<std::uint32_t>& by_rank = *g.by_rank;
  auto glued = [&](std::uint32_t x) { return x < n ? x : g.virtual_level[x - n]; };
  // Ends per node, saturated at 2: a vertex is regular when it has one arc below and one above.
  std::vector<unsigned char> below(n, 0), above(n, 0);
  std::vector<unsigned char> virtual_arcs(g.virtual_level.size(), 0);
  std::vector<std::uint32_t> up(n, no_node);   // the upper end of the arc above a vertex
  auto for_each_arc = [&](const auto& f) {
    for(std::uint32_t v = 0; v < ct.other.size(); ++v)
      if(ct.other[v] != no_node) ct.lower[v] ? f(v, ct.other[v]) : f(ct.other[v], v);
  };
  for_each_arc([&](std::uint32_t lo, std::uint32_t hi) {
    for(std::uint32_t x : {lo, hi}) if(x >= n) ++virtual_arcs[x - n];
    const std::uint32_t a = glued(lo), b = glued(hi);
    above[a] = std::min(above[a] + 1, 2);
    below[b] = std::min(below[b] + 1, 2);
    up[a] = b;
  });
  for(unsigned char k : virtual_arcs)
    if(k != 1) throw Reeb_graph_error("internal error: a piece meets a cut saddle along several curves");
  auto is_node = [&](std::uint32_t r) { return below[r] != 1 || above[r] != 1; };
  Glued_graph out;
  // From now on, up[r] holds for a node node_bit | its number: a walk up an arc reads one array.
  const std::uint32_t node_bit = tag_bit;
  for(std::uint32_t r = 0; r < n; ++r) {
    if(!is_node(r)) continue;
    if(below[r] == 0 && above[r] == 0) {   // a vertex on no face: on no arc
      up[r] = node_bit | no_node;
      continue;
    }
    up[r] = node_bit | std::uint32_t(out.nodes.size());
    out.nodes.push_back(by_rank[r]);
  }
  std::vector<unsigned char>().swap(below);
  std::vector<unsigned char>().swap(above);
  // Every arc of the glued trees from a node starts an arc of the graph, which goes up through
  // regular vertices to the next node.
  out.members.reserve(n);
  out.arcs.reserve(out.nodes.size() + 1);   // a connected graph has one arc per node, plus its loops, minus one
  for_each_arc([&](std::uint32_t lo, std::uint32_t hi) {
    const std::uint32_t a = up[glued(lo)];
    if(!(a & node_bit)) return;
    Glued_graph::Arc arc{a & ~node_bit, 0, no_node, std::uint32_t(out.members.size()), 0};
    std::uint32_t x = glued(hi);
    for(; !(up[x] & node_bit); x = up[x]) {
      out.members.push_back(by_rank[x]);
      arc.smallest_vertex = (std::min)(arc.smallest_vertex, by_rank[x]);
    }
    arc.upper = up[x] & ~node_bit;
    arc.last = std::uint32_t(out.members.size());
    out.arcs.push_back(arc);
  });
  sort_by_ends(out.arcs, out.nodes.size());
  arc_of_vertex.assign(n, no_node);
  for(std::uint32_t i = 0; i < out.arcs.size(); ++i)
    for(std::uint32_t k = out.arcs[i].first; k != out.arcs[i].last; ++k) arc_of_vertex[out.members[k]] = i;
  return out;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
