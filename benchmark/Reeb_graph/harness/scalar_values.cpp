// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "scalar_values.h"

#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace bench {

namespace {

std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// In [-1, 1], fixed per vertex index.
double noise_of(std::size_t i) { return double(splitmix64(i) >> 11) * (2.0 / 9007199254740992.0) - 1.0; }

} // namespace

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

Scalar_map add_scalar_map(Mesh& mesh, const std::vector<double>& values)
{
  Scalar_map f = mesh.add_property_map<Vertex, double>("v:bench_f", 0).first;
  for(Vertex v : vertices(mesh)) f[v] = values[std::size_t(v)];
  return f;
}

} // namespace bench
