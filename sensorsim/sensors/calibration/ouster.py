"""Ouster sensor metadata (the JSON a sensor or ``ouster-sdk`` writes) as a spinning LiDAR.

Both layouts are read: the legacy one (every key at the top: ``beam_altitude_angles``,
``lidar_mode``, ``data_format``, ...) and the current one (sections ``sensor_info``,
``beam_intrinsics``, ``lidar_intrinsics``, ``config_params``, ``lidar_data_format``).

The geometry is Ouster's own (Software User Manual, "Lidar Range to XYZ"; the SDK's XYZ lookup
table). In the lidar frame, column ``m`` of ``W`` has the encoder angle ``theta_e = 2 pi (1 - m / W)``;
beam ``i`` points along azimuth ``theta_e - beam_azimuth_angles[i]`` (degrees turned to radians)
and altitude ``beam_altitude_angles[i]``. Its origin is the encoder-turned beam origin
``(bx cos theta_e, bx sin theta_e, bz)`` of ``beam_to_lidar_transform`` (x and z translation, mm),
moved back along the beam by ``n`` (Ouster's lidar-origin-to-beam-origin distance: ``bx`` when
``bz`` is 0, else ``hypot(bx, bz)``), because the range a sensor reports counts from there: the
point of range ``r`` is ``origin + r * direction``. So the beam origin here is where Ouster's
range is zero, and sensorsim's range is Ouster's. ``lidar_to_sensor_transform`` (mm) then takes
both to the sensor frame, which is the body frame of the config.

In sensorsim's terms: the head spins clockwise at the mode's rate, column ``m`` at ``m / (W f)``
seconds with every channel at once; the head angle is the encoder angle plus the transform's turn
about z (``start_azimuth_deg``, 180 on every unit seen); a channel's ``azimuth_offset_deg`` is
``-beam_azimuth_angles[i]`` and its ``origin_m`` the origin above at encoder angle 0, plus the
transform's z shift, in metres. A transform that tilts the spin axis or shifts it sideways is
refused (no unit has one). ``column_window`` keeps the columns the sensor sends.

Not read: ``pixel_shift_by_row`` (how packets stagger columns, not where beams point), the IMU,
UDP profiles and every other setting; ranges, noise and physics come from the OS1 preset.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping

from sensorsim.sensors.calibration.document import Calibration, Reader

#: the preset whose ranges, noise and physics an imported Ouster keeps
PRESET = "ouster_os1_128"

#: the sections of the current layout (the legacy layout has their keys at the top)
SECTIONS = ("sensor_info", "beam_intrinsics", "lidar_intrinsics", "config_params")

#: keys that make a mapping an Ouster metadata document, in either layout
MARKERS = frozenset((*SECTIONS, "lidar_data_format", "beam_altitude_angles", "beam_azimuth_angles", "lidar_mode"))

#: Ouster's distance from the lidar origin to the beam origin by product line, mm, for old firmware
#: that does not write it (the SDK's defaults: OS0 27.67, OS1 15.806, OS2 13.762, first generation 12.163)
DEFAULT_BEAM_ORIGIN_MM = (("OS-0-", 27.67), ("OS-1-", 15.806), ("OS-2-", 13.762))
FIRST_GENERATION_BEAM_ORIGIN_MM = 12.163

_MODE = re.compile(r"^([1-9][0-9]*)x([1-9][0-9]*)$")

#: how far from a turn about z (and a shift along it) a transform may be: rounding in the file
_TRANSFORM_TOLERANCE = 1e-9


def is_ouster(document: Mapping) -> bool:
    return any(key in document for key in MARKERS)


class _Layout:
    """Where each key lives: ``section.key`` in the current layout, ``key`` (or ``data_format.key``)
    in the legacy one."""

    def __init__(self, document: Mapping, read: Reader):
        present = [section for section in SECTIONS if section in document]
        self.legacy = not present
        if present and len(present) < len(SECTIONS):
            missing = next(section for section in SECTIONS if section not in document)
            raise read.problem(
                missing, f"is required but missing: the current layout has sections {', '.join(SECTIONS)}"
            )
        self.document = document
        self.read = read
        self.format_name = "data_format" if self.legacy else "lidar_data_format"

    def path(self, section: str, key: str) -> str:
        return key if self.legacy else f"{section}.{key}"

    def section(self, section: str) -> Mapping:
        if self.legacy:
            return self.document
        value = self.read.get(self.document, section, section)
        if not isinstance(value, Mapping):
            raise self.read.problem(section, f"must be a mapping of keys, got {type(value).__name__}")
        return value

    def get(self, section: str, key: str) -> object:
        return self.read.get(self.section(section), key, self.path(section, key))

    def find(self, section: str, key: str) -> object | None:
        return self.section(section).get(key)

    def data_format(self) -> Mapping | None:
        value = self.document.get(self.format_name)
        if value is not None and not isinstance(value, Mapping):
            raise self.read.problem(self.format_name, f"must be a mapping of keys, got {type(value).__name__}")
        return value


def ouster_calibration(document: Mapping, origin: str | None = None) -> Calibration:
    """The sensor config keys of an Ouster metadata document (see the module docstring)."""
    read = Reader(origin)
    layout = _Layout(document, read)

    mode_key = layout.path("config_params", "lidar_mode")
    mode = read.text(layout.get("config_params", "lidar_mode"), mode_key)
    match = _MODE.match(mode)
    if match is None:
        raise read.problem(mode_key, f"must be COLUMNSxRATE such as '1024x10', got {mode!r}")
    columns, rate_hz = int(match.group(1)), int(match.group(2))

    altitude_key = layout.path("beam_intrinsics", "beam_altitude_angles")
    azimuth_key = layout.path("beam_intrinsics", "beam_azimuth_angles")
    altitudes = read.numbers(layout.get("beam_intrinsics", "beam_altitude_angles"), altitude_key)
    azimuths = read.numbers(layout.get("beam_intrinsics", "beam_azimuth_angles"), azimuth_key, len(altitudes))
    if not any(altitudes):
        raise read.problem(altitude_key, "every angle is 0: not a calibrated sensor's table")
    for index, altitude in enumerate(altitudes):
        if abs(altitude) > 90.0:
            raise read.problem(f"{altitude_key}[{index}]", f"must be within -90..90 degrees, got {altitude!r}")
    for index, azimuth in enumerate(azimuths):
        if abs(azimuth) > 180.0:
            raise read.problem(f"{azimuth_key}[{index}]", f"must be within -180..180 degrees, got {azimuth!r}")

    window = _column_window(layout, columns, len(altitudes))
    beam_x_mm, beam_z_mm = _beam_origin_mm(layout)
    turn_deg, shift_z_mm = _lidar_to_sensor(layout)

    # Where the range is zero, at encoder angle 0 (see the module docstring): the beam origin
    # moved back along the beam by n.
    distance_mm = beam_x_mm if beam_z_mm == 0.0 else math.hypot(beam_x_mm, beam_z_mm)
    channels = []
    for altitude, azimuth in zip(altitudes, azimuths):
        phi, theta = math.radians(altitude), -math.radians(azimuth)
        direction = (math.cos(theta) * math.cos(phi), math.sin(theta) * math.cos(phi), math.sin(phi))
        origin_mm = (
            beam_x_mm - distance_mm * direction[0],
            -distance_mm * direction[1],
            beam_z_mm - distance_mm * direction[2] + shift_z_mm,
        )
        channel: dict[str, object] = {"elevation_deg": altitude, "azimuth_offset_deg": 0.0 - azimuth}
        channel["origin_m"] = [1e-3 * value for value in origin_mm]
        channels.append(channel)

    info = layout.section("sensor_info")
    product = str(info.get("prod_line") or "ouster")
    serial = str(info.get("prod_sn") or "")
    firmware = str(info.get("build_rev") or "")
    name = re.sub(r"[^a-z0-9]+", "_", f"ouster {product} {serial}".lower()).strip("_")
    keys: dict[str, object] = {
        "name": name,
        "source": f"Ouster sensor metadata: {product}"
        + (f" serial {serial}" if serial else "")
        + (f", firmware {firmware}" if firmware else "")
        + f", lidar_mode {mode}; ranges, noise and physics from the {PRESET} preset",
        "rotation_hz": float(rate_hz),
        "columns_per_rotation": columns,
        "spin_direction": "clockwise",
        "start_azimuth_deg": turn_deg,
        "channels": channels,
    }
    if window is not None:
        keys["column_window"] = list(window)
    return Calibration(vendor="ouster", preset=PRESET, keys=keys)


def _column_window(layout: _Layout, columns: int, beams: int) -> tuple[int, int] | None:
    """The data format's column window (None for all columns), its counts checked against the mode."""
    read = layout.read
    data_format = layout.data_format()
    if data_format is None:
        return None
    prefix = layout.format_name
    for name, expected in (("columns_per_frame", columns), ("pixels_per_column", beams)):
        # a data format, where there is one, says both counts (ouster-sdk's malformed examples leave one out)
        value = read.integer(read.get(data_format, name, f"{prefix}.{name}"), f"{prefix}.{name}")
        if value != expected:
            what = "the lidar_mode's columns" if name == "columns_per_frame" else "the beam angles given"
            raise read.problem(f"{prefix}.{name}", f"is {value}, but {what} say {expected}")
    if "column_window" not in data_format:
        return None
    key = f"{prefix}.column_window"
    window = data_format["column_window"]
    if not isinstance(window, list) or len(window) != 2:
        raise read.problem(key, f"must be [first, last], got {window!r}")
    first, last = (read.integer(value, f"{key}[{index}]") for index, value in enumerate(window))
    for index, value in enumerate((first, last)):
        if not 0 <= value < columns:
            raise read.problem(f"{key}[{index}]", f"must be a column 0..{columns - 1}, got {value}")
    if (first, last) == (0, columns - 1):
        return None
    return (first, last)


def _beam_origin_mm(layout: _Layout) -> tuple[float, float]:
    """(bx, bz), mm: the beam origin's x and z in the lidar frame at encoder angle 0."""
    read = layout.read
    transform = layout.find("beam_intrinsics", "beam_to_lidar_transform")
    if transform is not None:
        key = layout.path("beam_intrinsics", "beam_to_lidar_transform")
        matrix = read.numbers(transform, key, 16)
        return matrix[3], matrix[11]
    distance = layout.find("beam_intrinsics", "lidar_origin_to_beam_origin_mm")
    if distance is not None:
        return read.number(distance, layout.path("beam_intrinsics", "lidar_origin_to_beam_origin_mm")), 0.0
    product = str(layout.section("sensor_info").get("prod_line") or "")
    for prefix, value in DEFAULT_BEAM_ORIGIN_MM:
        if product.startswith(prefix):
            return value, 0.0
    return FIRST_GENERATION_BEAM_ORIGIN_MM, 0.0


def _lidar_to_sensor(layout: _Layout) -> tuple[float, float]:
    """(turn about z in degrees, shift along z in mm) of ``lidar_to_sensor_transform``; anything
    else in it (a tilt, a sideways shift, a scale) is refused."""
    read = layout.read
    key = layout.path("lidar_intrinsics", "lidar_to_sensor_transform")
    matrix = read.numbers(layout.get("lidar_intrinsics", "lidar_to_sensor_transform"), key, 16)
    rows = [matrix[0:4], matrix[4:8], matrix[8:12], matrix[12:16]]
    cos_turn, sin_turn = rows[0][0], rows[1][0]
    expected = [
        [cos_turn, -sin_turn, 0.0, 0.0],
        [sin_turn, cos_turn, 0.0, 0.0],
        [0.0, 0.0, 1.0, rows[2][3]],
        [0.0, 0.0, 0.0, 1.0],
    ]
    off = max(abs(rows[r][c] - expected[r][c]) for r in range(4) for c in range(4))
    if off > _TRANSFORM_TOLERANCE or abs(math.hypot(cos_turn, sin_turn) - 1.0) > _TRANSFORM_TOLERANCE:
        raise read.problem(
            key,
            f"only a turn about z and a shift along z are simulated (the spin axis is the sensor's z), got {matrix!r}",
        )
    return math.degrees(math.atan2(sin_turn, cos_turn)), rows[2][3]
