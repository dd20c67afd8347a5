"""Hesai angle-correction CSVs (and firetime CSVs) as sensors: the SDK's files load, each beam
points where the SDK's formula puts its point, and malformed files are refused with the key named."""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np
import pytest

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, load_sensor, make_beams

CALIB = Path(__file__).resolve().parents[1] / "data" / "calib"
UNITS = ["Pandar64", "Pandar40P", "PandarXT32", "PandarQT"]


def angles_of(name: str) -> dict[int, tuple[float, float]]:
    text = (CALIB / f"hesai_{name}_angle_correction.csv").read_text(encoding="utf-8").lstrip("\ufeff")
    rows = list(csv.reader(io.StringIO(text)))[1:]
    return {int(row[0]): (float(row[1]), float(row[2])) for row in rows if row}


def firetimes_of(name: str) -> dict[int, float]:
    text = (CALIB / f"hesai_{name}_firetime_correction.csv").read_text(encoding="utf-8").lstrip("\ufeff")
    rows = list(csv.reader(io.StringIO(text)))[1:]
    return {int(row[0]): float(row[1]) for row in rows if row}


def both(name: str) -> dict[str, str]:
    return {
        "hesai_angle_correction_csv": (CALIB / f"hesai_{name}_angle_correction.csv").read_text(encoding="utf-8"),
        "hesai_firetime_csv": (CALIB / f"hesai_{name}_firetime_correction.csv").read_text(encoding="utf-8"),
    }


def sdk_point(elevation_deg: float, azimuth_deg: float, distance: float) -> np.ndarray:
    """The Hesai SDK's point (its UDP parsers): azimuth clockwise from +y, x = d cos(e) sin(a)."""
    elevation, azimuth = math.radians(elevation_deg), math.radians(azimuth_deg)
    return distance * np.array(
        [math.cos(elevation) * math.sin(azimuth), math.cos(elevation) * math.cos(azimuth), math.sin(elevation)]
    )


@pytest.mark.parametrize("name", UNITS)
def test_the_angle_file_alone_loads(name):
    config = load_sensor(CALIB / f"hesai_{name}_angle_correction.csv")
    assert len(config.channels) == len(angles_of(name))
    assert all(channel.firing_offset_us is None for channel in config.channels)


@pytest.mark.parametrize("name", ["Pandar64", "Pandar40P", "PandarXT32"])
def test_every_beam_points_where_the_sdk_puts_its_point(name):
    """At the block azimuth of each firing (the head angle when the channel fires, as the SDK
    corrects it by the firetime), the SDK's point at a known distance lies on sensorsim's beam."""
    angles, fire = angles_of(name), firetimes_of(name)
    config = load_sensor(both(name))
    earliest = min(fire.values())
    assert [c.firing_offset_us for c in config.channels] == pytest.approx(
        [fire[channel] - earliest for channel in range(1, len(angles) + 1)]
    )
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    rows, columns = beams.shape
    elevations = np.array([channel.elevation_deg for channel in config.channels])
    order = np.lexsort((np.arange(rows), elevations))
    ring = np.empty(rows, dtype=np.int64)
    ring[order] = np.arange(rows)
    worst = 0.0
    for channel, (elevation, azimuth) in angles.items():
        row = rows - 1 - ring[channel - 1]
        for column in (0, 7, columns // 2, columns - 1):
            ray = row * columns + column
            block = 360.0 * config.rotation_hz * beams.time_s[ray]  # the head's clockwise angle from +y
            expected = sdk_point(elevation, block + azimuth, 25.0)
            worst = max(worst, float(np.abs(beams.origins[ray] + 25.0 * beams.directions[ray] - expected).max()))
    assert worst < 1e-9, worst


def test_a_firetime_spread_longer_than_a_column_is_refused():
    """The PandarQT fires over 134 us, longer than a column of the Pandar64 preset (55.6 us) whose
    rotation and columns every Hesai import keeps: refused, naming the key, not cut short."""
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(both("PandarQT"))
    assert caught.value.field == "hesai_firetime_csv"


def test_a_firetime_file_alone_is_not_a_sensor():
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(CALIB / "hesai_Pandar64_firetime_correction.csv")
    assert "firetime" in caught.value.message


GOOD = "Channel,Elevation,Azimuth\n1,2.0,-1.0\n2,1.0,1.0\n3,0.0,0.5\n"


@pytest.mark.parametrize(
    "document, field, words",
    [
        ({"hesai_angle_correction_csv": GOOD.replace("2,1.0,1.0\n", "")}, "hesai_angle_correction_csv", "channel 2"),
        ({"hesai_angle_correction_csv": GOOD.replace("1.0,1.0", "1.0,high")}, "hesai_angle_correction_csv", "line 3"),
        ({"hesai_angle_correction_csv": GOOD.replace("0.0,0.5", "nan,0.5")}, "hesai_angle_correction_csv", "line 4"),
        ({"hesai_angle_correction_csv": GOOD.replace("2,1.0,1.0", "2,1.0")}, "hesai_angle_correction_csv", "line 3"),
        ({"hesai_angle_correction_csv": GOOD + "3,0.0,0.5\n"}, "hesai_angle_correction_csv", "twice"),
        ({"hesai_angle_correction_csv": GOOD.replace("2.0,-1.0", "95.0,-1.0")}, "hesai_angle_correction_csv", "range"),
        ({"hesai_angle_correction_csv": "Laser,Up,Turn\n1,2,3\n"}, "hesai_angle_correction_csv", "header"),
        ({"hesai_firetime_csv": "Channel,fire time(us)\n1,2\n"}, "hesai_angle_correction_csv", "missing"),
        (
            {"hesai_angle_correction_csv": GOOD, "hesai_firetime_csv": "Channel,fire time(us)\n1,2\n2,3\n"},
            "hesai_firetime_csv",
            "3",
        ),
        ({"hesai_angle_correction_csv": GOOD, "rotation_hz": 20.0}, "rotation_hz", "not a key"),
        ({"hesai_angle_correction_csv": 12}, "hesai_angle_correction_csv", "text"),
    ],
)
def test_a_malformed_csv_is_refused_with_the_key_named(document, field, words):
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(document)
    assert caught.value.field == field, caught.value
    assert words in caught.value.message, caught.value


def test_a_good_small_file_gives_hesais_frame(tmp_path):
    """Channel 1 at azimuth -1 (counter-clockwise of forward) points 1 degree left of Hesai's +y."""
    path = tmp_path / "angles.csv"
    path.write_bytes(("\ufeff" + GOOD).replace("\n", "\r\n").encode("utf-8"))  # a BOM and CRLF, as Hesai's files
    config = load_sensor(path)
    assert config.start_azimuth_deg == 90.0
    assert config.channels[0].azimuth_offset_deg == 1.0
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    first = beams.directions.reshape(beams.shape + (3,))[0, 0]  # the top ring (2 degrees), column 0
    np.testing.assert_allclose(first, sdk_point(2.0, -1.0, 1.0), rtol=0, atol=1e-12)
