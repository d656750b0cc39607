// Geodesic distance from source vertices, estimated with the heat method.
//
//   geodesic_distance_example [MESH [V ...]]
//
// Without a mesh, the example builds a unit sphere (icosahedron, Loop-subdivided and
// projected) and measures the distance from its north pole: the farthest point, the south
// pole, is at distance pi.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/Reeb_graph/geodesic_distance_function.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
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
  std::vector<vertex_descriptor> sources;
  if(argc > 1) {
    if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh)) {
      std::cerr << "cannot read a triangle mesh from " << argv[1] << std::endl;
      return EXIT_FAILURE;
    }
    for(int i = 2; i < argc; ++i) sources.push_back(vertex_descriptor(std::atoi(argv[i])));
  }
  else
    mesh = make_unit_sphere(4);
  if(sources.empty()) {
    // the highest vertex (the north pole of the default sphere)
    vertex_descriptor top = *vertices(mesh).begin();
    for(vertex_descriptor v : vertices(mesh))
      if(mesh.point(v).z() > mesh.point(top).z()) top = v;
    sources.push_back(top);
  }

  auto f = mesh.add_property_map<vertex_descriptor, double>("v:distance", 0.).first;
  for(CGAL::Geodesic_mode mode : { CGAL::Geodesic_mode::intrinsic_delaunay, CGAL::Geodesic_mode::direct }) {
    try {
      CGAL::compute_geodesic_distance_function(mesh, f, sources, mode);
    }
    catch(const CGAL::Reeb_graph_error& e) {
      std::cerr << e.what() << std::endl;
      return EXIT_FAILURE;
    }
    vertex_descriptor far = sources.front();
    for(vertex_descriptor v : vertices(mesh))
      if(f[v] > f[far]) far = v;
    std::cout << (mode == CGAL::Geodesic_mode::direct ? "direct:             " : "intrinsic Delaunay: ")
              << num_vertices(mesh) << " vertices, " << sources.size() << " source(s), farthest vertex "
              << std::size_t(far) << " at distance " << f[far] << std::endl;
  }
  return EXIT_SUCCESS;
}
