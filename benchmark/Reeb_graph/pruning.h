// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "graph", the noisy f pruned before contouring: simplify_scalar_function at a
// threshold above the noise, then compute_reeb_graph on the result (what a user does with a
// noisy function), next to the exact graph of the noisy f and to the smooth f.

#ifndef REEB_GRAPH_BENCHMARK_PRUNING_H
#define REEB_GRAPH_BENCHMARK_PRUNING_H

#include "graph_series.h"
#include "harness/meshes.h"

#include <ostream>
#include <vector>

namespace bench {

// The pruning threshold is the peak-to-peak amplitude of the noise, plus one mean edge length
// of the smooth height's own variation, so that only the noise's extrema go. Fills c.pruned*.
void run_pruned(Context& ctx, const Mesh& mesh, Scalar_map f, int repeats, Graph_case& c);

// The targets row "(remedy)".
void write_pruning_target(std::ostream& out, const std::vector<Graph_case>& rs);
// The section "Noisy f pruned before contouring".
void write_pruned_section(std::ostream& out, const std::vector<Graph_case>& rs);

} // namespace bench

#endif
