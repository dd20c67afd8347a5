"""``sensorsim sensors``: the sensor presets, one line each (name, kind, rays per scan, rate, range)."""

from __future__ import annotations

import argparse
import sys

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import list_presets, load_sensor, presets_dir
from sensorsim.sensors.sensor_models import sensor_model


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--names", action="store_true", help="print only the preset names")


def run(args: argparse.Namespace) -> int:
    names = list_presets()
    if not names:
        raise InvalidInputError("presets", f"no sensor presets found in {presets_dir()}")
    if args.names:
        print("\n".join(names))
        return 0
    rows = []
    for name in names:
        try:
            config = load_sensor(name)
        except InvalidInputError as error:
            rows.append((name, "INVALID", str(error), "", ""))
            continue
        model = sensor_model(config)
        kind, geometry, limits = model.summary()
        rows.append((name, kind, geometry, limits, f"{model.ray_count:,} rays"))
    header = ("preset", "type", "beams", "range", "per scan")
    widths = [max(len(str(row[i])) for row in [header, *rows]) for i in range(len(header))]
    for row in [header, *rows]:
        print("  ".join(str(cell).ljust(width) for cell, width in zip(row, widths)).rstrip())
    print(
        f"\n{len(names)} presets in {presets_dir()}; use --sensor NAME, or --sensor FILE.yaml for your own",
        file=sys.stderr,
    )
    return 0
