// Tests of the test infrastructure itself: the generated meshes (test_meshes.h) and the
// brute-force Reeb graph (reference_reeb_graph.h) that the package's tests compare to.
// The reference is checked against a second, even simpler computation that rebuilds
// every level set from scratch, and against topology (loops == genus, Euler sums).

#include "test_harness.h"
#include "test_meshes.h"
#include "reference_reeb_graph.h"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

using reference::Labelled_multigraph;
using test_meshes::Mesh;
using test_meshes::Triangle;

namespace {

Labelled_multigraph reeb(const Mesh& m, const std::vector<double>& f)
{
  std::vector<Triangle> faces;
  test_meshes::to_soup(m, faces);
  return reference::reeb_graph(m.num_vertices(), faces, f);
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------
// A second reference: the same definition, but every level set is rebuilt from scratch
// with a union-find over all crossed edges, O(n (E + T)). Shares no code with the sweep.

struct Union_find
{
  std::vector<std::size_t> p;
  explicit Union_find(std::size_t n) : p(n) { for(std::size_t i = 0; i < n; ++i) p[i] = i; }
  std::size_t find(std::size_t x) { while(p[x] != x) x = p[x] = p[p[x]]; return x; }
  void unite(std::size_t a, std::size_t b) { p[find(a)] = find(b); }
};

Labelled_multigraph brute_force_reeb_graph(std::size_t n, const std::vector<Triangle>& input,
                                           const std::vector<double>& f)
{
  std::vector<std::pair<double, std::size_t>> keyed;
  for(std::size_t v = 0; v < n; ++v) keyed.push_back({f[v], v});
  std::sort(keyed.begin(), keyed.end()); // (value, index): simulation of simplicity
  std::vector<std::size_t> rank(n), order(n);
  for(std::size_t r = 0; r < n; ++r) { order[r] = keyed[r].second; rank[keyed[r].second] = r; }

  // Edges as (lower, upper) vertex, triangles as their three edges.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_id;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<std::array<std::size_t, 3>> tri_edges;
  auto edge = [&](std::size_t a, std::size_t b) {
    if(rank[a] > rank[b]) std::swap(a, b);
    auto it = edge_id.emplace(std::make_pair(a, b), edges.size()).first;
    if(it->second == edges.size()) edges.push_back({a, b});
    return it->second;
  };
  for(const Triangle& t : input) {
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;
    tri_edges.push_back({edge(t[0], t[1]), edge(t[1], t[2]), edge(t[2], t[0])});
  }
  // Level i lies between ranks i and i+1.
  auto crossed = [&](std::size_t e, std::size_t i) { return rank[edges[e].first] <= i && i < rank[edges[e].second]; };
  auto contours = [&](std::size_t i) {
    Union_find uf(edges.size());
    for(const auto& te : tri_edges) {
      std::size_t c[3], k = 0;
      for(std::size_t e : te) if(crossed(e, i)) c[k++] = e;
      if(k == 2) uf.unite(c[0], c[1]); // k is 0 or 2
    }
    return uf;
  };
  std::vector<std::vector<std::size_t>> incident(n);
  for(std::size_t e = 0; e < edges.size(); ++e) { incident[edges[e].first].push_back(e); incident[edges[e].second].push_back(e); }

  Labelled_multigraph g;
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> last(edges.size(), none); // last node of the contour of each crossed edge
  Union_find below(0);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t v = order[i];
    std::set<std::size_t> D, U;
    Union_find above = i + 1 < n ? contours(i) : Union_find(edges.size());
    std::map<std::size_t, std::size_t> last_of_D;
    for(std::size_t e : incident[v]) {
      if(edges[e].second == v) { D.insert(below.find(e)); last_of_D[below.find(e)] = last[e]; }
      else U.insert(above.find(e));
    }
    if(incident[v].empty()) { below = above; continue; }
    const bool node = !(D.size() == 1 && U.size() == 1);
    if(node) {
      g.nodes.insert(v);
      for(const auto& d : last_of_D) g.arcs.insert({d.second, v});
    }
    // Last nodes just above v: v for the contours of U at a node, inherited otherwise.
    std::vector<std::size_t> next(edges.size(), none);
    std::map<std::size_t, std::size_t> inherited; // contour above -> last node (checked unique)
    for(std::size_t e = 0; e < edges.size(); ++e) {
      if(!crossed(e, i)) continue;
      const std::size_t c = above.find(e);
      std::size_t value;
      if(U.count(c)) value = node ? v : last_of_D.begin()->second;
      else value = last[e]; // e does not touch v, so it was crossed just below v
      auto it = inherited.emplace(c, value).first;
      if(it->second != value) throw std::logic_error("brute force: a contour not touching v changed");
      next[e] = value;
    }
    last.swap(next);
    below = above;
  }
  return g;
}

// Random soups with ties, repeated vertices, duplicates and non-manifold edges.
std::vector<Triangle> random_soup(std::mt19937& rng, std::size_t n, std::size_t count)
{
  std::vector<Triangle> soup;
  for(std::size_t k = 0; k < count; ++k) soup.push_back({rng() % n, rng() % n, rng() % n});
  return soup;
}

std::vector<double> quantized_values(std::mt19937& rng, std::size_t n, unsigned levels)
{
  std::vector<double> f(n);
  for(double& x : f) x = double(rng() % levels);
  return f;
}

// ---------------------------------------------------------------------------------------
// Helpers on graphs

// Nodes sorted by (value, index).
std::vector<std::size_t> nodes_by_value(const Labelled_multigraph& g, const std::vector<double>& f)
{
  std::vector<std::size_t> v(g.nodes.begin(), g.nodes.end());
  std::sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return test_meshes::sos_less(f, a, b); });
  return v;
}

std::size_t arg_extreme(const std::vector<double>& f, bool max)
{
  std::size_t best = 0;
  for(std::size_t i = 1; i < f.size(); ++i)
    if(test_meshes::sos_less(f, best, i) == max) best = i;
  return best;
}

Labelled_multigraph permuted(const Labelled_multigraph& g, const std::vector<std::size_t>& new_of_old)
{
  Labelled_multigraph h;
  for(std::size_t v : g.nodes) h.nodes.insert(new_of_old[v]);
  for(const auto& a : g.arcs) h.arcs.insert({new_of_old[a.first], new_of_old[a.second]});
  return h;
}

// The part of g on the vertex ids [begin, end), shifted to start at 0.
Labelled_multigraph restricted(const Labelled_multigraph& g, std::size_t begin, std::size_t end)
{
  Labelled_multigraph h;
  for(std::size_t v : g.nodes) if(v >= begin && v < end) h.nodes.insert(v - begin);
  for(const auto& a : g.arcs)
    if(a.first >= begin && a.first < end) h.arcs.insert({a.first - begin, a.second - begin});
  return h;
}

std::map<std::size_t, std::size_t> degrees(const Labelled_multigraph& g)
{
  std::map<std::size_t, std::size_t> d;
  for(std::size_t v : g.nodes) d[v] = 0;
  for(const auto& a : g.arcs) { ++d[a.first]; ++d[a.second]; }
  return d;
}

void check_same_as_brute_force(const Mesh& m, const std::vector<double>& f, const std::string& what)
{
  std::vector<Triangle> faces;
  test_meshes::to_soup(m, faces);
  const Labelled_multigraph a = reference::reeb_graph(m.num_vertices(), faces, f);
  const Labelled_multigraph b = brute_force_reeb_graph(m.num_vertices(), faces, f);
  if(a != b) std::cerr << what << ": " << reference::first_difference(a, b) << std::endl;
  CHECK(a == b);
}

} // namespace

// ---------------------------------------------------------------------------------------
// The generated meshes

TEST_CASE("meshes: generators give valid surfaces of the expected topology")
{
  using namespace test_meshes;
  struct Expect { const char* name; Mesh m; std::size_t components, boundary; long genus; };
  std::vector<Expect> cases = {
    {"icosphere(4)", icosphere(4), 1, 0, 0},
    {"torus(32,16)", torus(32, 16), 1, 0, 1},
    {"disk(6)", disk(6), 1, 1, 0},
    {"open_cylinder(16,5)", open_cylinder(16, 5), 1, 2, 0},
    {"disk_with_holes(3,2)", disk_with_holes(3, 2), 1, 4, 0},
    {"disk_with_holes(1,1)", disk_with_holes(1, 1), 1, 2, 0},
    {"several", several_components({icosphere(1), torus(8, 5), disk(2)}), 3, 1, 1},
  };
  for(int g = 0; g <= 6; ++g) cases.push_back({"genus_surface", genus_surface(g, 2), 1, 0, g});
  CHECK_EQUAL(icosphere(4).num_vertices(), std::size_t(2562));
  for(const Expect& e : cases) {
    CHECK(e.m.is_valid(false));
    CHECK_EQUAL(count_components(e.m), e.components);
    CHECK_EQUAL(count_boundary_loops(e.m), e.boundary);
    CHECK_EQUAL(genus(e.m), e.genus);
    for(auto v : e.m.vertices()) CHECK(!e.m.is_isolated(v));
  }
}

TEST_CASE("meshes: outward orientation of the closed generators")
{
  using namespace test_meshes;
  auto volume = [](const Mesh& m) { // > 0 when the faces are oriented outward
    double vol = 0;
    for(auto f : m.faces()) {
      auto h = m.halfedge(f);
      const Point &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
      vol += CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN)) / 6;
    }
    return vol;
  };
  CHECK(volume(icosphere(2)) > 0);
  CHECK(volume(torus(24, 12)) > 0);
  for(int g = 0; g <= 3; ++g) CHECK(volume(genus_surface(g, 1)) > 0);
}

TEST_CASE("meshes: renumber_vertices is a relabelling of the same surface")
{
  using namespace test_meshes;
  const Mesh m = torus(12, 7);
  std::vector<std::size_t> perm;
  const Mesh r = renumber_vertices(m, 5, perm);
  CHECK_EQUAL(r.num_vertices(), m.num_vertices());
  CHECK_EQUAL(r.num_faces(), m.num_faces());
  std::set<std::size_t> image(perm.begin(), perm.end());
  CHECK_EQUAL(image.size(), m.num_vertices());
  for(std::size_t i = 0; i < perm.size(); ++i) CHECK(m.point(Vertex(i)) == r.point(Vertex(perm[i])));
  // Same faces up to the permutation and a cyclic rotation.
  std::vector<Triangle> fm, fr;
  to_soup(m, fm);
  to_soup(r, fr);
  auto canonical = [](Triangle t) { std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end()); return t; };
  std::set<Triangle> a, b;
  for(const Triangle& t : fm) a.insert(canonical({perm[t[0]], perm[t[1]], perm[t[2]]}));
  for(const Triangle& t : fr) b.insert(canonical(t));
  CHECK(a == b);
  std::vector<std::size_t> perm2;
  renumber_vertices(m, 5, perm2);
  CHECK(perm == perm2); // deterministic
}

TEST_CASE("meshes: random_values is deterministic and in [0,1)")
{
  const Mesh m = test_meshes::icosphere(2);
  const std::vector<double> a = test_meshes::random_values(m, 7), b = test_meshes::random_values(m, 7),
                            c = test_meshes::random_values(m, 8);
  CHECK(a == b);
  CHECK(a != c);
  double lo = 1, hi = 0, sum = 0;
  for(double x : a) { lo = std::min(lo, x); hi = std::max(hi, x); sum += x; }
  CHECK(lo >= 0 && hi < 1);
  CHECK(std::abs(sum / a.size() - 0.5) < 0.05);
  // The first value for seed 7, pinned so that a platform difference shows up here.
  std::mt19937 rng(7);
  const std::uint32_t x = rng() >> 5, y = rng() >> 6;
  CHECK_EQUAL(a[0], (x * 67108864.0 + y) / 9007199254740992.0);
}

TEST_CASE("meshes: link Euler sum equals V - E + F")
{
  using namespace test_meshes;
  std::vector<std::pair<std::string, Mesh>> meshes = {
    {"icosphere(3)", icosphere(3)}, {"torus(30,14)", torus(30, 14)}, {"disk(7)", disk(7)},
    {"open_cylinder(12,6)", open_cylinder(12, 6)}, {"disk_with_holes(2,3)", disk_with_holes(2, 3)}};
  for(int g = 0; g <= 5; ++g) meshes.push_back({"genus_surface(" + std::to_string(g) + ")", genus_surface(g, 2)});
  for(const auto& nm : meshes) {
    const Mesh& m = nm.second;
    const long chi = euler_characteristic(m);
    std::vector<std::vector<double>> fields = {height_values(m, 0.3, 0.5, 0.81), height_values(m, 1, 0, 0),
                                               std::vector<double>(m.num_vertices(), 1.0)};
    for(unsigned seed = 1; seed <= 3; ++seed) fields.push_back(random_values(m, seed));
    for(const auto& f : fields) {
      const long sum = link_euler_sum(m, f);
      if(sum != chi) std::cerr << nm.first << ": link Euler sum " << sum << " vs chi " << chi << std::endl;
      CHECK_EQUAL(sum, chi);
    }
  }
  // The monkey saddle really is a multiplicity-2 saddle.
  std::vector<double> f;
  const Mesh m = monkey_saddle_disk(6, f);
  CHECK_EQUAL(f[0], 0.0);
  CHECK_EQUAL(link_sign_changes(m, f, Vertex(0)), 6);
}

TEST_CASE("meshes: genus surfaces have few critical points for a generic height")
{
  for(int g = 0; g <= 6; ++g) {
    const Mesh m = test_meshes::genus_surface(g, 3);
    const test_meshes::Critical_counts c = test_meshes::critical_counts(m, test_meshes::height_values(m, 0.3, 0.5, 0.81));
    std::cout << "  genus_surface(" << g << ", 3): " << m.num_vertices() << " vertices, " << c.minima << " min, "
              << c.saddles << " saddles (multiplicity " << c.saddle_multiplicity << "), " << c.maxima << " max"
              << std::endl;
    CHECK_EQUAL(c.euler_sum(), 2 - 2 * g);
    CHECK(c.minima + c.maxima + c.saddles <= 2 + 2 * g + 4); // ideal: 1 + 2g + 1
  }
}

// ---------------------------------------------------------------------------------------
// The reference against the brute force

TEST_CASE("reference: agrees with the from-scratch brute force on meshes")
{
  using namespace test_meshes;
  std::vector<double> monkey;
  const std::vector<std::pair<std::string, Mesh>> meshes = {
    {"icosphere(1)", icosphere(1)}, {"icosphere(2)", icosphere(2)}, {"torus(10,6)", torus(10, 6)},
    {"torus(16,9)", torus(16, 9)}, {"genus_surface(2,1)", genus_surface(2, 1)}, {"genus_surface(3,1)", genus_surface(3, 1)},
    {"disk(4)", disk(4)}, {"disk_with_holes(2,2)", disk_with_holes(2, 2)}, {"open_cylinder(8,4)", open_cylinder(8, 4)},
    {"monkey_saddle_disk(4)", monkey_saddle_disk(4, monkey)},
    {"several", several_components({icosphere(1), torus(7, 5), disk(2)})}};
  for(const auto& nm : meshes) {
    const Mesh& m = nm.second;
    check_same_as_brute_force(m, height_values(m, 0.3, 0.5, 0.81), nm.first + " height");
    check_same_as_brute_force(m, height_values(m, 0, 0, 1), nm.first + " height z");
    check_same_as_brute_force(m, std::vector<double>(m.num_vertices(), 0.0), nm.first + " constant");
    for(unsigned seed = 1; seed <= 6; ++seed)
      check_same_as_brute_force(m, random_values(m, seed), nm.first + " random " + std::to_string(seed));
  }
  check_same_as_brute_force(meshes[9].second, monkey, "monkey saddle");
}

TEST_CASE("reference: agrees with the brute force on random soups with ties")
{
  // Arbitrary 2-complexes: non-manifold edges and vertices, repeated vertices, duplicate
  // triangles, unused vertices, and values with many ties.
  std::mt19937 rng(2024);
  int compared = 0;
  for(int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 3 + rng() % 30, count = 1 + rng() % (2 * n);
    const std::vector<Triangle> soup = random_soup(rng, n, count);
    const std::vector<double> f = quantized_values(rng, n, 1 + rng() % 6);
    const Labelled_multigraph a = reference::reeb_graph(n, soup, f), b = brute_force_reeb_graph(n, soup, f);
    if(a != b) std::cerr << "soup trial " << trial << ": " << reference::first_difference(a, b) << std::endl;
    CHECK(a == b);
    ++compared;
  }
  CHECK_EQUAL(compared, 400);
}

TEST_CASE("reference: small hand-made complexes")
{
  auto graph = [](std::size_t n, std::vector<Triangle> t, std::vector<double> f) { return reference::reeb_graph(n, t, f); };
  auto arcs = [](std::initializer_list<std::pair<std::size_t, std::size_t>> a) {
    return std::multiset<std::pair<std::size_t, std::size_t>>(a);
  };
  // A book of 3 pages on the spine 0-1, spine spanning the whole range: one contour
  // (a tripod) all the way, so only the extremes are nodes.
  Labelled_multigraph g = graph(5, {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}}, {0, 3, 1, 2, 2.5});
  CHECK(g.nodes == std::set<std::size_t>({0, 1}));
  CHECK(g.arcs == arcs({{0, 1}}));
  // The same book with the spine low: the pages separate above vertex 1.
  g = graph(5, {{0, 1, 2}, {0, 1, 3}, {0, 1, 4}}, {0, 1, 2, 3, 4});
  CHECK(g.nodes == std::set<std::size_t>({0, 1, 2, 3, 4}));
  CHECK(g.arcs == arcs({{0, 1}, {1, 2}, {1, 3}, {1, 4}}));
  // A bowtie: the contour of the first triangle ends where that of the second starts,
  // at one point: the quotient is a path, vertex 2 is not a node.
  g = graph(5, {{0, 1, 2}, {2, 3, 4}}, {0, 1, 2, 3, 4});
  CHECK(g.nodes == std::set<std::size_t>({0, 4}));
  CHECK(g.arcs == arcs({{0, 4}}));
  // Triangles with a repeated vertex are skipped; unused vertices are never nodes.
  g = graph(6, {{0, 1, 2}, {1, 1, 3}, {2, 4, 4}}, {0, 1, 2, 3, 4, 5});
  CHECK(g.nodes == std::set<std::size_t>({0, 2}));
  CHECK(g.arcs == arcs({{0, 2}}));
  // Constant values: order by index.
  g = graph(3, {{2, 0, 1}}, {7, 7, 7});
  CHECK(g.arcs == arcs({{0, 2}}));
  // Two components.
  g = graph(6, {{0, 1, 2}, {3, 4, 5}}, {0, 1, 2, 5, 4, 3});
  CHECK(g.arcs == arcs({{0, 2}, {5, 3}}));
  CHECK_EQUAL(g.components(), std::size_t(2));
  CHECK_EQUAL(g.loops(), std::size_t(0));
  // Empty input, and input errors.
  CHECK(graph(0, {}, {}) == Labelled_multigraph());
  CHECK(graph(4, {}, {1, 2, 3, 4}) == Labelled_multigraph());
  bool thrown = false;
  try { graph(3, {{0, 1, 2}}, {0, 1}); } catch(const std::invalid_argument&) { thrown = true; }
  CHECK(thrown);
  thrown = false;
  try { graph(3, {{0, 1, 3}}, {0, 1, 2}); } catch(const std::invalid_argument&) { thrown = true; }
  CHECK(thrown);
  // first_difference and the dump
  Labelled_multigraph a = graph(3, {{0, 1, 2}}, {0, 1, 2}), b = a;
  CHECK_EQUAL(reference::first_difference(a, b), std::string());
  b.arcs.insert({0, 2});
  CHECK(reference::first_difference(a, b).find("multiplicity 1 in the first graph and 2") != std::string::npos);
  std::ostringstream os;
  os << b;
  CHECK_EQUAL(os.str(), std::string("2 nodes {0 2}, 2 arcs {0->2 x2}"));
}

// ---------------------------------------------------------------------------------------
// The reference against topology

TEST_CASE("reference: sphere with a height function is one arc")
{
  const Mesh m = test_meshes::icosphere(4);
  for(const auto& d : std::vector<std::array<double, 3>>{{0.3, 0.5, 0.81}, {1, 0, 0}, {0, 0, 1}}) {
    const std::vector<double> f = test_meshes::height_values(m, d[0], d[1], d[2]);
    const Labelled_multigraph g = reeb(m, f);
    CHECK_EQUAL(g.nodes.size(), std::size_t(2));
    CHECK_EQUAL(g.arcs.size(), std::size_t(1));
    CHECK(g.arcs.count({arg_extreme(f, false), arg_extreme(f, true)}) == 1);
  }
}

TEST_CASE("reference: upright torus has min, two saddles, max and a double arc")
{
  const Mesh m = test_meshes::torus(48, 24); // axis about z, height along x
  const std::vector<double> f = test_meshes::height_values(m, 1, 0, 0);
  const Labelled_multigraph g = reeb(m, f);
  CHECK_EQUAL(g.nodes.size(), std::size_t(4));
  const std::vector<std::size_t> n = nodes_by_value(g, f);
  if(n.size() == 4) {
    const std::multiset<std::pair<std::size_t, std::size_t>> expected = {{n[0], n[1]}, {n[1], n[2]}, {n[1], n[2]}, {n[2], n[3]}};
    CHECK(g.arcs == expected);
    CHECK_EQUAL(n[0], arg_extreme(f, false));
    CHECK_EQUAL(n[3], arg_extreme(f, true));
  }
  CHECK_EQUAL(g.loops(), std::size_t(1));
}

TEST_CASE("reference: genus-g surfaces with a generic height have g loops")
{
  for(int g = 0; g <= 6; ++g) {
    const Mesh m = test_meshes::genus_surface(g, 3);
    const std::vector<double> f = test_meshes::height_values(m, 0.3, 0.5, 0.81);
    const Labelled_multigraph rg = reeb(m, f);
    std::cout << "  genus " << g << ": " << rg.nodes.size() << " nodes, " << rg.arcs.size() << " arcs" << std::endl;
    CHECK_EQUAL(rg.loops(), std::size_t(g));
    CHECK_EQUAL(rg.components(), std::size_t(1));
  }
}

// On a closed orientable surface, loops = genus - (1/2) sum over vertices of
// (k + 1 - degree), k = half the sign changes of the link (k = 0 at extrema) and degree
// = 2 for a vertex that is not a node: loops = c + (1/2) sum (degree - 2) counts arcs and
// nodes, genus = c + (1/2) sum (k - 1) is the Euler characteristic read from the links.
// Simple saddles (k = 2) always split or merge a contour on an orientable surface, so
// only multi-saddles (k >= 3) can lose loops, by joining again contours they split.
// Checks all this; returns the number of vertices that lose loops, adds multi-saddles.
int check_loops_vs_genus(const Mesh& m, const std::vector<double>& f, const Labelled_multigraph& rg,
                         int& multi_saddles)
{
  const long g = test_meshes::genus(m);
  const std::map<std::size_t, std::size_t> deg = degrees(rg);
  long lost = 0;
  int lossy_vertices = 0;
  for(test_meshes::Vertex v : m.vertices()) {
    const long k = test_meshes::link_sign_changes(m, f, v) / 2;
    const auto it = deg.find(std::size_t(v));
    const long d = it == deg.end() ? 2 : long(it->second);
    if(k == 0) CHECK_EQUAL(d, 1L);
    if(k == 1) CHECK(it == deg.end());
    if(k == 2) CHECK_EQUAL(d, 3L);
    if(k >= 3) {
      ++multi_saddles;
      CHECK(d >= 2 && d <= k + 1);
      CHECK_EQUAL((k + 1 - d) % 2, 0L);
    }
    lost += k + 1 - d;
    lossy_vertices += (k + 1 - d) > 0;
  }
  CHECK_EQUAL(long(rg.loops()), g - lost / 2);
  CHECK(long(rg.loops()) <= g);
  return lossy_vertices;
}

TEST_CASE("reference: random fields on closed surfaces, loops vs genus")
{
  using namespace test_meshes;
  const std::vector<std::pair<std::string, Mesh>> meshes = {
    {"torus(24,12)", torus(24, 12)}, {"torus(60,30)", torus(60, 30)}, {"genus_surface(3,2)", genus_surface(3, 2)},
    {"genus_surface(3,3)", genus_surface(3, 3)}};
  for(const auto& nm : meshes) {
    const Mesh& m = nm.second;
    const long g = genus(m);
    int short_seeds = 0, multi_saddles = 0;
    for(unsigned seed = 1; seed <= 20; ++seed) {
      const std::vector<double> f = random_values(m, seed);
      const Labelled_multigraph rg = reeb(m, f);
      const int lossy = check_loops_vs_genus(m, f, rg, multi_saddles);
      if(long(rg.loops()) < g) {
        ++short_seeds;
        std::cout << "  " << nm.first << " seed " << seed << ": loops " << rg.loops() << " < genus " << g << ", "
                  << lossy << " multi-saddle(s) joining what they split" << std::endl;
      }
      CHECK_EQUAL(long(rg.loops()) < g, lossy > 0);
    }
    std::cout << "  " << nm.first << ": " << short_seeds << " of 20 seeds with loops < genus; "
              << multi_saddles << " multi-saddles in all" << std::endl;
  }
}

TEST_CASE("reference: a multi-saddle can lose the loop (7-vertex torus, all orders)")
{
  // Moebius' 7-vertex torus: triangles {i, i+1, i+3} and {i, i+3, i+2} mod 7, every
  // vertex of degree 6. chi = 0 = 1 (min) + 1 (max) - 2: either two simple saddles,
  // or one monkey saddle. In the latter case the monkey saddle can split the contour
  // and merge it again at once, and the quotient Reeb graph has no loop at all.
  Mesh m;
  for(int i = 0; i < 7; ++i) m.add_vertex(test_meshes::Point(i, 0, 0));
  for(int i = 0; i < 7; ++i) {
    auto v = [&](int k) { return test_meshes::Vertex((i + k) % 7); };
    CHECK(m.add_face(v(0), v(3), v(1)) != Mesh::null_face());
    CHECK(m.add_face(v(0), v(2), v(3)) != Mesh::null_face());
  }
  CHECK_EQUAL(test_meshes::genus(m), 1L);
  std::vector<Triangle> faces;
  test_meshes::to_soup(m, faces);
  std::vector<std::size_t> order = {0, 1, 2, 3, 4, 5, 6};
  int losing = 0, total = 0, multi_saddles = 0;
  do {
    std::vector<double> f(7);
    for(std::size_t i = 0; i < 7; ++i) f[order[i]] = double(i);
    const Labelled_multigraph rg = reference::reeb_graph(7, faces, f);
    CHECK(rg == brute_force_reeb_graph(7, faces, f));
    const int lossy = check_loops_vs_genus(m, f, rg, multi_saddles);
    CHECK_EQUAL(rg.loops() == 0, lossy == 1);
    losing += rg.loops() == 0;
    ++total;
  } while(std::next_permutation(order.begin(), order.end()));
  std::cout << "  " << losing << " of " << total << " vertex orders lose the loop (" << multi_saddles
            << " with a monkey saddle)" << std::endl;
  CHECK_EQUAL(total, 5040);
  CHECK_EQUAL(losing, 504);
}

TEST_CASE("reference: disk with a linear function is one arc")
{
  const Mesh m = test_meshes::disk(10);
  for(const auto& d : std::vector<std::array<double, 2>>{{1, 0.37}, {0, 1}, {-0.6, 0.8}}) {
    const std::vector<double> f = test_meshes::height_values(m, d[0], d[1], 0);
    const Labelled_multigraph g = reeb(m, f);
    CHECK_EQUAL(g.nodes.size(), std::size_t(2));
    CHECK_EQUAL(g.arcs.size(), std::size_t(1));
    CHECK(g.arcs.count({arg_extreme(f, false), arg_extreme(f, true)}) == 1);
  }
}

TEST_CASE("reference: planar domains with holes and tubes")
{
  using namespace test_meshes;
  for(int holes = 0; holes <= 3; ++holes) {
    const Mesh m = disk_with_holes(holes, 4);
    const Labelled_multigraph g = reeb(m, height_values(m, 1, 0.37, 0));
    CHECK_EQUAL(g.loops(), std::size_t(holes));
    CHECK_EQUAL(g.nodes.size(), std::size_t(2 + 2 * holes)); // a split and a merge per hole
  }
  const Mesh tube = open_cylinder(24, 8); // axis about z: x is across the tube
  const Labelled_multigraph g = reeb(tube, height_values(tube, 1, 0, 0));
  CHECK_EQUAL(g.loops(), std::size_t(1));
  CHECK_EQUAL(g.nodes.size(), std::size_t(4));
  const Labelled_multigraph along = reeb(tube, height_values(tube, 0, 0, 1));
  CHECK_EQUAL(along.loops(), std::size_t(0));
}

TEST_CASE("reference: several components give one sub-graph each")
{
  using namespace test_meshes;
  const std::vector<Mesh> parts = {icosphere(2), torus(16, 8), genus_surface(2, 2), disk(3)};
  const Mesh all = several_components(parts);
  const Labelled_multigraph g = reeb(all, height_values(all, 0.3, 0.5, 0.81));
  CHECK_EQUAL(g.components(), parts.size());
  CHECK_EQUAL(g.loops(), std::size_t(0 + 1 + 2 + 0));
  std::size_t begin = 0;
  for(const Mesh& p : parts) {
    const std::size_t end = begin + p.num_vertices();
    for(const auto& a : g.arcs) CHECK((a.first >= begin && a.first < end) == (a.second >= begin && a.second < end));
    // Translation along x shifts the height by a constant: same order, same graph.
    const Labelled_multigraph alone = reeb(p, height_values(p, 0.3, 0.5, 0.81));
    const Labelled_multigraph part = restricted(g, begin, end);
    if(part != alone) std::cerr << reference::first_difference(part, alone) << std::endl;
    CHECK(part == alone);
    begin = end;
  }
}

TEST_CASE("reference: graph is invariant under vertex renumbering")
{
  using namespace test_meshes;
  const std::vector<Mesh> meshes = {icosphere(3), torus(30, 12), genus_surface(2, 2), disk_with_holes(2, 3)};
  for(const Mesh& m : meshes)
    for(unsigned seed = 1; seed <= 3; ++seed) {
      std::vector<std::size_t> perm;
      const Mesh r = renumber_vertices(m, seed, perm);
      for(const std::vector<double>& f : {random_values(m, seed), height_values(m, 0.3, 0.5, 0.81)}) {
        std::vector<double> fr(f.size());
        for(std::size_t i = 0; i < f.size(); ++i) fr[perm[i]] = f[i];
        const Labelled_multigraph expected = permuted(reeb(m, f), perm), got = reeb(r, fr);
        if(expected != got) std::cerr << reference::first_difference(expected, got) << std::endl;
        CHECK(expected == got);
      }
    }
}

TEST_CASE("reference: constant function is the index order")
{
  using namespace test_meshes;
  const std::vector<std::pair<Mesh, long>> meshes = {{icosphere(3), 0}, {torus(20, 10), 1}, {genus_surface(2, 2), 2},
                                                     {disk(5), 0}, {disk_with_holes(2, 2), 0}};
  for(const auto& mg : meshes) {
    const Mesh& m = mg.first;
    std::vector<double> index(m.num_vertices());
    for(std::size_t i = 0; i < index.size(); ++i) index[i] = double(i);
    const Labelled_multigraph g = reeb(m, std::vector<double>(m.num_vertices(), 3.5));
    CHECK(g == reeb(m, index));
    CHECK(!g.nodes.empty());
    CHECK(long(g.loops()) <= std::max(mg.second, long(count_boundary_loops(m)) - 1));
    CHECK_EQUAL(g.components(), std::size_t(1));
  }
}

TEST_CASE("reference: monkey saddle on a disk")
{
  // The origin (vertex 0) has 6 sign changes in its link. On a disk the three negative
  // sectors are separate contours just below 0 and the three positive sectors separate
  // contours just above: the quotient has a node of degree 6 (3 arcs down, 3 up), each
  // sector ending in one boundary extremum. (On a closed surface the sectors could be
  // joined elsewhere and the degree be lower.)
  std::vector<double> f;
  const Mesh m = test_meshes::monkey_saddle_disk(8, f);
  CHECK_EQUAL(test_meshes::link_sign_changes(m, f, test_meshes::Vertex(0)), 6);
  const Labelled_multigraph g = reeb(m, f);
  std::cout << "  monkey saddle disk: " << g << std::endl;
  CHECK(g.nodes.count(0) == 1);
  std::size_t down = 0, up = 0;
  for(const auto& a : g.arcs) { down += a.second == 0; up += a.first == 0; }
  CHECK_EQUAL(down, std::size_t(3));
  CHECK_EQUAL(up, std::size_t(3));
  CHECK_EQUAL(g.nodes.size(), std::size_t(7));
  CHECK_EQUAL(g.loops(), std::size_t(0));
}

// ---------------------------------------------------------------------------------------
// Real meshes and timings

namespace {

struct Manifest_row { std::string file; std::size_t vertices, components, boundary_loops; std::string genus, manifold; };

std::vector<Manifest_row> read_manifest(const std::string& dir)
{
  std::vector<Manifest_row> rows;
  std::ifstream in(dir + "/MANIFEST.tsv");
  std::string line;
  std::getline(in, line); // header: file V F components boundary_loops genus manifold ...
  while(std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for(std::string cell; std::getline(ss, cell, '\t');) c.push_back(cell);
    if(c.size() < 7) continue;
    rows.push_back({c[0], std::stoul(c[1]), std::stoul(c[3]), std::stoul(c[4]), c[5], c[6]});
  }
  return rows;
}

bool is_closed_manifold_with_genus(const Manifest_row& r, long& g)
{
  if(r.manifold != "yes" || r.boundary_loops != 0 || r.components != 1) return false;
  if(r.genus.empty() || r.genus.find_first_not_of("0123456789") != std::string::npos) return false;
  g = std::stol(r.genus);
  return true;
}

} // namespace

TEST_CASE("reference: shared closed meshes with a height have genus loops")
{
  const std::string dir = test_harness::shared_mesh_dir();
  if(dir.empty()) { std::cout << "  note: no shared meshes found, skipped" << std::endl; return; }
  int tested = 0;
  for(const Manifest_row& r : read_manifest(dir)) {
    long g;
    if(r.vertices > 10000 || !is_closed_manifold_with_genus(r, g)) continue;
    Mesh m;
    CHECK(test_meshes::read_off(dir + "/" + r.file, m));
    CHECK_EQUAL(m.num_vertices(), r.vertices);
    CHECK_EQUAL(test_meshes::genus(m), g);
    const std::vector<double> f = test_meshes::height_values(m, 0.3, 0.5, 0.81);
    const auto t0 = std::chrono::steady_clock::now();
    const Labelled_multigraph rg = reeb(m, f);
    const double s = seconds_since(t0);
    std::cout << "  " << r.file << ": V " << m.num_vertices() << ", genus " << g << ", " << rg.nodes.size()
              << " nodes, loops " << rg.loops() << " (" << s << " s)" << std::endl;
    CHECK_EQUAL(long(rg.loops()), g);
    CHECK_EQUAL(test_meshes::link_euler_sum(m, f), test_meshes::euler_characteristic(m));
    ++tested;
  }
  CHECK(tested > 0);
}

TEST_CASE("reference: agrees with the brute force on the shared non-manifold soups")
{
  const std::string dir = test_harness::shared_mesh_dir();
  if(dir.empty()) { std::cout << "  note: no shared meshes found, skipped" << std::endl; return; }
  int tested = 0;
  for(const Manifest_row& r : read_manifest(dir)) {
    if(r.manifold == "yes" || r.vertices > 5000) continue; // the brute force is quadratic
    std::vector<test_meshes::Point> points;
    std::vector<Triangle> soup;
    CHECK(test_meshes::read_soup(dir + "/" + r.file, points, soup));
    std::vector<double> height(points.size());
    for(std::size_t i = 0; i < points.size(); ++i) height[i] = 0.3 * points[i].x() + 0.5 * points[i].y() + 0.81 * points[i].z();
    std::mt19937 rng(3);
    for(const std::vector<double>& f : {height, quantized_values(rng, points.size(), 1000)}) {
      const Labelled_multigraph a = reference::reeb_graph(points.size(), soup, f);
      const Labelled_multigraph b = brute_force_reeb_graph(points.size(), soup, f);
      if(a != b) std::cerr << r.file << ": " << reference::first_difference(a, b) << std::endl;
      CHECK(a == b);
      std::cout << "  " << r.file << ": " << a.nodes.size() << " nodes, " << a.components() << " components, loops "
                << a.loops() << std::endl;
    }
    ++tested;
  }
  CHECK(tested > 0);
}

// AddressSanitizer (scripts/sanitize.sh) makes the code about 2-3x slower: budgets x 4 there.
#if defined(__SANITIZE_ADDRESS__)
constexpr double sanitizer_slowdown = 4;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr double sanitizer_slowdown = 4;
#else
constexpr double sanitizer_slowdown = 1;
#endif
#else
constexpr double sanitizer_slowdown = 1;
#endif

TEST_CASE("reference: timing on large meshes")
{
  using namespace test_meshes;
  // The budget is on CPU time: wall time on a shared, loaded machine says little.
  auto time = [](const std::string& what, const Mesh& m, const std::vector<double>& f, double budget) {
    budget *= sanitizer_slowdown;
    std::vector<Triangle> faces;
    to_soup(m, faces);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const Labelled_multigraph g = reference::reeb_graph(m.num_vertices(), faces, f);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC, wall = seconds_since(t0);
    std::cout << "  " << what << ": V " << m.num_vertices() << ", " << g.nodes.size() << " nodes, loops "
              << g.loops() << ", " << cpu << " s cpu (" << wall << " s wall)" << std::endl;
    CHECK(cpu < budget);
    return g;
  };
  const Mesh sphere = icosphere(6);
  time("icosphere(6) random", sphere, random_values(sphere, 1), 1.0);
  time("icosphere(6) height", sphere, height_values(sphere, 0.3, 0.5, 0.81), 1.0);
  const Mesh t = torus(250, 200);
  const Labelled_multigraph gt = time("torus(250,200) random", t, random_values(t, 1), 1.0);
  CHECK(gt.loops() <= 1);
  const Mesh g6 = genus_surface(6, 4);
  CHECK_EQUAL(time("genus_surface(6,4) height", g6, height_values(g6, 0.3, 0.5, 0.81), 1.0).loops(), std::size_t(6));

  // The large shared meshes take seconds just to parse: only on request.
  const std::string dir = test_harness::shared_mesh_dir();
  if(dir.empty() || !std::getenv("REEB_GRAPH_TIMING")) {
    std::cout << "  note: set REEB_GRAPH_TIMING=1 to time the large shared meshes too" << std::endl;
    return;
  }
  for(const Manifest_row& r : read_manifest(dir)) {
    long g;
    if(r.vertices <= 10000 || !is_closed_manifold_with_genus(r, g)) continue;
    Mesh m;
    if(!read_off(dir + "/" + r.file, m)) { std::cout << "  cannot read " << r.file << std::endl; continue; }
    const Labelled_multigraph gh = time(r.file + " height", m, height_values(m, 0.3, 0.5, 0.81), 5.0);
    time(r.file + " random", m, random_values(m, 1), 5.0);
    if(long(gh.loops()) != g) std::cout << "  note: " << r.file << " height loops " << gh.loops() << " vs genus " << g << std::endl;
  }
}

TEST_MAIN()
