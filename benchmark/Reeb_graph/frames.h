// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Section "frames": a time-varying function (a slowly turning height): per-frame time of one
// Reeb_graph_builder reused for every frame vs a fresh compute_reeb_graph.

#ifndef REEB_GRAPH_BENCHMARK_FRAMES_H
#define REEB_GRAPH_BENCHMARK_FRAMES_H

#include "harness/context.h"

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace bench {

// The time-varying function on one mesh: medians over the frames.
struct Frames_summary
{
  std::string mesh;
  std::size_t n = 0;
  int frames = 0;
  double load = std::nan("");
  std::string status = "not run", message;
  double setup = std::nan(""), builder = std::nan(""), builder_cpu = std::nan(""), fresh = std::nan(""),
         fresh_cpu = std::nan(""), builder_with_setup = std::nan("");   // the last one: mean per frame
  std::size_t same_graphs = 0, nodes_min = 0, nodes_max = 0;
};

void run_frames(Context& ctx, std::vector<Frames_summary>& results);
void write_frames_section(std::ostream& out, const std::vector<Frames_summary>& fr);

} // namespace bench

#endif
