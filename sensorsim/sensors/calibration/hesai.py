"""A Hesai angle-correction CSV (and its firetime CSV, where given) as a spinning LiDAR.

The angle-correction file is ``Channel,Elevation,Azimuth`` and one row per channel (numbered from
1; degrees), as Hesai ships them with its SDK (``correction/angle_correction``); the firetime file
is ``Channel,fire time(us)`` and one row per channel (``correction/firetime_correction``). A
byte-order mark and Windows line ends are accepted.

The geometry is Hesai's SDK's (HesaiLidar_SDK_2.0, its UDP parsers): a channel fired at block
azimuth ``a`` points along ``a + Azimuth`` (clockwise from the sensor's +y, its forward axis:
``x = d cos(e) sin(az)``, ``y = d cos(e) cos(az)``) at elevation ``Elevation``, from the sensor's
origin, and fires ``fire time`` after the block's time (negative: before). In sensorsim's terms a
channel's ``azimuth_offset_deg`` is ``-Azimuth``, its ``elevation_deg`` is ``Elevation``, and
``start_azimuth_deg`` is 90, so that the body frame is Hesai's (x right, y forward, z up); the
firing times are shifted by their earliest so that every ``firing_offset_us`` is >= 0 (the
columns start that much earlier, which only moves the scan's clock).

Not read: Hesai's optical-centre distance correction (off by default in the SDK), and the
channel-configuration files of the QT128. The files do not give the rotation: every import spins
at 10 Hz in 1800 columns (the Pandar64's default), so a firetime file whose channels fire over
more than one such column (the PandarQT's, over 134 us) is refused; ranges, noise and physics
come from the Pandar64 preset whatever the channel count.

A mapping holds the files' text: ``{hesai_angle_correction_csv: TEXT, hesai_firetime_csv: TEXT}``
(the second is optional), which is how the HTTP API and a job's inline ``sensor:`` take them.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping

from sensorsim.sensors.calibration.document import Calibration, Reader

PRESET = "hesai_pandar64"

ANGLES = "hesai_angle_correction_csv"
FIRETIMES = "hesai_firetime_csv"

#: Hesai's forward axis is its +y: azimuth 0 of its files is 90 degrees counter-clockwise of +x
START_AZIMUTH_DEG = 90.0

#: the rotation every import gets (the files do not say it): the Pandar64 preset's 10 Hz and
#: 0.2 degree columns, the default of Hesai's mechanical heads
ROTATION_HZ = 10.0
COLUMNS_PER_ROTATION = 1800


def is_hesai(document: Mapping) -> bool:
    return ANGLES in document or FIRETIMES in document


def csv_kind(text: str) -> str | None:
    """``ANGLES`` or ``FIRETIMES`` for a Hesai CSV (told by its header), else None."""
    header = text.lstrip("\ufeff").split("\n", 1)[0].strip().lower().replace(" ", "")
    if header.startswith("channel,elevation,azimuth"):
        return ANGLES
    if header.startswith("channel,firetime"):
        return FIRETIMES
    return None


def _rows(text: str, key: str, columns: int, read: Reader) -> dict[int, list[float]]:
    """Channel number -> its values, from a CSV with a header line and ``columns`` values a row."""
    lines = list(csv.reader(io.StringIO(text.lstrip("\ufeff"))))
    rows: dict[int, list[float]] = {}
    for number, line in enumerate(lines[1:], start=2):
        cells = [cell.strip() for cell in line]
        if not any(cells):
            continue
        if len(cells) < columns + 1:
            raise read.problem(key, f"line {number} has {len(cells)} values, expected {columns + 1}: {line!r}")
        try:
            channel = int(cells[0])
            values = [float(cell) for cell in cells[1 : columns + 1]]
        except ValueError:
            raise read.problem(key, f"line {number} is not numbers: {line!r}") from None
        if any(value != value or value in (float("inf"), float("-inf")) for value in values):
            raise read.problem(key, f"line {number} is not finite: {line!r}")
        if channel in rows:
            raise read.problem(key, f"line {number}: channel {channel} appears twice")
        rows[channel] = values
    if not rows:
        raise read.problem(key, "has no channel rows")
    expected = set(range(1, len(rows) + 1))
    if set(rows) != expected:
        missing = sorted(expected - set(rows))
        extra = sorted(set(rows) - expected)
        what = f"missing channel {missing[0]}" if missing else f"channel {extra[0]} is beyond {len(rows)}"
        raise read.problem(key, f"channels must be numbered 1..{len(rows)}: {what}")
    return rows


def hesai_calibration(document: Mapping, origin: str | None = None) -> Calibration:
    """The sensor config keys of Hesai correction files (see the module docstring)."""
    read = Reader(origin)
    for key in document:
        if key not in (ANGLES, FIRETIMES):
            raise read.problem(str(key), f"is not a key of a Hesai calibration ({ANGLES}, {FIRETIMES})")
    angles_text = read.text(read.get(document, ANGLES, ANGLES), ANGLES)
    if csv_kind(angles_text) != ANGLES:
        raise read.problem(ANGLES, "must begin with the header 'Channel,Elevation,Azimuth'")
    angles = _rows(angles_text, ANGLES, 2, read)
    firing: dict[int, list[float]] | None = None
    if document.get(FIRETIMES) is not None:
        firetime_text = read.text(document[FIRETIMES], FIRETIMES)
        if csv_kind(firetime_text) != FIRETIMES:
            raise read.problem(FIRETIMES, "must begin with the header 'Channel,fire time(us)'")
        firing = _rows(firetime_text, FIRETIMES, 1, read)
        if len(firing) != len(angles):
            raise read.problem(FIRETIMES, f"has {len(firing)} channels, the angle correction {len(angles)}")
    earliest = min(values[0] for values in firing.values()) if firing else 0.0
    if firing is not None:
        spread = max(values[0] for values in firing.values()) - earliest
        period_us = 1e6 / (ROTATION_HZ * COLUMNS_PER_ROTATION)
        if not spread < period_us:
            raise read.problem(
                FIRETIMES,
                f"the channels fire over {spread:g} us, not within one column ({period_us:.4g} us at "
                f"{COLUMNS_PER_ROTATION} columns and {ROTATION_HZ:g} Hz, the rotation an import gets)",
            )

    channels = []
    for channel in range(1, len(angles) + 1):
        elevation, azimuth = angles[channel]
        if abs(elevation) > 90.0 or abs(azimuth) > 180.0:
            raise read.problem(
                ANGLES, f"channel {channel}: elevation {elevation!r} or azimuth {azimuth!r} out of range"
            )
        entry: dict[str, object] = {"elevation_deg": elevation, "azimuth_offset_deg": 0.0 - azimuth}
        if firing is not None:
            entry["firing_offset_us"] = firing[channel][0] - earliest
        channels.append(entry)
    keys: dict[str, object] = {
        "name": f"hesai_{len(angles)}ch_calibrated",
        "source": f"Hesai angle correction ({len(angles)} channels)"
        + (" and firetime correction" if firing is not None else "")
        + f"; ranges, noise and physics from the {PRESET} preset",
        "rotation_hz": ROTATION_HZ,
        "columns_per_rotation": COLUMNS_PER_ROTATION,
        "start_azimuth_deg": START_AZIMUTH_DEG,
        "channels": channels,
    }
    return Calibration(vendor="hesai", preset=PRESET, keys=keys)
