// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tracking the Reeb graphs of a time-varying function: which node of one frame is which
// node of the next, which arcs overlap, and where critical points are born or die.

#ifndef CGAL_REEB_GRAPH_REEB_GRAPH_TRACKING_H
#define CGAL_REEB_GRAPH_REEB_GRAPH_TRACKING_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/number_utils.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <tuple>
#include <vector>

namespace CGAL {

/// \ingroup PkgReebGraphRef
/// A node of the tracking graph: node `node` of the Reeb graph of frame `frame`.
struct Reeb_graph_track_node
{
  /// @{
  /// the frame, the node of its Reeb graph and the input vertex index of the critical point
  std::size_t frame = 0, node = 0, vertex_index = 0;
  /// @}
  /// the type of the critical point
  Critical_point_type type = Critical_point_type::regular;
  /// the function value at the critical point
  double value = 0;
  /// @{
  /// the position of the critical point
  double x = 0, y = 0, z = 0;
  /// @}
};

/// \ingroup PkgReebGraphRef
/// An arc of the tracking graph joins a node of one frame to the node it becomes in the next.
struct Reeb_graph_track_arc
{
  /// the distance between the positions of the two nodes
  double distance = 0;
};

/// \ingroup PkgReebGraphRef
/// The tracking graph over all frames (arcs point from frame t to frame t+1).
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, Reeb_graph_track_node,
                              Reeb_graph_track_arc> Reeb_graph_tracking_graph;

/// \ingroup PkgReebGraphRef
/// Arcs of consecutive frames that share input vertices: arc `arc` of frame `frame` and arc
/// `next_arc` of frame `frame + 1` share `shared_vertices` vertices.
struct Reeb_graph_arc_overlap
{
  /// @{
  /// the frame, the arc (its `patch` id) in that frame, the arc of the next frame and the
  /// number of input vertices they share
  std::size_t frame, arc, next_arc, shared_vertices;
  /// @}
};

/*!
\ingroup PkgReebGraphRef
Builds the correspondence between the Reeb graphs of consecutive frames. A node of frame t
and a node of frame t+1 correspond when they have the same type and lie within
`max_distance` of each other; pairs are taken greedily, closest first (ties by node ids), so
that each node has at most one partner. A node of frame t+1 with no partner is a birth, a
node of frame t with none a death. Arcs correspond by the input vertices they share, read from
the `vertex_arc_map` of each frame (`no_reeb_arc` for nodes).
*/
class Reeb_graph_tracker
{
public:
  /// creates a tracker that pairs nodes of consecutive frames at distance at most `max_distance`
  explicit Reeb_graph_tracker(double max_distance) : max_distance_(max_distance) {}

  /// adds the next frame: its graph and, by input vertex index, the patch id of each vertex.
  template <class ReebGraph>
  void add_frame(const ReebGraph& rg, const std::vector<std::size_t>& arc_of_vertex)
  {
    const std::size_t frame = frames_++;
    std::vector<std::size_t> added;
    for(auto v : make_range(vertices(rg))) {
      const auto& n = rg[v];
      Reeb_graph_track_node t;
      t.frame = frame; t.node = std::size_t(v); t.vertex_index = n.vertex_index; t.type = n.type;
      t.value = to_double(n.value);
      t.x = to_double(n.point.x()); t.y = to_double(n.point.y()); t.z = to_double(n.point.z());
      const auto d = add_vertex(graph_);
      graph_[d] = t;
      added.push_back(d);
    }
    if(frame > 0) {
      match_nodes(last_frame_nodes_, added);
      match_arcs(frame - 1, last_arc_of_vertex_, arc_of_vertex);
    }
    last_frame_nodes_ = std::move(added);
    last_arc_of_vertex_ = arc_of_vertex;
  }

  /// The tracking graph built so far.
  const Reeb_graph_tracking_graph& graph() const { return graph_; }
  /// The arc overlaps between consecutive frames.
  const std::vector<Reeb_graph_arc_overlap>& arc_overlaps() const { return overlaps_; }
  /// Number of frames added.
  std::size_t number_of_frames() const { return frames_; }
  /// Tracking nodes (of frames after the first) with no predecessor: critical points born.
  std::size_t number_of_births() const { return count_if_degree(true); }
  /// Tracking nodes (of frames before the last) with no successor: critical points that die.
  std::size_t number_of_deaths() const { return count_if_degree(false); }

private:
  void match_nodes(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
  {
    std::vector<std::tuple<double, std::size_t, std::size_t> > candidates;
    for(std::size_t i : a)
      for(std::size_t j : b) {
        const Reeb_graph_track_node &p = graph_[i], &q = graph_[j];
        if(p.type != q.type) continue;
        const double d = std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) + (p.z - q.z) * (p.z - q.z));
        if(d <= max_distance_) candidates.emplace_back(d, i, j);
      }
    std::sort(candidates.begin(), candidates.end());
    std::vector<bool> taken(num_vertices(graph_), false);
    for(const auto& [d, i, j] : candidates) {
      if(taken[i] || taken[j]) continue;
      taken[i] = taken[j] = true;
      graph_[add_edge(i, j, graph_).first].distance = d;
    }
  }

  void match_arcs(std::size_t frame, const std::vector<std::size_t>& before, const std::vector<std::size_t>& after)
  {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> shared;
    for(std::size_t v = 0; v < (std::min)(before.size(), after.size()); ++v)
      if(before[v] != no_reeb_arc && after[v] != no_reeb_arc) ++shared[{before[v], after[v]}];
    for(const auto& [arcs, count] : shared) overlaps_.push_back({frame, arcs.first, arcs.second, count});
  }

  std::size_t count_if_degree(bool births) const
  {
    std::size_t n = 0;
    for(auto v : make_range(vertices(graph_))) {
      const std::size_t f = graph_[v].frame;
      if(births && f > 0 && in_degree(v, graph_) == 0) ++n;
      if(!births && f + 1 < frames_ && out_degree(v, graph_) == 0) ++n;
    }
    return n;
  }

  double max_distance_;
  std::size_t frames_ = 0;
  Reeb_graph_tracking_graph graph_;
  std::vector<std::size_t> last_frame_nodes_, last_arc_of_vertex_;
  std::vector<Reeb_graph_arc_overlap> overlaps_;
};

} // namespace CGAL

#endif
