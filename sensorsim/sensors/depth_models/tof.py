"""Time of flight (Azure Kinect DK): noise from the signal, invalid pixels, flying pixels.

Physics note 4.4. The Azure Kinect DK's specification gives a random error of at most 17 mm (1
sigma) over its operating range (NFOV unbinned: to 3.86 m) for 15-95 % reflectivity at 850 nm
(learn.microsoft.com, azure/kinect-dk/hardware-specification); its depth page lists why a pixel
is 0 (outside the illumination mask, saturated, too little signal, a filter outlier, multipath).
Here, per pixel with ``rho cos(theta)`` the surface's reflectance at incidence and z its depth:

- the signal ``A = rho cos(theta) / z**2`` against the spec's corner ``A_ref = rho_ref / z_ref**2``
  (15 % at 3.86 m); the 1-sigma range noise ``sigma_ref sqrt(A_ref / A)`` (shot-noise limited:
  17 mm at the corner, 1.8 mm for a 90 % target at 1 m). That law is this project's reading of
  the spec, not a published sigma(z, rho) curve;
- invalid where ``A < low_signal_ratio A_ref`` (too little signal; the ratio 0.25 is ASSUMED) or,
  with ``saturation_range_m``, ``A > 1 / saturation_range_m**2`` (saturated);
- depth edges: a pixel whose 3 x 3 neighbourhood spans more than ``edge_threshold_m`` (or has a
  pixel with no return) is an edge pixel. ``invalidate`` (what the SDK does: multipath and mixed
  signals at object edges give 0) drops it; ``mix`` casts ``edge_samples`` x ``edge_samples``
  sub-rays over the pixel and reports the signal-weighted mean depth ``sum A_i z_i / sum A_i``
  with ``A_i = 1 / z_i**2`` (the sub-rays' reflectance taken equal): the small-phase limit of the
  AMCW phasor sum, a flying pixel between the two surfaces (50 % over a 1 m / 2 m step: 1.20 m).

Not modelled: multipath interference (light bounced off a second surface; the SDK invalidates
much of it, the rest biases depth in corners), the systematic error (< 11 mm + 0.1 % of distance),
the illumination mask's shape, temperature drift.
"""

from __future__ import annotations

import numpy as np

from sensorsim.sensors.config import TimeOfFlightConfig
from sensorsim.sensors.depth_models.view import DepthView


def tof_sigma_m(depth_m: np.ndarray, reflectance: np.ndarray, config: TimeOfFlightConfig) -> np.ndarray:
    """The 1-sigma range noise of a surface of ``reflectance`` (rho cos theta) at ``depth_m``."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return config.sigma_ref_m * (depth_m / config.range_ref_m) * np.sqrt(config.reflectivity_ref / reflectance)


def edge_pixels(depth_m: np.ndarray, threshold_m: float) -> np.ndarray:
    """(H, W) True where the pixel's 3 x 3 neighbourhood spans more than ``threshold_m`` in depth
    or holds a pixel without a return (the image's border counts its own pixels only)."""
    padded = np.pad(depth_m, 1, mode="edge")
    height, width = depth_m.shape
    windows = [padded[1 + dv : 1 + dv + height, 1 + du : 1 + du + width] for dv in (-1, 0, 1) for du in (-1, 0, 1)]
    stack = np.stack(windows)
    missing = np.isnan(stack).any(axis=0)
    with np.errstate(invalid="ignore"):
        span = np.nanmax(np.where(np.isnan(stack), -np.inf, stack), axis=0) - np.nanmin(
            np.where(np.isnan(stack), np.inf, stack), axis=0
        )
    return np.isfinite(depth_m) & (missing | (span > threshold_m))


def mixed_depth(view: DepthView, rows: np.ndarray, columns: np.ndarray, samples: int) -> np.ndarray:
    """Flying-pixel depth of pixels (rows, columns): ``samples`` x ``samples`` sub-rays each, their
    depths weighted by 1 / z**2; NaN where no sub-ray hits."""
    offsets = (np.arange(samples) + 0.5) / samples - 0.5
    du, dv = np.meshgrid(offsets, offsets)
    u = (columns[:, None] + du.reshape(1, -1)).reshape(-1)
    v = (rows[:, None] + dv.reshape(1, -1)).reshape(-1)
    directions, axial = view.pixel_rays(u, v)
    t = view.cast(np.broadcast_to(view.position, directions.shape).copy(), directions)
    z = (t * axial).reshape(rows.shape[0], samples * samples)
    hit = np.isfinite(z) & (z > 0.0)
    weight = np.where(hit, 1.0 / np.where(hit, z, 1.0) ** 2, 0.0)
    total = weight.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0.0, (weight * np.where(hit, z, 0.0)).sum(axis=1) / total, np.nan)


def time_of_flight_depth(view: DepthView, config: TimeOfFlightConfig, rng: np.random.Generator) -> np.ndarray:
    """The Azure Kinect depth image of ``view`` (see the module docstring); one normal per pixel."""
    depth = view.depth_m.copy()
    reflectance = view.reflectance
    if reflectance is None:
        raise ValueError("the time-of-flight model needs the surfaces' reflectance")
    noise = rng.standard_normal(depth.shape)
    edges = edge_pixels(view.depth_m, config.edge_threshold_m)
    if config.edge_mode == "invalidate":
        depth[edges] = np.nan
    else:
        rows, columns = np.nonzero(edges)
        depth[rows, columns] = mixed_depth(view, rows, columns, config.edge_samples)
    reference = config.reflectivity_ref / config.range_ref_m**2
    with np.errstate(divide="ignore", invalid="ignore"):
        signal = reflectance / depth**2
        keep = np.isfinite(depth) & (signal >= config.low_signal_ratio * reference)
        if config.saturation_range_m is not None:
            keep &= signal <= 1.0 / config.saturation_range_m**2
        sigma = tof_sigma_m(depth, reflectance, config)
        return np.where(keep, depth + sigma * noise, np.nan)
