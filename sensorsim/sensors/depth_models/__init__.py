"""Depth cameras by how they measure: the principle models a depth camera's ``principle`` names.

Each model takes the camera's exact z-depth image and what it needs of the scene
(:class:`DepthView`) and returns the image the sensor would report, NaN where it reports
nothing (0 in a 16UC1 image, REP 118):

- ``active_stereo`` (:mod:`.stereo`): RealSense D4xx, noise in the disparity domain;
- ``time_of_flight`` (:mod:`.tof`): Azure Kinect DK, signal-driven noise and invalidation, flying pixels;
- ``structured_light`` (:mod:`.structured_light`, :mod:`.redwood`): Kinect v1, Nguyen et al.'s
  noise, or the Redwood model of Open3D's ``t.io.DepthNoiseSimulator``.

The scan pipeline (:class:`~sensorsim.sensors.scan.ScanPipeline`) runs them on a depth camera's
image when its config has a principle and the scan is not ideal.
"""

from __future__ import annotations

import numpy as np

from sensorsim.sensors.config import (
    ActiveStereoConfig,
    DepthCameraConfig,
    StructuredLightConfig,
    TimeOfFlightConfig,
)
from sensorsim.sensors.depth_models.redwood import redwood_depth
from sensorsim.sensors.depth_models.stereo import active_stereo_depth
from sensorsim.sensors.depth_models.structured_light import nguyen_depth
from sensorsim.sensors.depth_models.tof import time_of_flight_depth
from sensorsim.sensors.depth_models.view import Caster, DepthView


def needs_surface(config: DepthCameraConfig) -> tuple[bool, bool]:
    """(reflectance, incidence): what the config's principle reads of the surfaces."""
    principle = config.principle
    if isinstance(principle, TimeOfFlightConfig):
        return True, False
    if isinstance(principle, StructuredLightConfig) and principle.model == "nguyen":
        return False, True
    return False, False


def apply_principle(config: DepthCameraConfig, view: DepthView, rng: np.random.Generator) -> np.ndarray:
    """The (H, W) float64 depth image ``config``'s principle reports for ``view``, NaN where none."""
    principle = config.principle
    if isinstance(principle, ActiveStereoConfig):
        return active_stereo_depth(view, principle, rng)
    if isinstance(principle, TimeOfFlightConfig):
        return time_of_flight_depth(view, principle, rng)
    if isinstance(principle, StructuredLightConfig):
        if principle.model == "redwood":
            return redwood_depth(view.depth_m, principle.distortion_model_path, rng)
        return nguyen_depth(view, rng)
    raise ValueError(f"no principle model for {principle!r}")


__all__ = ["DepthView", "Caster", "apply_principle", "needs_surface"]
