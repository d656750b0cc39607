# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The functions of the reeb_graph module: NumPy arrays in, the C++ package's results out.

A mesh is ``(V, F)``: V an (n, 3) array of real numbers (row i is vertex i), F an (m, 3)
array of vertex indices (one triangle per row; the triangles must form an oriented manifold
surface, possibly with border and several components). Bad input raises
:class:`ReebGraphError`, a ``ValueError``, with the package's message. The GIL is released
while the C++ code runs.
"""

import math
import numbers

import numpy as np

from . import _reeb_graph
from .graph import NODE_TYPES, Arcs, CriticalLoop, Nodes, ReebGraph, Segmentation

ReebGraphError = _reeb_graph.ReebGraphError
CONTOURINGS = ("automatic", "all_saddles", "loop_saddles")


def read_mesh(path, *, return_file_ids=False):
    """Reads an OFF, OBJ or PLY file with the package's reader: ``(V, F)``.

    The reader repairs what it can (polygons triangulated, duplicate faces and unused vertices
    dropped, faces reoriented, non-manifold vertices split) and issues one ``UserWarning`` per
    repair; anything else raises :class:`ReebGraphError` naming the file and the problem. With
    ``return_file_ids=True``, also returns the index in the file of each vertex of V (they
    differ only when the reader dropped or copied vertices).
    """
    V, F, file_id = _reeb_graph.read_mesh(str(path))
    return (V, F, file_id) if return_file_ids else (V, F)


def height(V, F, direction):
    """The height of the vertices along ``direction`` (three numbers, not all zero)."""
    return _reeb_graph.height(V, F, direction)


def geodesic(V, F, sources, *, mode="intrinsic_delaunay"):
    """The geodesic distance (heat method) from the nearest of the ``sources`` vertices.

    ``mode``: "intrinsic_delaunay" (default) or "direct" (the heat method on the mesh itself).
    Every connected component needs a source; degenerate faces and isolated vertices are refused.
    """
    return _reeb_graph.geodesic(V, F, sources, mode)


def harmonic(V, F, minima=None, maxima=None, *, weights="mean_value"):
    """The harmonic function equal to 0 at the ``minima`` vertices and 1 at the ``maxima``.

    Without minima and maxima, between two far vertices picked automatically (the mesh must then
    be connected). ``weights``: "mean_value" (default; the maximum principle holds), "cotangent"
    or "uniform".
    """
    return _reeb_graph.harmonic(V, F, minima, maxima, weights)


def eigenfunction(V, F, k, *, generalized=True, mass="lumped"):
    """The ``k``-th non-trivial Laplacian eigenfunction (``k = 1``: the Fiedler vector).

    ``generalized=True``: the cotangent Laplacian with a diagonal mass matrix (``mass``:
    "lumped" or "mixed_voronoi"); ``False``: the graph Laplacian. Needs a module built with
    Spectra (:data:`HAS_SPECTRA`); otherwise raises ``RuntimeError``.
    """
    if isinstance(k, bool) or not isinstance(k, numbers.Integral):
        raise ReebGraphError(f"k must be an integer, not {k!r}")
    return _reeb_graph.eigenfunction(V, F, int(k), bool(generalized), mass)


def _persistence_threshold(persistence):
    """(threshold, is_percent) from None, a number, or a string such as "5%"; (-1, False) for None."""
    if persistence is None:
        return -1.0, False
    percent = isinstance(persistence, str) and persistence.endswith("%")
    text = persistence[:-1] if percent else persistence
    try:
        value = float(text) if not isinstance(text, bool) else math.nan
    except (TypeError, ValueError):
        value = math.nan
    if not math.isfinite(value) or value < 0:
        raise ReebGraphError(f"persistence must be a non-negative number, or a percentage of the value range "
                             f"such as '5%', not {persistence!r}")
    return value, percent


def _run(V, F, f, persistence, contouring, with_segmentation):
    if contouring not in CONTOURINGS:
        raise ReebGraphError(f"contouring must be one of {', '.join(map(repr, CONTOURINGS))}, not {contouring!r}")
    threshold, percent = _persistence_threshold(persistence)
    return _reeb_graph.compute(V, F, f, threshold, percent, contouring, with_segmentation)


def _graph_of(d):
    n, a = d["nodes"], d["arcs"]
    nodes = Nodes(vertex=n["vertex"], type=NODE_TYPES[n["type"]], value=n["value"],
                  multiplicity=n["multiplicity"], on_border=n["on_border"], point=n["point"])
    return ReebGraph(nodes=nodes, arcs=Arcs(source=a["source"], target=a["target"], embedding=a["embedding"]),
                     vertex_arc=d["vertex_arc"], loops=d["loops"], contouring=d["contouring"],
                     contouring_used=d["contouring_used"], traced_saddles=d["traced_saddles"],
                     traced_contours=d["traced_contours"], removed_features=d["removed_features"],
                     simplification_threshold=d["simplification_threshold"], seconds=d["seconds"])


def compute(V, F, f, *, persistence=None, contouring="automatic"):
    """The Reeb graph of the function ``f`` (one finite value per vertex) on the mesh ``(V, F)``.

    ``persistence``: if given, the graph is simplified (``CGAL::simplify_reeb_graph()``): the
    branches and loops of persistence below it are removed, an absolute value or a percentage of
    the value range such as ``"5%"``; ``vertex_arc`` follows the simplified arcs.
    ``contouring``: which saddles are traced, "automatic" (the cheaper path), "all_saddles" or
    "loop_saddles" (``CGAL::Reeb_graph_contouring``): the same nodes, arcs and vertex_arc, only
    the arc embeddings differ; ``contouring_used`` tells the path taken.
    """
    return _graph_of(_run(V, F, f, persistence, contouring, False))


def segmentation(V, F, f, *, persistence=None, contouring="automatic"):
    """The graph of :func:`compute` with the segmentation of the mesh into its arcs' patches.

    The segmentation traces every saddle: "automatic" then takes the all-saddle path.
    """
    d = _run(V, F, f, persistence, contouring, True)
    s = d["segmentation"]
    loops = [CriticalLoop(saddle=l["saddle"], closed=l["closed"], polyline=l["polyline"],
                          arc_below=l["arc_below"], arc_above=l["arc_above"]) for l in s["critical_loops"]]
    return Segmentation(graph=_graph_of(d), vertices=s["vertices"], faces=s["faces"], face_arc=s["face_arc"],
                        patch_type=np.array(s["patch_type"], dtype=str),
                        patch_genus=np.array(s["patch_genus"], dtype=np.int64),
                        patch_area=np.array(s["patch_area"], dtype=np.float64), critical_loops=loops)
