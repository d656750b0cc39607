// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The 3D embedding of the Reeb graph and the critical loops as OBJ polylines.

#ifndef CGAL_REEB_GRAPH_IO_WRITE_POLYLINES_H
#define CGAL_REEB_GRAPH_IO_WRITE_POLYLINES_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/Reeb_graph_builder.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/number_utils.h>

#include <cstddef>
#include <iterator>
#include <limits>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {

namespace Reeb_graph_internal {

template <class Point>
void write_obj_vertex(std::ostream& os, const Point& p)
{
  os << "v " << to_double(p.x()) << ' ' << to_double(p.y()) << ' ' << to_double(p.z()) << '\n';
}

} // namespace Reeb_graph_internal

/*!
\ingroup PkgReebGraphRef
writes `polylines` (a range of ranges of points with `x()`, `y()`, `z()`) as an OBJ file: the
`v` lines of all points, then one `l` line per polyline with at least two points, in order.
A polyline whose last point equals its first is written closed (its `l` line ends with the
index it starts with). `names`, when not empty, gives each polyline an `o` line before its
`l` line.
*/
template <class PolylineRange>
void write_polylines_obj(std::ostream& os, const PolylineRange& polylines, const std::vector<std::string>& names = {})
{
  const auto precision = os.precision(std::numeric_limits<double>::max_digits10);
  std::vector<std::vector<std::size_t> > lines;
  std::size_t next = 1;
  for(const auto& poly : polylines) {
    const std::vector<std::decay_t<decltype(*std::begin(poly))> > pts(std::begin(poly), std::end(poly));
    const bool closed = pts.size() >= 3 && pts.front() == pts.back();
    lines.emplace_back();
    const std::size_t first = next;
    for(std::size_t k = 0; k + (closed ? 1 : 0) < pts.size(); ++k) {
      Reeb_graph_internal::write_obj_vertex(os, pts[k]);
      lines.back().push_back(next++);
    }
    if(closed) lines.back().push_back(first);
  }
  std::size_t i = 0;
  for(const auto& l : lines) {
    if(l.size() >= 2) {
      if(i < names.size()) os << "o " << names[i] << '\n';
      os << 'l';
      for(std::size_t k : l) os << ' ' << k;
      os << '\n';
    }
    ++i;
  }
  os.precision(precision);
}

/*!
\ingroup PkgReebGraphRef
writes the 3D embedding of `rg` as an OBJ file: first one `v` line per node, in node order
(node `I` is OBJ vertex `I + 1`), then for each arc, in the order of `edges(rg)`, the `v` lines
of the inner points of its `embedding` and one `l` line from its lower node through these
points to its upper node.
*/
template <class ReebGraph>
void write_reeb_graph_embedding_obj(std::ostream& os, const ReebGraph& rg)
{
  const auto precision = os.precision(std::numeric_limits<double>::max_digits10);
  os << "# Reeb graph embedding: " << num_vertices(rg) << " nodes (the first vertices), " << num_edges(rg)
     << " arcs (one l line each)\n";
  for(auto v : make_range(vertices(rg))) Reeb_graph_internal::write_obj_vertex(os, rg[v].point);
  std::size_t next = num_vertices(rg) + 1;
  for(auto e : make_range(edges(rg))) {
    const auto& poly = rg[e].embedding;
    os << "# arc " << rg[e].patch << ": node " << std::size_t(source(e, rg)) << " -> node "
       << std::size_t(target(e, rg)) << '\n';
    std::vector<std::size_t> ids{std::size_t(source(e, rg)) + 1};
    for(std::size_t k = 1; k + 1 < poly.size(); ++k) {
      Reeb_graph_internal::write_obj_vertex(os, poly[k]);
      ids.push_back(next++);
    }
    ids.push_back(std::size_t(target(e, rg)) + 1);
    os << 'l';
    for(std::size_t k : ids) os << ' ' << k;
    os << '\n';
  }
  os.precision(precision);
}

/*!
\ingroup PkgReebGraphRef
writes the critical contours of the last computation of `builder` as an OBJ file: one
polyline per contour `i < builder.number_of_critical_contours()`, in order, named
`o contour_I_saddle_S` (`S` the input vertex index of its saddle), from
`builder.critical_contour_polyline(i)`; loops are written closed.
*/
template <class TriangleMesh, class Traits, class ConcurrencyTag>
void write_critical_loops_obj(std::ostream& os, const Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>& builder)
{
  typedef typename Reeb_graph_builder<TriangleMesh, Traits, ConcurrencyTag>::Point_3 Point_3;
  std::vector<std::vector<Point_3> > polylines;
  std::vector<std::string> names;
  for(std::size_t i = 0; i < builder.number_of_critical_contours(); ++i) {
    polylines.push_back(builder.critical_contour_polyline(i));
    names.push_back("contour_" + std::to_string(i) + "_saddle_" + std::to_string(builder.critical_contour_saddle(i)));
  }
  os << "# " << polylines.size() << " critical contours of the Reeb graph (loops and border arcs through saddles)\n";
  write_polylines_obj(os, polylines, names);
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_WRITE_POLYLINES_H
