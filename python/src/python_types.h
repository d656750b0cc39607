// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The types shared by the files of the Python module: the mesh is a Surface_mesh over the
// Epick kernel, vertex i being row i of the NumPy array of points.

#ifndef REEB_GRAPH_PYTHON_TYPES_H
#define REEB_GRAPH_PYTHON_TYPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace reeb_graph_python {

namespace py = pybind11;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;

} // namespace reeb_graph_python

#endif
