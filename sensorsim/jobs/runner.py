"""Running a job: frames planned up front (every file name known before the first cast), then
scanned in time order, one file per sensor and frame.

Frames. With ``poses``, frame ``k`` of every sensor is one scan from pose ``k`` (scan start 0).
With a ``trajectory`` from ``t0`` to ``t1``, frame ``k`` of a sensor starts at
``t0 + k * period`` (``period`` = ``frame_period_s``, or the sensor's scan duration, one
rotation of a spinning LiDAR), for as long as the whole scan fits in the trajectory:
``floor((t1 - t0 - duration) / period) + 1`` frames, at most ``max_frames``. Each frame's random
effects draw from ``numpy.random.default_rng([seed, sensor index, frame index])``: a frame's noise
does not depend on how many other frames or sensors the job has.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from sensorsim.errors import InvalidInputError
from sensorsim.jobs.outputs import product_of, write_result
from sensorsim.jobs.scenes import open_scene
from sensorsim.sensors.pose import Pose, Trajectory
from sensorsim.sensors.scan import scan
from sensorsim.sensors.sensor_models import sensor_model

if TYPE_CHECKING:  # the job model plans its frames with this module: imported for types only
    from sensorsim.jobs.model import Job, JobSensor


@dataclass(frozen=True)
class Frame:
    """One scan of a job: sensor ``sensor_index`` at frame ``index``, written to ``path``."""

    sensor_index: int
    index: int
    start_time_s: float
    motion: Pose | Trajectory  # a Pose or the job's Trajectory
    path: str


class Progress(Protocol):
    def advance(self, note: str) -> None: ...


def plan_frames(job: Job) -> list[Frame]:
    """Every frame of ``job`` (a :class:`~sensorsim.jobs.model.Job`) in the order they run.

    Raises InvalidInputError for a trajectory shorter than a scan, a camera on a trajectory
    without ``frame_period_s``, and two frames that would write the same file.
    """
    frames: list[Frame] = []
    for sensor_index, sensor in enumerate(job.sensors):
        if job.poses is not None:
            for index, pose in enumerate(job.poses):
                frames.append(Frame(sensor_index, index, 0.0, pose, _fill(sensor, index, 0.0)))
            continue
        trajectory = job.trajectory
        assert trajectory is not None, "a job has poses or a trajectory (load_job checks)"
        duration = sensor_model(sensor.config).scan_duration_s
        period = job.frame_period_s or duration
        if period <= 0.0:
            raise InvalidInputError(
                "trajectory.frame_period_s",
                f"{sensor.key} ({sensor.name}) takes its frame at an instant; give the time between frames",
            )
        span = trajectory.end_s - trajectory.start_s
        if span + 1e-9 < duration:
            raise InvalidInputError(
                "trajectory.poses",
                f"the trajectory spans {span:.6g} s, shorter than one scan of {sensor.key}"
                f" ({sensor.name}, {duration:.6g} s)",
            )
        count = int(math.floor((span - duration) / period + 1e-9)) + 1
        if job.max_frames is not None:
            count = min(count, job.max_frames)
        for index in range(count):
            start = trajectory.start_s + index * period
            frames.append(Frame(sensor_index, index, start, trajectory, _fill(sensor, index, start)))
    frames.sort(key=lambda f: (f.start_time_s, f.index, f.sensor_index))
    repeated = [path for path, n in Counter(f.path for f in frames).items() if n > 1]
    if repeated:
        hint = "{frame}" if len({f.index for f in frames}) > 1 else "{sensor}"
        raise InvalidInputError("output", f"several frames would write {repeated[0]!r}; put {hint} in the pattern")
    return frames


def _fill(sensor: JobSensor, index: int, start: float) -> str:
    return sensor.output.format(sensor=sensor.name, frame=index, time=start)


def run_job(
    job: Job,
    *,
    progress: Progress | None = None,
    on_frame: Callable[[Frame, int], None] | None = None,
) -> list[tuple[Path, int]]:
    """Runs every frame of ``job``: opens the scene once, scans, writes. Returns ``(path, points)``
    per file (points: valid pixels for an image). ``progress`` has ``advance(note)``."""
    scene = open_scene(job.scene, threads=job.threads, actors=job.actors)
    written = []
    for frame in job.frames:
        sensor = job.sensors[frame.sensor_index]
        result = scan(
            scene,
            sensor.config,
            frame.motion,
            frame=job.frame,
            fields=job.fields,
            ideal=job.ideal,
            seed=[job.seed, frame.sensor_index, frame.index],
            threads=job.threads,
            start_time_s=frame.start_time_s,
            reflectivity=job.reflectivity,
            products=(product_of(frame.path, "output"),),
        )
        count = write_result(frame.path, result, key="output", threads=job.threads)
        written.append((Path(frame.path), count))
        if on_frame is not None:
            on_frame(frame, count)
        if progress is not None:
            progress.advance(f"{sensor.name} -> {frame.path}")
    return written


def summary(written: list[tuple[Path, int]], seconds: float) -> str:
    points = sum(count for _, count in written)
    return f"wrote {len(written)} file{'s' if len(written) != 1 else ''} ({points:,} points) in {seconds:.2f} s"
