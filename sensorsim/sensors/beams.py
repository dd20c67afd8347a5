"""BeamSet: the rays of one scan, ready for ``Scene.cast_rays(beams.origins, beams.directions)``.

Layout. Rays are stored row-major in the sensor's image, ``index = row * cols + col`` with
``shape = (rows, cols)``, so ``t_hit.reshape(beams.shape)`` is the range (or depth) image:

- spinning LiDAR: one row per channel, row 0 the highest elevation (as a range image is drawn),
  so ``ring = rows - 1 - row``; columns in firing order, so time increases along each row. Neighbours
  in memory are neighbouring azimuths of one ring: coherent rays for tiled traversal;
- raster pattern: row 0 the top row, column 0 the left (+y) column;
- rosette pattern: one row, points in firing order;
- depth camera: row ``v`` (down), column ``u`` (right), as the image is stored.

Frames. ``origins`` and ``directions`` are world coordinates, each ray from the pose at its own
firing time (a trajectory gives motion distortion). ``directions_sensor`` is the same ray in the
body frame of the pose it fired from (so it is the sensor's nominal beam direction, whatever the
motion). ``pose`` is the body pose at scan start: a measurement in "the sensor frame at scan start"
is ``pose.inverse_transform_points(origins + t * directions)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from sensorsim.sensors.pose import Pose


class SensorFrameRays(NamedTuple):
    """What a sensor model produces before a pose is applied (all in the body frame, row-major).

    ``firing_times_s[firing_index]`` is ``time_s`` exactly: the distinct firing times are listed once
    so that a trajectory is sampled once per time (a spinning head has one per column and offset
    group, a camera one), not once per ray.
    """

    directions: np.ndarray  # (R, 3) float64 unit
    ring: np.ndarray  # (R,) uint16, 0 = lowest elevation
    column: np.ndarray  # (R,) int32
    time_s: np.ndarray  # (R,) float64, since scan start
    shape: tuple[int, int]
    range_min_m: float
    range_max_m: float
    axial_factor: np.ndarray | None  # (R,) float64 for depth cameras
    firing_times_s: np.ndarray  # (U,) float64, the distinct values of time_s
    firing_index: np.ndarray  # (R,) intp into firing_times_s
    origins: np.ndarray | None = None  # (R, 3) float64 where each beam starts; None: the body origin


@dataclass(frozen=True, eq=False)
class BeamSet:
    """The rays of one scan (R rays). Arrays are read-only; see the module docstring for layout and frames.

    origins           : (R, 3) float64, world, where each ray starts (the body origin at its firing time,
                        or the channel's beam origin there when the config gives one)
    directions        : (R, 3) float64, world, unit
    directions_sensor : (R, 3) float64, unit, body frame of the pose each ray fired from
    ring              : (R,) uint16, 0 = lowest elevation (Velodyne numbering)
    column            : (R,) int32, column of the ray: its place in ``shape``, or for a spinning head
                        with a column window its column of the rotation
    time_s            : (R,) float64, firing time in seconds since scan start
    shape             : (rows, cols), rows * cols == R
    range_min_m, range_max_m : distances along the ray that the sensor can report. For a depth camera
                        these are ``depth_min_m`` and ``depth_max_m / axial_factor.min()``: every valid
                        z-depth lies within them; gating on z itself is the measurement's job
    pose              : body pose at scan start
    axial_factor      : (R,) float64 or None. Depth cameras only: cosine of each ray's angle to the
                        optical axis (body +x), so ``z_depth = t_hit * axial_factor`` for these unit rays
    config            : the sensor config the beams came from (or None)
    still             : every ray fired from ``pose`` (the sensor stood still, its beams from the body
                        origin; False for beams with origins of their own): ``origins`` are all
                        ``pose.position`` (one row seen R times, a stride-0 view: copy it before
                        writing) and ``directions`` are ``directions_sensor`` turned by ``pose``,
                        so a return at ``t`` is ``t * directions_sensor`` in the sensor frame
    """

    origins: np.ndarray
    directions: np.ndarray
    directions_sensor: np.ndarray
    ring: np.ndarray
    column: np.ndarray
    time_s: np.ndarray
    shape: tuple[int, int]
    range_min_m: float
    range_max_m: float
    pose: Pose
    axial_factor: np.ndarray | None = None
    config: Any = None
    still: bool = False

    def __post_init__(self) -> None:
        rows, cols = self.shape
        count = rows * cols
        expected = {
            "origins": ((count, 3), np.float64),
            "directions": ((count, 3), np.float64),
            "directions_sensor": ((count, 3), np.float64),
            "ring": ((count,), np.uint16),
            "column": ((count,), np.int32),
            "time_s": ((count,), np.float64),
        }
        if self.axial_factor is not None:
            expected["axial_factor"] = ((count,), np.float64)
        for name, (shape, dtype) in expected.items():
            array = getattr(self, name)
            if not isinstance(array, np.ndarray) or array.shape != shape or array.dtype != dtype:
                got = f"{array.dtype}{array.shape}" if isinstance(array, np.ndarray) else type(array).__name__
                raise ValueError(f"BeamSet.{name} must be {np.dtype(dtype)}{shape}, got {got}")
            array.setflags(write=False)

    @property
    def ray_count(self) -> int:
        return self.shape[0] * self.shape[1]

    @property
    def row(self) -> np.ndarray:
        """(R,) int32 row of each ray in ``shape``."""
        return (np.arange(self.ray_count, dtype=np.int64) // self.shape[1]).astype(np.int32)

    def elevation_deg(self) -> np.ndarray:
        """(R,) float64 elevation of each ray in its firing body frame, degrees (above the xy plane)."""
        return np.degrees(np.arcsin(np.clip(self.directions_sensor[:, 2], -1.0, 1.0)))

    def azimuth_deg(self) -> np.ndarray:
        """(R,) float64 azimuth in its firing body frame, degrees in (-180, 180], counter-clockwise from +x."""
        return np.degrees(np.arctan2(self.directions_sensor[:, 1], self.directions_sensor[:, 0]))
