"""One scan, orchestrated: config and pose -> BeamSet -> cast (only the outputs needed) -> measurements.

No I/O: the CLI, the job runner and the HTTP service write what :func:`scan` returns (or what
:func:`scan_blocks` yields) wherever they need it. The scene is a parameter: anything with the
``cast_rays(origins, directions, t_min, t_max, *, outputs, threads)`` of
:class:`sensorsim.geometry.scene.Scene` (the float64 ``ReferenceScene`` stands in for tests).

Point order. A cloud lists its points in firing order (``firing_order``): a spinning LiDAR
column by column (time order) and, within a column, ring 0 (lowest) first, as the drivers
publish them; every other sensor in its BeamSet order (a raster row by row, a rosette point by
point, a camera's pixels row-major). ``scan_blocks`` cuts that same order into blocks and draws
random numbers from one generator in that order, so the concatenated blocks equal ``scan``'s
cloud bit for bit, noise included.

Seeds. ``seed`` is an int (or a sequence of ints, as ``numpy.random.default_rng`` takes them:
a job passes ``[seed, sensor, frame]``), a ``numpy.random.Generator`` used as is, or None for
fresh OS entropy (not reproducible). ``ideal=True`` draws nothing.
"""

from __future__ import annotations

import time
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry import ray_rows
from sensorsim.geometry.hits import RayHits
from sensorsim.io.cloud import FRAMES, CloudMeta
from sensorsim.io.image import DepthImage, RangeImage
from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.config import DepthCameraConfig, SpinningLidarConfig, load_sensor
from sensorsim.sensors.fired_rays import fired_rays, spinning_order
from sensorsim.sensors.measure import (
    IMAGE_CHANNELS,
    cast_outputs,
    measure,
    measure_image,
    optional_fields,
    reflectivity_table,
)
from sensorsim.sensors.pose import Pose, Trajectory
from sensorsim.sensors.sensor_models import make_beams

PRODUCTS = ("cloud", "image")


@dataclass(frozen=True)
class ScanResult:
    """What one scan measured.

    beams : the BeamSet that was cast. cloud : the point cloud (structured array) or None if not
    asked for. meta : the cloud's metadata (also for an image-only scan). image : the RangeImage
    (LiDAR) or DepthImage (depth camera), or None. seconds : wall time of each stage, ``rays``
    (make_beams and the firing order), ``cast`` and ``measure``.
    """

    beams: BeamSet
    cloud: np.ndarray | None
    meta: CloudMeta
    image: RangeImage | DepthImage | None
    seconds: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ScanBlock:
    """One block of a streamed scan: ``cloud`` holds the points of firing-order positions
    ``start .. stop - 1`` (``stop - start`` rays cast), ``meta`` is the whole scan's."""

    cloud: np.ndarray
    meta: CloudMeta
    start: int
    stop: int


def firing_order(beams: BeamSet) -> np.ndarray:
    """(R,) intp: the BeamSet's ray indices in the order a cloud lists them (see the module
    docstring). A spinning head's is the read-only one kept with its config's fired rays."""
    if fires_in_beamset_order(beams):
        return np.arange(beams.ray_count, dtype=np.intp)
    fired = fired_rays(beams)
    return fired.order if fired is not None else spinning_order(*beams.shape)


def make_rng(seed: Any) -> np.random.Generator:
    """The generator of a scan (see the module docstring for what ``seed`` may be)."""
    if isinstance(seed, np.random.Generator):
        return seed
    if seed is not None:
        values = [seed] if not isinstance(seed, (Sequence, np.ndarray)) else list(seed)
        for value in values:
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
                raise InvalidInputError("seed", f"must be a non-negative integer (or a list of them), got {seed!r}")
    return np.random.default_rng(seed)


def resolve_reflectivity(spec: Any, scene: Any) -> Any:
    """``spec`` with geometry names (str keys) turned into ids via ``scene.geometry_names``."""
    if not isinstance(spec, Mapping) or not any(isinstance(key, str) and key != "default" for key in spec):
        return spec
    names = list(getattr(scene, "geometry_names", None) or [])
    resolved: dict[Any, Any] = {}
    for key, value in spec.items():
        if isinstance(key, str) and key != "default":
            if key not in names:
                shown = ", ".join(names[:5]) + (" ..." if len(names) > 5 else "") if names else "the scene has no names"
                raise InvalidInputError(f"reflectivity.{key}", f"no geometry of that name in the scene ({shown})")
            resolved[names.index(key)] = value
        else:
            resolved[key] = value
    return resolved


def _products(config: Any, products: Any) -> tuple[str, ...]:
    if products is None:
        return ("image",) if isinstance(config, DepthCameraConfig) else ("cloud",)
    wanted = (products,) if isinstance(products, str) else tuple(products)
    unknown = [p for p in wanted if p not in PRODUCTS]
    if unknown or not wanted:
        raise InvalidInputError("products", f"must name some of {', '.join(PRODUCTS)}, got {products!r}")
    return wanted


def _prepare(sensor: Any, pose_or_trajectory: Any, reflectivity: Any, scene: Any, frame: str, fields: Any):
    """Everything checked before a ray is made: the config, the motion, the frame, fields, reflectivity."""
    config = load_sensor(sensor)
    if frame not in FRAMES:
        raise InvalidInputError("frame", f"must be one of {', '.join(FRAMES)}, got {frame!r}")
    optional_fields(fields)
    if not isinstance(pose_or_trajectory, (Pose, Trajectory)):
        raise InvalidInputError("pose", f"must be a Pose or a Trajectory, got {type(pose_or_trajectory).__name__}")
    reflectivity = resolve_reflectivity(reflectivity, scene)
    reflectivity_table(reflectivity)  # checked before any ray is made
    return config, reflectivity


@dataclass(frozen=True)
class FiringBlock:
    """Firing-order positions ``start .. stop - 1`` of a scan and their rays, ready to cast.

    index : (n,) intp BeamSet ray of each position (``firing_order(beams)[start:stop]``).
    origins, directions : (n, 3) float64 C-contiguous, those rays in that order.
    run : neighbours that come together (a column's beams, a row's pixels), for :func:`cast_runs`.
    """

    start: int
    stop: int
    index: np.ndarray
    origins: np.ndarray
    directions: np.ndarray
    run: int


def firing_run(beams: BeamSet) -> int:
    """How many neighbours come together in the firing order: a spinning head's column (its
    rows), else a row of the pattern or image. Blocks of whole runs trace fastest."""
    rows, columns = beams.shape
    return columns if fires_in_beamset_order(beams) else rows


def fires_in_beamset_order(beams: BeamSet) -> bool:
    """True when the firing order is the BeamSet's own row-major order (every sensor but a
    spinning head of several rows), so that ``index=None`` means the same rays in the same order."""
    return not (isinstance(beams.config, SpinningLidarConfig) and beams.shape[0] > 1)


def firing_blocks(beams: BeamSet, rays_per_block: int, threads: int | None = None) -> Iterator[FiringBlock]:
    """The firing order in consecutive blocks of ``rays_per_block`` rays (the last may be shorter),
    each with its rays copied out in that order (on ``threads`` threads; default every core).

    A spinning head's firing order is its BeamSet's columns with the rows bottom-up, so a block of
    whole columns is a gathered copy of the row-major arrays (``rays_per_block`` must be a
    multiple of the rows); every other sensor fires in BeamSet order, and its blocks are slices.
    A still sensor's origins are its one position, repeated."""
    rows, columns = beams.shape
    order = firing_order(beams)
    run = firing_run(beams)
    if not fires_in_beamset_order(beams):  # run == rows
        if rays_per_block % rows:
            raise ValueError(f"a block of a spinning head is whole columns: {rays_per_block} rays is not a multiple of {rows}")
        step = rays_per_block // rows
        # A still head's world directions are its body-frame ones turned by the pose (make_beams),
        # row by row: turning the fired body-frame rows gives the same rows in firing order.
        fired = fired_rays(beams) if beams.still else None
        for c0 in range(0, columns, step):
            c1 = min(columns, c0 + step)
            index = order[c0 * rows : c1 * rows]
            if beams.still:
                origins = ray_rows.repeat_row(beams.pose.position, index.shape[0], threads)
            else:
                origins = ray_rows.take_rows(beams.origins, index, threads)
            if fired is not None:
                directions = ray_rows.rotate_rows(fired.directions[c0 * rows : c1 * rows],
                                                  beams.pose.rotation_matrix.T, threads)
            else:
                directions = ray_rows.take_rows(beams.directions, index, threads)
            yield FiringBlock(c0 * rows, c1 * rows, index, origins, directions, run)
        return
    for start in range(0, beams.ray_count, rays_per_block):
        stop = min(beams.ray_count, start + rays_per_block)
        if beams.still:
            origins = ray_rows.repeat_row(beams.pose.position, stop - start, threads)
        else:
            origins = np.ascontiguousarray(beams.origins[start:stop])
        yield FiringBlock(start, stop, order[start:stop], origins, beams.directions[start:stop], run)


def _cast(scene: Any, block: FiringBlock, t_max: float, outputs: list[str], threads: Any) -> RayHits:
    return cast_runs(scene, block.origins, block.directions, block.run, t_max, outputs, threads)


def cast_runs(scene: Any, origins: np.ndarray, directions: np.ndarray, run: int, t_max: float, outputs: Any,
              threads: Any) -> RayHits:
    """``scene.cast_rays(origins, directions, 0, t_max)`` for (R, 3) rays that come in runs of
    ``run`` neighbours (a column's beams in firing order, a row of pixels): passed as a grid of
    such runs, which the native scene traces in tiles of neighbours. The results are flat (R,),
    and the same as for the rays passed flat."""
    count = int(origins.shape[0])
    if run > 1 and count % run == 0 and count // run > 1:
        hits = scene.cast_rays(
            origins.reshape(-1, run, 3), directions.reshape(-1, run, 3), 0.0, t_max, outputs=outputs, threads=threads
        )
        return RayHits(*(None if a is None else a.reshape((count,) + a.shape[2:]) for a in (
            hits.t_hit, hits.primitive_ids, hits.geometry_ids, hits.primitive_uvs, hits.primitive_normals)))
    return scene.cast_rays(origins, directions, 0.0, t_max, outputs=outputs, threads=threads)


def scan(
    scene: Any,
    sensor: Any,
    pose_or_trajectory: Pose | Trajectory,
    *,
    frame: str = "sensor",
    fields: Any = None,
    ideal: bool = False,
    seed: Any = None,
    threads: int | None = None,
    start_time_s: float = 0.0,
    reflectivity: Any = None,
    products: Any = None,
    organized: bool = False,
) -> ScanResult:
    """Scan ``scene`` once with ``sensor`` from ``pose_or_trajectory``.

    sensor : a config, a preset name, a YAML path or a mapping (``load_sensor``).
    pose_or_trajectory : a Pose (standing still) or a Trajectory covering the scan (motion distortion).
    frame, fields, ideal, reflectivity, organized : as in :func:`sensorsim.sensors.measure.measure`
        (``reflectivity`` may also name geometries by ``scene.geometry_names``).
    seed : see the module docstring. threads : for every native stage, ray generation, cast and
        measurement alike (default: all cores).
    start_time_s : scan start on the trajectory's clock. products : "cloud", "image" or both
        (default: the cloud for a LiDAR, the image for a depth camera); ``fields`` are the
        cloud's optional fields and the image's extra channels alike.
    """
    config, reflectivity = _prepare(sensor, pose_or_trajectory, reflectivity, scene, frame, fields)
    wanted = _products(config, products)
    rng = None if ideal else make_rng(seed)

    started = time.perf_counter()
    beams = make_beams(config, pose_or_trajectory, start_time_s, threads)
    block = next(firing_blocks(beams, beams.ray_count, threads))
    order = block.index
    made = time.perf_counter()

    outputs = cast_outputs(fields, reflectivity, intensity="cloud" in wanted)
    hits = _cast(scene, block, float(beams.range_max_m), outputs, threads)
    cast = time.perf_counter()

    cloud, meta, image = None, None, None
    state = rng.bit_generator.state if rng is not None and len(wanted) > 1 else None
    if "cloud" in wanted:
        cloud, meta = measure(
            beams, hits, config=config, frame=frame, fields=fields, ideal=ideal, rng=rng,
            reflectivity=reflectivity, index=order, organized=organized, scan_start_s=start_time_s,
            rays=(block.origins, block.directions), threads=threads,
        )
    if "image" in wanted:
        if state is not None:
            rng.bit_generator.state = state  # the image reports the very returns the cloud holds
        image = measure_image(  # index None: the BeamSet's order, which lets the image be written in place
            beams, hits, config=config, fields=optional_fields(fields, allowed=IMAGE_CHANNELS), ideal=ideal, rng=rng,
            reflectivity=reflectivity, index=None if fires_in_beamset_order(beams) else order,
            scan_start_s=start_time_s, threads=threads,
        )
    if meta is None:
        meta = CloudMeta(
            frame=frame, sensor=str(config.name), scan_start_s=start_time_s,
            position=tuple(float(v) for v in beams.pose.position),
            orientation=tuple(float(v) for v in beams.pose.orientation),
        )
    done = time.perf_counter()
    seconds = {"rays": made - started, "cast": cast - made, "measure": done - cast}
    return ScanResult(beams=beams, cloud=cloud, meta=meta, image=image, seconds=seconds)


def scan_blocks(
    scene: Any,
    sensor: Any,
    pose_or_trajectory: Pose | Trajectory,
    *,
    columns_per_block: int = 256,
    frame: str = "sensor",
    fields: Any = None,
    ideal: bool = False,
    seed: Any = None,
    threads: int | None = None,
    start_time_s: float = 0.0,
    reflectivity: Any = None,
    organized: bool = False,
) -> Iterator[ScanBlock]:
    """The cloud of one scan, block by block, each block cast and measured when it is asked for.

    A block is ``columns_per_block * rows`` consecutive rays of the firing order: for a spinning
    LiDAR, exactly ``columns_per_block`` whole columns (the last block may be shorter). The
    BeamSet is made whole (it is needed for every block's pose); casts and measurements happen
    per block, so a consumer that stops early saves the rest. Arguments as :func:`scan`; the
    blocks put together equal ``scan(...).cloud``.
    """
    if isinstance(columns_per_block, bool) or not isinstance(columns_per_block, (int, np.integer)) or columns_per_block < 1:
        raise InvalidInputError("columns_per_block", f"must be a positive integer, got {columns_per_block!r}")
    config, reflectivity = _prepare(sensor, pose_or_trajectory, reflectivity, scene, frame, fields)
    rng = None if ideal else make_rng(seed)
    beams = make_beams(config, pose_or_trajectory, start_time_s, threads)
    outputs = cast_outputs(fields, reflectivity)
    for block in firing_blocks(beams, int(columns_per_block) * beams.shape[0], threads):
        hits = _cast(scene, block, float(beams.range_max_m), outputs, threads)
        cloud, meta = measure(
            beams, hits, config=config, frame=frame, fields=fields, ideal=ideal, rng=rng,
            reflectivity=reflectivity, index=block.index, organized=organized, scan_start_s=start_time_s,
            rays=(block.origins, block.directions), threads=threads,
        )
        yield ScanBlock(cloud=cloud, meta=meta, start=block.start, stop=block.stop)
