// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The benchmark's mesh type and its meshes: the generated torus, the shared meshes read from
// files, Loop subdivision.

#ifndef REEB_GRAPH_BENCHMARK_MESHES_H
#define REEB_GRAPH_BENCHMARK_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cstddef>
#include <functional>
#include <string>

namespace bench {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Mesh::Property_map<Vertex, double> Scalar_map;

// A torus whose tube radius varies along the ring, as an a x b grid of near-equilateral
// triangles; n = a * b vertices, vertex i*b + j at angles (2 pi i / a, 2 pi j / b).
Mesh make_torus(std::size_t target_n);

// Reads a mesh file; false with the reason in `why` when it cannot be read or has no faces.
bool load_mesh(const std::string& path, Mesh& m, std::string& why);

void loop_subdivide_once(Mesh& m);

// A mesh made on demand (after the filter on its name).
struct Named_mesh
{
  std::string name;
  std::function<bool(Mesh&, std::string& why)> make;
};

Named_mesh shared_mesh(const std::string& data_dir, const std::string& stem);   // stem.off of the shared meshes
Named_mesh generated_torus(std::size_t n);
// The examples' genus-2 surface (3.2k vertices) after one Loop step: 12.8k vertices.
Named_mesh subdivided_genus2(const std::string& bundled_mesh);

} // namespace bench

#endif
