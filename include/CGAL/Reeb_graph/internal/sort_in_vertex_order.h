// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertices sorted in the vertex order (value, then the traits' tie-break), for the sweeps
// of the pruning and of the loop-saddle graph.

#ifndef CGAL_REEB_GRAPH_INTERNAL_SORT_IN_VERTEX_ORDER_H
#define CGAL_REEB_GRAPH_INTERNAL_SORT_IN_VERTEX_ORDER_H

#include <CGAL/Reeb_graph/internal/prefetch.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Reeb_graph_internal {

// The indices of `values` in the order `less`, into `sorted`. `less` must order by value first
// (the sweeps and floods rely on it): the indices are put into about n/4 buckets by value, each
// bucket is sorted with `less`, and the buckets' boundaries are checked: false when `less`
// disagrees with the values. Values that cannot be bucketed (all equal, or a range that
// overflows) are sorted with `less` alone. Sorting indices, not (value, index) pairs, writes a
// quarter of the bytes, and the values stay in place (they fit a cache better).
template <class Less>
bool sort_indices_by_value(const std::vector<double>& values, const Less& less, std::vector<std::uint32_t>& sorted)
{
  const std::size_t n = values.size();
  auto before = [&](std::uint32_t a, std::uint32_t b) { return less(values[a], a, values[b], b); };
  sorted.resize(n);
  if(n == 0) return true;
  const auto range = std::minmax_element(values.begin(), values.end());
  const double low = *range.first;
  const std::size_t buckets = n / 4 + 1;
  const double scale = double(buckets) / (*range.second - low);
  if(!(scale > 0 && scale < std::numeric_limits<double>::infinity())) {
    std::iota(sorted.begin(), sorted.end(), std::uint32_t(0));
    std::sort(sorted.begin(), sorted.end(), before);
    return true;
  }
  auto bucket = [&](double v) { return (std::min)(std::size_t((v - low) * scale), buckets - 1); };
  std::vector<std::uint32_t> end(buckets, 0);   // of each bucket, then (once filled) its start
  for(double v : values) ++end[bucket(v)];
  std::partial_sum(end.begin(), end.end(), end.begin());
  for(std::size_t i = n; i-- > 0;) sorted[--end[bucket(values[i])]] = std::uint32_t(i);
  // Each bucket is sorted with `less`, so the whole is sorted when each bucket's first index
  // comes after the one before it (which was sorted just before, and is still in the cache).
  // The values of the indices a few buckets later are asked for in advance.
  for(std::size_t b = 0, ahead = 0; b < buckets; ++b) {
    for(const std::size_t to = (std::min)(n, std::size_t(end[b]) + 48); ahead < to; ++ahead) prefetch(&values[sorted[ahead]]);
    std::uint32_t *first = sorted.data() + end[b], *last = sorted.data() + (b + 1 < buckets ? end[b + 1] : n);
    if(last - first > 16) {   // clustered values: one bucket can hold most of them
      std::sort(first, last, before);
    } else {
      for(std::uint32_t* i = first + 1; i < last; ++i) {   // a bucket usually holds a few indices
        const std::uint32_t x = *i;
        std::uint32_t* j = i;
        for(; j != first && before(x, j[-1]); --j) *j = j[-1];
        *j = x;
      }
    }
    if(first != last && first != sorted.data() && before(*first, first[-1])) return false;
  }
  return true;
}

// The vertices of `order` (a `Vertex_order`) from first to last: by buckets of double values,
// else, or when the traits' order is not by value first, by one comparison sort.
template <class Order>
std::vector<std::uint32_t> vertices_in_order(const Order& order)
{
  std::vector<std::uint32_t> sorted;
  if constexpr(std::is_same<typename Order::value_type, double>::value)
    if(sort_indices_by_value(order.values(), order.less_in_vertex_order(), sorted)) return sorted;
  sorted.resize(order.size());
  std::iota(sorted.begin(), sorted.end(), std::uint32_t(0));
  std::sort(sorted.begin(), sorted.end(), [&order](std::uint32_t a, std::uint32_t b) { return order.less(a, b); });
  return sorted;
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
