"""The scenes and rays of the numerics report (``sensorsim bench numerics``).

Every case is a mesh and a ray set in float64, built near the origin and moved far away by
:func:`moved`. The base geometry is snapped to a grid of 2^-28 m (about 4 nm) and ray origins to
2^-29 m, and every offset is a whole number of metres on each axis: then, up to 1.6e7 m from
the origin, every moved coordinate, every edge midpoint and every aimed direction
(target - origin) is exact in float64. The moved copy is an exact translate of the base one,
so the float64 truth is the same at every offset, and any change of an engine's answers with
the offset is the engine's own doing. (Real data is not snapped; the difference is float64
rounding of a few nm, far below everything measured here. Delft, the real case, is not moved.)

- ``sphere``: an icosphere (radius 1 m), cast from inside at every vertex and edge midpoint.
- ``block``: the procedural terrain closed into a solid (60 m; long bottom strips), from inside.
- ``slivers``: an icosphere whose triangles are split at points 1e-6..0.1 of an edge from a
  corner (needles) and fanned around points 1e-6..1e-2 of a height from an edge (slivers,
  aspect up to 1e6): closed, cast from inside like the sphere.
- ``road``: a LiDAR 2 m above a 1.99 km road (grade 2e-4, crown, 3 mm roughness), elevations
  from -0.1 down to -1e-3 rad (and up to +1e-3, the misses), azimuths within 4 mrad of the road.
- ``delft``: tests/data/delft.obj in its national-grid coordinates (about 8.5e4, 4.5e5 m), rays
  from above aimed at its surface and in random directions. The file is in a source checkout,
  not in the package: callers may pass its path.

Closed cases also cast rays in random directions from their interior points.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

VERTEX_GRID = 2.0**-28
ORIGIN_GRID = 2.0**-29
#: The report's offsets (m) and the direction they are taken along (unit: 0.48^2+0.6^2+0.64^2 = 1).
OFFSETS = (0.0, 1e3, 1e5, 1e6, 5e6)
OFFSET_DIRECTION = np.array([0.48, 0.6, 0.64])
DELFT = Path(__file__).resolve().parents[2] / "tests" / "data" / "delft.obj"


@dataclass
class Case:
    """One scene of the report: float64 mesh and rays at the base position.

    closed : every ray starts inside a closed surface, so every ray must hit (a miss is a leak).
    movable : the case is reported at every offset of OFFSETS (else only where it is).
    """

    name: str
    description: str
    vertices: np.ndarray
    faces: np.ndarray
    origins: np.ndarray
    directions: np.ndarray
    closed: bool
    movable: bool = True
    well_posed: np.ndarray | None = None
    aimed: np.ndarray | None = None  # (R,) bool: aimed exactly at a vertex or an edge midpoint

    def posed(self) -> np.ndarray:
        """(R,) bool: rays whose closest hit is stable under a tiny perturbation of the ray.

        False only for rays aimed at a vertex or edge where the surface merely touches the ray
        (some triangle there faces back towards the origin): the exact answer is the target,
        and a ray one ulp aside rightly passes it and hits something farther. Such rays still
        count for leaks (from inside, every ray must hit), not for range or primitive errors.
        """
        return np.ones(self.origins.shape[0], dtype=bool) if self.well_posed is None else self.well_posed


def snap(values: np.ndarray, grid: float) -> np.ndarray:
    """Round to a multiple of ``grid`` (a power of two: the division and product are exact)."""
    return np.round(np.asarray(values, dtype=np.float64) / grid) * grid


def shift_for(offset_m: float) -> np.ndarray:
    """(3,) float64: the translation to ``offset_m`` metres along OFFSET_DIRECTION, whole metres."""
    return np.round(offset_m * OFFSET_DIRECTION)


def moved(case: Case, offset_m: float) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, origins) moved by shift_for(offset_m) in float64; raises if it is not exact."""
    shift = shift_for(offset_m)
    vertices, origins = case.vertices + shift, case.origins + shift
    if not (np.array_equal(vertices - shift, case.vertices) and np.array_equal(origins - shift, case.origins)):
        raise ValueError(f"{case.name}: moving by {offset_m} m is not exact in float64")
    return vertices, origins


# --------------------------------------------------------------------------- helpers


def winding_numbers(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Generalised winding number of each point: 1 inside a closed outward mesh, 0 outside.

    The sum of the triangles' signed solid angles over 4 pi, each from A. Van Oosterom,
    J. Strackee, "The Solid Angle of a Plane Triangle", IEEE TBME 30(2), 1983.
    """
    out = []
    for p in np.atleast_2d(points):
        r = vertices[faces] - p  # (m, 3, 3)
        a, b, c = r[:, 0], r[:, 1], r[:, 2]
        la, lb, lc = (np.linalg.norm(x, axis=1) for x in (a, b, c))
        numerator = np.einsum("ij,ij->i", a, np.cross(b, c))
        denominator = (
            la * lb * lc
            + np.einsum("ij,ij->i", a, b) * lc
            + np.einsum("ij,ij->i", b, c) * la
            + np.einsum("ij,ij->i", c, a) * lb
        )
        out.append(2.0 * np.arctan2(numerator, denominator).sum() / (4.0 * np.pi))
    return np.array(out)


def _check_closed(name: str, vertices: np.ndarray, faces: np.ndarray, origins: np.ndarray) -> None:
    import trimesh

    if not trimesh.Trimesh(vertices, faces, process=False).is_watertight:
        raise ValueError(f"{name}: the mesh is not closed")
    winding = winding_numbers(origins, vertices, faces)
    if not np.all(np.abs(winding - 1.0) < 1e-6):
        raise ValueError(f"{name}: an origin is not inside (winding numbers {winding})")


def targets_and_fans(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Every vertex used by a face and the midpoint of every edge (exact on the snapped grid),
    and the (target, face) pairs of the faces that contain each target."""
    faces = np.asarray(faces, dtype=np.int64)
    used, corner_target = np.unique(faces, return_inverse=True)
    sides = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    edges, side_edge = np.unique(sides, axis=0, return_inverse=True)
    midpoints = 0.5 * (vertices[edges[:, 0]] + vertices[edges[:, 1]])
    m = faces.shape[0]
    owner = np.concatenate([corner_target.ravel(), used.size + side_edge.ravel()])
    face = np.concatenate([np.repeat(np.arange(m), 3), np.tile(np.arange(m), 3)])
    return np.concatenate([vertices[used], midpoints]), owner, face


def crossing_at_target(vertices, faces, origin, targets, owner, face) -> np.ndarray:
    """(T,) bool: the ray from ``origin`` (inside, outward-wound mesh) to each target leaves
    through every triangle that contains the target (n . d > 0 with a relative margin)."""
    corners = vertices[faces[face]]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    area = np.linalg.norm(normals, axis=1)
    d = _unit(targets - origin)
    cosine = np.full(face.shape[0], np.inf)  # a zero-area triangle is never hit: it does not count
    some = area > 0.0
    cosine[some] = np.einsum("ij,ij->i", normals[some], d[owner[some]]) / area[some]
    facing = np.full(targets.shape[0], np.inf)
    np.minimum.at(facing, owner, cosine)
    return facing > 1e-9


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _from_inside(name, description, vertices, faces, origins, random_per_origin, seed) -> Case:
    """Rays from each origin to every vertex and edge midpoint, and in random directions."""
    vertices = snap(vertices, VERTEX_GRID)
    origins = snap(origins, ORIGIN_GRID)
    _check_closed(name, vertices, faces, origins)
    faces = np.asarray(faces, dtype=np.int64)
    targets, owner, face = targets_and_fans(vertices, faces)
    rng = np.random.default_rng(seed)
    o, d, posed, aimed = [], [], [], []
    for origin in origins:
        o.append(np.broadcast_to(origin, targets.shape))
        d.append(targets - origin)  # exact: both on the grid, well inside float64's range
        posed.append(crossing_at_target(vertices, faces, origin, targets, owner, face))
        aimed.append(np.ones(targets.shape[0], dtype=bool))
        o.append(np.broadcast_to(origin, (random_per_origin, 3)))
        d.append(_unit(rng.normal(size=(random_per_origin, 3))))
        posed.append(np.ones(random_per_origin, dtype=bool))
        aimed.append(np.zeros(random_per_origin, dtype=bool))
    return Case(
        name,
        description,
        vertices,
        faces,
        np.concatenate(o),
        np.concatenate(d),
        closed=True,
        well_posed=np.concatenate(posed),
        aimed=np.concatenate(aimed),
    )


# --------------------------------------------------------------------------- the cases


def sphere_case(subdivisions: int, random_per_origin: int) -> Case:
    import trimesh

    mesh = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    origins = np.array([[0.0, 0.0, 0.0], [0.3125, -0.25, 0.125], [-0.5, 0.375, -0.25], [0.0625, 0.5625, 0.4375]])
    return _from_inside(
        "sphere",
        f"icosphere r=1 m ({len(mesh.faces)} tris) from 4 inside points: vertices, edge midpoints, random",
        mesh.vertices,
        mesh.faces,
        origins,
        random_per_origin,
        seed=1,
    )


def block_case(triangles: int, random_per_origin: int) -> Case:
    from sensorsim.scenes import terrain

    mesh = terrain(triangles, seed=3, size_m=60.0, closed=True)
    vertices, faces = mesh.vertices, mesh.faces
    base = float(vertices[:, 2].min())
    origins = np.array([[3.0, -7.0, base + 4.0], [-21.5, 17.25, base + 8.5]])
    return _from_inside(
        "block",
        f"terrain closed into a 60 m solid ({len(faces)} tris) from 2 inside points",
        vertices,
        faces,
        origins,
        random_per_origin,
        seed=2,
    )


def slivers_mesh(subdivisions: int, seed: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """A closed icosphere of needles and slivers (see the module docstring); 12x the triangles."""
    import trimesh

    rng = np.random.default_rng(seed)
    base = trimesh.creation.icosphere(subdivisions=subdivisions, radius=1.0)
    v = np.asarray(base.vertices, dtype=np.float64)
    f = np.asarray(base.faces, dtype=np.int64)
    # 1. every edge split at a point 1e-6..0.1 of its length from one of its ends
    sides = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    edges, edge_of = np.unique(sides, axis=0, return_inverse=True)
    edge_of = edge_of.reshape(3, -1).T  # (m, 3): edges (0,1), (1,2), (2,0) of each face
    s = 10.0 ** rng.uniform(-6.0, -1.0, edges.shape[0])
    s = np.where(rng.random(edges.shape[0]) < 0.5, s, 1.0 - s)
    split = v[edges[:, 0]] + s[:, None] * (v[edges[:, 1]] - v[edges[:, 0]])
    split_id = v.shape[0] + np.arange(edges.shape[0])
    vertices = np.concatenate([v, split])
    p01, p12, p20 = (split_id[edge_of[:, k]] for k in range(3))
    a, b, c = f[:, 0], f[:, 1], f[:, 2]
    quarters = np.concatenate(
        [
            np.stack([a, p01, p20], 1),
            np.stack([p01, b, p12], 1),
            np.stack([p20, p12, c], 1),
            np.stack([p01, p12, p20], 1),
        ]
    )
    # 2. every quarter fanned around a point just off one of its edges, towards the third corner
    q = quarters
    side = rng.integers(0, 3, q.shape[0])
    e0 = q[np.arange(q.shape[0]), side]
    e1 = q[np.arange(q.shape[0]), (side + 1) % 3]
    e2 = q[np.arange(q.shape[0]), (side + 2) % 3]
    along = np.asarray(rng.uniform(0.2, 0.8, q.shape[0]))
    off = np.full(q.shape[0], 10.0) ** rng.uniform(-6.0, -2.0, q.shape[0])
    foot = vertices[e0] + along[:, None] * (vertices[e1] - vertices[e0])
    apex = foot + off[:, None] * (vertices[e2] - foot)
    apex_id = vertices.shape[0] + np.arange(q.shape[0])
    vertices = np.concatenate([vertices, apex])
    faces = np.concatenate([np.stack([p, q, apex_id], 1) for p, q in ((e0, e1), (e1, e2), (e2, e0))])
    return vertices, faces


def slivers_case(subdivisions: int, random_per_origin: int) -> Case:
    vertices, faces = slivers_mesh(subdivisions)
    origins = np.array([[0.125, 0.0625, -0.1875], [-0.375, -0.25, 0.3125]])
    return _from_inside(
        "slivers",
        f"icosphere of needles and slivers, aspect to 1e6 ({len(faces)} tris), from 2 inside points",
        vertices,
        faces,
        origins,
        random_per_origin,
        seed=5,
    )


ROAD_LENGTH = 1990.0
ROAD_GRADE = 2e-4
LIDAR_HEIGHT = 2.0


def road_height(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """The road's surface without roughness: a 2e-4 grade along x and a 2 cm crown across."""
    return ROAD_GRADE * (x + ROAD_LENGTH / 2.0) - 0.02 * (y / 6.0) ** 2


def road_case(elevations: int, azimuths: int, seed: int = 6) -> Case:
    rng = np.random.default_rng(seed)
    x_axis = np.linspace(-ROAD_LENGTH / 2.0, ROAD_LENGTH / 2.0, 251)  # 8 m cells along
    y_axis = np.linspace(-6.0, 6.0, 7)  # 2 m cells across
    x, y = np.meshgrid(x_axis, y_axis, indexing="ij")
    x[1:-1, :] += rng.uniform(-2.0, 2.0, x[1:-1, :].shape)
    y[:, 1:-1] += rng.uniform(-0.5, 0.5, y[:, 1:-1].shape)
    z = road_height(x, y) + rng.uniform(-0.003, 0.003, x.shape)
    vertices = snap(np.column_stack([x.ravel(), y.ravel(), z.ravel()]), VERTEX_GRID)
    rows, cols = x.shape
    index = np.arange(rows * cols).reshape(rows, cols)
    a, b = index[:-1, :-1].ravel(), index[1:, :-1].ravel()
    c, d = index[1:, 1:].ravel(), index[:-1, 1:].ravel()
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    x0 = -ROAD_LENGTH / 2.0 + 10.0
    origin = snap(np.array([x0, 0.0, float(road_height(np.array(x0), np.array(0.0))) + LIDAR_HEIGHT]), ORIGIN_GRID)
    grazing = elevations * 7 // 8
    elevation = np.concatenate([-np.geomspace(1e-1, 1e-3, grazing), np.linspace(-9e-4, 1e-3, elevations - grazing)])
    azimuth = np.linspace(-4e-3, 4e-3, azimuths)
    el, az = np.meshgrid(elevation, azimuth, indexing="ij")
    el, az = el.ravel(), az.ravel()
    directions = np.column_stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    origins = np.broadcast_to(origin, directions.shape).copy()
    return Case(
        "road",
        f"LiDAR 2 m above a 1.99 km road ({len(faces)} tris), elevation -0.1..-1e-3 rad and misses to +1e-3",
        vertices,
        faces,
        origins,
        directions,
        closed=False,
    )


def delft_case(rays: int, seed: int = 7, path: Path | str = DELFT) -> Case | None:
    """The Delft block as stored (not snapped, not moved); None if ``path`` does not exist."""
    path = Path(path)
    if not path.exists():
        return None
    import trimesh

    mesh: Any = trimesh.load(path, process=False)  # a Trimesh for an OBJ file
    vertices, faces = np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64)
    rng = np.random.default_rng(seed)
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    origins = rng.uniform(lo + [0.0, 0.0, 1.0], hi + [0.0, 0.0, 30.0], (rays, 3))
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    area = 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)
    aimed = 3 * rays // 4
    face = rng.choice(faces.shape[0], size=aimed, p=area / area.sum())
    r1, r2 = rng.random(aimed), rng.random(aimed)
    flip = r1 + r2 > 1.0
    r1[flip], r2[flip] = 1.0 - r1[flip], 1.0 - r2[flip]
    targets = a[face] + r1[:, None] * (b[face] - a[face]) + r2[:, None] * (c[face] - a[face])
    targets += rng.normal(scale=0.3, size=targets.shape)
    directions = _unit(np.concatenate([targets - origins[:aimed], rng.normal(size=(rays - aimed, 3))]))
    return Case(
        "delft",
        f"Delft, {len(faces)} tris in RD New coordinates, rays from above (3/4 aimed at the surface)",
        vertices,
        faces,
        origins,
        directions,
        closed=False,
        movable=False,
    )


def report_cases(quick: bool = False, delft: Path | str = DELFT) -> list[Case]:
    """The report's cases; ``quick`` makes each about five times smaller; ``delft``: the mesh file
    of the Delft case (left out if it does not exist)."""
    cases: list[Case | None]
    if quick:
        cases = [sphere_case(2, 256), block_case(600, 256), slivers_case(1, 256), road_case(64, 16)]
    else:
        cases = [sphere_case(3, 1024), block_case(3000, 2048), slivers_case(2, 2048), road_case(256, 64)]
    cases.append(delft_case(3000 if quick else 16000, path=delft))
    return [case for case in cases if case is not None]
