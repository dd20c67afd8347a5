"""The firing order of a scan, its blocks, and casting a block's runs of neighbouring rays.

A cloud lists its points in firing order (``firing_order``): a spinning LiDAR column by column
(time order) and, within a column, ring 0 (lowest) first, as the drivers publish them; every
other sensor in its BeamSet order (a raster row by row, a rosette point by point, a camera's
pixels row-major). :func:`firing_blocks` cuts that order into blocks with their rays copied out
in order, ready for :func:`cast_runs`; the scan pipeline (:mod:`sensorsim.sensors.scan`) casts
and measures them.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Protocol
from typing import cast as cast_as

import numpy as np

from sensorsim.geometry import ray_rows
from sensorsim.geometry.actors import ActorHits
from sensorsim.geometry.hits import RayHits
from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.fired_rays import fired_rays, spinning_order
from sensorsim.sensors.sensor_models import sensor_model


class RayCaster(Protocol):
    """What the pipeline needs of a scene: ``Scene.cast_rays``."""

    def cast_rays(
        self,
        origins: np.ndarray,
        directions: np.ndarray,
        t_min: float = 0.0,
        t_max: float = ...,
        *,
        outputs: Sequence[str] | None = None,
        threads: int | None = None,
    ) -> RayHits: ...


class TimedRayCaster(Protocol):
    """A scene whose geometry moves: ``ActorScene.cast_rays``, which takes each ray's time."""

    moves: bool

    def cast_rays(
        self,
        origins: np.ndarray,
        directions: np.ndarray,
        t_min: float = 0.0,
        t_max: float = ...,
        *,
        outputs: Sequence[str] | None = None,
        threads: int | None = None,
        times: np.ndarray | None = None,
    ) -> RayHits: ...


def firing_order(beams: BeamSet) -> np.ndarray:
    """(R,) intp: the BeamSet's ray indices in the order a cloud lists them (see the module
    docstring). A spinning head's is the read-only one kept with its config's fired rays."""
    if fires_in_beamset_order(beams):
        return np.arange(beams.ray_count, dtype=np.intp)
    fired = fired_rays(beams)
    return fired.order if fired is not None else spinning_order(*beams.shape)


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
    return beams.config is None or sensor_model(beams.config).fires_in_beamset_order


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
            raise ValueError(
                f"a block of a spinning head is whole columns: {rays_per_block} rays is not a multiple of {rows}"
            )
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
                directions = ray_rows.rotate_rows(
                    fired.directions[c0 * rows : c1 * rows], beams.pose.rotation_matrix.T, threads
                )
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


def cast_runs(
    scene: RayCaster,
    origins: np.ndarray,
    directions: np.ndarray,
    run: int,
    t_max: float,
    outputs: Sequence[str] | None,
    threads: int | None,
    times: np.ndarray | None = None,
) -> RayHits:
    """``scene.cast_rays(origins, directions, 0, t_max)`` for (R, 3) rays that come in runs of
    ``run`` neighbours (a column's beams in firing order, a row of pixels): passed as a grid of
    such runs, which the native scene traces in tiles of neighbours. The results are flat (R,),
    and the same as for the rays passed flat. ``times`` (R,): each ray's time, for a scene whose
    actors move (:mod:`sensorsim.sensors.actor_points`); the hits then carry ``actor_ids``."""
    count = int(origins.shape[0])

    def cast(o: np.ndarray, d: np.ndarray, t: np.ndarray | None) -> RayHits:
        if t is None:
            return scene.cast_rays(o, d, 0.0, t_max, outputs=outputs, threads=threads)
        timed = cast_as(TimedRayCaster, scene)
        return timed.cast_rays(o, d, 0.0, t_max, outputs=outputs, threads=threads, times=t)

    if run > 1 and count % run == 0 and count // run > 1:
        grid_times = None if times is None else times.reshape(-1, run)
        hits = cast(origins.reshape(-1, run, 3), directions.reshape(-1, run, 3), grid_times)

        def flat(a: np.ndarray | None) -> np.ndarray | None:
            return None if a is None else a.reshape((count,) + a.shape[2:])

        if isinstance(hits, ActorHits):
            return ActorHits(
                hits.t_hit.reshape(count),
                flat(hits.primitive_ids),
                flat(hits.geometry_ids),
                flat(hits.primitive_uvs),
                flat(hits.primitive_normals),
                actor_ids=flat(hits.actor_ids),
            )
        return RayHits(
            hits.t_hit.reshape(count),
            flat(hits.primitive_ids),
            flat(hits.geometry_ids),
            flat(hits.primitive_uvs),
            flat(hits.primitive_normals),
        )
    return cast(origins, directions, times)
