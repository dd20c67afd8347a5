"""Poses and trajectories of a sensor's body frame.

Axes follow REP 103 (ROS): body x forward, y left, z up. A pose maps body coordinates to world
coordinates, ``p_world = R @ p_body + position``. Orientations are unit quaternions in ROS order
``(x, y, z, w)``, Hamilton convention; ``(0, 0, 0, 1)`` is the identity and
``(0, 0, sin(a/2), cos(a/2))`` turns the body by ``a`` counter-clockwise about +z (yaw left).

A :class:`Trajectory` interpolates timestamped poses: positions linearly, orientations by slerp
along the shorter arc. Times outside its time range are rejected (an error naming ``time_s``), not
clamped: a scan that outlasts the trajectory would otherwise be silently frozen in place. Times
within a few nanoseconds of an end (rounding of ``start + offset`` sums) count as that end.

:class:`TimedPose` is how a pose is written down, in a job file or an HTTP request alike: a
position, a quaternion (normalised when read) and, in a trajectory, a time. It is the one pose
model of what comes in; :meth:`TimedPose.pose` and :func:`motion_of` turn what was read into a
:class:`Pose` or a :class:`Trajectory`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Annotated, Any, overload

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, field_validator

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.rotations import slerp

#: A quaternion shorter than this cannot be normalised meaningfully (it is rejected, not guessed).
MIN_QUATERNION_NORM = 1e-9


def _vector(value: Any, length: int, field: str) -> np.ndarray:
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise InvalidInputError(field, f"must be {length} numbers, got {value!r}") from None
    if array.shape != (length,):
        raise InvalidInputError(field, f"must be {length} numbers, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise InvalidInputError(field, f"must be finite, got {array.tolist()}")
    return array


def _unit_quaternions(q: np.ndarray, field: str) -> np.ndarray:
    norm = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(norm < MIN_QUATERNION_NORM):
        raise InvalidInputError(field, f"a zero quaternion is not a rotation, got {np.asarray(q).tolist()}")
    return q / norm


def rotation_matrices(q: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` of unit quaternions ``(..., 4)`` in (x, y, z, w) order."""
    x, y, z, w = np.moveaxis(np.asarray(q, dtype=np.float64), -1, 0)
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], axis=-1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], axis=-1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], axis=-1),
        ],
        axis=-2,
    )


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Vectors ``v (..., 3)`` rotated by unit quaternions ``q`` (``(4,)`` or broadcastable ``(..., 4)``).

    Uses ``v' = v + 2 w (u x v) + 2 u x (u x v)`` with ``u = (x, y, z)``: no matrices per vector.
    """
    q = np.asarray(q, dtype=np.float64)
    u, w = q[..., :3], q[..., 3:4]
    uv = np.cross(u, v)
    return v + 2.0 * (w * uv + np.cross(u, uv))


class Pose:
    """Position ``(3,)`` metres and unit orientation quaternion ``(4,)`` (x, y, z, w) of the body frame.

    Both are validated (finite; the quaternion non-zero, then normalised) and stored as read-only
    float64 arrays. ``field`` prefixes error messages (``pose.orientation``).
    """

    __slots__ = ("_position", "_orientation")

    def __init__(
        self, position: Any = (0.0, 0.0, 0.0), orientation: Any = (0.0, 0.0, 0.0, 1.0), *, field: str = "pose"
    ):
        position = _vector(position, 3, f"{field}.position")
        orientation = _unit_quaternions(_vector(orientation, 4, f"{field}.orientation"), f"{field}.orientation")
        position.setflags(write=False)
        orientation.setflags(write=False)
        self._position = position
        self._orientation = orientation

    @classmethod
    def identity(cls) -> Pose:
        return cls()

    @classmethod
    def from_values(cls, values: Sequence[float], *, field: str = "pose") -> Pose:
        """From ``x, y, z`` (identity orientation) or ``x, y, z, qx, qy, qz, qw``."""
        values = list(values)
        if len(values) == 3:
            return cls(values, field=field)
        if len(values) == 7:
            return cls(values[:3], values[3:], field=field)
        raise InvalidInputError(field, f"must be x,y,z or x,y,z,qx,qy,qz,qw (3 or 7 numbers), got {len(values)}")

    @property
    def position(self) -> np.ndarray:
        """(3,) float64, metres, world frame."""
        return self._position

    @property
    def orientation(self) -> np.ndarray:
        """(4,) float64 unit quaternion, (x, y, z, w)."""
        return self._orientation

    @property
    def rotation_matrix(self) -> np.ndarray:
        """(3, 3) float64: columns are the body x, y, z axes in world coordinates."""
        return rotation_matrices(self._orientation)

    def transform_points(self, points: np.ndarray) -> np.ndarray:
        """Body-frame points ``(..., 3)`` to world coordinates."""
        return rotate(self._orientation, np.asarray(points, dtype=np.float64)) + self._position

    def inverse_transform_points(self, points: np.ndarray) -> np.ndarray:
        """World points ``(..., 3)`` to body-frame coordinates."""
        conjugate = self._orientation * np.array([-1.0, -1.0, -1.0, 1.0])
        return rotate(conjugate, np.asarray(points, dtype=np.float64) - self._position)

    def rotate_vectors(self, vectors: np.ndarray) -> np.ndarray:
        """Body-frame directions ``(..., 3)`` to world directions (no translation)."""
        return rotate(self._orientation, np.asarray(vectors, dtype=np.float64))

    def at(self, time_s: float) -> Pose:
        """The pose at any time: this one (a sensor standing still), as :meth:`Trajectory.at` answers."""
        return self

    def __repr__(self) -> str:
        return f"Pose(position={self._position.tolist()}, orientation={self._orientation.tolist()})"


class PoseArray:
    """N poses as arrays: ``positions (N, 3)`` and unit ``orientations (N, 4)`` (x, y, z, w), read-only."""

    __slots__ = ("positions", "orientations")

    def __init__(self, positions: np.ndarray, orientations: np.ndarray):
        positions.setflags(write=False)
        orientations.setflags(write=False)
        self.positions = positions
        self.orientations = orientations

    def __len__(self) -> int:
        return self.positions.shape[0]

    def __getitem__(self, index: int) -> Pose:
        return Pose(self.positions[index], self.orientations[index])

    @property
    def rotation_matrices(self) -> np.ndarray:
        """(N, 3, 3) float64."""
        return rotation_matrices(self.orientations)


class Trajectory:
    """Timestamped poses, interpolated linearly in position and by slerp in orientation.

    times_s : (N,) strictly increasing, finite, N >= 2
    poses   : N :class:`Pose` (or use :meth:`from_arrays`)
    """

    __slots__ = ("_times", "_positions", "_orientations")

    def __init__(self, times_s: Any, poses: Sequence[Pose]):
        poses = list(poses)
        for index, pose in enumerate(poses):
            if not isinstance(pose, Pose):
                raise InvalidInputError(f"trajectory.poses[{index}]", f"must be a Pose, got {type(pose).__name__}")
        positions = np.array([pose.position for pose in poses], dtype=np.float64).reshape(-1, 3)
        orientations = np.array([pose.orientation for pose in poses], dtype=np.float64).reshape(-1, 4)
        self._set(times_s, positions, orientations)

    @classmethod
    def from_arrays(cls, times_s: Any, positions: Any, orientations: Any) -> Trajectory:
        """From ``times_s (N,)``, ``positions (N, 3)`` and ``orientations (N, 4)`` (x, y, z, w; normalised here)."""
        trajectory = cls.__new__(cls)
        positions = np.array(positions, dtype=np.float64)
        orientations = np.array(orientations, dtype=np.float64)
        if positions.ndim != 2 or positions.shape[1] != 3:
            raise InvalidInputError("trajectory.positions", f"must have shape (N, 3), got {positions.shape}")
        if orientations.ndim != 2 or orientations.shape[1] != 4:
            raise InvalidInputError("trajectory.orientations", f"must have shape (N, 4), got {orientations.shape}")
        for name, array in (("positions", positions), ("orientations", orientations)):
            bad = np.flatnonzero(~np.all(np.isfinite(array), axis=1))
            if bad.size:
                raise InvalidInputError(f"trajectory.{name}[{bad[0]}]", f"must be finite, got {array[bad[0]].tolist()}")
        norms = np.linalg.norm(orientations, axis=1)
        bad = np.flatnonzero(norms < MIN_QUATERNION_NORM)
        if bad.size:
            raise InvalidInputError(f"trajectory.orientations[{bad[0]}]", "a zero quaternion is not a rotation")
        trajectory._set(times_s, positions, orientations / norms[:, None])
        return trajectory

    def _set(self, times_s: Any, positions: np.ndarray, orientations: np.ndarray) -> None:
        try:
            times = np.array(times_s, dtype=np.float64)
        except (TypeError, ValueError):
            raise InvalidInputError("trajectory.times_s", "must be numbers") from None
        if times.ndim != 1 or times.shape[0] < 2:
            raise InvalidInputError("trajectory.times_s", f"must hold at least two times, got shape {times.shape}")
        if times.shape[0] != positions.shape[0]:
            raise InvalidInputError(
                "trajectory.poses", f"{positions.shape[0]} poses for {times.shape[0]} times; need one pose per time"
            )
        if not np.all(np.isfinite(times)):
            raise InvalidInputError("trajectory.times_s", "must be finite")
        step = np.diff(times)
        if np.any(step <= 0.0):
            index = int(np.flatnonzero(step <= 0.0)[0]) + 1
            raise InvalidInputError(
                f"trajectory.times_s[{index}]",
                f"times must increase strictly, got {float(times[index])!r} after {float(times[index - 1])!r}",
            )
        for array in (times, positions, orientations):
            array.setflags(write=False)
        self._times, self._positions, self._orientations = times, positions, orientations

    @property
    def times_s(self) -> np.ndarray:
        return self._times

    @property
    def positions(self) -> np.ndarray:
        return self._positions

    @property
    def orientations(self) -> np.ndarray:
        return self._orientations

    @property
    def start_s(self) -> float:
        return float(self._times[0])

    @property
    def end_s(self) -> float:
        return float(self._times[-1])

    @overload
    def at(self, time_s: float) -> Pose: ...

    @overload
    def at(self, time_s: np.ndarray | Sequence[float]) -> PoseArray: ...

    def at(self, time_s: Any) -> Pose | PoseArray:
        """The pose at a time (a :class:`Pose`) or at an array of times (a :class:`PoseArray` of that length)."""
        times = np.asarray(time_s, dtype=np.float64)
        positions, orientations = self.sample(times.reshape(-1))
        if times.ndim == 0:
            return Pose(positions[0], orientations[0])
        return PoseArray(positions, orientations)

    def sample(self, times_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions ``(N, 3)`` and unit orientations ``(N, 4)`` at ``times_s (N,)``; rejects times
        outside the range."""
        times = np.asarray(times_s, dtype=np.float64).reshape(-1)
        start, end = float(self._times[0]), float(self._times[-1])
        slack = 1e-9 * max(1.0, abs(start), abs(end))
        if times.size:
            if not np.all(np.isfinite(times)):
                raise InvalidInputError("time_s", "must be finite")
            low, high = float(times.min()), float(times.max())
            if low < start - slack or high > end + slack:
                raise InvalidInputError(
                    "time_s",
                    f"times {low!r}..{high!r} s fall outside the trajectory's {start!r}..{end!r} s "
                    "(a trajectory is not extrapolated; give poses that cover the whole scan)",
                )
        times = np.clip(times, start, end)
        index = np.clip(np.searchsorted(self._times, times, side="right") - 1, 0, self._times.shape[0] - 2)
        t0, t1 = self._times[index], self._times[index + 1]
        weight = (times - t0) / (t1 - t0)
        p0, p1 = self._positions[index], self._positions[index + 1]
        positions = p0 + weight[:, None] * (p1 - p0)
        orientations = slerp(self._orientations[index], self._orientations[index + 1], weight)
        return positions, orientations

    def __repr__(self) -> str:
        return f"Trajectory({self._times.shape[0]} poses, {float(self.start_s)!r}..{float(self.end_s)!r} s)"


def _as_tuple(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


_Vector3 = Annotated[tuple[float, float, float], BeforeValidator(_as_tuple)]
_Quaternion = Annotated[tuple[float, float, float, float], BeforeValidator(_as_tuple)]


class TimedPose(BaseModel):
    """A sensor pose as a job file or a request writes it: position in metres and a unit
    quaternion (x, y, z, w — ROS order) of the sensor's body frame (REP 103: x forward, y left,
    z up), and its time in a trajectory. Numbers are finite (a quoted number is an error); the
    quaternion is normalised (its scale may be anything finite), a zero one refused."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)

    position: _Vector3 = Field(description="metres, world frame")
    orientation: _Quaternion = Field(
        default=(0.0, 0.0, 0.0, 1.0), description="unit quaternion x, y, z, w (ROS order); normalised"
    )
    time_s: float | None = Field(None, description="timestamp in a trajectory (seconds)")

    @field_validator("orientation")
    @classmethod
    def _unit_quaternion(cls, value: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        norm = math.hypot(*value)  # no overflow: (0, 0, 0, 1e300) is the identity
        if not norm > MIN_QUATERNION_NORM:
            raise ValueError(f"a zero quaternion is not a rotation, got {list(value)}")
        x, y, z, w = (c / norm for c in value)
        return (x, y, z, w)

    def pose(self, *, field: str = "pose") -> Pose:
        """This pose as a :class:`Pose` (its time, if any, left out)."""
        return Pose(self.position, self.orientation, field=field)


def motion_of(poses: Sequence[TimedPose], *, field: str = "trajectory") -> Pose | Trajectory:
    """One pose without a time: the :class:`Pose` of a sensor standing still. Otherwise timed
    poses: their :class:`Trajectory` (every pose needs ``time_s``; errors name ``field[i]``)."""
    if len(poses) == 1 and poses[0].time_s is None:
        return poses[0].pose(field="pose")
    return trajectory_of(poses, field=field)


def trajectory_of(poses: Sequence[TimedPose], *, field: str = "trajectory") -> Trajectory:
    """The :class:`Trajectory` through timed poses; InvalidInputError naming ``field[i].time_s``
    for a pose without a time."""
    for index, entry in enumerate(poses):
        if entry.time_s is None:
            raise InvalidInputError(f"{field}[{index}].time_s", "every pose of a trajectory needs a time")
    return Trajectory.from_arrays(
        np.array([p.time_s for p in poses], dtype=np.float64),
        np.array([p.position for p in poses], dtype=np.float64),
        np.array([p.orientation for p in poses]),
    )
