"""The native measurement kernel against the NumPy reference: the same bits on varied inputs.

Every case measures the same hits twice, ``engine="numpy"`` (the reference, sensorsim.sensors.measure)
and ``engine="native"``, with generators in the same state, and compares bytes: the returns (valid,
range and depth, misses included), the clouds (both frames, organized or not, every optional field,
reflectivity by geometry), the images and their channels, and the state each generator is left in.
The scene is the procedural street (sky, so misses; walls near and far, so gating) split into two
geometries; sensors cover every kind, noise, quantisation, dropout and ideal measurements.
"""

from __future__ import annotations

import numpy as np
import pytest

from sensorsim import Scene
from sensorsim.errors import InvalidInputError
from sensorsim.geometry.reference import ReferenceScene
from sensorsim.scenes import street
from sensorsim.sensors import Pose, Trajectory, load_sensor, make_beams
from sensorsim.sensors.firing import firing_blocks, firing_order
from sensorsim.sensors.measure import measure, measure_image, measure_records, measure_returns

CLOUD_FIELDS = ["range", "primitive_id", "geometry_id", "return_number", "number_of_returns", "normal", "incidence_deg"]
IMAGE_FIELDS = ["intensity", "range", "primitive_id", "geometry_id", "normal", "incidence_deg"]


def _config(base: str, **changes):
    data = load_sensor(base).model_dump()
    data.update(changes)
    data["name"] = f"{base}_varied"
    return load_sensor(data)


SENSORS = {
    "os1_128": lambda: load_sensor("ouster_os1_128"),
    # a resolution so fine beside the noise that the bounded cosine leaves a few ranges in a
    # hundred to libm's cos: both paths, side by side
    "os1_64_fine_resolution": lambda: _config("ouster_os1_64", range_noise_sigma_m=5.0, range_resolution_m=1e-9),
    # dropout, a near gate that the street's ground and cars cross, no quantisation
    "vlp16_gated": lambda: _config(
        "velodyne_vlp16", dropout_probability=0.25, range_min_m=6.0, range_max_m=40.0, range_resolution_m=0.0
    ),
    "livox": lambda: load_sensor("livox_mid40"),
    "d435": lambda: load_sensor("realsense_d435"),
    # every noise term of a camera, dropout and a depth gate inside the cast's reach
    "camera_all_effects": lambda: _config(
        "azure_kinect_nfov",
        axial_noise_c1=0.01,
        axial_noise_c2_per_m=0.004,
        dropout_probability=0.1,
        depth_min_m=2.0,
        depth_max_m=9.0,
    ),
}


@pytest.fixture(scope="module")
def street_scene():
    mesh = street(triangles_target=20_000, seed=0)
    half = mesh.faces.shape[0] // 2
    scene = Scene.from_meshes([(mesh.vertices, mesh.faces[:half]), (mesh.vertices, mesh.faces[half:])])
    return mesh, scene


def _motion(kind: str, origin):
    if kind == "still":  # turned left and tilted up 20 degrees: the pattern sensors see sky and facades
        return Pose(origin, [-0.04, -0.17, 0.25, 0.95])
    yaw = np.radians(25.0)
    end = Pose(np.asarray(origin) + [3.0, -0.4, 0.1], [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)])
    return Trajectory([0.0, 0.2], [Pose(origin), end])


def _generators(seed: int):
    """Two generators in one state, with a half 64-bit draw buffered (which must survive)."""
    pair = [np.random.default_rng(seed) for _ in range(2)]
    for rng in pair:
        rng.integers(0, 2**32, dtype=np.uint32)
    return pair


def _same_state(a: np.random.Generator, b: np.random.Generator) -> bool:
    return a.bit_generator.state == b.bit_generator.state and a.random() == b.random()


def _cloud(beams, hits, *, index, rng, rays=None, engine="auto", threads=None, **options):
    """``measure``'s cloud; with ``rays`` (as cast), its two halves: the returns, then the records
    given those rays."""
    if rays is None:
        return measure(beams, hits, index=index, rng=rng, engine=engine, threads=threads, **options)[0]
    returns = measure_returns(beams, hits, index=index, rng=rng, engine=engine, threads=threads)
    return measure_records(beams, hits, returns, rays=rays, engine=engine, threads=threads, **options)


def _cast(scene, beams, index):
    origins = np.ascontiguousarray(beams.origins[index])
    directions = np.ascontiguousarray(beams.directions[index])
    return scene.cast_rays(origins, directions, 0.0, beams.range_max_m), origins, directions


@pytest.mark.parametrize("motion", ["still", "moving"])
@pytest.mark.parametrize("sensor", sorted(SENSORS))
def test_native_returns_clouds_and_images_equal_the_reference(street_scene, sensor, motion):
    mesh, scene = street_scene
    config = SENSORS[sensor]()
    beams = make_beams(config, _motion(motion, mesh.sensor_origin))
    index = firing_order(beams)
    hits, origins, directions = _cast(scene, beams, index)
    assert 0 < np.count_nonzero(np.isfinite(hits.t_hit)) < index.shape[0], "the case needs hits and misses"

    for ideal in (False, True):
        a, b = _generators(3)
        reference = measure_returns(beams, hits, index=index, rng=a, ideal=ideal, engine="numpy")
        native = measure_returns(beams, hits, index=index, rng=b, ideal=ideal, engine="native", threads=2)
        assert native.valid.tobytes() == reference.valid.tobytes()
        assert native.range_m.tobytes() == reference.range_m.tobytes(), "misses included"
        assert (native.depth_m is None) == (reference.depth_m is None)
        if native.depth_m is not None:
            assert native.depth_m.tobytes() == reference.depth_m.tobytes()
        assert _same_state(a, b)
        if not ideal:
            assert 0 < reference.count < index.shape[0], "gating or dropout should drop some returns"

    reflectivities = [None, {0: 0.2, 1: 0.9, "default": 0.4}, [0.3, 3.0]]
    for frame, organized, reflectivity, given, threads in [
        ("sensor", False, None, True, 1),
        ("sensor", True, reflectivities[1], False, 2),
        ("world", False, reflectivities[2], True, 2),
        ("world", True, reflectivities[1], True, 1),
    ]:
        a, b = _generators(5)
        rays = (origins, directions) if given else None
        common = dict(
            index=index, frame=frame, organized=organized, reflectivity=reflectivity, fields=CLOUD_FIELDS, rays=rays
        )
        ref_cloud = _cloud(beams, hits, rng=a, engine="numpy", **common)
        nat_cloud = _cloud(beams, hits, rng=b, engine="native", threads=threads, **common)
        assert nat_cloud.dtype == ref_cloud.dtype
        assert nat_cloud.tobytes() == ref_cloud.tobytes(), (frame, organized, reflectivity, given)
        assert _same_state(a, b)

    row_major = np.arange(beams.ray_count)
    row_hits = scene.cast_rays(beams.origins, beams.directions, 0.0, beams.range_max_m)
    shuffled = np.random.default_rng(1).permutation(beams.ray_count)[: beams.ray_count // 2]
    repeated = np.concatenate([shuffled[:50], shuffled[:50]])  # a ray given twice: the later one stays
    for image_index, image_hits, fields in [
        (None, row_hits, IMAGE_FIELDS),
        (None, row_hits, None),
        (index, hits, IMAGE_FIELDS),
        (index, hits, None),
        (shuffled, _cast(scene, beams, shuffled)[0], IMAGE_FIELDS),
        (repeated, _cast(scene, beams, repeated)[0], None),
    ]:
        a, b = _generators(7)
        ref = measure_image(
            beams, image_hits, rng=a, index=image_index, fields=fields, reflectivity={1: 0.6}, engine="numpy"
        )
        nat = measure_image(
            beams,
            image_hits,
            rng=b,
            index=image_index,
            fields=fields,
            reflectivity={1: 0.6},
            engine="native",
            threads=2,
        )
        assert nat.values.tobytes() == ref.values.tobytes()
        assert sorted(nat.channels) == sorted(ref.channels)
        for name in ref.channels:
            assert nat.channels[name].dtype == ref.channels[name].dtype, name
            assert nat.channels[name].tobytes() == ref.channels[name].tobytes(), name
        assert _same_state(a, b)
    assert row_major.shape[0] == beams.ray_count


def test_any_bit_generator_and_any_thread_count_give_the_reference(street_scene):
    mesh, scene = street_scene
    beams = make_beams("velodyne_vlp16", _motion("still", mesh.sensor_origin))
    index = firing_order(beams)
    hits, _, _ = _cast(scene, beams, index)
    ref, _ = measure(
        beams, hits, index=index, rng=np.random.Generator(np.random.Philox(4)), engine="numpy", fields=["range"]
    )
    for threads in (1, 2, 3, 7):
        rng = np.random.Generator(np.random.Philox(4))  # not PCG64: its draws come from NumPy
        nat, _ = measure(beams, hits, index=index, rng=rng, engine="native", threads=threads, fields=["range"])
        assert nat.tobytes() == ref.tobytes()
        pcg_ref, _ = measure(beams, hits, index=index, rng=np.random.default_rng(4), engine="numpy")
        pcg_nat, _ = measure(beams, hits, index=index, rng=np.random.default_rng(4), engine="native", threads=threads)
        assert pcg_nat.tobytes() == pcg_ref.tobytes()


def test_blocks_measured_natively_equal_the_whole_reference(street_scene):
    mesh, scene = street_scene
    config = SENSORS["vlp16_gated"]()
    beams = make_beams(config, _motion("moving", mesh.sensor_origin))
    whole_hits, _, _ = _cast(scene, beams, firing_order(beams))
    reference, _ = measure(
        beams,
        whole_hits,
        index=firing_order(beams),
        rng=np.random.default_rng(2),
        engine="numpy",
        fields=["range", "normal"],
    )
    rng = np.random.default_rng(2)
    parts = []
    for block in firing_blocks(beams, 77 * beams.shape[0]):
        hits = scene.cast_rays(block.origins, block.directions, 0.0, beams.range_max_m)
        cloud = _cloud(
            beams,
            hits,
            index=block.index,
            rng=rng,
            engine="native",
            fields=["range", "normal"],
            rays=(block.origins, block.directions),
        )
        parts.append(cloud)
    assert np.concatenate(parts).tobytes() == reference.tobytes()


@pytest.mark.parametrize("motion", ["still", "moving"])
def test_a_firing_order_block_read_in_order_equals_one_gathered(street_scene, motion):
    # firing_blocks hands out slices of the kept firing order: the kernel then reads the fired
    # body-frame copies in order; a copy of the same index makes it gather from the BeamSet
    from sensorsim.sensors.fired_rays import fired_slice

    mesh, scene = street_scene
    beams = make_beams("velodyne_vlp16", _motion(motion, mesh.sensor_origin))
    for block in firing_blocks(beams, 300 * beams.shape[0]):
        assert fired_slice(beams, block.index) is not None and fired_slice(beams, block.index.copy()) is None
        assert np.array_equal(block.directions, beams.directions[block.index])
        hits = scene.cast_rays(block.origins, block.directions, 0.0, beams.range_max_m)
        for frame in ("sensor", "world"):
            common = dict(frame=frame, fields=["range", "normal"], rays=(block.origins, block.directions))
            in_order = _cloud(beams, hits, index=block.index, rng=np.random.default_rng(1), **common)
            gathered = _cloud(beams, hits, index=block.index.copy(), rng=np.random.default_rng(1), **common)
            reference = _cloud(beams, hits, index=block.index, rng=np.random.default_rng(1), engine="numpy", **common)
            assert in_order.tobytes() == gathered.tobytes() == reference.tobytes()


def test_engine_choice():
    vertices = np.array([[5.0, -50, -50], [5.0, 50, -50], [5.0, 50, 50], [5.0, -50, 50]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    beams = make_beams("velodyne_vlp16", Pose())
    float64_hits = ReferenceScene(vertices, faces).cast_rays(beams.origins, beams.directions, 0.0, beams.range_max_m)
    auto, _ = measure(beams, float64_hits, ideal=True, fields=["range"])  # the float64 engine's hits go to NumPy
    numpy_cloud, _ = measure(beams, float64_hits, ideal=True, fields=["range"], engine="numpy")
    assert auto.tobytes() == numpy_cloud.tobytes()
    with pytest.raises(InvalidInputError) as error:
        measure(beams, float64_hits, ideal=True, engine="native")
    assert error.value.field == "engine"
    with pytest.raises(InvalidInputError) as error:
        measure(beams, float64_hits, ideal=True, engine="fast")
    assert error.value.field == "engine"
    with pytest.raises(InvalidInputError) as error:
        measure(beams, float64_hits, ideal=True, threads=0)
    assert error.value.field == "threads"


def test_the_bounded_cosine_keeps_its_bound_against_libm():
    # the quantised LiDAR range decides its rounding with this cosine, allowing this error
    from sensorsim.geometry.scene import _core

    core = _core()
    quarter = np.pi / 2 * np.arange(5)
    angles = np.concatenate(
        [
            np.random.default_rng(0).random(2_000_000) * (2 * np.pi),
            np.linspace(0.0, 2 * np.pi, 100_001),
            quarter,
            np.nextafter(quarter, 0.0),
            np.nextafter(quarter, 7.0),
        ]
    )
    angles = angles[(angles >= 0.0) & (angles <= 2 * np.pi)]
    out = np.empty_like(angles)
    core.bounded_cosine(angles, out)
    error = np.abs(out - np.cos(angles))  # NumPy's float64 cos is libm's
    assert error.max() <= core.bounded_cosine_error / 1000, "the bound should hold with a wide margin"
    nan = np.empty(1)
    core.bounded_cosine(np.array([np.nan]), nan)
    assert np.isnan(nan[0])
