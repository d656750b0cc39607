// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 6 of the data flow: every patch has one lower end and one upper end, a critical
// vertex; each patch becomes one arc between them.

#ifndef CGAL_REEB_GRAPH_INTERNAL_ASSEMBLE_REEB_GRAPH_H
#define CGAL_REEB_GRAPH_INTERNAL_ASSEMBLE_REEB_GRAPH_H

#include <CGAL/Reeb_graph/internal/label_patches.h>
#include <CGAL/Reeb_graph/internal/classify_critical_points.h>
#include <CGAL/Reeb_graph/internal/prefetch.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// Where each patch starts and ends, and which critical loops bound it.
struct Patch_ends
{
  std::size_t lower = none, upper = none;
  std::vector<std::size_t> lower_loops, upper_loops;   // contour ids
};

// The patches of the cut mesh around one saddle.
struct Saddle_patches
{
  std::size_t saddle;
  std::vector<std::size_t> below, above;
};

// The result of the assembly besides the graph: the ends and loops of every patch of the
// cut mesh, the patches around every saddle, the arc (final patch id) of every patch, and
// the node of every critical vertex that remained a node.
struct Assembly
{
  std::vector<Patch_ends> patch_ends;
  std::vector<Saddle_patches> saddles;
  std::vector<std::size_t> arc_of_patch;
  std::vector<std::size_t> node_of_vertex;   // none for vertices that are not nodes
};

// The bundle of the node of critical vertex v (input index), for both paths.
template <class Node, class InputVertex, class FT, class Point>
void fill_reeb_graph_node(Node& node, std::size_t v, const InputVertex& input_vertex, const Vertex_class& c,
                          const FT& value, const Point& point)
{
  node.vertex = input_vertex;
  node.vertex_index = v;
  node.type = c.type;
  node.value = value;
  node.point = point;
  node.multiplicity = c.multiplicity;
  node.on_border = c.on_border;
}

// Clears `rg` and makes room for `nodes` nodes. boost::adjacency_list has no reserve(); where
// its vertices are a public std::vector (`m_vertices` of vecS graphs such as CGAL::Reeb_graph),
// reserving it spares the copies of a growing vector and its unused half.
template <class ReebGraph>
auto clear_for_nodes(ReebGraph& rg, std::size_t nodes, int) -> decltype(rg.m_vertices.reserve(nodes), void())
{
  rg.clear();   // not swap(): boost's adjacency_list::swap copies both graphs
  rg.m_vertices.reserve(nodes);
}

template <class ReebGraph>
void clear_for_nodes(ReebGraph& rg, std::size_t, long) { rg.clear(); }

template <class ReebGraph>
void clear_for_nodes(ReebGraph& rg, std::size_t nodes) { clear_for_nodes(rg, nodes, 0); }

// Makes room at node v for `up` arcs going up and `down` coming down, where (as above) the
// stored vertices are public and keep both lists.
template <class ReebGraph>
auto reserve_node_arcs(ReebGraph& rg, std::size_t v, std::size_t up, std::size_t down, int)
    -> decltype(rg.m_vertices[v].m_out_edges.reserve(up), rg.m_vertices[v].m_in_edges.reserve(down), void())
{
  rg.m_vertices[v].m_out_edges.reserve(up);
  rg.m_vertices[v].m_in_edges.reserve(down);
}

template <class ReebGraph>
void reserve_node_arcs(ReebGraph&, std::size_t, std::size_t, std::size_t, long) {}

// Asks the cache for the list of the arcs coming down to node v, which an arc added to v grows:
// the list itself (in the stored node), or, once that is in the cache, `where_next` the next
// arc goes. (Where the stored vertices are public, as above.)
template <class ReebGraph>
auto prefetch_arcs_down(const ReebGraph& rg, std::size_t v, bool where_next, int)
    -> decltype(rg.m_vertices[v].m_in_edges.data(), void())
{
  const auto& down = rg.m_vertices[v].m_in_edges;
  if(where_next) prefetch(down.data() + down.size());
  else prefetch(&down);
}

template <class ReebGraph>
void prefetch_arcs_down(const ReebGraph&, std::size_t, bool, long) {}

// Makes room at every node of `rg` for the arcs to come (each with its `lower` and `upper` node
// numbers): a saddle's lists are allocated once instead of growing.
template <class ReebGraph, class Arcs>
void reserve_arc_lists(ReebGraph& rg, const Arcs& arcs)
{
  std::vector<std::uint32_t> up(num_vertices(rg), 0), down(num_vertices(rg), 0);
  for(const auto& a : arcs) {
    ++up[a.lower];
    ++down[a.upper];
  }
  for(std::size_t v = 0; v < up.size(); ++v) reserve_node_arcs(rg, v, up[v], down[v], 0);
}

template <class Traits, class Order, class InputVertices>
class Reeb_graph_assembler
{
  typedef typename Traits::Point_3 Point_3;
  typedef Cut_mesh<Point_3> Cut;
  typedef typename Cut::Mesh Mesh;
  typedef typename Mesh::Vertex_index vertex_descriptor;
  typedef typename Mesh::Halfedge_index halfedge_descriptor;

public:
  Reeb_graph_assembler(const Cut& cut, std::size_t patches, const Order& order,
                       const std::vector<Vertex_class>& classes,
                       const std::vector<Critical_contour<Mesh> >& contours,
                       const InputVertices& input_vertex, const Traits& traits)
    : cut_(cut), order_(order), classes_(classes), contours_(contours),
      input_vertex_(input_vertex), traits_(traits), ends_(patches)
  {
    patch_ = cut.mesh.template property_map<typename Mesh::Face_index, std::size_t>("f:patch").first;
  }

  template <class ReebGraph>
  Assembly operator()(ReebGraph& rg)
  {
    find_ends();
    attach_loops();
    merge_through_regular_saddles();
    Assembly out = build_graph(rg);
    out.patch_ends = std::move(ends_);
    out.saddles = std::move(saddles_);
    return out;
  }

private:
  void set_end(std::size_t& end, std::size_t v, std::size_t patch, const char* which)
  {
    if(end == none || end == v) { end = v; return; }
    std::ostringstream os;
    os << "internal error: patch " << patch << " has two " << which << " ends (vertices "
       << end << " and " << v << ")";
    throw Reeb_graph_error(os.str());
  }

  // An extremum lies inside one patch; a saddle is an end of every patch around it: of those
  // below as their upper end, of those above as their lower end.
  void find_ends()
  {
    const Mesh& m = cut_.mesh;
    for(std::size_t v = 0; v < classes_.size(); ++v) {
      const Vertex_class& c = classes_[v];
      if(c.isolated || c.type == Critical_point_type::regular) continue;
      const bool saddle = c.type == Critical_point_type::saddle;
      if(saddle) { saddle_index_[v] = saddles_.size(); saddles_.push_back({v, {}, {}}); }
      for(halfedge_descriptor h : halfedges_around_target(halfedge(cut_.vertex_of_input(v), m), m)) {
        if(is_border(h, m)) continue;
        const std::size_t p = patch_[face(h, m)];
        const bool below = is_below(v, h);
        if(saddle) add_unique(below ? saddles_.back().below : saddles_.back().above, p);
        set_end(below ? ends_[p].upper : ends_[p].lower, v, p, below ? "upper" : "lower");
      }
    }
    for(std::size_t p = 0; p < ends_.size(); ++p)
      if(ends_[p].lower == none || ends_[p].upper == none) {
        std::ostringstream os;
        os << "internal error: patch " << p << " misses its " << (ends_[p].lower == none ? "lower" : "upper") << " end";
        throw Reeb_graph_error(os.str());
      }
  }

  static void add_unique(std::vector<std::size_t>& set, std::size_t p)
  { if(std::find(set.begin(), set.end(), p) == set.end()) set.push_back(p); }

  // Whether face(h), a face around critical vertex v = target(h), lies below v's level. One of
  // its two other corners is not on v's own contour: its key decides.
  bool is_below(std::size_t v, halfedge_descriptor h) const
  {
    const Mesh& m = cut_.mesh;
    std::size_t w = cut_.key(source(h, m));
    if(w == v) w = cut_.key(target(next(h, m), m));
    return order_.less(w, v);
  }

  // The first chord of a contour separates a piece of its first germ face below the level
  // from one above: the contour bounds the patch of the first from above, of the second from below.
  void attach_loops()
  {
    const Mesh& m = cut_.mesh;
    for(std::size_t c = 0; c < contours_.size(); ++c) {
      const halfedge_descriptor h = cut_.first_chord[c];
      for(halfedge_descriptor side : {h, opposite(h, m)}) {
        if(is_border(side, m)) continue;
        const halfedge_descriptor into_saddle = side == h ? prev(h, m) : opposite(h, m);
        const std::size_t p = patch_[face(side, m)];
        if(is_below(contours_[c].saddle, into_saddle)) ends_[p].upper_loops.push_back(c);
        else ends_[p].lower_loops.push_back(c);
      }
    }
  }

  // A saddle of the link can still have one patch below and one above (on a border, or on a
  // non-orientable surface): it is not a node, and its two patches form one arc.
  void merge_through_regular_saddles()
  {
    group_.resize(ends_.size());
    std::iota(group_.begin(), group_.end(), std::size_t(0));
    contracted_.assign(classes_.size(), false);
    for(const Saddle_patches& s : saddles_)
      if(s.below.size() == 1 && s.above.size() == 1 && s.below[0] != s.above[0]) {
        contracted_[s.saddle] = true;
        group_[find(s.above[0])] = find(s.below[0]);
      }
  }

  std::size_t find(std::size_t p)
  {
    while(group_[p] != p) p = group_[p] = group_[group_[p]];
    return p;
  }

  template <class ReebGraph>
  Assembly build_graph(ReebGraph& rg)
  {
    Assembly out;
    out.node_of_vertex.assign(classes_.size(), none);
    std::vector<std::size_t> nodes;
    for(const Patch_ends& e : ends_)
      for(std::size_t v : {e.lower, e.upper})
        if(!contracted_[v] && out.node_of_vertex[v] == none) { out.node_of_vertex[v] = 0; nodes.push_back(v); }
    std::sort(nodes.begin(), nodes.end(), [&](std::size_t a, std::size_t b) { return order_.less(a, b); });
    clear_for_nodes(rg, nodes.size());
    for(std::size_t v : nodes) {
      out.node_of_vertex[v] = add_vertex(rg);
      fill_reeb_graph_node(rg[out.node_of_vertex[v]], v, input_vertex_[v], classes_[v],
                           typename Traits::FT(order_.value(v)), point(v));
    }
    // One arc per group of merged patches, starting at the member whose lower end is a node.
    struct Arc { std::size_t lower, upper, first_patch; };
    std::vector<Arc> arcs;
    for(std::size_t p = 0; p < ends_.size(); ++p)
      if(!contracted_[ends_[p].lower]) arcs.push_back({out.node_of_vertex[ends_[p].lower], 0, p});
    for(Arc& a : arcs) a.upper = out.node_of_vertex[ends_[last_of_chain(a.first_patch)].upper];
    std::sort(arcs.begin(), arcs.end(), [](const Arc& a, const Arc& b) {
      return a.lower != b.lower ? a.lower < b.lower : a.upper != b.upper ? a.upper < b.upper : a.first_patch < b.first_patch;
    });
    out.arc_of_patch.assign(ends_.size(), none);
    for(std::size_t i = 0; i < arcs.size(); ++i) {
      const auto e = add_edge(arcs[i].lower, arcs[i].upper, rg).first;
      rg[e].patch = i;
      rg[e].embedding = chain_embedding(arcs[i].first_patch);
      out.arc_of_patch[find(arcs[i].first_patch)] = i;
    }
    for(std::size_t p = 0; p < ends_.size(); ++p) out.arc_of_patch[p] = out.arc_of_patch[find(p)];
    return out;
  }

  std::size_t next_in_chain(std::size_t p) const { return saddles_[saddle_index_.at(ends_[p].upper)].above[0]; }

  std::size_t last_of_chain(std::size_t p) const
  {
    while(contracted_[ends_[p].upper]) p = next_in_chain(p);
    return p;
  }

  // Lower node, the barycenters of the loops bounding each patch of the chain (and the
  // contracted saddles between them), upper node.
  std::vector<Point_3> chain_embedding(std::size_t p) const
  {
    std::vector<Point_3> poly{point(ends_[p].lower)};
    for(;; p = next_in_chain(p)) {
      if(!ends_[p].lower_loops.empty()) poly.push_back(loops_barycenter(ends_[p].lower_loops));
      if(!ends_[p].upper_loops.empty()) poly.push_back(loops_barycenter(ends_[p].upper_loops));
      poly.push_back(point(ends_[p].upper));
      if(!contracted_[ends_[p].upper]) return poly;
    }
  }

  const Point_3& point(std::size_t v) const { return cut_.mesh.point(cut_.vertex_of_input(v)); }

  Point_3 loops_barycenter(const std::vector<std::size_t>& loops) const
  {
    std::vector<Point_3> pts;
    for(std::size_t c : loops) {
      pts.push_back(point(contours_[c].saddle));
      for(vertex_descriptor x : cut_.contour_vertices[c]) pts.push_back(cut_.mesh.point(x));
    }
    return traits_.construct_barycenter_object()(pts);
  }

  const Cut& cut_;
  const Order& order_;
  const std::vector<Vertex_class>& classes_;
  const std::vector<Critical_contour<Mesh> >& contours_;
  const InputVertices input_vertex_;   // by index, like an array
  const Traits& traits_;
  typename Mesh::template Property_map<typename Mesh::Face_index, std::size_t> patch_;
  std::vector<Patch_ends> ends_;
  std::vector<Saddle_patches> saddles_;
  std::unordered_map<std::size_t, std::size_t> saddle_index_;
  std::vector<std::size_t> group_;
  std::vector<bool> contracted_;
};

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
