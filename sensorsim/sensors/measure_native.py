"""The measurement model of :mod:`sensorsim.sensors.measure` on the native kernel: no Python per point.

The same inputs give the same bits as that module's NumPy code (the reference, which
tests/test_measure_native.py compares this to). What stays in NumPy here, and why:

- ``log1p`` of the Box-Muller transform, because NumPy's vectorised ``log1p`` rounds differently
  from libm's in a last bit (its ``cos`` is libm's, so the kernel takes the rest of the transform);
- the draws of a generator other than PCG64 (``Generator.random``). A PCG64 generator's, NumPy's
  default, are drawn natively on the threads (src/core/pcg64.h: its very stream, each chunk
  jumped ahead to its first draw), and the generator is then moved on past them, so it ends in
  the state the reference leaves it in;
- the incidence angle, whose ``arctan2`` NumPy vectorises the same way (only when it is asked for).

The callers in :mod:`~sensorsim.sensors.measure` have checked the arguments; these functions
only choose the kernel's inputs and outputs.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from sensorsim.geometry import measure_kernel
from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.fired_rays import fired_slice
from sensorsim.sensors.return_models import Measurement

#: The hits' dtypes the kernel reads (what ``Scene.cast_rays`` gives).
HIT_DTYPES = {"t_hit": np.float32, "primitive_normals": np.float32, "primitive_ids": np.int32, "geometry_ids": np.int32}


def fits(hits: Any) -> bool:
    """True when every output ``hits`` holds has the dtype the kernel reads (the float64
    ``ReferenceScene``'s do not; the NumPy path measures those)."""
    for name, dtype in HIT_DTYPES.items():
        array = getattr(hits, name, None)
        if array is not None and np.asarray(array).dtype != dtype:
            return False
    return True


def returns(
    measurement: Measurement,
    ideal: bool,
    t: np.ndarray,
    index: np.ndarray,
    axial: np.ndarray | None,
    rng: np.random.Generator | None,
    noisy: bool,
    dropout: bool,
    threads: int,
    image: bool = False,
):
    """``(valid, range_m, depth_m, pixels)`` of the rays (see ``measure_kernel.measure_returns``), drawing
    ``2 * noisy + dropout`` uniforms per ray from ``rng`` as the reference does.

    t : (n,) float32 as cast. A PCG64 generator's (``default_rng``'s) uniforms are drawn natively,
    on the threads, and the generator is then moved on past them; any other is asked for them."""
    count = t.shape[0]
    columns = 2 * noisy + dropout
    stream = None
    uniform: np.ndarray | None = None
    if columns:
        if rng is None:
            raise ValueError("noise and dropout draw from a generator: rng is None")
        stream = _pcg64_stream(rng)
        uniform = (
            rng.random((count, columns))
            if stream is None
            else measure_kernel.draw_uniforms(stream, (count, columns), threads)
        )
    # NumPy's log1p, on the same contiguous negated draws the reference takes it of
    log_term = np.log1p(-uniform[:, 0]) if noisy and uniform is not None else None
    model = measure_kernel.return_model(**measurement.kernel_parameters(noise=noisy, dropout=dropout, ideal=ideal))
    result = measure_kernel.measure_returns(
        model,
        np.ascontiguousarray(t, dtype=np.float32),
        _intp(index),
        None if axial is None else np.ascontiguousarray(axial),
        uniform,
        log_term,
        threads,
        image=image,
    )
    if stream is not None and rng is not None:
        _move_on(rng, count * columns)
    return result


def _pcg64_stream(rng: np.random.Generator) -> tuple[int, int] | None:
    """``(state, inc)`` of a PCG64 generator (NumPy's default), else None."""
    if type(rng.bit_generator) is not np.random.PCG64:
        return None
    state = rng.bit_generator.state["state"]
    return int(state["state"]), int(state["inc"])


def _move_on(rng: np.random.Generator, draws: int) -> None:
    """Leaves ``rng`` where ``rng.random`` of ``draws`` doubles would: advanced by that many outputs,
    with the half output it may hold for 32-bit draws still held (``advance`` alone drops it)."""
    bit_generator = rng.bit_generator
    assert isinstance(bit_generator, np.random.PCG64), "only a PCG64 stream is drawn natively"
    before = bit_generator.state
    bit_generator.advance(draws)
    after = bit_generator.state
    after["has_uint32"], after["uinteger"] = before["has_uint32"], before["uinteger"]
    bit_generator.state = after


def _intp(index: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(index, dtype=np.int64)


def _rays(beams: BeamSet, rays: tuple[np.ndarray, np.ndarray] | None) -> dict[str, Any]:
    """The kernel's origin and direction rows: the rays as cast when given, else the BeamSet's."""
    if rays is not None:
        origins, directions = (np.ascontiguousarray(a, dtype=np.float64) for a in rays)
        return dict(origins=origins, origin_source=0, directions=directions, direction_source=0)
    if beams.still:  # every origin is pose.position (a stride-0 view): pass the one row
        origins, origin_source = beams.pose.position.reshape(1, 3), 2
    else:
        origins, origin_source = np.ascontiguousarray(beams.origins), 1
    return dict(
        origins=origins,
        origin_source=origin_source,
        directions=np.ascontiguousarray(beams.directions),
        direction_source=1,
    )


def _inputs(
    beams: BeamSet,
    returns: Any,
    hits: dict[str, np.ndarray | None],
    reflectivity: tuple,
    *,
    reference_range_m: float,
    frame: str,
    rays: tuple | None,
    value: np.ndarray | None = None,
) -> dict[str, Any]:
    default, table = reflectivity
    pose = beams.pose
    sensor = frame == "sensor"
    index = _intp(returns.index)
    # A block of a spinning head's firing order reads its body-frame rows in order, not a row apart.
    fired = fired_slice(beams, index)
    if fired is not None:
        rows, start = fired[0], fired[1]
        stop = start + index.shape[0]
        body = dict(
            directions_sensor=rows.directions[start:stop],
            ring=rows.ring[start:stop],
            time_s=rows.time_s[start:stop],
            body_by_record=True,
        )
    else:
        body = dict(
            directions_sensor=np.ascontiguousarray(beams.directions_sensor),
            ring=beams.ring,
            time_s=np.ascontiguousarray(beams.time_s),
            body_by_record=False,
        )
    return dict(
        index=index,
        valid=returns.valid.view(np.uint8),
        range=returns.range_m,
        value=value,
        normal=hits.get("primitive_normals"),
        primitive=hits.get("primitive_ids"),
        geometry=hits.get("geometry_ids"),
        **body,
        still_sensor=sensor and beams.still,
        to_sensor=sensor and not beams.still,
        rotate_normals=sensor,
        position=np.ascontiguousarray(pose.position, dtype=np.float64),
        rotation=np.ascontiguousarray(pose.rotation_matrix, dtype=np.float64),
        default_reflectivity=float(default),
        reflectivity=table,
        reference_range_m=float(reference_range_m),
        **_rays(beams, rays),
    )


def cloud_records(
    cloud: np.ndarray,
    beams: BeamSet,
    returns: Any,
    hits: dict[str, np.ndarray | None],
    reflectivity: tuple,
    *,
    reference_range_m: float,
    frame: str,
    organized: bool,
    rays: tuple | None,
    threads: int,
) -> None:
    """Fills every field of ``cloud`` (its records allocated: one per valid ray, or per ray when
    ``organized``) except ``incidence_deg``. hits : the cast outputs the fields need, flat and
    C-contiguous in the kernel's dtypes."""
    raw = cloud.view(np.uint8)
    outputs = {}
    fields: Mapping[str, tuple] = cloud.dtype.fields or {}
    for name in fields:
        if name in measure_kernel.RECORD_FIELDS:
            outputs[name] = (raw[fields[name][1] :], cloud.dtype.itemsize)
    measure_kernel.write_records(
        outputs,
        records=cloud.shape[0],
        placement="organized" if organized else "compact",
        xyz64=cloud.dtype["x"] == np.float64,
        threads=threads,
        **_inputs(beams, returns, hits, reflectivity, reference_range_m=reference_range_m, frame=frame, rays=rays),
    )


def image_pixels(
    values: np.ndarray,
    channels: dict[str, np.ndarray],
    beams: BeamSet,
    returns: Any,
    hits: dict[str, np.ndarray | None],
    reflectivity: tuple,
    *,
    reference_range_m: float,
    source: np.ndarray,
    threads: int,
) -> None:
    """Fills ``values`` and ``channels`` (each (n,) float32 or int32, one entry per ray of
    ``returns.index`` in its order) except ``incidence_deg``: ``values`` is ``source`` (depth or
    range) where a ray gives a return, NaN elsewhere; channels as ``measure_image`` has them."""
    outputs = {"value": (values.view(np.uint8), 4)}
    for name, channel in channels.items():
        if name in measure_kernel.RECORD_FIELDS:
            outputs[name] = (channel.view(np.uint8), channel.dtype.itemsize)
    measure_kernel.write_records(
        outputs,
        records=returns.index.shape[0],
        placement="organized",
        xyz64=False,
        threads=threads,
        **_inputs(
            beams,
            returns,
            hits,
            reflectivity,
            reference_range_m=reference_range_m,
            frame="sensor",
            rays=None,
            value=source,
        ),
    )
