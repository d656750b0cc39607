// The Reeb graph of a height function: compute it, list its nodes and arcs, and run Boost
// graph algorithms on it (it is a boost::adjacency_list).
//
//   reeb_graph_example [MESH]
//
// Without a mesh, the example reads the bundled genus-2 surface (data/genus2.off).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/height_function.h>
#include <CGAL/Reeb_graph/mesh_topology.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/copy.hpp>
#include <boost/graph/topological_sort.hpp>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Reeb_graph<Mesh> Reeb_graph;   // arcs point upward in function value

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : REEB_GRAPH_BUNDLED_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << filename << std::endl;
    return EXIT_FAILURE;
  }

  // The scalar function: height along a generic direction, stored in a vertex property map.
  auto f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
  CGAL::compute_height_function(mesh, f, K::Vector_3(0.3, 0.5, 0.81));

  Reeb_graph rg;
  try {
    CGAL::compute_reeb_graph(mesh, f, rg);
  } catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << "invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  // Nodes are critical vertices of the mesh; each arc is one patch of the mesh cut along the
  // critical loops, embedded as a polyline.
  std::cout << num_vertices(rg) << " nodes:\n";
  for(auto v : CGAL::make_range(vertices(rg)))
    std::cout << "  node " << v << ": " << CGAL::to_string(rg[v].type) << " at mesh vertex "
              << rg[v].vertex_index << ", f = " << rg[v].value << ", multiplicity " << rg[v].multiplicity << "\n";
  std::cout << num_edges(rg) << " arcs:\n";
  for(auto e : CGAL::make_range(edges(rg)))
    std::cout << "  arc " << source(e, rg) << " -> " << target(e, rg) << ": patch " << rg[e].patch
              << ", embedding of " << rg[e].embedding.size() << " points\n";

  // Boost graph algorithms work on the result directly. Arcs point upward, so the graph is
  // a DAG: a topological order lists the nodes by increasing function value along every arc.
  std::vector<std::size_t> order;
  boost::topological_sort(rg, std::back_inserter(order));   // reverse topological order
  std::cout << "topological order (from the top):";
  for(std::size_t v : order) std::cout << " " << v;
  std::cout << "\n";

  // Connected components of the undirected graph: one per connected component of the mesh.
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Undirected;
  Undirected u;
  boost::copy_graph(rg, u, boost::vertex_copy([](auto, auto) {}).edge_copy([](auto, auto) {}));
  std::vector<int> component(num_vertices(u));
  const int components = boost::connected_components(u, component.data());

  const CGAL::Mesh_topology topology = CGAL::compute_mesh_topology(mesh);
  std::cout << "components: " << components << " (mesh: " << topology.components << "); loops: "
            << CGAL::number_of_loops(rg) << " (mesh genus: " << topology.genus << ")\n";

  // On a closed orientable surface the number of loops of the Reeb graph is the genus.
  const bool ok = std::size_t(components) == topology.components &&
                  (topology.boundary_loops != 0 || long(CGAL::number_of_loops(rg)) == topology.genus);
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
