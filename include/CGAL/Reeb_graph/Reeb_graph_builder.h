// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The builder runs the data flow of the package on one mesh for any number of functions.

#ifndef CGAL_REEB_GRAPH_REEB_GRAPH_BUILDER_H
#define CGAL_REEB_GRAPH_REEB_GRAPH_BUILDER_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/Reeb_graph/internal/copy_surface_mesh.h>
#include <CGAL/Reeb_graph/internal/vertex_order.h>
#include <CGAL/Reeb_graph/internal/classify_critical_points.h>
#include <CGAL/Reeb_graph/internal/trace_critical_contours.h>
#include <CGAL/Reeb_graph/internal/cut_along_contours.h>
#include <CGAL/Reeb_graph/internal/label_patches.h>
#include <CGAL/Reeb_graph/internal/assemble_reeb_graph.h>
#include <CGAL/Reeb_graph/internal/sort_in_vertex_order.h>
#include <CGAL/Reeb_graph/internal/vertex_adjacency.h>
#include <CGAL/Reeb_graph/internal/join_split_sweeps.h>
#include <CGAL/Reeb_graph/internal/loop_saddles.h>
#include <CGAL/Reeb_graph/internal/contour_tree.h>
#include <CGAL/Reeb_graph/internal/glue_pieces.h>
#include <CGAL/Reeb_graph/internal/contouring_cost.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Surface_mesh.h>

#include <boost/iterator/transform_iterator.hpp>

#include <algorithm>
#include <iterator>
#include <chrono>
#include <random>
#include <cstddef>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {
template <class T> struct Is_surface_mesh : std::false_type {};
template <class P> struct Is_surface_mesh<Surface_mesh<P> > : std::true_type {};
} // namespace Reeb_graph_internal

/// \ingroup PkgReebGraphRef
/// Wall-clock seconds spent in each step of the last computation.
struct Reeb_graph_step_times
{
  /// \name Steps
  /// @{

  /// seconds of one step of the data flow (see the user manual): order the vertices, classify
  /// them, trace the critical contours, cut the mesh along them, label the patches, assemble the graph
  double order = 0, classify = 0, trace = 0, cut = 0, patches = 0, assemble = 0;
  /// seconds of the steps of the loop-saddle path only: sort the vertices, sweep them (join and
  /// split trees, twice when loop saddles are cut), merge the trees into contour trees
  double sort = 0, sweeps = 0, contour_tree = 0;
  /// @}
  /// the sum of the steps
  double total() const { return order + classify + trace + cut + patches + assemble + sort + sweeps + contour_tree; }
};

/*!
\ingroup PkgReebGraphRef

Computes Reeb graphs of scalar functions on one triangle mesh. The work that depends on the
mesh only is done once, in the constructor: validation of the indices, and a private copy of
the mesh (with a check of its faces) unless it is a `Surface_mesh<Point_3>` read through its own
points and indices, which is then read in place. Each call classifies the vertices (the walk
around each vertex also finds the non-manifold ones and the faces that are not triangles),
then takes one of two paths (`set_contouring()`): it traces the critical contours, copies the
faces around the contours and the critical points (into buffers kept from one call to the
next), cuts them along the contours, labels the patches and assembles the graph; or it sorts
the vertices, settles most saddles by join and split sweeps, traces and cuts only the loop
saddles and glues the contour trees of the pieces (see the user manual). The cut of the whole
mesh is made only when asked for (`cut_mesh()`). This is the tool for time-varying
functions; `compute_reeb_graph()` is one call of it.

\tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
\tparam Traits a model of `ReebGraphTraits`; by default `Reeb_graph_traits` over the kernel
        of the mesh's points
\tparam ConcurrencyTag `Sequential_tag`, or `Parallel_tag` / `Parallel_if_available_tag` to
        classify the vertices and trace the contours with TBB (the result is the same)
*/
template <class TriangleMesh, class Traits_ = Default, class ConcurrencyTag = Sequential_tag>
class Reeb_graph_builder
{
public:
  /// the traits class: `Traits_`, or `Default_reeb_graph_traits<TriangleMesh>::%type` for `Default`
  typedef typename Default::Get<Traits_, typename Default_reeb_graph_traits<TriangleMesh>::type>::type Traits;
  /// the point type of the traits class
  typedef typename Traits::Point_3 Point_3;
  /// The mesh cut along the critical loops: a `Surface_mesh` whose first vertices and faces
  /// are those of the input, in the order of the input's vertex and face indices.
  typedef Surface_mesh<Point_3> Cut_mesh;
  /// the vertex type of the input mesh
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor input_vertex_descriptor;

  /*!
    prepares the computation on `tm`, which must outlive the builder and stay unchanged.
    \cgalNamedParamsBegin
      \cgalParamNBegin{vertex_point_map} \cgalParamDescription{the points of the vertices of `tm`}
        \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`} \cgalParamNEnd
      \cgalParamNBegin{vertex_index_map} \cgalParamDescription{a map from the vertices of `tm` to
        `[0, num_vertices(tm))`; node and vertex ids of the results refer to it}
        \cgalParamDefault{an automatically indexed internal map} \cgalParamNEnd
      \cgalParamNBegin{geom_traits} \cgalParamDescription{an instance of `Traits`} \cgalParamNEnd
    \cgalNamedParamsEnd
    \throws Reeb_graph_error if a face of a mesh that is copied is not a triangle. (The faces of
            a mesh read in place and the non-manifold vertices are checked by the classification,
            on the first computation.)
  */
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Reeb_graph_builder(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
    : traits_(parameters::choose_parameter<Traits>(parameters::get_parameter(np, internal_np::geom_traits)))
  {
    prepare_input(tm, np);
  }

  /*!
    computes the Reeb graph of the function `f` (a `ReadablePropertyMap` from the vertices of
    the mesh to a number type convertible to `Traits::FT`) into `rg`, which is cleared first.
    Its type is `Reeb_graph<TriangleMesh, Traits>` or any `boost::adjacency_list` with the
    same bundles.
    \throws Reeb_graph_error if a face is not a triangle, a vertex is not manifold, or `f` is not
            finite at a vertex (in this order of precedence).
  */
  template <class VertexScalarMap, class ReebGraph>
  void operator()(VertexScalarMap f, ReebGraph& rg)
  {
    typedef typename boost::property_traits<VertexScalarMap>::value_type Value;
    typedef Reeb_graph_internal::Vertex_order<Value, Traits> Order;
    const auto order_ptr = std::make_shared<Order>();
    Order& order = *order_ptr;
    times_ = Reeb_graph_step_times();
    Stopwatch lap;
    try { order.assign(Input_vertices{this}, f); }
    catch(const Reeb_graph_error&) {
      // The mesh's errors come first: any order of the vertices drives its check.
      classify_checking_mesh(Index_order());
      throw;
    }
    lap(times_.order);
    // What the sweep graph of the loop-saddle path reads of the links, unless that path is excluded.
    Reeb_graph_internal::Vertex_links links;
    classify_checking_mesh(order, contouring_ == Reeb_graph_contouring::all_saddles ? nullptr : &links);
    collect_saddles();
    lap(times_.classify);
    make_whole_cut_ = nullptr;
    complete_all_saddles_ = nullptr;
    used_ = contouring_;
    sampled_contours_.clear();   // none of an earlier call
    const bool loop_path_fits = Reeb_graph_internal::fits_node_numbers(classes_.size());
    if(used_ == Reeb_graph_contouring::loop_saddles && !loop_path_fits)
      throw Reeb_graph_internal::too_many_nodes_for_loop_saddles(classes_.size());
    if(used_ == Reeb_graph_contouring::automatic)
      used_ = loop_path_fits && Reeb_graph_internal::loop_saddles_are_cheaper(base(), order, saddles_by_value_, sampled_contours_)
              ? Reeb_graph_contouring::loop_saddles : Reeb_graph_contouring::all_saddles;
    if(used_ == Reeb_graph_contouring::all_saddles) {
      links = Reeb_graph_internal::Vertex_links();   // frees it
      all_saddle_graph(order_ptr, rg, lap);
      return;
    }
    loop_saddle_graph(order, std::move(links), rg, lap);
    complete_all_saddles_ = [order_ptr](Reeb_graph_builder& b) { b.make_all_saddle_cut(order_ptr); };
  }

  /// Sets which saddles the next computations trace (`Reeb_graph_contouring::automatic` by
  /// default: the cheaper path, from the number of saddles and a sample of their contours).
  void set_contouring(Reeb_graph_contouring c) { contouring_ = c; }
  /// Sets how many bytes a cut along all the critical contours may take (by default, the memory
  /// available when the builder was made). The all-saddle path, and the segmentation and
  /// hierarchy after a computation by loop saddles, make such a cut: when the contours, once
  /// traced, predict more, they throw `Reeb_graph_error` instead of exhausting the memory.
  void set_cut_memory_limit(std::size_t bytes) { memory_limit_ = bytes; }
  /// The path the last computation took: `all_saddles` or `loop_saddles`.
  Reeb_graph_contouring contouring_used() const { return used_; }
  /// The number of saddles of the last computation (classified from their links).
  std::size_t number_of_saddles() const { return saddles_by_value_.size(); }
  /// The number of saddles whose contours the last computation traced: all of them on the
  /// all-saddle path, the loop saddles on the other.
  std::size_t number_of_traced_saddles() const { return traced_saddles_; }

  /// Makes the next computations trace the saddles in a pseudo-random order drawn from
  /// `seed` (0: by function value, the default). The result does not depend on that order;
  /// this exists to check that it does not.
  void set_saddle_order_seed(unsigned seed) { saddle_order_seed_ = seed; }

  /// Makes the loop-saddle path of the next computations cut the mesh at every saddle it traces
  /// (true), the way it goes when the pieces of its cut cannot tell the curves of a saddle
  /// apart, instead of at one kind of them where it can (false, the default). The result does
  /// not depend on it; this exists to check that it does not.
  void set_cut_at_every_traced_saddle(bool every) { cut_at_every_traced_saddle_ = every; }

  /// The saddles of the last computation (input vertex indices), in increasing order of
  /// function value.
  const std::vector<std::size_t>& saddles_by_value() const { return saddles_by_value_; }

  /// The input vertex of index `i`.
  input_vertex_descriptor input_vertex(std::size_t i) const
  {
    if constexpr(Reeb_graph_internal::Is_surface_mesh<TriangleMesh>::value) {
      if(input_vertex_.empty()) return input_vertex_descriptor(typename TriangleMesh::size_type(i));
    }
    return input_vertex_[i];
  }
  /// Number of input vertices.
  std::size_t number_of_input_vertices() const { return input_vertices_; }

  /// The mesh of the last computation cut along its critical loops, with the face property
  /// `"f:patch"` (the patch of each face, before the merge of patches through saddles that are
  /// not nodes) and the edge property `"e:contour"`. The graph needs only the cut of a part of
  /// the mesh (around the contours and the critical points): the whole cut is made on the first
  /// call after a computation (or of `arc_of_face()`), which makes that call not thread-safe.
  const Cut_mesh& cut_mesh() const { return whole_cut().mesh; }
  /// The arc (its `patch` id) of every face of `cut_mesh()`.
  std::size_t arc_of_face(typename Cut_mesh::Face_index f) const
  { return assembly().arc_of_patch[patch_map(whole_cut())[f]]; }
  /// The arc (its `patch` id) an input vertex lies in, or `no_reeb_arc` for nodes and
  /// vertices on no face.
  std::size_t arc_of_vertex(std::size_t i) const
  {
    if(used_ == Reeb_graph_contouring::loop_saddles)
      return loop_arc_of_vertex_[i] == Reeb_graph_internal::no_node ? no_reeb_arc : loop_arc_of_vertex_[i];
    return all_saddle_arc_of_vertex(i);
  }
  /// \cond SKIP_IN_MANUAL
  // Intermediate results, for the segmentation and the hierarchy.
  const Reeb_graph_internal::Assembly& assembly() const { complete_all_saddles(); return assembly_; }
  const Reeb_graph_internal::Cut_mesh<Point_3>& cut() const { return whole_cut(); }
  std::size_t number_of_cut_patches() const { return assembly().patch_ends.size(); }
  std::size_t cut_patch_of_face(typename Cut_mesh::Face_index f) const { return patch_map(whole_cut())[f]; }
  /// \endcond

  /// The time of each step of the last computation.
  const Reeb_graph_step_times& step_times() const { return times_; }
  /// Number of critical contours (loops and border arcs) along which the last computation cut
  /// the mesh: all of them on the all-saddle path; on the other, those of the loop saddles it
  /// cut (all of them, or, when they are simple, one per loop of the graph).
  std::size_t number_of_critical_contours() const { return contours_.size(); }
  /// The points of critical contour `i` (a loop through its saddle, or an arc from its saddle
  /// to the border) in order, starting at the saddle; a loop ends with the saddle again.
  std::vector<Point_3> critical_contour_polyline(std::size_t i) const
  {
    const auto& c = contours_[i];
    std::vector<Point_3> poly{base().point(vertex_descriptor(typename Cut_mesh::size_type(c.saddle)))};
    for(auto x : part_.contour_vertices[i]) poly.push_back(part_.mesh.point(x));
    if(c.closed) poly.push_back(poly.front());
    return poly;
  }
  /// The input vertex index of the saddle of critical contour `i`.
  std::size_t critical_contour_saddle(std::size_t i) const { return contours_[i].saddle; }
  /// Whether critical contour `i` is a loop (`false`: an arc ending on the border).
  bool critical_contour_is_loop(std::size_t i) const { return contours_[i].closed; }

  /// The crossings of critical contour `i` with the edges of the input, in order: the lower
  /// and upper vertex (input indices) of each crossed edge, and the parameter `t` of the
  /// crossing point `(1 - t) * lower + t * upper` (paper, section 4.1).
  const std::vector<typename Reeb_graph_internal::Cut_mesh<Point_3>::Edge_crossing>&
  critical_contour_crossings(std::size_t i) const { return part_.contour_crossings[i]; }

  /// Total number of edges crossed by the critical contours of the last computation.
  std::size_t critical_contour_length() const
  {
    std::size_t L = 0;
    for(const auto& c : contours_) L += c.crossed.size();
    return L;
  }

private:
  typedef typename Cut_mesh::Vertex_index vertex_descriptor;
  struct Index_order { bool less(std::size_t a, std::size_t b) const { return a < b; } };

  // The steps read the input itself when it is a Surface_mesh of the traits' points whose
  // points and indices are the internal ones; any other input is copied once, here.
  template <class NamedParameters>
  void prepare_input(const TriangleMesh& tm, const NamedParameters& np)
  {
    auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                            get_const_property_map(vertex_point, tm));
    auto vim = get_initialized_vertex_index_map(tm, np);
    constexpr bool internal_indices = Reeb_graph_internal::Is_surface_mesh<TriangleMesh>::value &&
        parameters::is_default_parameter<NamedParameters, internal_np::vertex_index_t>::value;
    if constexpr(internal_indices) {
      if(!tm.has_garbage()) {
        // Index i is the input's vertex i: no table of the input vertices.
        input_vertex_.clear();
        input_vertices_ = num_vertices(tm);
        if constexpr(std::is_same<TriangleMesh, Cut_mesh>::value &&
                     parameters::is_default_parameter<NamedParameters, internal_np::vertex_point_t>::value)
          input_mesh_ = &tm;
        else
          Reeb_graph_internal::copy_surface_mesh(tm, own_copy_, [&](input_vertex_descriptor v) { return Point_3(get(vpm, v)); });
        return;
      }
    }
    index_input_vertices(tm, vim);
    if(!is_triangle_mesh(tm)) throw_not_triangle_mesh();
    copy_faces(tm, vpm, vim);
  }

  template <class VertexIndexMap>
  void index_input_vertices(const TriangleMesh& tm, VertexIndexMap vim)
  {
    const std::size_t n = num_vertices(tm);
    input_vertices_ = n;
    input_vertex_.assign(n, input_vertex_descriptor());
    std::vector<bool> hit(n, false);
    std::size_t hits = 0;
    for(auto v : vertices(tm)) {
      const std::size_t i = get(vim, v);
      if(i >= n || hit[i])
        throw Reeb_graph_error("the vertex index map is not a bijection onto [0, num_vertices)");
      hit[i] = true;
      ++hits;
      input_vertex_[i] = v;
    }
    if(hits != n)   // e.g. a Surface_mesh with removed vertices counts them in num_vertices()
      throw Reeb_graph_error("the vertex index map is not a bijection onto [0, num_vertices) "
                             "(removed elements? call collect_garbage())");
  }

  // Any other input: face by face, which also finds faces that make an edge non-manifold.
  template <class VertexPointMap, class VertexIndexMap>
  void copy_faces(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim)
  {
    own_copy_.clear();
    own_copy_.reserve(num_vertices(tm), num_edges(tm), num_faces(tm));
    for(input_vertex_descriptor v : input_vertex_) own_copy_.add_vertex(Point_3(get(vpm, v)));
    std::size_t fi = 0;
    for(auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      const vertex_descriptor a(get(vim, source(h, tm))), b(get(vim, target(h, tm))),
                              c(get(vim, target(next(h, tm), tm)));
      if(own_copy_.add_face(a, b, c) == Cut_mesh::null_face()) {
        std::ostringstream os;
        os << "face " << fi << " (" << std::size_t(a) << ", " << std::size_t(b) << ", " << std::size_t(c)
           << ") makes the surface non-manifold";
        throw Reeb_graph_error(os.str());
      }
      ++fi;
    }
  }

  // The uncut mesh the steps read: the input or its private copy.
  const Cut_mesh& base() const { return input_mesh_ ? *input_mesh_ : own_copy_; }

  // The classification's walk around every vertex is also the check that the mesh is manifold
  // and that its faces are triangles.
  template <class Order>
  void classify_checking_mesh(const Order& order, Reeb_graph_internal::Vertex_links* links = nullptr)
  {
    check_mesh(Reeb_graph_internal::classify_vertices<ConcurrencyTag>(base(), order, classes_, links));
  }

  // A vertex whose faces form several fans around it has no single link to classify: the
  // walk around it (made by the classification) misses halfedges, or (open fans linked
  // through the border) meets the border more than once. The walks of manifold vertices
  // cover every halfedge once, so they also meet every face.
  void check_mesh(const Reeb_graph_internal::Vertex_walks& walks) const
  {
    const Cut_mesh& m = base();
    const bool all_walked = walks.halfedges == num_halfedges(m);
    if(walks.non_triangle || (!all_walked && !is_triangle_mesh(m))) throw_not_triangle_mesh();
    if(walks.several_borders)
      for(std::size_t v = 0; v < classes_.size(); ++v)
        if(classes_[v].several_borders) throw_not_manifold(vertex_descriptor(typename Cut_mesh::size_type(v)));
    if(all_walked) return;
    std::vector<std::size_t> incoming(num_vertices(m), 0);
    for(auto h : halfedges(m)) ++incoming[std::size_t(target(h, m))];
    for(auto v : vertices(m)) {
      const auto h = halfedge(v, m);
      const std::size_t walked = h == boost::graph_traits<Cut_mesh>::null_halfedge() ? 0 : halfedges_around_target(h, m).size();
      if(incoming[std::size_t(v)] != walked) throw_not_manifold(v);
    }
  }

  [[noreturn]] static void throw_not_triangle_mesh()
  {
    throw Reeb_graph_error("the mesh has faces that are not triangles");
  }

  [[noreturn]] static void throw_not_manifold(vertex_descriptor v)
  {
    std::ostringstream os;
    os << "vertex " << std::size_t(v) << " is not manifold (its faces form several fans)";
    throw Reeb_graph_error(os.str());
  }

  // Saddles are traced independently, each into its own list; the lists are concatenated in
  // the processing order, so parallel tracing gives the sequential result. The saddles that the
  // automatic choice sampled are not traced again (the same call made their contours).
  template <class Order>
  void trace_contours(const Order& order, const std::vector<std::size_t>& saddles)
  {
    std::vector<std::vector<Reeb_graph_internal::Critical_contour<Cut_mesh> > > traced(saddles.size());
    Reeb_graph_internal::for_each_index<ConcurrencyTag>(saddles.size(), [&](std::size_t i) {
      const auto sample = std::lower_bound(sampled_contours_.begin(), sampled_contours_.end(), saddles[i],
                                           [](const auto& s, std::size_t v) { return s.first < v; });
      if(sample != sampled_contours_.end() && sample->first == saddles[i]) traced[i] = std::move(sample->second);
      else Reeb_graph_internal::trace_saddle_contours(vertex_descriptor(typename Cut_mesh::size_type(saddles[i])),
                                                      base(), order, traced[i]);
    });
    Reeb_graph_internal::Sampled_contours<Cut_mesh>().swap(sampled_contours_);
    contours_.clear();
    for(auto& t : traced) std::move(t.begin(), t.end(), std::back_inserter(contours_));
    traced_saddles_ = saddles.size();
  }

  std::vector<std::size_t> saddles_in_processing_order() const
  {
    std::vector<std::size_t> saddles = saddles_by_value_;
    if(saddle_order_seed_ != 0) std::shuffle(saddles.begin(), saddles.end(), std::mt19937(saddle_order_seed_));
    return saddles;
  }

  // The saddles in index order (sorted later, by the path that is taken).
  void collect_saddles()
  {
    saddles_by_value_.clear();
    for(std::size_t v = 0; v < classes_.size(); ++v)
      if(classes_[v].type == Critical_point_type::saddle && !classes_[v].isolated) saddles_by_value_.push_back(v);
  }

  // The vertices that are not regular.
  std::vector<std::size_t> critical_vertices() const
  {
    std::vector<std::size_t> critical;
    for(std::size_t v = 0; v < classes_.size(); ++v)
      if(!classes_[v].isolated && classes_[v].type != Critical_point_type::regular) critical.push_back(v);
    return critical;
  }

  struct Stopwatch
  {
    std::chrono::steady_clock::time_point t = std::chrono::steady_clock::now();
    void operator()(double& slot)
    {
      const auto now = std::chrono::steady_clock::now();
      slot += std::chrono::duration<double>(now - t).count();
      t = now;
    }
  };

  // The paper's path: every saddle is traced, the part of the mesh around the contours and the
  // critical points is cut along them, and each patch becomes an arc.
  template <class Order, class ReebGraph>
  void all_saddle_graph(const std::shared_ptr<Order>& order_ptr, ReebGraph& rg, Stopwatch& lap)
  {
    const Order& order = *order_ptr;
    // Only the saddles are sorted (O(s log s)), for the hierarchy; the graph needs no order.
    std::sort(saddles_by_value_.begin(), saddles_by_value_.end(),
              [&order](std::size_t a, std::size_t b) { return order.less(a, b); });
    trace_contours(order, saddles_in_processing_order());
    Reeb_graph_internal::check_cut_fits_in_memory(critical_contour_length(), contours_.size(), memory_limit_);
    lap(times_.trace);
    Reeb_graph_internal::Contour_cutter<Traits, Order>(base(), order, traits_).cut_part(contours_, critical_vertices(), part_);
    lap(times_.cut);
    const std::size_t patches = Reeb_graph_internal::label_patches(base(), part_, outside_);
    lap(times_.patches);
    assembly_ = Reeb_graph_internal::Reeb_graph_assembler<Traits, Order, Input_vertices>(
        part_, patches, order, classes_, contours_, Input_vertices{this}, traits_)(rg);
    lap(times_.assemble);
    make_whole_cut_ = [order_ptr](const Reeb_graph_builder& b) {
      // The cut of the whole mesh comes on top of that of the part: what is left now must hold it.
      Reeb_graph_internal::check_cut_fits_in_memory(b.critical_contour_length(), b.contours_.size(),
                                                    (std::min)(b.memory_limit_, Reeb_graph_internal::available_memory()));
      Reeb_graph_internal::Contour_cutter<Traits, Order>(b.base(), *order_ptr, b.traits_).cut_whole_mesh(b.contours_, b.whole_);
      Reeb_graph_internal::copy_patch_labels(b.part_, b.outside_, b.whole_);
    };
  }

  // The loop-saddle path: sort, sweep, trace and cut the loop saddles only, sweep the cut
  // surface, merge its join and split trees into contour trees and glue them. What the graph
  // does not need is freed before the graph is made.
  template <class Order, class ReebGraph>
  void loop_saddle_graph(const Order& order, Reeb_graph_internal::Vertex_links&& links, ReebGraph& rg,
                         Stopwatch& lap)
  {
    build_loop_saddle_graph(glued_contour_trees(order, std::move(links), lap), order, rg);
    lap(times_.assemble);
  }

  template <class Order>
  Reeb_graph_internal::Glued_graph glued_contour_trees(const Order& order,
                                                       Reeb_graph_internal::Vertex_links links, Stopwatch& lap)
  {
    namespace RGI = Reeb_graph_internal;
    const std::vector<std::uint32_t> by_rank = RGI::vertices_in_order(order);
    // The saddles, picked in rank order from a bit per vertex (which fits a cache): no sort.
    std::vector<bool> is_saddle(by_rank.size(), false);
    for(std::size_t s : saddles_by_value_) is_saddle[s] = true;
    saddles_by_value_.clear();
    std::vector<std::uint32_t> rank(by_rank.size());
    for(std::uint32_t r = 0; r < by_rank.size(); ++r) {
      rank[by_rank[r]] = r;
      if(is_saddle[by_rank[r]]) saddles_by_value_.push_back(by_rank[r]);
    }
    const bool has_border = std::any_of(classes_.begin(), classes_.end(),
                                        [](const RGI::Vertex_class& c) { return c.on_border; });
    lap(times_.sort);
    RGI::Sweep_graph g;
    RGI::make_sweep_graph(classes_, links, by_rank, rank, g);
    links = RGI::Vertex_links();   // frees it
    std::vector<RGI::Saddle_sweep> at_saddle(saddles_by_value_.size());
    RGI::Sweep_sets sets;
    RGI::Merge_tree join, split;
    RGI::sweep_merge_tree<true>(g, sets,
        RGI::Saddle_sweep_visitor<true, Cut_mesh, Order>(base(), order, g, classes_, has_border, at_saddle), join);
    RGI::sweep_merge_tree<false>(g, sets,
        RGI::Saddle_sweep_visitor<false, Cut_mesh, Order>(base(), order, g, classes_, has_border, at_saddle), split);
    std::vector<std::size_t> traced;
    std::vector<RGI::Saddle_sweep> traced_sweeps;
    for(std::size_t i = 0; i < saddles_by_value_.size(); ++i)
      if(!RGI::is_settled(classes_[saddles_by_value_[i]], at_saddle[i])) {
        traced.push_back(saddles_by_value_[i]);
        traced_sweeps.push_back(at_saddle[i]);
      }
    std::vector<RGI::Saddle_sweep>().swap(at_saddle);
    lap(times_.sweeps);
    trace_contours(order, traced);
    const std::vector<RGI::Critical_contour<Cut_mesh> > traced_contours = std::move(contours_);
    contours_.clear();   // those of the saddles cut, below
    std::vector<std::size_t> cut = RGI::saddles_to_cut(traced, traced_sweeps, traced_contours, classes_, rank, base(), order);
    lap(times_.trace);
    if(!cut.empty()) {
      if(!cut_along_loop_saddles(order, cut, cut.size() < traced.size(), traced_contours, rank, g, lap))
        cut_along_loop_saddles(order, cut = traced, false, traced_contours, rank, g, lap);
      // The cut changes nothing below the lowest cut saddle and above the highest one (the cut
      // saddles come in rank order): the sweeps of the cut surface go on from there.
      const std::uint32_t lowest = rank[cut.front()], highest = rank[cut.back()];
      RGI::restart_sweep<true>(g, lowest, sets, join);
      RGI::sweep_merge_tree<true>(g, sets, RGI::No_sweep_visitor(), join, lowest);
      RGI::restart_sweep<false>(g, highest, sets, split);
      RGI::sweep_merge_tree<false>(g, sets, RGI::No_sweep_visitor(), split, highest);
      lap(times_.sweeps);
    }
    sets = RGI::Sweep_sets();
    const RGI::Contour_tree_arcs ct = RGI::merge_join_split_trees(g, join, split);
    join = RGI::Merge_tree();
    split = RGI::Merge_tree();
    lap(times_.contour_tree);
    return RGI::glue_contour_trees(g, ct, loop_arc_of_vertex_);
  }

  // Cuts the part of the mesh around the contours of the saddles `cut` and puts the cut into `g`.
  // With `check_curves` (when only some of the traced saddles are cut), returns false, leaving
  // `g` as it was, if the pieces of the part do not tell apart the three curves of each one: two
  // curves of a saddle can then lie in one piece of the cut surface and be joined through
  // contours of other saddles, which only cutting at all the traced saddles rules out. (With
  // `set_cut_at_every_traced_saddle()`, it returns false whenever it checks.)
  template <class Order>
  bool cut_along_loop_saddles(const Order& order, const std::vector<std::size_t>& cut, bool check_curves,
                              const std::vector<Reeb_graph_internal::Critical_contour<Cut_mesh> >& traced_contours,
                              const std::vector<std::uint32_t>& rank, Reeb_graph_internal::Sweep_graph& g, Stopwatch& lap)
  {
    std::vector<char> is_cut(classes_.size(), 0);
    for(std::size_t s : cut) is_cut[s] = 1;
    contours_.clear();
    for(const auto& c : traced_contours)
      if(is_cut[c.saddle]) contours_.push_back(c);
    Reeb_graph_internal::Contour_cutter<Traits, Order>(base(), order, traits_).cut_part(contours_, cut, part_);
    lap(times_.cut);
    Reeb_graph_internal::label_patches(part_);
    Reeb_graph_internal::Cut_graph_maker<Point_3> make_cut_graph(base(), part_, is_cut, rank);
    const bool apart = !check_curves || (!cut_at_every_traced_saddle_ && std::all_of(cut.begin(), cut.end(), [&](std::size_t s) {
      return make_cut_graph.curves_at(rank[s]) == 3;
    }));
    if(apart) {
      make_cut_graph(contours_, g);
      // The sweep graph has the cut now: only the contours' points stay (the all-saddle cut
      // makes its own part).
      Reeb_graph_internal::keep_contour_points_only(part_);
    }
    lap(times_.patches);
    return apart;
  }

  // The nodes and arcs of the glued graph into `rg`; each arc is embedded through its lower
  // node, the centroids of up to four groups of its vertices, and its upper node.
  template <class Order, class ReebGraph>
  void build_loop_saddle_graph(Reeb_graph_internal::Glued_graph&& glued, const Order& order, ReebGraph& rg)
  {
    namespace RGI = Reeb_graph_internal;
    // The nodes and the arcs' vertices are scattered over the mesh: what comes `ahead` steps
    // later is asked for in advance.
    const std::size_t ahead = 16, nodes = glued.nodes.size(), arcs = glued.arcs.size();
    RGI::clear_for_nodes(rg, nodes);
    for(std::size_t i = 0; i < nodes; ++i) {
      if(i + ahead < nodes) {
        const std::uint32_t later = glued.nodes[i + ahead];
        RGI::prefetch(&classes_[later]);
        RGI::prefetch(&order.value(later));
        RGI::prefetch(&point(later));
      }
      const std::uint32_t v = glued.nodes[i];
      if(classes_[v].type == Critical_point_type::regular) throw_regular_node(v);
      RGI::fill_reeb_graph_node(rg[add_vertex(rg)], v, input_vertex(v), classes_[v], typename Traits::FT(order.value(v)),
                                point(v));
    }
    // The classes are not needed any more, unless the all-saddle cut is asked for, which makes
    // them again: the arcs that come now are the peak of the path's memory.
    std::vector<RGI::Vertex_class>().swap(classes_);
    RGI::reserve_arc_lists(rg, glued.arcs);
    for(std::size_t i = 0; i < arcs; ++i) {
      // The arcs come by lower node: their upper nodes' lists of arcs are scattered too.
      if(i + ahead < arcs) RGI::prefetch_arcs_down(rg, glued.arcs[i + ahead].upper, false, 0);
      if(i + ahead / 2 < arcs) {   // an arc reads more than a node
        const auto& later = glued.arcs[i + ahead / 2];
        for(std::uint32_t k = later.first; k != later.last && k != later.first + ahead; ++k)
          RGI::prefetch(&point(glued.members[k]));
        RGI::prefetch(&rg[later.upper].point);
        RGI::prefetch_arcs_down(rg, later.upper, true, 0);
      }
      const auto& a = glued.arcs[i];
      const auto e = add_edge(a.lower, a.upper, rg).first;
      rg[e].patch = i;
      // The ends' points from the nodes just made, the lower ones in order.
      rg[e].embedding = arc_embedding(rg[a.lower].point, rg[a.upper].point,
                                      glued.members.data() + a.first, glued.members.data() + a.last);
    }
    // What the all-saddle cut compares with, kept once the arcs (the peak) are made.
    std::vector<std::uint32_t>().swap(glued.members);
    loop_arc_ends_.clear();
    loop_arc_ends_.reserve(glued.arcs.size());
    for(const auto& a : glued.arcs) loop_arc_ends_.emplace_back(a.lower, a.upper);
    loop_nodes_ = std::move(glued.nodes);
  }

  const Point_3& point(std::size_t v) const { return base().point(vertex_descriptor(typename Cut_mesh::size_type(v))); }

  [[noreturn]] static void throw_regular_node(std::size_t v)
  {
    throw Reeb_graph_error("internal error: vertex " + std::to_string(v) + " is regular but a node of the glued graph");
  }

  // `members`: the vertices of the arc, upward, split into consecutive groups of (nearly) equal
  // counts, one per 16 vertices and at most four: no function value is read, the groups follow
  // where the vertices are, and the many short arcs of a noisy function get one centroid.
  std::vector<Point_3> arc_embedding(const Point_3& lower, const Point_3& upper, const std::uint32_t* members,
                                     const std::uint32_t* members_end) const
  {
    const std::size_t count = std::size_t(members_end - members), groups = (std::min)(std::size_t(4), (count + 15) / 16);
    auto point_of = [this](std::uint32_t v) -> const Point_3& { return point(v); };
    std::vector<Point_3> poly;
    poly.reserve(groups + 2);
    poly.push_back(lower);
    for(std::size_t b = 0; b < groups; ++b) {
      const std::uint32_t *first = members + b * count / groups, *last = members + (b + 1) * count / groups;
      poly.push_back(traits_.construct_barycenter_object()(CGAL::make_range(boost::make_transform_iterator(first, point_of),
                                                                            boost::make_transform_iterator(last, point_of))));
    }
    poly.push_back(upper);
    return poly;
  }

  // The all-saddle cut that the segmentation and the hierarchy read, after a computation by
  // loop saddles: made on first use, its arcs numbered as those of the graph already returned.
  void complete_all_saddles() const
  {
    if(!complete_all_saddles_) return;
    auto complete = std::move(complete_all_saddles_);
    complete_all_saddles_ = nullptr;
    complete(const_cast<Reeb_graph_builder&>(*this));
  }

  template <class Order>
  void make_all_saddle_cut(const std::shared_ptr<Order>& order_ptr)
  {
    const Reeb_graph_step_times times = times_;
    const std::size_t traced = traced_saddles_;
    classify_checking_mesh(*order_ptr);
    Reeb_graph<TriangleMesh, Traits> all;
    Stopwatch lap;
    all_saddle_graph(order_ptr, all, lap);
    times_ = times;
    traced_saddles_ = traced;
    number_arcs_as_loop_path(all);
  }

  // Gives the arcs of the all-saddle assembly the numbers of the arcs of the loop-saddle graph
  // with the same vertices (or, without vertices, the same ends); the two graphs must be equal.
  template <class Graph>
  void number_arcs_as_loop_path(const Graph& all)
  {
    auto disagree = [](const char* what) {
      throw Reeb_graph_error(std::string("internal error: the all-saddle and loop-saddle graphs differ (") + what + ")");
    };
    const std::size_t nodes = std::count_if(assembly_.node_of_vertex.begin(), assembly_.node_of_vertex.end(),
                                            [](std::size_t x) { return x != Reeb_graph_internal::none; });
    if(nodes != loop_nodes_.size() || num_edges(all) != loop_arc_ends_.size()) disagree("nodes or arcs");
    for(std::size_t i = 0; i < loop_nodes_.size(); ++i)
      if(assembly_.node_of_vertex[loop_nodes_[i]] != i) disagree("nodes");
    const std::size_t none = Reeb_graph_internal::none;
    std::vector<std::size_t> loop_of(num_edges(all), none);
    std::vector<char> used(loop_arc_ends_.size(), 0);
    for(std::size_t i = 0; i < classes_.size(); ++i) {
      const std::size_t a = all_saddle_arc_of_vertex(i), l = arc_of_vertex(i);
      if(a == no_reeb_arc && l == no_reeb_arc) continue;
      if(a == no_reeb_arc || l == no_reeb_arc || (loop_of[a] != none && loop_of[a] != l)) disagree("vertex arcs");
      loop_of[a] = l;
      used[l] = 1;
    }
    for(auto e : CGAL::make_range(edges(all))) {
      std::size_t& l = loop_of[all[e].patch];
      for(std::size_t k = 0; l == none && k < used.size(); ++k)
        if(!used[k] && loop_arc_ends_[k] == std::make_pair(std::uint32_t(source(e, all)), std::uint32_t(target(e, all)))) {
          l = k;
          used[k] = 1;
        }
      if(l == none) disagree("arcs without vertices");
    }
    for(std::size_t& a : assembly_.arc_of_patch) a = loop_of[a];
  }

  std::size_t all_saddle_arc_of_vertex(std::size_t i) const
  {
    if(assembly_.node_of_vertex[i] != Reeb_graph_internal::none || classes_[i].isolated) return no_reeb_arc;
    return assembly_.arc_of_patch[Reeb_graph_internal::patch_of_input_vertex(base(), part_, patch_map(part_), outside_, i)];
  }

  static typename Cut_mesh::template Property_map<typename Cut_mesh::Face_index, std::size_t>
  patch_map(const Reeb_graph_internal::Cut_mesh<Point_3>& cut)
  { return cut.mesh.template property_map<typename Cut_mesh::Face_index, std::size_t>("f:patch").first; }

  const Reeb_graph_internal::Cut_mesh<Point_3>& whole_cut() const
  {
    complete_all_saddles();
    if(make_whole_cut_) {
      make_whole_cut_(*this);
      make_whole_cut_ = nullptr;
    }
    return whole_;
  }

  Traits traits_;
  // The input vertex of every index, empty when index i is the input's vertex i.
  std::vector<input_vertex_descriptor> input_vertex_;
  std::size_t input_vertices_ = 0;
  // The input vertices as an array, for the order and the assembly.
  struct Input_vertices
  {
    const Reeb_graph_builder* builder;
    std::size_t size() const { return builder->number_of_input_vertices(); }
    input_vertex_descriptor operator[](std::size_t i) const { return builder->input_vertex(i); }
  };
  const Cut_mesh* input_mesh_ = nullptr;   // when the steps read the input itself
  Cut_mesh own_copy_;
  std::vector<Reeb_graph_internal::Vertex_class> classes_;
  std::vector<Reeb_graph_internal::Critical_contour<Cut_mesh> > contours_;
  Reeb_graph_internal::Sampled_contours<Cut_mesh> sampled_contours_;   // by the automatic choice, until traced
  Reeb_graph_internal::Cut_mesh<Point_3> part_;       // the cut of the part the graph needs
  Reeb_graph_internal::Outside_patches outside_;      // the patches of the rest
  // The cut of the whole mesh, made on demand by `make_whole_cut_` (set by each computation).
  mutable Reeb_graph_internal::Cut_mesh<Point_3> whole_;
  mutable std::function<void(const Reeb_graph_builder&)> make_whole_cut_;
  Reeb_graph_internal::Assembly assembly_;
  Reeb_graph_step_times times_;
  unsigned saddle_order_seed_ = 0;
  bool cut_at_every_traced_saddle_ = false;
  Reeb_graph_contouring contouring_ = Reeb_graph_contouring::automatic;
  Reeb_graph_contouring used_ = Reeb_graph_contouring::all_saddles;
  std::size_t traced_saddles_ = 0;
  std::size_t memory_limit_ = Reeb_graph_internal::available_memory();
  // The loop-saddle path's graph: its nodes, the arc of every input vertex, the ends of every
  // arc; and the completion of the all-saddle cut, pending after a computation by that path.
  std::vector<std::uint32_t> loop_nodes_;   // input vertex of every node
  std::vector<std::uint32_t> loop_arc_of_vertex_;
  std::vector<std::pair<std::uint32_t, std::uint32_t> > loop_arc_ends_;   // node numbers
  mutable std::function<void(Reeb_graph_builder&)> complete_all_saddles_;
  std::vector<std::size_t> saddles_by_value_;
};

} // namespace CGAL

#endif
