"""Shared meshes, ray generators and geometric helpers for the geometry tests.

Everything here is independent of the engines under test: meshes come from files or from
trimesh's generators, rays from seeded generators, and "is this point inside" from the
generalised winding number, not from a ray cast.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

# NumPy's AVX-512 loops of sin, cos, exp, ... (SVML) round differently from the loops other CPUs
# take, in the last bit; the scan digests (test_scan_hashes.py) are exact, so every machine takes
# the loops of a machine without AVX-512. It must be set before NumPy loads: nothing has imported
# it yet (checked).
os.environ.setdefault("NPY_DISABLE_CPU_FEATURES", "X86_V4 AVX512_ICL AVX512_SPR")
assert "numpy" not in sys.modules, "NumPy was imported before tests/conftest.py could set its CPU features"

import numpy as np  # noqa: E402 - after its CPU features are set
import pytest
import trimesh

DATA = Path(__file__).resolve().parent / "data"


# ---------------------------------------------------------------- meshes


def load_mesh(name: str, *, merge: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(vertices float64, faces int64) of a file in tests/data, as written (or merged by position)."""
    mesh = trimesh.load(DATA / name, process=False)
    assert isinstance(mesh, trimesh.Trimesh), f"{name} should load as one mesh"
    if merge:
        mesh = trimesh.Trimesh(mesh.vertices, mesh.faces, process=True)
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)


def closed(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    assert mesh.is_watertight, "a closed-mesh fixture must be watertight"
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)


@pytest.fixture(scope="session")
def spot() -> tuple[np.ndarray, np.ndarray]:
    """Spot the cow as in the file (UV seams keep duplicate vertices): 5,856 triangles."""
    return load_mesh("spot.obj")


@pytest.fixture(scope="session")
def spot_closed() -> tuple[np.ndarray, np.ndarray]:
    """Spot merged by position: one closed genus-0 surface."""
    vertices, faces = load_mesh("spot.obj", merge=True)
    assert trimesh.Trimesh(vertices, faces, process=False).is_watertight
    return vertices, faces


@pytest.fixture(scope="session")
def delft() -> tuple[np.ndarray, np.ndarray]:
    """36,271 triangles of Delft in RD New coordinates (about 8.5e4, 4.5e5 m), raw."""
    return load_mesh("delft.obj")


@pytest.fixture(scope="session")
def icosphere() -> tuple[np.ndarray, np.ndarray]:
    return closed(trimesh.creation.icosphere(subdivisions=2, radius=1.0))


@pytest.fixture(scope="session")
def torus() -> tuple[np.ndarray, np.ndarray]:
    """Major radius 1, minor radius 0.3: its core circle is x^2 + y^2 = 1, z = 0."""
    return closed(trimesh.creation.torus(major_radius=1.0, minor_radius=0.3, major_sections=48, minor_sections=24))


@pytest.fixture(scope="session")
def box() -> tuple[np.ndarray, np.ndarray]:
    """An axis-aligned box, centred on the origin, extents (1, 2, 3), 12 triangles."""
    return closed(trimesh.creation.box(extents=(1.0, 2.0, 3.0)))


def unit_square() -> tuple[np.ndarray, np.ndarray]:
    """[0,1]^2 at z = 0 as two triangles: face 0 is y <= x, face 1 is y >= x; both normals +z."""
    vertices = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=np.float64)
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    return vertices, faces


def terrain(cells: int = 100, *, seed: int = 7, offset=(0.0, 0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """A jittered heightfield over [0, cells]^2 m: 2 * cells^2 triangles.

    Built at the origin and then moved by ``offset`` in float64, so the same seed gives the
    same shape at every offset (up to float64 rounding of the sum).
    """
    rng = np.random.default_rng(seed)
    n = cells + 1
    gx, gy = np.meshgrid(np.arange(n, dtype=np.float64), np.arange(n, dtype=np.float64), indexing="ij")
    x = gx + rng.uniform(-0.3, 0.3, gx.shape)
    y = gy + rng.uniform(-0.3, 0.3, gy.shape)
    z = 3.0 * np.sin(x / 9.0) * np.cos(y / 13.0) + 0.8 * np.sin(x / 2.3 + y / 3.1) + rng.uniform(-0.15, 0.15, gx.shape)
    vertices = np.stack([x, y, z], axis=-1).reshape(-1, 3)
    index = np.arange(n * n).reshape(n, n)
    a, b = index[:-1, :-1].ravel(), index[1:, :-1].ravel()
    c, d = index[1:, 1:].ravel(), index[:-1, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], axis=1), np.stack([a, c, d], axis=1)])
    return vertices + np.asarray(offset, dtype=np.float64), faces


# ---------------------------------------------------------------- rays


def unit_rows(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def points_on_triangles(vertices: np.ndarray, faces: np.ndarray, n: int, rng: np.random.Generator) -> np.ndarray:
    """n points, uniform over the triangles' total area."""
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    face = rng.choice(faces.shape[0], size=n, p=area / area.sum())
    r1, r2 = rng.random(n), rng.random(n)
    flip = r1 + r2 > 1.0
    r1[flip], r2[flip] = 1.0 - r1[flip], 1.0 - r2[flip]
    return a[face] + r1[:, None] * (b[face] - a[face]) + r2[:, None] * (c[face] - a[face])


def rays_around(
    vertices: np.ndarray, faces: np.ndarray, n: int, *, seed: int, origin_box=None
) -> tuple[np.ndarray, np.ndarray]:
    """Random rays with |d| = 1 around a mesh: origins uniform in ``origin_box`` (lo, hi), by
    default the mesh's box grown by half on each side; half of them aimed near random surface
    points (mostly hits, many grazing), half in uniformly random directions."""
    rng = np.random.default_rng(seed)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    size = hi - lo
    if origin_box is None:
        origin_box = (lo - 0.5 * size, hi + 0.5 * size)
    box_lo, box_hi = (np.asarray(x, dtype=np.float64) for x in origin_box)
    origins = box_lo + (box_hi - box_lo) * rng.random((n, 3))
    aimed = n // 2
    targets = points_on_triangles(vertices, faces, aimed, rng) + rng.normal(
        scale=0.02 * np.linalg.norm(size), size=(aimed, 3)
    )
    directions = np.concatenate([targets - origins[:aimed], rng.normal(size=(n - aimed, 3))])
    return origins, unit_rows(directions)


def terrain_rays(cells: int, n: int, *, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """LiDAR-like rays over terrain(cells) at the origin: origins 2..25 m above the highest
    point of the terrain anywhere, elevation -85..-2 degrees (one in ten +5, a sure miss), |d| = 1."""
    rng = np.random.default_rng(seed)
    xy = rng.uniform(0.1 * cells, 0.9 * cells, (n, 2))
    z = 5.0 + rng.uniform(2.0, 25.0, n)
    azimuth = rng.uniform(0.0, 2.0 * np.pi, n)
    elevation = np.radians(rng.uniform(-85.0, -2.0, n))
    elevation[rng.random(n) < 0.1] = np.radians(5.0)
    directions = np.stack(
        [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)], axis=1
    )
    return np.column_stack([xy, z]), unit_rows(directions)


def vertex_and_edge_targets(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Every vertex used by a face and the midpoint of every edge, in float64."""
    return _targets_and_fans(vertices, faces)[0]


def _targets_and_fans(vertices: np.ndarray, faces: np.ndarray):
    """Targets as in vertex_and_edge_targets, and (target, face) pairs of the faces around each."""
    faces = np.asarray(faces, dtype=np.int64)
    face_index = np.arange(faces.shape[0])
    used, vertex_slot = np.unique(faces, return_inverse=True)
    vertex_owner = vertex_slot.reshape(faces.shape).ravel()
    vertex_face = np.repeat(face_index, 3)
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    edges, edge_slot = np.unique(edges, axis=0, return_inverse=True)
    edge_owner = used.size + edge_slot.ravel()
    edge_face = np.tile(face_index, 3)
    midpoints = 0.5 * (vertices[edges[:, 0]] + vertices[edges[:, 1]])
    targets = np.concatenate([vertices[used], midpoints])
    return targets, np.concatenate([vertex_owner, edge_owner]), np.concatenate([vertex_face, edge_face])


def crossing_targets(vertices: np.ndarray, faces: np.ndarray, origins: np.ndarray):
    """Targets (vertex_and_edge_targets) and, for a ray from origins (one per target, or one for
    all) to each, whether it crosses the surface there from inside to outside for certain.

    Every face around the target must face along the ray (n . d > 0 with outward normals, with a
    relative margin): the faces around it then cover a neighbourhood of it as seen along the ray,
    so a watertight engine must report a hit at t <= 1. A ray that only grazes the surface at the
    target (some face around it faces away) must hit somewhere, but not necessarily there.
    """
    targets, owner, face = _targets_and_fans(vertices, faces)
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    normals = unit_rows(np.cross(b - a, c - a))
    directions = unit_rows(targets - np.broadcast_to(origins, targets.shape))
    facing = np.full(targets.shape[0], np.inf)
    np.minimum.at(facing, owner, np.einsum("ij,ij->i", normals[face], directions[owner]))
    return targets, facing > 1e-9


# ---------------------------------------------------------------- inside or outside


def winding_numbers(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Generalised winding number of each point (1 inside a closed outward mesh, 0 outside).

    Sum of the triangles' signed solid angles over 4 pi, each from the formula of
    A. Van Oosterom, J. Strackee, "The Solid Angle of a Plane Triangle", IEEE TBME 30(2), 1983:
    tan(Omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|).
    """
    points = np.atleast_2d(points)
    out = np.empty(points.shape[0])
    tri = vertices[faces]
    step = max(1, 500_000 // max(1, faces.shape[0]))
    for start in range(0, points.shape[0], step):
        p = points[start : start + step, None, None, :]
        r = tri[None, :, :, :] - p
        a, b, c = r[:, :, 0], r[:, :, 1], r[:, :, 2]
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        numerator = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
        denominator = (
            la * lb * lc
            + np.einsum("ijk,ijk->ij", a, b) * lc
            + np.einsum("ijk,ijk->ij", b, c) * la
            + np.einsum("ijk,ijk->ij", c, a) * lb
        )
        out[start : start + step] = (2.0 * np.arctan2(numerator, denominator)).sum(axis=1) / (4.0 * np.pi)
    return out


def interior_points(vertices: np.ndarray, faces: np.ndarray, count: int, *, seed: int) -> np.ndarray:
    """``count`` points inside a closed mesh, each checked by its winding number, spread out
    and chosen far from the vertices (so they are well inside, not a rounding error away)."""
    rng = np.random.default_rng(seed)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    candidates = lo + (hi - lo) * rng.random((400, 3))
    inside = candidates[np.abs(winding_numbers(candidates, vertices, faces) - 1.0) < 1e-6]
    assert inside.shape[0] >= count, "too few interior candidates"
    clearance = np.min(np.linalg.norm(inside[:, None, :] - vertices[None, :, :], axis=-1), axis=1)
    chosen = [int(np.argmax(clearance))]
    while len(chosen) < count:  # farthest-point choice among the well-cleared half
        ok = np.flatnonzero(clearance >= np.median(clearance))
        spread = np.min(np.linalg.norm(inside[ok, None, :] - inside[None, chosen, :], axis=-1), axis=1)
        chosen.append(int(ok[np.argmax(spread)]))
    return inside[chosen]


# ---------------------------------------------------------------- comparing results


def hit_agreement(t_a: np.ndarray, t_b: np.ndarray) -> float:
    """Fraction of rays on which two engines agree about hit or miss."""
    return float(np.mean(np.isfinite(t_a) == np.isfinite(t_b)))


def range_error_percentile(t_a: np.ndarray, t_b: np.ndarray, q: float) -> float:
    """q-th percentile of |t_a - t_b| over the rays both engines hit (0 if there are none)."""
    both = np.isfinite(t_a) & np.isfinite(t_b)
    if not both.any():
        return 0.0
    return float(np.percentile(np.abs(t_a[both].astype(np.float64) - t_b[both].astype(np.float64)), q))
