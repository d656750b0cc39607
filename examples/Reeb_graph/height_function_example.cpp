// Height function of a triangle mesh along a direction.
//
//   height_function_example [MESH [X Y Z]]
//
// Without a mesh, the example builds a torus lying on its side, whose height along z has
// one minimum, two saddles and one maximum.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Reeb_graph/height_function.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

// A torus around the x axis (so that z is a "vertical" height with 4 critical points):
// nu x nv vertices, radii R and r.
Mesh make_torus(int nu, int nv, double R, double r)
{
  Mesh m;
  const double pi = 3.14159265358979323846;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + 0.25) / nu, v = 2 * pi * (j + 0.125) / nv;
      const double rho = R + r * std::cos(v);
      m.add_vertex(K::Point_3(r * std::sin(v), rho * std::cos(u), rho * std::sin(u)));
    }
  auto vid = [&](int i, int j) { return vertex_descriptor(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(vid(i, j), vid(i + 1, j), vid(i + 1, j + 1));
      m.add_face(vid(i, j), vid(i + 1, j + 1), vid(i, j + 1));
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
    mesh = make_torus(48, 24, 1.0, 0.4);

  K::Vector_3 direction(0, 0, 1);
  if(argc > 4)
    direction = K::Vector_3(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]));

  auto f = mesh.add_property_map<vertex_descriptor, double>("v:height", 0.).first;
  try {
    CGAL::compute_height_function(mesh, f, direction);
  }
  catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  vertex_descriptor vmin = *vertices(mesh).begin(), vmax = vmin;
  for(vertex_descriptor v : vertices(mesh)) {
    if(f[v] < f[vmin]) vmin = v;
    if(f[v] > f[vmax]) vmax = v;
  }
  std::cout << num_vertices(mesh) << " vertices, height along " << direction << "\n"
            << "  minimum " << f[vmin] << " at vertex " << std::size_t(vmin) << "\n"
            << "  maximum " << f[vmax] << " at vertex " << std::size_t(vmax) << std::endl;
  return EXIT_SUCCESS;
}
