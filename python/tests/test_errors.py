# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input raises ReebGraphError (a ValueError) with a message naming the problem; the
messages of the C++ package come through unchanged."""

import numpy as np
import pytest

import meshes
import reeb_graph as rg


@pytest.fixture
def mesh():
    return meshes.torus(16, 8)


def raises(match):
    return pytest.raises(rg.ReebGraphError, match=match)


def test_the_error_is_a_value_error():
    assert issubclass(rg.ReebGraphError, ValueError)


@pytest.mark.parametrize("bad,match", [
    (np.zeros((4, 2)), r"V must have shape \(n, 3\).*got shape \(4, 2\)"),
    (np.zeros(12), r"V must have shape \(n, 3\).*got shape \(12,\)"),
    (np.zeros((2, 2, 3)), r"V must have shape \(n, 3\)"),
    (np.zeros((128, 3), dtype=complex), "V must hold real numbers.*not complex128"),
    (np.full((128, 3), "a"), "V must hold real numbers.*not <U1"),
    (np.zeros((128, 3), dtype=bool), "V must hold real numbers.*not bool"),
    ([[0, 0], [1]], "V is not an array of numbers"),
])
def test_bad_vertex_arrays(mesh, bad, match):
    V, F = mesh
    with raises(match):
        rg.compute(bad, F, np.zeros(len(V)))
    with raises(match):
        rg.height(bad, F, (0, 0, 1))


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_points_must_be_finite(mesh, value):
    V, F = mesh
    V = V.copy()
    V[7, 1] = value
    with raises(r"V\[7\] = \(.*\) is not finite"):
        rg.compute(V, F, np.zeros(len(V)))


@pytest.mark.parametrize("bad,match", [
    (lambda F: F.astype(float), "F must hold vertex indices.*not float64"),
    (lambda F: F[:, :2], r"F must have shape \(m, 3\).*got shape \(256, 2\)"),
    (lambda F: np.hstack([F, F[:, :1]]), r"F must have shape \(m, 3\).*got shape \(256, 4\)"),
    (lambda F: F.ravel(), r"F must have shape \(m, 3\)"),
    (lambda F: np.where(F == 5, -1, F), r"F\[\d+, \d\] = -1 is not a vertex index \(V has 128 rows\)"),
    (lambda F: np.where(F == 5, 128, F), r"F\[\d+, \d\] = 128 is not a vertex index \(V has 128 rows\)"),
    (lambda F: np.vstack([F, [[3, 4, 3]]]), r"face 256 \(vertices 3, 4, 3\) uses a vertex twice"),
    (lambda F: np.vstack([F[:10], F[10:11, ::-1], F[11:]]),
     r"faces \d+ and \d+ have the same edge from vertex \d+ to vertex \d+: the faces are not consistently oriented"),
    (lambda F: np.vstack([F, F[:1]]), r"the edge between vertices 0 and \d+ has 3 faces \(0, \d+, 256\): a non-manifold edge"),
])
def test_bad_face_arrays(mesh, bad, match):
    V, F = mesh
    with raises(match):
        rg.compute(V, bad(F), np.zeros(len(V)))


def test_an_edge_with_three_faces_is_refused():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1]], dtype=float)
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])
    with raises(r"the edge between vertices 0 and 1 has 3 faces \(0, 1, 2\): a non-manifold edge"):
        rg.compute(V, F, np.arange(5.0))


def test_a_vertex_on_two_open_fans_gets_the_builder_message():
    # two triangles sharing only vertex 0: a bowtie
    V = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [-1, 0, 0], [-1, -1, 0]], dtype=float)
    F = np.array([[0, 1, 2], [0, 3, 4]])
    for call in (lambda: rg.compute(V, F, np.arange(5.0)), lambda: rg.geodesic(V, F, [1]),
                 lambda: rg.harmonic(V, F, [1], [4]), lambda: rg.height(V, F, (0, 0, 1))):
        with raises(r"vertex 0 is not manifold \(its faces form several fans\)"):
            call()


def test_a_vertex_on_two_closed_fans_gets_the_package_messages():
    # two tori glued at one vertex: vertex 0 of the second is replaced by vertex 0 of the first
    V1, F1 = meshes.torus(16, 8)
    V = np.vstack([V1, V1[1:] + [0, 0, 2 * 0.4]])
    F2 = F1 + len(V1) - 1
    F2[F1 == 0] = 0
    F = np.vstack([F1, F2])
    with raises(r"vertex 0 is not manifold \(its faces form several fans\)"):
        rg.compute(V, F, rg.height(V, F, (0.3, 0.5, 0.81)))
    with raises(r"invalid Reeb graph input: the mesh is not a valid polygon mesh"):
        rg.geodesic(V, F, [1, 200])


@pytest.mark.parametrize("bad,match", [
    (lambda n: np.zeros(n - 1), rf"f must have one value per vertex, shape \(128,\); got shape \(127,\)"),
    (lambda n: np.zeros((n, 1)), r"f must have one value per vertex"),
    (lambda n: np.full(n, "x"), "f must hold real numbers"),
    (lambda n: np.zeros(n, dtype=complex), "f must hold real numbers"),
])
def test_bad_function_arrays(mesh, bad, match):
    V, F = mesh
    with raises(match):
        rg.compute(V, F, bad(len(V)))


@pytest.mark.parametrize("value", [np.nan, np.inf])
def test_function_values_must_be_finite(mesh, value):
    V, F = mesh
    f = rg.height(V, F, (0, 0, 1))
    f[9] = value
    with raises("not finite"):
        rg.compute(V, F, f)


def test_empty_mesh(mesh):
    g = rg.compute(np.zeros((0, 3)), np.zeros((0, 3), dtype=int), np.zeros(0))   # as in C++: an empty graph
    assert (len(g.nodes), len(g.arcs), g.loops, len(g.vertex_arc)) == (0, 0, 0, 0)
    with raises("compute_height_function: the mesh is empty"):
        rg.height(np.zeros((0, 3)), np.zeros((0, 3), dtype=int), (0, 0, 1))


@pytest.mark.parametrize("persistence", [-1, "-5%", "abc", np.nan, np.inf, "5 %%", True, [1]])
def test_bad_persistence(mesh, persistence):
    V, F = mesh
    with raises("persistence must be a non-negative number"):
        rg.compute(V, F, np.arange(len(V), dtype=float), persistence=persistence)


def test_bad_contouring(mesh):
    V, F = mesh
    with raises("contouring must be one of 'automatic', 'all_saddles', 'loop_saddles', not 'some'"):
        rg.compute(V, F, np.arange(len(V), dtype=float), contouring="some")


def test_scalar_function_errors(mesh):
    V, F = mesh
    with raises("compute_height_function: the direction must be a finite, non-null vector"):
        rg.height(V, F, (0, 0, 0))
    with raises(r"direction must be three numbers"):
        rg.height(V, F, (0, 1))
    with raises(r"sources\[1\] = 500 is not a vertex index \(V has 128 rows\)"):
        rg.geodesic(V, F, [0, 500])
    with raises("compute_geodesic_distance_function: no source vertex given"):
        rg.geodesic(V, F, np.array([], dtype=int))
    with raises("sources must hold vertex indices"):
        rg.geodesic(V, F, [0.5])
    with raises("mode must be 'intrinsic_delaunay' or 'direct', not 'fast'"):
        rg.geodesic(V, F, [0], mode="fast")
    with raises("give both minima and maxima, or neither"):
        rg.harmonic(V, F, [0])
    with raises("vertex 3 is given both as a minimum and as a maximum"):
        rg.harmonic(V, F, [3], [3])
    with raises("weights must be 'mean_value', 'cotangent' or 'uniform', not 'cot'"):
        rg.harmonic(V, F, weights="cot")


def test_isolated_vertex_is_refused_by_the_solvers(mesh):
    V, F = mesh
    V = np.vstack([V, [[9.0, 9.0, 9.0]]])
    with raises("compute_geodesic_distance_function: .*vertex 128"):
        rg.geodesic(V, F, [0])


def test_disconnected_mesh_needs_constraints_in_every_component():
    V1, F1 = meshes.torus(16, 8)
    V = np.vstack([V1, V1 + 5])
    F = np.vstack([F1, F1 + len(V1)])
    with raises("the connected component of vertex 128 contains no source vertex"):
        rg.geodesic(V, F, [0])
    with raises("2 connected components"):
        rg.harmonic(V, F)


def test_eigenfunction_errors(mesh):
    V, F = mesh
    if not rg.HAS_SPECTRA:
        with pytest.raises(RuntimeError, match="built without the Spectra library"):
            rg.eigenfunction(V, F, 1)
        return
    for k in (0, -3, 127):
        with raises(rf"k = {k} is out of range: it must be between 1 and 126"):
            rg.eigenfunction(V, F, k)
    with raises("k must be an integer"):
        rg.eigenfunction(V, F, 1.5)
    with raises("mass must be 'lumped' or 'mixed_voronoi'"):
        rg.eigenfunction(V, F, 1, mass="voronoi")


def test_read_mesh_errors(tmp_path):
    with raises(r"missing\.off: .*no such file"):
        rg.read_mesh(tmp_path / "missing.off")
    bad = tmp_path / "mesh.stl"
    bad.write_text("solid\n")
    with raises(r"mesh\.stl: .*extension"):
        rg.read_mesh(bad)
    garbage = tmp_path / "garbage.off"
    garbage.write_text("OFF\n3 1 0\n0 0 0\n1 0 x\n0 1 0\n3 0 1 2\n")
    with raises(r"garbage\.off: line 4"):
        rg.read_mesh(garbage)
    out_of_range = tmp_path / "range.off"
    out_of_range.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
    with raises(r"range\.off: "):
        rg.read_mesh(out_of_range)


def test_read_mesh_repairs_with_warnings(tmp_path):
    quad = tmp_path / "quad.off"
    quad.write_text("OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n7 7 7\n4 0 1 2 3\n")
    with pytest.warns(UserWarning, match=r"quad\.off: triangulated 1 polygon") as record:
        V, F, file_id = rg.read_mesh(quad, return_file_ids=True)
    assert any("dropped 1 vertex used by no face" in str(w.message) for w in record)
    assert V.shape == (4, 3) and F.shape == (2, 3)
    np.testing.assert_array_equal(file_id, [0, 1, 2, 3])
