# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The results of reeb_graph.compute() and reeb_graph.segmentation(), and their networkx form."""

from dataclasses import dataclass, field
from typing import Dict, List

import numpy as np

#: The names of the node types, indexed by the codes of the C++ enum CGAL::Critical_point_type.
NODE_TYPES = np.array(["minimum", "saddle", "maximum", "regular"])


@dataclass(frozen=True, eq=False)
class Nodes:
    """The nodes of a Reeb graph, one critical vertex of the mesh each (arrays indexed by node id)."""
    vertex: np.ndarray        #: int64, the critical vertex (row of V)
    type: np.ndarray          #: str, "minimum", "saddle" or "maximum"
    value: np.ndarray         #: float64, the function value at the vertex
    multiplicity: np.ndarray  #: int32, 1 for extrema, k for a saddle whose link has 2(k+1) sign changes
    on_border: np.ndarray     #: bool, whether the vertex lies on the border of the mesh
    point: np.ndarray         #: float64 (n, 3), the position of the vertex

    def __len__(self):
        return len(self.vertex)


@dataclass(frozen=True, eq=False)
class Arcs:
    """The arcs of a Reeb graph, from the lower to the upper node (arrays indexed by arc id)."""
    source: np.ndarray        #: int64, the lower node
    target: np.ndarray        #: int64, the upper node
    embedding: List[np.ndarray] = field(default_factory=list)  #: (k, 3) polyline of each arc

    def __len__(self):
        return len(self.source)


@dataclass(frozen=True, eq=False)
class ReebGraph:
    """The Reeb graph of a function on a mesh.

    Arc ``i`` is the region (patch) of the mesh cut along the critical loops that the arc
    sweeps: ``vertex_arc[v]`` is the arc of vertex ``v``, -1 for the vertices that are nodes
    (and those on no face).
    """
    nodes: Nodes
    arcs: Arcs
    vertex_arc: np.ndarray    #: int64, one arc id per vertex of the mesh, -1 for nodes
    loops: int                #: number of independent cycles: arcs - nodes + components
    contouring: str = "automatic"          #: the contouring asked for
    contouring_used: str = "all_saddles"   #: the path taken: "all_saddles" or "loop_saddles"
    traced_saddles: int = 0                #: saddles whose contours were traced
    traced_contours: int = 0               #: critical contours traced (loops and border arcs)
    removed_features: int = 0              #: branches and loops removed by the persistence simplification
    simplification_threshold: float = 0.0  #: the absolute persistence threshold used (0: none)
    #: wall-clock seconds: "input" (the arrays checked and copied), "build_mesh", the steps of the
    #: C++ builder ("order", "classify", "trace", "cut", "patches", "assemble") and their sum
    #: "total", then "vertex_arc"
    seconds: Dict[str, float] = field(default_factory=dict)

    def __repr__(self):
        counts = {t: int(np.count_nonzero(self.nodes.type == t)) for t in NODE_TYPES[:3]}
        return (f"ReebGraph({len(self.nodes)} nodes: {counts['minimum']} minima, {counts['saddle']} saddles, "
                f"{counts['maximum']} maxima; {len(self.arcs)} arcs, {self.loops} loops)")

    def to_networkx(self):
        """The graph as a ``networkx.MultiDiGraph`` (two saddles can be joined by several arcs).

        Node ``i`` has the attributes vertex, type, value, multiplicity, on_border and point;
        the arc ``i`` is the edge with key ``i`` and carries ``arc=i`` and its embedding. The
        graph attributes hold ``loops`` and ``vertex_arc``, so that :meth:`from_networkx`
        gives this graph back.
        """
        try:
            import networkx as nx
        except ImportError as e:
            raise ImportError("ReebGraph.to_networkx() needs networkx (Debian: python3-networkx)") from e
        G = nx.MultiDiGraph(loops=int(self.loops), vertex_arc=self.vertex_arc.copy())
        n = self.nodes
        for i in range(len(n)):
            G.add_node(i, vertex=int(n.vertex[i]), type=str(n.type[i]), value=float(n.value[i]),
                       multiplicity=int(n.multiplicity[i]), on_border=bool(n.on_border[i]),
                       point=tuple(float(x) for x in n.point[i]))
        for a in range(len(self.arcs)):
            embedding = self.arcs.embedding[a] if self.arcs.embedding else np.empty((0, 3))
            G.add_edge(int(self.arcs.source[a]), int(self.arcs.target[a]), key=a, arc=a, embedding=embedding)
        return G

    @classmethod
    def from_networkx(cls, G):
        """The graph written by :meth:`to_networkx` (nodes 0..n-1, edges with an ``arc`` attribute)."""
        ids = sorted(G.nodes)
        if ids != list(range(len(ids))):
            raise ValueError("from_networkx: the nodes must be 0, 1, ..., n-1")
        attr = [G.nodes[i] for i in ids]
        nodes = Nodes(vertex=np.array([a["vertex"] for a in attr], dtype=np.int64),
                      type=np.array([a["type"] for a in attr], dtype=NODE_TYPES.dtype),
                      value=np.array([a["value"] for a in attr], dtype=np.float64),
                      multiplicity=np.array([a["multiplicity"] for a in attr], dtype=np.int32),
                      on_border=np.array([a["on_border"] for a in attr], dtype=bool),
                      point=np.array([a["point"] for a in attr], dtype=np.float64).reshape(-1, 3))
        edges = sorted(G.edges(data=True), key=lambda e: e[2]["arc"])
        if [e[2]["arc"] for e in edges] != list(range(len(edges))):
            raise ValueError("from_networkx: the arc attributes must be 0, 1, ..., m-1")
        arcs = Arcs(source=np.array([e[0] for e in edges], dtype=np.int64),
                    target=np.array([e[1] for e in edges], dtype=np.int64),
                    embedding=[np.asarray(e[2].get("embedding", np.empty((0, 3)))) for e in edges])
        vertex_arc = np.asarray(G.graph.get("vertex_arc", np.empty(0, dtype=np.int64)), dtype=np.int64)
        return cls(nodes=nodes, arcs=arcs, vertex_arc=vertex_arc, loops=int(G.graph.get("loops", 0)))


@dataclass(frozen=True, eq=False)
class CriticalLoop:
    """The level curve through a saddle (an arc ending on the border on surfaces with border)."""
    saddle: int               #: the saddle vertex
    closed: bool              #: False for an arc that ends on the border
    polyline: np.ndarray      #: (k, 3), from the saddle (back to it when closed)
    arc_below: int            #: the arc (patch) below the loop
    arc_above: int            #: the arc (patch) above the loop


@dataclass(frozen=True, eq=False)
class Segmentation:
    """The mesh cut along the critical loops, one patch per arc of ``graph``.

    The first ``len(V)`` vertices of ``vertices`` are those of the input mesh, in order; the
    others lie on the critical loops.
    """
    graph: ReebGraph
    vertices: np.ndarray      #: float64 (n', 3), the cut mesh's points
    faces: np.ndarray         #: int64 (m', 3), its triangles
    face_arc: np.ndarray      #: int64 (m',), the arc (patch) of each face
    patch_type: np.ndarray    #: str, per arc: "sphere", "disk", "cone", "cylinder" or "junction"
    patch_genus: np.ndarray   #: int64, per arc
    patch_area: np.ndarray    #: float64, per arc
    critical_loops: List[CriticalLoop] = field(default_factory=list)
