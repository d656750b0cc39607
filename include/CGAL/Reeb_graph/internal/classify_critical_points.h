// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 2 of the data flow: classification of every vertex from its link (Banchoff).

#ifndef CGAL_REEB_GRAPH_INTERNAL_CLASSIFY_CRITICAL_POINTS_H
#define CGAL_REEB_GRAPH_INTERNAL_CLASSIFY_CRITICAL_POINTS_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/parallel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <utility>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

struct Vertex_class
{
  Critical_point_type type = Critical_point_type::regular;
  bool on_border = false;
  bool isolated = false;   // no incident face: not part of the surface
  // For the manifold check: whether two halfedges around the vertex are on the border (its
  // faces then form several fans).
  bool several_borders = false;
  int multiplicity = 0;
};

// One link vertex below v and one above (-1 when there is none), for the sweeps of the
// loop-saddle path: when v is not a saddle, all its link below (above) is one run.
struct Link_ends
{
  std::uint32_t lower = std::uint32_t(-1), upper = std::uint32_t(-1);
};

// What the sweep graph of the loop-saddle path reads of the links, gathered by the
// classification while each star is in the cache (walking the stars of the saddles again, one
// in ten vertices of a noisy function, would miss it at every halfedge). Kept apart from the
// classes, which the builder keeps, since only the sweep graph reads it.
struct Vertex_links
{
  std::vector<Link_ends> ends;   // by vertex; a saddle's are not used
  // One link vertex of each sector of each saddle, in rotation order (`saddle_sectors`); the
  // saddles in index order, saddle i's sectors from sector_start[i] to sector_start[i + 1].
  std::vector<std::uint32_t> sector_start{0}, sectors;
};

// What the walks around the vertices met: their halfedges (each one once when every vertex is
// manifold), whether a face they crossed is not a triangle, and whether a vertex met the border
// twice.
struct Vertex_walks
{
  std::size_t halfedges = 0;
  bool non_triangle = false, several_borders = false;
};

// The incoming halfedge of `v` that ends its rotation: for a border vertex the one on the
// border, so that walking around `v` from the next one visits the link as a path.
template <class Mesh>
typename boost::graph_traits<Mesh>::halfedge_descriptor
last_incoming_halfedge(typename boost::graph_traits<Mesh>::vertex_descriptor v, const Mesh& m)
{
  const auto h0 = halfedge(v, m);
  for(auto h : halfedges_around_target(h0, m))
    if(is_border(h, m)) return h;
  return h0;
}

// The sectors of `v`, the maximal runs of its link on one side of its level, in rotation order:
// one link vertex of each. A border vertex's link is a path, from the link vertex after the
// border to the one before it; a closed link starts at a change of side.
template <class Mesh, class Order>
void saddle_sectors(typename boost::graph_traits<Mesh>::vertex_descriptor v, bool on_border, const Mesh& m,
                    const Order& order, std::vector<std::pair<std::size_t, bool> >& link,
                    std::vector<std::uint32_t>& sectors)
{
  const std::size_t iv = v;
  const auto last = on_border ? last_incoming_halfedge(v, m) : halfedge(v, m);
  link.clear();   // (link vertex, whether it is below v)
  for(auto h : halfedges_around_target(last, m)) link.emplace_back(source(h, m), order.less(source(h, m), iv));
  const std::size_t k = link.size();
  auto previous = [k](std::size_t i) { return i == 0 ? k - 1 : i - 1; };
  std::size_t start = 1 % k;   // after the border halfedge, which comes first
  if(!is_border(last, m))
    for(start = 0; start < k && link[start].second == link[previous(start)].second; ++start) {}
  for(std::size_t t = 0, i = start % k; t < k; ++t, i = (i + 1 == k ? 0 : i + 1))
    if(t == 0 || link[i].second != link[previous(i)].second) sectors.push_back(std::uint32_t(link[i].first));
}

// One rotation around v. The halfedges h around v come in link order, and the link edge in
// face(h) joins source(h) to the source of the next halfedge: a sign change when the level of
// v separates them. A border halfedge has no face, so for a border vertex the link is a path
// (the count does not depend on where the rotation starts). Adds what the walk met to `walks`.
template <class Mesh, class Order>
Vertex_class classify_vertex(typename boost::graph_traits<Mesh>::vertex_descriptor v,
                             const Mesh& m, const Order& order, Vertex_walks& walks, Link_ends& ends)
{
  Vertex_class c;
  const auto h0 = halfedge(v, m);
  if(h0 == boost::graph_traits<Mesh>::null_halfedge()) { c.isolated = true; return c; }
  const std::size_t iv = v;
  int changes = 0;
  bool first_lower = false, any_face = false;
  auto h = h0;
  bool h_lower = order.less(std::size_t(source(h, m)), iv);
  do {
    const auto g = next(h, m), h_next = opposite(g, m);
    const bool next_lower = order.less(std::size_t(source(h_next, m)), iv);
    (h_lower ? ends.lower : ends.upper) = std::uint32_t(source(h, m));
    ++walks.halfedges;
    if(is_border(h, m)) {
      if(c.on_border) c.several_borders = walks.several_borders = true;
      c.on_border = true;
    } else {
      if(next(next(g, m), m) != h) walks.non_triangle = true;
      if(!any_face) { first_lower = h_lower; any_face = true; }
      if(h_lower != next_lower) ++changes;
    }
    h = h_next;
    h_lower = next_lower;
  } while(h != h0);
  if(!any_face) { c.isolated = true; return c; }
  if(changes == 0) {
    c.type = first_lower ? Critical_point_type::maximum : Critical_point_type::minimum;
    c.multiplicity = 1;
  } else if(!c.on_border) {
    // A closed link with 2k sign changes: k lower and k upper sectors.
    if(changes > 2) { c.type = Critical_point_type::saddle; c.multiplicity = changes / 2 - 1; }
  } else if(changes >= 2) {
    // A path link with r = changes + 1 runs; the larger side has ceil(r / 2) of them.
    c.type = Critical_point_type::saddle;
    c.multiplicity = (changes + 2) / 2 - 1;
  }
  return c;
}

// Classification of all vertices, indexed by vertex index, and what the sweep graph reads of
// their links when `links` is given; each vertex depends on its star only, and the walks' sums
// do not depend on the ranges, so the parallel version gives the same result.
template <class ConcurrencyTag, class Mesh, class Order>
Vertex_walks classify_vertices(const Mesh& m, const Order& order, std::vector<Vertex_class>& classes,
                               Vertex_links* links = nullptr)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  classes.resize(num_vertices(m));   // every entry is written below
  if(links) links->ends.resize(num_vertices(m));
  std::atomic<std::size_t> halfedges(0);
  std::atomic<bool> non_triangle(false), several_borders(false);
  // The sectors of the saddles of each range, put in index order once all ranges are done. Each
  // range has room for the sectors of a saddle every 8 vertices (a noisy function has one every
  // 10), which costs no page where it is not written, and grows past that.
  struct Range_sectors { std::size_t begin; std::vector<std::uint32_t> start, sectors; };
  std::vector<Range_sectors> ranges;
  std::mutex ranges_mutex;
  for_each_range<ConcurrencyTag>(classes.size(), [&](std::size_t begin, std::size_t end) {
    Vertex_walks walks;
    Range_sectors here{begin, {0}, {}};
    if(links) {
      here.start.reserve((end - begin) / 8 + 1);
      here.sectors.reserve((end - begin) / 2);
    }
    std::vector<std::pair<std::size_t, bool> > link;
    for(std::size_t i = begin; i != end; ++i) {
      const vertex_descriptor v{typename Mesh::size_type(i)};
      Link_ends e;
      const Vertex_class& c = classes[i] = classify_vertex(v, m, order, walks, e);
      if(!links) continue;
      links->ends[i] = e;
      if(c.type != Critical_point_type::saddle) continue;
      saddle_sectors(v, c.on_border, m, order, link, here.sectors);
      here.start.push_back(std::uint32_t(here.sectors.size()));
    }
    halfedges += walks.halfedges;
    if(walks.non_triangle) non_triangle = true;
    if(walks.several_borders) several_borders = true;
    if(!links) return;
    std::lock_guard<std::mutex> lock(ranges_mutex);
    ranges.push_back(std::move(here));
  });
  if(links) {
    std::sort(ranges.begin(), ranges.end(), [](const Range_sectors& a, const Range_sectors& b) { return a.begin < b.begin; });
    if(ranges.empty()) ranges.push_back(Range_sectors{0, {0}, {}});   // no vertex
    // The first range's arrays, moved, take the others' after them.
    links->sector_start = std::move(ranges.front().start);
    links->sectors = std::move(ranges.front().sectors);
    for(std::size_t i = 1; i < ranges.size(); ++i) {
      const Range_sectors& r = ranges[i];
      const std::uint32_t offset = links->sector_start.back();
      for(std::size_t k = 1; k < r.start.size(); ++k) links->sector_start.push_back(offset + r.start[k]);
      links->sectors.insert(links->sectors.end(), r.sectors.begin(), r.sectors.end());
    }
  }
  Vertex_walks walks;
  walks.halfedges = halfedges;
  walks.non_triangle = non_triangle;
  walks.several_borders = several_borders;
  return walks;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
