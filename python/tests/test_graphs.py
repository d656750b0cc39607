# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The graphs of the module are those of the C++ API (the reeb_graph tool's JSON on the same
mesh and function), have genus-many loops on closed surfaces, and vertex_arc, the persistence
simplification and the segmentation agree with the graph."""

import threading
import time

import numpy as np
import pytest

import meshes
import reeb_graph as rg

DIRECTIONS = [(0.3, 0.5, 0.81), (0.91, 0.37, 0.17)]
CLOSED = {"sphere": (meshes.sphere, 0), "torus": (meshes.torus, 1), "genus0": (lambda: meshes.genus(0), 0),
          "genus1": (lambda: meshes.genus(1), 1), "genus2": (lambda: meshes.genus(2), 2),
          "genus3": (lambda: meshes.genus(3), 3)}
WITH_BORDER = {"disk": lambda: meshes.planar_domain(0), "two_holes": lambda: meshes.planar_domain(2),
               "three_holes": lambda: meshes.planar_domain(3), "cylinder": meshes.cylinder}
ALL = {**{k: v[0] for k, v in CLOSED.items()}, **WITH_BORDER}


@pytest.mark.parametrize("name", sorted(ALL))
def test_the_mesh_built_from_the_arrays_is_valid(name):
    V, F = ALL[name]()
    assert rg._reeb_graph._built_mesh_is_valid(V, F)


def assert_same_graph(g, j, exact_values=True):
    """g (the module's ReebGraph) equals j (the tool's JSON), node for node and arc for arc. The
    values are equal bit for bit, or (not `exact_values`, for the functions solved on the mesh)
    to 1e-12: the tool's mesh, read from the file, orders its edges differently, which changes
    the rounding of the sparse solvers."""
    nodes = j["nodes"]
    assert [n["id"] for n in nodes] == list(range(len(g.nodes)))
    np.testing.assert_array_equal(g.nodes.vertex, [n["vertex"] for n in nodes])
    np.testing.assert_array_equal(g.nodes.type, [n["type"] for n in nodes])
    values = [n["value"] for n in nodes]
    if exact_values:
        np.testing.assert_array_equal(g.nodes.value, values)
    else:
        np.testing.assert_allclose(g.nodes.value, values, rtol=1e-12, atol=1e-12 * np.ptp(values))
    np.testing.assert_array_equal(g.nodes.multiplicity, [n["multiplicity"] for n in nodes])
    np.testing.assert_array_equal(g.nodes.on_border, [n["on_border"] for n in nodes])
    np.testing.assert_array_equal(g.nodes.point, np.array([n["point"] for n in nodes]).reshape(-1, 3))
    arcs = sorted(j["arcs"], key=lambda a: a["patch"])
    assert [a["patch"] for a in arcs] == list(range(len(g.arcs)))
    np.testing.assert_array_equal(g.arcs.source, [a["source"] for a in arcs])
    np.testing.assert_array_equal(g.arcs.target, [a["target"] for a in arcs])
    assert g.loops == j["loops"]


def assert_vertex_arcs_consistent(g, f, bounded=True):
    """Nodes have no arc; every other vertex lies in an arc, whose end values bound its value
    (`bounded`; not after a simplification, which merges a branch into the arc across its saddle)."""
    node_vertices = set(g.nodes.vertex.tolist())
    assert all(g.vertex_arc[v] == -1 for v in node_vertices)
    others = np.setdiff1d(np.arange(len(f)), g.nodes.vertex)
    arc = g.vertex_arc[others]
    assert np.all((arc >= 0) & (arc < len(g.arcs)))
    if bounded:
        low, high = g.nodes.value[g.arcs.source[arc]], g.nodes.value[g.arcs.target[arc]]
        assert np.all((low <= f[others]) & (f[others] <= high))


@pytest.mark.parametrize("direction", DIRECTIONS)
@pytest.mark.parametrize("name", sorted(ALL))
def test_height_graph_is_the_cpp_graph(name, direction, tool_graph):
    V, F = ALL[name]()
    f = rg.height(V, F, direction)
    g = rg.compute(V, F, f)
    j = tool_graph(V, F, "height:" + ",".join(map(repr, direction)))
    assert j["mesh"]["vertices"] == len(V) and j["mesh"]["faces"] == len(F)
    assert_same_graph(g, j)
    assert_vertex_arcs_consistent(g, f)


@pytest.mark.parametrize("name", ["torus", "genus3", "two_holes", "cylinder"])
@pytest.mark.parametrize("contouring,option", [("all_saddles", "all"), ("loop_saddles", "loop")])
def test_each_contouring_gives_the_cpp_graph(name, contouring, option, tool_graph):
    V, F = ALL[name]()
    g = rg.compute(V, F, rg.height(V, F, DIRECTIONS[1]), contouring=contouring)
    assert g.contouring_used == contouring
    assert_same_graph(g, tool_graph(V, F, "height:" + ",".join(map(repr, DIRECTIONS[1])), "--contouring", option))


@pytest.mark.parametrize("name", sorted(CLOSED))
@pytest.mark.parametrize("contouring", rg.CONTOURINGS)
def test_loops_are_the_genus(name, contouring):
    make, genus = CLOSED[name]
    V, F = make()
    for direction in DIRECTIONS:
        g = rg.compute(V, F, rg.height(V, F, direction), contouring=contouring)
        assert g.loops == genus
        assert len(g.arcs) - len(g.nodes) + 1 == genus   # one component
        assert g.contouring == contouring


@pytest.mark.parametrize("name", sorted(ALL))
def test_the_contourings_give_the_same_graph(name):
    """loop_saddles and automatic give the nodes, arcs and vertex arcs of all_saddles, up to the
    numbering of parallel arcs (the two paths may number the two arcs between two saddles either
    way round: on the cylinder lying down they do)."""
    V, F = ALL[name]()
    f = rg.height(V, F, DIRECTIONS[1])
    every = rg.compute(V, F, f, contouring="all_saddles")
    saddles = np.count_nonzero(every.nodes.type == "saddle")
    assert every.contouring_used == "all_saddles" and every.traced_saddles == saddles
    for contouring in ("loop_saddles", "automatic"):
        g = rg.compute(V, F, f, contouring=contouring)
        assert g.contouring_used in ("all_saddles", "loop_saddles")
        if contouring == "loop_saddles":
            assert g.contouring_used == "loop_saddles" and g.traced_saddles <= saddles
        for field in ("vertex", "type", "value", "multiplicity", "on_border"):
            np.testing.assert_array_equal(getattr(g.nodes, field), getattr(every.nodes, field))
        regular = every.vertex_arc >= 0
        np.testing.assert_array_equal(g.vertex_arc >= 0, regular)
        pairs = set(zip(g.vertex_arc[regular].tolist(), every.vertex_arc[regular].tolist()))
        to_every = dict(pairs)
        assert len(pairs) == len(to_every) == len(set(to_every.values())) == len(every.arcs)   # a bijection
        for a, b in to_every.items():
            assert (g.arcs.source[a], g.arcs.target[a]) == (every.arcs.source[b], every.arcs.target[b])
    assert rg.segmentation(V, F, f).graph.contouring_used == "all_saddles"   # it traces every saddle


def test_planar_domain_has_one_loop_per_hole():
    for holes in range(4):
        V, F = meshes.planar_domain(holes)
        g = rg.compute(V, F, rg.height(V, F, (0.93, 0.37, 0.0)))
        assert g.loops == holes
        assert g.nodes.on_border.all()   # a flat domain has its critical points on the border


@pytest.mark.parametrize("name,spec,function", [
    ("genus2", "geodesic:0", lambda V, F: rg.geodesic(V, F, [0])),
    ("torus", "geodesic:3,500:direct", lambda V, F: rg.geodesic(V, F, [3, 500], mode="direct")),
    ("genus3", "harmonic", lambda V, F: rg.harmonic(V, F)),
    ("torus", "harmonic:min=0;max=600:weights=uniform", lambda V, F: rg.harmonic(V, F, 0, [600], weights="uniform")),
    ("two_holes", "harmonic:min=0,1;max=70:weights=cot", lambda V, F: rg.harmonic(V, F, [0, 1], [70], weights="cotangent")),
])
def test_function_graph_is_the_cpp_graph(name, spec, function, tool_graph):
    V, F = ALL[name]()
    f = function(V, F)
    assert f.shape == (len(V),) and f.dtype == np.float64
    assert_same_graph(rg.compute(V, F, f), tool_graph(V, F, spec), exact_values=False)


@pytest.mark.skipif(not rg.HAS_SPECTRA, reason="the module was built without Spectra")
@pytest.mark.parametrize("spec,options", [("eigen:1", {}), ("eigen:3:standard", {"generalized": False}),
                                          ("eigen:2:mixed_voronoi", {"mass": "mixed_voronoi"})])
def test_eigenfunction_graph_is_the_cpp_graph(spec, options, tool_graph):
    # an asymmetric mesh: simple eigenvalues, and an entry of largest magnitude that fixes the sign
    V, F = meshes.genus(2)
    V = V + 0.05 * np.random.default_rng(3).uniform(-1, 1, V.shape)
    k = int(spec.split(":")[1])
    assert_same_graph(rg.compute(V, F, rg.eigenfunction(V, F, k, **options)), tool_graph(V, F, spec),
                      exact_values=False)


def noisy_torus():
    V, F = meshes.torus(64, 32)
    noise = np.random.default_rng(1).uniform(-1, 1, len(V))
    return V, F, V @ np.array([1.0, 0.23, 0.1]) + 0.045 * noise


def test_persistence_gives_the_cpp_simplified_graph(tool_graph, tmp_path):
    V, F, f = noisy_torus()
    noisy = rg.compute(V, F, f)
    g = rg.compute(V, F, f, persistence="5%")
    assert len(noisy.nodes) > 20 and noisy.loops == 1
    assert (len(g.nodes), len(g.arcs), g.loops) == (4, 4, 1)
    assert g.removed_features > 0 and g.simplification_threshold == pytest.approx(0.05 * np.ptp(noisy.nodes.value))
    scalars = tmp_path / "f.txt"
    scalars.write_text("".join(f"{x!r}\n" for x in f.tolist()))
    assert_same_graph(g, tool_graph(V, F, "height:1,0,0", "--scalars", str(scalars), "--persistence", "5%"))
    assert_vertex_arcs_consistent(g, f, bounded=False)
    absolute = rg.compute(V, F, f, persistence=g.simplification_threshold)
    np.testing.assert_array_equal(absolute.vertex_arc, g.vertex_arc)
    unchanged = rg.compute(V, F, f, persistence=0)
    np.testing.assert_array_equal(unchanged.vertex_arc, noisy.vertex_arc)
    assert unchanged.removed_features == 0


@pytest.mark.parametrize("persistence", [None, "5%"])
def test_segmentation_agrees_with_the_graph(persistence):
    V, F, f = noisy_torus()
    s = rg.segmentation(V, F, f, persistence=persistence)
    g = s.graph
    np.testing.assert_array_equal(g.vertex_arc, rg.compute(V, F, f, persistence=persistence).vertex_arc)
    assert s.vertices.shape[1] == 3 and s.faces.shape == (len(s.face_arc), 3)
    np.testing.assert_array_equal(s.vertices[:len(V)], V)          # the input vertices come first
    assert set(s.face_arc.tolist()) == set(range(len(g.arcs)))      # every arc has faces
    assert len(s.patch_type) == len(g.arcs)
    a, b, c = (V[F[:, k]] for k in range(3))
    assert s.patch_area.sum() == pytest.approx(0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum())
    # a vertex that is not a node lies in the arc of the faces around it
    face_of_vertex = np.full(len(s.vertices), -1)
    face_of_vertex[s.faces.ravel()] = np.repeat(s.face_arc, 3)
    regular = np.flatnonzero(g.vertex_arc >= 0)
    np.testing.assert_array_equal(face_of_vertex[regular], g.vertex_arc[regular])
    assert len(s.critical_loops) >= np.count_nonzero(g.nodes.type == "saddle")
    for loop in s.critical_loops:
        assert loop.polyline.shape[1] == 3 and loop.closed


def test_segmentation_of_smooth_torus():
    V, F = meshes.torus()
    s = rg.segmentation(V, F, rg.height(V, F, DIRECTIONS[0]))
    assert sorted(s.patch_type.tolist()) == ["cone", "cone", "cylinder", "cylinder"]
    assert (s.patch_genus == 0).all()


def test_read_mesh_gives_the_tool_graph(tool_graph):
    import os
    path = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "Reeb_graph", "data", "genus2.off")
    V, F = rg.read_mesh(path)
    assert V.dtype == np.float64 and F.dtype == np.int64 and V.shape[1] == 3 and F.shape[1] == 3
    g = rg.compute(V, F, rg.height(V, F, DIRECTIONS[0]))
    assert (len(g.nodes), len(g.arcs), g.loops) == (6, 7, 2)   # the tool's summary on the bundled mesh
    assert_same_graph(g, tool_graph(V, F, "height:0.3,0.5,0.81"))


def test_inputs_of_other_dtypes_give_the_same_graph():
    V, F = meshes.genus(2)
    f = rg.height(V, F, DIRECTIONS[0])
    g = rg.compute(V, F, f)
    for V2, F2, f2 in [(V.astype(np.float32).astype(np.float64), F.astype(np.int32), f),
                       (np.asfortranarray(V), F.astype(np.uint32), f.tolist()),
                       (V.tolist(), F.tolist(), f)]:
        other = rg.compute(V2, F2, f2)
        np.testing.assert_array_equal(other.vertex_arc, g.vertex_arc)
        np.testing.assert_array_equal(other.nodes.vertex, g.nodes.vertex)


def test_isolated_vertices_belong_to_no_arc():
    V, F = meshes.torus(16, 8)
    V = np.vstack([V, [[5.0, 5.0, 5.0]]])
    f = rg.height(V, F, DIRECTIONS[0])
    g = rg.compute(V, F, f)
    assert g.vertex_arc[-1] == -1 and g.loops == 1 and len(V) - 1 not in g.nodes.vertex


def test_the_gil_is_released_during_the_computation():
    """Another Python thread keeps running while segmentation() works on a 500k-vertex torus:
    its longest pause is a small part of the call (it would be most of it with the GIL held:
    the arrays are checked and copied in a few percent of the call)."""
    V, F = meshes.torus(1000, 500)
    f = rg.height(V, F, DIRECTIONS[0])
    worker = threading.Thread(target=rg.segmentation, args=(V, F, f))
    ticks = [time.perf_counter()]
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    call = ticks[-1] - ticks[0]
    assert max(np.diff(ticks)) < 0.35 * call, f"the other thread paused {max(np.diff(ticks)):.3f} s of {call:.3f} s"
