// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "measurement.h"

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace bench {

double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

long minor_page_faults()
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return long(u.ru_minflt);
}

double cpu_seconds()
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average()
{
  double load[1];
  return getloadavg(load, 1) == 1 ? load[0] : std::nan("");
}

long status_kb(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t len = std::strlen(key);
  while(std::getline(in, line))
    if(line.compare(0, len, key) == 0) return std::atol(line.c_str() + len);
  return -1;
}

// The child's allocations then show up as an increase of its resident set.
long memory_baseline_kb()
{
  malloc_trim(0);
  // Resets the peak resident set (VmHWM) to the current one (Linux >= 4.0), so that the peak
  // read after the run is the peak of the run, not the resident set inherited at fork.
  std::ofstream("/proc/self/clear_refs") << "5";
  return status_kb("VmRSS:");
}

long memory_peak_above_kb(long baseline_kb) { return status_kb("VmHWM:") - baseline_kb; }

double median(std::vector<double> v)
{
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if(v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size();
  return k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}

bool enough_runs(double seconds_of_last_run, int runs)
{
  return (seconds_of_last_run > 15 && runs >= 1) || (seconds_of_last_run > 4 && runs >= 3);
}

} // namespace bench
