"""Running a job: frames planned up front (every file name known before the first cast), then
scanned (in time order in-process, or on a Dask cluster: ``sensorsim.jobs.cluster``), one file
per sensor and frame, each written atomically and recorded in its folder's manifest, so that a
rerun skips the frames already done (``sensorsim.jobs.manifest``).

Frames. With ``poses``, frame ``k`` of every sensor is one scan from pose ``k`` (scan start 0).
With a ``trajectory`` from ``t0`` to ``t1``, frame ``k`` of a sensor starts at
``t0 + k * period`` (``period`` = ``frame_period_s``, or the sensor's scan duration, one
rotation of a spinning LiDAR), for as long as the whole scan fits in the trajectory:
``floor((t1 - t0 - duration) / period) + 1`` frames, at most ``max_frames``. Each frame's random
effects draw from ``numpy.random.default_rng([seed, sensor index, frame index])``: a frame's noise
does not depend on how many other frames or sensors the job has.
"""

from __future__ import annotations

import hashlib
import math
import time
from collections import Counter
from collections.abc import Callable, Generator, Sequence
from contextlib import closing
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.actors import ActorScene
from sensorsim.geometry.scene import Scene
from sensorsim.io.formats import Product
from sensorsim.jobs import storage
from sensorsim.jobs.bag import bag_frame_id, is_bag, open_bag
from sensorsim.jobs.manifest import Manifests, frame_key
from sensorsim.jobs.outputs import Written, product_of, write_frame_file
from sensorsim.jobs.scenes import BUILTIN_PREFIX, BUILTIN_SCENES, check_scene_spec, open_scene
from sensorsim.sensors.pose import Pose, Trajectory
from sensorsim.sensors.scan import ScanResult, scan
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

    def skip(self, count: int, note: str) -> None: ...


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
    repeated = [path for path, n in Counter(f.path for f in frames if not is_bag(f.path)).items() if n > 1]
    if repeated:
        hint = "{frame}" if len({f.index for f in frames}) > 1 else "{sensor}"
        raise InvalidInputError("output", f"several frames would write {repeated[0]!r}; put {hint} in the pattern")
    return frames


def _fill(sensor: JobSensor, index: int, start: float) -> str:
    return sensor.output.format(sensor=sensor.name, frame=index, time=start)


@dataclass(frozen=True)
class SceneSource:
    """What a process needs to open a job's scene, and the digest of its content (the key under
    which a cluster's workers keep it): a builtin's spec, or a mesh file's name and bytes."""

    spec: str
    digest: str
    name: str | None = None
    data: bytes | None = None


def scene_source(spec: str, *, with_data: bool = False) -> SceneSource:
    """The :class:`SceneSource` of ``spec`` (``builtin:NAME`` or a mesh path); ``with_data``: carry
    the file's bytes, for processes that may not see the file."""
    check_scene_spec(spec, "scene")
    if spec.startswith(BUILTIN_PREFIX):
        name = spec[len(BUILTIN_PREFIX) :]
        digest = hashlib.sha256(f"{spec}:{BUILTIN_SCENES[name]}:seed0".encode()).hexdigest()
        return SceneSource(spec, digest)
    try:
        data = Path(spec).read_bytes()
    except OSError as error:
        raise InvalidInputError("scene", f"cannot read {spec!r}: {error.strerror or error}") from None
    return SceneSource(spec, hashlib.sha256(data).hexdigest(), Path(spec).name, data if with_data else None)


def scan_frame(scene: Scene | ActorScene, job: Job, frame: Frame, product: Product | None = None) -> ScanResult:
    """The scan of one frame of ``job``: the same on every process, its noise from
    ``default_rng([seed, sensor index, frame index])``; ``product``: what to make (default: what
    the frame's file holds)."""
    sensor = job.sensors[frame.sensor_index]
    return scan(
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
        materials=job.materials,
        explain=job.explain,
        weather=job.weather,
        products=(product or product_of(frame.path, "output"),),
    )


#: The one per-frame write: a frame's scan to its output (a file sink is the default; a sink that
#: gathers the frames of a whole job into one file replaces it, in frame order, in-process).
FrameSink = Callable[[Frame, ScanResult], Written]


def write_file(job: Job) -> FrameSink:
    """The sink that writes each frame to its own file, atomically (``outputs.write_frame_file``),
    its cloud in the job's driver layout and a PointCloud2 file stamped with the sensor's frame."""

    def write(frame: Frame, result: ScanResult) -> Written:
        sensor = job.sensors[frame.sensor_index]
        frame_id = bag_frame_id(sensor.name, sensor.config.frame_id)
        return write_frame_file(frame.path, _laid_out(job, result), "output", job.threads, frame_id=frame_id)

    return write


def _laid_out(job: Job, result: ScanResult) -> ScanResult:
    """``result`` with its cloud in the job's driver layout (as it is for sensorsim's own)."""
    if job.layout is None or result.cloud is None:
        return result
    return replace(result, cloud=job.layout.records(result.cloud, rows=result.beams.shape[0]))


#: frames as their files are complete (a generator, closed when the run stops early)
FrameRuns = Generator[tuple[Frame, Written], None, None]


def in_process(job: Job, frames: Sequence[Frame], sink: FrameSink) -> FrameRuns:
    """Scans ``frames`` one after the other in this process, the scene opened once."""
    scene = open_scene(job.scene, threads=job.threads, actors=job.actors)
    for frame in frames:
        yield frame, sink(frame, scan_frame(scene, job, frame))


class Executor(Protocol):
    """Runs frames somewhere and yields each as its file is complete, in any order."""

    def __call__(self, job: Job, frames: Sequence[Frame], source: SceneSource) -> FrameRuns: ...


#: Seconds between manifest saves while a job runs (and once at its end).
MANIFEST_EVERY_S = 2.0


@dataclass(frozen=True)
class JobRun:
    """What a run did: every file of the job in plan order, and those this run wrote (the others
    were found complete, see the manifests)."""

    files: list[Written]
    written: list[Written]

    @property
    def skipped(self) -> int:
        return len(self.files) - len(self.written)


def run_job(
    job: Job,
    *,
    progress: Progress | None = None,
    on_frame: Callable[[Frame, Written], None] | None = None,
    executor: Executor | None = None,
    sink: FrameSink | None = None,
    force: bool = False,
) -> JobRun:
    """Runs the frames of ``job`` that are not done yet; returns a :class:`JobRun`.

    A frame is done when the manifest of its folder records its file for the same frame key and
    the file's bytes match (``sensorsim.jobs.manifest``); ``force`` scans every frame again.
    ``executor``: where frames run (default: this process, ``in_process``; a Dask cluster: see
    ``sensorsim.jobs.cluster``). ``progress`` has ``advance(note)`` and ``skip(count, note)``;
    ``on_frame(frame, written)`` is called as each file is complete. The manifests are saved
    every few seconds and at the end, also when the run fails, so a rerun continues where this
    one stopped.
    """
    if job.bag is not None:
        return _run_bag(job, progress, on_frame)
    source = scene_source(job.scene)
    manifests = Manifests(frame.path for frame in job.frames)
    keys = {frame: frame_key(job, frame, source.digest) for frame in job.frames}
    done: dict[Frame, Written] = {}
    if not force:
        for frame in job.frames:
            found = manifests.done(frame.path, keys[frame])
            if found is not None:
                done[frame] = found
    pending = [frame for frame in job.frames if frame not in done]
    if progress is not None:
        progress.skip(len(done), f"{len(done)} found complete (manifest)")
    saved = time.monotonic()
    try:
        if pending:
            if executor is None:
                runs = in_process(job, pending, sink or write_file(job))
            else:
                runs = executor(job, pending, source)
            with closing(runs):  # an early stop cancels the frames still running, before the cleanup
                for frame, written in runs:
                    done[frame] = written
                    manifests.record(written, keys[frame])
                    if on_frame is not None:
                        on_frame(frame, written)
                    if progress is not None:
                        progress.advance(f"{job.sensors[frame.sensor_index].name} -> {frame.path}")
                    if time.monotonic() - saved > MANIFEST_EVERY_S:
                        manifests.save()
                        saved = time.monotonic()
    finally:
        manifests.save()
        storage.remove_partials(frame.path for frame in job.frames)
    return JobRun([done[frame] for frame in job.frames], [done[frame] for frame in pending])


def _run_bag(job: Job, progress: Progress | None, on_frame: Callable[[Frame, Written], None] | None) -> JobRun:
    """Every frame of a job whose output is one ROS 2 bag (``sensorsim.jobs.bag``), in this process
    and in frame order: the bag is written whole (to a partial name, renamed at the end) or not at
    all, so a rerun scans every frame again and no manifest records it."""
    bag = open_bag(job)
    assert bag is not None, "job.bag is set"
    scene = open_scene(job.scene, threads=job.threads, actors=job.actors)
    files = []
    try:
        for frame in job.frames:
            result = scan_frame(scene, job, frame, bag.sensors[frame.sensor_index].product)
            written = Written(frame.path, "", 0, bag.add(frame.sensor_index, frame.start_time_s, result))
            files.append(written)
            if on_frame is not None:
                on_frame(frame, written)
            if progress is not None:
                progress.advance(f"{job.sensors[frame.sensor_index].name} -> {frame.path}")
    except BaseException:
        bag.abort()
        raise
    bag.close()
    return JobRun(files, files)


def summary(run: JobRun, seconds: float) -> str:
    points = sum(written.points for written in run.written)
    count = len({written.path for written in run.written})  # a bag is one file of many frames
    text = f"wrote {count} file{'s' if count != 1 else ''} ({points:,} points) in {seconds:.2f} s"
    if run.skipped:
        text += f"; {run.skipped} found complete and kept (manifest; --force scans them again)"
    return text
