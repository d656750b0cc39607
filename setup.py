# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Builds the extension reeb_graph._reeb_graph with the package's CMake build (target _reeb_graph,
REEB_GRAPH_BUILD_PYTHON=ON, for the Python running pip) straight into the directory setuptools
packs. Used by `pip install --no-build-isolation .`; see pyproject.toml. Everything is built in
build-python/, or in $REEB_GRAPH_SETUP_BUILD_DIR (the pip test of ctest keeps the source tree clean)."""

import os
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
BUILD_BASE = Path(os.environ.get("REEB_GRAPH_SETUP_BUILD_DIR", ROOT / "build-python"))
BUILD_BASE.mkdir(parents=True, exist_ok=True)   # egg_info needs it


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        package_dir = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        build_dir = Path(self.build_temp).resolve() / "cmake"
        configure = ["-DCMAKE_BUILD_TYPE=Release", "-DREEB_GRAPH_BUILD_PYTHON=ON", "-DREEB_GRAPH_BUILD_TESTS=OFF",
                     "-DREEB_GRAPH_BUILD_EXAMPLES=OFF", f"-DPython_EXECUTABLE={sys.executable}",
                     f"-DREEB_GRAPH_PYTHON_OUTPUT_DIR={package_dir}"]
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build_dir), *configure])
        subprocess.check_call(["cmake", "--build", str(build_dir), "--target", "_reeb_graph", "-j", jobs])


setup(packages=["reeb_graph"], package_dir={"": "python"},
      ext_modules=[CMakeExtension("reeb_graph._reeb_graph")], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": str(BUILD_BASE)}, "egg_info": {"egg_base": str(BUILD_BASE)}})
