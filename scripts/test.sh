#!/usr/bin/env bash
# Builds and runs all tests (ctest: the C++ tests, the examples, the install and find_package
# test, the Python module's pytest suite, also through pip) and builds the manual (doxygen,
# zero warnings), installing what is missing first.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh" doxygen python3-pytest python3-networkx python3-matplotlib
# Debian's Python, which has the python3-* modules (another python3 may come first on PATH)
python=/usr/bin/python3
[ -x "$python" ] || python="$(command -v python3)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DREEB_GRAPH_BUILD_TESTS=ON \
      -DREEB_GRAPH_BUILD_PYTHON=ON -DPython_EXECUTABLE="$python" >/dev/null
cmake --build "$root/build" -j"$(nproc)"
# The manual: the doc target fails on any doxygen warning.
cmake --build "$root/build" --target doc
cd "$root/build" && ctest --output-on-failure -j"$(nproc)"
