// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "graph", the peers of our graph on the same meshes and functions:
//   cc           one PMP::connected_components call on the input mesh (the yardstick);
//   incremental  the paper's "count the shells after each saddle": PMP::connected_components
//                on the cut mesh, max(s,1) times (extrapolated past a time budget);
//   vtk          vtkReebGraph::Build(vtkPolyData*, vtkDataArray*) on the same mesh and values
//                (when built with VTK), stopped past a time budget; node/arc agreement.

#ifndef REEB_GRAPH_BENCHMARK_PEERS_H
#define REEB_GRAPH_BENCHMARK_PEERS_H

#include "graph_series.h"
#include "harness/meshes.h"

#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// One PMP::connected_components(mesh, face_map): seconds, cpu, peak_kb, components.
void job_cc(const Mesh& mesh, Kv& kv);

// The yardstick does not depend on f: measured once per mesh, copied into each case.
struct Cc_medians
{
  std::string status = "ok";
  double seconds = 0, cpu = 0, peak_kb = 0;
  int runs = 0;
  void copy_to(Graph_case& c) const;
};
Cc_medians run_cc(Context& ctx, const Case_id& mesh_id, const Mesh& mesh, int repeats);

// The incremental variant on a case whose graph ran (c.ours_status == "ok").
void run_incremental(Context& ctx, const Mesh& mesh, Scalar_map f, Graph_case& c);

// vtkReebGraph on the cases of the run, one series after the other: once VTK is stopped or
// runs out of memory in a series, the larger meshes of that series (and real meshes at least
// that large) are not given to it.
class Vtk_runs
{
public:
  // Compares VTK's graph with `ours` (when our graph ran) and writes the difference file when
  // they differ.
  void run(Context& ctx, const Mesh& mesh, const std::vector<double>& values, int repeats,
           const Graph_signature& ours, Graph_case& c);
private:
  std::map<std::string, std::size_t> stopped_at_;   // series/function -> n
};

// The targets rows of the peers (VTK / ours, incremental / ours).
void write_peer_targets(std::ostream& out, const std::vector<Graph_case>& rs);
// The peers' columns of a series table row: cc | ours/cc | incr | incr/ours | vtk | vtk/ours |
// vtk nodes/arcs | agreement |, given our total and CPU times.
void write_peer_cells(std::ostream& out, const Graph_case& c, double total, double cpu, const Options& opt);

} // namespace bench

#endif
