// Reeb graphs of a time-varying function (paper, section 4.3): one Reeb_graph_builder does the
// work that depends on the mesh only (validation; a copy only for other mesh types) once,
// and then computes the graph of every frame. Here the frames are height functions along a
// direction that turns around the mesh.
//
//   time_varying_example [MESH [FRAMES]]
//
// Without a mesh, the example reads the bundled genus-2 surface (data/genus2.off); 24 frames.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/height_function.h>
#include <CGAL/Reeb_graph/mesh_topology.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : REEB_GRAPH_BUNDLED_MESH;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 24;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh) || frames < 1) {
    std::cerr << "usage: time_varying_example [MESH [FRAMES]] (cannot read a triangle mesh from " << filename << ")\n";
    return EXIT_FAILURE;
  }
  const CGAL::Mesh_topology topology = CGAL::compute_mesh_topology(mesh);
  auto f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;

  try {
    // The mesh must outlive the builder and stay unchanged; f may change between calls.
    CGAL::Reeb_graph_builder<Mesh> builder(mesh);
    CGAL::Reeb_graph<Mesh> rg;
    bool ok = true;
    double total_ms = 0;
    const double pi = 3.14159265358979323846;
    for(int k = 0; k < frames; ++k) {
      // The height direction turns about a tilted axis.
      const double t = 2 * pi * (k + 0.37) / frames;
      const K::Vector_3 direction(std::cos(t), 0.6 * std::sin(t), 0.45 + 0.3 * std::sin(2 * t));
      CGAL::compute_height_function(mesh, f, direction);
      builder(f, rg);   // rg is cleared and filled again

      std::map<CGAL::Critical_point_type, int> count;
      for(auto v : CGAL::make_range(vertices(rg))) ++count[rg[v].type];
      const double ms = 1e3 * builder.step_times().total();
      total_ms += ms;
      std::cout << "frame " << k << ": " << count[CGAL::Critical_point_type::minimum] << " minima, "
                << count[CGAL::Critical_point_type::saddle] << " saddles, " << count[CGAL::Critical_point_type::maximum]
                << " maxima; " << num_edges(rg) << " arcs, " << CGAL::number_of_loops(rg) << " loops; "
                << builder.number_of_critical_contours() << " critical loops; " << ms << " ms\n";
      // Every frame: as many loops as handles (closed orientable surface).
      if(topology.boundary_loops == 0 && long(CGAL::number_of_loops(rg)) != topology.genus) ok = false;
    }
    std::cout << frames << " frames in " << total_ms << " ms (the mesh was prepared once)\n";
    return ok ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << "invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
