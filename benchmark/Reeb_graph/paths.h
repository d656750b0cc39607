// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "graph", the two graph paths: on the torus and Loop series and the real meshes from
// 10k vertices, smooth and noisy f, the builder forced to the all-saddle path (trace and cut
// every critical contour; skipped where their predicted length exceeds the budget) and to the
// loop-saddle path (trace only the loop saddles, contour trees for the rest), next to the path
// the automatic choice took (ours): times, memory, traced and settled saddles, and whether the
// choice was within 1.1x of the faster path.

#ifndef REEB_GRAPH_BENCHMARK_PATHS_H
#define REEB_GRAPH_BENCHMARK_PATHS_H

#include "graph_series.h"
#include "scaling.h"
#include "harness/meshes.h"

#include <cstddef>
#include <ostream>
#include <vector>

namespace bench {

// The cases of the section.
bool in_paths_section(const Graph_case& c);

// Adds the jobs of the two forced paths, into c.all_saddles and c.loop_saddles (the all-saddle one
// marked skipped when its predicted length exceeds the budget max_L).
void add_path_jobs(Graph_case& c, std::size_t max_L, std::vector<Graph_job>& jobs);

// Fills c.output_alone: the result of ours (its numbers of nodes and arcs) made alone.
void run_output_alone(Context& ctx, int repeats, Graph_case& c);

// The targets rows: the automatic choice within 1.1x of the faster path, memory at 1M.
void write_paths_targets(std::ostream& out, const std::vector<Graph_case>& rs);
// The section "Graph paths".
void write_paths_section(std::ostream& out, const std::vector<Graph_case>& rs);

} // namespace bench

#endif
