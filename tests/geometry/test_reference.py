"""The float64 reference engine, checked against geometry whose answers are known in closed form
and against formulations that share none of its code."""

from __future__ import annotations

import re

import numpy as np
import pytest
import trimesh
from conftest import (
    crossing_targets,
    interior_points,
    rays_around,
    terrain,
    unit_rows,
    unit_square,
    vertex_and_edge_targets,
)

from sensorsim.geometry.reference import ReferenceScene

FIELDS = ("t_hit", "primitive_ids", "geometry_ids", "primitive_uvs", "primitive_normals")


def assert_same_hits(a, b):
    for name in FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        assert (x is None) == (y is None), name
        if x is not None:
            np.testing.assert_array_equal(x, y, err_msg=name)


def random_soup(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """n independent triangles in the unit cube, of all sizes and orientations."""
    rng = np.random.default_rng(seed)
    centers = rng.random((n, 1, 3))
    sizes = rng.uniform(0.02, 0.4, (n, 1, 1))
    vertices = (centers + sizes * rng.normal(size=(n, 3, 3))).reshape(-1, 3)
    return vertices, np.arange(3 * n).reshape(n, 3)


# ------------------------------------------------------------------ analytic geometry


def test_unit_square_hits_known_points_from_both_sides():
    scene = ReferenceScene(*unit_square())
    rng = np.random.default_rng(1)
    n = 2000
    xy = rng.uniform(0.001, 0.999, (n, 2))
    xy = xy[np.abs(xy[:, 0] - xy[:, 1]) > 1e-6]  # keep off the shared diagonal here
    n = xy.shape[0]
    target = np.column_stack([xy, np.zeros(n)])
    origins = target + np.column_stack([rng.uniform(-2, 2, (n, 2)), rng.choice([-1, 1], n) * rng.uniform(0.2, 3, n)])
    scale = np.exp(rng.uniform(np.log(1e-3), np.log(1e3), n))  # directions are not normalised
    directions = (target - origins) * scale[:, None]
    hits = scene.cast_rays(origins, directions)

    np.testing.assert_allclose(hits.t_hit, 1.0 / scale, rtol=1e-12)
    np.testing.assert_allclose(origins + hits.t_hit[:, None] * directions, target, atol=1e-12)
    x, y = xy[:, 0], xy[:, 1]
    lower = y < x  # face 0 is (0,0) (1,0) (1,1); face 1 is (0,0) (1,1) (0,1)
    np.testing.assert_array_equal(hits.primitive_ids, np.where(lower, 0, 1))
    np.testing.assert_array_equal(hits.geometry_ids, np.zeros(n))
    # hit = (1-u-v) A + u B + v C
    expected_uv = np.where(lower[:, None], np.column_stack([x - y, y]), np.column_stack([x, y - x]))
    np.testing.assert_allclose(hits.primitive_uvs, expected_uv, atol=1e-12)
    # (B - A) x (C - A) is +z for both faces, whichever side the ray comes from
    np.testing.assert_array_equal(hits.primitive_normals, np.tile([0.0, 0.0, 1.0], (n, 1)))


def test_box_exit_distances_from_inside_are_analytic(box):
    vertices, faces = box
    assert trimesh.Trimesh(vertices, faces, process=False).volume > 0  # wound outwards
    half = np.array([0.5, 1.0, 1.5])
    rng = np.random.default_rng(2)
    n = 3000
    origins = rng.uniform(-0.95, 0.95, (n, 3)) * half
    directions = rng.normal(size=(n, 3)) * rng.uniform(0.1, 10.0, (n, 1))
    hits = ReferenceScene(vertices, faces).cast_rays(origins, directions)

    per_axis = (np.sign(directions) * half - origins) / directions
    np.testing.assert_allclose(hits.t_hit, per_axis.min(axis=1), rtol=1e-12)
    axis = per_axis.argmin(axis=1)
    outward = np.zeros((n, 3))
    outward[np.arange(n), axis] = np.sign(directions[np.arange(n), axis])
    np.testing.assert_allclose(hits.primitive_normals, outward, atol=1e-12)


def test_box_from_outside_along_the_axes(box):
    scene = ReferenceScene(*box)
    origins = np.array([[-4.5, 0.1, 0.2], [0.1, 5.0, -0.3], [0.2, -0.4, -9.5], [4.5, 0.3, 0.1]])
    directions = np.array([[0.5, 0, 0], [0, -2.0, 0], [0, 0, 1.0], [-1.0, 0, 0]])
    hits = scene.cast_rays(origins, directions)
    np.testing.assert_allclose(hits.t_hit, [8.0, 2.0, 8.0, 4.0], rtol=1e-15)
    np.testing.assert_allclose(hits.primitive_normals, [[-1, 0, 0], [0, 1, 0], [0, 0, -1], [1, 0, 0]], atol=1e-15)


def test_interval_is_inclusive_at_both_ends():
    scene = ReferenceScene(*unit_square())
    o = np.array([[0.25, 0.75, 2.0]])
    d = np.array([[0.0, 0.0, -1.0]])
    assert scene.cast_rays(o, d).t_hit[0] == 2.0  # exact: power-of-two distances
    assert scene.cast_rays(o, d, t_max=2.0).t_hit[0] == 2.0
    assert scene.cast_rays(o, d, t_min=2.0).t_hit[0] == 2.0
    assert scene.cast_rays(o, d, t_min=2.0, t_max=2.0).t_hit[0] == 2.0
    assert np.isinf(scene.cast_rays(o, d, t_max=np.nextafter(2.0, 0.0)).t_hit[0])
    assert np.isinf(scene.cast_rays(o, d, t_min=np.nextafter(2.0, 3.0)).t_hit[0])
    # an origin on the surface is a hit at t = 0 with the default t_min = 0
    assert scene.cast_rays([[0.25, 0.75, 0.0]], d).t_hit[0] == 0.0


def test_t_min_skips_the_near_side_of_a_box(box):
    scene = ReferenceScene(*box)
    o = np.array([[-4.5, 0.1, 0.2]])
    d = np.array([[1.0, 0.0, 0.0]])
    assert scene.cast_rays(o, d).t_hit[0] == 4.0
    far = scene.cast_rays(o, d, t_min=4.0 + 1e-9)
    assert far.t_hit[0] == 5.0
    np.testing.assert_array_equal(far.primitive_normals[0], [1.0, 0.0, 0.0])
    assert np.isinf(scene.cast_rays(o, d, t_max=3.999).t_hit[0])


def test_equal_distance_goes_to_the_lower_global_id():
    vertices, faces = unit_square()
    doubled = ReferenceScene(vertices, np.concatenate([faces, faces]))
    rng = np.random.default_rng(3)
    o = np.column_stack([rng.random((500, 2)), np.full(500, 2.0)])
    d = np.tile([0.0, 0.0, -1.0], (500, 1))
    # the shared diagonal: both faces of a copy accept (edges count as inside), at t = 2 exactly
    diagonal = np.array([[0.25, 0.25, 2.0], [0.5, 0.5, 2.0], [0.75, 0.75, 2.0], [0.0, 0.0, 2.0], [1.0, 1.0, 2.0]])
    hits = doubled.cast_rays(np.concatenate([o, diagonal]), np.tile([0.0, 0.0, -1.0], (505, 1)))
    assert np.all(hits.t_hit == 2.0)
    assert np.all(hits.primitive_ids[:500] == np.where(o[:, 1] <= o[:, 0], 0, 1))
    assert np.all(hits.primitive_ids[500:] == 0)

    two = ReferenceScene.from_meshes([(vertices, faces), (vertices, faces)])
    hits = two.cast_rays(o, d)
    assert np.all(hits.geometry_ids == 0)

    # different overlapping coplanar triangles at exactly the same t, in both orders
    big = np.array([[-1.0, -1.0, 0.0], [3.0, -1.0, 0.0], [-1.0, 3.0, 0.0]])
    small = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    inside = np.array([[0.2, 0.2, 4.0], [0.5, 0.25, 4.0], [0.1, 0.7, 4.0]])
    down = np.tile([0.0, 0.0, -0.5], (3, 1))
    for first in (big, small):
        second = small if first is big else big
        scene = ReferenceScene(np.concatenate([first, second]), [[0, 1, 2], [3, 4, 5]])
        hits = scene.cast_rays(inside, down)
        assert np.all(hits.t_hit == 8.0)
        assert np.all(hits.primitive_ids == 0)


def test_miss_values_and_dtypes():
    scene = ReferenceScene(*unit_square())
    o = np.array([[0.5, 0.5, 1.0], [0.5, 0.5, 1.0], [5.0, 5.0, 1.0]])
    d = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    hits = scene.cast_rays(o, d)
    assert hits.t_hit.dtype == np.float64 and hits.primitive_ids.dtype == np.int32
    assert hits.geometry_ids.dtype == np.int32
    assert np.all(np.isposinf(hits.t_hit))
    assert np.all(hits.primitive_ids == -1) and np.all(hits.geometry_ids == -1)
    assert np.all(hits.primitive_uvs == 0.0) and np.all(hits.primitive_normals == 0.0)
    assert not hits.hit.any()


def test_any_leading_shape():
    scene = ReferenceScene(*unit_square())
    rng = np.random.default_rng(4)
    o = np.concatenate([rng.uniform(-0.5, 1.5, (4, 5, 2)), np.ones((4, 5, 1))], axis=-1)
    d = np.broadcast_to([0.0, 0.0, -1.0], (4, 5, 3))
    hits = scene.cast_rays(o, d)
    flat = scene.cast_rays(o.reshape(-1, 3), d.reshape(-1, 3))
    assert hits.t_hit.shape == (4, 5) and hits.primitive_ids.shape == (4, 5)
    assert hits.primitive_uvs.shape == (4, 5, 2) and hits.primitive_normals.shape == (4, 5, 3)
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(hits, name).reshape(getattr(flat, name).shape), getattr(flat, name))
    single = scene.cast_rays([0.25, 0.5, 1.0], [0.0, 0.0, -1.0])
    assert single.t_hit.shape == () and single.t_hit == 1.0 and single.primitive_ids == 1


def test_non_finite_and_zero_length_rays_miss_without_disturbing_others():
    scene = ReferenceScene(*unit_square())
    good_o, good_d = [0.3, 0.6, 1.0], [0.0, 0.0, -1.0]
    nan, inf = np.nan, np.inf
    bad = [
        ([nan, 0.5, 1.0], good_d),
        ([0.5, inf, 1.0], good_d),
        ([-inf, 0.5, 1.0], good_d),
        (good_o, [0.0, nan, -1.0]),
        (good_o, [0.0, 0.0, -inf]),
        (good_o, [0.0, 0.0, 0.0]),
        (good_o, [-0.0, -0.0, -0.0]),
    ]
    origins = [good_o] + [o for o, _ in bad] + [good_o]
    directions = [good_d] + [d for _, d in bad] + [good_d]
    hits = scene.cast_rays(origins, directions)
    assert hits.t_hit[0] == 1.0 and hits.t_hit[-1] == 1.0
    assert np.all(np.isinf(hits.t_hit[1:-1])) and np.all(hits.primitive_ids[1:-1] == -1)
    assert np.all(hits.primitive_uvs[1:-1] == 0) and np.all(hits.primitive_normals[1:-1] == 0)


def test_zero_area_and_non_finite_triangles_are_left_out_and_never_hit():
    vertices = np.array(
        [
            [0, 0, 1],
            [1, 1, 1],
            [2, 2, 1],  # 0-2: collinear, cross product exactly 0
            [3, 3, 1],
            [4, 3, 1],  # 3-4: with 3 again, a repeated vertex
            [np.nan, 0, 1],
            [5, 5, 1],
            [6, 5, 1],  # 5-7: a NaN vertex
            [0, 0, np.inf],  # 8: an infinite vertex
            [0, 0, 0],
            [1, 0, 0],
            [1, 1, 0],
            [0, 1, 0],  # 9-12: the unit square
            [0, 0, 5],
            [1, 0, 5],
            [0, 1e-150, 5],  # 13-15: tiny, but its cross product is not 0
        ],
        dtype=np.float64,
    )
    faces = [[0, 1, 2], [3, 4, 3], [5, 6, 7], [8, 10, 11], [9, 10, 11], [9, 11, 12], [13, 14, 15]]
    scene = ReferenceScene(vertices, faces)
    stats = scene.stats
    assert stats["triangles_kept"] == 3
    assert stats["left_out_zero_area"] == 2 and stats["left_out_nonfinite"] == 2
    assert stats["geometries"] == 1
    # a grid of vertical rays over everything, including exactly through the degenerate points
    g = np.arange(-20, 141) / 20.0  # exactly 0, 0.5, 1, 1.5, 2, 3, 3.5, 4, 5, 5.5, ... among others
    gx, gy = np.meshgrid(g, g)
    o = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, 2.0)])
    hits = scene.cast_rays(o, np.tile([0.0, 0.0, -1.0], (gx.size, 1)))
    assert set(np.unique(hits.primitive_ids)) == {-1, 4, 5}  # global ids are not renumbered
    on_square = (o[:, 0] >= 0) & (o[:, 0] <= 1) & (o[:, 1] >= 0) & (o[:, 1] <= 1)
    np.testing.assert_array_equal(hits.hit, on_square)
    np.testing.assert_array_equal(hits.t_hit[on_square], 2.0)  # the edges of the square count


def test_from_meshes_gives_geometry_ids_and_local_primitive_ids():
    vertices, faces = unit_square()
    lifted = vertices + [0.0, 0.0, 1.0]
    scene = ReferenceScene.from_meshes([(vertices, faces), trimesh.Trimesh(lifted, faces, process=False)])
    assert scene.stats["geometries"] == 2 and scene.stats["triangles_kept"] == 4
    o = np.array([[0.7, 0.2, 3.0], [0.2, 0.7, 3.0], [0.7, 0.2, -1.0], [0.2, 0.7, 0.5]])
    d = np.array([[0, 0, -1.0], [0, 0, -1.0], [0, 0, 1.0], [0, 0, -1.0]])
    hits = scene.cast_rays(o, d)
    np.testing.assert_array_equal(hits.geometry_ids, [1, 1, 0, 0])
    np.testing.assert_array_equal(hits.primitive_ids, [0, 1, 0, 1])
    np.testing.assert_array_equal(hits.t_hit, [2.0, 2.0, 1.0, 0.5])


# ------------------------------------------------------------------ the contract's plumbing


def test_outputs_subset_and_occlusions(spot):
    vertices, faces = spot
    scene = ReferenceScene(vertices, faces)
    o, d = rays_around(vertices, faces, 2000, seed=5)
    full = scene.cast_rays(o, d)
    only_t = scene.cast_rays(o, d, outputs=["t_hit"])
    assert only_t.primitive_ids is None and only_t.geometry_ids is None
    assert only_t.primitive_uvs is None and only_t.primitive_normals is None
    np.testing.assert_array_equal(only_t.t_hit, full.t_hit)
    only_geometry = scene.cast_rays(o, d, outputs=["geometry_ids"])
    assert only_geometry.primitive_ids is None
    np.testing.assert_array_equal(only_geometry.geometry_ids, full.geometry_ids)
    for low, high in [(0.0, np.inf), (0.3, 1.1), (0.8, 0.8)]:
        np.testing.assert_array_equal(
            scene.test_occlusions(o, d, low, high), np.isfinite(scene.cast_rays(o, d, low, high).t_hit)
        )


def test_float32_strided_and_empty_inputs(spot):
    vertices, faces = spot
    scene = ReferenceScene(vertices, faces)
    o, d = rays_around(vertices, faces, 1000, seed=6)
    o32, d32 = o.astype(np.float32), d.astype(np.float32)
    assert_same_hits(scene.cast_rays(o32, d32), scene.cast_rays(o32.astype(np.float64), d32.astype(np.float64)))
    packed = np.zeros((1000, 7))
    packed[:, :3], packed[:, 4:] = o, d
    assert_same_hits(scene.cast_rays(packed[:, :3], packed[:, 4:]), scene.cast_rays(o, d))
    assert_same_hits(scene.cast_rays(np.asfortranarray(o), np.asfortranarray(d)), scene.cast_rays(o, d))
    empty = scene.cast_rays(np.zeros((0, 3)), np.zeros((0, 3)))
    assert empty.t_hit.shape == (0,) and empty.primitive_uvs.shape == (0, 2)
    assert scene.test_occlusions(np.zeros((0, 4, 3)), np.zeros((0, 4, 3))).shape == (0, 4)
    nothing = ReferenceScene(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))
    assert nothing.stats["triangles_kept"] == 0
    assert np.all(np.isinf(nothing.cast_rays(o, d).t_hit))


def _square_scene():
    return ReferenceScene(*unit_square())


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: ReferenceScene(np.zeros((4, 2)), [[0, 1, 2]]), "vertices"),
        (lambda: ReferenceScene(np.zeros(12), [[0, 1, 2]]), "vertices"),
        (lambda: ReferenceScene(np.zeros((4, 3)), [[0, 1, 4]]), "faces"),
        (lambda: ReferenceScene(np.zeros((4, 3)), [[0, 1, -1]]), "faces"),
        (lambda: ReferenceScene(np.zeros((4, 3)), [[0, 1, 2, 3]]), "faces"),
        (lambda: ReferenceScene(np.zeros((4, 3)), [[0, 1.5, 2]]), "faces"),
        (lambda: ReferenceScene.from_meshes([unit_square(), (np.zeros((4, 3)), [[0, 1, 9]])]), "meshes[1].faces"),
        (lambda: ReferenceScene.from_meshes([unit_square(), "not a mesh"]), "meshes[1]"),
        (lambda: _square_scene().cast_rays(np.zeros((5, 2)), np.zeros((5, 2))), "origins"),
        (lambda: _square_scene().cast_rays(np.zeros((5, 3)), np.zeros((4, 3))), "directions"),
        (lambda: _square_scene().cast_rays(np.zeros((5, 3)), np.ones((5, 3)), t_min=-1.0), "t_min"),
        (lambda: _square_scene().cast_rays(np.zeros((5, 3)), np.ones((5, 3)), t_min=2.0, t_max=1.0), "t_max"),
        (lambda: _square_scene().cast_rays(np.zeros((5, 3)), np.ones((5, 3)), outputs=["depth"]), "outputs"),
        (lambda: _square_scene().cast_rays(np.zeros((5, 3)), np.ones((5, 3)), threads=0), "threads"),
        (lambda: _square_scene().test_occlusions(np.zeros((5, 3)), np.zeros((5, 2))), "directions"),
    ],
)
def test_bad_input_raises_value_error_naming_the_argument(call, field):
    with pytest.raises(ValueError, match="^" + re.escape(field) + ":"):
        call()


# ------------------------------------------------------------------ independent formulations


def _solve_closest(o, d, a, b, c):
    """Closest hit by solving o + t d = a + u (b - a) + v (c - a) for every pair (Cramer-free)."""
    n, m = o.shape[0], a.shape[0]
    matrix = np.empty((n, m, 3, 3))
    matrix[..., 0] = d[:, None, :]
    matrix[..., 1] = -(b - a)[None]
    matrix[..., 2] = -(c - a)[None]
    rhs = a[None] - o[:, None]
    t, u, v = np.moveaxis(np.linalg.solve(matrix, rhs[..., None])[..., 0], -1, 0)
    inside = (u >= 0) & (v >= 0) & (u + v <= 1) & (t >= 0)
    t = np.where(inside, t, np.inf)
    face = np.argmin(t, axis=1)
    best = t[np.arange(n), face]
    return best, np.where(np.isfinite(best), face, -1), u[np.arange(n), face], v[np.arange(n), face]


def test_agrees_with_a_linear_solve_on_a_random_soup():
    vertices, faces = random_soup(300, seed=7)
    rng = np.random.default_rng(8)
    o = rng.uniform(-0.5, 1.5, (600, 3))
    d = rng.normal(size=(600, 3)) * rng.uniform(0.1, 3.0, (600, 1))
    hits = ReferenceScene(vertices, faces).cast_rays(o, d)
    t, face, u, v = _solve_closest(o, d, *(vertices[faces[:, k]] for k in range(3)))
    assert np.isfinite(t).sum() > 200  # the comparison is about hits, so have plenty
    np.testing.assert_array_equal(hits.primitive_ids, face)
    np.testing.assert_allclose(hits.t_hit, t, rtol=1e-9)
    hit = face >= 0
    np.testing.assert_allclose(hits.primitive_uvs[hit], np.column_stack([u, v])[hit], atol=1e-9)


def test_agrees_with_trimesh_ray_triangle_on_spot(spot):
    from trimesh.ray.ray_triangle import RayMeshIntersector

    vertices, faces = spot
    o, d = rays_around(vertices, faces, 2000, seed=9)
    hits = ReferenceScene(vertices, faces).cast_rays(o, d)
    location, ray, _ = RayMeshIntersector(trimesh.Trimesh(vertices, faces, process=False)).intersects_location(
        o, d, multiple_hits=False
    )
    t = np.full(o.shape[0], np.inf)
    t[ray] = np.einsum("ij,ij->i", location - o[ray], d[ray])
    assert hits.hit.sum() > 800
    assert np.mean(np.isfinite(t) == hits.hit) >= 0.999
    both = np.isfinite(t) & hits.hit
    assert np.percentile(np.abs(t[both] - hits.t_hit[both]), 99) <= 1e-9


def test_culling_changes_nothing(spot):
    for vertices, faces, o, d in [
        (*random_soup(500, seed=10), *(np.random.default_rng(11).uniform(-0.5, 1.5, (2, 1500, 3)))),
        (*spot, *rays_around(*spot, 1500, seed=12)),
    ]:
        for low, high in [(0.0, np.inf), (0.2, 0.9)]:
            culled = ReferenceScene(vertices, faces).cast_rays(o, d, low, high)
            brute = ReferenceScene(vertices, faces, cull=False).cast_rays(o, d, low, high)
            assert culled.hit.sum() > 100
            assert_same_hits(culled, brute)


# ------------------------------------------------------------------ watertightness and offsets


def test_no_leaks_through_an_icosphere(icosphere):
    vertices, faces = icosphere
    targets = vertex_and_edge_targets(vertices, faces)
    rng = np.random.default_rng(13)
    starts = np.concatenate([np.zeros((1, 3)), 0.5 * unit_rows(rng.normal(size=(4, 3))) * rng.random((4, 1))])
    scene = ReferenceScene(vertices, faces)
    for origin in starts:
        hits = scene.cast_rays(np.broadcast_to(origin, targets.shape), targets - origin)
        assert hits.hit.all(), f"{(~hits.hit).sum()} of {targets.shape[0]} rays leaked from {origin}"
        np.testing.assert_allclose(hits.t_hit, 1.0, atol=1e-12)  # convex: the target is the first hit


def test_no_leaks_through_a_jittered_heightfield_from_below():
    vertices, faces = terrain(24, seed=14)  # 1,152 triangles
    targets = vertex_and_edge_targets(vertices, faces)
    interior = np.all((targets[:, :2] > 0.8) & (targets[:, :2] < 23.2), axis=1)  # away from the rim
    targets = targets[interior]
    rng = np.random.default_rng(15)
    origins = np.column_stack([rng.uniform(1.0, 23.0, (targets.shape[0], 2)), np.full(targets.shape[0], -20.0)])
    hits = ReferenceScene(vertices, faces).cast_rays(origins, targets - origins)
    assert hits.hit.all(), f"{(~hits.hit).sum()} of {targets.shape[0]} rays leaked"
    assert np.all(hits.t_hit <= 1.0 + 1e-12)


def test_no_leaks_through_spot_from_inside(spot_closed):
    vertices, faces = spot_closed
    scene = ReferenceScene(vertices, faces)
    for origin in interior_points(vertices, faces, 2, seed=16):
        targets, crossing = crossing_targets(vertices, faces, origin)
        targets, crossing = targets[::5], crossing[::5]  # a sample: the native test takes all
        hits = scene.cast_rays(np.broadcast_to(origin, targets.shape), targets - origin)
        assert hits.hit.all(), f"{(~hits.hit).sum()} of {targets.shape[0]} rays leaked from {origin}"
        late = crossing & (hits.t_hit > 1.0 + 1e-12)
        assert not late.any(), f"{late.sum()} rays went through the surface at their target"


def test_far_from_origin_matches_the_same_terrain_at_the_origin():
    near_vertices, faces = terrain(30, seed=17)
    rng = np.random.default_rng(18)
    o = np.column_stack([rng.uniform(2, 28, (3000, 2)), np.full(3000, 20.0)])
    d = unit_rows(np.column_stack([rng.normal(scale=0.3, size=(3000, 2)), -np.ones(3000)]))
    near = ReferenceScene(near_vertices, faces).cast_rays(o, d)
    assert near.hit.mean() > 0.7
    for offset in [(4.5e5, 5.5e6, 0.0), (-3.2e6, 1e7, 0.0)]:
        far_vertices, _ = terrain(30, seed=17, offset=offset)
        far = ReferenceScene(far_vertices, faces).cast_rays(o + np.array(offset), d)
        np.testing.assert_array_equal(far.hit, near.hit)
        assert np.max(np.abs(far.t_hit[near.hit] - near.t_hit[near.hit])) <= 1e-6
        assert np.mean(far.primitive_ids == near.primitive_ids) >= 0.999
