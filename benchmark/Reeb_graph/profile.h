// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The --profile mode: only our builder on one mesh and function, in this process (for perf /
// valgrind: profile.sh), or with --child in a forked child per repeat; SPEC is torus:N,
// loop:NAME:LEVELS (Loop subdivision of a shared mesh) or a mesh file.

#ifndef REEB_GRAPH_BENCHMARK_PROFILE_H
#define REEB_GRAPH_BENCHMARK_PROFILE_H

#include "harness/options.h"

namespace bench {

// Returns the exit code of the program.
int run_profile(const Options& o);

} // namespace bench

#endif
