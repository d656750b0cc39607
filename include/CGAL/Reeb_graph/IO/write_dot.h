// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Reeb graph as Graphviz DOT, and the orthographic views the pictures of the package use.

#ifndef CGAL_REEB_GRAPH_IO_WRITE_DOT_H
#define CGAL_REEB_GRAPH_IO_WRITE_DOT_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/IO/write_segmentation_ply.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <ostream>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
An orthographic view: the viewer looks along `direction` with `up` pointing up in the
picture (only its part orthogonal to `direction` counts). Picture coordinates are
`x = p·right()` (to the right), `y = p·up` (upward) and `depth = p·direction` (away from the
viewer).
*/
struct Reeb_graph_view
{
  /// a vector of 3 coordinates
  typedef std::array<double, 3> Vector;
  /// the viewing direction (any length but 0)
  Vector direction{{0., 0., -1.}};
  /// the up direction of the picture (not parallel to `direction`)
  Vector up{{0., 1., 0.}};

  /// \cond SKIP_IN_MANUAL
  static double dot(const Vector& a, const Vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static Vector cross(const Vector& a, const Vector& b)
  { return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}}; }
  static Vector normalized(const Vector& a)
  {
    const double l = std::sqrt(dot(a, a));
    return l > 0 ? Vector{{a[0] / l, a[1] / l, a[2] / l}} : a;
  }
  /// \endcond
  /// the unit viewing direction
  Vector unit_direction() const { return normalized(direction); }
  /// the unit up vector, made orthogonal to the direction
  Vector unit_up() const
  {
    const Vector d = unit_direction();
    const double k = dot(up, d);
    return normalized(Vector{{up[0] - k * d[0], up[1] - k * d[1], up[2] - k * d[2]}});
  }
  /// the unit vector pointing to the right in the picture: `direction × up`
  Vector right() const { return cross(unit_direction(), unit_up()); }
  /// the view from the right: turned by 90 degrees about `up`
  Reeb_graph_view side() const
  {
    const Vector r = right();
    return {{{-r[0], -r[1], -r[2]}}, unit_up()};
  }
  /// `(x, y, depth)` of a point given by its coordinates
  Vector project(double x, double y, double z) const
  {
    const Vector p{{x, y, z}};
    return {{dot(p, right()), dot(p, unit_up()), dot(p, unit_direction())}};
  }
};

namespace Reeb_graph_internal {

// Least-squares direction of the linear function that best fits the node values (minimum
// norm when the nodes are coplanar or collinear); zero when it is not defined.
template <class ReebGraph>
Eigen::Vector3d fitted_gradient(const ReebGraph& rg)
{
  const std::size_t n = num_vertices(rg);
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  if(n < 2) return g;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double vmean = 0;
  for(auto v : make_range(vertices(rg))) {
    const auto& p = rg[v].point;
    mean += Eigen::Vector3d(to_double(p.x()), to_double(p.y()), to_double(p.z()));
    vmean += to_double(rg[v].value);
  }
  mean /= double(n);
  vmean /= double(n);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for(auto v : make_range(vertices(rg))) {
    const auto& p = rg[v].point;
    const Eigen::Vector3d q = Eigen::Vector3d(to_double(p.x()), to_double(p.y()), to_double(p.z())) - mean;
    C += q * q.transpose();
    b += q * (to_double(rg[v].value) - vmean);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  const double top = es.eigenvalues()(2);
  if(!(top > 0)) return g;
  for(int k = 0; k < 3; ++k)
    if(es.eigenvalues()(k) > 1e-9 * top)
      g += es.eigenvectors().col(k) * (es.eigenvectors().col(k).dot(b) / es.eigenvalues()(k));
  return g;
}

// The view along the axis of least spread of `points`, with up the fitted gradient of the
// node values projected into the picture (the function then grows upward), or the axis of
// largest spread when that projection is too short. `mean_normal` (area-weighted) chooses the
// side to look from, so that open surfaces are seen from their outer side.
template <class ReebGraph>
Reeb_graph_view automatic_view(const std::vector<Eigen::Vector3d>& points, const ReebGraph& rg,
                               const Eigen::Vector3d& mean_normal, double normal_weight)
{
  Reeb_graph_view view;
  if(points.empty()) return view;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(const auto& p : points) C += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  Eigen::Vector3d d = es.eigenvectors().col(0), big = es.eigenvectors().col(2);
  auto largest_positive = [](Eigen::Vector3d v) {
    int k = 0;
    for(int i = 1; i < 3; ++i) if(std::abs(v(i)) > std::abs(v(k)) + 1e-12) k = i;
    return v(k) < 0 ? Eigen::Vector3d(-v) : v;
  };
  if(normal_weight > 0 && std::abs(mean_normal.dot(d)) > 0.05 * normal_weight)
    d = mean_normal.dot(d) > 0 ? Eigen::Vector3d(-d) : d; // look against the mean normal
  else
    d = -largest_positive(d);
  const Eigen::Vector3d g = fitted_gradient(rg);
  Eigen::Vector3d up = g - g.dot(d) * d;
  if(!(g.norm() > 0) || up.norm() < 0.25 * g.norm()) up = largest_positive(big - big.dot(d) * d);
  up.normalize();
  view.direction = {{d(0), d(1), d(2)}};
  view.up = {{up(0), up(1), up(2)}};
  return view;
}

inline void write_dot_number(std::ostream& os, double x)
{
  const auto precision = os.precision(std::numeric_limits<double>::max_digits10);
  os << x;
  os.precision(precision);
}

} // namespace Reeb_graph_internal

/*!
\ingroup PkgReebGraphRef
The automatic front view of the pictures of the Reeb graph `rg` of a function on the triangle
mesh `tm` (a model of `FaceListGraph` with an internal vertex point map): the viewer looks
along the axis of least spread of the vertices (principal component analysis), from the side
the surface faces on average, and the function grows upward as much as it can (the gradient of
the linear function that best fits the node values, projected into the picture). Its `side()`
is the automatic side view.
*/
template <class TriangleMesh, class ReebGraph>
Reeb_graph_view automatic_reeb_graph_view(const TriangleMesh& tm, const ReebGraph& rg)
{
  auto vpm = get(vertex_point, tm);
  std::vector<Eigen::Vector3d> points;
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    points.emplace_back(to_double(p.x()), to_double(p.y()), to_double(p.z()));
  }
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double area = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    auto pt = [&](auto v) { const auto& p = get(vpm, v); return Eigen::Vector3d(to_double(p.x()), to_double(p.y()), to_double(p.z())); };
    const Eigen::Vector3d a = pt(source(h, tm)), b = pt(target(h, tm)), c = pt(target(next(h, tm), tm));
    const Eigen::Vector3d n = 0.5 * (b - a).cross(c - a);
    normal += n;
    area += n.norm();
  }
  return Reeb_graph_internal::automatic_view(points, rg, normal, area);
}

/// \ingroup PkgReebGraphRef
/// The automatic view from the nodes of `rg` alone, when no mesh is at hand.
template <class ReebGraph>
Reeb_graph_view automatic_reeb_graph_view(const ReebGraph& rg)
{
  std::vector<Eigen::Vector3d> points;
  for(auto v : make_range(vertices(rg))) {
    const auto& p = rg[v].point;
    points.emplace_back(to_double(p.x()), to_double(p.y()), to_double(p.z()));
  }
  return Reeb_graph_internal::automatic_view(points, rg, Eigen::Vector3d::Zero(), 0.);
}

/// \ingroup PkgReebGraphRef
/// Options of `write_reeb_graph_dot()`.
struct Reeb_graph_dot_options
{
  /// the projection of the node positions; by default `automatic_reeb_graph_view(rg)`
  std::optional<Reeb_graph_view> view;
  /// when not empty, the `vertex` attribute of a node is `file_id[vertex_index]`, as in the JSON
  std::vector<std::size_t> file_id;
  /// the size in inches of the larger side of the drawing
  double size = 7.;
};

/*!
\ingroup PkgReebGraphRef
writes `rg` in the Graphviz DOT language: a `digraph` (arcs point upward in function value)
with one statement `nI [...]` per node `I` and one statement `nI -> nJ [...]` per arc, in the
order of `vertices(rg)` and `edges(rg)`.

Nodes carry `type` (`minimum`, `saddle`, `maximum`), `value`, `vertex`, `multiplicity`,
`on_border` and `point` (the 3D position), are filled with the colour of their type (see
`reeb_graph_node_color()`) and are pinned at `pos`, the 3D point projected by the view
(`pos` is in inches, `y` upward). Arcs carry their `patch` id and are drawn in the colour of
the patch (see `reeb_graph_patch_color()`). The graph asks for the `neato` layout engine,
which keeps pinned positions: `dot -Tsvg graph.dot` and `neato -Tsvg graph.dot` both draw the
graph as it is placed.
*/
template <class ReebGraph>
void write_reeb_graph_dot(std::ostream& os, const ReebGraph& rg, const Reeb_graph_dot_options& options = {})
{
  using Reeb_graph_internal::write_dot_number;
  const Reeb_graph_view view = options.view ? *options.view : automatic_reeb_graph_view(rg);
  std::vector<std::array<double, 3> > pos;
  double lo[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  double hi[2] = {-lo[0], -lo[1]};
  for(auto v : make_range(vertices(rg))) {
    const auto& p = rg[v].point;
    pos.push_back(view.project(to_double(p.x()), to_double(p.y()), to_double(p.z())));
    for(int k = 0; k < 2; ++k) { lo[k] = (std::min)(lo[k], pos.back()[k]); hi[k] = (std::max)(hi[k], pos.back()[k]); }
  }
  const double extent = pos.empty() ? 0. : (std::max)(hi[0] - lo[0], hi[1] - lo[1]);
  const double scale = extent > 0 ? options.size / extent : 1.;

  os << "// Reeb graph: " << num_vertices(rg) << " nodes, " << num_edges(rg) << " arcs, " << number_of_loops(rg)
     << " loops.\n// Node positions are the 3D points projected (in inches); draw with: dot -Tsvg FILE\n"
     << "digraph reeb_graph {\n"
     << "  graph [layout=neato, splines=true, overlap=true, outputorder=edgesfirst];\n"
     << "  node [shape=circle, style=filled, fixedsize=true, width=0.3, fontsize=9, fontname=\"Helvetica\"];\n"
     << "  edge [penwidth=2, arrowsize=0.6];\n";
  std::size_t i = 0;
  for(auto v : make_range(vertices(rg))) {
    const auto& n = rg[v];
    const auto& p = pos[i++];
    os << "  n" << std::size_t(v) << " [type=\"" << to_string(n.type) << "\", value=";
    write_dot_number(os, to_double(n.value));
    os << ", vertex=" << (options.file_id.empty() ? n.vertex_index : options.file_id[n.vertex_index])
       << ", multiplicity=" << n.multiplicity << ", on_border=" << (n.on_border ? "true" : "false") << ", point=\"";
    write_dot_number(os, to_double(n.point.x()));
    os << ",";
    write_dot_number(os, to_double(n.point.y()));
    os << ",";
    write_dot_number(os, to_double(n.point.z()));
    const Reeb_graph_color c = reeb_graph_node_color(n.type);
    const auto precision = os.precision(6);
    os << "\", pos=\"" << (p[0] - lo[0]) * scale << "," << (p[1] - lo[1]) * scale << "!\", label=\"" << std::size_t(v)
       << "\", fillcolor=\"" << c.hex() << "\", fontcolor=\"white\", tooltip=\"" << to_string(n.type) << " "
       << to_double(n.value) << "\"];\n";
    os.precision(precision);
  }
  for(auto e : make_range(edges(rg)))
    os << "  n" << std::size_t(source(e, rg)) << " -> n" << std::size_t(target(e, rg)) << " [patch=" << rg[e].patch
       << ", color=\"" << reeb_graph_patch_color(rg[e].patch).hex() << "\"];\n";
  os << "}\n";
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_IO_WRITE_DOT_H
