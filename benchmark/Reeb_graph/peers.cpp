// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "peers.h"

#include "harness/format.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Reeb_graph/Reeb_graph_builder.h>

#ifdef REEB_GRAPH_BENCHMARK_HAS_VTK
#include "vtk_peer.h"
#endif

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace bench {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

// The paper's incremental variant: after each saddle, the shells are counted again with a
// connected-components pass over the (progressively) cut mesh. Here the mesh is cut once by
// our builder, and the components of the finished cut mesh are counted max(s,1) times: an
// upper bound by at most the size growth of the cut mesh, and the O(s n) term of the paper.
void job_incremental(const Mesh& mesh, Scalar_map f, std::size_t s, double budget, Kv& kv)
{
  CGAL::Reeb_graph_builder<Mesh> builder(mesh);
  Graph rg;
  builder(f, rg);
  const Mesh& cut = builder.cut_mesh();
  auto contour = cut.property_map<Mesh::Edge_index, bool>("e:contour");
  if(!contour.second) throw std::runtime_error("the cut mesh has no e:contour property");
  std::vector<std::size_t> component(num_faces(cut));
  auto pm = boost::make_iterator_property_map(component.begin(), get(boost::face_index, cut));
  const std::size_t calls = std::max<std::size_t>(s, 1);
  std::vector<double> t;
  const double start = now_seconds();
  std::size_t shells = 0;
  while(t.size() < calls && (t.empty() || now_seconds() - start < budget)) {
    const double a = now_seconds();
    shells = PMP::connected_components(cut, pm, CGAL::parameters::edge_is_constrained_map(contour.first));
    t.push_back(now_seconds() - a);
  }
  const double measured = now_seconds() - start;
  std::vector<double> sorted(t);
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  kv.put("calls_done", t.size());
  kv.put("calls", calls);
  kv.put_double("measured", measured);
  kv.put_double("per_call", median);
  kv.put_double("seconds", t.size() == calls ? measured : median * double(calls));
  kv.put("shells", shells);
  kv.put("cut_faces", num_faces(cut));
}

#ifdef REEB_GRAPH_BENCHMARK_HAS_VTK
void job_vtk(const Mesh& mesh, const std::vector<double>& values, bool signature, Kv& kv)
{
  std::unique_ptr<Vtk_peer> peer;
  {
    std::vector<double> xyz;
    std::vector<long long> tris;
    xyz.reserve(3 * num_vertices(mesh));
    for(Vertex v : vertices(mesh)) {
      const Point& p = mesh.point(v);
      xyz.push_back(p.x()); xyz.push_back(p.y()); xyz.push_back(p.z());
    }
    tris.reserve(3 * num_faces(mesh));
    for(Face fc : faces(mesh))
      for(Vertex v : CGAL::vertices_around_face(halfedge(fc, mesh), mesh)) tris.push_back((long long)std::size_t(v));
    peer.reset(new Vtk_peer(xyz, tris, values));
  }
  const long base = memory_baseline_kb();
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const int code = peer->build();
  const double t1 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  if(code < 0) throw std::runtime_error("vtkReebGraph::Build returned " + Vtk_peer::error_text(code));
  kv.put_double("seconds", t1 - t0);
  kv.put("nodes", peer->number_of_nodes());
  kv.put("arcs", peer->number_of_arcs());
  if(signature) {
    std::vector<long long> nodes;
    std::vector<std::pair<long long, long long> > arcs;
    peer->signature(nodes, arcs);
    std::sort(nodes.begin(), nodes.end());
    for(auto& a : arcs) if(a.first > a.second) std::swap(a.first, a.second);
    std::sort(arcs.begin(), arcs.end());
    std::ostringstream os, oa;
    for(long long x : nodes) os << x << ' ';
    for(auto& a : arcs) oa << a.first << ' ' << a.second << ' ';
    kv.put("sig_nodes", os.str());
    kv.put("sig_arcs", oa.str());
  }
}

std::vector<long long> parse_ids(const std::string& s)
{
  std::vector<long long> v;
  std::istringstream in(s);
  long long x;
  while(in >> x) v.push_back(x);
  return v;
}
std::string compare(const Graph_case& c, const std::string& our_nodes, const std::string& our_arcs,
                           const std::string& vtk_nodes, const std::string& vtk_arcs)
{
  const auto on = parse_ids(our_nodes), vn = parse_ids(vtk_nodes), oa = parse_ids(our_arcs), va = parse_ids(vtk_arcs);
  const std::size_t our_n = on.size(), our_a = oa.size() / 2;
  if(our_n == c.vtk_nodes && our_a == c.vtk_arcs && on == vn && oa == va) return "same graph";
  std::vector<long long> common;
  std::set_intersection(on.begin(), on.end(), vn.begin(), vn.end(), std::back_inserter(common));
  std::ostringstream os;
  os << (our_n == c.vtk_nodes && our_a == c.vtk_arcs ? "same counts, " : "differ: ")
     << common.size() << " common nodes, " << (on.size() - common.size()) << " only ours, "
     << (vn.size() - common.size()) << " only VTK";
  return os.str();
}
// The nodes and arcs (input vertex ids) that only one of the two graphs has, for inspection.
void write_difference(const std::string& out_dir, const Graph_case& c, const std::string& our_nodes,
                      const std::string& our_arcs, const std::string& vtk_nodes, const std::string& vtk_arcs)
{
  auto pairs = [](const std::vector<long long>& v) {
    std::vector<std::pair<long long, long long> > p;
    for(std::size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
    return p;
  };
  const auto on = parse_ids(our_nodes), vn = parse_ids(vtk_nodes);
  const auto oa = pairs(parse_ids(our_arcs)), va = pairs(parse_ids(vtk_arcs));
  std::vector<long long> only_on, only_vn;
  std::set_difference(on.begin(), on.end(), vn.begin(), vn.end(), std::back_inserter(only_on));
  std::set_difference(vn.begin(), vn.end(), on.begin(), on.end(), std::back_inserter(only_vn));
  std::vector<std::pair<long long, long long> > only_oa, only_va;
  std::set_difference(oa.begin(), oa.end(), va.begin(), va.end(), std::back_inserter(only_oa));
  std::set_difference(va.begin(), va.end(), oa.begin(), oa.end(), std::back_inserter(only_va));
  std::string name = "vtk_difference_" + c.mesh + "_" + c.function + ".txt";
  for(char& ch : name) if(ch == '/' || ch == '=' || ch == ' ') ch = '_';
  std::ofstream out(std::filesystem::path(out_dir) / name);
  out << "# " << c.mesh << ", f = " << c.function << ": nodes and arcs (input vertex ids, arcs as unordered pairs)"
      << " that only one graph has\n";
  out << "nodes only in ours:"; for(long long x : only_on) out << ' ' << x; out << '\n';
  out << "nodes only in VTK:"; for(long long x : only_vn) out << ' ' << x; out << '\n';
  out << "arcs only in ours (with multiplicity):"; for(auto& a : only_oa) out << " (" << a.first << ',' << a.second << ')'; out << '\n';
  out << "arcs only in VTK (with multiplicity):"; for(auto& a : only_va) out << " (" << a.first << ',' << a.second << ')'; out << '\n';
}
#endif

} // namespace

void job_cc(const Mesh& mesh, Kv& kv)
{
  const long base = memory_baseline_kb();
  std::vector<std::size_t> component(num_faces(mesh));
  auto pm = boost::make_iterator_property_map(component.begin(), get(boost::face_index, mesh));
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const std::size_t k = PMP::connected_components(mesh, pm);
  const double t1 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  kv.put_double("seconds", t1 - t0);
  kv.put("components", k);
}

void Cc_medians::copy_to(Graph_case& c) const
{
  c.cc_status = status; c.cc = seconds; c.cc_cpu = cpu; c.cc_peak_kb = peak_kb; c.cc_runs = runs;
}

Cc_medians run_cc(Context& ctx, const Case_id& mesh_id, const Mesh& mesh, int repeats)
{
  std::vector<double> cc, cc_cpu, cc_mem;
  Cc_medians m;
  Case_id row = mesh_id;
  row.function = "-";
  for(int r = 0; r < repeats; ++r) {
    Child_result res = run_in_child([&](Kv& kv) { job_cc(mesh, kv); }, ctx.opt.ours_budget, ctx.opt.mem_limit_gb);
    ctx.raw.row(row, "cc", r, res, "cpu=" + res.str("cpu") + " components=" + res.str("components"));
    if(res.status != "ok") { m.status = res.status; break; }
    cc.push_back(res.num("seconds")); cc_cpu.push_back(res.num("cpu")); cc_mem.push_back(res.num("peak_kb"));
  }
  m.seconds = median(cc); m.cpu = median(cc_cpu); m.peak_kb = median(cc_mem); m.runs = int(cc.size());
  return m;
}

void run_incremental(Context& ctx, const Mesh& mesh, Scalar_map f, Graph_case& c)
{
  const Options& opt = ctx.opt;
  Child_result res = run_in_child([&](Kv& kv) { job_incremental(mesh, f, c.s, opt.incremental_budget, kv); },
                                  opt.ours_budget + 2 * opt.incremental_budget + 60, opt.mem_limit_gb);
  ctx.raw.row(c, "incremental", 0, res,
              "calls_done=" + res.str("calls_done") + " calls=" + res.str("calls") + " per_call=" + res.str("per_call") +
              " measured=" + res.str("measured") + " shells=" + res.str("shells"));
  c.incr_status = res.status;
  if(res.status == "ok") {
    c.incr_cc = res.num("seconds");
    c.incr_calls_done = std::size_t(res.num("calls_done"));
    c.incr_calls = std::size_t(res.num("calls"));
    c.incr_extrapolated = c.incr_calls_done < c.incr_calls;
    c.incr_total = c.ours["seconds"] - c.ours["patches"] + c.incr_cc;
  }
}

void Vtk_runs::run(Context& ctx, const Mesh& mesh, const std::vector<double>& values, int repeats,
                   const Graph_signature& ours, Graph_case& c)
{
#ifdef REEB_GRAPH_BENCHMARK_HAS_VTK
  const Options& opt = ctx.opt;
  const std::string key = (c.series == "real" ? std::string("torus") : c.series) + "/" + c.function;
  const double budget = c.series == "real" ? opt.vtk_budget_real : opt.vtk_budget;
  if(opt.vtk_max_n && c.n > opt.vtk_max_n) {
    c.vtk_status = "not run";
    c.vtk_message = "n > " + std::to_string(opt.vtk_max_n) + " in this mode";
  } else if(stopped_at_.count(key) && c.n >= stopped_at_[key]) {
    c.vtk_status = "not run";
    c.vtk_message = "not run: VTK was stopped or ran out of memory at n=" + std::to_string(stopped_at_[key]) +
                    (c.series == "real" ? " (torus series)" : "");
  } else {
    std::vector<double> t, tc, mem;
    c.vtk_status = "ok";
    for(int r = 0; r < repeats; ++r) {
      Child_result res = run_in_child([&](Kv& kv) { job_vtk(mesh, values, r == 0, kv); }, budget,
                                      opt.mem_limit_gb);
      ctx.raw.row(c, "vtk", r, res, "cpu=" + res.str("cpu"));
      if(res.status != "ok") {
        if(r == 0) { c.vtk_status = res.status; c.vtk_message = res.message; c.vtk_budget = budget; }
        // Larger meshes of the same series would only take longer (or more memory).
        if((res.status == "stopped" || res.status == "crashed" || res.status == "oom") && c.series != "real")
          stopped_at_[key] = c.n;
        break;
      }
      t.push_back(res.num("seconds")); tc.push_back(res.num("cpu")); mem.push_back(res.num("peak_kb"));
      if(r == 0) {
        c.vtk_nodes = std::size_t(res.num("nodes")); c.vtk_arcs = std::size_t(res.num("arcs"));
        if(c.ours_status == "ok") {
          c.agreement = compare(c, ours.nodes, ours.arcs, res.str("sig_nodes"), res.str("sig_arcs"));
          if(c.agreement != "same graph") write_difference(opt.out_dir, c, ours.nodes, ours.arcs, res.str("sig_nodes"),
                                                          res.str("sig_arcs"));
        }
      }
      ++c.vtk_runs;
      if(res.num("seconds") > opt.vtk_repeat_limit || (res.num("seconds") > 2 && c.vtk_runs >= 3)) break;
    }
    c.vtk = median(t); c.vtk_cpu = median(tc); c.vtk_peak_kb = median(mem);
  }
#else
  (void)ctx; (void)mesh; (void)values; (void)repeats; (void)ours; (void)c;
#endif
}

// Over every mesh where both finished.
void write_peer_targets(std::ostream& out, const std::vector<Graph_case>& rs)
{
  for(const char* fn : {"smooth", "noisy"}) {
    std::vector<double> vr, vrc, ir;
    std::size_t same = 0, compared = 0, vtk_fail = 0;
    for(const Graph_case& c : rs) {
      if(c.function != fn || c.ours_status != "ok") continue;
      if(c.vtk_status == "ok") {
        vr.push_back(c.vtk / c.ours.at("seconds")); vrc.push_back(c.vtk_cpu / c.ours.at("cpu"));
        ++compared; same += c.agreement == "same graph";
      } else if(c.vtk_status != "not run") ++vtk_fail;
      if(!std::isnan(c.incr_total) && c.s >= 10) ir.push_back(c.incr_total / c.ours.at("seconds"));
    }
    if(compared) {
      std::sort(vr.begin(), vr.end()); std::sort(vrc.begin(), vrc.end());
      out << "| (peer) VTK / ours, " << fn << " f | median " << fmt(median(vr)) << "×; " << fmt(median(vrc)) << "× (range "
          << fmt(vr.front()) << "…" << fmt(vr.back()) << "); VTK stopped, crashed or out of memory on " << vtk_fail
          << " more | VTK's graph identical to ours on " << same << " of " << compared << " |\n";
    }
    if(!ir.empty()) {
      std::sort(ir.begin(), ir.end());
      out << "| (ablation) incremental / ours, " << fn << " f, s ≥ 10 | median " << fmt(median(ir)) << "× (range "
          << fmt(ir.front()) << "…" << fmt(ir.back()) << ", " << ir.size() << " meshes) | |\n";
    }
  }
}

void write_peer_cells(std::ostream& out, const Graph_case& c, double total, double cpu, const Options& opt)
{
  out << fmt_ms(c.cc) << " | " << ratio(total, c.cc) << " (" << ratio(cpu, c.cc_cpu) << ") | " << (c.incr_extrapolated ? "~" : "")
      << fmt_ms(c.incr_total) << " | " << (c.incr_extrapolated ? "~" : "") << ratio(c.incr_total, total) << " | ";
  if(c.vtk_status == "ok")
    out << fmt_ms(c.vtk) << (c.vtk_runs < 3 ? " (" + std::to_string(c.vtk_runs) + " run)" : "") << " | "
        << ratio(c.vtk, total) << " (" << ratio(c.vtk_cpu, cpu) << ") | " << c.vtk_nodes << "/" << c.vtk_arcs << " | "
        << c.agreement << " |\n";
  else if(c.vtk_status == "stopped")
    out << "stopped (> " << fmt(c.vtk_budget > 0 ? c.vtk_budget : opt.vtk_budget) << " s) | > "
        << ratio(c.vtk_budget > 0 ? c.vtk_budget : opt.vtk_budget, total) << " | – | " << c.vtk_message << " |\n";
  else
    out << c.vtk_status << " | – | – | " << c.vtk_message << " |\n";
}

} // namespace bench
