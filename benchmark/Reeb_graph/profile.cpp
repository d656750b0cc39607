// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "profile.h"

#include "harness/child_process.h"
#include "harness/graph_job.h"
#include "harness/measurement.h"
#include "harness/meshes.h"
#include "harness/scalar_values.h"
#include "peers.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/function_simplification.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

Mesh profile_mesh(const Options& o, std::string& name)
{
  const std::string& spec = o.profile;
  Mesh m;
  if(spec.rfind("torus:", 0) == 0) {
    m = make_torus(std::size_t(std::atof(spec.c_str() + 6)));
  } else if(spec.rfind("loop:", 0) == 0) {
    const auto colon = spec.find(':', 5);
    const std::string file = (std::filesystem::path(o.data_dir) / (spec.substr(5, colon - 5) + ".off")).string();
    std::string why;
    if(!load_mesh(file, m, why)) throw std::runtime_error(file + ": " + why);
    const int levels = colon == std::string::npos ? 1 : std::atoi(spec.c_str() + colon + 1);
    for(int i = 0; i < levels; ++i) loop_subdivide_once(m);
  } else {
    std::string why;
    if(!load_mesh(spec, m, why)) throw std::runtime_error(spec + ": " + why);
  }
  name = spec;
  return m;
}

CGAL::Reeb_graph_contouring contouring_of(const std::string& name)
{
  return name == "all_saddles" ? CGAL::Reeb_graph_contouring::all_saddles
       : name == "loop_saddles" ? CGAL::Reeb_graph_contouring::loop_saddles : CGAL::Reeb_graph_contouring::automatic;
}

template <class ConcurrencyTag>
void profile_builder(const Options& o, const Mesh& mesh, Scalar_map f)
{
  for(int r = 0; r < o.profile_repeat; ++r) {
    const double t0 = now_seconds();
    CGAL::Reeb_graph_builder<Mesh, CGAL::Default, ConcurrencyTag> builder(mesh);
    builder.set_contouring(contouring_of(o.profile_contouring));
    const double t1 = now_seconds();
    Graph rg;
    builder(f, rg);
    const double t2 = now_seconds();
    if(o.profile_cc) {
      const Mesh& cut = builder.cut_mesh();
      auto contour = cut.property_map<Mesh::Edge_index, bool>("e:contour").first;
      std::vector<std::size_t> comp(num_faces(cut));
      auto pm = boost::make_iterator_property_map(comp.begin(), get(boost::face_index, cut));
      double a = now_seconds();
      PMP::connected_components(cut, pm, CGAL::parameters::edge_is_constrained_map(contour));
      double b = now_seconds();
      PMP::connected_components(cut, pm);
      double c = now_seconds();
      std::vector<std::size_t> comp2(num_faces(mesh));
      auto pm2 = boost::make_iterator_property_map(comp2.begin(), get(boost::face_index, mesh));
      PMP::connected_components(mesh, pm2);
      double d = now_seconds();
      std::cout << "cc(cut, constrained) " << b - a << " cc(cut) " << c - b << " cc(input) " << d - c << std::endl;
    }
    const auto& st = builder.step_times();
    std::cout << "setup " << t1 - t0 << " order " << st.order << " classify " << st.classify << " trace " << st.trace
              << " cut " << st.cut << " patches " << st.patches << " assemble " << st.assemble << " sort " << st.sort
              << " sweeps " << st.sweeps << " contour_tree " << st.contour_tree << " total " << t2 - t0 << " path "
              << path_name(builder.contouring_used()) << " traced " << builder.number_of_traced_saddles() << "/"
              << builder.number_of_saddles() << " L " << builder.critical_contour_length() << " nodes " << num_vertices(rg)
              << std::endl;
  }
}

} // namespace

int run_profile(const Options& o)
{
  std::string name;
  Mesh mesh = profile_mesh(o, name);
  std::vector<double> values = height_values(mesh);
  double A = 0;
  if(o.profile_function == "noisy" || o.profile_function == "pruned")
    values = noisy_values(mesh, values, o.noise_saddle_ratio, A);
  Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
  for(Vertex v : vertices(mesh)) f[v] = values[std::size_t(v)];
  if(o.profile_function == "pruned") {
    // The noisy f pruned as in the benchmark's pruned runs; the graph is then that of the result.
    const double eps = (2 * A + 1) * mean_edge_length(mesh);
    Scalar_map g = mesh.add_property_map<Vertex, double>("v:bench_pruned", 0).first;
    for(int r = 0; r < o.profile_repeat; ++r) {
      const double t0 = now_seconds();
      const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, f, g, eps);
      std::cout << "prune " << now_seconds() - t0 << " removed " << what.minima_removed + what.maxima_removed
                << " passes " << what.passes << std::endl;
    }
    for(Vertex v : vertices(mesh)) values[std::size_t(v)] = f[v] = g[v];
  }
  const Saddle_count sc = count_saddles(mesh, values);
  std::cout << name << ": n=" << num_vertices(mesh) << " faces=" << num_faces(mesh) << " f=" << o.profile_function
            << " s=" << sc.saddles << std::endl;
  if(o.profile_cc) {
    // The yardstick in this process and in a forked child (as the benchmark runs it).
    for(int r = 0; r < o.profile_repeat; ++r) {
      Kv kv;
      job_cc(mesh, kv);
      std::cout << "cc in process: " << kv.os.str().substr(0, 80) << std::endl;
      Child_result res = run_in_child([&](Kv& k) { job_cc(mesh, k); }, 600, o.mem_limit_gb);
      std::cout << "cc in child: seconds " << res.str("seconds") << " cpu " << res.str("cpu") << std::endl;
      Mesh copy = mesh;
      Kv kc;
      job_cc(copy, kc);
      std::cout << "cc on a copy: " << kc.os.str().substr(0, 80) << std::endl;
    }
  }
  if(o.profile_child) {
    // As the benchmark measures it: a fresh process whose allocations fault their pages in.
    for(int r = 0; r < o.profile_repeat; ++r) {
      const CGAL::Reeb_graph_contouring contouring = contouring_of(o.profile_contouring);
      Child_result res = run_in_child([&](Kv& kv) { job_ours(mesh, f, false, kv, false, contouring); }, 600, o.mem_limit_gb);
      std::cout << "setup " << res.str("setup");
      for(const char* k : {"order", "classify", "trace", "cut", "patches", "assemble", "sort", "sweeps", "contour_tree"})
        std::cout << " " << k << " " << res.str(k);
      std::cout << " total " << res.str("seconds") << " path " << res.str("path") << " traced " << res.str("traced_saddles")
                << "/" << res.str("saddles") << " L " << res.str("L") << " nodes " << res.str("nodes")
                << " page_faults " << res.str("page_faults") << " peak_kb " << res.str("peak_kb") << std::endl;
    }
  }
  else if(o.profile_parallel) profile_builder<CGAL::Parallel_if_available_tag>(o, mesh, f);
  else profile_builder<CGAL::Sequential_tag>(o, mesh, f);
  return 0;
}

} // namespace bench
