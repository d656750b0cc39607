// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the scalar functions: height, geodesic distance (heat method), harmonic functions
// with Dirichlet constraints, Laplacian eigenfunctions.
//
// - harmonic, mean-value weights, closed genus-g meshes with m constrained minima and M maxima:
//   the only extrema are the constrained vertices and the saddles, counted with multiplicity from
//   the sign changes of the (value, index) order around each vertex link, number m + M + 2g - 2;
//   also on the closed manifold meshes of the shared mesh folder (far pair: 2g saddles);
// - harmonic, cotangent weights: relative residual <= 1e-8, spurious extrema reported;
// - eigenfunctions on a fine unit icosphere: eigenvalues within 1% of l(l+1), B-orthonormal;
// - geodesic distance on a unit sphere within 2% of the arc length;
// - every function deterministic (two calls, bit-identical results); errors on bad input.

#include "test_harness.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>

#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/height_function.h>
#include <CGAL/Reeb_graph/geodesic_distance_function.h>
#include <CGAL/Reeb_graph/harmonic_function.h>
#if defined(REEB_GRAPH_HAS_SPECTRA)
#include <CGAL/Reeb_graph/laplacian_eigenfunctions.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
namespace RGI = CGAL::Reeb_graph_functions_internal;

const double pi = 3.14159265358979323846;

// ------------------------------------------------------------------------------------------
// Meshes

// Deterministic pseudo-random numbers in [-1, 1] (platform independent).
struct Lcg
{
  std::uint64_t s;
  explicit Lcg(std::uint64_t seed) : s(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double operator()()
  {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 52) - 1.;
  }
};

double mean_edge_length(const Mesh& m)
{
  double s = 0;
  for(auto e : edges(m)) s += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  return s / double(num_edges(m));
}

// Moves every vertex by up to `fraction` of the mean edge length: breaks the symmetries of
// generated meshes (equal values, monkey saddles) without folding triangles.
void perturb(Mesh& m, double fraction, std::uint64_t seed)
{
  const double a = fraction * mean_edge_length(m);
  Lcg rnd(seed);
  for(Vertex v : vertices(m)) {
    const double x = rnd(), y = rnd(), z = rnd();
    m.point(v) = m.point(v) + a * Vector(x, y, z);
  }
}

// Unit icosphere: icosahedron, Loop-subdivided, projected to the sphere.
Mesh icosphere(int subdivisions)
{
  Mesh m;
  CGAL::make_icosahedron(m, Point(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(subdivisions));
  for(Vertex v : vertices(m)) {
    const Vector d = m.point(v) - CGAL::ORIGIN;
    m.point(v) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
  }
  return m;
}

Mesh torus(int nu, int nv, double R, double r)
{
  Mesh m;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + 0.25) / nu, v = 2 * pi * (j + 0.125) / nv;
      const double rho = R + r * std::cos(v);
      m.add_vertex(Point(rho * std::cos(u), rho * std::sin(u), r * std::sin(v)));
    }
  auto vid = [&](int i, int j) { return Vertex(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(vid(i, j), vid(i + 1, j), vid(i + 1, j + 1));
      m.add_face(vid(i, j), vid(i + 1, j + 1), vid(i, j + 1));
    }
  return m;
}

// Closed surface of genus g: the boundary of a slab of (2g+1) x 3 unit cubes with the g cells
// (2k+1, 1) removed, Loop-subdivided `subdivisions` times (which rounds it) and perturbed.
Mesh genus_surface(int g, int subdivisions)
{
  const int W = 2 * g + 1, H = 3;
  auto filled = [&](int i, int j) {
    if(i < 0 || j < 0 || i >= W || j >= H) return false;
    return !(j == 1 && i % 2 == 1);
  };
  Mesh m;
  std::map<std::array<int, 3>, Vertex> id;
  auto vtx = [&](int x, int y, int z) {
    const std::array<int, 3> key = { x, y, z };
    auto it = id.find(key);
    if(it != id.end()) return it->second;
    const Vertex v = m.add_vertex(Point(x, y, z));
    id.emplace(key, v);
    return v;
  };
  auto quad = [&](Vertex a, Vertex b, Vertex c, Vertex d) {
    if(m.add_face(a, b, c) == Mesh::null_face() || m.add_face(a, c, d) == Mesh::null_face())
      throw std::logic_error("genus_surface: non-manifold face");
  };
  for(int i = 0; i < W; ++i)
    for(int j = 0; j < H; ++j) {
      if(!filled(i, j)) continue;
      quad(vtx(i, j, 1), vtx(i + 1, j, 1), vtx(i + 1, j + 1, 1), vtx(i, j + 1, 1));      // +z
      quad(vtx(i, j, 0), vtx(i, j + 1, 0), vtx(i + 1, j + 1, 0), vtx(i + 1, j, 0));      // -z
      if(!filled(i + 1, j)) quad(vtx(i + 1, j, 0), vtx(i + 1, j + 1, 0), vtx(i + 1, j + 1, 1), vtx(i + 1, j, 1));
      if(!filled(i - 1, j)) quad(vtx(i, j, 0), vtx(i, j, 1), vtx(i, j + 1, 1), vtx(i, j + 1, 0));
      if(!filled(i, j + 1)) quad(vtx(i, j + 1, 0), vtx(i, j + 1, 1), vtx(i + 1, j + 1, 1), vtx(i + 1, j + 1, 0));
      if(!filled(i, j - 1)) quad(vtx(i, j, 0), vtx(i + 1, j, 0), vtx(i + 1, j, 1), vtx(i, j, 1));
    }
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(subdivisions));
  perturb(m, 0.05, std::uint64_t(g) + 17);
  return m;
}

int genus_of(const Mesh& m)
{
  const long chi = long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
  return int((2 - chi) / 2);
}

// ------------------------------------------------------------------------------------------
// Critical points from the link sign changes of the order (value, vertex index)

struct Critical_points
{
  std::vector<std::size_t> minima, maxima;
  std::size_t saddles = 0;              // saddle vertices
  std::size_t saddle_multiplicity = 0;  // sum of multiplicities
};

Critical_points critical_points(const Mesh& m, const std::vector<double>& f)
{
  Critical_points c;
  std::vector<char> above;
  for(Vertex v : vertices(m)) {
    const std::size_t i = std::size_t(v);
    above.clear();
    for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      const std::size_t j = std::size_t(source(h, m));
      above.push_back(f[j] > f[i] || (f[j] == f[i] && j > i));
    }
    std::size_t changes = 0;
    for(std::size_t k = 0; k < above.size(); ++k) changes += above[k] != above[(k + 1) % above.size()];
    if(changes == 0) (above[0] ? c.minima : c.maxima).push_back(i);
    else if(changes >= 4) { ++c.saddles; c.saddle_multiplicity += changes / 2 - 1; }
  }
  return c;
}

template <class Map>
std::vector<double> values_of(const Mesh& m, const Map& f)
{
  std::vector<double> out;
  out.reserve(num_vertices(m));
  for(Vertex v : vertices(m)) out.push_back(f[v]);
  return out;
}

bool bit_identical(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// `count` vertices spread over the mesh: farthest-point sampling of the edge-path distance,
// from the vertex of index 0.
std::vector<Vertex> spread_vertices(const Mesh& m, std::size_t count)
{
  const auto vim = get(CGAL::vertex_index, m);
  const std::vector<Vertex> by_index(vertices(m).begin(), vertices(m).end());
  const std::vector<RGI::Double_point> pts = RGI::double_points(get(CGAL::vertex_point, m), by_index);
  const RGI::Vertex_adjacency adj = RGI::vertex_adjacency(m, vim, by_index.size());
  std::vector<double> d = RGI::edge_path_distances(adj, pts, 0);
  std::vector<Vertex> out;
  std::size_t next = RGI::farthest(d);
  while(out.size() < count) {
    out.push_back(by_index[next]);
    const std::vector<double> dn = RGI::edge_path_distances(adj, pts, next);
    for(std::size_t i = 0; i < d.size(); ++i) d[i] = (out.size() == 1) ? dn[i] : (std::min)(d[i], dn[i]);
    next = RGI::farthest(d);
  }
  return out;
}

template <class F>
bool throws_reeb_graph_error(F f, const std::string& expected_part = "")
{
  try { f(); }
  catch(const CGAL::Reeb_graph_error& e) {
    if(expected_part.empty() || std::string(e.what()).find(expected_part) != std::string::npos) return true;
    std::cerr << "  unexpected message: " << e.what() << std::endl;
    return false;
  }
  catch(const std::exception& e) { std::cerr << "  wrong exception type: " << e.what() << std::endl; return false; }
  return false;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ------------------------------------------------------------------------------------------
// The closed meshes with known genus used by the harmonic tests

struct Named_mesh { std::string name; Mesh mesh; int genus; };

std::vector<Named_mesh> generated_closed_meshes()
{
  std::vector<Named_mesh> out;
  Mesh s = icosphere(3);
  perturb(s, 0.05, 3);
  out.push_back({ "icosphere(3)", s, 0 });
  Mesh t = torus(48, 20, 1.0, 0.4);
  perturb(t, 0.05, 5);
  out.push_back({ "torus(48x20)", t, 1 });
  for(int g = 2; g <= 5; ++g)
    out.push_back({ "genus_surface(" + std::to_string(g) + ")", genus_surface(g, 3), g });
  return out;
}

const std::vector<std::pair<int, int> >& constraint_counts()
{
  static const std::vector<std::pair<int, int> > mM = { {1, 1}, {2, 1}, {1, 3}, {3, 2} };
  return mM;
}

// ------------------------------------------------------------------------------------------

TEST_CASE("generated meshes have the expected genus")
{
  for(const Named_mesh& nm : generated_closed_meshes()) {
    CHECK(CGAL::is_closed(nm.mesh));
    CHECK(CGAL::is_triangle_mesh(nm.mesh));
    CHECK_EQUAL(genus_of(nm.mesh), nm.genus);
  }
}

TEST_CASE("height function")
{
  Mesh m = icosphere(2);
  auto f = m.add_property_map<Vertex, double>("v:f", 0.).first;
  CGAL::compute_height_function(m, f, Vector(0, 0, 2));
  double err = 0;
  for(Vertex v : vertices(m)) err = (std::max)(err, std::abs(f[v] - m.point(v).z()));
  CHECK(err < 1e-15);

  // generic direction, through the named parameters too
  CGAL::compute_height_function(m, f, Vector(0.3, 0.5, 0.81),
                                CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, m)).geom_traits(K()));
  const std::vector<double> a = values_of(m, f);
  CGAL::compute_height_function(m, f, Vector(0.3, 0.5, 0.81));
  CHECK(bit_identical(a, values_of(m, f)));
  const Critical_points c = critical_points(m, a);
  CHECK_EQUAL(c.minima.size(), std::size_t(1));
  CHECK_EQUAL(c.maxima.size(), std::size_t(1));
  CHECK_EQUAL(c.saddle_multiplicity, std::size_t(0));

  CHECK(throws_reeb_graph_error([&] { CGAL::compute_height_function(m, f, Vector(0, 0, 0)); }, "direction"));
  Mesh empty;
  auto fe = empty.add_property_map<Vertex, double>("v:f", 0.).first;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_height_function(empty, fe, Vector(0, 0, 1)); }, "empty"));
  Mesh cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), cube);
  auto fc = cube.add_property_map<Vertex, double>("v:f", 0.).first;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_height_function(cube, fc, Vector(0, 0, 1)); }, "not a triangle mesh"));
}

TEST_CASE("geodesic distance on a unit sphere is within 2% of the arc length")
{
  // The heat method smooths the distance near the source (first ring: ~14% too long, on any
  // resolution), so the relative error is checked beyond 10 mean edge lengths from the pole; the
  // absolute error is checked everywhere against 2% of the largest arc (pi).
  Mesh m = icosphere(5);   // 10242 vertices
  const double h = mean_edge_length(m);
  Vertex pole = *vertices(m).begin();
  for(Vertex v : vertices(m))
    if(m.point(v).z() > m.point(pole).z()) pole = v;
  const Vector np = m.point(pole) - CGAL::ORIGIN;
  auto f = m.add_property_map<Vertex, double>("v:f", 0.).first;
  const std::vector<Vertex> sources = { pole };
  for(CGAL::Geodesic_mode mode : { CGAL::Geodesic_mode::intrinsic_delaunay, CGAL::Geodesic_mode::direct }) {
    const auto t0 = std::chrono::steady_clock::now();
    CGAL::compute_geodesic_distance_function(m, f, sources, mode);
    const double t = seconds_since(t0);
    double max_rel_far = 0, max_rel_near = 0, max_abs = 0, antipode_rel = 0, max_arc = 0;
    for(Vertex v : vertices(m)) {
      const double c = (std::max)(-1., (std::min)(1., (m.point(v) - CGAL::ORIGIN) * np));
      const double arc = std::acos(c);
      const double err = std::abs(f[v] - arc);
      max_abs = (std::max)(max_abs, err);
      if(arc >= 10 * h) max_rel_far = (std::max)(max_rel_far, err / arc);
      else if(arc > 0) max_rel_near = (std::max)(max_rel_near, err / arc);
      if(arc > max_arc) { max_arc = arc; antipode_rel = err / arc; }
    }
    std::cout << "  geodesic (" << (mode == CGAL::Geodesic_mode::direct ? "direct" : "intrinsic Delaunay")
              << ", " << num_vertices(m) << " vertices, mean edge " << h << ", " << t << " s): max |d - arc| = "
              << max_abs << " (" << 100 * max_abs / pi << "% of pi); max |d - arc| / arc: " << 100 * max_rel_far
              << "% beyond 10 edge lengths, " << 100 * max_rel_near << "% within, " << 100 * antipode_rel
              << "% at the farthest vertex" << std::endl;
    CHECK(f[pole] == 0.);
    CHECK(max_rel_far <= 0.02);
    CHECK(max_abs <= 0.02 * pi);

    const std::vector<double> a = values_of(m, f);
    CGAL::compute_geodesic_distance_function(m, f, sources, mode);
    CHECK(bit_identical(a, values_of(m, f)));
  }

  const std::vector<Vertex> none;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_geodesic_distance_function(m, f, none); }, "no source"));
  // two components, a source in one only
  Mesh two = icosphere(1);
  Mesh other = icosphere(1);
  for(Vertex v : vertices(other)) other.point(v) = other.point(v) + Vector(3, 0, 0);
  CGAL::copy_face_graph(other, two);
  auto f2 = two.add_property_map<Vertex, double>("v:f", 0.).first;
  const std::vector<Vertex> s0 = { Vertex(0) };
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_geodesic_distance_function(two, f2, s0); }, "contains no source"));
}

TEST_CASE("harmonic, mean-value weights: only the constrained extrema, m + M + 2g - 2 saddles")
{
  std::size_t checked = 0, equal = 0;
  for(const Named_mesh& nm : generated_closed_meshes()) {
    const Mesh& m = nm.mesh;
    Mesh copy = m;
    auto f = copy.add_property_map<Vertex, double>("v:f", 0.).first;
    for(const std::pair<int, int>& mM : constraint_counts()) {
      const std::vector<Vertex> spread = spread_vertices(m, std::size_t(mM.first + mM.second));
      const std::vector<Vertex> minima(spread.begin(), spread.begin() + mM.first);
      const std::vector<Vertex> maxima(spread.begin() + mM.first, spread.end());
      for(CGAL::Laplacian_weights w : { CGAL::Laplacian_weights::mean_value, CGAL::Laplacian_weights::uniform }) {
        const CGAL::Harmonic_function_result r = CGAL::compute_harmonic_function_between(copy, f, minima, maxima, w);
        const Critical_points c = critical_points(copy, values_of(copy, f));
        std::vector<std::size_t> expected_min, expected_max;
        for(Vertex v : minima) expected_min.push_back(std::size_t(v));
        for(Vertex v : maxima) expected_max.push_back(std::size_t(v));
        std::sort(expected_min.begin(), expected_min.end());
        std::sort(expected_max.begin(), expected_max.end());
        const std::size_t expected_saddles = std::size_t(mM.first + mM.second + 2 * nm.genus - 2);
        const bool ok = c.minima == expected_min && c.maxima == expected_max && c.saddle_multiplicity == expected_saddles;
        ++checked;
        equal += ok;
        if(!ok || w == CGAL::Laplacian_weights::mean_value)
          std::cout << "  " << nm.name << ", " << num_vertices(m) << " vertices, g = " << nm.genus << ", m = " << mM.first
                    << ", M = " << mM.second << ", " << CGAL::to_string(w) << ": " << c.minima.size() << " minima, "
                    << c.maxima.size() << " maxima, saddle multiplicity " << c.saddle_multiplicity << " (expected "
                    << expected_saddles << "), residual " << r.relative_residual << (ok ? "" : "  MISMATCH") << std::endl;
        CHECK(ok);
        CHECK(r.relative_residual <= 1e-8);
      }
    }
  }
  std::cout << "  generated meshes: " << checked << " cases checked, " << equal << " equal to m + M + 2g - 2" << std::endl;
}

TEST_CASE("harmonic, cotangent weights: residual <= 1e-8, spurious extrema reported")
{
  for(const Named_mesh& nm : generated_closed_meshes()) {
    Mesh m = nm.mesh;
    auto f = m.add_property_map<Vertex, double>("v:f", 0.).first;
    for(const std::pair<int, int>& mM : constraint_counts()) {
      const std::vector<Vertex> spread = spread_vertices(m, std::size_t(mM.first + mM.second));
      std::vector<std::pair<Vertex, double> > constraints;
      for(int k = 0; k < mM.first + mM.second; ++k) constraints.emplace_back(spread[std::size_t(k)], k < mM.first ? 0. : 1.);
      const CGAL::Harmonic_function_result r =
          CGAL::compute_harmonic_function(m, f, constraints, CGAL::Laplacian_weights::cotangent);
      const Critical_points c = critical_points(m, values_of(m, f));
      const long spurious = long(c.minima.size() + c.maxima.size()) - long(mM.first + mM.second);
      std::cout << "  " << nm.name << ", m = " << mM.first << ", M = " << mM.second << ": residual "
                << r.relative_residual << ", spurious extrema " << spurious << ", saddle multiplicity "
                << c.saddle_multiplicity << " (minimal " << (mM.first + mM.second + 2 * nm.genus - 2) << ")" << std::endl;
      CHECK(r.relative_residual <= 1e-8);
      CHECK_EQUAL(r.number_of_constrained_vertices, std::size_t(mM.first + mM.second));
      CHECK_EQUAL(r.number_of_free_vertices, num_vertices(m) - std::size_t(mM.first + mM.second));
      // the constraints hold exactly
      for(const auto& cv : constraints) CHECK(f[cv.first] == cv.second);
      // Euler: #min + #max - sum of saddle multiplicities = 2 - 2g, whatever the weights
      CHECK_EQUAL(long(c.minima.size() + c.maxima.size()) - long(c.saddle_multiplicity), long(2 - 2 * nm.genus));
    }
  }
}

TEST_CASE("harmonic far pair on the shared closed meshes")
{
  const std::string dir = test_harness::shared_mesh_dir();
  if(dir.empty()) { std::cout << "  no shared mesh folder: skipped" << std::endl; return; }
  std::ifstream manifest(dir + "/MANIFEST.tsv");
  std::string line;
  std::getline(manifest, line); // header
  std::size_t checked = 0, equal = 0, skipped = 0;
  while(std::getline(manifest, line)) {
    std::vector<std::string> col;
    std::stringstream ss(line);
    std::string cell;
    while(std::getline(ss, cell, '\t')) col.push_back(cell);
    if(col.size() < 8) continue;
    const std::string& file = col[0];
    const long nv = std::atol(col[1].c_str());
    if(col[3] != "1" || col[4] != "0" || col[6] != "yes" || col[7].compare(0, 3, "yes") != 0) continue;
    if(col[5].empty() || col[5].find_first_not_of("0123456789") != std::string::npos) continue;
    if(nv > 50000) continue;
    const int g = std::atoi(col[5].c_str());
    Mesh m;
    if(!CGAL::IO::read_polygon_mesh(dir + "/" + file, m) || num_vertices(m) != std::size_t(nv)) {
      std::cout << "  " << file << ": cannot be read as a consistently oriented Surface_mesh, skipped" << std::endl;
      ++skipped;
      continue;
    }
    auto f = m.add_property_map<Vertex, double>("v:f", 0.).first;
    try {
      const auto t0 = std::chrono::steady_clock::now();
      const auto r = CGAL::compute_harmonic_function_between_far_vertices(m, f, CGAL::Laplacian_weights::mean_value);
      const double t = seconds_since(t0);
      const Critical_points c = critical_points(m, values_of(m, f));
      const bool ok = c.minima == std::vector<std::size_t>{ r.minimum_index } &&
                      c.maxima == std::vector<std::size_t>{ r.maximum_index } &&
                      c.saddle_multiplicity == std::size_t(2 * g);
      ++checked;
      equal += ok;

      const auto t1 = std::chrono::steady_clock::now();
      const auto rc = CGAL::compute_harmonic_function_between_far_vertices(m, f, CGAL::Laplacian_weights::cotangent);
      const double tc = seconds_since(t1);
      const Critical_points cc = critical_points(m, values_of(m, f));
      std::cout << "  " << file << " (" << nv << " vertices, g = " << g << "): mean-value " << c.minima.size() << " min, "
                << c.maxima.size() << " max, saddle multiplicity " << c.saddle_multiplicity << " (expected " << 2 * g
                << "), residual " << r.relative_residual << ", " << t << " s" << (ok ? "" : "  MISMATCH")
                << "; cotangent: residual " << rc.relative_residual << ", spurious extrema "
                << (long(cc.minima.size() + cc.maxima.size()) - 2) << ", saddle multiplicity " << cc.saddle_multiplicity
                << ", " << tc << " s" << std::endl;
      CHECK(ok);
      CHECK(r.relative_residual <= 1e-8);
      CHECK(rc.relative_residual <= 1e-8);
    }
    catch(const CGAL::Reeb_graph_error& e) {
      std::cout << "  " << file << ": skipped (" << e.what() << ")" << std::endl;
      ++skipped;
    }
  }
  std::cout << "  shared meshes: " << checked << " checked, " << equal << " equal (2g saddles, extrema at the far pair), "
            << skipped << " skipped" << std::endl;
  CHECK(checked > 0);
}

TEST_CASE("harmonic: errors and deterministic results")
{
  Mesh m = genus_surface(2, 2);
  auto f = m.add_property_map<Vertex, double>("v:f", 0.).first;
  const std::vector<std::pair<Vertex, double> > none;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function(m, f, none); }, "no constrained vertex"));
  const std::vector<Vertex> a = { Vertex(0) }, b = { Vertex(0) }, empty;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between(m, f, a, b); }, "both"));
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between(m, f, a, empty); }, "no maximum"));
  const std::vector<std::pair<Vertex, double> > twice = { {Vertex(3), 0.}, {Vertex(3), 1.} };
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function(m, f, twice); }, "constrained twice"));
  const std::vector<std::pair<Vertex, double> > bad_vertex = { {Vertex(std::uint32_t(num_vertices(m) + 5)), 0.} };
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function(m, f, bad_vertex); }, "not a vertex"));

  Mesh two = icosphere(1);
  Mesh other = icosphere(1);
  for(Vertex v : vertices(other)) other.point(v) = other.point(v) + Vector(3, 0, 0);
  CGAL::copy_face_graph(other, two);
  auto f2 = two.add_property_map<Vertex, double>("v:f", 0.).first;
  const std::vector<std::pair<Vertex, double> > c2 = { {Vertex(0), 0.}, {Vertex(5), 1.} };
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function(two, f2, c2); }, "contains no constrained vertex"));
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between_far_vertices(two, f2); }, "connected components"));

  Mesh cube;
  CGAL::make_hexahedron(Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                        Point(0, 1, 1), Point(0, 0, 1), Point(1, 0, 1), Point(1, 1, 1), cube);
  auto fc = cube.add_property_map<Vertex, double>("v:f", 0.).first;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between_far_vertices(cube, fc); }, "not a triangle mesh"));

  // a degenerate (zero-area) face: cotangent and mean-value weights refuse it, uniform accepts it
  Mesh d = icosphere(1);
  {
    const auto h = halfedge(*faces(d).begin(), d);
    const Point p = d.point(source(h, d)), q = d.point(target(h, d));
    d.point(target(next(h, d), d)) = CGAL::midpoint(p, q);
  }
  auto fd = d.add_property_map<Vertex, double>("v:f", 0.).first;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between_far_vertices(d, fd, CGAL::Laplacian_weights::mean_value); }, "degenerate"));
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between_far_vertices(d, fd, CGAL::Laplacian_weights::cotangent); }, "degenerate"));
  CHECK(!throws_reeb_graph_error([&] { CGAL::compute_harmonic_function_between_far_vertices(d, fd, CGAL::Laplacian_weights::uniform); }));

  // determinism: two calls, bit-identical values
  for(CGAL::Laplacian_weights w : { CGAL::Laplacian_weights::cotangent, CGAL::Laplacian_weights::mean_value,
                                    CGAL::Laplacian_weights::uniform }) {
    const auto r1 = CGAL::compute_harmonic_function_between_far_vertices(m, f, w);
    const std::vector<double> v1 = values_of(m, f);
    const auto r2 = CGAL::compute_harmonic_function_between_far_vertices(m, f, w);
    CHECK(bit_identical(v1, values_of(m, f)));
    CHECK(r1.minimum == r2.minimum && r1.maximum == r2.maximum);
    CHECK(r1.relative_residual == r2.relative_residual);
    CHECK(f[r1.minimum] == 0. && f[r1.maximum] == 1.);
  }
}

#if defined(REEB_GRAPH_HAS_SPECTRA)

// Independent assembly (per face, textbook formulas) of the cotangent Laplacian and lumped mass.
void reference_cotangent_matrices(const Mesh& m, Eigen::SparseMatrix<double>& L, Eigen::VectorXd& B)
{
  const Eigen::Index n = Eigen::Index(num_vertices(m));
  std::vector<Eigen::Triplet<double> > t;
  B = Eigen::VectorXd::Zero(n);
  for(auto fc : faces(m)) {
    std::size_t c[3];
    int k = 0;
    for(Vertex v : CGAL::vertices_around_face(m.halfedge(fc), m)) c[k++] = std::size_t(v);
    const Point p[3] = { m.point(Vertex(std::uint32_t(c[0]))), m.point(Vertex(std::uint32_t(c[1]))), m.point(Vertex(std::uint32_t(c[2]))) };
    const double area = std::sqrt(CGAL::cross_product(p[1] - p[0], p[2] - p[0]).squared_length()) / 2;
    for(k = 0; k < 3; ++k) {
      B[Eigen::Index(c[k])] += area / 3;
      // the angle at corner k is opposite to the edge (k+1, k+2)
      const Vector u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      const double w = 0.5 * (u * v) / std::sqrt(CGAL::cross_product(u, v).squared_length());
      const Eigen::Index i = Eigen::Index(c[(k + 1) % 3]), j = Eigen::Index(c[(k + 2) % 3]);
      t.emplace_back(i, j, -w); t.emplace_back(j, i, -w); t.emplace_back(i, i, w); t.emplace_back(j, j, w);
    }
  }
  L.resize(n, n);
  L.setFromTriplets(t.begin(), t.end());
}

TEST_CASE("Laplacian eigenfunctions of a unit icosphere: l(l+1), B-orthonormal")
{
  const Mesh m = icosphere(5);   // 10242 vertices
  const double exact[9] = { 0, 2, 2, 2, 6, 6, 6, 6, 6 };
  Eigen::SparseMatrix<double> Lref;
  Eigen::VectorXd Bref;
  reference_cotangent_matrices(m, Lref, Bref);

  for(CGAL::Mass_matrix mass : { CGAL::Mass_matrix::lumped, CGAL::Mass_matrix::mixed_voronoi }) {
    CGAL::Laplacian_eigen_options o;
    o.mass = mass;
    const auto t0 = std::chrono::steady_clock::now();
    const CGAL::Laplacian_eigenpairs ep = CGAL::compute_laplacian_eigenpairs(m, 9, o);
    const double t = seconds_since(t0);
    CHECK_EQUAL(ep.eigenvalues.size(), std::size_t(9));
    std::cout << "  " << (mass == CGAL::Mass_matrix::lumped ? "lumped" : "mixed Voronoi") << " mass (" << num_vertices(m)
              << " vertices, " << t << " s, sigma " << ep.sigma << ", ncv " << ep.krylov_dimension << "): relative errors";
    double worst = 0;
    for(std::size_t k = 0; k < ep.eigenvalues.size() && k < 9; ++k) {
      const double e = k == 0 ? std::abs(ep.eigenvalues[k]) : std::abs(ep.eigenvalues[k] - exact[k]) / exact[k];
      std::cout << " " << (k == 0 ? "|l0| " : "") << e;
      if(k > 0) worst = (std::max)(worst, e);
    }
    std::cout << std::endl;
    CHECK(std::abs(ep.eigenvalues[0]) < 1e-8);
    CHECK(worst <= 0.01);

    // B-orthonormality, with B the mass matrix of the option (lumped: recomputed independently)
    const std::vector<Vertex> by_index(vertices(m).begin(), vertices(m).end());
    const Eigen::VectorXd B = mass == CGAL::Mass_matrix::lumped
        ? Bref
        : RGI::mass_diagonal(m, get(CGAL::vertex_index, m), RGI::double_points(get(CGAL::vertex_point, m), by_index), mass);
    if(mass == CGAL::Mass_matrix::mixed_voronoi) CHECK(std::abs(B.sum() - Bref.sum()) < 1e-9 * Bref.sum());
    const Eigen::MatrixXd& U = ep.eigenvectors;
    const Eigen::MatrixXd G = U.transpose() * B.asDiagonal() * U;
    const double orth = (G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff();
    std::cout << "    max |U^T B U - I| = " << orth;
    CHECK(orth <= 1e-6);
    // eigen-equation residual with the independently assembled cotangent Laplacian
    double res = 0;
    for(Eigen::Index k = 0; k < U.cols(); ++k) {
      const Eigen::VectorXd r = Lref * U.col(k) - ep.eigenvalues[std::size_t(k)] * B.asDiagonal() * U.col(k);
      res = (std::max)(res, r.norm() / (std::max)(1., std::abs(ep.eigenvalues[std::size_t(k)])));
    }
    std::cout << ", max ||L u - l B u|| / max(1, l) = " << res << std::endl;
    CHECK(res <= 1e-6);
  }

  // the standard problem with the graph Laplacian: orthonormal eigenvectors, L u = l u
  {
    CGAL::Laplacian_eigen_options o;
    o.problem = CGAL::Laplacian_eigenproblem::uniform;
    const CGAL::Laplacian_eigenpairs ep = CGAL::compute_laplacian_eigenpairs(m, 9, o);
    const Eigen::MatrixXd& U = ep.eigenvectors;
    const double orth = (U.transpose() * U - Eigen::MatrixXd::Identity(U.cols(), U.cols())).cwiseAbs().maxCoeff();
    Eigen::SparseMatrix<double> Lu(U.rows(), U.rows());
    std::vector<Eigen::Triplet<double> > t;
    for(auto h : halfedges(m)) {
      t.emplace_back(Eigen::Index(target(h, m)), Eigen::Index(source(h, m)), -1.);
      t.emplace_back(Eigen::Index(target(h, m)), Eigen::Index(target(h, m)), 1.);
    }
    Lu.setFromTriplets(t.begin(), t.end());
    double res = 0;
    for(Eigen::Index k = 0; k < U.cols(); ++k)
      res = (std::max)(res, (Lu * U.col(k) - ep.eigenvalues[std::size_t(k)] * U.col(k)).norm());
    std::cout << "  graph Laplacian: eigenvalues";
    for(double l : ep.eigenvalues) std::cout << " " << l;
    std::cout << "; max |U^T U - I| = " << orth << ", max ||L u - l u|| = " << res << std::endl;
    CHECK(std::abs(ep.eigenvalues[0]) < 1e-10);
    CHECK(orth <= 1e-6);
    CHECK(res <= 1e-8);
    // the sphere's symmetry shows in the graph spectrum too: lambda_1 = lambda_2 = lambda_3
    CHECK(std::abs(ep.eigenvalues[3] - ep.eigenvalues[1]) < 1e-6 * ep.eigenvalues[1]);
  }
}

TEST_CASE("Laplacian eigenfunction: values, determinism, errors")
{
  Mesh m = genus_surface(3, 2);
  auto f = m.add_property_map<Vertex, double>("v:f", 0.).first;
  const CGAL::Laplacian_eigenfunction_result r1 = CGAL::compute_laplacian_eigenfunction(m, f, 2);
  const std::vector<double> v1 = values_of(m, f);
  const CGAL::Laplacian_eigenfunction_result r2 = CGAL::compute_laplacian_eigenfunction(m, f, 2);
  CHECK(bit_identical(v1, values_of(m, f)));
  CHECK(r1.eigenvalues == r2.eigenvalues);
  CHECK_EQUAL(r1.eigenvalues.size(), std::size_t(4));
  CHECK(r1.eigenvalue == r1.eigenvalues[2]);
  CHECK(r1.eigenvalues[0] < 1e-8 && r1.eigenvalues[1] > 1e-6);
  std::cout << "  genus-3 surface, eigenvalues";
  for(double l : r1.eigenvalues) std::cout << " " << l;
  const Critical_points c = critical_points(m, v1);
  std::cout << "; eigenfunction 2 has " << c.minima.size() << " minima, " << c.maxima.size() << " maxima, saddle multiplicity "
            << c.saddle_multiplicity << (r1.repeated ? " (repeated eigenvalue)" : "") << std::endl;
  CHECK_EQUAL(long(c.minima.size() + c.maxima.size()) - long(c.saddle_multiplicity), -4L);

  // the same eigenpair from compute_laplacian_eigenpairs()
  const CGAL::Laplacian_eigenpairs ep = CGAL::compute_laplacian_eigenpairs(m, 4);
  double diff = 0;
  for(std::size_t i = 0; i < v1.size(); ++i) diff = (std::max)(diff, std::abs(ep.eigenvectors(Eigen::Index(i), 2) - v1[i]));
  CHECK(diff == 0.);

  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenfunction(m, f, 0); }, "out of range"));
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenfunction(m, f, num_vertices(m) - 1); }, "out of range"));
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenpairs(m, 0); }, "at least 1"));
  CGAL::Laplacian_eigen_options bad;
  bad.sigma = 1.;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenfunction(m, f, 1, bad); }, "sigma"));
  bad.sigma = 0.;
  bad.krylov_dimension = 2;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenfunction(m, f, 1, bad); }, "Krylov"));
  Mesh empty;
  auto fe = empty.add_property_map<Vertex, double>("v:f", 0.).first;
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenfunction(empty, fe, 1); }, "out of range"));
  CHECK(throws_reeb_graph_error([&] { CGAL::compute_laplacian_eigenpairs(empty, 1); }, "empty"));
}

#endif // REEB_GRAPH_HAS_SPECTRA

} // namespace

TEST_CASE("Reeb graphs of a harmonic field and of the first eigenfunction: loops = genus")
{
  for(const Named_mesh& nm : generated_closed_meshes()) {
    Mesh copy = nm.mesh;
    auto f = copy.add_property_map<Vertex, double>("v:f", 0.).first;
    CGAL::compute_harmonic_function_between_far_vertices(copy, f);
    CGAL::Reeb_graph<Mesh> rg;
    CGAL::compute_reeb_graph(copy, f, rg);
    // One minimum, one maximum and 2g simple saddles: 2g + 2 nodes, g loops.
    CHECK_EQUAL(long(CGAL::number_of_loops(rg)), long(nm.genus));
    CHECK_EQUAL(num_vertices(rg), std::size_t(2 * nm.genus + 2));
  }
  Mesh t = torus(64, 32, 1.0, 0.4);
  auto f = t.add_property_map<Vertex, double>("v:f", 0.).first;
  CGAL::compute_laplacian_eigenfunction(t, f, 1);
  CGAL::Reeb_graph<Mesh> rg;
  CGAL::compute_reeb_graph(t, f, rg);
  std::cout << "  torus, first eigenfunction: " << num_vertices(rg) << " nodes, " << CGAL::number_of_loops(rg) << " loops" << std::endl;
  CHECK_EQUAL(CGAL::number_of_loops(rg), 1u);
}

TEST_MAIN()
