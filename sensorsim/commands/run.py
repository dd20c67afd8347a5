"""``sensorsim run JOB.yaml [--cluster local[:N]|tcp://HOST:PORT]``: a config-driven job (see
``sensorsim.jobs.model`` for the file), in this process or on a Dask cluster (``sensorsim.jobs.cluster``)."""

from __future__ import annotations

import argparse
import sys
import time

from sensorsim.jobs import load_job, run_job
from sensorsim.jobs.cluster import (
    CLUSTER_ENV,
    check_cluster_outputs,
    choose_cluster,
    connect,
    dashboard_hint,
    dashboard_link,
)
from sensorsim.jobs.progress import Progress
from sensorsim.jobs.runner import summary


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("job", metavar="JOB.yaml", help="the job file (examples in configs/jobs/)")
    parser.add_argument("--dry-run", action="store_true", help="check the job and list the files it would write")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.add_argument(
        "--cluster",
        default=None,
        metavar="local[:N]|tcp://HOST:PORT|none",
        help=f"run the frames on Dask: a local cluster of N processes, or a scheduler (default: {CLUSTER_ENV}, "
        "then the job's cluster:, else in this process; needs the [cluster] extra)",
    )
    parser.add_argument(
        "--force", action="store_true", help="scan every frame again, even those the manifests record as done"
    )


def run(args: argparse.Namespace) -> int:
    job = load_job(args.job)
    cluster = choose_cluster(args.cluster, job.cluster)
    if cluster is not None:
        check_cluster_outputs(job, cluster.key)
    if args.dry_run:
        for frame in job.frames:
            sensor = job.sensors[frame.sensor_index]
            print(f"{frame.start_time_s:10.4f} s  {sensor.name:24s} -> {frame.path}")
        where = f", on {cluster}" if cluster is not None else ""
        print(f"{len(job.frames)} frames, scene {job.scene}{where}", file=sys.stderr)
        return 0
    progress = Progress(len(job.frames), enabled=not args.quiet)
    started = time.perf_counter()
    if cluster is None:
        done = run_job(job, progress=progress, force=args.force)
    else:
        with connect(cluster) as executor:
            workers = len(executor.client.scheduler_info().get("workers", {}))
            link = dashboard_link(executor.client)
            print(f"cluster {cluster}: {workers} worker{'s' if workers != 1 else ''}", file=sys.stderr)
            if link is not None:
                print(f"Dask dashboard: {link}{dashboard_hint()}", file=sys.stderr)
            progress.started = time.monotonic()  # the bar's rate counts frames, not the cluster's start
            done = run_job(job, progress=progress, executor=executor, force=args.force)
    print(summary(done, time.perf_counter() - started))
    return 0
