// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Scalar functions for Reeb graphs: eigenfunctions of the discrete Laplacian (paper,
// section 3, problem Pb2), computed with Spectra's shift-invert Lanczos solver.

#ifndef CGAL_REEB_GRAPH_LAPLACIAN_EIGENFUNCTIONS_H
#define CGAL_REEB_GRAPH_LAPLACIAN_EIGENFUNCTIONS_H

#if defined(__has_include)
#  if !__has_include(<Spectra/SymGEigsShiftSolver.h>)
#    error "CGAL/Reeb_graph/laplacian_eigenfunctions.h needs the Spectra library (Debian: libspectra-dev); link the target Spectra::Spectra (the Reeb_graph target does it when Spectra is found, and then defines REEB_GRAPH_HAS_SPECTRA)."
#  endif
#endif

#include <CGAL/Reeb_graph/harmonic_function.h>

#include <Eigen/Core>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef
The discretization of the eigenproblem \f$ \Delta f = \lambda f \f$ (paper, problem Pb2).
*/
enum class Laplacian_eigenproblem
{
  /// the generalized problem \f$ L_{cot} f = \lambda B f \f$ with the cotangent Laplacian and a
  /// diagonal mass matrix \f$ B \f$ (`Laplacian_eigen_options::mass`): the Laplace-Beltrami
  /// eigenfunctions, which depend on the geometry and barely on the meshing
  cotangent,
  /// the standard problem \f$ L f = \lambda f \f$ with the graph Laplacian (uniform weights):
  /// depends only on the connectivity
  uniform
};

/*!
\ingroup PkgReebGraphRef
The diagonal mass matrix \f$ B \f$ of `Laplacian_eigenproblem::cotangent`.
*/
enum class Mass_matrix
{
  /// \f$ B_{ii} \f$ = one third of the area of the triangles incident to vertex \f$ i \f$
  lumped,
  /// \f$ B_{ii} \f$ = the mixed Voronoi area of vertex \f$ i \f$ (Meyer, Desbrun, Schröder and Barr, 2003):
  /// the Voronoi area in non-obtuse triangles, half (at the obtuse corner) or a quarter (at the two
  /// others) of the area of an obtuse triangle
  mixed_voronoi
};

/*!
\ingroup PkgReebGraphRef
Options of `compute_laplacian_eigenpairs()` and `compute_laplacian_eigenfunction()`.
*/
struct Laplacian_eigen_options
{
  /// the discretization of the eigenproblem
  Laplacian_eigenproblem problem = Laplacian_eigenproblem::cotangent;
  /// the mass matrix (ignored for `Laplacian_eigenproblem::uniform`, where \f$ B = I \f$)
  Mass_matrix mass = Mass_matrix::lumped;
  /// the shift \f$ \sigma \f$ of the shift-invert transformation; it must be negative, because
  /// \f$ L \f$ is singular on closed surfaces. 0 selects
  /// \f$ \sigma = -10^{-3}\, \mathrm{tr}(L) / (n\, \mathrm{tr}(B)) \f$, a small fraction of the scale of the
  /// lowest eigenvalues.
  double sigma = 0.;
  /// the dimension of the Krylov subspace of the Lanczos iteration; 0 selects
  /// \f$ \min(n, \max(2\,nev + 20, 40)) \f$ for \f$ nev \f$ eigenpairs. Repeated eigenvalues (symmetric
  /// shapes) need a large enough subspace to come out with their full multiplicity.
  int krylov_dimension = 0;
  /// the maximum number of restarts of the Lanczos iteration
  int max_iterations = 1000;
  /// the relative tolerance on the eigenvalues
  double tolerance = 1e-10;
};

/*!
\ingroup PkgReebGraphRef
Eigenpairs of a discrete Laplacian, as computed by `compute_laplacian_eigenpairs()`.
*/
struct Laplacian_eigenpairs
{
  /// the computed eigenvalues in ascending order; the first is (numerically) 0, with a constant
  /// eigenvector, on a connected mesh
  std::vector<double> eigenvalues;
  /// the eigenvectors as columns, in the order of `eigenvalues`; row `i` is the vertex of index `i`.
  /// They are \f$ B \f$-orthonormal (\f$ U^T B U = I \f$; \f$ B = I \f$ for `Laplacian_eigenproblem::uniform`),
  /// and each has its entry of largest magnitude positive (the first such entry on ties).
  Eigen::MatrixXd eigenvectors;
  /// the shift used
  double sigma = 0.;
  /// the Krylov subspace dimension used
  int krylov_dimension = 0;
  /// the number of Lanczos restarts that were needed
  int iterations = 0;
};

/*!
\ingroup PkgReebGraphRef
What `compute_laplacian_eigenfunction()` reports.
*/
struct Laplacian_eigenfunction_result
{
  /// all computed eigenvalues in ascending order: \f$ \lambda_0 \approx 0, \lambda_1, \dots, \lambda_{k+1} \f$
  /// (\f$ \lambda_{k+1} \f$ is computed to detect repeated eigenvalues; it is missing when `k = num_vertices(tm) - 2`)
  std::vector<double> eigenvalues;
  /// \f$ \lambda_k \f$, the eigenvalue of the function written to the map
  double eigenvalue = 0.;
  /// whether \f$ \lambda_k \f$ is numerically repeated (relative gap below \f$ 10^{-6} \f$ to
  /// \f$ \lambda_{k-1} \f$ or \f$ \lambda_{k+1} \f$); the eigenfunction is then an arbitrary, though
  /// reproducible, member of its eigenspace, and the Reeb graph depends on that choice.
  bool repeated = false;
  /// the shift used
  double sigma = 0.;
  /// the Krylov subspace dimension used
  int krylov_dimension = 0;
};

namespace Reeb_graph_functions_internal {

// y = (A - sigma B)^{-1} x with one sparse LDLT factorization; the operation type that
// Spectra's shift-invert solvers expect (rows(), cols(), set_shift(), perform_op()).
class Ldlt_shift_invert_op
{
public:
  typedef double Scalar;

  Ldlt_shift_invert_op(const Sparse_matrix& A, const Eigen::VectorXd& b_diagonal)
    : A_(A), b_(b_diagonal)
  {}

  Eigen::Index rows() const { return A_.rows(); }
  Eigen::Index cols() const { return A_.cols(); }

  void set_shift(double sigma)
  {
    Sparse_matrix M = A_;
    for(Eigen::Index i = 0; i < M.rows(); ++i) M.coeffRef(i, i) -= sigma * b_[i];
    ldlt_.compute(M);
    if(ldlt_.info() != Eigen::Success)
      throw Reeb_graph_error("the sparse LDLT factorization of L - sigma B failed");
  }

  void perform_op(const double* x_in, double* y_out) const
  {
    Eigen::Map<const Eigen::VectorXd> x(x_in, A_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, A_.rows());
    y.noalias() = ldlt_.solve(x);
  }

private:
  const Sparse_matrix& A_;
  const Eigen::VectorXd& b_;
  Eigen::SimplicialLDLT<Sparse_matrix> ldlt_;
};

// y = B x for a diagonal B.
class Diagonal_op
{
public:
  typedef double Scalar;
  explicit Diagonal_op(const Eigen::VectorXd& d) : d_(d) {}
  Eigen::Index rows() const { return d_.size(); }
  Eigen::Index cols() const { return d_.size(); }
  void perform_op(const double* x_in, double* y_out) const
  {
    for(Eigen::Index i = 0; i < d_.size(); ++i) y_out[i] = d_[i] * x_in[i];
  }

private:
  const Eigen::VectorXd& d_;
};

// Diagonal mass matrix, by vertex index.
template <class TriangleMesh, class VertexIndexMap>
Eigen::VectorXd mass_diagonal(const TriangleMesh& tm, VertexIndexMap vim, const std::vector<Double_point>& pts,
                              Mass_matrix mass)
{
  Eigen::VectorXd B = Eigen::VectorXd::Zero(Eigen::Index(pts.size()));
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const std::size_t c[3] = { std::size_t(get(vim, source(h, tm))), std::size_t(get(vim, target(h, tm))),
                               std::size_t(get(vim, target(next(h, tm), tm))) };
    const Double_point& p0 = pts[c[0]];
    const Double_point& p1 = pts[c[1]];
    const Double_point& p2 = pts[c[2]];
    const double area = std::sqrt(CGAL::cross_product(p1 - p0, p2 - p0).squared_length()) / 2.;
    if(mass == Mass_matrix::lumped) {
      for(int k = 0; k < 3; ++k) B[Eigen::Index(c[k])] += area / 3.;
      continue;
    }
    // mixed Voronoi area (Meyer et al. 2003). CGAL 5.5's Weights::mixed_voronoi_area() gives half
    // the area to every corner of an obtuse triangle, so it is not used here.
    const Double_point* p[3] = { &p0, &p1, &p2 };
    int obtuse = -1;
    for(int k = 0; k < 3; ++k)
      if((*p[(k + 1) % 3] - *p[k]) * (*p[(k + 2) % 3] - *p[k]) < 0) obtuse = k;
    for(int k = 0; k < 3; ++k) {
      double a;
      if(obtuse < 0) {
        // |p_k p_{k+1}|^2 cot(angle at p_{k+2}) + |p_k p_{k+2}|^2 cot(angle at p_{k+1}), over 8
        const Double_point& q = *p[(k + 1) % 3];
        const Double_point& r = *p[(k + 2) % 3];
        a = ((q - *p[k]).squared_length() * cotangent_at(*p[k], r, q)
           + (r - *p[k]).squared_length() * cotangent_at(*p[k], q, r)) / 8.;
      }
      else
        a = (k == obtuse) ? area / 2. : area / 4.;
      B[Eigen::Index(c[k])] += a;
    }
  }
  return B;
}

inline void canonical_sign(Eigen::MatrixXd& U)
{
  for(Eigen::Index j = 0; j < U.cols(); ++j) {
    Eigen::Index best = 0;
    for(Eigen::Index i = 1; i < U.rows(); ++i)
      if(std::abs(U(i, j)) > std::abs(U(best, j))) best = i;
    if(U(best, j) < 0) U.col(j) = -U.col(j);
  }
}

template <class TriangleMesh, class NamedParameters>
Laplacian_eigenpairs eigenpairs(const TriangleMesh& tm, std::size_t nev, const Laplacian_eigen_options& options,
                                const NamedParameters& np, const char* function,
                                std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>* by_index_out)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Geom_traits;

  const Geom_traits gt = choose_parameter<Geom_traits>(get_parameter(np, internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(vertex_point, tm));
  const auto vim = get_initialized_vertex_index_map(tm, np);
  const auto by_index = vertices_by_index(tm, vim, function);
  const bool cot = options.problem == Laplacian_eigenproblem::cotangent;
  check_mesh_for_laplacian(tm, vpm, vim, gt, cot ? Laplacian_weights::cotangent : Laplacian_weights::uniform,
                           function);
  const std::size_t n = by_index.size();
  if(nev + 1 > n) {
    std::ostringstream os;
    os << nev << " eigenpairs requested, but a mesh with " << n << " vertices allows at most " << (n > 0 ? n - 1 : 0);
    fail(function, os.str());
  }
  if(!(options.sigma <= 0.) || !std::isfinite(options.sigma))
    fail(function, "the shift sigma must be negative (or 0 for the automatic choice)");
  if(options.krylov_dimension != 0 &&
     (std::size_t(std::max(options.krylov_dimension, 0)) <= nev || std::size_t(options.krylov_dimension) > n)) {
    std::ostringstream os;
    os << "the Krylov dimension must be in (" << nev << ", " << n << "] (or 0 for the automatic choice)";
    fail(function, os.str());
  }
  if(options.max_iterations <= 0 || !(options.tolerance > 0.))
    fail(function, "max_iterations and tolerance must be positive");

  const std::vector<Double_point> pts = double_points(vpm, by_index);
  const std::vector<Triplet> lt =
      laplacian_triplets(tm, vim, pts, cot ? Laplacian_weights::cotangent : Laplacian_weights::uniform, function);
  Sparse_matrix L(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  L.setFromTriplets(lt.begin(), lt.end());
  const Eigen::VectorXd B = cot ? mass_diagonal(tm, vim, pts, options.mass) : Eigen::VectorXd::Ones(Eigen::Index(n));
  for(Eigen::Index i = 0; i < B.size(); ++i)
    if(!(B[i] > 0.) || !std::isfinite(B[i])) {
      std::ostringstream os;
      os << "the mass of vertex " << i << " is not positive";
      fail(function, os.str());
    }

  Laplacian_eigenpairs res;
  res.sigma = options.sigma;
  if(res.sigma == 0.)
    res.sigma = -1e-3 * L.diagonal().sum() / (double(n) * B.sum());
  res.krylov_dimension = options.krylov_dimension;
  if(res.krylov_dimension == 0)
    res.krylov_dimension = int(std::min<std::size_t>(n, std::max<std::size_t>(2 * nev + 20, 40)));

  try {
    Ldlt_shift_invert_op op(L, B);
    Diagonal_op Bop(B);
    Spectra::SymGEigsShiftSolver<Ldlt_shift_invert_op, Diagonal_op, Spectra::GEigsMode::ShiftInvert>
        es(op, Bop, Eigen::Index(nev), Eigen::Index(res.krylov_dimension), res.sigma);
    es.init();
    const Eigen::Index nconv = es.compute(Spectra::SortRule::LargestMagn, options.max_iterations,
                                          options.tolerance, Spectra::SortRule::SmallestAlge);
    if(es.info() != Spectra::CompInfo::Successful || nconv < Eigen::Index(nev)) {
      std::ostringstream os;
      os << "the eigensolver did not converge (" << nconv << " of " << nev << " eigenpairs after "
         << es.num_iterations() << " restarts; try a larger Krylov dimension)";
      fail(function, os.str());
    }
    res.iterations = int(es.num_iterations());
    const Eigen::VectorXd lambda = es.eigenvalues();
    res.eigenvalues.assign(lambda.data(), lambda.data() + lambda.size());
    res.eigenvectors = es.eigenvectors();
  }
  catch(const Reeb_graph_error& e) {
    const std::string what = e.what();
    if(what.compare(0, std::string(function).size(), function) == 0) throw;
    fail(function, what);
  }
  catch(const std::exception& e) {
    fail(function, std::string("the eigensolver failed (") + e.what() + ")");
  }
  canonical_sign(res.eigenvectors);
  if(by_index_out) *by_index_out = by_index;
  return res;
}

} // namespace Reeb_graph_functions_internal

/*!
\ingroup PkgReebGraphRef

\brief computes the `number_of_eigenpairs` smallest eigenvalues and their eigenvectors of the
discrete Laplacian of `tm` (paper, problem Pb2), the trivial pair \f$ (0, \mathrm{const}) \f$ included.

For `Laplacian_eigenproblem::cotangent`, the generalized problem \f$ L_{cot} f = \lambda B f \f$
is solved, with \f$ L_{cot} \f$ the cotangent Laplacian (\f$ w_{ij} = (\cot\alpha_{ij} + \cot\beta_{ij})/2 \f$)
and \f$ B \f$ the diagonal mass matrix chosen in `options`; for `Laplacian_eigenproblem::uniform`,
the standard problem \f$ L f = \lambda f \f$ with the graph Laplacian. The solver is Spectra's
shift-invert Lanczos method (`Spectra::SymGEigsShiftSolver` in `ShiftInvert` mode) around a
negative shift \f$ \sigma \f$, with one sparse `Eigen::SimplicialLDLT` factorization of
\f$ L - \sigma B \f$. Spectra's start vector is seeded, so the result is the same on every call.

On a unit sphere the exact eigenvalues are \f$ l(l+1) \f$ with multiplicity \f$ 2l+1 \f$; such repeated
eigenvalues come out with an arbitrary, though reproducible, basis of their eigenspace.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh
\param number_of_eigenpairs how many eigenpairs to compute, between 1 and `num_vertices(tm) - 1`
\param options the discretization and solver options
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below

\cgalNamedParamsBegin
  \cgalParamNBegin{vertex_point_map}
    \cgalParamDescription{a property map associating points to the vertices of `tm`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `%Point_3` as value type}
    \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
    \cgalParamExtra{the matrices are computed from the coordinates converted to `double`}
  \cgalParamNEnd
  \cgalParamNBegin{vertex_index_map}
    \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
    \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
                   as key type and `std::size_t` as value type}
    \cgalParamDefault{an automatically indexed internal map}
    \cgalParamExtra{row `i` of the eigenvectors is the vertex of index `i`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{an instance of a geometric traits class}
    \cgalParamType{a class model of `Kernel`}
    \cgalParamDefault{a \cgal Kernel deduced from the point type, using `CGAL::Kernel_traits`}
    \cgalParamExtra{used for the exact test of degenerate (collinear) faces}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws CGAL::Reeb_graph_error if `tm` is empty, has a face that is not a triangle, a vertex on no
        face or (cotangent problem) a degenerate face; if `number_of_eigenpairs` or an option is
        out of range; or if the factorization or the eigensolver fails.
*/
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Laplacian_eigenpairs
compute_laplacian_eigenpairs(const TriangleMesh& tm, std::size_t number_of_eigenpairs,
                             const Laplacian_eigen_options& options = Laplacian_eigen_options(),
                             const NamedParameters& np = parameters::default_values())
{
  const char* fn = "compute_laplacian_eigenpairs";
  if(number_of_eigenpairs == 0)
    Reeb_graph_functions_internal::fail(fn, "the number of eigenpairs must be at least 1");
  return Reeb_graph_functions_internal::eigenpairs(tm, number_of_eigenpairs, options, np, fn,
      static_cast<std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>*>(nullptr));
}

/*!
\ingroup PkgReebGraphRef

\brief fills `f` with the `k`-th non-trivial eigenfunction of the discrete Laplacian of `tm`:
the eigenvector of \f$ \lambda_k \f$, where \f$ 0 \approx \lambda_0 \le \lambda_1 \le \dots \f$ (paper, problem Pb2).

`k = 1` gives the Fiedler vector, a function with few critical points that follows the longest
extent of the shape; higher `k` oscillate more and have more critical points. The eigenproblems
and the solver are those of `compute_laplacian_eigenpairs()`, which is called with `k + 2`
eigenpairs (`k + 1` when `k = num_vertices(tm) - 2`). The function is \f$ B \f$-normalized, with its value of largest magnitude positive.
On a mesh with \f$ c \f$ connected components the first \f$ c \f$ eigenvalues vanish.

\tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
\tparam VertexValueMap a model of `WritablePropertyMap` with
        `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key type and `double` as value type
\tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"

\param tm the triangle mesh
\param f the property map that receives the eigenfunction
\param k the index of the eigenfunction, between 1 and `num_vertices(tm) - 2`
\param options the discretization and solver options
\param np an optional sequence of \ref bgl_namedparameters "Named Parameters": the same as for `compute_laplacian_eigenpairs()`

\returns all computed eigenvalues, \f$ \lambda_k \f$ and whether it is repeated

\throws CGAL::Reeb_graph_error in the cases listed for `compute_laplacian_eigenpairs()`, and if
        `k` is out of range.
*/
template <class TriangleMesh, class VertexValueMap, class NamedParameters = parameters::Default_named_parameters>
Laplacian_eigenfunction_result
compute_laplacian_eigenfunction(const TriangleMesh& tm, VertexValueMap f, std::size_t k,
                                const Laplacian_eigen_options& options = Laplacian_eigen_options(),
                                const NamedParameters& np = parameters::default_values())
{
  namespace RGI = Reeb_graph_functions_internal;
  const char* fn = "compute_laplacian_eigenfunction";
  const std::size_t n = static_cast<std::size_t>(num_vertices(tm));
  if(k == 0 || k + 2 > n) {
    std::ostringstream os;
    os << "k = " << k << " is out of range: it must be between 1 and " << (n >= 3 ? n - 2 : 0)
       << " (number of vertices - 2)";
    RGI::fail(fn, os.str());
  }
  // one eigenpair more than needed, when the mesh allows it, to tell whether lambda_k is repeated
  const std::size_t nev = (k + 3 <= n) ? k + 2 : k + 1;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> by_index;
  const Laplacian_eigenpairs ep = RGI::eigenpairs(tm, nev, options, np, fn, &by_index);

  Laplacian_eigenfunction_result res;
  res.eigenvalues = ep.eigenvalues;
  res.eigenvalue = ep.eigenvalues[k];
  res.sigma = ep.sigma;
  res.krylov_dimension = ep.krylov_dimension;
  const double scale = (std::max)(std::abs(res.eigenvalue), 1e-300);
  res.repeated = std::abs(ep.eigenvalues[k] - ep.eigenvalues[k - 1]) < 1e-6 * scale
              || (k + 1 < ep.eigenvalues.size() && std::abs(ep.eigenvalues[k + 1] - ep.eigenvalues[k]) < 1e-6 * scale);
  for(std::size_t i = 0; i < by_index.size(); ++i)
    put(f, by_index[i], ep.eigenvectors(Eigen::Index(i), Eigen::Index(k)));
  return res;
}

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_LAPLACIAN_EIGENFUNCTIONS_H
