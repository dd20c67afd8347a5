"""The native measurement kernel (src/core/measure.h), as the sensor layer reaches it.

Only the geometry package imports ``sensorsim._core``; :mod:`sensorsim.sensors.measure_native`
calls these functions, which only check that the arrays fit and pass them on (the GIL is
released inside). The model they compute is the one of :mod:`sensorsim.sensors.measure`, whose
NumPy code is the reference: the same inputs give the same bits.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from sensorsim.geometry.scene import native

#: The record fields the kernel writes, in its order (measure.h, RecordField), with their dtypes.
RECORD_FIELDS = {
    "x": np.float32,
    "y": np.float32,
    "z": np.float32,
    "intensity": np.float32,
    "ring": np.uint16,
    "time": np.float32,
    "range": np.float32,
    "primitive_id": np.int32,
    "geometry_id": np.int32,
    "return_number": np.uint8,
    "number_of_returns": np.uint8,
    "normal_x": np.float32,
    "normal_y": np.float32,
    "normal_z": np.float32,
    "value": np.float32,
}

#: How records are placed (measure.h, Placement).
PLACEMENTS = {"compact": 0, "organized": 1}

#: Where a ray's origin or direction row comes from (measure.h, RowSource).
ROW_SOURCES = {"record": 0, "index": 1, "one": 2}


def return_model(**values: Any) -> Any:
    """A native ``ReturnModel`` (measure.h) with these attributes set (flags and double constants)."""
    model = native.ReturnModel()
    for name, value in values.items():
        setattr(model, name, value)
    return model


def _halves(value: int) -> tuple[int, int]:
    return value >> 64, value & (2**64 - 1)


def measure_returns(
    model: Any,
    t: np.ndarray,
    index: np.ndarray,
    axial: np.ndarray | None,
    uniform: np.ndarray | None,
    log_term: np.ndarray | None,
    threads: int,
    *,
    image: bool = False,
):
    """Effects 1-3 of n rays: ``(valid (n,) bool, range (n,) float64, depth (n,) float64 or None,
    pixels (n,) float32 or None)``; pixels (with ``image``) are an image's values: the depth
    (camera) or range (LiDAR) where valid, NaN elsewhere.

    t : (n,) float32 as cast. index : (n,) int64 BeamSet rays. axial : (R,) float64 (cameras) or None.
    uniform : (n, columns) float64 draws or None. log_term : (n,) float64 ``log1p(-uniform[:, 0])`` or None.
    """
    n = t.shape[0]
    valid = np.empty(n, dtype=np.uint8)
    range_m = np.empty(n, dtype=np.float64)
    depth = np.empty(n, dtype=np.float64) if model.depth_camera else None
    pixels = np.empty(n, dtype=np.float32) if image else None
    native.measure_returns(model, t, index, axial, uniform, log_term, valid, range_m, depth, pixels, int(threads))
    return valid.view(np.bool_), range_m, depth, pixels


def draw_uniforms(stream: tuple[int, int], shape: tuple[int, ...], threads: int) -> np.ndarray:
    """float64 array of ``shape``: what ``Generator.random(shape)`` gives for a PCG64 generator in
    the state ``stream`` = ``(state, inc)`` of ``bit_generator.state["state"]``, drawn on ``threads``
    threads (the generator itself is not moved on)."""
    out = np.empty(shape, dtype=np.float64)
    native.draw_uniforms(*_halves(stream[0]), *_halves(stream[1]), out.reshape(-1), int(threads))
    return out


def write_records(
    outputs: Mapping[str, tuple[np.ndarray, int]],
    *,
    records: int,
    placement: str,
    xyz64: bool,
    threads: int,
    **inputs: Any,
) -> None:
    """Writes ``records`` records into ``outputs`` (field name -> (uint8 view starting at the field,
    stride in bytes)). ``inputs`` are the keyword arguments of ``_core.write_records`` (measure.h,
    RecordInputs); ``records`` is what the placement writes (the valid rays, or all of them)."""
    rows = int(records)
    fields: list[np.ndarray | None] = []
    strides: list[int] = []
    for name, dtype in RECORD_FIELDS.items():
        view, stride = outputs.get(name, (None, 0))
        size = np.dtype(np.float64 if xyz64 and name in ("x", "y", "z") else dtype).itemsize
        if view is not None and rows and view.shape[0] < (rows - 1) * stride + size:
            raise ValueError(f"the {name} output holds {view.shape[0]} bytes, fewer than {rows} records need")
        fields.append(view)
        strides.append(int(stride))
    written = native.write_records(
        fields=fields,
        strides=strides,
        xyz64=bool(xyz64),
        placement=PLACEMENTS[placement],
        threads=int(threads),
        **inputs,
    )
    if written != rows:
        raise ValueError(f"the kernel wrote {written} records where {rows} were expected (valid does not match)")
