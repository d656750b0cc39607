// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The functions of the extension module _reeb_graph, one file each (module.cpp binds them).
// Each checks its arguments with the GIL held, releases it for the computation and builds
// its NumPy results with it again. The Python package reeb_graph wraps them.

#ifndef REEB_GRAPH_PYTHON_BINDINGS_H
#define REEB_GRAPH_PYTHON_BINDINGS_H

#include "python_types.h"

#include <string>

namespace reeb_graph_python {

// read_mesh.cpp: (V, F, file_id) of a mesh file, read and repaired by read_mesh_for_reeb_graph();
// its warnings become Python UserWarnings.
py::tuple read_mesh(const std::string& path);

// scalar_functions.cpp: one value per vertex (a float64 array).
py::array_t<double> height(const py::handle& V, const py::handle& F, const py::handle& direction);
py::array_t<double> geodesic(const py::handle& V, const py::handle& F, const py::handle& sources,
                             const std::string& mode);
py::array_t<double> harmonic(const py::handle& V, const py::handle& F, const py::handle& minima,
                             const py::handle& maxima, const std::string& weights);
py::array_t<double> eigenfunction(const py::handle& V, const py::handle& F, long long k, bool generalized,
                                  const std::string& mass);

// reeb_graph_computation.cpp: the graph (and, when asked, the segmentation) as a dict of arrays.
// persistence < 0: no simplification; persistence_percent: persistence is a percentage of the
// value range of the graph.
py::dict compute(const py::handle& V, const py::handle& F, const py::handle& f, double persistence,
                 bool persistence_percent, const std::string& contouring, bool with_segmentation);

// build_mesh.cpp, for the tests: whether the mesh built from (V, F) passes
// CGAL::is_valid_polygon_mesh() (every halfedge link consistent).
bool built_mesh_is_valid(const py::handle& V, const py::handle& F);

} // namespace reeb_graph_python

#endif
