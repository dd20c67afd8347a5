"""``make_beams``: a sensor config and a pose (or a trajectory) in, the scan's BeamSet out.

The sensor models (:mod:`~sensorsim.sensors.spinning`, :mod:`~sensorsim.sensors.pattern`,
:mod:`~sensorsim.sensors.depth_camera`) give rays in the body frame with their firing times; this
module places them in the world. With a fixed :class:`Pose` every ray starts at its position.
With a :class:`Trajectory` each ray fires from the pose at ``start_time_s + time_s`` (motion
distortion); the trajectory is sampled once per distinct firing time (once per column for a
spinning head without firing offsets, once for a camera), not once per ray. Sensor models never cast rays.

The body-frame rays of a spinning head or a depth camera depend on its config alone, so the last
few are kept (``BODY_RAYS_CACHE_BYTES`` in all) for the very config objects they were made from:
a job or a service scanning with one config again and again makes its rays once. The cached
arrays are read-only; a rosette, whose rays depend on the scan's start time, is made every time.
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry import ray_rows
from sensorsim.sensors import depth_camera, pattern, spinning
from sensorsim.sensors.beams import BeamSet, SensorFrameRays
from sensorsim.sensors.config import DepthCameraConfig, PatternLidarConfig, SpinningLidarConfig, load_sensor
from sensorsim.sensors.pose import Pose, Trajectory, rotation_matrices


#: the body-frame rays kept for reuse, in bytes all told (a 128 x 2048 head's are about 12 MB)
BODY_RAYS_CACHE_BYTES = 64 * 2**20
_cache: OrderedDict[int, tuple[Any, SensorFrameRays, int]] = OrderedDict()  # id(config) -> (config, rays, bytes)
_cache_lock = threading.Lock()


def sensor_frame_rays(config: Any, start_time_s: float = 0.0) -> SensorFrameRays:
    """The body-frame rays of any sensor config (``start_time_s`` matters only to a rosette)."""
    if isinstance(config, PatternLidarConfig):
        return pattern.sensor_frame_rays(config, start_time_s)
    if not isinstance(config, (SpinningLidarConfig, DepthCameraConfig)):
        raise InvalidInputError("sensor", f"not a sensor config: {type(config).__name__}")
    with _cache_lock:
        entry = _cache.get(id(config))
        if entry is not None and entry[0] is config:  # the config is held, so its id is not reused
            _cache.move_to_end(id(config))
            return entry[1]
    model = spinning if isinstance(config, SpinningLidarConfig) else depth_camera
    rays = model.sensor_frame_rays(config)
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


def make_beams(config: Any, pose_or_trajectory: Pose | Trajectory, start_time_s: float = 0.0,
               threads: int | None = None) -> BeamSet:
    """The BeamSet of one scan that starts at ``start_time_s``.

    config             : a sensor config, or anything :func:`load_sensor` accepts (preset name, path, mapping)
    pose_or_trajectory : a :class:`Pose` (the sensor stands still) or a :class:`Trajectory` that covers
                         ``start_time_s .. start_time_s + scan duration`` (else InvalidInputError naming ``time_s``)
    start_time_s       : scan start on the trajectory's clock; ``BeamSet.time_s`` counts from it
    threads            : threads that turn a still sensor's rays into the world (default: every core)
    """
    config = load_sensor(config)
    if isinstance(start_time_s, bool) or not isinstance(start_time_s, (int, float, np.integer, np.floating)):
        raise InvalidInputError("start_time_s", f"must be a number, got {start_time_s!r}")
    start_time_s = float(start_time_s)
    if not math.isfinite(start_time_s):
        raise InvalidInputError("start_time_s", f"must be finite, got {start_time_s!r}")

    rays = sensor_frame_rays(config, start_time_s)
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
    else:
        origins = positions[index]
        directions = np.einsum("nij,nj->ni", rotations[index], rays.directions)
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
        config=config,
        still=isinstance(pose_or_trajectory, Pose),
    )
