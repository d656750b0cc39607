// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The hierarchy of segmentations and adjacency graphs obtained by processing the saddles
// one at a time (paper, sections 2.3 and 4.2).

#ifndef CGAL_REEB_GRAPH_REEB_GRAPH_HIERARCHY_H
#define CGAL_REEB_GRAPH_REEB_GRAPH_HIERARCHY_H

#include <CGAL/Reeb_graph/Reeb_graph_builder.h>
#include <CGAL/Reeb_graph/Reeb_graph_persistence.h>
#include <CGAL/Reeb_graph/internal/patch_topology.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// A region of the mesh cut along the critical loops of the saddles processed so far.
struct Reeb_graph_hierarchy_region
{
  /// the number of faces of the cut mesh in the region
  std::size_t faces = 0;
  /// the number of its boundary components, mesh border included
  std::size_t boundary_components = 0;
  /// the number of its boundary components that run along critical loops
  std::size_t critical_boundary_components = 0;
  /// its genus (a region meets itself at a saddle through separate fans, as if the saddle were duplicated)
  long genus = 0;
  /// its area
  double area = 0;
};

/// \ingroup PkgReebGraphRef
/// A node of the adjacency graph A_k: a critical point (the extrema, and the saddles
/// processed so far) or a region.
struct Reeb_graph_hierarchy_node
{
  /// whether the node is a region (`true`) or a critical point
  bool is_region = false;
  std::size_t id = 0;   ///< input vertex index of a critical point, or region index
  /// the type of a critical point; `regular` for a region
  Critical_point_type type = Critical_point_type::regular;
};

/// \ingroup PkgReebGraphRef
/// The adjacency graph A_k: an arc from each region to the critical points that bound it from
/// above and from each critical point to the regions above it. Once all saddles are
/// processed, each region has one arc in and one out, and contracting the regions (and the
/// saddles with one arc in and one out) gives the Reeb graph.
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, Reeb_graph_hierarchy_node>
    Reeb_graph_adjacency_graph;

/// \ingroup PkgReebGraphRef
/// What the visitor sees after each processed saddle.
struct Reeb_graph_hierarchy_step
{
  std::size_t step = 0;          ///< 1 for the first processed saddle
  std::size_t saddle = 0;        ///< input vertex index of the saddle just processed
  /// the regions of the mesh cut along the critical loops of the saddles processed so far
  std::vector<Reeb_graph_hierarchy_region> regions;
  /// the adjacency graph A_k: its first `regions.size()` nodes are the regions, in order
  Reeb_graph_adjacency_graph adjacency;
};

/*!
\ingroup PkgReebGraphRef
A model of the concept `ReebGraphHierarchyVisitor` that does nothing; derive from it to
override what you need.
*/
struct Reeb_graph_hierarchy_default_visitor
{
  /// called after the saddle of each step has been processed
  void after_saddle(const Reeb_graph_hierarchy_step&) {}
};

/// \ingroup PkgReebGraphRef
/// The saddles of the last computation of `builder` in increasing order of function value
/// (the paper's default hierarchy; only the saddles are sorted).
template <class Builder>
std::vector<std::size_t> saddles_by_value(const Builder& builder)
{ return builder.saddles_by_value(); }

/// \ingroup PkgReebGraphRef
/// The saddles of the last computation of `builder` by decreasing persistence (paper, section
/// 4.2): a saddle takes the largest persistence of the pairs of `rg` it belongs to; saddles
/// that are not nodes, or in no pair, come last. Ties are broken by function value.
template <class Builder, class ReebGraph>
std::vector<std::size_t> saddles_by_persistence(const Builder& builder, const ReebGraph& rg)
{
  std::unordered_map<std::size_t, double> persistence;
  for(const auto& pair : compute_persistence_pairs(rg))
    for(auto node : {pair.birth, pair.death})
      if(rg[node].type == Critical_point_type::saddle) {
        double& p = persistence[rg[node].vertex_index];
        p = (std::max)(p, pair.persistence);
      }
  std::vector<std::size_t> order = builder.saddles_by_value();
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto pa = persistence.find(a), pb = persistence.find(b);
    const double xa = pa == persistence.end() ? -1 : pa->second, xb = pb == persistence.end() ? -1 : pb->second;
    return xa > xb;
  });
  return order;
}

namespace Reeb_graph_internal {

// Union-find with undo: union by size, no path compression, so that the last unions can be
// taken back in reverse order.
class Undoable_union_find
{
public:
  explicit Undoable_union_find(std::size_t n) : parent_(n), size_(n, 1)
  { for(std::size_t i = 0; i < n; ++i) parent_[i] = i; }
  std::size_t find(std::size_t x) const { while(parent_[x] != x) x = parent_[x]; return x; }
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) { history_.push_back(none); return; }
    if(size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a; size_[a] += size_[b];
    history_.push_back(b);
  }
  void undo()
  {
    const std::size_t b = history_.back();
    history_.pop_back();
    if(b == none) return;
    const std::size_t a = parent_[b];
    size_[a] -= size_[b]; parent_[b] = b;
  }
private:
  std::vector<std::size_t> parent_, size_, history_;
};

} // namespace Reeb_graph_internal

/*!
\ingroup PkgReebGraphRef
replays the last computation of `builder` one saddle at a time, in `saddle_order` (input
vertex indices of all the saddles, each once; `saddles_by_value(builder)`,
`saddles_by_persistence(builder, rg)` or any user order), and calls `visitor.after_saddle(step)` after each one with the regions of the mesh cut
along the critical loops of the saddles processed so far and the adjacency graph A_k. The
mesh is cut once: the regions of step k are the patches of the full cut merged, with a
union-find, across the contours of the saddles not yet processed. On a closed surface the
regions' topology is summed from the patches, O(patches + saddles) per step; with a border the
boundary cycles are walked on the mesh, O(mesh size) per step.
*/
template <class Builder, class Visitor>
void compute_reeb_graph_hierarchy(const Builder& builder, const std::vector<std::size_t>& saddle_order,
                                  Visitor& visitor)
{
  using Reeb_graph_internal::none;
  const auto& assembly = builder.assembly();
  const auto& cut = builder.cut();
  std::unordered_map<std::size_t, std::size_t> saddle_index;
  for(std::size_t i = 0; i < assembly.saddles.size(); ++i) saddle_index[assembly.saddles[i].saddle] = i;
  if(saddle_order.size() != assembly.saddles.size())
    throw Reeb_graph_error("the saddle order must list every saddle once");
  std::vector<const Reeb_graph_internal::Saddle_patches*> order;
  for(std::size_t s : saddle_order) {
    auto it = saddle_index.find(s);
    if(it == saddle_index.end()) throw Reeb_graph_error("the saddle order lists a vertex that is not a saddle");
    order.push_back(&assembly.saddles[it->second]);
  }
  // Merge across every saddle, last processed first; undoing the merges in reverse order
  // then cuts along the saddles in the processing order.
  const std::size_t patches = assembly.patch_ends.size();
  Reeb_graph_internal::Undoable_union_find uf(patches);
  std::vector<std::size_t> unions(order.size());
  for(std::size_t k = order.size(); k-- > 0;) {
    const auto& sp = *order[k];
    std::size_t first = sp.below.empty() ? sp.above[0] : sp.below[0];
    for(std::size_t p : sp.below) uf.unite(first, p);
    for(std::size_t p : sp.above) uf.unite(first, p);
    unions[k] = sp.below.size() + sp.above.size();
  }
  // The extrema, each with the patch it lies in.
  struct Extremum { std::size_t vertex, patch; bool minimum; };
  std::vector<Extremum> extrema;
  for(std::size_t p = 0; p < patches; ++p) {
    const auto& ends = assembly.patch_ends[p];
    if(!saddle_index.count(ends.lower)) extrema.push_back({ends.lower, p, true});
    if(!saddle_index.count(ends.upper)) extrema.push_back({ends.upper, p, false});
  }

  // What the regions are made of, measured once on the full cut: per patch its faces, area,
  // Euler characteristic and, per saddle, the boundary cycles its contours leave on the
  // patches. On a closed surface every boundary cycle runs along one saddle's contour, so the
  // topology of a region at any step is a sum over its patches (plus 1 - #contours for each
  // saddle not yet processed inside it: the Euler characteristic of gluing across it).
  const auto& mesh = cut.mesh;
  auto saddle_of_edge = [&](typename Builder::Cut_mesh::Edge_index e) {
    const auto h = halfedge(e, mesh);
    const auto v = std::size_t(target(h, mesh)) >= cut.input_vertices ? target(h, mesh) : source(h, mesh);
    return cut.key(v);
  };
  std::vector<std::vector<std::size_t> > cycles_of_saddle(assembly.saddles.size());
  bool closed = true;
  const auto raw = Reeb_graph_internal::compute_region_topology(
      mesh, patches, [&](typename Builder::Cut_mesh::Face_index f) { return builder.cut_patch_of_face(f); },
      [&](typename Builder::Cut_mesh::Edge_index e) { return bool(cut.is_contour[e]); }, false,
      [&](std::size_t patch, typename Builder::Cut_mesh::Halfedge_index h) {
        if(!cut.is_contour[edge(h, mesh)]) { closed = false; return; }
        cycles_of_saddle[saddle_index.at(saddle_of_edge(edge(h, mesh)))].push_back(patch);
      });
  for(auto h : halfedges(mesh)) if(is_border(h, mesh)) { closed = false; break; }
  std::vector<long> contours_of_saddle(assembly.saddles.size(), 0);
  for(std::size_t c = 0; c < builder.number_of_critical_contours(); ++c)
    ++contours_of_saddle[saddle_index.at(builder.critical_contour_saddle(c))];

  std::vector<bool> processed(assembly.saddles.size(), false);
  std::vector<std::size_t> cycles_of_patch(patches, 0), region_of_patch(patches);
  for(std::size_t k = 0; k < order.size(); ++k) {
    for(std::size_t u = 0; u < unions[k]; ++u) uf.undo();
    const std::size_t s = saddle_index.at(order[k]->saddle);
    processed[s] = true;
    for(std::size_t p : cycles_of_saddle[s]) ++cycles_of_patch[p];
    // Compact region ids, in the order of the patches.
    std::unordered_map<std::size_t, std::size_t> region_of_root;
    for(std::size_t p = 0; p < patches; ++p)
      region_of_patch[p] = region_of_root.emplace(uf.find(p), region_of_root.size()).first->second;
    Reeb_graph_hierarchy_step step;
    step.step = k + 1;
    step.saddle = order[k]->saddle;
    step.regions.assign(region_of_root.size(), Reeb_graph_hierarchy_region());
    if(closed) {
      std::vector<long> euler(region_of_root.size(), 0);
      for(std::size_t p = 0; p < patches; ++p) {
        Reeb_graph_hierarchy_region& r = step.regions[region_of_patch[p]];
        r.faces += raw[p].faces;
        r.area += raw[p].area;
        r.boundary_components += cycles_of_patch[p];
        euler[region_of_patch[p]] += raw[p].euler_characteristic();
      }
      for(std::size_t j = 0; j < assembly.saddles.size(); ++j)
        if(!processed[j]) {
          const auto& sp = assembly.saddles[j];
          euler[region_of_patch[sp.below.empty() ? sp.above[0] : sp.below[0]]] += 1 - contours_of_saddle[j];
        }
      for(std::size_t r = 0; r < euler.size(); ++r) {
        Reeb_graph_hierarchy_region& region = step.regions[r];
        region.critical_boundary_components = region.boundary_components;
        region.genus = (2 - euler[r] - long(region.boundary_components)) / 2;
      }
    } else {
      // With a border, cycles mix border and contour pieces: walk them on the mesh cut along
      // the contours of the processed saddles only.
      const auto topology = Reeb_graph_internal::compute_region_topology(
          mesh, region_of_root.size(),
          [&](typename Builder::Cut_mesh::Face_index f) { return region_of_patch[builder.cut_patch_of_face(f)]; },
          [&](typename Builder::Cut_mesh::Edge_index e) {
            return bool(cut.is_contour[e]) && processed[saddle_index.at(saddle_of_edge(e))];
          }, true, [](std::size_t, auto) {});
      for(std::size_t r = 0; r < topology.size(); ++r) {
        const auto& t = topology[r];
        step.regions[r] = {t.faces, t.boundary_cycles, t.cut_boundary_cycles, t.genus(), t.area};
      }
    }
    // A_k: regions first, then the critical points.
    Reeb_graph_adjacency_graph& A = step.adjacency;
    for(std::size_t r = 0; r < region_of_root.size(); ++r) A[add_vertex(A)] = {true, r, Critical_point_type::regular};
    auto add_point = [&A](std::size_t v, Critical_point_type t) {
      const auto d = add_vertex(A);
      A[d] = {false, v, t};
      return d;
    };
    for(const Extremum& e : extrema) {
      if(e.minimum) add_edge(add_point(e.vertex, Critical_point_type::minimum), region_of_patch[e.patch], A);
      else add_edge(region_of_patch[e.patch], add_point(e.vertex, Critical_point_type::maximum), A);
    }
    for(std::size_t j = 0; j <= k; ++j) {
      const auto d = add_point(order[j]->saddle, Critical_point_type::saddle);
      std::vector<std::size_t> below, above;
      for(std::size_t p : order[j]->below) below.push_back(region_of_patch[p]);
      for(std::size_t p : order[j]->above) above.push_back(region_of_patch[p]);
      for(auto* side : {&below, &above}) {
        std::sort(side->begin(), side->end());
        side->erase(std::unique(side->begin(), side->end()), side->end());
      }
      for(std::size_t r : below) add_edge(r, d, A);
      for(std::size_t r : above) add_edge(d, r, A);
    }
    visitor.after_saddle(step);
  }
}

} // namespace CGAL

#endif
