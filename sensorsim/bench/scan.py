"""``sensorsim bench scan``: a whole scan end to end, config to written file, split into its stages.

The default is the issue's case: an Ouster OS1-128 at 2048 columns (262,144 beams) over the
procedural street (~300k triangles) from the scene's roof-mounted pose, noise on (seed 0), written
as binary PCD to a temporary folder. Each timed run does what ``sensorsim scan`` does after the
scene is built:

- ray generation: load and validate the sensor config (the preset YAML), make the BeamSet, put
  the rays in firing order;
- casting: the native ray cast, with only the outputs the measurement needs;
- measurement: noise, quantisation, gating, dropout, intensity, frame change, the point records;
- writing: the file, through ``sensorsim.io``.

The run with the best total of ``--repeat`` (after one warm-up run) is printed, with each stage's
share; building the scene is reported apart (it is done once per scene, not per scan). Every
native stage (ray generation, cast, measurement) runs on ``--threads`` threads; ``--threads 1,2``
(the default) measures each count in turn, in one process. The figure to read is the ratio of the
whole scan to its cast, end to end Mbeams/s beside the cast's Mrays/s: a scan should cost at
most ``TARGET_RATIO`` times its cast. The machine is shared and noisy: read the ratios and the
shares, not the absolute figures.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

from sensorsim.commands.arguments import positive_int, positive_int_list

SENSOR = "ouster_os1_128"
FORMATS = ("pcd", "ply", "las", "npy", "npz", "exr")
STREET_TRIANGLES = 300_000
QUICK_STREET_TRIANGLES = 20_000
STAGES = (("rays", "ray generation"), ("cast", "casting"), ("measure", "measurement"), ("write", "writing"))
#: what a whole scan may cost, in multiples of its cast (issue 12)
TARGET_RATIO = 1.5


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--threads",
        type=positive_int_list,
        default=(1, 2),
        help="threads of every native stage; a list such as 1,2 measures each (default 1,2)",
    )
    parser.add_argument("--repeat", type=positive_int, default=5, help="timed runs, best kept (default 5)")
    parser.add_argument("--sensor", default=SENSOR, help=f"preset or YAML (default {SENSOR})")
    parser.add_argument("--format", choices=FORMATS, default="pcd", help="file written (default pcd)")
    parser.add_argument("--ideal", action="store_true", help="measure without noise, dropout or quantisation")
    parser.add_argument(
        "--quick", action="store_true", help=f"the {QUICK_STREET_TRIANGLES:,}-triangle street: a smoke run"
    )
    parser.add_argument("--json", metavar="FILE", default=None, help="also write the figures to FILE")


def _one_run(scene, sensor, pose, args, threads: int, path: Path) -> tuple[dict, int, int]:
    from sensorsim.jobs.outputs import write_result
    from sensorsim.sensors import load_sensor
    from sensorsim.sensors.scan import scan

    started = time.perf_counter()
    config = load_sensor(sensor)
    loaded = time.perf_counter()
    product = "image" if args.format == "exr" else "cloud"
    result = scan(scene, config, pose, seed=0, ideal=args.ideal, threads=threads, products=(product,))
    measured = time.perf_counter()
    count = write_result(path, result, key="--format", threads=threads)
    done = time.perf_counter()
    seconds = dict(result.seconds)
    seconds["rays"] += loaded - started
    seconds["write"] = done - measured
    seconds["total"] = done - started
    return seconds, count, result.beams.ray_count


def run(args: argparse.Namespace) -> int:
    from sensorsim.geometry.scene import Scene
    from sensorsim.scenes import street
    from sensorsim.sensors import Pose, load_sensor

    triangles = QUICK_STREET_TRIANGLES if args.quick else STREET_TRIANGLES
    config = load_sensor(args.sensor)
    mesh = street(triangles_target=triangles, seed=0)
    built = time.perf_counter()
    scene = Scene(mesh.vertices, mesh.faces, threads=max(args.threads))
    build_seconds = time.perf_counter() - built
    pose = Pose(mesh.sensor_origin)

    results = []
    with tempfile.TemporaryDirectory(prefix="sensorsim-bench-") as folder:
        path = Path(folder) / f"scan.{args.format}"
        for threads in args.threads:
            _one_run(scene, args.sensor, pose, args, threads, path)  # warm-up: caches, page faults, imports
            runs = [_one_run(scene, args.sensor, pose, args, threads, path) for _ in range(args.repeat)]
            seconds, points, rays = min(runs, key=lambda run: run[0]["total"])
            results.append(
                {"threads": threads, "seconds": seconds, "points": points, "rays": rays, "size": path.stat().st_size}
            )

    first = results[0]
    print(
        f"sensorsim bench scan: {config.name} ({config.shape[0]} x {config.shape[1]} = {first['rays']:,} beams) "
        f"over the street scene ({scene.stats['triangles_kept']:,} triangles, built in {build_seconds * 1e3:.0f} ms)"
    )
    print(
        f"  {'ideal' if args.ideal else 'noise on (seed 0)'}, {args.format.upper()} "
        f"({first['size'] / 1e6:.1f} MB, {first['points']:,} {'points' if args.format != 'exr' else 'valid pixels'}); "
        f"best of {args.repeat} runs after a warm-up, for each thread count"
    )
    for result in results:
        _print_stages(result)
    print()
    print(
        f"  {'threads':>7}{'end to end ms':>15}{'Mbeams/s':>10}{'cast ms':>10}{'Mrays/s':>10}{'end to end / cast':>19}"
    )
    for result in results:
        seconds, rays = result["seconds"], result["rays"]
        ratio = seconds["total"] / seconds["cast"]
        verdict = "within" if ratio <= TARGET_RATIO else "above"
        print(
            f"  {result['threads']:>7}{seconds['total'] * 1e3:>15.1f}{rays / seconds['total'] / 1e6:>10.2f}"
            f"{seconds['cast'] * 1e3:>10.1f}{rays / seconds['cast'] / 1e6:>10.2f}{ratio:>18.2f}x"
            f"  ({verdict} the {TARGET_RATIO:g}x target)"
        )
    if args.json:
        rows = [
            {
                "threads": r["threads"],
                "seconds": r["seconds"],
                "points": r["points"],
                "points_per_s": r["points"] / r["seconds"]["total"],
                "beams_per_s": r["rays"] / r["seconds"]["total"],
                "cast_rays_per_s": r["rays"] / r["seconds"]["cast"],
                "end_to_end_over_cast": r["seconds"]["total"] / r["seconds"]["cast"],
                "outside_cast_share": (r["seconds"]["total"] - r["seconds"]["cast"]) / r["seconds"]["total"],
            }
            for r in results
        ]
        document = {
            "sensor": config.name,
            "beams": first["rays"],
            "triangles": scene.stats["triangles_kept"],
            "build_s": build_seconds,
            "format": args.format,
            "ideal": args.ideal,
            "repeat": args.repeat,
            "target_ratio": TARGET_RATIO,
            **rows[0],
            "runs": rows,
        }
        Path(args.json).write_text(json.dumps(document, indent=2) + "\n")
    return 0


def _print_stages(result: dict) -> None:
    seconds, rays, points = result["seconds"], result["rays"], result["points"]
    total = seconds["total"]
    print()
    title = f"{result['threads']} thread{'s' if result['threads'] > 1 else ''}"
    print(f"  {title:<16}{'ms':>9}{'share':>8}{'Mrays/s':>10}")
    for key, label in STAGES:
        print(f"  {label:<16}{seconds[key] * 1e3:>9.1f}{seconds[key] / total:>8.0%}{rays / seconds[key] / 1e6:>10.2f}")
    print(f"  {'end to end':<16}{total * 1e3:>9.1f}{1.0:>8.0%}{rays / total / 1e6:>10.2f}")
    outside = (total - seconds["cast"]) / total
    print(
        f"  end to end: {points / total / 1e6:.2f} M points/s ({rays / total / 1e6:.2f} M beams/s), "
        f"{1.0 / total:.1f} scans/s; the stages outside casting take {outside:.0%} of the time"
    )
