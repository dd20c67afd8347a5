"""A procedural terrain: a jittered, hilly heightfield grid, closed into a solid block by default.

The square ``size_m`` x ``size_m`` is centred on the origin, z up. Heights are a sum of Gaussian
hills and hollows plus fractal value noise (octaves from a quarter of the size down to two grid
cells), evaluated at each vertex. Interior vertices are jittered in x and y by up to 0.15 of a cell:
enough that no two triangles share a plane or an exact axis-aligned edge, small enough that no
triangle folds over or collapses (for a cell of side 1 and corners moved by at most 0.15 on each
axis, every triangle's projected doubled area stays above (1 - 0.3)^2 - 0.3 (1 + 0.3) = 0.1).

With ``closed=True`` vertical skirts go down from the border to a flat bottom 10 m below the
lowest point, so the block is watertight (border vertices are not jittered, so the skirts and the
bottom are planar). The bottom is cut into one strip per grid column plus a fan at each end, so
its vertices are exactly the skirts' lower vertices: no T-junctions.
"""

from __future__ import annotations

import numpy as np

from sensorsim.scenes.primitives import quads_to_triangles
from sensorsim.scenes.procedural import MeshAssembly, ProceduralMesh

JITTER = 0.15  # of a cell, per axis; see the bound in the module docstring
HILLS = 12
SKIRT_DEPTH = 10.0  # m below the lowest point of the surface


def terrain(
    triangles_target: int = 2_000_000,
    seed: int = 0,
    size_m: float = 1000.0,
    closed: bool = True,
) -> ProceduralMesh:
    """A hilly heightfield of about ``triangles_target`` triangles over ``size_m`` squared.

    Deterministic for a given set of arguments. The suggested sensor pose is 2 m above the
    centre, looking at the ground an eighth of the size ahead along +x.
    """
    if triangles_target < 1:
        raise ValueError(f"triangles_target must be positive, got {triangles_target!r}")
    if not size_m > 0:
        raise ValueError(f"size_m must be positive, got {size_m!r}")
    n = _cells_per_side(triangles_target, closed)
    rng = np.random.default_rng(seed)
    height = _height_function(rng, float(size_m), float(size_m) / n)

    axis = np.linspace(-size_m / 2.0, size_m / 2.0, n + 1)
    x, y = np.meshgrid(axis, axis, indexing="ij")  # vertex (i, j) is x[i], y[j], at id i (n+1) + j
    jitter = rng.uniform(-JITTER, JITTER, size=(2, n - 1, n - 1)) * (size_m / n)
    x[1:-1, 1:-1] += jitter[0]
    y[1:-1, 1:-1] += jitter[1]
    z = height(x, y)
    surface = np.column_stack([x.ravel(), y.ravel(), z.ravel()])

    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    base = (i * (n + 1) + j).ravel()
    quads = np.column_stack([base, base + n + 1, base + n + 2, base + 1])  # +x then +y: faces +z
    assembly = MeshAssembly()
    if closed:
        vertices, faces = _closed_block(surface, quads_to_triangles(quads), n, float(z.min()) - SKIRT_DEPTH)
        assembly.add("terrain", vertices, faces)
    else:
        assembly.add("terrain", surface, quads_to_triangles(quads))

    ground = float(height(np.zeros(1), np.zeros(1))[0])
    ahead = size_m / 8.0
    look_at = (ahead, 0.0, float(height(np.full(1, ahead), np.zeros(1))[0]))
    return assembly.finish("terrain", (0.0, 0.0, ground + 2.0), look_at)


def _cells_per_side(triangles_target: int, closed: bool) -> int:
    """n with 2 n^2 (+ 12 n - 2 for the skirts and bottom) nearest the target; at least 2."""
    candidates = np.arange(2, int(np.sqrt(triangles_target / 2.0)) + 3)
    counts = 2 * candidates**2 + (12 * candidates - 2 if closed else 0)
    return int(candidates[np.argmin(np.abs(counts - triangles_target))])


def _height_function(rng: np.random.Generator, size: float, cell: float):
    """Draw the hills and noise lattices from ``rng``; return ``height(x, y)`` (vectorised, m)."""
    centres = rng.uniform(-0.6, 0.6, size=(HILLS, 2)) * size
    sigmas = rng.uniform(0.06, 0.2, size=HILLS) * size
    amplitudes = rng.uniform(-0.4, 1.0, size=HILLS) * 0.05 * size
    octaves = []
    wavelength = size / 4.0
    amplitude = 0.012 * size
    while wavelength >= 2.0 * cell:
        lattice_points = int(np.ceil(size / wavelength)) + 2
        octaves.append((wavelength, amplitude, rng.uniform(-1.0, 1.0, size=(lattice_points, lattice_points))))
        wavelength /= 2.0
        amplitude /= 2.0

    def height(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        z = np.zeros(np.broadcast(x, y).shape)
        for (cx, cy), sigma, a in zip(centres, sigmas, amplitudes):
            z += a * np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2.0 * sigma**2))
        for wavelength, a, lattice in octaves:
            z += a * _value_noise(lattice, (x + size / 2.0) / wavelength, (y + size / 2.0) / wavelength)
        return z

    return height


def _value_noise(lattice: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Smoothstep-interpolated lattice values at lattice coordinates (u, v) >= 0."""
    last = lattice.shape[0] - 2
    iu = np.clip(np.floor(u).astype(np.int64), 0, last)
    iv = np.clip(np.floor(v).astype(np.int64), 0, last)
    fu, fv = u - iu, v - iv
    su, sv = fu * fu * (3.0 - 2.0 * fu), fv * fv * (3.0 - 2.0 * fv)
    bottom = lattice[iu, iv] * (1.0 - su) + lattice[iu + 1, iv] * su
    top = lattice[iu, iv + 1] * (1.0 - su) + lattice[iu + 1, iv + 1] * su
    return bottom * (1.0 - sv) + top * sv


def _closed_block(surface: np.ndarray, top: np.ndarray, n: int, base_z: float):
    """Add skirts from the border down to ``base_z`` and a bottom facing -z to a grid surface."""
    row = n + 1
    k = np.arange(n)
    ring = np.concatenate(
        [
            k * row,  # south edge (j = 0), i rising
            n * row + k,  # east edge (i = n), j rising
            (n - k) * row + n,  # north edge (j = n), i falling
            n - k,  # west edge (i = 0), j falling
        ]
    )  # counter-clockwise seen from above, each border vertex once
    count = surface.shape[0]
    bottom_vertices = surface[ring].copy()
    bottom_vertices[:, 2] = base_z
    below = np.full(count, -1, dtype=np.int64)
    below[ring] = count + np.arange(ring.size)

    # Skirts: walking the counter-clockwise border, (edge) x (+z) points outwards.
    following = np.roll(ring, -1)
    skirts = quads_to_triangles(np.column_stack([below[ring], below[following], following, ring]))

    south, north = below[np.arange(row) * row], below[np.arange(row) * row + n]
    west, east = below[np.arange(row)], below[n * row + np.arange(row)]
    middle = n // 2
    up, down = np.arange(middle), np.arange(middle, n)
    # Counter-clockwise seen from above, then reversed so that the bottom faces -z.
    strips = np.column_stack([south[1:-2], south[2:-1], north[2:-1], north[1:-2]])
    west_cap = np.concatenate(
        [
            np.column_stack([np.full(middle, south[1]), west[up + 1], west[up]]),
            [[south[1], north[1], west[middle]]],
            np.column_stack([np.full(n - middle, north[1]), west[down + 1], west[down]]),
        ]
    )
    east_cap = np.concatenate(
        [
            np.column_stack([np.full(middle, south[n - 1]), east[up], east[up + 1]]),
            [[south[n - 1], east[middle], north[n - 1]]],
            np.column_stack([np.full(n - middle, north[n - 1]), east[down], east[down + 1]]),
        ]
    )
    bottom = np.concatenate([quads_to_triangles(strips), west_cap, east_cap])[:, ::-1]
    vertices = np.concatenate([surface, bottom_vertices])
    return vertices, np.concatenate([top, skirts, bottom])
