#!/usr/bin/env bash
# Builds the libFuzzer target fuzz_reeb_graph.cpp (clang, -O1 -g, ASan + UBSan + libFuzzer)
# and runs it, one job, for MINUTES minutes (default 1).
#
#   test/Reeb_graph/fuzz/run_fuzzer.sh [MINUTES]
#
# New corpus units go to the work directory ($REEB_GRAPH_FUZZ_WORK, default build-fuzz/ at the
# root of the repository, ignored by git); the seed corpus (corpus/ here) is only read.
# Crashes, leaks, timeouts and out-of-memory inputs go to findings/ here, named by libFuzzer
# (crash-<sha1>, leak-..., timeout-..., oom-...). Replay one with
#   build-fuzz/fuzz_reeb_graph test/Reeb_graph/fuzz/findings/crash-...
# Environment: CXX (default clang++), REEB_GRAPH_FUZZ_WORK, FUZZ_FLAGS (extra libFuzzer flags).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
minutes="${1:-1}"
work="${REEB_GRAPH_FUZZ_WORK:-$root/build-fuzz}"
cxx="${CXX:-clang++}"
case "$cxx" in *clang*) ;; *) cxx=clang++ ;; esac   # libFuzzer needs clang
mkdir -p "$work/corpus" "$here/findings"

binary="$work/fuzz_reeb_graph"
sources=("$here/fuzz_reeb_graph.cpp" "$root"/include/CGAL/*.h "$root"/include/CGAL/Reeb_graph/*.h
         "$root"/include/CGAL/Reeb_graph/*/*.h "$root/test/Reeb_graph/include/reference_reeb_graph.h")
rebuild=0
[ -x "$binary" ] || rebuild=1
for s in "${sources[@]}"; do [ "$s" -nt "$binary" ] && rebuild=1; done
if [ "$rebuild" = 1 ]; then
  echo "building $binary"
  start=$(date +%s)
  "$cxx" -std=c++17 -O1 -g -fno-omit-frame-pointer \
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$root/include" -I"$root/test/Reeb_graph/include" -I/usr/include/eigen3 \
    "$here/fuzz_reeb_graph.cpp" -o "$binary.tmp" -lgmp -lmpfr
  mv "$binary.tmp" "$binary"
  echo "built in $(( $(date +%s) - start )) s"
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
seconds=$(awk "BEGIN { printf \"%d\", $minutes * 60 }")
echo "fuzzing for $seconds s (work dir $work, findings in $here/findings)"
# -jobs/-workers are not used: one process, the machine is shared
# shellcheck disable=SC2086
"$binary" -max_len=4096 -timeout=10 -max_total_time="$seconds" -print_final_stats=1 \
  -dict="$here/reeb_graph.dict" -artifact_prefix="$here/findings/" ${FUZZ_FLAGS:-} \
  "$work/corpus" "$here/corpus"
