// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Benchmark of the Reeb graph by minimal contouring (never part of the tests).
//
// For every mesh (generated scaling series, then the shared real meshes) and every function
// (smooth height, noisy height with s ~ n/10 saddles) it measures, each repeat in its own
// forked child process:
//   ours         Reeb_graph_builder construction + call (= what compute_reeb_graph does),
//                the builder's per-step times, n, s, L, peak memory above the loaded mesh;
//   cc           one PMP::connected_components call on the input mesh (the yardstick);
//   incremental  the paper's "count the shells after each saddle": PMP::connected_components
//                on the cut mesh, max(s,1) times (extrapolated past a time budget);
//   vtk          vtkReebGraph::Build(vtkPolyData*, vtkDataArray*) on the same mesh and values
//                (when built with VTK), stopped past a time budget; node/arc agreement.
// Two more sections use the same machinery:
//   functions    each scalar function of the package (height, geodesic distance, harmonic,
//                Laplacian eigenfunction) on the largest shared mesh and a 1M-vertex torus,
//                next to compute_reeb_graph on its result: which of the two dominates;
//   frames       a time-varying function (a slowly turning height): per-frame time of one
//                Reeb_graph_builder reused for every frame vs a fresh compute_reeb_graph.
// It writes raw.csv (one line per run), table.md (medians and ratios) and scaling.svg
// (log-log plots, drawn here: no plotting library).
//
//   reeb_graph_benchmark [--quick] [--out DIR] [--data DIR] [--no-vtk] [--only SUBSTRING]
//                        [--max-n N] [--vtk-budget S] [--incremental-budget S] [--mem-limit-gb G]
//                        [--sections graph,functions,frames] [--function-budget S] [--frames K]
//   reeb_graph_benchmark --profile SPEC [--function smooth|noisy|pruned] [--repeat K]
//                        [--profile-cc] [--parallel] [--child]
//       runs only our builder, in this process (for perf / valgrind), or with --child in a
//       forked child per repeat; SPEC is torus:N, loop:NAME:LEVELS (Loop subdivision of a
//       shared mesh) or a mesh file.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/function_simplification.h>
#include <CGAL/Reeb_graph/geodesic_distance_function.h>
#include <CGAL/Reeb_graph/harmonic_function.h>
#include <CGAL/Reeb_graph/height_function.h>
#ifdef REEB_GRAPH_HAS_SPECTRA
#include <CGAL/Reeb_graph/laplacian_eigenfunctions.h>
#endif
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/helpers.h>

#ifdef REEB_GRAPH_BENCHMARK_HAS_VTK
#include "vtk_peer.h"
#endif

#include <malloc.h>
#include <thread>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Face_index Face;
typedef Mesh::Property_map<Vertex, double> Scalar_map;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;

const double pi = 3.14159265358979323846;

double now_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// ------------------------------------------------------------------------------------------
// Options

struct Options
{
  bool quick = false;
  bool vtk = true;
  std::string out_dir = "results";
  std::string data_dir = REEB_GRAPH_SHARED_MESHES;
  std::string only;                 // run only meshes whose name contains this
  std::size_t max_n = 0;            // 0: no limit
  double vtk_budget = 60;           // seconds for one vtkReebGraph::Build
  double vtk_repeat_limit = 5;      // a VTK run longer than this is not repeated
  double vtk_budget_real = 10;      // budget for the real meshes (the scaling series get vtk_budget)
  std::size_t vtk_max_n = 0;        // 0: no limit
  double incremental_budget = 10;   // seconds of re-counting before extrapolating
  double ours_budget = 300;         // guard for our own runs
  std::size_t max_L = 11000000;     // configurations with a longer predicted L are not run
  std::size_t max_L_real = 2000000; // the same for the real meshes
  double mem_limit_gb = 6;          // address-space cap of each child above the parent
  int repeats_small = 5, repeats_large = 3;
  std::size_t large_n = 200000;     // meshes with at least this many vertices are "large"
  double noise_saddle_ratio = 0.1;  // noisy f: target s / n
  // the parts of the run: "graph" (the series above), "functions", "frames"
  std::set<std::string> sections = {"graph", "functions", "frames"};
  double function_budget = 600;     // seconds for one scalar function (compute_reeb_graph comes on top)
  int frames = 16;                  // frames of the time-varying function
  std::string bundled_mesh = REEB_GRAPH_BUNDLED_MESH;   // the examples' genus-2 mesh
  // profile mode
  std::string profile;
  std::string profile_function = "smooth";
  int profile_repeat = 3;
  bool profile_cc = false;
  bool profile_parallel = false;   // a builder with Parallel_if_available_tag
  bool profile_child = false;      // each repeat in a forked child, as the benchmark runs it
};

// ------------------------------------------------------------------------------------------
// Memory: /proc/self/status of the child that runs one configuration

long minor_page_faults()
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return long(u.ru_minflt);
}

double cpu_seconds()
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

long status_kb(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t len = std::strlen(key);
  while(std::getline(in, line))
    if(line.compare(0, len, key) == 0) return std::atol(line.c_str() + len);
  return -1;
}

// Gives the free heap pages inherited from the parent back to the system, so that the child's
// allocations show up as an increase of its resident set; then the resident set is the baseline.
long memory_baseline_kb()
{
  malloc_trim(0);
  // Resets the peak resident set (VmHWM) to the current one (Linux >= 4.0), so that the peak
  // read after the run is the peak of the run, not the resident set inherited at fork.
  std::ofstream("/proc/self/clear_refs") << "5";
  return status_kb("VmRSS:");
}

// Peak resident set above the baseline.
long memory_peak_above_kb(long baseline_kb) { return status_kb("VmHWM:") - baseline_kb; }

// ------------------------------------------------------------------------------------------
// Running one measurement in a child process

struct Kv
{
  std::ostringstream os;
  template <class T> void put(const std::string& k, const T& v) { os << k << ' ' << v << '\n'; }
  void put_double(const std::string& k, double v) { os << k << ' ' << std::setprecision(9) << v << '\n'; }
};

struct Child_result
{
  std::string status = "ok";   // ok, stopped, oom, crashed, error
  std::string message;
  long maxrss_kb = 0;          // the child's peak resident set (getrusage of the child, via wait4)
  std::map<std::string, std::string> kv;
  double num(const std::string& k, double def = std::nan("")) const
  {
    auto it = kv.find(k);
    return it == kv.end() ? def : std::atof(it->second.c_str());
  }
  std::string str(const std::string& k) const
  {
    auto it = kv.find(k);
    return it == kv.end() ? std::string() : it->second;
  }
};

std::string one_line(std::string s)
{
  for(char& c : s) if(c == '\n' || c == '\r' || c == ',' || c == '|') c = ' ';
  return s;
}

bool write_all(int fd, const std::string& s)
{
  std::size_t done = 0;
  while(done < s.size()) {
    const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
    if(w < 0) { if(errno == EINTR) continue; return false; }
    done += std::size_t(w);
  }
  return true;
}

Child_result run_in_child(const std::function<void(Kv&)>& job, double budget_s, double mem_limit_gb)
{
  int fds[2];
  if(pipe(fds) != 0) { Child_result r; r.status = "error"; r.message = "pipe failed"; return r; }
  std::cout.flush(); std::cerr.flush(); std::fflush(nullptr);
  malloc_trim(0);   // the parent's free heap pages are not part of the child's baseline either
  const pid_t pid = fork();
  if(pid < 0) { Child_result r; r.status = "error"; r.message = "fork failed"; return r; }
  if(pid == 0) {
    ::close(fds[0]);
    if(mem_limit_gb > 0) {
      const long vm_kb = status_kb("VmSize:");
      struct rlimit rl;
      rl.rlim_cur = rl.rlim_max = rlim_t(vm_kb) * 1024 + rlim_t(mem_limit_gb * 1073741824.0);
      setrlimit(RLIMIT_AS, &rl);
    }
    std::string out;
    try {
      Kv kv;
      job(kv);
      out = kv.os.str() + "status ok\n";
    } catch(const std::bad_alloc&) {
      out = "status oom\nmessage out of memory (cap " + std::to_string(mem_limit_gb) + " GB above the parent)\n";
    } catch(const std::exception& e) {
      out = "status error\nmessage " + one_line(e.what()) + "\n";
    }
    write_all(fds[1], out);
    ::close(fds[1]);
    _exit(0);
  }
  ::close(fds[1]);
  Child_result r;
  std::string data;
  const double deadline = now_seconds() + budget_s;
  bool stopped = false;
  char buf[1 << 16];
  for(;;) {
    const double left = deadline - now_seconds();
    if(left <= 0) { stopped = true; break; }
    struct pollfd p = {fds[0], POLLIN, 0};
    const int k = poll(&p, 1, int(std::min(left, 1.0) * 1000) + 1);
    if(k < 0) { if(errno == EINTR) continue; break; }
    if(k == 0) continue;
    const ssize_t got = ::read(fds[0], buf, sizeof buf);
    if(got < 0) { if(errno == EINTR) continue; break; }
    if(got == 0) break;
    data.append(buf, std::size_t(got));
  }
  if(stopped) kill(pid, SIGKILL);
  ::close(fds[0]);
  int st = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof ru);
  wait4(pid, &st, 0, &ru);
  r.maxrss_kb = long(ru.ru_maxrss);
  std::istringstream in(data);
  std::string line;
  while(std::getline(in, line)) {
    const auto sp = line.find(' ');
    if(sp == std::string::npos) r.kv[line] = "";
    else r.kv[line.substr(0, sp)] = line.substr(sp + 1);
  }
  if(stopped) { r.status = "stopped"; r.message = "stopped past " + std::to_string(int(budget_s)) + " s"; }
  else if(WIFSIGNALED(st)) {
    r.status = "crashed";
    std::ostringstream os;
    os << strsignal(WTERMSIG(st)) << " at a peak resident set of " << std::fixed << std::setprecision(1)
       << double(r.maxrss_kb) / 1048576.0 << " GB";
    if(mem_limit_gb > 0) os << " (address space capped at " << mem_limit_gb << " GB above the parent: probably out of memory)";
    r.message = os.str();
  }
  else if(r.kv.count("status")) { r.status = r.kv["status"]; r.message = r.kv["message"]; }
  else { r.status = "crashed"; r.message = "no result"; }
  return r;
}

// ------------------------------------------------------------------------------------------
// Meshes

// A torus whose tube radius varies along the ring, as an a x b grid of near-equilateral
// triangles; n = a * b vertices, vertex i*b + j at angles (2 pi i / a, 2 pi j / b).
Mesh make_torus(std::size_t target_n)
{
  const double R = 1.0, r = 0.35;
  const std::size_t a = std::max<std::size_t>(8, std::size_t(std::lround(std::sqrt(double(target_n) * R / r))));
  const std::size_t b = std::max<std::size_t>(4, std::size_t(std::lround(double(target_n) / double(a))));
  Mesh m;
  m.reserve(a * b, 3 * a * b, 2 * a * b);
  for(std::size_t i = 0; i < a; ++i)
    for(std::size_t j = 0; j < b; ++j) {
      const double u = 2 * pi * double(i) / double(a), v = 2 * pi * double(j) / double(b);
      const double rr = r * (1 + 0.2 * std::sin(3 * u));
      m.add_vertex(Point((R + rr * std::cos(v)) * std::cos(u), (R + rr * std::cos(v)) * std::sin(u), rr * std::sin(v)));
    }
  auto id = [&](std::size_t i, std::size_t j) { return Vertex(Mesh::size_type((i % a) * b + (j % b))); };
  for(std::size_t i = 0; i < a; ++i)
    for(std::size_t j = 0; j < b; ++j) {
      // Corners in this rotation, the face's halfedge makes a depth-first traversal of the faces
      // (PMP::connected_components) walk along the rows, in memory order: the yardstick runs in
      // its fast layout (about 10x faster at 300k vertices than the other rotation).
      if(m.add_face(id(i + 1, j + 1), id(i, j), id(i + 1, j)) == Mesh::null_face() ||
         m.add_face(id(i, j + 1), id(i, j), id(i + 1, j + 1)) == Mesh::null_face())
        throw std::logic_error("torus generator: non-manifold face");
    }
  return m;
}

bool load_mesh(const std::string& path, Mesh& m, std::string& why)
{
  m.clear();
  try {
    if(!CGAL::IO::read_polygon_mesh(path, m)) { why = "read_polygon_mesh failed"; return false; }
  } catch(const std::exception& e) { why = one_line(e.what()); return false; }
  if(num_faces(m) == 0) { why = "no faces"; return false; }
  if(m.has_garbage()) m.collect_garbage();
  return true;
}

void loop_subdivide_once(Mesh& m)
{
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  if(m.has_garbage()) m.collect_garbage();
}

// ------------------------------------------------------------------------------------------
// Scalar functions

std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// In [-1, 1], fixed per vertex index.
double noise_of(std::size_t i) { return double(splitmix64(i) >> 11) * (2.0 / 9007199254740992.0) - 1.0; }

std::vector<double> height_values(const Mesh& m)
{
  const double dx = 0.3, dy = 0.5, dz = 0.81, len = std::sqrt(dx * dx + dy * dy + dz * dz);
  std::vector<double> h(num_vertices(m));
  for(Vertex v : vertices(m)) {
    const Point& p = m.point(v);
    h[std::size_t(v)] = (dx * p.x() + dy * p.y() + dz * p.z()) / len;
  }
  return h;
}

double mean_edge_length(const Mesh& m)
{
  double sum = 0;
  std::size_t k = 0;
  for(auto e : edges(m)) {
    sum += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
    ++k;
  }
  return k ? sum / double(k) : 1;
}

// Saddles of a vertex function under the order (value, index), with the same link rule as
// the package (closed link: 2(k+1) sign changes; border path link: ceil(runs/2) - 1).
// Independent of the package: used to calibrate the noise and to report s.
struct Saddle_count { std::size_t saddles = 0, multiplicity = 0, minima = 0, maxima = 0; };

Saddle_count count_saddles(const Mesh& m, const std::vector<double>& f)
{
  Saddle_count c;
  auto less = [&](std::size_t a, std::size_t b) { return f[a] < f[b] || (f[a] == f[b] && a < b); };
  for(Vertex v : vertices(m)) {
    const auto h0 = halfedge(v, m);
    if(h0 == Mesh::null_halfedge()) continue;
    auto last = h0;
    for(auto h : CGAL::halfedges_around_target(h0, m)) if(is_border(h, m)) { last = h; break; }
    int changes = 0;
    bool border = false, any = false, first_lower = false;
    const std::size_t iv = v;
    for(auto h : CGAL::halfedges_around_target(last, m)) {
      if(is_border(h, m)) { border = true; continue; }
      const bool a = less(std::size_t(source(h, m)), iv), b = less(std::size_t(target(next(h, m), m)), iv);
      if(!any) { first_lower = a; any = true; }
      if(a != b) ++changes;
    }
    if(!any) continue;
    if(changes == 0) { if(first_lower) ++c.maxima; else ++c.minima; }
    else if(!border && changes > 2) { ++c.saddles; c.multiplicity += std::size_t(changes / 2 - 1); }
    else if(border && changes >= 2) { ++c.saddles; c.multiplicity += std::size_t((changes + 2) / 2 - 1); }
  }
  return c;
}

// The length L (edges crossed) of the critical contours: from every germ of every saddle (a
// star face whose other two corners lie on both sides of the saddle's level), follow the
// level face to face until it returns to the saddle or reaches the border, as the package's
// trace step does. Stops counting past `cap`. Lets the benchmark predict the cost of a
// configuration (ours is O(n + L)) before running it.
struct Contour_estimate { std::size_t L = 0, contours = 0; bool capped = false; };

Contour_estimate estimate_contours(const Mesh& m, const std::vector<double>& f, std::size_t cap)
{
  typedef Mesh::Halfedge_index H;
  auto less = [&](std::size_t a, std::size_t b) { return f[a] < f[b] || (f[a] == f[b] && a < b); };
  Contour_estimate e;
  std::vector<H> germs;
  std::vector<char> used;
  for(Vertex v : vertices(m)) {
    const auto h0 = halfedge(v, m);
    if(h0 == Mesh::null_halfedge()) continue;
    const std::size_t s = v;
    germs.clear();
    int changes = 0;
    bool border = false;
    for(auto h : CGAL::halfedges_around_target(h0, m)) {
      if(is_border(h, m)) { border = true; continue; }
      if(less(std::size_t(source(h, m)), s) != less(std::size_t(target(next(h, m), m)), s)) { germs.push_back(h); ++changes; }
    }
    const bool saddle = border ? changes >= 2 : changes > 2;
    if(!saddle) continue;
    used.assign(germs.size(), 0);
    for(std::size_t i = 0; i < germs.size(); ++i) {
      if(used[i]) continue;
      used[i] = 1;
      ++e.contours;
      H g = prev(germs[i], m);
      for(std::size_t step = 0; step < num_halfedges(m); ++step) {
        ++e.L;
        const H o = opposite(g, m);
        if(is_border(o, m)) break;
        const H nx = next(o, m);
        const std::size_t apex = target(nx, m);
        if(apex == s) {
          const auto it = std::find(germs.begin(), germs.end(), nx);
          if(it != germs.end()) used[std::size_t(it - germs.begin())] = 1;
          break;
        }
        g = less(apex, s) == less(std::size_t(source(o, m)), s) ? nx : next(nx, m);
      }
      if(e.L > cap) { e.capped = true; return e; }
    }
  }
  return e;
}

// smooth + A * mean_edge_length * noise, with A found by bisection (in log scale) so that the
// number of saddle vertices is close to ratio * n.
std::vector<double> noisy_values(const Mesh& m, const std::vector<double>& smooth, double ratio, double& amplitude)
{
  const double l = mean_edge_length(m);
  const std::size_t n = num_vertices(m);
  const double target = ratio * double(n);
  auto make = [&](double A) {
    std::vector<double> f(smooth);
    for(std::size_t i = 0; i < n; ++i) f[i] += A * l * noise_of(i);
    return f;
  };
  double lo = std::log(1e-4), hi = std::log(1e3);
  double best_A = std::exp(hi), best_err = 1e300;
  for(int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double s = double(count_saddles(m, make(std::exp(mid))).saddles);
    const double err = std::abs(s - target);
    if(err < best_err) { best_err = err; best_A = std::exp(mid); }
    if(err <= 0.01 * target + 0.5) break;
    if(s < target) lo = mid; else hi = mid;
  }
  amplitude = best_A;
  return make(best_A);
}

// ------------------------------------------------------------------------------------------
// The jobs (run in a child)

typedef CGAL::Reeb_graph<Mesh> Graph;

std::string signature_nodes(const Graph& rg)
{
  std::vector<long long> ids;
  for(auto v : CGAL::make_range(vertices(rg))) ids.push_back((long long)rg[v].vertex_index);
  std::sort(ids.begin(), ids.end());
  std::ostringstream os;
  for(long long x : ids) os << x << ' ';
  return os.str();
}

std::string signature_arcs(const Graph& rg)
{
  std::vector<std::pair<long long, long long> > arcs;
  for(auto e : CGAL::make_range(edges(rg))) {
    long long a = (long long)rg[source(e, rg)].vertex_index, b = (long long)rg[target(e, rg)].vertex_index;
    arcs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(arcs.begin(), arcs.end());
  std::ostringstream os;
  for(auto& p : arcs) os << p.first << ' ' << p.second << ' ';
  return os.str();
}

template <class ConcurrencyTag = CGAL::Sequential_tag>
void job_ours(const Mesh& mesh, Scalar_map f, bool signature, Kv& kv, bool whole_cut_size = true)
{
  const long base = memory_baseline_kb();
  const long faults0 = minor_page_faults();
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  CGAL::Reeb_graph_builder<Mesh, CGAL::Default, ConcurrencyTag> builder(mesh);
  const double t1 = now_seconds();
  Graph rg;
  builder(f, rg);
  const double t2 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("page_faults", minor_page_faults() - faults0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  const auto& st = builder.step_times();
  kv.put_double("setup", t1 - t0);
  kv.put_double("order", st.order);
  kv.put_double("classify", st.classify);
  kv.put_double("trace", st.trace);
  kv.put_double("cut", st.cut);
  kv.put_double("patches", st.patches);
  kv.put_double("assemble", st.assemble);
  kv.put_double("seconds", t2 - t0);
  kv.put("nodes", num_vertices(rg));
  kv.put("arcs", num_edges(rg));
  kv.put("loops", CGAL::number_of_loops(rg));
  std::size_t saddle_nodes = 0;
  for(auto v : CGAL::make_range(vertices(rg))) saddle_nodes += rg[v].type == CGAL::Critical_point_type::saddle;
  kv.put("saddle_nodes", saddle_nodes);
  kv.put("contours", builder.number_of_critical_contours());
  kv.put("L", builder.critical_contour_length());
  if(whole_cut_size) {   // made on demand: after the timing
    kv.put("cut_vertices", num_vertices(builder.cut_mesh()));
    kv.put("cut_faces", num_faces(builder.cut_mesh()));
  }
  if(signature) {
    kv.put("sig_nodes", signature_nodes(rg));
    kv.put("sig_arcs", signature_arcs(rg));
  }
}

void job_cc(const Mesh& mesh, Kv& kv)
{
  const long base = memory_baseline_kb();
  std::vector<std::size_t> component(num_faces(mesh));
  auto pm = boost::make_iterator_property_map(component.begin(), get(boost::face_index, mesh));
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const std::size_t k = PMP::connected_components(mesh, pm);
  const double t1 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  kv.put_double("seconds", t1 - t0);
  kv.put("components", k);
}

// The paper's incremental variant: after each saddle, the shells are counted again with a
// connected-components pass over the (progressively) cut mesh. Here the mesh is cut once by
// our builder, and the components of the finished cut mesh are counted max(s,1) times: an
// upper bound by at most the size growth of the cut mesh, and the O(s n) term of the paper.
void job_incremental(const Mesh& mesh, Scalar_map f, std::size_t s, double budget, Kv& kv)
{
  CGAL::Reeb_graph_builder<Mesh> builder(mesh);
  Graph rg;
  builder(f, rg);
  const Mesh& cut = builder.cut_mesh();
  auto contour = cut.property_map<Mesh::Edge_index, bool>("e:contour");
  if(!contour.second) throw std::runtime_error("the cut mesh has no e:contour property");
  std::vector<std::size_t> component(num_faces(cut));
  auto pm = boost::make_iterator_property_map(component.begin(), get(boost::face_index, cut));
  const std::size_t calls = std::max<std::size_t>(s, 1);
  std::vector<double> t;
  const double start = now_seconds();
  std::size_t shells = 0;
  while(t.size() < calls && (t.empty() || now_seconds() - start < budget)) {
    const double a = now_seconds();
    shells = PMP::connected_components(cut, pm, CGAL::parameters::edge_is_constrained_map(contour.first));
    t.push_back(now_seconds() - a);
  }
  const double measured = now_seconds() - start;
  std::vector<double> sorted(t);
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  kv.put("calls_done", t.size());
  kv.put("calls", calls);
  kv.put_double("measured", measured);
  kv.put_double("per_call", median);
  kv.put_double("seconds", t.size() == calls ? measured : median * double(calls));
  kv.put("shells", shells);
  kv.put("cut_faces", num_faces(cut));
}

#ifdef REEB_GRAPH_BENCHMARK_HAS_VTK
void job_vtk(const Mesh& mesh, const std::vector<double>& values, bool signature, Kv& kv)
{
  std::unique_ptr<Vtk_peer> peer;
  {
    std::vector<double> xyz;
    std::vector<long long> tris;
    xyz.reserve(3 * num_vertices(mesh));
    for(Vertex v : vertices(mesh)) {
      const Point& p = mesh.point(v);
      xyz.push_back(p.x()); xyz.push_back(p.y()); xyz.push_back(p.z());
    }
    tris.reserve(3 * num_faces(mesh));
    for(Face fc : faces(mesh))
      for(Vertex v : CGAL::vertices_around_face(halfedge(fc, mesh), mesh)) tris.push_back((long long)std::size_t(v));
    peer.reset(new Vtk_peer(xyz, tris, values));
  }
  const long base = memory_baseline_kb();
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const int code = peer->build();
  const double t1 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  if(code < 0) throw std::runtime_error("vtkReebGraph::Build returned " + Vtk_peer::error_text(code));
  kv.put_double("seconds", t1 - t0);
  kv.put("nodes", peer->number_of_nodes());
  kv.put("arcs", peer->number_of_arcs());
  if(signature) {
    std::vector<long long> nodes;
    std::vector<std::pair<long long, long long> > arcs;
    peer->signature(nodes, arcs);
    std::sort(nodes.begin(), nodes.end());
    for(auto& a : arcs) if(a.first > a.second) std::swap(a.first, a.second);
    std::sort(arcs.begin(), arcs.end());
    std::ostringstream os, oa;
    for(long long x : nodes) os << x << ' ';
    for(auto& a : arcs) oa << a.first << ' ' << a.second << ' ';
    kv.put("sig_nodes", os.str());
    kv.put("sig_arcs", oa.str());
  }
}
#endif

// ------------------------------------------------------------------------------------------
// Scalar functions of the package (section "functions"): each job computes one function
// through the public API, then compute_reeb_graph on it (job_ours), in the same child, so
// that the values need not travel back to the parent.

struct Scalar_function_spec
{
  std::string label;         // short, for raw.csv
  std::string description;   // for the table
  // Fills f and returns what the function chose or reports (source, pair, residual, eigenvalue).
  std::function<std::string(const Mesh&, Scalar_map, Vertex source)> compute;
};

const K::Vector_3 height_direction(0.3, 0.5, 0.81);

// The source of the geodesic distance: the lowest vertex along the height direction, an
// extremity of the shape (vertex 0 can be anywhere, e.g. in the middle of a torus row).
Vertex lowest_vertex(const Mesh& m)
{
  const std::vector<double> h = height_values(m);
  return Vertex(Mesh::size_type(std::min_element(h.begin(), h.end()) - h.begin()));
}

std::string geodesic(const Mesh& m, Scalar_map f, Vertex source, CGAL::Geodesic_mode mode)
{
  CGAL::compute_geodesic_distance_function(m, f, std::vector<Vertex>{source}, mode);
  return "source " + std::to_string(std::size_t(source));
}

std::string harmonic_far_pair(const Mesh& m, Scalar_map f, CGAL::Laplacian_weights weights)
{
  const auto r = CGAL::compute_harmonic_function_between_far_vertices(m, f, weights);
  std::ostringstream os;
  os << "pair " << r.minimum_index << " → " << r.maximum_index << "; residual " << std::setprecision(2)
     << r.relative_residual;
  return os.str();
}

#ifdef REEB_GRAPH_HAS_SPECTRA
std::string first_eigenfunction(const Mesh& m, Scalar_map f, CGAL::Laplacian_eigenproblem problem)
{
  CGAL::Laplacian_eigen_options options;
  options.problem = problem;
  const CGAL::Laplacian_eigenfunction_result r = CGAL::compute_laplacian_eigenfunction(m, f, 1, options);
  std::ostringstream os;
  os << "λ1 = " << std::setprecision(4) << r.eigenvalue << (r.repeated ? " (repeated)" : "") << "; Krylov "
     << r.krylov_dimension;
  return os.str();
}
#endif

std::vector<Scalar_function_spec> scalar_functions()
{
  typedef CGAL::Laplacian_weights W;
  std::vector<Scalar_function_spec> fs = {
    {"height", "height along (0.3, 0.5, 0.81)",
     [](const Mesh& m, Scalar_map f, Vertex) { CGAL::compute_height_function(m, f, height_direction); return std::string(); }},
    {"geodesic-direct", "geodesic distance, heat method, direct",
     [](const Mesh& m, Scalar_map f, Vertex s) { return geodesic(m, f, s, CGAL::Geodesic_mode::direct); }},
    {"geodesic-idt", "geodesic distance, heat method, intrinsic Delaunay",
     [](const Mesh& m, Scalar_map f, Vertex s) { return geodesic(m, f, s, CGAL::Geodesic_mode::intrinsic_delaunay); }},
    {"harmonic-cot", "harmonic, far pair, cotangent weights",
     [](const Mesh& m, Scalar_map f, Vertex) { return harmonic_far_pair(m, f, W::cotangent); }},
    {"harmonic-mean_value", "harmonic, far pair, mean-value weights",
     [](const Mesh& m, Scalar_map f, Vertex) { return harmonic_far_pair(m, f, W::mean_value); }},
    {"harmonic-uniform", "harmonic, far pair, uniform weights",
     [](const Mesh& m, Scalar_map f, Vertex) { return harmonic_far_pair(m, f, W::uniform); }}};
#ifdef REEB_GRAPH_HAS_SPECTRA
  typedef CGAL::Laplacian_eigenproblem P;
  fs.push_back({"eigen1-cot", "1st eigenfunction, L_cot f = λ B f (lumped B)",
                [](const Mesh& m, Scalar_map f, Vertex) { return first_eigenfunction(m, f, P::cotangent); }});
  fs.push_back({"eigen1-graph", "1st eigenfunction, graph Laplacian L f = λ f",
                [](const Mesh& m, Scalar_map f, Vertex) { return first_eigenfunction(m, f, P::uniform); }});
#endif
  return fs;
}

void job_scalar_function(const Mesh& mesh, Scalar_map f, const Scalar_function_spec& spec, Vertex source, Kv& kv)
{
  const long base = memory_baseline_kb();
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const std::string info = spec.compute(mesh, f, source);
  kv.put_double("fn_seconds", now_seconds() - t0);
  kv.put_double("fn_cpu", cpu_seconds() - c0);
  kv.put("fn_peak_kb", memory_peak_above_kb(base));
  kv.put("fn_info", one_line(info));
  std::vector<double> values(num_vertices(mesh));
  for(Vertex v : vertices(mesh)) values[std::size_t(v)] = f[v];
  kv.put("s", count_saddles(mesh, values).saddles);
  // The function's times must survive a failure of the graph (run_in_child drops the keys of
  // a job that throws).
  try { job_ours(mesh, f, false, kv); }
  catch(const std::exception& e) { kv.put("rg_error", one_line(e.what())); }
}

// ------------------------------------------------------------------------------------------
// Time-varying function (section "frames"): the height along a direction that turns by 2
// degrees per frame about the z axis, starting at the benchmark's height direction.

K::Vector_3 frame_direction(int k)
{
  const double a = double(k) * 2 * pi / 180;
  const double x = height_direction.x(), y = height_direction.y();
  return K::Vector_3(x * std::cos(a) - y * std::sin(a), x * std::sin(a) + y * std::cos(a), height_direction.z());
}

// Per frame, the same f is given to a fresh compute_reeb_graph and to one builder made before
// the first frame; both write into an output graph reused across frames, so that the only
// difference is the builder. The two alternate in which runs first, so that neither always
// finds the mesh and f warm in the caches; the graphs are compared (they must be equal).
void job_frames(const Mesh& mesh, Scalar_map f, int frames, Kv& kv)
{
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  CGAL::Reeb_graph_builder<Mesh> builder(mesh);
  kv.put_double("setup", now_seconds() - t0);
  kv.put_double("setup_cpu", cpu_seconds() - c0);
  Graph reused, fresh;
  std::size_t same = 0, nodes_min = std::size_t(-1), nodes_max = 0;
  for(int k = 0; k < frames; ++k) {
    CGAL::compute_height_function(mesh, f, frame_direction(k));
    auto timed = [&](const char* key, const std::function<void()>& call) {
      const double c = cpu_seconds(), t = now_seconds();
      call();
      kv.put_double(std::string(key) + std::to_string(k), now_seconds() - t);
      kv.put_double(std::string(key) + "cpu" + std::to_string(k), cpu_seconds() - c);
    };
    auto run_fresh = [&] { timed("fresh", [&] { CGAL::compute_reeb_graph(mesh, f, fresh); }); };
    auto run_builder = [&] { timed("builder", [&] { builder(f, reused); }); };
    if(k % 2 == 0) { run_fresh(); run_builder(); }
    else { run_builder(); run_fresh(); }
    same += signature_nodes(fresh) == signature_nodes(reused) && signature_arcs(fresh) == signature_arcs(reused);
    nodes_min = std::min<std::size_t>(nodes_min, num_vertices(reused));
    nodes_max = std::max<std::size_t>(nodes_max, num_vertices(reused));
  }
  kv.put("same_graphs", same);
  kv.put("nodes_min", nodes_min);
  kv.put("nodes_max", nodes_max);
  kv.put("loops", CGAL::number_of_loops(reused));
}

// ------------------------------------------------------------------------------------------
// Results

double median(std::vector<double> v)
{
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if(v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size();
  return k % 2 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}

// Long runs get fewer repeats: 3 past 4 s, 1 past 15 s.
bool enough_runs(double seconds_of_last_run, int runs)
{
  return (seconds_of_last_run > 15 && runs >= 1) || (seconds_of_last_run > 4 && runs >= 3);
}

// The noisy f pruned before contouring (simplify_scalar_function at threshold eps), then
// compute_reeb_graph on the result: what a user does with a noisy function.
void job_pruned(const Mesh& mesh, Scalar_map f, double eps, Kv& kv)
{
  const long base = memory_baseline_kb();
  Mesh& m = const_cast<Mesh&>(mesh);   // only a property map is added, in this child
  Scalar_map g = m.add_property_map<Vertex, double>("v:bench_pruned", 0).first;
  const double c0 = cpu_seconds();
  const double t0 = now_seconds();
  const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, f, g, eps);
  const double t1 = now_seconds();
  Graph rg;
  CGAL::compute_reeb_graph(mesh, g, rg);
  const double t2 = now_seconds();
  kv.put_double("cpu", cpu_seconds() - c0);
  kv.put("peak_kb", memory_peak_above_kb(base));
  kv.put_double("prune", t1 - t0);
  kv.put_double("graph", t2 - t1);
  kv.put_double("seconds", t2 - t0);
  kv.put("removed", what.minima_removed + what.maxima_removed);
  kv.put("passes", what.passes);
  kv.put("nodes", num_vertices(rg));
  kv.put("arcs", num_edges(rg));
  kv.put("loops", CGAL::number_of_loops(rg));
}

struct Summary
{
  std::string series, mesh, function;
  std::size_t n = 0, faces = 0, s = 0, s_mult = 0;
  double noise_amplitude = 0;
  // ours
  std::string ours_status = "not run", ours_message;
  int ours_runs = 0;
  std::map<std::string, double> ours;        // medians: setup, order, ..., seconds, peak_kb
  std::map<std::string, std::string> ours_info; // nodes, arcs, contours, L, cut_vertices, loops
  // peers
  std::size_t predicted_L = 0;
  bool predicted_capped = false;
  std::string cc_status = "not run";
  double cc = std::nan(""), cc_cpu = std::nan(""), cc_peak_kb = std::nan("");
  int cc_runs = 0;
  std::string incr_status = "not run";
  double incr_cc = std::nan(""), incr_total = std::nan("");
  bool incr_extrapolated = false;
  std::size_t incr_calls_done = 0, incr_calls = 0;
  std::string vtk_status = "not run", vtk_message;
  double vtk = std::nan(""), vtk_cpu = std::nan(""), vtk_peak_kb = std::nan(""), vtk_budget = 0;
  int vtk_runs = 0;
  std::size_t vtk_nodes = 0, vtk_arcs = 0;
  std::string agreement;
  // noisy f pruned before contouring
  std::string pruned_status = "not run", pruned_message;
  double pruned_eps = std::nan(""), pruned_eps_edges = std::nan("");   // absolute, in mean edge lengths
  std::map<std::string, double> pruned;          // medians: prune, graph, seconds, cpu, peak_kb
  std::map<std::string, std::string> pruned_info; // removed, passes, nodes, arcs, loops
  // ours with Parallel_if_available_tag (smooth f, built with TBB)
  std::string par_status = "not run", par_agreement;
  double par = std::nan(""), par_cpu = std::nan("");
};

// One scalar function on one mesh (section "functions"): medians over the repeats.
struct Function_summary
{
  std::string mesh, label, description;
  std::size_t n = 0;
  double load = std::nan("");        // 1-minute load average when the function's runs started
  std::string status = "not run", message, info;
  std::string rg_status = "not run", rg_message;
  int runs = 0;
  std::map<std::string, double> median;     // fn_seconds, fn_cpu, fn_peak_kb, seconds, cpu, peak_kb
  std::map<std::string, std::string> graph; // s, nodes, arcs, loops, L
};

// The time-varying function on one mesh (section "frames"): medians over the frames.
struct Frames_summary
{
  std::string mesh;
  std::size_t n = 0;
  int frames = 0;
  double load = std::nan("");
  std::string status = "not run", message;
  double setup = std::nan(""), builder = std::nan(""), builder_cpu = std::nan(""), fresh = std::nan(""),
         fresh_cpu = std::nan(""), builder_with_setup = std::nan("");   // the last one: mean per frame
  std::size_t same_graphs = 0, nodes_min = 0, nodes_max = 0;
};

double load_average()
{
  double load[1];
  return getloadavg(load, 1) == 1 ? load[0] : std::nan("");
}

std::string fmt(double x, int digits = 3)
{
  if(std::isnan(x)) return "–";
  std::ostringstream os;
  if(x != 0 && std::abs(x) < std::pow(10.0, -digits)) os << std::setprecision(digits) << x;
  else if(std::abs(x) >= std::pow(10.0, digits)) os << std::fixed << std::setprecision(0) << x;
  else os << std::setprecision(digits) << x;
  return os.str();
}

std::string fmt_ms(double seconds) { return std::isnan(seconds) ? "–" : fmt(seconds * 1000); }

std::string fmt_n(std::size_t n)
{
  std::ostringstream os;
  if(n >= 1000000) os << std::setprecision(3) << double(n) / 1e6 << "M";
  else if(n >= 1000) os << std::setprecision(3) << double(n) / 1e3 << "k";
  else os << n;
  return os.str();
}

class Raw_csv
{
public:
  explicit Raw_csv(const std::string& path) : out_(path)
  {
    out_ << "series,mesh,n,faces,function,s,s_multiplicity,noise_amplitude,method,repeat,status,seconds,"
            "setup,order,classify,trace,cut,patches,assemble,peak_kb,child_maxrss_kb,nodes,arcs,contours,L,cut_vertices,extra,message\n";
  }
  void row(const Summary& c, const std::string& method, int repeat, const Child_result& r, const std::string& extra = "")
  {
    auto g = [&](const char* k) { return r.str(k); };
    out_ << c.series << ',' << c.mesh << ',' << c.n << ',' << c.faces << ',' << c.function << ',' << c.s << ','
         << c.s_mult << ',' << c.noise_amplitude << ',' << method << ',' << repeat << ',' << r.status << ','
         << g("seconds") << ',' << g("setup") << ',' << g("order") << ',' << g("classify") << ',' << g("trace") << ','
         << g("cut") << ',' << g("patches") << ',' << g("assemble") << ',' << g("peak_kb") << ',' << r.maxrss_kb << ','
         << g("nodes") << ','
         << g("arcs") << ',' << g("contours") << ',' << g("L") << ',' << g("cut_vertices") << ',' << one_line(extra)
         << ',' << one_line(r.message) << '\n';
    out_.flush();
  }
private:
  std::ofstream out_;
};

// ------------------------------------------------------------------------------------------
// The run

class Benchmark
{
public:
  explicit Benchmark(const Options& o) : opt_(o), raw_((fs::path(o.out_dir) / "raw.csv").string()) {}

  struct Function_spec { std::string label; double saddle_ratio; };   // ratio 0: smooth height

  bool wanted(const std::string& name) const { return opt_.only.empty() || name.find(opt_.only) != std::string::npos; }

  void run_mesh(const std::string& series, const std::string& name, Mesh& mesh,
                const std::vector<Function_spec>& functions = {{"smooth", 0}, {"noisy", 0.1}}, bool run_vtk = true)
  {
    if(!wanted(name)) return;
    if(opt_.max_n && num_vertices(mesh) > opt_.max_n) return;
    const double t_mesh = now_seconds();
    const std::size_t n = num_vertices(mesh);
    const std::vector<double> smooth = height_values(mesh);
    const int repeats = n >= opt_.large_n ? opt_.repeats_large : opt_.repeats_small;
    std::cout << "[" << series << "] " << name << ": n=" << n << " faces=" << num_faces(mesh) << std::flush;

    // The yardstick does not depend on f: measured once per mesh.
    Summary proto;
    proto.series = series; proto.mesh = name; proto.n = n; proto.faces = num_faces(mesh);
    std::vector<double> cc, cc_cpu, cc_mem;
    std::string cc_status = "ok";
    for(int r = 0; r < repeats; ++r) {
      Child_result res = run_in_child([&](Kv& kv) { job_cc(mesh, kv); }, opt_.ours_budget, opt_.mem_limit_gb);
      Summary tmp = proto; tmp.function = "-";
      raw_.row(tmp, "cc", r, res, "cpu=" + res.str("cpu") + " components=" + res.str("components"));
      if(res.status != "ok") { cc_status = res.status; break; }
      cc.push_back(res.num("seconds")); cc_cpu.push_back(res.num("cpu")); cc_mem.push_back(res.num("peak_kb"));
    }
    std::cout << " cc=" << fmt_ms(median(cc)) << "ms" << std::flush;

    for(const Function_spec& spec : functions) {
      Summary c = proto;
      c.function = spec.label;
      std::vector<double> values = smooth;
      if(spec.saddle_ratio > 0) values = noisy_values(mesh, smooth, spec.saddle_ratio, c.noise_amplitude);
      Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
      for(Vertex v : vertices(mesh)) f[v] = values[std::size_t(v)];
      const Saddle_count sc = count_saddles(mesh, values);
      c.s = sc.saddles; c.s_mult = sc.multiplicity;
      c.cc_status = cc_status; c.cc = median(cc); c.cc_cpu = median(cc_cpu); c.cc_peak_kb = median(cc_mem);
      c.cc_runs = int(cc.size());
      const std::size_t max_L = series == "real" ? std::min(opt_.max_L, opt_.max_L_real) : opt_.max_L;
      const Contour_estimate est = estimate_contours(mesh, values, max_L);
      c.predicted_L = est.L; c.predicted_capped = est.capped;

      // ours
      std::map<std::string, std::vector<double> > samples;
      std::string sig_nodes, sig_arcs;
      if(est.capped) {
        c.ours_status = "skipped";
        c.ours_message = "L > " + fmt_n(max_L) + " predicted";
      } else {
        c.ours_status = "ok";
        for(int r = 0; r < repeats; ++r) {
          Child_result res = run_in_child([&](Kv& kv) { job_ours(mesh, f, r == 0, kv); }, opt_.ours_budget, opt_.mem_limit_gb);
          raw_.row(c, "ours", r, res, "cpu=" + res.str("cpu") + " loops=" + res.str("loops") +
                                      " saddle_nodes=" + res.str("saddle_nodes") + " cut_faces=" + res.str("cut_faces") +
                                      " page_faults=" + res.str("page_faults"));
          if(res.status != "ok") { c.ours_status = res.status; c.ours_message = res.message; break; }
          for(const char* k : {"setup", "order", "classify", "trace", "cut", "patches", "assemble", "seconds", "cpu", "peak_kb"})
            samples[k].push_back(res.num(k));
          if(r == 0) {
            for(const char* k : {"nodes", "arcs", "contours", "L", "cut_vertices", "cut_faces", "loops", "saddle_nodes"})
              c.ours_info[k] = res.str(k);
            sig_nodes = res.str("sig_nodes"); sig_arcs = res.str("sig_arcs");
          }
          ++c.ours_runs;
          if(enough_runs(res.num("seconds"), c.ours_runs)) break;
        }
        for(auto& kvp : samples) c.ours[kvp.first] = median(kvp.second);
      }

      if(spec.saddle_ratio > 0) run_pruned(mesh, f, repeats, c);
#ifdef CGAL_LINKED_WITH_TBB
      else if(c.ours_status == "ok") run_parallel(mesh, f, repeats, sig_nodes, sig_arcs, c);
#endif

      // incremental variant
      if(c.ours_status == "ok") {
        Child_result res = run_in_child([&](Kv& kv) { job_incremental(mesh, f, c.s, opt_.incremental_budget, kv); },
                                        opt_.ours_budget + 2 * opt_.incremental_budget + 60, opt_.mem_limit_gb);
        raw_.row(c, "incremental", 0, res,
                 "calls_done=" + res.str("calls_done") + " calls=" + res.str("calls") + " per_call=" + res.str("per_call") +
                 " measured=" + res.str("measured") + " shells=" + res.str("shells"));
        c.incr_status = res.status;
        if(res.status == "ok") {
          c.incr_cc = res.num("seconds");
          c.incr_calls_done = std::size_t(res.num("calls_done"));
          c.incr_calls = std::size_t(res.num("calls"));
          c.incr_extrapolated = c.incr_calls_done < c.incr_calls;
          c.incr_total = c.ours["seconds"] - c.ours["patches"] + c.incr_cc;
        }
      }

      // VTK
#ifdef REEB_GRAPH_BENCHMARK_HAS_VTK
      if(opt_.vtk && run_vtk) {
        const std::string key = (series == "real" ? std::string("torus") : series) + "/" + spec.label;
        const double budget = series == "real" ? opt_.vtk_budget_real : opt_.vtk_budget;
        if(opt_.vtk_max_n && n > opt_.vtk_max_n) {
          c.vtk_status = "not run";
          c.vtk_message = "n > " + std::to_string(opt_.vtk_max_n) + " in this mode";
        } else if(vtk_stopped_at_.count(key) && n >= vtk_stopped_at_[key]) {
          c.vtk_status = "not run";
          c.vtk_message = "not run: VTK was stopped or ran out of memory at n=" + std::to_string(vtk_stopped_at_[key]) +
                          (series == "real" ? " (torus series)" : "");
        } else {
          std::vector<double> t, tc, mem;
          c.vtk_status = "ok";
          for(int r = 0; r < repeats; ++r) {
            Child_result res = run_in_child([&](Kv& kv) { job_vtk(mesh, values, r == 0, kv); }, budget,
                                            opt_.mem_limit_gb);
            raw_.row(c, "vtk", r, res, "cpu=" + res.str("cpu"));
            if(res.status != "ok") {
              if(r == 0) { c.vtk_status = res.status; c.vtk_message = res.message; c.vtk_budget = budget; }
              // Larger meshes of the same series would only take longer (or more memory).
              if((res.status == "stopped" || res.status == "crashed" || res.status == "oom") && series != "real")
                vtk_stopped_at_[key] = n;
              break;
            }
            t.push_back(res.num("seconds")); tc.push_back(res.num("cpu")); mem.push_back(res.num("peak_kb"));
            if(r == 0) {
              c.vtk_nodes = std::size_t(res.num("nodes")); c.vtk_arcs = std::size_t(res.num("arcs"));
              if(c.ours_status == "ok") {
                c.agreement = compare(c, sig_nodes, sig_arcs, res.str("sig_nodes"), res.str("sig_arcs"));
                if(c.agreement != "same graph") write_difference(c, sig_nodes, sig_arcs, res.str("sig_nodes"), res.str("sig_arcs"));
              }
            }
            ++c.vtk_runs;
            if(res.num("seconds") > opt_.vtk_repeat_limit || (res.num("seconds") > 2 && c.vtk_runs >= 3)) break;
          }
          c.vtk = median(t); c.vtk_cpu = median(tc); c.vtk_peak_kb = median(mem);
        }
      }
#endif
      std::cout << " | " << spec.label << ": s=" << c.s << " L=" << c.predicted_L << (est.capped ? "+" : "")
                << " ours=" << (c.ours_status == "ok" ? fmt_ms(c.ours["seconds"]) : "–") << "ms (" << c.ours_status << ") vtk=" << fmt_ms(c.vtk)
                << "ms (" << c.vtk_status << ")" << std::flush;
      results_.push_back(c);
      mesh.remove_property_map(f);
    }
    std::cout << " [" << fmt(now_seconds() - t_mesh) << " s]" << std::endl;
  }
  const std::vector<Summary>& results() const { return results_; }

  // The same builder with Parallel_if_available_tag: its time, and whether its graph is ours.
  void run_parallel(const Mesh& mesh, Scalar_map f, int repeats, const std::string& sig_nodes,
                    const std::string& sig_arcs, Summary& c)
  {
    std::vector<double> t, tc;
    c.par_status = "ok";
    for(int r = 0; r < repeats; ++r) {
      Child_result res = run_in_child([&](Kv& kv) { job_ours<CGAL::Parallel_if_available_tag>(mesh, f, r == 0, kv); },
                                      opt_.ours_budget, opt_.mem_limit_gb);
      raw_.row(c, "ours-parallel", r, res, "cpu=" + res.str("cpu"));
      if(res.status != "ok") { c.par_status = res.status; return; }
      t.push_back(res.num("seconds"));
      tc.push_back(res.num("cpu"));
      if(r == 0)
        c.par_agreement = res.str("sig_nodes") == sig_nodes && res.str("sig_arcs") == sig_arcs ? "same graph" : "DIFFERENT graph";
      if(enough_runs(res.num("seconds"), int(t.size()))) break;
    }
    c.par = median(t);
    c.par_cpu = median(tc);
  }

  // Pruning threshold: the peak-to-peak amplitude of the noise, plus one mean edge length of
  // the smooth height's own variation, so that only the noise's extrema go.
  void run_pruned(const Mesh& mesh, Scalar_map f, int repeats, Summary& c)
  {
    c.pruned_eps_edges = 2 * c.noise_amplitude + 1;
    c.pruned_eps = c.pruned_eps_edges * mean_edge_length(mesh);
    std::map<std::string, std::vector<double> > samples;
    c.pruned_status = "ok";
    for(int r = 0; r < repeats; ++r) {
      Child_result res = run_in_child([&](Kv& kv) { job_pruned(mesh, f, c.pruned_eps, kv); }, opt_.ours_budget, opt_.mem_limit_gb);
      raw_.row(c, "pruned", r, res, "cpu=" + res.str("cpu") + " removed=" + res.str("removed") + " nodes=" + res.str("nodes"));
      if(res.status != "ok") { c.pruned_status = res.status; c.pruned_message = res.message; return; }
      for(const char* k : {"prune", "graph", "seconds", "cpu", "peak_kb"}) samples[k].push_back(res.num(k));
      if(r == 0)
        for(const char* k : {"removed", "passes", "nodes", "arcs", "loops"}) c.pruned_info[k] = res.str(k);
      if(enough_runs(res.num("seconds"), r + 1)) break;
    }
    for(auto& kvp : samples) c.pruned[kvp.first] = median(kvp.second);
  }

  // Section "functions": every scalar function of the package on `mesh`, each followed by
  // compute_reeb_graph on its values; repeats as for ours, fewer when long.
  void run_functions(const std::string& name, Mesh& mesh)
  {
    if(!wanted(name) || (opt_.max_n && num_vertices(mesh) > opt_.max_n)) return;
    const std::size_t n = num_vertices(mesh);
    const int repeats = n >= opt_.large_n ? opt_.repeats_large : opt_.repeats_small;
    const Vertex source = lowest_vertex(mesh);
    Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
    std::cout << "[functions] " << name << ": n=" << n << std::flush;
    for(const Scalar_function_spec& spec : scalar_functions()) {
      Function_summary c;
      c.mesh = name; c.label = spec.label; c.description = spec.description; c.n = n; c.load = load_average();
      Summary row = csv_row("functions", name, mesh, spec.label);
      std::map<std::string, std::vector<double> > samples;
      for(int r = 0; r < repeats; ++r) {
        Child_result res = run_in_child([&](Kv& kv) { job_scalar_function(mesh, f, spec, source, kv); },
                                        opt_.function_budget + opt_.ours_budget, opt_.mem_limit_gb);
        row.s = std::size_t(res.num("s", 0));
        raw_.row(row, "function", r, with_values(res, {{"seconds", res.str("fn_seconds")}, {"peak_kb", res.str("fn_peak_kb")}}),
                 "cpu=" + res.str("fn_cpu") + " " + res.str("fn_info"));
        if(res.status != "ok") {
          if(c.runs == 0) { c.status = res.status; c.message = res.message; }
          break;
        }
        c.status = "ok";
        c.info = res.str("fn_info");
        for(const char* k : {"fn_seconds", "fn_cpu", "fn_peak_kb"}) samples[k].push_back(res.num(k));
        Child_result graph = res;
        if(!res.str("rg_error").empty()) { graph.status = "error"; graph.message = res.str("rg_error"); }
        raw_.row(row, "ours", r, graph, "cpu=" + res.str("cpu") + " loops=" + res.str("loops") +
                                         " saddle_nodes=" + res.str("saddle_nodes"));
        c.rg_status = graph.status; c.rg_message = graph.message;
        if(graph.status == "ok") {
          for(const char* k : {"seconds", "cpu", "peak_kb"}) samples[k].push_back(res.num(k));
          for(const char* k : {"s", "nodes", "arcs", "loops", "L"}) c.graph[k] = res.str(k);
        }
        ++c.runs;
        if(enough_runs(res.num("fn_seconds") + res.num("seconds", 0), c.runs)) break;
      }
      for(auto& kvp : samples) c.median[kvp.first] = median(kvp.second);
      std::cout << " | " << spec.label << " " << (c.status == "ok" ? fmt_ms(c.median["fn_seconds"]) + "ms" : c.status)
                << " rg " << (c.rg_status == "ok" ? fmt_ms(c.median["seconds"]) + "ms" : c.rg_status) << std::flush;
      function_results_.push_back(c);
    }
    mesh.remove_property_map(f);
    std::cout << std::endl;
  }

  // Section "frames": the time-varying function on `mesh`, one child for all frames.
  void run_frames(const std::string& name, Mesh& mesh)
  {
    if(!wanted(name) || (opt_.max_n && num_vertices(mesh) > opt_.max_n)) return;
    Frames_summary c;
    c.mesh = name; c.n = num_vertices(mesh); c.frames = opt_.frames; c.load = load_average();
    std::cout << "[frames] " << name << ": n=" << c.n << std::flush;
    Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
    Child_result res = run_in_child([&](Kv& kv) { job_frames(mesh, f, opt_.frames, kv); }, 2 * opt_.ours_budget,
                                    opt_.mem_limit_gb);
    mesh.remove_property_map(f);
    c.status = res.status; c.message = res.message;
    Summary row = csv_row("frames", name, mesh, "turning-height");
    raw_.row(row, "builder-setup", 0, with_values(res, {{"seconds", res.str("setup")}}), "cpu=" + res.str("setup_cpu"));
    if(res.status != "ok") { frame_results_.push_back(c); std::cout << " " << res.status << std::endl; return; }
    std::vector<double> builder, builder_cpu, fresh, fresh_cpu;
    for(int k = 0; k < opt_.frames; ++k) {
      const std::string i = std::to_string(k);
      for(const char* method : {"fresh", "builder"})
        raw_.row(row, method, k, with_values(res, {{"seconds", res.str(method + i)}}),
                 "cpu=" + res.str(method + std::string("cpu") + i));
      builder.push_back(res.num("builder" + i)); builder_cpu.push_back(res.num("buildercpu" + i));
      fresh.push_back(res.num("fresh" + i)); fresh_cpu.push_back(res.num("freshcpu" + i));
    }
    c.setup = res.num("setup");
    c.builder = median(builder); c.builder_cpu = median(builder_cpu);
    c.fresh = median(fresh); c.fresh_cpu = median(fresh_cpu);
    c.builder_with_setup = (c.setup + std::accumulate(builder.begin(), builder.end(), 0.0)) / double(opt_.frames);
    c.same_graphs = std::size_t(res.num("same_graphs"));
    c.nodes_min = std::size_t(res.num("nodes_min")); c.nodes_max = std::size_t(res.num("nodes_max"));
    std::cout << " builder " << fmt_ms(c.builder) << "ms fresh " << fmt_ms(c.fresh) << "ms per frame" << std::endl;
    frame_results_.push_back(c);
  }

  const std::vector<Function_summary>& function_results() const { return function_results_; }
  const std::vector<Frames_summary>& frame_results() const { return frame_results_; }

private:
  static std::vector<long long> parse_ids(const std::string& s)
  {
    std::vector<long long> v;
    std::istringstream in(s);
    long long x;
    while(in >> x) v.push_back(x);
    return v;
  }

  static std::string compare(const Summary& c, const std::string& our_nodes, const std::string& our_arcs,
                             const std::string& vtk_nodes, const std::string& vtk_arcs)
  {
    const auto on = parse_ids(our_nodes), vn = parse_ids(vtk_nodes), oa = parse_ids(our_arcs), va = parse_ids(vtk_arcs);
    const std::size_t our_n = on.size(), our_a = oa.size() / 2;
    if(our_n == c.vtk_nodes && our_a == c.vtk_arcs && on == vn && oa == va) return "same graph";
    std::vector<long long> common;
    std::set_intersection(on.begin(), on.end(), vn.begin(), vn.end(), std::back_inserter(common));
    std::ostringstream os;
    os << (our_n == c.vtk_nodes && our_a == c.vtk_arcs ? "same counts, " : "differ: ")
       << common.size() << " common nodes, " << (on.size() - common.size()) << " only ours, "
       << (vn.size() - common.size()) << " only VTK";
    return os.str();
  }

  // The nodes and arcs (input vertex ids) that only one of the two graphs has, for inspection.
  void write_difference(const Summary& c, const std::string& our_nodes, const std::string& our_arcs,
                        const std::string& vtk_nodes, const std::string& vtk_arcs) const
  {
    auto pairs = [](const std::vector<long long>& v) {
      std::vector<std::pair<long long, long long> > p;
      for(std::size_t i = 0; i + 1 < v.size(); i += 2) p.emplace_back(v[i], v[i + 1]);
      return p;
    };
    const auto on = parse_ids(our_nodes), vn = parse_ids(vtk_nodes);
    const auto oa = pairs(parse_ids(our_arcs)), va = pairs(parse_ids(vtk_arcs));
    std::vector<long long> only_on, only_vn;
    std::set_difference(on.begin(), on.end(), vn.begin(), vn.end(), std::back_inserter(only_on));
    std::set_difference(vn.begin(), vn.end(), on.begin(), on.end(), std::back_inserter(only_vn));
    std::vector<std::pair<long long, long long> > only_oa, only_va;
    std::set_difference(oa.begin(), oa.end(), va.begin(), va.end(), std::back_inserter(only_oa));
    std::set_difference(va.begin(), va.end(), oa.begin(), oa.end(), std::back_inserter(only_va));
    std::string name = "vtk_difference_" + c.mesh + "_" + c.function + ".txt";
    for(char& ch : name) if(ch == '/' || ch == '=' || ch == ' ') ch = '_';
    std::ofstream out(fs::path(opt_.out_dir) / name);
    out << "# " << c.mesh << ", f = " << c.function << ": nodes and arcs (input vertex ids, arcs as unordered pairs)"
        << " that only one graph has\n";
    out << "nodes only in ours:"; for(long long x : only_on) out << ' ' << x; out << '\n';
    out << "nodes only in VTK:"; for(long long x : only_vn) out << ' ' << x; out << '\n';
    out << "arcs only in ours (with multiplicity):"; for(auto& a : only_oa) out << " (" << a.first << ',' << a.second << ')'; out << '\n';
    out << "arcs only in VTK (with multiplicity):"; for(auto& a : only_va) out << " (" << a.first << ',' << a.second << ')'; out << '\n';
  }

  // The mesh columns of a raw.csv row of the sections "functions" and "frames".
  static Summary csv_row(const std::string& series, const std::string& name, const Mesh& mesh, const std::string& function)
  {
    Summary row;
    row.series = series; row.mesh = name; row.n = num_vertices(mesh); row.faces = num_faces(mesh); row.function = function;
    return row;
  }

  // A raw.csv row for one of several measurements a child reported: its status, other values.
  static Child_result with_values(const Child_result& r, const std::map<std::string, std::string>& values)
  {
    Child_result part;
    part.status = r.status; part.message = r.message; part.maxrss_kb = r.maxrss_kb; part.kv = values;
    return part;
  }

  Options opt_;
  Raw_csv raw_;
  std::vector<Summary> results_;
  std::vector<Function_summary> function_results_;
  std::vector<Frames_summary> frame_results_;
  std::map<std::string, std::size_t> vtk_stopped_at_;
};

// ------------------------------------------------------------------------------------------
// The report: table.md and scaling.svg

std::string run_environment()
{
  std::ostringstream os;
  struct utsname u;
  if(uname(&u) == 0) os << u.sysname << ' ' << u.release << ' ' << u.machine;
  std::ifstream cpu("/proc/cpuinfo");
  std::string line;
  while(std::getline(cpu, line))
    if(line.rfind("model name", 0) == 0) { os << ", " << line.substr(line.find(':') + 2); break; }
  os << ", " << sysconf(_SC_NPROCESSORS_ONLN) << " cores";
  double load[3];
  if(getloadavg(load, 3) == 3) os << ", load average " << load[0] << " " << load[1] << " " << load[2];
  return os.str();
}

struct Fit { double slope = std::nan(""), ratio = std::nan(""); std::size_t points = 0, n_min = 0, n_max = 0; };

// Least-squares slope of log(total) against log(n), and max/min of the time per vertex.
Fit fit(const std::vector<Summary>& rs, const std::string& series, const std::string& function,
        const std::function<double(const Summary&)>& time_of)
{
  std::vector<std::pair<double, double> > p;
  Fit f;
  double lo = 1e300, hi = 0;
  for(const Summary& c : rs) {
    if(c.series != series || c.function != function) continue;
    const double t = time_of(c);
    if(std::isnan(t) || t <= 0) continue;
    p.emplace_back(std::log(double(c.n)), std::log(t));
    lo = std::min(lo, t / double(c.n)); hi = std::max(hi, t / double(c.n));
    f.n_min = f.n_min ? std::min(f.n_min, c.n) : c.n; f.n_max = std::max(f.n_max, c.n);
  }
  f.points = p.size();
  if(p.size() < 2) return f;
  double mx = 0, my = 0;
  for(auto& q : p) { mx += q.first; my += q.second; }
  mx /= double(p.size()); my /= double(p.size());
  double sxx = 0, sxy = 0;
  for(auto& q : p) { sxx += (q.first - mx) * (q.first - mx); sxy += (q.first - mx) * (q.second - my); }
  f.slope = sxy / sxx;
  f.ratio = hi / lo;
  return f;
}

const Summary* find_result(const std::vector<Summary>& rs, const std::string& series, const std::string& function,
                           std::size_t near_n)
{
  const Summary* best = nullptr;
  for(const Summary& c : rs)
    if(c.series == series && c.function == function && c.ours_status == "ok")
      if(!best || std::abs(std::log(double(c.n) / double(near_n))) < std::abs(std::log(double(best->n) / double(near_n))))
        best = &c;
  return best;
}

std::string ratio(double a, double b) { return (std::isnan(a) || std::isnan(b) || b <= 0) ? "–" : fmt(a / b, 3); }

// The targets and the tables of the scaling series and the real meshes.
const Summary* smooth_of(const std::vector<Summary>& rs, const Summary& c)
{
  for(const Summary& d : rs) if(d.series == c.series && d.mesh == c.mesh && d.function == "smooth") return &d;
  return nullptr;
}

bool same_shape(const Summary& pruned, const Summary& smooth)
{
  for(const char* k : {"nodes", "arcs", "loops"})
    if(!pruned.pruned_info.count(k) || !smooth.ours_info.count(k) || pruned.pruned_info.at(k) != smooth.ours_info.at(k)) return false;
  return true;
}

// Section: the noisy functions pruned before contouring, next to the exact graph of the
// noisy f and to the smooth f.
void write_pruned_section(std::ostream& out, const std::vector<Summary>& rs)
{
  std::ostringstream rows;
  for(const Summary& c : rs) {
    if(c.function != "noisy" || c.pruned_status == "not run") continue;
    const Summary* sm = smooth_of(rs, c);
    rows << "| " << c.mesh << " | " << c.n << " | " << c.s << " | " << fmt(c.pruned_eps_edges) << " | ";
    if(c.pruned_status != "ok") { rows << c.pruned_status << ": " << c.pruned_message << " | | | | | | | | | |\n"; continue; }
    const double smooth_s = sm && sm->ours_status == "ok" ? sm->ours.at("seconds") : std::nan("");
    const double exact_s = c.ours_status == "ok" ? c.ours.at("seconds") : std::nan("");
    rows << c.pruned_info.at("removed") << " (" << c.pruned_info.at("passes") << ") | " << fmt_ms(c.pruned.at("prune")) << " | "
         << fmt_ms(c.pruned.at("graph")) << " | **" << fmt_ms(c.pruned.at("seconds")) << "** | "
         << fmt(c.pruned.at("peak_kb") * 1024 / double(c.n), 3) << " | " << fmt_ms(smooth_s) << " | "
         << ratio(c.pruned.at("seconds"), smooth_s) << " | "
         << (c.ours_status == "ok" ? fmt_ms(exact_s) + " (" + ratio(exact_s, c.pruned.at("seconds")) + "×)" : c.ours_status + " (" + c.ours_message + ")")
         << " | " << c.pruned_info.at("nodes") << "/" << c.pruned_info.at("arcs") << "/" << c.pruned_info.at("loops") << " | "
         << (sm ? (sm->ours_info.count("nodes") ? sm->ours_info.at("nodes") + "/" + sm->ours_info.at("arcs") + "/" + sm->ours_info.at("loops") : "–") : "–")
         << " | " << (sm && same_shape(c, *sm) ? "same" : "differs") << " |\n";
  }
  if(rows.str().empty()) return;
  out << "## Noisy f pruned before contouring\n\n"
         "`simplify_scalar_function(mesh, f, g, eps)` removes the minima and maxima of persistence below eps from the "
         "noisy f (eps = twice the noise amplitude + one mean edge length, given in mean edge lengths), then "
         "`compute_reeb_graph(mesh, g, rg)`; medians of forked repeats. *exact noisy* = our graph of the noisy f itself "
         "(its ratio to the pruned run); nodes/arcs/loops of the pruned graph next to those of the smooth f.\n\n"
         "| mesh | n | s (noisy) | eps (edges) | extrema removed (passes) | prune | graph | **total** | B/vertex | smooth f "
         "| total / smooth | exact noisy (/ pruned) | nodes/arcs/loops | smooth | shape |\n"
         "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n"
      << rows.str() << "\n";
}

// Section: the builder with Parallel_if_available_tag next to the sequential one (smooth f).
void write_parallel_section(std::ostream& out, const std::vector<Summary>& rs)
{
  std::ostringstream rows;
  std::vector<double> speedups;
  for(const Summary& c : rs) {
    if(c.par_status == "not run") continue;
    rows << "| " << c.mesh << " | " << c.n << " | " << fmt_ms(c.ours.at("seconds")) << " | ";
    if(c.par_status != "ok") { rows << c.par_status << " | | | | |\n"; continue; }
    const double speedup = c.ours.at("seconds") / c.par;
    if(c.n >= 10000) speedups.push_back(speedup);
    rows << "**" << fmt_ms(c.par) << "** | " << fmt_ms(c.par_cpu) << " | " << fmt(speedup) << " | "
         << ratio(c.par, c.cc) << " | " << c.par_agreement << " |\n";
  }
  if(rows.str().empty()) return;
  out << "## Parallel builder (smooth f)\n\n"
         "`Reeb_graph_builder<Mesh, Default, Parallel_if_available_tag>` (TBB: vertex classification and contour tracing "
         "in parallel) against the sequential builder, medians "
         "of forked repeats on this machine's " << std::thread::hardware_concurrency() << " cores. Median speedup over "
      << speedups.size() << " meshes with n ≥ 10k: " << fmt(median(speedups)) << "×.\n\n"
         "| mesh | n | sequential | **parallel** | parallel cpu | speedup | parallel / cc | graph |\n"
         "|---|--:|--:|--:|--:|--:|--:|---|\n"
      << rows.str() << "\n";
}

void write_graph_sections(std::ostream& out, const std::vector<Summary>& rs, const Options& opt)
{
  // Targets.
  out << "## Targets\n\n| target | measured (wall-clock medians; CPU-time medians) | verdict |\n|---|---|---|\n";
  auto ours_total = [](const Summary& c) { return c.ours_status == "ok" ? c.ours.at("seconds") : std::nan(""); };
  auto ours_cpu = [](const Summary& c) { return c.ours_status == "ok" ? c.ours.at("cpu") : std::nan(""); };
  auto verdict = [](bool wall, bool cpu) {
    return wall && cpu ? std::string("met") : !wall && !cpu ? std::string("NOT met") : std::string(cpu ? "met on CPU time only" : "met on wall time only");
  };
  for(const char* series : {"torus", "loop"}) {
    const Fit f = fit(rs, series, "smooth", ours_total), fc = fit(rs, series, "smooth", ours_cpu);
    if(f.points < 2) continue;
    out << "| linear: time/vertex within 1.5× from 10k to 2M (smooth f, " << series << " series) | max/min time per vertex "
        << fmt(f.ratio) << "; " << fmt(fc.ratio) << " over n = " << fmt_n(f.n_min) << "…" << fmt_n(f.n_max) << " ("
        << f.points << " sizes); log-log slope " << fmt(f.slope) << "; " << fmt(fc.slope) << " | "
        << verdict(f.ratio <= 1.5, fc.ratio <= 1.5) << " |\n";
  }
  {
    double worst = 0, worst_cpu = 0;
    std::string where, where_cpu;
    for(const Summary& c : rs)
      if(c.function == "smooth" && c.ours_status == "ok" && c.n >= 10000 && !std::isnan(c.cc)) {
        const double r = c.ours.at("seconds") / c.cc, rc = c.ours.at("cpu") / c.cc_cpu;
        if(r > worst) { worst = r; where = c.mesh; }
        if(rc > worst_cpu) { worst_cpu = rc; where_cpu = c.mesh; }
      }
    const Summary* m = find_result(rs, "torus", "smooth", 1000000);
    out << "| fast: ours ≤ 4× one connected_components (smooth f) | "
        << (m ? "torus " + fmt_n(m->n) + ": " + ratio(m->ours.at("seconds"), m->cc) + "×; " +
                    ratio(m->ours.at("cpu"), m->cc_cpu) + "×. " : std::string())
        << "Worst over all meshes with n ≥ 10k: " << fmt(worst) << "× (" << where << "); " << fmt(worst_cpu) << "× ("
        << where_cpu << ") | " << verdict(worst <= 4, worst_cpu <= 4) << " |\n";
  }
  {
    const Summary* m = find_result(rs, "torus", "smooth", 1000000);
    if(m) {
      const double b = m->ours.at("peak_kb") * 1024 / double(m->n);
      out << "| memory: peak above the loaded mesh ≤ 250 bytes/vertex at 1M (smooth f) | torus " << fmt_n(m->n) << ": "
          << fmt(b) << " B/vertex";
      const Summary* l = find_result(rs, "loop", "smooth", 1000000);
      if(l) out << "; Loop " << fmt_n(l->n) << ": " << fmt(l->ours.at("peak_kb") * 1024 / double(l->n)) << " B/vertex";
      out << " | " << (b <= 250 ? "met" : "NOT met") << " |\n";
    }
  }
  {
    double worst = 0, worst_cpu = 0;
    std::string where;
    std::size_t skipped = 0, compared = 0;
    for(const Summary& c : rs)
      if(c.function == "noisy" && c.n >= 10000) {
        const Summary* sm = nullptr;
        for(const Summary& d : rs) if(d.series == c.series && d.mesh == c.mesh && d.function == "smooth") sm = &d;
        if(!sm || sm->ours_status != "ok") continue;
        if(c.ours_status != "ok") { ++skipped; continue; }
        ++compared;
        const double r = c.ours.at("seconds") / sm->ours.at("seconds"), rc = c.ours.at("cpu") / sm->ours.at("cpu");
        if(r > worst) { worst = r; where = c.mesh; }
        worst_cpu = std::max(worst_cpu, rc);
      }
    out << "| noisy f (s ≈ n/10) ≤ 3× smooth at the same n | worst over the " << compared
        << " meshes with n ≥ 10k where it ran: " << fmt(worst) << "×; " << fmt(worst_cpu) << "× (" << where << "); "
        << skipped << " more not run (predicted L too large) | " << verdict(worst <= 3 && skipped == 0, worst_cpu <= 3 && skipped == 0)
        << " |\n";
  }
  {
    // The same with the noise pruned before contouring (not the exact graph of the noisy f).
    double worst = 0, worst_cpu = 0;
    std::string where;
    std::size_t compared = 0, same = 0;
    for(const Summary& c : rs)
      if(c.function == "noisy" && c.n >= 10000 && c.pruned_status == "ok") {
        const Summary* sm = smooth_of(rs, c);
        if(!sm || sm->ours_status != "ok") continue;
        ++compared;
        same += same_shape(c, *sm);
        const double r = c.pruned.at("seconds") / sm->ours.at("seconds"), rc = c.pruned.at("cpu") / sm->ours.at("cpu");
        if(r > worst) { worst = r; where = c.mesh; }
        worst_cpu = std::max(worst_cpu, rc);
      }
    out << "| (remedy) noisy f pruned before contouring (`simplify_scalar_function` + graph) ≤ 3× smooth | worst over "
        << compared << " meshes with n ≥ 10k: " << fmt(worst) << "×; " << fmt(worst_cpu) << "× (" << where << "); "
        << "graph of the smooth f (nodes, arcs, loops) on " << same << " of " << compared << " | "
        << verdict(compared > 0 && worst <= 3, compared > 0 && worst_cpu <= 3) << " |\n";
  }
  {
    // Peers, over every mesh where both finished.
    for(const char* fn : {"smooth", "noisy"}) {
      std::vector<double> vr, vrc, ir;
      std::size_t same = 0, compared = 0, vtk_fail = 0;
      for(const Summary& c : rs) {
        if(c.function != fn || c.ours_status != "ok") continue;
        if(c.vtk_status == "ok") {
          vr.push_back(c.vtk / c.ours.at("seconds")); vrc.push_back(c.vtk_cpu / c.ours.at("cpu"));
          ++compared; same += c.agreement == "same graph";
        } else if(c.vtk_status != "not run") ++vtk_fail;
        if(!std::isnan(c.incr_total) && c.s >= 10) ir.push_back(c.incr_total / c.ours.at("seconds"));
      }
      if(compared) {
        std::sort(vr.begin(), vr.end()); std::sort(vrc.begin(), vrc.end());
        out << "| (peer) VTK / ours, " << fn << " f | median " << fmt(median(vr)) << "×; " << fmt(median(vrc)) << "× (range "
            << fmt(vr.front()) << "…" << fmt(vr.back()) << "); VTK stopped, crashed or out of memory on " << vtk_fail
            << " more | VTK's graph identical to ours on " << same << " of " << compared << " |\n";
      }
      if(!ir.empty()) {
        std::sort(ir.begin(), ir.end());
        out << "| (ablation) incremental / ours, " << fn << " f, s ≥ 10 | median " << fmt(median(ir)) << "× (range "
            << fmt(ir.front()) << "…" << fmt(ir.back()) << ", " << ir.size() << " meshes) | |\n";
      }
    }
  }
  {
    const Fit f = fit(rs, "torus", "noisy", ours_total);
    const Fit v = fit(rs, "torus", "smooth", [](const Summary& c) { return c.vtk_status == "ok" ? c.vtk : std::nan(""); });
    const Fit vn = fit(rs, "torus", "noisy", [](const Summary& c) { return c.vtk_status == "ok" ? c.vtk : std::nan(""); });
    const Fit cc = fit(rs, "torus", "smooth", [](const Summary& c) { return c.cc; });
    const Fit inc = fit(rs, "torus", "noisy", [](const Summary& c) { return c.incr_total; });
    out << "\nLog-log slopes of wall time against n (torus series): ours smooth "
        << fmt(fit(rs, "torus", "smooth", ours_total).slope) << " (CPU " << fmt(fit(rs, "torus", "smooth", ours_cpu).slope)
        << "), ours noisy " << fmt(f.slope) << " (" << f.points << " sizes), connected_components " << fmt(cc.slope)
        << ", VTK smooth " << fmt(v.slope) << " (" << v.points << " sizes), VTK noisy " << fmt(vn.slope) << " ("
        << vn.points << " sizes), incremental noisy " << fmt(inc.slope) << ".\n\n";
  }

  auto section = [&](const std::string& series, const std::string& title) {
    bool any = false;
    for(const Summary& c : rs) any = any || c.series == series;
    if(!any) return;
    out << "## " << title << "\n\n";
    out << "| mesh | n | f | s | L | nodes/arcs | setup | order | classify | trace | cut | patches | assemble | **ours** "
           "| ours cpu | ns/vertex | B/vertex | cc | ours/cc (cpu) | incr | incr/ours | vtk | vtk/ours (cpu) | vtk nodes/arcs | agreement |\n";
    out << "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
    for(const Summary& c : rs) {
      if(c.series != series) continue;
      const bool ok = c.ours_status == "ok";
      auto o = [&](const char* k) { return ok ? fmt_ms(c.ours.at(k)) : std::string("–"); };
      const double total = ok ? c.ours.at("seconds") : std::nan("");
      const double cpu = ok ? c.ours.at("cpu") : std::nan("");
      out << "| " << c.mesh << " | " << c.n << " | " << c.function << " | " << c.s << " | "
          << (ok ? c.ours_info.at("L") : (c.predicted_capped ? "> " : "") + std::to_string(c.predicted_L)) << " | "
          << (ok ? c.ours_info.at("nodes") + "/" + c.ours_info.at("arcs") : c.ours_status + ": " + c.ours_message) << " | "
          << o("setup") << " | " << o("order") << " | " << o("classify") << " | " << o("trace") << " | " << o("cut")
          << " | " << o("patches") << " | " << o("assemble") << " | **" << fmt_ms(total)
          << (ok && c.ours_runs < 3 ? " (" + std::to_string(c.ours_runs) + " run)" : "") << "** | " << fmt_ms(cpu) << " | "
          << (ok ? fmt(total * 1e9 / double(c.n)) : "–") << " | "
          << (ok ? fmt(c.ours.at("peak_kb") * 1024 / double(c.n)) : "–") << " | " << fmt_ms(c.cc) << " | "
          << ratio(total, c.cc) << " (" << ratio(cpu, c.cc_cpu) << ") | " << (c.incr_extrapolated ? "~" : "")
          << fmt_ms(c.incr_total) << " | " << (c.incr_extrapolated ? "~" : "") << ratio(c.incr_total, total) << " | ";
      if(c.vtk_status == "ok")
        out << fmt_ms(c.vtk) << (c.vtk_runs < 3 ? " (" + std::to_string(c.vtk_runs) + " run)" : "") << " | "
            << ratio(c.vtk, total) << " (" << ratio(c.vtk_cpu, cpu) << ") | " << c.vtk_nodes << "/" << c.vtk_arcs << " | "
            << c.agreement << " |\n";
      else if(c.vtk_status == "stopped")
        out << "stopped (> " << fmt(c.vtk_budget > 0 ? c.vtk_budget : opt.vtk_budget) << " s) | > "
            << ratio(c.vtk_budget > 0 ? c.vtk_budget : opt.vtk_budget, total) << " | – | " << c.vtk_message << " |\n";
      else
        out << c.vtk_status << " | – | – | " << c.vtk_message << " |\n";
    }
    out << "\n";
  };
  section("torus", "Scaling series: procedural torus (varying tube radius), near-equilateral grid");
  section("s-series", "Scaling in s: one torus, noise calibrated to several saddle densities s/n");
  section("loop", "Scaling series: Loop subdivision of rocker-arm.off (genus 1)");
  section("real", "Shared real meshes");
  out << "Noise amplitudes (noisy f = smooth + A · mean edge length · uniform[-1,1] per vertex, A calibrated per mesh "
         "for s ≈ n/10) and every single run are in `raw.csv`.\n";
}

void write_function_section(std::ostream& out, const std::vector<Function_summary>& fs, const Options& opt)
{
  if(fs.empty()) return;
  out << "## Scalar functions of the package, and compute_reeb_graph on their result\n\n"
         "Each function through its public call, then `compute_reeb_graph` (builder construction + call, as *ours* "
         "above) on the values it wrote, both in the same forked child; medians over the repeats (*runs*), in "
         "milliseconds, wall (CPU). *fn / rg* = function time / Reeb graph time: above 1 the function dominates. "
         "Memory = peak above the loaded mesh during the function, per vertex. s = saddle vertices of the function "
         "(the benchmark's own link count). Geodesic: `compute_geodesic_distance_function` from one source, the "
         "lowest vertex along (0.3, 0.5, 0.81). Harmonic: `compute_harmonic_function_between_far_vertices` (the "
         "two Dijkstra sweeps that pick the pair are in its time; mean-value weights are not symmetric: sparse LU, "
         "the others LDLT). Eigenfunction: `compute_laplacian_eigenfunction(k = 1)` (Spectra shift-invert Lanczos "
         "on one sparse LDLT of L − σB; 3 eigenpairs). Each function run is stopped past "
      << fmt(opt.function_budget) << " s (plus the Reeb graph's budget) or "
      << fmt(opt.mem_limit_gb) << " GB of address space above the parent.\n\n";
  out << "| mesh | n | function | runs | **function** | function cpu | function B/vertex | **compute_reeb_graph** "
         "| rg cpu | fn / rg | s | nodes/arcs | loops | L | load | chosen / reported |\n"
         "|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
  for(const Function_summary& c : fs) {
    auto m = [&](const char* k) { auto it = c.median.find(k); return it == c.median.end() ? std::nan("") : it->second; };
    auto g = [&](const char* k) { auto it = c.graph.find(k); return it == c.graph.end() ? std::string("–") : it->second; };
    out << "| " << c.mesh << " | " << c.n << " | " << c.description << " | " << c.runs << " | ";
    if(c.status != "ok") {
      out << c.status << ": " << c.message << " | | | | | | | | | | " << fmt(c.load, 2) << " | |\n";
      continue;
    }
    out << "**" << fmt_ms(m("fn_seconds")) << "** | " << fmt_ms(m("fn_cpu")) << " | "
        << fmt(m("fn_peak_kb") * 1024 / double(c.n)) << " | ";
    if(c.rg_status == "ok")
      out << "**" << fmt_ms(m("seconds")) << "** | " << fmt_ms(m("cpu")) << " | " << ratio(m("fn_seconds"), m("seconds"))
          << " (" << ratio(m("fn_cpu"), m("cpu")) << ") | ";
    else
      out << c.rg_status << ": " << c.rg_message << " | | | ";
    out << g("s") << " | " << g("nodes") << "/" << g("arcs") << " | " << g("loops") << " | " << g("L") << " | "
        << fmt(c.load, 2) << " | " << c.info << " |\n";
  }
  // Which dominates, per mesh, over the functions that solve a system (all but the height).
  std::set<std::string> meshes;
  for(const Function_summary& c : fs) meshes.insert(c.mesh);
  out << "\n";
  for(const std::string& mesh : meshes) {
    std::vector<double> r;
    for(const Function_summary& c : fs)
      if(c.mesh == mesh && c.label != "height" && c.status == "ok" && c.rg_status == "ok")
        r.push_back(c.median.at("fn_seconds") / c.median.at("seconds"));
    if(r.empty()) continue;
    std::sort(r.begin(), r.end());
    out << "- " << mesh << ": the " << r.size() << " functions other than the height take " << fmt(r.front()) << "× to "
        << fmt(r.back()) << "× the time of compute_reeb_graph on their result (wall).\n";
  }
  out << "\n";
}

void write_frames_section(std::ostream& out, const std::vector<Frames_summary>& fr)
{
  if(fr.empty()) return;
  out << "## Time-varying function: one Reeb_graph_builder for all frames vs compute_reeb_graph per frame\n\n"
         "Frame k is the height along (0.3, 0.5, 0.81) turned by 2k degrees about the z axis "
         "(`compute_height_function`, not timed). In one forked child per mesh, every frame is given to a fresh "
         "`compute_reeb_graph(mesh, f, rg)` and to `builder(f, rg)` of one `Reeb_graph_builder<Mesh>` constructed "
         "before frame 0 (*setup*, once), in alternating order; both reuse their output graph. Medians over the "
         "frames, in milliseconds; *same graphs* = frames where both gave the same nodes and arcs. Goal (issue 4): "
         "the builder at least 1.5× less per frame.\n\n";
  out << "| mesh | n | frames | setup (once) | builder / frame | builder cpu | fresh / frame | fresh cpu "
         "| **fresh / builder** (cpu) | builder incl. setup, mean / frame | same graphs | nodes | load | goal ≥ 1.5× |\n"
         "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
  for(const Frames_summary& c : fr) {
    out << "| " << c.mesh << " | " << c.n << " | " << c.frames << " | ";
    if(c.status != "ok") { out << c.status << ": " << c.message << " | | | | | | | | | " << fmt(c.load, 2) << " | |\n"; continue; }
    const double r = c.fresh / c.builder, rc = c.fresh_cpu / c.builder_cpu;
    out << fmt_ms(c.setup) << " | " << fmt_ms(c.builder) << " | " << fmt_ms(c.builder_cpu) << " | " << fmt_ms(c.fresh)
        << " | " << fmt_ms(c.fresh_cpu) << " | **" << fmt(r) << "×** (" << fmt(rc) << "×) | " << fmt_ms(c.builder_with_setup)
        << " | " << c.same_graphs << "/" << c.frames << " | " << c.nodes_min
        << (c.nodes_max != c.nodes_min ? "–" + std::to_string(c.nodes_max) : std::string()) << " | " << fmt(c.load, 2)
        << " | " << (r >= 1.5 && rc >= 1.5 ? "met" : r >= 1.5 || rc >= 1.5 ? (rc >= 1.5 ? "met on CPU time only" : "met on wall time only") : "NOT met")
        << " |\n";
  }
  out << "\n";
}

void write_table(const std::vector<Summary>& rs, const std::vector<Function_summary>& fs,
                 const std::vector<Frames_summary>& fr, const Options& opt, const std::string& path,
                 const std::string& env, const std::string& revision, double wall)
{
  std::ofstream out(path);
  out << "# Reeb graph benchmark results\n\n";
  out << "Generated by `benchmark/Reeb_graph/run_benchmark.sh" << (opt.quick ? " --quick" : "") << "` ("
      << "library revision " << revision << "), on " << env << "; the run took " << fmt(wall) << " s.\n\n";
  out << "Times are medians over the repeats (each repeat in its own forked process), in milliseconds. "
         "*ours* = `Reeb_graph_builder` construction (setup: validation; a `Surface_mesh` is read in place) "
         "+ its call = what `compute_reeb_graph` does; *cc* = one `PMP::connected_components` on the input mesh; "
         "*incr* = the paper's incremental variant (our steps without *patches*, plus max(s,1) connected-components "
         "passes over the cut mesh; `~` = extrapolated from the passes done in "
      << fmt(opt.incremental_budget) << " s); *vtk* = `vtkReebGraph::Build`, stopped past " << fmt(opt.vtk_budget)
      << " s. Memory = peak resident set above the loaded mesh (VmHWM − VmRSS after `malloc_trim`, in the child), "
         "per input vertex. s = saddle vertices of f, L = edges crossed by the critical contours.\n\n";

  if(!rs.empty()) write_graph_sections(out, rs, opt);
  write_pruned_section(out, rs);
  write_parallel_section(out, rs);
  write_function_section(out, fs, opt);
  write_frames_section(out, fr);
}

// --- SVG --------------------------------------------------------------------------------

struct Series_plot
{
  std::string label, color;
  bool dashed = false, markers_only = false;
  std::vector<std::pair<double, double> > points;   // (n, value)
  std::vector<std::pair<double, double> > stopped;  // (n, lower bound)
};

class Svg_panel
{
public:
  Svg_panel(double x0, double y0, double w, double h, double xmin, double xmax, double ymin, double ymax)
    : x0_(x0), y0_(y0), w_(w), h_(h),
      lx0_(std::floor(std::log10(xmin))), lx1_(std::ceil(std::log10(xmax))),
      ly0_(std::floor(std::log10(ymin))), ly1_(std::ceil(std::log10(ymax)))
  {
    if(lx1_ <= lx0_) lx1_ = lx0_ + 1;
    if(ly1_ <= ly0_) ly1_ = ly0_ + 1;
  }
  double X(double v) const { return x0_ + (std::log10(v) - lx0_) / (lx1_ - lx0_) * w_; }
  double Y(double v) const { return y0_ + h_ - (std::log10(v) - ly0_) / (ly1_ - ly0_) * h_; }

  void axes(std::ostream& os, const std::string& title, const std::string& ylabel,
            const std::function<std::string(double)>& ytick) const
  {
    os << "<rect x='" << x0_ << "' y='" << y0_ << "' width='" << w_ << "' height='" << h_
       << "' fill='white' stroke='#444'/>\n";
    for(int k = int(lx0_); k <= int(lx1_); ++k) {
      const double x = X(std::pow(10.0, k));
      os << "<line x1='" << x << "' y1='" << y0_ << "' x2='" << x << "' y2='" << y0_ + h_ << "' stroke='#ddd'/>\n";
      os << "<text x='" << x << "' y='" << y0_ + h_ + 16 << "' text-anchor='middle' font-size='12'>"
         << fmt_n(std::size_t(std::pow(10.0, k) + 0.5)) << "</text>\n";
      for(int j = 2; j < 10 && k < int(lx1_); ++j) {
        const double xm = X(j * std::pow(10.0, k));
        os << "<line x1='" << xm << "' y1='" << y0_ + h_ << "' x2='" << xm << "' y2='" << y0_ + h_ - 4 << "' stroke='#888'/>\n";
      }
    }
    for(int k = int(ly0_); k <= int(ly1_); ++k) {
      const double y = Y(std::pow(10.0, k));
      os << "<line x1='" << x0_ << "' y1='" << y << "' x2='" << x0_ + w_ << "' y2='" << y << "' stroke='#ddd'/>\n";
      os << "<text x='" << x0_ - 6 << "' y='" << y + 4 << "' text-anchor='end' font-size='12'>"
         << ytick(std::pow(10.0, k)) << "</text>\n";
    }
    os << "<text x='" << x0_ + w_ / 2 << "' y='" << y0_ - 10 << "' text-anchor='middle' font-size='14' font-weight='bold'>"
       << title << "</text>\n";
    os << "<text x='" << x0_ + w_ / 2 << "' y='" << y0_ + h_ + 34 << "' text-anchor='middle' font-size='12'>"
       << "n (input vertices)</text>\n";
    os << "<text transform='translate(" << x0_ - 62 << "," << y0_ + h_ / 2 << ") rotate(-90)' text-anchor='middle' "
       << "font-size='12'>" << ylabel << "</text>\n";
  }

  void series(std::ostream& os, const Series_plot& s) const
  {
    if(!s.markers_only && s.points.size() >= 2) {
      os << "<polyline fill='none' stroke='" << s.color << "' stroke-width='2'"
         << (s.dashed ? " stroke-dasharray='6,4'" : "") << " points='";
      for(auto& p : s.points) os << X(p.first) << ',' << Y(p.second) << ' ';
      os << "'/>\n";
    }
    for(auto& p : s.points)
      os << "<circle cx='" << X(p.first) << "' cy='" << Y(p.second) << "' r='" << (s.markers_only ? 2.5 : 3.5)
         << "' fill='" << s.color << "'/>\n";
    for(auto& p : s.stopped) {
      const double x = X(p.first), y = Y(p.second);
      os << "<path d='M" << x - 5 << ',' << y + 4 << " L" << x + 5 << ',' << y + 4 << " L" << x << ',' << y - 6
         << " Z' fill='none' stroke='" << s.color << "' stroke-width='1.5'/>\n";
    }
  }

private:
  double x0_, y0_, w_, h_, lx0_, lx1_, ly0_, ly1_;
};

void write_svg(const std::vector<Summary>& rs, const Options& opt, const std::string& path)
{
  std::vector<Series_plot> time_series;
  auto add = [&](const std::string& series, const std::string& function, const std::string& label,
                 const std::string& color, bool dashed, const std::function<double(const Summary&)>& value,
                 bool vtk_stops = false) {
    Series_plot s;
    s.label = label; s.color = color; s.dashed = dashed;
    for(const Summary& c : rs) {
      if(c.series != series || c.function != function) continue;
      const double v = value(c);
      if(!std::isnan(v) && v > 0) s.points.emplace_back(double(c.n), v);
      else if(vtk_stops && c.vtk_status == "stopped" && c.vtk_budget > 0) s.stopped.emplace_back(double(c.n), c.vtk_budget);
    }
    if(!s.points.empty() || !s.stopped.empty()) time_series.push_back(s);
  };
  auto ours = [](const Summary& c) { return c.ours_status == "ok" ? c.ours.at("seconds") : std::nan(""); };
  auto vtk = [](const Summary& c) { return c.vtk_status == "ok" ? c.vtk : std::nan(""); };
  add("torus", "smooth", "connected_components (torus)", "#2ca02c", false, [](const Summary& c) { return c.cc; });
  add("torus", "smooth", "incremental, smooth f (torus)", "#9467bd", false, [](const Summary& c) { return c.incr_total; });
  add("torus", "noisy", "incremental, noisy f (torus)", "#9467bd", true, [](const Summary& c) { return c.incr_total; });
  add("torus", "smooth", "VTK, smooth f (torus) [△ stopped]", "#d62728", false, vtk, true);
  add("torus", "noisy", "VTK, noisy f (torus) [△ stopped]", "#d62728", true, vtk, true);
  add("torus", "smooth", "ours, smooth f (torus)", "#1f77b4", false, ours);
  add("torus", "noisy", "ours, noisy f (torus)", "#1f77b4", true, ours);
  add("loop", "smooth", "ours, smooth f (Loop series)", "#17becf", false, ours);
  add("loop", "noisy", "ours, noisy f (Loop series)", "#17becf", true, ours);
  {
    Series_plot s;
    s.label = "ours, smooth f (real meshes)"; s.color = "#ff7f0e"; s.markers_only = true;
    for(const Summary& c : rs)
      if(c.series == "real" && c.function == "smooth" && c.ours_status == "ok" && c.n >= 100)
        s.points.emplace_back(double(c.n), c.ours.at("seconds"));
    if(!s.points.empty()) time_series.push_back(s);
  }
  double xmin = 1e300, xmax = 0, ymin = 1e300, ymax = 0;
  for(auto& s : time_series) {
    for(auto& p : s.points) { xmin = std::min(xmin, p.first); xmax = std::max(xmax, p.first); ymin = std::min(ymin, p.second); ymax = std::max(ymax, p.second); }
    for(auto& p : s.stopped) { xmin = std::min(xmin, p.first); xmax = std::max(xmax, p.first); ymax = std::max(ymax, p.second * 1.5); }
  }
  std::ofstream os(path);
  const double W = 1200, H = 560;
  os << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' viewBox='0 0 " << W << ' ' << H
     << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n";
  if(time_series.empty()) { os << "<text x='20' y='40'>no results</text>\n</svg>\n"; return; }
  auto seconds_tick = [](double v) {
    if(v >= 1) return fmt(v) + " s";
    if(v >= 1e-3) return fmt(v * 1e3) + " ms";
    if(v >= 1e-6) return fmt(v * 1e6) + " µs";
    return fmt(v * 1e9) + " ns";
  };
  Svg_panel left(90, 40, 460, 380, xmin, xmax, ymin, ymax);
  left.axes(os, "Time (median) against n, log-log", "wall-clock time", seconds_tick);
  // A slope-1 guide through the first point of our smooth torus series.
  for(auto& s : time_series)
    if(s.label.rfind("ours, smooth f (torus)", 0) == 0 && !s.points.empty()) {
      const auto p = s.points.front();
      const double x1 = xmax, y1 = p.second * x1 / p.first;
      os << "<line x1='" << left.X(p.first) << "' y1='" << left.Y(p.second) << "' x2='" << left.X(x1) << "' y2='"
         << left.Y(y1) << "' stroke='#999' stroke-dasharray='2,3'/>\n";
      os << "<text x='" << left.X(x1) - 4 << "' y='" << left.Y(y1) + 14 << "' font-size='11' fill='#777' text-anchor='end'>"
         << "slope 1</text>\n";
    }
  for(auto& s : time_series) left.series(os, s);

  // Right panel: time per vertex.
  std::vector<Series_plot> per_vertex;
  double pmin = 1e300, pmax = 0;
  for(auto s : time_series) {
    for(auto& p : s.points) { p.second = p.second / p.first; pmin = std::min(pmin, p.second); pmax = std::max(pmax, p.second); }
    for(auto& p : s.stopped) { p.second = p.second / p.first; pmax = std::max(pmax, p.second); }
    per_vertex.push_back(s);
  }
  Svg_panel right(680, 40, 460, 380, xmin, xmax, pmin, pmax);
  right.axes(os, "Time per input vertex (median)", "time per vertex", seconds_tick);
  for(auto& s : per_vertex) right.series(os, s);

  // Legend.
  double ly = 470;
  double lx = 90;
  int k = 0;
  for(auto& s : time_series) {
    const double x = lx + (k % 3) * 370, y = ly + (k / 3) * 20;
    if(s.markers_only) os << "<circle cx='" << x + 14 << "' cy='" << y - 4 << "' r='3' fill='" << s.color << "'/>\n";
    else
      os << "<line x1='" << x << "' y1='" << y - 4 << "' x2='" << x + 28 << "' y2='" << y - 4 << "' stroke='" << s.color
         << "' stroke-width='2'" << (s.dashed ? " stroke-dasharray='6,4'" : "") << "/>\n";
    os << "<text x='" << x + 36 << "' y='" << y << "' font-size='12'>" << s.label << "</text>\n";
    ++k;
  }
  os << "</svg>\n";
}

// ------------------------------------------------------------------------------------------
// Mesh lists

std::vector<std::size_t> torus_sizes(const Options& o)
{
  if(o.quick) return {10000, 31623, 100000, 316228};
  return {10000, 31623, 100000, 316228, 1000000, 2000000};
}

std::vector<std::string> real_mesh_files(const Options& o)
{
  std::vector<std::string> files;
  if(!fs::is_directory(o.data_dir)) return files;
  for(auto& e : fs::directory_iterator(o.data_dir))
    if(e.path().extension() == ".off") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if(o.quick) {
    const std::set<std::string> keep = {"torus.off", "eight.off", "rocker-arm.off", "armadillo.off", "kitten.nv40k.off",
                                        "camelhead.off", "cow.off"};
    files.erase(std::remove_if(files.begin(), files.end(),
                               [&](const std::string& f) { return !keep.count(fs::path(f).filename().string()); }),
                files.end());
  }
  return files;
}

Mesh profile_mesh(const Options& o, std::string& name)
{
  const std::string& spec = o.profile;
  Mesh m;
  if(spec.rfind("torus:", 0) == 0) {
    m = make_torus(std::size_t(std::atof(spec.c_str() + 6)));
  } else if(spec.rfind("loop:", 0) == 0) {
    const auto colon = spec.find(':', 5);
    const std::string file = (fs::path(o.data_dir) / (spec.substr(5, colon - 5) + ".off")).string();
    std::string why;
    if(!load_mesh(file, m, why)) throw std::runtime_error(file + ": " + why);
    const int levels = colon == std::string::npos ? 1 : std::atoi(spec.c_str() + colon + 1);
    for(int i = 0; i < levels; ++i) loop_subdivide_once(m);
  } else {
    std::string why;
    if(!load_mesh(spec, m, why)) throw std::runtime_error(spec + ": " + why);
  }
  name = spec;
  return m;
}

template <class ConcurrencyTag> void profile_builder(const Options& o, const Mesh& mesh, Scalar_map f);

int run_profile(const Options& o)
{
  std::string name;
  Mesh mesh = profile_mesh(o, name);
  std::vector<double> values = height_values(mesh);
  double A = 0;
  if(o.profile_function == "noisy" || o.profile_function == "pruned")
    values = noisy_values(mesh, values, o.noise_saddle_ratio, A);
  Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
  for(Vertex v : vertices(mesh)) f[v] = values[std::size_t(v)];
  if(o.profile_function == "pruned") {
    // The noisy f pruned as in the benchmark's pruned runs; the graph is then that of the result.
    const double eps = (2 * A + 1) * mean_edge_length(mesh);
    Scalar_map g = mesh.add_property_map<Vertex, double>("v:bench_pruned", 0).first;
    for(int r = 0; r < o.profile_repeat; ++r) {
      const double t0 = now_seconds();
      const CGAL::Scalar_function_simplification what = CGAL::simplify_scalar_function(mesh, f, g, eps);
      std::cout << "prune " << now_seconds() - t0 << " removed " << what.minima_removed + what.maxima_removed
                << " passes " << what.passes << std::endl;
    }
    for(Vertex v : vertices(mesh)) values[std::size_t(v)] = f[v] = g[v];
  }
  const Saddle_count sc = count_saddles(mesh, values);
  std::cout << name << ": n=" << num_vertices(mesh) << " faces=" << num_faces(mesh) << " f=" << o.profile_function
            << " s=" << sc.saddles << std::endl;
  if(o.profile_cc) {
    // The yardstick in this process and in a forked child (as the benchmark runs it).
    for(int r = 0; r < o.profile_repeat; ++r) {
      Kv kv;
      job_cc(mesh, kv);
      std::cout << "cc in process: " << kv.os.str().substr(0, 80) << std::endl;
      Child_result res = run_in_child([&](Kv& k) { job_cc(mesh, k); }, 600, o.mem_limit_gb);
      std::cout << "cc in child: seconds " << res.str("seconds") << " cpu " << res.str("cpu") << std::endl;
      Mesh copy = mesh;
      Kv kc;
      job_cc(copy, kc);
      std::cout << "cc on a copy: " << kc.os.str().substr(0, 80) << std::endl;
    }
  }
  if(o.profile_child) {
    // As the benchmark measures it: a fresh process whose allocations fault their pages in.
    for(int r = 0; r < o.profile_repeat; ++r) {
      Child_result res = run_in_child([&](Kv& kv) { job_ours(mesh, f, false, kv, false); }, 600, o.mem_limit_gb);
      std::cout << "setup " << res.str("setup");
      for(const char* k : {"order", "classify", "trace", "cut", "patches", "assemble"}) std::cout << " " << k << " " << res.str(k);
      std::cout << " total " << res.str("seconds") << " L " << res.str("L") << " nodes " << res.str("nodes")
                << " page_faults " << res.str("page_faults") << " peak_kb " << res.str("peak_kb") << std::endl;
    }
  }
  else if(o.profile_parallel) profile_builder<CGAL::Parallel_if_available_tag>(o, mesh, f);
  else profile_builder<CGAL::Sequential_tag>(o, mesh, f);
  return 0;
}

template <class ConcurrencyTag>
void profile_builder(const Options& o, const Mesh& mesh, Scalar_map f)
{
  for(int r = 0; r < o.profile_repeat; ++r) {
    const double t0 = now_seconds();
    CGAL::Reeb_graph_builder<Mesh, CGAL::Default, ConcurrencyTag> builder(mesh);
    const double t1 = now_seconds();
    Graph rg;
    builder(f, rg);
    const double t2 = now_seconds();
    if(o.profile_cc) {
      const Mesh& cut = builder.cut_mesh();
      auto contour = cut.property_map<Mesh::Edge_index, bool>("e:contour").first;
      std::vector<std::size_t> comp(num_faces(cut));
      auto pm = boost::make_iterator_property_map(comp.begin(), get(boost::face_index, cut));
      double a = now_seconds();
      PMP::connected_components(cut, pm, CGAL::parameters::edge_is_constrained_map(contour));
      double b = now_seconds();
      PMP::connected_components(cut, pm);
      double c = now_seconds();
      std::vector<std::size_t> comp2(num_faces(mesh));
      auto pm2 = boost::make_iterator_property_map(comp2.begin(), get(boost::face_index, mesh));
      PMP::connected_components(mesh, pm2);
      double d = now_seconds();
      std::cout << "cc(cut, constrained) " << b - a << " cc(cut) " << c - b << " cc(input) " << d - c << std::endl;
    }
    const auto& st = builder.step_times();
    std::cout << "setup " << t1 - t0 << " order " << st.order << " classify " << st.classify << " trace " << st.trace
              << " cut " << st.cut << " patches " << st.patches << " assemble " << st.assemble << " total " << t2 - t0
              << " L " << builder.critical_contour_length() << " nodes " << num_vertices(rg) << std::endl;
  }
}

// The section "graph": the torus series, the s-series, the Loop series and the real meshes.
void run_graph_series(Benchmark& bench, const Options& opt)
{
  for(std::size_t n : torus_sizes(opt)) {
    if(opt.max_n && n > opt.max_n) continue;
    Mesh m = make_torus(n);
    bench.run_mesh("torus", "torus-" + fmt_n(num_vertices(m)), m);
  }
  {
    // Scaling in s at fixed n: the same torus, noise calibrated to several saddle densities.
    const std::size_t n = opt.quick ? 31623 : 100000;
    const std::string name = "torus-" + fmt_n(n) + "-s";
    if(bench.wanted(name) && (!opt.max_n || n <= opt.max_n)) {
      Mesh m = make_torus(n);
      std::vector<Benchmark::Function_spec> fs;
      for(double r : {0.0001, 0.001, 0.01, 0.03}) {
        std::ostringstream label;
        label << "s/n=" << r;
        fs.push_back({label.str(), r});
      }
      bench.run_mesh("s-series", "torus-" + fmt_n(num_vertices(m)), m, fs, false);
    }
  }
  if(bench.wanted("rocker-arm-loop")) {
    // Loop subdivision of a shared mesh: about 4x the vertices per level.
    const std::string file = (fs::path(opt.data_dir) / "rocker-arm.off").string();
    Mesh m;
    std::string why;
    if(load_mesh(file, m, why)) {
      const int levels = opt.quick ? 1 : 4;
      for(int level = 1; level <= levels; ++level) {
        if(opt.max_n && num_vertices(m) * 4 > opt.max_n) break;
        loop_subdivide_once(m);
        bench.run_mesh("loop", "rocker-arm-loop" + std::to_string(level), m);
      }
    } else {
      std::cout << "skipping the Loop series: " << file << ": " << why << std::endl;
    }
  }
  for(const std::string& file : real_mesh_files(opt)) {
    Mesh m;
    std::string why;
    const std::string name = fs::path(file).stem().string();
    if(!bench.wanted(name)) continue;
    if(!load_mesh(file, m, why)) { std::cout << "[real] " << name << ": skipped (" << why << ")" << std::endl; continue; }
    bench.run_mesh("real", name, m);
  }
}

// The meshes of the sections "functions" and "frames", made on demand (after the filter on
// their name).
struct Named_mesh
{
  std::string name;
  std::function<bool(Mesh&, std::string& why)> make;
};

Named_mesh shared_mesh(const Options& o, const std::string& stem)
{
  const std::string file = (fs::path(o.data_dir) / (stem + ".off")).string();
  return {stem, [file](Mesh& m, std::string& why) { return load_mesh(file, m, why); }};
}

Named_mesh generated_torus(std::size_t n)
{
  return {"torus-" + fmt_n(n), [n](Mesh& m, std::string&) { m = make_torus(n); return true; }};
}

// The examples' genus-2 surface (3.2k vertices) after one Loop step: 12.8k vertices.
Named_mesh subdivided_genus2(const Options& o)
{
  const std::string file = o.bundled_mesh;
  return {"genus2-loop1", [file](Mesh& m, std::string& why) {
            if(!load_mesh(file, m, why)) return false;
            loop_subdivide_once(m);
            return true;
          }};
}

// The largest shared mesh and a generated one of about 1M vertices (quick: 12.8k and 100k).
std::vector<Named_mesh> function_meshes(const Options& o)
{
  if(o.quick) return {subdivided_genus2(o), generated_torus(100000)};
  return {shared_mesh(o, "igea"), generated_torus(1000000)};
}

std::vector<Named_mesh> frame_meshes(const Options& o)
{
  std::vector<Named_mesh> meshes = {subdivided_genus2(o), shared_mesh(o, "igea")};
  if(!o.quick) meshes.push_back(generated_torus(1000000));
  return meshes;
}

void run_on(Benchmark& bench, const Named_mesh& nm, void (Benchmark::*run)(const std::string&, Mesh&))
{
  if(!bench.wanted(nm.name)) return;
  Mesh m;
  std::string why;
  if(!nm.make(m, why)) { std::cout << nm.name << ": skipped (" << why << ")" << std::endl; return; }
  (bench.*run)(nm.name, m);
}

std::set<std::string> parse_sections(const std::string& list)
{
  std::set<std::string> sections;
  std::istringstream in(list);
  std::string s;
  while(std::getline(in, s, ','))
    if(s == "graph" || s == "functions" || s == "frames") sections.insert(s);
    else { std::cerr << "unknown section " << s << " (graph, functions, frames)\n"; std::exit(2); }
  return sections;
}

std::string library_revision()
{
#ifdef REEB_GRAPH_REVISION
  return REEB_GRAPH_REVISION;
#else
  const char* r = std::getenv("REEB_GRAPH_REVISION");
  return r ? r : "unknown";
#endif
}

} // namespace

int main(int argc, char** argv)
{
  Options opt;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(2); }
      return argv[++i];
    };
    if(a == "--quick") opt.quick = true;
    else if(a == "--out") opt.out_dir = value();
    else if(a == "--data") opt.data_dir = value();
    else if(a == "--no-vtk") opt.vtk = false;
    else if(a == "--only") opt.only = value();
    else if(a == "--max-n") opt.max_n = std::size_t(std::atof(value().c_str()));
    else if(a == "--vtk-budget") opt.vtk_budget = std::atof(value().c_str());
    else if(a == "--incremental-budget") opt.incremental_budget = std::atof(value().c_str());
    else if(a == "--mem-limit-gb") opt.mem_limit_gb = std::atof(value().c_str());
    else if(a == "--max-L") opt.max_L = std::size_t(std::atof(value().c_str()));
    else if(a == "--profile") opt.profile = value();
    else if(a == "--function") opt.profile_function = value();
    else if(a == "--repeat") opt.profile_repeat = std::atoi(value().c_str());
    else if(a == "--profile-cc") opt.profile_cc = true;
    else if(a == "--parallel") opt.profile_parallel = true;
    else if(a == "--child") opt.profile_child = true;
    else if(a == "--sections") opt.sections = parse_sections(value());
    else if(a == "--function-budget") opt.function_budget = std::atof(value().c_str());
    else if(a == "--frames") opt.frames = std::max(1, std::atoi(value().c_str()));
    else {
      std::cerr << "usage: " << argv[0]
                << " [--quick] [--out DIR] [--data DIR] [--no-vtk] [--only SUBSTRING] [--max-n N] [--vtk-budget S]"
                   " [--incremental-budget S] [--mem-limit-gb G] [--max-L L]\n"
                   "         [--sections graph,functions,frames] [--function-budget S] [--frames K]\n       "
                << argv[0] << " --profile torus:N|loop:NAME:LEVELS|FILE [--function smooth|noisy|pruned] [--repeat K] [--profile-cc] [--parallel] [--child]\n";
      return 2;
    }
  }
  if(!opt.profile.empty()) return run_profile(opt);
  if(opt.quick) {
    opt.vtk_budget = 8;
    opt.vtk_budget_real = 8;
    opt.vtk_max_n = 12000;
    opt.vtk_repeat_limit = 1;
    opt.incremental_budget = 3;
    opt.max_L = 1000000;
    opt.function_budget = 60;
    opt.frames = 8;
  }
  fs::create_directories(opt.out_dir);
  const std::string env = run_environment();
  std::cout << "Reeb graph benchmark" << (opt.quick ? " (quick)" : "") << " on " << env << std::endl;
#ifndef REEB_GRAPH_BENCHMARK_HAS_VTK
  opt.vtk = false;
  std::cout << "built without VTK: no vtkReebGraph comparison" << std::endl;
#endif
  const double start = now_seconds();
  Benchmark bench(opt);

  if(opt.sections.count("graph")) run_graph_series(bench, opt);
  if(opt.sections.count("functions"))
    for(const Named_mesh& nm : function_meshes(opt)) run_on(bench, nm, &Benchmark::run_functions);
  if(opt.sections.count("frames"))
    for(const Named_mesh& nm : frame_meshes(opt)) run_on(bench, nm, &Benchmark::run_frames);

  const double wall = now_seconds() - start;
  write_table(bench.results(), bench.function_results(), bench.frame_results(), opt,
              (fs::path(opt.out_dir) / "table.md").string(), run_environment(), library_revision(), wall);
  if(!bench.results().empty()) write_svg(bench.results(), opt, (fs::path(opt.out_dir) / "scaling.svg").string());
  std::cout << "wrote " << opt.out_dir << "/{table.md,scaling.svg,raw.csv} in " << fmt(wall) << " s" << std::endl;
  return 0;
}
