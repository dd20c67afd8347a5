"""A job's frames on a Dask cluster: ``sensorsim run JOB.yaml --cluster local[:N] | tcp://HOST:PORT``.

Where a job runs: ``--cluster`` first, then ``SENSORSIM_CLUSTER``, then the job's ``cluster:``;
none of them (or ``none``) is today's in-process run. ``local`` starts a LocalCluster of one
worker process per core (``local:N``: N processes) for the run; ``tcp://HOST:PORT`` uses the
scheduler of a running cluster (``dask scheduler``, ``dask worker tcp://HOST:PORT --nthreads 1``).
Dask and distributed are the ``[cluster]`` extra; without them the error says so.

Each frame is one Dask task; the client collects the files as they are complete, keeps the
progress bar and the manifests (``sensorsim.jobs.runner``). The job and the scene are
scattered once to every worker at the start of a run, under fresh keys (a scatter under the
content key of data that the previous run was releasing was seen to hang), the scene as its
content (a builtin's spec, a mesh file's bytes) with its digest. A worker opens a scene once,
on first use, and keeps it under that digest for the following frames and jobs
(:func:`worker_scene`); the job object too stays on the worker, so the sensor models' caches of
fired rays, keyed by the config object, hit from the second frame on, as in-process. Every
frame's noise draws from ``default_rng([seed, sensor, frame])``, so the files are the bytes of
the in-process run whatever the number of workers or the order. Workers write the files
themselves (atomically, see ``sensorsim.jobs.storage``): a local path must be one the workers share with the client (a
relative path is taken against the client's current folder), a URL one they can all reach;
``memory://`` is refused (each worker process has its own). A worker that dies mid-frame is
replaced by Dask, which runs the frame again elsewhere; its temporary file is removed at the
end of the run. Only per-frame file outputs run here: an output that gathers a whole job into
one file is refused with a message to run the job in-process.
"""

from __future__ import annotations

import importlib.util
import logging
import os
import tempfile
import threading
from collections import OrderedDict
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

from sensorsim.allocator import tune_allocator
from sensorsim.errors import FieldError, InvalidInputError, SensorsimError
from sensorsim.geometry.actors import ActorScene
from sensorsim.geometry.scene import Scene
from sensorsim.jobs import storage
from sensorsim.jobs.outputs import EXTENSIONS, Written, write_frame_file
from sensorsim.jobs.runner import Frame, FrameRuns, SceneSource, scan_frame, scene_source
from sensorsim.jobs.scenes import open_scene

if TYPE_CHECKING:  # distributed is the optional [cluster] extra: imported where a cluster is used
    from distributed import Client

    from sensorsim.jobs.model import Job

CLUSTER_ENV = "SENSORSIM_CLUSTER"
#: How long to wait for a scheduler that does not answer.
CONNECT_TIMEOUT_S = 10.0
#: Scenes a worker keeps open (the least recently used beyond this is closed).
SCENES_KEPT = 2
EXTRA_HINT = "pip install 'sensorsim[cluster]' (Dask and distributed)"


class ClusterError(FieldError):
    """The cluster failed a job: its scheduler is unreachable, or a frame killed every worker it ran on."""


@dataclass(frozen=True)
class ClusterSpec:
    """Where a job runs: a LocalCluster of ``workers`` processes, or the scheduler at ``address``."""

    workers: int | None = None
    address: str | None = None
    key: str = "--cluster"  # where it was given, for messages

    def __str__(self) -> str:
        return self.address if self.address is not None else f"local:{self.workers}"


def parse_cluster(value: str, key: str = "--cluster") -> ClusterSpec | None:
    """``local``, ``local:N``, ``tcp://HOST:PORT`` or ``none`` (in-process: None); InvalidInputError naming ``key``."""
    text = value.strip()
    if text.lower() in ("none", ""):
        return None
    if text == "local":
        return ClusterSpec(workers=os.cpu_count() or 1, key=key)
    if text.startswith("local:"):
        count = text[len("local:") :]
        if not count.isdigit() or int(count) < 1:
            raise InvalidInputError(key, f"local:N takes a number of worker processes >= 1, got {value!r}")
        return ClusterSpec(workers=int(count), key=key)
    if text.startswith("tcp://"):
        host, _, port = text[len("tcp://") :].rpartition(":")
        if not host or not port.isdigit() or not 0 < int(port) < 65536:
            raise InvalidInputError(key, f"a scheduler address is tcp://HOST:PORT, got {value!r}")
        return ClusterSpec(address=text, key=key)
    raise InvalidInputError(key, f"must be local, local:N, tcp://HOST:PORT or none, got {value!r}")


def choose_cluster(
    flag: str | None, job_value: str | None, environ: Mapping[str, str] = os.environ
) -> ClusterSpec | None:
    """The cluster of a run: ``--cluster``, else ``SENSORSIM_CLUSTER``, else the job's ``cluster:``."""
    if flag is not None:
        return parse_cluster(flag, "--cluster")
    if environ.get(CLUSTER_ENV):
        return parse_cluster(environ[CLUSTER_ENV], CLUSTER_ENV)
    if job_value is not None:
        return parse_cluster(job_value, "cluster")
    return None


def check_cluster_outputs(job: Job, key: str) -> None:
    """Refuses outputs a cluster's workers cannot write: a process's own ``memory://``, and any
    output that is not one file per frame (such as one file for the whole job), and a job with
    actors (its workers open the static scene only)."""
    if job.actors:
        raise InvalidInputError(key, "a job with actors does not run on a cluster yet: run it in-process")
    for frame in job.frames:
        if storage.protocol_of(frame.path) == "memory":
            raise InvalidInputError(
                key, f"{frame.path!r} is in memory://, which each worker process has on its own: run it in-process"
            )
        if not frame.path.lower().endswith(tuple(f".{e.lstrip('.')}" for e in EXTENSIONS)):
            raise InvalidInputError(
                key, f"{frame.path!r} is not one file per frame; only per-frame files run on a cluster: run in-process"
            )


def _distributed_client() -> type[Client]:
    try:
        from distributed import Client  # the optional [cluster] extra
    except ImportError:
        raise InvalidInputError("cluster", f"running on a cluster needs Dask: {EXTRA_HINT}") from None
    return Client


@contextmanager
def connect(spec: ClusterSpec) -> Iterator[DaskExecutor]:
    """A :class:`DaskExecutor` on the cluster ``spec`` names, for the time of the ``with``: a
    LocalCluster is started and stopped here; a scheduler's cluster is left running."""
    client_class = _distributed_client()
    if spec.address is not None:
        try:
            client = client_class(spec.address, timeout=CONNECT_TIMEOUT_S, set_as_default=False)
        except (OSError, TimeoutError) as error:
            raise ClusterError(spec.key, f"cannot reach the Dask scheduler at {spec.address}: {error}") from None
        with client:
            yield DaskExecutor(client, threads=None)
        return
    from distributed import LocalCluster  # the optional [cluster] extra, as above

    workers = spec.workers or 1
    with (
        LocalCluster(
            n_workers=workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address=":0",
            silence_logs=logging.ERROR,
        ) as cluster,
        client_class(cluster, set_as_default=False) as client,
    ):
        # the cores shared out between the workers, so N workers do not each cast on every core
        yield DaskExecutor(client, threads=max(1, (os.cpu_count() or 1) // workers))


def dashboard_link(client: Client) -> str | None:
    """The Dask dashboard's address, when the scheduler runs one."""
    services = client.scheduler_info().get("services", {})
    return client.dashboard_link if "dashboard" in services else None


def dashboard_hint() -> str:
    """What to add to the dashboard's address where bokeh, which draws it, is not installed here."""
    return "" if importlib.util.find_spec("bokeh") is not None else " (its pages need bokeh: pip install bokeh)"


@dataclass(frozen=True)
class FrameFailure:
    """A frame's error as a worker returns it (sensorsim's errors carry a field, which pickling
    them through Dask would lose)."""

    field: str | None
    message: str


class DaskExecutor:
    """Runs a job's frames as Dask tasks (a :data:`~sensorsim.jobs.runner.Executor`).

    threads : cast threads per frame when the job gives none (a LocalCluster shares the cores out).
    """

    def __init__(self, client: Client, threads: int | None):
        self.client = client
        self.threads = threads

    def __call__(self, job: Job, frames: Sequence[Frame], source: SceneSource) -> FrameRuns:
        from distributed import as_completed  # the optional [cluster] extra (connect imported it)
        from distributed.scheduler import KilledWorker

        check_cluster_outputs(job, "output")
        on_workers = replace(job, threads=job.threads if job.threads is not None else self.threads)
        [job_data, scene_data] = self.client.scatter(
            [on_workers, scene_source(source.spec, with_data=True)], broadcast=True, hash=False
        )
        position = {frame: index for index, frame in enumerate(job.frames)}
        base_dir = os.getcwd()  # what relative output paths are relative to, as in-process
        futures = {
            self.client.submit(
                run_frame, job_data, scene_data, position[frame], base_dir, pure=False, key=_task_key(frame)
            ): frame
            for frame in frames
        }
        try:
            for future in as_completed(list(futures), loop=self.client.loop):
                frame = futures[future]
                try:
                    outcome = future.result()
                except KilledWorker:
                    raise ClusterError(
                        "cluster", f"{frame.path}: the workers running this frame died, each time (Dask gave up)"
                    ) from None
                if isinstance(outcome, FrameFailure):
                    raise InvalidInputError(outcome.field, outcome.message)
                yield frame, outcome
        finally:
            self.client.cancel(list(futures), force=True)


def _task_key(frame: Frame) -> str:
    return f"sensorsim-frame-{frame.sensor_index}-{frame.index}-{os.urandom(4).hex()}"


# ---------------------------------------------------------------- on a worker

_scenes: OrderedDict[str, Scene | ActorScene] = OrderedDict()  # scene digest -> the open scene, in this process
_scenes_lock = threading.Lock()
#: the variable Dask's nanny sets for its workers (distributed.nanny.pre-spawn-environ)
DASK_TRIM_VARIABLE = "MALLOC_TRIM_THRESHOLD_"


def tune_worker_allocator() -> bool:
    """sensorsim's allocator settings (``sensorsim.allocator``) in a worker process, as ``sensorsim
    run`` has them in-process. Dask's nanny starts workers with ``MALLOC_TRIM_THRESHOLD_`` at 64 KiB,
    to hand freed memory back at once; for a process that scans frame after frame that is the slow
    setting (every frame's arrays fault in again: a third or more of a frame's time, measured with
    ``sensorsim bench cluster``), so Dask's value is replaced; a value the user set is left alone."""
    import dask.config  # the optional [cluster] extra: this runs on its workers

    dask_value = dask.config.get(f"distributed.nanny.pre-spawn-environ.{DASK_TRIM_VARIABLE}", None)
    if dask_value is not None and os.environ.get(DASK_TRIM_VARIABLE) == str(dask_value):
        del os.environ[DASK_TRIM_VARIABLE]
    return tune_allocator()


def worker_scene(source: SceneSource, threads: int | None) -> Scene | ActorScene:
    """The scene of ``source``, opened in this process on first use and kept under its digest."""
    with _scenes_lock:
        scene = _scenes.get(source.digest)
        if scene is not None:
            _scenes.move_to_end(source.digest)
            return scene
        if not _scenes:  # this process's first scene: its first frame
            tune_worker_allocator()
        if source.data is None:
            scene = open_scene(source.spec, threads=threads)
        else:
            # the file as it was on the client, under its own name (its geometry names come from it)
            with tempfile.TemporaryDirectory(prefix="sensorsim-scene-") as folder:
                path = Path(folder) / (source.name or "scene.obj")
                path.write_bytes(source.data)
                scene = open_scene(str(path), threads=threads)
        _scenes[source.digest] = scene
        while len(_scenes) > SCENES_KEPT:
            _scenes.popitem(last=False)
        return scene


def run_frame(job: Job, source: SceneSource, position: int, base_dir: str) -> Written | FrameFailure:
    """One Dask task: scans frame ``position`` of ``job`` and writes its file (a relative local
    path against ``base_dir``, the client's folder). Returns the file as the job names it."""
    frame = job.frames[position]
    target = frame.path
    if not storage.is_url(target) and not os.path.isabs(target):
        target = os.path.join(base_dir, target)
    try:
        scene = worker_scene(source, job.threads)
        written = write_frame_file(target, scan_frame(scene, job, frame), "output", job.threads)
    except FieldError as error:
        return FrameFailure(error.field, error.message)
    except SensorsimError as error:
        return FrameFailure(None, str(error))
    return replace(written, path=frame.path)
