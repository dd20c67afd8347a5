"""Validation at the geometry boundary: done once, here, with messages naming the argument.

The native core trusts what it is given (contiguous arrays of the right dtype and shape, face
indices in range); everything a caller can get wrong is caught in this module.
Non-finite *values* are not errors: a NaN vertex leaves its triangles out of the scene, a NaN
ray is a miss. Those are data, and the core handles them on purpose.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError


def _as_real_array(name: str, value: Any) -> np.ndarray:
    try:
        array = np.asarray(value)
    except Exception as error:  # ragged lists and the like
        raise InvalidInputError(name, f"cannot be read as an array ({error})") from None
    if array.dtype == object or not (np.issubdtype(array.dtype, np.floating) or np.issubdtype(array.dtype, np.integer)):
        raise InvalidInputError(name, f"must hold real numbers, got dtype {array.dtype}")
    return array


def mesh_arrays(vertices: Any, faces: Any) -> tuple[np.ndarray, np.ndarray]:
    """Check a triangle mesh; returns ``(vertices (N,3) float64, faces (M,3) int32)``, C-contiguous.

    vertices : (N, 3) real; NaN or infinite rows are allowed (their triangles are left out).
    faces : (M, 3) integer, every index in ``[0, N)``. M may be 0.
    """
    v = _as_real_array("vertices", vertices)
    if v.ndim != 2 or v.shape[1] != 3:
        raise InvalidInputError("vertices", f"must have shape (N, 3), got {v.shape}")
    f = _as_real_array("faces", faces)
    if f.size == 0:
        f = f.reshape(0, 3).astype(np.int64)
    if f.ndim != 2 or f.shape[1] != 3:
        raise InvalidInputError("faces", f"must have shape (M, 3), got {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        if not np.all(np.isfinite(f)) or np.any(f != np.round(f)):
            raise InvalidInputError("faces", f"must hold integer vertex indices, got dtype {f.dtype}")
        f = f.astype(np.int64)
    if f.size:
        low, high = int(f.min()), int(f.max())
        if low < 0 or high >= v.shape[0]:
            bad = low if low < 0 else high
            raise InvalidInputError(
                "faces", f"index {bad} is out of range for {v.shape[0]} vertices (valid: 0..{v.shape[0] - 1})"
            )
    if v.shape[0] >= 2**31 or f.shape[0] >= 2**31:
        raise InvalidInputError("faces", "at most 2**31 - 1 vertices and triangles are supported")
    return np.ascontiguousarray(v, dtype=np.float64), np.ascontiguousarray(f, dtype=np.int32)


def ray_arrays(origins: Any, directions: Any) -> tuple[np.ndarray, np.ndarray, tuple[int, ...]]:
    """Check a batch of rays of any leading shape ``S``.

    origins, directions : S + (3,) real, the same shape; float32 stays float32, anything else
    becomes float64. NaN, infinite and zero-length rays are allowed: they miss.
    Returns ``(origins (R,3), directions (R,3), S)``, C-contiguous, one shared dtype.
    """
    o = _as_real_array("origins", origins)
    d = _as_real_array("directions", directions)
    if o.ndim < 1 or o.shape[-1] != 3:
        raise InvalidInputError("origins", f"must have shape (..., 3), got {o.shape}")
    if d.shape != o.shape:
        raise InvalidInputError("directions", f"shape {d.shape} does not match origins {o.shape}")
    dtype = np.float32 if (o.dtype == np.float32 and d.dtype == np.float32) else np.float64
    shape = o.shape[:-1]
    return (
        np.ascontiguousarray(o.reshape(-1, 3), dtype=dtype),
        np.ascontiguousarray(d.reshape(-1, 3), dtype=dtype),
        shape,
    )


def ray_interval(t_min: Any, t_max: Any) -> tuple[float, float]:
    """Check the accepted hit interval ``t_min <= t <= t_max`` (both ends inclusive)."""
    try:
        low, high = float(t_min), float(t_max)
    except (TypeError, ValueError):
        raise InvalidInputError("t_min" if not _is_number(t_min) else "t_max", "must be a real number") from None
    if math.isnan(low) or low < 0.0 or math.isinf(low):
        raise InvalidInputError("t_min", f"must be finite and >= 0, got {t_min!r}")
    if math.isnan(high) or high < low:
        raise InvalidInputError("t_max", f"must be >= t_min ({low}), got {t_max!r}")
    return low, high


def _is_number(value: Any) -> bool:
    try:
        float(value)
        return True
    except (TypeError, ValueError):
        return False


def outputs(requested: Any, known: tuple[str, ...]) -> tuple[str, ...]:
    """Check a list of output names against ``known``; ``t_hit`` is always included."""
    if requested is None:
        return known
    if isinstance(requested, str):
        requested = (requested,)
    names = tuple(requested)
    for name in names:
        if name not in known:
            raise InvalidInputError("outputs", f"unknown output {name!r}; known: {', '.join(known)}")
    return ("t_hit",) + tuple(n for n in known if n in names and n != "t_hit")
