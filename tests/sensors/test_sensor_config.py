"""Sensor configs: every YAML file under configs/ loads, presets hold their datasheet numbers, and
bad configs are rejected with an InvalidInputError that names the key path and the value.

Expected numbers here are typed from the datasheets named in each preset's ``source:`` line, not
read from the code or the presets.
"""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from pydantic import ValidationError

import sensorsim.sensors.config as config_module
from sensorsim.errors import InvalidInputError
from sensorsim.sensors import (
    DepthCameraConfig,
    PatternLidarConfig,
    SpinningLidarConfig,
    list_presets,
    load_sensor,
    presets_dir,
    validate_sensor,
)

CONFIGS = Path(__file__).resolve().parents[2] / "configs"
ALL_YAML = sorted(list(CONFIGS.rglob("*.yaml")) + list(CONFIGS.rglob("*.yml")))
SENSOR_YAML = [path for path in ALL_YAML if path.parent.name == "sensors"]
assert SENSOR_YAML, f"no sensor presets under {CONFIGS}: the parametrized tests would have nothing to check"
REQUIRED_PRESETS = {
    "velodyne_vlp16",
    "velodyne_hdl32e",
    "velodyne_hdl64e",
    "ouster_os1_64",
    "ouster_os1_128",
    "hesai_pandar64",
    "livox_mid40",
    "realsense_d435",
    "azure_kinect_nfov",
}


def _id(path: Path) -> str:
    return str(path.relative_to(CONFIGS))


# ---------------------------------------------------------------- every file under configs/


def test_configs_folder_has_the_sensor_presets():
    # From a checkout the presets are read in place; from an installed wheel they are its copy
    # of the same files (sensorsim/configs/sensors): either way, byte for byte the ones here.
    for path in SENSOR_YAML:
        assert (presets_dir() / path.name).read_bytes() == path.read_bytes(), path.name
    assert REQUIRED_PRESETS <= set(list_presets())
    assert {path.stem for path in SENSOR_YAML} == set(list_presets())


@pytest.mark.parametrize("path", ALL_YAML, ids=_id)
def test_every_yaml_file_under_configs_parses_to_a_mapping(path):
    data = config_module.read_yaml(path)
    assert isinstance(data, dict) and data, f"{path.name} should hold a mapping"


@pytest.mark.parametrize("path", SENSOR_YAML, ids=_id)
def test_every_sensor_preset_validates(path):
    by_path = load_sensor(path)
    by_name = load_sensor(path.stem)
    assert by_path == by_name
    assert by_name.name == path.stem, "a preset's name should be its file name"
    assert by_name.source and len(by_name.source) > 10, "every preset names its datasheet"
    assert 0 < by_name.ray_count <= config_module.MAX_RAYS_PER_SCAN


def test_every_preset_file_says_where_a_number_is_approximate_or_an_example():
    text = (CONFIGS / "sensors" / "velodyne_hdl64e.yaml").read_text()
    assert "EXAMPLE CALIBRATION" in text
    for name in ("ouster_os1_64", "hesai_pandar64", "azure_kinect_nfov"):
        assert "APPROXIMATE" in (CONFIGS / "sensors" / f"{name}.yaml").read_text()


# ---------------------------------------------------------------- datasheet numbers


def _elevations(config: SpinningLidarConfig) -> np.ndarray:
    return np.sort([channel.elevation_deg for channel in config.channels])


def test_vlp16_preset_matches_its_datasheet():
    vlp16 = load_sensor("velodyne_vlp16")
    assert isinstance(vlp16, SpinningLidarConfig)
    np.testing.assert_allclose(_elevations(vlp16), np.arange(-15.0, 15.5, 2.0))
    assert vlp16.rotation_hz == 10.0 and vlp16.columns == 1800  # 0.2 deg at 10 Hz
    assert vlp16.range_max_m == 100.0
    offsets = [channel.firing_offset_us for channel in vlp16.channels]
    np.testing.assert_allclose(offsets, 2.304 * np.arange(16))
    # laser 0 is the lowest beam, laser 1 is +1 deg (the interleaved firing order)
    assert vlp16.channels[0].elevation_deg == -15.0 and vlp16.channels[1].elevation_deg == 1.0


def test_hdl32e_preset_matches_its_datasheet():
    hdl32 = load_sensor("velodyne_hdl32e")
    elevations = _elevations(hdl32)
    assert elevations.size == 32
    assert elevations[0] == pytest.approx(-30.67) and elevations[-1] == pytest.approx(10.67)
    np.testing.assert_allclose(np.diff(elevations), 4.0 / 3.0, atol=0.011)


def test_hdl64e_ouster_hesai_presets_span_their_datasheet_fields_of_view():
    cases = {
        "velodyne_hdl64e": (64, -24.8, 2.0),
        "ouster_os1_64": (64, -16.6, 16.6),
        "ouster_os1_128": (128, -22.5, 22.5),
        "hesai_pandar64": (64, -25.0, 15.0),
    }
    for name, (count, low, high) in cases.items():
        elevations = _elevations(load_sensor(name))
        assert elevations.size == count, name
        assert elevations[0] == pytest.approx(low, abs=1e-3), name
        assert elevations[-1] == pytest.approx(high, abs=1e-3), name
    ouster = load_sensor("ouster_os1_128")
    assert ouster.columns * len(ouster.channels) * ouster.rotation_hz == 2_621_440  # datasheet points/s
    pandar = _elevations(load_sensor("hesai_pandar64"))
    fine = pandar[(pandar >= -6.0 - 1e-9) & (pandar <= 2.0 + 1e-9)]
    np.testing.assert_allclose(np.diff(fine), 0.167, atol=0.001)  # the manual's fine band


def test_pattern_and_camera_presets_match_their_datasheets():
    livox = load_sensor("livox_mid40")
    assert isinstance(livox, PatternLidarConfig)
    assert livox.pattern.kind == "rosette" and livox.pattern.fov_deg == 38.4
    assert livox.pattern.points_per_second == 100_000
    d435 = load_sensor("realsense_d435")
    assert isinstance(d435, DepthCameraConfig)
    assert (d435.width_px, d435.height_px, d435.hfov_deg) == (1280, 720, 87.0)
    kinect = load_sensor("azure_kinect_nfov")
    assert (kinect.width_px, kinect.height_px) == (640, 576)
    assert (kinect.depth_min_m, kinect.depth_max_m) == (0.5, 3.86)
    fx, fy, cx, cy = kinect.intrinsics
    assert 2 * math.degrees(math.atan(kinect.width_px / 2 / fx)) == pytest.approx(75.0)
    assert 2 * math.degrees(math.atan(kinect.height_px / 2 / fy)) == pytest.approx(65.0)
    assert (cx, cy) == (319.5, 287.5)


# ---------------------------------------------------------------- loading


def test_load_sensor_accepts_a_name_a_path_a_string_path_a_mapping_and_a_config(tmp_path):
    by_name = load_sensor("velodyne_vlp16")
    data = by_name.model_dump()
    target = tmp_path / "my_lidar.yaml"
    target.write_text(yaml.safe_dump(data))
    assert load_sensor(target) == by_name
    assert load_sensor(str(target)) == by_name
    assert load_sensor(data) == by_name
    assert load_sensor(by_name) is by_name


def test_yaml_12_floats_and_azimuth_resolution(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(
        "type: spinning_lidar\nchannels: [{elevation_deg: 0.0}]\nazimuth_resolution_deg: 0.2\n"
        "rotation_hz: 10\nrange_min_m: 5e-1\nrange_max_m: 1e2\n"
    )
    config = load_sensor(path)
    assert config.range_min_m == 0.5 and config.range_max_m == 100.0
    assert config.columns == 1800


def test_a_config_is_frozen():
    config = load_sensor("velodyne_vlp16")
    with pytest.raises(ValidationError):
        config.rotation_hz = 20.0


# ---------------------------------------------------------------- bad configs


def _vlp16() -> dict:
    return load_sensor("velodyne_vlp16").model_dump(exclude_none=True)


def _rosette() -> dict:
    return load_sensor("livox_mid40").model_dump(exclude_none=True)


def _camera() -> dict:
    return {
        "type": "depth_camera",
        "width_px": 64,
        "height_px": 48,
        "hfov_deg": 60.0,
        "depth_min_m": 0.2,
        "depth_max_m": 5.0,
    }


def _set(data: dict, path: str, value) -> dict:
    """Set (or, with value ..., delete) a dotted key path such as 'channels.3.elevation_deg'."""
    data = copy.deepcopy(data)
    *parents, last = path.split(".")
    node = data
    for part in parents:
        node = node[int(part)] if isinstance(node, list) else node[part]
    if value is ...:
        del node[last]
    elif isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return data


BAD = [
    # (base, key to change, new value, key named in the error, text in the message)
    (_vlp16, "channels.3.elevation_deg", float("nan"), "channels[3].elevation_deg", "nan"),
    (_vlp16, "channels.3.elevation_deg", 95.0, "channels[3].elevation_deg", "95.0"),
    (_vlp16, "range_min_m", -1.0, "range_min_m", "-1.0"),
    (_vlp16, "range_min_m", 150.0, "range_max_m", "range_min_m"),
    (_vlp16, "range_max_m", float("inf"), "range_max_m", "inf"),
    (_vlp16, "channels", [], "channels", "at least 1"),
    (_vlp16, "columns_per_rotation", 2_500_000_000, "columns_per_rotation", "MAX_RAYS_PER_SCAN"),
    (_vlp16, "columns_per_rotation", 0, "columns_per_rotation", "0"),
    (_vlp16, "rotation_hz", 0.0, "rotation_hz", "0.0"),
    (_vlp16, "rotation_hz", "10", "rotation_hz", "'10'"),
    (_vlp16, "rotation_hz", ..., "rotation_hz", "missing"),
    (_vlp16, "range_max", 100.0, "range_max", "not a known key"),
    (_vlp16, "channels.2.elevation", 1.0, "channels[2].elevation", "not a known key"),
    (_vlp16, "type", "spinning_lidr", "type", "spinning_lidr"),
    (_vlp16, "type", ..., "type", "missing"),
    (_vlp16, "rotation_hz", 20.0, "channels[13].firing_offset_us", "column period"),
    (_vlp16, "azimuth_resolution_deg", 0.2, "azimuth_resolution_deg", "not both"),
    (_vlp16, "dropout_probability", 1.5, "dropout_probability", "1.5"),
    (_vlp16, "spin_direction", "sideways", "spin_direction", "sideways"),
    (_rosette, "pattern.rotor_frequencies_hz", [100.0, 100.0], "pattern.rotor_frequencies_hz", "100.0"),
    (_rosette, "pattern.rotor_frequencies_hz", [100.0], "pattern.rotor_frequencies_hz", "at least 2"),
    (_rosette, "pattern.fov_deg", 200.0, "pattern.fov_deg", "200.0"),
    (_rosette, "pattern.kind", "spiral", "pattern.kind", "spiral"),
    (_rosette, "pattern.points_per_second", 1e12, "pattern.points_per_second", "MAX_RAYS_PER_SCAN"),
    (_rosette, "scan_duration_s", 0.0, "scan_duration_s", "0.0"),
    (_camera, "fx_px", 500.0, "hfov_deg", "not both"),
    (_camera, "depth_min_m", 6.0, "depth_max_m", "depth_min_m"),
    (_camera, "width_px", -3, "width_px", "-3"),
    (_camera, "hfov_deg", ..., "fx_px", "hfov_deg"),
    (_camera, "vfov_deg", 180.0, "vfov_deg", "180.0"),
]


@pytest.mark.parametrize("base, key, value, field, text", BAD, ids=[f"{row[1]}={row[2]!r}"[:60] for row in BAD])
def test_bad_config_is_rejected_naming_the_key(base, key, value, field, text):
    data = _set(base(), key, value)
    with pytest.raises(InvalidInputError) as caught:
        validate_sensor(data)
    error = caught.value
    assert error.field == field
    assert text in error.message
    assert "\n" not in str(error), "one line, never a pydantic report"
    assert "pydantic" not in str(error).lower()


def test_pinhole_intrinsics_must_come_together():
    data = _set(_set(_camera(), "hfov_deg", ...), "fx_px", 50.0)
    with pytest.raises(InvalidInputError) as caught:
        validate_sensor(_set(data, "fy_px", 50.0))
    assert caught.value.field == "cx_px"


def test_ray_limit_is_read_at_validation_time(monkeypatch):
    monkeypatch.setattr(config_module, "MAX_RAYS_PER_SCAN", 1000)
    with pytest.raises(InvalidInputError) as caught:  # (a mapping: a preset name may be parsed already)
        load_sensor(config_module.read_yaml(presets_dir() / "velodyne_vlp16.yaml"))  # 16 x 1800 = 28,800 rays
    assert caught.value.field == "columns_per_rotation" and "28800" in caught.value.message


def test_errors_from_a_file_name_the_key_and_the_file(tmp_path):
    data = _vlp16()
    data["channels"][3]["elevation_deg"] = "high"
    path = tmp_path / "broken.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(path)
    assert caught.value.field == "channels[3].elevation_deg"
    assert "broken.yaml" in caught.value.message and "'high'" in caught.value.message


@pytest.mark.parametrize(
    "text, field, words",
    [
        ("type: depth_camera\nwidth_px: 4\nwidth_px: 5\n", "width_px", "twice"),
        ("type: depth_camera\nwidth_px: [1, 2\n", "sensor", "not valid YAML"),
        ("- type: depth_camera\n", "sensor", "mapping"),
        ("", "sensor", "mapping"),
    ],
)
def test_bad_yaml_files_are_rejected_cleanly(tmp_path, text, field, words):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(path)
    assert caught.value.field == field and words in caught.value.message


def test_unknown_preset_and_missing_file_are_named(tmp_path):
    with pytest.raises(InvalidInputError) as caught:
        load_sensor("velodyne_vlp17")
    assert "velodyne_vlp17" in caught.value.message and "velodyne_vlp16" in caught.value.message
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(str(tmp_path / "nowhere.yaml"))
    assert "no such file" in caught.value.message
    with pytest.raises(InvalidInputError):
        load_sensor(42)


# ---------------------------------------------------------------- presets parsed once


def test_a_preset_is_parsed_once_and_again_when_its_file_changes(tmp_path, monkeypatch):
    source = (presets_dir() / "velodyne_vlp16.yaml").read_text(encoding="utf-8")
    (tmp_path / "mine.yaml").write_text(source.replace("name: velodyne_vlp16", "name: mine"), encoding="utf-8")
    monkeypatch.setattr(config_module, "presets_dir", lambda: tmp_path)
    parsed = []
    real_read = config_module.read_yaml
    monkeypatch.setattr(config_module, "read_yaml", lambda path: parsed.append(path) or real_read(path))

    first = load_sensor("mine")
    assert load_sensor("mine") is first and len(parsed) == 1
    changed = source.replace("name: velodyne_vlp16", "name: mine").replace("range_max_m: 100.0", "range_max_m: 90.0")
    assert changed != source.replace("name: velodyne_vlp16", "name: mine")
    (tmp_path / "mine.yaml").write_text(changed, encoding="utf-8")
    second = load_sensor("mine")
    assert len(parsed) == 2 and second is not first and second.range_max_m == 90.0
    (tmp_path / "mine.yaml").unlink()
    with pytest.raises(InvalidInputError, match="unknown preset 'mine'"):
        load_sensor("mine")


def test_tune_allocator_applies_on_glibc_and_leaves_glibc_variables_to_the_user():
    # in a child process: mallopt cannot be undone, and this one runs the other tests
    import os
    import platform
    import subprocess
    import sys

    root = Path(__file__).resolve().parents[2]
    script = "from sensorsim.allocator import tune_allocator; print(tune_allocator())"

    def tuned(**extra):
        env = {
            k: v
            for k, v in os.environ.items()
            if k not in ("MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_", "GLIBC_TUNABLES")
        }
        env.update(PYTHONPATH=os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")]), **extra)
        done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=60)
        assert done.returncode == 0, done.stderr[-2000:]
        return done.stdout.strip()

    assert tuned() == str(platform.libc_ver()[0] == "glibc")
    assert tuned(MALLOC_TRIM_THRESHOLD_="131072") == "False"
    assert tuned(GLIBC_TUNABLES="glibc.malloc.mmap_threshold=65536") == "False"


def test_a_shared_preset_cannot_be_changed_in_place():
    # load_sensor hands every caller the same preset object: nothing in it may change
    config = load_sensor("velodyne_vlp16")
    with pytest.raises(AttributeError):
        config.channels.pop()
    with pytest.raises(TypeError):
        config.channels[0] = config.channels[1]
    with pytest.raises(Exception, match="frozen"):
        config.rotation_hz = 20.0
    again = load_sensor("velodyne_vlp16")
    assert again is config and again.shape == (16, 1800)
    dumped = config.model_dump()  # a plain, editable copy, lists as in the YAML
    assert isinstance(dumped["channels"], list) and isinstance(dumped["channels"][0], dict)
    rosette = load_sensor("livox_mid40")
    assert isinstance(rosette.pattern.rotor_frequencies_hz, tuple)


def test_an_error_placed_under_a_prefix_keeps_its_class_message_and_details():
    from sensorsim.errors import InvalidInputError, LimitExceededError

    inner = InvalidInputError("channels[3].elevation_deg", "must be <= 90")
    moved = inner.under("sensors[1]", replacing="sensor")
    assert type(moved) is InvalidInputError and moved.field == "sensors[1].channels[3].elevation_deg"
    assert moved.message == inner.message and str(moved) == "sensors[1].channels[3].elevation_deg: must be <= 90"
    assert InvalidInputError("sensor", "unknown").under("sensors[0]", replacing="sensor").field == "sensors[0]"
    assert InvalidInputError("[2]", "bad").under("poses").field == "poses[2]"
    assert InvalidInputError("sensor.range_max_m", "bad").under("sensor").field == "sensor.range_max_m"
    limit = LimitExceededError("rays", "too many", limit=10, value=20).under("request")
    assert (type(limit), limit.field, limit.limit, limit.value) == (LimitExceededError, "request.rays", 10, 20)


@pytest.mark.parametrize("resolution", [5e-324, 1e-300, 360.0 / (config_module.MAX_RAYS_PER_SCAN + 1)])
def test_a_resolution_too_fine_for_a_scan_is_refused_not_overflowed(resolution):
    # 360 / 5e-324 is infinite: round() of it raised OverflowError (a 500 over HTTP), found by schemathesis
    spec = {"type": "spinning_lidar", "channels": [{"elevation_deg": 0.0}], "rotation_hz": 10.0}
    spec.update(range_min_m=0.5, range_max_m=100.0)
    with pytest.raises(InvalidInputError) as raised:
        validate_sensor({**spec, "azimuth_resolution_deg": resolution})
    assert raised.value.field == "azimuth_resolution_deg" and "MAX_RAYS_PER_SCAN" in raised.value.message


@pytest.mark.parametrize(
    "optics, key",
    [
        ({"hfov_deg": 5e-324}, "hfov_deg"),
        ({"hfov_deg": 60.0, "vfov_deg": 1e-310}, "vfov_deg"),
        ({"fx_px": 5e-324, "fy_px": 100.0, "cx_px": 0.0, "cy_px": 0.0}, "fx_px"),
        ({"fx_px": 100.0, "fy_px": 1e-320, "cx_px": 0.0, "cy_px": 0.0}, "fy_px"),
    ],
)
def test_a_focal_length_without_finite_rays_is_refused(optics, key):
    # a field of view of 5e-324 degrees divided by zero when the intrinsics were asked (a 500), found by schemathesis
    spec = {"type": "depth_camera", "width_px": 4, "height_px": 3, "depth_min_m": 0.0, "depth_max_m": 10.0}
    with pytest.raises(InvalidInputError) as raised:
        validate_sensor({**spec, **optics})
    assert raised.value.field == key and "finite ray" in raised.value.message
