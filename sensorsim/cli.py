"""The ``sensorsim`` command line: parses arguments, hands off to one module per subcommand."""

from __future__ import annotations

import argparse
import sys

from sensorsim.errors import SensorsimError


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sensorsim", description="LiDAR and depth-sensor simulation")
    commands = parser.add_subparsers(dest="command", required=True)

    demo = commands.add_parser("demo", help="cast a demo LiDAR scan over the built-in street scene")
    demo.add_argument("--threads", type=int, default=None, help="worker threads (default: all cores)")

    bench = commands.add_parser("bench", help="benchmark programs (print figures, side by side)")
    benches = bench.add_subparsers(dest="bench", required=True)
    speed = benches.add_parser("speed", help="Mrays/s, build time and bytes/triangle against Embree anchors")
    from sensorsim.bench.speed import add_arguments

    add_arguments(speed)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.command == "demo":
            from sensorsim.demo import run_demo

            return run_demo(threads=args.threads)
        if args.command == "bench" and args.bench == "speed":
            from sensorsim.bench.speed import run

            return run(args)
    except SensorsimError as error:
        print(f"sensorsim: error: {error}", file=sys.stderr)
        return 2
    return 2


if __name__ == "__main__":
    sys.exit(main())
