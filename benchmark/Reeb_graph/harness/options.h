// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The benchmark's command line: what to run, on which meshes, within which budgets.

#ifndef REEB_GRAPH_BENCHMARK_OPTIONS_H
#define REEB_GRAPH_BENCHMARK_OPTIONS_H

#include "child_process.h"

#include <cstddef>
#include <set>
#include <string>

namespace bench {

struct Options
{
  bool quick = false;
  bool vtk = true;
  std::string out_dir = "results";
  std::string data_dir = REEB_GRAPH_SHARED_MESHES;
  std::string only;                 // run only meshes whose name contains this
  std::size_t max_n = 0;            // 0: no limit
  double vtk_budget = 60;           // seconds for one vtkReebGraph::Build
  double vtk_repeat_limit = 5;      // a VTK run longer than this is not repeated
  double vtk_budget_real = 10;      // budget for the real meshes (the scaling series get vtk_budget)
  std::size_t vtk_max_n = 0;        // 0: no limit
  double incremental_budget = 10;   // seconds of re-counting before extrapolating
  double ours_budget = 300;         // guard for our own runs
  std::size_t max_L = 11000000;     // configurations with a longer predicted L are not run
  std::size_t max_L_real = 2000000; // the same for the real meshes
  double mem_limit_gb = 6;          // address-space cap of each child above the parent
  // The CPU every sequential measurement runs on (or any_cpu, first_cpu: see
  // pin_children_to_cpu). Placed by the system on the 2-core VM of the benchmark, the children of
  // one path took either about 0.31 or about 0.40 s (smooth 1M torus), and that path timed
  // against itself read 1.24x paired; on one CPU, 1.00x.
  int cpu = first_cpu;
  int repeats_small = 5, repeats_large = 3;
  // Where the automatic path is compared with the two forced ones (the paths section), their runs
  // are paired round by round, and more rounds narrow the spread of the paired ratio.
  int paths_rounds = 9;
  std::size_t large_n = 200000;     // meshes with at least this many vertices are "large"
  double noise_saddle_ratio = 0.1;  // noisy f: target s / n
  // the parts of the run: "graph" (the series above, with the paths), "paths" (only ours and
  // the two paths on the meshes of the series), "functions", "frames"
  std::set<std::string> sections = {"graph", "functions", "frames"};
  // --sections paths without graph: the graph series' meshes for the paths section only
  bool only_paths() const { return sections.count("paths") && !sections.count("graph"); }
  double function_budget = 600;     // seconds for one scalar function (compute_reeb_graph comes on top)
  int frames = 16;                  // frames of the time-varying function
  std::string bundled_mesh = REEB_GRAPH_BUNDLED_MESH;   // the examples' genus-2 mesh
  // profile mode
  std::string profile;
  std::string profile_function = "smooth";
  int profile_repeat = 3;
  bool profile_cc = false;
  bool profile_parallel = false;   // a builder with Parallel_if_available_tag
  bool profile_child = false;      // each repeat in a forked child, as the benchmark runs it
  std::string profile_contouring = "automatic";   // or all_saddles, loop_saddles

  // Repeats of one configuration on a mesh of n vertices (before enough_runs() cuts them short).
  int repeats(std::size_t n) const { return n >= large_n ? repeats_large : repeats_small; }
};

// Reads the command line; prints the usage and exits with 2 on an unknown option.
Options parse_options(int argc, char** argv);

// The smaller budgets of --quick (not applied to the profile mode).
void apply_quick_budgets(Options& opt);

} // namespace bench

#endif
