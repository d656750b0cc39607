// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "graph", our side: compute_reeb_graph (the builder) on every mesh and function of
// the series, its per-step times and memory; the targets on linearity, speed against one
// connected_components, memory and noisy f; the per-series tables; scaling.svg.

#ifndef REEB_GRAPH_BENCHMARK_SCALING_H
#define REEB_GRAPH_BENCHMARK_SCALING_H

#include "graph_series.h"
#include "harness/meshes.h"

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// Our builder on f, `repeats` times (fewer when long), unless c.predicted_capped: then the
// case is "skipped" (its predicted L exceeds max_L). Fills c.ours*, and `signature` from the
// first run.
void run_ours(Context& ctx, const Mesh& mesh, Scalar_map f, int repeats, std::size_t max_L, Graph_case& c,
              Graph_signature& signature);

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
