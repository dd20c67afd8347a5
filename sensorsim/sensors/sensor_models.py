"""Sensor models: one class per kind behind one small typed interface, built from a config by
:func:`sensor_model`; and :func:`make_beams`, a model and a pose (or a trajectory) in, the
scan's BeamSet out.

A config (:mod:`~sensorsim.sensors.config`) is what a sensor *is*, as a YAML file says it; a
:class:`SensorModel` is what the rest of the code talks to: its beams and firing layout
(:meth:`~SensorModel.body_rays`, ``shape``, ``fires_in_beamset_order``, ``firing_run``), its
timing (``scan_duration_s``) and its measurement model (``measurement``: a
:class:`~sensorsim.sensors.return_models.RangeReturns` or
:class:`~sensorsim.sensors.return_models.DepthReturns`). Nothing outside the sensor layer asks which
kind a sensor is: it asks its model. A new kind is a config class, a model class and one line
in ``_MODELS``.

The kinds' rays come from :mod:`~sensorsim.sensors.spinning`, :mod:`~sensorsim.sensors.pattern`
and :mod:`~sensorsim.sensors.depth_camera` in the body frame with their firing times;
:func:`make_beams` places them in the world. With a fixed :class:`Pose` every ray starts at its
position. With a :class:`Trajectory` each ray fires from the pose at ``start_time_s + time_s``
(motion distortion); the trajectory is sampled once per distinct firing time (once per column
for a spinning head without firing offsets, once for a camera), not once per ray. Beams with
origins of their own (a vendor calibration's beam origins) start there, placed by the same pose.
Sensor models never cast rays.

The body-frame rays of a spinning head or a depth camera depend on its config alone, so the last
few are kept (``BODY_RAYS_CACHE_BYTES`` in all) for the very config objects they were made from:
a job or a service scanning with one config again and again makes its rays once. The cached
arrays are read-only; a rosette, whose rays depend on the scan's start time, is made every time.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, Protocol

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry import ray_rows
from sensorsim.io.image import Intrinsics
from sensorsim.sensors import depth_camera, pattern, spinning
from sensorsim.sensors.beams import BeamSet, SensorFrameRays
from sensorsim.sensors.config import (
    DepthCameraConfig,
    PatternLidarConfig,
    SensorConfig,
    SpinningLidarConfig,
    load_sensor,
)
from sensorsim.sensors.lidar_physics import lidar_physics
from sensorsim.sensors.pose import Pose, Trajectory, rotation_matrices
from sensorsim.sensors.return_models import DepthReturns, Measurement, RangeReturns

#: the body-frame rays kept for reuse, in bytes all told (a 128 x 2048 head's are about 12 MB)
BODY_RAYS_CACHE_BYTES = 64 * 2**20
_cache: OrderedDict[int, tuple[SensorConfig, SensorFrameRays, int]] = (
    OrderedDict()
)  # id(config) -> (config, rays, bytes)
_cache_lock = threading.Lock()

Product = Literal["cloud", "image"]


# ---------------------------------------------------------------- the interface


class SensorModel(Protocol):
    """What a sensor of any kind offers the rest of the code.

    config : the validated pydantic config it was built from. name, kind : the config's name and
        its ``type`` tag. shape : (rows, columns) of its BeamSet (and image). ray_count : rows * columns.
    scan_duration_s : how long one scan takes (a sweep, a pattern); 0 when every beam fires at
        once (a global-shutter camera, a flash LiDAR): back-to-back scans then need a frame period.
    default_product : what a scan of it gives when nobody says ("cloud" for a LiDAR, "image" for a camera).
    fires_in_beamset_order : its firing order is the BeamSet's row-major order (every kind but a
        spinning head of several rows, which fires column by column, ring 0 first).
    firing_run : how many rays come together in the firing order (a spinning head's column, else a
        row): blocks of whole runs trace fastest, and a spinning head's blocks must be whole runs.
    measurement : its measurement model. summary : one line's worth of text for listings.
    """

    @property
    def config(self) -> SensorConfig: ...

    @property
    def name(self) -> str: ...

    @property
    def kind(self) -> str: ...

    @property
    def shape(self) -> tuple[int, int]: ...

    @property
    def ray_count(self) -> int: ...

    @property
    def scan_duration_s(self) -> float: ...

    @property
    def default_product(self) -> Product: ...

    @property
    def fires_in_beamset_order(self) -> bool: ...

    @property
    def firing_run(self) -> int: ...

    @property
    def measurement(self) -> Measurement: ...

    def body_rays(self, start_time_s: float = 0.0) -> SensorFrameRays:
        """The body-frame rays of a scan that starts at ``start_time_s`` (read-only arrays)."""
        ...

    def summary(self) -> tuple[str, str, str]:
        """(kind, beams, limits) as text: ``("spinning_lidar", "16 ch x 1800 col @ 10 Hz", "0.3-100 m")``."""
        ...


# ---------------------------------------------------------------- the kinds


@dataclass(frozen=True, eq=False)
class _Model:
    """What every kind shares: the config's name, tag, shape and ray count."""

    config: SensorConfig

    @property
    def name(self) -> str:
        return str(self.config.name)

    @property
    def kind(self) -> str:
        return str(self.config.type)

    @property
    def shape(self) -> tuple[int, int]:
        return self.config.shape

    @property
    def ray_count(self) -> int:
        return int(self.config.ray_count)

    @property
    def fires_in_beamset_order(self) -> bool:
        return True

    @property
    def firing_run(self) -> int:
        return self.shape[1] if self.fires_in_beamset_order else self.shape[0]


def _lidar_returns(config: SpinningLidarConfig | PatternLidarConfig) -> RangeReturns:
    return RangeReturns(
        range_min_m=config.range_min_m,
        range_max_m=config.range_max_m,
        resolution_m=config.range_resolution_m,
        noise_sigma_m=config.range_noise_sigma_m,
        dropout_probability=config.dropout_probability,
        physics=None if config.physics is None else lidar_physics(config.physics),
    )


def _range_text(config: SpinningLidarConfig | PatternLidarConfig) -> str:
    return f"{config.range_min_m:g}-{config.range_max_m:g} m"


@dataclass(frozen=True, eq=False)
class _Lidar(_Model):
    """What the LiDAR kinds share: a sweep that takes time, a cloud, range returns."""

    config: SpinningLidarConfig | PatternLidarConfig

    @property
    def scan_duration_s(self) -> float:
        return float(self.config.scan_duration_s)

    @property
    def default_product(self) -> Product:
        return "cloud"

    @property
    def measurement(self) -> RangeReturns:
        return _lidar_returns(self.config)


@dataclass(frozen=True, eq=False)
class SpinningLidar(_Lidar):
    """A multi-channel head spinning about body +z (:mod:`~sensorsim.sensors.spinning`)."""

    config: SpinningLidarConfig

    @property
    def fires_in_beamset_order(self) -> bool:
        return self.shape[0] < 2  # several rows fire column by column

    def body_rays(self, start_time_s: float = 0.0) -> SensorFrameRays:
        return _kept_rays(self.config, lambda: spinning.sensor_frame_rays(self.config))

    def summary(self) -> tuple[str, str, str]:
        rows, columns = self.shape
        return (
            "spinning_lidar",
            f"{rows} ch x {columns} col @ {self.config.rotation_hz:g} Hz",
            _range_text(self.config),
        )


@dataclass(frozen=True, eq=False)
class PatternLidar(_Lidar):
    """A rosette or raster pattern around body +x (:mod:`~sensorsim.sensors.pattern`)."""

    config: PatternLidarConfig

    def body_rays(self, start_time_s: float = 0.0) -> SensorFrameRays:
        return pattern.sensor_frame_rays(self.config, start_time_s)  # a rosette turns on absolute time

    def summary(self) -> tuple[str, str, str]:
        kind = self.config.pattern.kind
        rows, columns = self.shape
        shape = f"{columns} pts" if kind == "rosette" else f"{rows} x {columns}"
        return (f"pattern_lidar/{kind}", f"{shape} in {self.config.scan_duration_s:g} s", _range_text(self.config))


@dataclass(frozen=True, eq=False)
class DepthCamera(_Model):
    """A pinhole camera measuring z-depth, global shutter (:mod:`~sensorsim.sensors.depth_camera`)."""

    config: DepthCameraConfig

    @property
    def scan_duration_s(self) -> float:
        return 0.0

    @property
    def default_product(self) -> Product:
        return "image"

    @property
    def measurement(self) -> DepthReturns:
        config = self.config
        return DepthReturns(
            depth_min_m=config.depth_min_m,
            depth_max_m=config.depth_max_m,
            noise_c0_m=config.axial_noise_c0_m,
            noise_c1=config.axial_noise_c1,
            noise_c2_per_m=config.axial_noise_c2_per_m,
            dropout_probability=config.dropout_probability,
            intrinsics=Intrinsics(*config.intrinsics),
        )

    def body_rays(self, start_time_s: float = 0.0) -> SensorFrameRays:
        return _kept_rays(self.config, lambda: depth_camera.sensor_frame_rays(self.config))

    def summary(self) -> tuple[str, str, str]:
        config = self.config
        return (
            "depth_camera",
            f"{config.width_px} x {config.height_px} px, fx {config.intrinsics[0]:.1f}",
            f"{config.depth_min_m:g}-{config.depth_max_m:g} m",
        )


#: config class -> its model class: the one place that knows the kinds
_MODELS: dict[type, Callable[..., SensorModel]] = {
    SpinningLidarConfig: SpinningLidar,
    PatternLidarConfig: PatternLidar,
    DepthCameraConfig: DepthCamera,
}

SensorSpec = SensorConfig | str | Path | Mapping[str, object]


def sensor_model(sensor: SensorSpec | SensorModel) -> SensorModel:
    """The model of a sensor: from a config, or anything :func:`load_sensor` accepts (a preset name,
    a YAML path, a mapping); a model is returned as is. InvalidInputError naming ``sensor``."""
    if isinstance(sensor, _Model):
        return sensor
    config = load_sensor(sensor)
    make = _MODELS.get(type(config))
    if make is None:
        raise InvalidInputError("sensor", f"not a sensor config: {type(config).__name__}")
    return make(config)


def is_sensor_config(value: object) -> bool:
    """True for a validated config of a kind that has a model (not a name, path or mapping)."""
    return type(value) in _MODELS


def clear_body_rays_cache() -> None:
    """Forgets the kept body-frame rays (and releases the configs they were kept for)."""
    with _cache_lock:
        _cache.clear()


def _kept_rays(config: SensorConfig, make: Callable[[], SensorFrameRays]) -> SensorFrameRays:
    """``make()``'s rays, kept for ``config`` (see the module docstring) and read-only."""
    with _cache_lock:
        entry = _cache.get(id(config))
        if entry is not None and entry[0] is config:  # the config is held, so its id is not reused
            _cache.move_to_end(id(config))
            return entry[1]
    rays = make()
    size = 0
    for array in rays:
        if isinstance(array, np.ndarray):
            array.setflags(write=False)
            size += array.nbytes
    if size <= BODY_RAYS_CACHE_BYTES:
        with _cache_lock:
            _cache[id(config)] = (config, rays, size)
            total = sum(kept for _, _, kept in _cache.values())
            while total > BODY_RAYS_CACHE_BYTES:
                _, (_, _, freed) = _cache.popitem(last=False)
                total -= freed
    return rays


def sensor_frame_rays(config: SensorSpec | SensorModel, start_time_s: float = 0.0) -> SensorFrameRays:
    """The body-frame rays of any sensor (``start_time_s`` matters only to a rosette)."""
    return sensor_model(config).body_rays(start_time_s)


def make_beams(
    sensor: SensorSpec | SensorModel,
    pose_or_trajectory: Pose | Trajectory,
    start_time_s: float = 0.0,
    threads: int | None = None,
) -> BeamSet:
    """The BeamSet of one scan that starts at ``start_time_s``.

    sensor             : a model, a sensor config, or anything :func:`load_sensor` accepts (preset name, path, mapping)
    pose_or_trajectory : a :class:`Pose` (the sensor stands still) or a :class:`Trajectory` that covers
                         ``start_time_s .. start_time_s + scan duration`` (else InvalidInputError naming ``time_s``)
    start_time_s       : scan start on the trajectory's clock; ``BeamSet.time_s`` counts from it
    threads            : threads that turn a still sensor's rays into the world (default: every core)
    """
    model = sensor_model(sensor)
    if isinstance(start_time_s, bool) or not isinstance(start_time_s, (int, float, np.integer, np.floating)):
        raise InvalidInputError("start_time_s", f"must be a number, got {start_time_s!r}")
    start_time_s = float(start_time_s)
    if not math.isfinite(start_time_s):
        raise InvalidInputError("start_time_s", f"must be finite, got {start_time_s!r}")

    rays = model.body_rays(start_time_s)
    count = rays.time_s.shape[0]
    if isinstance(pose_or_trajectory, Pose):
        pose = pose_or_trajectory
        positions = pose.position[None, :]
        rotations = pose.rotation_matrix[None, :, :]
        index = None
    elif isinstance(pose_or_trajectory, Trajectory):
        pose = pose_or_trajectory.at(start_time_s)
        positions, orientations = pose_or_trajectory.sample(start_time_s + rays.firing_times_s)
        rotations = rotation_matrices(orientations)
        index = rays.firing_index
    else:
        raise InvalidInputError("pose", f"must be a Pose or a Trajectory, got {type(pose_or_trajectory).__name__}")
    if positions.shape[0] == 1:  # one pose for every ray: one matrix product, one origin (a read-only view)
        origins = np.broadcast_to(positions[0], (count, 3))
        directions = ray_rows.rotate_rows(rays.directions, rotations[0].T, threads)
        if rays.origins is not None:  # beams with origins of their own (a vendor calibration)
            origins = ray_rows.rotate_rows(rays.origins, rotations[0].T, threads) + positions[0]
    else:
        origins = positions[index]
        directions = np.einsum("nij,nj->ni", rotations[index], rays.directions)
        if rays.origins is not None:
            origins = origins + np.einsum("nij,nj->ni", rotations[index], rays.origins)
    return BeamSet(
        origins=origins,
        directions=np.ascontiguousarray(directions),
        directions_sensor=rays.directions,
        ring=rays.ring,
        column=rays.column,
        time_s=rays.time_s,
        shape=rays.shape,
        range_min_m=float(rays.range_min_m),
        range_max_m=float(rays.range_max_m),
        pose=pose,
        axial_factor=rays.axial_factor,
        config=model.config,
        still=isinstance(pose_or_trajectory, Pose) and rays.origins is None,
    )
