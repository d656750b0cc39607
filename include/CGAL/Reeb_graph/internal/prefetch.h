// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reads ahead of loops that visit scattered places: the nodes and arcs of a noisy function's
// graph lie all over the mesh and its arrays.

#ifndef CGAL_REEB_GRAPH_INTERNAL_PREFETCH_H
#define CGAL_REEB_GRAPH_INTERNAL_PREFETCH_H

namespace CGAL {
namespace Reeb_graph_internal {

// Asks the cache for what a loop will read a few steps later, where the compiler can.
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

} // namespace Reeb_graph_internal
} // namespace CGAL

#endif
