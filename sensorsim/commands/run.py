"""``sensorsim run JOB.yaml``: a config-driven job (see ``sensorsim.jobs.model`` for the file)."""

from __future__ import annotations

import argparse
import sys
import time

from sensorsim.jobs import load_job, run_job
from sensorsim.jobs.progress import Progress
from sensorsim.jobs.runner import summary


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("job", metavar="JOB.yaml", help="the job file (examples in configs/jobs/)")
    parser.add_argument("--dry-run", action="store_true", help="check the job and list the files it would write")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    job = load_job(args.job)
    if args.dry_run:
        for frame in job.frames:
            sensor = job.sensors[frame.sensor_index]
            print(f"{frame.start_time_s:10.4f} s  {sensor.name:24s} -> {frame.path}")
        print(f"{len(job.frames)} frames, scene {job.scene}", file=sys.stderr)
        return 0
    progress = Progress(len(job.frames), enabled=not args.quiet)
    started = time.perf_counter()
    written = run_job(job, progress=progress)
    print(summary(written, time.perf_counter() - started))
    return 0
