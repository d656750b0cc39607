// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "graph", the parallel builder: Reeb_graph_builder with Parallel_if_available_tag on
// the smooth f (when built with TBB), its time and whether its graph is the sequential one.

#ifndef REEB_GRAPH_BENCHMARK_PARALLEL_H
#define REEB_GRAPH_BENCHMARK_PARALLEL_H

#include "graph_series.h"
#include "harness/meshes.h"

#include <ostream>
#include <vector>

namespace bench {

// Fills c.par*; `sequential` is the signature of the sequential builder's graph.
void run_parallel(Context& ctx, const Mesh& mesh, Scalar_map f, int repeats, const Graph_signature& sequential,
                  Graph_case& c);

// The section "Parallel builder (smooth f)".
void write_parallel_section(std::ostream& out, const std::vector<Graph_case>& rs);

} // namespace bench

#endif
