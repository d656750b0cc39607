// The consumer of an installed Reeb_graph: the Reeb graph of a height function on a torus
// has one loop. Also checks that the compile definitions of the installing build came along.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/height_function.h>

#include <cmath>
#include <iostream>
#include <vector>

#if defined(REEB_GRAPH_HAS_SPECTRA) != EXPECT_SPECTRA
#error "REEB_GRAPH_HAS_SPECTRA does not match the build that installed Reeb_graph"
#endif
#if defined(CGAL_LINKED_WITH_TBB) != EXPECT_TBB
#error "CGAL_LINKED_WITH_TBB does not match the build that installed Reeb_graph"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main()
{
  const int nu = 24, nv = 12;
  const double pi = 3.14159265358979323846;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + 0.29) / nu, w = 2 * pi * (j + 0.37) / nv;
      v.push_back(mesh.add_vertex(K::Point_3((1 + 0.4 * std::cos(w)) * std::cos(u), (1 + 0.4 * std::cos(w)) * std::sin(u),
                                             0.4 * std::sin(w))));
    }
  auto at = [&](int i, int j) { return v[(i % nu) * nv + j % nv]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  auto f = mesh.add_property_map<Mesh::Vertex_index, double>("v:f").first;
  CGAL::compute_height_function(mesh, f, K::Vector_3(0.3, 0.5, 0.81));
  CGAL::Reeb_graph<Mesh> rg;
  CGAL::compute_reeb_graph(mesh, f, rg);
  std::cout << "consumer: " << num_vertices(rg) << " nodes, " << num_edges(rg) << " arcs, "
            << CGAL::number_of_loops(rg) << " loops\n";
  return (num_vertices(rg) == 4 && CGAL::number_of_loops(rg) == 1) ? 0 : 1;
}
