"""Velodyne db.yaml calibrations (the ROS driver's) as sensors: the real files of several heads
load with their model's firing timing, every beam reproduces the driver's point formula, and
malformed or incomplete files are refused with the key named."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, load_sensor, make_beams

CALIB = Path(__file__).resolve().parents[1] / "data" / "calib"
HEADS = [
    ("velodyne_VLP16db.yaml", "VLP-16", 16),
    ("velodyne_VLP16_hires_db.yaml", "VLP-16", 16),  # the Puck Hi-Res: +-10 degrees
    ("velodyne_32db.yaml", "HDL-32E", 32),
    ("velodyne_VeloView-VLP-32C.yaml", "VLP-32C", 32),
    ("velodyne_64e_utexas.yaml", "HDL-64E", 64),
    ("velodyne_64e_s3-xiesc.yaml", "HDL-64E", 64),
]


def driver_point(laser: dict, azimuth_rad: float, distance: float) -> np.ndarray:
    """velodyne_pointcloud's point (RawData::unpack, written out here from its formulas): the
    head at Velodyne azimuth ``azimuth_rad`` (clockwise), the corrected distance ``distance``;
    then the driver's swap into ROS axes (x = its y, y = -its x)."""
    rotation = azimuth_rad - laser["rot_correction"]
    cos_v, sin_v = math.cos(laser["vert_correction"]), math.sin(laser["vert_correction"])
    vertical = laser["vert_offset_correction"]
    horizontal = laser.get("horiz_offset_correction", 0.0)
    xy_distance = distance * cos_v - vertical * sin_v
    x = xy_distance * math.sin(rotation) - horizontal * math.cos(rotation)
    y = xy_distance * math.cos(rotation) + horizontal * math.sin(rotation)
    z = distance * sin_v + vertical * cos_v
    return np.array([y, -x, z])


def _rows_by_laser(config) -> np.ndarray:
    """BeamSet row of each laser id (row 0 is the top ring; ties keep laser order)."""
    elevations = np.array([channel.elevation_deg for channel in config.channels])
    order = np.lexsort((np.arange(elevations.shape[0]), elevations))
    ring = np.empty_like(order)
    ring[order] = np.arange(order.shape[0])
    return elevations.shape[0] - 1 - ring


@pytest.mark.parametrize("name, model, lasers", HEADS)
def test_each_head_loads_as_its_model(name, model, lasers):
    config = load_sensor(CALIB / name)
    assert len(config.channels) == lasers
    assert model.lower().replace("-", "") in config.name
    document = yaml.safe_load((CALIB / name).read_text())
    assert config.range_resolution_m == document["distance_resolution"]


@pytest.mark.parametrize("name, model, lasers", HEADS)
def test_every_beam_reproduces_the_drivers_point(name, model, lasers):
    """For each laser at several columns, the driver's point at a known distance (at the head
    azimuth the laser fires at) equals sensorsim's beam origin + distance * direction."""
    document = yaml.safe_load((CALIB / name).read_text())
    by_id = {laser["laser_id"]: laser for laser in document["lasers"]}
    config = load_sensor(CALIB / name)
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    rows, columns = beams.shape
    row_of = _rows_by_laser(config)
    worst = 0.0
    for laser_id, laser in by_id.items():
        for column in (0, 1, columns // 3, columns - 1):
            ray = row_of[laser_id] * columns + column
            azimuth = 2.0 * math.pi * config.rotation_hz * beams.time_s[ray]  # clockwise, as the head turns
            for distance in (0.5, 7.0, 80.0):
                expected = driver_point(laser, azimuth, distance)
                got = beams.origins[ray] + distance * beams.directions[ray]
                worst = max(worst, float(np.abs(got - expected).max()))
    assert worst < 1e-9, worst


def test_the_offsets_matter_on_a_head_that_has_them():
    """The HDL-64E S3 file has vertical and horizontal offsets of centimetres: its beams do not
    start at the body origin (and the driver check above covers them)."""
    config = load_sensor(CALIB / "velodyne_64e_s3-xiesc.yaml")
    origins = np.array([channel.origin_m for channel in config.channels])
    assert np.abs(origins).max() > 0.01
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    # each origin is perpendicular to its beam (the driver's distance counts from it)
    assert np.abs(np.einsum("ij,ij->i", beams.origins, beams.directions)).max() < 1e-12


def test_firing_timing_of_each_model():
    vlp16 = load_sensor(CALIB / "velodyne_VLP16db.yaml")
    assert [c.firing_offset_us for c in vlp16.channels] == pytest.approx([2.304 * n for n in range(16)])
    assert vlp16.columns == 1808  # whole 55.296 us firing cycles in a turn at 10 Hz
    vlp32c = load_sensor(CALIB / "velodyne_VeloView-VLP-32C.yaml")
    assert [c.firing_offset_us for c in vlp32c.channels] == pytest.approx([2.304 * (n // 2) for n in range(32)])
    hdl32e = load_sensor(CALIB / "velodyne_32db.yaml")
    assert [c.firing_offset_us for c in hdl32e.channels] == pytest.approx([1.152 * n for n in range(32)])
    assert hdl32e.columns == 2170  # 46.08 us cycles
    hdl64e = load_sensor(CALIB / "velodyne_64e_utexas.yaml")
    assert all(c.firing_offset_us is None for c in hdl64e.channels)


def test_a_head_without_a_model_is_refused():
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(CALIB / "velodyne_VLS128.yaml")
    assert caught.value.field == "num_lasers"
    assert "128 lasers" in caught.value.message


def _vlp16() -> dict:
    return yaml.safe_load((CALIB / "velodyne_VLP16db.yaml").read_text())


@pytest.mark.parametrize(
    "change, field",
    [
        (lambda d: d.pop("num_lasers"), "num_lasers"),
        (lambda d: d.pop("distance_resolution"), "distance_resolution"),
        (lambda d: d["lasers"][3].pop("vert_correction"), "lasers[3].vert_correction"),
        (lambda d: d["lasers"][5].pop("rot_correction"), "lasers[5].rot_correction"),
        (lambda d: d["lasers"][0].pop("laser_id"), "lasers[0].laser_id"),
        (lambda d: d["lasers"][2].update(vert_offset_correction="high"), "lasers[2].vert_offset_correction"),
        (lambda d: d["lasers"][2].update(vert_correction=float("nan")), "lasers[2].vert_correction"),
        (lambda d: d["lasers"][2].update(vert_correction=2.0), "lasers[2].vert_correction"),
        (lambda d: d["lasers"][4].update(laser_id=3), "lasers[4].laser_id"),
        (lambda d: d["lasers"].pop(), "lasers"),
        (lambda d: d.update(distance_resolution=0.0), "distance_resolution"),
        (lambda d: d.update(num_lasers=24, lasers=d["lasers"] + d["lasers"][:8]), "lasers[16].laser_id"),
    ],
)
def test_a_malformed_file_is_refused_with_the_key_named(change, field, tmp_path):
    document = copy.deepcopy(_vlp16())
    change(document)
    path = tmp_path / "db.yaml"
    path.write_text(yaml.safe_dump(document))
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(path)
    assert caught.value.field == field, caught.value
    assert "db.yaml" in caught.value.message
