// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measurement of our graph, shared by the sections: Reeb_graph_builder construction +
// call (= what compute_reeb_graph does), its per-step times, peak memory, the graph's size and
// optionally its signature (node and arc vertex ids, to compare graphs across processes).
// Instantiated once, in graph_job.cpp: the builder is the slowest code to compile.

#ifndef REEB_GRAPH_BENCHMARK_GRAPH_JOB_H
#define REEB_GRAPH_BENCHMARK_GRAPH_JOB_H

#include "child_process.h"
#include "meshes.h"

#include <CGAL/Reeb_graph/Reeb_graph_types.h>
#include <CGAL/tags.h>

#include <string>

namespace bench {

typedef CGAL::Reeb_graph<Mesh> Graph;

// The sorted input vertex ids of the nodes, and the sorted arcs as pairs of them.
std::string signature_nodes(const Graph& rg);
std::string signature_arcs(const Graph& rg);

// "all_saddles", "loop_saddles" or "automatic".
const char* path_name(CGAL::Reeb_graph_contouring c);

// The graph path `contouring` (automatic: the builder's choice). Reports cpu, page_faults,
// peak_kb, setup, the step times of both paths, seconds, path (the one taken), saddles,
// traced_saddles, nodes, arcs, loops, saddle_nodes, contours and L (of the contours traced);
// cut_vertices and cut_faces when `whole_cut_size` (the cut along all the critical contours,
// made on demand after the timing: as big as their length); sig_nodes and sig_arcs when
// `signature`.
template <class ConcurrencyTag = CGAL::Sequential_tag>
void job_ours(const Mesh& mesh, Scalar_map f, bool signature, Kv& kv, bool whole_cut_size = true,
              CGAL::Reeb_graph_contouring contouring = CGAL::Reeb_graph_contouring::automatic);

// The result alone: a Graph of `nodes` nodes and `arcs` arcs, each embedded by three points,
// made as the builder makes its output (the nodes reserved, then the arcs one by one), with
// nothing computed. What the result of such a graph costs, whatever computes it. Reports seconds.
void job_output_alone(std::size_t nodes, std::size_t arcs, Kv& kv);

extern template void job_ours<CGAL::Sequential_tag>(const Mesh&, Scalar_map, bool, Kv&, bool,
                                                    CGAL::Reeb_graph_contouring);
extern template void job_ours<CGAL::Parallel_if_available_tag>(const Mesh&, Scalar_map, bool, Kv&, bool,
                                                               CGAL::Reeb_graph_contouring);

} // namespace bench

#endif
