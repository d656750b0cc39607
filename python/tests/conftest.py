# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Fixtures: the reeb_graph command-line tool (the C++ API the module is compared with)."""

import json
import os
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.dirname(__file__))   # meshes.py
from meshes import write_off  # noqa: E402


@pytest.fixture(scope="session")
def tool():
    """The path of the reeb_graph tool, from REEB_GRAPH_TOOL (set by ctest, which also sets
    REEB_GRAPH_REQUIRE_TOOL=1 so that the comparisons cannot be skipped there)."""
    path = os.environ.get("REEB_GRAPH_TOOL")
    if not path or not os.access(path, os.X_OK):
        if os.environ.get("REEB_GRAPH_REQUIRE_TOOL") == "1":
            pytest.fail(f"REEB_GRAPH_TOOL={path!r} is not an executable reeb_graph tool")
        pytest.skip("REEB_GRAPH_TOOL is not set: no comparison with the C++ tool")
    return path


@pytest.fixture
def tool_graph(tool, tmp_path):
    """tool_graph(V, F, spec, *options): the tool's JSON graph of `--function spec` on (V, F)."""
    def run(V, F, spec, *options):
        mesh, graph = tmp_path / "mesh.off", tmp_path / "graph.json"
        write_off(mesh, V, F)
        subprocess.run([tool, str(mesh), "--function", spec, "--json", str(graph), *options],
                       check=True, capture_output=True, text=True)
        with open(graph) as f:
            return json.load(f)
    return run
