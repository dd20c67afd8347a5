"""Ouster sensor metadata as a sensor: the real files of several units and firmware versions load,
their beams equal Ouster's own XYZ lookup table (ouster-sdk's ``XYZLut``), and malformed or
incomplete files are refused with the key named.

The XYZLut check needs ``ouster-sdk`` (the ``[ouster]`` extra). It is skipped where that is not
installed, unless ``SENSORSIM_REQUIRE_OUSTER=1`` (as CI sets it), where a missing SDK fails it.
"""

from __future__ import annotations

import copy
import json
import os
from pathlib import Path

import numpy as np
import pytest

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, load_sensor, make_beams
from sensorsim.sensors.spinning import channel_rings

CALIB = Path(__file__).resolve().parents[1] / "data" / "calib"
GOOD = sorted(path for path in CALIB.glob("ouster_*.json") if "malformed" not in path.name)
CURRENT = CALIB / "ouster_2_5_0_os-992146000760-128.json"


def ouster_core():
    """ouster-sdk's ``ouster.sdk.core`` (1.x), or a skip; a failure when CI requires it."""
    try:
        # optional dependency: the [ouster] extra
        from ouster.sdk import core
    except ImportError as error:
        if os.environ.get("SENSORSIM_REQUIRE_OUSTER") == "1":
            pytest.fail(f"SENSORSIM_REQUIRE_OUSTER=1 but ouster-sdk does not import: {error}")
        pytest.skip("ouster-sdk is not installed (the [ouster] extra)")
    return core


def test_the_real_files_are_there():
    assert len(GOOD) >= 6, GOOD  # legacy and current layouts, firmware 1.12 to 3.0.1, OS0 and OS1


@pytest.mark.parametrize("path", GOOD, ids=lambda path: path.name)
def test_every_real_file_loads_with_its_counts(path):
    document = json.loads(path.read_text())
    legacy = "beam_intrinsics" not in document
    angles = (document if legacy else document["beam_intrinsics"])["beam_altitude_angles"]
    mode = (document if legacy else document["config_params"])["lidar_mode"]
    columns, rate = (int(part) for part in mode.split("x"))
    config = load_sensor(path)
    assert config.type == "spinning_lidar"
    assert len(config.channels) == len(angles)
    assert config.columns == columns and config.rotation_hz == rate
    assert config.spin_direction == "clockwise"
    assert all(channel.origin_m is not None for channel in config.channels)


@pytest.mark.parametrize("path", GOOD, ids=lambda path: path.name)
def test_beams_equal_ouster_xyzlut(path):
    """Every beam's direction within 1e-6 and its origin within 0.1 mm of Ouster's XYZ lookup
    table, in the sensor frame, at every column the sensor fires (its column window)."""
    core = ouster_core()
    text = path.read_text()
    info = core.SensorInfo(text)
    lut = core.XYZLut(info, use_extrinsics=False)
    height, width = info.format.pixels_per_column, info.format.columns_per_frame
    # the lookup table's rows are beams, row-major over (beam, column); direction is scaled by
    # the range unit (mm -> m), offset in metres: xyz = range_mm * direction + offset
    lut_directions = np.asarray(lut.direction).reshape(height, width, 3)
    lut_directions = lut_directions / np.linalg.norm(lut_directions, axis=-1, keepdims=True)
    lut_offsets = np.asarray(lut.offset).reshape(height, width, 3)

    config = load_sensor(path)
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    rows, fired = beams.shape
    assert rows == height
    rings = channel_rings(np.array([channel.elevation_deg for channel in config.channels]))
    row_of_beam = rows - 1 - rings.astype(np.int64)  # BeamSet row 0 is the top ring
    directions = beams.directions.reshape(rows, fired, 3)[row_of_beam]
    origins = beams.origins.reshape(rows, fired, 3)[row_of_beam]
    columns = beams.column.reshape(rows, fired)[0]
    first, last = info.format.column_window
    expected_columns = np.sort((first + np.arange((last - first) % width + 1)) % width)
    np.testing.assert_array_equal(columns, expected_columns)

    direction_error = np.abs(directions - lut_directions[:, columns]).max()
    origin_error = np.abs(origins - lut_offsets[:, columns]).max()
    assert direction_error < 1e-6, direction_error
    assert origin_error < 1e-4, origin_error
    # and the points of one range agree (the lookup table's own formula, range in mm)
    range_mm = 12345.0
    lut_points = range_mm * np.asarray(lut.direction).reshape(height, width, 3)[:, columns] + lut_offsets[:, columns]
    points = origins + (range_mm * 1e-3) * directions
    assert np.abs(points - lut_points).max() < 1e-4


def test_the_column_window_fires_only_its_columns():
    config = load_sensor(CURRENT)
    assert config.column_window == (912, 1022)
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    assert beams.shape == (128, 111)
    # each column fires at its own time in the rotation: column m at m / (1024 * 10 Hz)
    np.testing.assert_allclose(beams.time_s.reshape(128, 111)[0], np.arange(912, 1023) / 10240.0, rtol=0, atol=1e-15)


def test_a_wrapping_window_fires_in_time_order():
    document = json.loads(CURRENT.read_text())
    document["lidar_data_format"]["column_window"] = [1020, 3]
    beams = make_beams(load_sensor(document), Pose([0.0, 0.0, 0.0]))
    assert beams.column.reshape(beams.shape)[0].tolist() == [0, 1, 2, 3, 1020, 1021, 1022, 1023]
    assert np.all(np.diff(beams.time_s.reshape(beams.shape)[0]) > 0)


def test_beam_origins_follow_the_pose():
    """World origins are the pose applied to the body-frame beam origins (the head's, turned)."""
    config = load_sensor(CURRENT)
    still = make_beams(config, Pose([0.0, 0.0, 0.0]))
    half = np.sqrt(0.5)
    pose = Pose([1.0, -2.0, 3.0], [0.0, 0.0, half, half])  # 90 degrees about z
    moved = make_beams(config, pose)
    rotation = pose.rotation_matrix
    np.testing.assert_allclose(moved.origins, still.origins @ rotation.T + pose.position, rtol=0, atol=1e-12)
    np.testing.assert_allclose(moved.directions, still.directions @ rotation.T, rtol=0, atol=1e-12)
    assert not moved.still  # beams that start off the body origin go through the general path
    # the beam origins lie on Ouster's beam-origin circle, moved back along each beam
    radius = np.hypot(still.origins[:, 0], still.origins[:, 1])
    assert 0.0 < radius.min() and radius.max() < 0.05


MALFORMED = [
    ("ouster_malformed_incomplete_no_sensor_info_nonlegacy.json", "sensor_info"),
    ("ouster_malformed_garbled_legacy_and_nonlegacy.json", "sensor_info"),
    ("ouster_malformed_complete_but_all_zeros_legacy.json", "beam_altitude_angles"),
    ("ouster_malformed_incorrect_nbeam_angles_legacy_113.json", "beam_azimuth_angles"),
    ("ouster_malformed_incomplete_data_format_legacy.json", "data_format.columns_per_frame"),
]


@pytest.mark.parametrize("name, field", MALFORMED)
def test_ouster_sdks_malformed_files_are_refused(name, field):
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(CALIB / name)
    assert caught.value.field == field, caught.value
    assert name in caught.value.message


def _without(document: dict, *path: str) -> dict:
    document = copy.deepcopy(document)
    node = document
    for key in path[:-1]:
        node = node[key]
    del node[path[-1]]
    return document


@pytest.mark.parametrize(
    "path, field",
    [
        (("beam_intrinsics", "beam_altitude_angles"), "beam_intrinsics.beam_altitude_angles"),
        (("beam_intrinsics", "beam_azimuth_angles"), "beam_intrinsics.beam_azimuth_angles"),
        (("config_params", "lidar_mode"), "config_params.lidar_mode"),
        (("lidar_intrinsics", "lidar_to_sensor_transform"), "lidar_intrinsics.lidar_to_sensor_transform"),
        (("config_params",), "config_params"),
    ],
)
def test_a_missing_key_is_named(path, field):
    document = _without(json.loads(CURRENT.read_text()), *path)
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(document)
    assert caught.value.field == field
    assert "missing" in caught.value.message


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d["config_params"].update(lidar_mode="1024by10"), "config_params.lidar_mode"),
        (
            lambda d: d["beam_intrinsics"]["beam_altitude_angles"].__setitem__(5, "high"),
            "beam_intrinsics.beam_altitude_angles[5]",
        ),
        (lambda d: d["beam_intrinsics"]["beam_azimuth_angles"].pop(), "beam_intrinsics.beam_azimuth_angles"),
        (lambda d: d["lidar_data_format"].update(columns_per_frame=2048), "lidar_data_format.columns_per_frame"),
        (lambda d: d["lidar_data_format"].update(column_window=[0, 1024]), "lidar_data_format.column_window[1]"),
        (lambda d: d["beam_intrinsics"]["beam_to_lidar_transform"].pop(), "beam_intrinsics.beam_to_lidar_transform"),
        # a tilted spin axis is not simulated
        (
            lambda d: d["lidar_intrinsics"].update(
                lidar_to_sensor_transform=[1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 36.18, 0, 0, 0, 1]
            ),
            "lidar_intrinsics.lidar_to_sensor_transform",
        ),
    ],
)
def test_a_malformed_value_is_named(change, field):
    document = json.loads(CURRENT.read_text())
    change(document)
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(document)
    assert caught.value.field == field, caught.value


def test_legacy_and_current_layouts_of_one_unit_give_one_sensor(tmp_path):
    """The same unit's metadata in both layouts (ouster-sdk's test pair, firmware 2.5.0)."""
    current = json.loads(CURRENT.read_text())
    legacy = {
        **current["sensor_info"],
        **current["beam_intrinsics"],
        **current["lidar_intrinsics"],
        "lidar_mode": current["config_params"]["lidar_mode"],
        "data_format": current["lidar_data_format"],
    }
    assert load_sensor(legacy) == load_sensor(current)
