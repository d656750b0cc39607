// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "graph_series.h"

#include "harness/format.h"
#include "harness/measurement.h"
#include "harness/meshes.h"
#include "harness/scalar_values.h"
#include "parallel.h"
#include "paths.h"
#include "peers.h"
#include "pruning.h"
#include "scaling.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

namespace bench {

namespace {

struct Function_spec { std::string label; double saddle_ratio; };   // ratio 0: smooth height

std::vector<std::size_t> torus_sizes(const Options& o)
{
  if(o.quick) return {10000, 31623, 100000, 316228};
  return {10000, 31623, 100000, 316228, 1000000, 2000000};
}

std::vector<std::string> real_mesh_files(const Options& o)
{
  std::vector<std::string> files;
  if(!std::filesystem::is_directory(o.data_dir)) return files;
  for(auto& e : std::filesystem::directory_iterator(o.data_dir))
    if(e.path().extension() == ".off") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if(o.quick) {
    const std::set<std::string> keep = {"torus.off", "eight.off", "rocker-arm.off", "armadillo.off", "kitten.nv40k.off",
                                        "camelhead.off", "cow.off"};
    files.erase(std::remove_if(files.begin(), files.end(),
                               [&](const std::string& f) { return !keep.count(std::filesystem::path(f).filename().string()); }),
                files.end());
  }
  return files;
}

// Every function of `functions` on `mesh`: the cases of ours, the two paths, pruned (noisy f),
// parallel (smooth f), incremental (when the predicted length of all the critical contours is
// within the budget: it needs their cut) and VTK, after one connected_components yardstick per
// mesh.
void run_mesh(Context& ctx, Vtk_runs& vtk, std::vector<Graph_case>& cases, const std::string& series,
              const std::string& name, Mesh& mesh,
              const std::vector<Function_spec>& functions = {{"smooth", 0}, {"noisy", 0.1}}, bool run_vtk = true)
{
  const Options& opt = ctx.opt;
  if(!ctx.wanted(name) || ctx.too_large(num_vertices(mesh))) return;
  const double t_mesh = now_seconds();
  const std::size_t n = num_vertices(mesh);
  const std::vector<double> smooth = height_values(mesh);
  const int repeats = opt.repeats(n);
  std::cout << "[" << series << "] " << name << ": n=" << n << " faces=" << num_faces(mesh) << std::flush;

  const Case_id id = mesh_id(series, name, mesh);
  const Cc_medians cc = run_cc(ctx, id, mesh, repeats);
  std::cout << " cc=" << fmt_ms(cc.seconds) << "ms" << std::flush;

  for(const Function_spec& spec : functions) {
    Graph_case c;
    static_cast<Case_id&>(c) = id;
    c.function = spec.label;
    if(opt.only_paths() && !in_paths_section(c)) continue;
    std::vector<double> values = smooth;
    if(spec.saddle_ratio > 0) values = noisy_values(mesh, smooth, spec.saddle_ratio, c.noise_amplitude);
    Scalar_map f = add_scalar_map(mesh, values);
    const Saddle_count sc = count_saddles(mesh, values);
    c.s = sc.saddles; c.s_mult = sc.multiplicity;
    cc.copy_to(c);
    const std::size_t max_L = series == "real" ? std::min(opt.max_L, opt.max_L_real) : opt.max_L;
    const Contour_estimate est = estimate_contours(mesh, values, max_L);
    c.predicted_L = est.L; c.predicted_capped = est.capped;

    Graph_runs ours;
    std::vector<Graph_job> jobs{ours_job(c, ours)};
    if(in_paths_section(c)) add_path_jobs(c, max_L, jobs);
    run_graph_jobs(ctx, c, mesh, f, in_paths_section(c) ? opt.paths_rounds : repeats, jobs);
    Graph_signature signature;
    take_ours(ours, c, signature);
    if(in_paths_section(c)) run_output_alone(ctx, repeats, c);
    if(!opt.only_paths()) {
      if(spec.saddle_ratio > 0) run_pruned(ctx, mesh, f, repeats, c);
#ifdef CGAL_LINKED_WITH_TBB
      else if(c.ours_status == "ok") run_parallel(ctx, mesh, f, repeats, signature, c);
#endif
      if(c.ours_status == "ok" && !c.predicted_capped) run_incremental(ctx, mesh, f, c);
      if(opt.vtk && run_vtk) vtk.run(ctx, mesh, values, repeats, signature, c);
    }

    std::cout << " | " << spec.label << ": s=" << c.s << " L=" << c.predicted_L << (est.capped ? "+" : "")
              << " ours=" << (c.ours_status == "ok" ? fmt_ms(c.ours["seconds"]) : "–") << "ms (" << c.ours_status << ")";
    if(in_paths_section(c))
      std::cout << " all-saddles=" << fmt_ms(c.all_saddles.at("seconds")) << "ms (" << c.all_saddles.status
                << ") loop-saddles=" << fmt_ms(c.loop_saddles.at("seconds")) << "ms (" << c.loop_saddles.status << ")";
    std::cout << " vtk=" << fmt_ms(c.vtk) << "ms (" << c.vtk_status << ")" << std::flush;
    cases.push_back(c);
    mesh.remove_property_map(f);
  }
  std::cout << " [" << fmt(now_seconds() - t_mesh) << " s]" << std::endl;
}

} // namespace

void run_graph_series(Context& ctx, std::vector<Graph_case>& cases)
{
  const Options& opt = ctx.opt;
  Vtk_runs vtk;
  for(std::size_t n : torus_sizes(opt)) {
    if(opt.max_n && n > opt.max_n) continue;
    Mesh m = make_torus(n);
    run_mesh(ctx, vtk, cases, "torus", "torus-" + fmt_n(num_vertices(m)), m);
  }
  {
    // Scaling in s at fixed n: the same torus, noise calibrated to several saddle densities.
    const std::size_t n = opt.quick ? 31623 : 100000;
    const std::string name = "torus-" + fmt_n(n) + "-s";
    if(!opt.only_paths() && ctx.wanted(name) && (!opt.max_n || n <= opt.max_n)) {
      Mesh m = make_torus(n);
      std::vector<Function_spec> fs;
      for(double r : {0.0001, 0.001, 0.01, 0.03}) {
        std::ostringstream label;
        label << "s/n=" << r;
        fs.push_back({label.str(), r});
      }
      run_mesh(ctx, vtk, cases, "s-series", "torus-" + fmt_n(num_vertices(m)), m, fs, false);
    }
  }
  if(ctx.wanted("rocker-arm-loop")) {
    // Loop subdivision of a shared mesh: about 4x the vertices per level.
    const std::string file = (std::filesystem::path(opt.data_dir) / "rocker-arm.off").string();
    Mesh m;
    std::string why;
    if(load_mesh(file, m, why)) {
      const int levels = opt.quick ? 1 : 4;
      for(int level = 1; level <= levels; ++level) {
        if(opt.max_n && num_vertices(m) * 4 > opt.max_n) break;
        loop_subdivide_once(m);
        run_mesh(ctx, vtk, cases, "loop", "rocker-arm-loop" + std::to_string(level), m);
      }
    } else {
      std::cout << "skipping the Loop series: " << file << ": " << why << std::endl;
    }
  }
  for(const std::string& file : real_mesh_files(opt)) {
    Mesh m;
    std::string why;
    const std::string name = std::filesystem::path(file).stem().string();
    if(!ctx.wanted(name)) continue;
    if(!load_mesh(file, m, why)) { std::cout << "[real] " << name << ": skipped (" << why << ")" << std::endl; continue; }
    run_mesh(ctx, vtk, cases, "real", name, m);
  }
}

const Graph_case* smooth_of(const std::vector<Graph_case>& rs, const Graph_case& c)
{
  for(const Graph_case& d : rs) if(d.series == c.series && d.mesh == c.mesh && d.function == "smooth") return &d;
  return nullptr;
}

const Graph_case* nearest_case(const std::vector<Graph_case>& rs, const std::string& series, const std::string& function,
                               std::size_t near_n)
{
  const Graph_case* best = nullptr;
  auto distance = [&](const Graph_case& c) { return std::abs(std::log(double(c.n) / double(near_n))); };
  for(const Graph_case& c : rs)
    if(c.series == series && c.function == function && c.ours_status == "ok" && (!best || distance(c) < distance(*best)))
      best = &c;
  return best;
}

void write_graph_sections(std::ostream& out, const std::vector<Graph_case>& rs, const Options& opt)
{
  out << "## Targets\n\n| target | measured (wall-clock medians; CPU-time medians) | verdict |\n|---|---|---|\n";
  write_scaling_targets(out, rs);
  write_paths_targets(out, rs);
  write_pruning_target(out, rs);
  write_peer_targets(out, rs);
  write_scaling_slopes(out, rs);
  write_series_tables(out, rs, opt);
  write_paths_section(out, rs);
}

} // namespace bench
