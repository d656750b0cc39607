// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: mesh reading (read_mesh_for_reeb_graph) and compute_reeb_graph.
//
// Input layout (see README.md next to this file):
//   byte 0          format: 'J' -> .obj, 'P' -> .ply, anything else -> .off; 'D' -> .off read as
//                   a raw soup into a Surface_mesh with add_face(), without the reader's repair
//                   (direct mode, see run_direct())
//   bytes 1 .. S    the mesh file, S = first occurrence of the separator "@@" (or the end)
//   bytes after @@  optional scalar spec (first byte = mode, see function_values()); without
//                   it the function is the z coordinate (ties whenever two z are equal)
//
// Expected: CGAL::Reeb_graph_error from the reader (a rejected file), and from
// compute_reeb_graph only when the function is not finite at some vertex (then the message
// must name the first such vertex). Everything else is a finding and aborts: another
// exception type (a CGAL assertion, std::bad_alloc, ...), a Reeb_graph_error on a valid mesh
// with a finite function (e.g. "internal error: ..."), a broken invariant, a disagreement
// with the brute-force reference (meshes up to 200 vertices), a crash, a leak or a sanitizer
// report.
//
// Build and run: run_fuzzer.sh next to this file. test_reliability.cpp includes this file with
// REEB_GRAPH_FUZZ_NO_MAIN defined to replay the findings as regression tests: then a finding
// throws std::runtime_error instead of aborting, and there is no LLVMFuzzerTestOneInput.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>
#include <CGAL/Reeb_graph/function_simplification.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include "reference_reeb_graph.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include <unistd.h>

namespace fuzz_reeb_graph {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef CGAL::Reeb_graph<Mesh> Graph;

const std::size_t reference_limit = 200;

[[noreturn]] inline void finding(const std::string& what)
{
#ifdef REEB_GRAPH_FUZZ_NO_MAIN
  throw std::runtime_error("fuzz finding: " + what);
#else
  std::cerr << "\nFUZZ FINDING: " << what << std::endl;
  std::abort();
#endif
}

#define FUZZ_CHECK(cond, what) do { if(!(cond)) { std::ostringstream os_; os_ << #cond << ": " << what; finding(os_.str()); } } while(0)

// One directory per process: the file name (and so its extension) is fixed per format.
struct Temp_dir
{
  std::filesystem::path dir;
  Temp_dir()
  {
    dir = std::filesystem::temp_directory_path() / ("fuzz_reeb_graph." + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  ~Temp_dir() { std::error_code ec; std::filesystem::remove_all(dir, ec); }
};

// The temporary file for a format: "off", "obj" or "ply".
const std::string& temp_path(const std::string& format)
{
  static Temp_dir d;
  static const std::string paths[3] = {(d.dir / "input.off").string(), (d.dir / "input.obj").string(),
                                       (d.dir / "input.ply").string()};
  return paths[format == "off" ? 0 : format == "obj" ? 1 : 2];
}

// REEB_GRAPH_FUZZ_SKIP: a comma-separated list of known library bugs whose checks are left out,
// so that a fuzzing run can look past them: "points" (non-finite points in the embeddings and
// critical loops), "fans" (direct meshes with a non-manifold vertex).
bool skipping(const char* what)
{
  static const std::string list = [] { const char* e = std::getenv("REEB_GRAPH_FUZZ_SKIP"); return e ? "," + std::string(e) + "," : std::string(); }();
  return list.find("," + std::string(what) + ",") != std::string::npos;
}

void write_file(const std::string& path, const uint8_t* data, std::size_t size)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  out.close();
  if(!out) finding("cannot write the temporary file " + path);
}

double from_code(uint8_t c)
{
  switch(c) {
    case 255: return std::numeric_limits<double>::quiet_NaN();
    case 254: return std::numeric_limits<double>::infinity();
    case 253: return -std::numeric_limits<double>::infinity();
    case 252: return 1e300;
    case 251: return -1e300;
    case 250: return 1e-300;
    case 249: return -1e-300;
    case 248: return (std::numeric_limits<double>::max)();
    case 247: return std::numeric_limits<double>::denorm_min();
    case 246: return -0.0;
    default: return double(c % 8);   // few distinct values: many ties
  }
}

// The function on the mesh vertices, from the scalar spec s (may be empty).
std::vector<double> function_values(const Mesh& m, const uint8_t* s, std::size_t n)
{
  const std::size_t nv = m.number_of_vertices();
  std::vector<double> f(nv, 0.);
  if(n == 0) {
    for(Vertex v : m.vertices()) f[std::size_t(v)] = m.point(v).z();
    return f;
  }
  const uint8_t mode = s[0] % 4;
  const uint8_t* b = s + 1;
  const std::size_t L = n - 1;
  switch(mode) {
    case 0:   // one code byte per vertex, cycled; no bytes: all equal
      for(std::size_t i = 0; i < nv; ++i) f[i] = L == 0 ? 0. : from_code(b[i % L]);
      break;
    case 1: { // raw doubles, cycled
      const std::size_t k = L / 8;
      for(std::size_t i = 0; i < nv; ++i) {
        double d = 0;
        if(k != 0) std::memcpy(&d, b + 8 * (i % k), 8);
        f[i] = d;
      }
      break;
    }
    case 2: { // a linear function with integer coefficients, scaled by 10^e
      const double a = L > 0 ? double(int8_t(b[0])) : 1, bb = L > 1 ? double(int8_t(b[1])) : 0,
                   c = L > 2 ? double(int8_t(b[2])) : 0;
      const int e = L > 3 ? (int(int8_t(b[3])) * 3) % 320 : 0;
      const double scale = std::pow(10., e);
      for(Vertex v : m.vertices()) {
        const Point& p = m.point(v);
        f[std::size_t(v)] = (a * p.x() + bb * p.y() + c * p.z()) * scale;
      }
      break;
    }
    default: { // index patterns: (i * p) mod q, then an optional huge offset
      const std::size_t p = L > 0 ? b[0] : 1, q = L > 1 ? std::size_t(b[1]) + 1 : 7;
      const double offset = L > 2 ? from_code(b[2]) : 0.;
      for(std::size_t i = 0; i < nv; ++i) f[i] = double((i * p) % q) + (L > 2 && b[2] >= 246 ? offset : 0.);
      break;
    }
  }
  return f;
}

bool less_in_order(const std::vector<double>& f, std::size_t a, std::size_t b)
{ return f[a] < f[b] || (f[a] == f[b] && a < b); }

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

reference::Labelled_multigraph labelled(const Graph& rg)
{
  reference::Labelled_multigraph g;
  for(auto v : CGAL::make_range(vertices(rg))) g.nodes.insert(rg[v].vertex_index);
  for(auto e : CGAL::make_range(edges(rg)))
    g.arcs.insert({rg[source(e, rg)].vertex_index, rg[target(e, rg)].vertex_index});
  return g;
}

std::vector<std::array<std::size_t, 3> > soup(const Mesh& m)
{
  std::vector<std::array<std::size_t, 3> > t;
  for(auto fc : m.faces()) {
    std::array<std::size_t, 3> tri{};
    std::size_t k = 0;
    for(Vertex v : CGAL::vertices_around_face(m.halfedge(fc), m)) { if(k < 3) tri[k] = std::size_t(v); ++k; }
    FUZZ_CHECK(k == 3, "face " << std::size_t(fc) << " has " << k << " vertices");
    t.push_back(tri);
  }
  return t;
}

// Bitwise snapshot of the input mesh (points and faces) and of the function.
std::string snapshot(const Mesh& m, const std::vector<double>& f)
{
  std::string s;
  auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  for(Vertex v : m.vertices()) { const Point& p = m.point(v); const double c[3] = {p.x(), p.y(), p.z()}; put(c, sizeof c); }
  for(const auto& t : soup(m)) put(t.data(), sizeof(std::size_t) * 3);
  put(f.data(), sizeof(double) * f.size());
  return s;
}

// Bitwise snapshot of the points, of every face's vertices and of the function, for any mesh.
std::string snapshot_points(const Mesh& m, const std::vector<double>& f)
{
  std::string s;
  auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  for(Vertex v : m.vertices()) { const Point& p = m.point(v); const double c[3] = {p.x(), p.y(), p.z()}; put(c, sizeof c); }
  for(auto fc : m.faces()) {
    for(Vertex v : CGAL::vertices_around_face(m.halfedge(fc), m)) { const std::size_t i = v; put(&i, sizeof i); }
    s += ';';
  }
  put(f.data(), sizeof(double) * f.size());
  return s;
}

void check_graph(const Mesh& m, const std::vector<double>& f, const Graph& rg,
                 const std::vector<std::size_t>& arc_of_vertex, const CGAL::Reeb_graph_segmentation<Point>& seg)
{
  const std::size_t nv = m.number_of_vertices(), ne = num_edges(rg);
  FUZZ_CHECK(num_vertices(rg) <= nv, num_vertices(rg) << " nodes for " << nv << " vertices");
  std::vector<char> is_node(nv, 0);
  for(auto v : CGAL::make_range(vertices(rg))) {
    const auto& n = rg[v];
    FUZZ_CHECK(n.vertex_index < nv, "node vertex_index " << n.vertex_index);
    FUZZ_CHECK(!is_node[n.vertex_index], "vertex " << n.vertex_index << " is two nodes");
    is_node[n.vertex_index] = 1;
    FUZZ_CHECK(std::size_t(n.vertex) == n.vertex_index, "node vertex " << std::size_t(n.vertex) << " vs index " << n.vertex_index);
    FUZZ_CHECK(!m.is_isolated(n.vertex), "node at isolated vertex " << n.vertex_index);
    FUZZ_CHECK(n.value == f[n.vertex_index], "node value at vertex " << n.vertex_index);
    FUZZ_CHECK(n.point == m.point(n.vertex), "node point at vertex " << n.vertex_index);
    FUZZ_CHECK(n.on_border == m.is_border(n.vertex), "on_border at vertex " << n.vertex_index);
    const std::size_t in = in_degree(v, rg), out = out_degree(v, rg);
    switch(n.type) {
      case CGAL::Critical_point_type::minimum:
        FUZZ_CHECK(in == 0 && out == 1 && n.multiplicity == 1, "minimum " << n.vertex_index << " in " << in << " out " << out);
        break;
      case CGAL::Critical_point_type::maximum:
        FUZZ_CHECK(in == 1 && out == 0 && n.multiplicity == 1, "maximum " << n.vertex_index << " in " << in << " out " << out);
        break;
      case CGAL::Critical_point_type::saddle:
        FUZZ_CHECK(in >= 1 && out >= 1 && in + out >= 3 && n.multiplicity >= 1,
                   "saddle " << n.vertex_index << " in " << in << " out " << out << " multiplicity " << n.multiplicity);
        FUZZ_CHECK(int(in) <= n.multiplicity + 1 + int(n.on_border) && int(out) <= n.multiplicity + 1 + int(n.on_border),
                   "saddle " << n.vertex_index << " in " << in << " out " << out << " multiplicity " << n.multiplicity);
        break;
      default:
        finding("regular node at vertex " + std::to_string(n.vertex_index));
    }
  }
  std::vector<std::pair<std::size_t, std::size_t> > ends(ne);
  std::vector<char> patch_seen(ne, 0);
  for(auto e : CGAL::make_range(edges(rg))) {
    const auto& a = rg[e];
    const auto& lo = rg[source(e, rg)];
    const auto& hi = rg[target(e, rg)];
    FUZZ_CHECK(a.patch < ne && !patch_seen[a.patch], "arc patch " << a.patch << " of " << ne);
    patch_seen[a.patch] = 1;
    FUZZ_CHECK(less_in_order(f, lo.vertex_index, hi.vertex_index),
               "arc " << lo.vertex_index << " -> " << hi.vertex_index << " does not point upward");
    ends[a.patch] = {lo.vertex_index, hi.vertex_index};
    FUZZ_CHECK(a.embedding.size() >= 2, "embedding of arc " << a.patch);
    FUZZ_CHECK(a.embedding.front() == lo.point && a.embedding.back() == hi.point, "embedding ends of arc " << a.patch);
    if(!skipping("points"))
      for(const Point& p : a.embedding) FUZZ_CHECK(finite(p), "non-finite embedding point in arc " << a.patch);
  }
  FUZZ_CHECK(arc_of_vertex.size() == nv, "vertex_arc_map size");
  for(std::size_t i = 0; i < nv; ++i) {
    const std::size_t a = arc_of_vertex[i];
    if(is_node[i] || m.is_isolated(Vertex(typename Mesh::size_type(i)))) {
      FUZZ_CHECK(a == CGAL::no_reeb_arc, "vertex " << i << " is a node but has arc " << a);
      continue;
    }
    FUZZ_CHECK(a < ne, "vertex " << i << " has arc " << a << " of " << ne);
    FUZZ_CHECK(less_in_order(f, ends[a].first, i) && less_in_order(f, i, ends[a].second),
               "vertex " << i << " is not between the ends " << ends[a].first << ", " << ends[a].second << " of its arc " << a);
  }
  // segmentation: every face of the cut mesh has a valid arc, every arc has faces
  FUZZ_CHECK(seg.face_patch.size() == seg.mesh.number_of_faces(), "segmentation face_patch size");
  FUZZ_CHECK(seg.mesh.number_of_faces() >= m.number_of_faces(), "cut mesh has fewer faces than the input");
  FUZZ_CHECK(seg.patches.size() == ne, "segmentation has " << seg.patches.size() << " patches for " << ne << " arcs");
  std::vector<std::size_t> faces_of(ne, 0);
  for(std::size_t p : seg.face_patch) { FUZZ_CHECK(p < ne, "face patch " << p << " of " << ne); ++faces_of[p]; }
  // The arc of a vertex (from the cut of a part) is that of every face around it in the whole cut.
  for(std::size_t i = 0; i < nv && i < seg.mesh.number_of_vertices(); ++i) {
    const Vertex v{typename Mesh::size_type(i)};
    if(arc_of_vertex[i] == CGAL::no_reeb_arc || seg.mesh.is_isolated(v)) continue;
    for(auto h : CGAL::halfedges_around_target(seg.mesh.halfedge(v), seg.mesh))
      if(!seg.mesh.is_border(h))
        FUZZ_CHECK(seg.face_patch[std::size_t(seg.mesh.face(h))] == arc_of_vertex[i],
                   "vertex " << i << " has arc " << arc_of_vertex[i] << ", a face around it in the cut mesh arc "
                   << seg.face_patch[std::size_t(seg.mesh.face(h))]);
  }
  for(std::size_t p = 0; p < ne; ++p) {
    FUZZ_CHECK(faces_of[p] > 0, "arc " << p << " has no face");
    FUZZ_CHECK(seg.patches[p].faces == faces_of[p], "patch " << p << " counts " << seg.patches[p].faces << " faces, has " << faces_of[p]);
  }
  for(const auto& l : seg.loops) {
    FUZZ_CHECK(l.saddle < nv, "loop saddle " << l.saddle);
    FUZZ_CHECK(l.patch_below < ne && l.patch_above < ne, "loop patches");
    if(!skipping("points")) FUZZ_CHECK(finite(l.barycenter), "non-finite loop barycenter");
    for(const auto& x : l.crossings) {
      FUZZ_CHECK(std::get<0>(x) < nv && std::get<1>(x) < nv, "crossing vertices");
      FUZZ_CHECK(std::get<2>(x) >= 0 && std::get<2>(x) <= 1, "crossing parameter " << std::get<2>(x));
    }
  }
  // the graph of each vertex-connected component is connected: loops() >= 0 is implicit;
  // the reference decides the rest
  if(nv <= reference_limit) {
    const reference::Labelled_multigraph expected = reference::reeb_graph(nv, soup(m), f), got = labelled(rg);
    if(expected != got) {
      std::ostringstream os;
      os << "differs from the reference: " << reference::first_difference(expected, got) << "\n  reference: " << expected
         << "\n  library:   " << got;
      finding(os.str());
    }
  }
}

// The index of the first non-finite value (values.size() if none).
std::size_t first_non_finite(const std::vector<double>& values)
{
  for(std::size_t i = 0; i < values.size(); ++i)
    if(!std::isfinite(values[i])) return i;
  return values.size();
}

// simplify_scalar_function at 1/16 to 7/16 of the range of f (by input size)
// keeps exactly the minima and maxima it does not report as removed, with finite values, and
// its result has a Reeb graph.
template <class FunctionMap>
void check_pruning(Mesh& mesh, FunctionMap fmap, const Graph& rg, std::size_t size)
{
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for(Vertex v : mesh.vertices()) { low = (std::min)(low, fmap[v]); high = (std::max)(high, fmap[v]); }
  const double eps = (high - low) * double(1 + size % 7) / 16;
  if(!std::isfinite(eps)) return;
  auto g = mesh.add_property_map<Vertex, double>("v:fuzz_pruned", 0.).first;
  const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, fmap, g, eps);
  for(Vertex v : mesh.vertices()) FUZZ_CHECK(std::isfinite(g[v]), "pruning made vertex " << std::size_t(v) << " not finite");
  Graph pruned;
  CGAL::compute_reeb_graph(mesh, g, pruned);
  auto count = [](const Graph& graph, CGAL::Critical_point_type type) {
    std::size_t k = 0;
    for(auto v : CGAL::make_range(vertices(graph))) k += graph[v].type == type;
    return k;
  };
  const std::size_t minima = count(rg, CGAL::Critical_point_type::minimum);
  const std::size_t maxima = count(rg, CGAL::Critical_point_type::maximum);
  const std::size_t minima_left = count(pruned, CGAL::Critical_point_type::minimum);
  const std::size_t maxima_left = count(pruned, CGAL::Critical_point_type::maximum);
  FUZZ_CHECK(minima_left + what.minima_removed == minima && maxima_left + what.maxima_removed == maxima,
             "pruning at " << eps << " reports " << what.minima_removed << " minima and " << what.maxima_removed
             << " maxima removed of " << minima << " and " << maxima << ", the graph of its result has "
             << minima_left << " and " << maxima_left);
}

// Direct mode: the soup of an OFF file goes into a Surface_mesh through add_face() as it is,
// without the reader's repair (faces add_face() refuses are left out). The mesh may have
// polygons, isolated vertices and non-manifold vertices (fans joined through their border
// halfedges), which compute_reeb_graph() must report, in this order, before non-finite values.
void run_direct(const std::string& path, const uint8_t* spec, std::size_t spec_size)
{
  CGAL::Reeb_graph_io_internal::Indexed_soup<Point> soup;
  try {
    CGAL::Reeb_graph_io_internal::read_checked_soup(path, soup);
  } catch(const CGAL::Reeb_graph_error&) {
    return;
  }
  Mesh m;
  for(const Point& p : soup.points) m.add_vertex(p);
  std::vector<Vertex> face;
  for(std::size_t f = 0; f < soup.faces; ++f) {
    face.clear();
    for(std::size_t c = 0; c < soup.size_of(f); ++c)
      face.push_back(Vertex(typename Mesh::size_type(soup.corners[soup.begin_of(f) + c])));
    std::vector<Vertex> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
    m.add_face(face);
  }
  // CGAL 5.5's add_face() can build an invalid mesh: it accepts the face that closes the
  // umbrella of a vertex that has other fans (findings/crash-26e35924...), and the closed
  // umbrella is then not reachable around the vertex. Such a mesh must be refused.
  // (is_valid_polygon_mesh() also fails on isolated vertices, which are valid input.)
  const bool broken = m.number_of_faces() != 0 && !CGAL::is_valid_polygon_mesh(m) && [&] {
    for(Vertex v : m.vertices()) if(m.is_isolated(v)) return false;
    return true; }();
  const bool triangles = CGAL::is_triangle_mesh(m);
  std::vector<typename Mesh::Halfedge_index> umbrellas;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(m, std::back_inserter(umbrellas));
  std::size_t lowest_non_manifold = (std::numeric_limits<std::size_t>::max)();
  for(auto h : umbrellas) lowest_non_manifold = (std::min)(lowest_non_manifold, std::size_t(m.target(h)));
  if(!umbrellas.empty() && triangles && skipping("fans")) return;

  const std::vector<double> values = function_values(m, spec, spec_size);
  const std::size_t bad_value = first_non_finite(values);
  auto fmap = m.add_property_map<Vertex, double>("v:fuzz_f", 0.).first;
  for(Vertex v : m.vertices()) fmap[v] = values[std::size_t(v)];
  auto arc = m.add_property_map<Vertex, std::size_t>("v:fuzz_arc", 0).first;
  const std::string before = snapshot_points(m, values);
  Graph rg;
  CGAL::Reeb_graph_segmentation<Point> seg;
  const auto arc_np = CGAL::parameters::vertex_arc_map(arc);
  const CGAL::Named_function_parameters<CGAL::Reeb_graph_segmentation<Point>*, CGAL::Reeb_graph_np::segmentation_t,
                                        std::remove_const_t<decltype(arc_np)> > np(&seg, arc_np);
  std::string error;
  try {
    CGAL::compute_reeb_graph(m, fmap, rg, np);
  } catch(const CGAL::Reeb_graph_error& e) {
    error = e.what();
    FUZZ_CHECK(!error.empty() && error.find('\n') == std::string::npos, "bad error message '" << error << "'");
  }
  FUZZ_CHECK(snapshot_points(m, values) == before, "the input mesh or function was modified");
  if(broken) {
    FUZZ_CHECK(!error.empty(), "no error for a mesh that is not a valid polygon mesh");
    return;
  }
  if(!triangles) {
    FUZZ_CHECK(error.find("not triangles") != std::string::npos, "no error for a polygon face: '" << error << "'");
    return;
  }
  if(!umbrellas.empty()) {
    FUZZ_CHECK(error.find("vertex " + std::to_string(lowest_non_manifold) + " ") != std::string::npos &&
               error.find("manifold") != std::string::npos,
               "the error does not name the non-manifold vertex " << lowest_non_manifold << ": '" << error << "'");
    return;
  }
  if(bad_value < values.size()) {
    FUZZ_CHECK(error.find("vertex " + std::to_string(bad_value) + " ") != std::string::npos,
               "the error does not name vertex " << bad_value << " (non-finite value): '" << error << "'");
    return;
  }
  FUZZ_CHECK(error.empty(), "Reeb_graph_error on a valid mesh with a finite function: " << error);
  std::vector<std::size_t> arc_of_vertex(m.number_of_vertices());
  for(Vertex v : m.vertices()) arc_of_vertex[std::size_t(v)] = arc[v];
  check_graph(m, values, rg, arc_of_vertex, seg);
}

// The reader's direct builder: when it takes a soup, the repair path must find nothing to
// repair and build the same Surface_mesh, index by index.
void check_direct_builder(const std::string& path)
{
  CGAL::Reeb_graph_io_internal::Indexed_soup<Point> soup;
  try {
    CGAL::Reeb_graph_io_internal::read_checked_soup(path, soup);
  } catch(const CGAL::Reeb_graph_error&) {
    return;
  }
  Mesh direct, repaired;
  if(!CGAL::Reeb_graph_io_internal::build_clean_surface_mesh(soup, direct)) return;
  FUZZ_CHECK(CGAL::is_valid_polygon_mesh(direct), "the direct builder made an invalid mesh");
  CGAL::Mesh_input_report report;
  try {
    CGAL::Reeb_graph_io_internal::repair_soup_into_mesh(path, soup, repaired, report);
  } catch(const CGAL::Reeb_graph_error& e) {
    finding(std::string("the repair path refuses a soup the direct builder took: ") + e.what());
  }
  FUZZ_CHECK(report.warnings.size() == (report.zero_area_faces ? 1u : 0u), "the repair path repaired a soup the direct builder took");
  FUZZ_CHECK(direct.number_of_vertices() == repaired.number_of_vertices() &&
             direct.number_of_halfedges() == repaired.number_of_halfedges() &&
             direct.number_of_faces() == repaired.number_of_faces(), "direct and repaired meshes differ in size");
  for(auto v : direct.vertices())
    FUZZ_CHECK(direct.point(v) == repaired.point(v) && direct.halfedge(v) == repaired.halfedge(v), "vertex " << v << " differs");
  for(auto h : direct.halfedges())
    FUZZ_CHECK(direct.target(h) == repaired.target(h) && direct.next(h) == repaired.next(h) &&
               direct.face(h) == repaired.face(h), "halfedge " << h << " differs");
  for(auto f : direct.faces())
    FUZZ_CHECK(direct.halfedge(f) == repaired.halfedge(f), "face " << f << " differs");
}

void run(const uint8_t* data, std::size_t size)
{
  if(size == 0) return;
  const bool direct = data[0] == 'D';
  const std::string format = data[0] == 'J' ? "obj" : data[0] == 'P' ? "ply" : "off";
  const uint8_t* body = data + 1;
  std::size_t body_size = size - 1;
  const uint8_t* spec = nullptr;
  std::size_t spec_size = 0;
  for(std::size_t i = 0; i + 1 < body_size; ++i)
    if(body[i] == '@' && body[i + 1] == '@') {
      spec = body + i + 2;
      spec_size = body_size - i - 2;
      body_size = i;
      break;
    }
  const std::string& path = temp_path(format);
  write_file(path, body, body_size);
  if(direct) { run_direct(path, spec, spec_size); return; }
  check_direct_builder(path);

  Mesh mesh;
  CGAL::Mesh_input_report report;
  try {
    report = CGAL::read_mesh_for_reeb_graph(path, mesh);
  } catch(const CGAL::Reeb_graph_error& e) {
    const std::string w = e.what();
    FUZZ_CHECK(w.rfind(path + ": ", 0) == 0 && w.find('\n') == std::string::npos, "bad error message: " << w);
    return;   // a rejected file
  }
  // the promises of read_mesh_for_reeb_graph
  FUZZ_CHECK(mesh.number_of_vertices() > 0 && mesh.number_of_faces() > 0, "empty mesh accepted");
  FUZZ_CHECK(!mesh.has_garbage(), "mesh with garbage");
  FUZZ_CHECK(CGAL::is_valid_polygon_mesh(mesh) && CGAL::is_triangle_mesh(mesh), "invalid mesh returned");
  try {
    CGAL::check_reeb_graph_input(mesh);
  } catch(const CGAL::Reeb_graph_error& e) {
    finding(std::string("check_reeb_graph_input rejects the mesh read_mesh_for_reeb_graph returned: ") + e.what());
  }
  const auto ids = mesh.property_map<Vertex, std::size_t>("v:input_id");
  FUZZ_CHECK(ids.second, "no v:input_id");
  for(Vertex v : mesh.vertices()) FUZZ_CHECK(ids.first[v] < report.file_vertices, "input id out of range");
  FUZZ_CHECK(mesh.number_of_vertices() + report.unused_vertices == report.file_vertices + report.split_non_manifold_vertices,
             "vertex counts of the report");

  const std::vector<double> values = function_values(mesh, spec, spec_size);
  const std::size_t bad_value = first_non_finite(values);
  auto fmap = mesh.add_property_map<Vertex, double>("v:fuzz_f", 0.).first;
  for(Vertex v : mesh.vertices()) fmap[v] = values[std::size_t(v)];
  auto arc = mesh.add_property_map<Vertex, std::size_t>("v:fuzz_arc", 0).first;
  const std::string before = snapshot(mesh, values);

  Graph rg;
  CGAL::Reeb_graph_segmentation<Point> seg;
  const auto arc_np = CGAL::parameters::vertex_arc_map(arc);
  const CGAL::Named_function_parameters<CGAL::Reeb_graph_segmentation<Point>*, CGAL::Reeb_graph_np::segmentation_t,
                                        std::remove_const_t<decltype(arc_np)> > np(&seg, arc_np);
  try {
    CGAL::compute_reeb_graph(mesh, fmap, rg, np);
  } catch(const CGAL::Reeb_graph_error& e) {
    const std::string w = e.what();
    FUZZ_CHECK(bad_value < values.size(), "Reeb_graph_error on a valid mesh with a finite function: " << w);
    FUZZ_CHECK(w.find("vertex " + std::to_string(bad_value) + " ") != std::string::npos,
               "the error does not name vertex " << bad_value << ": " << w);
    return;
  }
  FUZZ_CHECK(bad_value == values.size(), "no error for the non-finite value at vertex " << bad_value);
  std::vector<double> fv(values.size());
  for(Vertex v : mesh.vertices()) fv[std::size_t(v)] = fmap[v];
  FUZZ_CHECK(snapshot(mesh, fv) == before, "the input mesh or function was modified");
  std::vector<std::size_t> arc_of_vertex(mesh.number_of_vertices());
  for(Vertex v : mesh.vertices()) arc_of_vertex[std::size_t(v)] = arc[v];
  check_graph(mesh, values, rg, arc_of_vertex, seg);

  // the result does not depend on the order in which the saddles are processed
  CGAL::Reeb_graph_builder<Mesh> builder(mesh);
  builder.set_saddle_order_seed(unsigned(size) * 2654435761u + 1u);
  Graph rg2;
  builder(fmap, rg2);
  const reference::Labelled_multigraph g1 = labelled(rg), g2 = labelled(rg2);
  FUZZ_CHECK(g1 == g2, "the saddle processing order changes the graph: " << reference::first_difference(g1, g2));
  check_pruning(mesh, fmap, rg, size);
}

} // namespace fuzz_reeb_graph

#ifndef REEB_GRAPH_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size)
{
  using fuzz_reeb_graph::finding;
  try {
    fuzz_reeb_graph::run(data, size);
  } catch(const CGAL::Reeb_graph_error& e) {
    finding(std::string("unexpected Reeb_graph_error: ") + e.what());
  } catch(const std::exception& e) {
    finding(std::string("exception ") + typeid(e).name() + ": " + e.what());
  } catch(...) {
    finding("unknown exception");
  }
  return 0;
}
#endif
