// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the two graph paths cost, for the automatic choice between them, and what the cut along
// all the critical contours needs in memory, checked before it is made.

#ifndef CGAL_REEB_GRAPH_INTERNAL_CONTOURING_COST_H
#define CGAL_REEB_GRAPH_INTERNAL_CONTOURING_COST_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/trace_critical_contours.h>

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL {
namespace Reeb_graph_internal {

// The cost model of the automatic choice, fitted to the benchmark's table of both paths (22
// meshes, smooth and noisy height functions, 10k to 2.6M vertices):
// - the all-saddle path costs about a n + b L (L: the crossings of all the critical contours);
// - the loop-saddle path costs about c n + b L', where L' is the length of the contours it
//   traces, and c - a is what the sort and the sweeps add per vertex;
// so it is the cheaper one when b (L - L') > (c - a) n. Fitted: (c - a) / b = 0.05 crossing
// per vertex. The loops of the graph need two traced saddles each, at most as many as the mesh
// has independent cycles (2 - chi for one closed surface, 2g: a torus traces both its saddles,
// the soccer ball of genus 31 all its 62), hence L' ~ L min(1, (2 - chi) / s).
constexpr double loop_path_crossings_per_vertex = 0.05;
// The saddles whose contours are traced to estimate the length of all of them.
constexpr std::size_t sampled_saddles = 32;

// Saddles with their traced contours.
template <class Mesh>
using Sampled_contours = std::vector<std::pair<std::size_t, std::vector<Critical_contour<Mesh> > > >;

// Whether the loop-saddle path is expected to be faster than the all-saddle one on this function:
// the total length of the critical contours is estimated from an even sample of the saddles
// (in vertex order, which is unrelated to their values), each traced as the all-saddle path would.
// The sampling stops once the crossings met so far decide it whatever the rest would add: on a
// noisy function one contour around the shape does, and it is the expensive case. The sampled
// saddles and their contours are appended to `sampled` (in increasing saddle order), for the
// path taken not to trace them again.
template <class Mesh, class Order>
bool loop_saddles_are_cheaper(const Mesh& m, const Order& order, const std::vector<std::size_t>& saddles,
                              Sampled_contours<Mesh>& sampled)
{
  if(saddles.empty()) return false;
  const std::size_t step = (saddles.size() + sampled_saddles - 1) / sampled_saddles;
  const std::size_t samples = (saddles.size() + step - 1) / step;
  const double euler = double(num_vertices(m)) - double(num_edges(m)) + double(num_faces(m));
  const double traced_share = (std::min)(1.0, (std::max)(0.0, 2.0 - euler) / double(saddles.size()));
  if(traced_share >= 1.0) return false;   // it would trace every saddle too
  // The estimated length that the loop-saddle path saves, from the crossings of the sample.
  auto saved_length = [&](std::size_t crossings) {
    return double(crossings) / double(samples) * double(saddles.size()) * (1.0 - traced_share);
  };
  const double threshold = loop_path_crossings_per_vertex * double(num_vertices(m));
  std::size_t crossings = 0;
  for(std::size_t i = 0; i < saddles.size() && !(saved_length(crossings) > threshold); i += step) {
    sampled.emplace_back(saddles[i], std::vector<Critical_contour<Mesh> >());
    trace_saddle_contours(typename boost::graph_traits<Mesh>::vertex_descriptor(typename Mesh::size_type(saddles[i])),
                          m, order, sampled.back().second);
    for(const auto& c : sampled.back().second) crossings += c.crossed.size();
  }
  return saved_length(crossings) > threshold;
}

// The memory this process can still get: MemAvailable of /proc/meminfo on Linux, else the free
// physical pages; no limit when neither is known.
inline std::size_t available_memory()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  while(meminfo >> key >> kb) {
    if(key == "MemAvailable:") return kb * 1024;
    meminfo.ignore((std::numeric_limits<std::streamsize>::max)(), '\n');
  }
#if defined(_SC_AVPHYS_PAGES) && defined(_SC_PAGESIZE)
  const long pages = sysconf(_SC_AVPHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  if(pages > 0 && size > 0) return std::size_t(pages) * std::size_t(size);
#endif
  return (std::numeric_limits<std::size_t>::max)();
}

// The cut of the part around the contours takes about this many bytes per crossing (its
// vertices, edges, faces, their properties and the crossings): measured 216 on the noisy torus of
// 100k vertices (5.6M crossings, 1.25 GB at the peak of the all-saddle path).
constexpr double cut_bytes_per_crossing = 250;

// Throws, before a cut along all the critical contours is made, when `crossings` of them would
// take more than `limit` bytes.
inline void check_cut_fits_in_memory(std::size_t crossings, std::size_t contours, std::size_t limit)
{
  const double need = cut_bytes_per_crossing * double(crossings);
  if(need <= double(limit)) return;
  std::ostringstream os;
  os.precision(3);
  os << "the cut along all " << contours << " critical contours would insert " << crossings
     << " crossings and need about " << need / 1e9 << " GB, more than the " << double(limit) / 1e9
     << " GB of memory available: compute the graph by loop saddles without the segmentation "
        "(the tool: without --out), or remove the small extrema first (simplify_scalar_function, "
        "the tool's --prune)";
  throw Reeb_graph_error(os.str());
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
