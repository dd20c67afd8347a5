"""The Redwood depth noise model, as Open3D's ``t.io.DepthNoiseSimulator`` applies it.

Choi, Zhou & Koltun, "Robust reconstruction of indoor scenes" (CVPR 2015) and redwood-data.org's
``simdepth.py``, with the depth distortion of Teichman et al. (RSS 2013); physics note 4.3. Per
output pixel (c, r), in this order:

1. pixel shuffle: ``x = round(c + N(0, 0.25**2))``, ``y = round(r + N(0, 0.25**2))``, clamped to
   the image;
2. down-sampling: the source depth at ``(x - x % 2, y - y % 2)``;
3. distortion (only with a model file): ``d / f``, f bilinear in depth between bins centred at 1,
   3, 5, 7 and 9 m, per cell of 8 x 6 pixels of an 80 x 80 grid (a 640 x 480 Kinect image;
   larger images use the last cell); ``f = 0`` gives no depth;
4. disparity quantisation and noise: ``35.130 * 8 / round(8 (35.130 / d + N(0, (1/36)**2)))``: in
   steps of about ``z**2 / 281`` (14.2 mm at 2 m), with the disparity noise's sigma ``z**2 / 1265``.

Rounding is half away from zero, as C++'s ``round``. The distortion file is the Redwood dataset's
format (5 header lines, then per cell of the 80 x 80 grid 23 numbers: a cell whose five counts,
numbers 4-8, are all below 8000 gives no depth; numbers 19-23 are its five factors). Redwood's
measured model (``dist-model.txt``) is not part of Open3D's wheel (Open3D fetches it with its
``RedwoodIndoor*`` datasets) and is not shipped here: give its path as ``distortion_model_path``.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np

from sensorsim.errors import InvalidInputError

#: the model's constants (Open3D ImageIO.cpp, simdepth.py)
PIXEL_SIGMA = 0.25
DISPARITY_SIGMA = 0.027778
BASELINE_FOCAL = 35.130
GRID = 80
CELL = (6, 8)  # rows, columns of pixels per cell
_HEADER_LINES = 5
_PER_CELL = 23


def _round(x: np.ndarray) -> np.ndarray:
    """C++'s round: half away from zero."""
    return np.sign(x) * np.floor(np.abs(x) + 0.5)


@lru_cache(maxsize=8)
def distortion_model(path: str, field: str = "principle.distortion_model_path") -> np.ndarray:
    """(5, 80, 80) factors per depth bin, cell row, cell column from a Redwood model file."""
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise InvalidInputError(field, f"cannot read the distortion model {path!r}: {error}") from None
    values: list[float] = []
    for number, line in enumerate(lines[_HEADER_LINES:], start=_HEADER_LINES + 1):
        text = line.split("%", 1)[0]
        try:
            values.extend(float(item) for item in text.split())
        except ValueError:
            raise InvalidInputError(field, f"{path!r} line {number}: not numbers: {text.strip()[:40]!r}") from None
    need = GRID * GRID * _PER_CELL
    if len(values) < need:
        raise InvalidInputError(field, f"{path!r} holds {len(values)} numbers, a Redwood model {need}")
    data = np.asarray(values[:need], dtype=np.float64).reshape(GRID, GRID, _PER_CELL)  # (y, x, entry)
    if not np.all(np.isfinite(data)):
        raise InvalidInputError(field, f"{path!r} holds numbers that are not finite")
    counted = np.any(data[:, :, 3:8] >= 8000.0, axis=2, keepdims=True)
    factors = np.where(counted, data[:, :, 18:23], 0.0)
    return np.ascontiguousarray(np.moveaxis(factors, 2, 0))


def redwood_depth(depth_m: np.ndarray, distortion_path: str | None, rng: np.random.Generator) -> np.ndarray:
    """The Redwood model's depth image of ``depth_m`` (NaN: no depth, as 0 in the model), NaN
    where it gives 0; three normals per pixel (see the module docstring)."""
    height, width = depth_m.shape
    source = np.nan_to_num(np.asarray(depth_m, dtype=np.float64), nan=0.0, posinf=0.0)
    normals = rng.standard_normal((3, height, width))
    columns = np.arange(width)[None, :]
    rows = np.arange(height)[:, None]
    x = np.clip(_round(columns + PIXEL_SIGMA * normals[0]), 0, width - 1).astype(np.intp)
    y = np.clip(_round(rows + PIXEL_SIGMA * normals[1]), 0, height - 1).astype(np.intp)
    d = source[y - y % 2, x - x % 2]
    if distortion_path is not None:
        model = distortion_model(distortion_path)
        upper = np.floor((d + 1.0) / 2.0).astype(np.intp)
        lower = upper - 1
        share = (d - (lower * 2 + 1)) / 2.0
        cell_y = np.minimum(y // CELL[0], GRID - 1)
        cell_x = np.minimum(x // CELL[1], GRID - 1)
        factor = (1.0 - share) * model[np.clip(lower, 0, 4), cell_y, cell_x] + share * model[
            np.minimum(upper, 4), cell_y, cell_x
        ]
        with np.errstate(divide="ignore", invalid="ignore"):
            d = np.where(factor == 0.0, 0.0, d / factor)
    with np.errstate(divide="ignore", invalid="ignore"):
        step = _round((BASELINE_FOCAL / d + DISPARITY_SIGMA * normals[2]) * 8.0)
        out = BASELINE_FOCAL * 8.0 / step
    return np.where((d > 0.0) & np.isfinite(out) & (out > 0.0), out, np.nan)
