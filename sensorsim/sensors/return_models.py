"""What a sensor reports for each ray it fired: the measurement model of each kind.

A LiDAR reports a range along the beam (:class:`RangeReturns`), a depth camera a z-depth along
its optical axis (:class:`DepthReturns`). Each holds its numbers (noise, resolution, gates,
dropout), computes its returns in NumPy (:meth:`gate`, the reference) and gives the native
kernel's parameters for the same model (:meth:`kernel_parameters`), so that
:mod:`sensorsim.sensors.measure` runs either without asking which kind it has. A sensor model's
``measurement`` is one of these (:mod:`sensorsim.sensors.sensor_models`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Literal

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.image import Intrinsics
from sensorsim.sensors.lidar_physics import LidarPhysics


@dataclass(frozen=True)
class RangeReturns:
    """A LiDAR's measurement: the range along the beam, with Gaussian noise of ``noise_sigma_m``,
    rounded to ``resolution_m`` (0: not), kept within ``range_min_m .. range_max_m``, each return
    lost with ``dropout_probability`` (see :mod:`sensorsim.sensors.measure`). Its image is a
    range image. ``physics`` (None: off) is the footprint, echo and detection model the scan
    pipeline measures with instead (:mod:`sensorsim.sensors.echoes`), unless ``ideal``."""

    range_min_m: float
    range_max_m: float
    resolution_m: float
    noise_sigma_m: float
    dropout_probability: float
    physics: LidarPhysics | None = None

    image_kind: ClassVar[Literal["range", "depth"]] = "range"
    intrinsics: ClassVar[Intrinsics | None] = None

    @property
    def noisy(self) -> bool:
        return self.noise_sigma_m > 0.0

    def gate(
        self, t: np.ndarray, axial: np.ndarray | None, normal: np.ndarray | None, ideal: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """``(valid, range_m, None)`` of rays cast ``t`` far (float64, written over), with their
        standard normal draws (None: no noise); the NumPy reference of the native kernel."""
        range_m = t
        if normal is not None:
            range_m += self.noise_sigma_m * normal
        if not ideal and self.resolution_m > 0.0:
            step = self.resolution_m
            np.round(range_m / step, out=range_m)
            range_m *= step
        valid = (range_m >= self.range_min_m) & (range_m <= self.range_max_m)
        return valid, range_m, None

    def kernel_parameters(self, *, noise: bool, dropout: bool, ideal: bool) -> dict[str, float | bool]:
        """The native kernel's ``ReturnModel`` of this measurement (src/core/measure.h)."""
        return dict(
            noise=noise,
            quantise=not ideal and self.resolution_m > 0.0,
            dropout=dropout,
            sigma_m=self.noise_sigma_m,
            step_m=self.resolution_m,
            range_min_m=self.range_min_m,
            range_max_m=self.range_max_m,
            dropout_probability=self.dropout_probability,
        )


@dataclass(frozen=True)
class DepthReturns:
    """A depth camera's measurement: the z-depth along the optical axis, with Gaussian noise of
    ``noise_c0_m + noise_c1 * z + noise_c2_per_m * z**2``, kept within ``depth_min_m ..
    depth_max_m``, each pixel lost with ``dropout_probability``; ``intrinsics`` go with its image."""

    depth_min_m: float
    depth_max_m: float
    noise_c0_m: float
    noise_c1: float
    noise_c2_per_m: float
    dropout_probability: float
    intrinsics: Intrinsics

    image_kind: ClassVar[Literal["range", "depth"]] = "depth"

    @property
    def noisy(self) -> bool:
        return (self.noise_c0_m, self.noise_c1, self.noise_c2_per_m) != (0.0, 0.0, 0.0)

    def gate(
        self, t: np.ndarray, axial: np.ndarray | None, normal: np.ndarray | None, ideal: bool
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """``(valid, range_m, depth_m)`` of pixels cast ``t`` far (float64, written over) whose rays
        make ``axial`` cosines with the optical axis, with their standard normal draws (None: no
        noise); the NumPy reference of the native kernel."""
        if axial is None:
            raise InvalidInputError("beams", "a depth camera's BeamSet has axial factors")
        depth = t
        depth *= axial
        if normal is not None:
            sigma = self.noise_c0_m + depth * (self.noise_c1 + self.noise_c2_per_m * depth)
            depth += sigma * normal
        valid = (depth >= self.depth_min_m) & (depth <= self.depth_max_m)
        return valid, depth / axial, depth

    def kernel_parameters(self, *, noise: bool, dropout: bool, ideal: bool) -> dict[str, float | bool]:
        """The native kernel's ``ReturnModel`` of this measurement (src/core/measure.h)."""
        return dict(
            depth_camera=True,
            noise=noise,
            dropout=dropout,
            c0_m=self.noise_c0_m,
            c1=self.noise_c1,
            c2_per_m=self.noise_c2_per_m,
            depth_min_m=self.depth_min_m,
            depth_max_m=self.depth_max_m,
            dropout_probability=self.dropout_probability,
        )


Measurement = RangeReturns | DepthReturns
