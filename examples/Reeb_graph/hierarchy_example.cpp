// The hierarchy of segmentations (paper, sections 2.3 and 4.2): the saddles are processed one
// at a time, and after each one a visitor sees the regions of the mesh cut along the critical
// loops processed so far, with their genus, and the adjacency graph A_k. The handles of the
// surface disappear one by one: once every saddle is processed, every region has genus 0.
//
//   hierarchy_example [MESH]
//
// Without a mesh, the example reads the bundled genus-2 surface (data/genus2.off).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/Reeb_graph_hierarchy.h>
#include <CGAL/Reeb_graph/height_function.h>

#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

// A model of the concept ReebGraphHierarchyVisitor: it prints the genus of the regions after
// each step and remembers the total genus of the last step.
struct Genus_printer : public CGAL::Reeb_graph_hierarchy_default_visitor
{
  long last_total_genus = -1;

  void after_saddle(const CGAL::Reeb_graph_hierarchy_step& step)
  {
    long total = 0;
    std::cout << "step " << step.step << ": saddle " << step.saddle << ", " << step.regions.size()
              << " regions of genus";
    for(const CGAL::Reeb_graph_hierarchy_region& r : step.regions) {
      std::cout << " " << r.genus;
      total += r.genus;
    }
    std::cout << " (total " << total << "); A_k: " << num_vertices(step.adjacency) << " nodes, "
              << num_edges(step.adjacency) << " arcs\n";
    last_total_genus = total;
  }
};

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : REEB_GRAPH_BUNDLED_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << filename << std::endl;
    return EXIT_FAILURE;
  }
  auto f = mesh.add_property_map<vertex_descriptor, double>("v:f", 0.).first;
  CGAL::compute_height_function(mesh, f, K::Vector_3(0.3, 0.5, 0.81));

  // The hierarchy replays the last computation of a builder.
  CGAL::Reeb_graph<Mesh> rg;
  try {
    CGAL::Reeb_graph_builder<Mesh> builder(mesh);
    builder(f, rg);
    std::cout << "Reeb graph: " << num_vertices(rg) << " nodes, " << num_edges(rg) << " arcs, "
              << CGAL::number_of_loops(rg) << " loops; " << builder.saddles_by_value().size() << " saddles\n";

    // The paper's default order: the saddles by increasing function value. Any order of all
    // the saddles works, e.g. by persistence.
    Genus_printer visitor;
    CGAL::compute_reeb_graph_hierarchy(builder, CGAL::saddles_by_value(builder), visitor);
    return visitor.last_total_genus <= 0 ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << "invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}
