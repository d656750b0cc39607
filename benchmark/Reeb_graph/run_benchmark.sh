#!/usr/bin/env bash
# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Configures (-DREEB_GRAPH_BUILD_BENCHMARK=ON), builds and runs the Reeb graph benchmark, and
# writes benchmark/Reeb_graph/results/{table.md,scaling.svg,raw.csv}.
#
#   benchmark/Reeb_graph/run_benchmark.sh [--quick] [more options of reeb_graph_benchmark]
#
# --quick: smaller meshes and budgets (about 2 minutes once built); without it the full run
# (about 45 minutes). Environment: REEB_GRAPH_BENCH_BUILD (build folder, default build-bench
# at the repository root), REEB_GRAPH_MESHES (folder of the shared .off meshes),
# REEB_GRAPH_BENCH_JOBS (make -j, default 1: the machine is shared),
# REEB_GRAPH_BENCH_REVISION (benchmark the package headers of this commit, e.g. HEAD, taken
# with git archive into the build folder, instead of the working tree's include/: useful
# while the headers are being edited).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${REEB_GRAPH_BENCH_BUILD:-$root/build-bench}"
jobs="${REEB_GRAPH_BENCH_JOBS:-1}"

mkdir -p "$build" "$here/results"
snapshot=""
rev="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "${REEB_GRAPH_BENCH_REVISION:-}" ]; then
  rev="$(git -C "$root" rev-parse --short "$REEB_GRAPH_BENCH_REVISION")"
  snapshot="$build/library-snapshot"
  new="$snapshot.new"
  rm -rf "$new" && mkdir -p "$new"
  git -C "$root" archive "$rev" include | tar -x -C "$new"
  # Replace the snapshot only when it changed, so that make does not rebuild for nothing.
  if [ -d "$snapshot" ] && diff -r -q "$snapshot" "$new" >/dev/null; then rm -rf "$new"
  else rm -rf "$snapshot" && mv "$new" "$snapshot"; fi
  snapshot="$snapshot/include"
elif ! git -C "$root" diff --quiet HEAD -- include 2>/dev/null; then
  rev="$rev + uncommitted changes in include/"
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DREEB_GRAPH_BUILD_BENCHMARK=ON \
      -DREEB_GRAPH_BUILD_TESTS=OFF -DREEB_GRAPH_BUILD_EXAMPLES=OFF \
      -DREEB_GRAPH_BENCHMARK_LIBRARY_INCLUDE="$snapshot" >"$build/benchmark-cmake.log"
grep -E "Reeb_graph benchmark" "$build/benchmark-cmake.log" || true
make -C "$build" -j"$jobs" reeb_graph_benchmark >"$build/benchmark-make.log" 2>&1 || {
  tail -40 "$build/benchmark-make.log"; exit 1; }

export REEB_GRAPH_REVISION="$rev"

args=(--out "$here/results")
if [ -n "${REEB_GRAPH_MESHES:-}" ]; then args+=(--data "$REEB_GRAPH_MESHES"); fi
exec "$build/benchmark/Reeb_graph/reeb_graph_benchmark" "${args[@]}" "$@"
