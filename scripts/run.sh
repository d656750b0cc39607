#!/usr/bin/env bash
# The main job: install what is missing, build the reeb_graph tool, run it on the bundled
# mesh. Extra arguments go to reeb_graph (e.g. a mesh file and --json -).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bash "$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DREEB_GRAPH_BUILD_TESTS=OFF >/dev/null
cmake --build "$root/build" --target reeb_graph -j"$(nproc)"
"$root/build/examples/Reeb_graph/reeb_graph" "$@"
