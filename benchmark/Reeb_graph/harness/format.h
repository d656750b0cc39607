// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers and text for table.md and raw.csv.

#ifndef REEB_GRAPH_BENCHMARK_FORMAT_H
#define REEB_GRAPH_BENCHMARK_FORMAT_H

#include <cstddef>
#include <string>

namespace bench {

std::string fmt(double x, int digits = 3);   // "–" for NaN
std::string fmt_ms(double seconds);          // in milliseconds
std::string fmt_n(std::size_t n);            // 9.97k, 1M
std::string ratio(double a, double b);       // a / b, "–" when undefined
// The verdict of a target measured on wall and on CPU time: "met", "NOT met", "met on CPU
// time only" or "met on wall time only".
std::string verdict(bool wall, bool cpu);
// s without the characters that would break a raw.csv field, a table cell or a Kv line.
std::string one_line(std::string s);

} // namespace bench

#endif
