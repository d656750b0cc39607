// reeb_graph: the command-line tool of the package.
//
//   reeb_graph [MESH] [--function SPEC] [--scalars FILE] [--json FILE|-]
//
// Reads a triangle mesh (OFF, OBJ or PLY; without MESH, the bundled genus-2 surface), takes
// a scalar function (default: height along a fixed generic direction), computes its Reeb
// graph and prints a summary; --json writes the graph. Invalid input: one line on stderr,
// exit status 2.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/mesh_topology.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>
#include <CGAL/Reeb_graph/IO/write_json.h>

#include "function_spec.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;

namespace {

const char* const usage =
  "usage: reeb_graph [MESH] [--function SPEC] [--scalars FILE] [--json FILE|-]\n"
  "  MESH              OFF, OBJ or PLY triangle mesh (default: the bundled genus-2 surface)\n"
  "  --function SPEC   height:X,Y,Z | geodesic:V[,V...] | harmonic[:min=V,...;max=V,...][:weights=cot|mean_value|uniform]\n"
  "                    | eigen:K[:standard]   (default: height:0.3,0.5,0.81)\n"
  "  --scalars FILE    one value per line, one line per vertex in file order\n"
  "  --json FILE|-     write the graph as JSON to FILE, or to standard output\n";

struct Options
{
  std::string mesh = REEB_GRAPH_BUNDLED_MESH;
  bool bundled = true;
  std::string function = "height:0.3,0.5,0.81";
  std::string scalars, json;
};

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw CGAL::Reeb_graph_error("option " + a + " needs a value");
      return argv[++i];
    };
    if(a == "--function") o.function = value();
    else if(a == "--scalars") o.scalars = value();
    else if(a == "--json") o.json = value();
    else if(a == "--help" || a == "-h") { std::cout << usage; std::exit(0); }
    else if(!a.empty() && a[0] == '-' && a != "-") throw CGAL::Reeb_graph_error("unknown option " + a);
    else { o.mesh = a; o.bundled = false; }
  }
  return o;
}

// Writes through a temporary file renamed at the end: no partial file is left on failure.
void write_json_file(const std::string& path, const CGAL::Reeb_graph<Mesh>& rg,
                     const CGAL::Mesh_topology& topology, const std::vector<std::size_t>& file_id)
{
  if(path == "-") { CGAL::write_reeb_graph_json(std::cout, rg, topology, file_id); return; }
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if(!out) throw CGAL::Reeb_graph_error("cannot write " + path);
    CGAL::write_reeb_graph_json(out, rg, topology, file_id);
    if(!out) { std::remove(tmp.c_str()); throw CGAL::Reeb_graph_error("cannot write " + path); }
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw CGAL::Reeb_graph_error("cannot write " + path);
  }
}

int run(const Options& o)
{
  std::ostream& log = (o.json == "-") ? std::cerr : std::cout;
  Mesh mesh;
  const CGAL::Mesh_input_report report = CGAL::read_mesh_for_reeb_graph(o.mesh, mesh);
  for(const std::string& w : report.warnings) std::cerr << "reeb_graph: warning: " << w << "\n";
  auto input_id = mesh.property_map<vertex_descriptor, std::size_t>("v:input_id").first;
  std::vector<std::size_t> file_id(num_vertices(mesh));
  for(vertex_descriptor v : vertices(mesh)) file_id[v] = input_id[v];

  auto f = mesh.add_property_map<vertex_descriptor, double>("v:function", 0.).first;
  std::string function_text;
  if(!o.scalars.empty()) {
    const std::vector<double> values = CGAL::read_scalars(o.scalars, report.file_vertices);
    for(vertex_descriptor v : vertices(mesh)) f[v] = values[input_id[v]];
    function_text = "scalars from " + o.scalars;
  } else {
    function_text = fill_function_from_spec(o.function, mesh, f);
  }

  const CGAL::Mesh_topology topology = CGAL::compute_mesh_topology(mesh);
  CGAL::Reeb_graph<Mesh> rg;
  CGAL::Reeb_graph_builder<Mesh> builder(mesh);
  builder(f, rg);

  std::map<CGAL::Critical_point_type, std::size_t> count;
  for(auto v : CGAL::make_range(vertices(rg))) ++count[rg[v].type];
  const CGAL::Reeb_graph_step_times& t = builder.step_times();
  log << "mesh: " << o.mesh << (o.bundled ? " (bundled genus-2 surface)" : "") << "\n"
      << "  vertices " << topology.vertices << ", faces " << topology.faces << ", components "
      << topology.components << ", boundary loops " << topology.boundary_loops << ", genus " << topology.genus << "\n"
      << "function: " << function_text << "\n"
      << "critical points: " << count[CGAL::Critical_point_type::minimum] << " minima, "
      << count[CGAL::Critical_point_type::maximum] << " maxima, " << count[CGAL::Critical_point_type::saddle]
      << " saddles (nodes)\n"
      << "reeb graph: " << num_vertices(rg) << " nodes, " << num_edges(rg) << " arcs, "
      << CGAL::number_of_loops(rg) << " loops; " << builder.number_of_critical_contours()
      << " critical contours crossing " << builder.critical_contour_length() << " edges\n"
      << "time (ms): order " << 1e3 * t.order << ", classify " << 1e3 * t.classify << ", trace "
      << 1e3 * t.trace << ", cut " << 1e3 * t.cut << ", patches " << 1e3 * t.patches << ", assemble "
      << 1e3 * t.assemble << ", total " << 1e3 * t.total() << "\n";
  if(!o.json.empty()) write_json_file(o.json, rg, topology, file_id);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    return run(parse(argc, argv));
  } catch(const std::exception& e) {
    std::cerr << "reeb_graph: error: " << e.what() << "\n";
    return 2;
  }
}
