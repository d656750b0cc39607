// reeb_graph: the command-line tool of the package.
//
//   reeb_graph [MESH] [--function SPEC] [--scalars FILE] [--json FILE|-] [--out DIR] [--persistence EPS[%]] [--prune EPS[%]]
//              [--contouring auto|all|loop] [--quiet]
//
// Reads a triangle mesh (OFF, OBJ or PLY; without MESH, the bundled genus-2 surface), takes
// a scalar function (default: height along a fixed generic direction), computes its Reeb
// graph and prints a summary; --json writes the graph, --out DIR every output (graph, embedding,
// loops, segmentation, picture). Steps longer than a second show their progress on stderr when
// it is a terminal (not with --quiet). Invalid input: one line on stderr, exit status 2.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/mesh_topology.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>
#include <CGAL/Reeb_graph/Reeb_graph_tracking.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Reeb_graph/IO/write_json.h>
#include <CGAL/Reeb_graph/IO/write_dot.h>
#include <CGAL/Reeb_graph/IO/write_polylines.h>
#include <CGAL/Reeb_graph/IO/write_segmentation_ply.h>
#include <CGAL/Reeb_graph/IO/render_svg.h>
#include <CGAL/Reeb_graph/Reeb_graph_persistence.h>
#include <CGAL/Reeb_graph/function_simplification.h>

#include "function_spec.h"
#include "progress.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Reeb_graph_builder<Mesh, CGAL::Default, CGAL::Parallel_if_available_tag> Builder;

namespace {

const char* const usage =
  "usage: reeb_graph [MESH] [--function SPEC] [--scalars FILE] [--json FILE|-]\n"
  "  MESH              OFF, OBJ or PLY triangle mesh (default: the bundled genus-2 surface)\n"
  "  --function SPEC   height:X,Y,Z | geodesic:V[,V...] | harmonic[:min=V,...;max=V,...][:weights=cot|mean_value|uniform]\n"
  "                    | eigen:K[:standard]   (default: height:0.3,0.5,0.81)\n"
  "  --scalars FILE    one value per line, one line per vertex in file order\n"
  "  --json FILE|-     write the graph as JSON to FILE, or to standard output\n"
  "  --out DIR         write into DIR (created if missing): graph.json, graph.dot, graph_embedding.obj,\n"
  "                    critical_loops.obj, segmentation.ply, critical_points.ply, picture.svg\n"
  "                    (and picture.png when rsvg-convert is installed)\n"
  "  --frames FILE     a time-varying function: one line per vertex, one column per frame; prints one\n"
  "                    graph per frame and the tracking of critical points between frames\n"
  "                    (--json then writes {\"frames\": [graphs], \"tracking\": {...}})\n"
  "  --persistence EPS simplify the graph: remove branches and loops of persistence < EPS, an absolute\n"
  "                    value or EPS% of the value range (the graph files get the simplified graph; the\n"
  "                    segmentation and picture of --out stay those of the full graph)\n"
  "  --prune EPS       before contouring, remove the minima and maxima of persistence < EPS (absolute or\n"
  "                    EPS% of the value range) from the function: only the remaining saddles are contoured\n"
  "  --contouring PATH auto | all | loop: trace every saddle (the paper's path), only the loop saddles (the\n"
  "                    rest from join and split trees), or the cheaper of the two (default; all with --out,\n"
  "                    whose segmentation cuts along every critical loop anyway)\n"
  "  --quiet           no progress display on stderr (it is only shown when stderr is a terminal)\n";

struct Options
{
  std::string mesh = REEB_GRAPH_BUNDLED_MESH;
  bool bundled = true;
  std::string function = "height:0.3,0.5,0.81";
  std::string scalars, json;
  std::string out;
  std::string persistence, prune;
  std::string frames;
  std::string contouring = "auto";
  bool quiet = false;
};

CGAL::Reeb_graph_contouring contouring_of(const Options& o)
{
  if(o.contouring == "all" || (o.contouring == "auto" && !o.out.empty())) return CGAL::Reeb_graph_contouring::all_saddles;
  if(o.contouring == "loop") return CGAL::Reeb_graph_contouring::loop_saddles;
  return CGAL::Reeb_graph_contouring::automatic;
}

// --persistence / --prune EPS or EPS%: the number, and whether it is a percentage of the value range.
double parse_threshold(const std::string& option, const std::string& spec, bool& percent)
{
  percent = !spec.empty() && spec.back() == '%';
  const std::string number = percent ? spec.substr(0, spec.size() - 1) : spec;
  std::size_t used = 0;
  double value = -1;
  try { value = std::stod(number, &used); } catch(const std::exception&) { used = 0; }
  if(used == 0 || used != number.size() || !std::isfinite(value) || value < 0)
    throw CGAL::Reeb_graph_error(option + " needs a non-negative number, or a percentage such as 5%, not '" + spec + "'");
  return value;
}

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
    else if(a == "--out") o.out = value();
    else if(a == "--frames") o.frames = value();
    else if(a == "--persistence") { bool percent; o.persistence = value(); parse_threshold(a, o.persistence, percent); }
    else if(a == "--prune") { bool percent; o.prune = value(); parse_threshold(a, o.prune, percent); }
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--contouring") {
      o.contouring = value();
      if(o.contouring != "auto" && o.contouring != "all" && o.contouring != "loop")
        throw CGAL::Reeb_graph_error("--contouring needs auto, all or loop, not '" + o.contouring + "'");
    }
    else if(a == "--help" || a == "-h") { std::cout << usage; std::exit(0); }
    else if(!a.empty() && a[0] == '-' && a != "-") throw CGAL::Reeb_graph_error("unknown option " + a);
    else { o.mesh = a; o.bundled = false; }
  }
  return o;
}

// An output file stream with a buffer of 1 MB (the default 8 kB costs a system call for every
// few lines of a large mesh).
class Buffered_ofstream : public std::ofstream
{
public:
  explicit Buffered_ofstream(const std::string& path) : buffer_(std::size_t(1) << 20)
  {
    rdbuf()->pubsetbuf(buffer_.data(), std::streamsize(buffer_.size()));
    open(path, std::ios::binary);
  }
  // the stream is flushed here, while the buffer (a member, destroyed before the base) lives
  ~Buffered_ofstream() { if(is_open()) close(); }
private:
  std::vector<char> buffer_;
};

// Writes through a temporary file renamed at the end: no partial file is left on failure.
void write_file(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  if(path == "-") { write(std::cout); return; }
  const std::string tmp = path + ".tmp";
  {
    Buffered_ofstream out(tmp);
    if(out) write(out);
    out.close();   // a failed flush shows here
    if(!out) { std::remove(tmp.c_str()); throw CGAL::Reeb_graph_error("cannot write " + path); }
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw CGAL::Reeb_graph_error("cannot write " + path);
  }
}

// --out DIR: every file is written to a temporary name in DIR first and renamed only when all
// are written, so that an error leaves no partial file (and no DIR if it was created here).
void write_out_dir(const std::string& dir, const Builder& builder,
                   const CGAL::Reeb_graph<Mesh>& rg, const CGAL::Mesh_topology& topology,
                   const std::vector<std::size_t>& file_id, std::ostream& log)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool created = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if(!fs::is_directory(dir, ec)) throw CGAL::Reeb_graph_error("cannot create directory " + dir);
  const CGAL::Reeb_graph_view view = CGAL::automatic_reeb_graph_view(builder.cut_mesh(), rg);
  CGAL::Reeb_graph_dot_options dot;
  dot.view = view;
  dot.file_id = file_id;
  CGAL::Reeb_graph_svg_options svg;
  svg.views = {view, view.side()};
  svg.titles = {"front", "side"};
  CGAL::Reeb_graph_svg_statistics picture;
  const std::vector<std::pair<std::string, std::function<void(std::ostream&)> > > outputs = {
    {"graph.json", [&](std::ostream& os) { CGAL::write_reeb_graph_json(os, rg, topology, file_id); }},
    {"graph.dot", [&](std::ostream& os) { CGAL::write_reeb_graph_dot(os, rg, dot); }},
    {"graph_embedding.obj", [&](std::ostream& os) { CGAL::write_reeb_graph_embedding_obj(os, rg); }},
    {"critical_loops.obj", [&](std::ostream& os) { CGAL::write_critical_loops_obj(os, builder); }},
    {"segmentation.ply", [&](std::ostream& os) { CGAL::write_reeb_graph_segmentation_ply(os, builder); }},
    {"critical_points.ply", [&](std::ostream& os) { CGAL::write_reeb_graph_critical_points_ply(os, rg); }},
    {"picture.svg", [&](std::ostream& os) { picture = CGAL::render_reeb_graph_svg(os, builder, rg, svg); }}};
  auto path = [&](const std::string& name) { return (fs::path(dir) / name).string(); };
  auto tmp = [&](const std::string& name) { return (fs::path(dir) / ("." + name + ".tmp")).string(); };
  std::size_t started = 0;
  try {
    for(const auto& [name, write] : outputs) {
      ++started;
      Buffered_ofstream out(tmp(name));
      if(out) write(out);
      out.close();
      if(!out) throw CGAL::Reeb_graph_error("cannot write " + path(name));
    }
    for(const auto& output : outputs) // renaming onto a directory would fail half-way
      if(fs::is_directory(path(output.first), ec)) throw CGAL::Reeb_graph_error("cannot write " + path(output.first) + ": a directory");
    for(const auto& output : outputs) {
      fs::rename(tmp(output.first), path(output.first), ec);
      if(ec) throw CGAL::Reeb_graph_error("cannot write " + path(output.first) + ": " + ec.message());
    }
  } catch(...) {
    for(std::size_t i = 0; i < started; ++i) fs::remove(tmp(outputs[i].first), ec);
    if(created) fs::remove(dir, ec); // only if empty
    throw;
  }
  std::string png = "no picture.png (rsvg-convert not found)";
  if(std::system("command -v rsvg-convert >/dev/null 2>&1") == 0) {
    auto quote = [](const std::string& s) {
      std::string q = "'";
      for(char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    const std::string command = "rsvg-convert -o " + quote(tmp("picture.png")) + " " + quote(path("picture.svg"));
    if(std::system(command.c_str()) == 0 && (fs::rename(tmp("picture.png"), path("picture.png"), ec), !ec))
      png = "picture.png";
    else {
      fs::remove(tmp("picture.png"), ec);
      std::cerr << "reeb_graph: warning: rsvg-convert failed, no picture.png\n";
      png = "no picture.png";
    }
  }
  log << "wrote " << outputs.size() << " files into " << dir << "; picture " << picture.width << "x" << picture.height
      << " px, mesh as " << (picture.raster ? "PNG images" : std::to_string(picture.drawn_faces) + " polygons")
      << ", rendered in " << 1e3 * picture.seconds << " ms; " << png << "\n";
}

// Simplifies rg by persistence and prints what was removed and what is left.
void simplify_by_persistence(const std::string& spec, CGAL::Reeb_graph<Mesh>& rg, std::ostream& log)
{
  bool percent;
  const double value = parse_threshold("--persistence", spec, percent);
  const double range = CGAL::value_range(rg);
  const double eps = percent ? value / 100 * range : value;
  const std::size_t loops_before = CGAL::number_of_loops(rg);
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t removed = CGAL::simplify_reeb_graph(rg, eps);
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::map<CGAL::Critical_point_type, std::size_t> count;
  for(auto v : CGAL::make_range(vertices(rg))) ++count[rg[v].type];
  const std::size_t loops_removed = loops_before - CGAL::number_of_loops(rg);
  log << "persistence simplification: eps " << eps << " (" << (range > 0 ? 100 * eps / range : 0.)
      << "% of the value range " << range << "): removed " << removed << " features (" << removed - loops_removed
      << " branches, " << loops_removed << " loops) in " << ms << " ms\n"
      << "simplified graph: " << num_vertices(rg) << " nodes (" << count[CGAL::Critical_point_type::minimum]
      << " minima, " << count[CGAL::Critical_point_type::maximum] << " maxima, "
      << count[CGAL::Critical_point_type::saddle] << " saddles), " << num_edges(rg) << " arcs, "
      << CGAL::number_of_loops(rg) << " loops\n";
}

// --prune EPS: removes the small extrema from f itself (the tool's copy of the function).
void prune_function(const std::string& spec, const Mesh& mesh, Mesh::Property_map<vertex_descriptor, double> f, std::ostream& log)
{
  bool percent;
  const double value = parse_threshold("--prune", spec, percent);
  double lowest = f[*vertices(mesh).begin()], highest = lowest;
  for(vertex_descriptor v : vertices(mesh)) { lowest = (std::min)(lowest, f[v]); highest = (std::max)(highest, f[v]); }
  const double eps = percent ? value / 100 * (highest - lowest) : value;
  const auto t0 = std::chrono::steady_clock::now();
  const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, f, f, eps);
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log << "pruned before contouring: eps " << eps << ": removed " << what.minima_removed << " minima and "
      << what.maxima_removed << " maxima from the function (" << what.passes << " flooding passes) in " << ms << " ms\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// --frames FILE: one builder for all frames; consecutive graphs are matched by the tracker. The
// frames are read one at a time and each graph goes to the JSON file as soon as it is computed,
// so memory does not grow with the number of frames.
int run_frames(const Options& o, Mesh& mesh, const CGAL::Mesh_input_report& report, Builder& builder,
               const CGAL::Mesh_topology& topology, const std::vector<std::size_t>& file_id, std::ostream& log,
               Progress_display& progress)
{
  progress.step("reading the frames");
  CGAL::Reeb_graph_frame_reader frames(o.frames, report.file_vertices);
  auto f = mesh.add_property_map<vertex_descriptor, double>("v:frame", 0.).first;
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  CGAL::Reeb_graph_tracker tracker(0.05 * diagonal);
  log << "mesh: " << o.mesh << ": " << topology.vertices << " vertices, genus " << topology.genus << "; "
      << frames.number_of_frames() << " frames from " << o.frames << "\n";
  auto write_frames = [&](std::ostream& os) {
    if(!o.json.empty()) os << "{\"frames\": [\n";
    for(std::size_t k = 0; k < frames.number_of_frames(); ++k) {
      progress.step("computing the frames", double(k) / double(frames.number_of_frames()));
      const std::vector<double>& values = frames.frame(k);
      for(vertex_descriptor v : vertices(mesh)) f[v] = values[file_id[v]];
      CGAL::Reeb_graph<Mesh> rg;
      builder(f, rg);
      std::vector<std::size_t> arc_of_vertex(num_vertices(mesh));
      for(std::size_t i = 0; i < arc_of_vertex.size(); ++i) arc_of_vertex[i] = builder.arc_of_vertex(i);
      tracker.add_frame(rg, arc_of_vertex);
      std::map<CGAL::Critical_point_type, std::size_t> count;
      for(auto v : CGAL::make_range(vertices(rg))) ++count[rg[v].type];
      log << "frame " << k << ": " << count[CGAL::Critical_point_type::minimum] << " minima, "
          << count[CGAL::Critical_point_type::maximum] << " maxima, " << count[CGAL::Critical_point_type::saddle]
          << " saddles; " << num_vertices(rg) << " nodes, " << num_edges(rg) << " arcs, " << CGAL::number_of_loops(rg)
          << " loops; " << 1e3 * builder.step_times().total() << " ms\n";
      if(!o.json.empty()) {
        os << (k ? ",\n" : "");
        CGAL::write_reeb_graph_json(os, rg, topology, file_id);
      }
    }
    progress.done();
    if(o.json.empty()) return;
    const auto& track = tracker.graph();
    os << "],\n \"tracking\": {\"births\": " << tracker.number_of_births() << ", \"deaths\": "
       << tracker.number_of_deaths() << ", \"matches\": [";
    std::size_t i = 0;
    for(auto e : CGAL::make_range(edges(track))) {
      const auto &a = track[source(e, track)], &b = track[target(e, track)];
      os << (i++ ? ", " : "") << "{\"frame\": " << a.frame << ", \"node\": " << a.node << ", \"next_node\": " << b.node
         << ", \"distance\": " << track[e].distance << "}";
    }
    os << "]}}\n";
  };
  if(o.json.empty()) { std::ostringstream none; write_frames(none); }
  else write_file(o.json, write_frames);
  log << "tracking (same type within " << 0.05 * diagonal << "): " << num_edges(tracker.graph()) << " nodes followed, "
      << tracker.number_of_births() << " births, " << tracker.number_of_deaths() << " deaths\n";
  return 0;
}

int run(const Options& o)
{
  std::ostream& log = (o.json == "-") ? std::cerr : std::cout;
  Progress_display progress(o.quiet);
  Mesh mesh;
  const auto t_read = std::chrono::steady_clock::now();
  double read_seconds = 0;
  const CGAL::Mesh_input_report report = CGAL::read_mesh_for_reeb_graph(o.mesh, mesh, [&](const char* step, double x) {
    if(std::string(step) != "reading" && read_seconds == 0) read_seconds = seconds_since(t_read);
    progress.step(step, std::string(step) == "reading" ? x : -1);
  });
  const double build_seconds = seconds_since(t_read) - read_seconds;
  progress.done();
  for(const std::string& w : report.warnings) std::cerr << "reeb_graph: warning: " << w << "\n";
  auto input_id = mesh.property_map<vertex_descriptor, std::size_t>("v:input_id").first;
  std::vector<std::size_t> file_id(num_vertices(mesh));
  for(vertex_descriptor v : vertices(mesh)) file_id[v] = input_id[v];

  auto f = mesh.add_property_map<vertex_descriptor, double>("v:function", 0.).first;
  std::string function_text;
  if(!o.scalars.empty()) {
    progress.step("reading the scalars");
    const std::vector<double> values = CGAL::read_scalars(o.scalars, report.file_vertices);
    for(vertex_descriptor v : vertices(mesh)) f[v] = values[input_id[v]];
    function_text = "scalars from " + o.scalars;
  } else {
    progress.step("computing the function");
    function_text = fill_function_from_spec(o.function, mesh, f);
  }

  if(!o.prune.empty()) { progress.step("pruning"); prune_function(o.prune, mesh, f, log); }

  progress.step("computing the Reeb graph");
  const auto t_compute = std::chrono::steady_clock::now();
  const CGAL::Mesh_topology topology = CGAL::compute_mesh_topology(mesh);
  CGAL::Reeb_graph<Mesh> rg;
  Builder builder(mesh);
  builder.set_contouring(contouring_of(o));
  if(!o.frames.empty()) return run_frames(o, mesh, report, builder, topology, file_id, log, progress);
  builder(f, rg);
  const double compute_seconds = seconds_since(t_compute);
  progress.done();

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
      << CGAL::number_of_loops(rg) << " loops\n"
      << "contouring: "
      << (builder.contouring_used() == CGAL::Reeb_graph_contouring::loop_saddles ? "loop saddles" : "all saddles")
      << ", " << builder.number_of_traced_saddles() << " of " << builder.number_of_saddles() << " saddles traced, "
      << "cut along " << builder.number_of_critical_contours() << " critical contours crossing " << builder.critical_contour_length()
      << " edges\n"
      << "time (ms): order " << 1e3 * t.order << ", classify " << 1e3 * t.classify;
  if(builder.contouring_used() == CGAL::Reeb_graph_contouring::loop_saddles)
    log << ", sort " << 1e3 * t.sort << ", sweeps " << 1e3 * t.sweeps;
  log << ", trace " << 1e3 * t.trace << ", cut " << 1e3 * t.cut << ", patches " << 1e3 * t.patches;
  if(builder.contouring_used() == CGAL::Reeb_graph_contouring::loop_saddles)
    log << ", contour trees " << 1e3 * t.contour_tree;
  log << ", assemble " << 1e3 * t.assemble << ", total " << 1e3 * t.total() << "\n";
  if(!o.persistence.empty()) simplify_by_persistence(o.persistence, rg, log);
  const auto t_write = std::chrono::steady_clock::now();
  progress.step("writing");
  if(!o.json.empty())
    write_file(o.json, [&](std::ostream& os) { CGAL::write_reeb_graph_json(os, rg, topology, file_id); });
  if(!o.out.empty()) write_out_dir(o.out, builder, rg, topology, file_id, log);
  progress.done();
  log << "steps (s): read " << read_seconds << ", build the mesh " << build_seconds << ", compute "
      << compute_seconds << ", write " << seconds_since(t_write) << "\n";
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
