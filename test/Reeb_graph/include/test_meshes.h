// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Deterministic test meshes and scalar fields, plus helpers about vertex links.
// Every generator returns a consistently oriented, manifold triangle mesh whose vertex
// i is the i-th vertex added (no garbage), so vertex indices are stable across runs
// and platforms.

#ifndef REEB_GRAPH_TEST_MESHES_H
#define REEB_GRAPH_TEST_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace test_meshes {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point;
typedef Kernel::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef std::array<std::size_t, 3> Triangle;

namespace internal {

const double pi = 3.14159265358979323846;

// Meshes are assembled as an indexed soup first: index arithmetic is easier there.
struct Soup
{
  std::vector<Point> points;
  std::vector<Triangle> faces;
  std::size_t add(const Point& p) { points.push_back(p); return points.size() - 1; }
};

inline Mesh to_mesh(const Soup& s)
{
  Mesh m;
  for(const Point& p : s.points) m.add_vertex(p);
  for(const Triangle& t : s.faces)
    if(m.add_face(Vertex(t[0]), Vertex(t[1]), Vertex(t[2])) == Mesh::null_face())
      throw std::logic_error("test_meshes: generated face breaks manifoldness or orientation");
  return m;
}

inline Soup to_soup_internal(const Mesh& m)
{
  Soup s;
  for(Vertex v : m.vertices()) s.points.push_back(m.point(v));
  for(auto f : m.faces()) {
    Triangle t;
    std::size_t k = 0;
    for(Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) if(k < 3) t[k++] = std::size_t(v);
    s.faces.push_back(t);
  }
  return s;
}

// Two unit vectors completing 'axis' to a right-handed orthonormal frame (e1, e2, axis).
inline void frame(const Vector& axis, Vector& e1, Vector& e2, Vector& a)
{
  a = axis / std::sqrt(axis.squared_length());
  const Vector helper = std::abs(a.x()) < 0.9 ? Vector(1, 0, 0) : Vector(0, 1, 0);
  e1 = CGAL::cross_product(helper, a);
  e1 = e1 / std::sqrt(e1.squared_length());
  e2 = CGAL::cross_product(a, e1);
}

// Triangulates the strip between two closed rings by merging them in angle order.
// Angles are increasing within a ring, both rings starting near the same angle.
// Seen with ring a inside ring b in a counterclockwise plane, faces are counterclockwise.
inline void zip_rings(const std::vector<std::size_t>& a, const std::vector<double>& angle_a,
                      const std::vector<std::size_t>& b, const std::vector<double>& angle_b,
                      std::vector<Triangle>& faces)
{
  const std::size_t m = a.size(), n = b.size();
  auto next_angle = [](const std::vector<double>& ang, std::size_t i) {
    return i + 1 < ang.size() ? ang[i + 1] : ang[0] + 2 * pi;
  };
  std::size_t i = 0, j = 0;
  while(i < m || j < n) {
    if(j == n || (i < m && next_angle(angle_a, i) <= next_angle(angle_b, j))) {
      faces.push_back({a[i], b[j % n], a[(i + 1) % m]});
      ++i;
    } else {
      faces.push_back({a[i % m], b[j], b[(j + 1) % n]});
      ++j;
    }
  }
}

// A planar disk in z=0 made of a center vertex and rings of 6k vertices, ring k at
// radius k/rings, rotated by phase(k) * (its angular step).
template <class Phase>
Soup ring_disk(int rings, Phase phase)
{
  if(rings < 1) throw std::invalid_argument("test_meshes: rings must be >= 1");
  Soup s;
  s.add(Point(0, 0, 0));
  std::vector<std::size_t> inner, outer;
  std::vector<double> inner_angle, outer_angle;
  for(int k = 1; k <= rings; ++k) {
    const int count = 6 * k;
    const double r = double(k) / rings, step = 2 * pi / count;
    outer.clear(); outer_angle.clear();
    for(int i = 0; i < count; ++i) {
      const double t = (i + phase(k)) * step;
      outer.push_back(s.add(Point(r * std::cos(t), r * std::sin(t), 0)));
      outer_angle.push_back(t);
    }
    if(k == 1)
      for(int i = 0; i < count; ++i) s.faces.push_back({0, outer[i], outer[(i + 1) % count]});
    else
      zip_rings(inner, inner_angle, outer, outer_angle, s.faces);
    inner.swap(outer);
    inner_angle.swap(outer_angle);
  }
  return s;
}

// One 1-to-4 split: new vertex n+e for edge e; 'position' computes the new positions.
struct Split
{
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_vertex;
  std::vector<std::array<std::size_t, 4>> edge_info; // endpoints a, b and the opposite corners
  std::vector<std::set<std::size_t>> neighbours;
  std::vector<Triangle> faces;
};

inline Split split_faces(const Soup& s)
{
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  const std::size_t n = s.points.size();
  Split sp;
  sp.neighbours.resize(n);
  auto edge = [&](std::size_t a, std::size_t b, std::size_t opposite) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    auto it = sp.edge_vertex.find(key);
    if(it == sp.edge_vertex.end()) {
      it = sp.edge_vertex.emplace(key, n + sp.edge_info.size()).first;
      sp.edge_info.push_back({a, b, opposite, none});
    } else {
      sp.edge_info[it->second - n][3] = opposite;
    }
    sp.neighbours[a].insert(b);
    sp.neighbours[b].insert(a);
    return it->second;
  };
  for(const Triangle& f : s.faces) {
    const std::size_t ab = edge(f[0], f[1], f[2]), bc = edge(f[1], f[2], f[0]), ca = edge(f[2], f[0], f[1]);
    sp.faces.push_back({f[0], ab, ca});
    sp.faces.push_back({ab, f[1], bc});
    sp.faces.push_back({ca, bc, f[2]});
    sp.faces.push_back({ab, bc, ca});
  }
  return sp;
}

// Loop subdivision of a closed manifold soup (Warren's weights): smooths as it refines.
inline Soup loop_subdivide(const Soup& s)
{
  const Split sp = split_faces(s);
  Soup out;
  out.faces = sp.faces;
  for(std::size_t v = 0; v < s.points.size(); ++v) {
    const std::size_t k = sp.neighbours[v].size();
    const double beta = k == 3 ? 3.0 / 16 : 3.0 / (8.0 * k);
    Vector sum(0, 0, 0);
    for(std::size_t w : sp.neighbours[v]) sum = sum + (s.points[w] - CGAL::ORIGIN);
    out.points.push_back(CGAL::ORIGIN + ((1 - k * beta) * (s.points[v] - CGAL::ORIGIN) + beta * sum));
  }
  for(const auto& e : sp.edge_info) {
    if(e[3] == std::numeric_limits<std::size_t>::max())
      throw std::logic_error("test_meshes: Loop subdivision needs a closed mesh");
    auto p = [&](std::size_t i) { return s.points[i] - CGAL::ORIGIN; };
    out.points.push_back(CGAL::ORIGIN + (0.375 * (p(e[0]) + p(e[1])) + 0.125 * (p(e[2]) + p(e[3]))));
  }
  return out;
}

// The boundary of a slab of unit cubes over the cells of a w x h grid, minus the
// cells 'hole' returns true for. Quads are split into two triangles.
template <class Hole>
Soup voxel_slab(int w, int h, Hole hole)
{
  auto solid = [&](int i, int j) { return i >= 0 && j >= 0 && i < w && j < h && !hole(i, j); };
  Soup s;
  std::map<std::array<int, 3>, std::size_t> index;
  auto vertex = [&](int x, int y, int z) {
    auto it = index.find({x, y, z});
    if(it == index.end()) it = index.emplace(std::array<int, 3>{x, y, z}, s.add(Point(x, y, z))).first;
    return it->second;
  };
  auto quad = [&](std::array<int, 3> p0, std::array<int, 3> p1, std::array<int, 3> p2, std::array<int, 3> p3) {
    const std::size_t a = vertex(p0[0], p0[1], p0[2]), b = vertex(p1[0], p1[1], p1[2]),
                      c = vertex(p2[0], p2[1], p2[2]), d = vertex(p3[0], p3[1], p3[2]);
    s.faces.push_back({a, b, c});
    s.faces.push_back({a, c, d});
  };
  for(int i = 0; i < w; ++i)
    for(int j = 0; j < h; ++j) {
      if(!solid(i, j)) continue;
      // Each quad is listed counterclockwise seen from outside the solid.
      quad({i, j, 1}, {i + 1, j, 1}, {i + 1, j + 1, 1}, {i, j + 1, 1});             // top
      quad({i, j, 0}, {i, j + 1, 0}, {i + 1, j + 1, 0}, {i + 1, j, 0});             // bottom
      if(!solid(i - 1, j)) quad({i, j, 0}, {i, j, 1}, {i, j + 1, 1}, {i, j + 1, 0});
      if(!solid(i + 1, j)) quad({i + 1, j, 0}, {i + 1, j + 1, 0}, {i + 1, j + 1, 1}, {i + 1, j, 1});
      if(!solid(i, j - 1)) quad({i, j, 0}, {i + 1, j, 0}, {i + 1, j, 1}, {i, j, 1});
      if(!solid(i, j + 1)) quad({i, j + 1, 0}, {i, j + 1, 1}, {i + 1, j + 1, 1}, {i + 1, j + 1, 0});
    }
  return s;
}

} // namespace internal

// ---------------------------------------------------------------------------------------
// Closed surfaces

// Icosahedron, midpoint-subdivided 'subdivisions' times, projected to the sphere.
// 10 * 4^subdivisions + 2 vertices (subdivisions = 4: 2562).
inline Mesh icosphere(int subdivisions, double radius = 1)
{
  using namespace internal;
  const double t = (1 + std::sqrt(5.0)) / 2;
  Soup s;
  const double c[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for(const auto& p : c) s.add(Point(p[0], p[1], p[2]));
  s.faces = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
             {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
             {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for(int k = 0; k < subdivisions; ++k) {
    const Split sp = split_faces(s);
    for(const auto& e : sp.edge_info) s.points.push_back(CGAL::midpoint(s.points[e[0]], s.points[e[1]]));
    s.faces = sp.faces;
  }
  for(Point& p : s.points) {
    const Vector v = p - CGAL::ORIGIN;
    p = CGAL::ORIGIN + (radius / std::sqrt(v.squared_length())) * v;
  }
  return to_mesh(s);
}

// The default torus axis: z tilted a little, so that height functions along the
// coordinate axes have no symmetric ties.
inline Vector default_tilted_axis() { return Vector(0.0523, 0.0317, 1); }

// UV torus: nu segments around the axis, nv around the tube; vertex (i,j) is i*nv + j.
// The angles are offset by a fraction of a step so that no vertex lies on a symmetry
// plane of the torus: together with the tilted axis this avoids exact ties.
inline Mesh torus(int nu, int nv, double R = 1, double r = 0.4, Vector axis = default_tilted_axis())
{
  using namespace internal;
  if(nu < 3 || nv < 3) throw std::invalid_argument("test_meshes::torus: nu, nv must be >= 3");
  Vector e1, e2, a;
  frame(axis, e1, e2, a);
  Soup s;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * (i + 0.29) / nu, v = 2 * pi * (j + 0.37) / nv;
      const Vector radial = std::cos(u) * e1 + std::sin(u) * e2;
      s.add(CGAL::ORIGIN + ((R + r * std::cos(v)) * radial + r * std::sin(v) * a));
    }
  auto id = [&](int i, int j) { return std::size_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) { // (u,v) counterclockwise = outward normal
      s.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return to_mesh(s);
}

// Closed orientable surface of genus g: the boundary of a slab of (2g+1) x 3 x 1 unit
// cubes with the g cells (2k+1, 1) removed, Loop-subdivided 'resolution' times
// (about 16 (g+1) 4^resolution vertices). The subdivision rounds the slab, so a height
// along a generic direction such as (0.3,0.5,0.81) has few critical points.
inline Mesh genus_surface(int g, int resolution)
{
  using namespace internal;
  if(g < 0 || resolution < 0) throw std::invalid_argument("test_meshes::genus_surface: g, resolution must be >= 0");
  Soup s = voxel_slab(2 * g + 1, 3, [](int i, int j) { return j == 1 && i % 2 == 1; });
  for(int k = 0; k < resolution; ++k) s = loop_subdivide(s);
  return to_mesh(s);
}

// ---------------------------------------------------------------------------------------
// Surfaces with boundary (all in the plane z = 0 except the cylinder)

// Unit disk: center plus rings of 6k vertices (1 + 3 rings (rings+1) vertices). The
// rings are rotated by irregular phases so that linear functions have no ties.
inline Mesh disk(int rings)
{
  return to_mesh(internal::ring_disk(rings, [](int k) { return std::fmod(0.37 * k, 1.0); }));
}

// Open tube of nu x (nv+1) vertices (ring j = vertices j*nu .. j*nu+nu-1) along a
// tilted axis; odd rings are rotated half a step for near-equilateral triangles.
// Two boundary loops.
inline Mesh open_cylinder(int nu, int nv, double radius = 1, double length = 2, Vector axis = default_tilted_axis())
{
  using namespace internal;
  if(nu < 3 || nv < 1) throw std::invalid_argument("test_meshes::open_cylinder: nu >= 3, nv >= 1 required");
  Vector e1, e2, a;
  frame(axis, e1, e2, a);
  Soup s;
  std::vector<std::vector<std::size_t>> ring(nv + 1);
  std::vector<std::vector<double>> angle(nv + 1);
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double t = 2 * pi * (i + 0.5 * (j % 2)) / nu;
      ring[j].push_back(s.add(CGAL::ORIGIN + (radius * (std::cos(t) * e1 + std::sin(t) * e2) + (length * j / nv) * a)));
      angle[j].push_back(t);
    }
  for(int j = 0; j < nv; ++j) zip_rings(ring[j], angle[j], ring[j + 1], angle[j + 1], s.faces);
  return to_mesh(s);
}

// Planar (2*holes+1) x 3 rectangle with 'holes' square holes in its middle row, each
// unit cell cut into resolution x resolution squares of two triangles. One outer
// boundary loop plus one per hole. Vertices lie on a regular grid: use a generic
// direction (e.g. (1, 0.37, 0)) for height functions without ties.
inline Mesh disk_with_holes(int holes, int resolution)
{
  using namespace internal;
  if(holes < 0 || resolution < 1) throw std::invalid_argument("test_meshes::disk_with_holes: holes >= 0, resolution >= 1");
  const int w = (2 * holes + 1) * resolution, h = 3 * resolution;
  auto solid = [&](int i, int j) { // fine square (i,j) belongs to cell (i/res, j/res)
    const int ci = i / resolution, cj = j / resolution;
    return !(cj == 1 && ci % 2 == 1);
  };
  Soup s;
  std::vector<std::size_t> id((w + 1) * (h + 1), std::numeric_limits<std::size_t>::max());
  auto vertex = [&](int x, int y) {
    std::size_t& v = id[x * (h + 1) + y];
    if(v == std::numeric_limits<std::size_t>::max()) v = s.add(Point(double(x) / resolution, double(y) / resolution, 0));
    return v;
  };
  for(int i = 0; i < w; ++i)
    for(int j = 0; j < h; ++j) {
      if(!solid(i, j)) continue;
      const std::size_t a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
      s.faces.push_back({a, b, c});
      s.faces.push_back({a, c, d});
    }
  return to_mesh(s);
}

// ring_disk with f = Re((x+iy)^3) = x^3 - 3xy^2 in 'values'. The center is exactly at
// the origin and ring 1 has its 6 vertices at angles 0, 60, ..., 300 degrees, so f
// alternates in sign around the origin: a monkey saddle (6 sign changes, multiplicity 2).
inline Mesh monkey_saddle_disk(int rings, std::vector<double>& values)
{
  Mesh m = to_mesh(internal::ring_disk(rings, [](int k) { return k == 1 ? 0.0 : std::fmod(0.37 * k, 1.0); }));
  values.assign(m.num_vertices(), 0);
  for(Vertex v : m.vertices()) {
    const double x = m.point(v).x(), y = m.point(v).y();
    values[std::size_t(v)] = x * x * x - 3 * x * y * y;
  }
  return m;
}

// ---------------------------------------------------------------------------------------
// Combinations and renumbering

// Disjoint union; the copies are translated along x so that their bounding boxes are
// one unit apart. Vertices and faces keep the order of the inputs, one after another.
inline Mesh several_components(const std::vector<Mesh>& parts)
{
  internal::Soup s;
  double cursor = 0;
  for(const Mesh& part : parts) {
    if(part.num_vertices() == 0) continue;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for(Vertex v : part.vertices()) { lo = std::min(lo, part.point(v).x()); hi = std::max(hi, part.point(v).x()); }
    const Vector shift(cursor - lo, 0, 0);
    const std::size_t base = s.points.size();
    const internal::Soup ps = internal::to_soup_internal(part);
    for(const Point& p : ps.points) s.add(p + shift);
    for(const Triangle& t : ps.faces) s.faces.push_back({base + t[0], base + t[1], base + t[2]});
    cursor += hi - lo + 1;
  }
  return internal::to_mesh(s);
}

// The same surface with the vertices permuted (old vertex i becomes new_of_old[i]),
// the faces shuffled and each face's corners rotated. Deterministic for a given seed.
inline Mesh renumber_vertices(const Mesh& m, unsigned seed, std::vector<std::size_t>& new_of_old)
{
  std::mt19937 rng(seed);
  // A hand-written Fisher-Yates: std::shuffle's output differs between libraries.
  auto shuffle = [&](auto& items) {
    for(std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[rng() % i]);
  };
  const internal::Soup in = internal::to_soup_internal(m);
  new_of_old.resize(in.points.size());
  for(std::size_t i = 0; i < new_of_old.size(); ++i) new_of_old[i] = i;
  shuffle(new_of_old);
  internal::Soup out;
  out.points.resize(in.points.size());
  for(std::size_t i = 0; i < in.points.size(); ++i) out.points[new_of_old[i]] = in.points[i];
  for(const Triangle& t : in.faces) {
    const std::size_t r = rng() % 3; // a cyclic rotation keeps the orientation
    out.faces.push_back({new_of_old[t[r]], new_of_old[t[(r + 1) % 3]], new_of_old[t[(r + 2) % 3]]});
  }
  shuffle(out.faces);
  return internal::to_mesh(out);
}

// ---------------------------------------------------------------------------------------
// Scalar fields (indexed by vertex index)

inline std::vector<double> height_values(const Mesh& m, double dx, double dy, double dz)
{
  std::vector<double> f(m.num_vertices());
  for(Vertex v : m.vertices()) {
    const Point& p = m.point(v);
    f[std::size_t(v)] = dx * p.x() + dy * p.y() + dz * p.z();
  }
  return f;
}

// Uniform in [0,1), identical on every platform: 53 bits taken from two raw mt19937
// outputs (std::uniform_real_distribution is implementation-defined).
inline std::vector<double> random_values(const Mesh& m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::vector<double> f(m.num_vertices());
  for(double& x : f) {
    const std::uint32_t hi = rng() >> 5, lo = rng() >> 6; // 27 + 26 bits
    x = (hi * 67108864.0 + lo) / 9007199254740992.0;       // / 2^53
  }
  return f;
}

// ---------------------------------------------------------------------------------------
// I/O and conversion

// Reads a mesh file (OFF, OBJ, PLY, ...) keeping the file's vertex order. The plain
// reader rejects inconsistently oriented faces; then the file is read again as a soup
// whose faces are reoriented, without repair (so coincident vertices are not merged).
inline bool read_off(const std::string& path, Mesh& m)
{
  m.clear();
  if(CGAL::IO::read_polygon_mesh(path, m)) return true;
  m.clear();
  return CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(path, m, CGAL::parameters::repair_polygon_soup(false));
}

// Reads any polygon file as a raw soup, nothing repaired or reoriented, polygons split
// as fans (v0, vi, vi+1): for non-manifold inputs that a Mesh cannot hold.
inline bool read_soup(const std::string& path, std::vector<Point>& points, std::vector<Triangle>& triangles)
{
  std::vector<std::vector<std::size_t>> polygons;
  points.clear();
  triangles.clear();
  if(!CGAL::IO::read_polygon_soup(path, points, polygons)) return false;
  for(const auto& p : polygons)
    for(std::size_t i = 1; i + 1 < p.size(); ++i) triangles.push_back({p[0], p[i], p[i + 1]});
  return true;
}

// Faces as triples of vertex indices (Mesh::Vertex_index as size_t; no garbage assumed).
inline void to_soup(const Mesh& m, std::vector<Triangle>& faces)
{
  faces = internal::to_soup_internal(m).faces;
}

// ---------------------------------------------------------------------------------------
// Topology and vertex links

inline bool sos_less(const std::vector<double>& f, std::size_t a, std::size_t b)
{
  return f[a] < f[b] || (f[a] == f[b] && a < b);
}

inline long euler_characteristic(const Mesh& m)
{
  return long(m.num_vertices()) - long(m.num_edges()) + long(m.num_faces());
}

inline std::size_t count_components(const Mesh& m)
{
  std::vector<std::size_t> parent(m.num_vertices());
  for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(auto e : m.edges()) parent[find(std::size_t(m.vertex(e, 0)))] = find(std::size_t(m.vertex(e, 1)));
  std::size_t c = 0;
  for(std::size_t i = 0; i < parent.size(); ++i) c += (find(i) == i);
  return c;
}

inline std::size_t count_boundary_loops(const Mesh& m)
{
  std::set<Mesh::Halfedge_index> seen;
  std::size_t loops = 0;
  for(auto h : m.halfedges()) {
    if(!m.is_border(h) || seen.count(h)) continue;
    ++loops;
    for(auto g = h; seen.insert(g).second; g = m.next(g)) {}
  }
  return loops;
}

// Total genus of an orientable mesh: (2 components - boundary loops - chi) / 2.
inline long genus(const Mesh& m)
{
  return (2 * long(count_components(m)) - long(count_boundary_loops(m)) - euler_characteristic(m)) / 2;
}

// The neighbours of v in link order. For a boundary vertex the order is a path from
// one boundary neighbour to the other, and 'closed' is set to false.
inline std::vector<std::size_t> link_vertices(const Mesh& m, Vertex v, bool& closed)
{
  Mesh::Halfedge_index start = m.halfedge(v); // incoming
  closed = true;
  // Circulating from the incoming border halfedge h, its source comes first but is not
  // joined by a face to the next one: start just after it so that it comes last.
  for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m))
    if(m.is_border(h)) { start = m.opposite(m.next(h)); closed = false; }
  std::vector<std::size_t> link;
  for(auto h : CGAL::halfedges_around_target(start, m)) link.push_back(std::size_t(m.source(h)));
  return link;
}

// Sign changes of (f, index) relative to v around its link: cyclic for an interior
// vertex (always even), along the path for a boundary vertex.
inline int link_sign_changes(const Mesh& m, const std::vector<double>& f, Vertex v)
{
  bool closed;
  const std::vector<std::size_t> link = link_vertices(m, v, closed);
  int changes = 0;
  const std::size_t n = link.size(), steps = closed ? n : n - 1;
  for(std::size_t i = 0; i < steps; ++i)
    changes += sos_less(f, link[i], v) != sos_less(f, link[(i + 1) % n], v);
  return changes;
}

// Critical points read from the vertex links (closed meshes: 0 sign changes is an
// extremum, 2k sign changes a saddle of multiplicity k-1). For a boundary vertex the
// lower link is a set of runs along the path: none is a minimum, r >= 2 runs a saddle of
// multiplicity r-1, and one run is regular (this includes an all-lower boundary vertex,
// which contributes 0 to chi).
struct Critical_counts
{
  long minima = 0, maxima = 0, saddles = 0, saddle_multiplicity = 0;
  // Sum of the indices: equals the Euler characteristic of the mesh.
  long euler_sum() const { return minima - saddle_multiplicity + maxima; }
};

inline Critical_counts critical_counts(const Mesh& m, const std::vector<double>& f)
{
  Critical_counts c;
  for(Vertex v : m.vertices()) {
    bool closed;
    const std::vector<std::size_t> link = link_vertices(m, v, closed);
    if(link.empty()) continue;
    std::size_t lower = 0, runs = 0;
    for(std::size_t i = 0; i < link.size(); ++i) {
      const bool below = sos_less(f, link[i], std::size_t(v));
      lower += below;
      const bool previous_below = i > 0 ? sos_less(f, link[i - 1], std::size_t(v))
                                        : closed && sos_less(f, link.back(), std::size_t(v));
      runs += below && !previous_below;
    }
    if(lower == 0) ++c.minima;
    else if(closed && lower == link.size()) ++c.maxima;
    else if(runs >= 2) { ++c.saddles; c.saddle_multiplicity += long(runs) - 1; }
  }
  return c;
}

// #minima - sum of saddle multiplicities + #maxima, read from the links: equals the
// Euler characteristic V - E + F for every (pure, manifold) triangle mesh.
inline long link_euler_sum(const Mesh& m, const std::vector<double>& f)
{
  return critical_counts(m, f).euler_sum();
}

} // namespace test_meshes

#endif
