#!/usr/bin/env bash
# Builds the tests and the examples with AddressSanitizer + UndefinedBehaviorSanitizer in a
# second build directory, build-asan, and runs ctest there. Any sanitizer report fails the
# test that shows it (UBSan halts on the first error, ASan also reports leaks).
#
#   scripts/sanitize.sh            everything: the 8 test programs and all example programs
#   scripts/sanitize.sh tests      the 8 test programs and the reeb_graph tool (which
#                                  test_reliability runs, and example_reeb_graph): what CI runs,
#                                  the other examples run in the normal build only
#
# Environment: REEB_GRAPH_JOBS=N (build and test jobs, default nproc), REEB_GRAPH_SANITIZE_BUILD
# (the build directory, default build-asan), REEB_GRAPH_SANITIZE_FLAGS (extra compiler flags).
#
# The Python module is not built here: an ASan extension needs the sanitizer runtime preloaded
# into the Python interpreter; the normal build (scripts/test.sh) tests it.
#
# Build type Debug with -O1 -g1: CGAL's assertions stay on, the code is fast enough for the
# tests, and line tables are enough for the stack traces. REEB_GRAPH_QUICK=1 makes the slowest
# tests (test_reeb_graph, test_reliability) use fewer random fields and smaller shared meshes.
# -D_GLIBCXX_SANITIZE_VECTOR=1 makes ASan see reads past size() inside a vector's capacity
# (container-overflow), the way CGAL 5.5's OFF reader overflowed on colors.
#
# One known finding in CGAL, suppressed: CGAL 5.5's Eigen_sparse_matrix leaves m_is_symmetric
# uninitialized in its default constructor and swap() loads it ("load of value 199, which is
# not a valid value for type 'bool'", a different value each run, sometimes none) in the heat
# method behind compute_geodesic_distance_function (test_scalar_functions,
# example_geodesic_distance_example). Only the bool check is recoverable
# (-fsanitize-recover=bool), and scripts/ubsan_suppressions.txt suppresses it in
# std::swap<bool> alone (the frame UBSan matches); any other invalid bool load still halts.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
scope="${1:-all}"
case "$scope" in all|tests) ;; *) echo "usage: $0 [all|tests]" >&2; exit 2 ;; esac
build="${REEB_GRAPH_SANITIZE_BUILD:-$root/build-asan}"
jobs="${REEB_GRAPH_JOBS:-$(nproc)}"
start=$(date +%s)
bash "$root/scripts/install_dependencies.sh" ninja-build
# Ninja: CMake's Makefiles build the targets named on the command line one after the other
# (.NOTPARALLEL), which leaves a core idle with one source file a target
if [ -f "$build/CMakeCache.txt" ] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$build/CMakeCache.txt"; then
  grep -q -e '^REEB_GRAPH_SANITIZE:BOOL=ON$' -e '^CMAKE_CXX_FLAGS:STRING=-fsanitize=address' "$build/CMakeCache.txt" ||
    { echo "sanitize.sh: $build is not a sanitizer build directory" >&2; exit 2; }
  rm -rf "$build"   # an older sanitizer build made with Makefiles
fi
# The flags are given here, not by the REEB_GRAPH_SANITIZE option, whose
# -fno-sanitize-recover=undefined would come after -fsanitize-recover=bool and win.
sanitize="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -fsanitize-recover=bool"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
      -DCMAKE_CXX_FLAGS="$sanitize -D_GLIBCXX_SANITIZE_VECTOR=1 ${REEB_GRAPH_SANITIZE_FLAGS:-}" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DREEB_GRAPH_SANITIZE=OFF -DREEB_GRAPH_BUILD_TESTS=ON -DREEB_GRAPH_BUILD_EXAMPLES=ON \
      -DREEB_GRAPH_BUILD_PYTHON=OFF >/dev/null
select='.'
if [ "$scope" = tests ]; then
  # the test programs by their ctest names (test_*), and the tool
  mapfile -t targets < <(cd "$build" && ctest -N | sed -n 's/^ *Test *#[0-9]*: \(test_[A-Za-z0-9_]*\)$/\1/p')
  [ ${#targets[@]} -gt 0 ] || { echo "sanitize.sh: no test programs found" >&2; exit 1; }
  select="^($(IFS='|'; echo "${targets[*]}")|example_reeb_graph)\$"
  cmake --build "$build" -j"$jobs" --target "${targets[@]}" reeb_graph
else
  cmake --build "$build" -j"$jobs"
fi
built=$(date +%s)
# CPU seconds of the finished child processes so far, into $cpu_s (wall time depends on the
# machine's load). `times` must run in this shell: in a pipe or $(...) it sees a subshell.
cpu() {
  times > "$build/.times"
  cpu_s=$(tail -1 "$build/.times" | awk '{ t = 0; for(i = 1; i <= 2; ++i) { split($i, a, /[ms]/); t += a[1] * 60 + a[2] } printf "%d", t }')
}
cpu; build_cpu=$cpu_s
echo "sanitize.sh ($scope): built in $((built - start)) s (CPU $build_cpu s)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$root/scripts/ubsan_suppressions.txt"
export REEB_GRAPH_QUICK=1
status=0
(cd "$build" && ctest --output-on-failure -j"$jobs" --timeout 1200 -R "$select") || status=$?
cpu
echo "sanitize.sh ($scope): tests in $(( $(date +%s) - built )) s (CPU $(( cpu_s - build_cpu )) s), total $(( $(date +%s) - start )) s"
exit "$status"
