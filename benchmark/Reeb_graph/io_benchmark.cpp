// Benchmark "IO": reading a mesh file into a validated Surface_mesh with the package's reader
// (CGAL::read_mesh_for_reeb_graph) and with CGAL::IO::read_polygon_mesh (followed by
// CGAL::is_valid_polygon_mesh, so that both end with a mesh known to be valid), per format
// (OFF, OBJ, PLY ASCII and binary), on igea (134k vertices) and igea Loop-subdivided once and
// twice (537k, 2.15M vertices). The test files are written into a temporary folder.
//
//   io_benchmark [--mesh FILE] [--levels 0,1,2] [--repeat N] [--cgal-repeat N] [--keep DIR]
//
// Prints one markdown row per (mesh, format): the medians of N runs, in seconds, of the wall
// time and of the CPU time of the process (both readers run on one thread; on a shared
// machine the CPU time is the fairer measure, the wall time includes the waits for a core).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Reeb_graph/IO/read_mesh.h>

#include <algorithm>
#include <cstdint>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <time.h>
#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

struct Options
{
  std::string mesh = REEB_GRAPH_SHARED_MESHES "/igea.off";
  std::vector<int> levels = {0, 1, 2};
  int repeat = 5, cgal_repeat = 3;
  std::string keep;
};

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() { if(i + 1 >= argc) throw std::runtime_error(a + " needs a value"); return std::string(argv[++i]); };
    if(a == "--mesh") o.mesh = value();
    else if(a == "--repeat") o.repeat = std::stoi(value());
    else if(a == "--cgal-repeat") o.cgal_repeat = std::stoi(value());
    else if(a == "--keep") o.keep = value();
    else if(a == "--levels") {
      o.levels.clear();
      std::stringstream ss(value());
      for(std::string l; std::getline(ss, l, ',');) o.levels.push_back(std::stoi(l));
    } else throw std::runtime_error("unknown option " + a);
  }
  return o;
}

struct Times { double wall = 0, cpu = 0; };

double cpu_seconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

class Stopwatch
{
public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(cpu_seconds()) {}
  Times elapsed() const
  {
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count(), cpu_seconds() - cpu_};
  }
private:
  std::chrono::steady_clock::time_point wall_;
  double cpu_;
};

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Loop subdivision, as the benchmark of compute_reeb_graph makes its larger meshes.
void loop_subdivide_once(Mesh& m)
{
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  if(m.has_garbage()) m.collect_garbage();
}

struct Format { const char* name; const char* extension; bool binary; };

// PLY with double coordinates, written here: CGAL 5.5's write_PLY() for a Surface_mesh writes
// its property maps too, and its binary mode depends on the state of the stream.
void write_ply(const Mesh& m, std::ofstream& out, bool binary)
{
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\nelement vertex " << m.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.number_of_faces()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.precision(17);
  for(auto v : m.vertices()) {
    const double c[3] = {m.point(v).x(), m.point(v).y(), m.point(v).z()};
    if(binary) out.write(reinterpret_cast<const char*>(c), sizeof c);   // a little-endian host
    else out << c[0] << ' ' << c[1] << ' ' << c[2] << '\n';
  }
  for(auto f : m.faces()) {
    std::int32_t ids[3];
    int k = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) ids[k++] = std::int32_t(v);
    if(binary) { out.put(char(3)); out.write(reinterpret_cast<const char*>(ids), sizeof ids); }
    else out << "3 " << ids[0] << ' ' << ids[1] << ' ' << ids[2] << '\n';
  }
}

void write_mesh(const Mesh& m, const std::string& path, const Format& f)
{
  std::ofstream out(path, std::ios::binary);
  bool ok = true;
  if(std::string(f.extension) == "ply") write_ply(m, out, f.binary);
  else if(std::string(f.extension) == "obj")
    ok = CGAL::IO::write_OBJ(out, m, CGAL::parameters::stream_precision(17));
  else
    ok = CGAL::IO::write_OFF(out, m, CGAL::parameters::stream_precision(17));
  if(!ok || !out) throw std::runtime_error("cannot write " + path);
}

// the package's reader: the result is valid by construction (and checked in the tests)
Times time_ours(const std::string& path, std::size_t& vertices)
{
  Mesh m;
  const Stopwatch watch;
  CGAL::read_mesh_for_reeb_graph(path, m);
  const Times s = watch.elapsed();
  vertices = m.number_of_vertices();
  return s;
}

Times time_cgal(const std::string& path, std::size_t& vertices)
{
  Mesh m;
  const Stopwatch watch;
  const bool ok = CGAL::IO::read_polygon_mesh(path, m) && CGAL::is_valid_polygon_mesh(m);
  const Times s = watch.elapsed();
  if(!ok) throw std::runtime_error("CGAL::IO::read_polygon_mesh failed on " + path);
  vertices = m.number_of_vertices();
  return s;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    const Options o = parse(argc, argv);
    namespace fs = std::filesystem;
    const fs::path dir = o.keep.empty() ? fs::temp_directory_path() / ("reeb_graph_io_benchmark." + std::to_string(::getpid()))
                                        : fs::path(o.keep);
    fs::create_directories(dir);
    const Format formats[] = {{"OFF ASCII", "off", false}, {"OBJ", "obj", false},
                              {"PLY ASCII", "ply", false}, {"PLY binary", "ply", true}};
    std::cout << "| mesh | vertices | format | file (MB) | ours wall (s) | ours CPU (s) | read_polygon_mesh wall (s) | "
                 "read_polygon_mesh CPU (s) | ratio (CPU) |\n|---|---|---|---|---|---|---|---|---|\n";
    Mesh base;
    CGAL::read_mesh_for_reeb_graph(o.mesh, base);
    int level = 0;
    for(int target : o.levels) {
      for(; level < target; ++level) loop_subdivide_once(base);
      const std::string name = fs::path(o.mesh).stem().string() + (level ? " x Loop" + std::to_string(level) : "");
      for(const Format& f : formats) {
        const std::string path = (dir / (fs::path(o.mesh).stem().string() + std::to_string(level) +
                                         (f.binary ? "_binary." : ".") + f.extension)).string();
        write_mesh(base, path, f);
        std::size_t vertices = 0, cgal_vertices = 0;
        std::vector<double> ours_wall, ours_cpu, cgal_wall, cgal_cpu;
        for(int r = 0; r < o.repeat; ++r) {
          const Times t = time_ours(path, vertices);
          ours_wall.push_back(t.wall);
          ours_cpu.push_back(t.cpu);
        }
        for(int r = 0; r < o.cgal_repeat; ++r) {
          const Times t = time_cgal(path, cgal_vertices);
          cgal_wall.push_back(t.wall);
          cgal_cpu.push_back(t.cpu);
        }
        if(o.cgal_repeat > 0 && cgal_vertices != vertices) throw std::runtime_error("vertex counts differ on " + path);
        char row[320], cgal[128] = "- | - | -";
        if(o.cgal_repeat > 0)
          std::snprintf(cgal, sizeof cgal, "%.3f | %.3f | %.1fx", median(cgal_wall), median(cgal_cpu), median(cgal_cpu) / median(ours_cpu));
        std::snprintf(row, sizeof row, "| %s | %zu | %s | %.0f | %.3f | %.3f | %s |\n", name.c_str(), vertices, f.name,
                      double(fs::file_size(path)) / 1e6, median(ours_wall), median(ours_cpu), cgal);
        std::cout << row << std::flush;
        if(o.keep.empty()) fs::remove(path);
      }
    }
    if(o.keep.empty()) fs::remove_all(dir);
    std::cout << "(medians: ours of " << o.repeat << " runs, read_polygon_mesh of " << o.cgal_repeat << ")\n";
    return 0;
  } catch(const std::exception& e) {
    std::cerr << "io_benchmark: " << e.what() << "\n";
    return 1;
  }
}
