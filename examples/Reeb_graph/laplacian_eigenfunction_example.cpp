// Laplacian eigenfunctions (the paper's problem Pb2).
//
//   laplacian_eigenfunction_example [MESH [K]]
//
// Without a mesh, the example builds a unit sphere, whose Laplace-Beltrami eigenvalues are
// l(l+1) with multiplicity 2l+1: 0, 2 (x3), 6 (x5), ...

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/Reeb_graph/laplacian_eigenfunctions.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

Mesh make_unit_sphere(int subdivisions)
{
  Mesh m;
  CGAL::make_icosahedron(m, K::Point_3(0, 0, 0), 1.0);
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(subdivisions));
  for(vertex_descriptor v : vertices(m)) {
    const K::Vector_3 d = m.point(v) - CGAL::ORIGIN;
    m.point(v) = CGAL::ORIGIN + d / std::sqrt(d.squared_length());
  }
  return m;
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
    mesh = make_unit_sphere(4);
  const std::size_t k = argc > 2 ? std::size_t(std::atoi(argv[2])) : 1;

  try {
    // the 9 smallest eigenpairs of L_cot f = lambda B f, lumped mass
    const CGAL::Laplacian_eigenpairs ep = CGAL::compute_laplacian_eigenpairs(mesh, 9);
    std::cout << num_vertices(mesh) << " vertices\ncotangent Laplacian, lumped mass, eigenvalues:";
    for(double l : ep.eigenvalues) std::cout << " " << l;
    std::cout << "\n";

    // the k-th non-trivial eigenfunction, written into a vertex property map
    auto f = mesh.add_property_map<vertex_descriptor, double>("v:eigenfunction", 0.).first;
    CGAL::Laplacian_eigen_options options;
    options.mass = CGAL::Mass_matrix::mixed_voronoi;
    const CGAL::Laplacian_eigenfunction_result r = CGAL::compute_laplacian_eigenfunction(mesh, f, k, options);
    double fmin = 0, fmax = 0;
    for(vertex_descriptor v : vertices(mesh)) { fmin = (std::min)(fmin, f[v]); fmax = (std::max)(fmax, f[v]); }
    std::cout << "eigenfunction " << k << " (mixed Voronoi mass): eigenvalue " << r.eigenvalue
              << (r.repeated ? " (repeated)" : "") << ", values in [" << fmin << ", " << fmax << "]\n";

    // the standard problem L f = lambda f with the graph Laplacian
    options.problem = CGAL::Laplacian_eigenproblem::uniform;
    const CGAL::Laplacian_eigenfunction_result u = CGAL::compute_laplacian_eigenfunction(mesh, f, k, options);
    std::cout << "graph Laplacian, eigenvalues:";
    for(double l : u.eigenvalues) std::cout << " " << l;
    std::cout << std::endl;
  }
  catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
