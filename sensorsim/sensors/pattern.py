"""Rays of a non-spinning LiDAR pattern (rosette or raster) in its body frame, centred on body +x.

A direction at angle ``alpha`` off the +x axis, rotated ``psi`` from +y toward +z, is
``(cos alpha, sin alpha cos psi, sin alpha sin psi)``.

Rosette (Risley prism pair). Each prism deflects the beam by ``delta = fov / 4`` toward its current
angle ``phi_i = 2 pi f_i t + phase_i``. To first order in the small deflections the two add as
2-D vectors, ``(dy, dz) = delta (cos phi_1 + cos phi_2, sin phi_1 + sin phi_2)``, and
``alpha = |(dy, dz)|`` reaches ``2 delta = fov / 2`` where the two prisms line up. This is the
first-order Risley model (thin prisms); the exact ray trace through two wedges bends the petals
slightly but fills the same cone. Counter-rotating prisms (``f_1 f_2 < 0``) give a rosette whose
petals pass through the centre ``|f_1 - f_2|`` times a second and whose orientation turns at
``(f_1 + f_2) / 2`` turns a second; non-commensurate rates never retrace it.

Raster. Beams at the centres of an even ``rows x columns`` grid of elevation and azimuth angles,
row 0 at the top, column 0 on the left (+y).
"""

from __future__ import annotations

import numpy as np

from sensorsim.sensors.beams import SensorFrameRays
from sensorsim.sensors.config import PatternLidarConfig, RosettePattern


def _off_axis(alpha: np.ndarray, psi: np.ndarray) -> np.ndarray:
    sin_alpha = np.sin(alpha)
    return np.stack([np.cos(alpha), sin_alpha * np.cos(psi), sin_alpha * np.sin(psi)], axis=-1)


def sensor_frame_rays(config: PatternLidarConfig, start_time_s: float = 0.0) -> SensorFrameRays:
    """``start_time_s`` drives the rosette's prism angles (absolute time), so consecutive scans continue it."""
    rows, columns = config.shape
    count = rows * columns
    pattern = config.pattern
    if isinstance(pattern, RosettePattern):
        time_s = np.arange(count, dtype=np.float64) / pattern.points_per_second
        delta = np.radians(pattern.fov_deg) / 4.0
        absolute = start_time_s + time_s
        phi = [
            2.0 * np.pi * f * absolute + np.radians(phase)
            for f, phase in zip(pattern.rotor_frequencies_hz, pattern.rotor_phases_deg)
        ]
        dy = delta * (np.cos(phi[0]) + np.cos(phi[1]))
        dz = delta * (np.sin(phi[0]) + np.sin(phi[1]))
        directions = _off_axis(np.hypot(dy, dz), np.arctan2(dz, dy))
        ring = np.zeros(count, dtype=np.uint16)
        column = np.arange(count, dtype=np.int32)
    else:
        v_step = pattern.v_fov_deg / rows
        h_step = pattern.h_fov_deg / columns
        elevation = np.radians(pattern.v_fov_deg / 2.0 - (np.arange(rows) + 0.5) * v_step)
        azimuth = np.radians(pattern.h_fov_deg / 2.0 - (np.arange(columns) + 0.5) * h_step)
        cos_elev = np.cos(elevation)[:, None]
        directions = np.empty((rows, columns, 3), dtype=np.float64)
        directions[..., 0] = cos_elev * np.cos(azimuth)[None, :]
        directions[..., 1] = cos_elev * np.sin(azimuth)[None, :]
        directions[..., 2] = np.sin(elevation)[:, None]
        directions = directions.reshape(-1, 3)
        time_s = np.arange(count, dtype=np.float64) * (config.scan_duration_s / count)
        ring = np.repeat((rows - 1 - np.arange(rows)).astype(np.uint16), columns)
        column = np.tile(np.arange(columns, dtype=np.int32), rows)
    if config.scan_duration_s == 0.0:  # a flash: every beam at once
        firing_times_s, firing_index = np.zeros(1), np.zeros(count, dtype=np.intp)
    else:
        firing_times_s, firing_index = time_s, np.arange(count, dtype=np.intp)
    return SensorFrameRays(
        directions=directions,
        ring=ring,
        column=column,
        time_s=time_s,
        shape=(rows, columns),
        range_min_m=config.range_min_m,
        range_max_m=config.range_max_m,
        axial_factor=None,
        firing_times_s=firing_times_s,
        firing_index=firing_index,
    )
