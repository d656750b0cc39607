// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The section "graph": the meshes (torus series, s-series, Loop series, shared real meshes)
// and functions (smooth height, noisy height) on which our graph is measured (scaling.cpp)
// next to the peers (peers.cpp), the noisy f pruned first (pruning.cpp), the parallel
// builder (parallel.cpp) and each of the two graph paths (paths.cpp). One Graph_case per mesh
// and function carries all their medians.

#ifndef REEB_GRAPH_BENCHMARK_GRAPH_SERIES_H
#define REEB_GRAPH_BENCHMARK_GRAPH_SERIES_H

#include "harness/context.h"

#include <cmath>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// Our graph's node and arc vertex ids (graph_job.h), to compare it with another graph.
struct Graph_signature { std::string nodes, arcs; };

// The repeats of one graph job (graph_job.h) on one case.
struct Graph_runs
{
  std::string status = "not run", message;
  int runs = 0;
  std::map<std::string, std::vector<double> > samples;   // of every run, in order: setup, the steps, seconds, ...
  std::map<std::string, double> median;      // of the samples
  std::map<std::string, std::string> info;   // of the first run: path, saddles, traced_saddles, nodes, arcs, L, ...
  Graph_signature signature;                 // of the first run
  double at(const char* k) const { auto it = median.find(k); return it == median.end() ? std::nan("") : it->second; }
  std::string get(const char* k) const { auto it = info.find(k); return it == info.end() ? std::string() : it->second; }
  std::vector<double> of_runs(const char* k) const
  { auto it = samples.find(k); return it == samples.end() ? std::vector<double>() : it->second; }
};

struct Graph_case : Case_id
{
  // ours
  std::string ours_status = "not run", ours_message;
  int ours_runs = 0;
  std::map<std::string, double> ours;        // medians: setup, order, ..., seconds, peak_kb
  std::vector<double> ours_run_seconds;      // of every run, in order
  std::map<std::string, std::string> ours_info; // nodes, arcs, contours, L, cut_vertices, loops
  double output_alone = std::nan("");      // median seconds of job_output_alone with ours' nodes and arcs
  std::size_t predicted_L = 0;
  bool predicted_capped = false;
  // peers
  std::string cc_status = "not run";
  double cc = std::nan(""), cc_cpu = std::nan(""), cc_peak_kb = std::nan("");
  int cc_runs = 0;
  std::string incr_status = "not run";
  double incr_cc = std::nan(""), incr_total = std::nan("");
  bool incr_extrapolated = false;
  std::size_t incr_calls_done = 0, incr_calls = 0;
  std::string vtk_status = "not run", vtk_message;
  double vtk = std::nan(""), vtk_cpu = std::nan(""), vtk_peak_kb = std::nan(""), vtk_budget = 0;
  int vtk_runs = 0;
  std::size_t vtk_nodes = 0, vtk_arcs = 0;
  std::string agreement;
  // noisy f pruned before contouring
  std::string pruned_status = "not run", pruned_message;
  double pruned_eps = std::nan(""), pruned_eps_edges = std::nan("");   // absolute, in mean edge lengths
  std::map<std::string, double> pruned;          // medians: prune, graph, seconds, cpu, peak_kb
  std::map<std::string, std::string> pruned_info; // removed, passes, nodes, arcs, loops
  // ours with Parallel_if_available_tag (smooth f, built with TBB)
  std::string par_status = "not run", par_agreement;
  double par = std::nan(""), par_cpu = std::nan("");
  // each graph path forced (section "paths"; ours is the automatic choice)
  Graph_runs all_saddles, loop_saddles;
};

// Runs the section; appends one Graph_case per mesh and function.
void run_graph_series(Context& ctx, std::vector<Graph_case>& cases);

// The targets table, then one table per series (table.md).
void write_graph_sections(std::ostream& out, const std::vector<Graph_case>& rs, const Options& opt);

// The case of `series` and `function` whose n is nearest to near_n, among those where ours ran.
const Graph_case* nearest_case(const std::vector<Graph_case>& rs, const std::string& series, const std::string& function,
                               std::size_t near_n);

// The smooth f's case of the same mesh as c.
const Graph_case* smooth_of(const std::vector<Graph_case>& rs, const Graph_case& c);

} // namespace bench

#endif
