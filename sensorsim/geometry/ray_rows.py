"""Bulk copies of (n, 3) float64 rows on the native thread pool (src/core/ray_rows.h).

Ray generation turns a sweep's body-frame directions into the world and copies them into firing
order; these do the same double arithmetic as the NumPy they replace (:func:`rotate_rows_numpy`,
``np.take``, a broadcast copy), so the results are the same bits,
on ``threads`` threads with the GIL released. Without the native core they fall back to that NumPy.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from sensorsim.geometry.scene import core_available as available
from sensorsim.geometry.scene import native, thread_count


def rotate_rows_numpy(vectors: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """``vectors @ matrix`` for (n, 3) rows and a (3, 3) matrix, as three column sums, in NumPy:
    the reference whose sums :func:`rotate_rows` makes in the same order.

    Not BLAS: a threaded BLAS takes 10-90 ms for this skinny product on a loaded machine
    (its threads compete with the ray caster's), where the column sums take about 2 ms.
    """
    out = np.empty((vectors.shape[0], 3), dtype=np.float64)
    for j in range(3):
        np.multiply(vectors[:, 0], matrix[0, j], out=out[:, j])
        out[:, j] += vectors[:, 1] * matrix[1, j]
        out[:, j] += vectors[:, 2] * matrix[2, j]
    return out


def rotate_rows(rows: np.ndarray, matrix: np.ndarray, threads: Any = None) -> np.ndarray:
    """(n, 3) float64 ``rows @ matrix`` for (n, 3) float64 rows and a (3, 3) matrix, summed as
    :func:`rotate_rows_numpy` sums it. threads : None (every core) or a count."""
    rows = np.ascontiguousarray(rows, dtype=np.float64)
    matrix = np.ascontiguousarray(matrix, dtype=np.float64)
    if not available():
        return rotate_rows_numpy(rows, matrix)
    out = np.empty((rows.shape[0], 3), dtype=np.float64)
    native.rotate_rows(rows, matrix, out, thread_count(threads))
    return out


def take_rows(rows: np.ndarray, index: np.ndarray, threads: Any = None) -> np.ndarray:
    """(n, 3) float64 C-contiguous ``rows[index]``; every entry of ``index`` (n,) must lie in ``rows``."""
    index = np.ascontiguousarray(index, dtype=np.int64)
    if index.size and (index.min() < 0 or index.max() >= rows.shape[0]):
        raise IndexError(f"row indices must lie in 0..{rows.shape[0] - 1}")
    if not available() or not rows.flags.c_contiguous:
        return np.take(rows, index, axis=0)
    out = np.empty((index.shape[0], 3), dtype=np.float64)
    native.take_rows(rows, index, out, thread_count(threads))
    return out


def repeat_row(row: np.ndarray, count: int, threads: Any = None) -> np.ndarray:
    """(count, 3) float64 C-contiguous, every row ``row`` (3,)."""
    row = np.ascontiguousarray(row, dtype=np.float64).reshape(3)
    out = np.empty((int(count), 3), dtype=np.float64)
    if not available():
        out[:] = row
        return out
    native.repeat_row(row, out, thread_count(threads))
    return out
