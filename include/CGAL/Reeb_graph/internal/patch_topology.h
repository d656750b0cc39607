// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Topology of the regions of a labelled mesh: faces with one label form one region, and a
// region meets itself at a vertex only through separate fans (as if the vertex were
// duplicated, which is how the paper treats a saddle inside a junction).

#ifndef CGAL_REEB_GRAPH_INTERNAL_PATCH_TOPOLOGY_H
#define CGAL_REEB_GRAPH_INTERNAL_PATCH_TOPOLOGY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

struct Region_topology
{
  std::size_t faces = 0, boundary_halfedges = 0, interior_vertices = 0;
  std::size_t boundary_cycles = 0;       // all boundary components
  std::size_t cut_boundary_cycles = 0;   // those that run along a critical loop
  double area = 0;

  // V - E + F with E = (3F + B) / 2 and V = interior vertices + one per boundary halfedge
  // (each fan of the region at a boundary vertex ends with one boundary halfedge).
  long euler_characteristic() const
  { return long(interior_vertices) + (long(boundary_halfedges) - long(faces)) / 2; }
  long genus() const { return (2 - euler_characteristic() - long(boundary_cycles)) / 2; }
};

// `label(f)` gives the region of face f in [0, regions); `is_cut(e)` whether an edge lies on
// a critical loop. Regions are bounded by the mesh border and by the edges between faces of
// different labels; with `cut_is_boundary`, also by the cut edges between faces of one label
// (a region that meets itself along a critical loop, as in the hierarchy).
// `on_cycle(region, h)` is called with one halfedge of each boundary cycle.
template <class Mesh, class FaceLabel, class IsCut, class OnCycle>
std::vector<Region_topology> compute_region_topology(const Mesh& m, std::size_t regions,
                                                     const FaceLabel& label, const IsCut& is_cut,
                                                     bool cut_is_boundary, const OnCycle& on_cycle)
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  std::vector<Region_topology> out(regions);
  auto region_boundary = [&](halfedge_descriptor h) {   // h's face is in a region it bounds
    const auto o = opposite(h, m);
    return is_border(o, m) || label(face(o, m)) != label(face(h, m)) || (cut_is_boundary && is_cut(edge(h, m)));
  };
  for(auto f : faces(m)) {
    Region_topology& r = out[label(f)];
    ++r.faces;
    const auto h = halfedge(f, m);
    const auto& p = m.point(source(h, m));
    const auto& q = m.point(target(h, m));
    const auto& s = m.point(target(next(h, m), m));
    r.area += std::sqrt((std::max)(0., to_double(CGAL::squared_area(p, q, s))));
  }
  for(auto v : vertices(m)) {
    if(halfedge(v, m) == boost::graph_traits<Mesh>::null_halfedge()) continue;
    bool interior = true;
    std::size_t l = std::size_t(-1);
    for(auto h : halfedges_around_target(halfedge(v, m), m)) {
      if(is_border(h, m) || region_boundary(h)) { interior = false; break; }
      l = label(face(h, m));
    }
    if(interior) ++out[l].interior_vertices;
  }
  std::vector<bool> visited(num_halfedges(m), false);
  for(auto h : halfedges(m)) {
    if(is_border(h, m) || !region_boundary(h)) continue;
    Region_topology& r = out[label(face(h, m))];
    ++r.boundary_halfedges;
    if(visited[std::size_t(h)]) continue;
    // Walk the boundary cycle: from each boundary halfedge, turn around its target inside
    // the region until the next boundary halfedge.
    bool cut = false;
    halfedge_descriptor g = h;
    do {
      visited[std::size_t(g)] = true;
      cut = cut || is_cut(edge(g, m));
      halfedge_descriptor n = next(g, m);
      while(!region_boundary(n)) n = next(opposite(n, m), m);
      g = n;
    } while(g != h);
    ++r.boundary_cycles;
    if(cut) ++r.cut_boundary_cycles;
    on_cycle(label(face(h, m)), h);
  }
  return out;
}

template <class Mesh, class FaceLabel, class IsCut>
std::vector<Region_topology> compute_region_topology(const Mesh& m, std::size_t regions,
                                                     const FaceLabel& label, const IsCut& is_cut)
{
  return compute_region_topology(m, regions, label, is_cut, false, [](std::size_t, auto) {});
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
