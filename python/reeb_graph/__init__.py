# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reeb graphs of scalar functions on triangle meshes, by minimal contouring (the CGAL-style
C++ package Reeb_graph), on NumPy arrays::

    import reeb_graph
    V, F = reeb_graph.read_mesh("mesh.off")
    f = reeb_graph.height(V, F, (0.3, 0.5, 0.81))
    g = reeb_graph.compute(V, F, f)
    print(g.nodes.type, g.arcs.source, g.arcs.target, g.loops)
"""

from . import _reeb_graph
from .api import (CONTOURINGS, ReebGraphError, compute, eigenfunction, geodesic, harmonic, height, read_mesh,
                  segmentation)
from .graph import NODE_TYPES, Arcs, CriticalLoop, Nodes, ReebGraph, Segmentation

#: Whether eigenfunction() is available (the module was built with the Spectra library).
HAS_SPECTRA = bool(_reeb_graph.has_spectra)
#: Whether the C++ computation runs its classification and tracing in parallel (TBB).
HAS_TBB = bool(_reeb_graph.has_tbb)

__all__ = ["read_mesh", "height", "geodesic", "harmonic", "eigenfunction", "compute", "segmentation",
           "ReebGraph", "Nodes", "Arcs", "Segmentation", "CriticalLoop", "ReebGraphError",
           "NODE_TYPES", "CONTOURINGS", "HAS_SPECTRA", "HAS_TBB"]
