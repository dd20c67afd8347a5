"""A beam's footprint sampled by sub-rays: their layout, their share of the pulse's energy, their directions.

Layout (rings, after HELIOS++'s ``ScanningDevice::prepareSimulation``; physics note 1.2). For
``Q`` rings, ring ``k = 0 .. Q - 1`` holds ``floor(2 pi k)`` sub-rays (1 on the axis at k = 0)
spread evenly in angle from the horizontal axis, ``phi_j = 2 pi j / n_k``; so 1, 7, 19, 37 or 62
sub-rays for Q = 1 .. 5. Ring ``k`` lies at the fraction ``f_k = k / (Q - 1)`` of the 1/e^2
half-divergence (the outer ring on the 1/e^2 edge, as RGL puts its outer ring: note 1.4; HELIOS
puts its rings at ``k theta / Q``, partly outside the cone). The beam may be elliptical: a
sub-ray's angular offsets from the axis are::

    a_h = f_k * (theta_h / 2) * cos(phi_j)      (horizontal: along the spin, body z x beam)
    a_v = f_k * (theta_v / 2) * sin(phi_j)      (vertical: beam x horizontal, toward body +z)

with ``theta_h, theta_v`` the full 1/e^2 divergences.

Energy. The pulse is a Gaussian beam, irradiance ``exp(-2 r^2 / w^2)`` in the normalised radius
``r = sqrt((a_h / (theta_h/2))^2 + (a_v / (theta_v/2))^2)`` (w the 1/e^2 radius, note 1.1). Each ring
stands for the annulus from halfway to the previous ring to halfway to the next (the centre for
ring 0, infinity for the outer ring), whose energy ``exp(-2 r_in^2) - exp(-2 r_out^2)`` its
sub-rays share equally: the weights sum to 1, so a target filling the footprint gets all of it
(HELIOS's "improved" energy model does the same with other annulus edges).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

#: ring counts of the layout: sub-rays -> rings Q
RINGS_OF_COUNT = {1: 1, 7: 2, 19: 3, 37: 4, 62: 5}


def ring_sizes(rings: int) -> list[int]:
    """Sub-rays on each ring: 1, then floor(2 pi k)."""
    return [1] + [int(math.floor(2.0 * math.pi * k)) for k in range(1, rings)]


@lru_cache(maxsize=32)
def subray_layout(count: int, divergence_h_rad: float, divergence_v_rad: float) -> tuple[np.ndarray, np.ndarray]:
    """``(offsets, weights)`` of ``count`` sub-rays (1, 7, 19, 37, 62): offsets (N, 2) float64
    angles ``(a_h, a_v)`` in radians from the axis, weights (N,) float64 energy shares summing to
    1 (see the module docstring). Sub-ray 0 is the axis. Read-only arrays."""
    if count not in RINGS_OF_COUNT:
        raise ValueError(f"sub-ray count must be one of {sorted(RINGS_OF_COUNT)}, got {count}")
    rings = RINGS_OF_COUNT[count]
    sizes = ring_sizes(rings)
    offsets = np.zeros((count, 2), dtype=np.float64)
    weights = np.zeros(count, dtype=np.float64)
    step = 1.0 / (rings - 1) if rings > 1 else 0.0
    position = 0
    for k, size in enumerate(sizes):
        fraction = k * step
        inner = 0.0 if k == 0 else (k - 0.5) * step
        energy = math.exp(-2.0 * inner * inner) - (0.0 if k == rings - 1 else math.exp(-2.0 * ((k + 0.5) * step) ** 2))
        phi = 2.0 * np.pi * np.arange(size) / size
        offsets[position : position + size, 0] = fraction * 0.5 * divergence_h_rad * np.cos(phi)
        offsets[position : position + size, 1] = fraction * 0.5 * divergence_v_rad * np.sin(phi)
        weights[position : position + size] = energy / size
        position += size
    offsets.setflags(write=False)
    weights.setflags(write=False)
    return offsets, weights


def footprint_diameter_m(range_m: float, divergence_rad: float, exit_diameter_m: float = 0.0) -> float:
    """The 1/e^2 footprint diameter ``D(R) = D0 + 2 R tan(theta / 2)`` (note 1.1), metres."""
    return exit_diameter_m + 2.0 * range_m * math.tan(0.5 * divergence_rad)


def subray_directions(directions: np.ndarray, up: np.ndarray, offsets: np.ndarray) -> np.ndarray:
    """(n * N, 3) float64 unit sub-ray directions, each beam's N sub-rays adjacent (beam-major),
    so that they are cast together as the core's packets form.

    directions : (n, 3) unit beam axes (world). up : (3,) the sensor's body z in the world, which
    fixes the horizontal axis ``normalise(up x d)`` (the body y axis for a beam along up).
    offsets : (N, 2) from :func:`subray_layout`."""
    d = np.asarray(directions, dtype=np.float64)
    horizontal = np.cross(np.broadcast_to(up, d.shape), d)
    norm = np.linalg.norm(horizontal, axis=1)
    along_up = norm < 1e-12
    if np.any(along_up):  # a beam along the body z axis: any horizontal axis will do
        horizontal[along_up] = np.cross(d[along_up], np.cross(np.broadcast_to(up, d.shape)[along_up], [1.0, 0.0, 0.0]))
        norm[along_up] = np.linalg.norm(horizontal[along_up], axis=1)
    horizontal /= norm[:, None]
    vertical = np.cross(d, horizontal)
    # d + tan(a_h) h + tan(a_v) v over its length sqrt(1 + tan^2 a_h + tan^2 a_v): d, h, v are
    # orthonormal. As one product of each sub-ray's three coefficients with each beam's basis
    # (3.5x as fast as three broadcast sums: docs/decisions.md). NumPy may hand the small products
    # to BLAS, whose last bits can differ between CPUs (as its vectorised loops' do, see measure.py).
    tan_h = np.tan(offsets[:, 0])
    tan_v = np.tan(offsets[:, 1])
    scale = 1.0 / np.sqrt(1.0 + tan_h * tan_h + tan_v * tan_v)
    coefficients = np.stack([scale, tan_h * scale, tan_v * scale], axis=1)  # (N, 3)
    basis = np.stack([d, horizontal, vertical], axis=1)  # (n, 3, 3): rows d, h, v
    return np.matmul(coefficients, basis).reshape(-1, 3)
