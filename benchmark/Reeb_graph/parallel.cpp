// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "parallel.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"

#include <sstream>
#include <thread>

namespace bench {

void run_parallel(Context& ctx, const Mesh& mesh, Scalar_map f, int repeats, const Graph_signature& sequential,
                  Graph_case& c)
{
  std::vector<double> t, tc;
  c.par_status = "ok";
  for(int r = 0; r < repeats; ++r) {
    Child_result res = run_in_child([&](Kv& kv) { job_ours<CGAL::Parallel_if_available_tag>(mesh, f, r == 0, kv); },
                                    ctx.opt.ours_budget, ctx.opt.mem_limit_gb, true);
    ctx.raw.row(c, "ours-parallel", r, res, "cpu=" + res.str("cpu"));
    if(res.status != "ok") { c.par_status = res.status; return; }
    t.push_back(res.num("seconds"));
    tc.push_back(res.num("cpu"));
    if(r == 0)
      c.par_agreement = res.str("sig_nodes") == sequential.nodes && res.str("sig_arcs") == sequential.arcs
                        ? "same graph" : "DIFFERENT graph";
    if(enough_runs(res.num("seconds"), int(t.size()))) break;
  }
  c.par = median(t);
  c.par_cpu = median(tc);
}

void write_parallel_section(std::ostream& out, const std::vector<Graph_case>& rs)
{
  std::ostringstream rows;
  std::vector<double> speedups;
  for(const Graph_case& c : rs) {
    if(c.par_status == "not run") continue;
    rows << "| " << c.mesh << " | " << c.n << " | " << fmt_ms(c.ours.at("seconds")) << " | ";
    if(c.par_status != "ok") { rows << c.par_status << " | | | | |\n"; continue; }
    const double speedup = c.ours.at("seconds") / c.par;
    if(c.n >= 10000) speedups.push_back(speedup);
    rows << "**" << fmt_ms(c.par) << "** | " << fmt_ms(c.par_cpu) << " | " << fmt(speedup) << " | "
         << ratio(c.par, c.cc) << " | " << c.par_agreement << " |\n";
  }
  if(rows.str().empty()) return;
  out << "## Parallel builder (smooth f)\n\n"
         "`Reeb_graph_builder<Mesh, Default, Parallel_if_available_tag>` (TBB: vertex classification and contour tracing "
         "in parallel) against the sequential builder, medians "
         "of forked repeats on this machine's " << std::thread::hardware_concurrency() << " cores. Median speedup over "
      << speedups.size() << " meshes with n ≥ 10k: " << fmt(median(speedups)) << "×.\n\n"
         "| mesh | n | sequential | **parallel** | parallel cpu | speedup | parallel / cc | graph |\n"
         "|---|--:|--:|--:|--:|--:|--:|---|\n"
      << rows.str() << "\n";
}

} // namespace bench
