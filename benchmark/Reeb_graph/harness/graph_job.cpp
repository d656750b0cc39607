// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "graph_job.h"

#include "measurement.h"

#include <CGAL/Reeb_graph.h>

#include <algorithm>
#include <sstream>
#include <utility>
#include <vector>

namespace bench {

std::string signature_nodes(const Graph& rg)
{
  std::vector<long long> ids;
  for(auto v : CGAL::make_range(vertices(rg))) ids.push_back((long long)rg[v].vertex_index);
  std::sort(ids.begin(), ids.end());
  std::ostringstream os;
  for(long long x : ids) os << x << ' ';
  return os.str();
}

std::string signature_arcs(const Graph& rg)
{
  std::vector<std::pair<long long, long long> > arcs;
  for(auto e : CGAL::make_range(edges(rg))) {
    long long a = (long long)rg[source(e, rg)].vertex_index, b = (long long)rg[target(e, rg)].vertex_index;
    arcs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(arcs.begin(), arcs.end());
  std::ostringstream os;
  for(auto& p : arcs) os << p.first << ' ' << p.second << ' ';
  return os.str();
}

const char* path_name(CGAL::Reeb_graph_contouring c)
{
  switch(c) {
    case CGAL::Reeb_graph_contouring::all_saddles: return "all_saddles";
    case CGAL::Reeb_graph_contouring::loop_saddles: return "loop_saddles";
    default: return "automatic";
  }
}

void job_output_alone(std::size_t nodes, std::size_t arcs, Kv& kv)
{
  typedef Mesh::Point Point;
  const double t0 = now_seconds();
  Graph rg;
  rg.m_vertices.reserve(nodes);
  for(std::size_t i = 0; i < nodes; ++i) {
    auto& node = rg[add_vertex(rg)];
    node.vertex = Mesh::Vertex_index(Mesh::size_type(i));
    node.value = double(i);
    node.point = Point(double(i), 0, 0);
  }
  for(std::size_t i = 0; nodes != 0 && i < arcs; ++i) {
    // Ends near each other, as an arc's nodes are in the order of the glue.
    const auto e = add_edge(i % nodes, (i + 1 + i * 2654435761u % 64) % nodes, rg).first;
    rg[e].patch = i;
    rg[e].embedding = {Point(0, 0, 0), Point(0, 0, 1), Point(1, 0, 0)};
  }
  kv.put_double("seconds", now_seconds() - t0);
  kv.put("nodes", num_vertices(rg));
}

template <class ConcurrencyTag>
void job_ours(const Mesh& mesh, Scalar_map f, bool signature, Kv& kv, bool whole_cut_size,
              CGAL::Reeb_graph_contouring contouring)
{
  const long base = memory_baseline_kb();
  const long faults0 = minor_page_faults();
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  CGAL::Reeb_graph_builder<Mesh, CGAL::Default, ConcurrencyTag> builder(mesh);
  builder.set_contouring(contouring);
  const double t1 = now_seconds();
  Graph rg;
  builder(f, rg);
  const double t2 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("page_faults", minor_page_faults() - faults0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  const auto& st = builder.step_times();
  kv.put_double("setup", t1 - t0);
  kv.put_double("order", st.order);
  kv.put_double("classify", st.classify);
  kv.put_double("trace", st.trace);
  kv.put_double("cut", st.cut);
  kv.put_double("patches", st.patches);
  kv.put_double("assemble", st.assemble);
  kv.put_double("sort", st.sort);
  kv.put_double("sweeps", st.sweeps);
  kv.put_double("contour_tree", st.contour_tree);
  kv.put_double("seconds", t2 - t0);
  kv.put("path", path_name(builder.contouring_used()));
  kv.put("saddles", builder.number_of_saddles());
  kv.put("traced_saddles", builder.number_of_traced_saddles());
  kv.put("nodes", num_vertices(rg));
  kv.put("arcs", num_edges(rg));
  kv.put("loops", CGAL::number_of_loops(rg));
  std::size_t saddle_nodes = 0;
  for(auto v : CGAL::make_range(vertices(rg))) saddle_nodes += rg[v].type == CGAL::Critical_point_type::saddle;
  kv.put("saddle_nodes", saddle_nodes);
  kv.put("contours", builder.number_of_critical_contours());
  kv.put("L", builder.critical_contour_length());
  if(whole_cut_size) {   // made on demand: after the timing
    kv.put("cut_vertices", num_vertices(builder.cut_mesh()));
    kv.put("cut_faces", num_faces(builder.cut_mesh()));
  }
  if(signature) {
    kv.put("sig_nodes", signature_nodes(rg));
    kv.put("sig_arcs", signature_arcs(rg));
  }
}

template void job_ours<CGAL::Sequential_tag>(const Mesh&, Scalar_map, bool, Kv&, bool, CGAL::Reeb_graph_contouring);
template void job_ours<CGAL::Parallel_if_available_tag>(const Mesh&, Scalar_map, bool, Kv&, bool,
                                                        CGAL::Reeb_graph_contouring);

} // namespace bench
