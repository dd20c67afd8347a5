"""Quaternion interpolation shared by the sensor's trajectories (sensorsim.sensors.pose) and the
actors' (sensorsim.geometry.actors): one formula, so that both move the same way, bit for bit."""

from __future__ import annotations

import numpy as np


def slerp(q0: np.ndarray, q1: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Spherical interpolation of unit quaternions ``(N, 4)`` at ``weight (N,)`` in [0, 1], shorter arc.

    Nearly equal quaternions (half-angle between them below 1e-3 rad, where the sine ratio loses
    digits) fall back to normalised linear interpolation, which differs from slerp there by an
    angle of order theta**3 (about 1e-10 rad).
    """
    q0 = np.asarray(q0, dtype=np.float64)
    q1 = np.asarray(q1, dtype=np.float64)
    weight = np.asarray(weight, dtype=np.float64)[..., None]
    dot = np.sum(q0 * q1, axis=-1, keepdims=True)
    q1 = np.where(dot < 0.0, -q1, q1)
    dot = np.minimum(np.abs(dot), 1.0)
    theta = np.arccos(dot)
    sin_theta = np.sin(theta)
    near = sin_theta < 1e-3
    safe = np.where(near, 1.0, sin_theta)
    a = np.where(near, 1.0 - weight, np.sin((1.0 - weight) * theta) / safe)
    b = np.where(near, weight, np.sin(weight * theta) / safe)
    q = a * q0 + b * q1
    return q / np.linalg.norm(q, axis=-1, keepdims=True)
