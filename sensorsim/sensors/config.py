"""Sensor configs: typed models of what a sensor is, loaded from presets, YAML files or mappings.

Three kinds, told apart by the ``type`` key:

- ``spinning_lidar`` (:class:`SpinningLidarConfig`): a head of channels spinning about the body z axis;
- ``pattern_lidar`` (:class:`PatternLidarConfig`): a non-spinning scan pattern, either the rosette of
  two rotating prisms (Livox) or a plain raster (solid-state);
- ``depth_camera`` (:class:`DepthCameraConfig`): a pinhole camera that measures z-depth.

Every model forbids unknown keys, carries its unit in each field name (``range_max_m``,
``rotation_hz``, ``fov_deg``), rejects NaN and infinity, and is strict about types: a quoted
number in YAML (``"10"``) is an error, not a silent conversion. Configs are frozen.

:func:`load_sensor` is the one entry point for callers (CLI, jobs, HTTP). It never lets a pydantic
traceback out: every problem becomes one :class:`~sensorsim.errors.InvalidInputError` whose
``field`` is the key path in the YAML (``channels[3].elevation_deg``, ``pattern.fov_deg``) and
whose message says what is wrong and with which value.
"""

from __future__ import annotations

import math
import re
import threading
from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import yaml
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    TypeAdapter,
    ValidationError,
    WrapSerializer,
    field_validator,
    model_validator,
)

from sensorsim.errors import InvalidInputError

#: Most rays one scan may have, checked when a config is validated. A BeamSet holds about 90 bytes
#: per ray (three float64 vectors, time, ring, column), so this cap (2**24, a 4096 x 4096 depth
#: image) keeps one scan's rays under about 1.5 GB. Read at validation time, so it may be changed.
MAX_RAYS_PER_SCAN = 1 << 24

#: Largest channel (row) count: ring numbers are uint16, as in the Velodyne point layout.
MAX_RINGS = 65535


class _Problem(ValueError):
    """Raised inside a model validator to name a key below that model (``key`` is relative)."""

    def __init__(self, key: str, message: str):
        self.key = key
        self.message = message
        super().__init__(f"{key}: {message}")


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


def _as_tuple(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


_T = TypeVar("_T")
#: A sequence field: YAML and JSON give lists, a config keeps a tuple, so that frozen is frozen all
#: the way down (a preset is one object shared by every caller of the process, see load_sensor);
#: ``model_dump`` gives a list again, as it was read.
_Tuple = Annotated[
    tuple[_T, ...],
    BeforeValidator(_as_tuple),
    WrapSerializer(lambda value, serialize: list(serialize(value))),
]


def _check_ray_count(count: int, key: str, what: str) -> None:
    if count > MAX_RAYS_PER_SCAN:
        raise _Problem(key, f"{what} = {count} rays per scan, more than MAX_RAYS_PER_SCAN ({MAX_RAYS_PER_SCAN})")


# ---------------------------------------------------------------- LiDAR physics (beam, echoes, detection)

#: Sub-ray counts of the footprint layout: rings k = 0 .. Q - 1 of floor(2 pi k) rays (1 at k = 0),
#: HELIOS++'s counts (physics note 1.2) for Q = 1 .. 5 (see :mod:`sensorsim.sensors.footprint`).
SUBRAY_COUNTS = (1, 7, 19, 37, 62)

#: What ``physics.return_mode`` may be; ``dual`` is the sensor's own dual mode (``physics.dual``).
RETURN_MODES = ("strongest", "first", "last", "dual")

#: The vendors' dual modes: Velodyne strongest + last, Hesai last + strongest, Ouster the two strongest.
DUAL_MODES = ("strongest_last", "last_strongest", "strongest_second")


class DivergenceConfig(_Model):
    """A beam's full 1/e^2 divergence across (``horizontal``, along the head's spin) and along
    (``vertical``, toward the body z axis) the scan direction, milliradians."""

    horizontal: float = Field(ge=0.0, description="full 1/e^2 divergence, horizontal, mrad")
    vertical: float = Field(ge=0.0, description="full 1/e^2 divergence, vertical, mrad")


class DetectionConfig(_Model):
    """The detection model's calibration: the datasheet's "range at reflectivity" figure.

    A Lambertian target of ``reflectivity`` filling the beam head-on at ``range_m`` is detected
    with ``probability``; the detector's threshold gives ``false_alarm_rate`` on noise alone.
    ``extinction_per_m`` is the two-way atmosphere's alpha (0: the clear air datasheets are taken
    in). See :mod:`sensorsim.sensors.detection` for the formulas.
    """

    range_m: float = Field(gt=0.0, description="datasheet range at the reference reflectivity, metres")
    reflectivity: float = Field(gt=0.0, le=1.0, description="reference reflectivity of that figure, 0..1")
    probability: float = Field(default=0.9, gt=0.0, lt=1.0, description="detection probability at that point")
    false_alarm_rate: float = Field(default=1e-4, gt=0.0, lt=0.5, description="threshold's false-alarm probability")
    extinction_per_m: float = Field(default=0.0, ge=0.0, description="atmospheric extinction alpha, 1/m")


def _round_beam(value: Any) -> Any:
    """One number for ``divergence_mrad`` is a round beam: the same both ways."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return value
    if not math.isfinite(value) or value < 0.0:
        raise ValueError(f"must be a finite number >= 0 (a full angle in mrad), got {value!r}")
    return {"horizontal": float(value), "vertical": float(value)}


class PhysicsConfig(_Model):
    """A LiDAR's beam footprint, echoes and detection (off unless ``enabled``; ``ideal`` always
    turns it off). Presets carry their datasheet figures with ``enabled: false``, so that a scan
    of a preset is today's unless asked for more.

    divergence_mrad : full 1/e^2 divergence, one number for a round beam or ``{horizontal,
        vertical}``; needed when ``subrays > 1``.
    subrays : rays that sample the footprint (``SUBRAY_COUNTS``); 1 casts the beam's axis alone.
    echo_separation_m : sub-ray hits closer in range than this merge into one echo.
    return_mode : what the sensor reports per beam (``RETURN_MODES``); ``dual`` needs ``dual``.
    dual : the sensor's dual mode (``DUAL_MODES``), or None when it has none.
    detection : the detection model's calibration, or None for every echo detected.
    range_sigma_snr : ``[[snr, sigma_m], ...]``, the range noise against the detection's SNR
        (log-log interpolated, increasing SNR); None keeps ``range_noise_sigma_m``. Needs ``detection``.
    """

    enabled: bool = True
    divergence_mrad: Annotated[DivergenceConfig | None, BeforeValidator(_round_beam)] = None
    subrays: int = 1
    echo_separation_m: float = Field(default=1.0, gt=0.0, description="minimum range between two echoes, metres")
    return_mode: str = "strongest"
    dual: str | None = None
    detection: DetectionConfig | None = None
    range_sigma_snr: _Tuple[_Tuple[float]] | None = None

    @field_validator("subrays")
    @classmethod
    def _subrays(cls, value: int) -> int:
        if value not in SUBRAY_COUNTS:
            raise ValueError(
                f"must be one of {', '.join(map(str, SUBRAY_COUNTS))} (rings of the footprint), got {value!r}"
            )
        return value

    @field_validator("return_mode")
    @classmethod
    def _return_mode(cls, value: str) -> str:
        if value not in RETURN_MODES:
            raise ValueError(f"must be one of {', '.join(RETURN_MODES)}, got {value!r}")
        return value

    @field_validator("dual")
    @classmethod
    def _dual(cls, value: str | None) -> str | None:
        if value is not None and value not in DUAL_MODES:
            raise ValueError(f"must be one of {', '.join(DUAL_MODES)} (or left out), got {value!r}")
        return value

    @field_validator("range_sigma_snr")
    @classmethod
    def _sigma_table(cls, value: Any) -> Any:
        if value is None:
            return value
        if not value:
            raise ValueError("give at least one [snr, sigma_m] pair")
        for position, pair in enumerate(value):
            if len(pair) != 2 or not pair[0] > 0.0 or not pair[1] > 0.0:
                raise _Problem(f"[{position}]", f"must be [snr > 0, sigma_m > 0], got {list(pair)!r}")
            if position and not pair[0] > value[position - 1][0]:
                raise _Problem(f"[{position}]", f"SNR must increase, got {pair[0]!r} after {value[position - 1][0]!r}")
        return value

    @model_validator(mode="after")
    def _check(self) -> PhysicsConfig:
        if self.subrays > 1 and (self.divergence_mrad is None or self.divergence_pair_mrad == (0.0, 0.0)):
            raise _Problem("subrays", f"{self.subrays} sub-rays need a divergence_mrad above 0")
        if self.return_mode == "dual" and self.dual is None:
            raise _Problem("return_mode", f"'dual' needs the sensor's dual mode: set dual ({', '.join(DUAL_MODES)})")
        if self.range_sigma_snr is not None and self.detection is None:
            raise _Problem("range_sigma_snr", "needs detection (the SNR it is read at)")
        return self

    @property
    def divergence_pair_mrad(self) -> tuple[float, float]:
        """(horizontal, vertical) full divergence, mrad (0, 0 when none is given)."""
        value = self.divergence_mrad
        return (0.0, 0.0) if value is None else (value.horizontal, value.vertical)


# ---------------------------------------------------------------- shared range fields


class _RangeFields(_Model):
    """Range gate, quantisation and the default random effects of a LiDAR (applied by the measurement stage)."""

    range_min_m: float = Field(ge=0.0, description="shortest range the sensor reports, metres")
    range_max_m: float = Field(gt=0.0, description="longest range the sensor reports, metres")
    range_resolution_m: float = Field(
        default=0.0, ge=0.0, description="quantisation step of reported ranges, metres; 0 reports them unquantised"
    )
    range_noise_sigma_m: float = Field(default=0.0, ge=0.0, description="Gaussian range noise, 1 sigma, metres")
    dropout_probability: float = Field(default=0.0, ge=0.0, le=1.0, description="chance that a return is lost")
    physics: PhysicsConfig | None = Field(default=None, description="beam footprint, echoes and detection (off: None)")

    @field_validator("range_max_m")
    @classmethod
    def _max_above_min(cls, value: float, info) -> float:
        low = info.data.get("range_min_m")
        if low is not None and not value > low:
            raise ValueError(f"must be greater than range_min_m ({low!r}), got {value!r}")
        return value


# ---------------------------------------------------------------- spinning LiDAR


class ChannelConfig(_Model):
    """One laser/receiver pair of a spinning head."""

    elevation_deg: float = Field(ge=-90.0, le=90.0, description="angle above the body xy plane, degrees")
    azimuth_offset_deg: float = Field(
        default=0.0,
        ge=-180.0,
        le=180.0,
        description="added to the head angle, counter-clockwise seen from above (toward +y), whatever the spin",
    )
    firing_offset_us: float | None = Field(
        default=None, ge=0.0, description="delay after the column's start at which this channel fires, microseconds"
    )


class SpinningLidarConfig(_RangeFields):
    """A multi-channel LiDAR spinning about the body +z axis (Velodyne, Ouster, Hesai).

    ``channels`` lists one entry per channel (a tuple once loaded), in the order the vendor numbers them (laser
    id); ``ring`` numbers are assigned by elevation, 0 = lowest, whatever that order. One rotation
    is ``columns_per_rotation`` columns (or ``360 / azimuth_resolution_deg``, which must come out a
    whole number); column ``c`` starts at ``c / (columns_per_rotation * rotation_hz)`` seconds and
    each channel fires ``firing_offset_us`` after that (0 when not given). The head angle at a
    beam's firing time is ``start_azimuth_deg`` turned by ``rotation_hz`` in ``spin_direction``;
    azimuth 0 is body +x, and angles are counter-clockwise seen from above (REP 103).
    """

    type: Literal["spinning_lidar"]
    name: str = Field(default="custom", min_length=1)
    source: str | None = None
    channels: _Tuple[ChannelConfig] = Field(min_length=1, max_length=MAX_RINGS)
    columns_per_rotation: int | None = Field(default=None, ge=1)
    azimuth_resolution_deg: float | None = Field(default=None, gt=0.0, le=360.0)
    rotation_hz: float = Field(gt=0.0)
    spin_direction: Literal["clockwise", "counterclockwise"] = "clockwise"
    start_azimuth_deg: float = Field(default=0.0, ge=-360.0, le=360.0)

    @model_validator(mode="after")
    def _check(self) -> SpinningLidarConfig:
        if self.columns_per_rotation is None and self.azimuth_resolution_deg is None:
            raise _Problem("columns_per_rotation", "give columns_per_rotation or azimuth_resolution_deg")
        if self.columns_per_rotation is not None and self.azimuth_resolution_deg is not None:
            raise _Problem(
                "azimuth_resolution_deg",
                f"give columns_per_rotation ({self.columns_per_rotation}) or azimuth_resolution_deg "
                f"({self.azimuth_resolution_deg!r}), not both",
            )
        if self.azimuth_resolution_deg is not None:
            columns = 360.0 / self.azimuth_resolution_deg
            if not columns <= MAX_RAYS_PER_SCAN:  # infinite too, for a subnormal resolution
                raise _Problem(
                    "azimuth_resolution_deg",
                    f"360 / {self.azimuth_resolution_deg!r} = {columns:.6g} columns, more rays per scan than "
                    f"MAX_RAYS_PER_SCAN ({MAX_RAYS_PER_SCAN})",
                )
            if abs(columns - round(columns)) > 1e-6 * columns:
                raise _Problem(
                    "azimuth_resolution_deg",
                    f"360 / {self.azimuth_resolution_deg!r} = {columns:.6g} is not a whole number of columns; "
                    "give columns_per_rotation instead",
                )
        key = "columns_per_rotation" if self.columns_per_rotation is not None else "azimuth_resolution_deg"
        _check_ray_count(self.ray_count, key, f"{len(self.channels)} channels x {self.columns} columns")
        period_us = 1e6 * self.column_period_s
        for index, channel in enumerate(self.channels):
            if channel.firing_offset_us is not None and not channel.firing_offset_us < period_us:
                raise _Problem(
                    f"channels[{index}].firing_offset_us",
                    f"{channel.firing_offset_us!r} us is not shorter than one column period "
                    f"({period_us:.6g} us at {self.columns} columns and {self.rotation_hz!r} Hz)",
                )
        return self

    @property
    def columns(self) -> int:
        """Columns (firing cycles) per rotation."""
        if self.columns_per_rotation is not None:
            return self.columns_per_rotation
        assert self.azimuth_resolution_deg is not None, "the validator asks for one of the two"
        return int(round(360.0 / self.azimuth_resolution_deg))

    @property
    def column_period_s(self) -> float:
        return 1.0 / (self.columns * self.rotation_hz)

    @property
    def scan_duration_s(self) -> float:
        """One rotation."""
        return 1.0 / self.rotation_hz

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns) of the range image: one row per channel."""
        return (len(self.channels), self.columns)

    @property
    def ray_count(self) -> int:
        return len(self.channels) * self.columns


# ---------------------------------------------------------------- pattern LiDAR


class RosettePattern(_Model):
    """Two wedge prisms rotating in front of one beam (a Risley pair), as in Livox's Mid series.

    Each prism deflects the beam by ``fov_deg / 4`` toward its own rotating angle
    ``2 pi f_i t + phase_i``; to first order the two deflections add as vectors, so the beam
    sweeps a rosette that fills a cone of full angle ``fov_deg`` around body +x. Frequencies of
    opposite sign are counter-rotating prisms; their angles run on absolute time, so scans that
    follow one another continue the pattern rather than repeat it.
    """

    kind: Literal["rosette"]
    rotor_frequencies_hz: _Tuple[float] = Field(min_length=2, max_length=2)
    rotor_phases_deg: _Tuple[float] = Field(default=(0.0, 0.0), min_length=2, max_length=2)
    points_per_second: float = Field(gt=0.0)
    fov_deg: float = Field(gt=0.0, lt=180.0, description="full angle of the circular field of view")

    @field_validator("rotor_frequencies_hz")
    @classmethod
    def _frequencies(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if any(f == 0.0 for f in value):
            raise ValueError(f"both prisms must rotate (non-zero frequencies), got {list(value)!r}")
        if value[0] == value[1]:
            raise ValueError(f"prisms turning together at one rate trace a single point, got {list(value)!r}")
        return value


class RasterPattern(_Model):
    """A solid-state raster: ``rows`` x ``columns`` beams at the centres of an even angular grid.

    Row 0 is the top (elevation ``+v_fov_deg/2`` side), column 0 the left (``+y``, azimuth
    ``+h_fov_deg/2`` side). Beams fire row by row, left to right, evenly over ``scan_duration_s``
    (0: all at once, as a flash LiDAR).
    """

    kind: Literal["raster"]
    h_fov_deg: float = Field(gt=0.0, le=360.0)
    v_fov_deg: float = Field(gt=0.0, le=180.0)
    rows: int = Field(ge=1, le=MAX_RINGS)
    columns: int = Field(ge=1)


class PatternLidarConfig(_RangeFields):
    """A LiDAR that scans a fixed or non-repetitive pattern around body +x instead of spinning."""

    type: Literal["pattern_lidar"]
    name: str = Field(default="custom", min_length=1)
    source: str | None = None
    pattern: Annotated[RosettePattern | RasterPattern, Field(discriminator="kind")]
    scan_duration_s: float = Field(ge=0.0, description="time one scan (one frame) takes")

    @model_validator(mode="after")
    def _check(self) -> PatternLidarConfig:
        pattern = self.pattern
        if isinstance(pattern, RosettePattern):
            if not self.scan_duration_s > 0.0:
                raise _Problem(
                    "scan_duration_s", f"a rosette scan needs a positive duration, got {self.scan_duration_s!r}"
                )
            count = pattern.points_per_second * self.scan_duration_s
            if round(count) < 1:
                raise _Problem(
                    "pattern.points_per_second",
                    f"{pattern.points_per_second!r} points/s over {self.scan_duration_s!r} s is less than one point",
                )
            _check_ray_count(
                int(round(count)),
                "pattern.points_per_second",
                f"{pattern.points_per_second!r} points/s x {self.scan_duration_s!r} s",
            )
        else:
            _check_ray_count(self.ray_count, "pattern.columns", f"{pattern.rows} rows x {pattern.columns} columns")
        return self

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns): a raster's grid, or (1, points) for a rosette."""
        if isinstance(self.pattern, RosettePattern):
            return (1, int(round(self.pattern.points_per_second * self.scan_duration_s)))
        return (self.pattern.rows, self.pattern.columns)

    @property
    def ray_count(self) -> int:
        rows, columns = self.shape
        return rows * columns


# ---------------------------------------------------------------- depth camera


class DepthCameraConfig(_Model):
    """A pinhole depth camera looking along body +x (image u to the right = -y, v down = -z).

    Intrinsics are either all four of ``fx_px, fy_px, cx_px, cy_px`` (pixel centres at integer
    coordinates, as OpenCV and ROS CameraInfo have them) or ``hfov_deg`` (edge to edge of the image),
    with ``vfov_deg`` for non-square pixels (square pixels when left out) and the principal point
    at the image centre, ``((width - 1) / 2, (height - 1) / 2)``.

    Depth is z-depth, the distance along the optical axis. The optional axial noise has standard
    deviation ``axial_noise_c0_m + axial_noise_c1 * z + axial_noise_c2_per_m * z**2``.
    """

    type: Literal["depth_camera"]
    name: str = Field(default="custom", min_length=1)
    source: str | None = None
    width_px: int = Field(ge=1, le=MAX_RINGS)
    height_px: int = Field(ge=1, le=MAX_RINGS)
    fx_px: float | None = Field(default=None, gt=0.0)
    fy_px: float | None = Field(default=None, gt=0.0)
    cx_px: float | None = None
    cy_px: float | None = None
    hfov_deg: float | None = Field(default=None, gt=0.0, lt=180.0)
    vfov_deg: float | None = Field(default=None, gt=0.0, lt=180.0)
    depth_min_m: float = Field(ge=0.0)
    depth_max_m: float = Field(gt=0.0)
    axial_noise_c0_m: float = Field(default=0.0, ge=0.0)
    axial_noise_c1: float = Field(default=0.0, ge=0.0)
    axial_noise_c2_per_m: float = Field(default=0.0, ge=0.0)
    dropout_probability: float = Field(default=0.0, ge=0.0, le=1.0)

    @field_validator("depth_max_m")
    @classmethod
    def _max_above_min(cls, value: float, info) -> float:
        low = info.data.get("depth_min_m")
        if low is not None and not value > low:
            raise ValueError(f"must be greater than depth_min_m ({low!r}), got {value!r}")
        return value

    @model_validator(mode="after")
    def _check(self) -> DepthCameraConfig:
        pinhole = {"fx_px": self.fx_px, "fy_px": self.fy_px, "cx_px": self.cx_px, "cy_px": self.cy_px}
        given = [key for key, value in pinhole.items() if value is not None]
        if self.hfov_deg is not None and given:
            raise _Problem(
                "hfov_deg", f"give hfov_deg or fx_px/fy_px/cx_px/cy_px, not both (also given: {', '.join(given)})"
            )
        if self.hfov_deg is None:
            if self.vfov_deg is not None:
                raise _Problem("vfov_deg", "vfov_deg needs hfov_deg")
            if not given:
                raise _Problem("fx_px", "give fx_px, fy_px, cx_px and cy_px, or hfov_deg")
            missing = [key for key, value in pinhole.items() if value is None]
            if missing:
                raise _Problem(missing[0], f"fx_px, fy_px, cx_px and cy_px go together; {', '.join(missing)} missing")
        _check_ray_count(self.ray_count, "width_px", f"{self.width_px} x {self.height_px} pixels")
        fx, fy, _, _ = self.intrinsics
        fx_key = "hfov_deg" if self.hfov_deg is not None else "fx_px"
        fy_key = "vfov_deg" if self.vfov_deg is not None else fx_key if self.hfov_deg is not None else "fy_px"
        for key, focal, size in ((fx_key, fx, self.width_px), (fy_key, fy, self.height_px)):
            # a field of view of 1e-320 degrees: tan() underflows, and no pixel would have a ray
            if not (focal > 0.0 and math.isfinite(focal) and math.isfinite(size / focal)):
                raise _Problem(key, f"gives a focal length of {focal!r} px, with which no pixel has a finite ray")
        return self

    @property
    def intrinsics(self) -> tuple[float, float, float, float]:
        """(fx, fy, cx, cy) in pixels, whichever way they were given."""
        if self.hfov_deg is None:
            fx_px, fy_px, cx_px, cy_px = self.fx_px, self.fy_px, self.cx_px, self.cy_px
            assert fx_px is not None and fy_px is not None and cx_px is not None and cy_px is not None, "validated"
            return (fx_px, fy_px, cx_px, cy_px)
        fx = _focal_px(self.width_px, self.hfov_deg)
        fy = fx if self.vfov_deg is None else _focal_px(self.height_px, self.vfov_deg)
        return (fx, fy, 0.5 * (self.width_px - 1), 0.5 * (self.height_px - 1))

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns) = (height, width)."""
        return (self.height_px, self.width_px)

    @property
    def ray_count(self) -> int:
        return self.width_px * self.height_px


def _focal_px(size_px: int, fov_deg: float) -> float:
    """The focal length of a field of view edge to edge over ``size_px`` (inf when tan underflows)."""
    half = math.tan(math.radians(fov_deg) / 2.0)
    return 0.5 * size_px / half if half > 0.0 else math.inf


# ---------------------------------------------------------------- loading

SensorConfig = Annotated[SpinningLidarConfig | PatternLidarConfig | DepthCameraConfig, Field(discriminator="type")]
_ADAPTER: TypeAdapter = TypeAdapter(SensorConfig)
_CONFIG_TYPES = (SpinningLidarConfig, PatternLidarConfig, DepthCameraConfig)
_TAG_KEYS = ("type", "kind")


def presets_dir() -> Path:
    """The folder of sensor presets: inside the installed package, else ``configs/sensors`` of the checkout."""
    package = Path(__file__).resolve().parents[1]
    installed = package / "configs" / "sensors"
    if installed.is_dir():
        return installed
    return package.parent / "configs" / "sensors"


def list_presets() -> list[str]:
    """Names of the sensor presets (file names without ``.yaml``), sorted."""
    folder = presets_dir()
    if not folder.is_dir():
        return []
    return sorted(path.stem for path in folder.glob("*.yaml"))


def load_sensor(spec: Any) -> SpinningLidarConfig | PatternLidarConfig | DepthCameraConfig:
    """A validated sensor config from a preset name, a YAML file, a mapping, or a config (returned as is).

    A ``str`` that ends in ``.yaml``/``.yml`` or contains a path separator is a file path; any other
    ``str`` is a preset name. Raises :class:`InvalidInputError` naming the key path on any problem.
    A preset is parsed once per process (again if its file changes): the same name gives the same
    (frozen) config object, whose rays ``make_beams`` can then reuse.
    """
    if isinstance(spec, _CONFIG_TYPES):
        return spec
    if isinstance(spec, Mapping):
        return validate_sensor(spec)
    if isinstance(spec, Path):
        return _load_file(spec)
    if isinstance(spec, str):
        if spec.endswith((".yaml", ".yml")) or "/" in spec or "\\" in spec:
            return _load_file(Path(spec))
        return _load_preset(spec)
    raise InvalidInputError(
        "sensor", f"must be a preset name, a YAML file path or a mapping, got {type(spec).__name__}"
    )


def validate_sensor(data: Any, *, origin: str | None = None):
    """Validate a mapping (parsed YAML or JSON) as a sensor config; ``origin`` names its file in messages."""
    if not isinstance(data, Mapping):
        where = f" in {origin}" if origin else ""
        raise InvalidInputError(
            "sensor", f"a sensor config must be a mapping of keys{where}, got {type(data).__name__}"
        )
    data = dict(data)
    try:
        return _ADAPTER.validate_python(data)
    except ValidationError as error:
        raise invalid_input(error, data, origin) from None


def read_yaml(path: Path) -> Any:
    """Parse one YAML file strictly: duplicate keys are an error, ``1e-3`` is a float (not a string)."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InvalidInputError("sensor", f"no such file: {path}") from None
    except OSError as error:
        raise InvalidInputError("sensor", f"cannot read {path}: {error.strerror or error}") from None
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except _DuplicateKey as error:
        raise InvalidInputError(error.key, f"appears twice ({path.name}, line {error.line})") from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f", line {mark.line + 1} column {mark.column + 1}" if mark is not None else ""
        problem = getattr(error, "problem", None) or str(error).splitlines()[0]
        raise InvalidInputError("sensor", f"{path.name} is not valid YAML{where}: {problem}") from None


def _load_file(path: Path):
    return validate_sensor(read_yaml(path), origin=path.name)


#: preset file -> ((mtime_ns, size) when parsed, its config): configs are frozen, so one parse
#: serves every later load (PyYAML's pure-Python parser is slow next to a scan; docs/decisions.md)
_presets: dict[Path, tuple[tuple[int, int], Any]] = {}
_presets_lock = threading.Lock()


def _load_preset(name: str):
    path = presets_dir() / f"{name}.yaml"
    try:
        stat = path.stat()
    except OSError:
        stat = None
    if stat is None or not path.is_file():
        known = ", ".join(list_presets()) or "none found"
        raise InvalidInputError("sensor", f"unknown preset {name!r} (presets: {known}; or give a path to a .yaml file)")
    stamp = (stat.st_mtime_ns, stat.st_size)
    with _presets_lock:
        parsed = _presets.get(path)
    if parsed is not None and parsed[0] == stamp:
        return parsed[1]
    config = _load_file(path)
    with _presets_lock:
        _presets[path] = (stamp, config)
    return config


# ---------------------------------------------------------------- pydantic errors -> InvalidInputError


#: How pydantic names the members of a plain union in an error location (they are not keys of the data).
_UNION_MEMBER = re.compile(r"^(str|int|float|bool|none|.*\[.*\].*)$")


def invalid_input(
    error: ValidationError, data: Any, origin: str | None = None, *, root: str = "sensor"
) -> InvalidInputError:
    """A pydantic ``ValidationError`` of ``data`` as one line: the key path of the problem (``root``
    for the whole value) and what is wrong, with the file ``origin`` if given. A plain union (a
    preset name or a mapping, say) reports one problem per member: the one that got furthest into
    the value (the longest location) matches what was written, and the other members' problems
    are not counted among the "more problems". Used for sensor configs and for job files alike."""
    problems = error.errors(include_url=False)
    first = max(problems, key=lambda problem: len(problem["loc"]))
    key = _key_path(first["loc"], data, root)
    kind = first["type"]
    context = first.get("ctx") or {}
    cause = context.get("error")
    if isinstance(cause, _Problem):
        key = _join(key, cause.key, root)
        message = cause.message
    elif isinstance(cause, ValueError):
        message = str(cause)
    elif kind in ("union_tag_invalid", "union_tag_not_found"):
        tag = str(context.get("discriminator", "'type'")).strip("'")
        key = _join(key, tag, root)
        if kind == "union_tag_not_found":
            expected = context.get("expected_tags", _expected_tags(tag))
            message = f"is missing; it says which kind of config this is ({expected})"
        else:
            message = f"{context.get('tag')!r} is not one of {context.get('expected_tags')}"
    elif kind == "missing":
        message = "is required but missing"
    elif kind == "extra_forbidden":
        message = "is not a known key here (check the spelling and the unit in the name)"
    else:
        message = first["msg"]
        if message.startswith("Input should"):
            message = message[len("Input ") :]
        value = first.get("input")
        if not isinstance(value, (Mapping, list)):
            message = f"{message}, got {value!r}"
    if origin:
        message = f"{message} ({origin})"
    chosen = _union_site(first["loc"])
    others = {_union_site(problem["loc"]) or (k,) for k, problem in enumerate(problems) if problem is not first}
    others.discard(chosen)  # the other members of the union the chosen problem went through
    if others:
        message = f"{message} [and {len(others)} more problem{'s' if len(others) > 1 else ''}]"
    return InvalidInputError(key, message)


def _union_site(loc: tuple) -> tuple | None:
    """The location of the plain union ``loc`` goes through (its members' problems are all one
    value tried as several types: one problem of what was written), or None."""
    for depth, item in enumerate(loc):
        if isinstance(item, str) and _UNION_MEMBER.match(item):
            return ("union", *loc[:depth])
    return None


def _expected_tags(tag: str) -> str:
    if tag == "type":
        return "spinning_lidar, pattern_lidar, depth_camera"
    return "rosette, raster"


def _key_path(loc: tuple, data: Any, root: str) -> str:
    """pydantic's error location as a key path in the data; the names pydantic gives union members
    (a discriminated union's tag value, a plain union's member type) left out."""
    key = ""
    node = data
    for item in loc:
        if isinstance(node, Mapping) and item in node:
            key = _join(key, str(item), root)
            node = node[item]
            continue
        if isinstance(item, int):
            key += f"[{item}]"
            node = node[item] if isinstance(node, list) and 0 <= item < len(node) else None
            continue
        if isinstance(node, Mapping) and any(node.get(tag) == item for tag in _TAG_KEYS):
            continue  # the tag pydantic inserts for the member of a discriminated union
        if _UNION_MEMBER.match(str(item)):
            continue  # the member of a plain union
        key = _join(key, str(item), root)  # a missing key
        node = None
    return key or root


def _join(base: str, key: str, root: str = "sensor") -> str:
    if not base or base == root:
        return key
    return f"{base}{key}" if key.startswith("[") else f"{base}.{key}"


# ---------------------------------------------------------------- strict YAML


class _DuplicateKey(yaml.YAMLError):
    def __init__(self, key: str, line: int):
        super().__init__(f"duplicate key {key!r}")
        self.key = key
        self.line = line


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that rejects duplicate keys and reads YAML 1.2 floats such as ``1e-3``."""

    def construct_mapping(self, node, deep=False):
        seen: set = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise _DuplicateKey(str(key), key_node.start_mark.line + 1)
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


# PyYAML follows YAML 1.1, where a float needs a dot: "1e-3" would load as a string. Every other
# implicit resolver is kept; only the float pattern is widened to YAML 1.2's.
_StrictLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:float"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}
_StrictLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
            |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
            |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
            |[-+]?\.(?:inf|Inf|INF)
            |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)
