// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "paths.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"
#include "scaling.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

namespace bench {

namespace {

double seconds_of(const Graph_runs& g) { return g.status == "ok" ? g.at("seconds") : std::nan(""); }
double cpu_of(const Graph_runs& g) { return g.status == "ok" ? g.at("cpu") : std::nan(""); }

// The faster of the two forced paths (NaN when neither ran); fmin ignores a NaN.
double faster_seconds(const Graph_case& c) { return std::fmin(seconds_of(c.all_saddles), seconds_of(c.loop_saddles)); }
double faster_cpu(const Graph_case& c) { return std::fmin(cpu_of(c.all_saddles), cpu_of(c.loop_saddles)); }

double chosen_seconds(const Graph_case& c) { return c.ours_status == "ok" ? c.ours.at("seconds") : std::nan(""); }
double chosen_cpu(const Graph_case& c) { return c.ours_status == "ok" ? c.ours.at("cpu") : std::nan(""); }

std::string bytes_per_vertex(double peak_kb, std::size_t n) { return fmt(peak_kb * 1024 / double(n)); }

// A forced path's time (with its number of runs when below 3) and memory, or its status.
std::string path_cells(const Graph_runs& g, std::size_t n)
{
  if(g.status != "ok") return g.status + (g.message.empty() ? "" : ": " + g.message) + " | –";
  return "**" + fmt_ms(g.at("seconds")) + (g.runs < 3 ? " (" + std::to_string(g.runs) + " run)" : "") + "** | " +
         bytes_per_vertex(g.at("peak_kb"), n);
}

std::string loop_steps(const Graph_runs& g)
{
  if(g.status != "ok") return "–";
  std::string s;
  for(const char* k : {"classify", "sort", "sweeps", "trace", "cut", "contour_tree"})
    s += (s.empty() ? "" : " · ") + fmt_ms(g.at(k));
  return s;
}

std::string traced_and_settled(const Graph_runs& loop)
{
  if(loop.status != "ok") return "–";
  const long saddles = std::atol(loop.get("saddles").c_str()), traced = std::atol(loop.get("traced_saddles").c_str());
  return std::to_string(traced) + " / " + std::to_string(saddles - traced);
}

std::string same_graphs(const Graph_case& c)
{
  if(c.all_saddles.status != "ok" || c.loop_saddles.status != "ok") return "–";
  return c.all_saddles.signature.nodes == c.loop_saddles.signature.nodes &&
         c.all_saddles.signature.arcs == c.loop_saddles.signature.arcs ? "same" : "DIFFERENT";
}

std::string short_path(const std::string& path)
{
  return path == "all_saddles" ? "all" : path == "loop_saddles" ? "loop" : path;
}

// The automatic run against the run of the faster forced path (by medians) in the same round,
// the median over the rounds: paired, so that what the machine does between rounds cancels.
double paired_choice_ratio(const Graph_case& c)
{
  const Graph_runs& faster = seconds_of(c.all_saddles) < seconds_of(c.loop_saddles) ? c.all_saddles : c.loop_saddles;
  const std::vector<double> runs = faster.of_runs("seconds");
  std::vector<double> ratios;
  for(std::size_t r = 0; r < c.ours_run_seconds.size() && r < runs.size(); ++r)
    ratios.push_back(c.ours_run_seconds[r] / runs[r]);
  return ratios.empty() ? std::nan("") : median(ratios);
}

// The worst ratio over the cases of the section, where, and how many are above 1.1.
struct Worst_ratio
{
  double worst = 0;
  std::string where;
  std::size_t compared = 0, above = 0;
  void add(double r, const Graph_case& c)
  {
    if(std::isnan(r)) return;
    ++compared;
    above += r > 1.1;
    if(r > worst) { worst = r; where = c.mesh + " " + c.function; }
  }
};

void write_choice_target(std::ostream& out, const std::vector<Graph_case>& rs)
{
  Worst_ratio paired, wall, cpu;
  for(const Graph_case& c : rs) {
    if(!in_paths_section(c)) continue;
    paired.add(paired_choice_ratio(c), c);
    wall.add(chosen_seconds(c) / faster_seconds(c), c);
    cpu.add(chosen_cpu(c) / faster_cpu(c), c);
  }
  if(paired.compared == 0) return;
  out << "| automatic path ≤ 1.1× the faster of the two paths, every case of the paths table | paired by round: worst "
      << fmt(paired.worst) << "× (" << paired.where << "), above 1.1× on " << paired.above << " of " << paired.compared
      << "; medians of the separate runs: worst " << fmt(wall.worst) << "× (" << wall.where << "); " << fmt(cpu.worst)
      << "× (" << cpu.where << "), above 1.1× on " << wall.above << " of " << wall.compared << " (wall) | "
      << (paired.worst <= 1.1 ? "met (paired)" : "NOT met") << " |\n";
}

void write_memory_target(std::ostream& out, const std::vector<Graph_case>& rs)
{
  const Graph_case* smooth = nearest_case(rs, "torus", "smooth", 1000000);
  const Graph_case* noisy = nearest_case(rs, "torus", "noisy", 1000000);
  if(!smooth || !noisy) return;
  const double bs = smooth->ours.at("peak_kb") * 1024 / double(smooth->n);
  const double bn = noisy->ours.at("peak_kb") * 1024 / double(noisy->n);
  out << "| memory: peak above the loaded mesh ≤ 100 bytes/vertex at 1M, smooth and noisy f (automatic path) | torus "
      << fmt_n(smooth->n) << ": smooth " << fmt(bs) << ", noisy " << fmt(bn) << " B/vertex";
  const Graph_case* loop_smooth = nearest_case(rs, "loop", "smooth", 1000000);
  const Graph_case* loop_noisy = nearest_case(rs, "loop", "noisy", 1000000);
  if(loop_smooth && loop_noisy)
    out << "; Loop " << fmt_n(loop_smooth->n) << ": " << bytes_per_vertex(loop_smooth->ours.at("peak_kb"), loop_smooth->n)
        << ", " << bytes_per_vertex(loop_noisy->ours.at("peak_kb"), loop_noisy->n) << " B/vertex";
  out << " | " << (bs <= 100 && bn <= 100 ? "met" : "NOT met") << " |\n";
}

} // namespace

bool in_paths_section(const Graph_case& c)
{
  return (c.series == "torus" || c.series == "loop" || c.series == "real") && c.n >= 10000;
}

void add_path_jobs(Graph_case& c, std::size_t max_L, std::vector<Graph_job>& jobs)
{
  if(c.predicted_capped) {
    c.all_saddles.status = "skipped";
    c.all_saddles.message = "L > " + fmt_n(max_L) + " predicted";
  } else {
    jobs.push_back({"all-saddles", CGAL::Reeb_graph_contouring::all_saddles, false, &c.all_saddles});
  }
  jobs.push_back({"loop-saddles", CGAL::Reeb_graph_contouring::loop_saddles, false, &c.loop_saddles});
}

void run_output_alone(Context& ctx, int repeats, Graph_case& c)
{
  if(c.ours_status != "ok") return;
  const std::size_t nodes = std::stoul(c.ours_info.at("nodes")), arcs = std::stoul(c.ours_info.at("arcs"));
  std::vector<double> seconds;
  for(int r = 0; r < repeats; ++r) {
    const Child_result res = run_in_child([&](Kv& kv) { job_output_alone(nodes, arcs, kv); }, ctx.opt.ours_budget,
                                          ctx.opt.mem_limit_gb);
    ctx.raw.row(c, "output-alone", r, res, "");
    if(res.status != "ok") return;
    seconds.push_back(res.num("seconds"));
  }
  c.output_alone = median(seconds);
}

void write_paths_targets(std::ostream& out, const std::vector<Graph_case>& rs)
{
  write_choice_target(out, rs);
  write_memory_target(out, rs);
}

void write_paths_section(std::ostream& out, const std::vector<Graph_case>& rs)
{
  std::ostringstream rows;
  for(const Graph_case& c : rs) {
    if(!in_paths_section(c)) continue;
    const Graph_case* sm = c.function == "smooth" ? nullptr : smooth_of(rs, c);
    rows << "| " << c.mesh << " | " << c.n << " | " << c.function << " | " << c.s << " | "
         << traced_and_settled(c.loop_saddles) << " | " << (c.predicted_capped ? "> " : "") << c.predicted_L << " | "
         << path_cells(c.all_saddles, c.n) << " | " << path_cells(c.loop_saddles, c.n) << " | "
         << loop_steps(c.loop_saddles) << " | " << same_graphs(c) << " | ";
    if(c.ours_status == "ok")
      rows << short_path(c.ours_info.at("path")) << " | **" << fmt_ms(chosen_seconds(c)) << "** | "
           << bytes_per_vertex(c.ours.at("peak_kb"), c.n) << " | " << ratio(chosen_seconds(c), faster_seconds(c)) << " ("
           << ratio(chosen_cpu(c), faster_cpu(c)) << "); " << fmt(paired_choice_ratio(c)) << " | "
           << fmt_ms(c.output_alone) << " | "
           << (sm ? ratio(chosen_seconds(c), chosen_seconds(*sm)) + " (" + ratio(chosen_cpu(c), chosen_cpu(*sm)) + "); " +
                        ratio(chosen_seconds(c) - c.output_alone, chosen_seconds(*sm) - sm->output_alone)
                  : "–")
           << " |\n";
    else
      rows << c.ours_status << ": " << c.ours_message << " | – | – | – | – | – |\n";
  }
  if(rows.str().empty()) return;
  out << "## Graph paths: all saddles, loop saddles, and the automatic choice\n\n"
         "The builder forced to each path with `set_contouring()` (= the named parameter `contouring`): *all-saddle* "
         "traces the level set through every saddle and cuts the mesh along all these contours (skipped where the "
         "predicted length L of all the critical contours exceeds the budget); *loop-saddle* settles the saddles "
         "that the join and split sweeps explain, traces and cuts only the others, and takes the rest from the "
         "contour trees of the pieces. *automatic* = *ours* of the tables above (`compute_reeb_graph`'s default: "
         "the path it took, its time and memory). Medians of forked repeats, interleaved (automatic, all-saddle, "
         "loop-saddle, then again), wall-clock milliseconds; memory = peak "
         "above the loaded mesh per vertex. *traced / settled*: saddles the loop-saddle path traced / settled "
         "without tracing. *loop steps*: classify · sort · sweeps · trace · cut · contour trees of the loop-saddle "
         "path. *graphs*: the two paths' nodes and arcs (input vertex ids) compared. *chosen / faster*: automatic "
         "against the faster forced path, wall (CPU) of the medians; then paired: the median over the rounds of "
         "automatic against the faster path's run of the same round. *noisy / smooth*: automatic on the noisy f against automatic "
         "on the smooth f of the same mesh, wall (CPU); then the same without the output alone. *output alone*: an "
         "`adjacency_list` with as many nodes and arcs as the automatic graph, each arc embedded by three points, "
         "made in a forked child as the builder makes its result, with nothing computed: what a result of that "
         "size costs, whatever computes it.\n\n"
         "| mesh | n | f | s | traced / settled | L (all, predicted) | **all-saddle** | B/vertex | **loop-saddle** "
         "| B/vertex | loop steps | graphs | automatic path | **automatic** | B/vertex | chosen / faster; paired | "
         "output alone | noisy / smooth; without the output |\n"
         "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|---|---|--:|--:|--:|--:|--:|\n"
      << rows.str() << "\n";
}

} // namespace bench
