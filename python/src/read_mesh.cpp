// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// read_mesh(path): the package's reader, its repairs reported as Python warnings.

#include "bindings.h"
#include "mesh_arrays.h"

#include <CGAL/Reeb_graph/IO/read_mesh.h>

#include <cstdint>
#include <vector>

namespace reeb_graph_python {

py::tuple read_mesh(const std::string& path)
{
  Mesh mesh;
  CGAL::Mesh_input_report report;
  {
    py::gil_scoped_release release;
    report = CGAL::read_mesh_for_reeb_graph(path, mesh);
  }
  for(const std::string& warning : report.warnings) {
    const std::string message = path + ": " + warning;
    if(PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 2) != 0) throw py::error_already_set();
  }
  const auto input_id = mesh.property_map<Vertex, std::size_t>("v:input_id").first;
  std::vector<std::int64_t> file_id;
  file_id.reserve(mesh.number_of_vertices());
  for(Vertex v : mesh.vertices()) file_id.push_back(std::int64_t(input_id[v]));
  const py::tuple VF = mesh_to_numpy(mesh);
  return py::make_tuple(VF[0], VF[1], indices_to_numpy(file_id));
}

} // namespace reeb_graph_python
