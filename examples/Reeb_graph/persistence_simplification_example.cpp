// Persistence simplification: the Reeb graph of a noisy height function on a torus has many
// small branches; its persistence pairs separate them from the real features, and
// simplify_reeb_graph() removes them, giving back the graph of the smooth function
// (one minimum, two saddles, one maximum, one loop) and a segmentation with one patch per arc.
// simplify_scalar_function() prunes before contouring instead: it removes the small extrema
// from the function, so that only the saddles of the real features are contoured.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/Reeb_graph_persistence.h>
#include <CGAL/Reeb_graph/function_simplification.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

// A torus around the z axis: nu segments around the axis, nv around the tube.
Mesh make_torus(int nu, int nv, double R, double r)
{
  const double pi = 3.14159265358979323846;
  Mesh m;
  std::vector<vertex_descriptor> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + 0.29) / nu, w = 2 * pi * (j + 0.37) / nv;
      v.push_back(m.add_vertex(Point((R + r * std::cos(w)) * std::cos(u), (R + r * std::cos(w)) * std::sin(u), r * std::sin(w))));
    }
  auto id = [&](int i, int j) { return v[((i + nu) % nu) * nv + (j + nv) % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

template <class Graph>
void print_graph(const char* title, const Graph& rg)
{
  std::map<CGAL::Critical_point_type, std::size_t> count;
  for(auto v : CGAL::make_range(vertices(rg))) ++count[rg[v].type];
  std::cout << title << ": " << count[CGAL::Critical_point_type::minimum] << " minima, "
            << count[CGAL::Critical_point_type::saddle] << " saddles, " << count[CGAL::Critical_point_type::maximum]
            << " maxima; " << num_edges(rg) << " arcs, " << CGAL::number_of_loops(rg) << " loop(s)\n";
}

int main()
{
  // A torus standing on its side, a height function plus noise of +-1.5% of its range.
  Mesh mesh = make_torus(64, 32, 1.0, 0.4);
  auto f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
  std::mt19937 rng(1);
  for(vertex_descriptor v : vertices(mesh)) {
    const Point& p = mesh.point(v);
    const double noise = 2.0 * rng() / double(rng.max()) - 1;   // in [-1, 1]
    f[v] = p.x() + 0.23 * p.y() + 0.1 * p.z() + 0.045 * noise;
  }

  CGAL::Reeb_graph<Mesh> rg;
  CGAL::Reeb_graph_segmentation<Point> segmentation;
  auto t0 = std::chrono::steady_clock::now();
  CGAL::compute_reeb_graph(mesh, f, rg, CGAL::parameters::segmentation(&segmentation));
  const double noisy_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  print_graph("noisy function", rg);

  // Persistence pairs, sorted by persistence: many small ones, a few large ones.
  const double range = CGAL::value_range(rg);
  const auto pairs = CGAL::compute_persistence_pairs(rg);
  std::map<CGAL::Reeb_graph_pair_kind, std::size_t> kinds;
  for(const auto& p : pairs) ++kinds[p.kind];
  std::cout << pairs.size() << " persistence pairs: " << kinds[CGAL::Reeb_graph_pair_kind::branch_min] << " branch_min, "
            << kinds[CGAL::Reeb_graph_pair_kind::branch_max] << " branch_max, " << kinds[CGAL::Reeb_graph_pair_kind::loop]
            << " loop, " << kinds[CGAL::Reeb_graph_pair_kind::essential] << " essential\n"
            << "the most persistent ones (% of the value range " << range << "):\n";
  for(std::size_t i = pairs.size() >= 4 ? pairs.size() - 4 : 0; i < pairs.size(); ++i)
    std::cout << "  " << CGAL::to_string(pairs[i].kind) << ": vertex " << rg[pairs[i].birth].vertex_index << " -> vertex "
              << rg[pairs[i].death].vertex_index << ", " << 100 * pairs[i].persistence / range << "%\n";

  // Remove everything below 5% of the range; the segmentation follows the graph.
  const std::size_t removed = CGAL::simplify_reeb_graph(rg, 0.05 * range, &segmentation);
  std::cout << "removed " << removed << " features below 5% of the range\n";
  print_graph("simplified", rg);
  for(auto e : CGAL::make_range(edges(rg))) {
    const auto& patch = segmentation.patches[rg[e].patch];
    std::cout << "  arc " << rg[source(e, rg)].vertex_index << " -> " << rg[target(e, rg)].vertex_index << ": patch "
              << rg[e].patch << ", " << CGAL::to_string(patch.type) << ", genus " << patch.genus << ", "
              << patch.faces << " faces\n";
  }

  // Or prune before contouring: remove the extrema of persistence below 5% from f itself.
  auto pruned = mesh.add_property_map<vertex_descriptor, double>("v:pruned", 0.).first;
  CGAL::Reeb_graph<Mesh> pruned_rg;
  t0 = std::chrono::steady_clock::now();
  const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, f, pruned, 0.05 * range);
  CGAL::compute_reeb_graph(mesh, pruned, pruned_rg);
  const double pruned_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "pruned before contouring: " << what.minima_removed << " minima and " << what.maxima_removed
            << " maxima removed from f in " << what.passes << " flooding passes; " << pruned_ms
            << " ms with the graph, against " << noisy_ms << " ms for the graph and segmentation of the noisy function\n";
  print_graph("graph of the pruned function", pruned_rg);

  const bool ok = num_vertices(rg) == 4 && CGAL::number_of_loops(rg) == 1 && segmentation.patches.size() == num_edges(rg) &&
                  num_vertices(pruned_rg) == 4 && CGAL::number_of_loops(pruned_rg) == 1;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
