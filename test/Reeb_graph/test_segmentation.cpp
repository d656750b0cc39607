// Tests of the segmentation, the saddle-by-saddle hierarchy and the tracking of
// time-varying functions.

#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/Reeb_graph_hierarchy.h>
#include <CGAL/Reeb_graph/Reeb_graph_tracking.h>

#include "test_harness.h"
#include "test_meshes.h"
#include "reference_reeb_graph.h"

#include <chrono>
#include <map>
#include <random>

using test_meshes::Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Reeb_graph<Mesh> Graph;
typedef CGAL::Reeb_graph_segmentation<test_meshes::Point> Segmentation;

namespace {

const double dx = 0.3, dy = 0.5, dz = 0.81;

Mesh::Property_map<vertex_descriptor, double> function_map(Mesh& m, const std::vector<double>& values)
{
  auto f = m.add_property_map<vertex_descriptor, double>("v:test_f", 0.).first;
  for(vertex_descriptor v : vertices(m)) f[v] = values[std::size_t(v)];
  return f;
}

using reference::labelled;

// A_k with its region nodes contracted, and its saddles of one arc in and one out too: the
// Reeb graph once all saddles are processed.
reference::Labelled_multigraph contracted(const CGAL::Reeb_graph_adjacency_graph& A)
{
  reference::Labelled_multigraph g;
  std::vector<std::size_t> below(num_vertices(A), std::size_t(-1));
  std::map<std::size_t, std::vector<std::size_t> > above;     // region -> points above it
  for(auto e : CGAL::make_range(edges(A))) {
    const auto s = source(e, A), t = target(e, A);
    if(A[s].is_region) above[s].push_back(t);
    else below[t] = s;
  }
  auto is_regular_saddle = [&](std::size_t p) {
    return A[p].type == CGAL::Critical_point_type::saddle && in_degree(p, A) == 1 && out_degree(p, A) == 1;
  };
  for(auto v : CGAL::make_range(vertices(A))) {
    if(A[v].is_region || is_regular_saddle(v)) continue;
    g.nodes.insert(A[v].id);
    for(auto e : CGAL::make_range(out_edges(v, A))) {   // point -> region -> ... -> point
      std::size_t r = target(e, A);
      std::size_t up = above[r].at(0);
      while(is_regular_saddle(up)) { r = target(*out_edges(up, A).first, A); up = above[r].at(0); }
      g.arcs.insert({A[v].id, A[up].id});
    }
  }
  return g;
}

struct Recorder : CGAL::Reeb_graph_hierarchy_default_visitor
{
  std::vector<long> total_genus;
  std::vector<std::size_t> regions;
  reference::Labelled_multigraph last;
  void after_saddle(const CGAL::Reeb_graph_hierarchy_step& step)
  {
    long g = 0;
    for(const auto& r : step.regions) g += r.genus;
    total_genus.push_back(g);
    regions.push_back(step.regions.size());
    last = contracted(step.adjacency);
  }
};

} // namespace

TEST_CASE("segmentation: one genus-0 patch per arc, loops with their crossings")
{
  for(int g = 0; g <= 3; ++g) {
    Mesh m = test_meshes::genus_surface(g, 2);
    for(const auto& values : {test_meshes::height_values(m, dx, dy, dz), test_meshes::random_values(m, unsigned(g + 1))}) {
      auto f = function_map(m, values);
      Graph rg;
      Segmentation seg;
      CGAL::compute_reeb_graph(m, f, rg, CGAL::parameters::segmentation(&seg));
      CHECK_EQUAL(seg.patches.size(), num_edges(rg));
      std::size_t face_count = 0, cones = 0;
      for(const auto& p : seg.patches) {
        face_count += p.faces;
        CHECK_EQUAL(p.genus, 0L);
        CHECK(p.area > 0);
        // Without saddles the one patch is the whole (closed) surface.
        if(num_edges(rg) == 1) CHECK(p.type == CGAL::Reeb_graph_patch_type::sphere);
        else CHECK(p.type == CGAL::Reeb_graph_patch_type::cone || p.type == CGAL::Reeb_graph_patch_type::cylinder ||
                   p.type == CGAL::Reeb_graph_patch_type::junction);
        cones += p.type == CGAL::Reeb_graph_patch_type::cone;
      }
      CHECK_EQUAL(face_count, num_faces(seg.mesh));
      std::size_t extrema = 0;
      for(auto v : CGAL::make_range(vertices(rg))) extrema += rg[v].type != CGAL::Critical_point_type::saddle;
      if(num_edges(rg) > 1) CHECK_EQUAL(cones, extrema);   // on a closed surface: the patches of the extrema
      for(const auto& l : seg.loops) {
        CHECK(l.closed);
        CHECK(l.polyline.size() == l.crossings.size() + 2);
        CHECK(l.patch_below < seg.patches.size() && l.patch_above < seg.patches.size());
        for(const auto& [a, b, t] : l.crossings) CHECK(t >= 0 && t <= 1 && values[a] <= values[b]);
      }
      for(auto fc : faces(seg.mesh)) CHECK(seg.face_patch[std::size_t(fc)] < seg.patches.size());
      m.remove_property_map(f);
    }
  }
}

TEST_CASE("hierarchy: genus decreases to 0 and the last step is the Reeb graph, in any order")
{
  for(int g : {2, 3}) {
    Mesh m = test_meshes::genus_surface(g, 3);
    for(const auto& values : {test_meshes::height_values(m, dx, dy, dz), test_meshes::random_values(m, 5)}) {
      auto f = function_map(m, values);
      CGAL::Reeb_graph_builder<Mesh> builder(m);
      Graph rg;
      const auto t0 = std::chrono::steady_clock::now();
      builder(f, rg);
      const double graph_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::vector<std::size_t> order = CGAL::saddles_by_value(builder);
      for(unsigned shuffle = 0; shuffle < 4; ++shuffle) {
        if(shuffle == 1) order = CGAL::saddles_by_persistence(builder, rg);
        if(shuffle > 1) std::shuffle(order.begin(), order.end(), std::mt19937(shuffle));
        Recorder rec;
        const auto t1 = std::chrono::steady_clock::now();
        CGAL::compute_reeb_graph_hierarchy(builder, order, rec);
        const double hierarchy_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        CHECK_EQUAL(rec.total_genus.size(), order.size());
        for(std::size_t k = 1; k < rec.total_genus.size(); ++k) CHECK(rec.total_genus[k] <= rec.total_genus[k - 1]);
        CHECK_EQUAL(rec.total_genus.back(), 0L);
        CHECK(rec.total_genus.front() <= g);
        CHECK(rec.last == labelled(rg));
        if(shuffle == 0)
          std::cout << "  genus " << g << ", " << order.size() << " saddles: hierarchy " << 1e3 * hierarchy_time
                    << " ms vs graph " << 1e3 * graph_time << " ms (ratio " << hierarchy_time / graph_time << ")" << std::endl;
      }
      m.remove_property_map(f);
    }
  }
}

TEST_CASE("time-varying: one builder for many frames, tracking of critical points")
{
  Mesh m = test_meshes::genus_surface(2, 3);
  CGAL::Reeb_graph_builder<Mesh> builder(m);
  CGAL::Reeb_graph_tracker tracker(0.3);
  double builder_time = 0, fresh_time = 0;
  const int frames = 8;
  for(int k = 0; k < frames; ++k) {
    const double a = 0.05 * k;
    const auto values = test_meshes::height_values(m, dx * std::cos(a), dy + 0.1 * std::sin(a), dz);
    auto f = function_map(m, values);
    Graph rg, fresh;
    auto t0 = std::chrono::steady_clock::now();
    builder(f, rg);
    builder_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    CGAL::compute_reeb_graph(m, f, fresh);
    fresh_time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK(labelled(rg) == labelled(fresh));
    std::vector<std::size_t> arc_of_vertex(num_vertices(m));
    for(std::size_t i = 0; i < arc_of_vertex.size(); ++i) arc_of_vertex[i] = builder.arc_of_vertex(i);
    tracker.add_frame(rg, arc_of_vertex);
    m.remove_property_map(f);
  }
  // A slowly turning height on a genus-2 surface keeps its 1 + 4 + 1 critical points.
  CHECK_EQUAL(tracker.number_of_frames(), std::size_t(frames));
  CHECK_EQUAL(tracker.number_of_births(), 0u);
  CHECK_EQUAL(tracker.number_of_deaths(), 0u);
  CHECK_EQUAL(num_edges(tracker.graph()), std::size_t(6 * (frames - 1)));
  CHECK(!tracker.arc_overlaps().empty());
  std::cout << "  per frame: builder " << 1e3 * builder_time / frames << " ms, fresh compute_reeb_graph "
            << 1e3 * fresh_time / frames << " ms (speedup " << fresh_time / builder_time << ")" << std::endl;
}

TEST_CASE("tracking: a critical point that appears is a birth")
{
  Mesh m = test_meshes::icosphere(3);
  auto smooth = test_meshes::height_values(m, 0, 0, 1);
  auto bumped = smooth;
  bumped[5] += 10;   // a new maximum (and a saddle) at vertex 5
  CGAL::Reeb_graph_tracker tracker(0.5);
  for(const auto& values : {smooth, bumped}) {
    auto f = function_map(m, values);
    Graph rg;
    std::vector<std::size_t> arcs(num_vertices(m), 0);
    auto arc = m.add_property_map<vertex_descriptor, std::size_t>("v:arc", 0).first;
    CGAL::compute_reeb_graph(m, f, rg, CGAL::parameters::vertex_arc_map(arc));
    for(vertex_descriptor v : vertices(m)) arcs[v] = arc[v];
    tracker.add_frame(rg, arcs);
    m.remove_property_map(arc);
    m.remove_property_map(f);
  }
  CHECK(tracker.number_of_births() >= 1);
  CHECK_EQUAL(tracker.number_of_deaths(), 0u);
}

TEST_MAIN()
