// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 of the data flow: trace, from each saddle, the component of its level set that
// passes through it. Read-only on the mesh; saddles are independent of each other.

#ifndef CGAL_REEB_GRAPH_INTERNAL_TRACE_CRITICAL_CONTOURS_H
#define CGAL_REEB_GRAPH_INTERNAL_TRACE_CRITICAL_CONTOURS_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/classify_critical_points.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// One critical loop (or, on a surface with border, a critical arc) of a saddle: the level
// curve that leaves the saddle through the star face of `first_germ` and either comes back
// through the star face of `last_germ` or ends on the border.
template <class Mesh>
struct Critical_contour
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  std::size_t saddle = 0;
  halfedge_descriptor first_germ;          // incoming at the saddle; its face is the first face
  halfedge_descriptor last_germ;           // incoming at the saddle; valid when `closed`
  std::vector<halfedge_descriptor> crossed;// crossed edges in order, each seen from the face just left
  bool closed = false;
};

// A germ is a star face whose two link vertices lie on both sides of the saddle's level;
// it is named by its incoming halfedge h at the saddle (face(h) is the star face).
template <class Mesh, class Order>
bool is_germ(typename boost::graph_traits<Mesh>::halfedge_descriptor h, const Mesh& m,
             const Order& order)
{
  if(is_border(h, m)) return false;
  const std::size_t s = target(h, m);
  return order.less(source(h, m), s) != order.less(target(next(h, m), m), s);
}

// Follows the level of saddle `s` from the crossed halfedge `g` (oriented inside the current
// face) across faces until it comes back to `s` or leaves the surface through the border.
template <class Mesh, class Order>
void follow_level(Critical_contour<Mesh>& c, typename boost::graph_traits<Mesh>::halfedge_descriptor g,
                  const Mesh& m, const Order& order)
{
  const std::size_t s = c.saddle;
  const std::size_t max_steps = num_halfedges(m);   // a guard against corrupted connectivity
  for(std::size_t step = 0; step < max_steps; ++step) {
    c.crossed.push_back(g);
    const auto o = opposite(g, m);
    if(is_border(o, m)) { c.closed = false; return; }
    const auto n = next(o, m);
    const std::size_t apex = target(n, m);
    if(apex == s) { c.closed = true; c.last_germ = n; return; }
    // The level leaves face(o) through the edge whose ends are on both sides of it.
    const bool apex_lower = order.less(apex, s);
    const bool src_lower = order.less(std::size_t(source(o, m)), s);
    g = (apex_lower == src_lower) ? n : next(n, m);
  }
  throw Reeb_graph_error("a critical contour does not close: the mesh connectivity is inconsistent");
}

// All critical contours of saddle `s`, appended to `out`. Every germ is used by exactly one
// contour end: a loop leaves by one germ and returns by another; an arc ending on the border
// uses one germ only.
template <class Mesh, class Order>
void trace_saddle_contours(typename boost::graph_traits<Mesh>::vertex_descriptor s, const Mesh& m,
                           const Order& order, std::vector<Critical_contour<Mesh> >& out)
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  std::vector<halfedge_descriptor> germs;
  for(auto h : halfedges_around_target(last_incoming_halfedge(s, m), m))
    if(is_germ(h, m, order)) germs.push_back(h);
  std::vector<bool> used(germs.size(), false);
  for(std::size_t i = 0; i < germs.size(); ++i) {
    if(used[i]) continue;
    used[i] = true;
    Critical_contour<Mesh> c;
    c.saddle = s;
    c.first_germ = germs[i];
    follow_level(c, prev(germs[i], m), m, order);
    if(c.closed) {
      const auto it = std::find(germs.begin(), germs.end(), c.last_germ);
      CGAL_assertion(it != germs.end());
      used[std::size_t(it - germs.begin())] = true;
    }
    out.push_back(std::move(c));
  }
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
