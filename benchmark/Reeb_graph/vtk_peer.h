// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The VTK peer of the benchmark: vtkReebGraph::Build(vtkPolyData*, vtkDataArray*) on an
// indexed triangle mesh. Kept behind this plain interface so that VTK's headers are compiled
// in their own translation unit (vtk_peer.cpp), away from CGAL's.

#ifndef REEB_GRAPH_BENCHMARK_VTK_PEER_H
#define REEB_GRAPH_BENCHMARK_VTK_PEER_H

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

class Vtk_peer
{
public:
  // Builds the vtkPolyData (points, triangles) and the point scalar array; not timed.
  Vtk_peer(const std::vector<double>& xyz, const std::vector<long long>& triangles,
           const std::vector<double>& values);
  ~Vtk_peer();
  Vtk_peer(const Vtk_peer&) = delete;
  Vtk_peer& operator=(const Vtk_peer&) = delete;

  // vtkReebGraph::Build on a fresh vtkReebGraph; returns its code (0 or the number of nodes
  // on success in VTK 9.1, negative on error; see error_text()).
  int build();
  static std::string error_text(int code);

  std::size_t number_of_nodes() const;
  std::size_t number_of_arcs() const;
  // The input vertex ids of the nodes ("Vertex Ids" vertex data), and the arcs as pairs of
  // input vertex ids (source, target).
  void signature(std::vector<long long>& node_vertices,
                 std::vector<std::pair<long long, long long> >& arcs) const;

private:
  struct Impl;
  Impl* impl_;
};

#endif
