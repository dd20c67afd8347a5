"""The speed benchmark's anchor adapters: each must trace every ray once and give the answers
sensorsim gives, on the same rays in every order the benchmark uses.

An adapter defect makes every ratio of the README's table wrong: Mitsuba's results converted one
after the other made Dr.Jit trace every ray twice, and halved its figure. These tests run where
the ``[bench]`` extra is installed (``.ci/run`` installs it and sets SENSORSIM_REQUIRE_ANCHORS=1,
which turns a missing anchor into a failure); elsewhere they skip.

Agreement tolerance. Every engine here computes in float32: the anchors in world coordinates,
sensorsim relative to the scene's centre, with its distance recomputed in double. On a scene of
at most ~100 m a float32 coordinate is good to about 4e-6 m, so two engines' distances to the
same triangle differ by a few of those over the cosine of the incidence angle; they are held to
1e-5 relative at the 99th percentile and 1e-3 m at the worst ray outside grazing incidence.
Hit or miss, and which triangle, can differ only for rays within rounding of an edge (each
engine decides those its own way), a handful in 10^4.
"""

from __future__ import annotations

import importlib.util
import multiprocessing
import os

import numpy as np
import pytest

from sensorsim.bench import engines, rays
from sensorsim.bench.speed import EngineError, EngineProcess

pytestmark = [pytest.mark.bench, pytest.mark.anchors]

REQUIRED = os.environ.get("SENSORSIM_REQUIRE_ANCHORS") == "1"


def _anchor(name: str):
    engine, why = engines.load_engine(name)
    if engine is None:
        if REQUIRED:
            pytest.fail(f"{name} is required here (SENSORSIM_REQUIRE_ANCHORS=1) but {why}")
        pytest.skip(f"{name}: {why}")
    return engine


@pytest.fixture(scope="module")
def street():
    from sensorsim.scenes import SCENES

    return SCENES["street"](20_000, 0)


@pytest.fixture(scope="module")
def reference(street):
    """sensorsim's answers on the street for each ray set, row-major."""
    engine = _anchor("sensorsim")
    scene = engine.build(street.vertices, street.faces, 2)
    answers = {}
    for name, (o, d, _) in _ray_sets(street).items():
        answers[name] = engine.cast(scene, o, d, 2)
    return answers


def _ray_sets(street):
    sweep = rays.lidar_sweep(street.sensor_origin, 32, 512)
    frame = rays.camera_frame(street.sensor_origin, street.look_at, 320, 180)
    random = rays.random_rays(street.bounds, 20_000, seed=1)
    return {"sweep": (*sweep, (32, 512)), "frame": (*frame, (180, 320)), "random": (*random, None)}


def _grazing(street, o, d, primitive_ids) -> np.ndarray:
    """Rays that meet their triangle at less than 1 degree from its plane (distance ill-conditioned)."""
    faces = street.faces[np.clip(primitive_ids, 0, None)]
    v = street.vertices
    normal = np.cross(v[faces[:, 1]] - v[faces[:, 0]], v[faces[:, 2]] - v[faces[:, 0]])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    return np.abs(np.sum(normal * d, axis=1)) < np.sin(np.radians(1.0))


@pytest.mark.parametrize("name", engines.ANCHORS)
@pytest.mark.parametrize("order", ["row-major", "tiles"])
def test_every_anchor_agrees_with_sensorsim_on_hit_triangle_and_distance(name, order, street, reference):
    engine = _anchor(name)
    try:
        scene = engine.build(street.vertices, street.faces, 2)
        for ray_set, (o, d, grid) in _ray_sets(street).items():
            permutation = rays.tile_order(*grid) if order == "tiles" and grid is not None else np.arange(len(o))
            t, primitive = engine.cast(scene, o[permutation], d[permutation], 2)
            back = np.argsort(permutation)
            t, primitive = t[back], primitive[back]
            t_ref, primitive_ref = reference[ray_set]
            assert t.dtype == np.float32 and primitive.dtype == np.int32
            assert t.shape == primitive.shape == (len(o),)
            hit, hit_ref = np.isfinite(t), np.isfinite(t_ref)
            assert np.all(primitive[~hit] == -1), f"{name} reports a triangle on a miss"
            assert np.all(primitive[hit] >= 0)
            disagree = np.count_nonzero(hit != hit_ref)
            assert disagree <= max(2, len(o) // 5_000), (name, ray_set, order, disagree)
            both = hit & hit_ref
            other_triangle = np.count_nonzero(primitive[both] != primitive_ref[both])
            assert other_triangle <= max(2, len(o) // 5_000), (name, ray_set, order, other_triangle)
            same = both & (primitive == primitive_ref)
            relative = np.abs(t[same].astype(np.float64) - t_ref[same]) / t_ref[same]
            assert np.quantile(relative, 0.99) < 1e-5, (name, ray_set, order, np.quantile(relative, 0.99))
            steep = same & ~_grazing(street, o, d, primitive_ref)
            worst = np.max(np.abs(t[steep].astype(np.float64) - t_ref[steep]))
            assert worst < 1e-3, (name, ray_set, order, worst)
    finally:
        engine.close()


@pytest.mark.parametrize("name", ["mitsuba", "mitsuba-coherent"])
def test_the_mitsuba_adapter_traces_each_ray_once(name, street):
    """One Dr.Jit kernel per cast: converting t and prim_index one by one launched two (each a trace)."""
    engine = _anchor(name)
    import drjit as dr

    scene = engine.build(street.vertices, street.faces, 2)
    o, d, _ = _ray_sets(street)["frame"]
    engine.cast(scene, o, d, 2)  # compile first, so the counted call only runs
    dr.set_flag(dr.JitFlag.KernelHistory, True)
    try:
        dr.kernel_history_clear()
        engine.cast(scene, o, d, 2)
        kernels = [k for k in dr.kernel_history() if k["type"] == dr.KernelType.JIT]
    finally:
        dr.set_flag(dr.JitFlag.KernelHistory, False)
    assert len(kernels) == 1, [k.get("operation_count") for k in kernels]
    assert kernels[0]["size"] == len(o)  # the kernel traced the rays asked for, no more


def test_every_engine_describes_its_versions_settings_and_outputs():
    for name in ("sensorsim", *engines.ANCHORS):
        engine = _anchor(name)
        described = engine.describe()
        assert described["versions"], name
        assert all(isinstance(v, str) and v for v in described["versions"].values())
        assert described["settings"] and {"t_hit", "t", "tfar"} & set(described["outputs"]), name
        engine.close()


def test_a_worker_process_builds_casts_and_reports_a_bad_call(tmp_path, street):
    if importlib.util.find_spec("sensorsim._core") is None:
        pytest.skip("needs sensorsim._core")
    np.save(tmp_path / "v.npy", street.vertices)
    np.save(tmp_path / "f.npy", street.faces.astype(np.int32))
    o, d, _ = _ray_sets(street)["random"]
    np.save(tmp_path / "o.npy", o)
    np.save(tmp_path / "d.npy", d)
    worker = EngineProcess("sensorsim", multiprocessing.get_context("spawn"))
    try:
        assert worker.usable and worker.status == "ok"
        with pytest.raises(EngineError, match="cast before build"):
            worker.call("cast", 1, None, False)
        built = worker.call("build", str(tmp_path / "v.npy"), str(tmp_path / "f.npy"), 1, 2)
        assert len(built["times_s"]) == 2 and built["reported_bytes_per_triangle"] > 0
        worker.call("rays", str(tmp_path / "o.npy"), str(tmp_path / "d.npy"))
        answer = worker.call("cast", 1, None, True)
        assert answer["seconds"] > 0
        t, primitive = answer["result"]
        here = engines.load_engine("sensorsim")[0]
        t_here, primitive_here = here.cast(here.build(street.vertices, street.faces, 1), o, d, 1)
        assert np.array_equal(t, t_here) and np.array_equal(primitive, primitive_here)
        with pytest.raises(EngineError, match="unknown command"):
            worker.call("fly")
    finally:
        worker.close()
    with pytest.raises(EngineError, match="ended"):
        worker.call("drop")


def test_an_engine_that_cannot_load_is_reported_by_its_worker():
    worker = EngineProcess("no-such-engine", multiprocessing.get_context("spawn"))
    assert not worker.usable
    assert "no-such-engine" in worker.status or "KeyError" in worker.status


def test_tile_order_is_a_permutation_of_4x4_tiles():
    order = rays.tile_order(6, 9)
    assert sorted(order.tolist()) == list(range(54))
    first = order[:16].reshape(4, 4)
    assert np.array_equal(first, np.arange(4)[None, :] + 9 * np.arange(4)[:, None])
    # The cut tile at the end of the first band: rows 0-3 of columns 8.
    assert order[32:36].tolist() == [8, 17, 26, 35]
    # The second band of tiles starts at row 4.
    assert order[36] == 36
    with pytest.raises(ValueError):
        rays.tile_order(0, 4)
