// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Default model of the `ReebGraphTraits` concept.

#ifndef CGAL_REEB_GRAPH_TRAITS_H
#define CGAL_REEB_GRAPH_TRAITS_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstddef>
#include <iterator>

namespace CGAL {

/*!
\ingroup PkgReebGraphRef

The default model of the concept `ReebGraphTraits`. It takes its number and
point types from a \cgal kernel and adds the comparison that defines the
strict vertex order (simulation of simplicity).

\tparam Kernel a \cgal kernel, for example
        `Exact_predicates_inexact_constructions_kernel` or
        `Exact_predicates_exact_constructions_kernel`.

\cgalModels `ReebGraphTraits`
*/
template <class Kernel>
class Reeb_graph_traits
{
public:
  /// The number type of points and function values.
  typedef typename Kernel::FT FT;
  /// The point type.
  typedef typename Kernel::Point_3 Point_3;

  /// Strict total order on vertices: by function value, ties broken by vertex index.
  /// Every comparison of the algorithm goes through this one predicate.
  struct Less_in_vertex_order
  {
    /// whether the vertex of value `fa` and index `ia` comes before the vertex of value `fb` and index `ib`
    template <class Value>
    bool operator()(const Value& fa, std::size_t ia, const Value& fb, std::size_t ib) const
    {
      if(fa < fb) return true;
      if(fb < fa) return false;
      return ia < ib;
    }
  };

  /// Point of the segment `[p, q]` where a linear function with values `fp`, `fq`
  /// at its ends takes the value `level`. For a flat edge (`fp == fq`), where every
  /// point has that value, the midpoint is returned, so the point stays inside the edge.
  struct Construct_point_at_level
  {
    /// the point of `[p, q]` at `level`
    Point_3 operator()(const Point_3& p, const FT& fp, const Point_3& q, const FT& fq,
                       const FT& level) const
    {
      typename Kernel::Construct_barycenter_3 barycenter;
      if(fp == fq)
        return within_box(barycenter(p, FT(1), q, FT(1)), p, q);
      FT t = (level - fp) / (fq - fp);   // weight of q
      if(!(t == t)) t = (level / 2 - fp / 2) / (fq / 2 - fp / 2);   // the differences overflowed
      if(!(t >= FT(0))) t = FT(0);                                   // also catches a NaN left
      if(t > FT(1)) t = FT(1);
      return within_box(barycenter(p, FT(1) - t, q, t), p, q);
    }

  private:
    // `r` with its coordinates clamped to the bounding box of `p` and `q`: near the largest
    // double, the weighted sum of two coordinates can round past it to infinity.
    static Point_3 within_box(const Point_3& r, const Point_3& p, const Point_3& q)
    {
      auto clamp = [](const FT& x, const FT& a, const FT& b) {
        const FT& low = (std::min)(a, b);
        const FT& high = (std::max)(a, b);
        return x < low ? low : (high < x ? high : x);
      };
      return Point_3(clamp(r.x(), p.x(), q.x()), clamp(r.y(), p.y(), q.y()), clamp(r.z(), p.z(), q.z()));
    }
  };

  /// Barycenter of a nonempty range of points.
  struct Construct_barycenter
  {
    /// the barycenter of `points`, a forward range of `Point_3`
    template <class PointRange>
    Point_3 operator()(const PointRange& points) const
    {
      // The sum, divided once: one division per coordinate, not one per point and coordinate.
      FT x(0), y(0), z(0);
      std::size_t n = 0;
      for(const Point_3& p : points) {
        x += p.x(); y += p.y(); z += p.z();
        ++n;
      }
      const FT k(static_cast<double>(n));
      if(CGAL::is_finite(x) && CGAL::is_finite(y) && CGAL::is_finite(z)) return Point_3(x / k, y / k, z / k);
      return running_mean(points);
    }

  private:
    // A sum of coordinates near the largest double overflows; a running mean does not. Nor does
    // its step, (c - mean) / k, but where c - mean does, as c / k - mean / k.
    template <class PointRange>
    static Point_3 running_mean(const PointRange& points)
    {
      FT x(0), y(0), z(0);
      std::size_t n = 0;
      auto step = [](FT& mean, const FT& c, const FT& k) {
        const FT d = (c - mean) / k;
        mean += CGAL::is_finite(d) ? d : c / k - mean / k;
      };
      for(const Point_3& p : points) {
        const FT k(static_cast<double>(++n));
        step(x, p.x(), k); step(y, p.y(), k); step(z, p.z(), k);
      }
      return Point_3(x, y, z);
    }
  };

  /// \name Access to Function Objects
  /// @{

  /// returns a `Less_in_vertex_order`
  Less_in_vertex_order less_in_vertex_order_object() const { return Less_in_vertex_order(); }
  /// returns a `Construct_point_at_level`
  Construct_point_at_level construct_point_at_level_object() const { return Construct_point_at_level(); }
  /// returns a `Construct_barycenter`
  Construct_barycenter construct_barycenter_object() const { return Construct_barycenter(); }
  /// @}
};

} // namespace CGAL

#endif // CGAL_REEB_GRAPH_TRAITS_H
