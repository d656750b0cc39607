// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertex adjacency in compressed rows, for the sweeps over the vertices (the graph's join
// and split sweeps, the pruning, the scalar functions' graph searches).

#ifndef CGAL_REEB_GRAPH_INTERNAL_VERTEX_ADJACENCY_H
#define CGAL_REEB_GRAPH_INTERNAL_VERTEX_ADJACENCY_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// The vertex adjacency of `tm` by vertex index, in compressed rows: the neighbours of vertex i
// are neighbour[offset[i]] .. neighbour[offset[i+1]-1], in the order of halfedges(tm). Built from
// all halfedges, so it is also complete around non-manifold vertices.
struct Vertex_adjacency
{
  std::vector<std::uint32_t> offset;      // 32 bits: half the memory traffic of the sweeps
  std::vector<std::uint32_t> neighbour;
  std::size_t size() const { return offset.empty() ? 0 : offset.size() - 1; }
};

// The neighbours of every vertex, the vertices numbered by `number(v)` in [0, n).
template <class TriangleMesh, class Number>
Vertex_adjacency numbered_vertex_adjacency(const TriangleMesh& tm, const Number& number, std::size_t n)
{
  if(2 * double(num_edges(tm)) >= double((std::numeric_limits<std::uint32_t>::max)()))
    throw Reeb_graph_error("the mesh has too many edges for 32-bit adjacency lists");
  Vertex_adjacency a;
  a.offset.assign(n + 1, 0);
  // The ends of every edge, numbered once for both passes.
  std::vector<std::array<std::uint32_t, 2> > ends;
  ends.reserve(num_edges(tm));
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    ends.push_back({std::uint32_t(number(source(h, tm))), std::uint32_t(number(target(h, tm)))});
    ++a.offset[ends.back()[0] + 1];
    ++a.offset[ends.back()[1] + 1];
  }
  for(std::size_t i = 0; i < n; ++i) a.offset[i + 1] += a.offset[i];
  a.neighbour.resize(a.offset[n]);
  std::vector<std::uint32_t> fill(a.offset.begin(), a.offset.end() - 1);
  for(const auto& st : ends) {
    a.neighbour[fill[st[0]]++] = st[1];
    a.neighbour[fill[st[1]]++] = st[0];
  }
  return a;
}

template <class TriangleMesh, class VertexIndexMap>
Vertex_adjacency vertex_adjacency(const TriangleMesh& tm, VertexIndexMap vim, std::size_t n)
{
  return numbered_vertex_adjacency(tm, [vim](auto v) { return static_cast<std::size_t>(get(vim, v)); }, n);
}

// The connected components (through edges) of the vertices, by vertex index, numbered in
// the order of their smallest vertex index. Returns the number of components.
inline std::size_t vertex_components(const Vertex_adjacency& adj, std::vector<std::size_t>& component)
{
  const std::size_t n = adj.size();
  const std::size_t none = (std::numeric_limits<std::size_t>::max)();
  component.assign(n, none);
  std::size_t nc = 0;
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < n; ++s) {
    if(component[s] != none) continue;
    component[s] = nc;
    stack.push_back(s);
    while(!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for(std::size_t k = adj.offset[i]; k < adj.offset[i + 1]; ++k) {
        const std::size_t j = adj.neighbour[k];
        if(component[j] == none) { component[j] = nc; stack.push_back(j); }
      }
    }
    ++nc;
  }
  return nc;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
