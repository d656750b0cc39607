// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// raw.csv: one line per run (method, repeat) with its status and every value it reported.

#ifndef REEB_GRAPH_BENCHMARK_RAW_CSV_H
#define REEB_GRAPH_BENCHMARK_RAW_CSV_H

#include "child_process.h"

#include <cstddef>
#include <fstream>
#include <map>
#include <string>

namespace bench {

// The mesh and function columns of a raw.csv line.
struct Case_id
{
  std::string series, mesh, function;
  std::size_t n = 0, faces = 0, s = 0, s_mult = 0;
  double noise_amplitude = 0;
};

class Raw_csv
{
public:
  explicit Raw_csv(const std::string& path);
  void row(const Case_id& c, const std::string& method, int repeat, const Child_result& r, const std::string& extra = "");
private:
  std::ofstream out_;
};

// A raw.csv line for one of several measurements a child reported: its status, other values.
Child_result with_values(const Child_result& r, const std::map<std::string, std::string>& values);

} // namespace bench

#endif
