"""Rays of a spinning multi-channel LiDAR in its body frame.

The head spins about body +z. Column ``c`` starts at ``c * T`` with ``T = 1 / (columns * rotation_hz)``;
channel ``k`` fires at ``t = c * T + firing_offset_k``. The head angle then is
``start_azimuth + s * 360 * rotation_hz * t`` degrees (``s = -1`` clockwise seen from above, as
Velodyne, Ouster and Hesai heads turn; ``+1`` counter-clockwise), so a channel that fires late in
its column also points a little further round, as the real head does. The beam's azimuth is the
head angle plus the channel's ``azimuth_offset_deg`` (counter-clockwise positive); its elevation is
the channel's ``elevation_deg``. Azimuth 0 is body +x (forward), 90 is +y (left).

A channel's ``origin_m`` is a point of the head: at head angle h it is ``Rz(h) origin_m``, so that
the beam origin turns with the head as a real beam origin does. When no channel has one, every
beam starts at the body origin and no origins are made (``SensorFrameRays.origins`` is None). A
column window fires only its columns, in time order (a window that wraps past column 0 fires
0 .. last first, at the start of the rotation).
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

    fired = fired_columns(config)
    columns = fired.shape[0]
    # Distinct firing times: one per (offset group, column); most heads have one or a few groups.
    offsets, group_of_row = np.unique(firing_s[channel_of_row], return_inverse=True)
    column = fired.astype(np.float64)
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
        column=np.tile(fired.astype(np.int32), rows),
        time_s=time_s.reshape(-1),
        shape=(rows, columns),
        range_min_m=config.range_min_m,
        range_max_m=config.range_max_m,
        axial_factor=None,
        firing_times_s=firing_times_s,
        firing_index=firing_index,
        origins=beam_origins(config, channel_of_row, np.radians(head_deg)),
    )


def fired_columns(config: SpinningLidarConfig) -> np.ndarray:
    """(C,) int64 the columns a rotation fires, in time order: all, or the column window's."""
    if config.column_window is None:
        return np.arange(config.columns, dtype=np.int64)
    first, last = config.column_window
    return np.sort((first + np.arange(config.fired_columns, dtype=np.int64)) % config.columns)


def beam_origins(config: SpinningLidarConfig, channel_of_row: np.ndarray, head_rad: np.ndarray) -> np.ndarray | None:
    """(R, 3) float64 body-frame origins of the rays (rows x columns, row-major) at head angles
    ``head_rad`` (rows, columns): each channel's ``origin_m`` turned by the head; None when no
    channel has one (every beam starts at the body origin)."""
    if all(channel.origin_m is None for channel in config.channels):
        return None
    head = np.array([channel.origin_m or (0.0, 0.0, 0.0) for channel in config.channels], dtype=np.float64)
    head = head[channel_of_row][:, None, :]
    cos_head, sin_head = np.cos(head_rad), np.sin(head_rad)
    origins = np.empty(head_rad.shape + (3,), dtype=np.float64)
    origins[..., 0] = cos_head * head[..., 0] - sin_head * head[..., 1]
    origins[..., 1] = sin_head * head[..., 0] + cos_head * head[..., 1]
    origins[..., 2] = head[..., 2]
    return origins.reshape(-1, 3)
