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
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <iterator>
#include <chrono>
#include <random>
#include <cstddef>
#include <functional>
#include <memory>
#include <sstream>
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
  /// @}
  /// the sum of the steps
  double total() const { return order + classify + trace + cut + patches + assemble; }
};

/*!
\ingroup PkgReebGraphRef

Computes Reeb graphs of scalar functions on one triangle mesh. The work that depends on the
mesh only is done once, in the constructor: validation of the indices, and a private copy of
the mesh (with a check of its faces) unless it is a `Surface_mesh<Point_3>` read through its own
points and indices, which is then read in place. Each call classifies the vertices (the walk
around each vertex also finds the non-manifold ones and the faces that are not triangles),
traces the critical contours, copies the faces around the contours and the critical points
(into buffers kept from one call to the next), cuts them along the contours, labels the
patches and assembles the graph. The cut of the whole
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
    auto t = std::chrono::steady_clock::now();
    auto lap = [&t](double& slot) {
      const auto now = std::chrono::steady_clock::now();
      slot = std::chrono::duration<double>(now - t).count();
      t = now;
    };
    try { order.assign(input_vertex_, f); }
    catch(const Reeb_graph_error&) {
      // The mesh's errors come first: any order of the vertices drives its check.
      classify_checking_mesh(Index_order());
      throw;
    }
    lap(times_.order);
    classify_checking_mesh(order);
    lap(times_.classify);
    // Only the saddles are sorted (O(s log s)), for the hierarchy; the graph needs no order.
    saddles_by_value_.clear();
    critical_.clear();
    for(std::size_t v = 0; v < classes_.size(); ++v) {
      if(classes_[v].isolated || classes_[v].type == Critical_point_type::regular) continue;
      critical_.push_back(v);
      if(classes_[v].type == Critical_point_type::saddle) saddles_by_value_.push_back(v);
    }
    std::sort(saddles_by_value_.begin(), saddles_by_value_.end(),
              [&order](std::size_t a, std::size_t b) { return order.less(a, b); });
    trace_contours(order);
    lap(times_.trace);
    Reeb_graph_internal::Contour_cutter<Traits, Order>(base(), order, traits_).cut_part(contours_, critical_, part_);
    lap(times_.cut);
    const std::size_t patches = Reeb_graph_internal::label_patches(base(), part_, outside_);
    lap(times_.patches);
    assembly_ = Reeb_graph_internal::Reeb_graph_assembler<Traits, Order, input_vertex_descriptor>(
        part_, patches, order, classes_, contours_, input_vertex_, traits_)(rg);
    lap(times_.assemble);
    make_whole_cut_ = [order_ptr](const Reeb_graph_builder& b) {
      Reeb_graph_internal::Contour_cutter<Traits, Order>(b.base(), *order_ptr, b.traits_).cut_whole_mesh(b.contours_, b.whole_);
      Reeb_graph_internal::copy_patch_labels(b.part_, b.outside_, b.whole_);
    };
  }

  /// Makes the next computations trace the saddles in a pseudo-random order drawn from
  /// `seed` (0: by function value, the default). The result does not depend on that order;
  /// this exists to check that it does not.
  void set_saddle_order_seed(unsigned seed) { saddle_order_seed_ = seed; }

  /// The saddles of the last computation (input vertex indices), in increasing order of
  /// function value.
  const std::vector<std::size_t>& saddles_by_value() const { return saddles_by_value_; }

  /// The input vertex of index `i`.
  input_vertex_descriptor input_vertex(std::size_t i) const { return input_vertex_[i]; }
  /// Number of input vertices.
  std::size_t number_of_input_vertices() const { return input_vertex_.size(); }

  /// The mesh of the last computation cut along its critical loops, with the face property
  /// `"f:patch"` (the patch of each face, before the merge of patches through saddles that are
  /// not nodes) and the edge property `"e:contour"`. The graph needs only the cut of a part of
  /// the mesh (around the contours and the critical points): the whole cut is made on the first
  /// call after a computation (or of `arc_of_face()`), which makes that call not thread-safe.
  const Cut_mesh& cut_mesh() const { return whole_cut().mesh; }
  /// The arc (its `patch` id) of every face of `cut_mesh()`.
  std::size_t arc_of_face(typename Cut_mesh::Face_index f) const
  { return assembly_.arc_of_patch[patch_map(whole_cut())[f]]; }
  /// The arc (its `patch` id) an input vertex lies in, or `no_reeb_arc` for nodes and
  /// vertices on no face.
  std::size_t arc_of_vertex(std::size_t i) const
  {
    if(assembly_.node_of_vertex[i] != Reeb_graph_internal::none || classes_[i].isolated) return no_reeb_arc;
    // A face around the vertex: one of the input outside the cut part, or a piece of the part.
    if(!part_.part_vertices.contains(i)) {
      const auto h = halfedge(vertex_descriptor(typename Cut_mesh::size_type(i)), base());
      const auto h_face = is_border(h, base()) ? opposite(next(h, base()), base()) : h;
      return assembly_.arc_of_patch[outside_.patch_of_input_face(face(h_face, base()))];
    }
    const Cut_mesh& m = part_.mesh;
    const auto h = halfedge(part_.vertex_of_input(i), m);
    const auto h_face = is_border(h, m) ? opposite(next(h, m), m) : h;
    return assembly_.arc_of_patch[patch_map(part_)[face(h_face, m)]];
  }
  /// \cond SKIP_IN_MANUAL
  // Intermediate results, for the segmentation and the hierarchy.
  const Reeb_graph_internal::Assembly& assembly() const { return assembly_; }
  const Reeb_graph_internal::Cut_mesh<Point_3>& cut() const { return whole_cut(); }
  std::size_t number_of_cut_patches() const { return assembly_.patch_ends.size(); }
  std::size_t cut_patch_of_face(typename Cut_mesh::Face_index f) const { return patch_map(whole_cut())[f]; }
  /// \endcond

  /// The time of each step of the last computation.
  const Reeb_graph_step_times& step_times() const { return times_; }
  /// Number of critical contours (loops and border arcs) traced by the last computation.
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
    index_input_vertices(tm, vim);
    constexpr bool internal_indices = Reeb_graph_internal::Is_surface_mesh<TriangleMesh>::value &&
        parameters::is_default_parameter<NamedParameters, internal_np::vertex_index_t>::value;
    if constexpr(internal_indices) {
      if(!tm.has_garbage()) {
        if constexpr(std::is_same<TriangleMesh, Cut_mesh>::value &&
                     parameters::is_default_parameter<NamedParameters, internal_np::vertex_point_t>::value)
          input_mesh_ = &tm;
        else
          Reeb_graph_internal::copy_surface_mesh(tm, own_copy_, [&](input_vertex_descriptor v) { return Point_3(get(vpm, v)); });
        return;
      }
    }
    if(!is_triangle_mesh(tm)) throw_not_triangle_mesh();
    copy_faces(tm, vpm, vim);
  }

  template <class VertexIndexMap>
  void index_input_vertices(const TriangleMesh& tm, VertexIndexMap vim)
  {
    const std::size_t n = num_vertices(tm);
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
  void classify_checking_mesh(const Order& order)
  {
    check_mesh(Reeb_graph_internal::classify_vertices<ConcurrencyTag>(base(), order, classes_));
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
    for(auto v : vertices(m))
      if(incoming[std::size_t(v)] != classes_[std::size_t(v)].rotation) throw_not_manifold(v);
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
  // the processing order, so parallel tracing gives the sequential result.
  template <class Order>
  void trace_contours(const Order& order)
  {
    const std::vector<std::size_t> saddles = saddles_in_processing_order();
    std::vector<std::vector<Reeb_graph_internal::Critical_contour<Cut_mesh> > > traced(saddles.size());
    Reeb_graph_internal::for_each_index<ConcurrencyTag>(saddles.size(), [&](std::size_t i) {
      Reeb_graph_internal::trace_saddle_contours(vertex_descriptor(typename Cut_mesh::size_type(saddles[i])),
                                                 base(), order, traced[i]);
    });
    contours_.clear();
    for(auto& t : traced) std::move(t.begin(), t.end(), std::back_inserter(contours_));
  }

  std::vector<std::size_t> saddles_in_processing_order() const
  {
    std::vector<std::size_t> saddles = saddles_by_value_;
    if(saddle_order_seed_ != 0) std::shuffle(saddles.begin(), saddles.end(), std::mt19937(saddle_order_seed_));
    return saddles;
  }

  static typename Cut_mesh::template Property_map<typename Cut_mesh::Face_index, std::size_t>
  patch_map(const Reeb_graph_internal::Cut_mesh<Point_3>& cut)
  { return cut.mesh.template property_map<typename Cut_mesh::Face_index, std::size_t>("f:patch").first; }

  const Reeb_graph_internal::Cut_mesh<Point_3>& whole_cut() const
  {
    if(make_whole_cut_) {
      make_whole_cut_(*this);
      make_whole_cut_ = nullptr;
    }
    return whole_;
  }

  Traits traits_;
  std::vector<input_vertex_descriptor> input_vertex_;
  const Cut_mesh* input_mesh_ = nullptr;   // when the steps read the input itself
  Cut_mesh own_copy_;
  std::vector<Reeb_graph_internal::Vertex_class> classes_;
  std::vector<Reeb_graph_internal::Critical_contour<Cut_mesh> > contours_;
  std::vector<std::size_t> critical_;                 // the vertices that are not regular
  Reeb_graph_internal::Cut_mesh<Point_3> part_;       // the cut of the part the graph needs
  Reeb_graph_internal::Outside_patches outside_;      // the patches of the rest
  // The cut of the whole mesh, made on demand by `make_whole_cut_` (set by each computation).
  mutable Reeb_graph_internal::Cut_mesh<Point_3> whole_;
  mutable std::function<void(const Reeb_graph_builder&)> make_whole_cut_;
  Reeb_graph_internal::Assembly assembly_;
  Reeb_graph_step_times times_;
  unsigned saddle_order_seed_ = 0;
  std::vector<std::size_t> saddles_by_value_;
};

} // namespace CGAL

#endif
