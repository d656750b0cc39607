// The segmentation that comes with the Reeb graph: the mesh cut along the critical loops,
// one patch per arc (a cone at an extremum, a cylinder between two saddles, a junction where
// more loops meet), and the critical loops themselves.
//
//   segmentation_example [MESH]
//
// Without a mesh, the example reads the bundled genus-2 surface (data/genus2.off).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/height_function.h>

#include <cstdlib>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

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

  // The segmentation is an output named parameter, passed by pointer.
  CGAL::Reeb_graph<Mesh> rg;
  CGAL::Reeb_graph_segmentation<Point> seg;
  try {
    CGAL::compute_reeb_graph(mesh, f, rg, CGAL::parameters::segmentation(&seg));
  } catch(const CGAL::Reeb_graph_error& e) {
    std::cerr << "invalid input: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }

  std::cout << "cut mesh: " << num_vertices(seg.mesh) << " vertices, " << num_faces(seg.mesh) << " faces (input: "
            << num_vertices(mesh) << ", " << num_faces(mesh) << ")\n";

  // Patch i is swept by the arc whose `patch` is i.
  std::map<CGAL::Reeb_graph_patch_type, std::size_t> count;
  bool all_genus_0 = true;
  for(auto e : CGAL::make_range(edges(rg))) {
    const auto& p = seg.patches[rg[e].patch];
    ++count[p.type];
    all_genus_0 = all_genus_0 && p.genus == 0;
    std::cout << "  arc " << rg[source(e, rg)].vertex_index << " -> " << rg[target(e, rg)].vertex_index
              << ": patch " << rg[e].patch << ", " << CGAL::to_string(p.type) << ", " << p.faces
              << " faces, area " << p.area << ", genus " << p.genus << ", " << p.critical_boundary_components
              << " boundary component(s) along critical loops; loops at its ends: " << p.lower_loops.size()
              << " below, " << p.upper_loops.size() << " above\n";
  }
  std::cout << "patches: " << count[CGAL::Reeb_graph_patch_type::cone] << " cones, "
            << count[CGAL::Reeb_graph_patch_type::cylinder] << " cylinders, "
            << count[CGAL::Reeb_graph_patch_type::junction] << " junctions\n";

  // The critical loops: each one runs through its saddle and separates two patches.
  std::cout << seg.loops.size() << " critical loops:\n";
  for(std::size_t i = 0; i < seg.loops.size(); ++i) {
    const auto& l = seg.loops[i];
    std::cout << "  loop " << i << ": saddle " << l.saddle << (l.closed ? ", closed" : ", ends on the border")
              << ", " << l.crossings.size() << " edge crossings, barycenter (" << l.barycenter
              << "), patch " << l.patch_below << " below, patch " << l.patch_above << " above\n";
  }

  // The face -> patch map of the cut mesh, e.g. to colour it.
  std::size_t faces_in_patch_0 = 0;
  for(auto fd : faces(seg.mesh))
    if(seg.face_patch[std::size_t(fd)] == 0) ++faces_in_patch_0;

  // Once every saddle is processed, every patch has genus 0 (paper, section 2.4).
  const bool ok = all_genus_0 && seg.patches.size() == num_edges(rg) && faces_in_patch_0 == seg.patches[0].faces;
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
