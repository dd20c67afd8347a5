"""``make_beams``: a sensor config and a pose (or a trajectory) in, the scan's BeamSet out.

The sensor models (:mod:`~sensorsim.sensors.spinning`, :mod:`~sensorsim.sensors.pattern`,
:mod:`~sensorsim.sensors.depth_camera`) give rays in the body frame with their firing times; this
module places them in the world. With a fixed :class:`Pose` every ray starts at its position.
With a :class:`Trajectory` each ray fires from the pose at ``start_time_s + time_s`` (motion
distortion); the trajectory is sampled once per distinct firing time (once per column for a
spinning head without firing offsets, once for a camera), not once per ray. Sensor models never cast rays.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import depth_camera, pattern, spinning
from sensorsim.sensors.beams import BeamSet, SensorFrameRays
from sensorsim.sensors.config import DepthCameraConfig, PatternLidarConfig, SpinningLidarConfig, load_sensor
from sensorsim.sensors.pose import Pose, Trajectory, rotate_rows, rotation_matrices


def sensor_frame_rays(config: Any, start_time_s: float = 0.0) -> SensorFrameRays:
    """The body-frame rays of any sensor config (``start_time_s`` matters only to a rosette)."""
    if isinstance(config, SpinningLidarConfig):
        return spinning.sensor_frame_rays(config)
    if isinstance(config, PatternLidarConfig):
        return pattern.sensor_frame_rays(config, start_time_s)
    if isinstance(config, DepthCameraConfig):
        return depth_camera.sensor_frame_rays(config)
    raise InvalidInputError("sensor", f"not a sensor config: {type(config).__name__}")


def make_beams(config: Any, pose_or_trajectory: Pose | Trajectory, start_time_s: float = 0.0) -> BeamSet:
    """The BeamSet of one scan that starts at ``start_time_s``.

    config             : a sensor config, or anything :func:`load_sensor` accepts (preset name, path, mapping)
    pose_or_trajectory : a :class:`Pose` (the sensor stands still) or a :class:`Trajectory` that covers
                         ``start_time_s .. start_time_s + scan duration`` (else InvalidInputError naming ``time_s``)
    start_time_s       : scan start on the trajectory's clock; ``BeamSet.time_s`` counts from it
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
    if positions.shape[0] == 1:  # one pose for every ray: one matrix product
        origins = np.empty((count, 3), dtype=np.float64)
        origins[:] = positions[0]
        directions = rotate_rows(rays.directions, rotations[0].T)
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
    )
