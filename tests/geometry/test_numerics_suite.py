"""The stiff and extreme cases of the numerics issue, on the default kernel.

Every case states its expected behaviour in a comment above it. "The truth" is the float64
reference engine with exact rational arithmetic for the rays it cannot decide
(sensorsim.testing.exact.decide); "the float inputs" are the float32 vertices and rays the native
scene really traces (its anchored frame, ray.h's rounding). Where a case is sensitive to the
rounding of the inputs, a ray counts as undetermined when the exact answer on the float inputs
differs from the exact answer on the double inputs, or when it passes closer to an edge than
the resolution float32 can have there (a window W derived in each test from u = 2^-24, the
size of the local coordinates, the distance along the ray and, when grazing, the angle): no
float32 engine can know better. Each test also checks that most of its rays are determined.

The last tests check the default kernel's promise on reduced versions of the numerics report's
scenes (sensorsim.bench.numerics_cases) and that the plain record in world coordinates really
shows the weakness the report contrasts it with.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import itertools
import platform
from fractions import Fraction

import numpy as np
import pytest
import trimesh
from conftest import DATA

from sensorsim import Scene
from sensorsim.bench import numerics_cases as cases
from sensorsim.bench.numerics import case_truth, cast_kernel, native_float_rays, row_for
from sensorsim.geometry.reference import ReferenceScene
from sensorsim.testing.exact import decide, exact_pairs, filtered_pairs

U32 = 2.0**-24  # float32 unit roundoff
FIELDS = ("t_hit", "primitive_ids", "geometry_ids", "primitive_uvs", "primitive_normals")


# ------------------------------------------------------------------ helpers


def truth_of(vertices, faces, origins, directions, *engine_hits):
    """Exact truth (float64 reference + exact arithmetic) for (R, 3) float64 rays."""
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    origins = np.asarray(origins, dtype=np.float64)
    directions = np.asarray(directions, dtype=np.float64)
    reference = ReferenceScene(vertices, faces)
    engines = [np.asarray(h.primitive_ids, np.int64) for h in engine_hits]
    return decide(vertices, faces, origins, directions, reference, engines)


def float_inputs(scene, vertices, origins, directions):
    """The float32 vertices and rays ``scene`` traces, as float64: (vertices, origins, directions)."""
    anchor = scene.anchor
    o32, d32, _ = native_float_rays(np.asarray(origins, np.float64), np.asarray(directions, np.float64), anchor)
    v32 = (np.asarray(vertices, np.float64) - anchor).astype(np.float32).astype(np.float64)
    return v32, o32.astype(np.float64), d32.astype(np.float64)


def assert_bit_identical(a, b, context=""):
    for name in FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        assert np.array_equal(x.view(np.uint8), y.view(np.uint8)), f"{context}{name} differs"


def unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def grid_surface(xs, ys, height, jitter=0.0, seed=0):
    """A triangulated height field over the grid xs x ys (border vertices not jittered)."""
    rng = np.random.default_rng(seed)
    x, y = np.meshgrid(xs, ys, indexing="ij")
    if jitter:
        x[1:-1, 1:-1] += rng.uniform(-jitter, jitter, x[1:-1, 1:-1].shape)
        y[1:-1, 1:-1] += rng.uniform(-jitter, jitter, y[1:-1, 1:-1].shape)
    vertices = np.column_stack([x.ravel(), y.ravel(), height(x, y).ravel()])
    index = np.arange(x.size).reshape(x.shape)
    a, b = index[:-1, :-1].ravel(), index[1:, :-1].ravel()
    c, d = index[1:, 1:].ravel(), index[:-1, 1:].ravel()
    return vertices, np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


# ------------------------------------------------------------------ the exact arbiter itself


def _fraction_test(o, d, a, b, c):
    """Moller-Trumbore written out in Fractions, the plainest exact version (closed triangle)."""
    o, d, a, b, c = ([Fraction(float(x)) for x in v] for v in (o, d, a, b, c))
    e1 = [b[i] - a[i] for i in range(3)]
    e2 = [c[i] - a[i] for i in range(3)]
    s = [o[i] - a[i] for i in range(3)]

    def cross(x, y):
        return [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]

    def dot(x, y):
        return sum(x[i] * y[i] for i in range(3))

    p = cross(d, e2)
    det = dot(e1, p)
    if det == 0:
        return False, None
    u = dot(s, p) / det
    q = cross(s, e1)
    v = dot(d, q) / det
    t = dot(e2, q) / det
    ok = u >= 0 and v >= 0 and u + v <= 1 and t >= 0
    return ok, t if ok else None


def test_exact_test_agrees_with_plain_fractions_and_the_filter_never_lies():
    # Expected: the integer-scaled exact test gives the same hit and the same Fraction t as
    # the plain Fraction formulation on every pair, including rays exactly through an edge
    # midpoint or a vertex (hits: the triangle is closed), rays lying in the plane (misses),
    # zero-area triangles (misses), and coordinates from 1e-3 to 1e7 with directions down to
    # 2e-199; and float64's filtered test is never certain of the wrong answer.
    rng = np.random.default_rng(40)
    n = 1500
    scale = 10.0 ** rng.uniform(-3, 7, (n, 1))
    a = np.round(rng.normal(size=(n, 3)) * scale * 2**10) / 2**10
    b = a + np.round(rng.normal(size=(n, 3)) * 2**20) / 2**20
    c = a + np.round(rng.normal(size=(n, 3)) * 2**20) / 2**20
    o = a + np.round(rng.normal(size=(n, 3)) * 2**20) / 2**20 * 3
    kind = rng.integers(0, 5, n)
    interior = a + 0.3 * (b - a) + 0.3 * (c - a)
    targets = np.where((kind == 0)[:, None], 0.5 * (a + b), np.where((kind == 1)[:, None], c, interior))
    d = targets - o  # exact: all on a fine dyadic grid
    d[kind == 3] = rng.normal(size=(int((kind == 3).sum()), 3))
    in_plane = kind == 4
    o[in_plane] = a[in_plane] - (b[in_plane] - a[in_plane])  # on the line through a and b
    d[in_plane] = b[in_plane] - a[in_plane]  # along it: in the plane
    c[::97] = a[::97] + 2.0 * (b[::97] - a[::97])  # collinear: zero area
    d[::7] *= 2.0**-660  # about 2e-199: exact, so the aimed rays still pass exactly through their targets
    hit, t = exact_pairs(o, d, a, b, c)
    for i in range(n):
        expected_hit, expected_t = _fraction_test(o[i], d[i], a[i], b[i], c[i])
        assert hit[i] == expected_hit and t[i] == expected_t, f"pair {i}"
    collinear = np.zeros(n, bool)
    collinear[::97] = True
    assert hit[(kind <= 1) & ~collinear].all()  # through an edge midpoint or a vertex: on the closed triangle
    assert not hit[in_plane].any() and not hit[::97].any()
    status = filtered_pairs(o, d, a, b, c)
    assert not np.any((status == 1) & ~hit) and not np.any((status == -1) & hit)
    assert (status != 0).sum() > n // 4  # the filter does decide the clear cases


# ------------------------------------------------------------------ shared edges and vertices

CLOSED = {
    "sphere": lambda: cases.sphere_case(2, 256),
    "block": lambda: cases.block_case(600, 256),
    "slivers": lambda: cases.slivers_case(1, 256),
}


@pytest.fixture(scope="module")
def closed_cases():
    return {name: build() for name, build in CLOSED.items()}


@pytest.mark.parametrize("name", list(CLOSED))
@pytest.mark.parametrize("offset", [0.0, 1e3, 1e6, 1e7], ids=["0", "1e3", "1e6", "1e7"])
def test_rays_through_shared_vertices_and_edges_of_closed_meshes_never_leak(closed_cases, name, offset):
    # Rays from inside a closed mesh aimed exactly at every vertex and every edge midpoint
    # (exact in float64), plus random directions; the mesh moved to `offset` m. Expected:
    # every ray hits something (the record test's bounds send every ray near an edge to the
    # watertight test, whose shared-edge values are bit-identical for both neighbours). On the
    # sphere, also: a ray aimed at a vertex or midpoint reports a triangle that contains it
    # (every such triangle is an exact tie; rounding the ray may pick any of them).
    case = closed_cases[name]
    run = cast_kernel(case, None, offset)
    leaked = np.flatnonzero(run["prim"] < 0)
    assert leaked.size == 0, (
        f"{name} at {offset:g} m: {leaked.size} of {run['prim'].size} rays leaked, e.g. origin "
        f"{run['origins'][leaked[0]].tolist()} direction {case.directions[leaked[0]].tolist()}"
    )
    if name == "sphere":
        truth = case_truth(case, [run["prim"]])
        aimed = np.flatnonzero(case.aimed)
        ok = truth.accepts(aimed, run["prim"][aimed])
        assert ok.all(), f"{int((~ok).sum())} aimed rays report a triangle that does not contain their target"


@pytest.mark.parametrize("name", list(CLOSED))
def test_exact_moves_from_1e3_to_1e7_m_change_nothing(closed_cases, name):
    # The same mesh and rays moved by whole metres to 1e3, 1e5, 1e6, 5e6 and 1e7 m (exact in
    # float64). Expected: bit-identical results at every offset: the scene subtracts its anchor
    # in double, so the float32 frame it traces in is the same whatever the offset.
    case = closed_cases[name]
    base = Scene(case.vertices, case.faces).cast_rays(case.origins, case.directions)
    for offset in (1e3, 1e5, 1e6, 5e6, 1e7):
        vertices, origins = cases.moved(case, offset)
        moved = Scene(vertices, case.faces).cast_rays(origins, case.directions)
        assert_bit_identical(moved, base, f"{name} at {offset:g} m: ")


# ------------------------------------------------------------------ grazing angles

GRAZING = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7]


def _tilted_patch():
    """[-20, 20]^2 m on the plane z = 0.3 x - 0.2 y + 7, a jittered grid of 3,200 triangles."""
    g = np.linspace(-20.0, 20.0, 41)
    return grid_surface(g, g, lambda x, y: 0.3 * x - 0.2 * y + 7.0, jitter=0.3, seed=11)


@pytest.mark.parametrize("theta", GRAZING)
def test_grazing_rays_over_an_open_patch(theta):
    # Rays meeting a tilted 40 m patch at angle theta, landing at points spread over 1.5 times
    # its width (some beyond its border), from 15 m before the landing point; one in five
    # instead rises away from the patch at theta from 1 m above it.
    # Expected: hit/miss agrees with the exact truth on every determined ray, and the range
    # error is at most W = 8 u R / theta (u = 2^-24, R the largest local coordinate). Why W:
    # float32 fixes each stored vertex and the ray origin to u R, moving the surface under the
    # ray by a few u R, which a ray at angle theta turns into u R / theta along the surface
    # (8 covers two displaced points, the direction's rounding and the test's arithmetic).
    # Undetermined: a landing point within W of the border, or one whose exact answer changes
    # between the double and the float inputs. At 1e-7 rad W exceeds the patch (float32 cannot
    # tell where such a ray lands), so only the rising rays are checked there: they never hit.
    vertices, faces = _tilted_patch()
    rng = np.random.default_rng(int(-np.log10(theta)))
    n = 2500
    xy = rng.uniform(-30.0, 30.0, (n, 2))
    landing = np.column_stack([xy, 0.3 * xy[:, 0] - 0.2 * xy[:, 1] + 7.0])
    normal = unit([-0.3, 0.2, 1.0])
    tangent = unit(np.cross(normal, rng.normal(size=(n, 3))))
    rising = rng.random(n) < 0.2
    sign = np.where(rising, 1.0, -1.0)[:, None]
    directions = np.cos(theta) * tangent + sign * np.sin(theta) * normal
    origins = np.where(rising[:, None], landing + normal, landing - 15.0 * directions)
    scene = Scene(vertices, faces)
    hits = scene.cast_rays(origins, directions)
    truth = truth_of(vertices, faces, origins, directions, hits)
    v32, o32, d32 = float_inputs(scene, vertices, origins, directions)
    truth32 = truth_of(v32, faces, o32, d32, hits)
    reach = max(np.abs(v32).max(), np.abs(o32).max())
    window = 8.0 * U32 * reach / theta
    to_border = 20.0 - np.abs(xy).max(axis=1)  # > 0 on the patch
    truth_hit, truth32_hit = truth.primitive_ids >= 0, truth32.primitive_ids >= 0
    undetermined = ~rising & ((np.abs(to_border) < window) | (truth_hit != truth32_hit))
    assert not truth_hit[rising].any()  # the geometry of the case
    wrong = np.flatnonzero(~undetermined & (hits.hit != truth_hit))
    assert wrong.size == 0, (
        f"theta {theta:g}: hit/miss differs from the truth on {wrong.size} determined rays, e.g. landing "
        f"{landing[wrong[0]].tolist()} ({to_border[wrong[0]]:.3g} m inside the border, window {window:.3g} m)"
    )
    both = hits.hit & truth_hit
    error = np.abs(hits.t_hit[both] - truth.t[both])
    assert error.max() <= window, f"theta {theta:g}: range error {error.max():.3g} m > {window:.3g} m"
    if theta >= 1e-5:  # the check has teeth: most landing rays are determined
        assert undetermined.sum() < 0.5 * (~rising).sum(), f"{undetermined.sum()} undetermined rays"


def _rotated_box(cells: int = 8):
    """A closed 40 m cube with tessellated faces, turned about a generic axis (no axis-aligned planes)."""
    g = np.linspace(-20.0, 20.0, cells + 1)
    vertices, faces = [], []
    count = 0
    for axis in range(3):
        for side in (-20.0, 20.0):
            u, v = np.meshgrid(g, g, indexing="ij")
            p = np.zeros((u.size, 3))
            p[:, axis] = side
            p[:, (axis + 1) % 3] = u.ravel()
            p[:, (axis + 2) % 3] = v.ravel()
            index = np.arange(u.size).reshape(u.shape) + count
            a, b = index[:-1, :-1].ravel(), index[1:, :-1].ravel()
            c, d = index[1:, 1:].ravel(), index[:-1, 1:].ravel()
            tris = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
            faces.append(tris if side > 0 else tris[:, ::-1])
            vertices.append(p)
            count += u.size
    mesh = trimesh.Trimesh(np.concatenate(vertices), np.concatenate(faces), process=False)
    mesh.merge_vertices()
    assert mesh.is_watertight
    rotation = trimesh.transformations.rotation_matrix(0.7, [0.3, -0.5, 0.81])[:3, :3]
    return np.asarray(mesh.vertices) @ rotation.T, np.asarray(mesh.faces), rotation


@pytest.mark.parametrize("theta", GRAZING)
def test_grazing_rays_inside_a_closed_box_never_leak(theta):
    # Rays 0.1 mm above the inside of a closed, generically rotated 40 m box's bottom, going
    # down at theta (landing 0.1 mm / theta ahead, or reaching a wall first) or rising at theta.
    # The origin stays inside after float32 rounding (it moves by < 4e-6 m). Expected: every
    # ray hits, at every angle: being watertight does not depend on how well t is conditioned.
    vertices, faces, rotation = _rotated_box()
    rng = np.random.default_rng(50)
    n = 2000
    local = np.column_stack([rng.uniform(-19.0, 19.0, (n, 2)), np.full(n, -20.0 + 1e-4)])
    heading = rng.uniform(0.0, 2.0 * np.pi, n)
    sign = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    d_local = np.column_stack([np.cos(theta) * np.cos(heading), np.cos(theta) * np.sin(heading), sign * np.sin(theta)])
    origins, directions = local @ rotation.T, d_local @ rotation.T
    hits = Scene(vertices, faces).cast_rays(origins, directions)
    leaked = np.flatnonzero(~hits.hit)
    assert leaked.size == 0, f"theta {theta:g}: {leaked.size} of {n} rays leaked"


# ------------------------------------------------------------------ rays in the plane, signed zeros


def test_a_ray_lying_in_a_triangles_plane_misses():
    # Rays lying exactly in the plane of a triangle (x = y, exact in float32): across its
    # interior, along an edge, through a vertex, and starting inside it. Expected: all miss
    # (a ray parallel to the plane never hits it; the record test's t is 0 * inf = NaN or
    # +-inf and is rejected), with the documented miss values; the reference agrees.
    vertices = np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    origins = np.array([[-1, -1, 0.25], [-1, -1, 0], [2, 2, -1], [0.25, 0.25, 0.5], [0.5, 0.5, 0.25], [-1, -1, 1]])
    directions = np.array([[1, 1, 0], [1, 1, 0], [-1, -1, 1], [1, 1, -0.5], [0, 0, 1], [1, 1, -1]], dtype=float)
    assert np.allclose(origins[:, 0], origins[:, 1]) and np.allclose(directions[:, 0], directions[:, 1])
    for engine in (Scene, ReferenceScene):
        hits = engine(vertices, [[0, 1, 2]]).cast_rays(origins, directions)
        assert not hits.hit.any(), f"{engine.__name__}: {hits.t_hit}"
        assert np.all(hits.primitive_ids == -1) and np.all(hits.primitive_normals == 0)


def test_signed_zero_components_give_bit_identical_results(box):
    # Axis-aligned rays from inside and outside a box, through its faces, edges and corners,
    # with every combination of +0.0 and -0.0 in the zero components of origin and direction.
    # Expected: bit-identical results in every field (the ray setup canonicalises -0 to +0, so
    # 1/d is +inf for both and no slab test sees -inf).
    vertices, faces = box
    scene = Scene(vertices, faces)
    half = np.abs(vertices).max(axis=0)
    starts = [
        np.zeros(3),
        np.array([0, half[1], 0]),
        np.array([half[0], half[1], 0]),
        half.copy(),
        np.array([0, 0, -3.0]),
    ]
    for axis, sign in itertools.product(range(3), (1.0, -1.0)):
        for start in starts:
            o = start.copy()
            o[axis] = -sign * 5.0 * half[axis] if np.any(start) else 0.0
            d = np.zeros(3)
            d[axis] = sign
            zero_slots = [i for i in range(3) if d[i] == 0.0]
            o_zero = [i for i in range(3) if o[i] == 0.0]
            reference_hit = scene.cast_rays(o[None], d[None])
            for d_signs in itertools.product((0.0, -0.0), repeat=len(zero_slots)):
                for o_signs in itertools.product((0.0, -0.0), repeat=len(o_zero)):
                    dd, oo = d.copy(), o.copy()
                    dd[zero_slots] = d_signs
                    oo[o_zero] = o_signs
                    assert_bit_identical(scene.cast_rays(oo[None], dd[None]), reference_hit, f"o={oo} d={dd}: ")


@pytest.mark.slow
def test_origins_exactly_on_bounding_box_planes():
    # A 3 x 3 x 3 lattice of unit cubes 2 m apart: the BVH's boxes lie on the cubes' faces.
    # Rays start exactly on those planes and run along them (d_x = 0: the slab test meets
    # 0 * inf) or across them. Expected: hit/miss as the exact truth on every ray; where several
    # triangles are hit at the same exact distance (a ray along a face's plane meets the edges
    # of the faces around it), the lowest id, as the contract says; t within 2 float32 ulps
    # (every input is exact in float32).
    vertices, faces = [], []
    for count, (i, j, k) in enumerate(itertools.product(range(3), repeat=3)):
        cube = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
        vertices.append(np.asarray(cube.vertices) + [2.0 * i, 2.0 * j, 2.0 * k])
        faces.append(np.asarray(cube.faces) + 8 * count)
    vertices, faces = np.concatenate(vertices), np.concatenate(faces)
    g = np.arange(-1.0, 5.01, 0.25)
    directions = np.array(
        [[0, 1, 0], [0, 0, 1], [0, -1, 0], [0, 1, 1], [1, 0, 0], [-1, 0, 0], [0, 0.5, -1]], dtype=float
    )
    o, d = [], []
    for plane in (-0.5, 0.5, 1.5, 2.5, 3.5, 4.5):
        for y, z in itertools.product(g, g):
            for direction in directions:
                o.append([plane, y, z])
                d.append(direction)
    origins, directions = np.array(o), np.array(d)
    for axes in ([0, 1, 2], [1, 2, 0], [2, 0, 1]):  # the planes normal to x, then y, then z
        v, oo, dd = vertices[:, axes], origins[:, axes], directions[:, axes]
        hits = Scene(v, faces).cast_rays(oo, dd)
        truth = truth_of(v, faces, oo, dd, hits)
        differ = np.flatnonzero(hits.hit != (truth.primitive_ids >= 0))
        assert differ.size == 0, f"axes {axes}: hit/miss differs on {differ.size} rays, e.g. {oo[differ[0]]}"
        both = hits.hit
        np.testing.assert_array_equal(hits.primitive_ids[both], truth.primitive_ids[both])
        ulp = np.spacing(truth.t[both].astype(np.float32)).astype(np.float64)
        assert np.all(np.abs(hits.t_hit[both] - truth.t[both]) <= 2 * ulp)


# ------------------------------------------------------------------ degenerate, thin, tiny and huge triangles


def test_zero_area_triangles_are_left_out_and_never_hit():
    # Collinear corners, a repeated corner, and a triangle whose corners are distinct in
    # double but coincide in the stored float32 frame (1e-7 m apart, 60 m from the anchor),
    # next to a unit square. Expected: all three left out and counted in stats, never hit,
    # even by rays along or through them; the square is hit as by the reference.
    vertices = np.array(
        [
            [0, 0, 1],
            [1, 1, 1],
            [2, 2, 1],
            [3, 3, 1],
            [4, 3, 1],
            [60.0, 60.0, 1.0],
            [60.0 + 1e-7, 60.0, 1.0],
            [60.0, 60.0 + 1e-7, 1.0],
            [0, 0, 0],
            [1, 0, 0],
            [1, 1, 0],
            [0, 1, 0],
            [-60, -60, 0],
        ],
        dtype=np.float64,
    )
    faces = np.array([[0, 1, 2], [3, 4, 3], [5, 6, 7], [8, 9, 10], [8, 10, 11]])
    scene = Scene(vertices, faces)
    assert scene.stats["left_out_zero_area"] == 3 and scene.stats["triangles_kept"] == 2
    assert ReferenceScene(vertices, faces).stats["left_out_zero_area"] == 2  # float64 keeps the third
    origins = np.array([[-1, -1, 1], [0.5, 0.5, 2], [3.5, 3, 2], [60 + 2e-8, 60 + 2e-8, 2], [0.3, 0.6, 2], [59, 60, 1]])
    directions = np.array([[1, 1, 0], [0, 0, -1], [0, 0, -1], [0, 0, -1], [0, 0, -1], [1, 0, 0]], dtype=float)
    hits = scene.cast_rays(origins, directions)
    assert set(hits.primitive_ids.tolist()) <= {-1, 3, 4}
    reference = ReferenceScene(vertices, faces).cast_rays(origins, directions)
    np.testing.assert_array_equal(hits.primitive_ids[[1, 4]], reference.primitive_ids[[1, 4]])


def _signed_edge_distance(points, a, b, c):
    """Distance of each point (in the plane of a, b, c) to the triangle's boundary: > 0 inside."""
    n = unit(np.cross(b - a, c - a))
    out = np.full(points.shape[0], np.inf)
    for p, q in ((a, b), (b, c), (c, a)):
        edge = unit(q - p)
        out = np.minimum(out, np.einsum("ij,j->i", np.cross(np.broadcast_to(edge, points.shape), points - p), n))
    return out


def _check_small_triangle(vertices, rng, height, standoff):
    """Rays at points inside and just outside a triangle (within `height` m of its long edge
    a -> b, either side), from `standoff` m away, straight down its normal and at 45 degrees.

    Expected: hit/miss as the exact truth wherever float32 can tell, i.e. except where the
    exact answers on the double and the float inputs differ, or the point lies within
    W = 8 u (R + D) of the boundary: float32 holds positions to u R in the scene's frame
    (R its largest local coordinate) and carries u D of error along a ray of length D.
    Returns the range errors of the rays both hit and the fraction of rays determined.
    """
    a, b, c = vertices
    n = 400
    s = rng.uniform(0.05, 0.95, n)
    across = unit(np.cross(unit(np.cross(b - a, c - a)), b - a))  # in the plane, towards c
    points = a + s[:, None] * (b - a) + rng.uniform(-1.0, 1.0, n)[:, None] * height * across
    normal = unit(np.cross(b - a, c - a))
    tilt = unit(np.cross(normal, rng.normal(size=(n, 3))))
    directions = np.concatenate([np.tile(-normal, (n, 1)), unit(tilt - normal)])
    points = np.concatenate([points, points])
    origins = points - standoff * directions
    faces = [[0, 1, 2]]
    scene = Scene(vertices, faces)
    hits = scene.cast_rays(origins, directions)
    truth = truth_of(vertices, faces, origins, directions, hits)
    v32, o32, d32 = float_inputs(scene, vertices, origins, directions)
    truth32 = truth_of(v32, faces, o32, d32, hits)
    truth_hit = truth.primitive_ids >= 0
    window = 8.0 * U32 * (max(np.abs(v32).max(), np.abs(o32).max()) + standoff)
    determined = (truth_hit == (truth32.primitive_ids >= 0)) & (np.abs(_signed_edge_distance(points, a, b, c)) > window)
    wrong = np.flatnonzero(determined & (hits.hit != truth_hit))
    assert wrong.size == 0, f"{wrong.size} determined rays differ from the truth, e.g. at {points[wrong[0]].tolist()}"
    both = hits.hit & truth_hit
    return np.abs(hits.t_hit[both] - truth.t[both]), determined.mean()


def _needle():
    """A 1 m triangle 1e-6 m high (aspect 1e6), turned generically."""
    rotation = trimesh.transformations.rotation_matrix(0.9, [0.2, 0.7, -0.4])[:3, :3]
    return np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.37, 1e-6, 0.0]]) @ rotation.T + [3.0, -2.0, 1.5]


def test_a_needle_of_aspect_1e6_is_hit_inside_and_missed_outside():
    # The needle near its anchor; rays at points inside it and up to 1e-6 m outside its long
    # edge, from 1 cm away, along its normal and at 45 degrees. Expected: hit/miss as the
    # exact truth wherever float32 can tell (_check_small_triangle: here W = 2.4e-7 m, a
    # quarter of the needle's height, so most rays are determined).
    _, determined = _check_small_triangle(_needle(), np.random.default_rng(60), height=1e-6, standoff=0.01)
    assert determined > 0.5


def test_the_range_to_a_needle_is_accurate():
    # The same rays. Expected: range error below 1e-7 m (the inputs are held to u R = 3e-8 m;
    # the record's plane gives t to that accuracy whatever the triangle's shape).
    error, _ = _check_small_triangle(_needle(), np.random.default_rng(60), height=1e-6, standoff=0.01)
    assert error.max() < 1e-7, f"range error up to {error.max():.3g} m at 1 cm"


def test_a_tiny_triangle_is_resolved_near_its_anchor_and_left_out_far_from_it():
    # A triangle 1e-6 m across. Alone, its anchor is its centre. Seen from 1 mm away: expected
    # hit/miss as the exact truth wherever float32 can tell (W = 8e-10 m here) and a range
    # error below 1e-10 m. Seen from 1 m away float32 carries ~6e-8 m of error along the ray,
    # so only points farther than W = 5e-7 m from its edges are determined (its middle).
    # 80 m from the anchor of a larger scene (float32 steps 7.6e-6 m there) its corners round
    # onto one point. Expected: left out as zero-area, counted in stats, never hit.
    tiny = np.array([[0.0, 0.0, 0.0], [1e-6, 0.0, 0.0], [0.3e-6, 0.8e-6, 0.0]]) + [3.2, -1.7, 0.4]
    error, determined = _check_small_triangle(tiny, np.random.default_rng(61), height=0.8e-6, standoff=1e-3)
    assert determined > 0.9 and error.max() < 1e-10
    _check_small_triangle(tiny, np.random.default_rng(62), height=0.8e-6, standoff=1.0)
    far = np.array([[180.0, 90.0, 1.0], [180.0 + 1e-6, 90.0, 1.0], [180.0 + 0.3e-6, 90.0 + 0.8e-6, 1.0]])
    ground = np.array([[0.0, 0.0, 0.0], [200.0, 0.0, 0.0], [0.0, 100.0, 0.0]])
    scene = Scene(np.concatenate([far, ground]), [[0, 1, 2], [3, 4, 5]])
    assert scene.stats["left_out_zero_area"] == 1
    hits = scene.cast_rays([[180.0 + 0.4e-6, 90.0 + 0.3e-6, 2.0]], [[0.0, 0.0, -1.0]])
    assert hits.primitive_ids[0] != 0


def test_a_huge_triangle_is_hit_with_relative_float32_accuracy():
    # A 1e6 m triangle. (a) Horizontal with corners exact in float32: a LiDAR 2 m above it
    # anywhere within 1.5e5 m of its centre, elevations -0.01..-1 rad. Expected: every ray hits;
    # the stored plane is exact, so the range error is t's own float32 arithmetic, at most
    # 8 u t. (b) Tilted (z = 1e-3 x + 2e-3 y): corners 5e5 m from the anchor are stored to
    # u 7e5 m, which moves the plane by at most 2 sqrt(3) u 7e5 m under the ray. Expected: every
    # ray hits, range error at most that over the sine of the elevation plus 8 u t.
    rng = np.random.default_rng(62)
    n = 3000
    corners = np.array([[-5e5, -5e5, 0.0], [5e5, -5e5, 0.0], [0.0, 5e5, 0.0]])
    xy = rng.uniform(-1.5e5, 1.5e5, (n, 2)) * [1.0, 0.65]  # well inside: the border is >= 1e5 m away
    elevation = -(10.0 ** rng.uniform(-2.0, 0.0, n))
    azimuth = rng.uniform(0.0, 2.0 * np.pi, n)
    flat = np.cos(elevation)
    directions = np.column_stack([flat * np.cos(azimuth), flat * np.sin(azimuth), np.sin(elevation)])
    for slope in ((0.0, 0.0), (1e-3, 2e-3)):
        vertices = corners.copy()
        vertices[:, 2] = slope[0] * vertices[:, 0] + slope[1] * vertices[:, 1]
        origins = np.column_stack([xy, slope[0] * xy[:, 0] + slope[1] * xy[:, 1] + 2.0])
        hits = Scene(vertices, [[0, 1, 2]]).cast_rays(origins, directions)
        truth = truth_of(vertices, [[0, 1, 2]], origins, directions, hits)
        assert (truth.primitive_ids >= 0).all() and hits.hit.all(), f"slope {slope}: {int((~hits.hit).sum())} misses"
        plane = 0.0 if slope == (0.0, 0.0) else 2.0 * np.sqrt(3.0) * U32 * 7.1e5
        bound = plane / np.abs(np.sin(elevation)) + 8.0 * U32 * truth.t
        excess = np.abs(hits.t_hit - truth.t) - bound
        assert excess.max() <= 0.0, f"slope {slope}: range error over the bound by {excess.max():.3g} m"


# ------------------------------------------------------------------ the interval


def test_an_origin_on_the_surface_with_t_min():
    # (a) Origin exactly on a square (exact in float32) at z = 0 with another square at z = -1.
    # Expected: t_min = 0 hits the square it starts on at t = 0 exactly; t_min = 1e-6 skips it
    # and hits the lower one at t = 1. (b) Origins on the triangles of a sphere (float64 points
    # on them), leaving within 60 degrees of the outward normal, t_min = 1e-4 m. Expected: no
    # self-hit (the rounded origin is within ~1e-7 m of the surface, so a self-hit would lie at
    # t < 1e-6 m); going inwards instead, the first hit is the far side (t > 1e-4).
    square = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float)
    vertices = np.concatenate([square, square - [0, 0, 1]])
    faces = [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]
    scene = Scene(vertices, faces)
    o, d = [[0.25, 0.75, 0.0]], [[0.0, 0.0, -1.0]]
    on = scene.cast_rays(o, d, t_min=0.0)
    assert on.t_hit[0] == 0.0 and on.primitive_ids[0] == 1
    past = scene.cast_rays(o, d, t_min=1e-6)
    assert past.t_hit[0] == 1.0 and past.primitive_ids[0] == 3

    mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    rng = np.random.default_rng(63)
    face = rng.integers(0, f.shape[0], 3000)
    w = rng.dirichlet([1.0, 1.0, 1.0], 3000)
    points = np.einsum("ij,ijk->ik", w, v[f[face]])
    normal = unit(np.cross(v[f[face, 1]] - v[f[face, 0]], v[f[face, 2]] - v[f[face, 0]]))
    spread = unit(normal + 0.5 * unit(np.cross(normal, rng.normal(size=(3000, 3)))) * rng.random((3000, 1)) * 1.7)
    assert np.all(np.einsum("ij,ij->i", spread, normal) >= 0.5)
    sphere = Scene(v, f)
    out = sphere.cast_rays(points, spread, t_min=1e-4)
    assert not out.hit.any(), f"{int(out.hit.sum())} rays leaving the surface hit it again"
    inwards = sphere.cast_rays(points, -spread, t_min=1e-4)
    assert inwards.hit.all() and np.all(inwards.t_hit > 1e-4)


def test_a_hit_exactly_at_t_max_is_accepted():
    # (a) A hit at exactly t = 2 (exact inputs). Expected: t_max = 2 and t_min = 2 both accept
    # it; the float32 values either side of 2 do not. (b) Unit-length directions onto a sphere:
    # casting again with t_max (or t_min) set to the t_hit the first cast reported. Expected:
    # the same hit, bit for bit (inclusive at both ends).
    mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    scene = Scene(mesh.vertices, mesh.faces)
    square = Scene(np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], dtype=float), [[0, 1, 2], [0, 2, 3]])
    o, d = [[0.25, 0.75, 2.0]], [[0.0, 0.0, -1.0]]
    below, above = (float(np.nextafter(np.float32(2.0), np.float32(x))) for x in (0.0, 3.0))
    assert square.cast_rays(o, d, t_max=2.0).t_hit[0] == 2.0 and square.cast_rays(o, d, t_min=2.0).t_hit[0] == 2.0
    assert not square.cast_rays(o, d, t_max=below).hit[0] and not square.cast_rays(o, d, t_min=above).hit[0]
    rng = np.random.default_rng(64)
    origins = rng.uniform(-0.5, 0.5, (400, 3))
    directions = unit(rng.normal(size=(400, 3)))
    first = scene.cast_rays(origins, directions)
    assert first.hit.all()
    for i in range(400):
        for bound in ("t_max", "t_min"):
            again = scene.cast_rays(origins[i : i + 1], directions[i : i + 1], **{bound: float(first.t_hit[i])})
            assert again.t_hit[0] == first.t_hit[i], f"ray {i}, {bound} = {first.t_hit[i]!r}: got {again.t_hit[0]!r}"


def test_t_max_equal_to_a_reported_t_hit_is_accepted_for_any_direction_length():
    # As above, with directions of length 1e-2..1e2. Expected (the README: t in units of |d|,
    # t_min <= t <= t_max inclusive): casting again with t_max = the reported t_hit gives the
    # same hit (make_ray rounds the scaled interval outwards to float).
    mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    scene = Scene(mesh.vertices, mesh.faces)
    rng = np.random.default_rng(65)
    origins = rng.uniform(-0.5, 0.5, (400, 3))
    directions = rng.normal(size=(400, 3)) * np.exp(rng.uniform(-4.6, 4.6, (400, 1)))
    first = scene.cast_rays(origins, directions)
    lost = [
        i
        for i in range(400)
        if not scene.cast_rays(origins[i : i + 1], directions[i : i + 1], t_max=float(first.t_hit[i])).hit[0]
    ]
    assert not lost, (
        f"{len(lost)} of 400 rays lost their hit, e.g. origin {origins[lost[0]].tolist()} "
        f"direction {directions[lost[0]].tolist()}"
    )


# ------------------------------------------------------------------ bad numbers, overlaps, flush-to-zero


def test_nan_and_infinite_rays_and_vertices():
    # Rays with a NaN or an infinity in origin or direction, or a zero direction, mixed into
    # good rays; triangles with a NaN or infinite corner added to a sphere. Expected: the bad
    # rays miss with the documented miss values; the bad triangles are left out and counted;
    # every good ray gives bit-identical results to the same ray on the clean sphere (bad
    # vertices do not move the anchor). Directions of length 1e-30 and 1e30 are good rays
    # (their t, about 1e30 and 1e-30 in units of |d|, is still a float32).
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    bad_vertices = np.array([[np.nan, 0, 0], [0, np.inf, 0], [0, 0, -np.inf]])
    vertices = np.concatenate([v, bad_vertices])
    n = v.shape[0]
    faces = np.concatenate([f, [[n, 0, 1], [2, n + 1, 3], [4, 5, n + 2], [n, n + 1, n + 2]]])
    dirty = Scene(vertices, faces)
    assert dirty.stats["left_out_nonfinite"] == 4 and dirty.stats["triangles_kept"] == f.shape[0]
    rng = np.random.default_rng(66)
    good_o, good_d = rng.uniform(-0.5, 0.5, (200, 3)), rng.normal(size=(200, 3))
    good_d[:50] *= 1e-30
    good_d[50:100] *= 1e30
    nan, inf = np.nan, np.inf
    bad_o = np.array([[nan, 0, 0], [0, inf, 0], [0, 0, -inf], [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0]])
    bad_d = np.array(
        [[1, 0, 0], [1, 0, 0], [1, 0, 0], [nan, 0, 1], [0, inf, 0], [-inf, inf, 0], [0, 0, 0]], dtype=float
    )
    origins = np.concatenate([good_o[:100], bad_o, good_o[100:]])
    directions = np.concatenate([good_d[:100], bad_d, good_d[100:]])
    hits = dirty.cast_rays(origins, directions)
    bad = np.zeros(origins.shape[0], bool)
    bad[100 : 100 + len(bad_o)] = True
    assert not hits.hit[bad].any() and np.all(hits.primitive_ids[bad] == -1) and np.all(hits.primitive_uvs[bad] == 0)
    clean = Scene(v, f).cast_rays(good_o, good_d)
    assert clean.hit.all()
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(hits, name)[~bad], getattr(clean, name), err_msg=name)


def test_a_hit_beyond_float32s_range_in_units_of_d_is_not_reported_at_infinity():
    # Directions of length 1e-200 (legal, ray.h) onto a sphere from inside: the hit is 1 m
    # away, i.e. at t = 1e200 in units of |d|, which float32 cannot hold. Expected (the
    # contract: t_hit is inf exactly on a miss, with ids -1): either a miss with the miss values
    # or a hit with a finite t_hit; never t_hit = inf with a primitive id.
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    hits = Scene(mesh.vertices, mesh.faces).cast_rays(np.zeros((3, 3)), np.eye(3) * 1e-200)
    consistent = np.isfinite(hits.t_hit) == (hits.primitive_ids >= 0)
    assert consistent.all(), f"t_hit {hits.t_hit}, primitive_ids {hits.primitive_ids}"


@pytest.mark.parametrize(
    "direction",
    [[0.0, 0.0, -1.0], [0.25, -0.125, -1.0]],
    ids=["straight-down", "slanted"],
)
def test_duplicated_and_coplanar_overlapping_triangles_go_to_the_lowest_id(direction):
    # In the plane z = 0 and in the tilted plane z = x (both exact in float32): a triangle and
    # its duplicate, a small triangle inside a big one, and two partly overlapping ones, each
    # pair listed in both orders. Rays on a 0.125 m grid (many exactly on edges), straight
    # down or slanted. Expected: every ray reports the lowest id among the triangles the exact
    # truth hits at the closest distance, the same bits at 1, 2 and 3 threads, and the same in
    # packets of coherent rays as one by one.
    base = np.array([[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]])
    small = np.array([[0.5, 0.5], [2.0, 0.5], [0.5, 2.0]])
    shifted = base + [1.0, 1.0]
    pairs = [(base, base), (base, small), (small, base), (base, shifted), (shifted, base)]
    g = np.arange(-0.5, 5.01, 0.125)
    gx, gy = np.meshgrid(g, g)
    points = np.column_stack([gx.ravel(), gy.ravel()])
    for lift in (lambda p: np.zeros(len(p)), lambda p: p[:, 0]):
        for first, second in pairs:
            corners = np.concatenate([first, second])
            vertices = np.column_stack([corners, lift(corners)])
            faces = [[0, 1, 2], [3, 4, 5]]
            o = np.column_stack([points, lift(points) + 3.0])  # 3 m above the plane
            d = np.tile(direction, (len(o), 1))
            scene = Scene(vertices, faces)
            one = scene.cast_rays(o, d, threads=1)
            truth = truth_of(vertices, faces, o, d, one)
            wrong = np.flatnonzero(one.primitive_ids != truth.primitive_ids)
            assert wrong.size == 0, (
                f"{wrong.size} rays report {one.primitive_ids[wrong[0]]}, the truth {truth.primitive_ids[wrong[0]]} "
                f"(tied: {sorted(truth.ties.get(int(wrong[0]), []))}), e.g. from {o[wrong[0]].tolist()}"
            )
            for threads in (2, 3):
                assert_bit_identical(scene.cast_rays(o, d, threads=threads), one, f"threads={threads}: ")
            order = np.random.default_rng(0).permutation(len(o))
            alone = scene.cast_rays(o[order], d[order])
            for name in FIELDS:
                back = getattr(alone, name)[np.argsort(order)]
                assert np.array_equal(back.view(np.uint8), getattr(one, name).view(np.uint8)), name


class _Mxcsr:
    """Flush-to-zero (FTZ, bit 15) and denormals-are-zero (DAZ, bit 6) of x86-64's MXCSR, set
    through glibc's fegetenv / fesetenv, whose fenv_t ends with the MXCSR word (offset 28).
    Threads started afterwards inherit it (the native scene starts its workers per call)."""

    BITS = 0x8040

    class Env(ctypes.Structure):
        _fields_ = [("x87", ctypes.c_ubyte * 28), ("mxcsr", ctypes.c_uint32)]

    def __init__(self):
        self.libm = ctypes.CDLL(ctypes.util.find_library("m"))

    def get(self) -> _Mxcsr.Env:
        env = self.Env()
        if self.libm.fegetenv(ctypes.byref(env)) != 0:
            raise OSError("fegetenv failed")
        return env

    def set(self, on: bool) -> None:
        env = self.get()
        env.mxcsr = (env.mxcsr | self.BITS) if on else (env.mxcsr & ~self.BITS)
        if self.libm.fesetenv(ctypes.byref(env)) != 0:
            raise OSError("fesetenv failed")


@pytest.fixture
def mxcsr():
    if platform.machine() not in ("x86_64", "AMD64") or platform.libc_ver()[0] != "glibc":
        pytest.skip("FTZ/DAZ are set through glibc's x86-64 fenv_t here; elsewhere a native hook is needed")
    control = _Mxcsr()
    original = control.get().mxcsr
    control.set(True)
    flushed = np.array([1e-39], dtype=np.float32) * np.float32(1.0)
    control.set(False)
    if flushed[0] != 0.0 or control.get().mxcsr & control.BITS:
        pytest.skip("could not switch FTZ/DAZ from Python on this machine")
    try:
        yield control
    finally:
        env = control.get()
        env.mxcsr = original
        control.libm.fesetenv(ctypes.byref(env))


def test_flush_to_zero_on_and_off(mxcsr, closed_cases):
    # The closed meshes' vertex and edge rays and a grazing road sweep, at 1 and 2 threads,
    # with FTZ and DAZ on and off. Expected: bit-identical results (nothing the kernel computes
    # on such rays is subnormal). A probe: rays 1e-39 .. 3e-40 m (subnormal in float32) to one
    # side of an edge shared by two pairs of triangles, 3,000 of them so that worker threads
    # run. Expected: no leak in either mode; with FTZ on the offset may flush to zero, which
    # puts the ray exactly on the edge: then the lowest id among the triangles containing the
    # edge point (an exact tie), with FTZ off the triangle on its own side. (If the native code
    # ever sets its own MXCSR the probe simply answers the same in both modes.)
    road = cases.road_case(32, 8)
    workloads = [(c.vertices, c.faces, c.origins, c.directions) for c in closed_cases.values()]
    workloads.append((road.vertices, road.faces, road.origins, road.directions))
    # [-1, 1]^2 at z = 0 (anchor at the origin) in four triangles, split along x = 0 and along
    # the diagonals of each half: faces 0, 1 left of x = 0, faces 2, 3 right of it.
    square_v = np.array([[-1, -1, 0], [0, -1, 0], [0, 1, 0], [-1, 1, 0], [1, -1, 0], [1, 1, 0]], dtype=float)
    square_f = [[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]]
    probe_o = np.repeat([[1e-39, 0.5, 1.0], [3e-40, -0.5, 2.0]], 1500, axis=0)
    probe_d = np.tile([0.0, 0.0, -1.0], (3000, 1))
    results, probes = {}, {}
    for on in (False, True):
        mxcsr.set(on)
        try:
            results[on] = [
                [Scene(v, f, threads=threads).cast_rays(o, d, threads=threads) for v, f, o, d in workloads]
                for threads in (1, 2)
            ]
            probes[on] = Scene(square_v, square_f, threads=2).cast_rays(probe_o, probe_d, threads=2)
        finally:
            mxcsr.set(False)
    for threads, (off, on) in zip((1, 2), zip(results[False], results[True])):
        for k, (a, b) in enumerate(zip(off, on)):
            assert_bit_identical(b, a, f"workload {k}, {threads} thread(s), FTZ on vs off: ")
    for on, probe in probes.items():
        assert probe.hit.all(), f"FTZ {on}: the probe leaked"
    np.testing.assert_array_equal(probes[False].primitive_ids, 3)  # x > 0 and above the diagonal y = 2x - 1
    assert set(np.unique(probes[True].primitive_ids)) <= {0, 3}  # on the edge: face 0 (lowest id); else face 3


# ------------------------------------------------------------------ the default kernel's promise on the report's scenes


REPORT_OFFSETS = (0.0, 1e6)


@pytest.fixture(scope="module")
def report_runs():
    """Reduced report cases: the default kernel at 0 and 1e6 m, record-absolute at 1e6 m, and the truth."""
    out = {}
    for case in cases.report_cases(quick=True, delft=DATA / "delft.obj"):
        offsets = REPORT_OFFSETS if case.movable else (0.0,)
        runs = {("default", off): cast_kernel(case, None, off) for off in offsets}
        if case.movable:
            runs[("record-absolute", 1e6)] = cast_kernel(case, "record-absolute", 1e6)
        truth = case_truth(case, [r["prim"] for r in runs.values()])
        out[case.name] = (case, runs, truth)
    return out


def _rows(report_runs, name, kernel="default"):
    case, runs, truth = report_runs[name]
    return [row_for(case, kernel, off, run, truth) for (k, off), run in runs.items() if k == kernel]


REPORT_SCENES = ["sphere", "block", "slivers", "road", "delft"]


@pytest.mark.parametrize("name", REPORT_SCENES)
def test_default_kernel_has_no_leaks_and_no_false_hits_on_the_report_scenes(report_runs, name):
    # Expected: on every reduced report scene, at 0 and 1e6 m: no ray the truth hits is missed
    # (on the closed scenes that is every ray), and no ray the truth misses is hit.
    for row in _rows(report_runs, name):
        assert row["leaks"] == 0 and row["false_hits"] == 0, (
            f"{name} at {row['offset_m']:g} m: {row['leaks']} leaks, "
            f"{row['false_hits']} false hits of {row['rays']} rays"
        )


@pytest.mark.parametrize(
    "name",
    list(REPORT_SCENES),
)
def test_default_kernel_p99_range_error_is_within_a_tenth_of_a_millimetre(report_runs, name):
    # Expected (the promise): p99 range error <= 0.1 mm against the truth, at 0 and 1e6
    # m, on every report scene that lies within 1 km of its anchor (all five do). Rays that only
    # touch the surface at their target are left out (Case.posed: their truth is unstable).
    for row in _rows(report_runs, name):
        assert row["extent_from_anchor_m"] <= 1000.0
        assert row["range_err_p99_m"] <= 1e-4, f"{name} at {row['offset_m']:g} m: p99 {row['range_err_p99_m']:.3g} m"


@pytest.mark.parametrize("name", ["sphere", "road"])
def test_record_absolute_shows_its_weakness_at_1e6_m(report_runs, name):
    # The plain record in world float32 coordinates, 1e6 m from the origin. Expected: leaks or
    # a p99 range error of at least 1 cm (float32 steps 6 cm there), so that the report's
    # contrast with the anchored default is real, not an artefact of the table.
    row = _rows(report_runs, name, "record-absolute")[0]
    assert row["offset_m"] == 1e6
    assert row["leaks"] > 0 or row["range_err_p99_m"] >= 1e-2, row
