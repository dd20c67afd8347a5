"""Measurements: hits turned into what a sensor reports, checked against geometry worked out here.

Expected values come from the scene's own geometry (a wall's plane, a triangle's plane, a beam's
elevation from its preset's table) or from the float64 reference engine, never from the code
under test. The Delft block is the raw file, in RD New coordinates (about 8.5e4, 4.5e5 m).
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from sensorsim import Scene
from sensorsim.errors import InvalidInputError
from sensorsim.geometry.reference import ReferenceScene
from sensorsim.sensors import Pose, Trajectory, load_sensor, make_beams
from sensorsim.sensors.firing import firing_order
from sensorsim.sensors.measure import cast_outputs, measure, measure_image
from sensorsim.sensors.scan import scan, scan_blocks

#: A street of the Delft block: a Road object's surface, open sky above, facades on both sides
#: (found once by casting down at random points and keeping road hits with buildings around).
DELFT_STREET_XY = (84927.82, 447597.52)
SENSOR_HEIGHT_M = 1.8


# ---------------------------------------------------------------- scenes and sensors


def wall_x(distance: float, half: float = 50.0, y_range=None) -> tuple[np.ndarray, np.ndarray]:
    """A square wall in the plane x = distance (two triangles), optionally only over y in y_range."""
    y0, y1 = y_range if y_range is not None else (-half, half)
    vertices = np.array(
        [[distance, y0, -half], [distance, y1, -half], [distance, y1, half], [distance, y0, half]], dtype=np.float64
    )
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def wall_y(offset: float, half: float = 200.0) -> tuple[np.ndarray, np.ndarray]:
    """A wall in the plane y = offset, x in [-half, half], z in [-50, 50]."""
    vertices = np.array(
        [[-half, offset, -50.0], [half, offset, -50.0], [half, offset, 50.0], [-half, offset, 50.0]], dtype=np.float64
    )
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def closed_box(extents=(40.0, 30.0, 20.0)) -> Scene:
    mesh = trimesh.creation.box(extents=extents)
    return Scene(mesh.vertices, mesh.faces)


def single_ring(**overrides) -> dict:
    """One horizontal channel, 720 columns at 10 Hz: a beam every half degree."""
    config = {
        "type": "spinning_lidar",
        "name": "ring",
        "channels": [{"elevation_deg": 0.0}],
        "columns_per_rotation": 720,
        "rotation_hz": 10.0,
        "range_min_m": 1.0,
        "range_max_m": 10.0,
    }
    config.update(overrides)
    return config


def small_camera(**overrides) -> dict:
    config = {
        "type": "depth_camera",
        "name": "cam",
        "width_px": 200,
        "height_px": 150,
        "hfov_deg": 60.0,
        "depth_min_m": 0.1,
        "depth_max_m": 10.0,
    }
    config.update(overrides)
    return config


@pytest.fixture(scope="module")
def delft_scenes(delft):
    vertices, faces = delft
    return Scene(vertices, faces), ReferenceScene(vertices, faces), vertices, faces


@pytest.fixture(scope="module")
def delft_pose(delft_scenes):
    """The sensor 1.8 m above the road at DELFT_STREET_XY; the ground found by casting down."""
    scene, reference, _, _ = delft_scenes
    origin = np.array([[*DELFT_STREET_XY, 50.0]])
    down = np.array([[0.0, 0.0, -1.0]])
    t_native = float(scene.cast_rays(origin, down).t_hit[0])
    t_reference = float(reference.cast_rays(origin, down).t_hit[0])
    assert np.isfinite(t_native) and abs(t_native - t_reference) < 1e-3
    ground = 50.0 - t_reference
    assert -1.0 < ground < 2.0, "the street should be near NAP 0"
    up = scene.cast_rays(origin - [0.0, 0.0, 49.0], -down).t_hit[0]
    assert not np.isfinite(up), "open sky above the street"
    return Pose([*DELFT_STREET_XY, ground + SENSOR_HEIGHT_M])


@pytest.fixture(scope="module")
def vlp16_delft(delft_scenes, delft_pose):
    scene = delft_scenes[0]
    return scan(scene, "velodyne_vlp16", delft_pose, ideal=True, fields=["range", "primitive_id"])


# ---------------------------------------------------------------- VLP-16 in the Delft street


def test_vlp16_elevations_match_the_ring_table(vlp16_delft):
    cloud = vlp16_delft.cloud
    table = np.sort([c.elevation_deg for c in load_sensor("velodyne_vlp16").channels])  # ring 0 = lowest
    x, y, z = (cloud[k].astype(np.float64) for k in ("x", "y", "z"))
    elevation = np.degrees(np.arctan2(z, np.hypot(x, y)))
    assert cloud.shape[0] > 20_000, "a street scan should return most of 28,800 beams"
    assert set(np.unique(cloud["ring"])) == set(range(16))
    error = np.abs(elevation - table[cloud["ring"]])
    assert error.max() < 0.02, f"worst elevation error {error.max():.4f} deg"


def test_vlp16_time_spans_one_rotation_and_grows_along_each_ring(vlp16_delft):
    cloud = vlp16_delft.cloud
    time = cloud["time"]
    assert time.dtype == np.float32
    rotation = 1.0 / 10.0
    assert time.min() >= 0.0 and time.max() < rotation
    assert time.max() - time.min() > rotation * (1.0 - 2.0 / 1800.0), "returns from the whole turn"
    for ring in range(16):
        assert np.all(np.diff(time[cloud["ring"] == ring]) > 0.0), f"time not increasing along ring {ring}"


def test_vlp16_points_lie_on_the_surface(vlp16_delft, delft_scenes, delft_pose):
    _, reference, vertices, faces = delft_scenes
    cloud = vlp16_delft.cloud
    local = np.column_stack([cloud[k].astype(np.float64) for k in ("x", "y", "z")])
    distance = np.linalg.norm(local, axis=1)
    assert np.allclose(distance, cloud["range"], atol=2e-5), "a still sensor: range = distance from it"

    # Re-cast along each point's direction with the float64 reference engine (a sample of 3000).
    pick = np.random.default_rng(5).choice(cloud.shape[0], size=3000, replace=False)
    directions = delft_pose.rotate_vectors(local[pick] / distance[pick, None])
    origins = np.broadcast_to(delft_pose.position, directions.shape)
    t_reference = reference.cast_rays(origins, directions).t_hit
    assert np.all(np.isfinite(t_reference))
    assert np.max(np.abs(t_reference - distance[pick])) < 0.002

    # Every point is on the plane of the triangle it reports (float64 vertices, all points).
    world = delft_pose.transform_points(local)
    a, b, c = (vertices[faces[cloud["primitive_id"], k]] for k in range(3))
    normal = np.cross(b - a, c - a)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    off_plane = np.abs(np.einsum("ij,ij->i", world - a, normal))
    assert off_plane.max() < 0.002, f"worst distance to the triangle's plane {off_plane.max() * 1e3:.2f} mm"


def test_world_frame_is_the_sensor_frame_moved_by_the_pose(delft_scenes, delft_pose):
    scene = delft_scenes[0]
    sensor = scan(scene, "velodyne_vlp16", delft_pose, ideal=True).cloud
    world = scan(scene, "velodyne_vlp16", delft_pose, ideal=True, frame="world").cloud
    assert world["x"].dtype == np.float64 and sensor["x"].dtype == np.float32
    local = np.column_stack([sensor[k].astype(np.float64) for k in ("x", "y", "z")])
    placed = np.column_stack([world[k] for k in ("x", "y", "z")])
    assert np.abs(delft_pose.transform_points(local) - placed).max() < 1e-4
    assert np.array_equal(sensor["ring"], world["ring"]) and np.array_equal(sensor["time"], world["time"])


# ---------------------------------------------------------------- depth cameras


def test_depth_camera_facing_a_wall_reports_z_depth():
    scene = Scene(*wall_x(3.0))
    image = scan(scene, "realsense_d435", Pose([0.0, 0.0, 0.0]), ideal=True).image
    assert image.shape == (720, 1280) and image.meta.kind == "depth"
    assert np.all(np.isfinite(image.values)), "the wall fills the view"
    assert np.abs(image.values - 3.0).max() < 1e-4, "z-depth, not the distance along the ray"
    fx, fy, cx, cy = load_sensor("realsense_d435").intrinsics
    assert (image.meta.intrinsics.fx, image.meta.intrinsics.cx) == pytest.approx((fx, cx))


def test_depth_camera_pixels_without_a_return_are_nan():
    config = small_camera()
    # The wall covers only the left half of the view (body +y; image u grows toward -y).
    half = scan(Scene(*wall_x(3.0, y_range=(0.0, 50.0))), config, Pose(), ideal=True).image.values
    cx = load_sensor(config).intrinsics[2]
    columns = np.arange(config["width_px"])
    assert np.all(np.isfinite(half[:, columns < cx - 1]))
    assert np.all(np.isnan(half[:, columns > cx + 1]))
    for distance in (0.05, 12.0):  # nearer than depth_min_m, farther than depth_max_m
        gated = scan(Scene(*wall_x(distance)), config, Pose(), ideal=True).image.values
        assert np.all(np.isnan(gated)), distance


def test_depth_camera_cloud_holds_its_valid_pixels():
    result = scan(Scene(*wall_x(3.0)), small_camera(), Pose(), ideal=True, products=("cloud", "image"))
    assert result.cloud.shape[0] == np.count_nonzero(np.isfinite(result.image.values)) == 200 * 150
    assert np.abs(result.cloud["x"] - 3.0).max() < 1e-4, "sensor x is the optical axis: x = z-depth"


def test_depth_axial_noise_grows_with_z_squared():
    c2 = 0.01
    config = small_camera(axial_noise_c2_per_m=c2)
    for distance in (2.0, 5.0):
        image = scan(Scene(*wall_x(distance)), config, Pose(), seed=11).image.values
        error = image[np.isfinite(image)].astype(np.float64) - distance
        assert error.size == 200 * 150
        assert abs(error.std() / (c2 * distance**2) - 1.0) < 0.05, distance
        assert abs(error.mean()) < 4 * c2 * distance**2 / np.sqrt(error.size)


# ---------------------------------------------------------------- random effects


def test_range_noise_has_the_configured_sigma():
    config = load_sensor("velodyne_vlp16")
    sigma = config.range_noise_sigma_m
    assert sigma > 0.0
    scene = closed_box()
    beams = make_beams(config, Pose([1.0, -2.0, 0.5]))
    hits = scene.cast_rays(beams.origins, beams.directions, 0.0, beams.range_max_m, outputs=cast_outputs())
    cloud, _ = measure(beams, hits, fields=["range"], rng=np.random.default_rng(3), organized=True)
    assert np.all(np.isfinite(cloud["range"])), "inside a closed box every beam returns"
    error = cloud["range"].astype(np.float64) - hits.t_hit.astype(np.float64)
    assert abs(error.std() / sigma - 1.0) < 0.05
    assert abs(error.mean()) < 4 * sigma / np.sqrt(error.size)
    ideal, _ = measure(beams, hits, fields=["range"], ideal=True, organized=True)
    assert np.array_equal(ideal["range"], hits.t_hit)


def test_a_fixed_seed_gives_identical_scans_and_another_seed_does_not():
    scene = closed_box()
    pose = Pose([0.5, 0.5, 0.0])
    first = scan(scene, "velodyne_vlp16", pose, seed=42, fields=["range"]).cloud
    second = scan(scene, "velodyne_vlp16", pose, seed=42, fields=["range"]).cloud
    other = scan(scene, "velodyne_vlp16", pose, seed=43, fields=["range"]).cloud
    assert first.tobytes() == second.tobytes()
    assert not np.array_equal(first["range"], other["range"])


def test_dropout_loses_the_configured_share_of_returns():
    config = single_ring(dropout_probability=0.3, columns_per_rotation=20_000, range_max_m=100.0)
    kept = scan(closed_box(), config, Pose(), seed=1).cloud.shape[0]
    share = kept / 20_000
    assert abs(share - 0.7) < 4 * np.sqrt(0.3 * 0.7 / 20_000)
    assert scan(closed_box(), config, Pose(), ideal=True).cloud.shape[0] == 20_000


def test_random_effects_need_a_generator_unless_ideal():
    config = load_sensor("velodyne_vlp16")
    beams = make_beams(config, Pose())
    hits = closed_box().cast_rays(beams.origins, beams.directions, outputs=cast_outputs())
    with pytest.raises(InvalidInputError) as error:
        measure(beams, hits)
    assert error.value.field == "rng"
    measure(beams, hits, ideal=True)


def test_blocks_put_together_equal_the_whole_scan_noise_included(delft_scenes, delft_pose):
    scene = delft_scenes[0]
    whole = scan(scene, "velodyne_vlp16", delft_pose, seed=9, fields=["range", "normal"]).cloud
    blocks = list(
        scan_blocks(scene, "velodyne_vlp16", delft_pose, seed=9, fields=["range", "normal"], columns_per_block=97)
    )
    assert len(blocks) == -(-1800 // 97)
    assert blocks[0].stop - blocks[0].start == 97 * 16
    assert np.concatenate([b.cloud for b in blocks]).tobytes() == whole.tobytes()


# ---------------------------------------------------------------- gating and intensity


@pytest.mark.parametrize(
    ("radius", "returns"),
    [(0.5, 0), (5.0, 720), (15.0, 0)],
    ids=["nearer-than-min", "inside", "beyond-max"],
)
def test_range_gating(radius, returns):
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=radius)
    outer = trimesh.creation.icosphere(subdivisions=3, radius=5.0)
    meshes = [(sphere.vertices, sphere.faces)]
    if radius < 1.0:
        meshes.append((outer.vertices, outer.faces))  # hidden behind the near sphere: never seen
    cloud = scan(Scene.from_meshes(meshes), single_ring(), Pose(), ideal=True, fields=["range"]).cloud
    assert cloud.shape[0] == returns
    if returns:
        assert np.all((cloud["range"] >= 1.0) & (cloud["range"] <= 10.0))


def test_ranges_are_quantised_to_the_range_resolution():
    config = single_ring(range_resolution_m=0.05)
    cloud = scan(Scene(*wall_x(3.0)), config, Pose(), seed=0, fields=["range"]).cloud
    steps = cloud["range"].astype(np.float64) / 0.05
    assert np.abs(steps - np.round(steps)).max() < 1e-4
    exact = scan(Scene(*wall_x(3.0)), config, Pose(), ideal=True, fields=["range"]).cloud
    assert np.abs(exact["range"] / 0.05 - np.round(exact["range"] / 0.05)).max() > 0.1


@pytest.mark.parametrize("distance", [4.0, 25.0])
def test_intensity_follows_reflectivity_cosine_and_range(distance):
    # Two walls in one plane x = distance: geometry 0 on the +y side, geometry 1 on the -y side.
    left = wall_x(distance, y_range=(0.0, 100.0))
    right = wall_x(distance, y_range=(-100.0, 0.0))
    scene = Scene.from_meshes([left, right])
    config = single_ring(range_max_m=100.0)
    reflectivity = {0: 0.2, 1: 0.9}
    cloud = scan(scene, config, Pose(), ideal=True, reflectivity=reflectivity, fields=["range", "geometry_id"]).cloud
    x, y = cloud["x"].astype(np.float64), cloud["y"].astype(np.float64)
    r = np.hypot(x, y)
    cosine = x / r  # the walls' normal is +-x
    rho = np.where(cloud["geometry_id"] == 0, 0.2, 0.9)
    assert np.all(cloud["geometry_id"][y > 1e-6] == 0) and np.all(cloud["geometry_id"][y < -1e-6] == 1)
    expected = np.clip(rho * cosine * (10.0 / np.maximum(r, 10.0)) ** 2, 0.0, 1.0)
    assert np.abs(cloud["intensity"] - expected).max() < 1e-5
    bright = scan(scene, config, Pose(), ideal=True, reflectivity=50.0).cloud
    assert bright["intensity"].max() == 1.0 and bright["intensity"].min() >= 0.0


def test_optional_fields_normals_and_incidence():
    scene = Scene(*wall_x(5.0))
    yaw = np.radians(20.0)
    pose = Pose([0.3, -0.2, 0.1], [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)])
    cloud = scan(
        scene,
        single_ring(),
        pose,
        ideal=True,
        fields=["normal", "incidence_deg", "primitive_id", "geometry_id", "return_number", "number_of_returns"],
    ).cloud
    assert cloud.dtype.names == (
        "x",
        "y",
        "z",
        "intensity",
        "ring",
        "time",
        "primitive_id",
        "geometry_id",
        "return_number",
        "number_of_returns",
        "normal_x",
        "normal_y",
        "normal_z",
        "incidence_deg",
    )
    normal = np.column_stack([cloud[k].astype(np.float64) for k in ("normal_x", "normal_y", "normal_z")])
    # The wall's normal faces the sensor (world -x), seen from a body turned 20 degrees left.
    expected = np.array([-np.cos(yaw), np.sin(yaw), 0.0])
    assert np.abs(normal - expected).max() < 1e-5
    points = np.column_stack([cloud[k].astype(np.float64) for k in ("x", "y", "z")])
    beam = points / np.linalg.norm(points, axis=1, keepdims=True)
    along = np.abs(np.einsum("ij,ij->i", beam, normal))
    across = np.linalg.norm(np.cross(beam, normal), axis=1)
    incidence = np.degrees(np.arctan2(across, along))  # well conditioned at 0 and 90 degrees alike
    assert np.abs(cloud["incidence_deg"] - incidence).max() < 1e-3
    assert set(np.unique(cloud["primitive_id"])) <= {0, 1} and np.all(cloud["geometry_id"] == 0)
    assert np.all(cloud["return_number"] == 1) and np.all(cloud["number_of_returns"] == 1)


def test_bad_requests_name_what_is_wrong():
    beams = make_beams(single_ring(), Pose())
    hits = Scene(*wall_x(3.0)).cast_rays(beams.origins, beams.directions, outputs=["t_hit"])
    with pytest.raises(InvalidInputError) as error:
        measure(beams, hits, ideal=True)
    assert error.value.field == "hits.primitive_normals"
    full = Scene(*wall_x(3.0)).cast_rays(beams.origins, beams.directions)
    for kwargs, field in [
        ({"fields": ["range", "colour"]}, "fields[1]"),
        ({"frame": "map"}, "frame"),
        ({"reflectivity": {2: -1.0}}, "reflectivity.2"),
        ({"index": np.array([0, 1, 720])}, "index"),
    ]:
        with pytest.raises(InvalidInputError) as error:
            measure(beams, full, ideal=True, **kwargs)
        assert error.value.field == field, kwargs
    with pytest.raises(InvalidInputError) as error:
        scan(Scene(*wall_x(3.0)), single_ring(), Pose(), ideal=True, reflectivity={"facade": 0.3})
    assert error.value.field == "reflectivity.facade"


# ---------------------------------------------------------------- motion and images


def test_moving_sensor_points_land_where_the_firing_time_pose_puts_them():
    speed = 10.0  # m/s along +x, past a wall 5 m to the left (y = 5)
    trajectory = Trajectory([0.0, 0.1], [Pose([0.0, 0.0, 0.0]), Pose([speed * 0.1, 0.0, 0.0])])
    scene = Scene(*wall_y(5.0))
    config = load_sensor("velodyne_vlp16")
    cloud = scan(scene, config, trajectory, ideal=True, frame="world").cloud
    assert cloud.shape[0] > 3000
    # Where each beam goes, from the spinning-head model: the head turns clockwise at 10 Hz from
    # azimuth 0; the channel's elevation comes from its ring; the sensor is at x = speed * t.
    t = cloud["time"].astype(np.float64)
    elevation = np.radians(np.sort([c.elevation_deg for c in config.channels])[cloud["ring"]])
    azimuth = np.radians(config.start_azimuth_deg - 360.0 * config.rotation_hz * t)
    direction = np.column_stack(
        [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)]
    )
    origin = np.column_stack([speed * t, np.zeros_like(t), np.zeros_like(t)])
    expected = origin + direction * ((5.0 - origin[:, 1]) / direction[:, 1])[:, None]
    world = np.column_stack([cloud[k] for k in ("x", "y", "z")])
    assert np.abs(world - expected).max() < 1e-3
    # The wall is seen during the second half of the turn, while the sensor moves ~0.5 m: ignoring
    # the motion (or taking every beam from one pose) would be off by up to that much.
    assert np.ptp(origin[:, 0]) > 0.45
    for ring in range(16):
        assert np.all(np.diff(cloud["time"][cloud["ring"] == ring]) > 0.0)


def test_a_moving_sensors_cloud_is_in_its_frame_at_scan_start():
    yaw = np.radians(30.0)
    turn = [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)]
    forward = np.array([np.cos(yaw), np.sin(yaw), 0.0])
    start = np.array([10.0, 2.0, 1.0])
    trajectory = Trajectory([0.0, 0.1], [Pose(start, turn), Pose(start + forward, turn)])
    scene = closed_box((80.0, 80.0, 30.0))
    world = scan(scene, "velodyne_vlp16", trajectory, ideal=True, frame="world", fields=["range"]).cloud
    sensor = scan(scene, "velodyne_vlp16", trajectory, ideal=True, fields=["range"]).cloud
    placed = Pose(start, turn).inverse_transform_points(np.column_stack([world[k] for k in ("x", "y", "z")]))
    local = np.column_stack([sensor[k].astype(np.float64) for k in ("x", "y", "z")])
    assert np.abs(placed - local).max() < 1e-4
    # Not the firing-time frames: there a point would sit at its range from the body origin.
    gap = np.abs(np.linalg.norm(local, axis=1) - sensor["range"])
    assert gap.max() > 0.5


def test_range_image_holds_the_cloud_ranges():
    scene = closed_box()
    result = scan(scene, "velodyne_vlp16", Pose(), seed=4, products=("cloud", "image"), fields=["range"])
    image, cloud = result.image, result.cloud
    assert image.meta.kind == "range" and image.shape == (16, 1800)
    assert "range" in image.channels
    finite = image.values[np.isfinite(image.values)]
    assert finite.size == cloud.shape[0]
    assert np.array_equal(np.sort(finite), np.sort(cloud["range"]))
    # Row 0 is the highest ring: its ranges are those of ring 15.
    top = image.values[0][np.isfinite(image.values[0])]
    assert np.array_equal(np.sort(top), np.sort(cloud["range"][cloud["ring"] == 15]))


def test_the_reference_engine_stands_in_for_the_native_one():
    vertices, faces = wall_x(4.0)
    config = single_ring(columns_per_rotation=360)
    native = scan(Scene(vertices, faces), config, Pose(), ideal=True, fields=["range"]).cloud
    reference = scan(ReferenceScene(vertices, faces), config, Pose(), ideal=True, fields=["range"]).cloud
    assert native.shape == reference.shape and native.shape[0] > 100
    assert np.abs(native["range"] - reference["range"]).max() < 1e-5


def test_firing_order_goes_column_by_column_ring_zero_first():
    beams = make_beams("velodyne_vlp16", Pose())
    order = firing_order(beams)
    assert np.array_equal(np.sort(order), np.arange(beams.ray_count))
    first_column = order[:16]
    assert np.array_equal(beams.ring[first_column], np.arange(16))
    assert np.all(beams.column[first_column] == 0) and np.all(beams.column[order[16:32]] == 1)


def test_image_and_cloud_report_the_same_returns_with_noise():
    result = scan(closed_box(), "velodyne_vlp16", Pose(), seed=8, products=("cloud", "image"), fields=["range"])
    image = measure_image(
        result.beams, closed_box().cast_rays(result.beams.origins, result.beams.directions), ideal=True
    )
    assert np.all(np.isfinite(image.values))
    noisy = result.image.values[np.isfinite(result.image.values)]
    assert np.array_equal(np.sort(noisy), np.sort(result.cloud["range"]))
    assert not np.array_equal(np.sort(noisy), np.sort(image.values.ravel()))


# ---------------------------------------------------------------- measuring in two steps, firing blocks


def _noisy_vlp16(dropout: float):
    data = load_sensor("velodyne_vlp16").model_dump()
    data["dropout_probability"] = dropout
    return load_sensor(data)


def test_measure_from_returns_made_first_equals_measure_in_one_step(delft_scenes, delft_pose):
    from sensorsim.sensors.measure import measure_records, measure_returns

    scene = delft_scenes[0]
    config = _noisy_vlp16(0.2)
    beams = make_beams(config, delft_pose)
    hits = scene.cast_rays(beams.origins, beams.directions, 0.0, beams.range_max_m)
    index = firing_order(beams)
    direct, _ = measure(beams, hits, rng=np.random.default_rng(4), index=index, fields=["range", "normal"])
    returns = measure_returns(beams, hits, rng=np.random.default_rng(4), index=index)
    assert returns.count == direct.shape[0] and 0 < returns.count < beams.ray_count
    later = measure_records(beams, hits, returns, fields=["range", "normal"])  # draws nothing: no generator
    assert later.tobytes() == direct.tobytes()
    first_block = firing_order(beams)[:160]
    with pytest.raises(InvalidInputError) as error:
        measure_records(beams, scene.cast_rays(beams.origins[first_block], beams.directions[first_block]), returns)
    assert error.value.field == "returns"  # made for every ray, given the hits of a block


def test_measure_with_the_rays_as_cast_equals_measure_gathering_them(delft_scenes, delft_pose):
    from sensorsim.sensors.firing import cast_runs, firing_blocks
    from sensorsim.sensors.measure import measure_records, measure_returns

    scene = delft_scenes[0]
    beams = make_beams("velodyne_vlp16", delft_pose)
    for block in firing_blocks(beams, 97 * 16):
        hits = cast_runs(scene, block.origins, block.directions, block.run, beams.range_max_m, None, 1)
        returns = measure_returns(beams, hits, ideal=True, index=block.index)
        given = measure_records(
            beams, hits, returns, fields=["range", "normal"], rays=(block.origins, block.directions)
        )
        gathered, _ = measure(beams, hits, ideal=True, index=block.index, fields=["range", "normal"])
        assert given.tobytes() == gathered.tobytes()
    with pytest.raises(InvalidInputError) as error:
        measure_records(beams, hits, returns, rays=(block.origins[1:], block.directions))
    assert error.value.field == "rays"


@pytest.mark.parametrize("sensor", ["velodyne_vlp16", "ouster_os1_128", "realsense_d435"])
def test_firing_blocks_hold_the_firing_order_and_its_rays(sensor):
    from sensorsim.sensors.firing import firing_blocks

    yaw = Pose([3.0, -2.0, 1.5], [0.0, 0.0, np.sin(0.3), np.cos(0.3)])
    beams = make_beams(sensor, yaw)
    rows, columns = beams.shape
    per_block = 7 * rows if beams.config.type == "spinning_lidar" else 5 * columns + 3
    blocks = list(firing_blocks(beams, per_block))
    assert np.array_equal(np.concatenate([b.index for b in blocks]), firing_order(beams))
    assert [b.start for b in blocks] == list(range(0, beams.ray_count, per_block))
    for block in blocks:
        assert block.stop - block.start == block.index.shape[0] <= per_block
        assert block.origins.flags.c_contiguous and block.directions.flags.c_contiguous
        assert np.array_equal(block.origins, beams.origins[block.index])
        assert np.array_equal(block.directions, beams.directions[block.index])
    if beams.config.type == "spinning_lidar":
        with pytest.raises(ValueError):
            next(firing_blocks(beams, rows + 1))


def test_body_frame_rays_are_made_once_per_config_object_and_kept_within_their_budget(monkeypatch):
    from sensorsim.sensors import sensor_models

    config = load_sensor("velodyne_vlp16")
    first = sensor_models.sensor_frame_rays(config)
    assert sensor_models.sensor_frame_rays(config) is first
    assert not first.directions.flags.writeable and not first.time_s.flags.writeable
    twin = load_sensor(config.model_dump())  # equal, but another object: made anew, the same numbers
    again = sensor_models.sensor_frame_rays(twin)
    assert again is not first and np.array_equal(again.directions, first.directions)

    one = sum(a.nbytes for a in first if isinstance(a, np.ndarray))
    monkeypatch.setattr(sensor_models, "BODY_RAYS_CACHE_BYTES", int(2.5 * one))
    sensor_models.clear_body_rays_cache()
    configs = [load_sensor(config.model_dump()) for _ in range(5)]  # held, so no id is reused
    made = [sensor_models.sensor_frame_rays(each) for each in configs]
    # a budget of two and a half: the two newest are kept (the same objects come back), the older
    # three are made anew (asked newest first, so that a re-made one evicts nothing still to be asked)
    again = [sensor_models.sensor_frame_rays(each) is first for each, first in zip(configs[::-1], made[::-1])]
    assert again == [True, True, False, False, False]
    sensor_models.clear_body_rays_cache()


def test_a_still_sensor_measures_what_a_trajectory_standing_at_its_pose_does(delft_scenes, delft_pose):
    # the still path computes t * d_sensor; a trajectory goes through world points (8.5e4, 4.5e5 m)
    # and back: the same points to float32 rounding, and the same everything else
    scene = delft_scenes[0]
    turned = Pose(delft_pose.position, [0.0, 0.0, np.sin(0.4), np.cos(0.4)])
    standing = Trajectory([0.0, 0.2], [turned, turned])
    still = scan(scene, "velodyne_vlp16", turned, ideal=True, fields=["range", "normal"])
    moving = scan(scene, "velodyne_vlp16", standing, ideal=True, fields=["range", "normal"])
    assert still.beams.still and not moving.beams.still
    a, b = still.cloud, moving.cloud
    assert a.shape == b.shape and a.shape[0] > 10_000
    for name in a.dtype.names:
        if name not in ("x", "y", "z"):
            assert np.array_equal(a[name], b[name]), name
    xyz = lambda c: np.stack([c["x"], c["y"], c["z"]], axis=1).astype(np.float64)  # noqa: E731
    ulp = np.spacing(np.abs(xyz(a)).astype(np.float32)).astype(np.float64)
    assert np.all(np.abs(xyz(a) - xyz(b)) <= 2 * ulp + 1e-9)


def test_the_pipeline_cast_first_and_measured_later_gives_the_scan_s_cloud(delft_scenes, delft_pose):
    from sensorsim.sensors.scan import ScanPipeline

    scene = delft_scenes[0]
    config = _noisy_vlp16(0.2)
    whole = scan(scene, config, delft_pose, seed=5, fields=["range"]).cloud
    pipeline = ScanPipeline(scene, config, delft_pose, seed=5, fields=["range"])
    assert pipeline.block_rays(5000) == 312 * 16  # whole columns of the head
    casts = list(pipeline.cast_blocks(pipeline.block_rays(5000)))  # every random number drawn here
    assert [c.start for c in casts] == list(range(0, config.ray_count, 312 * 16))
    assert sum(cast.count for cast in casts) == whole.shape[0]
    assert np.concatenate([pipeline.records(cast) for cast in casts]).tobytes() == whole.tobytes()

    casts_made = []

    class Counting:
        def cast_rays(self, *args, **kwargs):
            casts_made.append(1)
            return scene.cast_rays(*args, **kwargs)

    asked = []

    def proceed() -> bool:
        asked.append(1)
        return len(asked) < 3  # the client leaves after two blocks

    stopped = ScanPipeline(Counting(), config, delft_pose, seed=5, fields=["range"])
    blocks = list(stopped.record_blocks(16 * 100, proceed=proceed))
    assert len(blocks) == 2 and len(casts_made) == 2 and len(asked) == 3
    assert (
        np.concatenate([b.cloud for b in blocks]).tobytes() == whole[: sum(b.cloud.shape[0] for b in blocks)].tobytes()
    )
