#!/usr/bin/env python3
# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The segmentation of a mesh by the Reeb graph of a height function, drawn with matplotlib.

    python3 segmentation_picture.py [MESH] [--direction X,Y,Z] [--persistence EPS] [--out PNG]

Without MESH, the bundled genus-2 surface. Prints the graph; writes the picture (one colour
per arc, the critical loops in black, minima blue, saddles green, maxima red) when
matplotlib is installed.
"""

import argparse
import os
import sys

import numpy as np

import reeb_graph

BUNDLED = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "Reeb_graph", "data",
                       "genus2.off")
NODE_COLORS = {"minimum": "tab:blue", "saddle": "tab:green", "maximum": "tab:red"}


def draw(seg, direction, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

    P = seg.vertices
    triangles = P[seg.faces]
    normals = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-300)
    light = 0.35 + 0.65 * np.abs(normals @ np.array([0.3, -0.8, 0.5]) / np.linalg.norm([0.3, -0.8, 0.5]))
    colors = plt.get_cmap("tab20")(seg.face_arc % 20)
    colors[:, :3] *= light[:, None]

    fig = plt.figure(figsize=(8, 6))
    ax = fig.add_subplot(projection="3d", computed_zorder=False)   # the loops and the graph drawn over the mesh
    ax.add_collection3d(Poly3DCollection(triangles, facecolors=colors, linewidths=0, zorder=1))
    lines = [l.polyline for l in seg.critical_loops]
    ax.add_collection3d(Line3DCollection(lines, colors="black", linewidths=1.5, zorder=2))
    g = seg.graph
    points = g.nodes.point
    for kind, color in NODE_COLORS.items():
        at = g.nodes.type == kind
        ax.scatter(*points[at].T, color=color, s=40, depthshade=False, zorder=3, label=f"{np.count_nonzero(at)} {kind}")
    low, high = P.min(0), P.max(0)
    ax.set_xlim(low[0], high[0])
    ax.set_ylim(low[1], high[1])
    ax.set_zlim(low[2], high[2])
    ax.set_box_aspect(high - low)
    ax.view_init(elev=50, azim=-70)
    ax.set_axis_off()
    ax.legend(loc="upper left")
    ax.set_title(f"height along ({', '.join(f'{x:g}' for x in direction)}): "
                 f"{len(g.nodes)} nodes, {len(g.arcs)} arcs, {g.loops} loops")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mesh", nargs="?", default=BUNDLED, help="OFF, OBJ or PLY mesh (default: the bundled genus-2 surface)")
    parser.add_argument("--direction", default="0.3,0.5,0.81", help="height direction X,Y,Z")
    parser.add_argument("--persistence", default=None, help="simplify: an absolute value or a percentage such as 5%%")
    parser.add_argument("--out", default="segmentation.png", help="the picture (PNG)")
    args = parser.parse_args()

    direction = [float(x) for x in args.direction.split(",")]
    V, F = reeb_graph.read_mesh(args.mesh)
    f = reeb_graph.height(V, F, direction)
    seg = reeb_graph.segmentation(V, F, f, persistence=args.persistence)
    g = seg.graph
    print(f"{os.path.basename(args.mesh)}: {len(V)} vertices, {len(F)} faces; {g}")
    for a in range(len(g.arcs)):
        lo, hi = g.arcs.source[a], g.arcs.target[a]
        print(f"  arc {a}: {g.nodes.type[lo]} {g.nodes.vertex[lo]} -> {g.nodes.type[hi]} {g.nodes.vertex[hi]}, "
              f"{seg.patch_type[a]}, {np.count_nonzero(seg.face_arc == a)} faces")
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("matplotlib is not installed: no picture")
        return 0
    draw(seg, direction, args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
