# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""ReebGraph.to_networkx() and back."""

import numpy as np
import pytest

import meshes
import reeb_graph as rg

nx = pytest.importorskip("networkx")


def graph_of_genus(g):
    V, F = meshes.genus(g)
    return rg.compute(V, F, rg.height(V, F, (0.3, 0.5, 0.81)))


@pytest.mark.parametrize("genus", [0, 1, 2, 3])
def test_networkx_graph_has_the_nodes_arcs_and_loops(genus):
    g = graph_of_genus(genus)
    G = g.to_networkx()
    assert isinstance(G, nx.MultiDiGraph)
    assert G.number_of_nodes() == len(g.nodes) and G.number_of_edges() == len(g.arcs)
    components = nx.number_connected_components(G.to_undirected())
    assert G.number_of_edges() - G.number_of_nodes() + components == g.loops == genus
    for i, data in G.nodes(data=True):
        assert data["vertex"] == g.nodes.vertex[i] and data["type"] == g.nodes.type[i]
    for u, v, data in G.edges(data=True):   # arcs point upward
        assert G.nodes[u]["value"] <= G.nodes[v]["value"]
        assert (g.arcs.source[data["arc"]], g.arcs.target[data["arc"]]) == (u, v)
    assert list(nx.topological_sort(G))[0] == int(np.flatnonzero(g.nodes.type == "minimum")[0])


@pytest.mark.parametrize("genus", [0, 2, 3])
def test_round_trip_through_networkx(genus):
    g = graph_of_genus(genus)
    back = rg.ReebGraph.from_networkx(g.to_networkx())
    for name in ("vertex", "type", "value", "multiplicity", "on_border", "point"):
        np.testing.assert_array_equal(getattr(back.nodes, name), getattr(g.nodes, name))
        assert getattr(back.nodes, name).dtype == getattr(g.nodes, name).dtype
    np.testing.assert_array_equal(back.arcs.source, g.arcs.source)
    np.testing.assert_array_equal(back.arcs.target, g.arcs.target)
    for a, b in zip(back.arcs.embedding, g.arcs.embedding):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(back.vertex_arc, g.vertex_arc)
    assert back.loops == g.loops


def test_from_networkx_refuses_other_numberings():
    G = graph_of_genus(1).to_networkx()
    with pytest.raises(ValueError, match="nodes must be 0, 1"):
        rg.ReebGraph.from_networkx(nx.relabel_nodes(G, {0: 100}))
