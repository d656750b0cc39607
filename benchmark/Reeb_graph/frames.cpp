// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "frames.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"
#include "harness/scalar_values.h"

#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/height_function.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <numeric>

namespace bench {

namespace {

// The height direction of frame k: it turns by 2 degrees per frame about the z axis, starting
// at the benchmark's height direction.
K::Vector_3 frame_direction(int k)
{
  const double pi = 3.14159265358979323846;
  const double a = double(k) * 2 * pi / 180;
  const double x = height_direction.x(), y = height_direction.y();
  return K::Vector_3(x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a), height_direction.z());
}

// Per frame, the same f is given to a fresh compute_reeb_graph and to one builder made before
// the first frame; both write into an output graph reused across frames, so that the only
// difference is the builder. The two alternate in which runs first, so that neither always
// finds the mesh and f warm in the caches; the graphs are compared (they must be equal).
void job_frames(const Mesh& mesh, Scalar_map f, int frames, Kv& kv)
{
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  CGAL::Reeb_graph_builder<Mesh> builder(mesh);
  kv.put_double("setup", now_seconds() - t0);
  kv.put_double("setup_cpu", cpu_seconds() - c0);
  Graph reused, fresh;
  std::size_t same = 0, nodes_min = std::size_t(-1), nodes_max = 0;
  for(int k = 0; k < frames; ++k) {
    CGAL::compute_height_function(mesh, f, frame_direction(k));
    auto timed = [&](const char* key, const std::function<void()>& call) {
      const double c = cpu_seconds(), t = now_seconds();
      call();
      kv.put_double(std::string(key) + std::to_string(k), now_seconds() - t);
      kv.put_double(std::string(key) + "cpu" + std::to_string(k), cpu_seconds() - c);
    };
    auto run_fresh = [&] { timed("fresh", [&] { CGAL::compute_reeb_graph(mesh, f, fresh); }); };
    auto run_builder = [&] { timed("builder", [&] { builder(f, reused); }); };
    if(k % 2 == 0) { run_fresh(); run_builder(); }
    else { run_builder(); run_fresh(); }
    same += signature_nodes(fresh) == signature_nodes(reused) && signature_arcs(fresh) == signature_arcs(reused);
    nodes_min = std::min<std::size_t>(nodes_min, num_vertices(reused));
    nodes_max = std::max<std::size_t>(nodes_max, num_vertices(reused));
  }
  kv.put("same_graphs", same);
  kv.put("nodes_min", nodes_min);
  kv.put("nodes_max", nodes_max);
  kv.put("loops", CGAL::number_of_loops(reused));
}

// The 12.8k genus-2 mesh, igea and the 1M torus (quick: the first two).
std::vector<Named_mesh> frame_meshes(const Options& o)
{
  std::vector<Named_mesh> meshes = {subdivided_genus2(o.bundled_mesh), shared_mesh(o.data_dir, "igea")};
  if(!o.quick) meshes.push_back(generated_torus(1000000));
  return meshes;
}

// Section "frames": the time-varying function on `mesh`, one child for all frames.
void run_frames_on(Context& ctx, const std::string& name, Mesh& mesh, std::vector<Frames_summary>& results)
{
  if(ctx.too_large(num_vertices(mesh))) return;
  Frames_summary c;
  c.mesh = name; c.n = num_vertices(mesh); c.frames = ctx.opt.frames; c.load = load_average();
  std::cout << "[frames] " << name << ": n=" << c.n << std::flush;
  Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
  Child_result res = run_in_child([&](Kv& kv) { job_frames(mesh, f, ctx.opt.frames, kv); }, 2 * ctx.opt.ours_budget,
                                  ctx.opt.mem_limit_gb);
  mesh.remove_property_map(f);
  c.status = res.status; c.message = res.message;
  Case_id row = mesh_id("frames", name, mesh, "turning-height");
  ctx.raw.row(row, "builder-setup", 0, with_values(res, {{"seconds", res.str("setup")}}), "cpu=" + res.str("setup_cpu"));
  if(res.status != "ok") { results.push_back(c); std::cout << " " << res.status << std::endl; return; }
  std::vector<double> builder, builder_cpu, fresh, fresh_cpu;
  for(int k = 0; k < ctx.opt.frames; ++k) {
    const std::string i = std::to_string(k);
    for(const char* method : {"fresh", "builder"})
      ctx.raw.row(row, method, k, with_values(res, {{"seconds", res.str(method + i)}}),
               "cpu=" + res.str(method + std::string("cpu") + i));
    builder.push_back(res.num("builder" + i)); builder_cpu.push_back(res.num("buildercpu" + i));
    fresh.push_back(res.num("fresh" + i)); fresh_cpu.push_back(res.num("freshcpu" + i));
  }
  c.setup = res.num("setup");
  c.builder = median(builder); c.builder_cpu = median(builder_cpu);
  c.fresh = median(fresh); c.fresh_cpu = median(fresh_cpu);
  c.builder_with_setup = (c.setup + std::accumulate(builder.begin(), builder.end(), 0.0)) / double(ctx.opt.frames);
  c.same_graphs = std::size_t(res.num("same_graphs"));
  c.nodes_min = std::size_t(res.num("nodes_min")); c.nodes_max = std::size_t(res.num("nodes_max"));
  std::cout << " builder " << fmt_ms(c.builder) << "ms fresh " << fmt_ms(c.fresh) << "ms per frame" << std::endl;
  results.push_back(c);
}

} // namespace

void run_frames(Context& ctx, std::vector<Frames_summary>& results)
{
  for(const Named_mesh& nm : frame_meshes(ctx.opt)) {
    Mesh m;
    if(make_wanted_mesh(ctx, nm, m)) run_frames_on(ctx, nm.name, m, results);
  }
}

void write_frames_section(std::ostream& out, const std::vector<Frames_summary>& fr)
{
  if(fr.empty()) return;
  out << "## Time-varying function: one Reeb_graph_builder for all frames vs compute_reeb_graph per frame\n\n"
         "Frame k is the height along (0.3, 0.5, 0.81) turned by 2k degrees about the z axis "
         "(`compute_height_function`, not timed). In one forked child per mesh, every frame is given to a fresh "
         "`compute_reeb_graph(mesh, f, rg)` and to `builder(f, rg)` of one `Reeb_graph_builder<Mesh>` constructed "
         "before frame 0 (*setup*, once), in alternating order; both reuse their output graph. Medians over the "
         "frames, in milliseconds; *same graphs* = frames where both gave the same nodes and arcs. Goal (issue 4): "
         "the builder at least 1.5× less per frame.\n\n";
  out << "| mesh | n | frames | setup (once) | builder / frame | builder cpu | fresh / frame | fresh cpu "
         "| **fresh / builder** (cpu) | builder incl. setup, mean / frame | same graphs | nodes | load | goal ≥ 1.5× |\n"
         "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
  for(const Frames_summary& c : fr) {
    out << "| " << c.mesh << " | " << c.n << " | " << c.frames << " | ";
    if(c.status != "ok") { out << c.status << ": " << c.message << " | | | | | | | | | " << fmt(c.load, 2) << " | |\n"; continue; }
    const double r = c.fresh / c.builder, rc = c.fresh_cpu / c.builder_cpu;
    out << fmt_ms(c.setup) << " | " << fmt_ms(c.builder) << " | " << fmt_ms(c.builder_cpu) << " | " << fmt_ms(c.fresh)
        << " | " << fmt_ms(c.fresh_cpu) << " | **" << fmt(r) << "×** (" << fmt(rc) << "×) | " << fmt_ms(c.builder_with_setup)
        << " | " << c.same_graphs << "/" << c.frames << " | " << c.nodes_min
        << (c.nodes_max != c.nodes_min ? "–" + std::to_string(c.nodes_max) : std::string()) << " | " << fmt(c.load, 2)
        << " | " << (r >= 1.5 && rc >= 1.5 ? "met" : r >= 1.5 || rc >= 1.5 ? (rc >= 1.5 ? "met on CPU time only" : "met on wall time only") : "NOT met")
        << " |\n";
  }
  out << "\n";
}

} // namespace bench
