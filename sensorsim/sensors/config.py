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
from sensorsim.sensors.calibration import Calibration, calibration_of, parse_text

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


#: A ROS frame name (``frame_id``): words of letters, digits and _, joined by / (no leading /, which tf2 refuses).
FRAME_ID_PATTERN = r"^[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*$"

#: ``frame_id`` of every sensor config: the ROS frame its points and images are in (None: its name).
FrameId = Annotated[
    str | None,
    Field(
        default=None,
        pattern=FRAME_ID_PATTERN,
        description="ROS frame of its messages (PointCloud2, Image, /tf); default: the sensor's name made a ROS name",
    ),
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
    wavelength_nm : the laser's wavelength, at which materials' reflectances are read
        (:mod:`sensorsim.sensors.materials`; also with physics off).
    """

    enabled: bool = True
    divergence_mrad: Annotated[DivergenceConfig | None, BeforeValidator(_round_beam)] = None
    subrays: int = 1
    echo_separation_m: float = Field(default=1.0, gt=0.0, description="minimum range between two echoes, metres")
    return_mode: str = "strongest"
    dual: str | None = None
    detection: DetectionConfig | None = None
    range_sigma_snr: _Tuple[_Tuple[float]] | None = None
    wavelength_nm: float = Field(default=905.0, gt=0.0, le=20000.0, description="laser wavelength, nm")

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
    origin_m: _Tuple[float] | None = Field(
        default=None,
        description="where the beam starts, metres, in the head's frame at head angle 0 (it turns with the head); "
        "left out: the body origin",
    )

    @field_validator("origin_m")
    @classmethod
    def _origin(cls, value: tuple[float, ...] | None) -> tuple[float, ...] | None:
        if value is not None and len(value) != 3:
            raise ValueError(f"must be [x, y, z] in metres, got {list(value)!r}")
        return value


class SpinningLidarConfig(_RangeFields):
    """A multi-channel LiDAR spinning about the body +z axis (Velodyne, Ouster, Hesai).

    ``channels`` lists one entry per channel (a tuple once loaded), in the order the vendor numbers them (laser
    id); ``ring`` numbers are assigned by elevation, 0 = lowest, whatever that order. One rotation
    is ``columns_per_rotation`` columns (or ``360 / azimuth_resolution_deg``, which must come out a
    whole number); column ``c`` starts at ``c / (columns_per_rotation * rotation_hz)`` seconds and
    each channel fires ``firing_offset_us`` after that (0 when not given). The head angle at a
    beam's firing time is ``start_azimuth_deg`` turned by ``rotation_hz`` in ``spin_direction``;
    azimuth 0 is body +x, and angles are counter-clockwise seen from above (REP 103).

    A channel with ``origin_m`` starts its beam there instead of at the body origin: a point fixed
    in the spinning head, given at head angle 0 and turned with the head (a vendor calibration's
    beam origin, see :mod:`sensorsim.sensors.calibration`). ``column_window`` fires only the columns
    ``first .. last`` of each rotation (Ouster's column window), at their own times.
    """

    type: Literal["spinning_lidar"]
    name: str = Field(default="custom", min_length=1)
    source: str | None = None
    frame_id: FrameId = None
    channels: _Tuple[ChannelConfig] = Field(min_length=1, max_length=MAX_RINGS)
    columns_per_rotation: int | None = Field(default=None, ge=1)
    azimuth_resolution_deg: float | None = Field(default=None, gt=0.0, le=360.0)
    rotation_hz: float = Field(gt=0.0)
    spin_direction: Literal["clockwise", "counterclockwise"] = "clockwise"
    start_azimuth_deg: float = Field(default=0.0, ge=-360.0, le=360.0)
    column_window: _Tuple[int] | None = Field(
        default=None,
        description="[first, last] column fired (inclusive; last < first wraps past column 0); left out: all",
    )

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
        if self.column_window is not None:
            window = self.column_window
            if len(window) != 2 or not all(0 <= column < self.columns for column in window):
                raise _Problem(
                    "column_window",
                    f"must be [first, last], each a column 0..{self.columns - 1}, got {list(window)!r}",
                )
        _check_ray_count(self.ray_count, key, f"{len(self.channels)} channels x {self.fired_columns} columns")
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
    def fired_columns(self) -> int:
        """Columns fired per rotation: the column window's, or every column."""
        if self.column_window is None:
            return self.columns
        first, last = self.column_window
        return (last - first) % self.columns + 1

    @property
    def column_period_s(self) -> float:
        return 1.0 / (self.columns * self.rotation_hz)

    @property
    def scan_duration_s(self) -> float:
        """One rotation."""
        return 1.0 / self.rotation_hz

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns) of the range image: one row per channel, one column per fired column."""
        return (len(self.channels), self.fired_columns)

    @property
    def ray_count(self) -> int:
        return len(self.channels) * self.fired_columns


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
    frame_id: FrameId = None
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
            if not count <= MAX_RAYS_PER_SCAN:  # inf too (1e308 points/s over 10 s), which round() cannot take
                raise _Problem(
                    "pattern.points_per_second",
                    f"{pattern.points_per_second!r} points/s x {self.scan_duration_s!r} s = {count:.6g} rays per scan, "
                    f"more than MAX_RAYS_PER_SCAN ({MAX_RAYS_PER_SCAN})",
                )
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


class _PrincipleConfig(_Model):
    """What every principle model has: ``enabled`` (presets carry their datasheet figures with
    ``enabled: false``, so that a scan of a preset is today's unless asked for more)."""

    enabled: bool = True


class ActiveStereoConfig(_PrincipleConfig):
    """Active stereo (Intel RealSense D4xx): depth from the disparity ``d = f B / Z`` between the
    left imager (the depth image's) and a second one ``baseline_m`` to its right, with the noise in
    the disparity (see :mod:`sensorsim.sensors.depth_models.stereo`)."""

    kind: Literal["active_stereo"]
    baseline_m: float = Field(gt=0.0, description="distance between the two imagers, metres")
    subpixel_px: float = Field(default=0.08, ge=0.0, description="1-sigma disparity noise, pixels (Intel: 0.08)")
    disparity_step_px: float = Field(default=1.0 / 32.0, ge=0.0, description="disparity quantum, px; 0: none")
    disparity_search_px: float = Field(default=126.0, gt=0.0, description="largest disparity searched (MinZ), px")
    occlusion: bool = Field(default=False, description="cast a second ray per pixel toward the right imager")


class TimeOfFlightConfig(_PrincipleConfig):
    """Time of flight (Azure Kinect DK): range noise from the signal, low-signal and saturated
    pixels invalidated, flying pixels at depth edges (see :mod:`sensorsim.sensors.depth_models.tof`)."""

    kind: Literal["time_of_flight"]
    sigma_ref_m: float = Field(default=0.017, gt=0.0, description="1-sigma at the reference point, metres")
    range_ref_m: float = Field(default=3.86, gt=0.0, description="reference range (the spec's far end), metres")
    reflectivity_ref: float = Field(default=0.15, gt=0.0, le=1.0, description="reference reflectivity")
    low_signal_ratio: float = Field(default=0.25, ge=0.0, description="invalid below this x the reference signal")
    saturation_range_m: float | None = Field(default=None, gt=0.0, description="a white target nearer saturates")
    edge_mode: Literal["invalidate", "mix"] = Field(default="invalidate", description="what a depth edge gives")
    edge_threshold_m: float = Field(default=0.05, gt=0.0, description="depth step that makes an edge, metres")
    edge_samples: int = Field(default=3, ge=2, le=8, description="n x n sub-rays of an edge pixel")


class StructuredLightConfig(_PrincipleConfig):
    """Structured light (Kinect v1): Nguyen et al.'s axial and lateral noise, or the Redwood model
    of Open3D's DepthNoiseSimulator (see :mod:`sensorsim.sensors.depth_models.structured_light`)."""

    kind: Literal["structured_light"]
    model: Literal["nguyen", "redwood"] = "nguyen"
    distortion_model_path: str | None = Field(
        default=None, min_length=1, description="redwood: a Redwood distortion model file (None: no distortion)"
    )

    @model_validator(mode="after")
    def _check(self) -> StructuredLightConfig:
        if self.distortion_model_path is not None and self.model != "redwood":
            raise _Problem("distortion_model_path", "belongs to model 'redwood'")
        return self


DepthPrinciple = Annotated[ActiveStereoConfig | TimeOfFlightConfig | StructuredLightConfig, Field(discriminator="kind")]


class DepthCameraConfig(_Model):
    """A pinhole depth camera looking along body +x (image u to the right = -y, v down = -z).

    Intrinsics are either all four of ``fx_px, fy_px, cx_px, cy_px`` (pixel centres at integer
    coordinates, as OpenCV and ROS CameraInfo have them) or ``hfov_deg`` (edge to edge of the image),
    with ``vfov_deg`` for non-square pixels (square pixels when left out) and the principal point
    at the image centre, ``((width - 1) / 2, (height - 1) / 2)``.

    Depth is z-depth, the distance along the optical axis. The optional axial noise has standard
    deviation ``axial_noise_c0_m + axial_noise_c1 * z + axial_noise_c2_per_m * z**2``; or
    ``principle`` (``kind``: ``active_stereo``, ``time_of_flight`` or ``structured_light``) models
    the sensor by how it measures (:mod:`sensorsim.sensors.depth_models`), in its image, when its
    ``enabled`` (the default); an enabled principle excludes the axial noise terms.
    """

    type: Literal["depth_camera"]
    name: str = Field(default="custom", min_length=1)
    source: str | None = None
    frame_id: FrameId = None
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
    principle: DepthPrinciple | None = None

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
        if self.principle is not None and self.principle.enabled:
            noise = [k for k in ("axial_noise_c0_m", "axial_noise_c1", "axial_noise_c2_per_m") if getattr(self, k)]
            if noise:
                raise _Problem("principle", f"models the noise itself: leave out {', '.join(noise)}")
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


#: file endings that make a name a path, not a preset: YAML configs and vendor calibrations
#: (Velodyne db.yaml, Ouster metadata JSON, Hesai CSV)
SENSOR_FILE_SUFFIXES = (".yaml", ".yml", ".json", ".csv")


def is_sensor_path(spec: str) -> bool:
    """True when a sensor named by ``spec`` is a file (see :func:`load_sensor`), not a preset."""
    return spec.lower().endswith(SENSOR_FILE_SUFFIXES) or "/" in spec or "\\" in spec


def load_sensor(spec: Any) -> SpinningLidarConfig | PatternLidarConfig | DepthCameraConfig:
    """A validated sensor config from a preset name, a file, a mapping, or a config (returned as is).

    A ``str`` that ends in ``.yaml``/``.yml``/``.json``/``.csv`` or contains a path separator is a
    file path; any other ``str`` is a preset name. A file or mapping is a sensorsim config or a
    vendor calibration, told by its content (:mod:`sensorsim.sensors.calibration`: Ouster
    metadata, a Velodyne db.yaml, a Hesai CSV). Raises :class:`InvalidInputError` naming the key
    path on any problem. A preset is parsed once per process (again if its file changes): the
    same name gives the same (frozen) config object, whose rays ``make_beams`` can then reuse.
    """
    if isinstance(spec, _CONFIG_TYPES):
        return spec
    if isinstance(spec, Mapping):
        return validate_sensor(spec)
    if isinstance(spec, Path):
        return _load_file(spec)
    if isinstance(spec, str):
        if is_sensor_path(spec):
            return _load_file(Path(spec))
        return _load_preset(spec)
    raise InvalidInputError(
        "sensor",
        f"must be a preset name, a file path (YAML, or a vendor calibration) or a mapping, got {type(spec).__name__}",
    )


def validate_sensor(data: Any, *, origin: str | None = None):
    """Validate a mapping (parsed YAML or JSON) as a sensor config, or as a vendor calibration
    (:mod:`sensorsim.sensors.calibration`) when it is one; ``origin`` names its file in messages."""
    if not isinstance(data, Mapping):
        where = f" in {origin}" if origin else ""
        raise InvalidInputError(
            "sensor", f"a sensor config must be a mapping of keys{where}, got {type(data).__name__}"
        )
    calibration = calibration_of(data, origin)
    data = dict(data) if calibration is None else calibrated_document(calibration)
    try:
        return _ADAPTER.validate_python(data)
    except ValidationError as error:
        raise invalid_input(error, data, origin) from None


def calibrated_document(calibration: Calibration) -> dict[str, Any]:
    """The config mapping of a vendor calibration: its preset's keys, with the file's in their place."""
    base = _load_preset(calibration.preset).model_dump(mode="json", exclude_none=True)
    if "columns_per_rotation" in calibration.keys:
        base.pop("azimuth_resolution_deg", None)  # the file says the columns; the two exclude each other
    base.update(calibration.keys)
    return base


def read_yaml(path: Path) -> Any:
    """Parse one YAML file strictly: duplicate keys are an error, ``1e-3`` is a float (not a string)."""
    return parse_yaml(_read_text(path), path.name)


def parse_yaml(text: str, name: str) -> Any:
    """Parse YAML text strictly (see :func:`read_yaml`); ``name`` names its file in messages."""
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except _DuplicateKey as error:
        raise InvalidInputError(error.key, f"appears twice ({name}, line {error.line})") from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f", line {mark.line + 1} column {mark.column + 1}" if mark is not None else ""
        problem = getattr(error, "problem", None) or str(error).splitlines()[0]
        raise InvalidInputError("sensor", f"{name} is not valid YAML{where}: {problem}") from None


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InvalidInputError("sensor", f"no such file: {path}") from None
    except UnicodeDecodeError:
        raise InvalidInputError("sensor", f"{path.name} is not text (UTF-8)") from None
    except OSError as error:
        raise InvalidInputError("sensor", f"cannot read {path}: {error.strerror or error}") from None


def _load_file(path: Path):
    """A config or vendor calibration file: JSON and Hesai CSVs by their text, anything else as YAML."""
    text = _read_text(path)
    document = parse_text(text, path.name)
    if document is None:
        document = parse_yaml(text, path.name)
    return validate_sensor(document, origin=path.name)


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
    config = validate_sensor(read_yaml(path), origin=path.name)  # a preset is a sensorsim YAML config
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
