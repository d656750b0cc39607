#!/usr/bin/env bash
# Builds the tests and the examples with AddressSanitizer + UndefinedBehaviorSanitizer in a
# second build directory, build-asan, and runs ctest there. Any sanitizer report fails the
# test that shows it (UBSan halts on the first error, ASan also reports leaks).
#
#   scripts/sanitize.sh            (REEB_GRAPH_JOBS=N to build and test with N jobs, default nproc)
#
# Build type Debug with -O1 -g1: CGAL's assertions stay on, the code is fast enough for the
# tests, and line tables are enough for the stack traces. REEB_GRAPH_QUICK=1 makes the slowest
# tests (test_reeb_graph, test_reliability) use fewer random fields and smaller shared meshes.
#
# REEB_GRAPH_SANITIZE_FLAGS: extra compiler flags. CGAL 5.5's Eigen_sparse_matrix leaves
# m_is_symmetric uninitialized in its default constructor and swap() loads it, which UBSan
# reports ("load of value 199, which is not a valid value for type 'bool'") in the heat method
# behind compute_geodesic_distance_function (test_scalar_functions,
# example_geodesic_distance_example); REEB_GRAPH_SANITIZE_FLAGS=-fno-sanitize=bool turns that
# one check off.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-asan"
jobs="${REEB_GRAPH_JOBS:-$(nproc)}"
start=$(date +%s)
bash "$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
      -DCMAKE_CXX_FLAGS="${REEB_GRAPH_SANITIZE_FLAGS:-}" \
      -DREEB_GRAPH_SANITIZE=ON -DREEB_GRAPH_BUILD_TESTS=ON -DREEB_GRAPH_BUILD_EXAMPLES=ON >/dev/null
cmake --build "$build" -j"$jobs"
built=$(date +%s)
echo "sanitize.sh: built in $((built - start)) s"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export REEB_GRAPH_QUICK=1
status=0
(cd "$build" && ctest --output-on-failure -j"$jobs" --timeout 1200) || status=$?
echo "sanitize.sh: tests in $(( $(date +%s) - built )) s, total $(( $(date +%s) - start )) s"
exit "$status"
