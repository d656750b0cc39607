/*!
\ingroup PkgReebGraphConcepts
\cgalConcept

The concept `ReebGraphTraits` describes the number type, the point type and the few
function objects that `CGAL::compute_reeb_graph()` and `CGAL::Reeb_graph_builder` need.

The combinatorics of the algorithm (classification of the vertices, tracing of the critical
contours, cutting, patches) only compares function values, through the strict total order
`Less_in_vertex_order` (simulation of simplicity); points are only constructed to place the
vertices inserted on the critical contours and the embedding of the arcs. An exact kernel
(e.g. `CGAL::Exact_predicates_exact_constructions_kernel`) therefore gives the same graph as an
inexact one, with exact positions.

\cgalHasModel `CGAL::Reeb_graph_traits<Kernel>`, for any \cgal kernel `Kernel`.

\sa `CGAL::Default_reeb_graph_traits`
*/
class ReebGraphTraits
{
public:
  /// \name Types
  /// @{

  /// The number type of the coordinates and of the levels of the function. It must be
  /// constructible from `double` and support `+`, `-`, `*`, `/` and `<`.
  typedef unspecified_type FT;

  /// The point type of the mesh, of the inserted vertices and of the arc embeddings. It must
  /// be constructible from three `FT` and have the accessors `x()`, `y()`, `z()`.
  typedef unspecified_type Point_3;

  /// @}

  /// \name Function Objects
  /// @{

  /*!
    A function object defining the strict total order on the vertices used by every
    comparison of the algorithm:
    `bool operator()(const Value& fa, std::size_t ia, const Value& fb, std::size_t ib) const`
    returns whether the vertex of function value `fa` and vertex index `ia` comes before the
    vertex of value `fb` and index `ib`. The default model orders by value and breaks ties by
    index (simulation of simplicity). `Value` is the value type of the scalar map.
  */
  typedef unspecified_type Less_in_vertex_order;

  /*!
    A function object with
    `Point_3 operator()(const Point_3& p, const FT& fp, const Point_3& q, const FT& fq, const FT& level) const`
    that returns the point of the segment `[p, q]` where the linear function with values `fp`
    at `p` and `fq` at `q` takes the value `level`. It must return a point inside the segment
    also when `fp == fq` (a flat edge), for example its midpoint.
  */
  typedef unspecified_type Construct_point_at_level;

  /*!
    A function object with
    `template <class PointRange> Point_3 operator()(const PointRange& points) const`
    that returns the barycenter of a non-empty forward range of `Point_3` (used to embed the
    arcs through the critical loops and the centroids of their vertices).
  */
  typedef unspecified_type Construct_barycenter;

  /// @}

  /// \name Access to Function Objects
  /// @{

  /// returns a `Less_in_vertex_order` object
  Less_in_vertex_order less_in_vertex_order_object() const;

  /// returns a `Construct_point_at_level` object
  Construct_point_at_level construct_point_at_level_object() const;

  /// returns a `Construct_barycenter` object
  Construct_barycenter construct_barycenter_object() const;

  /// @}
};
