// Tests of Reeb_graph_persistence.h: persistence pairs (checked against an independent
// extended-persistence matrix reduction) and simplification by persistence (noisy meshes give
// back the graph of the smooth function; invariants; segmentation stays consistent).

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/Reeb_graph_persistence.h>
#include <CGAL/Reeb_graph/function_simplification.h>

#include "test_harness.h"
#include "test_meshes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

using test_meshes::Mesh;
using test_meshes::Point;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Reeb_graph<Mesh> Graph;
typedef CGAL::Reeb_graph_segmentation<Point> Segmentation;
typedef CGAL::Critical_point_type Type;
typedef CGAL::Reeb_graph_pair_kind Kind;

namespace {

// ------------------------------------------------------------------------------------------
// Computing graphs

void compute(Mesh& m, const std::vector<double>& values, Graph& rg, Segmentation* seg)
{
  auto f = m.add_property_map<vertex_descriptor, double>("v:test_f", 0.).first;
  for(vertex_descriptor v : vertices(m)) f[v] = values[std::size_t(v)];
  if(seg != nullptr) CGAL::compute_reeb_graph(m, f, rg, CGAL::parameters::segmentation(seg));
  else CGAL::compute_reeb_graph(m, f, rg);
  m.remove_property_map(f);
}

double range_of(const std::vector<double>& f)
{
  return *std::max_element(f.begin(), f.end()) - *std::min_element(f.begin(), f.end());
}

// f + uniform noise in [-amplitude, amplitude] (amplitude as a fraction of the range of f).
std::vector<double> noisy(const Mesh& m, const std::vector<double>& f, double amplitude, unsigned seed)
{
  const std::vector<double> r = test_meshes::random_values(m, seed);
  const double a = amplitude * range_of(f);
  std::vector<double> out(f.size());
  for(std::size_t i = 0; i < f.size(); ++i) out[i] = f[i] + a * (2 * r[i] - 1);
  return out;
}

struct Counts
{
  std::size_t minima = 0, maxima = 0, saddles = 0, nodes = 0, arcs = 0, loops = 0;
  bool operator==(const Counts& o) const
  {
    return std::tie(minima, maxima, saddles, nodes, arcs, loops) ==
           std::tie(o.minima, o.maxima, o.saddles, o.nodes, o.arcs, o.loops);
  }
};

std::ostream& operator<<(std::ostream& os, const Counts& c)
{
  return os << "{min " << c.minima << ", max " << c.maxima << ", saddles " << c.saddles << ", nodes " << c.nodes
            << ", arcs " << c.arcs << ", loops " << c.loops << "}";
}

Counts counts(const Graph& rg)
{
  Counts c;
  for(auto v : CGAL::make_range(vertices(rg))) {
    if(rg[v].type == Type::minimum) ++c.minima;
    else if(rg[v].type == Type::maximum) ++c.maxima;
    else if(rg[v].type == Type::saddle) ++c.saddles;
  }
  c.nodes = num_vertices(rg);
  c.arcs = num_edges(rg);
  c.loops = CGAL::number_of_loops(rg);
  return c;
}

// A canonical form of the graph: nodes and arcs by vertex index.
struct Canonical
{
  std::set<std::tuple<std::size_t, int, double> > nodes;
  std::multiset<std::pair<std::size_t, std::size_t> > arcs;
  bool operator==(const Canonical& o) const { return nodes == o.nodes && arcs == o.arcs; }
};

Canonical canonical(const Graph& rg)
{
  Canonical c;
  for(auto v : CGAL::make_range(vertices(rg))) c.nodes.insert({rg[v].vertex_index, int(rg[v].type), rg[v].value});
  for(auto e : CGAL::make_range(edges(rg)))
    c.arcs.insert({rg[source(e, rg)].vertex_index, rg[target(e, rg)].vertex_index});
  return c;
}

// ------------------------------------------------------------------------------------------
// Invariants

// `default_order`: the arcs go up in the default vertex order (ties by increasing index);
// otherwise only by value.
void check_graph(const Graph& rg, const std::string& what, bool default_order = true)
{
  const int before = test_harness::failures_in_case();
  std::vector<bool> patch_seen(num_edges(rg), false);
  for(auto v : CGAL::make_range(vertices(rg))) {
    const std::size_t in = in_degree(v, rg), out = out_degree(v, rg);
    CHECK(!(in == 1 && out == 1));
    switch(rg[v].type) {
      case Type::minimum: CHECK_EQUAL(in, 0u); CHECK_EQUAL(out, 1u); break;
      case Type::maximum: CHECK_EQUAL(in, 1u); CHECK_EQUAL(out, 0u); break;
      case Type::saddle: CHECK(in >= 1); CHECK(out >= 1); CHECK(in + out >= 3); break;
      default: CHECK(false);
    }
  }
  for(auto e : CGAL::make_range(edges(rg))) {
    const auto s = source(e, rg), t = target(e, rg);
    CHECK(rg[s].value < rg[t].value ||
          (rg[s].value == rg[t].value && (!default_order || rg[s].vertex_index < rg[t].vertex_index)));
    CHECK(rg[e].patch < num_edges(rg));
    if(rg[e].patch < num_edges(rg)) { CHECK(!patch_seen[rg[e].patch]); patch_seen[rg[e].patch] = true; }
    CHECK(rg[e].embedding.size() >= 2);
    if(rg[e].embedding.size() >= 2) {
      CHECK(rg[e].embedding.front() == rg[s].point);
      CHECK(rg[e].embedding.back() == rg[t].point);
    }
  }
  if(test_harness::failures_in_case() != before) std::cerr << "  (graph checks of " << what << ")\n";
}

// The segmentation agrees with the graph: one patch per arc, every face in a valid patch,
// face counts and areas add up, loops at the ends of the right arcs, patches connected.
void check_segmentation(const Graph& rg, const Segmentation& seg, bool expect_genus_zero, const std::string& what)
{
  const int before = test_harness::failures_in_case();
  const std::size_t arcs = num_edges(rg);
  CHECK_EQUAL(seg.patches.size(), arcs);
  CHECK_EQUAL(seg.face_patch.size(), num_faces(seg.mesh));
  std::vector<std::size_t> face_count(arcs, 0);
  for(std::size_t p : seg.face_patch) {
    CHECK(p < arcs);
    if(p < arcs) ++face_count[p];
  }
  std::size_t total = 0;
  double area = 0;
  for(std::size_t p = 0; p < seg.patches.size() && p < arcs; ++p) {
    CHECK_EQUAL(seg.patches[p].faces, face_count[p]);
    CHECK(face_count[p] > 0);
    total += seg.patches[p].faces;
    area += seg.patches[p].area;
    if(expect_genus_zero) CHECK_EQUAL(seg.patches[p].genus, 0L);
  }
  CHECK_EQUAL(total, num_faces(seg.mesh));
  double mesh_area = 0;
  for(auto f : faces(seg.mesh)) {
    const auto h = halfedge(f, seg.mesh);
    mesh_area += std::sqrt(CGAL::squared_area(seg.mesh.point(source(h, seg.mesh)), seg.mesh.point(target(h, seg.mesh)),
                                              seg.mesh.point(target(next(h, seg.mesh), seg.mesh))));
  }
  CHECK(std::abs(area - mesh_area) <= 1e-9 * mesh_area);
  // Loops at the ends of each arc.
  std::map<std::size_t, std::size_t> node_of_index;
  for(auto v : CGAL::make_range(vertices(rg))) node_of_index[rg[v].vertex_index] = v;
  for(auto e : CGAL::make_range(edges(rg))) {
    const std::size_t p = rg[e].patch;
    if(p >= seg.patches.size()) continue;
    const auto s = source(e, rg), t = target(e, rg);
    CHECK_EQUAL(seg.patches[p].lower_loops.empty(), rg[s].type != Type::saddle);
    CHECK_EQUAL(seg.patches[p].upper_loops.empty(), rg[t].type != Type::saddle);
    for(std::size_t c : seg.patches[p].lower_loops) {
      CHECK_EQUAL(seg.loops[c].saddle, rg[s].vertex_index);
      CHECK(seg.loops[c].patch_above == p || seg.loops[c].patch_below == p);
      CHECK(seg.loops[c].patch_above != seg.loops[c].patch_below);
    }
    for(std::size_t c : seg.patches[p].upper_loops) {
      CHECK_EQUAL(seg.loops[c].saddle, rg[t].vertex_index);
      CHECK(seg.loops[c].patch_above == p || seg.loops[c].patch_below == p);
      CHECK(seg.loops[c].patch_above != seg.loops[c].patch_below);
    }
  }
  for(std::size_t c = 0; c < seg.loops.size(); ++c) {
    const auto& l = seg.loops[c];
    CHECK(l.patch_below < arcs && l.patch_above < arcs);
    if(l.patch_below == l.patch_above || l.patch_below >= arcs || l.patch_above >= arcs) continue;
    CHECK(node_of_index.count(l.saddle) == 1);
    for(std::size_t p : {l.patch_below, l.patch_above}) {
      const auto& lists = seg.patches[p];
      CHECK(std::count(lists.lower_loops.begin(), lists.lower_loops.end(), c) +
            std::count(lists.upper_loops.begin(), lists.upper_loops.end(), c) == 1);
    }
  }
  // Each patch is connected through edges.
  std::vector<std::size_t> parent(num_faces(seg.mesh));
  for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(auto e : edges(seg.mesh)) {
    const auto h = halfedge(e, seg.mesh), o = opposite(h, seg.mesh);
    if(is_border(h, seg.mesh) || is_border(o, seg.mesh)) continue;
    const std::size_t a = face(h, seg.mesh), b = face(o, seg.mesh);
    if(seg.face_patch[a] == seg.face_patch[b]) parent[find(a)] = find(b);
  }
  std::vector<std::size_t> pieces(arcs, 0);
  for(std::size_t f = 0; f < parent.size(); ++f)
    if(find(f) == f && seg.face_patch[f] < arcs) ++pieces[seg.face_patch[f]];
  for(std::size_t p = 0; p < arcs; ++p) CHECK_EQUAL(pieces[p], 1u);
  if(test_harness::failures_in_case() != before) std::cerr << "  (segmentation checks of " << what << ")\n";
}

// ------------------------------------------------------------------------------------------
// Reference: extended persistence by reduction of the boundary matrix over Z/2 (the cone
// construction of Cohen-Steiner, Edelsbrunner and Harer), node pairs read from simplex pairs.

typedef std::multiset<std::tuple<int, std::size_t, std::size_t> > Pair_set;   // kind, birth, death (vertex indices)

template <class G>
Pair_set reference_pairs(const G& rg, bool& unexpected)
{
  unexpected = false;
  const std::size_t n = num_vertices(rg);
  std::vector<std::size_t> by_rank(n), rank(n);
  for(std::size_t i = 0; i < n; ++i) by_rank[i] = i;
  std::sort(by_rank.begin(), by_rank.end(), [&](std::size_t a, std::size_t b) {
    return rg[a].value < rg[b].value || (rg[a].value == rg[b].value && rg[a].vertex_index < rg[b].vertex_index);
  });
  for(std::size_t i = 0; i < n; ++i) rank[by_rank[i]] = i;
  std::vector<std::pair<std::size_t, std::size_t> > arcs;   // (lower, upper) by rank
  for(auto e : CGAL::make_range(edges(rg))) {
    std::size_t a = source(e, rg), b = target(e, rg);
    if(rank[b] < rank[a]) std::swap(a, b);
    arcs.push_back({a, b});
  }
  std::vector<std::vector<std::size_t> > arcs_up(n), arcs_down(n);   // arcs by upper / lower node
  for(std::size_t i = 0; i < arcs.size(); ++i) { arcs_up[arcs[i].second].push_back(i); arcs_down[arcs[i].first].push_back(i); }
  // Simplices: 0 cone point, 1 vertex, 2 edge, 3 cone edge, 4 cone triangle.
  std::vector<std::pair<int, std::size_t> > simplex{{0, 0}};
  std::vector<std::size_t> vertex_at(n), edge_at(arcs.size()), cone_vertex_at(n);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t v = by_rank[i];
    vertex_at[v] = simplex.size();
    simplex.push_back({1, v});
    for(std::size_t a : arcs_up[v]) { edge_at[a] = simplex.size(); simplex.push_back({2, a}); }
  }
  for(std::size_t i = n; i-- > 0;) {
    const std::size_t v = by_rank[i];
    cone_vertex_at[v] = simplex.size();
    simplex.push_back({3, v});
    for(std::size_t a : arcs_down[v]) simplex.push_back({4, a});
  }
  std::vector<std::vector<std::size_t> > column(simplex.size());
  for(std::size_t j = 0; j < simplex.size(); ++j) {
    const auto [type, id] = simplex[j];
    if(type == 2) column[j] = {vertex_at[arcs[id].first], vertex_at[arcs[id].second]};
    else if(type == 3) column[j] = {0, vertex_at[id]};
    else if(type == 4) column[j] = {edge_at[id], cone_vertex_at[arcs[id].first], cone_vertex_at[arcs[id].second]};
    std::sort(column[j].begin(), column[j].end());
  }
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> owner(simplex.size(), none);
  Pair_set out;
  for(std::size_t j = 0; j < simplex.size(); ++j) {
    std::vector<std::size_t>& c = column[j];
    while(!c.empty() && owner[c.back()] != none) {
      std::vector<std::size_t> sum;
      const std::vector<std::size_t>& o = column[owner[c.back()]];
      std::set_symmetric_difference(c.begin(), c.end(), o.begin(), o.end(), std::back_inserter(sum));
      c.swap(sum);
    }
    if(c.empty()) continue;
    const std::size_t i = c.back();
    owner[i] = j;
    const auto [ti, ii] = simplex[i];
    const auto [tj, ij] = simplex[j];
    auto vi = [&](std::size_t v) { return rg[v].vertex_index; };
    // Pairs of a simplex with one of the same node (zero persistence, no critical pair).
    if(ti == 1 && tj == 2 && arcs[ij].second == ii) continue;
    if(ti == 3 && tj == 4 && arcs[ij].first == ii) continue;
    if(ti == 1 && tj == 2) out.insert({int(Kind::branch_min), vi(ii), vi(arcs[ij].second)});
    else if(ti == 1 && tj == 3) out.insert({int(Kind::essential), vi(ii), vi(ij)});
    else if(ti == 2 && tj == 4) out.insert({int(Kind::loop), vi(arcs[ij].first), vi(arcs[ii].second)});
    else if(ti == 3 && tj == 4) out.insert({int(Kind::branch_max), vi(ii), vi(arcs[ij].first)});
    else unexpected = true;
  }
  return out;
}

template <class G>
Pair_set pair_set(const G& rg, const std::vector<CGAL::Reeb_graph_persistence_pair<G> >& pairs)
{
  Pair_set out;
  for(const auto& p : pairs) out.insert({int(p.kind), rg[p.birth].vertex_index, rg[p.death].vertex_index});
  return out;
}

std::map<Kind, std::size_t> kinds(const std::vector<CGAL::Reeb_graph_persistence_pair<Graph> >& pairs)
{
  std::map<Kind, std::size_t> k;
  for(const auto& p : pairs) ++k[p.kind];
  return k;
}

// Identities between pairs and graph degrees that hold on every graph.
void check_pair_counts(const Graph& rg, const std::string& what)
{
  const int before = test_harness::failures_in_case();
  const auto pairs = CGAL::compute_persistence_pairs(rg);
  auto k = kinds(pairs);
  std::size_t sources = 0, sinks = 0, extra_in = 0, extra_out = 0;
  for(auto v : CGAL::make_range(vertices(rg))) {
    const std::size_t in = in_degree(v, rg), out = out_degree(v, rg);
    sources += in == 0;
    sinks += out == 0;
    if(in > 0) extra_in += in - 1;
    if(out > 0) extra_out += out - 1;
  }
  const std::size_t components = num_vertices(rg) + CGAL::number_of_loops(rg) - num_edges(rg);
  CHECK_EQUAL(k[Kind::loop], CGAL::number_of_loops(rg));
  CHECK_EQUAL(k[Kind::essential], components);
  CHECK_EQUAL(k[Kind::branch_min] + components, sources);
  CHECK_EQUAL(k[Kind::branch_max] + components, sinks);
  CHECK_EQUAL(k[Kind::branch_min] + k[Kind::branch_max] + 2 * k[Kind::essential], sources + sinks);
  CHECK_EQUAL(k[Kind::branch_min] + k[Kind::loop], extra_in);
  CHECK_EQUAL(k[Kind::branch_max] + k[Kind::loop], extra_out);
  for(std::size_t i = 1; i < pairs.size(); ++i) CHECK(pairs[i - 1].persistence <= pairs[i].persistence);
  for(const auto& p : pairs) {
    CHECK(p.persistence >= 0);
    CHECK_EQUAL(p.persistence, std::abs(rg[p.death].value - rg[p.birth].value));
    if(p.kind == Kind::branch_min) { CHECK(rg[p.birth].type == Type::minimum); CHECK(rg[p.death].type == Type::saddle); }
    if(p.kind == Kind::branch_max) { CHECK(rg[p.birth].type == Type::maximum); CHECK(rg[p.death].type == Type::saddle); }
    if(p.kind == Kind::loop) {
      CHECK(rg[p.birth].type == Type::saddle);
      CHECK(rg[p.death].type == Type::saddle);
      CHECK(rg[p.birth].value <= rg[p.death].value);
    }
    if(p.kind == Kind::essential) { CHECK(rg[p.birth].type == Type::minimum); CHECK(rg[p.death].type == Type::maximum); }
  }
  if(test_harness::failures_in_case() != before) std::cerr << "  (pair counts of " << what << ")\n";
}

// ------------------------------------------------------------------------------------------
// Generated cases: a smooth function, its noisy version, a threshold between noise and signal.

struct Case
{
  std::string name;
  Mesh mesh;
  std::vector<double> smooth;
  Counts expected;         // of the smooth function (checked too)
  double noise;            // amplitude, fraction of the range
  double epsilon;          // threshold, fraction of the range
};

// x*y*z in a rotated frame: 4 maxima, 4 minima, 6 saddles on the sphere.
std::vector<double> rotated_xyz(const Mesh& m)
{
  const double a = 0.41, b = 0.23, c = 0.67;
  std::vector<double> f(m.num_vertices());
  for(vertex_descriptor v : m.vertices()) {
    const Point& p = m.point(v);
    // Three rotations about z, x, z.
    double x = std::cos(a) * p.x() - std::sin(a) * p.y(), y = std::sin(a) * p.x() + std::cos(a) * p.y(), z = p.z();
    double y2 = std::cos(b) * y - std::sin(b) * z, z2 = std::sin(b) * y + std::cos(b) * z;
    double x3 = std::cos(c) * x - std::sin(c) * y2, y3 = std::sin(c) * x + std::cos(c) * y2;
    f[std::size_t(v)] = x3 * y3 * z2;
  }
  return f;
}

Counts morse(std::size_t minima, std::size_t maxima, std::size_t saddles, std::size_t loops)
{
  Counts c;
  c.minima = minima;
  c.maxima = maxima;
  c.saddles = saddles;
  c.nodes = minima + maxima + saddles;
  c.loops = loops;
  c.arcs = c.nodes - 1 + loops;
  return c;
}

std::vector<Case> cases()
{
  std::vector<Case> out;
  {
    Mesh m = test_meshes::icosphere(4);
    auto f = test_meshes::height_values(m, 0.3, 0.5, 0.81);
    out.push_back({"sphere/height", m, f, morse(1, 1, 0, 0), 0.02, 0.1});
  }
  {
    Mesh m = test_meshes::icosphere(4);
    auto f = rotated_xyz(m);
    out.push_back({"sphere/xyz", m, f, morse(4, 4, 6, 0), 0.02, 0.15});
  }
  {
    Mesh m = test_meshes::torus(72, 36);
    auto f = test_meshes::height_values(m, 1, 0.23, 0.11);
    out.push_back({"torus/height", m, f, morse(1, 1, 2, 1), 0.02, 0.1});
  }
  {
    Mesh m = test_meshes::genus_surface(2, 3);
    auto f = test_meshes::height_values(m, 1, 0.37, 0.21);
    out.push_back({"genus2/height", m, f, morse(1, 1, 4, 2), 0.02, 0.06});
  }
  {
    Mesh m = test_meshes::genus_surface(3, 3);
    auto f = test_meshes::height_values(m, 1, 0.37, 0.21);
    out.push_back({"genus3/height", m, f, morse(1, 1, 6, 3), 0.015, 0.05});
  }
  return out;
}

} // namespace

// ------------------------------------------------------------------------------------------

TEST_CASE("persistence: pairs match the extended persistence reduction on random graphs")
{
  std::mt19937 rng(7);
  std::size_t compared = 0, with_loops = 0;
  for(int trial = 0; trial < 400; ++trial) {
    Graph g;
    const std::size_t n = 2 + rng() % 24, m = rng() % (2 * n + 2);
    const bool ties = trial % 3 == 0;
    for(std::size_t i = 0; i < n; ++i) {
      auto v = add_vertex(g);
      g[v].vertex_index = (i * 7919 + trial) % 1000003;   // not in value order
      g[v].value = ties ? double(rng() % 5) : double(rng() % 100000) / 1000;
    }
    for(std::size_t k = 0; k < m; ++k) {
      const std::size_t a = rng() % n, b = rng() % n;
      if(a != b) add_edge(a, b, g);
    }
    bool unexpected;
    const Pair_set expected = reference_pairs(g, unexpected);
    const auto pairs = CGAL::compute_persistence_pairs(g);
    CHECK(!unexpected);
    const Pair_set got = pair_set(g, pairs);
    if(got != expected) {
      std::cerr << "trial " << trial << ": " << got.size() << " pairs vs " << expected.size() << " in the reference\n";
      CHECK(got == expected);
    }
    std::size_t loops = 0;
    for(const auto& p : pairs) loops += p.kind == Kind::loop;
    CHECK_EQUAL(loops, CGAL::number_of_loops(g));
    with_loops += loops > 0;
    ++compared;
  }
  std::cout << "  " << compared << " random graphs (" << with_loops << " with loops) agree with the reference\n";
}

TEST_CASE("persistence: pairs of noisy Reeb graphs match the reference and count consistently")
{
  for(Case& c : cases()) {
    Graph rg;
    compute(c.mesh, noisy(c.mesh, c.smooth, 3 * c.noise, 11), rg, nullptr);
    check_pair_counts(rg, c.name);
    if(num_vertices(rg) <= 1500) {
      bool unexpected;
      const Pair_set expected = reference_pairs(rg, unexpected);
      CHECK(!unexpected);
      CHECK(pair_set(rg, CGAL::compute_persistence_pairs(rg)) == expected);
    }
    // On a closed surface: #branch pairs + 2 #essential = #extrema, #loop pairs = genus.
    const auto k = kinds(CGAL::compute_persistence_pairs(rg));
    const Counts n = counts(rg);
    CHECK_EQUAL(k.at(Kind::essential), 1u);
    CHECK_EQUAL((k.count(Kind::branch_min) ? k.at(Kind::branch_min) : 0) + (k.count(Kind::branch_max) ? k.at(Kind::branch_max) : 0) + 2,
                n.minima + n.maxima);
    CHECK_EQUAL(k.count(Kind::loop) ? k.at(Kind::loop) : 0, c.expected.loops);
  }
}

TEST_CASE("persistence: a noisy function simplifies back to the graph of the smooth one")
{
  std::size_t recovered = 0, total = 0;
  for(Case& c : cases()) {
    Graph smooth;
    compute(c.mesh, c.smooth, smooth, nullptr);
    CHECK_EQUAL(counts(smooth), c.expected);
    for(unsigned seed : {1u, 2u, 3u}) {
      ++total;
      const std::vector<double> f = noisy(c.mesh, c.smooth, c.noise, seed);
      Graph rg;
      Segmentation seg;
      compute(c.mesh, f, rg, &seg);
      const Counts before = counts(rg);
      check_graph(rg, c.name + " (noisy)");
      check_segmentation(rg, seg, true, c.name + " (noisy)");
      const double eps = c.epsilon * CGAL::value_range(rg);
      const auto t0 = std::chrono::steady_clock::now();
      const std::size_t removed = CGAL::simplify_reeb_graph(rg, eps, &seg);
      const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Counts after = counts(rg);
      check_graph(rg, c.name + " (simplified)");
      check_segmentation(rg, seg, true, c.name + " (simplified)");
      check_pair_counts(rg, c.name + " (simplified)");
      CHECK_EQUAL(removed, (before.minima + before.maxima - after.minima - after.maxima) + (before.loops - after.loops));
      CHECK_EQUAL(after.loops, before.loops);
      const bool ok = after == counts(smooth);
      if(!ok) std::cerr << c.name << " seed " << seed << ": " << before << " -> " << after << ", smooth " << counts(smooth) << "\n";
      CHECK(ok);
      recovered += ok;
      // The window of thresholds that give back the smooth graph (graph only, 0.5% steps).
      Graph noisy_graph;
      compute(c.mesh, f, noisy_graph, nullptr);
      double lowest = -1, highest = -1;
      for(int k = 1; k <= 100; ++k) {
        Graph g = noisy_graph;
        CGAL::simplify_reeb_graph(g, 0.005 * k * CGAL::value_range(g));
        if(counts(g) == counts(smooth)) { if(lowest < 0) lowest = 0.5 * k; highest = 0.5 * k; }
      }
      std::cout << "  " << c.name << " seed " << seed << ": " << before.nodes << " nodes -> " << after.nodes
                << " (" << removed << " removed, " << ms << " ms with the segmentation); smooth graph for eps in ["
                << lowest << "%, " << highest << "%] of the range (noise +-" << 100 * c.noise << "%)\n";
    }
  }
  std::cout << "  recovered " << recovered << " / " << total << "\n";
}

// The pruning before contouring: simplify f, then compute the graph of the result.
std::vector<double> simplified(Mesh& m, const std::vector<double>& values, double eps, CGAL::Scalar_function_simplification& what)
{
  auto f = m.add_property_map<vertex_descriptor, double>("v:test_f", 0.).first;
  auto g = m.add_property_map<vertex_descriptor, double>("v:test_g", 0.).first;
  for(vertex_descriptor v : vertices(m)) f[v] = values[std::size_t(v)];
  what = CGAL::simplify_scalar_function(m, f, g, eps);
  std::vector<double> out(values.size());
  for(vertex_descriptor v : vertices(m)) { out[std::size_t(v)] = g[v]; CHECK(f[v] == values[std::size_t(v)]); }
  m.remove_property_map(f);
  m.remove_property_map(g);
  return out;
}

TEST_CASE("pre-pruning: the simplified noisy function has the graph of the smooth one, at a fraction of the cost")
{
  std::size_t recovered = 0, total = 0;
  for(Case& c : cases()) {
    Graph smooth;
    compute(c.mesh, c.smooth, smooth, nullptr);
    for(unsigned seed : {1u, 2u, 3u}) {
      ++total;
      const std::vector<double> f = noisy(c.mesh, c.smooth, c.noise, seed);
      const double eps = c.epsilon * range_of(f);
      CGAL::Scalar_function_simplification what;
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<double> g = simplified(c.mesh, f, eps, what);
      const auto t1 = std::chrono::steady_clock::now();
      Graph rg, noisy_graph;
      compute(c.mesh, g, rg, nullptr);
      const auto t2 = std::chrono::steady_clock::now();
      compute(c.mesh, f, noisy_graph, nullptr);
      const auto t3 = std::chrono::steady_clock::now();
      check_graph(rg, c.name + " (pre-pruned)");
      const bool ok = counts(rg) == counts(smooth);
      if(!ok) std::cerr << c.name << " seed " << seed << ": " << counts(rg) << ", smooth " << counts(smooth) << "\n";
      CHECK(ok);
      recovered += ok;
      // Only extrema are removed: the noisy graph simplified afterwards has the same shape.
      Graph after = noisy_graph;
      CGAL::simplify_reeb_graph(after, eps);
      CHECK_EQUAL(counts(rg), counts(after));
      CHECK_EQUAL(what.minima_removed + counts(rg).minima, counts(noisy_graph).minima);
      CHECK_EQUAL(what.maxima_removed + counts(rg).maxima, counts(noisy_graph).maxima);
      // Values change only where extrema were removed, and stay close to f.
      std::size_t changed = 0;
      double largest = 0;
      for(std::size_t i = 0; i < f.size(); ++i)
        if(g[i] != f[i]) { ++changed; largest = std::max(largest, std::abs(g[i] - f[i])); }
      CHECK(largest <= eps);
      auto ms = [](auto a, auto b) { return 1e3 * std::chrono::duration<double>(b - a).count(); };
      std::cout << "  " << c.name << " seed " << seed << ": removed " << what.minima_removed << " minima, "
                << what.maxima_removed << " maxima in " << what.passes << " passes, " << changed << " of " << f.size()
                << " values changed (at most " << largest / range_of(f) * 100 << "% of the range); simplify "
                << ms(t0, t1) << " ms + graph " << ms(t1, t2) << " ms, vs the noisy graph " << ms(t2, t3) << " ms\n";
    }
  }
  std::cout << "  recovered " << recovered << " / " << total << "\n";
}

TEST_CASE("pre-pruning: threshold 0 and ties change nothing, the same map in and out works, bad input is refused")
{
  Case c = cases()[3];
  CGAL::Scalar_function_simplification what;
  const std::vector<double> f = noisy(c.mesh, c.smooth, c.noise, 4);
  CHECK(simplified(c.mesh, f, 0, what) == f);
  CHECK_EQUAL(what.minima_removed + what.maxima_removed + what.passes, 0u);
  // A quantized function: many ties, broken by index as in the Reeb graph.
  std::vector<double> q(f.size());
  for(std::size_t i = 0; i < f.size(); ++i) q[i] = std::round(f[i] * 20) / 20;
  CHECK(simplified(c.mesh, q, 0, what) == q);
  const std::vector<double> qs = simplified(c.mesh, q, c.epsilon * range_of(q), what);
  Graph rg, smooth;
  compute(c.mesh, qs, rg, nullptr);
  compute(c.mesh, c.smooth, smooth, nullptr);
  check_graph(rg, "quantized, pre-pruned");
  CHECK(CGAL::number_of_loops(rg) == 2);
  CHECK(simplified(c.mesh, qs, c.epsilon * range_of(q), what) == qs);   // nothing left to remove
  CHECK_EQUAL(what.minima_removed + what.maxima_removed, 0u);
  // A constant function: the order is that of the indices, whose many extrema all have
  // persistence 0; one minimum and one maximum are left.
  const std::vector<double> constant = simplified(c.mesh, std::vector<double>(q.size(), 0.5), 1.0, what);
  CHECK(what.minima_removed > 0);
  Graph flat;
  compute(c.mesh, constant, flat, nullptr);
  check_graph(flat, "constant, pre-pruned");
  CHECK_EQUAL(counts(flat).minima, 1u);
  CHECK_EQUAL(counts(flat).maxima, 1u);
  // In place: the input map is the output map.
  auto h = c.mesh.add_property_map<vertex_descriptor, double>("v:test_h", 0.).first;
  for(vertex_descriptor v : vertices(c.mesh)) h[v] = q[std::size_t(v)];
  CGAL::simplify_scalar_function(c.mesh, h, h, c.epsilon * range_of(q));
  bool same = true;
  for(vertex_descriptor v : vertices(c.mesh)) same = same && h[v] == qs[std::size_t(v)];
  CHECK(same);
  auto refused = [](auto call, const std::string& words) {
    try { call(); } catch(const CGAL::Reeb_graph_error& e) { return std::string(e.what()).find(words) != std::string::npos; }
    return false;
  };
  CHECK(refused([&] { CGAL::simplify_scalar_function(c.mesh, h, h, -1.0); }, "threshold must be a finite non-negative"));
  h[*vertices(c.mesh).begin()] = std::nan("");
  CHECK(refused([&] { CGAL::simplify_scalar_function(c.mesh, h, h, 1.0); }, "not finite at vertex 0"));
  Mesh empty;
  auto e = empty.add_property_map<vertex_descriptor, double>("v:e", 0.).first;
  CHECK(refused([&] { CGAL::simplify_scalar_function(empty, e, e, 1.0); }, "the mesh is empty"));
}

// Traits of another vertex order: by value, ties broken by decreasing index (`by_value`), or
// by decreasing value (not by value first).
template <bool by_value>
struct Other_order_traits : CGAL::Reeb_graph_traits<test_meshes::Kernel>
{
  struct Less_in_vertex_order
  {
    bool operator()(double fa, std::size_t ia, double fb, std::size_t ib) const
    {
      if(!by_value) std::swap(fa, fb);
      return fa < fb || (fa == fb && ia > ib);
    }
  };
  Less_in_vertex_order less_in_vertex_order_object() const { return {}; }
};

TEST_CASE("pre-pruning: other traits break ties their way; an order that is not by value is refused")
{
  Case c = cases()[3];
  const std::vector<double> f = noisy(c.mesh, c.smooth, c.noise, 6);
  std::vector<double> q(f.size());   // many ties, so that the order of the indices matters
  for(std::size_t i = 0; i < f.size(); ++i) q[i] = std::round(f[i] * 20) / 20;
  auto in = c.mesh.add_property_map<vertex_descriptor, double>("v:test_in", 0.).first;
  auto out = c.mesh.add_property_map<vertex_descriptor, double>("v:test_out", 0.).first;
  for(vertex_descriptor v : vertices(c.mesh)) in[v] = q[std::size_t(v)];
  const Other_order_traits<true> ties_reversed;
  auto graph_of = [&](auto map) {
    Graph rg;
    CGAL::compute_reeb_graph(c.mesh, map, rg, CGAL::parameters::geom_traits(ties_reversed));
    return rg;
  };
  const Graph noisy_graph = graph_of(in);
  const double eps = c.epsilon * range_of(q);
  const CGAL::Scalar_function_simplification what =
      CGAL::simplify_scalar_function(c.mesh, in, out, eps, CGAL::parameters::geom_traits(ties_reversed));
  CHECK(what.minima_removed > 0);
  CHECK(what.maxima_removed > 0);
  const Graph rg = graph_of(out);
  check_graph(rg, "quantized, pre-pruned with ties reversed", false);
  CHECK_EQUAL(what.minima_removed + counts(rg).minima, counts(noisy_graph).minima);
  CHECK_EQUAL(what.maxima_removed + counts(rg).maxima, counts(noisy_graph).maxima);
  CHECK(CGAL::number_of_loops(rg) == 2);
  // The extrema of the result, in the order of these traits, are those left: nothing more to remove.
  CHECK_EQUAL(CGAL::simplify_scalar_function(c.mesh, out, out, eps, CGAL::parameters::geom_traits(ties_reversed))
                  .minima_removed, 0u);
  const std::string error = test_harness::error_of([&] {
    CGAL::simplify_scalar_function(c.mesh, in, out, eps, CGAL::parameters::geom_traits(Other_order_traits<false>()));
  });
  CHECK(error.find("does not order the vertices by value") != std::string::npos);
  c.mesh.remove_property_map(in);
  c.mesh.remove_property_map(out);
}

TEST_CASE("persistence: epsilon = 0 (or below every persistence) changes nothing")
{
  for(Case& c : cases()) {
    const std::vector<double> f = noisy(c.mesh, c.smooth, c.noise, 5);
    Graph rg;
    Segmentation seg;
    compute(c.mesh, f, rg, &seg);
    for(double eps : {0.0, -1.0, std::nan("")}) {
      Graph g = rg;
      Segmentation s = seg;
      std::vector<std::size_t> map;
      CHECK_EQUAL(CGAL::simplify_reeb_graph(g, eps, &s, &map), 0u);
      CHECK_EQUAL(num_vertices(g), num_vertices(rg));
      CHECK_EQUAL(num_edges(g), num_edges(rg));
      for(std::size_t v = 0; v < num_vertices(rg) && v < num_vertices(g); ++v) {
        CHECK_EQUAL(g[v].vertex_index, rg[v].vertex_index);
        CHECK(g[v].type == rg[v].type);
      }
      auto e1 = edges(rg).first;
      for(auto e2 : CGAL::make_range(edges(g))) {
        CHECK_EQUAL(source(e2, g), source(*e1, rg));
        CHECK_EQUAL(target(e2, g), target(*e1, rg));
        CHECK_EQUAL(g[e2].patch, rg[*e1].patch);
        CHECK(g[e2].embedding == rg[*e1].embedding);
        ++e1;
      }
      CHECK(s.face_patch == seg.face_patch);
      CHECK_EQUAL(s.patches.size(), seg.patches.size());
      for(std::size_t p = 0; p < s.patches.size(); ++p) {
        CHECK_EQUAL(s.patches[p].faces, seg.patches[p].faces);
        CHECK_EQUAL(s.patches[p].genus, seg.patches[p].genus);
        CHECK(s.patches[p].lower_loops == seg.patches[p].lower_loops);
        CHECK(s.patches[p].upper_loops == seg.patches[p].upper_loops);
      }
      for(std::size_t l = 0; l < s.loops.size(); ++l) {
        CHECK_EQUAL(s.loops[l].patch_below, seg.loops[l].patch_below);
        CHECK_EQUAL(s.loops[l].patch_above, seg.loops[l].patch_above);
      }
      for(std::size_t p = 0; p < map.size(); ++p) CHECK_EQUAL(map[p], p);
    }
    // Below the smallest persistence of a removable feature: nothing either.
    const auto pairs = CGAL::compute_persistence_pairs(rg);
    double smallest = pairs.front().persistence;
    for(auto e : CGAL::make_range(edges(rg)))
      smallest = std::min(smallest, std::abs(rg[target(e, rg)].value - rg[source(e, rg)].value));
    Graph g = rg;
    CHECK_EQUAL(CGAL::simplify_reeb_graph(g, smallest), 0u);
    CHECK_EQUAL(num_edges(g), num_edges(rg));
  }
}

TEST_CASE("persistence: the result does not depend on ties or on the order of nodes and arcs")
{
  // Two minima of one value below one join saddle: the one with the larger vertex index (the
  // younger under simulation of simplicity) goes, whatever the order of nodes and arcs.
  for(int order = 0; order < 4; ++order) {
    Graph g;
    const double values[] = {0, 0, 1, 5};
    const Type types[] = {Type::minimum, Type::minimum, Type::saddle, Type::maximum};
    const std::size_t index[] = {10, 11, 12, 13};
    std::vector<std::size_t> node(4);
    for(int k = 0; k < 4; ++k) {
      const int i = (order & 1) ? 3 - k : k;
      node[i] = add_vertex(g);
      g[node[i]].value = values[i];
      g[node[i]].type = types[i];
      g[node[i]].vertex_index = index[i];
      g[node[i]].point = Point(i, 0, values[i]);
    }
    std::vector<std::pair<int, int> > arcs{{0, 2}, {1, 2}, {2, 3}};
    if(order & 2) std::reverse(arcs.begin(), arcs.end());
    std::size_t patch = 0;
    for(auto [a, b] : arcs) {
      auto e = add_edge(node[a], node[b], g).first;
      g[e].patch = patch++;
      g[e].embedding = {g[node[a]].point, g[node[b]].point};
    }
    CHECK_EQUAL(CGAL::simplify_reeb_graph(g, 2.0), 1u);
    CHECK_EQUAL(num_vertices(g), 2u);
    CHECK_EQUAL(num_edges(g), 1u);
    std::set<std::size_t> kept;
    for(auto v : CGAL::make_range(vertices(g))) kept.insert(g[v].vertex_index);
    CHECK(kept == std::set<std::size_t>({10, 13}));
    for(auto e : CGAL::make_range(edges(g))) CHECK_EQUAL(g[e].embedding.size(), 3u);
  }

  // A quantized noisy function (many exact ties of persistence): the same result from the
  // graph and from a copy with shuffled nodes, arcs and patch ids.
  std::size_t tied = 0;
  for(Case& c : cases()) {
    std::vector<double> f = noisy(c.mesh, c.smooth, c.noise, 9);
    const double q = 0.004 * range_of(f);
    for(double& x : f) x = q * std::round(x / q);
    Graph rg;
    Segmentation seg;
    compute(c.mesh, f, rg, &seg);
    const auto pairs = CGAL::compute_persistence_pairs(rg);
    for(std::size_t i = 1; i < pairs.size(); ++i) tied += pairs[i].persistence == pairs[i - 1].persistence;

    // The shuffled copy.
    std::mt19937 rng(3);
    const std::size_t n = num_vertices(rg), m = num_edges(rg);
    std::vector<std::size_t> node_perm(n), patch_perm(m);
    for(std::size_t i = 0; i < n; ++i) node_perm[i] = i;
    for(std::size_t i = 0; i < m; ++i) patch_perm[i] = i;
    std::shuffle(node_perm.begin(), node_perm.end(), rng);
    std::shuffle(patch_perm.begin(), patch_perm.end(), rng);
    Graph shuffled;
    std::vector<std::size_t> new_of_old(n);
    for(std::size_t i = 0; i < n; ++i) new_of_old[node_perm[i]] = add_vertex(rg[node_perm[i]], shuffled);
    std::vector<Graph::edge_descriptor> es;
    for(auto e : CGAL::make_range(edges(rg))) es.push_back(e);
    std::shuffle(es.begin(), es.end(), rng);
    for(auto e : es) {
      auto bundle = rg[e];
      bundle.patch = patch_perm[bundle.patch];
      add_edge(new_of_old[source(e, rg)], new_of_old[target(e, rg)], bundle, shuffled);
    }
    Segmentation seg2 = seg;
    for(std::size_t& p : seg2.face_patch) p = patch_perm[p];
    for(std::size_t p = 0; p < m; ++p) seg2.patches[patch_perm[p]] = seg.patches[p];
    for(auto& l : seg2.loops) { l.patch_below = patch_perm[l.patch_below]; l.patch_above = patch_perm[l.patch_above]; }

    const double eps = c.epsilon * CGAL::value_range(rg);
    const std::size_t r1 = CGAL::simplify_reeb_graph(rg, eps, &seg);
    const std::size_t r2 = CGAL::simplify_reeb_graph(shuffled, eps, &seg2);
    CHECK_EQUAL(r1, r2);
    CHECK(canonical(rg) == canonical(shuffled));
    CHECK_EQUAL(counts(rg), c.expected);
    check_graph(rg, c.name + " (quantized)");
    check_graph(shuffled, c.name + " (quantized, shuffled)");
    check_segmentation(rg, seg, true, c.name + " (quantized)");
    check_segmentation(shuffled, seg2, true, c.name + " (quantized, shuffled)");
    // The same partition of the faces, with the same arc for each part.
    auto face_keys = [](const Graph& g, const Segmentation& s) {
      std::vector<std::pair<std::size_t, std::size_t> > arc_of_patch(num_edges(g));
      for(auto e : CGAL::make_range(edges(g)))
        arc_of_patch[g[e].patch] = {g[source(e, g)].vertex_index, g[target(e, g)].vertex_index};
      std::vector<std::size_t> first_face(num_edges(g), std::size_t(-1));
      for(std::size_t f = 0; f < s.face_patch.size(); ++f) first_face[s.face_patch[f]] = std::min(first_face[s.face_patch[f]], f);
      std::vector<std::tuple<std::size_t, std::size_t, std::size_t> > keys;
      for(std::size_t p : s.face_patch) keys.push_back({arc_of_patch[p].first, arc_of_patch[p].second, first_face[p]});
      return keys;
    };
    CHECK(face_keys(rg, seg) == face_keys(shuffled, seg2));
  }
  std::cout << "  " << tied << " ties of persistence among the pairs of the quantized functions\n";
  CHECK(tied > 0);
}

TEST_CASE("persistence: a loop of small persistence is removed, the others are kept")
{
  // A fat torus standing on its side: the hole is small, so is the loop.
  Mesh m = test_meshes::torus(96, 48, 1.0, 0.8);
  const std::vector<double> smooth = test_meshes::height_values(m, 1, 0.23, 0.11);
  for(unsigned seed : {0u, 4u}) {
    const std::vector<double> f = seed == 0 ? smooth : noisy(m, smooth, 0.01, seed);
    Graph rg;
    Segmentation seg;
    compute(m, f, rg, &seg);
    const auto pairs = CGAL::compute_persistence_pairs(rg);
    double loop = 0;
    for(const auto& p : pairs) if(p.kind == Kind::loop) loop = p.persistence / CGAL::value_range(rg);
    std::cout << "  fat torus (seed " << seed << "): loop persistence " << 100 * loop << "% of the range\n";
    CHECK(loop > 0.06 && loop < 0.16);

    Graph kept = rg;
    Segmentation kept_seg = seg;
    CGAL::simplify_reeb_graph(kept, 0.04 * CGAL::value_range(rg), &kept_seg);
    CHECK_EQUAL(counts(kept), morse(1, 1, 2, 1));
    check_segmentation(kept, kept_seg, true, "fat torus, loop kept");

    const std::size_t removed = CGAL::simplify_reeb_graph(rg, 0.2 * CGAL::value_range(rg), &seg);
    const Counts after = counts(rg);
    CHECK_EQUAL(after, morse(1, 1, 0, 0));
    CHECK(removed >= 1);
    check_graph(rg, "fat torus, loop removed");
    check_segmentation(rg, seg, false, "fat torus, loop removed");
    CHECK_EQUAL(seg.patches.size(), 1u);
    if(seg.patches.size() == 1) {
      CHECK_EQUAL(seg.patches[0].genus, 1L);
      CHECK_EQUAL(seg.patches[0].faces, num_faces(seg.mesh));
      CHECK(seg.patches[0].type == CGAL::Reeb_graph_patch_type::sphere);   // no boundary left
    }
    check_pair_counts(rg, "fat torus, loop removed");
  }
}

TEST_CASE("persistence: invariants over a sweep of thresholds")
{
  std::vector<Case> all = cases();
  for(Case& c : all) {
    if(c.name != "genus3/height" && c.name != "sphere/xyz" && c.name != "torus/height") continue;
    const std::vector<double> f = noisy(c.mesh, c.smooth, 2 * c.noise, 21);
    Graph rg0;
    Segmentation seg0;
    compute(c.mesh, f, rg0, &seg0);
    const Counts start = counts(rg0);
    const auto pairs = CGAL::compute_persistence_pairs(rg0);
    std::size_t previous_nodes = start.nodes + 1;
    for(double fraction : {0.001, 0.003, 0.01, 0.03, 0.06, 0.1, 0.2, 0.3, 0.5, 0.7, 1.01}) {
      Graph rg = rg0;
      Segmentation seg = seg0;
      std::vector<std::size_t> map;
      const double eps = fraction * CGAL::value_range(rg0);
      const std::size_t removed = CGAL::simplify_reeb_graph(rg, eps, &seg, &map);
      const Counts after = counts(rg);
      check_graph(rg, c.name + " eps " + std::to_string(fraction));
      check_segmentation(rg, seg, after.loops == start.loops, c.name + " eps " + std::to_string(fraction));
      check_pair_counts(rg, c.name + " eps " + std::to_string(fraction));
      CHECK(after.nodes <= previous_nodes);
      previous_nodes = after.nodes;
      CHECK(after.loops <= start.loops);
      CHECK_EQUAL(removed, (start.minima + start.maxima - after.minima - after.maxima) + (start.loops - after.loops));
      // Loops are removed only if their pair is below the threshold.
      std::size_t small_loops = 0;
      for(const auto& p : pairs) small_loops += p.kind == Kind::loop && p.persistence < eps;
      CHECK(start.loops - after.loops <= small_loops);
      // The map from old to new patches agrees with the relabelled faces.
      CHECK_EQUAL(map.size(), start.arcs);
      for(std::size_t fi = 0; fi < seg.face_patch.size(); ++fi) CHECK_EQUAL(map[seg0.face_patch[fi]], seg.face_patch[fi]);
      // A threshold above everything leaves one arc per component... when no loop is left.
      if(fraction > 1) {
        std::cout << "  " << c.name << ", eps above the range: " << start << " -> " << after << "\n";
        // The holes of these surfaces are side by side along the height: every loop becomes two
        // parallel arcs once the branches are gone, and goes.
        CHECK_EQUAL(after, morse(1, 1, 0, 0));
        if(seg.patches.size() == 1) CHECK_EQUAL(seg.patches[0].genus, long(start.loops));
      }
    }
  }
}

TEST_CASE("persistence: exact number types")
{
  // A torus-like graph with one short branch, values in an exact number type.
  typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
  typedef CGAL::Surface_mesh<EK::Point_3> Exact_mesh;
  typedef CGAL::Reeb_graph<Exact_mesh> Exact_graph;
  Exact_graph g;
  const int values[] = {0, 10, 11, 12, 30, 40};   // min, split, min', join', join, max
  const Type types[] = {Type::minimum, Type::saddle, Type::minimum, Type::saddle, Type::saddle, Type::maximum};
  for(int i = 0; i < 6; ++i) {
    auto v = add_vertex(g);
    g[v].value = EK::FT(values[i]) / 3;
    g[v].type = types[i];
    g[v].vertex_index = std::size_t(i);
    g[v].point = EK::Point_3(i, 0, values[i]);
  }
  const std::pair<int, int> arcs[] = {{0, 1}, {1, 3}, {2, 3}, {3, 4}, {1, 4}, {4, 5}};
  std::size_t patch = 0;
  for(auto [a, b] : arcs) {
    auto e = add_edge(std::size_t(a), std::size_t(b), g).first;
    g[e].patch = patch++;
    g[e].embedding = {g[std::size_t(a)].point, g[std::size_t(b)].point};
  }
  const auto pairs = CGAL::compute_persistence_pairs(g);
  CHECK_EQUAL(pairs.size(), 3u);   // (min', join') 1/3, loop (split, join) 20/3, essential 40/3
  if(pairs.size() == 3) {
    CHECK(pairs[0].kind == Kind::branch_min && pairs[0].birth == 2 && pairs[0].death == 3);
    CHECK(pairs[1].kind == Kind::loop && pairs[1].birth == 1 && pairs[1].death == 4);
    CHECK(pairs[2].kind == Kind::essential && pairs[2].birth == 0 && pairs[2].death == 5);
    CHECK(std::abs(pairs[1].persistence - 20.0 / 3) < 1e-12);
  }
  CHECK(std::abs(CGAL::value_range(g) - 40.0 / 3) < 1e-12);
  Exact_graph h = g;
  CHECK_EQUAL(CGAL::simplify_reeb_graph(h, 1.0), 1u);   // the branch; the join' is contracted
  CHECK_EQUAL(num_vertices(h), 4u);
  CHECK_EQUAL(CGAL::number_of_loops(h), 1u);
  for(auto e : CGAL::make_range(edges(h))) CHECK(h[e].embedding.back() == h[target(e, h)].point);
  CHECK_EQUAL(CGAL::simplify_reeb_graph(h, 7.0), 1u);   // the loop, now two parallel arcs
  CHECK_EQUAL(num_vertices(h), 2u);
  CHECK_EQUAL(num_edges(h), 1u);
  std::vector<std::size_t> map;
  CHECK_EQUAL(CGAL::simplify_reeb_graph(g, 7.0, nullptr, &map), 2u);
  CHECK(map == std::vector<std::size_t>({0, 0, 0, 0, 0, 0}));
}

TEST_CASE("persistence: timings")
{
  auto seconds_since = [](std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // Random values: the worst case for the number of nodes.
  Mesh m = test_meshes::icosphere(4);
  const std::vector<double> f = test_meshes::random_values(m, 17);
  Graph rg;
  Segmentation seg;
  auto t0 = std::chrono::steady_clock::now();
  compute(m, f, rg, &seg);
  const double t_graph = seconds_since(t0);
  check_graph(rg, "random (before)");
  check_segmentation(rg, seg, true, "random (before)");
  t0 = std::chrono::steady_clock::now();
  const auto pairs = CGAL::compute_persistence_pairs(rg);
  const double t_pairs = seconds_since(t0);
  Graph plain = rg;
  t0 = std::chrono::steady_clock::now();
  const std::size_t removed_plain = CGAL::simplify_reeb_graph(plain, 0.5 * CGAL::value_range(rg));
  const double t_plain = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const std::size_t removed = CGAL::simplify_reeb_graph(rg, 0.5 * CGAL::value_range(rg), &seg);
  const double t_seg = seconds_since(t0);
  CHECK_EQUAL(removed, removed_plain);
  CHECK(canonical(rg) == canonical(plain));
  std::cout << "  random values on " << num_vertices(m) << " vertices: graph + segmentation in " << 1e3 * t_graph
            << " ms (cut mesh " << num_faces(seg.mesh) << " faces); " << pairs.size() << " pairs in " << 1e3 * t_pairs
            << " ms; simplification (eps 50%) removed " << removed << " features: " << 1e3 * t_plain
            << " ms graph only, " << 1e3 * t_seg << " ms with the segmentation\n";
  check_graph(rg, "random");
  check_segmentation(rg, seg, true, "random");

  // A random graph with many loops: the loop pairs cost one sweep per down-fork.
  std::mt19937 rng(1);
  Graph g;
  const std::size_t n = 3000;
  for(std::size_t i = 0; i < n; ++i) {
    auto v = add_vertex(g);
    g[v].vertex_index = i;
    g[v].value = double(rng() % 1000000);
  }
  for(std::size_t k = 0; k < 3 * n / 2; ++k) {
    const std::size_t a = rng() % n, b = rng() % n;
    if(a != b) add_edge(a, b, g);
  }
  t0 = std::chrono::steady_clock::now();
  const auto gpairs = CGAL::compute_persistence_pairs(g);
  const double t_gpairs = seconds_since(t0);
  std::cout << "  random graph, " << num_vertices(g) << " nodes, " << num_edges(g) << " arcs, "
            << CGAL::number_of_loops(g) << " loops: " << gpairs.size() << " pairs in " << 1e3 * t_gpairs << " ms\n";
  std::size_t loops = 0;
  for(const auto& p : gpairs) loops += p.kind == Kind::loop;
  CHECK_EQUAL(loops, CGAL::number_of_loops(g));
}

TEST_MAIN()
