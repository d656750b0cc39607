// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "pruning.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"
#include "harness/scalar_values.h"

#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/function_simplification.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace bench {

namespace {

// The noisy f pruned before contouring (simplify_scalar_function at threshold eps), then
// compute_reeb_graph on the result: what a user does with a noisy function.
void job_pruned(const Mesh& mesh, Scalar_map f, double eps, Kv& kv)
{
  const long base = memory_baseline_kb();
  Mesh& m = const_cast<Mesh&>(mesh);   // only a property map is added, in this child
  Scalar_map g = m.add_property_map<Vertex, double>("v:bench_pruned", 0).first;
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, f, g, eps);
  const double t1 = now_seconds();
  Graph rg;
  CGAL::compute_reeb_graph(mesh, g, rg);
  const double t2 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  kv.put_double("prune", t1 - t0);
  kv.put_double("graph", t2 - t1);
  kv.put_double("seconds", t2 - t0);
  kv.put("removed", what.minima_removed + what.maxima_removed);
  kv.put("passes", what.passes);
  kv.put("nodes", num_vertices(rg));
  kv.put("arcs", num_edges(rg));
  kv.put("loops", CGAL::number_of_loops(rg));
}

bool same_shape(const Graph_case& pruned, const Graph_case& smooth)
{
  for(const char* k : {"nodes", "arcs", "loops"})
    if(!pruned.pruned_info.count(k) || !smooth.ours_info.count(k) || pruned.pruned_info.at(k) != smooth.ours_info.at(k)) return false;
  return true;
}

} // namespace

void run_pruned(Context& ctx, const Mesh& mesh, Scalar_map f, int repeats, Graph_case& c)
{
  c.pruned_eps_edges = 2 * c.noise_amplitude + 1;
  c.pruned_eps = c.pruned_eps_edges * mean_edge_length(mesh);
  std::map<std::string, std::vector<double> > samples;
  c.pruned_status = "ok";
  for(int r = 0; r < repeats; ++r) {
    Child_result res = run_in_child([&](Kv& kv) { job_pruned(mesh, f, c.pruned_eps, kv); }, ctx.opt.ours_budget,
                                    ctx.opt.mem_limit_gb);
    ctx.raw.row(c, "pruned", r, res, "cpu=" + res.str("cpu") + " removed=" + res.str("removed") + " nodes=" + res.str("nodes"));
    if(res.status != "ok") { c.pruned_status = res.status; c.pruned_message = res.message; return; }
    for(const char* k : {"prune", "graph", "seconds", "cpu", "peak_kb"}) samples[k].push_back(res.num(k));
    if(r == 0)
      for(const char* k : {"removed", "passes", "nodes", "arcs", "loops"}) c.pruned_info[k] = res.str(k);
    if(enough_runs(res.num("seconds"), r + 1)) break;
  }
  for(auto& kvp : samples) c.pruned[kvp.first] = median(kvp.second);
}

// Not the exact graph of the noisy f: it does not replace the noisy target.
void write_pruning_target(std::ostream& out, const std::vector<Graph_case>& rs)
{
  double worst = 0, worst_cpu = 0;
  std::string where;
  std::size_t compared = 0, same = 0;
  for(const Graph_case& c : rs)
    if(c.function == "noisy" && c.n >= 10000 && c.pruned_status == "ok") {
      const Graph_case* sm = smooth_of(rs, c);
      if(!sm || sm->ours_status != "ok") continue;
      ++compared;
      same += same_shape(c, *sm);
      const double r = c.pruned.at("seconds") / sm->ours.at("seconds"), rc = c.pruned.at("cpu") / sm->ours.at("cpu");
      if(r > worst) { worst = r; where = c.mesh; }
      worst_cpu = std::max(worst_cpu, rc);
    }
  out << "| (remedy) noisy f pruned before contouring (`simplify_scalar_function` + graph) ≤ 3× smooth | worst over "
      << compared << " meshes with n ≥ 10k: " << fmt(worst) << "×; " << fmt(worst_cpu) << "× (" << where << "); "
      << "graph of the smooth f (nodes, arcs, loops) on " << same << " of " << compared << " | "
      << verdict(compared > 0 && worst <= 3, compared > 0 && worst_cpu <= 3) << " |\n";
}

void write_pruned_section(std::ostream& out, const std::vector<Graph_case>& rs)
{
  std::ostringstream rows;
  for(const Graph_case& c : rs) {
    if(c.function != "noisy" || c.pruned_status == "not run") continue;
    const Graph_case* sm = smooth_of(rs, c);
    rows << "| " << c.mesh << " | " << c.n << " | " << c.s << " | " << fmt(c.pruned_eps_edges) << " | ";
    if(c.pruned_status != "ok") { rows << c.pruned_status << ": " << c.pruned_message << " | | | | | | | | | |\n"; continue; }
    const double smooth_s = sm && sm->ours_status == "ok" ? sm->ours.at("seconds") : std::nan("");
    const double exact_s = c.ours_status == "ok" ? c.ours.at("seconds") : std::nan("");
    rows << c.pruned_info.at("removed") << " (" << c.pruned_info.at("passes") << ") | " << fmt_ms(c.pruned.at("prune")) << " | "
         << fmt_ms(c.pruned.at("graph")) << " | **" << fmt_ms(c.pruned.at("seconds")) << "** | "
         << fmt(c.pruned.at("peak_kb") * 1024 / double(c.n), 3) << " | " << fmt_ms(smooth_s) << " | "
         << ratio(c.pruned.at("seconds"), smooth_s) << " | "
         << (c.ours_status == "ok" ? fmt_ms(exact_s) + " (" + ratio(exact_s, c.pruned.at("seconds")) + "×)" : c.ours_status + " (" + c.ours_message + ")")
         << " | " << c.pruned_info.at("nodes") << "/" << c.pruned_info.at("arcs") << "/" << c.pruned_info.at("loops") << " | "
         << (sm ? (sm->ours_info.count("nodes") ? sm->ours_info.at("nodes") + "/" + sm->ours_info.at("arcs") + "/" + sm->ours_info.at("loops") : "–") : "–")
         << " | " << (sm && same_shape(c, *sm) ? "same" : "differs") << " |\n";
  }
  if(rows.str().empty()) return;
  out << "## Noisy f pruned before contouring\n\n"
         "`simplify_scalar_function(mesh, f, g, eps)` removes the minima and maxima of persistence below eps from the "
         "noisy f (eps = twice the noise amplitude + one mean edge length, given in mean edge lengths), then "
         "`compute_reeb_graph(mesh, g, rg)`; medians of forked repeats. *exact noisy* = our graph of the noisy f itself "
         "(its ratio to the pruned run); nodes/arcs/loops of the pruned graph next to those of the smooth f.\n\n"
         "| mesh | n | s (noisy) | eps (edges) | extrema removed (passes) | prune | graph | **total** | B/vertex | smooth f "
         "| total / smooth | exact noisy (/ pruned) | nodes/arcs/loops | smooth | shape |\n"
         "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n"
      << rows.str() << "\n";
}

} // namespace bench
