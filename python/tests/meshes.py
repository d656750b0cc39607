# Copyright (c) 2026 The Reeb_graph developers.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Generated test meshes as (V, F) NumPy arrays: closed surfaces of genus 0 to 3 and surfaces
with border, all oriented manifolds."""

import numpy as np


def torus(nu=48, nv=24, R=1.0, r=0.4):
    """A torus around the z axis: nu segments around the axis, nv around the tube (genus 1)."""
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    u, w = 2 * np.pi * (i + 0.29) / nu, 2 * np.pi * (j + 0.37) / nv
    V = np.stack([(R + r * np.cos(w)) * np.cos(u), (R + r * np.cos(w)) * np.sin(u), r * np.sin(w)], -1).reshape(-1, 3)
    idx = lambda a, b: (a % nu) * nv + (b % nv)
    F = np.concatenate([np.stack([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)], -1).reshape(-1, 3),
                        np.stack([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)], -1).reshape(-1, 3)])
    return V, F


def sphere(n_lat=20, n_lon=32):
    """A UV sphere of radius 1 (genus 0): two poles and n_lat - 1 rings of n_lon vertices."""
    theta = np.pi * np.arange(1, n_lat) / n_lat
    phi = 2 * np.pi * (np.arange(n_lon) + 0.21) / n_lon
    t, p = np.meshgrid(theta, phi, indexing="ij")
    ring = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], -1).reshape(-1, 3)
    V = np.vstack([[0, 0, 1], ring, [0, 0, -1]])
    south = len(V) - 1
    at = lambda a, b: 1 + a * n_lon + b % n_lon
    F = [(0, at(0, b), at(0, b + 1)) for b in range(n_lon)]
    for a in range(n_lat - 2):
        for b in range(n_lon):
            F += [(at(a, b), at(a + 1, b), at(a + 1, b + 1)), (at(a, b), at(a + 1, b + 1), at(a, b + 1))]
    F += [(at(n_lat - 2, b), south, at(n_lat - 2, b + 1)) for b in range(n_lon)]
    return V, np.array(F, dtype=np.int64)


def _grid_cells(holes, nx, ny):
    """The cells of an nx x ny grid kept when the `holes` (cell ranges (x0, x1, y0, y1)) are removed."""
    keep = np.ones((nx, ny), dtype=bool)
    for x0, x1, y0, y1 in holes:
        keep[x0:x1, y0:y1] = False
    return keep


def _holes(g, hole=2, gap=2):
    """g square holes of `hole` cells in a row, `gap` cells apart and from the border: (holes, nx, ny)."""
    holes = [(gap + k * (hole + gap), gap + k * (hole + gap) + hole, gap, gap + hole) for k in range(g)]
    return holes, gap + g * (hole + gap), hole + 2 * gap


def _sheet(keep, index, border, flip):
    """The triangles of the kept cells (two per cell) over the grid vertices numbered by `index`.
    The diagonal of a cell avoids joining two border vertices: the doubled surface would have
    four faces at that edge."""
    nx, ny = keep.shape
    F = []
    for x in range(nx):
        for y in range(ny):
            if keep[x, y]:
                a, b, c, d = index[x, y], index[x + 1, y], index[x + 1, y + 1], index[x, y + 1]
                if border[x, y] and border[x + 1, y + 1]:
                    a, b, c, d = b, c, d, a
                F += [(a, c, b), (a, d, c)] if flip else [(a, b, c), (a, c, d)]
    return F


def _on_border(keep):
    """Grid vertices that are not surrounded by four kept cells."""
    nx, ny = keep.shape
    padded = np.zeros((nx + 2, ny + 2), dtype=bool)
    padded[1:-1, 1:-1] = keep
    return ~(padded[:-1, :-1] & padded[1:, :-1] & padded[:-1, 1:] & padded[1:, 1:])


def planar_domain(g):
    """A flat rectangle with g square holes (genus 0, g + 1 border loops); g = 0 is a disk."""
    holes, nx, ny = _holes(g)
    keep = _grid_cells(holes, nx, ny)
    X, Y = np.meshgrid(np.arange(nx + 1, dtype=float), np.arange(ny + 1, dtype=float), indexing="ij")
    used = np.zeros((nx + 1, ny + 1), dtype=bool)
    for x, y in zip(*np.nonzero(keep)):
        used[x:x + 2, y:y + 2] = True
    index = -np.ones((nx + 1, ny + 1), dtype=np.int64)
    index[used] = np.arange(np.count_nonzero(used))
    V = np.stack([X[used], Y[used], np.zeros(np.count_nonzero(used))], -1)
    return V, np.array(_sheet(keep, index, _on_border(keep), False), dtype=np.int64)


def genus(g):
    """A closed pillow of genus g: the planar domain with g holes, doubled (the top sheet at
    z = +0.5 and the bottom one at z = -0.5 inside, both at z = 0 on the border)."""
    holes, nx, ny = _holes(g)
    keep = _grid_cells(holes, nx, ny)
    border = _on_border(keep)
    used = np.zeros((nx + 1, ny + 1), dtype=bool)
    for x, y in zip(*np.nonzero(keep)):
        used[x:x + 2, y:y + 2] = True
    X, Y = np.meshgrid(np.arange(nx + 1, dtype=float), np.arange(ny + 1, dtype=float), indexing="ij")
    top = -np.ones((nx + 1, ny + 1), dtype=np.int64)
    top[used] = np.arange(np.count_nonzero(used))
    inner = used & ~border
    bottom = top.copy()
    bottom[inner] = np.count_nonzero(used) + np.arange(np.count_nonzero(inner))
    z = np.where(border, 0.0, 0.5)
    V = np.vstack([np.stack([X[used], Y[used], z[used]], -1), np.stack([X[inner], Y[inner], -z[inner]], -1)])
    F = _sheet(keep, top, border, False) + _sheet(keep, bottom, border, True)
    return V, np.array(F, dtype=np.int64)


def cylinder(nu=32, nv=12, height=2.0):
    """An open tube around the z axis (two border loops)."""
    i, j = np.meshgrid(np.arange(nu), np.arange(nv + 1), indexing="ij")
    u = 2 * np.pi * (i + 0.13) / nu
    V = np.stack([np.cos(u), np.sin(u), height * j / nv], -1).reshape(-1, 3)
    idx = lambda a, b: (a % nu) * (nv + 1) + b
    i, j = i[:, :nv], j[:, :nv]
    F = np.concatenate([np.stack([idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)], -1).reshape(-1, 3),
                        np.stack([idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)], -1).reshape(-1, 3)])
    return V, F


def write_off(path, V, F):
    """Writes (V, F) as OFF, with the shortest decimal that reads back as the same double."""
    with open(path, "w") as out:
        out.write(f"OFF\n{len(V)} {len(F)} 0\n")
        out.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in V.tolist())
        out.writelines(f"3 {a} {b} {c}\n" for a, b, c in F.tolist())
