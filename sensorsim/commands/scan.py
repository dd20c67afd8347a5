"""``sensorsim scan``: one scan of a mesh (or a built-in scene) by one sensor from one pose, to a file.

The file's extension picks what is written: a point cloud (.pcd .ply .las .npy .npz) or an image
(.exr: z-depth for a depth camera, the range image for a LiDAR). Everything given is checked
before the scene is loaded, so a typo costs nothing.
"""

from __future__ import annotations

import argparse
import time

from sensorsim.commands.arguments import name_list, numbers, positive_int, renamed, seed
from sensorsim.errors import InvalidInputError
from sensorsim.io.formats import CLOUD_FORMATS, IMAGE_FORMATS, FileFormat, of_path
from sensorsim.jobs.outputs import product_of, write_result
from sensorsim.jobs.scenes import check_scene_spec, open_scene
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.explain import reason_counts, summary
from sensorsim.sensors.materials import BUILTIN_MATERIALS, albedo, check_materials
from sensorsim.sensors.measure import optional_fields
from sensorsim.sensors.scan import records_per_beam, scan

#: options whose value may start with "-" (a negative coordinate)
NEGATIVE_VALUE_OPTIONS = ("--pose",)


def _extensions(formats: dict[str, FileFormat]) -> str:
    return " ".join(f.extension for f in formats.values())


def albedo_value(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be an albedo in [0, 1], got {text!r}") from None
    try:
        return albedo("--reflectivity", value)
    except InvalidInputError as error:
        raise argparse.ArgumentTypeError(error.message) from None


def material_map(text: str) -> dict[str, str]:
    """``"road=asphalt,sign=retroreflective_sheeting"`` -> {geometry name: material name}."""
    pairs: dict[str, str] = {}
    for part in name_list(text):
        name, equals, material = part.partition("=")
        if not equals or not name.strip() or not material.strip():
            raise argparse.ArgumentTypeError(f"must be GEOMETRY=MATERIAL pairs separated by commas, got {part!r}")
        pairs[name.strip()] = material.strip()
    return pairs


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--scene",
        required=True,
        metavar="MESH",
        help="mesh or scene file (any format trimesh reads), or builtin:street",
    )
    parser.add_argument(
        "--sensor",
        required=True,
        metavar="NAME|YAML",
        help="a preset name (see `sensorsim sensors`) or a sensor YAML file",
    )
    parser.add_argument(
        "--pose",
        required=True,
        type=numbers,
        metavar="x,y,z[,qx,qy,qz,qw]",
        help="sensor position (m) and orientation quaternion (ROS order x,y,z,w; default identity)",
    )
    parser.add_argument(
        "--out",
        required=True,
        metavar="FILE",
        help=f"output file: {_extensions(CLOUD_FORMATS)} (points) or {_extensions(IMAGE_FORMATS)} "
        "(depth / range image)",
    )
    parser.add_argument("--ideal", action="store_true", help="no noise, dropout or range quantisation (ground truth)")
    parser.add_argument("--seed", type=seed, default=0, help="seed of the random effects (default 0)")
    parser.add_argument(
        "--frame",
        choices=("sensor", "world"),
        default="sensor",
        help="coordinate frame of the points (default: sensor, at scan start)",
    )
    parser.add_argument(
        "--fields",
        type=name_list,
        default=[],
        metavar="NAME,...",
        help="optional fields / image channels: range, primitive_id, geometry_id, normal, "
        "incidence_deg, return_number, number_of_returns (images also intensity)",
    )
    parser.add_argument(
        "--reflectivity",
        type=albedo_value,
        default=None,
        metavar="R",
        help="albedo in [0, 1] of every surface no material describes (default 0.5)",
    )
    parser.add_argument(
        "--materials",
        type=material_map,
        default=None,
        metavar="GEOMETRY=MATERIAL,...",
        help="materials of geometries by name (built in: "
        + ", ".join(BUILTIN_MATERIALS)
        + "; default=NAME for the rest)",
    )
    parser.add_argument(
        "--explain",
        action="store_true",
        help="every beam gives its records (organized), with a reason code and the range, sigma, SNR and "
        "reflectivity computed for it; prints how many beams ended for each reason",
    )
    parser.add_argument(
        "--threads",
        type=positive_int,
        default=None,
        help="threads of every native stage: rays, cast, measurement, EXR compression (default: all cores)",
    )


def run(args: argparse.Namespace) -> int:
    product = product_of(args.out, "--out")
    if args.explain:
        file_format = of_path(args.out, key="--out")
        if product != "cloud" or not file_format.organized:
            raise InvalidInputError(
                "--explain",
                f"explains every beam's records, NaN points included: write a point cloud that holds them "
                f"({', '.join(f.extension for f in CLOUD_FORMATS.values() if f.organized)}), not {args.out!r}",
            )
    try:
        config = load_sensor(args.sensor)
    except InvalidInputError as error:
        raise renamed(error, "sensor", "--sensor") from None
    pose = Pose.from_values(args.pose, field="--pose")
    optional_fields(args.fields, key="--fields")
    check_scene_spec(args.scene, "--scene")
    try:
        check_materials(args.materials)
    except InvalidInputError as error:
        raise renamed(error, "materials", "--materials") from None

    started = time.perf_counter()
    scene = open_scene(args.scene, threads=args.threads, key="--scene")
    loaded = time.perf_counter()
    result = scan(
        scene,
        config,
        pose,
        frame=args.frame,
        fields=args.fields,
        ideal=args.ideal,
        seed=args.seed,
        threads=args.threads,
        reflectivity=args.reflectivity,
        materials=args.materials,
        products=(product,),
        explain=args.explain,
    )
    written = time.perf_counter()
    count = write_result(args.out, result, key="--out", threads=args.threads)
    done = time.perf_counter()
    what = "points" if product == "cloud" else "valid pixels"
    stages = ", ".join(f"{name} {seconds * 1e3:.1f} ms" for name, seconds in result.seconds.items())
    print(
        f"{config.name}: {count:,} {what} -> {args.out} (scene {1e3 * (loaded - started):.0f} ms, {stages}, "
        f"write {1e3 * (done - written):.1f} ms)"
    )
    if args.explain and result.cloud is not None:
        print("explain: " + summary(reason_counts(result.cloud["reason"], records_per_beam(config, args.ideal))))
    return 0
