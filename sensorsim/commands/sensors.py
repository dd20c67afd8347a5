"""``sensorsim sensors``: the sensor presets, one line each (name, kind, rays per scan, rate, range);
``sensorsim sensors import FILE [-o OUT.yaml]``: a vendor calibration (or any sensor file) as the
equivalent sensorsim YAML config, which loads back to the same config."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import yaml

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import list_presets, load_sensor, presets_dir
from sensorsim.sensors.sensor_models import sensor_model


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--names", action="store_true", help="print only the preset names")
    commands = parser.add_subparsers(dest="sensors_command", metavar="import")
    imported = commands.add_parser(
        "import",
        help="write a vendor calibration (Ouster metadata JSON, Velodyne db.yaml, Hesai CSV) as a sensor YAML",
    )
    imported.add_argument("file", metavar="FILE", help="the calibration file (or any sensor file)")
    imported.add_argument("-o", "--out", metavar="OUT.yaml", help="where to write it (default: standard output)")


def run(args: argparse.Namespace) -> int:
    if getattr(args, "sensors_command", None) == "import":
        return import_sensor(args)
    return list_sensors(args)


def sensor_yaml(spec: str | Path) -> str:
    """The YAML text of the sensor config that ``spec`` (a file: a config or a vendor calibration)
    loads to: every key written out, so that it loads back to an equal config."""
    path = Path(spec)
    config = load_sensor(path)
    header = f"# sensorsim sensor config imported from {path.name} by `sensorsim sensors import`\n"
    return header + yaml.safe_dump(config.model_dump(mode="json", exclude_none=True), sort_keys=False, width=100)


def import_sensor(args: argparse.Namespace) -> int:
    text = sensor_yaml(args.file)
    if args.out is None:
        sys.stdout.write(text)
        return 0
    out = Path(args.out)
    if not out.name.lower().endswith((".yaml", ".yml")):
        raise InvalidInputError("out", f"must be a .yaml or .yml file, got {args.out!r}")
    try:
        partial = out.with_name(out.name + ".partial")
        partial.write_text(text, encoding="utf-8")
        partial.replace(out)  # whole or not at all
    except OSError as error:
        raise InvalidInputError("out", f"cannot write {out}: {error.strerror or error}") from None
    print(f"wrote {out}", file=sys.stderr)
    return 0


def list_sensors(args: argparse.Namespace) -> int:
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
        f"\n{len(names)} presets in {presets_dir()}; use --sensor NAME, or --sensor FILE (a sensor YAML or a "
        "vendor calibration; `sensorsim sensors import FILE` writes one as YAML)",
        file=sys.stderr,
    )
    return 0
