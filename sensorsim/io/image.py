"""Range and depth images: a float32 (H, W) array, named extra channels, and ``ImageMeta``.

A range image has one row per LiDAR channel and one column per azimuth step; its values are
ranges along the beam. A depth image is a pinhole camera's; its values are z-depth (distance
along the optical axis, not along the ray). Both are in metres, with NaN where there is no
measurement (``+-inf`` is turned into NaN here, so a raw ``t_hit`` can be passed).

:func:`depth_16uc1` gives a depth image as ROS's 16UC1 (REP 118): uint16 millimetres, 0 where
there is no measurement; the PNG writer (:mod:`sensorsim.io.png`) stores that.

Extra channels have the image's shape: floating ones are stored as float32 (float16 stays
half), unsigned integers as uint32 and signed ones (ids, -1 for none) as int32, when their
values fit.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import finite_vector, unit_quaternion

KINDS = ("range", "depth")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.]*")


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in pixels: focal lengths fx, fy and principal point cx, cy."""

    fx: float
    fy: float
    cx: float
    cy: float

    def __post_init__(self) -> None:
        for name in ("fx", "fy", "cx", "cy"):
            value = float(getattr(self, name))
            if not math.isfinite(value) or (name in ("fx", "fy") and value <= 0.0):
                rule = "finite and positive" if name in ("fx", "fy") else "finite"
                raise InvalidInputError(f"meta.intrinsics.{name}", f"must be {rule}, got {value}")
            object.__setattr__(self, name, value)


@dataclass(frozen=True)
class ImageMeta:
    """What an image's pixels do not say.

    kind : "range" (LiDAR rows x azimuth columns, range along the beam) or "depth" (z-depth).
    sensor, scan_start_s, position, orientation : as in ``CloudMeta`` (pose of the sensor in the
        world at the start of the scan or frame; quaternion x, y, z, w).
    intrinsics : required for a depth image, ``None`` for a range image.
    units : of the values, always "m".
    """

    kind: str
    sensor: str = ""
    scan_start_s: float = 0.0
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    intrinsics: Intrinsics | None = None
    units: str = "m"

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise InvalidInputError("meta.kind", f"must be one of {', '.join(KINDS)}, got {self.kind!r}")
        if self.kind == "depth" and self.intrinsics is None:
            raise InvalidInputError("meta.intrinsics", "a depth image needs fx, fy, cx, cy")
        if self.units != "m":
            raise InvalidInputError("meta.units", f"must be 'm', got {self.units!r}")
        if not math.isfinite(self.scan_start_s):
            raise InvalidInputError("meta.scan_start_s", f"must be finite, got {self.scan_start_s}")
        object.__setattr__(self, "scan_start_s", float(self.scan_start_s))
        object.__setattr__(self, "position", finite_vector("meta.position", self.position, 3))
        object.__setattr__(self, "orientation", unit_quaternion("meta.orientation", self.orientation))


@dataclass(frozen=True)
class SensorImage:
    """An image with its channels and metadata, checked and converted on construction.

    values : (H, W) float32 metres, NaN where invalid. channels : name -> (H, W) array.
    """

    values: np.ndarray
    meta: ImageMeta
    channels: Mapping[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.meta, ImageMeta):
            raise InvalidInputError("meta", f"must be an ImageMeta, got {type(self.meta).__name__}")
        values = np.asarray(self.values)
        if values.ndim != 2:
            raise InvalidInputError("image", f"must have shape (H, W), got {values.shape}")
        if values.dtype.kind not in "fiu":
            raise InvalidInputError("image", f"must hold real numbers, got dtype {values.dtype}")
        values = values.astype(np.float32)  # a copy: the caller's array is left alone
        values[np.isinf(values)] = np.nan
        channels = {}
        for name, channel in dict(self.channels or {}).items():
            if not isinstance(name, str) or not _NAME.fullmatch(name) or name == "Z":
                raise InvalidInputError(f"channels.{name}", "a channel name must be letters, digits, _ and . (not Z)")
            channel = np.asarray(channel)
            if channel.shape != values.shape:
                raise InvalidInputError(
                    f"channels.{name}", f"must have the image's shape {values.shape}, got {channel.shape}"
                )
            channels[name] = _channel(name, channel)
        object.__setattr__(self, "values", values)
        object.__setattr__(self, "channels", channels)

    @property
    def shape(self) -> tuple[int, int]:
        return self.values.shape


def _channel(name: str, channel: np.ndarray) -> np.ndarray:
    if channel.dtype == np.float16:
        return np.ascontiguousarray(channel)
    if channel.dtype.kind == "f":
        return np.ascontiguousarray(channel, dtype=np.float32)
    if channel.dtype.kind in "iu":
        target = np.dtype(np.uint32 if channel.dtype.kind == "u" else np.int32)
        limits = np.iinfo(target)
        if channel.size and (channel.min() < limits.min or channel.max() > limits.max):
            raise InvalidInputError(f"channels.{name}", f"values must fit in {target.name}")
        return np.ascontiguousarray(channel, dtype=target)
    raise InvalidInputError(f"channels.{name}", f"must hold floats or integers, got dtype {channel.dtype}")


class RangeImage(SensorImage):
    """A LiDAR range image (``meta.kind == "range"``)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.meta.kind != "range":
            raise InvalidInputError("meta.kind", f"a RangeImage has kind 'range', got {self.meta.kind!r}")


class DepthImage(SensorImage):
    """A depth camera's z-depth image (``meta.kind == "depth"``, intrinsics given)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.meta.kind != "depth":
            raise InvalidInputError("meta.kind", f"a DepthImage has kind 'depth', got {self.meta.kind!r}")


#: Largest depth 16UC1 holds, metres (65535 mm); farther is written 0, as no measurement.
MAX_16UC1_M = 65.535


def depth_16uc1(image: SensorImage) -> np.ndarray:
    """(H, W) uint16 millimetres of ``image`` (REP 118's 16UC1): rounded to the nearest mm, 0 where
    the image has NaN, a value <= 0 (or rounding to 0 mm) or one beyond ``MAX_16UC1_M``."""
    values = np.asarray(image.values, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        millimetres = np.round(values * 1000.0)
        valid = np.isfinite(millimetres) & (millimetres > 0.0) & (millimetres <= 65535.0)
    return np.where(valid, millimetres, 0.0).astype(np.uint16)
