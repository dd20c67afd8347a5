"""Reading a vendor document's values: keys that must be there, numbers that must be numbers.

Every importer reads its file through these, so that a missing or malformed value is refused
the same way everywhere: one :class:`~sensorsim.errors.InvalidInputError` whose field is the
key path in the vendor's own document (``beam_intrinsics.beam_altitude_angles``,
``lasers[3].vert_correction``) and whose message names the file.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from sensorsim.errors import InvalidInputError


@dataclass(frozen=True)
class Calibration:
    """A vendor file read as sensor config keys.

    vendor : "ouster", "velodyne" or "hesai". preset : the preset (``configs/sensors``) whose other
    keys the sensor keeps: ranges, noise, physics, which no calibration file holds. keys : the
    config keys the file sets (channels, columns, rotation, name, source, ...); they replace the
    preset's.
    """

    vendor: str
    preset: str
    keys: Mapping[str, object]


class Reader:
    """Values of one parsed document, each checked; ``origin`` (a file name) goes into messages."""

    def __init__(self, origin: str | None):
        self.origin = origin

    def problem(self, key: str, message: str) -> InvalidInputError:
        where = f" ({self.origin})" if self.origin else ""
        return InvalidInputError(key, f"{message}{where}")

    def get(self, mapping: object, name: str, key: str) -> object:
        """``mapping[name]``, refused as missing (``key`` is its full path) when absent."""
        if not isinstance(mapping, Mapping):
            parent = key.rsplit(".", 1)[0] if "." in key else "sensor"
            raise self.problem(parent, f"must be a mapping of keys, got {type(mapping).__name__}")
        if name not in mapping:
            raise self.problem(key, "is required but missing")
        return mapping[name]

    def number(self, value: object, key: str) -> float:
        """A finite number (not a bool, not a quoted number)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.problem(key, f"must be a number, got {value!r}")
        if not math.isfinite(value):
            raise self.problem(key, f"must be finite, got {value!r}")
        return float(value)

    def integer(self, value: object, key: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.problem(key, f"must be a whole number, got {value!r}")
        return value

    def numbers(self, value: object, key: str, count: int | None = None) -> list[float]:
        """A list of finite numbers (of ``count`` entries when given)."""
        if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
            raise self.problem(key, f"must be a list of numbers, got {type(value).__name__}")
        if count is not None and len(value) != count:
            raise self.problem(key, f"must have {count} entries, got {len(value)}")
        if not value:
            raise self.problem(key, "must not be empty")
        return [self.number(item, f"{key}[{index}]") for index, item in enumerate(value)]

    def text(self, value: object, key: str) -> str:
        if not isinstance(value, str):
            raise self.problem(key, f"must be text, got {type(value).__name__}")
        return value
