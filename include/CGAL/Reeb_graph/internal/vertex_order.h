// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 of the data flow: one strict total order on the vertices.

#ifndef CGAL_REEB_GRAPH_INTERNAL_VERTEX_ORDER_H
#define CGAL_REEB_GRAPH_INTERNAL_VERTEX_ORDER_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// Simulation of simplicity: vertices are ordered by (f(v), index(v)). Every comparison of the
// algorithm uses this order, so ties never reach the combinatorics. A vertex inserted on the
// contour of saddle s is compared through its key vertex s: it sits exactly at s's level.
template <class Value, class Traits>
class Vertex_order
{
public:
  typedef Value value_type;

  // Copies the values of `f` (read once, never written) into an array indexed like `vertices`.
  template <class VertexDescriptors, class VertexScalarMap>
  void assign(const VertexDescriptors& vertices, VertexScalarMap f)
  {
    values_.resize(vertices.size());
    for(std::size_t i = 0; i < vertices.size(); ++i) {
      const Value x = get(f, vertices[i]);
      if(!is_finite(x)) {
        std::ostringstream os;
        os << "the scalar function is not finite at vertex " << i << " (value " << x << ")";
        throw Reeb_graph_error(os.str());
      }
      values_[i] = x;
    }
  }

  std::size_t size() const { return values_.size(); }
  const Value& value(std::size_t i) const { return values_[i]; }
  const std::vector<Value>& values() const { return values_; }

  bool less(std::size_t a, std::size_t b) const { return less_(values_[a], a, values_[b], b); }
  // The traits' predicate itself, on (value, index) pairs.
  const typename Traits::Less_in_vertex_order& less_in_vertex_order() const { return less_; }

private:
  template <class T>
  static bool is_finite(const T& x)
  {
    if constexpr(std::is_floating_point<T>::value) return std::isfinite(x);
    else return x == x;   // exact number types are finite; NaN-like values fail self-equality
  }

  std::vector<Value> values_;
  typename Traits::Less_in_vertex_order less_;
};

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
