// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What one run measures in its child process (wall and CPU clocks, page faults, peak memory
// above the loaded mesh), and how the repeats of a configuration are reduced (medians; fewer
// repeats of long runs).

#ifndef REEB_GRAPH_BENCHMARK_MEASUREMENT_H
#define REEB_GRAPH_BENCHMARK_MEASUREMENT_H

#include <vector>

namespace bench {

double now_seconds();
double cpu_seconds();          // user + system time of this process
long minor_page_faults();
double load_average();         // 1-minute load average, NaN when unknown

// Kilobytes of a line of /proc/self/status ("VmRSS:", "VmHWM:", "VmSize:"), -1 if absent.
long status_kb(const char* key);

// Gives the free heap pages inherited from the parent back to the system and resets the peak
// resident set; returns the resident set, the baseline of memory_peak_above_kb().
long memory_baseline_kb();
// Peak resident set above the baseline.
long memory_peak_above_kb(long baseline_kb);

// Median of the values that are not NaN (NaN if none).
double median(std::vector<double> v);

// Long runs get fewer repeats: 3 past 4 s, 1 past 15 s.
bool enough_runs(double seconds_of_last_run, int runs);

} // namespace bench

#endif
