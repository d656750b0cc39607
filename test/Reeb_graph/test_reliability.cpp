// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reliability tests: the defined behaviour of compute_reeb_graph() on degenerate and invalid
// input, the reeb_graph tool on bad files, the shared defective meshes through reading and
// computing, determinism (repeated runs, vertex renumbering, thread counts), and the
// regression cases found by the fuzzer (fuzz/fuzz_reeb_graph.cpp, replayed through the
// fuzzer's own checks).
//
// Environment: REEB_GRAPH_SHARED_MESHES (the shared mesh directory, see test_harness.h),
// REEB_GRAPH_CLI (path of the reeb_graph tool; by default it is looked up in the build tree
// next to this test), REEB_GRAPH_QUICK=1 (determinism on the shared meshes of at most 12k
// vertices, with one smooth random field, white noise only up to 1k vertices: for the
// sanitizer build).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>
#include <CGAL/Reeb_graph/mesh_topology.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "test_harness.h"
#include "test_files.h"
#include "test_meshes.h"
#include "reference_reeb_graph.h"

// The fuzzer's checks (invariants, reference, expected errors), without its entry point.
#define REEB_GRAPH_FUZZ_NO_MAIN
#include "fuzz/fuzz_reeb_graph.cpp"

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

using test_meshes::Mesh;
typedef test_meshes::Point Point;
typedef Mesh::Vertex_index Vertex;
typedef CGAL::Reeb_graph<Mesh> Graph;
typedef CGAL::Reeb_graph_segmentation<Point> Segmentation;

namespace fs = std::filesystem;

namespace {

using test_harness::error_of;
using test_files::tmp_dir;
using test_files::write_file;
using test_files::read_bytes;

std::uint64_t fnv1a(const std::string& s)
{
  std::uint64_t h = 1469598103934665603ull;
  for(unsigned char c : s) { h ^= c; h *= 1099511628211ull; }
  return h;
}

std::string hex(std::uint64_t x)
{
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << x;
  return os.str();
}

// Content hash, size and modification time of a file (or a marker if it does not exist).
std::string file_state(const std::string& path)
{
  std::error_code ec;
  if(!fs::exists(path, ec)) return "absent";
  if(fs::is_directory(path, ec)) return "directory";
  const auto t = fs::last_write_time(path, ec).time_since_epoch().count();
  return hex(fnv1a(read_bytes(path))) + " " + std::to_string(fs::file_size(path, ec)) + " " + std::to_string(t);
}

// ----- computing -----------------------------------------------------------------------------

template <class T> void put_bits(std::string& s, const T& x) { s.append(reinterpret_cast<const char*>(&x), sizeof x); }
void put_point(std::string& s, const Point& p) { put_bits(s, p.x()); put_bits(s, p.y()); put_bits(s, p.z()); }

// Whether this version of the package takes a ConcurrencyTag as first template argument of
// compute_reeb_graph (the call is not well-formed otherwise: the tag would be the mesh type).
template <class Tag, class M, class F, class G, class NP, class = void>
struct Takes_concurrency_tag : std::false_type {};
template <class Tag, class M, class F, class G, class NP>
struct Takes_concurrency_tag<Tag, M, F, G, NP, std::void_t<decltype(CGAL::compute_reeb_graph<Tag>(
    std::declval<const M&>(), std::declval<F>(), std::declval<G&>(), std::declval<const NP&>()))> > : std::true_type {};

struct Result
{
  Graph rg;
  std::vector<std::size_t> arc_of_vertex;   // indexed by vertex index
  Segmentation seg;
  double seconds = 0;

  // Everything, bit for bit: node order and bundles, arcs in order with their patch ids and
  // embeddings, the vertex arc map and the patch of every face of the cut mesh.
  std::string canonical() const
  {
    std::string s;
    put_bits(s, num_vertices(rg));
    for(auto v : CGAL::make_range(vertices(rg))) {
      const auto& n = rg[v];
      put_bits(s, n.vertex_index); put_bits(s, std::size_t(n.vertex)); put_bits(s, int(n.type));
      put_bits(s, n.value); put_point(s, n.point); put_bits(s, n.multiplicity); put_bits(s, n.on_border);
    }
    put_bits(s, num_edges(rg));
    for(auto e : CGAL::make_range(edges(rg))) {
      put_bits(s, std::size_t(source(e, rg))); put_bits(s, std::size_t(target(e, rg)));
      put_bits(s, rg[e].patch); put_bits(s, rg[e].embedding.size());
      for(const Point& p : rg[e].embedding) put_point(s, p);
    }
    for(std::size_t a : arc_of_vertex) put_bits(s, a);
    for(std::size_t p : seg.face_patch) put_bits(s, p);
    put_bits(s, seg.loops.size());
    for(const auto& l : seg.loops) { put_bits(s, l.saddle); put_point(s, l.barycenter); put_bits(s, l.polyline.size()); }
    return s;
  }
};

// compute_reeb_graph with a vertex_arc_map and a segmentation; the function and the arc map
// are vectors indexed by vertex index, so the mesh itself is not touched at all.
template <class Tag = CGAL::Sequential_tag>
Result compute(const Mesh& m, const std::vector<double>& values)
{
  Result r;
  const auto vim = get(boost::vertex_index, m);
  const auto f = boost::make_iterator_property_map(values.cbegin(), vim);
  r.arc_of_vertex.assign(m.num_vertices(), 12345);
  const auto arc = boost::make_iterator_property_map(r.arc_of_vertex.begin(), vim);
  const auto arc_np = CGAL::parameters::vertex_arc_map(arc);
  typedef CGAL::Named_function_parameters<Segmentation*, CGAL::Reeb_graph_np::segmentation_t,
                                          std::remove_const_t<decltype(arc_np)> > NP;
  const NP np(&r.seg, arc_np);
  const auto t0 = std::chrono::steady_clock::now();
  if constexpr(std::is_same<Tag, CGAL::Sequential_tag>::value)
    CGAL::compute_reeb_graph(m, f, r.rg, np);
  else if constexpr(Takes_concurrency_tag<Tag, Mesh, std::remove_const_t<decltype(f)>, Graph, NP>::value)
    CGAL::compute_reeb_graph<Tag>(m, f, r.rg, np);
  else
    throw std::logic_error("compute_reeb_graph takes no ConcurrencyTag");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

reference::Labelled_multigraph reference_graph(const Mesh& m, const std::vector<double>& values)
{
  std::vector<test_meshes::Triangle> faces;
  test_meshes::to_soup(m, faces);
  return reference::reeb_graph(m.number_of_vertices(), faces, values);
}

// The fuzzer's invariants (degrees and types, upward arcs, patch ids, vertex arc map,
// segmentation, finite embeddings; the reference up to 200 vertices) as a CHECK.
bool invariants_hold(const Mesh& m, const std::vector<double>& values, const Result& r, const std::string& what)
{
  try {
    fuzz_reeb_graph::check_graph(m, values, r.rg, r.arc_of_vertex, r.seg);
    return true;
  } catch(const std::exception& e) {
    test_harness::report_failure(__FILE__, __LINE__, what + ": " + e.what());
    return false;
  }
}

// Invariants, and the labelled graph equals the reference (any size).
bool valid_and_equal_to_reference(const Mesh& m, const std::vector<double>& values, const Result& r, const std::string& what)
{
  const bool ok = invariants_hold(m, values, r, what);
  const reference::Labelled_multigraph expected = reference_graph(m, values), got = fuzz_reeb_graph::labelled(r.rg);
  if(expected == got) return ok;
  test_harness::report_failure(__FILE__, __LINE__, what + ": differs from the reference: " +
                                                   reference::first_difference(expected, got));
  return false;
}

// Bitwise state of a Surface_mesh: sizes, garbage, points, every connectivity link, the names
// of all property maps.
std::string mesh_state(const Mesh& m)
{
  std::string s;
  put_bits(s, m.num_vertices()); put_bits(s, m.num_halfedges()); put_bits(s, m.num_faces());
  put_bits(s, m.number_of_removed_vertices()); put_bits(s, m.has_garbage());
  for(Vertex v : m.vertices()) { put_point(s, m.point(v)); put_bits(s, std::size_t(m.halfedge(v))); }
  for(auto h : m.halfedges()) { put_bits(s, std::size_t(m.next(h))); put_bits(s, std::size_t(m.target(h))); put_bits(s, std::size_t(m.face(h))); }
  for(auto f : m.faces()) put_bits(s, std::size_t(m.halfedge(f)));
  for(const std::string& p : m.properties<Vertex>()) s += p + ";";
  for(const std::string& p : m.properties<Mesh::Halfedge_index>()) s += p + ";";
  for(const std::string& p : m.properties<Mesh::Edge_index>()) s += p + ";";
  for(const std::string& p : m.properties<Mesh::Face_index>()) s += p + ";";
  return s;
}

std::string value_state(const std::vector<double>& v)
{
  std::string s;
  for(double x : v) put_bits(s, x);
  return s;
}

const double dx = 0.3, dy = 0.5, dz = 0.81;

std::vector<double> scaled(std::vector<double> v, double k) { for(double& x : v) x *= k; return v; }

bool all_finite(const Result& r)
{
  for(auto v : CGAL::make_range(vertices(r.rg))) if(!fuzz_reeb_graph::finite(r.rg[v].point)) return false;
  for(auto e : CGAL::make_range(edges(r.rg)))
    for(const Point& p : r.rg[e].embedding) if(!fuzz_reeb_graph::finite(p)) return false;
  for(auto v : r.seg.mesh.vertices()) if(!fuzz_reeb_graph::finite(r.seg.mesh.point(v))) return false;
  return true;
}

// Library bugs that these tests found and reported (with a minimal reproducer and a proposed
// fix, see doc/Reeb_graph/input_outcomes.md, "Known library bugs"). Their checks still run:
// while a bug is listed its failure is printed as "KNOWN LIBRARY BUG" and not counted; once it
// is fixed, the check reports that the bug is gone, so that it is removed from this list and
// the case becomes a plain regression test.
const std::set<std::string> known_library_bugs = {
};

// Whether this program runs under AddressSanitizer: without it, an out-of-bounds read may go
// unnoticed, so a memory bug that does not show is not taken as fixed.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool address_sanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool address_sanitizer = true;
#else
constexpr bool address_sanitizer = false;
#endif
#else
constexpr bool address_sanitizer = false;
#endif

// Runs f in a child process, so that a crash cannot take the test program down with it.
// f returns "" on success or a description of the failure; so does isolated().
std::string isolated(const std::function<std::string()>& f)
{
  std::cout.flush();
  std::cerr.flush();
  int fd[2];
  if(::pipe(fd) != 0) return "pipe() failed";
  const pid_t pid = ::fork();
  if(pid < 0) { ::close(fd[0]); ::close(fd[1]); return "fork() failed"; }
  if(pid == 0) {
    ::close(fd[0]);
    std::string message;
    try { message = f(); } catch(const std::exception& e) { message = std::string("exception: ") + e.what(); }
    catch(...) { message = "unknown exception"; }
    std::size_t done = 0;
    while(done < message.size()) {
      const ssize_t w = ::write(fd[1], message.data() + done, message.size() - done);
      if(w <= 0) break;
      done += std::size_t(w);
    }
    ::close(fd[1]);
    std::cout.flush();
    ::_exit(0);
  }
  ::close(fd[1]);
  std::string message;
  char buffer[4096];
  for(ssize_t r; (r = ::read(fd[0], buffer, sizeof buffer)) > 0;) message.append(buffer, std::size_t(r));
  ::close(fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if(WIFSIGNALED(status)) return "crashed with signal " + std::to_string(WTERMSIG(status)) + (message.empty() ? "" : ": " + message);
  if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return "exited with status " + std::to_string(WEXITSTATUS(status)) + (message.empty() ? "" : ": " + message);
  return message;
}

// Records the outcome of the check of a bug: `failure` is "" when the behaviour is right.
// `memory`: the bug is an invalid memory access, which only AddressSanitizer shows reliably.
void expect_fixed(const std::string& bug, const std::string& failure, const char* file, int line, bool memory = false)
{
  const bool known = known_library_bugs.count(bug) != 0;
  if(failure.empty()) {
    if(known && memory && !address_sanitizer)
      std::cout << "  known library bug '" << bug << "' (an invalid memory access) did not show: run under AddressSanitizer (scripts/sanitize.sh) to check it" << std::endl;
    else if(known)
      test_harness::report_failure(file, line, "known library bug '" + bug + "' is fixed: remove it from known_library_bugs");
    return;
  }
  if(known) std::cout << "  KNOWN LIBRARY BUG (" << bug << "): " << failure << std::endl;
  else test_harness::report_failure(file, line, bug + ": " + failure);
}
#define EXPECT_FIXED(bug, failure) expect_fixed(bug, failure, __FILE__, __LINE__)
#define EXPECT_FIXED_MEMORY(bug, failure) expect_fixed(bug, failure, __FILE__, __LINE__, true)

// The failures of the checks of fuzz_reeb_graph::check_graph and of the reference, as text.
std::string graph_failures(const Mesh& m, const std::vector<double>& values, const Result& r)
{
  std::string failures;
  try { fuzz_reeb_graph::check_graph(m, values, r.rg, r.arc_of_vertex, r.seg); }
  catch(const std::exception& e) { failures += e.what(); }
  const reference::Labelled_multigraph expected = reference_graph(m, values), got = fuzz_reeb_graph::labelled(r.rg);
  if(expected != got) failures += (failures.empty() ? "" : "; ") + std::string("differs from the reference: ") +
                                  reference::first_difference(expected, got);
  return failures;
}

} // namespace

// =============================================================================================
// Library-level defined behaviour
// =============================================================================================

TEST_CASE("library: empty mesh (0 vertices) gives an empty graph")
{
  const Mesh m;
  const std::vector<double> values;
  Result r;
  const std::string error = error_of([&] { r = compute(m, values); });
  CHECK_EQUAL(error, std::string());
  CHECK_EQUAL(num_vertices(r.rg), std::size_t(0));
  CHECK_EQUAL(num_edges(r.rg), std::size_t(0));
  CHECK(r.seg.patches.empty() && r.seg.loops.empty() && r.seg.face_patch.empty());
  CHECK_EQUAL(CGAL::number_of_loops(r.rg), std::size_t(0));
  // a graph that held something is cleared
  Graph rg;
  add_edge(add_vertex(rg), add_vertex(rg), rg);
  const auto f = boost::make_iterator_property_map(values.cbegin(), get(boost::vertex_index, m));
  CHECK_EQUAL(error_of([&] { CGAL::compute_reeb_graph(m, f, rg); }), std::string());
  CHECK_EQUAL(num_vertices(rg), std::size_t(0));
  // the explicit check rejects it
  CHECK(error_of([&] { CGAL::check_reeb_graph_input(m); }).find("the mesh is empty") != std::string::npos);
}

TEST_CASE("library: isolated vertices only give an empty graph, no arc for any vertex")
{
  Mesh m;
  for(int i = 0; i < 5; ++i) m.add_vertex(Point(i, 0.5 * i, 0));
  const std::vector<double> values = {3, 1, 4, 1, 5};
  Result r;
  CHECK_EQUAL(error_of([&] { r = compute(m, values); }), std::string());
  CHECK_EQUAL(num_vertices(r.rg), std::size_t(0));
  CHECK_EQUAL(num_edges(r.rg), std::size_t(0));
  for(std::size_t a : r.arc_of_vertex) CHECK(a == CGAL::no_reeb_arc);
  CHECK(invariants_hold(m, values, r, "isolated vertices"));
  CHECK(error_of([&] { CGAL::check_reeb_graph_input(m); }).find("the mesh has no faces") != std::string::npos);
}

TEST_CASE("library: isolated vertices next to a surface are ignored")
{
  Mesh m = test_meshes::torus(12, 6);
  const std::size_t n = m.number_of_vertices();
  m.add_vertex(Point(5, 5, 5));
  m.add_vertex(Point(-5, 5, 5));
  std::vector<double> values = test_meshes::height_values(m, dx, dy, dz);
  values[n] = -100;   // below everything: would be the minimum if it counted
  values[n + 1] = 100;
  const Result r = compute(m, values);
  CHECK(valid_and_equal_to_reference(m, values, r, "torus + 2 isolated vertices"));
  CHECK(r.arc_of_vertex[n] == CGAL::no_reeb_arc && r.arc_of_vertex[n + 1] == CGAL::no_reeb_arc);
  CHECK_EQUAL(CGAL::number_of_loops(r.rg), std::size_t(1));
}

TEST_CASE("library: a single triangle is one arc from its lowest to its highest vertex")
{
  Mesh m;
  const Vertex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(0, 1, 0));
  m.add_face(a, b, c);
  for(const std::vector<double>& values : {std::vector<double>{2, 0, 1}, std::vector<double>{0, 0, 0},
                                           std::vector<double>{1, 1, 0}}) {
    const Result r = compute(m, values);
    CHECK(valid_and_equal_to_reference(m, values, r, "single triangle"));
    CHECK_EQUAL(num_vertices(r.rg), std::size_t(2));
    CHECK_EQUAL(num_edges(r.rg), std::size_t(1));
    std::size_t lo = 0, hi = 0;
    for(std::size_t i = 1; i < 3; ++i) {
      if(fuzz_reeb_graph::less_in_order(values, i, lo)) lo = i;
      if(fuzz_reeb_graph::less_in_order(values, hi, i)) hi = i;
    }
    const std::size_t mid = 3 - lo - hi;
    const auto e = *edges(r.rg).first;
    CHECK_EQUAL(r.rg[source(e, r.rg)].vertex_index, lo);
    CHECK_EQUAL(r.rg[target(e, r.rg)].vertex_index, hi);
    CHECK(r.rg[source(e, r.rg)].type == CGAL::Critical_point_type::minimum);
    CHECK(r.rg[target(e, r.rg)].type == CGAL::Critical_point_type::maximum);
    CHECK(r.rg[source(e, r.rg)].on_border && r.rg[target(e, r.rg)].on_border);
    CHECK_EQUAL(r.arc_of_vertex[mid], std::size_t(0));
    CHECK_EQUAL(r.seg.patches.size(), std::size_t(1));
    CHECK(r.seg.loops.empty());
  }
}

TEST_CASE("library: non-manifold vertex (two fans sharing a vertex) is an error naming the vertex")
{
  // vertex 2 is the apex of two triangles that share nothing else: Surface_mesh::add_face
  // accepts the second fan and links the two through the border halfedges
  Mesh m;
  const Vertex v0 = m.add_vertex(Point(1, 0, 0)), v1 = m.add_vertex(Point(1, 1, 0)), v2 = m.add_vertex(Point(0, 0, 0)),
               v3 = m.add_vertex(Point(-1, 0, 0)), v4 = m.add_vertex(Point(-1, -1, 0));
  CHECK(m.add_face(v2, v0, v1) != Mesh::null_face());
  CHECK(m.add_face(v2, v3, v4) != Mesh::null_face());
  CHECK_EQUAL(m.number_of_faces(), std::size_t(2));
  // the documented check finds it
  const std::string checked = error_of([&] { CGAL::check_reeb_graph_input(m); });
  CHECK(checked.find("vertex 2 is non-manifold") != std::string::npos);
  const std::vector<double> values = {0, 1, 2, 3, 4};
  const std::string before = mesh_state(m);
  Result r;
  const std::string error = error_of([&] { r = compute(m, values); });
  CHECK(mesh_state(m) == before);
  std::string failure;
  if(error.find("vertex 2 ") == std::string::npos || error.find("manifold") == std::string::npos) {
    std::ostringstream os;
    os << "compute_reeb_graph: " << (error.empty() ? std::string("no error") : "'" + error + "'");
    if(error.empty()) os << ", graph " << fuzz_reeb_graph::labelled(r.rg);
    failure = os.str();
  }
  // also two fans of two triangles around vertex 6
  Mesh m2;
  std::vector<Vertex> v;
  for(int i = 0; i < 6; ++i) v.push_back(m2.add_vertex(Point(std::cos(i), std::sin(i), 0.1 * i)));
  v.push_back(m2.add_vertex(Point(0, 0, 0)));
  CHECK(m2.add_face(v[6], v[0], v[1]) != Mesh::null_face());
  CHECK(m2.add_face(v[6], v[1], v[2]) != Mesh::null_face());
  CHECK(m2.add_face(v[6], v[3], v[4]) != Mesh::null_face());
  CHECK(m2.add_face(v[6], v[4], v[5]) != Mesh::null_face());
  CHECK(error_of([&] { CGAL::check_reeb_graph_input(m2); }).find("vertex 6 is non-manifold") != std::string::npos);
  const std::string error2 = error_of([&] { compute(m2, std::vector<double>{0, 1, 2, 3, 4, 5, 6}); });
  if(error2.find("vertex 6 ") == std::string::npos)
    failure += std::string(failure.empty() ? "" : "; ") + "second mesh: " + (error2.empty() ? std::string("no error") : "'" + error2 + "'");
  EXPECT_FIXED("non-manifold-fans", failure);
}

TEST_CASE("library: a mesh that CGAL's add_face() left invalid is an error")
{
  // fuzzer finding findings/crash-26e35924...: around vertex 2, two fans (6-4, 7-1) and a
  // disk (8-5-3-0-8). CGAL 5.5's Surface_mesh::add_face() accepts the face that closes the
  // disk, after which the disk is not reachable around vertex 2: is_valid_polygon_mesh() fails.
  Mesh m;
  for(int i = 0; i < 9; ++i) m.add_vertex(Point(std::cos(i), std::sin(i), 0.1 * i));
  const int faces[6][3] = {{2, 5, 3}, {2, 3, 0}, {2, 6, 4}, {2, 8, 5}, {7, 1, 2}, {8, 2, 0}};
  for(const auto& f : faces) m.add_face(Vertex(f[0]), Vertex(f[1]), Vertex(f[2]));
  const bool invalid = !CGAL::is_valid_polygon_mesh(m);
  std::cout << "  add_face() built " << m.number_of_faces() << " faces, " << (invalid ? "an invalid" : "a valid") << " mesh" << std::endl;
  const std::string checked = error_of([&] { CGAL::check_reeb_graph_input(m); });
  const std::string error = isolated([&]() -> std::string {   // a child process: it may crash
    const std::string e = error_of([&] { compute(m, std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8}); });
    return e.empty() ? "(no error)" : e;
  });
  std::cout << "  compute_reeb_graph: " << error << std::endl;
  CHECK_CTX(error != "(no error)" && error.find("crashed") == std::string::npos && error.find("exited") == std::string::npos, error);
  if(invalid) CHECK_CTX(checked.find("vertex 2") != std::string::npos || checked.find("not a valid polygon mesh") != std::string::npos, checked);
}

TEST_CASE("library: a face that is not a triangle is an error")
{
  Mesh m;
  const Vertex a = m.add_vertex(Point(0, 0, 0)), b = m.add_vertex(Point(1, 0, 0)), c = m.add_vertex(Point(1, 1, 0)),
               d = m.add_vertex(Point(0, 1, 0));
  m.add_face(a, b, c, d);
  const std::string error = error_of([&] { compute(m, std::vector<double>{0, 1, 2, 3}); });
  CHECK(error.find("not triangles") != std::string::npos);
  // Read in place, the mesh is checked by the first computation, before the function;
  // copied (through a vertex index map), it is checked by the constructor.
  CGAL::Reeb_graph_builder<Mesh> builder(m);
  const std::vector<double> bad{0, 1, std::numeric_limits<double>::quiet_NaN(), 3};
  Graph rg;
  CHECK_EQUAL(error_of([&] { builder(boost::make_iterator_property_map(bad.cbegin(), get(boost::vertex_index, m)), rg); }), error);
  CHECK_EQUAL(error_of([&] { CGAL::Reeb_graph_builder<Mesh> copied(m, CGAL::parameters::vertex_index_map(get(boost::vertex_index, m))); }),
              error);
}

TEST_CASE("library: NaN or infinite value at one vertex is an error naming the vertex")
{
  const Mesh m = test_meshes::torus(12, 6);
  const std::vector<double> good = test_meshes::height_values(m, dx, dy, dz);
  for(const double bad : {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    for(const std::size_t at : {std::size_t(0), std::size_t(17), std::size_t(m.number_of_vertices() - 1)}) {
      std::vector<double> values = good;
      values[at] = bad;
      const std::string before = value_state(values);
      const std::string error = error_of([&] { compute(m, values); });
      const std::string ctx = "value " + std::to_string(bad) + " at " + std::to_string(at) + ": " + error;
      CHECK_CTX(error.find("not finite at vertex " + std::to_string(at) + " ") != std::string::npos, ctx);
      CHECK_CTX(error.find('\n') == std::string::npos, ctx);
      CHECK(value_state(values) == before);
      // the builder reports it the same way, and stays usable afterwards
      CGAL::Reeb_graph_builder<Mesh> builder(m);
      Graph rg;
      const auto f = boost::make_iterator_property_map(values.cbegin(), get(boost::vertex_index, m));
      CHECK_CTX(error_of([&] { builder(f, rg); }) == error, ctx);
      const auto g = boost::make_iterator_property_map(good.cbegin(), get(boost::vertex_index, m));
      CHECK_EQUAL(error_of([&] { builder(g, rg); }), std::string());
      CHECK_EQUAL(CGAL::number_of_loops(rg), std::size_t(1));
    }
  }
  // two bad vertices: the first one is named
  std::vector<double> values = good;
  values[30] = std::numeric_limits<double>::infinity();
  values[9] = std::numeric_limits<double>::quiet_NaN();
  CHECK(error_of([&] { compute(m, values); }).find("vertex 9 ") != std::string::npos);
}

TEST_CASE("library: huge (1e300) and tiny (1e-300) magnitudes give the reference graph")
{
  std::vector<std::pair<std::string, Mesh> > meshes = {
    {"torus", test_meshes::torus(24, 12)}, {"genus 2", test_meshes::genus_surface(2, 2)},
    {"disk with holes", test_meshes::disk_with_holes(2, 10)}, {"cylinder", test_meshes::open_cylinder(16, 8)}};
  for(auto& [name, m] : meshes) {
    const std::vector<double> h = test_meshes::height_values(m, dx, dy, dz), noise = test_meshes::random_values(m, 7);
    std::vector<double> signed_noise = noise;
    for(double& x : signed_noise) x = 2 * x - 1;
    const std::vector<std::pair<std::string, std::vector<double> > > fields = {
      {"height * 1e300", scaled(h, 1e300)}, {"height * 1e-300", scaled(h, 1e-300)},
      {"noise * 1e300", scaled(signed_noise, 1e300)}, {"noise * 1e-300", scaled(signed_noise, 1e-300)},
      {"noise * 1e-310 (subnormal)", scaled(signed_noise, 1e-310)},
      {"noise * 1e307", scaled(signed_noise, 1e307)}};
    for(const auto& [fname, values] : fields) {
      const Result r = compute(m, values);
      const std::string what = name + ", " + fname;
      CHECK(valid_and_equal_to_reference(m, values, r, what));
      CHECK_CTX(all_finite(r), what);
      // the graph is that of the unscaled field: only the order of the values matters
      const Result unscaled = compute(m, fname.rfind("height", 0) == 0 ? h : signed_noise);
      CHECK_CTX(fuzz_reeb_graph::labelled(r.rg) == fuzz_reeb_graph::labelled(unscaled.rg), what);
    }
  }
}

TEST_CASE("library: values up to +-DBL_MAX give the reference graph with finite points")
{
  // differences of such values overflow: the points on the critical contours must still be
  // computed without infinities or NaN
  std::string failure;
  {
    // minimal: a wheel whose center (value DBL_MAX, index 0) is a saddle; its contour crosses
    // the rim edges from -1e300 to DBL_MAX, where (level - f_lower) / (f_upper - f_lower) is inf / inf
    Mesh m;
    m.add_vertex(Point(0, 0, 0));
    for(int i = 0; i < 4; ++i) m.add_vertex(Point(std::cos(i * 1.5707963267948966), std::sin(i * 1.5707963267948966), 0));
    for(int i = 0; i < 4; ++i) m.add_face(Vertex(0), Vertex(1 + i), Vertex(1 + (i + 1) % 4));
    const double M = (std::numeric_limits<double>::max)();
    const std::vector<double> values = {M, M, -1e300, M, -1e300};
    const Result r = compute(m, values);
    const std::string f = graph_failures(m, values, r);
    if(!f.empty()) failure = "wheel {DBL_MAX, DBL_MAX, -1e300, DBL_MAX, -1e300}: " + f;
  }
  {
    Mesh m = test_meshes::torus(16, 8);
    const double big = (std::numeric_limits<double>::max)();
    std::vector<double> noise = test_meshes::random_values(m, 3);
    for(double& x : noise) x = (2 * x - 1) * big;
    const Result r = compute(m, noise);
    const std::string f = graph_failures(m, noise, r);
    if(!f.empty()) failure += std::string(failure.empty() ? "" : "; ") + "torus, noise * DBL_MAX: " + f;
    // whatever the points, the graph itself is the reference graph
    CHECK(fuzz_reeb_graph::labelled(r.rg) == reference_graph(m, noise));
  }
  EXPECT_FIXED("overflowing-levels", failure);
}

TEST_CASE("library: all-equal values (and +0 / -0, subnormal ties) give the reference graph")
{
  std::vector<std::pair<std::string, Mesh> > meshes = {
    {"torus", test_meshes::torus(12, 6)}, {"sphere", test_meshes::icosphere(2)},
    {"disk", test_meshes::disk(4)}, {"genus 3", test_meshes::genus_surface(3, 1)},
    {"three components", test_meshes::several_components({test_meshes::icosphere(1), test_meshes::torus(9, 5), test_meshes::disk(2)})}};
  for(auto& [name, m] : meshes) {
    const std::size_t n = m.number_of_vertices();
    std::vector<double> zeros(n, 0.), signed_zeros(n, 0.), ones(n, 1e300), few(n), denormal(n);
    for(std::size_t i = 0; i < n; ++i) {
      signed_zeros[i] = (i % 3 == 0) ? -0.0 : 0.0;
      few[i] = double((i * 7) % 3);
      denormal[i] = double((i * 5) % 4) * std::numeric_limits<double>::denorm_min();
    }
    for(const auto& [fname, values] : std::vector<std::pair<std::string, std::vector<double> > >{
            {"all 0", zeros}, {"+0 and -0", signed_zeros}, {"all 1e300", ones}, {"three values", few},
            {"multiples of the smallest subnormal", denormal}}) {
      const Result r = compute(m, values);
      CHECK(valid_and_equal_to_reference(m, values, r, name + ", " + fname));
      CHECK_CTX(all_finite(r), name + ", " + fname);
    }
    // all equal: the order is the vertex index order
    const Result r0 = compute(m, zeros);
    std::vector<double> index(n);
    std::iota(index.begin(), index.end(), 0.);
    const Result ri = compute(m, index);
    CHECK_CTX(fuzz_reeb_graph::labelled(r0.rg) == fuzz_reeb_graph::labelled(ri.rg), name);
  }
}

TEST_CASE("library: the input mesh and the function are not modified")
{
  Mesh m = test_meshes::genus_surface(2, 2);
  m.add_property_map<Vertex, int>("v:user", 7);
  const std::vector<double> values = test_meshes::random_values(m, 11);
  auto fmap = m.add_property_map<Vertex, double>("v:f", 0.).first;
  for(Vertex v : m.vertices()) fmap[v] = values[std::size_t(v)];
  auto arc = m.add_property_map<Vertex, std::size_t>("v:arc", 0).first;
  const std::string mesh_before = mesh_state(m), values_before = value_state(values);
  Graph rg;
  Segmentation seg;
  const auto arc_np = CGAL::parameters::vertex_arc_map(arc);
  const CGAL::Named_function_parameters<Segmentation*, CGAL::Reeb_graph_np::segmentation_t,
                                        std::remove_const_t<decltype(arc_np)> > np(&seg, arc_np);
  CGAL::compute_reeb_graph(m, fmap, rg, np);
  CHECK(mesh_state(m) == mesh_before);
  std::vector<double> after(values.size());
  for(Vertex v : m.vertices()) after[std::size_t(v)] = fmap[v];
  CHECK(value_state(after) == values_before);
  // and the builder, over several functions
  CGAL::Reeb_graph_builder<Mesh> builder(m);
  for(unsigned s = 1; s <= 3; ++s) {
    const std::vector<double> g = test_meshes::random_values(m, s);
    const std::string g_before = value_state(g);
    builder(boost::make_iterator_property_map(g.cbegin(), get(boost::vertex_index, m)), rg);
    CHECK(value_state(g) == g_before);
  }
  CHECK(mesh_state(m) == mesh_before);
}

TEST_CASE("library: a mesh with garbage (removed elements not collected)")
{
  // Surface_mesh keeps removed elements until collect_garbage(). Removed faces only: the graph
  // is that of the collected mesh. Removed vertices: their indices are holes in
  // [0, num_vertices(tm)) (CGAL 5.5's num_vertices() counts them), so the vertex index map is
  // not onto; the expected outcome is a Reeb_graph_error naming the vertex index map.
  Mesh holed = test_meshes::torus(12, 6);
  CGAL::Euler::remove_face(holed.halfedge(Mesh::Face_index(7)), holed);
  CHECK(holed.has_garbage() && holed.number_of_removed_vertices() == 0);
  const std::vector<double> hv = test_meshes::height_values(holed, dx, dy, dz);
  Result rh;
  CHECK_EQUAL(error_of([&] { rh = compute(holed, hv); }), std::string());
  Mesh holed_collected = holed;
  holed_collected.collect_garbage();
  CHECK(fuzz_reeb_graph::labelled(rh.rg) == fuzz_reeb_graph::labelled(compute(holed_collected, hv).rg));

  Mesh m = test_meshes::torus(12, 6);
  std::vector<Mesh::Face_index> star;
  for(auto f : CGAL::faces_around_target(m.halfedge(Vertex(5)), m)) star.push_back(f);
  for(auto f : star) CGAL::Euler::remove_face(m.halfedge(f), m);   // vertex 5 becomes isolated: removed
  CHECK(m.has_garbage() && m.is_removed(Vertex(5)));
  CHECK(CGAL::is_triangle_mesh(m));
  const std::vector<double> values(m.num_vertices(), 1.0);   // sized for all indices, removed ones too
  const std::string failure = isolated([&]() -> std::string {
    const std::string before = mesh_state(m);
    std::string error;
    try { compute(m, values); } catch(const CGAL::Reeb_graph_error& e) { error = e.what(); }
    if(mesh_state(m) != before) return "the mesh was modified";
    if(error.find("vertex index map") == std::string::npos)
      return "compute_reeb_graph: " + (error.empty() ? std::string("no error") : "'" + error + "'");
    return "";
  });
  EXPECT_FIXED_MEMORY("garbage-vertices", failure);
  m.collect_garbage();
  const std::vector<double> collected = test_meshes::height_values(m, dx, dy, dz);
  const Result rc = compute(m, collected);
  CHECK(valid_and_equal_to_reference(m, collected, rc, "after collect_garbage"));
}

TEST_CASE("library: huge coordinates give finite points")
{
  // the barycenters of the critical loops (the inner points of the arc embeddings) must not
  // overflow: coordinates near DBL_MAX are valid input (read_mesh_for_reeb_graph accepts them)
  std::string failure;
  {
    // minimal: a wheel at x = 1e308 whose center is a saddle (values 1, 2, 0, 2, 0)
    Mesh m;
    m.add_vertex(Point(1e308, 0, 0));
    for(int i = 0; i < 4; ++i) m.add_vertex(Point(1e308, std::cos(i * 1.5707963267948966), std::sin(i * 1.5707963267948966)));
    for(int i = 0; i < 4; ++i) m.add_face(Vertex(0), Vertex(1 + i), Vertex(1 + (i + 1) % 4));
    const std::vector<double> values = {1, 2, 0, 2, 0};
    const Result r = compute(m, values);
    const std::string f = graph_failures(m, values, r);
    if(!f.empty()) failure = "wheel at x = 1e308: " + f;
  }
  {
    Mesh m = test_meshes::torus(16, 8);
    for(Vertex v : m.vertices()) {
      const Point& p = m.point(v);
      m.point(v) = Point(p.x() * 1e307, p.y() * 1e307, p.z() * 1e307);
    }
    const std::vector<double> values = test_meshes::random_values(m, 5);
    const Result r = compute(m, values);
    const std::string f = graph_failures(m, values, r);
    if(!f.empty()) failure += std::string(failure.empty() ? "" : "; ") + "torus * 1e307: " + f;
    CHECK(fuzz_reeb_graph::labelled(r.rg) == reference_graph(m, values));
  }
  EXPECT_FIXED("overflowing-barycenter", failure);
  // The traits' constructions themselves, at the largest double (the fuzzer's crash-b50c8c5a:
  // the midpoint of a flat edge with both ends at x = DBL_MAX was infinite, and a loop's mean
  // of it and finite points NaN).
  const double M = (std::numeric_limits<double>::max)();
  const CGAL::Reeb_graph_traits<test_meshes::Kernel> traits;
  const auto at_level = traits.construct_point_at_level_object();
  CHECK(at_level(Point(M, 0, 0), 0, Point(M, 1, 0), 0, 0) == Point(M, 0.5, 0));   // flat edge
  for(double level : {0.1, 0.5, 0.9}) {
    const Point p = at_level(Point(M, 0, -M), 0, Point(M, 1, M), 1, level);
    CHECK(fuzz_reeb_graph::finite(p) && p.x() == M);
  }
  const auto barycenter = traits.construct_barycenter_object();
  const std::vector<Point> far_apart = {Point(M, -M, 0), Point(-M, M, 0), Point(M, -M, 0), Point(-M, M, 1)};
  CHECK(fuzz_reeb_graph::finite(barycenter(far_apart)));
}

// =============================================================================================
// The reeb_graph tool on bad files
// =============================================================================================

namespace {

std::string cli_path()
{
  if(const char* e = std::getenv("REEB_GRAPH_CLI")) return e;
#ifdef REEB_GRAPH_CLI
  return REEB_GRAPH_CLI;
#else
  // the build tree: <build>/test/Reeb_graph/test_reliability -> <build>/examples/Reeb_graph/reeb_graph
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if(ec) return "";
  const fs::path p = self.parent_path().parent_path().parent_path() / "examples" / "Reeb_graph" / "reeb_graph";
  return fs::exists(p, ec) ? p.string() : "";
#endif
}

bool cli_available()
{
  if(cli_path().empty() || !fs::exists(cli_path())) {
    std::cout << "  skip: the reeb_graph tool was not found (build it, or set REEB_GRAPH_CLI)" << std::endl;
    return false;
  }
  return true;
}

std::string shell_quote(const std::string& s)
{
  std::string q = "'";
  for(char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Cli_run { int status = -1; std::string out, err; };

Cli_run run_cli(const std::vector<std::string>& args)
{
  const std::string out = (tmp_dir() / "cli.stdout").string(), err = (tmp_dir() / "cli.stderr").string();
  std::string command = shell_quote(cli_path());
  for(const std::string& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote(out) + " 2>" + shell_quote(err) + " </dev/null";
  const int rc = std::system(command.c_str());
  Cli_run r;
  r.status = (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : -1;
  r.out = read_bytes(out);
  r.err = read_bytes(err);
  return r;
}

std::size_t lines(const std::string& s)
{
  return std::size_t(std::count(s.begin(), s.end(), '\n')) + (!s.empty() && s.back() != '\n' ? 1 : 0);
}

const char* const tetrahedron_off = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

// One bad invocation: exit status 2, exactly one line on stderr ("reeb_graph: error: ..."),
// nothing on stdout, no --json file (nor its temporary), no --out directory, inputs unchanged.
void expect_rejected(const std::string& what, const std::vector<std::string>& args, const std::vector<std::string>& inputs,
                     const std::string& expected_text = "")
{
  const std::string json = (tmp_dir() / "out.json").string(), out_dir = (tmp_dir() / "out_dir").string();
  std::error_code ec;
  fs::remove(json, ec);
  fs::remove(json + ".tmp", ec);
  fs::remove_all(out_dir, ec);
  std::vector<std::string> states;
  for(const std::string& p : inputs) states.push_back(file_state(p));
  std::vector<std::string> full = args;
  for(const std::string& extra : {std::string("--json"), json, std::string("--out"), out_dir}) full.push_back(extra);
  const Cli_run r = run_cli(full);
  const std::string ctx = what + ": status " + std::to_string(r.status) + ", stderr '" + r.err + "'";
  CHECK_CTX(r.status == 2, ctx);
  CHECK_CTX(lines(r.err) == 1, ctx);
  CHECK_CTX(r.err.rfind("reeb_graph: error: ", 0) == 0, ctx);
  CHECK_CTX(r.out.empty(), ctx + ", stdout '" + r.out + "'");
  if(!expected_text.empty()) CHECK_CTX(r.err.find(expected_text) != std::string::npos, ctx + " (expected '" + expected_text + "')");
  CHECK_CTX(!fs::exists(json, ec) && !fs::exists(json + ".tmp", ec), ctx + ": a --json file was left");
  CHECK_CTX(!fs::exists(out_dir, ec), ctx + ": the --out directory was created");
  for(std::size_t i = 0; i < inputs.size(); ++i) CHECK_CTX(file_state(inputs[i]) == states[i], ctx + ": input modified: " + inputs[i]);
}

} // namespace

TEST_CASE("cli: bad mesh files exit with status 2, one line on stderr, no output, input unchanged")
{
  if(!cli_available()) return;
  fs::create_directories(tmp_dir() / "a_directory.off");
  const std::vector<std::tuple<std::string, std::string, std::string> > bad = {
    {"empty.off", "", "the file is empty"},
    {"blank.off", "  \n\n", "only white space"},
    {"comments.off", "# nothing\n", "no OFF header"},
    {"garbage.off", "hello world\n", "not an OFF file"},
    {"binary_garbage.ply", std::string("\x00\xff\x13\x37\nply\n", 9), "PLY"},
    {"truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "truncated file"},
    {"nan.off", "OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "non-finite coordinate"},
    {"overflow.off", "OFF\n3 1 0\n1e999 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "non-finite coordinate"},
    {"index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "out of range"},
    {"huge_count.off", "OFF\n2000000000 1 0\n0 0 0\n", "truncated file"},
    {"huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n", "4000000000"},
    {"repeated_only.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 1 2 2\n", "no usable face left"},
    {"index0.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "OBJ indices start at 1"},
    {"int_x.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty int x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "float or double"},
    {"mesh.stl", tetrahedron_off, "unsupported file extension"},
    {"two\nlines.off", "hello\nworld\n", "not an OFF file"}};
  for(const auto& [name, bytes, text] : bad) {
    const std::string path = write_file(name, bytes);
    expect_rejected(name, {path}, {path}, text);
  }
  expect_rejected("missing file", {(tmp_dir() / "does_not_exist.off").string()}, {}, "no such file");
  CHECK(!fs::exists(tmp_dir() / "does_not_exist.off"));
  expect_rejected("directory", {(tmp_dir() / "a_directory.off").string()}, {}, "not a regular file");
}

TEST_CASE("cli: bad scalars, options and output paths exit with status 2 and one line")
{
  if(!cli_available()) return;
  const std::string mesh = write_file("tetrahedron.off", tetrahedron_off);
  const std::vector<std::tuple<std::string, std::string, std::string> > bad = {
    {"nan.txt", "0\nnan\n1\n2\n", "NaN value"}, {"inf.txt", "0\n1\ninf\n2\n", "infinite value"},
    {"short.txt", "0\n1\n", "scalars file has 2 values, the mesh has 4 vertices"},
    {"word.txt", "0\nabc\n1\n2\n", "is not a number"}, {"two.txt", "0 1\n1\n2\n3\n", "expected one number"}};
  for(const auto& [name, bytes, text] : bad) {
    const std::string scalars = write_file(name, bytes);
    expect_rejected("scalars " + name, {mesh, "--scalars", scalars}, {mesh, scalars}, text);
  }
  expect_rejected("missing scalars", {mesh, "--scalars", (tmp_dir() / "none.txt").string()}, {mesh}, "no such file");
  expect_rejected("unknown option", {mesh, "--frobnicate"}, {mesh}, "unknown option");
  expect_rejected("option without value", {mesh, "--persistence"}, {mesh});
  expect_rejected("bad persistence", {mesh, "--persistence", "-3"}, {mesh}, "--persistence");
  expect_rejected("bad function", {mesh, "--function", "nonsense"}, {mesh});
  // a --json path that cannot be written: the graph is computed, the error is one line, and
  // nothing is left behind
  const std::string unwritable = (tmp_dir() / "no_such_dir" / "g.json").string();
  const Cli_run r = run_cli({mesh, "--json", unwritable});
  CHECK_EQUAL(r.status, 2);
  CHECK_EQUAL(lines(r.err), std::size_t(1));
  CHECK(!fs::exists(unwritable) && !fs::exists(unwritable + ".tmp"));
}

TEST_CASE("cli: a repaired mesh prints its warnings, then the error is one line")
{
  if(!cli_available()) return;
  // two triangles sharing a vertex: read with one warning (a vertex copy); the scalars file is bad
  const std::string mesh = write_file("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  const std::string scalars = write_file("bowtie_nan.txt", "0\n1\nnan\n3\n4\n");
  const std::string json = (tmp_dir() / "bowtie.json").string();
  const std::string before = file_state(mesh);
  const Cli_run r = run_cli({mesh, "--scalars", scalars, "--json", json});
  CHECK_EQUAL(r.status, 2);
  std::istringstream in(r.err);
  std::string line;
  std::size_t warnings = 0, errors = 0;
  while(std::getline(in, line)) {
    if(line.rfind("reeb_graph: warning: ", 0) == 0) ++warnings;
    else if(line.rfind("reeb_graph: error: ", 0) == 0) ++errors;
    else CHECK_CTX(false, "unexpected stderr line '" + line + "'");
  }
  CHECK_EQUAL(warnings, std::size_t(1));
  CHECK_EQUAL(errors, std::size_t(1));
  CHECK(r.err.rfind("reeb_graph: error: ") > r.err.rfind("reeb_graph: warning: "));
  CHECK(!fs::exists(json) && !fs::exists(json + ".tmp"));
  CHECK(file_state(mesh) == before);
}

TEST_CASE("cli: a good file gives status 0 and the JSON file, input unchanged")
{
  if(!cli_available()) return;
  const std::string mesh = write_file("good_tetrahedron.off", tetrahedron_off);
  const std::string json = (tmp_dir() / "good.json").string();
  const std::string before = file_state(mesh);
  const Cli_run r = run_cli({mesh, "--json", json});
  CHECK_EQUAL(r.status, 0);
  CHECK(r.err.empty());
  CHECK(fs::exists(json) && !fs::exists(json + ".tmp"));
  CHECK(read_bytes(json).find("\"nodes\"") != std::string::npos);
  CHECK(file_state(mesh) == before);
  // the same output again, bit for bit
  const std::string first = read_bytes(json);
  CHECK_EQUAL(run_cli({mesh, "--json", json}).status, 0);
  CHECK(read_bytes(json) == first);
}

// =============================================================================================
// The shared defective meshes
// =============================================================================================

namespace {

bool shared_available()
{
  if(test_harness::shared_mesh_dir().empty()) {
    std::cout << "  skip: no shared mesh directory (set REEB_GRAPH_SHARED_MESHES)" << std::endl;
    return false;
  }
  return true;
}

std::vector<std::pair<std::string, std::size_t> > shared_manifest()
{
  std::vector<std::pair<std::string, std::size_t> > files;
  std::ifstream in(test_harness::shared_mesh_dir() + "/MANIFEST.tsv");
  std::string line;
  std::getline(in, line);
  while(std::getline(in, line)) {
    std::istringstream ss(line);
    std::string file, v;
    if(std::getline(ss, file, '\t') && std::getline(ss, v, '\t')) files.emplace_back(file, std::size_t(std::stoul(v)));
  }
  return files;
}

struct Expected_repair
{
  const char* file;
  std::size_t vertices, faces, repeated, duplicates, zero_area, unused, copies;
  bool reoriented, orientable;
  long chi;   // Euler characteristic of the repaired mesh
  std::size_t boundary_loops;
};

} // namespace

TEST_CASE("shared defective meshes: documented repair, valid graph equal to the reference")
{
  if(!shared_available()) return;
  // the outcomes of doc/Reeb_graph/input_outcomes.md
  const Expected_repair expected[] = {
    {"cow.off", 2904, 5804, 0, 0, 0, 0, 1, false, true, 2, 0},
    {"kleine.off", 271, 520, 0, 0, 0, 0, 16, false, true, -1, 3},
    {"office_chair.off", 3880, 6869, 16, 8, 20, 0, 404, false, true, 97, 89},
    {"spot_bad.off", 3050, 6096, 0, 0, 240, 0, 0, true, true, 2, 0},
    {"degtri_four.off", 5, 4, 0, 0, 1, 0, 0, false, true, 1, 1},
    {"moebius_big.off", 323, 480, 0, 0, 0, 0, 3, true, false, 1, 1}};
  for(const Expected_repair& x : expected) {
    const std::string path = test_harness::shared_mesh_dir() + "/" + x.file;
    if(!fs::exists(path)) { std::cout << "  skip: " << x.file << " is absent" << std::endl; continue; }
    Mesh m;
    CGAL::Mesh_input_report report;
    const std::string error = error_of([&] { report = CGAL::read_mesh_for_reeb_graph(path, m); });
    CHECK_CTX(error.empty(), std::string(x.file) + ": " + error);
    if(!error.empty()) continue;
    const CGAL::Mesh_topology t = CGAL::compute_mesh_topology(m);
    std::cout << "  " << x.file << ": " << m.number_of_vertices() << " vertices, " << m.number_of_faces()
              << " faces, chi " << t.euler_characteristic << ", " << t.boundary_loops << " boundary loops, "
              << t.components << " components";
    CHECK_CTX(m.number_of_vertices() == x.vertices, x.file);
    CHECK_CTX(m.number_of_faces() == x.faces, x.file);
    CHECK_CTX(report.faces_with_repeated_vertex == x.repeated, x.file);
    CHECK_CTX(report.duplicate_faces == x.duplicates, x.file);
    CHECK_CTX(report.zero_area_faces == x.zero_area, x.file);
    CHECK_CTX(report.unused_vertices == x.unused, x.file);
    CHECK_CTX(report.split_non_manifold_vertices == x.copies, x.file);
    CHECK_CTX(report.reoriented == x.reoriented, x.file);
    CHECK_CTX(report.orientable == x.orientable, x.file);
    CHECK_CTX(t.euler_characteristic == x.chi, x.file);
    CHECK_CTX(t.boundary_loops == x.boundary_loops, x.file);
    CHECK_CTX(error_of([&] { CGAL::check_reeb_graph_input(m); }).empty(), x.file);
    const std::vector<std::pair<std::string, std::vector<double> > > fields = {
      {"height", test_meshes::height_values(m, dx, dy, dz)}, {"random 1", test_meshes::random_values(m, 1)},
      {"random 2", test_meshes::random_values(m, 2)}};
    for(const auto& [fname, values] : fields) {
      Result r;
      const std::string e = error_of([&] { r = compute(m, values); });
      CHECK_CTX(e.empty(), std::string(x.file) + ", " + fname + ": " + e);
      if(!e.empty()) continue;
      CHECK(valid_and_equal_to_reference(m, values, r, std::string(x.file) + ", " + fname));
      // loops of the graph <= first Betti number of the surface; = genus for a closed orientable one
      const long betti = 2 * long(t.components) - t.euler_characteristic;   // >= first Betti number
      CHECK_CTX(long(CGAL::number_of_loops(r.rg)) <= std::max(0L, betti), std::string(x.file) + ", " + fname);
      if(fname == "height")
        std::cout << "; height: " << num_vertices(r.rg) << " nodes, " << num_edges(r.rg) << " arcs, "
                  << CGAL::number_of_loops(r.rg) << " loops";
    }
    std::cout << std::endl;
  }
}

// =============================================================================================
// Determinism
// =============================================================================================

namespace {

bool quick() { const char* q = std::getenv("REEB_GRAPH_QUICK"); return q && std::string(q) == "1"; }

// Ranks in the (value, index) order: the same order, without ties, so that it survives a
// renumbering of the vertices.
std::vector<double> tie_free(const std::vector<double>& f, bool& had_ties)
{
  std::vector<std::size_t> order(f.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fuzz_reeb_graph::less_in_order(f, a, b); });
  had_ties = false;
  for(std::size_t i = 1; i < order.size(); ++i) if(f[order[i]] == f[order[i - 1]]) had_ties = true;
  std::vector<double> r(f.size());
  for(std::size_t i = 0; i < order.size(); ++i) r[order[i]] = double(i);
  return r;
}

// The labelled graph with node types, renamed through new_of_old.
struct Typed_graph
{
  std::map<std::size_t, std::pair<int, int> > nodes;   // vertex -> (type, multiplicity)
  std::multiset<std::pair<std::size_t, std::size_t> > arcs;
  bool operator==(const Typed_graph& o) const { return nodes == o.nodes && arcs == o.arcs; }
};

Typed_graph typed(const Graph& rg, const std::vector<std::size_t>* rename = nullptr)
{
  Typed_graph g;
  auto id = [&](std::size_t v) { return rename ? (*rename)[v] : v; };
  for(auto v : CGAL::make_range(vertices(rg))) g.nodes[id(rg[v].vertex_index)] = {int(rg[v].type), rg[v].multiplicity};
  for(auto e : CGAL::make_range(edges(rg))) g.arcs.insert({id(rg[source(e, rg)].vertex_index), id(rg[target(e, rg)].vertex_index)});
  return g;
}

// A smooth random field: the sum of three plane waves of random directions, phases and
// frequencies (one to three periods across the bounding box), plus a random linear part.
// Deterministic for a seed on every platform (raw mt19937 outputs only). Unlike white noise,
// whose critical contours cross O(n^2) edges (armadillo: 5.7M crossings, about a minute per
// run), it has few critical points, so that it runs on meshes of 50k vertices in a test.
std::vector<double> smooth_random_values(const Mesh& m, unsigned seed)
{
  std::mt19937 rng(seed);
  auto uniform = [&rng] { return double(rng() >> 5) / 134217728.0; };   // [0, 1), 27 bits
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(Vertex v : m.vertices())
    for(int c = 0; c < 3; ++c) { lo[c] = std::min(lo[c], m.point(v)[c]); hi[c] = std::max(hi[c], m.point(v)[c]); }
  double size = 0;
  for(int c = 0; c < 3; ++c) size = std::max(size, hi[c] - lo[c]);
  if(size == 0) size = 1;
  struct Wave { double d[3], frequency, phase, amplitude; };
  std::vector<Wave> waves(3);
  for(Wave& w : waves) {
    double n = 0;
    do {
      for(double& x : w.d) x = 2 * uniform() - 1;
      n = std::sqrt(w.d[0] * w.d[0] + w.d[1] * w.d[1] + w.d[2] * w.d[2]);
    } while(n < 0.1 || n > 1);
    for(double& x : w.d) x /= n;
    w.frequency = 2 * 3.14159265358979323846 * (1 + 2 * uniform()) / size;
    w.phase = 2 * 3.14159265358979323846 * uniform();
    w.amplitude = 0.5 + uniform();
  }
  const double linear[3] = {uniform() - 0.5, uniform() - 0.5, uniform() - 0.5};
  std::vector<double> f(m.num_vertices(), 0.);
  for(Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    double x = (linear[0] * p.x() + linear[1] * p.y() + linear[2] * p.z()) / size;
    for(const Wave& w : waves)
      x += w.amplitude * std::sin(w.frequency * (w.d[0] * p.x() + w.d[1] * p.y() + w.d[2] * p.z()) + w.phase);
    f[std::size_t(v)] = x;
  }
  return f;
}

struct Determinism_stats { std::size_t meshes = 0, fields = 0, runs = 0, renumbered = 0, threaded = 0, ties = 0; double seconds = 0; };

// Repeated runs (bit for bit), a renumbered copy (as a typed labelled multigraph), and with
// TBB the parallel version at 1 and 2 threads (bit for bit).
void check_determinism(const Mesh& m, const std::vector<double>& values, const std::string& what, Determinism_stats& st)
{
  const auto t0 = std::chrono::steady_clock::now();
  const Result a = compute(m, values), b = compute(m, values);
  const std::string ca = a.canonical();
  CHECK_CTX(ca == b.canonical(), what + ": two runs differ");
  st.runs += 2;
  CHECK_CTX(invariants_hold(m, values, a, what), what);

  std::vector<std::size_t> new_of_old;
  const Mesh renumbered = test_meshes::renumber_vertices(m, 1234567u, new_of_old);
  bool had_ties = false;
  const std::vector<double> base = tie_free(values, had_ties);
  st.ties += had_ties;
  const std::vector<double>& used = had_ties ? base : values;
  std::vector<double> moved(used.size());
  for(std::size_t i = 0; i < used.size(); ++i) moved[new_of_old[i]] = used[i];
  const Result rn = compute(renumbered, moved);
  const Result& original = had_ties ? compute(m, used) : a;
  CHECK_CTX(typed(original.rg, &new_of_old) == typed(rn.rg), what + ": the renumbered mesh gives another graph");
  ++st.renumbered;
  // node values and points follow the vertices
  std::map<std::size_t, std::pair<double, Point> > at_new;
  for(auto v : CGAL::make_range(vertices(rn.rg))) at_new[rn.rg[v].vertex_index] = {rn.rg[v].value, rn.rg[v].point};
  bool same_values = true;
  for(auto v : CGAL::make_range(vertices(original.rg))) {
    const auto it = at_new.find(new_of_old[original.rg[v].vertex_index]);
    if(it == at_new.end() || it->second.first != original.rg[v].value || it->second.second != original.rg[v].point) same_values = false;
  }
  CHECK_CTX(same_values, what + ": node values or points differ after renumbering");

#ifdef CGAL_LINKED_WITH_TBB
  typedef std::remove_const_t<decltype(boost::make_iterator_property_map(values.cbegin(), get(boost::vertex_index, m)))> F;
  typedef std::remove_const_t<decltype(CGAL::parameters::vertex_arc_map(boost::make_iterator_property_map(
      std::declval<std::vector<std::size_t>&>().begin(), get(boost::vertex_index, m))))> Arc_np;
  typedef CGAL::Named_function_parameters<Segmentation*, CGAL::Reeb_graph_np::segmentation_t, Arc_np> NP;
  if constexpr(Takes_concurrency_tag<CGAL::Parallel_tag, Mesh, F, Graph, NP>::value) {
    for(int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
      const Result p = compute<CGAL::Parallel_tag>(m, values);
      CHECK_CTX(p.canonical() == ca, what + ": Parallel_tag with " + std::to_string(threads) + " threads differs");
      ++st.threaded;
    }
  }
#endif
  st.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++st.fields;
}

} // namespace

TEST_CASE("determinism: generated meshes, repeated runs, renumbering, threads")
{
  Determinism_stats st;
  std::vector<std::pair<std::string, Mesh> > meshes = {
    {"torus", test_meshes::torus(32, 16)}, {"genus 3", test_meshes::genus_surface(3, 2)},
    {"disk with holes", test_meshes::disk_with_holes(3, 12)}, {"cylinder", test_meshes::open_cylinder(24, 10)},
    {"three components", test_meshes::several_components({test_meshes::icosphere(2), test_meshes::torus(12, 6), test_meshes::disk(4)})}};
  for(auto& [name, m] : meshes) {
    ++st.meshes;
    std::vector<double> few(m.number_of_vertices());
    for(std::size_t i = 0; i < few.size(); ++i) few[i] = double((i * 13) % 5);
    check_determinism(m, test_meshes::height_values(m, dx, dy, dz), name + ", height", st);
    check_determinism(m, test_meshes::random_values(m, 1), name + ", random 1", st);
    check_determinism(m, few, name + ", five values (ties)", st);
  }
  std::cout << "  " << st.meshes << " meshes, " << st.fields << " fields, " << st.runs << " repeated runs, "
            << st.renumbered << " renumbered, " << st.threaded << " threaded runs, " << st.ties << " fields with ties, "
            << st.seconds << " s" << std::endl;
#ifndef CGAL_LINKED_WITH_TBB
  std::cout << "  (no TBB: the thread-count comparison is skipped)" << std::endl;
#endif
}

TEST_CASE("determinism: shared meshes up to 50k vertices, height and 2 smooth random fields")
{
  if(!shared_available()) return;
  const std::size_t limit = quick() ? 12000 : 50000;
  const unsigned random_fields = quick() ? 1 : 2;
  const std::size_t white_noise_limit = quick() ? 1000 : 5000;   // white noise too, on the small meshes
  Determinism_stats st;
  for(const auto& [file, file_vertices] : shared_manifest()) {
    if(file_vertices > limit) continue;
    const std::string path = test_harness::shared_mesh_dir() + "/" + file;
    if(!fs::exists(path)) { std::cout << "  skip: " << file << " is absent" << std::endl; continue; }
    Mesh m;
    const std::string error = error_of([&] { CGAL::read_mesh_for_reeb_graph(path, m); });
    CHECK_CTX(error.empty(), file + ": " + error);
    if(!error.empty()) continue;
    ++st.meshes;
    const double before = st.seconds;
    check_determinism(m, test_meshes::height_values(m, dx, dy, dz), file + ", height", st);
    for(unsigned s = 1; s <= random_fields; ++s)
      check_determinism(m, smooth_random_values(m, s), file + ", smooth random " + std::to_string(s), st);
    if(m.number_of_vertices() <= white_noise_limit)
      check_determinism(m, test_meshes::random_values(m, 1), file + ", white noise", st);
    std::cout << "  " << file << ": " << m.number_of_vertices() << " vertices, " << (st.seconds - before) << " s" << std::endl;
  }
  std::cout << "  " << st.meshes << " meshes, " << st.fields << " fields, " << st.runs << " repeated runs, "
            << st.renumbered << " renumbered, " << st.threaded << " threaded runs, " << st.ties << " fields with ties, "
            << st.seconds << " s" << (quick() ? " (REEB_GRAPH_QUICK: meshes <= 12k vertices, 1 smooth random field, white noise <= 1k vertices)" : "") << std::endl;
}

// =============================================================================================
// Fuzzer findings and seed corpus, replayed through the fuzzer's checks
// =============================================================================================

namespace {

// A fuzzer input: byte 0 picks the format ('J' OBJ, 'P' PLY, else OFF), then the file, then
// optionally "@@" and the scalar spec (see fuzz/fuzz_reeb_graph.cpp).
struct Fuzz_case { const char* name; std::string input; const char* bug; bool memory; };
#define LIT(s) std::string(s, sizeof(s) - 1)   // a string literal with its NUL bytes

// Replays a fuzzer input in a child process: "" when no finding.
std::string replay(const std::string& input)
{
  return isolated([&input]() -> std::string {
    try {
      fuzz_reeb_graph::run(reinterpret_cast<const uint8_t*>(input.data()), input.size());
    } catch(const std::exception& e) {
      return e.what();
    }
    return "";
  });
}

} // namespace

// CGAL 5.5's OFF reader overflows on colors it cannot read (off-color-overflow, see
// doc/Reeb_graph/input_outcomes.md): the scan refuses those lines with their number, and
// every well-formed color variant is still read. Each read runs in a child process, so that an
// AddressSanitizer report (scripts/sanitize.sh) fails the case instead of the whole program.
TEST_CASE("files: color OFF (COFF, CNOFF, CN4OFF, face colors) read or refused with the line")
{
  const std::string tri = "3 1 0\n";
  const std::vector<std::pair<std::string, std::string> > good = {
    {"COFF integer rgb", "COFF\n" + tri + "0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"},
    {"COFF fractional rgba", "COFF\n" + tri + "0 0 0 1 0 0 0.5\n1 0 0 0 0.5 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n"},
    {"COFF color map index", "COFF\n" + tri + "0 0 0 7\n1 0 0 200\n0 1 0 0\n3 0 1 2\n"},
    {"COFF without colors", "COFF\n" + tri + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
    {"COFF colors after uncolored lines", "COFF\n" + tri + "0 0 0\n1 0 0 1 2 3\n0 1 0 4\n3 0 1 2\n"},
    {"COFF face color", "COFF\n" + tri + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0 0 255\n"},
    {"CNOFF", "CNOFF\n" + tri + "0 0 0 0 0 1 9\n1 0 0 0 0 1 9\n0 1 0 0 0 1 9\n3 0 1 2 0.5 0.5 0.5\n"},
    {"CN4OFF", "CN4OFF\n" + tri + "0 0 0 1 0 0 1 1 5\n1 0 0 1 0 0 1 1 5\n0 1 0 1 0 0 1 1 5\n3 0 1 2\n"},
  };
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string> > > bad = {
    {"CNOFF short line (the original reproducer)", "CNOFF\n" + tri + "0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", {"line 3", "vertex 0", "normal"}},
    {"C4OFF (CGAL refuses the keyword)", "C4OFF\n" + tri + "0 0 0 1 1 2 3\n1 0 0 1 1 2 3\n0 1 0 2 1 2 3\n3 0 1 2\n", {"line 1", "'C4OFF'", "not supported"}},
    {"CN4OFF short line", "CN4OFF\n" + tri + "0 0 0 1 0 0\n1 0 0 1 0 0\n0 1 0 1 0 0\n3 0 1 2\n", {"line 3", "vertex 0"}},
    {"NOFF short line", "NOFF\n" + tri + "0 0 0 0 0 1\n1 0 0 0 0\n0 1 0 0 0 1\n3 0 1 2\n", {"line 4", "vertex 1", "normal"}},
    {"COFF 2 color values", "COFF\n" + tri + "0 0 0 1 2\n1 0 0 1 2\n0 1 0 1 2\n3 0 1 2\n", {"line 3", "vertex 0", "2 color values"}},
    {"COFF 5 color values", "COFF\n" + tri + "0 0 0\n1 0 0\n0 1 0 1 2 3 4 5\n3 0 1 2\n", {"line 5", "vertex 2", "5 color values"}},
    {"COFF uncolored after colored", "COFF\n" + tri + "0 0 0 1 2 3\n1 0 0\n0 1 0 1 2 3\n3 0 1 2\n", {"line 4", "vertex 1", "no color"}},
    {"COFF negative color index", "COFF\n" + tri + "0 0 0 -1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", {"line 3", "'-1'", "out of range"}},
    {"COFF huge color index", "COFF\n" + tri + "0 0 0 1e300\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", {"line 3", "out of range"}},
    {"COFF integer color 256", "COFF\n" + tri + "0 0 0 0 256 0\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n", {"line 3", "'256'", "[0, 255]"}},
    {"COFF fractional color 1.5", "COFF\n" + tri + "0 0 0 0 1.5 0\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n", {"line 3", "'1.5'", "[0, 1]"}},
    {"COFF color not a number", "COFF\n" + tri + "0 0 0 1 red 3\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n", {"line 3", "'red'", "not a finite number"}},
    {"COFF NaN color", "COFF\n" + tri + "0 0 0 nan\n1 0 0 1\n0 1 0 1\n3 0 1 2\n", {"line 3", "'nan'"}},
    {"COFF face with 2 color values", "COFF\n" + tri + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 1 2\n", {"line 6", "face 0", "2 color values"}},
    {"COFF uncolored face after colored", "COFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2 4\n3 0 2 3\n", {"line 8", "face 1", "no color"}},
    {"COFF negative face color index", "COFF\n" + tri + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 -3\n", {"line 6", "face 0", "'-3'"}},
  };
  for(const auto& [name, text] : good) {
    const std::string path = write_file("color.off", text);
    const std::string failure = isolated([&]() -> std::string {
      Mesh m;
      const std::string error = error_of([&] { CGAL::read_mesh_for_reeb_graph(path, m); });
      if(!error.empty()) return "refused: " + error;
      return m.number_of_vertices() == 3 && m.number_of_faces() == 1 ? "" : "wrong mesh";
    });
    CHECK_CTX(failure.empty(), name + ": " + failure);
  }
  for(const auto& [name, text, words] : bad) {
    const std::string path = write_file("color.off", text);
    const std::string error = isolated([&]() -> std::string {
      Mesh m;
      const std::string e = error_of([&] { CGAL::read_mesh_for_reeb_graph(path, m); });
      return e.empty() ? "(accepted)" : e;
    });
    for(const std::string& w : words) CHECK_CTX(error.find(w) != std::string::npos, name + ": '" + error + "' lacks '" + w + "'");
    CHECK_CTX(error.find("crashed") == std::string::npos && error.find("exited") == std::string::npos, name + ": " + error);
  }
}

// Fuzzer finding findings/crash-845d8bd7...: CGAL 5.5's OFF header reader computes 2 * edges in
// int (signed overflow, UBSan). The edge count is not used: up to 1073741823 it is read.
TEST_CASE("files: an OFF edge count that overflows CGAL's header reader is refused")
{
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  for(const auto& [edges, ok] : std::vector<std::pair<std::string, bool> >{
        {"0", true}, {"3", true}, {"1073741823", true}, {"1073741824", false}, {"2147483647", false}}) {
    const std::string path = write_file("edges.off", "OFF\n3 1 " + edges + "\n" + body);
    const std::string error = isolated([&]() -> std::string {
      Mesh m;
      const std::string e = error_of([&] { CGAL::read_mesh_for_reeb_graph(path, m); });
      return e.empty() ? (m.number_of_faces() == 1 ? "" : "wrong mesh") : e;
    });
    if(ok) CHECK_CTX(error.empty(), edges + ": " + error);
    else CHECK_CTX(error.find("line 2: the edge count " + edges + " is too large") != std::string::npos, edges + ": " + error);
  }
}

TEST_CASE("fuzz: regression cases found by the fuzzer")
{
  const std::vector<Fuzz_case> cases = {
    {"tetrahedron, NaN at vertex 1 (seed)",
     LIT("OOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n@@\x00\x02\xff\x03\x04"), "", false},
    // found by the fuzzer (findings/crash-35f013f4e2118f04ab70849ded79cceb1d61b03a): CGAL 5.5's
    // File_scanner_OFF::scan_texture() reads the texture coordinates at an uninitialized
    // index when the keyword has ST but no C (SEGV under ASan), even for well-formed files;
    // fixed: the scan refuses ST...OFF
    {"STOFF without texture coordinates (fuzzer finding)",
     LIT("OSTOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n"), "", false},
    {"STOFF with texture coordinates", LIT("OSTOFF\n3 1 0\n0 0 0 0.5 0.5\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"), "", false},
    {"STNOFF", LIT("OSTNOFF\n3 1 0\n0 0 0 0 0 1 0.5 0.5\n1 0 0 0 0 1 0.5 0.5\n0 1 0 0 0 1 0.5 0.5\n3 0 1 2\n"), "", false},
    {"ST4OFF", LIT("OST4OFF\n3 1 0\n0 0 0 1 0.5 0.5 1\n1 0 0 1 0.5 0.5 1\n0 1 0 1 0.5 0.5 1\n3 0 1 2\n"), "", false},
    // scan_color() computes the color count as (values - coordinates - normals - texture) in
    // size_t and reads 3 colors: heap-buffer-overflow when a vertex line is short
    {"CNOFF with one value after the coordinates",
     LIT("OCNOFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n"), "", false},
    {"well-formed COFF and CNOFF are read", LIT("OCOFF\n3 1 0\n0 0 0 1 0 0\n1 0 0 0 1 0\n0 1 0 0 0 1\n3 0 1 2\n"), "", false},
    {"well-formed CNOFF", LIT("OCNOFF\n3 1 0\n0 0 0 0 0 1 1 0 0\n1 0 0 0 0 1 1 0 0\n0 1 0 0 0 1 1 0 0\n3 0 1 2\n"), "", false},
    {"wheel with values DBL_MAX, DBL_MAX, -1e300, DBL_MAX, -1e300: NaN contour points",
     LIT("OOFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 2 3\n3 0 3 4\n3 0 4 1\n@@\x00\xf8\xf8\xfb\xf8\xfb"),
     "overflowing-levels", false},
    {"wheel at x = 1e308 with a saddle at its center: infinite barycenter",
     LIT("OOFF\n5 4 0\n1e308 0 0\n1e308 1 0\n1e308 0 1\n1e308 -1 0\n1e308 0 -1\n3 0 1 2\n3 0 2 3\n3 0 3 4\n3 0 4 1\n@@\x00\x01\x02\x00\x02\x00"),
     "overflowing-barycenter", false},
    {"bowtie built directly (two fans at vertex 0): no error",
     LIT("DOFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n"), "non-manifold-fans", false},
    {"bowtie through the reader (the vertex is split): valid",
     LIT("OOFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n"), "", false},
  };
  for(const Fuzz_case& c : cases) {
    const std::string failure = replay(c.input);
    if(*c.bug) expect_fixed(c.bug, failure.empty() ? "" : std::string(c.name) + ": " + failure, __FILE__, __LINE__, c.memory);
    else CHECK_CTX(failure.empty(), std::string(c.name) + ": " + failure);
  }
}

TEST_CASE("fuzz: the seed corpus and the saved findings replay without finding")
{
#ifdef REEB_GRAPH_SOURCE_DIR
  const fs::path fuzz_dir = fs::path(REEB_GRAPH_SOURCE_DIR) / "test" / "Reeb_graph" / "fuzz";
  if(!fs::is_directory(fuzz_dir / "corpus")) { std::cout << "  skip: no seed corpus in " << fuzz_dir << std::endl; return; }
  std::size_t seeds = 0, findings = 0;
  for(const char* sub : {"corpus", "findings"}) {
    std::vector<fs::path> files;
    if(fs::is_directory(fuzz_dir / sub))
      for(const auto& e : fs::directory_iterator(fuzz_dir / sub)) if(e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for(const fs::path& p : files) {
      const std::string failure = replay(read_bytes(p.string()));
      CHECK_CTX(failure.empty(), std::string(sub) + "/" + p.filename().string() + ": " + failure);
    }
    (std::string(sub) == "corpus" ? seeds : findings) = files.size();
  }
  std::cout << "  " << seeds << " seed inputs, " << findings << " saved findings" << std::endl;
  CHECK(seeds >= 10);
#else
  std::cout << "  skip: REEB_GRAPH_SOURCE_DIR is not defined" << std::endl;
#endif
}

TEST_MAIN()
