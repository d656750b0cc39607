// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "scaling.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"
#include "harness/svg.h"
#include "peers.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <utility>

namespace bench {

namespace {

struct Fit { double slope = std::nan(""), ratio = std::nan(""); std::size_t points = 0, n_min = 0, n_max = 0; };

// Least-squares slope of log(total) against log(n), and max/min of the time per vertex.
Fit fit(const std::vector<Graph_case>& rs, const std::string& series, const std::string& function,
        const std::function<double(const Graph_case&)>& time_of)
{
  std::vector<std::pair<double, double> > p;
  Fit f;
  double lo = 1e300, hi = 0;
  for(const Graph_case& c : rs) {
    if(c.series != series || c.function != function) continue;
    const double t = time_of(c);
    if(std::isnan(t) || t <= 0) continue;
    p.emplace_back(std::log(double(c.n)), std::log(t));
    lo = std::min(lo, t / double(c.n)); hi = std::max(hi, t / double(c.n));
    f.n_min = f.n_min ? std::min(f.n_min, c.n) : c.n; f.n_max = std::max(f.n_max, c.n);
  }
  f.points = p.size();
  if(p.size() < 2) return f;
  double mx = 0, my = 0;
  for(auto& q : p) { mx += q.first; my += q.second; }
  mx /= double(p.size()); my /= double(p.size());
  double sxx = 0, sxy = 0;
  for(auto& q : p) { sxx += (q.first - mx) * (q.first - mx); sxy += (q.first - mx) * (q.second - my); }
  f.slope = sxy / sxx;
  f.ratio = hi / lo;
  return f;
}

double ours_total(const Graph_case& c) { return c.ours_status == "ok" ? c.ours.at("seconds") : std::nan(""); }
double ours_cpu(const Graph_case& c) { return c.ours_status == "ok" ? c.ours.at("cpu") : std::nan(""); }

// Time per vertex of the smooth f across the torus and Loop series.
void write_linear_targets(std::ostream& out, const std::vector<Graph_case>& rs)
{
  for(const char* series : {"torus", "loop"}) {
    const Fit f = fit(rs, series, "smooth", ours_total), fc = fit(rs, series, "smooth", ours_cpu);
    if(f.points < 2) continue;
    out << "| linear: time/vertex within 1.5× from 10k to 2M (smooth f, " << series << " series) | max/min time per vertex "
        << fmt(f.ratio) << "; " << fmt(fc.ratio) << " over n = " << fmt_n(f.n_min) << "…" << fmt_n(f.n_max) << " ("
        << f.points << " sizes); log-log slope " << fmt(f.slope) << "; " << fmt(fc.slope) << " | "
        << verdict(f.ratio <= 1.5, fc.ratio <= 1.5) << " |\n";
  }
}

// Ours against one connected_components on the smooth f.
void write_fast_target(std::ostream& out, const std::vector<Graph_case>& rs)
{
  double worst = 0, worst_cpu = 0;
  std::string where, where_cpu;
  for(const Graph_case& c : rs)
    if(c.function == "smooth" && c.ours_status == "ok" && c.n >= 10000 && !std::isnan(c.cc)) {
      const double r = c.ours.at("seconds") / c.cc, rc = c.ours.at("cpu") / c.cc_cpu;
      if(r > worst) { worst = r; where = c.mesh; }
      if(rc > worst_cpu) { worst_cpu = rc; where_cpu = c.mesh; }
    }
  const Graph_case* m = nearest_case(rs, "torus", "smooth", 1000000);
  out << "| fast: ours ≤ 4× one connected_components (smooth f) | "
      << (m ? "torus " + fmt_n(m->n) + ": " + ratio(m->ours.at("seconds"), m->cc) + "×; " +
                  ratio(m->ours.at("cpu"), m->cc_cpu) + "×. " : std::string())
      << "Worst over all meshes with n ≥ 10k: " << fmt(worst) << "× (" << where << "); " << fmt(worst_cpu) << "× ("
      << where_cpu << ") | " << verdict(worst <= 4, worst_cpu <= 4) << " |\n";
}

// Peak memory above the mesh at 1M vertices, smooth f.
void write_memory_target(std::ostream& out, const std::vector<Graph_case>& rs)
{
  const Graph_case* m = nearest_case(rs, "torus", "smooth", 1000000);
  if(m) {
    const double b = m->ours.at("peak_kb") * 1024 / double(m->n);
    out << "| memory: peak above the loaded mesh ≤ 250 bytes/vertex at 1M (smooth f) | torus " << fmt_n(m->n) << ": "
        << fmt(b) << " B/vertex";
    const Graph_case* l = nearest_case(rs, "loop", "smooth", 1000000);
    if(l) out << "; Loop " << fmt_n(l->n) << ": " << fmt(l->ours.at("peak_kb") * 1024 / double(l->n)) << " B/vertex";
    out << " | " << (b <= 250 ? "met" : "NOT met") << " |\n";
  }
}

// The exact graph of the noisy f against the smooth f at the same n (ours: the automatic path).
void write_noisy_target(std::ostream& out, const std::vector<Graph_case>& rs)
{
  double worst = 0, worst_cpu = 0;
  std::string where;
  std::size_t failed = 0, compared = 0;
  for(const Graph_case& c : rs)
    if(c.function == "noisy" && c.n >= 10000) {
      const Graph_case* sm = smooth_of(rs, c);
      if(!sm || sm->ours_status != "ok") continue;
      if(c.ours_status != "ok") { ++failed; continue; }
      ++compared;
      const double r = c.ours.at("seconds") / sm->ours.at("seconds"), rc = c.ours.at("cpu") / sm->ours.at("cpu");
      if(r > worst) { worst = r; where = c.mesh; }
      worst_cpu = std::max(worst_cpu, rc);
    }
  out << "| noisy f (s ≈ n/10) ≤ 3× smooth at the same n | worst over the " << compared
      << " meshes with n ≥ 10k where it ran: " << fmt(worst) << "×; " << fmt(worst_cpu) << "× (" << where << "); "
      << failed << " more without a result | " << verdict(worst <= 3 && failed == 0, worst_cpu <= 3 && failed == 0)
      << " |\n";
}

// The table of one series.
void write_series_table(std::ostream& out, const std::vector<Graph_case>& rs, const std::string& series,
                        const std::string& title, const Options& opt)
{
  bool any = false;
  for(const Graph_case& c : rs) any = any || c.series == series;
  if(!any) return;
  out << "## " << title << "\n\n";
  out << "| mesh | n | f | s | L | nodes/arcs | setup | order | classify | trace | cut | patches | assemble | **ours** "
         "| ours cpu | ns/vertex | B/vertex | cc | ours/cc (cpu) | incr | incr/ours | vtk | vtk/ours (cpu) | vtk nodes/arcs | agreement |\n";
  out << "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
  for(const Graph_case& c : rs) {
    if(c.series != series) continue;
    const bool ok = c.ours_status == "ok";
    auto o = [&](const char* k) { return ok ? fmt_ms(c.ours.at(k)) : std::string("–"); };
    const double total = ok ? c.ours.at("seconds") : std::nan("");
    const double cpu = ok ? c.ours.at("cpu") : std::nan("");
    out << "| " << c.mesh << " | " << c.n << " | " << c.function << " | " << c.s << " | "
        << (ok ? c.ours_info.at("L") : (c.predicted_capped ? "> " : "") + std::to_string(c.predicted_L)) << " | "
        << (ok ? c.ours_info.at("nodes") + "/" + c.ours_info.at("arcs") : c.ours_status + ": " + c.ours_message) << " | "
        << o("setup") << " | " << o("order") << " | " << o("classify") << " | " << o("trace") << " | " << o("cut")
        << " | " << o("patches") << " | " << o("assemble") << " | **" << fmt_ms(total)
        << (ok && c.ours_runs < 3 ? " (" + std::to_string(c.ours_runs) + " run)" : "") << "** | " << fmt_ms(cpu) << " | "
        << (ok ? fmt(total * 1e9 / double(c.n)) : "–") << " | "
        << (ok ? fmt(c.ours.at("peak_kb") * 1024 / double(c.n)) : "–") << " | ";
    write_peer_cells(out, c, total, cpu, opt);
  }
  out << "\n";
}

// One more run of `job`: a raw.csv line, its samples, and its info from its first run.
void run_graph_job_once(Context& ctx, const Case_id& id, const Mesh& mesh, Scalar_map f, Graph_job& job)
{
  Graph_runs& g = *job.result;
  const int r = g.runs;
  Child_result res = run_in_child([&](Kv& kv) { job_ours(mesh, f, r == 0, kv, job.whole_cut_size, job.contouring); },
                                  ctx.opt.ours_budget, ctx.opt.mem_limit_gb);
  std::string extra = "cpu=" + res.str("cpu");
  for(const char* k : {"loops", "saddle_nodes", "cut_faces", "page_faults", "path", "saddles", "traced_saddles", "sort",
                       "sweeps", "contour_tree"})
    extra += std::string(" ") + k + "=" + res.str(k);
  ctx.raw.row(id, job.method, r, res, extra);
  if(res.status != "ok") { g.status = res.status; g.message = res.message; return; }
  for(const char* k : {"setup", "order", "classify", "trace", "cut", "patches", "assemble", "sort", "sweeps",
                       "contour_tree", "seconds", "cpu", "peak_kb"})
    g.samples[k].push_back(res.num(k));
  if(r == 0) {
    for(const char* k : {"nodes", "arcs", "contours", "L", "cut_vertices", "cut_faces", "loops", "saddle_nodes", "path",
                         "saddles", "traced_saddles"})
      g.info[k] = res.str(k);
    g.signature.nodes = res.str("sig_nodes"); g.signature.arcs = res.str("sig_arcs");
  }
  ++g.runs;
  job.finished = enough_runs(res.num("seconds"), g.runs);
}

} // namespace

void run_graph_jobs(Context& ctx, const Case_id& id, const Mesh& mesh, Scalar_map f, int repeats,
                    std::vector<Graph_job>& jobs)
{
  for(Graph_job& job : jobs) job.result->status = "ok";
  for(int r = 0; r < repeats; ++r)
    for(Graph_job& job : jobs)
      if(!job.finished && job.result->status == "ok") run_graph_job_once(ctx, id, mesh, f, job);
  for(Graph_job& job : jobs)
    for(auto& kvp : job.result->samples) job.result->median[kvp.first] = median(kvp.second);
}

Graph_job ours_job(const Graph_case& c, Graph_runs& result)
{
  // The cut along all the critical contours is as big as their length: its size is reported
  // only where their predicted length is within the budget.
  return {"ours", CGAL::Reeb_graph_contouring::automatic, !c.predicted_capped, &result};
}

void take_ours(const Graph_runs& g, Graph_case& c, Graph_signature& signature)
{
  c.ours_status = g.status; c.ours_message = g.message; c.ours_runs = g.runs;
  c.ours = g.median; c.ours_info = g.info; c.ours_run_seconds = g.of_runs("seconds");
  signature = g.signature;
}

void write_scaling_targets(std::ostream& out, const std::vector<Graph_case>& rs)
{
  write_linear_targets(out, rs);
  write_fast_target(out, rs);
  write_memory_target(out, rs);
  write_noisy_target(out, rs);
}

void write_scaling_slopes(std::ostream& out, const std::vector<Graph_case>& rs)
{
  const Fit f = fit(rs, "torus", "noisy", ours_total);
  const Fit v = fit(rs, "torus", "smooth", [](const Graph_case& c) { return c.vtk_status == "ok" ? c.vtk : std::nan(""); });
  const Fit vn = fit(rs, "torus", "noisy", [](const Graph_case& c) { return c.vtk_status == "ok" ? c.vtk : std::nan(""); });
  const Fit cc = fit(rs, "torus", "smooth", [](const Graph_case& c) { return c.cc; });
  const Fit inc = fit(rs, "torus", "noisy", [](const Graph_case& c) { return c.incr_total; });
  out << "\nLog-log slopes of wall time against n (torus series): ours smooth "
      << fmt(fit(rs, "torus", "smooth", ours_total).slope) << " (CPU " << fmt(fit(rs, "torus", "smooth", ours_cpu).slope)
      << "), ours noisy " << fmt(f.slope) << " (" << f.points << " sizes), connected_components " << fmt(cc.slope)
      << ", VTK smooth " << fmt(v.slope) << " (" << v.points << " sizes), VTK noisy " << fmt(vn.slope) << " ("
      << vn.points << " sizes), incremental noisy " << fmt(inc.slope) << ".\n\n";
}

void write_series_tables(std::ostream& out, const std::vector<Graph_case>& rs, const Options& opt)
{
  auto section = [&](const std::string& series, const std::string& title) { write_series_table(out, rs, series, title, opt); };
  section("torus", "Scaling series: procedural torus (varying tube radius), near-equilateral grid");
  section("s-series", "Scaling in s: one torus, noise calibrated to several saddle densities s/n");
  section("loop", "Scaling series: Loop subdivision of rocker-arm.off (genus 1)");
  section("real", "Shared real meshes");
  out << "Noise amplitudes (noisy f = smooth + A · mean edge length · uniform[-1,1] per vertex, A calibrated per mesh "
         "for s ≈ n/10) and every single run are in `raw.csv`.\n";
}

void write_svg(const std::vector<Graph_case>& rs, const std::string& path)
{
  std::vector<Series_plot> time_series;
  auto add = [&](const std::string& series, const std::string& function, const std::string& label,
                 const std::string& color, bool dashed, const std::function<double(const Graph_case&)>& value,
                 bool vtk_stops = false) {
    Series_plot s;
    s.label = label; s.color = color; s.dashed = dashed;
    for(const Graph_case& c : rs) {
      if(c.series != series || c.function != function) continue;
      const double v = value(c);
      if(!std::isnan(v) && v > 0) s.points.emplace_back(double(c.n), v);
      else if(vtk_stops && c.vtk_status == "stopped" && c.vtk_budget > 0) s.stopped.emplace_back(double(c.n), c.vtk_budget);
    }
    if(!s.points.empty() || !s.stopped.empty()) time_series.push_back(s);
  };
  auto ours = [](const Graph_case& c) { return c.ours_status == "ok" ? c.ours.at("seconds") : std::nan(""); };
  auto vtk = [](const Graph_case& c) { return c.vtk_status == "ok" ? c.vtk : std::nan(""); };
  add("torus", "smooth", "connected_components (torus)", "#2ca02c", false, [](const Graph_case& c) { return c.cc; });
  add("torus", "smooth", "incremental, smooth f (torus)", "#9467bd", false, [](const Graph_case& c) { return c.incr_total; });
  add("torus", "noisy", "incremental, noisy f (torus)", "#9467bd", true, [](const Graph_case& c) { return c.incr_total; });
  add("torus", "smooth", "VTK, smooth f (torus) [△ stopped]", "#d62728", false, vtk, true);
  add("torus", "noisy", "VTK, noisy f (torus) [△ stopped]", "#d62728", true, vtk, true);
  add("torus", "smooth", "ours, smooth f (torus)", "#1f77b4", false, ours);
  add("torus", "noisy", "ours, noisy f (torus)", "#1f77b4", true, ours);
  add("loop", "smooth", "ours, smooth f (Loop series)", "#17becf", false, ours);
  add("loop", "noisy", "ours, noisy f (Loop series)", "#17becf", true, ours);
  {
    Series_plot s;
    s.label = "ours, smooth f (real meshes)"; s.color = "#ff7f0e"; s.markers_only = true;
    for(const Graph_case& c : rs)
      if(c.series == "real" && c.function == "smooth" && c.ours_status == "ok" && c.n >= 100)
        s.points.emplace_back(double(c.n), c.ours.at("seconds"));
    if(!s.points.empty()) time_series.push_back(s);
  }
  double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
  for(auto& s : time_series) {
    for(auto& p : s.points) { xmin = std::min(xmin, p.first); xmax = std::max(xmax, p.first); ymin = std::min(ymin, p.second); ymax = std::max(ymax, p.second); }
    for(auto& p : s.stopped) { xmin = std::min(xmin, p.first); xmax = std::max(xmax, p.first); ymax = std::max(ymax, p.second * 1.5); }
  }
  std::ofstream os(path);
  const double W = 1200, H = 560;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
     << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  if(time_series.empty()) { os << "<text x='20' y='40'>no results</text>\n</svg>\n"; return; }
  auto seconds_tick = [](double v) {
    if(v >= 1) return fmt(v) + " s";
    if(v >= 1e-3) return fmt(v * 1e3) + " ms";
    if(v >= 1e-6) return fmt(v * 1e6) + " µs";
    return fmt(v * 1e9) + " ns";
  };
  Svg_panel left(90, 40, 460, 380, xmin, xmax, ymin, ymax);
  left.axes(os, "Time (median) against n, log-log", "wall-clock time", seconds_tick);
  // A slope-1 guide through the first point of our smooth torus series.
  for(auto& s : time_series)
    if(s.label.rfind("ours, smooth f (torus)", 0) == 0 && !s.points.empty()) {
      const auto p = s.points.front();
      const double x1 = xmax, y1 = p.second * x1 / p.first;
      os << "<line x1='" << left.X(p.first) << "' y1='" << left.Y(p.second) << "' x2='" << left.X(x1) << "' y2='"
         << left.Y(y1) << "' stroke='#999' stroke-dasharray='2,3'/>\n";
      os << "<text x='" << left.X(x1) - 4 << "' y='" << left.Y(y1) + 14 << "' font-size='11' fill='#777' text-anchor='end'>"
         << "slope 1</text>\n";
    }
  for(auto& s : time_series) left.series(os, s);

  // Right panel: time per vertex.
  std::vector<Series_plot> per_vertex;
  double pmin = 1e300, pmax = 0;
  for(auto s : time_series) {
    for(auto& p : s.points) { p.second = p.second / p.first; pmin = std::min(pmin, p.second); pmax = std::max(pmax, p.second); }
    for(auto& p : s.stopped) { p.second = p.second / p.first; pmax = std::max(pmax, p.second); }
    per_vertex.push_back(s);
  }
  Svg_panel right(680, 40, 460, 380, xmin, xmax, pmin, pmax);
  right.axes(os, "Time per input vertex (median)", "time per vertex", seconds_tick);
  for(auto& s : per_vertex) right.series(os, s);

  // Legend.
  double ly = 470;
  double lx = 90;
  int k = 0;
  for(auto& s : time_series) {
    const double x = lx + (k % 3) * 370, y = ly + (k / 3) * 20;
    if(s.markers_only) os << "<circle cx='" << x + 14 << "' cy='" << y - 4 << "' r='3' fill='" << s.color << "'/>\n";
    else
      os << "<line x1='" << x << "' y1='" << y - 4 << "' x2='" << x + 28 << "' y2='" << y - 4 << "' stroke='" << s.color
         << "' stroke-width='2'" << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/>\n";
    os << "<text x='" << x + 36 << "' y='" << y << "' font-size='12'>" << s.label << "</text>\n";
    ++k;
  }
  os << "</svg>\n";
}


} // namespace bench
