"""The ``sensorsim`` command line: parses arguments, hands off to one module per subcommand."""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from sensorsim.commands.arguments import OneLineParser, join_negative_values
from sensorsim.errors import SensorsimError

#: subcommand -> (module with add_arguments(parser) and run(args), help)
COMMANDS = {
    "sensors": (
        "sensorsim.commands.sensors",
        "list the sensor presets; `sensors import FILE`: a vendor calibration as YAML",
    ),
    "scan": ("sensorsim.commands.scan", "scan a mesh with one sensor from one pose, to a file"),
    "run": ("sensorsim.commands.run", "run a YAML job: a scene, sensors, poses or a trajectory, output files"),
    "view": ("sensorsim.commands.view", "show a point cloud or depth image file in the web viewer (a local server)"),
}
BENCHES = {
    "numerics": ("sensorsim.bench.numerics", "accuracy against run time of every ray/triangle kernel, to DIR"),
    "actors": ("sensorsim.bench.actors", "100 moving instanced cars on the street against the same triangles static"),
    "scan": ("sensorsim.bench.scan", "points/s end to end (config to file) for an OS1-128, stage by stage"),
    "physics": ("sensorsim.bench.physics", "LiDAR physics: its figures beside the datasheets', Mrays/s with sub-rays"),
    "service": ("sensorsim.bench.service", "the HTTP service against a real server: first byte, memory, load, crash"),
    "cluster": (
        "sensorsim.bench.cluster",
        "frames/s of one job in-process and on Dask LocalClusters of 1 and 2 workers",
    ),
}


def _parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="sensorsim", description="LiDAR and depth-sensor simulation")
    commands = parser.add_subparsers(dest="command", required=True)

    demo = commands.add_parser("demo", help="cast a demo LiDAR scan over the built-in street scene")
    demo.add_argument("--threads", type=int, default=None, help="worker threads (default: all cores)")

    bench = commands.add_parser("bench", help="benchmark programs (print figures, side by side)")
    benches = bench.add_subparsers(dest="bench", required=True)
    speed = benches.add_parser("speed", help="Mrays/s, build time and bytes/triangle against Embree anchors")
    from sensorsim.bench.speed import add_arguments

    add_arguments(speed)
    for name, (module, help_text) in BENCHES.items():
        importlib.import_module(module).add_arguments(benches.add_parser(name, help=help_text))
    for name, (module, help_text) in COMMANDS.items():
        importlib.import_module(module).add_arguments(commands.add_parser(name, help=help_text))

    serve = commands.add_parser("serve", help="run the HTTP service (settings also from SENSORSIM_* variables)")
    serve.add_argument("--host", default=None, help="address to bind (default: SENSORSIM_HOST or 127.0.0.1)")
    serve.add_argument("--port", type=int, default=None, help="TCP port (default: SENSORSIM_PORT or 8000)")
    serve.add_argument("--data-dir", default=None, help="where scenes are stored (default: SENSORSIM_DATA_DIR)")
    serve.add_argument("--workers", type=int, default=None, help="worker processes (default: SENSORSIM_WORKERS or 1)")
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = join_negative_values(list(sys.argv[1:] if argv is None else argv), ("--pose",))
    args = _parser().parse_args(argv)
    if args.command in ("scan", "run", "demo") or (args.command == "bench" and args.bench == "scan"):
        from sensorsim.allocator import tune_allocator

        tune_allocator()  # the server tunes its own processes when it starts (see sensorsim.allocator)
    try:
        if args.command in COMMANDS:
            return importlib.import_module(COMMANDS[args.command][0]).run(args)
        if args.command == "bench" and args.bench in BENCHES:
            return importlib.import_module(BENCHES[args.bench][0]).run(args)
        if args.command == "demo":
            from sensorsim.demo import run_demo

            return run_demo(threads=args.threads)
        if args.command == "bench" and args.bench == "speed":
            from sensorsim.bench.speed import run

            return run(args)
        if args.command == "serve":
            from pydantic import ValidationError

            from sensorsim.api.server import serve

            try:
                return serve(host=args.host, port=args.port, data_dir=args.data_dir, workers=args.workers)
            except ValidationError as error:
                problem = error.errors()[0]
                key = "SENSORSIM_" + str(problem["loc"][0]).upper() if problem.get("loc") else "settings"
                print(f"sensorsim: error: {key}: {problem['msg']}", file=sys.stderr)
                return 2
    except SensorsimError as error:
        print(f"sensorsim: error: {error}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # `sensorsim sensors | head`: the reader left; no traceback for that
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return 2


if __name__ == "__main__":
    sys.exit(main())
