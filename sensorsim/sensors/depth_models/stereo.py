"""Active stereo (Intel RealSense D4xx): depth from the disparity between two imagers.

Grunnet-Jepsen et al., "Tuning depth cameras for best performance" (Intel, rev. 1.9, section 3e)
and the D400 datasheet (section 4.5), physics note 4.1. Depth is the left imager's (the image's);
the right imager sits ``B = baseline_m`` to its right (camera +x, body -y). A point at depth Z has
the disparity ``d = f B / Z`` (f = fx in pixels) and appears at ``u - d`` in the right image. The
sensor reports, per pixel:

1. ``d' = d + N(0, subpixel**2)``: the matcher's subpixel error (Intel: 0.08 px typical), so the
   depth RMS error is ``Z**2 subpixel / (f B)`` to first order (15.1 mm at 2 m for the D435 at
   848 px, 90 deg, 50 mm);
2. ``d'`` rounded to ``disparity_step_px`` (the disparity's fixed-point step; 1/32 px by default,
   ASSUMED: five fractional bits);
3. ``Z' = f B / d'``, invalid (NaN) where ``d' > disparity_search_px`` (nearer than
   ``MinZ = f B / 126`` for the D4xx's 126-pixel search: 168 mm at 848 px), where ``d' <= 0``, in
   the left band the right imager does not see (``u - d < -0.5``: ``B f / Z`` pixels wide, 21.2 px
   at 1 m), and, with ``occlusion``, where a ray from the right imager to the point meets another
   surface first (the shadow beside a near object; the projector's own shadow is not cast).
"""

from __future__ import annotations

import numpy as np

from sensorsim.sensors.config import ActiveStereoConfig
from sensorsim.sensors.depth_models.view import DepthView

#: A second ray that stops this close before the point (relative, plus metres) still reaches it.
_REACH_RELATIVE = 1e-5
_REACH_M = 1e-4


def min_z_m(focal_px: float, config: ActiveStereoConfig) -> float:
    """The nearest depth the disparity search reaches, ``f B / disparity_search_px``, metres."""
    return focal_px * config.baseline_m / config.disparity_search_px


def rms_error_m(depth_m: float, focal_px: float, config: ActiveStereoConfig) -> float:
    """Intel's depth RMS error ``Z**2 subpixel / (f B)``, metres."""
    return depth_m**2 * config.subpixel_px / (focal_px * config.baseline_m)


def edge_band_px(depth_m: float, focal_px: float, config: ActiveStereoConfig) -> float:
    """Width of the invalid band at the left edge for a surface at ``depth_m``, ``B f / Z`` pixels."""
    return config.baseline_m * focal_px / depth_m


def active_stereo_depth(view: DepthView, config: ActiveStereoConfig, rng: np.random.Generator) -> np.ndarray:
    """The D4xx depth image of ``view`` (see the module docstring); draws one normal per pixel."""
    depth = view.depth_m
    height, width = depth.shape
    focal = view.intrinsics[0]
    fb = focal * config.baseline_m
    valid = np.isfinite(depth) & (depth > 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        disparity = np.where(valid, fb / depth, np.nan)
    noisy = disparity + config.subpixel_px * rng.standard_normal((height, width))
    if config.disparity_step_px > 0.0:
        noisy = np.round(noisy / config.disparity_step_px) * config.disparity_step_px
    u = np.arange(width, dtype=np.float64)[None, :]
    with np.errstate(invalid="ignore"):
        seen = valid & (noisy > 0.0) & (noisy <= config.disparity_search_px) & (u - disparity >= -0.5)
    if config.occlusion:
        seen &= ~_occluded(view, seen, config.baseline_m)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(seen, fb / noisy, np.nan)


def _occluded(view: DepthView, candidates: np.ndarray, baseline_m: float) -> np.ndarray:
    """(H, W) True where the right imager's ray to the pixel's surface point meets something first."""
    rows, columns = np.nonzero(candidates)
    directions, axial = view.pixel_rays(columns.astype(np.float64), rows.astype(np.float64))
    points = view.position + directions * (view.depth_m[rows, columns] / axial)[:, None]
    right = view.position + view.rotation @ np.array([0.0, -baseline_m, 0.0])
    toward = points - right
    distance = np.linalg.norm(toward, axis=1)
    t = view.cast(np.broadcast_to(right, toward.shape).copy(), toward / distance[:, None])
    blocked = np.zeros(candidates.shape, dtype=bool)
    blocked[rows, columns] = t < distance * (1.0 - _REACH_RELATIVE) - _REACH_M
    return blocked
