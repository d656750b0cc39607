#!/usr/bin/env bash
# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Where the time goes, per step of the builder: perf (Debian's linux-perf) samples the
# benchmark's --profile mode with DWARF call stacks, and profile_report.py attributes every
# sample to a step (setup, order, classify, trace, cut, patches, assemble) and to the function
# that was running. Run run_benchmark.sh once first (it builds the benchmark).
#
#   benchmark/Reeb_graph/profile.sh SPEC [smooth|noisy|pruned] [repeats] [automatic|all_saddles|loop_saddles]
#       e.g. torus:1000000 noisy 3 loop_saddles
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${REEB_GRAPH_BENCH_BUILD:-$root/build-bench}"
spec="${1:-torus:1000000}"; fn="${2:-smooth}"; rep="${3:-3}"; contouring="${4:-automatic}"
exe="$build/benchmark/Reeb_graph/reeb_graph_benchmark"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
perf record -q -F 400 --call-graph dwarf,16384 -o "$tmp/perf.data" \
  "$exe" --profile "$spec" --function "$fn" --repeat "$rep" --contouring "$contouring"
perf script -i "$tmp/perf.data" -F comm,ip,sym 2>/dev/null | python3 "$here/profile_report.py" --top ${TOP:-6}
