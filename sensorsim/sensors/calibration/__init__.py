"""Vendor calibration files as sensors, told apart by their content.

- Ouster sensor metadata, legacy and current layouts (:mod:`.ouster`);
- a Velodyne calibration in the ROS driver's db.yaml form (:mod:`.velodyne`);
- a Hesai angle-correction CSV, with its firetime CSV where given (:mod:`.hesai`).

:func:`calibration_of` reads a parsed document (a mapping: JSON, YAML, or the Hesai mapping of
CSV texts) and gives its :class:`Calibration`, the config keys the file sets and the preset that
supplies the rest, or None when the document is not a vendor's (a sensorsim config).
:func:`parse_text` reads a file's text when it is JSON or a Hesai CSV (None: YAML, for the
config loader's strict YAML reader). :func:`sensorsim.sensors.config.load_sensor` puts the two
together, so a calibration loads wherever a config does (``--sensor FILE``, a job's ``sensor:``,
the HTTP API's inline ``sensor``). Nothing here imports the config models: the keys are plain
data, validated by the config like any YAML file.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

from sensorsim.errors import InvalidInputError
from sensorsim.sensors.calibration.document import Calibration
from sensorsim.sensors.calibration.hesai import ANGLES, FIRETIMES, csv_kind, hesai_calibration, is_hesai
from sensorsim.sensors.calibration.ouster import is_ouster, ouster_calibration
from sensorsim.sensors.calibration.velodyne import is_velodyne, velodyne_calibration

__all__ = ["Calibration", "calibration_of", "parse_text"]


def calibration_of(document: Mapping, origin: str | None = None) -> Calibration | None:
    """The calibration a vendor document holds, or None for a document that is no vendor's (one
    with a ``type`` key is a sensorsim config). InvalidInputError naming the vendor's key for a
    vendor document that is incomplete or malformed."""
    if "type" in document:
        return None
    if is_hesai(document):
        return hesai_calibration(document, origin)
    if is_velodyne(document):
        return velodyne_calibration(document, origin)
    if is_ouster(document):
        return ouster_calibration(document, origin)
    return None


def parse_text(text: str, origin: str) -> object | None:
    """A file's document when its text is JSON (an Ouster metadata file) or a Hesai CSV (as the
    mapping ``{hesai_angle_correction_csv: text}``); None for anything else (YAML, which JSON that
    does not parse is then read as, so that its error says where it breaks)."""
    kind = csv_kind(text)
    if kind == ANGLES:
        return {ANGLES: text}
    if kind == FIRETIMES:
        raise InvalidInputError(
            "sensor",
            f"{origin} is a Hesai firetime CSV, which is not a sensor alone: give the angle-correction CSV, "
            f"or a mapping {{{ANGLES}: ..., {FIRETIMES}: ...}} with both texts",
        )
    if text.lstrip("\ufeff \t\r\n").startswith("{"):
        try:
            return json.loads(text.lstrip("\ufeff"))
        except json.JSONDecodeError:
            return None  # a YAML flow mapping, or broken: the YAML reader says which, and where
    return None
