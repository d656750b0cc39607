// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Reeb graph as JSON: the schema of the command-line tool.

#ifndef CGAL_REEB_GRAPH_IO_WRITE_JSON_H
#define CGAL_REEB_GRAPH_IO_WRITE_JSON_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/mesh_topology.h>
#include <CGAL/number_utils.h>


#include <cstddef>
#include <limits>
#include <ostream>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
writes `rg` as JSON: `{"mesh": {...}, "nodes": [...], "arcs": [...], "loops": L}`. Node
`vertex` ids are `file_id[vertex_index]` (the vertex's index in the input file) when
`file_id` is not empty, and `vertex_index` otherwise.
*/
template <class ReebGraph>
void write_reeb_graph_json(std::ostream& os, const ReebGraph& rg, const Mesh_topology& topology,
                           const std::vector<std::size_t>& file_id = {})
{
  const auto precision = os.precision(std::numeric_limits<double>::max_digits10);
  os << "{\"mesh\": {\"vertices\": " << topology.vertices << ", \"faces\": " << topology.faces
     << ", \"components\": " << topology.components << ", \"boundary_loops\": " << topology.boundary_loops
     << ", \"genus\": " << topology.genus << "},\n \"nodes\": [";
  std::size_t i = 0;
  for(auto v : make_range(vertices(rg))) {
    const auto& n = rg[v];
    os << (i++ ? ",\n  " : "\n  ") << "{\"id\": " << std::size_t(v) << ", \"vertex\": "
       << (file_id.empty() ? n.vertex_index : file_id[n.vertex_index]) << ", \"type\": \"" << to_string(n.type)
       << "\", \"value\": " << to_double(n.value) << ", \"multiplicity\": " << n.multiplicity
       << ", \"on_border\": " << (n.on_border ? "true" : "false") << ", \"point\": [" << to_double(n.point.x())
       << ", " << to_double(n.point.y()) << ", " << to_double(n.point.z()) << "]}";
  }
  os << "],\n \"arcs\": [";
  i = 0;
  for(auto e : make_range(edges(rg)))
    os << (i++ ? ",\n  " : "\n  ") << "{\"source\": " << std::size_t(source(e, rg)) << ", \"target\": "
       << std::size_t(target(e, rg)) << ", \"patch\": " << rg[e].patch << "}";
  os << "],\n \"loops\": " << number_of_loops(rg) << "}\n";
  os.precision(precision);
}

} // namespace CGAL

#endif
