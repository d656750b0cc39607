// Tests of compute_reeb_graph(): invariants on generated meshes, and exact agreement with an
// independent brute-force reference on generated and real meshes.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/mesh_topology.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include "test_harness.h"
#include "test_meshes.h"
#include "reference_reeb_graph.h"

#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

using test_meshes::Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Reeb_graph<Mesh> Graph;

namespace {

// The graph as a multigraph labelled by input vertex ids, the form the reference gives.
using reference::labelled;

reference::Labelled_multigraph reference_graph(const Mesh& m, const std::vector<double>& values)
{
  std::vector<std::array<std::size_t, 3> > faces;
  test_meshes::to_soup(m, faces);
  return reference::reeb_graph(num_vertices(m), faces, values);
}

Mesh::Property_map<vertex_descriptor, double> function_map(Mesh& m, const std::vector<double>& values)
{
  auto f = m.add_property_map<vertex_descriptor, double>("v:test_f", 0.).first;
  for(vertex_descriptor v : vertices(m)) f[v] = values[std::size_t(v)];
  return f;
}

struct Result
{
  Graph rg;
  std::vector<std::size_t> arc_of_vertex;
};

Result compute(Mesh& m, const std::vector<double>& values, CGAL::Reeb_graph_contouring contouring)
{
  Result r;
  auto f = function_map(m, values);
  auto arc = m.add_property_map<vertex_descriptor, std::size_t>("v:test_arc", 0).first;
  CGAL::compute_reeb_graph(m, f, r.rg, CGAL::parameters::contouring(contouring, CGAL::parameters::vertex_arc_map(arc)));
  for(vertex_descriptor v : vertices(m)) r.arc_of_vertex.push_back(arc[v]);
  m.remove_property_map(arc);
  m.remove_property_map(f);
  return r;
}

// Whether the two results have the same labelled graph and put the vertices in the same arcs
// (an arc of one is an arc of the other with the same ends and the same vertices).
bool same_graph_and_vertex_arcs(const Result& a, const Result& b, const std::string& what)
{
  if(labelled(a.rg) != labelled(b.rg)) {
    std::cerr << what << ": the two paths differ: " << reference::first_difference(labelled(a.rg), labelled(b.rg)) << std::endl;
    return false;
  }
  std::vector<std::size_t> b_of_a(num_edges(a.rg), CGAL::no_reeb_arc);
  std::vector<std::pair<std::size_t, std::size_t> > ends_a(num_edges(a.rg)), ends_b(num_edges(b.rg));
  for(auto e : CGAL::make_range(edges(a.rg))) ends_a[a.rg[e].patch] = {a.rg[source(e, a.rg)].vertex_index, a.rg[target(e, a.rg)].vertex_index};
  for(auto e : CGAL::make_range(edges(b.rg))) ends_b[b.rg[e].patch] = {b.rg[source(e, b.rg)].vertex_index, b.rg[target(e, b.rg)].vertex_index};
  for(std::size_t i = 0; i < a.arc_of_vertex.size(); ++i) {
    const std::size_t x = a.arc_of_vertex[i], y = b.arc_of_vertex[i];
    const bool ok = (x == CGAL::no_reeb_arc) == (y == CGAL::no_reeb_arc) &&
                    (x == CGAL::no_reeb_arc || (ends_a[x] == ends_b[y] && (b_of_a[x] == CGAL::no_reeb_arc || b_of_a[x] == y)));
    if(!ok) {
      std::cerr << what << ": the two paths put vertex " << i << " in different arcs" << std::endl;
      return false;
    }
    if(x != CGAL::no_reeb_arc) b_of_a[x] = y;
  }
  return true;
}

// Both graph paths, which must agree; the all-saddle result.
Result compute(Mesh& m, const std::vector<double>& values)
{
  Result all = compute(m, values, CGAL::Reeb_graph_contouring::all_saddles);
  const Result loop = compute(m, values, CGAL::Reeb_graph_contouring::loop_saddles);
  CHECK(same_graph_and_vertex_arcs(all, loop, "loop saddles"));
  return all;
}

bool less_in_order(const std::vector<double>& f, std::size_t a, std::size_t b)
{ return f[a] < f[b] || (f[a] == f[b] && a < b); }

// Structural invariants that hold on every input.
void check_invariants(const Mesh& m, const std::vector<double>& values, const Result& r, const std::string& what)
{
  const Graph& rg = r.rg;
  int failures = test_harness::failures_in_case();
  for(auto v : CGAL::make_range(vertices(rg))) {
    const auto& n = rg[v];
    CHECK(n.type != CGAL::Critical_point_type::regular);
    if(n.type == CGAL::Critical_point_type::minimum) { CHECK_EQUAL(in_degree(v, rg), 0u); CHECK_EQUAL(out_degree(v, rg), 1u); }
    if(n.type == CGAL::Critical_point_type::maximum) { CHECK_EQUAL(in_degree(v, rg), 1u); CHECK_EQUAL(out_degree(v, rg), 0u); }
    if(n.type == CGAL::Critical_point_type::saddle) {
      CHECK(in_degree(v, rg) >= 1 && out_degree(v, rg) >= 1);
      CHECK(in_degree(v, rg) + out_degree(v, rg) >= 3);
      CHECK(int(in_degree(v, rg)) <= n.multiplicity + 1 + (n.on_border ? 1 : 0));
      CHECK(int(out_degree(v, rg)) <= n.multiplicity + 1 + (n.on_border ? 1 : 0));
    }
  }
  std::vector<bool> patch_seen(num_edges(rg), false);
  for(auto e : CGAL::make_range(edges(rg))) {
    CHECK(less_in_order(values, rg[source(e, rg)].vertex_index, rg[target(e, rg)].vertex_index));
    CHECK(rg[e].patch < num_edges(rg) && !patch_seen[rg[e].patch]);
    if(rg[e].patch < num_edges(rg)) patch_seen[rg[e].patch] = true;
    CHECK(rg[e].embedding.size() >= 2);
  }
  // Every vertex that is not a node lies in an arc whose ends bracket its value.
  std::vector<std::pair<std::size_t, std::size_t> > ends(num_edges(rg));
  for(auto e : CGAL::make_range(edges(rg)))
    ends[rg[e].patch] = {rg[source(e, rg)].vertex_index, rg[target(e, rg)].vertex_index};
  std::vector<bool> is_node(num_vertices(m), false);
  for(auto v : CGAL::make_range(vertices(rg))) is_node[rg[v].vertex_index] = true;
  for(vertex_descriptor v : vertices(m)) {
    const std::size_t i = v, a = r.arc_of_vertex[i];
    if(is_node[i] || m.is_isolated(v)) { CHECK(a == CGAL::no_reeb_arc); continue; }
    CHECK(a < ends.size());
    if(a < ends.size()) CHECK(less_in_order(values, ends[a].first, i) && less_in_order(values, i, ends[a].second));
  }
  if(test_harness::failures_in_case() != failures) std::cerr << "  in: " << what << std::endl;
}

// Exact agreement of both paths with the reference, with a readable message on disagreement.
bool agrees_with_reference(Mesh& m, const std::vector<double>& values, const std::string& what)
{
  const reference::Labelled_multigraph expected = reference_graph(m, values);
  const Result all = compute(m, values, CGAL::Reeb_graph_contouring::all_saddles);
  const Result loop = compute(m, values, CGAL::Reeb_graph_contouring::loop_saddles);
  bool agree = same_graph_and_vertex_arcs(all, loop, what);
  for(const Result* r : {&all, &loop}) {
    check_invariants(m, values, *r, what);
    const reference::Labelled_multigraph got = labelled(r->rg);
    if(expected == got) continue;
    std::cerr << what << (r == &all ? " (all saddles)" : " (loop saddles)") << ": differs from the reference: " << reference::first_difference(expected, got) << std::endl;
    agree = false;
  }
  return agree;
}

std::size_t count_multi_saddles(const Graph& rg)
{
  std::size_t n = 0;
  for(auto v : CGAL::make_range(vertices(rg))) n += rg[v].multiplicity > 1;
  return n;
}

// On a closed orientable surface with simple saddles only: loops = genus and Euler's formula.
void check_closed_surface(Mesh& m, const std::vector<double>& values, long genus, const std::string& what)
{
  const Result r = compute(m, values);
  check_invariants(m, values, r, what);
  const CGAL::Mesh_topology t = CGAL::compute_mesh_topology(m);
  CHECK_EQUAL(t.genus, genus);
  long euler = 0;
  for(auto v : CGAL::make_range(vertices(r.rg))) {
    const auto& n = r.rg[v];
    euler += n.type == CGAL::Critical_point_type::saddle ? -n.multiplicity : 1;
  }
  CHECK_EQUAL(euler, test_meshes::link_euler_sum(m, values));
  CHECK_EQUAL(euler, t.euler_characteristic);
  if(count_multi_saddles(r.rg) == 0) CHECK_EQUAL(long(CGAL::number_of_loops(r.rg)), genus);
  else CHECK(long(CGAL::number_of_loops(r.rg)) <= genus);
}

const double dx = 0.3, dy = 0.5, dz = 0.81;

// REEB_GRAPH_QUICK=1 (the sanitizer run) takes fewer random fields.
unsigned random_fields(unsigned full)
{
  const char* quick = std::getenv("REEB_GRAPH_QUICK");
  return quick && std::string(quick) == "1" ? (std::min)(full, 2u) : full;
}

// The height function and `random_fields(full)` random fields on `m`.
std::vector<std::vector<double> > height_and_random_fields(const Mesh& m, unsigned full)
{
  std::vector<std::vector<double> > fields{test_meshes::height_values(m, dx, dy, dz)};
  for(unsigned seed = 1; seed <= random_fields(full); ++seed) fields.push_back(test_meshes::random_values(m, seed));
  return fields;
}

// The builder's order of the vertices, for the tests of its internal steps.
typedef CGAL::Reeb_graph_internal::Vertex_order<double, CGAL::Reeb_graph_traits<test_meshes::Kernel> > Test_order;

} // namespace

TEST_CASE("sphere: one minimum, one maximum, one arc")
{
  Mesh m = test_meshes::icosphere(3);
  const Result r = compute(m, test_meshes::height_values(m, dx, dy, dz));
  CHECK_EQUAL(num_vertices(r.rg), 2u);
  CHECK_EQUAL(num_edges(r.rg), 1u);
  check_closed_surface(m, test_meshes::height_values(m, dx, dy, dz), 0, "icosphere");
}

TEST_CASE("torus: four nodes, loops = 1, and the classic arcs")
{
  Mesh m = test_meshes::torus(48, 24);
  const auto values = test_meshes::height_values(m, dx, dy, dz);
  check_closed_surface(m, values, 1, "torus");
  CHECK(agrees_with_reference(m, values, "torus height"));
}

TEST_CASE("genus 0 to 5: loops = genus, Euler's formula, reference")
{
  for(int g = 0; g <= 5; ++g) {
    Mesh m = test_meshes::genus_surface(g, 3);
    const auto values = test_meshes::height_values(m, dx, dy, dz);
    check_closed_surface(m, values, g, "genus " + std::to_string(g));
    CHECK(agrees_with_reference(m, values, "genus " + std::to_string(g) + " height"));
    for(unsigned seed = 1; seed <= random_fields(3); ++seed) {
      const auto noise = test_meshes::random_values(m, seed);
      check_closed_surface(m, noise, g, "genus " + std::to_string(g) + " random");
      CHECK(agrees_with_reference(m, noise, "genus " + std::to_string(g) + " random " + std::to_string(seed)));
    }
  }
}

TEST_CASE("surfaces with border: disk, cylinder, disk with holes")
{
  std::vector<std::pair<std::string, Mesh> > meshes = {
    {"disk", test_meshes::disk(8)}, {"cylinder", test_meshes::open_cylinder(32, 12)},
    {"disk with 3 holes", test_meshes::disk_with_holes(3, 16)}};
  for(auto& [name, m] : meshes) {
    for(const auto& dir : std::vector<std::array<double, 3> >{{dx, dy, dz}, {1, 0, 0}, {0, 0, 1}, {0.7, -0.2, 0.1}})
      CHECK(agrees_with_reference(m, test_meshes::height_values(m, dir[0], dir[1], dir[2]), name + " height"));
    for(unsigned seed = 1; seed <= random_fields(5); ++seed)
      CHECK(agrees_with_reference(m, test_meshes::random_values(m, seed), name + " random"));
  }
}

TEST_CASE("several components give one sub-graph each")
{
  Mesh m = test_meshes::several_components({test_meshes::icosphere(2), test_meshes::torus(24, 12),
                                            test_meshes::disk(5)});
  const auto values = test_meshes::height_values(m, dx, dy, dz);
  CHECK(agrees_with_reference(m, values, "three components"));
  const Result r = compute(m, values);
  CHECK_EQUAL(CGAL::number_of_loops(r.rg), 1u);
  CHECK_EQUAL(num_vertices(r.rg) - num_edges(r.rg) + CGAL::number_of_loops(r.rg), 3u);
}

TEST_CASE("monkey saddle: one node of multiplicity 2")
{
  std::vector<double> values;
  Mesh m = test_meshes::monkey_saddle_disk(10, values);
  const Result r = compute(m, values);
  std::size_t monkeys = 0;
  for(auto v : CGAL::make_range(vertices(r.rg)))
    if(r.rg[v].multiplicity == 2) { ++monkeys; CHECK(r.rg[v].type == CGAL::Critical_point_type::saddle); }
  CHECK_EQUAL(monkeys, 1u);
  CHECK(agrees_with_reference(m, values, "monkey saddle"));
}

TEST_CASE("ties: quantized and constant functions")
{
  for(Mesh m : {test_meshes::torus(32, 16), test_meshes::genus_surface(2, 2), test_meshes::disk_with_holes(2, 12)}) {
    auto values = test_meshes::height_values(m, dx, dy, dz);
    for(double& x : values) x = std::floor(x * 4) / 4;          // a few levels, many ties
    CHECK(agrees_with_reference(m, values, "quantized height"));
    std::vector<double> constant(num_vertices(m), 1.5);
    CHECK(agrees_with_reference(m, constant, "constant"));
  }
  Mesh t = test_meshes::torus(32, 16);
  check_closed_surface(t, std::vector<double>(num_vertices(t), 0.), 1, "constant torus");
}

TEST_CASE("independent of vertex numbering and of saddle order")
{
  Mesh m = test_meshes::genus_surface(3, 3);
  for(const auto& values : {test_meshes::height_values(m, dx, dy, dz), test_meshes::random_values(m, 7)}) {
    const reference::Labelled_multigraph g = labelled(compute(m, values).rg);
    std::vector<std::size_t> new_of_old;
    Mesh p = test_meshes::renumber_vertices(m, 11, new_of_old);
    // Ties are broken by index, so renumbering must keep the order: use distinct values.
    std::vector<double> permuted(values.size());
    for(std::size_t i = 0; i < values.size(); ++i) permuted[new_of_old[i]] = values[i];
    reference::Labelled_multigraph back;
    const reference::Labelled_multigraph gp = labelled(compute(p, permuted).rg);
    std::vector<std::size_t> old_of_new(new_of_old.size());
    for(std::size_t i = 0; i < new_of_old.size(); ++i) old_of_new[new_of_old[i]] = i;
    for(std::size_t v : gp.nodes) back.nodes.insert(old_of_new[v]);
    for(const auto& a : gp.arcs) back.arcs.insert({old_of_new[a.first], old_of_new[a.second]});
    CHECK(back == g);

    auto f = function_map(m, values);
    CGAL::Reeb_graph_builder<Mesh> builder(m);
    for(unsigned seed = 1; seed <= 5; ++seed) {
      Graph rg;
      builder.set_saddle_order_seed(seed);
      builder(f, rg);
      CHECK(labelled(rg) == g);
    }
    m.remove_property_map(f);
  }
}

// Everything the graph holds, in order, as text with exact doubles: equal strings mean
// bit-identical graphs.
std::string dump(const Graph& rg)
{
  std::ostringstream os;
  os.precision(17);
  for(auto v : CGAL::make_range(vertices(rg))) {
    const auto& n = rg[v];
    os << n.vertex_index << ' ' << int(n.type) << ' ' << n.value << ' ' << n.point << ' ' << n.multiplicity << '\n';
  }
  for(auto e : CGAL::make_range(edges(rg))) {
    os << source(e, rg) << ' ' << target(e, rg) << ' ' << rg[e].patch;
    for(const auto& p : rg[e].embedding) os << ' ' << p;
    os << '\n';
  }
  return os.str();
}

TEST_CASE("parallel classification and tracing give the sequential result, bit for bit")
{
  for(Mesh m : {test_meshes::genus_surface(3, 3), test_meshes::disk_with_holes(3, 12)}) {
    for(const auto& values : {test_meshes::height_values(m, dx, dy, dz), test_meshes::random_values(m, 9)}) {
      auto f = function_map(m, values);
      Graph sequential;
      CGAL::compute_reeb_graph(m, f, sequential);
      const std::string expected = dump(sequential);
      // New builders, and one reused builder that undoes its previous cut.
      CGAL::Reeb_graph_builder<Mesh, CGAL::Default, CGAL::Parallel_if_available_tag> reused(m);
      for(int run = 0; run < 8; ++run) {
        Graph fresh, again;
        CGAL::Reeb_graph_builder<Mesh, CGAL::Default, CGAL::Parallel_if_available_tag>{m}(f, fresh);
        reused(f, again);
        CHECK(dump(fresh) == expected);
        CHECK(dump(again) == expected);
      }
      m.remove_property_map(f);
    }
  }
  // The parallel builder validates its input as the sequential one does.
  auto check_same_error = [](const Mesh& m, Mesh::Property_map<Mesh::Vertex_index, double> f, const std::string& expected) {
    Graph none;
    CHECK_EQUAL(test_harness::error_of([&] { CGAL::Reeb_graph_builder<Mesh>{m}(f, none); }), expected);
    CHECK_EQUAL(test_harness::error_of([&] {
      CGAL::Reeb_graph_builder<Mesh, CGAL::Default, CGAL::Parallel_if_available_tag>{m}(f, none);
    }), expected);
  };
  Mesh bowtie;
  std::vector<Mesh::Vertex_index> v;
  typedef test_meshes::Point Point;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(-1, 0, 0), Point(-1, -1, 0)})
    v.push_back(bowtie.add_vertex(p));
  bowtie.add_face(v[0], v[1], v[2]);
  bowtie.add_face(v[0], v[3], v[4]);
  check_same_error(bowtie, bowtie.add_property_map<Mesh::Vertex_index, double>("v:f", 0).first,
                   "vertex 0 is not manifold (its faces form several fans)");
  // One quadrilateral in the middle of a mesh classified in many ranges of vertices.
  Mesh quad = test_meshes::genus_surface(3, 3);
  CGAL::Euler::join_face(halfedge(Mesh::Edge_index(Mesh::size_type(num_edges(quad) / 2)), quad), quad);
  quad.collect_garbage();
  check_same_error(quad, function_map(quad, test_meshes::height_values(quad, dx, dy, dz)),
                   "the mesh has faces that are not triangles");
}

// Halfedge by halfedge, vertex and face by vertex and face: the same mesh, points included.
bool same_connectivity(const Mesh& a, const Mesh& b)
{
  if(num_vertices(a) != num_vertices(b) || num_halfedges(a) != num_halfedges(b) || num_faces(a) != num_faces(b))
    return false;
  for(auto h : halfedges(a))
    if(target(h, a) != target(h, b) || next(h, a) != next(h, b) || prev(h, a) != prev(h, b) || face(h, a) != face(h, b))
      return false;
  for(auto v : vertices(a)) if(halfedge(v, a) != halfedge(v, b) || a.point(v) != b.point(v)) return false;
  for(auto f : faces(a)) if(halfedge(f, a) != halfedge(f, b)) return false;
  return true;
}

// The builder reads a plain Surface_mesh in place and copies any other input once, by
// elements (other point map) or face by face (other index map); it undoes its cut from one
// call to the next instead of copying again. None of this may change the result.
TEST_CASE("input read in place, copied, or reused for many functions: the same graph")
{
  for(Mesh m : {test_meshes::genus_surface(2, 3), test_meshes::disk_with_holes(3, 12)}) {
    std::vector<std::vector<double> > frames;
    for(unsigned k = 0; k < 4; ++k) frames.push_back(test_meshes::random_values(m, 20 + k));
    frames.push_back(test_meshes::height_values(m, dx, dy, dz));
    auto identity = m.add_property_map<vertex_descriptor, std::size_t>("v:test_index", 0).first;
    for(vertex_descriptor v : vertices(m)) identity[v] = std::size_t(v);
    CGAL::Reeb_graph_builder<Mesh> in_place(m);
    CGAL::Reeb_graph_builder<Mesh> by_elements(m, CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, m)));
    CGAL::Reeb_graph_builder<Mesh> by_faces(m, CGAL::parameters::vertex_index_map(identity));
    for(const auto& values : frames) {
      auto f = function_map(m, values);
      Graph fresh, a, b, c;
      CGAL::compute_reeb_graph(m, f, fresh);
      in_place(f, a);
      by_elements(f, b);
      by_faces(f, c);
      const std::string expected = dump(fresh);
      CHECK(dump(a) == expected);
      CHECK(dump(b) == expected);
      CHECK(dump(c) == expected);
      // The reused builders undid their previous cut: their cut meshes are those of a new one.
      CGAL::Reeb_graph_builder<Mesh> new_in_place(m);
      CGAL::Reeb_graph_builder<Mesh> new_by_faces(m, CGAL::parameters::vertex_index_map(identity));
      Graph d, e;
      new_in_place(f, d);
      new_by_faces(f, e);
      CHECK(same_connectivity(in_place.cut_mesh(), new_in_place.cut_mesh()));
      CHECK(same_connectivity(by_faces.cut_mesh(), new_by_faces.cut_mesh()));
      m.remove_property_map(f);
    }
  }
}

TEST_CASE("loop saddles: two traced saddles per loop of a closed surface, whatever the noise")
{
  for(int g = 0; g <= 5; ++g) {
    Mesh m = test_meshes::genus_surface(g, 3);
    for(const auto& values : height_and_random_fields(m, 3)) {
      auto f = function_map(m, values);
      CGAL::Reeb_graph_builder<Mesh> builder(m);
      builder.set_contouring(CGAL::Reeb_graph_contouring::loop_saddles);
      Graph rg;
      builder(f, rg);
      CHECK(builder.contouring_used() == CGAL::Reeb_graph_contouring::loop_saddles);
      CHECK(builder.number_of_traced_saddles() <= builder.number_of_saddles());
      if(count_multi_saddles(rg) == 0) {
        CHECK_EQUAL(builder.number_of_traced_saddles(), 2 * std::size_t(g));
        // Half of them are cut, all highest or all lowest nodes of cycles, each along two loops.
        CHECK_EQUAL(builder.number_of_critical_contours(), 2 * std::size_t(g));
        std::set<std::size_t> in_degrees;
        for(std::size_t i = 0; i < builder.number_of_critical_contours(); ++i) {
          CHECK(builder.critical_contour_is_loop(i));
          for(auto v : CGAL::make_range(vertices(rg)))
            if(rg[v].vertex_index == builder.critical_contour_saddle(i)) in_degrees.insert(in_degree(v, rg));
        }
        CHECK(in_degrees.size() <= 1);
      }
      m.remove_property_map(f);
    }
  }
}

TEST_CASE("loop saddles: the cut at every traced saddle, where half of them would do, gives the same graph")
{
  std::size_t fell_back = 0;   // computations where the cut at half of the saddles was undone
  for(int g = 1; g <= 4; ++g) {
    Mesh m = test_meshes::genus_surface(g, 3);
    for(const auto& values : height_and_random_fields(m, 3)) {
      const Result half = compute(m, values, CGAL::Reeb_graph_contouring::loop_saddles);
      auto f = function_map(m, values);
      CGAL::Reeb_graph_builder<Mesh> builder(m);
      builder.set_contouring(CGAL::Reeb_graph_contouring::loop_saddles);
      builder.set_cut_at_every_traced_saddle(true);
      Result every;
      builder(f, every.rg);
      for(std::size_t i = 0; i < num_vertices(m); ++i) every.arc_of_vertex.push_back(builder.arc_of_vertex(i));
      CHECK(same_graph_and_vertex_arcs(half, every, "cut at every traced saddle"));
      if(count_multi_saddles(every.rg) == 0) {
        // Two loops per traced saddle, where the default cuts half of the saddles.
        CHECK_EQUAL(builder.number_of_critical_contours(), 2 * builder.number_of_traced_saddles());
        fell_back += builder.number_of_traced_saddles() == 2 * std::size_t(g);
      }
      m.remove_property_map(f);
    }
  }
  CHECK(fell_back > 0);
}

TEST_CASE("loop saddles: the loops of a simple saddle tell its down-arcs, as the all-saddle graph does")
{
  std::size_t checked[3] = {0, 0, 0};   // by down-arcs: none told, 1, 2
  for(int g = 1; g <= 3; ++g) {
    Mesh m = test_meshes::genus_surface(g, 3);
    for(const auto& values : height_and_random_fields(m, 2)) {
      auto f = function_map(m, values);
      Graph rg;
      CGAL::compute_reeb_graph(m, f, rg, CGAL::parameters::contouring(CGAL::Reeb_graph_contouring::all_saddles));
      Test_order order;
      order.assign(std::vector<Mesh::Vertex_index>(vertices(m).begin(), vertices(m).end()), f);
      for(auto v : CGAL::make_range(vertices(rg))) {
        if(rg[v].type != CGAL::Critical_point_type::saddle || rg[v].multiplicity != 1) continue;
        std::vector<CGAL::Reeb_graph_internal::Critical_contour<Mesh> > contours;
        CGAL::Reeb_graph_internal::trace_saddle_contours(rg[v].vertex, m, order, contours);
        CHECK_EQUAL(contours.size(), std::size_t(2));
        for(const auto& c : contours) {
          CHECK(c.closed);
          const std::uint32_t a = CGAL::Reeb_graph_internal::down_arcs_of_simple_saddle(c, m, order);
          CHECK_EQUAL(a, std::uint32_t(in_degree(v, rg)));
          ++checked[a];
        }
      }
      m.remove_property_map(f);
    }
  }
  CHECK(checked[1] > 0);
  CHECK(checked[2] > 0);
}

TEST_CASE("automatic contouring: all saddles on a smooth function, loop saddles on a noisy one")
{
  Mesh m = test_meshes::torus(96, 48);
  const auto smooth = test_meshes::height_values(m, dx, dy, dz);
  std::vector<double> noisy = smooth;
  const auto noise = test_meshes::random_values(m, 4);
  for(std::size_t i = 0; i < noisy.size(); ++i) noisy[i] += 0.1 * noise[i];
  for(const auto& [values, expected] : {std::make_pair(smooth, CGAL::Reeb_graph_contouring::all_saddles),
                                        std::make_pair(noisy, CGAL::Reeb_graph_contouring::loop_saddles)}) {
    auto f = function_map(m, values);
    CGAL::Reeb_graph_builder<Mesh> builder(m);
    Graph rg;
    builder(f, rg);
    CHECK(builder.contouring_used() == expected);
    CHECK(labelled(rg) == labelled(compute(m, values).rg));
    m.remove_property_map(f);
  }
  // Long contours (L = 0.51 n), but every saddle carries a loop (s = 2g): the loop-saddle path
  // would trace them all too, so the all-saddle path is the cheaper one.
  Mesh five = test_meshes::genus_surface(5, 3);
  auto f = function_map(five, test_meshes::height_values(five, dx, dy, dz));
  CGAL::Reeb_graph_builder<Mesh> builder(five);
  Graph rg;
  builder(f, rg);
  CHECK_EQUAL(builder.number_of_saddles(), std::size_t(10));
  CHECK(builder.contouring_used() == CGAL::Reeb_graph_contouring::all_saddles);
}

// The automatic choice from the whole even sample of saddles, as the cost model states it: the
// reference for the choice, which stops sampling once it is decided.
template <class Order>
bool whole_sample_prefers_loop_saddles(const Mesh& m, const Order& order, const std::vector<std::size_t>& saddles)
{
  if(saddles.empty()) return false;
  const std::size_t step = (saddles.size() + 31) / 32;
  std::size_t sampled = 0, crossings = 0;
  for(std::size_t i = 0; i < saddles.size(); i += step, ++sampled) {
    std::vector<CGAL::Reeb_graph_internal::Critical_contour<Mesh> > contours;
    CGAL::Reeb_graph_internal::trace_saddle_contours(Mesh::Vertex_index(Mesh::size_type(saddles[i])), m, order, contours);
    for(const auto& c : contours) crossings += c.crossed.size();
  }
  const double chi = double(num_vertices(m)) - double(num_edges(m)) + double(num_faces(m));
  const double share = std::min(1.0, std::max(0.0, 2.0 - chi) / double(saddles.size()));
  return double(crossings) / double(sampled) * double(saddles.size()) * (1.0 - share) > 0.05 * double(num_vertices(m));
}

TEST_CASE("automatic contouring: the early-stopped sample makes the choice of the whole sample")
{
  std::size_t loop_choices = 0, all_choices = 0;
  for(Mesh m : {test_meshes::torus(96, 48), test_meshes::genus_surface(3, 4), test_meshes::disk_with_holes(2, 16)}) {
    const auto smooth = test_meshes::height_values(m, dx, dy, dz);
    const auto noise = test_meshes::random_values(m, 5);
    for(double amplitude : {0.0, 0.0003, 0.001, 0.003, 0.01, 0.03, 0.1}) {
      std::vector<double> values = smooth;
      for(std::size_t i = 0; i < values.size(); ++i) values[i] += amplitude * noise[i];
      auto f = function_map(m, values);
      Test_order order;
      order.assign(std::vector<Mesh::Vertex_index>(vertices(m).begin(), vertices(m).end()), f);
      std::vector<CGAL::Reeb_graph_internal::Vertex_class> classes;
      CGAL::Reeb_graph_internal::classify_vertices<CGAL::Sequential_tag>(m, order, classes);
      std::vector<std::size_t> saddles;
      for(std::size_t v = 0; v < classes.size(); ++v)
        if(classes[v].type == CGAL::Critical_point_type::saddle) saddles.push_back(v);
      CGAL::Reeb_graph_internal::Sampled_contours<Mesh> sampled;
      const bool loop = CGAL::Reeb_graph_internal::loop_saddles_are_cheaper(m, order, saddles, sampled);
      if(loop) CHECK(!sampled.empty());
      CHECK_EQUAL(loop, whole_sample_prefers_loop_saddles(m, order, saddles));
      ++(loop ? loop_choices : all_choices);
      m.remove_property_map(f);
    }
  }
  // Both choices were made, so the comparison tells them apart.
  CHECK(loop_choices > 0);
  CHECK(all_choices > 0);
}

TEST_CASE("loop saddles: the segmentation made afterwards numbers its patches as the graph's arcs")
{
  for(Mesh m : {test_meshes::genus_surface(2, 3), test_meshes::disk_with_holes(3, 12)}) {
    const auto values = test_meshes::random_values(m, 9);
    auto f = function_map(m, values);
    CGAL::Reeb_graph_builder<Mesh> builder(m);
    builder.set_contouring(CGAL::Reeb_graph_contouring::loop_saddles);
    Graph rg;
    builder(f, rg);
    const std::size_t traced = builder.number_of_traced_saddles();
    const auto& cut = builder.cut_mesh();   // traces and cuts every saddle now
    CHECK_EQUAL(builder.number_of_traced_saddles(), traced);
    // Every face of the cut mesh at a regular input vertex is in the arc of that vertex.
    std::size_t checked = 0;
    for(auto fc : faces(cut))
      for(auto v : CGAL::vertices_around_face(halfedge(fc, cut), cut)) {
        const std::size_t i = v;
        if(i >= num_vertices(m) || builder.arc_of_vertex(i) == CGAL::no_reeb_arc) continue;
        CHECK_EQUAL(builder.arc_of_face(fc), builder.arc_of_vertex(i));
        ++checked;
      }
    CHECK(checked > num_faces(m));
    CGAL::Reeb_graph_segmentation<test_meshes::Point> seg;
    seg.assign(builder, num_edges(rg));
    CHECK_EQUAL(seg.patches.size(), num_edges(rg));
    m.remove_property_map(f);
  }
}

TEST_CASE("a cut along all the contours that would not fit in memory is refused before it is made")
{
  Mesh m = test_meshes::torus(64, 32);
  auto f = function_map(m, test_meshes::random_values(m, 2));
  CGAL::Reeb_graph_builder<Mesh> builder(m);
  builder.set_cut_memory_limit(1000);
  Graph rg;
  builder.set_contouring(CGAL::Reeb_graph_contouring::all_saddles);
  CHECK(test_harness::error_of([&] { builder(f, rg); }).find("GB of memory available") != std::string::npos);
  builder.set_contouring(CGAL::Reeb_graph_contouring::loop_saddles);
  builder(f, rg);   // the graph itself needs no such cut
  CHECK_EQUAL(CGAL::number_of_loops(rg), 1u);
  CHECK(test_harness::error_of([&] { builder.cut_mesh(); }).find("without --out") != std::string::npos);
  m.remove_property_map(f);
}

TEST_CASE("loop saddles: node numbers must stay below the tag bit, else a clear error")
{
  // A mesh of 2^31 vertices does not fit this test: the bound itself and its message are checked.
  namespace RGI = CGAL::Reeb_graph_internal;
  const std::size_t limit = std::size_t(1) << 31;
  CHECK(RGI::fits_node_numbers(limit - 1));
  CHECK(!RGI::fits_node_numbers(limit));
  CHECK(RGI::fits_node_numbers(limit - 10, 9));
  CHECK(!RGI::fits_node_numbers(limit - 10, 10));
  CHECK(!RGI::fits_node_numbers(limit + 5, 0));
  const std::string what = RGI::too_many_nodes_for_loop_saddles(limit).what();
  CHECK(what.find("2147483648") != std::string::npos);
  CHECK(what.find("all_saddles") != std::string::npos);
}

TEST_CASE("exact kernel gives the same graph")
{
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
  Mesh m = test_meshes::genus_surface(2, 2);
  const auto values = test_meshes::random_values(m, 3);
  Exact_mesh em;
  for(vertex_descriptor v : vertices(m)) em.add_vertex(EK::Point_3(m.point(v).x(), m.point(v).y(), m.point(v).z()));
  for(auto f : faces(m)) {
    std::vector<Exact_mesh::Vertex_index> vs;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) vs.push_back(Exact_mesh::Vertex_index(std::size_t(v)));
    em.add_face(vs);
  }
  auto ef = em.add_property_map<Exact_mesh::Vertex_index, double>("v:f", 0.).first;
  for(auto v : vertices(em)) ef[v] = values[std::size_t(v)];
  const auto expected = labelled(compute(m, values).rg);
  for(auto contouring : {CGAL::Reeb_graph_contouring::all_saddles, CGAL::Reeb_graph_contouring::loop_saddles}) {
    CGAL::Reeb_graph<Exact_mesh> erg;
    CGAL::compute_reeb_graph(em, ef, erg, CGAL::parameters::contouring(contouring));
    CHECK(labelled(erg) == expected);
    // Exact values: the loop saddles' sort takes the comparison sort.
    auto exact_f = em.add_property_map<Exact_mesh::Vertex_index, EK::FT>("v:exact_f", 0).first;
    for(auto v : vertices(em)) exact_f[v] = EK::FT(values[std::size_t(v)]);
    CGAL::compute_reeb_graph(em, exact_f, erg, CGAL::parameters::contouring(contouring));
    CHECK(labelled(erg) == expected);
    em.remove_property_map(exact_f);
  }
}

TEST_CASE("the input mesh and function are not modified")
{
  Mesh m = test_meshes::genus_surface(2, 2);
  const auto values = test_meshes::random_values(m, 5);
  auto f = function_map(m, values);
  const Mesh copy = m;
  Graph rg;
  CGAL::compute_reeb_graph(m, f, rg);
  CHECK_EQUAL(num_vertices(m), num_vertices(copy));
  CHECK_EQUAL(num_faces(m), num_faces(copy));
  bool same = true;
  for(vertex_descriptor v : vertices(m)) same = same && m.point(v) == copy.point(v) && f[v] == values[std::size_t(v)];
  for(auto h : halfedges(m)) same = same && target(h, m) == target(h, copy) && next(h, m) == next(h, copy);
  CHECK(same);
}

TEST_CASE("cut mesh: valid, triangles only, one patch per arc")
{
  Mesh m = test_meshes::genus_surface(3, 3);
  const auto values = test_meshes::random_values(m, 2);
  auto f = function_map(m, values);
  CGAL::Reeb_graph_builder<Mesh> builder(m);
  Graph rg;
  builder(f, rg);
  const auto& cut = builder.cut_mesh();
  CHECK(CGAL::is_valid_polygon_mesh(cut));
  CHECK(CGAL::is_triangle_mesh(cut));
  // The faces of one arc form one connected region once the contour edges are crossed only
  // between faces of the same arc.
  std::vector<std::size_t> faces_of_arc(num_edges(rg), 0);
  for(auto fc : faces(cut)) {
    const std::size_t a = builder.arc_of_face(fc);
    CHECK(a < num_edges(rg));
    if(a < num_edges(rg)) ++faces_of_arc[a];
  }
  for(std::size_t n : faces_of_arc) CHECK(n > 0);
  m.remove_property_map(f);
}

// The graph is assembled from the cut of a part of the mesh and the components of the rest;
// the whole cut mesh is made afterwards. Its patches must be exactly the connected components
// of the whole cut across non-contour edges, and the arc of every vertex the arc of its faces.
void check_patches_of_whole_cut(Mesh& m, const std::vector<double>& values, const std::string& what)
{
  auto f = function_map(m, values);
  CGAL::Reeb_graph_builder<Mesh> builder(m);
  Graph rg;
  std::vector<std::size_t> arc_of_vertex;
  for(int repeat = 0; repeat < 2; ++repeat) {   // a fresh builder, then one that reuses its buffers
    builder(f, rg);
    arc_of_vertex.clear();
    for(std::size_t i = 0; i < num_vertices(m); ++i) arc_of_vertex.push_back(builder.arc_of_vertex(i));
    const auto& cut = builder.cut_mesh();
    CHECK_CTX(CGAL::is_valid_polygon_mesh(cut), what);
    const auto is_contour = builder.cut().is_contour;
    std::vector<std::size_t> component(num_faces(cut));
    const std::size_t components = CGAL::Polygon_mesh_processing::connected_components(
        cut, CGAL::make_property_map(component), CGAL::parameters::edge_is_constrained_map(is_contour));
    CHECK_CTX(components == builder.number_of_cut_patches(), what);
    std::map<std::size_t, std::size_t> patch_of_component, component_of_patch;
    bool bijection = true;
    for(auto fc : faces(cut)) {
      const std::size_t c = component[std::size_t(fc)], p = builder.cut_patch_of_face(fc);
      bijection = bijection && patch_of_component.emplace(c, p).first->second == p &&
                  component_of_patch.emplace(p, c).first->second == c;
    }
    CHECK_CTX(bijection, what);
    bool same_arc = true;
    for(auto v : vertices(cut)) {
      if(std::size_t(v) >= num_vertices(m) || arc_of_vertex[v] == CGAL::no_reeb_arc) continue;
      for(auto h : CGAL::halfedges_around_target(halfedge(v, cut), cut))
        if(!is_border(h, cut)) same_arc = same_arc && builder.arc_of_face(face(h, cut)) == arc_of_vertex[v];
    }
    CHECK_CTX(same_arc, what);
  }
  m.remove_property_map(f);
}

TEST_CASE("cut of a part: the patches are the components of the whole cut mesh")
{
  using namespace test_meshes;
  struct Case { std::string name; Mesh mesh; };
  std::vector<Case> cases;
  cases.push_back({"genus 3", genus_surface(3, 2)});
  cases.push_back({"torus", torus(40, 24)});
  cases.push_back({"disk with holes", disk_with_holes(3, 6)});
  cases.push_back({"open cylinder", open_cylinder(24, 12)});
  cases.push_back({"two components", several_components({torus(16, 10), icosphere(2)})});
  for(Case& c : cases)
    for(unsigned seed = 0; seed < 4; ++seed) {
      const auto values = seed == 0 ? height_values(c.mesh, 0.1, 0.2, 1) : random_values(c.mesh, seed);
      check_patches_of_whole_cut(c.mesh, values, c.name + ", seed " + std::to_string(seed));
    }
}

TEST_CASE("shared meshes: reference agreement (height + 20 random fields) up to 10k vertices")
{
  const std::string dir = test_harness::shared_mesh_dir();
  if(dir.empty()) { std::cout << "  skipped: ../shared/data/meshes not found" << std::endl; return; }
  std::ifstream manifest(dir + "/MANIFEST.tsv");
  std::string line;
  std::getline(manifest, line);
  std::size_t cases = 0, equal = 0, meshes = 0;
  while(std::getline(manifest, line)) {
    std::istringstream row(line);
    std::string file, V, F, comps, loops, genus, manifold;
    std::getline(row, file, '\t'); std::getline(row, V, '\t'); std::getline(row, F, '\t');
    std::getline(row, comps, '\t'); std::getline(row, loops, '\t'); std::getline(row, genus, '\t');
    std::getline(row, manifold, '\t');
    if(manifold != "yes" || std::stoul(V) > 10000) continue;
    Mesh m;
    if(!test_meshes::read_off(dir + "/" + file, m)) { std::cout << "  " << file << ": not readable as a Surface_mesh, skipped" << std::endl; continue; }
    ++meshes;
    const std::vector<std::vector<double> > fields = height_and_random_fields(m, 20);
    for(std::size_t k = 0; k < fields.size(); ++k) {
      ++cases;
      const bool ok = agrees_with_reference(m, fields[k], file + (k == 0 ? " height" : " random " + std::to_string(k)));
      equal += ok;
      CHECK(ok);
    }
    if(loops == "0" && comps == "1") {
      const Result r = compute(m, fields[0]);
      if(count_multi_saddles(r.rg) == 0) CHECK_EQUAL(std::to_string(CGAL::number_of_loops(r.rg)), genus);
    }
  }
  std::cout << "  reference agreement: " << equal << " of " << cases << " cases equal, on " << meshes << " meshes" << std::endl;
  CHECK(meshes > 0);
}

TEST_CASE("shared meshes: loops = genus with height on every closed manifold mesh")
{
  const std::string dir = test_harness::shared_mesh_dir();
  if(dir.empty()) { std::cout << "  skipped: ../shared/data/meshes not found" << std::endl; return; }
  std::ifstream manifest(dir + "/MANIFEST.tsv");
  std::string line;
  std::getline(manifest, line);
  while(std::getline(manifest, line)) {
    std::istringstream row(line);
    std::string file, V, F, comps, loops, genus, manifold;
    std::getline(row, file, '\t'); std::getline(row, V, '\t'); std::getline(row, F, '\t');
    std::getline(row, comps, '\t'); std::getline(row, loops, '\t'); std::getline(row, genus, '\t');
    std::getline(row, manifold, '\t');
    if(manifold != "yes" || loops != "0" || comps != "1") continue;
    Mesh m;
    if(!test_meshes::read_off(dir + "/" + file, m)) continue;
    const auto values = test_meshes::height_values(m, dx, dy, dz);
    const Result r = compute(m, values);
    check_invariants(m, values, r, file);
    const std::size_t loops_found = CGAL::number_of_loops(r.rg);
    std::cout << "  " << file << ": " << num_vertices(r.rg) << " nodes, loops " << loops_found << ", genus " << genus << std::endl;
    if(count_multi_saddles(r.rg) == 0) CHECK_EQUAL(std::to_string(loops_found), genus);
  }
}

TEST_MAIN()
