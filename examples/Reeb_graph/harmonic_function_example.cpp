// Harmonic functions with Dirichlet constraints (the paper's problem Pb1).
//
//   harmonic_function_example [MESH]
//
// Without a mesh, the example builds a torus. It first lets the package pick a far pair of
// vertices (minimum and maximum); then it constrains two minima and one maximum itself.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Reeb_graph/harmonic_function.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

Mesh make_torus(int nu, int nv, double R, double r)
{
  Mesh m;
  const double pi = 3.14159265358979323846;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + 0.25) / nu, v = 2 * pi * (j + 0.125) / nv;
      const double rho = R + r * std::cos(v);
      m.add_vertex(K::Point_3(rho * std::cos(u), rho * std::sin(u), r * std::sin(v)));
    }
  auto vid = [&](int i, int j) { return vertex_descriptor(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(vid(i, j), vid(i + 1, j), vid(i + 1, j + 1));
      m.add_face(vid(i, j), vid(i + 1, j + 1), vid(i, j + 1));
    }
  return m;
}

// Number of local minima and maxima of f, vertices ordered by (f, index).
std::pair<int, int> count_extrema(const Mesh& m, Mesh::Property_map<vertex_descriptor, double> f)
{
  int minima = 0, maxima = 0;
  for(vertex_descriptor v : vertices(m)) {
    bool lower = false, upper = false;
    for(vertex_descriptor w : CGAL::vertices_around_target(m.halfedge(v), m)) {
      const bool below = f[w] < f[v] || (f[w] == f[v] && w < v);
      (below ? lower : upper) = true;
    }
    if(!lower) ++minima;
    if(!upper) ++maxima;
  }
  return std::make_pair(minima, maxima);
}

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc > 1) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
      std::cerr << "cannot read a triangle mesh from " << argv[1] << std::endl;
      return EXIT_FAILURE;
    }
  }
  else
    mesh = make_torus(64, 24, 1.0, 0.35);

  auto f = mesh.add_property_map<vertex_descriptor, double>("v:harmonic", 0.).first;
  try {
    // 1. automatic: 0 and 1 at an approximate diameter pair, mean-value weights
    const auto far = CGAL::compute_harmonic_function_between_far_vertices(mesh, f, CGAL::Laplacian_weights::mean_value);
    const std::pair<int, int> e1 = count_extrema(mesh, f);
    std::cout << num_vertices(mesh) << " vertices\n"
              << "far pair, mean-value weights: min at vertex " << far.minimum_index << ", max at vertex "
              << far.maximum_index << " (edge path length " << far.edge_path_length << "), residual "
              << far.relative_residual << ", " << e1.first << " minima, " << e1.second << " maxima\n";

    // 2. explicit constraints, cotangent weights: two minima and one maximum
    const vertex_descriptor a = far.minimum, b = far.maximum;
    vertex_descriptor c = *vertices(mesh).begin();   // the vertex where f is closest to 1/2
    for(vertex_descriptor v : vertices(mesh))
      if(std::abs(f[v] - 0.5) < std::abs(f[c] - 0.5)) c = v;
    std::vector<std::pair<vertex_descriptor, double> > constraints = { {a, 0.}, {c, 0.}, {b, 1.} };
    const CGAL::Harmonic_function_result r =
        CGAL::compute_harmonic_function(mesh, f, constraints, CGAL::Laplacian_weights::cotangent);
    const std::pair<int, int> e2 = count_extrema(mesh, f);
    std::cout << "minima at " << std::size_t(a) << " and " << std::size_t(c) << ", maximum at " << std::size_t(b)
              << ", cotangent weights: residual " << r.relative_residual << ", " << r.number_of_free_vertices
              << " unknowns, " << e2.first << " minima, " << e2.second << " maxima" << std::endl;
  }
  catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
