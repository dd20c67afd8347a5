"""Closed triangle meshes of simple solids, the bricks the procedural scenes are built from.

Every function returns ``(vertices (n, 3) float64, faces (m, 3) int64)`` of one closed,
consistently wound solid (counter-clockwise seen from outside, so ``(B - A) x (C - A)`` points
out), with shared vertices and no T-junctions, so each solid is watertight on its own. Solids of
a scene may interpenetrate (a roof sunk into its building, a trunk into its crown); none of them
has a zero-area triangle as long as its dimensions are positive.
"""

from __future__ import annotations

import numpy as np

#: Rotation taking a solid extruded along local +z so that it runs along world +y (wheels).
Z_TO_Y = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])
#: Rotation taking local (x, y, z) to world (y, z, x): a cross-section drawn in the (y, z) plane
#: and extruded along world +x (gable roofs running along the street).
ACROSS_X = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def quads_to_triangles(quads: np.ndarray) -> np.ndarray:
    """(q, 4) corner indices, counter-clockwise -> (2q, 3); the two halves of a quad stay adjacent."""
    return np.stack([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]], axis=1).reshape(-1, 3)


def grid_box(lo, hi, cell: float) -> tuple[np.ndarray, np.ndarray]:
    """An axis-aligned box whose six faces are grids of cells no longer than ``cell`` on a side.

    lo, hi : (3,) corners, ``hi > lo`` on every axis. Neighbouring faces share their edge
    vertices (they are taken from one lattice), so the box is watertight.
    Triangles: ``4 (nx ny + ny nz + nz nx)`` with ``n = box_segments(hi - lo, cell)``.
    """
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    n = box_segments(hi - lo, cell)
    axes = [np.linspace(lo[a], hi[a], n[a] + 1) for a in range(3)]
    surface = np.zeros(n + 1, dtype=bool)
    surface[[0, -1], :, :] = True
    surface[:, [0, -1], :] = True
    surface[:, :, [0, -1]] = True
    ids = np.full(n + 1, -1, dtype=np.int64)
    ids[surface] = np.arange(int(surface.sum()))
    i, j, k = np.nonzero(surface)  # the same C order the mask assignment used
    vertices = np.column_stack([axes[0][i], axes[1][j], axes[2][k]])

    quads = []
    for a in range(3):
        # (b, c) is the cyclic successor pair of a, so b x c = +a: a cell walked (0,0) (1,0)
        # (1,1) (0,1) in (b, c) faces +a, outward on the far side, reversed on the near side.
        b, c = (a + 1) % 3, (a + 2) % 3
        jb, kc = np.meshgrid(np.arange(n[b]), np.arange(n[c]), indexing="ij")
        for side in (0, int(n[a])):
            index: list[np.ndarray] = [jb, jb, jb]
            index[a] = np.full_like(jb, side)
            corners = []
            for db, dc in ((0, 0), (1, 0), (1, 1), (0, 1)):
                index[b] = jb + db
                index[c] = kc + dc
                corners.append(ids[index[0], index[1], index[2]].ravel())
            face = np.stack(corners, axis=1)
            quads.append(face if side else face[:, ::-1])
    return vertices, quads_to_triangles(np.concatenate(quads))


def box_segments(extent, cell: float) -> np.ndarray:
    """Segments per axis of a :func:`grid_box` (or many: ``extent`` may be (B, 3))."""
    extent = np.asarray(extent, dtype=np.float64)
    # The small slack keeps an extent that is an exact multiple of the cell from gaining a sliver.
    return np.maximum(1, np.ceil(extent / cell - 1e-9)).astype(np.int64)


def grid_box_triangles(extents: np.ndarray, cell: float) -> int:
    """Total triangles of grid boxes with the given (B, 3) extents at this cell size."""
    n = box_segments(extents, cell)
    if n.size == 0:
        return 0
    nx, ny, nz = n[:, 0], n[:, 1], n[:, 2]
    return int(np.sum(4 * (nx * ny + ny * nz + nz * nx)))


def regular_polygon(sides: int, radius: float, phase: float = 0.0) -> np.ndarray:
    """(sides, 2) counter-clockwise vertices of a regular polygon centred on the origin."""
    angles = phase + 2.0 * np.pi * np.arange(sides) / sides
    return radius * np.column_stack([np.cos(angles), np.sin(angles)])


def extrude(polygon: np.ndarray, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    """A prism: a convex counter-clockwise (k, 2) polygon swept from z0 to z1 > z0 along +z.

    Triangles: ``2k`` on the sides and ``k - 2`` on each cap.
    """
    polygon = np.asarray(polygon, dtype=np.float64)
    k = polygon.shape[0]
    bottom = np.column_stack([polygon, np.full(k, z0)])
    top = np.column_stack([polygon, np.full(k, z1)])
    vertices = np.concatenate([bottom, top])
    i = np.arange(k)
    following = (i + 1) % k
    # Walking a counter-clockwise edge, (edge) x (+z) points out of the polygon.
    sides = quads_to_triangles(np.column_stack([i, following, following + k, i + k]))
    fan = np.arange(1, k - 1)
    top_cap = np.column_stack([np.full(k - 2, k), fan + k, fan + 1 + k])
    bottom_cap = np.column_stack([np.zeros(k - 2, dtype=np.int64), fan + 1, fan])
    return vertices, np.concatenate([sides, top_cap, bottom_cap]).astype(np.int64)


def cone(sides: int, radius: float, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    """A closed cone: a regular polygon base at z0, apex on the axis at z1 > z0.

    Triangles: ``sides`` on the mantle and ``sides - 2`` on the base.
    """
    ring = np.column_stack([regular_polygon(sides, radius), np.full(sides, z0)])
    vertices = np.concatenate([ring, [[0.0, 0.0, z1]]])
    i = np.arange(sides)
    mantle = np.column_stack([i, (i + 1) % sides, np.full(sides, sides)])
    fan = np.arange(1, sides - 1)
    base = np.column_stack([np.zeros(sides - 2, dtype=np.int64), fan + 1, fan])
    return vertices, np.concatenate([mantle, base]).astype(np.int64)


def _icosahedron() -> tuple[np.ndarray, np.ndarray]:
    phi = (1.0 + np.sqrt(5.0)) / 2.0
    corners: list[list[float]] = []
    for s1 in (-1.0, 1.0):
        for s2 in (-1.0, 1.0):
            # The three cyclic placements of (0, +-1, +-phi): the twelve corners.
            corners += [[0.0, s1, s2 * phi], [s1, s2 * phi, 0.0], [s2 * phi, 0.0, s1]]
    vertices = np.array(corners)
    # The faces are the vertex triples at mutual distance 2 (the edge length); found, not typed.
    triples = np.array([(i, j, k) for i in range(12) for j in range(i + 1, 12) for k in range(j + 1, 12)])
    p, q, r = (vertices[triples[:, m]] for m in range(3))

    def edge_long(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        return np.abs(np.linalg.norm(u - v, axis=1) - 2.0) < 1e-9

    faces = triples[edge_long(p, q) & edge_long(q, r) & edge_long(r, p)]
    p, q, r = (vertices[faces[:, m]] for m in range(3))
    inward = np.einsum("ij,ij->i", np.cross(q - p, r - p), p + q + r) < 0
    faces[inward] = faces[inward][:, ::-1]
    return vertices / np.linalg.norm(vertices[0]), faces.astype(np.int64)


def icosphere(subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    """A unit sphere: an icosahedron with each triangle split in four ``subdivisions`` times.

    Triangles: ``20 * 4**subdivisions``.
    """
    vertices, faces = _icosahedron()
    for _ in range(subdivisions):
        edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
        unique, which = np.unique(np.sort(edges, axis=1), axis=0, return_inverse=True)
        which = which.reshape(3, -1).T + vertices.shape[0]  # midpoint ids of edges 01, 12, 20
        midpoints = vertices[unique[:, 0]] + vertices[unique[:, 1]]
        vertices = np.concatenate([vertices, midpoints / np.linalg.norm(midpoints, axis=1, keepdims=True)])
        a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
        ab, bc, ca = which[:, 0], which[:, 1], which[:, 2]
        faces = np.concatenate(
            [
                np.column_stack([a, ab, ca]),
                np.column_stack([ab, b, bc]),
                np.column_stack([ca, bc, c]),
                np.column_stack([ab, bc, ca]),
            ]
        )
    return vertices, faces


def placed(vertices: np.ndarray, rotation: np.ndarray | None = None, translation=(0.0, 0.0, 0.0)) -> np.ndarray:
    """``vertices @ rotation.T + translation``; rotation must be proper (det +1) to keep the winding."""
    out = vertices if rotation is None else vertices @ np.asarray(rotation, dtype=np.float64).T
    return out + np.asarray(translation, dtype=np.float64)


def yaw(angle: float) -> np.ndarray:
    """(3, 3) rotation by ``angle`` radians about +z."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
