"""BeamSets: ray directions, rings, firing times, layout and motion distortion.

Expected values are geometry and datasheet numbers written out here (the VLP-16's -15..+15 deg
table, one 10 Hz turn, REP 103 axes), not values read back from the code.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.reference import ReferenceScene
from sensorsim.sensors import BeamSet, Pose, Trajectory, list_presets, load_sensor, make_beams, validate_sensor
from sensorsim.sensors.return_models import DepthReturns, RangeReturns
from sensorsim.sensors.sensor_models import is_sensor_config, sensor_model

STREET = Pose([0.0, 0.0, 1.8])


def _single_channel(spin: str = "clockwise", columns: int = 360, **extra) -> dict:
    return {
        "type": "spinning_lidar",
        "channels": [{"elevation_deg": 0.0}],
        "columns_per_rotation": columns,
        "rotation_hz": 10.0,
        "spin_direction": spin,
        "range_min_m": 0.1,
        "range_max_m": 100.0,
        **extra,
    }


def _camera(**extra) -> dict:
    return {"type": "depth_camera", "width_px": 65, "height_px": 49, "depth_min_m": 0.1, "depth_max_m": 20.0, **extra}


def _by_row(beams: BeamSet, values: np.ndarray) -> np.ndarray:
    return values.reshape(beams.shape + values.shape[1:])


# ---------------------------------------------------------------- spinning LiDAR


def test_vlp16_elevations_match_the_datasheet_table():
    beams = make_beams("velodyne_vlp16", STREET)
    assert beams.shape == (16, 1800) and beams.ray_count == 16 * 1800
    table = -15.0 + 2.0 * np.arange(16)  # ring r (0 = lowest) sits at -15 + 2 r degrees
    elevation = np.degrees(np.arcsin(beams.directions_sensor[:, 2]))
    np.testing.assert_allclose(elevation, table[beams.ring], atol=1e-9)
    # row 0 is the top beam (range-image order)
    np.testing.assert_allclose(_by_row(beams, elevation)[:, 0], table[::-1], atol=1e-9)
    assert beams.ring.dtype == np.uint16 and beams.column.dtype == np.int32


def test_vlp16_time_spans_one_rotation_at_10_hz_and_grows_along_each_ring():
    beams = make_beams("velodyne_vlp16", STREET)
    rotation_s = 0.1
    column_s = rotation_s / 1800
    assert beams.time_s.min() == 0.0
    assert rotation_s - column_s < beams.time_s.max() < rotation_s
    per_ring = _by_row(beams, beams.time_s)
    assert np.all(np.diff(per_ring, axis=1) > 0.0)
    # each laser fires 2.304 us after the previous one (VLP-16 user manual): laser 15 (+15 deg, row 0) last
    np.testing.assert_allclose(
        per_ring[:, 0], 2.304e-6 * np.array([15, 13, 11, 9, 7, 5, 3, 1, 14, 12, 10, 8, 6, 4, 2, 0])
    )


def test_identity_pose_spins_about_plus_z():
    beams = make_beams("velodyne_vlp16", Pose())
    elevation = np.radians(-15.0 + 2.0 * beams.ring)
    # every ray of a ring lies on the cone of its elevation around +z ...
    np.testing.assert_allclose(beams.directions[:, 2], np.sin(elevation), atol=1e-12)
    # ... and each ring goes once round it
    azimuth = np.unwrap(
        np.arctan2(_by_row(beams, beams.directions)[..., 1], _by_row(beams, beams.directions)[..., 0]), axis=1
    )
    turned = np.abs(azimuth[:, -1] - azimuth[:, 0])
    np.testing.assert_allclose(turned, 2 * np.pi * (1 - 1 / 1800), atol=1e-3)


@pytest.mark.parametrize("spin, quarter", [("clockwise", [0.0, -1.0, 0.0]), ("counterclockwise", [0.0, 1.0, 0.0])])
def test_azimuth_zero_is_forward_and_the_head_turns_as_configured(spin, quarter):
    beams = make_beams(_single_channel(spin), Pose())
    np.testing.assert_allclose(beams.directions[0], [1.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(beams.directions[90], quarter, atol=1e-12)  # a quarter turn (25 ms) later
    assert beams.time_s[90] == pytest.approx(0.025)


def test_late_firing_channels_point_further_round():
    # A channel firing 50 us into a column of a 10 Hz head has turned 360 * 10 * 50e-6 = 0.18 deg further.
    config = _single_channel(columns=100, channels=[{"elevation_deg": 0.0, "firing_offset_us": 50.0}])
    beams = make_beams(config, Pose())
    np.testing.assert_allclose(
        np.degrees(np.arctan2(beams.directions[0, 1], beams.directions[0, 0])), -0.18, atol=1e-12
    )


def test_azimuth_offsets_are_counter_clockwise_and_start_azimuth_turns_the_scan():
    config = _single_channel(channels=[{"elevation_deg": 10.0, "azimuth_offset_deg": 30.0}], start_azimuth_deg=60.0)
    beams = make_beams(config, Pose())
    expected = np.radians(90.0)  # 60 + 30: pointing left (+y)
    e = np.radians(10.0)
    np.testing.assert_allclose(
        beams.directions[0], [np.cos(e) * np.cos(expected), np.cos(e) * np.sin(expected), np.sin(e)], atol=1e-15
    )


def test_a_rolled_sensor_spins_about_its_own_z_axis():
    roll = Pose([5.0, 6.0, 7.0], [math.sin(math.pi / 4), 0.0, 0.0, math.cos(math.pi / 4)])  # body z -> world -y
    beams = make_beams("velodyne_vlp16", roll)
    elevation = np.radians(-15.0 + 2.0 * beams.ring)
    np.testing.assert_allclose(-beams.directions[:, 1], np.sin(elevation), atol=1e-12)
    np.testing.assert_allclose(beams.origins, np.broadcast_to([5.0, 6.0, 7.0], beams.origins.shape))
    np.testing.assert_allclose(np.linalg.norm(beams.directions, axis=1), 1.0, atol=1e-14)


def test_layout_is_row_major_with_ring_and_column_per_row():
    beams = make_beams("ouster_os1_64", STREET)
    rows, cols = beams.shape
    ring = _by_row(beams, beams.ring)
    column = _by_row(beams, beams.column)
    assert np.all(ring == (rows - 1 - np.arange(rows))[:, None])
    assert np.all(column == np.arange(cols)[None, :])
    np.testing.assert_array_equal(beams.row, np.repeat(np.arange(rows), cols))


def test_beamset_arrays_are_read_only_and_carry_the_range_gate():
    beams = make_beams("hesai_pandar64", STREET)
    for array in (beams.origins, beams.directions, beams.directions_sensor, beams.ring, beams.column, beams.time_s):
        with pytest.raises(ValueError):
            array[0] = 0
    assert (beams.range_min_m, beams.range_max_m) == (0.3, 200.0)
    assert beams.axial_factor is None


# ---------------------------------------------------------------- motion


def test_origins_follow_a_trajectory_at_10_m_per_s():
    speed = 10.0
    trajectory = Trajectory([0.0, 1.0], [Pose([0.0, 0.0, 1.8]), Pose([speed, 0.0, 1.8])])
    start = 0.3
    beams = make_beams("velodyne_vlp16", trajectory, start_time_s=start)
    expected = np.zeros_like(beams.origins)
    expected[:, 0] = speed * (start + beams.time_s)
    expected[:, 2] = 1.8
    np.testing.assert_allclose(beams.origins, expected, atol=1e-12)
    # the origins move about 1 m over the scan, the beam pattern in the body frame does not change
    assert np.ptp(beams.origins[:, 0]) == pytest.approx(1.0, abs=0.01)
    static = make_beams("velodyne_vlp16", STREET)
    np.testing.assert_allclose(beams.directions_sensor, static.directions_sensor)
    np.testing.assert_allclose(beams.directions, static.directions, atol=1e-15)
    np.testing.assert_allclose(beams.pose.position, [speed * start, 0.0, 1.8], atol=1e-12)


def test_a_yawing_trajectory_turns_each_beam_by_the_yaw_at_its_firing_time():
    rate = math.radians(90.0)  # rad/s, counter-clockwise
    end = 1.0
    trajectory = Trajectory(
        [0.0, end], [Pose(), Pose(orientation=[0.0, 0.0, math.sin(rate * end / 2), math.cos(rate * end / 2)])]
    )
    start = 0.5
    beams = make_beams(_single_channel(columns=720), trajectory, start_time_s=start)
    world = np.arctan2(beams.directions[:, 1], beams.directions[:, 0])
    body = np.arctan2(beams.directions_sensor[:, 1], beams.directions_sensor[:, 0])
    turned = np.angle(np.exp(1j * (world - body)))
    np.testing.assert_allclose(turned, rate * (start + beams.time_s), atol=1e-12)


def test_a_trajectory_must_cover_the_whole_scan():
    trajectory = Trajectory([0.0, 0.05], [Pose(), Pose([0.5, 0.0, 0.0])])
    with pytest.raises(InvalidInputError) as caught:
        make_beams("velodyne_vlp16", trajectory)
    assert caught.value.field == "time_s"


def test_make_beams_rejects_a_bad_pose_and_start_time():
    with pytest.raises(InvalidInputError) as caught:
        make_beams("velodyne_vlp16", [0.0, 0.0, 1.8])
    assert caught.value.field == "pose"
    with pytest.raises(InvalidInputError) as caught:
        make_beams("velodyne_vlp16", STREET, start_time_s=float("nan"))
    assert caught.value.field == "start_time_s"


# ---------------------------------------------------------------- depth camera


def test_depth_camera_at_identity_looks_along_plus_x():
    beams = make_beams(_camera(hfov_deg=60.0), Pose())
    height, width = beams.shape
    assert (height, width) == (49, 65)
    centre = (height // 2) * width + width // 2
    np.testing.assert_allclose(beams.directions[centre], [1.0, 0.0, 0.0], atol=1e-15)
    pixels = _by_row(beams, beams.directions)
    assert np.all(pixels[:, -1, 1] < 0.0) and np.all(pixels[:, 0, 1] > 0.0)  # u to the right is -y
    assert np.all(pixels[-1, :, 2] < 0.0) and np.all(pixels[0, :, 2] > 0.0)  # v down is -z
    assert np.all(beams.time_s == 0.0)
    # the image edge is at hfov / 2: pixel 0's centre is half a pixel inside it
    tan_edge = math.tan(math.radians(30.0))
    expected = math.atan(tan_edge * (width / 2 - 0.5) / (width / 2))
    assert math.atan2(pixels[height // 2, 0, 1], pixels[height // 2, 0, 0]) == pytest.approx(expected, abs=1e-12)


def test_depth_camera_axial_factor_is_the_cosine_to_the_optical_axis():
    beams = make_beams(_camera(fx_px=50.0, fy_px=40.0, cx_px=30.0, cy_px=20.0), Pose())
    v, u = np.divmod(np.arange(beams.ray_count), beams.shape[1])
    camera = np.stack([np.ones(beams.ray_count), -(u - 30.0) / 50.0, -(v - 20.0) / 40.0], axis=1)
    np.testing.assert_allclose(
        beams.directions_sensor, camera / np.linalg.norm(camera, axis=1, keepdims=True), atol=1e-15
    )
    np.testing.assert_allclose(beams.axial_factor, 1.0 / np.linalg.norm(camera, axis=1), atol=1e-15)
    assert beams.range_max_m == pytest.approx(20.0 / beams.axial_factor.min())


def test_depth_camera_facing_a_wall_3_m_away_measures_z_3_everywhere():
    wall_x = 3.0
    vertices = np.array([[wall_x, -50.0, -50.0], [wall_x, 50.0, -50.0], [wall_x, 50.0, 50.0], [wall_x, -50.0, 50.0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    scene = ReferenceScene(vertices, faces)
    yawed = Pose([0.0, 0.0, 1.0], [0.0, 0.0, 0.0, 1.0])
    beams = make_beams(_camera(hfov_deg=87.0), yawed)
    hits = scene.cast_rays(beams.origins, beams.directions)
    assert np.all(np.isfinite(hits.t_hit))
    np.testing.assert_allclose(hits.t_hit.astype(np.float64) * beams.axial_factor, wall_x, atol=1e-4)


def test_a_yawed_camera_looks_where_it_is_turned():
    left = Pose([0.0, 0.0, 0.0], [0.0, 0.0, math.sin(math.pi / 4), math.cos(math.pi / 4)])
    beams = make_beams(_camera(hfov_deg=60.0), left)
    centre = (beams.shape[0] // 2) * beams.shape[1] + beams.shape[1] // 2
    np.testing.assert_allclose(beams.directions[centre], [0.0, 1.0, 0.0], atol=1e-15)


# ---------------------------------------------------------------- pattern LiDARs


def test_livox_rosette_fills_its_circular_field_of_view():
    beams = make_beams("livox_mid40", Pose())
    assert beams.shape == (1, 10_000)  # 100,000 points/s for 0.1 s
    np.testing.assert_allclose(beams.time_s, np.arange(10_000) / 100_000.0)
    off_axis = np.degrees(np.arccos(np.clip(beams.directions[:, 0], -1.0, 1.0)))
    assert off_axis.max() <= 38.4 / 2 + 1e-9
    assert off_axis.max() > 38.4 / 2 - 0.2
    assert off_axis.min() < 1.0  # petals pass through the centre
    around = np.arctan2(beams.directions[:, 2], beams.directions[:, 1])
    assert np.histogram(around, bins=12, range=(-np.pi, np.pi))[0].min() > 0  # every direction round the axis


def test_consecutive_rosette_scans_continue_the_pattern():
    one = validate_sensor({**load_sensor("livox_mid40").model_dump(), "scan_duration_s": 0.1})
    two = validate_sensor({**load_sensor("livox_mid40").model_dump(), "scan_duration_s": 0.2})
    first = make_beams(one, Pose(), start_time_s=0.0)
    second = make_beams(one, Pose(), start_time_s=0.1)
    long = make_beams(two, Pose(), start_time_s=0.0)
    np.testing.assert_allclose(second.directions, long.directions[10_000:], atol=1e-9)
    assert np.abs(second.directions - first.directions).max() > 0.1  # not a repeat


def test_raster_pattern_grid():
    config = {
        "type": "pattern_lidar",
        "pattern": {"kind": "raster", "h_fov_deg": 120.0, "v_fov_deg": 25.0, "rows": 5, "columns": 8},
        "scan_duration_s": 0.05,
        "range_min_m": 0.5,
        "range_max_m": 150.0,
    }
    beams = make_beams(config, Pose())
    assert beams.shape == (5, 8)
    elevation = _by_row(beams, np.degrees(np.arcsin(beams.directions_sensor[:, 2])))
    azimuth = _by_row(beams, np.degrees(np.arctan2(beams.directions_sensor[:, 1], beams.directions_sensor[:, 0])))
    np.testing.assert_allclose(elevation[:, 0], 12.5 - 2.5 - 5.0 * np.arange(5), atol=1e-12)  # cell centres, top first
    np.testing.assert_allclose(azimuth[0], 60.0 - 7.5 - 15.0 * np.arange(8), atol=1e-12)  # left (+y) first
    assert np.all(np.diff(beams.time_s) > 0) and beams.time_s.max() < 0.05
    assert np.all(_by_row(beams, beams.ring)[:, 0] == [4, 3, 2, 1, 0])


# ---------------------------------------------------------------- sensor models


@pytest.mark.parametrize("name", list_presets())
def test_every_preset_has_a_model_of_its_kind_from_one_factory(name):
    config = load_sensor(name)
    model = sensor_model(config)
    assert model.config is config and sensor_model(model) is model and sensor_model(name).config is config
    assert model.kind == config.type and model.name == config.name
    assert model.shape == config.shape and model.ray_count == config.ray_count
    spinning = config.type == "spinning_lidar"
    camera = config.type == "depth_camera"
    assert model.default_product == ("image" if camera else "cloud")
    assert model.fires_in_beamset_order is not (spinning and model.shape[0] > 1)
    assert model.firing_run == (model.shape[1] if model.fires_in_beamset_order else model.shape[0])
    assert (model.scan_duration_s == 0.0) is camera
    assert isinstance(model.measurement, DepthReturns if camera else RangeReturns)
    rays = model.body_rays()
    assert rays.shape == model.shape and rays.directions.shape == (model.ray_count, 3)
    kind, beams, limits = model.summary()
    assert kind.startswith(config.type) and beams and limits.endswith(" m")


def test_a_model_is_made_only_from_a_sensor():
    with pytest.raises(InvalidInputError) as error:
        sensor_model(42)
    assert error.value.field == "sensor"
    assert not is_sensor_config({"type": "depth_camera"}) and is_sensor_config(load_sensor("realsense_d435"))
