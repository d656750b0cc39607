#!/usr/bin/env bash
# Builds and runs all tests (ctest) and builds the manual (doxygen, zero warnings),
# installing what is missing first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh" doxygen
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DREEB_GRAPH_BUILD_TESTS=ON >/dev/null
cmake --build "$root/build" -j"$(nproc)"
# The manual: the doc target fails on any doxygen warning.
cmake --build "$root/build" --target doc
cd "$root/build" && ctest --output-on-failure -j"$(nproc)"
