"""Ray sets for the benchmarks: a spinning LiDAR sweep, a pinhole camera frame, random rays.

Every function returns ``(origins (R, 3) float32, directions (R, 3) float32)``, C-contiguous,
directions of unit length (computed in float64, rounded once).
"""

from __future__ import annotations

import numpy as np


def _pair(origin, directions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    directions = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    origins = np.broadcast_to(np.asarray(origin, dtype=np.float64).reshape(1, 3), directions.shape)
    return (
        np.ascontiguousarray(origins, dtype=np.float32),
        np.ascontiguousarray(directions, dtype=np.float32),
    )


def lidar_sweep(
    origin,
    channels: int = 128,
    columns: int = 2048,
    fov_up_deg: float = 22.5,
    fov_down_deg: float = -22.5,
) -> tuple[np.ndarray, np.ndarray]:
    """One full turn of a spinning multi-channel LiDAR at ``origin``.

    Channels are spread evenly from ``fov_up_deg`` (row 0) down to ``fov_down_deg`` (last row)
    of elevation; columns evenly over 360 degrees of azimuth, starting at +x and turning
    counter-clockwise about +z. Ray ``r = channel * columns + column``: R = channels * columns.
    """
    if channels < 1 or columns < 1:
        raise ValueError(f"channels and columns must be positive, got {channels} x {columns}")
    elevation = np.radians(np.linspace(fov_up_deg, fov_down_deg, channels))
    azimuth = 2.0 * np.pi * np.arange(columns) / columns
    el, az = np.meshgrid(elevation, azimuth, indexing="ij")
    directions = np.column_stack(
        [(np.cos(el) * np.cos(az)).ravel(), (np.cos(el) * np.sin(az)).ravel(), np.sin(el).ravel()]
    )
    return _pair(origin, directions)


def camera_frame(
    origin,
    look_at,
    width: int = 1280,
    height: int = 720,
    hfov_deg: float = 90.0,
) -> tuple[np.ndarray, np.ndarray]:
    """One ray per pixel centre of a pinhole camera at ``origin`` looking at ``look_at``.

    World +z is up in the image (if the view is vertical, +y is used instead); square pixels, the
    vertical field of view follows from ``hfov_deg`` and the aspect ratio. Row-major: ray
    ``r = row * width + column``, row 0 at the top, column 0 at the left.
    """
    if width < 1 or height < 1:
        raise ValueError(f"width and height must be positive, got {width} x {height}")
    if not 0.0 < hfov_deg < 180.0:
        raise ValueError(f"hfov_deg must be in (0, 180), got {hfov_deg!r}")
    origin = np.asarray(origin, dtype=np.float64)
    forward = np.asarray(look_at, dtype=np.float64) - origin
    norm = np.linalg.norm(forward)
    if not norm > 0.0:
        raise ValueError("look_at must differ from origin")
    forward /= norm
    up = np.array([0.0, 0.0, 1.0])
    if abs(forward @ up) > 0.999:
        up = np.array([0.0, 1.0, 0.0])
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    half_width = np.tan(np.radians(hfov_deg) / 2.0)
    pixel = 2.0 * half_width / width
    u = (np.arange(width) + 0.5 - width / 2.0) * pixel  # to the right
    v = (height / 2.0 - np.arange(height) - 0.5) * pixel  # upwards
    vv, uu = np.meshgrid(v, u, indexing="ij")
    directions = forward + uu.reshape(-1, 1) * right + vv.reshape(-1, 1) * true_up
    return _pair(origin, directions)


def random_rays(bounds, n: int = 1_000_000, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``n`` rays with origins uniform in the box ``bounds`` ((2, 3): lower, upper corner) and
    directions uniform on the unit sphere (normalised Gaussian triples). Deterministic per seed.
    """
    bounds = np.asarray(bounds, dtype=np.float64)
    if bounds.shape != (2, 3):
        raise ValueError(f"bounds must have shape (2, 3), got {bounds.shape}")
    rng = np.random.default_rng(seed)
    origins = rng.uniform(bounds[0], bounds[1], size=(n, 3))
    directions = rng.standard_normal(size=(n, 3))
    while True:  # a zero triple has no direction; redraw it (never happens in practice)
        degenerate = np.linalg.norm(directions, axis=1) < 1e-12
        if not degenerate.any():
            break
        directions[degenerate] = rng.standard_normal(size=(int(degenerate.sum()), 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    return np.ascontiguousarray(origins, dtype=np.float32), np.ascontiguousarray(directions, dtype=np.float32)


#: The orders a sweep or a frame can be handed to an engine in, all as flat (R, 3) arrays:
#: "row-major" as the grid is laid out, "tiles" in 4 x 4 tiles of neighbours, tile after tile
#: (each tile row-major), the order packet tracers want (an Embree packet of 16, or of 8 as
#: two 4 x 2 halves). sensorsim also takes the grid itself ("grid": its (rows, columns, 3) view).
ORDERS = ("row-major", "tiles")
TILE = 4


def tile_order(rows: int, columns: int, tile: int = TILE) -> np.ndarray:
    """(rows * columns,) intp: the row-major indices of a grid taken tile by tile.

    Tiles of ``tile x tile`` cells cover the grid left to right, then top to bottom; a cell's
    index within its tile is row-major. Tiles on the last rows or columns are cut to fit, so
    every cell appears exactly once (the result is a permutation of ``arange(rows * columns)``).
    """
    if rows < 1 or columns < 1 or tile < 1:
        raise ValueError(f"rows, columns and tile must be positive, got {rows}, {columns}, {tile}")
    row = np.arange(rows)[:, None]
    column = np.arange(columns)[None, :]
    tile_row, tile_column = row // tile, column // tile
    # Sort key: tile row, then tile column, then the cell's row, then its column.
    key = ((tile_row * ((columns + tile - 1) // tile) + tile_column) * tile + row % tile) * columns + column
    return np.argsort(key.reshape(-1), kind="stable").astype(np.intp)
