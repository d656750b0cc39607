// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one loop the package runs in parallel: independent work per index or range of indices.

#ifndef CGAL_REEB_GRAPH_INTERNAL_PARALLEL_H
#define CGAL_REEB_GRAPH_INTERNAL_PARALLEL_H

#include <CGAL/tags.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Reeb_graph_internal {

// Calls work(begin, end) on ranges that partition [0, n), with TBB when `ConcurrencyTag` is
// `Parallel_tag` (or `Parallel_if_available_tag` with TBB linked). `work` must only write what
// belongs to its range, or combine its results in an order-independent way.
template <class ConcurrencyTag, class Work>
void for_each_range(std::size_t n, const Work& work)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(!std::is_same<ConcurrencyTag, Sequential_tag>::value) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024),
                      [&](const tbb::blocked_range<std::size_t>& r) { work(r.begin(), r.end()); });
    return;
  }
#else
  static_assert(!std::is_same<ConcurrencyTag, Parallel_tag>::value,
                "Parallel_tag needs TBB (define CGAL_LINKED_WITH_TBB and link TBB::tbb)");
#endif
  work(std::size_t(0), n);
}

// Calls work(i) for every i in [0, n); `work` must only write what belongs to i.
template <class ConcurrencyTag, class Work>
void for_each_index(std::size_t n, const Work& work)
{
  for_each_range<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i != end; ++i) work(i);
  });
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
