// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// NumPy arrays in and out: the checks of the arrays given by Python (shape, dtype, finite
// values, indices in range), the triangle mesh built from them, and the mesh and points
// returned to Python. Every check throws CGAL::Reeb_graph_error (ValueError in Python) with a
// message naming the array and the offending row.

#ifndef REEB_GRAPH_PYTHON_MESH_ARRAYS_H
#define REEB_GRAPH_PYTHON_MESH_ARRAYS_H

#include "python_types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace reeb_graph_python {

// The checked contents of V (n x 3 real numbers, finite) and F (m x 3 vertex indices), copied
// with the GIL held so that the mesh can be built without it.
struct Mesh_arrays
{
  std::vector<double> points;        // x, y, z of each vertex
  std::vector<std::size_t> faces;    // three vertex indices per face
  std::size_t number_of_vertices() const { return points.size() / 3; }
};

Mesh_arrays mesh_arrays_from_numpy(const py::handle& V, const py::handle& F);

// build_mesh.cpp: the mesh with vertex i at row i of V and face j at row j of F. Throws when
// the faces are not an oriented manifold: a face using a vertex twice, an edge with two faces
// in the same direction or with more than two faces, a vertex on the border of several fans.
Mesh build_mesh(const Mesh_arrays& arrays);

// One finite real value per vertex, e.g. the scalar function f.
std::vector<double> values_from_numpy(const py::handle& values, std::size_t n, const char* name);

// Vertex indices in [0, n), e.g. geodesic sources; a scalar counts as one index.
std::vector<std::size_t> vertex_indices_from_numpy(const py::handle& indices, std::size_t n, const char* name);

// Exactly three finite numbers, e.g. a direction.
Kernel::Vector_3 vector_from_numpy(const py::handle& vector, const char* name);

py::array_t<double> points_to_numpy(const std::vector<Point>& points);
py::array_t<double> values_to_numpy(const std::vector<double>& values);
py::array_t<std::int64_t> indices_to_numpy(const std::vector<std::int64_t>& indices);

// The vertices and faces of a mesh without removed elements, as (V, F).
py::tuple mesh_to_numpy(const Mesh& mesh);

} // namespace reeb_graph_python

#endif
