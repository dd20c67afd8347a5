"""Structured light (Kinect v1): Nguyen, Izadi & Lovell's axial and lateral noise (3DIMPVT 2012).

Physics note 4.2. With theta the angle between the ray and the surface normal:

- lateral: the depth edge lands ``sigma_L = 0.8 + 0.035 theta / (pi/2 - theta)`` pixels off
  (Eq. 1): each pixel reports the exact depth of the pixel nearest to itself plus a normal shift
  of sigma_L in u and v (its own theta);
- axial: ``sigma_z = 0.0012 + 0.0019 (z - 0.4)**2`` metres (Eq. 3, fitted for 10 <= theta <= 60
  deg and about 0.5-3 m; used as is below 10 deg and beyond), plus ``0.0001 / sqrt(z) theta**2 /
  (pi/2 - theta)**2`` above 60 deg: 1.88 mm at 1 m, 6.06 mm at 2 m.

Not modelled: the disparity's 1/8-pixel quantisation (Khoshelham & Elberink 2012; Nguyen's fit
already holds the error it causes), the IR projector's shadow, the sensor's holes on dark or
shiny surfaces. For those statistics of a real unit, the Redwood model (:mod:`.redwood`) with
its measured distortion.
"""

from __future__ import annotations

import math

import numpy as np

from sensorsim.sensors.depth_models.view import DepthView

#: theta is held below this (the formulas diverge at grazing incidence), radians
_GRAZING_RAD = math.radians(89.0)


def nguyen_axial_sigma_m(depth_m: np.ndarray, incidence_rad: np.ndarray) -> np.ndarray:
    """Nguyen et al.'s axial sigma, metres (Eq. 3 and its large-angle term)."""
    z = np.asarray(depth_m, dtype=np.float64)
    theta = np.minimum(np.asarray(incidence_rad, dtype=np.float64), _GRAZING_RAD)
    sigma = 0.0012 + 0.0019 * (z - 0.4) ** 2
    with np.errstate(invalid="ignore", divide="ignore"):
        steep = 0.0001 / np.sqrt(z) * theta**2 / (math.pi / 2.0 - theta) ** 2
    return np.where(theta > math.radians(60.0), sigma + steep, sigma)


def nguyen_lateral_sigma_px(incidence_rad: np.ndarray) -> np.ndarray:
    """Nguyen et al.'s lateral sigma, pixels (Eq. 1)."""
    theta = np.minimum(np.asarray(incidence_rad, dtype=np.float64), _GRAZING_RAD)
    return 0.8 + 0.035 * theta / (math.pi / 2.0 - theta)


def nguyen_depth(view: DepthView, rng: np.random.Generator) -> np.ndarray:
    """The Kinect v1 depth image of ``view`` (see the module docstring); three normals per pixel."""
    depth = view.depth_m
    incidence = view.incidence_rad
    if incidence is None:
        raise ValueError("the Nguyen model needs the incidence angles")
    height, width = depth.shape
    normals = rng.standard_normal((3, height, width))
    theta = np.nan_to_num(incidence, nan=0.0)
    lateral = nguyen_lateral_sigma_px(theta)
    rows = np.arange(height)[:, None]
    columns = np.arange(width)[None, :]
    u = np.clip(np.round(columns + lateral * normals[0]), 0, width - 1).astype(np.intp)
    v = np.clip(np.round(rows + lateral * normals[1]), 0, height - 1).astype(np.intp)
    shifted = depth[v, u]
    sigma = nguyen_axial_sigma_m(shifted, theta[v, u])
    return shifted + sigma * normals[2]
