// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// compute(): the Reeb graph of f on the NumPy mesh (V, F), optionally simplified by persistence,
// with its segmentation when asked; returned as a dict of NumPy arrays that the Python
// package turns into its ReebGraph and Segmentation objects.

#include "bindings.h"
#include "mesh_arrays.h"

#include <CGAL/Reeb_graph.h>
#include <CGAL/Reeb_graph/Reeb_graph_persistence.h>

#include <boost/property_map/property_map.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace reeb_graph_python {
namespace {

typedef CGAL::Reeb_graph<Mesh> Graph;
typedef CGAL::Reeb_graph_builder<Mesh, CGAL::Default, CGAL::Parallel_if_available_tag> Builder;
typedef CGAL::Reeb_graph_segmentation<Point> Segmentation;

CGAL::Reeb_graph_contouring contouring_named(const std::string& name)
{
  if(name == "automatic") return CGAL::Reeb_graph_contouring::automatic;
  if(name == "all_saddles") return CGAL::Reeb_graph_contouring::all_saddles;
  if(name == "loop_saddles") return CGAL::Reeb_graph_contouring::loop_saddles;
  throw CGAL::Reeb_graph_error("contouring must be 'automatic', 'all_saddles' or 'loop_saddles', not '" + name + "'");
}

const char* name_of(CGAL::Reeb_graph_contouring c)
{
  switch(c) {
    case CGAL::Reeb_graph_contouring::all_saddles: return "all_saddles";
    case CGAL::Reeb_graph_contouring::loop_saddles: return "loop_saddles";
    default: return "automatic";
  }
}

std::int64_t as_index(std::size_t i) { return i == CGAL::no_reeb_arc ? -1 : std::int64_t(i); }

// What the computation gives, in plain C++ containers (filled without the GIL).
struct Result
{
  Graph graph;
  std::vector<std::int64_t> vertex_arc;
  std::optional<Segmentation> segmentation;
  CGAL::Reeb_graph_contouring contouring_used = CGAL::Reeb_graph_contouring::automatic;
  std::size_t traced_saddles = 0, traced_contours = 0;
  std::size_t removed_features = 0;
  double simplification_threshold = 0;
  CGAL::Reeb_graph_step_times times;
  double mesh_seconds = 0, vertex_arc_seconds = 0;   // around the builder's steps
};

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// After simplify_reeb_graph(): the vertices of the arcs map through new_patch_of_old; the
// vertex of a removed node lies in the arc its node was merged into, the new arc of any of
// its previous arcs (a removed extremum had one, a contracted saddle's two became one).
void update_vertex_arcs(const Graph& before, const Graph& after, const std::vector<std::size_t>& new_patch_of_old,
                        std::vector<std::int64_t>& vertex_arc)
{
  for(std::int64_t& a : vertex_arc)
    if(a >= 0) a = as_index(new_patch_of_old[std::size_t(a)]);
  std::vector<bool> kept(vertex_arc.size(), false);
  for(auto v : CGAL::make_range(vertices(after))) kept[after[v].vertex_index] = true;
  for(auto e : CGAL::make_range(edges(before)))
    for(auto node : {source(e, before), target(e, before)}) {
      const std::size_t i = before[node].vertex_index;
      if(!kept[i]) vertex_arc[i] = as_index(new_patch_of_old[before[e].patch]);
    }
}

void simplify(Result& r, double persistence, bool percent)
{
  r.simplification_threshold = percent ? persistence / 100 * CGAL::value_range(r.graph) : persistence;
  const Graph before = r.graph;
  std::vector<std::size_t> new_patch_of_old;
  r.removed_features = r.segmentation
      ? CGAL::simplify_reeb_graph(r.graph, r.simplification_threshold, &*r.segmentation, &new_patch_of_old)
      : CGAL::simplify_reeb_graph(r.graph, r.simplification_threshold, nullptr, &new_patch_of_old);
  update_vertex_arcs(before, r.graph, new_patch_of_old, r.vertex_arc);
}

Result compute_graph(const Mesh& mesh, const std::vector<double>& f, CGAL::Reeb_graph_contouring contouring,
                     double persistence, bool percent, bool with_segmentation)
{
  Result r;
  Builder builder(mesh);
  // as compute_reeb_graph(): the segmentation traces every saddle anyway, the graph then comes
  // from the same contours
  builder.set_contouring(with_segmentation && contouring == CGAL::Reeb_graph_contouring::automatic
                         ? CGAL::Reeb_graph_contouring::all_saddles : contouring);
  builder(boost::make_iterator_property_map(f.begin(), get(boost::vertex_index, mesh)), r.graph);
  r.times = builder.step_times();
  r.contouring_used = builder.contouring_used();
  r.traced_saddles = builder.number_of_traced_saddles();
  r.traced_contours = builder.number_of_critical_contours();
  const auto start = std::chrono::steady_clock::now();
  r.vertex_arc.resize(mesh.number_of_vertices());
  for(std::size_t i = 0; i < r.vertex_arc.size(); ++i) r.vertex_arc[i] = as_index(builder.arc_of_vertex(i));
  r.vertex_arc_seconds = seconds_since(start);
  if(with_segmentation) {
    r.segmentation.emplace();
    r.segmentation->assign(builder, num_edges(r.graph));
  }
  if(persistence >= 0) simplify(r, persistence, percent);
  return r;
}

py::dict nodes_to_numpy(const Graph& g)
{
  const py::ssize_t n = py::ssize_t(num_vertices(g));
  py::array_t<std::int64_t> vertex(n);
  py::array_t<std::int8_t> type(n);
  py::array_t<double> value(n);
  py::array_t<std::int32_t> multiplicity(n);
  py::array_t<bool> on_border(n);
  std::vector<Point> points;
  for(auto v : CGAL::make_range(vertices(g))) {
    const auto& node = g[v];
    vertex.mutable_data()[v] = std::int64_t(node.vertex_index);
    type.mutable_data()[v] = std::int8_t(node.type);
    value.mutable_data()[v] = node.value;
    multiplicity.mutable_data()[v] = node.multiplicity;
    on_border.mutable_data()[v] = node.on_border;
    points.push_back(node.point);
  }
  py::dict d;
  d["vertex"] = vertex;
  d["type"] = type;
  d["value"] = value;
  d["multiplicity"] = multiplicity;
  d["on_border"] = on_border;
  d["point"] = points_to_numpy(points);
  return d;
}

// Arc i is the arc whose patch is i, so that vertex_arc and face_arc index the arcs.
py::dict arcs_to_numpy(const Graph& g)
{
  const py::ssize_t m = py::ssize_t(num_edges(g));
  py::array_t<std::int64_t> source(m), target(m);
  py::list embedding;
  std::vector<std::vector<Point> > polylines(num_edges(g));
  for(auto e : CGAL::make_range(edges(g))) {
    const std::size_t i = g[e].patch;
    source.mutable_data()[i] = std::int64_t(boost::source(e, g));
    target.mutable_data()[i] = std::int64_t(boost::target(e, g));
    polylines[i] = g[e].embedding;
  }
  for(const auto& p : polylines) embedding.append(points_to_numpy(p));
  py::dict d;
  d["source"] = source;
  d["target"] = target;
  d["embedding"] = embedding;
  return d;
}

py::dict segmentation_to_numpy(const Segmentation& s)
{
  py::dict d;
  const py::tuple VF = mesh_to_numpy(s.mesh);
  d["vertices"] = VF[0];
  d["faces"] = VF[1];
  std::vector<std::int64_t> face_arc(s.face_patch.begin(), s.face_patch.end());
  d["face_arc"] = indices_to_numpy(face_arc);
  py::list patch_type, patch_genus, patch_area;
  for(const auto& p : s.patches) {
    patch_type.append(CGAL::to_string(p.type));
    patch_genus.append(p.genus);
    patch_area.append(p.area);
  }
  d["patch_type"] = patch_type;
  d["patch_genus"] = patch_genus;
  d["patch_area"] = patch_area;
  py::list loops;
  for(const auto& l : s.loops) {
    py::dict loop;
    loop["saddle"] = l.saddle;
    loop["closed"] = l.closed;
    loop["polyline"] = points_to_numpy(l.polyline);
    loop["arc_below"] = l.patch_below;
    loop["arc_above"] = l.patch_above;
    loops.append(loop);
  }
  d["critical_loops"] = loops;
  return d;
}

// The builder's steps ("total" is their sum, the time of the C++ computation of the graph),
// and the steps of this module around it.
py::dict times_to_dict(const Result& r, double input_seconds)
{
  const CGAL::Reeb_graph_step_times& t = r.times;
  py::dict d;
  d["input"] = input_seconds;
  d["build_mesh"] = r.mesh_seconds;
  d["vertex_arc"] = r.vertex_arc_seconds;
  d["order"] = t.order;
  d["classify"] = t.classify;
  d["trace"] = t.trace;
  d["cut"] = t.cut;
  d["patches"] = t.patches;
  d["assemble"] = t.assemble;
  d["total"] = t.total();
  return d;
}

} // namespace

py::dict compute(const py::handle& V, const py::handle& F, const py::handle& f, double persistence,
                 bool persistence_percent, const std::string& contouring_name, bool with_segmentation)
{
  const auto start = std::chrono::steady_clock::now();
  const Mesh_arrays arrays = mesh_arrays_from_numpy(V, F);
  const std::vector<double> values = values_from_numpy(f, arrays.number_of_vertices(), "f");
  const double input_seconds = seconds_since(start);
  const CGAL::Reeb_graph_contouring contouring = contouring_named(contouring_name);
  if(std::isnan(persistence) || std::isinf(persistence))
    throw CGAL::Reeb_graph_error("persistence must be a finite number, not " + std::to_string(persistence));
  std::optional<Result> r;
  {
    py::gil_scoped_release release;
    const auto mesh_start = std::chrono::steady_clock::now();
    const Mesh mesh = build_mesh(arrays);
    const double mesh_seconds = seconds_since(mesh_start);
    r.emplace(compute_graph(mesh, values, contouring, persistence, persistence_percent, with_segmentation));
    r->mesh_seconds = mesh_seconds;
  }
  py::dict d;
  d["nodes"] = nodes_to_numpy(r->graph);
  d["arcs"] = arcs_to_numpy(r->graph);
  d["vertex_arc"] = indices_to_numpy(r->vertex_arc);
  d["loops"] = CGAL::number_of_loops(r->graph);
  d["contouring"] = contouring_name;
  d["contouring_used"] = name_of(r->contouring_used);
  d["traced_saddles"] = r->traced_saddles;
  d["traced_contours"] = r->traced_contours;
  d["removed_features"] = r->removed_features;
  d["simplification_threshold"] = r->simplification_threshold;
  d["seconds"] = times_to_dict(*r, input_seconds);
  if(r->segmentation) d["segmentation"] = segmentation_to_numpy(*r->segmentation);
  return d;
}

} // namespace reeb_graph_python
