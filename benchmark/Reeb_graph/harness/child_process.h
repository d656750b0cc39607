// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Every measurement runs in its own fork()ed child: one run's memory and crashes do not affect
// the next, a time budget can stop it and its address space is capped. The child reports
// "key value" lines (Kv) through a pipe.

#ifndef REEB_GRAPH_BENCHMARK_CHILD_PROCESS_H
#define REEB_GRAPH_BENCHMARK_CHILD_PROCESS_H

#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace bench {

// What a job reports, one "key value" line each.
struct Kv
{
  std::ostringstream os;
  template <class T> void put(const std::string& k, const T& v) { os << k << ' ' << v << '\n'; }
  void put_double(const std::string& k, double v) { os << k << ' ' << std::setprecision(9) << v << '\n'; }
};

struct Child_result
{
  std::string status = "ok";   // ok, stopped, oom, crashed, error
  std::string message;
  long maxrss_kb = 0;          // the child's peak resident set (getrusage of the child, via wait4)
  std::map<std::string, std::string> kv;
  double num(const std::string& k, double def = std::nan("")) const
  {
    auto it = kv.find(k);
    return it == kv.end() ? def : std::atof(it->second.c_str());
  }
  std::string str(const std::string& k) const
  {
    auto it = kv.find(k);
    return it == kv.end() ? std::string() : it->second;
  }
};

// Runs `job` in a forked child, killed past `budget_s` seconds, its address space capped at
// `mem_limit_gb` above the parent's (0: no cap), on the CPU of `pin_children_to_cpu` unless
// `all_cpus` (a parallel job). A job that throws reports only its status and message (its other
// keys are dropped).
Child_result run_in_child(const std::function<void(Kv&)>& job, double budget_s, double mem_limit_gb,
                          bool all_cpus = false);

constexpr int any_cpu = -1, first_cpu = -2;
// Makes the children run on `cpu` from now on (`any_cpu`: wherever the system puts them;
// `first_cpu`: the first CPU the program may run on). Returns the CPU they run on (or `any_cpu`),
// nothing when the program may not run on `cpu`.
std::optional<int> pin_children_to_cpu(int cpu);

} // namespace bench

#endif
