"""Rays of a spinning multi-channel LiDAR in its body frame.

The head spins about body +z. Column ``c`` starts at ``c * T`` with ``T = 1 / (columns * rotation_hz)``;
channel ``k`` fires at ``t = c * T + firing_offset_k``. The head angle then is
``start_azimuth + s * 360 * rotation_hz * t`` degrees (``s = -1`` clockwise seen from above, as
Velodyne, Ouster and Hesai heads turn; ``+1`` counter-clockwise), so a channel that fires late in
its column also points a little further round, as the real head does. The beam's azimuth is the
head angle plus the channel's ``azimuth_offset_deg`` (counter-clockwise positive); its elevation is
the channel's ``elevation_deg``. Azimuth 0 is body +x (forward), 90 is +y (left).
"""

from __future__ import annotations

import numpy as np

from sensorsim.sensors.beams import SensorFrameRays
from sensorsim.sensors.config import SpinningLidarConfig


def channel_rings(elevations_deg: np.ndarray) -> np.ndarray:
    """(K,) uint16 ring of each channel: its rank by elevation, 0 = lowest; ties keep channel order."""
    order = np.lexsort((np.arange(elevations_deg.shape[0]), elevations_deg))
    ring = np.empty(elevations_deg.shape[0], dtype=np.uint16)
    ring[order] = np.arange(elevations_deg.shape[0], dtype=np.uint16)
    return ring


def sensor_frame_rays(config: SpinningLidarConfig) -> SensorFrameRays:
    channels = config.channels
    elevation = np.array([c.elevation_deg for c in channels], dtype=np.float64)
    azimuth_offset = np.array([c.azimuth_offset_deg for c in channels], dtype=np.float64)
    firing_s = 1e-6 * np.array([c.firing_offset_us or 0.0 for c in channels], dtype=np.float64)

    rings_by_channel = channel_rings(elevation)
    rows = len(channels)
    channel_of_row = np.argsort(rings_by_channel)[::-1]  # row 0 = top ring
    ring_of_row = (rows - 1 - np.arange(rows)).astype(np.uint16)

    columns = config.columns
    # Distinct firing times: one per (offset group, column); most heads have one or a few groups.
    offsets, group_of_row = np.unique(firing_s[channel_of_row], return_inverse=True)
    column = np.arange(columns, dtype=np.float64)
    firing_times_s = (column[None, :] * config.column_period_s + offsets[:, None]).reshape(-1)
    firing_index = (group_of_row.reshape(-1, 1) * columns + np.arange(columns)[None, :]).reshape(-1)
    time_s = firing_times_s[firing_index].reshape(rows, columns)
    spin = -1.0 if config.spin_direction == "clockwise" else 1.0
    head_deg = config.start_azimuth_deg + spin * 360.0 * config.rotation_hz * time_s
    azimuth = np.radians(head_deg + azimuth_offset[channel_of_row][:, None])
    elev = np.radians(elevation[channel_of_row])[:, None]

    cos_elev = np.cos(elev)
    directions = np.empty((rows, columns, 3), dtype=np.float64)
    directions[..., 0] = cos_elev * np.cos(azimuth)
    directions[..., 1] = cos_elev * np.sin(azimuth)
    directions[..., 2] = np.sin(elev)

    return SensorFrameRays(
        directions=directions.reshape(-1, 3),
        ring=np.repeat(ring_of_row, columns),
        column=np.tile(np.arange(columns, dtype=np.int32), rows),
        time_s=time_s.reshape(-1),
        shape=(rows, columns),
        range_min_m=config.range_min_m,
        range_max_m=config.range_max_m,
        axial_factor=None,
        firing_times_s=firing_times_s,
        firing_index=firing_index,
    )
