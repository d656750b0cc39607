#!/usr/bin/env bash
# Builds and runs all tests (ctest), installing what is missing first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DREEB_GRAPH_BUILD_TESTS=ON >/dev/null
cmake --build "$root/build" -j"$(nproc)"
cd "$root/build" && ctest --output-on-failure -j"$(nproc)"
