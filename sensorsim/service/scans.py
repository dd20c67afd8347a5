"""Scan and depth requests: plan (validate everything, before any byte is sent), then produce.

A scan is planned in full before the response starts, so that every problem with the request
(unknown scene or sensor, a bad pose, too many rays, an unknown format or field) is an HTTP 4xx
and not a cut stream. Producing then goes block by block — a block is about ``BLOCK_RAYS`` rays
of one sweep in firing order (whole columns of a spinning head, whole rows otherwise) — so
memory stays bounded by a block (plus one sweep's beams; a file without misses, which holds one
sweep, keeps that sweep's cast blocks until its header is out), whatever the number of sweeps;
between blocks the producer checks the time limit and whether the client is still there.

The scan itself is the sensor layer's pipeline (:class:`sensorsim.sensors.scan.ScanPipeline`,
the one the CLI and jobs use); this module plans a request, keeps to its limits, and encodes,
frames and streams what the pipeline hands out.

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
- ``pointcloud2``: one serialized ``sensor_msgs/msg/PointCloud2`` (CDR), streamed as ``pcd``,
  stamped at the sweep's start, ``frame_id`` the sensor config's (or ``world``).

``layout`` (default ``sensorsim``) may name a ROS driver's point record
(:mod:`sensorsim.io.layouts`); the records of the frames stream and the PointCloud2 are then that
driver's, padding included, and the files hold its fields packed.
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError, LimitExceededError, RequestTimeoutError
from sensorsim.io.cloud import CloudMeta, cloud_dtype
from sensorsim.io.formats import CLOUD_FORMATS, IMAGE_FORMATS, FileFormat
from sensorsim.io.layouts import PointLayout, fields_for, point_layout
from sensorsim.io.ros2 import frame_name
from sensorsim.sensors.actor_points import split_fields, with_actor_fields
from sensorsim.sensors.config import SensorConfig
from sensorsim.sensors.explain import REASON_NAMES, explained_dtype, explained_fields, reason_counts
from sensorsim.sensors.firing import RayCaster
from sensorsim.sensors.materials import check_albedos, check_materials
from sensorsim.sensors.measure import IMAGE_CHANNELS, optional_fields
from sensorsim.sensors.pose import Pose, TimedPose, Trajectory, trajectory_of
from sensorsim.sensors.scan import (
    CastBlock,
    ScanPipeline,
    principle_camera,
    records_per_beam,
    subrays_per_beam,
    weather_physics,
)
from sensorsim.sensors.sensor_models import SensorModel, sensor_model
from sensorsim.sensors.weather import REASON_WEATHER_RETURN, Weather, as_weather
from sensorsim.service import framing, sensors
from sensorsim.service.actors import ActorRequest, actor_scene
from sensorsim.service.store import SceneStore

#: rays per block (rounded to whole columns)
BLOCK_RAYS = 65536

#: output formats of a scan: the frames stream, or a cloud file of the format registry
SCAN_FORMATS: tuple[str, ...] = ("frames", *CLOUD_FORMATS)
EXR_MEDIA_TYPE = IMAGE_FORMATS["exr"].media_type


@dataclass(frozen=True)
class Limits:
    max_rays_per_request: int
    request_timeout_s: float
    threads: int | None = None


@dataclass
class Sweep:
    index: int
    start_s: float
    motion: Pose | Trajectory


@dataclass
class ScanPlan:
    scene: RayCaster
    config: SensorConfig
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
    layout: PointLayout | None = None
    started: float = field(default_factory=time.monotonic)
    reflectivity: Any = None
    materials: dict[str, Any] | None = None
    explain: bool = False
    weather: Weather | None = None

    @property
    def model(self) -> SensorModel:
        return sensor_model(self.config)

    @property
    def file_format(self) -> FileFormat | None:
        """The cloud file format, None for the frames stream."""
        return CLOUD_FORMATS.get(self.format)

    @property
    def frame_id(self) -> str:
        """The ROS frame of the points: the world's, or the sensor config's (default: its name)."""
        if self.frame == "world":
            return "world"
        return self.config.frame_id if self.config.frame_id is not None else frame_name(self.sensor_name)

    def laid_out(self, records: np.ndarray) -> np.ndarray:
        """A block's records in the plan's layout."""
        return records if self.layout is None else self.layout.records(records, rows=self.model.shape[0])

    @property
    def total_rays(self) -> int:
        return self.rays_per_sweep * len(self.sweeps)

    @property
    def media_type(self) -> str:
        file_format = self.file_format
        return framing.MEDIA_TYPE if file_format is None else file_format.media_type

    @property
    def file_name(self) -> str:
        return f"scan.{self.format}"


# --------------------------------------------------------------------------------- planning


def _motion(
    poses: Sequence[TimedPose], model: SensorModel, field_name: str, check_count: Callable[[int], None]
) -> list[Sweep]:
    """Sweeps of a request: one for a single pose; back-to-back sweeps over a trajectory.

    ``check_count(sweeps)`` is called with the number of sweeps before any is made, so that a
    trajectory spanning years is refused by the caller's limits instead of being listed."""
    if len(poses) == 1 and poses[0].time_s is None:
        check_count(1)
        return [Sweep(0, 0.0, poses[0].pose(field="pose"))]
    times = np.array([p.time_s for p in poses], dtype=np.float64)
    duration = model.scan_duration_s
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
                field_name,
                f"the trajectory spans {span:.6g} s, shorter than one scan of this sensor ({duration:.6g} s)",
            )
    check_count(count)
    trajectory = trajectory_of(poses, field=field_name)
    if duration <= 0.0:
        return [Sweep(k, float(t), trajectory) for k, t in enumerate(times)]
    return [Sweep(k, start + k * duration, trajectory) for k in range(count)]


def _pose_field(poses: Sequence[TimedPose]) -> str:
    return "trajectory" if len(poses) > 1 or poses[0].time_s is not None else "pose"


def cloud_dtype_for(fields: Sequence[str] | None, frame: str) -> np.dtype:
    """The record dtype of a scan (what the sensor layer's ``measure`` makes): the required fields
    (x, y, z, intensity, ring, time) and the optional ones asked for; x, y, z float64 in the world
    frame (float32 loses centimetres there); the actor fields last (sensors.actor_points).
    InvalidInputError ``fields[i]`` for an unknown name."""
    measured, actor_fields = split_fields(fields)
    base = cloud_dtype(optional_fields(measured), xyz=np.float64 if frame == "world" else np.float32)
    return with_actor_fields(base, actor_fields)


def plan_scan(
    store: SceneStore,
    scene_id: str,
    *,
    sensor: str | dict[str, object],
    poses: Sequence[TimedPose],
    format: str,
    fields: Sequence[str] | None,
    frame: str,
    organized: bool,
    ideal: bool,
    seed: int | None,
    limits: Limits,
    reflectivity: Any = None,
    materials: dict[str, Any] | None = None,
    explain: bool = False,
    weather: object = None,
    layout: str | None = None,
    actors: Sequence[ActorRequest] = (),
) -> ScanPlan:
    """Check a scan request completely and get its scene (built now if it is not cached; with
    ``actors``, the stored scene plus those actors, see :func:`actor_scene`).

    The ray limit counts what is cast: every beam's footprint sub-rays with physics on.
    Blocking: call it off the event loop."""
    record = store.get(scene_id)
    if format not in SCAN_FORMATS:
        raise InvalidInputError("format", f"unknown format {format!r}; known: {', '.join(SCAN_FORMATS)}")
    model = sensor_model(sensors.resolve(sensor))
    check_albedos(reflectivity)
    check_materials(materials)
    if principle_camera(model, ideal) is not None:
        raise InvalidInputError(
            "sensor", f"depth camera {model.name!r} models its principle in its image: ask POST /depth, or set ideal"
        )
    checked_weather = as_weather(weather)
    if weather_physics(model, checked_weather, ideal) is not None:  # the cloud flags the weather's points
        fields = [*(fields or []), REASON_WEATHER_RETURN]
    point_record = point_layout(layout, "layout")
    if point_record is not None:  # a driver's record has its own fields: the ones it is made from
        fields = fields_for(point_record, optional_fields(fields), "fields")
    if explain:
        organized = True
        fields = list(explained_fields(optional_fields(fields)))
        dtype = explained_dtype(cloud_dtype_for(fields, frame))
    else:
        dtype = cloud_dtype_for(fields, frame) if point_record is None else point_record.dtype
    rays = model.ray_count
    cast_per_sweep = rays * subrays_per_beam(model, ideal)

    def check_count(count: int) -> None:
        if format != "frames" and count > 1:
            raise InvalidInputError(
                "format", f"{format!r} holds one sweep and this trajectory makes {count}; use format 'frames'"
            )
        total = cast_per_sweep * count
        if total > limits.max_rays_per_request:
            raise LimitExceededError(
                "sensor" if count == 1 else "trajectory",
                f"the request casts {total} rays ({count} sweep(s) of {cast_per_sweep}, footprint sub-rays "
                f"counted), more than the limit of {limits.max_rays_per_request}",
                limit=limits.max_rays_per_request,
                value=total,
            )

    file_format = CLOUD_FORMATS.get(format)
    if file_format is not None and organized and not file_format.organized:
        raise InvalidInputError("organized", f"{format.upper()} cannot hold the NaN points of an organized cloud")
    if file_format is not None and point_record is not None and not file_format.driver_layouts:
        raise InvalidInputError("layout", f"{format.upper()} holds sensorsim's fields only, not {point_record.name!r}")
    sweeps = _motion(poses, model, _pose_field(poses), check_count)
    scene = store.scene(record.id)
    if actors:
        scene = actor_scene(store, scene, record.name, actors)
    plan = ScanPlan(
        scene=scene,
        config=model.config,
        sensor_name=sensor if isinstance(sensor, str) else model.name,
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
        reflectivity=reflectivity,
        materials=materials,
        explain=explain,
        weather=checked_weather,
        layout=point_record,
    )
    _pipeline(plan, sweeps[0])  # names in reflectivity and materials checked against the scene now: a 4xx
    return plan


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
            raise RequestTimeoutError(
                "request", f"the scan ran past the time limit of {self.timeout:g} s and was stopped"
            )
        return True


def _seed(seed: int | None, sweep: int) -> list[int] | None:
    """One random stream per sweep, so a seed gives the same scan twice (the pipeline draws a
    fixed number per ray, in block order); no seed: fresh entropy."""
    return [seed, sweep] if seed is not None else None


def _pipeline(plan: ScanPlan, sweep: Sweep) -> ScanPipeline:
    """The sensor layer's pipeline of one sweep of the plan."""
    return ScanPipeline(
        plan.scene,
        plan.model,
        sweep.motion,
        frame=plan.frame,
        fields=plan.fields,
        ideal=plan.ideal,
        seed=_seed(plan.seed, sweep.index),
        threads=plan.limits.threads,
        start_time_s=sweep.start_s,
        organized=plan.organized,
        reflectivity=plan.reflectivity,
        materials=plan.materials,
        explain=plan.explain,
        weather=plan.weather,
    )


def _sweep_casts(pipeline: ScanPipeline, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[CastBlock]:
    """Each block of one sweep cast and gated (every random number drawn, in block order);
    stops early when the client has gone."""
    for cast in pipeline.cast_blocks(pipeline.block_rays(BLOCK_RAYS), proceed=clock.check):
        on_rays(cast.stop - cast.start)
        yield cast


def _sweep_blocks(pipeline: ScanPipeline, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[np.ndarray]:
    """The records of each block of one sweep, each block measured as soon as it is cast."""
    for block in pipeline.record_blocks(pipeline.block_rays(BLOCK_RAYS), proceed=clock.check):
        on_rays(block.stop - block.start)
        yield block.cloud


def _cloud_meta(plan: ScanPlan, sweep: Sweep) -> CloudMeta:
    """The cloud metadata of a sweep: the sensor pose at its start (known before any ray is made)
    and the sensor as the request named it (a preset's name, not its config's)."""
    pose = sweep.motion.at(sweep.start_s)
    return CloudMeta(
        frame=plan.frame,
        sensor=plan.sensor_name,
        scan_start_s=sweep.start_s,
        position=_floats3(pose.position),
        orientation=_floats4(pose.orientation),
    )


def _floats3(v: np.ndarray) -> tuple[float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]))


def _floats4(v: np.ndarray) -> tuple[float, float, float, float]:
    return (float(v[0]), float(v[1]), float(v[2]), float(v[3]))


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
    file_format = plan.file_format
    if file_format is None:
        yield from _frames(plan, clock, on_rays)
    else:
        yield from _file(plan, file_format, clock, on_rays)


def _frames(plan: ScanPlan, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[bytes]:
    started = time.monotonic()
    header = {
        "version": framing.VERSION,
        "dtype": [list(item) for item in plan.dtype.descr],
        "itemsize": plan.dtype.itemsize,
        "fields": list(plan.dtype.names or ()),
        "sensor": plan.sensor_name,
        "frame": plan.frame,
        "sweeps": len(plan.sweeps),
        "rays_per_sweep": plan.rays_per_sweep,
        "shape": list(plan.model.shape),
        "organized": plan.organized,
        "ideal": plan.ideal,
    }
    if plan.explain:  # only then, so that the header of every other scan keeps its bytes
        header["explain"] = True
    if plan.layout is not None:  # only then: a sensorsim stream's header stays as it was
        header["layout"] = plan.layout.name
    yield framing.json_frame(framing.HEADER, header)
    points = rays = 0
    per_beam = records_per_beam(plan.model, plan.ideal)
    reasons = dict.fromkeys(REASON_NAMES.values(), 0)
    try:
        for sweep in plan.sweeps:
            announced = False
            for records in _sweep_blocks(_pipeline(plan, sweep), clock, on_rays):
                if not announced:
                    meta = _cloud_meta(plan, sweep)
                    yield framing.json_frame(
                        framing.SWEEP,
                        {
                            "sweep": sweep.index,
                            "scan_start_s": sweep.start_s,
                            "position": list(meta.position),
                            "orientation": list(meta.orientation),
                        },
                    )
                    announced = True
                points += int(records.shape[0])
                if plan.explain:
                    for name, beams in reason_counts(records["reason"], per_beam).items():
                        reasons[name] += beams
                records = plan.laid_out(records)
                yield framing.frame(framing.DATA, records.data.cast("B") if records.size else b"")
            rays += plan.rays_per_sweep
            if clock.stop.is_set():
                return
    except (RequestTimeoutError, InvalidInputError) as error:
        yield framing.json_frame(
            framing.ERROR,
            {
                "error": "timeout" if isinstance(error, RequestTimeoutError) else "invalid_input",
                "detail": error.message,
                "field": error.field,
            },
        )
        return
    totals: dict[str, object] = {
        "points": points,
        "rays": rays,
        "sweeps": len(plan.sweeps),
        "seconds": round(time.monotonic() - started, 6),
    }
    if plan.explain:
        totals["reasons"] = reasons  # beams per reason (sensorsim.sensors.explain)
    yield framing.json_frame(framing.END, totals)


def _file(plan: ScanPlan, file_format: FileFormat, clock: _Clock, on_rays: Callable[[int], None]) -> Iterator[bytes]:
    sweep = plan.sweeps[0]
    if not clock.check():  # past the time limit already (planning took it): a JSON 504, not a cut file
        return
    assert file_format.chunks is not None, "every cloud format streams"
    pipeline = _pipeline(plan, sweep)
    meta = _cloud_meta(plan, sweep)
    if file_format.needs_every_point:
        # The header needs every point (LAS: the bounds): the whole sweep is measured first.
        collected = list(_sweep_blocks(pipeline, clock, on_rays))
        if clock.stop.is_set() or not collected:
            return
        yield from _encoded(plan, file_format, iter(collected), sum(len(b) for b in collected), meta)
        return
    if plan.organized:
        # One record per ray: the header is known from the plan and leaves before any ray is cast.
        count = plan.rays_per_sweep * records_per_beam(plan.model, plan.ideal)  # K records a beam in a dual mode
        blocks = _sweep_blocks(pipeline, clock, on_rays)
    else:
        # The header declares the point count: every block is cast and gated first (the count
        # is known then), and the records are made block by block as the body streams.
        casts = list(_sweep_casts(pipeline, clock, on_rays))
        if clock.stop.is_set() or not casts:
            return
        count = sum(cast.count for cast in casts)
        blocks = _records_of(pipeline, casts)
    yield from _encoded(plan, file_format, blocks, count, meta)


def _encoded(
    plan: ScanPlan, file_format: FileFormat, blocks: Iterator[np.ndarray], count: int, meta: CloudMeta
) -> Iterator[bytes]:
    """The file's bytes from the sweep's blocks, each put in the plan's layout."""
    assert file_format.chunks is not None, "every cloud format streams"
    laid_out = (plan.laid_out(block) for block in blocks)
    options = {"frame_id": plan.frame_id} if file_format.takes_frame_id else {}
    yield from file_format.chunks(laid_out, plan.dtype, count, meta, **options)


def _records_of(pipeline: ScanPipeline, casts: list[CastBlock]) -> Iterator[np.ndarray]:
    """The records of cast blocks, in order; each block's hits are let go once its records are made."""
    casts.reverse()
    while casts:
        yield pipeline.records(casts.pop())


# --------------------------------------------------------------------------------- depth


def depth_exr(
    store: SceneStore,
    scene_id: str,
    *,
    sensor: str | dict[str, object],
    poses: Sequence[TimedPose],
    limits: Limits,
    fields: Sequence[str] | None = None,
    ideal: bool = False,
    seed: int | None = None,
    on_rays: Callable[[int], None] = lambda n: None,
    reflectivity: Any = None,
    materials: dict[str, Any] | None = None,
) -> bytes:
    """An OpenEXR file: a depth camera's z-depth image (intrinsics in the header), or a LiDAR's
    range image (rows = channels, row 0 the highest elevation). NaN where there is no return.

    Blocking: call it off the event loop."""
    record = store.get(scene_id)
    model = sensor_model(sensors.resolve(sensor))

    def one_frame(count: int) -> None:
        if count > 1:
            raise InvalidInputError("trajectory", f"a depth image is one frame; this trajectory makes {count}")

    sweeps = _motion(poses, model, _pose_field(poses), one_frame)
    optional_fields(fields, allowed=IMAGE_CHANNELS)  # an unknown channel is a 422 before any work
    check_albedos(reflectivity)
    check_materials(materials)
    rays = model.ray_count
    cast = rays * subrays_per_beam(model, ideal)
    if cast > limits.max_rays_per_request:
        raise LimitExceededError(
            "sensor",
            f"the image casts {cast} rays (footprint sub-rays counted), more than the limit of "
            f"{limits.max_rays_per_request}",
            limit=limits.max_rays_per_request,
            value=cast,
        )
    scene = store.scene(record.id)
    started = time.monotonic()
    sweep = sweeps[0]
    pipeline = ScanPipeline(
        scene,
        model,
        sweep.motion,
        fields=fields,
        ideal=ideal,
        seed=_seed(seed, 0),
        threads=limits.threads,
        start_time_s=sweep.start_s,
        reflectivity=reflectivity,
        materials=materials,
    )
    # the image's rays draw in its row-major order, as this route always has (see ScanPipeline.image)
    image = pipeline.image(in_firing_order=False)
    on_rays(rays)
    if time.monotonic() - started > limits.request_timeout_s:  # one frame: checked once it is measured
        raise RequestTimeoutError(
            "request", f"the image took longer than the time limit of {limits.request_timeout_s:g} s"
        )
    return IMAGE_FORMATS["exr"].bytes_function()(image, limits.threads)
