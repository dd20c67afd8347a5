"""Properties of the native sensorsim.Scene, checked against the float64 reference engine.

Nothing here is skipped: without a built sensorsim._core these tests fail with
NativeCoreMissingError, which is the point of running them.
"""

from __future__ import annotations

import re

import numpy as np
import pytest
from conftest import (
    crossing_targets,
    hit_agreement,
    interior_points,
    range_error_percentile,
    rays_around,
    terrain,
    terrain_rays,
    unit_rows,
    unit_square,
)

from sensorsim import Scene
from sensorsim.geometry.reference import ReferenceScene

FIELDS = ("t_hit", "primitive_ids", "geometry_ids", "primitive_uvs", "primitive_normals")
RAYS = 20_000


def assert_bit_identical(a, b, context=""):
    for name in FIELDS:
        x, y = getattr(a, name), getattr(b, name)
        assert (x is None) == (y is None), f"{context}{name}"
        if x is not None:
            assert x.dtype == y.dtype and x.shape == y.shape, f"{context}{name}"
            assert np.array_equal(x, y, equal_nan=True), f"{context}{name}: {np.sum(x != y)} values differ"


def diagonal(vertices: np.ndarray) -> float:
    return float(np.linalg.norm(vertices.max(axis=0) - vertices.min(axis=0)))


def assert_matches_reference(native, ref, diag: float, *, what: str):
    agreement = hit_agreement(native.t_hit, ref.t_hit)
    disagree = np.flatnonzero(np.isfinite(native.t_hit) != np.isfinite(ref.t_hit))
    assert agreement >= 0.9999, f"{what}: hit/miss differs on {disagree.size} rays, e.g. {disagree[:5]}"
    error = range_error_percentile(native.t_hit, ref.t_hit, 99.9)
    assert error <= 1e-5 * diag, f"{what}: p99.9 range error {error:.3g} > {1e-5 * diag:.3g}"


def check_miss_values(hits, miss):
    assert np.all(np.isposinf(hits.t_hit[miss]))
    for name in ("primitive_ids", "geometry_ids"):
        values = getattr(hits, name)
        if values is not None:
            assert np.all(values[miss] == -1), name
    for name in ("primitive_uvs", "primitive_normals"):
        values = getattr(hits, name)
        if values is not None:
            assert np.all(values[miss] == 0), name


# ------------------------------------------------------------------ shared cases


@pytest.fixture(scope="session")
def spot_case(spot):
    vertices, faces = spot
    origins, directions = rays_around(vertices, faces, RAYS, seed=21)
    return vertices, faces, origins, directions, ReferenceScene(vertices, faces).cast_rays(origins, directions)


@pytest.fixture(scope="session")
def spot_scene(spot):
    return Scene(*spot)


@pytest.fixture(scope="session")
def delft_case(delft):
    vertices, faces = delft
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    box = (np.array([lo[0], lo[1], lo[2] + 1.0]), np.array([hi[0], hi[1], hi[2] + 30.0]))
    origins, directions = rays_around(vertices, faces, RAYS, seed=22, origin_box=box)
    reference = ReferenceScene(vertices, faces)
    return vertices, faces, origins, directions, reference.cast_rays(origins, directions), reference.stats


# ------------------------------------------------------------------ (a) real meshes


def test_spot_random_rays_match_the_reference(spot_case, spot_scene):
    vertices, faces, o, d, ref = spot_case
    native = spot_scene.cast_rays(o, d)
    assert ref.hit.mean() > 0.3
    assert_matches_reference(native, ref, diagonal(vertices), what="spot")
    check_miss_values(native, ~native.hit)
    both = native.hit & ref.hit
    same = both & (native.primitive_ids == ref.primitive_ids)
    assert same.sum() >= 0.999 * both.sum(), f"primitive ids differ on {both.sum() - same.sum()} of {both.sum()} rays"
    uv_error = np.abs(native.primitive_uvs[same] - ref.primitive_uvs[same]).max(axis=1)
    assert np.percentile(uv_error, 99.9) <= 1e-4, "barycentrics far from the reference"
    normal_error = np.abs(native.primitive_normals[same] - ref.primitive_normals[same]).max(axis=1)
    assert np.percentile(normal_error, 99.9) <= 1e-5, "normals far from the reference"
    np.testing.assert_allclose(np.linalg.norm(native.primitive_normals[native.hit], axis=1), 1.0, atol=1e-6)


def test_delft_random_rays_match_the_reference(delft_case):
    vertices, faces, o, d, ref, ref_stats = delft_case
    scene = Scene(vertices, faces)
    for key in ("triangles_kept", "left_out_zero_area", "left_out_nonfinite"):
        assert scene.stats[key] == ref_stats[key], key
    native = scene.cast_rays(o, d)
    assert ref.hit.mean() > 0.3
    assert_matches_reference(native, ref, diagonal(vertices), what="delft")


def test_delft_as_several_geometries_reports_geometry_and_local_ids(delft_case):
    vertices, faces, o, d, ref, _ = delft_case
    cuts = [0, 5000, 5001, 17000, 30000, faces.shape[0]]
    scene = Scene.from_meshes([(vertices, faces[a:b]) for a, b in zip(cuts[:-1], cuts[1:])])
    assert scene.stats["geometries"] == 5
    native = scene.cast_rays(o, d)
    assert_matches_reference(native, ref, diagonal(vertices), what="delft in 5 geometries")
    # same triangles in the same global order, so the single-mesh reference gives the ids
    both = native.hit & ref.hit
    expected_geometry = np.searchsorted(cuts, ref.primitive_ids, side="right") - 1
    expected_local = ref.primitive_ids - np.asarray(cuts)[np.clip(expected_geometry, 0, None)]
    same = both & (native.geometry_ids == expected_geometry) & (native.primitive_ids == expected_local)
    assert same.sum() >= 0.999 * both.sum(), f"ids differ on {both.sum() - same.sum()} of {both.sum()} rays"
    assert np.all(native.primitive_ids[native.hit] >= 0)
    assert np.all(native.primitive_ids[native.hit] < np.diff(cuts)[native.geometry_ids[native.hit]])


# ------------------------------------------------------------------ (b) no leaks


def _assert_no_leaks(scene, origins, targets, crossing, *, what, t_low=None):
    hits = scene.cast_rays(origins, targets - origins)
    leaked = np.flatnonzero(~hits.hit)
    assert leaked.size == 0, (
        f"{what}: {leaked.size} of {targets.shape[0]} rays leaked; first: origin {origins[leaked[0]].tolist()}"
        f" target {targets[leaked[0]].tolist()}"
    )
    late = np.flatnonzero(crossing & (hits.t_hit > 1.0 + 1e-5))
    assert late.size == 0, (
        f"{what}: {late.size} rays passed through the surface at their target; first: origin"
        f" {origins[late[0]].tolist()} target {targets[late[0]].tolist()} t {hits.t_hit[late[0]]}"
    )
    if t_low is not None:  # convex: the target is the first thing hit
        assert np.all(hits.t_hit[crossing] >= t_low)


@pytest.mark.parametrize("engine", [Scene, ReferenceScene], ids=["native", "reference"])
@pytest.mark.parametrize("name", ["icosphere", "box"])
def test_no_leaks_through_convex_meshes(request, engine, name):
    vertices, faces = request.getfixturevalue(name)
    scene = engine(vertices, faces)
    rng = np.random.default_rng(23)
    half = np.abs(vertices).max(axis=0)
    starts = np.concatenate([np.zeros((1, 3)), rng.uniform(-0.6, 0.6, (6, 3)) * half / np.sqrt(3)])
    for origin in starts:
        targets, crossing = crossing_targets(vertices, faces, origin)
        assert crossing.all()  # convex, and the origin is strictly inside
        _assert_no_leaks(
            scene,
            np.broadcast_to(origin, targets.shape).copy(),
            targets,
            crossing,
            what=f"{name} from {origin}",
            t_low=1 - 1e-5,
        )


def test_no_leaks_through_a_torus_from_its_core_circle(torus):
    vertices, faces = torus
    targets, _ = crossing_targets(vertices, faces, np.zeros(3))
    # from the nearest point of the core circle (inside the tube), straight out to each target
    origins = np.column_stack([unit_rows(targets[:, :2]), np.zeros(targets.shape[0])])
    _, crossing = crossing_targets(vertices, faces, origins)
    assert crossing.mean() > 0.99
    _assert_no_leaks(Scene(vertices, faces), origins, targets, crossing, what="torus")


def test_no_leaks_through_spot_from_inside(spot_closed):
    vertices, faces = spot_closed
    scene = Scene(vertices, faces)
    for origin in interior_points(vertices, faces, 4, seed=24):
        targets, crossing = crossing_targets(vertices, faces, origin)
        assert crossing.mean() > 0.5
        _assert_no_leaks(
            scene, np.broadcast_to(origin, targets.shape).copy(), targets, crossing, what=f"spot from {origin}"
        )


# ------------------------------------------------------------------ (c) far from the origin

OFFSETS = [(0.0, 0.0, 0.0), (4.5e5, 5.5e6, 0.0), (-3.2e6, 1e7, 0.0)]


@pytest.fixture(scope="session")
def terrain_case():
    vertices, faces = terrain(100, seed=25)  # 20,000 triangles
    origins, directions = terrain_rays(100, RAYS, seed=26)
    t_ref = ReferenceScene(vertices, faces).cast_rays(origins, directions, outputs=["t_hit"]).t_hit
    return faces, origins, directions, t_ref


@pytest.mark.parametrize("offset", OFFSETS, ids=["origin", "450km_5500km", "-3200km_10000km"])
def test_terrain_far_from_the_origin_keeps_millimetres(terrain_case, offset):
    faces, origins, directions, t_ref = terrain_case
    vertices, _ = terrain(100, seed=25, offset=offset)
    shift = np.asarray(offset, dtype=np.float64)
    native = Scene(vertices, faces).cast_rays(origins + shift, directions)
    assert np.isfinite(t_ref).mean() > 0.5
    agreement = hit_agreement(native.t_hit, t_ref)
    assert agreement >= 0.9999, f"hit/miss differs on {round((1 - agreement) * t_ref.size)} rays"
    error = range_error_percentile(native.t_hit, t_ref, 99)
    assert error <= 1e-3, f"p99 range error {error * 1e3:.3g} mm at offset {offset}"


# ------------------------------------------------------------------ (d) bad and unusual input


def test_non_finite_and_zero_length_rays_miss(spot_case, spot_scene):
    _, _, o, d, ref = spot_case
    good = np.flatnonzero(ref.hit)[:50]
    nan, inf = np.nan, np.inf
    bad_o = np.array([[nan, 0, 0], [0, inf, 0], [0, 0, -inf], [nan, nan, nan]] + [o[good[0]].tolist()] * 5)
    bad_d = np.array(
        [d[good[0]].tolist()] * 4 + [[nan, 0, 1], [0, inf, 0], [-inf, inf, 0], [0, 0, 0], [-0.0, -0.0, -0.0]]
    )
    origins = np.concatenate([o[good[:25]], bad_o, o[good[25:]]])
    directions = np.concatenate([d[good[:25]], bad_d, d[good[25:]]])
    hits = spot_scene.cast_rays(origins, directions)
    bad = np.zeros(origins.shape[0], dtype=bool)
    bad[25 : 25 + len(bad_o)] = True
    check_miss_values(hits, bad)
    alone = spot_scene.cast_rays(o[good], d[good])
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(hits, name)[~bad], getattr(alone, name), err_msg=name)
    assert not spot_scene.test_occlusions(bad_o, bad_d).any()


def test_t_is_in_units_of_the_direction_length(spot_case, spot_scene):
    _, _, o, d, _ = spot_case
    rng = np.random.default_rng(27)
    scale = np.exp(rng.uniform(np.log(1e-3), np.log(1e3), o.shape[0]))
    unit = spot_scene.cast_rays(o, d)
    scaled = spot_scene.cast_rays(o, d * scale[:, None])
    assert hit_agreement(unit.t_hit, scaled.t_hit) >= 0.9999
    both = unit.hit & scaled.hit
    relative = np.abs(scaled.t_hit[both].astype(np.float64) * scale[both] / unit.t_hit[both] - 1.0)
    assert np.percentile(relative, 99.9) <= 1e-5


def _square():
    return Scene(*unit_square())


BAD_INPUT = [
    (lambda e: e(np.zeros((4, 2)), [[0, 1, 2]]), "vertices"),
    (lambda e: e(np.zeros(12), [[0, 1, 2]]), "vertices"),
    (lambda e: e(np.zeros((4, 3)), [[0, 1, 4]]), "faces"),
    (lambda e: e(np.zeros((4, 3)), [[0, 1, -1]]), "faces"),
    (lambda e: e(np.zeros((4, 3)), [[0, 1, 2, 3]]), "faces"),
    (lambda e: e(np.zeros((4, 3)), [0, 1, 2]), "faces"),
    (lambda e: e(np.zeros((4, 3)), [[0, 1.5, 2]]), "faces"),
    (lambda e: e.from_meshes([unit_square(), (np.zeros((4, 3)), [[0, 1, 9]])]), "meshes[1].faces"),
    (lambda e: e.from_meshes([unit_square(), (np.zeros((4, 2)), [[0, 1, 2]])]), "meshes[1].vertices"),
    (lambda e: e.from_meshes([unit_square(), "not a mesh"]), "meshes[1]"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 2)), np.zeros((5, 2))), "origins"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros(3 * 5), np.zeros(3 * 5)), "origins"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.zeros((4, 3))), "directions"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.ones((5, 3)), t_min=-1.0), "t_min"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.ones((5, 3)), t_min=np.nan), "t_min"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.ones((5, 3)), t_max=np.nan), "t_max"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.ones((5, 3)), t_min=2.0, t_max=1.0), "t_max"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.ones((5, 3)), outputs=["depth"]), "outputs"),
    (lambda e: e(*unit_square()).cast_rays(np.zeros((5, 3)), np.ones((5, 3)), threads=0), "threads"),
    (lambda e: e(*unit_square()).test_occlusions(np.zeros((5, 3)), np.zeros((4, 3))), "directions"),
    (lambda e: e(*unit_square()).test_occlusions(np.zeros((5, 3)), np.ones((5, 3)), t_min=-1), "t_min"),
]


@pytest.mark.parametrize("engine", [Scene, ReferenceScene], ids=["native", "reference"])
@pytest.mark.parametrize("call, field", BAD_INPUT, ids=[f"{i}-{f}" for i, (_, f) in enumerate(BAD_INPUT)])
def test_bad_input_raises_value_error_naming_the_argument(engine, call, field):
    with pytest.raises(ValueError, match="^" + re.escape(field) + ":"):
        call(engine)


def test_empty_inputs(spot_scene):
    for shape in [(0, 3), (0, 4, 3), (4, 0, 3)]:
        hits = spot_scene.cast_rays(np.zeros(shape), np.zeros(shape))
        assert hits.t_hit.shape == shape[:-1] and hits.primitive_ids.shape == shape[:-1]
        assert hits.primitive_uvs.shape == shape[:-1] + (2,) and hits.primitive_normals.shape == shape
        assert spot_scene.test_occlusions(np.zeros(shape), np.zeros(shape)).shape == shape[:-1]
    nothing = Scene(np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64))
    assert nothing.stats["triangles_kept"] == 0
    hits = nothing.cast_rays(np.zeros((3, 3)), np.tile([0.0, 0.0, 1.0], (3, 1)))
    check_miss_values(hits, np.ones(3, dtype=bool))


def test_interval_is_inclusive_at_both_ends():
    scene = _square()
    o = np.array([[0.25, 0.75, 2.0]])
    d = np.array([[0.0, 0.0, -1.0]])
    below, above = (float(np.nextafter(np.float32(2.0), np.float32(x))) for x in (0.0, 3.0))
    assert scene.cast_rays(o, d).t_hit[0] == 2.0  # exact: the square is axis-aligned
    assert scene.cast_rays(o, d, t_max=2.0).t_hit[0] == 2.0
    assert scene.cast_rays(o, d, t_min=2.0).t_hit[0] == 2.0
    assert scene.cast_rays(o, d, t_min=2.0, t_max=2.0).t_hit[0] == 2.0
    assert np.isinf(scene.cast_rays(o, d, t_max=below).t_hit[0])
    assert np.isinf(scene.cast_rays(o, d, t_min=above).t_hit[0])
    assert scene.test_occlusions(o, d, t_min=2.0, t_max=2.0)[0]
    assert not scene.test_occlusions(o, d, t_max=below)[0]


def test_origin_on_the_surface_hits_at_zero():
    hits = _square().cast_rays([[0.25, 0.75, 0.0]], [[0.0, 0.0, -1.0]])
    assert hits.t_hit[0] == 0.0 and hits.primitive_ids[0] == 1


@pytest.mark.parametrize("t_min, t_max", [(0.0, 0.8), (0.5, np.inf), (0.3, 1.5)])
def test_interval_clips_like_the_reference(spot_case, spot_scene, t_min, t_max):
    vertices, faces, o, d, _ = spot_case
    ref = ReferenceScene(vertices, faces).cast_rays(o, d, t_min, t_max, outputs=["t_hit"])
    native = spot_scene.cast_rays(o, d, t_min, t_max)
    assert_matches_reference(native, ref, diagonal(vertices), what=f"spot in [{t_min}, {t_max}]")
    t = native.t_hit[native.hit]
    assert np.all((t >= t_min) & (t <= t_max))


def test_float32_and_float64_inputs_give_the_same_results(spot_case, spot_scene):
    _, _, o, d, _ = spot_case
    o32, d32 = o.astype(np.float32), d.astype(np.float32)
    assert_bit_identical(
        spot_scene.cast_rays(o32, d32), spot_scene.cast_rays(o32.astype(np.float64), d32.astype(np.float64))
    )
    mixed = spot_scene.cast_rays(o32, d32.astype(np.float64))
    assert_bit_identical(mixed, spot_scene.cast_rays(o32.astype(np.float64), d32.astype(np.float64)))


def test_non_contiguous_inputs_give_the_same_results(spot_case, spot_scene):
    _, _, o, d, _ = spot_case
    expected = spot_scene.cast_rays(o, d)
    packed = np.zeros((o.shape[0], 7))
    packed[:, :3], packed[:, 4:] = o, d
    assert_bit_identical(spot_scene.cast_rays(packed[:, :3], packed[:, 4:]), expected, "column views: ")
    assert_bit_identical(spot_scene.cast_rays(np.asfortranarray(o), np.asfortranarray(d)), expected, "Fortran: ")
    twice_o, twice_d = np.repeat(o, 2, axis=0), np.repeat(d, 2, axis=0)
    assert_bit_identical(spot_scene.cast_rays(twice_o[::2], twice_d[::2]), expected, "every second row: ")
    reversed_hits = spot_scene.cast_rays(o[::-1], d[::-1])
    for name in FIELDS:
        np.testing.assert_array_equal(getattr(reversed_hits, name)[::-1], getattr(expected, name), err_msg=name)
    packed32 = packed.astype(np.float32)
    assert_bit_identical(
        spot_scene.cast_rays(packed32[:, :3], packed32[:, 4:]),
        spot_scene.cast_rays(np.ascontiguousarray(packed32[:, :3]), np.ascontiguousarray(packed32[:, 4:])),
        "float32 column views: ",
    )


def test_leading_shape_is_kept(spot_case, spot_scene):
    _, _, o, d, _ = spot_case
    grid_o, grid_d = o[:600].reshape(20, 30, 3), d[:600].reshape(20, 30, 3)
    hits = spot_scene.cast_rays(grid_o, grid_d)
    flat = spot_scene.cast_rays(o[:600], d[:600])
    assert hits.t_hit.shape == (20, 30) and hits.primitive_ids.shape == (20, 30) and hits.geometry_ids.shape == (20, 30)
    assert hits.primitive_uvs.shape == (20, 30, 2) and hits.primitive_normals.shape == (20, 30, 3)
    for name in FIELDS:
        value = getattr(hits, name)
        np.testing.assert_array_equal(value.reshape(getattr(flat, name).shape), getattr(flat, name), err_msg=name)
    assert spot_scene.test_occlusions(grid_o, grid_d).shape == (20, 30)
    single = _square().cast_rays([0.25, 0.5, 1.0], [0.0, 0.0, -1.0])
    assert single.t_hit.shape == () and single.t_hit == 1.0 and single.primitive_ids == 1


def test_only_the_requested_outputs_are_returned(delft):
    vertices, faces = delft
    scene = Scene.from_meshes([(vertices, faces[:20000]), (vertices, faces[20000:])])
    lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    o, d = rays_around(vertices, faces, 4000, seed=28, origin_box=(lo + [0, 0, 1], hi + [0, 0, 30]))
    full = scene.cast_rays(o, d)
    assert full.hit.any() and (full.geometry_ids == 1).any() and (full.geometry_ids == 0).any()
    only_t = scene.cast_rays(o, d, outputs=["t_hit"])
    assert only_t.primitive_ids is None and only_t.geometry_ids is None
    assert only_t.primitive_uvs is None and only_t.primitive_normals is None
    np.testing.assert_array_equal(only_t.t_hit, full.t_hit)
    for name in FIELDS[1:]:
        part = scene.cast_rays(o, d, outputs=[name])
        for other in FIELDS[1:]:
            assert (getattr(part, other) is None) == (other != name), f"asked for {name}, got {other}"
        np.testing.assert_array_equal(getattr(part, name), getattr(full, name), err_msg=name)
        np.testing.assert_array_equal(part.t_hit, full.t_hit)


# ------------------------------------------------------------------ (e) determinism


def test_thread_counts_give_bit_identical_results(spot_case, spot_scene):
    _, _, o, d, _ = spot_case
    one = spot_scene.cast_rays(o, d, threads=1)
    for threads in (2, 3):
        assert_bit_identical(spot_scene.cast_rays(o, d, threads=threads), one, f"threads={threads}: ")
    occluded = spot_scene.test_occlusions(o, d, threads=1)
    for threads in (2, 3):
        np.testing.assert_array_equal(spot_scene.test_occlusions(o, d, threads=threads), occluded)


def test_built_with_any_thread_count_the_scene_answers_the_same(spot_case):
    vertices, faces, o, d, _ = spot_case
    expected = Scene(vertices, faces, threads=1).cast_rays(o, d, threads=1)
    assert_bit_identical(Scene(vertices, faces, threads=2).cast_rays(o, d, threads=2), expected)


def test_duplicated_triangles_go_to_the_lower_id_at_every_thread_count(spot_case):
    vertices, faces, o, d, _ = spot_case
    m = faces.shape[0]
    doubled = Scene(vertices, np.concatenate([faces, faces]))
    twice = Scene.from_meshes([(vertices, faces), (vertices, faces)])
    for threads in (1, 2, 3):
        hits = doubled.cast_rays(o, d, threads=threads)
        assert hits.hit.any()
        high = np.flatnonzero(hits.primitive_ids >= m)
        assert high.size == 0, f"threads={threads}: {high.size} rays report the duplicate, e.g. ray {high[:3]}"
        hits = twice.cast_rays(o, d, threads=threads)
        assert np.all(hits.geometry_ids[hits.hit] == 0), f"threads={threads}: the second copy won"
    # the square's shared diagonal and corners, where both faces of both copies accept
    vertices, faces = unit_square()
    square = Scene(vertices, np.concatenate([faces, faces]))
    points = np.array([[0.25, 0.25], [0.5, 0.5], [0.75, 0.75], [0.3, 0.1], [0.1, 0.3]])
    origins = np.column_stack([points, np.full(len(points), 2.0)])
    down = np.tile([0.0, 0.0, -1.0], (len(points), 1))
    for threads in (1, 2, 3):
        hits = square.cast_rays(origins, down, threads=threads)
        np.testing.assert_array_equal(hits.primitive_ids, [0, 0, 0, 0, 1])


# ------------------------------------------------------------------ (f) stats


def test_zero_area_and_non_finite_triangles_are_counted_and_never_hit():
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
        ],
        dtype=np.float64,
    )
    faces = [[0, 1, 2], [3, 4, 3], [5, 6, 7], [8, 10, 11], [9, 10, 11], [9, 11, 12]]
    scene = Scene(vertices, faces)
    stats = scene.stats
    assert stats["triangles_kept"] == 2
    assert stats["left_out_zero_area"] == 2 and stats["left_out_nonfinite"] == 2
    assert stats["geometries"] == 1
    g = np.arange(-20, 141) / 20.0  # exactly 0, 0.5, 1, 1.5, 2, 3, 3.5, 4, 5, 5.5, ... among others
    gx, gy = np.meshgrid(g, g)
    o = np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, 2.0)])
    down = np.tile([0.0, 0.0, -1.0], (gx.size, 1))
    hits = scene.cast_rays(o, down)
    assert set(np.unique(hits.primitive_ids)) <= {-1, 4, 5}, "a left-out triangle was hit"
    inside = (o[:, 0] > 0) & (o[:, 0] < 1) & (o[:, 1] > 0) & (o[:, 1] < 1)
    assert np.all(hits.hit[inside]) and np.all(hits.t_hit[inside] == 2.0)
    outside = (o[:, 0] < 0) | (o[:, 0] > 1) | (o[:, 1] < 0) | (o[:, 1] > 1)
    assert not hits.hit[outside].any()
    reference = ReferenceScene(vertices, faces).cast_rays(o, down)
    # Whether the rim of an open mesh is hit is not in the contract; on the shared diagonal the
    # ray, rounded into the scene's float frame, may fall on either side: compare elsewhere.
    clear = (inside | outside) & (o[:, 0] != o[:, 1])
    np.testing.assert_array_equal(hits.primitive_ids[clear], reference.primitive_ids[clear])
    for name in ("left_out_zero_area", "left_out_nonfinite", "triangles_kept"):
        assert stats[name] == ReferenceScene(vertices, faces).stats[name]
    # sideways through where the degenerate ones lie
    o = np.array([[-1.0, -1.0, 1.0], [3.5, 0.0, 1.0], [5.5, 0.0, 1.0]])
    d = np.array([[1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    assert not scene.cast_rays(o, d).hit.any()


# ------------------------------------------------------------------ (g) occlusion


@pytest.mark.parametrize("t_min, t_max", [(0.0, np.inf), (0.2, 0.9), (0.0, 0.5), (1.0, 1.0)])
def test_occlusions_agree_with_the_closest_hit(spot_case, spot_scene, t_min, t_max):
    _, _, o, d, _ = spot_case
    for threads in (1, 2):
        hit = np.isfinite(spot_scene.cast_rays(o, d, t_min, t_max, outputs=["t_hit"], threads=threads).t_hit)
        occluded = spot_scene.test_occlusions(o, d, t_min, t_max, threads=threads)
        assert occluded.dtype == np.bool_
        differ = np.flatnonzero(occluded != hit)
        assert differ.size == 0, f"threads={threads}: {differ.size} rays differ, e.g. {differ[:5]}"


def test_triangles_degenerate_in_the_stored_float32_frame_are_left_out():
    # The native contract: geometry is stored as float32 relative to the scene anchor, so a
    # triangle is left out when its cross product is exactly zero on those stored vertices (or
    # its record is singular in float32), even if it is not zero in float64. A 1000 m sliver
    # 1e-6 m high at y = 100 m has its apex rounded onto its base (spacing 7.6e-6 m there);
    # its neighbour is kept. A needle 1e-40 m high is singular in float32.
    sliver = np.array([[0, 100, 0], [1000, 100, 0], [500, 100.000001, 0], [0, -100, 0]], dtype=np.float64)
    faces = np.array([[0, 1, 2], [0, 1, 3]])
    scene = Scene(sliver, faces)
    local = (sliver - scene.anchor).astype(np.float32).astype(np.float64)
    stored_cross = np.cross(local[faces[:, 1]] - local[faces[:, 0]], local[faces[:, 2]] - local[faces[:, 0]])
    degenerate = int(np.sum(np.all(stored_cross == 0.0, axis=1)))
    assert degenerate == 1  # the geometry of the case: only the sliver collapses
    assert ReferenceScene(sliver, faces).stats["left_out_zero_area"] == 0  # float64 keeps it
    stats = scene.stats
    assert (stats["triangles_kept"], stats["left_out_zero_area"]) == (2 - degenerate, degenerate)
    # the kept neighbour is still hit; the left-out sliver never is
    hits = scene.cast_rays([[500.0, 0.0, 1.0], [500.0, 100.0000005, 1.0]], [[0.0, 0.0, -1.0], [0.0, 0.0, -1.0]])
    assert hits.primitive_ids[0] == 1 and hits.primitive_ids[1] != 0

    needle = np.array([[0, 0, 0], [1, 0, 0], [0, 1e-40, 0]], dtype=np.float64)
    stats = Scene(needle, [[0, 1, 2]]).stats
    assert (stats["triangles_kept"], stats["left_out_zero_area"]) == (0, 1)


@pytest.mark.parametrize("columns", [512, 1024, 2048], ids=["packets-of-4", "packets-of-8", "packets-of-16"])
@pytest.mark.parametrize("simd", ["sse2", "avx2", "avx512"])
def test_packets_of_coherent_rays_give_the_same_bits_as_single_rays(simd, columns):
    # A LiDAR sweep is traced in packets of neighbouring columns (one origin) that lie within
    # 3.6 degrees: 512 columns, 0.7 degrees apart, give packets of four; 1024 (0.35 degrees),
    # packets of eight and 2048 (0.18 degrees) packets of sixteen in the AVX2 variant (the SSE2
    # one packs four at most). The same rays shuffled are not coherent and go one by one. The
    # contract is bit-identical results.
    from sensorsim.bench.rays import lidar_sweep
    from sensorsim.scenes import street

    if simd not in _available_simd():
        pytest.skip(f"this CPU has no {simd}")
    mesh = street(triangles_target=20_000, seed=3)
    scene = Scene(mesh.vertices, mesh.faces, simd=simd)
    o, d = lidar_sweep(mesh.sensor_origin, channels=32, columns=columns)
    order = np.random.default_rng(0).permutation(len(o))
    inverse = np.argsort(order)
    # the whole ray, an interval that clips both ends (hits before 4 m and after 25 m dropped),
    # and origins a few millimetres apart (a moving sensor: the packets' origins differ)
    jitter = np.random.default_rng(1).uniform(-0.005, 0.005, o.shape)
    for t_min, t_max, origins in ((0.0, np.inf, o), (4.0, 25.0, o), (0.0, np.inf, o + jitter)):
        together = scene.cast_rays(origins, d, t_min, t_max)
        alone = scene.cast_rays(origins[order], d[order], t_min, t_max)
        assert np.isfinite(together.t_hit).mean() > 0.3  # the case exercises hits
        for name in ("t_hit", "primitive_ids", "geometry_ids", "primitive_uvs", "primitive_normals"):
            a, b = getattr(together, name), getattr(alone, name)[inverse]
            assert np.array_equal(a.view(np.uint8), b.view(np.uint8)), (t_min, t_max, name)
        hit = together.t_hit[np.isfinite(together.t_hit)]
        assert hit.min() >= t_min and hit.max() <= t_max
        if t_min > 0.0:
            occluded = scene.test_occlusions(origins, d, t_min, t_max)
            np.testing.assert_array_equal(
                occluded, scene.test_occlusions(origins[order], d[order], t_min, t_max)[inverse]
            )
            np.testing.assert_array_equal(occluded, np.isfinite(together.t_hit))


@pytest.mark.parametrize("simd", ["sse2", "avx2", "avx512"])
def test_grids_of_rays_give_the_same_bits_as_the_same_rays_flat(simd):
    # Rays passed as a grid (..., rows, columns, 3) are traced in bands of four rows, each band
    # in blocks of 4 x 16 traced as 4 x 4 tiles or as runs of 16, whichever the previous block
    # says is tighter; what does not fill a band or a block goes in scan order. A LiDAR sweep
    # over a street has both kinds of block (walls: tiles; the road at grazing angles and the
    # skyline: runs). The contract: the same bits as the same rays passed flat, at any thread
    # count, with an interval clipping both ends and with refused rays inside the grid.
    from sensorsim.bench.rays import camera_frame, lidar_sweep
    from sensorsim.scenes import street

    if simd not in _available_simd():
        pytest.skip(f"this CPU has no {simd}")
    mesh = street(triangles_target=20_000, seed=3)
    scene = Scene(mesh.vertices, mesh.faces, simd=simd)
    sweep = [a.reshape(64, 2048, 3) for a in lidar_sweep(mesh.sensor_origin, channels=64, columns=2048)]
    frame = [a.reshape(360, 640, 3) for a in camera_frame(mesh.sensor_origin, mesh.look_at, 640, 360)]
    # whole bands and blocks, and a grid whose last band and last block are partial
    cases = [sweep, frame, [a[:63, :2040] for a in sweep]]
    bad_o, bad_d = (a.copy() for a in sweep)
    bad_d[10, 100:103] = np.nan
    bad_o[40, 500] = np.inf
    cases.append([bad_o, bad_d])
    for o, d in cases:
        for t_min, t_max, threads in ((0.0, np.inf, 2), (4.0, 25.0, 1)):
            grid = scene.cast_rays(o, d, t_min, t_max, threads=threads)
            flat = scene.cast_rays(o.reshape(-1, 3), d.reshape(-1, 3), t_min, t_max, threads=threads)
            assert grid.t_hit.shape == o.shape[:2]
            assert np.isfinite(flat.t_hit).mean() > 0.3  # the case exercises hits
            for name in FIELDS:
                a, b = getattr(grid, name), getattr(flat, name)
                a = a.reshape((-1,) + a.shape[2:])
                assert np.array_equal(a.view(np.uint8), b.view(np.uint8)), (o.shape, t_min, threads, name)


@pytest.mark.parametrize("simd", ["sse2", "avx2", "avx512"])
def test_interleaved_walks_give_the_same_bits_as_one_ray_at_a_time(spot_case, simd):
    # In a batch, incoherent rays are walked several at a time, step by step interleaved; a
    # batch of one ray goes through the plain single-ray walk. Same bits either way.
    if simd not in _available_simd():
        pytest.skip(f"this CPU has no {simd}")
    vertices, faces, o, d, _ = spot_case
    scene = Scene(vertices, faces, simd=simd)
    batch = scene.cast_rays(o[:301], d[:301])
    assert batch.hit.any() and not batch.hit.all()
    for i in range(301):
        one = scene.cast_rays(o[i : i + 1], d[i : i + 1])
        for name in FIELDS:
            a, b = getattr(batch, name)[i : i + 1], getattr(one, name)
            assert np.array_equal(a.view(np.uint8), b.view(np.uint8)), f"ray {i}: {name}"


def _available_simd():
    from sensorsim.geometry.scene import SIMD, _core

    return [name for name, i in SIMD.items() if _core().isa_available(i)]


@pytest.mark.parametrize("kernel", ["record", "moller-trumbore", "watertight"])
def test_every_instruction_set_gives_the_same_bits(spot_case, kernel):
    # One build carries the traversal compiled for each instruction set the CPU may have; the
    # contract is the same bits from each, packets and single rays, closest hit and any hit.
    from sensorsim.bench.rays import lidar_sweep

    vertices, faces, o, d, _ = spot_case
    lo, hi = vertices.min(0), vertices.max(0)
    sweep_o, sweep_d = lidar_sweep(0.5 * (lo + hi), channels=16, columns=2048)  # packets of 4 and 8
    names = _available_simd()
    assert "sse2" in names
    scenes = {name: Scene(vertices, faces, kernel=kernel, simd=name) for name in names}
    base = scenes["sse2"]
    assert base.stats["simd"] == "sse2"
    for name, scene in scenes.items():
        assert scene.stats["simd"] == name
        for rays_o, rays_d in ((o, d), (sweep_o, sweep_d)):
            assert_bit_identical(scene.cast_rays(rays_o, rays_d), base.cast_rays(rays_o, rays_d), f"{name}: ")
            np.testing.assert_array_equal(scene.test_occlusions(rays_o, rays_d), base.test_occlusions(rays_o, rays_d))


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_every_instruction_set_sets_rays_up_alike(spot_case, dtype):
    # The AVX2 and AVX-512 variants prepare four rays at a time in double lanes (the baseline
    # one at a time): directions of any length from 1e-200 to 1e200, intervals that clip both
    # ends, and rays the setup must refuse (NaN, infinity, zero direction) mixed into the
    # groups of four, which then go ray by ray; origins far from the scene's origin and a few mm
    # apart. Same bits as the baseline, and each refused ray misses.
    from sensorsim.bench.rays import lidar_sweep

    vertices, faces, *_ = spot_case
    vertices = vertices + np.array([1e5, -2e5, 50.0])  # far from the origin: the anchor matters
    lo, hi = vertices.min(0), vertices.max(0)
    o, d = lidar_sweep(0.5 * (lo + hi), channels=16, columns=2048)
    rng = np.random.default_rng(5)
    o = o.astype(np.float64) + rng.uniform(-0.002, 0.002, o.shape)  # a moving sensor: origins differ
    scale = 10.0 ** rng.uniform(-3.0, 3.0, len(d))
    extreme = dtype == np.float64
    if extreme:  # beyond float32's range
        scale[rng.choice(len(d), 500, replace=False)] = 10.0 ** rng.choice([-200.0, -40.0, 40.0, 200.0], 500)
    d = d.astype(np.float64) * scale[:, None]
    o = o.astype(np.float64)
    bad = rng.choice(len(d), 300, replace=False)
    d[bad[:100], rng.integers(0, 3, 100)] = np.nan
    o[bad[100:200], rng.integers(0, 3, 100)] = np.inf
    d[bad[200:]] = 0.0
    o, d = o.astype(dtype), d.astype(dtype)
    scenes = {name: Scene(vertices, faces, simd=name) for name in _available_simd()}
    diagonal_m = float(np.linalg.norm(hi - lo))
    for t_min, t_max in ((0.0, np.inf), (0.002 * diagonal_m, 2.0 * diagonal_m)):  # t in units of |d|
        base = scenes["sse2"].cast_rays(o, d, t_min, t_max)
        assert not base.hit[bad].any()
        assert base.hit.mean() > 0.1, "the case exercises hits"
        for name, scene in scenes.items():
            assert_bit_identical(scene.cast_rays(o, d, t_min, t_max), base, f"{name} [{t_min}, {t_max}]: ")


def test_auto_takes_the_best_instruction_set_and_unknown_ones_are_refused(spot_case):
    from sensorsim.errors import InvalidInputError

    vertices, faces, *_ = spot_case
    assert Scene(vertices, faces).stats["simd"] == _available_simd()[-1]
    with pytest.raises(InvalidInputError, match="simd.*'neon'"):
        Scene(vertices, faces, simd="neon")


def _tessellated_cube(cells: int):
    """Closed cube [-1, 1]^3, each face a cells x cells grid of two triangles a cell (shared vertices)."""
    import trimesh

    g = np.linspace(-1.0, 1.0, cells + 1)
    u, v = np.meshgrid(g, g, indexing="ij")
    idx = np.arange((cells + 1) ** 2).reshape(cells + 1, cells + 1)
    a, b, c, d = idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()
    flip = ((np.arange(cells)[:, None] + np.arange(cells)[None, :]) % 2).ravel().astype(bool)  # alternate diagonals
    tris = np.concatenate(
        [
            np.where(flip[:, None], np.stack([a, b, c], 1), np.stack([a, b, d], 1)),
            np.where(flip[:, None], np.stack([a, c, d], 1), np.stack([b, c, d], 1)),
        ]
    )
    vertices, faces = [], []
    for axis in range(3):
        for side in (-1.0, 1.0):
            p = np.zeros(((cells + 1) ** 2, 3))
            p[:, axis] = side
            p[:, (axis + 1) % 3] = u.ravel()
            p[:, (axis + 2) % 3] = v.ravel()
            faces.append(tris + sum(len(x) for x in vertices))
            vertices.append(p)
    mesh = trimesh.Trimesh(np.concatenate(vertices), np.concatenate(faces), process=False)
    mesh.merge_vertices()
    assert mesh.is_watertight
    return mesh


@pytest.mark.parametrize("simd", ["sse2", "avx2", "avx512"])
@pytest.mark.parametrize(
    "cells, shuffle", [(128, False), (256, False), (128, True)], ids=["packets-128", "packets-256", "single-rays"]
)
def test_no_leaks_through_vertices_and_edges_of_a_dense_grid(cells, shuffle, simd):
    # Rays from inside the cube aimed exactly at every grid vertex and every edge midpoint of
    # one face, in scan order (neighbours at most 0.45 degrees apart with 128 cells, 0.22 with
    # 256: traced as packets, of four or, in the AVX2 variant, of eight where eight neighbours
    # lie within 2.6 degrees) or shuffled (traced one by one). Every ray must hit.
    if simd not in _available_simd():
        pytest.skip(f"this CPU has no {simd}")
    mesh = _tessellated_cube(cells)
    scene = Scene(mesh.vertices, mesh.faces, simd=simd)
    g = np.linspace(-1.0, 1.0, 2 * cells + 1)  # vertices at even indices, edge midpoints at odd ones
    y, z = np.meshgrid(g, g, indexing="ij")
    targets = np.column_stack([np.ones(y.size), y.ravel(), z.ravel()])
    origin = np.array([-0.1, 0.05, 0.02])
    d = targets - origin
    if shuffle:
        d = d[np.random.default_rng(1).permutation(len(d))]
    hits = scene.cast_rays(np.broadcast_to(origin, d.shape), d)
    leaks = np.flatnonzero(~np.isfinite(hits.t_hit))
    assert leaks.size == 0, f"{leaks.size} of {len(d)} rays leaked, e.g. directions {d[leaks[:3]]}"


@pytest.mark.parametrize("first_index", [2**21 - 25, 2**21 - 24])  # packed up to index 2^21 - 1 / three ints
def test_faces_read_alike_packed_or_not_by_the_watertight_fallback(first_index):
    # A 4 x 4 grid of unit squares, two triangles each, hit straight down at every shared vertex
    # and at every edge midpoint: rays the record test leaves to the watertight fallback, which
    # reads the faces' vertex indices. The same mesh with its vertices at the front of the array
    # (indices that always pack) must give the same bits, and exactly one hit per ray.
    k = 5
    xs, ys = np.meshgrid(np.arange(k, dtype=np.float64), np.arange(k, dtype=np.float64), indexing="ij")
    grid = np.stack([xs.ravel(), ys.ravel(), np.zeros(k * k)], axis=1)
    quads = [
        (i * k + j, (i + 1) * k + j, (i + 1) * k + j + 1, i * k + j + 1) for i in range(k - 1) for j in range(k - 1)
    ]
    faces = np.array([t for a, b, c, d in quads for t in ((a, b, c), (a, c, d))], dtype=np.int64)
    far = np.zeros((first_index + k * k, 3))
    far[first_index:] = grid
    compact = Scene(grid, faces)
    spread = Scene(far, faces + first_index)
    assert spread.stats["triangles_kept"] == compact.stats["triangles_kept"] == len(faces)
    face_bytes = 8 if first_index + k * k <= 2**21 else 12
    assert spread.stats["bytes_fallback"] == 12 * len(far) + face_bytes * len(faces)
    assert compact.stats["bytes_fallback"] == 12 * len(grid) + 8 * len(faces)

    halves = np.arange(0.0, k - 1 + 0.25, 0.5)
    px, py = np.meshgrid(halves, halves, indexing="ij")
    origins = np.stack([px.ravel(), py.ravel(), np.full(px.size, 2.0)], axis=1)
    directions = np.tile([0.0, 0.0, -1.0], (origins.shape[0], 1))
    a = compact.cast_rays(origins, directions, threads=1)
    b = spread.cast_rays(origins, directions, threads=1)
    assert a.hit.all() and np.all(a.t_hit == 2.0)
    for name in ("t_hit", "primitive_ids", "primitive_uvs", "primitive_normals"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
