// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "graph", our side: compute_reeb_graph (the builder, automatic path) on every mesh
// and function of the series, its per-step times and memory; the targets on linearity, speed against one
// connected_components, memory and noisy f; the per-series tables; scaling.svg.

#ifndef REEB_GRAPH_BENCHMARK_SCALING_H
#define REEB_GRAPH_BENCHMARK_SCALING_H

#include "graph_series.h"
#include "harness/graph_job.h"
#include "harness/meshes.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// One configuration of our graph on a case: job_ours with `contouring`, its runs (each a raw.csv
// line of `method`) going into `result`.
struct Graph_job
{
  std::string method;
  CGAL::Reeb_graph_contouring contouring;
  bool whole_cut_size;
  Graph_runs* result;
  bool finished = false;   // fewer runs when long
};

// Runs every job `repeats` times (fewer when long), interleaved: run r of each job comes before
// run r + 1 of any, so that the machine drifting during a case reaches the jobs alike, and the
// jobs compared with each other (the two paths and the automatic choice) are compared fairly.
void run_graph_jobs(Context& ctx, const Case_id& id, const Mesh& mesh, Scalar_map f, int repeats,
                    std::vector<Graph_job>& jobs);

// Our graph as compute_reeb_graph makes it (the automatic path), into `result`; `take_ours`
// then fills c.ours*, and `signature` from the first run.
Graph_job ours_job(const Graph_case& c, Graph_runs& result);
void take_ours(const Graph_runs& result, Graph_case& c, Graph_signature& signature);

// The rows of the targets table on our graph (linear, fast, memory, noisy f).
void write_scaling_targets(std::ostream& out, const std::vector<Graph_case>& rs);
// The log-log slopes of the torus series (ours, connected_components, VTK, incremental).
void write_scaling_slopes(std::ostream& out, const std::vector<Graph_case>& rs);
// One table per series: our steps, total, memory, and the peers' columns.
void write_series_tables(std::ostream& out, const std::vector<Graph_case>& rs, const Options& opt);

// scaling.svg: time and time per vertex against n, log-log.
void write_svg(const std::vector<Graph_case>& rs, const std::string& path);

} // namespace bench

#endif
