// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scalar functions for Reeb graphs: harmonic functions with Dirichlet constraints
// (paper, section 3, problem Pb1), and the discrete Laplacians they are built on.

#ifndef CGAL_REEB_GRAPH_HARMONIC_FUNCTION_H
#define CGAL_REEB_GRAPH_HARMONIC_FUNCTION_H

#include <CGAL/Reeb_graph/height_function.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Weights/cotangent_weights.h>
#include <CGAL/Weights/tangent_weights.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
The edge weights \f$ w(i,j) \f$ of the discrete Laplacian
\f$ (L f)_i = \sum_{j \in N(i)} w(i,j) \, (f_i - f_j) \f$ (the matrix \f$ L_{un} \f$ of the paper, eq. 2).
*/
enum class Laplacian_weights
{
  /// \f$ w(i,j) = (\cot\alpha_{ij} + \cot\beta_{ij}) / 2 \f$, with \f$ \alpha_{ij}, \beta_{ij} \f$ the angles
  /// opposite to the edge (one angle on border edges); symmetric. The weights are negative on
  /// edges whose opposite angles sum to more than \f$ \pi \f$, so the maximum principle can fail:
  /// harmonic functions can then have extrema at unconstrained vertices.
  cotangent,
  /// Floater's mean-value weights \f$ w(i,j) = (\tan(\gamma_{ij}/2) + \tan(\delta_{ij}/2)) / \|p_i - p_j\| \f$,
  /// with \f$ \gamma_{ij}, \delta_{ij} \f$ the angles at \f$ p_i \f$ of the two triangles incident to the edge;
  /// always positive, hence the discrete maximum principle holds, but not symmetric.
  mean_value,
  /// \f$ w(i,j) = 1 \f$: the combinatorial graph Laplacian; symmetric and positive.
  uniform
};

/// \ingroup PkgReebGraphRef
/// Name of a weight kind: "cotangent", "mean_value" or "uniform".
inline const char* to_string(Laplacian_weights w)
{
  switch(w) {
    case Laplacian_weights::cotangent:  return "cotangent";
    case Laplacian_weights::mean_value: return "mean_value";
    default:                            return "uniform";
  }
}

/*!
\ingroup PkgReebGraphRef
What `compute_harmonic_function()` and `compute_harmonic_function_between()` report.
*/
struct Harmonic_function_result
{
  /// \f$ \|A x - b\|_2 / \|b\|_2 \f$ for the reduced system \f$ A x = b \f$ solved for the free vertices
  /// (\f$ \|A x - b\|_2 \f$ if \f$ b = 0 \f$); 0 if every vertex is constrained
  double relative_residual = 0.;
  /// the number of distinct constrained vertices
  std::size_t number_of_constrained_vertices = 0;
  /// the number of unknowns of the reduced system
  std::size_t number_of_free_vertices = 0;
};

/*!
\ingroup PkgReebGraphRef
What `compute_harmonic_function_between_far_vertices()` reports: the residual and the two
vertices it picked.
*/
template <class VertexDescriptor>
struct Harmonic_far_pair_result : public Harmonic_function_result
{
  /// the vertex constrained to 0 (the minimum of the function)
  VertexDescriptor minimum;
  /// the vertex constrained to 1 (the maximum of the function)
  VertexDescriptor maximum;
  /// the index of `minimum` in the vertex index map
  std::size_t minimum_index = 0;
  /// the index of `maximum` in the vertex index map
  std::size_t maximum_index = 0;
  /// the length of a shortest edge path between the two vertices
  double edge_path_length = 0.;
};

namespace Reeb_graph_functions_internal {

typedef CGAL::Simple_cartesian<double> Double_kernel;
typedef Double_kernel::Point_3 Double_point;
typedef Double_kernel::Vector_3 Double_vector;
typedef Eigen::Triplet<double> Triplet;
typedef Eigen::SparseMatrix<double> Sparse_matrix;

// Points of the vertices, by vertex index, in double precision.
template <class VertexPointMap, class VertexDescriptor>
std::vector<Double_point> double_points(VertexPointMap vpm, const std::vector<VertexDescriptor>& by_index)
{
  std::vector<Double_point> pts;
  pts.reserve(by_index.size());
  for(const VertexDescriptor& v : by_index) {
    const auto& p = get(vpm, v);
    pts.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return pts;
}

// Cotangent of the angle at q of the triangle (p, q, r).
inline double cotangent_at(const Double_point& p, const Double_point& q, const Double_point& r)
{
  const Double_vector u = p - q, v = r - q;
  return (u * v) / std::sqrt(CGAL::cross_product(u, v).squared_length());
}

inline void throw_if_not_finite(double w, std::size_t i, std::size_t j, const char* function)
{
  if(!std::isfinite(w)) {
    std::ostringstream os;
    os << "the Laplacian weight of edge (" << i << ", " << j << ") is not finite "
       << "(degenerate triangle or non-finite coordinates)";
    fail(function, os.str());
  }
}

// The entries of the Laplacian L (L_ii = sum_j w(i,j), L_ij = -w(i,j)) as triplets on vertex
// indices; duplicates are to be summed. The order of the triplets depends only on the
// combinatorics of `tm`, so that assembling them is deterministic.
template <class TriangleMesh, class VertexIndexMap>
std::vector<Triplet> laplacian_triplets(const TriangleMesh& tm, VertexIndexMap vim,
                                        const std::vector<Double_point>& pts,
                                        Laplacian_weights weights, const char* function)
{
  std::vector<Triplet> t;
  t.reserve(4 * static_cast<std::size_t>(num_halfedges(tm)));
  auto idx = [&](auto v) { return static_cast<std::size_t>(get(vim, v)); };

  if(weights == Laplacian_weights::uniform) {
    for(auto h : halfedges(tm)) {
      const std::size_t i = idx(target(h, tm)), j = idx(source(h, tm));
      t.emplace_back(int(i), int(j), -1.);
      t.emplace_back(int(i), int(i), 1.);
    }
  }
  else if(weights == Laplacian_weights::cotangent) {
    // CGAL::Weights::cotangent_weight() returns 2 (cot a + cot b) and half_cotangent_weight() 2 cot;
    // the Laplacian of the paper uses (cot a + cot b) / 2: divide by 4.
    for(auto e : edges(tm)) {
      const auto h = halfedge(e, tm), o = opposite(h, tm);
      const std::size_t i = idx(target(h, tm)), j = idx(source(h, tm));
      double w;
      if(!is_border(h, tm) && !is_border(o, tm)) {
        const std::size_t k1 = idx(target(next(h, tm), tm)), k2 = idx(target(next(o, tm), tm));
        w = CGAL::Weights::cotangent_weight(pts[k1], pts[j], pts[k2], pts[i]) / 4.;
      }
      else {
        const auto hf = is_border(h, tm) ? o : h;
        const std::size_t k = idx(target(next(hf, tm), tm));
        w = CGAL::Weights::half_cotangent_weight(cotangent_at(pts[i], pts[k], pts[j])) / 4.;
      }
      throw_if_not_finite(w, i, j, function);
      t.emplace_back(int(i), int(j), -w);
      t.emplace_back(int(j), int(i), -w);
      t.emplace_back(int(i), int(i), w);
      t.emplace_back(int(j), int(j), w);
    }
  }
  else { // mean value
    // CGAL::Weights::tangent_weight(t, r, p, q) returns 2 (tan(a/2) + tan(b/2)) / |q - r| with the
    // angles a, b at q; half_tangent_weight(tan05, d) returns 2 tan05 / d: divide by 2.
    for(auto h : halfedges(tm)) {
      const auto o = opposite(h, tm);
      const std::size_t i = idx(source(h, tm)), j = idx(target(h, tm));   // row i, neighbour j
      double w;
      if(!is_border(h, tm) && !is_border(o, tm)) {
        const std::size_t k1 = idx(target(next(h, tm), tm)), k2 = idx(target(next(o, tm), tm));
        w = CGAL::Weights::tangent_weight(pts[k2], pts[j], pts[k1], pts[i]) / 2.;
      }
      else {
        // the one triangle (i, j, k) of the border edge
        const std::size_t k = is_border(h, tm) ? idx(target(next(o, tm), tm)) : idx(target(next(h, tm), tm));
        const Double_vector u = pts[j] - pts[i], v = pts[k] - pts[i];
        const double d = std::sqrt(u.squared_length()), l = std::sqrt(v.squared_length());
        const double A = std::sqrt(CGAL::cross_product(u, v).squared_length()) / 2.;
        const double tan05 = CGAL::Weights::tangent_half_angle(d, l, A, u * v);
        w = CGAL::Weights::half_tangent_weight(tan05, d) / 2.;
      }
      throw_if_not_finite(w, i, j, function);
      t.emplace_back(int(i), int(j), -w);
      t.emplace_back(int(i), int(i), w);
    }
  }
  return t;
}

template <class TriangleMesh, class VertexPointMap, class VertexIndexMap, class GeomTraits>
void check_mesh_for_laplacian(const TriangleMesh& tm, VertexPointMap vpm, VertexIndexMap vim,
                              const GeomTraits& gt, Laplacian_weights weights, const char* function)
{
  check_triangle_faces(tm, function);
  check_no_isolated_vertices(tm, vim, function);
  if(weights != Laplacian_weights::uniform)
    check_no_degenerate_faces(tm, vpm, vim, gt, function);
}

// Solves the Dirichlet problem L f = 0 on the free vertices, f = value on the constrained ones.
// `value[i]` is used where `constrained[i]`. Fills `f` (by vertex index) and the result.
template <class TriangleMesh, class VertexIndexMap, class VertexDescriptor>
Harmonic_function_result
solve_dirichlet(const TriangleMesh& tm, VertexIndexMap vim, const std::vector<VertexDescriptor>& by_index,
                const std::vector<Double_point>& pts, Laplacian_weights weights,
                const std::vector<char>& constrained, const std::vector<double>& value,
                std::vector<double>& f, const char* function)
{
  const std::size_t n = by_index.size();
  Harmonic_function_result res;

  // every connected component needs a constraint, otherwise the reduced system is singular
  std::vector<std::size_t> component;
  const std::size_t nc = vertex_components(vertex_adjacency(tm, vim, n), component);
  std::vector<char> component_constrained(nc, 0);
  for(std::size_t i = 0; i < n; ++i)
    if(constrained[i]) component_constrained[component[i]] = 1;
  for(std::size_t i = 0; i < n; ++i)
    if(!component_constrained[component[i]]) {
      std::ostringstream os;
      os << "the connected component of vertex " << i << " contains no constrained vertex";
      fail(function, os.str());
    }

  std::vector<int> unknown(n, -1);
  int nf = 0;
  for(std::size_t i = 0; i < n; ++i) {
    if(constrained[i]) ++res.number_of_constrained_vertices;
    else unknown[i] = nf++;
  }
  res.number_of_free_vertices = std::size_t(nf);
  f.assign(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
    if(constrained[i]) f[i] = value[i];
  if(nf == 0) return res;

  const std::vector<Triplet> lt = laplacian_triplets(tm, vim, pts, weights, function);
  std::vector<Triplet> at;
  at.reserve(lt.size());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nf);
  for(const Triplet& e : lt) {
    const int ui = unknown[std::size_t(e.row())];
    if(ui < 0) continue;
    const int uj = unknown[std::size_t(e.col())];
    if(uj >= 0) at.emplace_back(ui, uj, e.value());
    else b[ui] -= e.value() * value[std::size_t(e.col())];
  }
  Sparse_matrix A(nf, nf);
  A.setFromTriplets(at.begin(), at.end());
  at.clear();
  at.shrink_to_fit();

  Eigen::VectorXd x;
  if(weights == Laplacian_weights::mean_value) {
    // mean-value weights are not symmetric: sparse LU, one factorization
    Eigen::SparseLU<Sparse_matrix, Eigen::COLAMDOrdering<int> > lu;
    lu.analyzePattern(A);
    lu.factorize(A);
    if(lu.info() != Eigen::Success)
      fail(function, "the sparse LU factorization of the reduced Laplacian failed (" + lu.lastErrorMessage() + ")");
    x = lu.solve(b);
    if(lu.info() != Eigen::Success)
      fail(function, "solving the reduced Laplacian system failed");
  }
  else {
    // symmetric positive definite once constrained rows and columns are removed
    Eigen::SimplicialLDLT<Sparse_matrix> ldlt;
    ldlt.compute(A);
    if(ldlt.info() != Eigen::Success)
      fail(function, "the sparse LDLT factorization of the reduced Laplacian failed");
    x = ldlt.solve(b);
    if(ldlt.info() != Eigen::Success)
      fail(function, "solving the reduced Laplacian system failed");
  }
  for(int k = 0; k < nf; ++k)
    if(!std::isfinite(x[k]))
      fail(function, "the solution of the reduced Laplacian system is not finite (singular system?)");

  const double bn = b.norm();
  const double rn = (A * x - b).norm();
  res.relative_residual = bn > 0 ? rn / bn : rn;
  for(std::size_t i = 0; i < n; ++i)
    if(unknown[i] >= 0) f[i] = x[unknown[i]];
  return res;
}

// Shortest edge-path lengths from `s` (Dijkstra); ties are broken by vertex index.
inline std::vector<double> edge_path_distances(const Vertex_adjacency& adj, const std::vector<Double_point>& pts,
                                               std::size_t s)
{
  typedef std::pair<double, std::size_t> Entry;
  std::vector<double> d(adj.size(), std::numeric_limits<double>::infinity());
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > q;
  d[s] = 0.;
  q.push(Entry(0., s));
  while(!q.empty()) {
    const Entry e = q.top();
    q.pop();
    const std::size_t i = e.second;
    if(e.first > d[i]) continue;
    for(std::size_t k = adj.offset[i]; k < adj.offset[i + 1]; ++k) {
      const std::size_t j = adj.neighbour[k];
      const double dj = d[i] + std::sqrt(CGAL::squared_distance(pts[i], pts[j]));
      if(dj < d[j]) { d[j] = dj; q.push(Entry(dj, j)); }
    }
  }
  return d;
}

inline std::size_t farthest(const std::vector<double>& d)
{
  std::size_t best = 0;
  for(std::size_t i = 1; i < d.size(); ++i)
    if(d[i] > d[best]) best = i;   // strict: the smallest index wins ties
  return best;
}

template <class TriangleMesh, class VertexValueMap, class NamedParameters>
struct Harmonic_setup
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;
  typedef typename GetInitializedVertexIndexMap<TriangleMesh, NamedParameters>::const_type Vertex_index_map;

  Vertex_index_map vim;
  std::vector<vertex_descriptor> by_index;
  std::vector<Double_point> pts;

  Harmonic_setup(const TriangleMesh& tm, const NamedParameters& np, Laplacian_weights weights,
                 const char* function)
    : vim(get_initialized_vertex_index_map(tm, np))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
    const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                      get_const_property_map(vertex_point, tm));
    by_index = vertices_by_index(tm, vim, function);
    check_mesh_for_laplacian(tm, vpm, vim, gt, weights, function);
    pts = double_points(vpm, by_index);
  }

  std::size_t index(const vertex_descriptor& v, const char* what, std::size_t k, const char* function) const
  {
    const std::size_t i = static_cast<std::size_t>(get(vim, v));
    if(i >= by_index.size() || by_index[i] != v) {
      std::ostringstream os;
      os << what << " " << k << " is not a vertex of the mesh";
      fail(function, os.str());
    }
    return i;
  }

  void write(VertexValueMap fmap, const std::vector<double>& f) const
  {
    for(std::size_t i = 0; i < by_index.size(); ++i) put(fmap, by_index[i], f[i]);
  }
};

} // namespace Reeb_graph_functions_internal

/*!
\ingroup PkgReebGraphRef

\brief fills `f` with the solution of the Dirichlet problem (paper, problem Pb1):
\f$ (L f)_i = 0 \f$ at every unconstrained vertex \f$ i \f$, \f$ f_i = \alpha_i \f$ at the constrained ones,
for the Laplacian \f$ L \f$ with the chosen `weights`.

The constrained rows and columns are eliminated (the boundary values are exact) and the reduced
system is solved with one sparse factorization: `Eigen::SimplicialLDLT` for the symmetric
cotangent and uniform weights, `Eigen::SparseLU` for the non-symmetric mean-value weights.

With mean-value or uniform weights (positive), the discrete maximum principle holds: if all
constrained minima get one value and all constrained maxima a larger one, the only extrema of
`f` are the constrained vertices, and on a closed surface of genus \f$ g \f$ with \f$ m \f$ minima
and \f$ M \f$ maxima the saddles counted with multiplicity number \f$ m + M + 2g - 2 \f$. With
cotangent weights, obtuse triangles can break this and add spurious critical points.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexValueMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `double` as value type
\tparam ConstraintRange a model of `ConstRange` whose value type has members `first` (a
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor`) and `second` (convertible to `double`),
        for example `std::vector<std::pair<vertex_descriptor, double> >`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh; every connected component must contain a constrained vertex
\param f the property map that receives the function values
\param constraints the constrained vertices and their values; a vertex may appear several
       times only with the same value
\param weights the edge weights of the Laplacian
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamExtra{the weights are computed from the coordinates converted to `double`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
    \cgalParamExtra{it numbers the unknowns, hence fixes the order of all floating-point operations}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
    \cgalParamExtra{used for the exact test of degenerate (collinear) faces}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the relative residual of the reduced system and the numbers of constrained and free vertices

\throws CGAL::Reeb_graph_error if `tm` is empty, has a face that is not a triangle, a vertex on
        no face or (for cotangent and mean-value weights) a degenerate face; if `constraints` is
        empty, names a vertex not in `tm`, gives one vertex two values or a non-finite value; if a
        connected component has no constrained vertex; or if the factorization fails.
*/
template <class TriangleMesh, class VertexValueMap, class ConstraintRange,
          class NamedParameters = parameters::Default_named_parameters>
Harmonic_function_result
compute_harmonic_function(const TriangleMesh& tm, VertexValueMap f, const ConstraintRange& constraints,
                          Laplacian_weights weights = Laplacian_weights::mean_value,
                          const NamedParameters& np = parameters::default_values())
{
  namespace RGI = Reeb_graph_functions_internal;
  const char* fn = "compute_harmonic_function";
  RGI::Harmonic_setup<TriangleMesh, VertexValueMap, NamedParameters> setup(tm, np, weights, fn);
  const std::size_t n = setup.by_index.size();

  std::vector<char> constrained(n, 0);
  std::vector<double> value(n, 0.);
  std::size_t k = 0;
  for(const auto& c : constraints) {
    const std::size_t i = setup.index(c.first, "constrained vertex", k, fn);
    const double a = static_cast<double>(c.second);
    if(!std::isfinite(a)) {
      std::ostringstream os;
      os << "the value of constrained vertex " << i << " is not finite";
      RGI::fail(fn, os.str());
    }
    if(constrained[i] && value[i] != a) {
      std::ostringstream os;
      os << "vertex " << i << " is constrained twice, to " << value[i] << " and to " << a;
      RGI::fail(fn, os.str());
    }
    constrained[i] = 1;
    value[i] = a;
    ++k;
  }
  if(k == 0)
    RGI::fail(fn, "no constrained vertex given");

  std::vector<double> values;
  const Harmonic_function_result res =
      RGI::solve_dirichlet(tm, setup.vim, setup.by_index, setup.pts, weights, constrained, value, values, fn);
  setup.write(f, values);
  return res;
}

/*!
\ingroup PkgReebGraphRef

\brief fills `f` with the harmonic function that is 0 at the vertices of `minima` and 1 at the
vertices of `maxima`: `compute_harmonic_function()` with these constraints.

With mean-value or uniform weights, the vertices of `minima` and `maxima` are then the only
extrema of `f` (discrete maximum principle), so that on a closed surface of genus \f$ g \f$ the
saddles counted with multiplicity number `minima.size() + maxima.size() + 2g - 2`.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexValueMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `double` as value type
\tparam MinimumRange, MaximumRange models of `ConstRange` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as value type
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh
\param f the property map that receives the function values
\param minima the vertices constrained to 0 (at least one)
\param maxima the vertices constrained to 1 (at least one, none of them in `minima`)
\param weights the edge weights of the Laplacian
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters": the same as for `compute_harmonic_function()`

\throws CGAL::Reeb_graph_error in the cases listed for `compute_harmonic_function()`, and if
        `minima` or `maxima` is empty or if a vertex is in both.
*/
template <class TriangleMesh, class VertexValueMap, class MinimumRange, class MaximumRange,
          class NamedParameters = parameters::Default_named_parameters>
Harmonic_function_result
compute_harmonic_function_between(const TriangleMesh& tm, VertexValueMap f,
                                  const MinimumRange& minima, const MaximumRange& maxima,
                                  Laplacian_weights weights = Laplacian_weights::mean_value,
                                  const NamedParameters& np = parameters::default_values())
{
  namespace RGI = Reeb_graph_functions_internal;
  const char* fn = "compute_harmonic_function_between";
  RGI::Harmonic_setup<TriangleMesh, VertexValueMap, NamedParameters> setup(tm, np, weights, fn);
  const std::size_t n = setup.by_index.size();

  std::vector<char> constrained(n, 0);
  std::vector<double> value(n, 0.);
  std::size_t nmin = 0, nmax = 0;
  for(auto v : minima) {
    const std::size_t i = setup.index(v, "minimum", nmin++, fn);
    constrained[i] = 1;
  }
  for(auto v : maxima) {
    const std::size_t i = setup.index(v, "maximum", nmax++, fn);
    if(constrained[i] && value[i] != 1.) {
      std::ostringstream os;
      os << "vertex " << i << " is given both as a minimum and as a maximum";
      RGI::fail(fn, os.str());
    }
    constrained[i] = 1;
    value[i] = 1.;
  }
  if(nmin == 0) RGI::fail(fn, "no minimum vertex given");
  if(nmax == 0) RGI::fail(fn, "no maximum vertex given");

  std::vector<double> values;
  const Harmonic_function_result res =
      RGI::solve_dirichlet(tm, setup.vim, setup.by_index, setup.pts, weights, constrained, value, values, fn);
  setup.write(f, values);
  return res;
}

/*!
\ingroup PkgReebGraphRef

\brief fills `f` with the harmonic function that is 0 at one vertex and 1 at another, the two
vertices being picked automatically as an approximate diameter pair of `tm`.

The pair comes from two farthest-point sweeps of the shortest edge-path distance (Dijkstra on
the edge lengths): the first from the vertex of index 0 finds the vertex `a` farthest from it,
the second finds the vertex `b` farthest from `a`; `a` is the minimum and `b` the maximum (ties
are broken by smallest vertex index, so the choice is deterministic). Then
`compute_harmonic_function_between(tm, f, {a}, {b}, weights, np)`. With mean-value or
uniform weights, on a closed surface of genus \f$ g \f$, `f` then has one minimum, one maximum
and saddles of total multiplicity \f$ 2g \f$: the fewest possible critical points.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexValueMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `double` as value type
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh; it must be connected and have at least two vertices
\param f the property map that receives the function values
\param weights the edge weights of the Laplacian
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters": the same as for `compute_harmonic_function()`

\returns the residual and the two vertices picked

\throws CGAL::Reeb_graph_error in the cases listed for `compute_harmonic_function()`, and if
        `tm` is not connected or has a single vertex.
*/
template <class TriangleMesh, class VertexValueMap,
          class NamedParameters = parameters::Default_named_parameters>
Harmonic_far_pair_result<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
compute_harmonic_function_between_far_vertices(const TriangleMesh& tm, VertexValueMap f,
                                               Laplacian_weights weights = Laplacian_weights::mean_value,
                                               const NamedParameters& np = parameters::default_values())
{
  namespace RGI = Reeb_graph_functions_internal;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const char* fn = "compute_harmonic_function_between_far_vertices";
  RGI::Harmonic_setup<TriangleMesh, VertexValueMap, NamedParameters> setup(tm, np, weights, fn);
  const std::size_t n = setup.by_index.size();

  const RGI::Vertex_adjacency adj = RGI::vertex_adjacency(tm, setup.vim, n);
  std::vector<std::size_t> component;
  const std::size_t nc = RGI::vertex_components(adj, component);
  if(nc != 1) {
    std::ostringstream os;
    os << "the mesh has " << nc << " connected components; picking the two far vertices needs a "
       << "connected mesh (use compute_harmonic_function() with constraints in every component)";
    RGI::fail(fn, os.str());
  }
  if(n < 2)
    RGI::fail(fn, "the mesh has a single vertex");

  const std::size_t a = RGI::farthest(RGI::edge_path_distances(adj, setup.pts, 0));
  const std::vector<double> da = RGI::edge_path_distances(adj, setup.pts, a);
  const std::size_t b = RGI::farthest(da);
  if(a == b)
    RGI::fail(fn, "could not find two distinct far vertices (all vertices coincide?)");

  std::vector<char> constrained(n, 0);
  std::vector<double> value(n, 0.);
  constrained[a] = constrained[b] = 1;
  value[b] = 1.;
  std::vector<double> values;
  Harmonic_far_pair_result<vertex_descriptor> res;
  static_cast<Harmonic_function_result&>(res) =
      RGI::solve_dirichlet(tm, setup.vim, setup.by_index, setup.pts, weights, constrained, value, values, fn);
  res.minimum = setup.by_index[a];
  res.maximum = setup.by_index[b];
  res.minimum_index = a;
  res.maximum_index = b;
  res.edge_path_length = da[b];
  setup.write(f, values);
  return res;
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_HARMONIC_FUNCTION_H
