// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "functions.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"
#include "harness/scalar_values.h"

#include <CGAL/Reeb_graph/geodesic_distance_function.h>
#include <CGAL/Reeb_graph/harmonic_function.h>
#include <CGAL/Reeb_graph/height_function.h>
#ifdef REEB_GRAPH_HAS_SPECTRA
#include <CGAL/Reeb_graph/laplacian_eigenfunctions.h>
#endif

#include <algorithm>
#include <functional>
#include <iomanip>
#include <iostream>
#include <set>
#include <sstream>

namespace bench {

namespace {

// Each job computes one function through the public API, then compute_reeb_graph on it
// (job_ours), in the same child, so that the values need not travel back to the parent.
struct Scalar_function_spec
{
  std::string label;         // short, for raw.csv
  std::string description;   // for the table
  // Fills f and returns what the function chose or reports (source, pair, residual, eigenvalue).
  std::function<std::string(const Mesh&, Scalar_map, Vertex source)> compute;
};

// The source of the geodesic distance: the lowest vertex along the height direction, an
// extremity of the shape (vertex 0 can be anywhere, e.g. in the middle of a torus row).
Vertex lowest_vertex(const Mesh& m)
{
  const std::vector<double> h = height_values(m);
  return Vertex(Mesh::size_type(std::min_element(h.begin(), h.end()) - h.begin()));
}

std::string geodesic(const Mesh& m, Scalar_map f, Vertex source, CGAL::Geodesic_mode mode)
{
  CGAL::compute_geodesic_distance_function(m, f, std::vector<Vertex>{source}, mode);
  return "source " + std::to_string(std::size_t(source));
}

std::string harmonic_far_pair(const Mesh& m, Scalar_map f, CGAL::Laplacian_weights weights)
{
  const auto r = CGAL::compute_harmonic_function_between_far_vertices(m, f, weights);
  std::ostringstream os;
  os << "pair " << r.minimum_index << " → " << r.maximum_index << "; residual " << std::setprecision(2)
     << r.relative_residual;
  return os.str();
}

#ifdef REEB_GRAPH_HAS_SPECTRA
std::string first_eigenfunction(const Mesh& m, Scalar_map f, CGAL::Laplacian_eigenproblem problem)
{
  CGAL::Laplacian_eigen_options options;
  options.problem = problem;
  const CGAL::Laplacian_eigenfunction_result r = CGAL::compute_laplacian_eigenfunction(m, f, 1, options);
  std::ostringstream os;
  os << "λ1 = " << std::setprecision(4) << r.eigenvalue << (r.repeated ? " (repeated)" : "") << "; Krylov "
     << r.krylov_dimension;
  return os.str();
}
#endif

std::vector<Scalar_function_spec> scalar_functions()
{
  typedef CGAL::Laplacian_weights W;
  std::vector<Scalar_function_spec> fs = {
    {"height", "height along (0.3, 0.5, 0.81)",
     [](const Mesh& m, Scalar_map f, Vertex) { CGAL::compute_height_function(m, f, height_direction); return std::string(); }},
    {"geodesic-direct", "geodesic distance, heat method, direct",
     [](const Mesh& m, Scalar_map f, Vertex s) { return geodesic(m, f, s, CGAL::Geodesic_mode::direct); }},
    {"geodesic-idt", "geodesic distance, heat method, intrinsic Delaunay",
     [](const Mesh& m, Scalar_map f, Vertex s) { return geodesic(m, f, s, CGAL::Geodesic_mode::intrinsic_delaunay); }},
    {"harmonic-cot", "harmonic, far pair, cotangent weights",
     [](const Mesh& m, Scalar_map f, Vertex) { return harmonic_far_pair(m, f, W::cotangent); }},
    {"harmonic-mean_value", "harmonic, far pair, mean-value weights",
     [](const Mesh& m, Scalar_map f, Vertex) { return harmonic_far_pair(m, f, W::mean_value); }},
    {"harmonic-uniform", "harmonic, far pair, uniform weights",
     [](const Mesh& m, Scalar_map f, Vertex) { return harmonic_far_pair(m, f, W::uniform); }}};
#ifdef REEB_GRAPH_HAS_SPECTRA
  typedef CGAL::Laplacian_eigenproblem P;
  fs.push_back({"eigen1-cot", "1st eigenfunction, L_cot f = λ B f (lumped B)",
                [](const Mesh& m, Scalar_map f, Vertex) { return first_eigenfunction(m, f, P::cotangent); }});
  fs.push_back({"eigen1-graph", "1st eigenfunction, graph Laplacian L f = λ f",
                [](const Mesh& m, Scalar_map f, Vertex) { return first_eigenfunction(m, f, P::uniform); }});
#endif
  return fs;
}

void job_scalar_function(const Mesh& mesh, Scalar_map f, const Scalar_function_spec& spec, Vertex source, Kv& kv)
{
  const long base = memory_baseline_kb();
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const std::string info = spec.compute(mesh, f, source);
  kv.put_double("fn_seconds", now_seconds() - t0);
  kv.put_double("fn_cpu", cpu_seconds() - c0);
  kv.put("fn_peak_kb", memory_peak_above_kb(base));
  kv.put("fn_info", one_line(info));
  std::vector<double> values(num_vertices(mesh));
  for(Vertex v : vertices(mesh)) values[std::size_t(v)] = f[v];
  kv.put("s", count_saddles(mesh, values).saddles);
  // The function's times must survive a failure of the graph (run_in_child drops the keys of
  // a job that throws).
  try { job_ours(mesh, f, false, kv); }
  catch(const std::exception& e) { kv.put("rg_error", one_line(e.what())); }
}

// The largest shared mesh and a generated one of about 1M vertices (quick: 12.8k and 100k).
std::vector<Named_mesh> function_meshes(const Options& o)
{
  if(o.quick) return {subdivided_genus2(o.bundled_mesh), generated_torus(100000)};
  return {shared_mesh(o.data_dir, "igea"), generated_torus(1000000)};
}

// Section "functions": every scalar function of the package on `mesh`, each followed by
// compute_reeb_graph on its values; repeats as for ours, fewer when long.
void run_functions_on(Context& ctx, const std::string& name, Mesh& mesh, std::vector<Function_summary>& results)
{
  if(ctx.too_large(num_vertices(mesh))) return;
  const std::size_t n = num_vertices(mesh);
  const int repeats = ctx.opt.repeats(n);
  const Vertex source = lowest_vertex(mesh);
  Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
  std::cout << "[functions] " << name << ": n=" << n << std::flush;
  for(const Scalar_function_spec& spec : scalar_functions()) {
    Function_summary c;
    c.mesh = name; c.label = spec.label; c.description = spec.description; c.n = n; c.load = load_average();
    Case_id row = mesh_id("functions", name, mesh, spec.label);
    std::map<std::string, std::vector<double> > samples;
    for(int r = 0; r < repeats; ++r) {
      Child_result res = run_in_child([&](Kv& kv) { job_scalar_function(mesh, f, spec, source, kv); },
                                      ctx.opt.function_budget + ctx.opt.ours_budget, ctx.opt.mem_limit_gb);
      row.s = std::size_t(res.num("s", 0));
      ctx.raw.row(row, "function", r, with_values(res, {{"seconds", res.str("fn_seconds")}, {"peak_kb", res.str("fn_peak_kb")}}),
               "cpu=" + res.str("fn_cpu") + " " + res.str("fn_info"));
      if(res.status != "ok") {
        if(c.runs == 0) { c.status = res.status; c.message = res.message; }
        break;
      }
      c.status = "ok";
      c.info = res.str("fn_info");
      for(const char* k : {"fn_seconds", "fn_cpu", "fn_peak_kb"}) samples[k].push_back(res.num(k));
      Child_result graph = res;
      if(!res.str("rg_error").empty()) { graph.status = "error"; graph.message = res.str("rg_error"); }
      ctx.raw.row(row, "ours", r, graph, "cpu=" + res.str("cpu") + " loops=" + res.str("loops") +
                                       " saddle_nodes=" + res.str("saddle_nodes"));
      c.rg_status = graph.status; c.rg_message = graph.message;
      if(graph.status == "ok") {
        for(const char* k : {"seconds", "cpu", "peak_kb"}) samples[k].push_back(res.num(k));
        for(const char* k : {"s", "nodes", "arcs", "loops", "L"}) c.graph[k] = res.str(k);
      }
      ++c.runs;
      if(enough_runs(res.num("fn_seconds") + res.num("seconds", 0), c.runs)) break;
    }
    for(auto& kvp : samples) c.median[kvp.first] = median(kvp.second);
    std::cout << " | " << spec.label << " " << (c.status == "ok" ? fmt_ms(c.median["fn_seconds"]) + "ms" : c.status)
              << " rg " << (c.rg_status == "ok" ? fmt_ms(c.median["seconds"]) + "ms" : c.rg_status) << std::flush;
    results.push_back(c);
  }
  mesh.remove_property_map(f);
  std::cout << std::endl;
}

} // namespace

void run_functions(Context& ctx, std::vector<Function_summary>& results)
{
  for(const Named_mesh& nm : function_meshes(ctx.opt)) {
    Mesh m;
    if(make_wanted_mesh(ctx, nm, m)) run_functions_on(ctx, nm.name, m, results);
  }
}

void write_function_section(std::ostream& out, const std::vector<Function_summary>& fs, const Options& opt)
{
  if(fs.empty()) return;
  out << "## Scalar functions of the package, and compute_reeb_graph on their result\n\n"
         "Each function through its public call, then `compute_reeb_graph` (builder construction + call, as *ours* "
         "above) on the values it wrote, both in the same forked child; medians over the repeats (*runs*), in "
         "milliseconds, wall (CPU). *fn / rg* = function time / Reeb graph time: above 1 the function dominates. "
         "Memory = peak above the loaded mesh during the function, per vertex. s = saddle vertices of the function "
         "(the benchmark's own link count). Geodesic: `compute_geodesic_distance_function` from one source, the "
         "lowest vertex along (0.3, 0.5, 0.81). Harmonic: `compute_harmonic_function_between_far_vertices` (the "
         "two Dijkstra sweeps that pick the pair are in its time; mean-value weights are not symmetric: sparse LU, "
         "the others LDLT). Eigenfunction: `compute_laplacian_eigenfunction(k = 1)` (Spectra shift-invert Lanczos "
         "on one sparse LDLT of L − σB; 3 eigenpairs). Each function run is stopped past "
      << fmt(opt.function_budget) << " s (plus the Reeb graph's budget) or "
      << fmt(opt.mem_limit_gb) << " GB of address space above the parent.\n\n";
  out << "| mesh | n | function | runs | **function** | function cpu | function B/vertex | **compute_reeb_graph** "
         "| rg cpu | fn / rg | s | nodes/arcs | loops | L | load | chosen / reported |\n"
         "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
  for(const Function_summary& c : fs) {
    auto m = [&](const char* k) { auto it = c.median.find(k); return it == c.median.end() ? std::nan("") : it->second; };
    auto g = [&](const char* k) { auto it = c.graph.find(k); return it == c.graph.end() ? std::string("–") : it->second; };
    out << "| " << c.mesh << " | " << c.n << " | " << c.description << " | " << c.runs << " | ";
    if(c.status != "ok") {
      out << c.status << ": " << c.message << " | | | | | | | | | | " << fmt(c.load, 2) << " | |\n";
      continue;
    }
    out << "**" << fmt_ms(m("fn_seconds")) << "** | " << fmt_ms(m("fn_cpu")) << " | "
        << fmt(m("fn_peak_kb") * 1024 / double(c.n)) << " | ";
    if(c.rg_status == "ok")
      out << "**" << fmt_ms(m("seconds")) << "** | " << fmt_ms(m("cpu")) << " | " << ratio(m("fn_seconds"), m("seconds"))
          << " (" << ratio(m("fn_cpu"), m("cpu")) << ") | ";
    else
      out << c.rg_status << ": " << c.rg_message << " | | | ";
    out << g("s") << " | " << g("nodes") << "/" << g("arcs") << " | " << g("loops") << " | " << g("L") << " | "
        << fmt(c.load, 2) << " | " << c.info << " |\n";
  }
  // Which dominates, per mesh, over the functions that solve a system (all but the height).
  std::set<std::string> meshes;
  for(const Function_summary& c : fs) meshes.insert(c.mesh);
  out << "\n";
  for(const std::string& mesh : meshes) {
    std::vector<double> r;
    for(const Function_summary& c : fs)
      if(c.mesh == mesh && c.label != "height" && c.status == "ok" && c.rg_status == "ok")
        r.push_back(c.median.at("fn_seconds") / c.median.at("seconds"));
    if(r.empty()) continue;
    std::sort(r.begin(), r.end());
    out << "- " << mesh << ": the " << r.size() << " functions other than the height take " << fmt(r.front()) << "× to "
        << fmt(r.back()) << "× the time of compute_reeb_graph on their result (wall).\n";
  }
  out << "\n";
}

} // namespace bench
