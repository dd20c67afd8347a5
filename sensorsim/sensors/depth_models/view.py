"""What a depth principle model sees of one frame: the exact depth image, the camera and the scene."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: cast(origins (n, 3), directions (n, 3) unit) -> t_hit (n,) float64, inf on a miss (world frame)
Caster = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class DepthView:
    """What a principle model sees of one frame.

    depth_m : (H, W) float64 exact z-depth, NaN where no surface. intrinsics : (fx, fy, cx, cy) px.
    position : (3,) the camera's optical centre, world. rotation : (3, 3) body to world (optical
    axis body +x, image u body -y, v body -z). reflectance : (H, W) rho cos(theta) of the surface
    hit (NaN where none), incidence_rad : (H, W) theta; each None when the model does not need it.
    cast : the scene's ray caster, for the second rays (occlusion, edge sub-rays).
    """

    depth_m: np.ndarray
    intrinsics: tuple[float, float, float, float]
    position: np.ndarray
    rotation: np.ndarray
    cast: Caster
    reflectance: np.ndarray | None = None
    incidence_rad: np.ndarray | None = None

    def pixel_rays(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World unit directions (n, 3) of image points ``(u, v)`` (pixel centres at integers) and
        their cosines with the optical axis (n,)."""
        fx, fy, cx, cy = self.intrinsics
        body = np.stack([np.ones(u.shape), -(u - cx) / fx, -(v - cy) / fy], axis=-1)
        body /= np.linalg.norm(body, axis=-1, keepdims=True)
        return body @ self.rotation.T, body[:, 0]
