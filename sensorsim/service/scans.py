"""Scan and depth requests: plan (validate everything, before any byte is sent), then produce.

A scan is planned in full before the response starts, so that every problem with the request
(unknown scene or sensor, a bad pose, too many rays, an unknown format or field) is an HTTP 4xx
and not a cut stream. Producing then goes block by block — a block is about ``BLOCK_RAYS`` rays
of one sweep in firing order (whole columns of a spinning head, whole rows otherwise) — so
memory stays bounded by a block (plus one sweep's beams; a file without misses, which holds one
sweep, keeps that sweep's cast blocks until its header is out), whatever the number of sweeps;
between blocks the producer checks the time limit and whether the client is still there.

Output formats:

- ``frames`` (see :mod:`sensorsim.service.framing`): truly incremental; any number of sweeps.
- ``pcd``, ``ply``, ``npy``, ``npz``: whole files, one sweep. Their headers declare the point
  count, so with ``organized: false`` (misses dropped, the default) every block is cast and
  gated first (which rays return: noise, range gate and dropout drawn), then the header leaves
  and each block's records are made and sent in turn; with ``organized: true`` (one point per
  ray, misses NaN) the header leaves before any ray is cast and each block follows as it is
  cast.
- ``las``: one sweep, misses dropped; the LAS header needs the bounds, so it comes at the end
  of the cast.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator, Sequence

import numpy as np

from sensorsim.errors import InvalidInputError, LimitExceededError, RequestTimeoutError
from sensorsim.service import framing, sensors

#: rays per block (rounded to whole columns)
BLOCK_RAYS = 65536

#: output formats of a scan, with the file extension and media type of the response
SCAN_FORMATS: dict[str, tuple[str, str]] = {
    "frames": ("frames", framing.MEDIA_TYPE),
    "pcd": ("pcd", "application/x-pcd"),
    "ply": ("ply", "application/x-ply"),
    "npy": ("npy", "application/x-npy"),
    "npz": ("npz", "application/x-npz"),
    "las": ("las", "application/vnd.las"),
}
EXR_MEDIA_TYPE = "image/x-exr"


@dataclass(frozen=True)
class PoseSpec:
    """A pose as the API received it (already checked finite; quaternion normalised)."""

    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]
    time_s: float | None = None


@dataclass(frozen=True)
class Limits:
    max_rays_per_request: int
    request_timeout_s: float
    threads: int | None = None


@dataclass
class Sweep:
    index: int
    start_s: float
    motion: Any  # a sensor-layer Pose or Trajectory


@dataclass
class ScanPlan:
    scene: Any
    config: Any
    sensor_name: str
    sweeps: list[Sweep]
    dtype: np.dtype
    fields: list[str] | None
    format: str
    frame: str
    organized: bool
    ideal: bool
    seed: int | None
    rays_per_sweep: int
    limits: Limits
    started: float = field(default_factory=time.monotonic)

    @property
    def total_rays(self) -> int:
        return self.rays_per_sweep * len(self.sweeps)

    @property
    def media_type(self) -> str:
        return SCAN_FORMATS[self.format][1]

    @property
    def file_name(self) -> str:
        return f"scan.{SCAN_FORMATS[self.format][0]}"


# --------------------------------------------------------------------------------- planning


def _motion(
    poses: Sequence[PoseSpec], config: Any, field_name: str, check_count: Callable[[int], None]
) -> list[Sweep]:
    """Sweeps of a request: one for a single pose; back-to-back sweeps over a trajectory.

    ``check_count(sweeps)`` is called with the number of sweeps before any is made, so that a
    trajectory spanning years is refused by the caller's limits instead of being listed."""
    from sensorsim.sensors import Pose, Trajectory

    if len(poses) == 1 and poses[0].time_s is None:
        p = poses[0]
        check_count(1)
        return [Sweep(0, 0.0, Pose(p.position, p.orientation, field="pose"))]
    times = np.array([p.time_s for p in poses], dtype=np.float64)
    duration = _scan_duration(config)
    start, end = float(times[0]), float(times[-1])
    span = end - start
    if not math.isfinite(span):  # each time is finite, their difference overflows
        raise InvalidInputError(field_name, f"the trajectory's time span, {start!r} s to {end!r} s, overflows")
    if duration <= 0.0:  # an instantaneous sensor (a depth camera): one frame per pose
        count = len(times)
    else:
        count = int(math.floor(span / duration + 1e-9))
        if count < 1:
            raise InvalidInputError(
                field_name, f"the trajectory spans {span:.6g} s, shorter than one scan of this sensor ({duration:.6g} s)"
            )
    check_count(count)
    trajectory = Trajectory.from_arrays(
        times, np.array([p.position for p in poses], dtype=np.float64), np.array([p.orientation for p in poses])
    )
    if duration <= 0.0:
        return [Sweep(k, float(t), trajectory) for k, t in enumerate(times)]
    return [Sweep(k, start + k * duration, trajectory) for k in range(count)]


def _pose_field(poses: Sequence[PoseSpec]) -> str:
    return "trajectory" if len(poses) > 1 or poses[0].time_s is not None else "pose"


def _scan_duration(config: Any) -> float:
    for name in ("scan_duration_s", "frame_duration_s", "duration_s"):
        value = getattr(config, name, None)
        if isinstance(value, (int, float)) and math.isfinite(value):
            return float(value)
    return 0.0


def cloud_dtype_for(fields: Sequence[str] | None, frame: str) -> np.dtype:
    """The record dtype of a scan (what the sensor layer's ``measure`` makes): the required fields
    (x, y, z, intensity, ring, time) and the optional ones asked for; x, y, z float64 in the world
    frame (float32 loses centimetres there). InvalidInputError ``fields[i]`` for an unknown name."""
    from sensorsim.io.cloud import cloud_dtype
    from sensorsim.sensors.measure import optional_fields

    return cloud_dtype(optional_fields(fields), xyz=np.float64 if frame == "world" else np.float32)


def plan_scan(
    store: Any,
    scene_id: str,
    *,
    sensor: Any,
    poses: Sequence[PoseSpec],
    format: str,
    fields: Sequence[str] | None,
    frame: str,
    organized: bool,
    ideal: bool,
    seed: int | None,
    limits: Limits,
) -> ScanPlan:
    """Check a scan request completely and get its scene (built now if it is not cached).

    Blocking: call it off the event loop."""
    record = store.get(scene_id)
    if format not in SCAN_FORMATS:
        raise InvalidInputError("format", f"unknown format {format!r}; known: {', '.join(SCAN_FORMATS)}")
    config = sensors.resolve(sensor)
    dtype = cloud_dtype_for(fields, frame)
    rays = int(config.ray_count)

    def check_count(count: int) -> None:
        if format != "frames" and count > 1:
            raise InvalidInputError(
                "format", f"{format!r} holds one sweep and this trajectory makes {count}; use format 'frames'"
            )
        total = rays * count
        if total > limits.max_rays_per_request:
            raise LimitExceededError(
                "sensor" if count == 1 else "trajectory",
                f"the request casts {total} rays ({count} sweep(s) of {rays}), more than the limit of "
                f"{limits.max_rays_per_request}",
                limit=limits.max_rays_per_request,
                value=total,
            )

    if format == "las" and organized:
        raise InvalidInputError("organized", "LAS cannot hold the NaN points of an organized cloud")
    sweeps = _motion(poses, config, _pose_field(poses), check_count)
    scene = store.scene(record.id)
    return ScanPlan(
        scene=scene,
        config=config,
        sensor_name=sensor if isinstance(sensor, str) else str(getattr(config, "name", "inline")),
        sweeps=sweeps,
        dtype=dtype,
        fields=list(fields) if fields else None,
        format=format,
        frame=frame,
        organized=organized,
        ideal=ideal,
        seed=seed,
        rays_per_sweep=rays,
        limits=limits,
    )


# --------------------------------------------------------------------------------- producing


class _Clock:
    def __init__(self, plan: ScanPlan, stop: threading.Event):
        self.deadline = plan.started + plan.limits.request_timeout_s
        self.timeout = plan.limits.request_timeout_s
        self.stop = stop

    def check(self) -> bool:
        """False when the client has gone (stop quietly); raises past the deadline."""
        if self.stop.is_set():
            return False
        if time.monotonic() > self.deadline:
            raise RequestTimeoutError("request", f"the scan ran past the time limit of {self.timeout:g} s and was stopped")
        return True


def _block_rays(beams: Any) -> int:
    """About ``BLOCK_RAYS``, in whole runs: columns of a spinning head, rows of pixels or of a
    pattern otherwise; a row longer than that (a rosette's one row) is cut into ``BLOCK_RAYS``."""
    from sensorsim.sensors.scan import firing_run

    run = firing_run(beams)
    return BLOCK_RAYS if run > BLOCK_RAYS else max(1, BLOCK_RAYS // run) * run


def _generator(ideal: bool, seed: int | None, sweep: int) -> np.random.Generator | None:
    """One generator per sweep, drawn from in the same block order every time, so a seed gives the
    same scan twice (the sensor layer draws a fixed number per ray); no seed: fresh entropy."""
    if ideal:
        return None
    return np.random.default_rng([seed, sweep] if seed is not None else None)


@dataclass
class _Cast:
    """One block of a sweep, cast and gated: its rays (firing order), hits and returns."""

    beams: Any
    block: Any  # sensorsim.sensors.scan.FiringBlock
    hits: Any
    returns: Any  # sensorsim.sensors.measure.Returns


def _sweep_casts(plan: ScanPlan, sweep: Sweep, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[_Cast]:
    """Each block of one sweep cast and gated (every random number drawn, in block order);
    stops early when the client has gone."""
    from sensorsim.sensors import make_beams
    from sensorsim.sensors.measure import cast_outputs, measure_returns
    from sensorsim.sensors.scan import cast_runs, firing_blocks

    threads = plan.limits.threads
    beams = make_beams(plan.config, sweep.motion, sweep.start_s, threads)
    rng = _generator(plan.ideal, plan.seed, sweep.index)
    outputs = cast_outputs(plan.fields)
    for block in firing_blocks(beams, _block_rays(beams), threads):
        if not clock.check():
            return
        hits = cast_runs(
            plan.scene, block.origins, block.directions, block.run, float(beams.range_max_m), outputs, threads
        )
        on_rays(int(block.index.shape[0]))
        returns = measure_returns(beams, hits, ideal=plan.ideal, rng=rng, index=block.index, threads=threads)
        yield _Cast(beams, block, hits, returns)


def _records(plan: ScanPlan, sweep: Sweep, cast: _Cast) -> np.ndarray:
    """The cloud records of one cast block."""
    from sensorsim.sensors.measure import measure

    block = cast.block
    records, _ = measure(
        cast.beams, cast.hits, frame=plan.frame, fields=plan.fields, ideal=plan.ideal, index=block.index,
        organized=plan.organized, scan_start_s=sweep.start_s, returns=cast.returns,
        rays=(block.origins, block.directions), threads=plan.limits.threads,
    )
    return records


def _sweep_blocks(plan: ScanPlan, sweep: Sweep, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[np.ndarray]:
    """The records of each block of one sweep, each block measured as soon as it is cast."""
    for cast in _sweep_casts(plan, sweep, clock, on_rays):
        yield _records(plan, sweep, cast)


def _cloud_meta(plan: ScanPlan, sweep: Sweep) -> Any:
    """The cloud metadata of a sweep: the sensor pose at its start (known before any ray is made)."""
    from sensorsim.io.cloud import CloudMeta
    from sensorsim.sensors import Pose

    pose = sweep.motion if isinstance(sweep.motion, Pose) else sweep.motion.at(sweep.start_s)
    return CloudMeta(
        frame=plan.frame,
        sensor=plan.sensor_name,
        scan_start_s=sweep.start_s,
        position=tuple(float(v) for v in pose.position),
        orientation=tuple(float(v) for v in pose.orientation),
    )


def scan_chunks(
    plan: ScanPlan, stop: threading.Event | None = None, on_rays: Callable[[int], None] = lambda n: None
) -> Iterator[bytes]:
    """The response body of a planned scan, chunk by chunk (blocking; pull it from a thread).

    ``stop`` set (the client went away) ends the generator at the next block. Past the time
    limit: an ``E`` frame for ``frames``, RequestTimeoutError for the file formats (raised
    before the first chunk, the route answers it as a JSON 504; after it, the response is cut
    short).
    """
    stop = stop or threading.Event()
    clock = _Clock(plan, stop)
    if plan.format == "frames":
        yield from _frames(plan, clock, on_rays)
    else:
        yield from _file(plan, clock, on_rays)


def _frames(plan: ScanPlan, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[bytes]:
    started = time.monotonic()
    header = {
        "version": framing.VERSION,
        "dtype": [list(item) for item in plan.dtype.descr],
        "itemsize": plan.dtype.itemsize,
        "fields": list(plan.dtype.names),
        "sensor": plan.sensor_name,
        "frame": plan.frame,
        "sweeps": len(plan.sweeps),
        "rays_per_sweep": plan.rays_per_sweep,
        "shape": list(plan.config.shape),
        "organized": plan.organized,
        "ideal": plan.ideal,
    }
    yield framing.json_frame(framing.HEADER, header)
    points = rays = 0
    try:
        for sweep in plan.sweeps:
            announced = False
            for records in _sweep_blocks(plan, sweep, clock, on_rays):
                if not announced:
                    meta = _cloud_meta(plan, sweep)
                    yield framing.json_frame(
                        framing.SWEEP,
                        {"sweep": sweep.index, "scan_start_s": sweep.start_s,
                         "position": list(meta.position), "orientation": list(meta.orientation)},
                    )
                    announced = True
                points += int(records.shape[0])
                yield framing.frame(framing.DATA, memoryview(records).cast("B") if records.size else b"")
            rays += plan.rays_per_sweep
            if clock.stop.is_set():
                return
    except (RequestTimeoutError, InvalidInputError) as error:
        yield framing.json_frame(framing.ERROR, {"error": "timeout" if isinstance(error, RequestTimeoutError) else "invalid_input",
                                                 "detail": error.message, "field": error.field})
        return
    yield framing.json_frame(
        framing.END, {"points": points, "rays": rays, "sweeps": len(plan.sweeps), "seconds": round(time.monotonic() - started, 6)}
    )


def _file(plan: ScanPlan, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[bytes]:
    sweep = plan.sweeps[0]
    if not clock.check():  # past the time limit already (planning took it): a JSON 504, not a cut file
        return
    if plan.format == "las":
        from sensorsim.io.las import las_chunks

        collected = list(_sweep_blocks(plan, sweep, clock, on_rays))
        if clock.stop.is_set() or not collected:
            return
        yield from las_chunks(iter(collected), plan.dtype, _cloud_meta(plan, sweep))
        return
    meta = _cloud_meta(plan, sweep)
    if plan.organized:
        # One record per ray: the header is known from the plan and leaves before any ray is cast.
        count = plan.rays_per_sweep
        blocks = _sweep_blocks(plan, sweep, clock, on_rays)
    else:
        # The header declares the point count: every block is cast and gated first (the count
        # is known then), and the records are made block by block as the body streams.
        casts = list(_sweep_casts(plan, sweep, clock, on_rays))
        if clock.stop.is_set() or not casts:
            return
        count = sum(cast.returns.count for cast in casts)
        blocks = _records_of(plan, sweep, casts)
    yield from _encode(plan.format, blocks, plan.dtype, count, meta)


def _records_of(plan: ScanPlan, sweep: Sweep, casts: list[_Cast]) -> Iterator[np.ndarray]:
    """The records of cast blocks, in order; each block's hits are let go once its records are made."""
    casts.reverse()
    while casts:
        yield _records(plan, sweep, casts.pop())


def _encode(fmt: str, blocks: Iterator[np.ndarray], dtype: np.dtype, count: int, meta: Any) -> Iterator[bytes]:
    if fmt == "pcd":
        from sensorsim.io.pcd import pcd_chunks

        return pcd_chunks(blocks, dtype, count, meta)
    if fmt == "ply":
        from sensorsim.io.ply import ply_chunks

        return ply_chunks(blocks, dtype, count, meta)
    if fmt == "npy":
        from sensorsim.io.npz import npy_chunks

        return npy_chunks(blocks, dtype, count)
    if fmt == "npz":
        from sensorsim.io.npz import npz_chunks

        return npz_chunks(blocks, dtype, count, meta)
    raise InvalidInputError("format", f"unknown format {fmt!r}")


# --------------------------------------------------------------------------------- depth


def depth_exr(
    store: Any, scene_id: str, *, sensor: Any, poses: Sequence[PoseSpec], limits: Limits,
    fields: Sequence[str] | None = None, ideal: bool = False, seed: int | None = None,
    on_rays: Callable[[int], None] = lambda n: None,
) -> bytes:
    """An OpenEXR file: a depth camera's z-depth image (intrinsics in the header), or a LiDAR's
    range image (rows = channels, row 0 the highest elevation). NaN where there is no return.

    Blocking: call it off the event loop."""
    from sensorsim.io.exr import exr_bytes
    from sensorsim.sensors import make_beams
    from sensorsim.sensors.scan import cast_runs
    from sensorsim.sensors.measure import IMAGE_CHANNELS, cast_outputs, measure_image, optional_fields

    record = store.get(scene_id)
    config = sensors.resolve(sensor)

    def one_frame(count: int) -> None:
        if count > 1:
            raise InvalidInputError("trajectory", f"a depth image is one frame; this trajectory makes {count}")

    sweeps = _motion(poses, config, _pose_field(poses), one_frame)
    optional_fields(fields, allowed=IMAGE_CHANNELS)  # an unknown channel is a 422 before any work
    rays = int(config.ray_count)
    if rays > limits.max_rays_per_request:
        raise LimitExceededError(
            "sensor", f"the image casts {rays} rays, more than the limit of {limits.max_rays_per_request}",
            limit=limits.max_rays_per_request, value=rays,
        )
    scene = store.scene(record.id)
    started = time.monotonic()
    sweep = sweeps[0]
    beams = make_beams(config, sweep.motion, sweep.start_s, limits.threads)
    outputs = cast_outputs(fields, intensity=bool(fields) and "intensity" in fields)
    hits = cast_runs(  # the BeamSet's own layout: rows of columns
        scene, beams.origins, beams.directions, beams.shape[1], float(beams.range_max_m), outputs, limits.threads
    )
    on_rays(rays)
    if time.monotonic() - started > limits.request_timeout_s:
        raise RequestTimeoutError("request", f"the image took longer than the time limit of {limits.request_timeout_s:g} s")
    image = measure_image(
        beams, hits, fields=fields, ideal=ideal, rng=_generator(ideal, seed, 0), scan_start_s=sweep.start_s,
        threads=limits.threads,
    )
    return exr_bytes(image, limits.threads)
