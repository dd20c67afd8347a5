"""One detection model from the laser radar equation: signal, detection probability, range sigma.

Signal (physics note 2.1-2.2). The received power of an echo, in units where a target of
reflectivity 1 filling the beam head-on at 1 m gives 1, sums its sub-rays' (see
:mod:`sensorsim.sensors.footprint` for the energy shares ``w_i``)::

    P = sum_i w_i * rho_i * cos(theta_i) / R_i**2 * exp(-2 alpha R_i)

The detector sees it against Gaussian noise: ``SNR = SNR_ref * P / P_ref`` with ``P_ref =
rho_ref / R_ref**2`` the datasheet's "range at reflectivity" point (taken in clear air). A
threshold ``k = Phi^-1(1 - P_fa)`` on unit noise gives the false-alarm rate ``P_fa``; a return is
detected with probability ``P_d = Phi(SNR - k)``, and ``SNR_ref = k + Phi^-1(P_spec)`` makes
``P_d = P_spec`` at the datasheet point. Ouster's OS1 (10 % at 40 m, P_fa 1e-4, P_spec 0.9):
``k = 3.7190, SNR_ref = 5.0006``, and an 80 % target is detected with 0.9 out to 113.1 m
(datasheet: 120 m).

Range sigma against SNR (note 2.2, step 3): a sensor's table ``[(snr, sigma_m), ...]`` (Ouster's
OS1: 12 -> 0.10 m, 100 -> 0.03 m, 250 -> 0.015 m) interpolated log-log, held at the last sigma
above the last SNR and extrapolated below the first along the first segment; a table of one
point follows ``sigma = sigma_1 * sqrt(snr_1 / SNR)`` (the 1/sqrt(SNR) law, as LISA's
``dR / sqrt(2 SNR)``). The SNR scale is the detection model's; the preset says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

from sensorsim.sensors.config import DetectionConfig

_STANDARD = NormalDist()
_erfc = np.frompyfunc(math.erfc, 1, 1)


def normal_cdf(x: np.ndarray) -> np.ndarray:
    """Phi(x), the standard normal CDF, elementwise (libm's erfc: no SciPy at run time)."""
    values = np.asarray(x, dtype=np.float64)
    return 0.5 * np.asarray(_erfc(-values / math.sqrt(2.0)), dtype=np.float64)


@dataclass(frozen=True)
class DetectionModel:
    """A detector calibrated to one datasheet point (see the module docstring)."""

    threshold: float  # k = Phi^-1(1 - P_fa)
    snr_ref: float  # SNR at the datasheet point
    reference_power: float  # rho_ref / R_ref**2
    extinction_per_m: float  # alpha, two-way loss exp(-2 alpha R)

    @classmethod
    def from_config(cls, config: DetectionConfig) -> DetectionModel:
        threshold = _STANDARD.inv_cdf(1.0 - config.false_alarm_rate)
        return cls(
            threshold=threshold,
            snr_ref=threshold + _STANDARD.inv_cdf(config.probability),
            reference_power=config.reflectivity / config.range_m**2,
            extinction_per_m=config.extinction_per_m,
        )

    def snr(self, power: np.ndarray) -> np.ndarray:
        """SNR of echoes of received ``power`` (the module docstring's units)."""
        return self.snr_ref * np.asarray(power, dtype=np.float64) / self.reference_power

    def probability(self, snr: np.ndarray) -> np.ndarray:
        """P_d = Phi(SNR - k)."""
        return normal_cdf(np.asarray(snr, dtype=np.float64) - self.threshold)

    def range_at(self, reflectivity: float, probability: float, cosine: float = 1.0) -> float:
        """The clear-air range at which a target filling the beam is detected with ``probability``."""
        snr = self.threshold + _STANDARD.inv_cdf(probability)
        return math.sqrt(self.snr_ref * reflectivity * cosine / (snr * self.reference_power))


@dataclass(frozen=True)
class RangeSigma:
    """Range noise sigma (metres) against SNR from a sensor's table (see the module docstring)."""

    snr: tuple[float, ...]
    sigma_m: tuple[float, ...]

    def __call__(self, snr: np.ndarray) -> np.ndarray:
        log_snr = np.log(np.maximum(np.asarray(snr, dtype=np.float64), 1e-300))
        xs = np.log(np.asarray(self.snr))
        ys = np.log(np.asarray(self.sigma_m))
        if xs.shape[0] == 1:
            return np.exp(ys[0] + 0.5 * (xs[0] - log_snr))
        inside = np.interp(log_snr, xs, ys)  # held at both ends
        slope = (ys[1] - ys[0]) / (xs[1] - xs[0])
        below = ys[0] + slope * (log_snr - xs[0])
        return np.exp(np.where(log_snr < xs[0], below, inside))
