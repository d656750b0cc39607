// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "functions": each scalar function of the package (height, geodesic distance,
// harmonic, Laplacian eigenfunction) on the largest shared mesh and a 1M-vertex torus, next
// to compute_reeb_graph on its result: which of the two dominates.

#ifndef REEB_GRAPH_BENCHMARK_FUNCTIONS_H
#define REEB_GRAPH_BENCHMARK_FUNCTIONS_H

#include "harness/context.h"

#include <cmath>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// One scalar function on one mesh: medians over the repeats.
struct Function_summary
{
  std::string mesh, label, description;
  std::size_t n = 0;
  double load = std::nan("");        // 1-minute load average when the function's runs started
  std::string status = "not run", message, info;
  std::string rg_status = "not run", rg_message;
  int runs = 0;
  std::map<std::string, double> median;     // fn_seconds, fn_cpu, fn_peak_kb, seconds, cpu, peak_kb
  std::map<std::string, std::string> graph; // s, nodes, arcs, loops, L
};

void run_functions(Context& ctx, std::vector<Function_summary>& results);
void write_function_section(std::ostream& out, const std::vector<Function_summary>& fs, const Options& opt);

} // namespace bench

#endif
