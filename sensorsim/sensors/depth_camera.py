"""Pixel rays of a pinhole depth camera in its body frame.

The optical axis is body +x; image u grows to the right (body -y) and v downward (body -z). Pixel
``(u, v)`` (centres at integer coordinates) looks along the camera-frame vector
``((u - cx) / fx, (v - cy) / fy, 1)``, which in the body frame is ``(1, -(u - cx) / fx, -(v - cy) / fy)``.
Its ``axial_factor`` is the cosine of its angle to the optical axis, the x component of the unit
ray, so the z-depth of a hit at distance ``t`` is ``t * axial_factor``. All pixels fire at once
(global shutter): ``time_s`` is 0. ``ring`` is ``height - 1 - v`` (0 = the bottom row, the lowest
elevation), ``column`` is ``u``.
"""

from __future__ import annotations

import numpy as np

from sensorsim.sensors.beams import SensorFrameRays
from sensorsim.sensors.config import DepthCameraConfig


def sensor_frame_rays(config: DepthCameraConfig) -> SensorFrameRays:
    fx, fy, cx, cy = config.intrinsics
    height, width = config.shape
    right = (np.arange(width, dtype=np.float64) - cx) / fx  # camera x, (W,)
    down = (np.arange(height, dtype=np.float64) - cy) / fy  # camera y, (H,)
    inverse_norm = 1.0 / np.sqrt(1.0 + right[None, :] ** 2 + down[:, None] ** 2)  # (H, W)
    directions = np.empty((height, width, 3), dtype=np.float64)
    directions[..., 0] = inverse_norm
    directions[..., 1] = -right[None, :] * inverse_norm
    directions[..., 2] = -down[:, None] * inverse_norm
    axial = inverse_norm.reshape(-1)
    return SensorFrameRays(
        directions=directions.reshape(-1, 3),
        ring=np.repeat((height - 1 - np.arange(height)).astype(np.uint16), width),
        column=np.tile(np.arange(width, dtype=np.int32), height),
        time_s=np.zeros(height * width, dtype=np.float64),
        shape=(height, width),
        range_min_m=config.depth_min_m,
        range_max_m=config.depth_max_m / float(axial.min()),
        axial_factor=axial.copy(),
        firing_times_s=np.zeros(1),
        firing_index=np.zeros(height * width, dtype=np.intp),
    )
