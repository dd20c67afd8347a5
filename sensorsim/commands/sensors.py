"""``sensorsim sensors``: the sensor presets, one line each (name, kind, rays per scan, rate, range)."""

from __future__ import annotations

import argparse
import sys

from sensorsim.errors import InvalidInputError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--names", action="store_true", help="print only the preset names")


def describe(config) -> tuple[str, str, str]:
    """(kind, geometry, limits) of a config, for the listing."""
    from sensorsim.sensors import DepthCameraConfig, PatternLidarConfig, SpinningLidarConfig

    if isinstance(config, SpinningLidarConfig):
        rows, columns = config.shape
        return ("spinning_lidar", f"{rows} ch x {columns} col @ {config.rotation_hz:g} Hz",
                f"{config.range_min_m:g}-{config.range_max_m:g} m")
    if isinstance(config, PatternLidarConfig):
        kind = config.pattern.kind
        rows, columns = config.shape
        shape = f"{columns} pts" if kind == "rosette" else f"{rows} x {columns}"
        return (f"pattern_lidar/{kind}", f"{shape} in {config.scan_duration_s:g} s",
                f"{config.range_min_m:g}-{config.range_max_m:g} m")
    if isinstance(config, DepthCameraConfig):
        fx = config.intrinsics[0]
        return ("depth_camera", f"{config.width_px} x {config.height_px} px, fx {fx:.1f}",
                f"{config.depth_min_m:g}-{config.depth_max_m:g} m")
    return (type(config).__name__, "", "")


def run(args: argparse.Namespace) -> int:
    from sensorsim.sensors import list_presets, load_sensor, presets_dir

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
        kind, geometry, limits = describe(config)
        rows.append((name, kind, geometry, limits, f"{config.ray_count:,} rays"))
    header = ("preset", "type", "beams", "range", "per scan")
    widths = [max(len(str(row[i])) for row in [header, *rows]) for i in range(len(header))]
    for row in [header, *rows]:
        print("  ".join(str(cell).ljust(width) for cell, width in zip(row, widths)).rstrip())
    print(f"\n{len(names)} presets in {presets_dir()}; use --sensor NAME, or --sensor FILE.yaml for your own",
          file=sys.stderr)
    return 0
