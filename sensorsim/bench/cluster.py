"""``sensorsim bench cluster``: frames/s of one long job in-process and on LocalClusters of 1 and 2
workers, and the cluster path's per-frame overhead, in one run (the ``[cluster]`` extra).

The job is the issue's case: a Velodyne HDL-32E (32 channels, 2170 columns) driving down the
built-in street, ``--frames`` frames (default 40) written as PCD to a temporary folder, noise on.
Each mode runs the whole job from nothing (``force``): in this process (the scene opened once,
casts on every core), then on ``local:N`` for each N of ``--workers`` (default 1,2; a LocalCluster
of N processes that share the cores out). A cluster's start is timed apart and left out of its
figures: a long job pays it once. Each mode's frames/s is given for the whole run (opening the
scene included: once in-process, once per worker on a cluster) and steady, from the first file
complete to the last. The per-frame overhead is the cluster's steady time per frame on one
worker (the same cores as in-process) less the in-process one: what sending the task and its
answer through Dask costs a frame. The files of every mode are compared: they
must be the same bytes (the run fails otherwise). The machine may be shared and noisy: read the
ratios, not the absolute figures.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

from sensorsim.allocator import tune_allocator
from sensorsim.commands.arguments import positive_int, positive_int_list
from sensorsim.jobs import load_job, run_job
from sensorsim.jobs.cluster import ClusterSpec, connect
from sensorsim.jobs.runner import JobRun

SENSOR = "velodyne_hdl32e"
QUICK_SENSOR = {
    "type": "spinning_lidar",
    "name": "quick8",
    "rotation_hz": 10.0,
    "columns_per_rotation": 200,
    "range_min_m": 0.3,
    "range_max_m": 80.0,
    "channels": [{"elevation_deg": -10.0 + 2.5 * i} for i in range(8)],
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--frames", type=positive_int, default=40, help="frames of the job (default 40)")
    parser.add_argument(
        "--workers", type=positive_int_list, default=(1, 2), help="LocalCluster sizes to run, e.g. 1,2 (default)"
    )
    parser.add_argument("--quick", action="store_true", help="4 frames of a small 8-channel LiDAR: a smoke run")


def _job(folder: Path, frames: int, quick: bool) -> dict:
    period = 0.1
    return {
        "scene": "builtin:street",
        "sensors": [{"sensor": QUICK_SENSOR} if quick else SENSOR],
        "trajectory": {
            "poses": [
                {"time_s": 0.0, "position": [-8.0, -2.2, 1.97]},
                {"time_s": period * (frames + 1), "position": [8.0, -2.2, 1.97]},
            ],
            "frame_period_s": period,
            "max_frames": frames,
        },
        "output": str(folder / "{sensor}_{frame:04d}.pcd"),
        "seed": 0,
        "fields": ["range", "intensity"],
    }


def _digests(run: JobRun) -> list[str]:
    return [written.sha256 for written in run.files]


def _timed(job, **kwargs) -> tuple[JobRun, float, float]:
    """The run, its seconds, and its steady seconds per frame: from the first file complete to the
    last, over the frames between (what a long job pays per frame once the scene is open)."""
    stamps: list[float] = []
    started = time.perf_counter()
    done = run_job(job, force=True, on_frame=lambda frame, written: stamps.append(time.perf_counter()), **kwargs)
    seconds = time.perf_counter() - started
    steady = (stamps[-1] - stamps[0]) / (len(stamps) - 1) if len(stamps) > 1 else seconds
    return done, seconds, steady


def run(args: argparse.Namespace) -> int:
    tune_allocator()  # as `sensorsim run` does in-process; the workers tune their own (jobs.cluster)
    frames = 4 if args.quick else args.frames
    rows: list[tuple[str, int, float, float, float]] = []  # mode, frames, start s, run s, steady s/frame
    digests: dict[str, list[str]] = {}
    with tempfile.TemporaryDirectory(prefix="sensorsim-bench-cluster-") as root:
        job = load_job(_job(Path(root) / "in_process", frames, args.quick))
        done, seconds, steady = _timed(job)
        rows.append(("in-process", len(done.written), 0.0, seconds, steady))
        digests["in-process"] = _digests(done)
        for workers in args.workers:
            mode = f"local:{workers}"
            job = load_job(_job(Path(root) / mode.replace(":", "_"), frames, args.quick))
            started = time.perf_counter()
            with connect(ClusterSpec(workers=workers)) as executor:
                executor.client.wait_for_workers(workers)
                up = time.perf_counter() - started
                done, seconds, steady = _timed(job, executor=executor)
            rows.append((mode, len(done.written), up, seconds, steady))
            digests[mode] = _digests(done)

    cores = os.cpu_count() or 1
    sensor = QUICK_SENSOR["name"] if args.quick else SENSOR
    print(f"One job: {frames} frames of {sensor} over builtin:street, PCD; {cores} cores")
    print("  start: the cluster's start (once per run, not in the figures); run: the whole job, scenes opened")
    print("  included; steady: from the first file to the last, per frame (a long job's rate)")
    print(
        f"{'mode':12s} {'frames':>6s} {'start s':>8s} {'run s':>8s} {'frames/s':>9s} {'steady/s':>9s}"
        f" {'steady vs in-process':>21s}"
    )
    base = 1.0 / rows[0][4]
    for mode, count, start, seconds, steady in rows:
        start_text = f"{start:8.2f}" if mode != "in-process" else f"{'-':>8s}"
        print(
            f"{mode:12s} {count:6d} {start_text} {seconds:8.2f} {count / seconds:9.2f} {1.0 / steady:9.2f}"
            f" {(1.0 / steady) / base:20.2f}x"
        )
    per_frame = {mode: steady for mode, _, _, _, steady in rows}
    if "local:1" in per_frame:
        overhead = per_frame["local:1"] - per_frame["in-process"]
        print(
            "per-frame overhead of the cluster path (local:1 - in-process, steady, same cores):"
            f" {1000 * overhead:+.1f} ms per frame ({100 * overhead / per_frame['in-process']:+.1f} %"
            f" of an in-process frame of {1000 * per_frame['in-process']:.1f} ms)"
        )
    same = all(d == digests["in-process"] for d in digests.values())
    print(f"files byte-identical across the modes: {'yes' if same else 'NO (FAIL)'}")
    return 0 if same else 1
