"""A LiDAR's physics as the measurement runs it: the footprint's sub-rays, the echo rule, the
return mode and the detection model, made once from a :class:`~sensorsim.sensors.config.PhysicsConfig`.

:class:`~sensorsim.sensors.return_models.RangeReturns` holds one (``physics``) when the config
turns physics on; the scan pipeline then casts every beam's sub-rays and measures echoes
(:mod:`sensorsim.sensors.echoes`) instead of one ray per beam.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from sensorsim.sensors.config import PhysicsConfig
from sensorsim.sensors.detection import DetectionModel, RangeSigma
from sensorsim.sensors.footprint import subray_layout

#: Most echoes of one beam that go on to detection and selection: its strongest ones (Ouster's
#: hardware keeps the two strongest; a dual mode needs the strongest, the last and a second).
MAX_ECHOES = 4


@dataclass(frozen=True, eq=False)
class LidarPhysics:
    """offsets (N, 2) rad and weights (N,) of the sub-rays; echo_separation_m; return_mode and
    dual as the config has them; detection (None: every echo detected); sigma (None: the
    config's constant ``range_noise_sigma_m``); wavelength_nm for the materials."""

    offsets: np.ndarray
    weights: np.ndarray
    echo_separation_m: float
    return_mode: str
    dual: str | None
    detection: DetectionModel | None
    sigma: RangeSigma | None
    wavelength_nm: float = 905.0

    @property
    def subrays(self) -> int:
        return int(self.weights.shape[0])

    @property
    def candidates(self) -> int:
        """Echo slots per beam (the random draws are per slot, hit or not)."""
        return min(self.subrays, MAX_ECHOES)

    @property
    def reports(self) -> int:
        """Points a beam can give: 2 in a dual mode, else 1."""
        return 2 if self.return_mode == "dual" else 1

    @property
    def extinction_per_m(self) -> float:
        return 0.0 if self.detection is None else self.detection.extinction_per_m


@lru_cache(maxsize=64)
def lidar_physics(config: PhysicsConfig) -> LidarPhysics | None:
    """The runtime model of ``config`` (None when it is not enabled); made once per config."""
    if not config.enabled:
        return None
    horizontal, vertical = config.divergence_pair_mrad
    offsets, weights = subray_layout(config.subrays, 1e-3 * horizontal, 1e-3 * vertical)
    sigma = None
    if config.range_sigma_snr is not None:
        sigma = RangeSigma(
            snr=tuple(p[0] for p in config.range_sigma_snr), sigma_m=tuple(p[1] for p in config.range_sigma_snr)
        )
    detection = None if config.detection is None else DetectionModel.from_config(config.detection)
    if detection is not None and not math.isfinite(detection.snr_ref):
        raise ValueError("detection calibration gives no finite SNR")
    return LidarPhysics(
        offsets=offsets,
        weights=weights,
        echo_separation_m=config.echo_separation_m,
        return_mode=config.return_mode,
        dual=config.dual,
        detection=detection,
        sigma=sigma,
        wavelength_nm=config.wavelength_nm,
    )
