"""``sensorsim bench actors``: a street with moving cars, instanced, against the same triangles static.

The issue's case (16): ``--actors`` (default 100) instances of one car-like mesh driving along the
procedural street's lanes at 8..15 m/s, scanned by a spinning LiDAR (default an Ouster OS1-128)
from the street's sensor pose, each beam seeing every car where it is at the beam's firing time.
Against it: one static scene of the very same triangles, the street plus every car baked where it
is at the scan's start, scanned by the same sensor. Printed side by side: the casting time of a
whole scan (the scan's "cast" stage, best of ``--repeat`` after a warm-up), the ratio moving /
static, how many points lie on a car, and memory (the static scene's bytes against the street's
plus the one car mesh's plus the instances').

The target (issue 16) is a ratio of at most ``TARGET_RATIO``. The machine is shared and noisy:
read the ratio, not the absolute figures, and say that they were taken on a loaded machine.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from sensorsim.commands.arguments import positive_int, positive_int_list

SENSOR = "ouster_os1_128"
STREET_TRIANGLES = 300_000
QUICK_STREET_TRIANGLES = 20_000
#: moving / static casting time the issue asks for at most
TARGET_RATIO = 1.3


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--threads", type=positive_int_list, default=(1, 2), help="cast threads; a list measures each (default 1,2)"
    )
    parser.add_argument("--repeat", type=positive_int, default=5, help="timed scans, best kept (default 5)")
    parser.add_argument("--actors", type=positive_int, default=100, help="moving cars (default 100)")
    parser.add_argument("--sensor", default=SENSOR, help=f"preset or YAML (default {SENSOR})")
    parser.add_argument(
        "--quick", action="store_true", help=f"the {QUICK_STREET_TRIANGLES:,}-triangle street: a smoke run"
    )


def car_mesh() -> tuple[np.ndarray, np.ndarray]:
    """A car-like closed mesh in its own frame (x forward, z up, wheels on z = 0): a body and a
    cabin, rounded (subdivided boxes pulled towards ellipsoids), about 1.5k triangles."""
    import trimesh  # (the bench's only use of it)

    parts = []
    for size, centre, rounding in (((4.4, 1.8, 0.8), (0.0, 0.0, 0.65), 0.35), ((2.2, 1.6, 0.6), (-0.3, 0.0, 1.3), 0.5)):
        box = trimesh.creation.box(size).subdivide().subdivide().subdivide()
        half = np.array(size) / 2
        unit = box.vertices / half
        rounded = (1 - rounding) * unit + rounding * unit / np.linalg.norm(unit, axis=1, keepdims=True)
        parts.append((rounded * half + np.array(centre), box.faces))
    offsets = np.cumsum([0] + [v.shape[0] for v, _ in parts])
    vertices = np.concatenate([v for v, _ in parts])
    faces = np.concatenate([f + o for (_, f), o in zip(parts, offsets)])
    return vertices, faces


def traffic(count: int, seed: int = 0) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """``count`` cars in four lanes: (start position, velocity, yaw) each, spread along the street."""
    rng = np.random.default_rng(seed)
    lanes = np.array([-4.5, -1.5, 1.5, 4.5])
    cars = []
    for index in range(count):
        lane = lanes[index % 4]
        direction = 1.0 if lane > 0 else -1.0
        x = -95.0 + 190.0 * (index // 4 + rng.uniform(0.0, 0.6)) / max(1, (count + 3) // 4)
        speed = rng.uniform(8.0, 15.0)
        cars.append(
            (np.array([x, lane, 0.0]), np.array([direction * speed, 0.0, 0.0]), 0.0 if direction > 0 else np.pi)
        )
    return cars


def run(args: argparse.Namespace) -> int:
    from sensorsim.geometry.actors import Actor, ActorScene
    from sensorsim.geometry.scene import Scene
    from sensorsim.scenes import street
    from sensorsim.sensors.pose import Pose, Trajectory, rotate
    from sensorsim.sensors.scan import scan

    mesh = street(triangles_target=QUICK_STREET_TRIANGLES if args.quick else STREET_TRIANGLES, seed=0)
    car_vertices, car_faces = car_mesh()
    cars = traffic(args.actors)
    horizon = (-0.1, 0.3)  # covers a scan at 10 Hz or slower from t = 0
    actors = []
    copies = []
    for position, velocity, yaw in cars:
        q = np.array([0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)])
        trajectory = Trajectory.from_arrays(list(horizon), [position + velocity * t for t in horizon], [q, q])
        actors.append(Actor(0, trajectory))
        copies.append((rotate(q, car_vertices) + position, car_faces))
    pose = Pose(mesh.sensor_origin)
    print(
        f"street {len(mesh.faces):,} triangles, {len(cars)} cars of {len(car_faces):,} triangles "
        f"({len(cars) * len(car_faces):,} in all), sensor {args.sensor}; figures from a shared, loaded machine"
    )
    for threads in args.threads:
        start = time.perf_counter()
        moving = ActorScene([(mesh.vertices, mesh.faces)], [(car_vertices, car_faces)], actors, threads=threads)
        built_moving = time.perf_counter() - start
        start = time.perf_counter()
        static = Scene.from_meshes([(mesh.vertices, mesh.faces), *copies], threads=threads)
        built_static = time.perf_counter() - start
        figures = {}
        for name, scene in (("static", static), ("moving", moving)):
            best = np.inf
            cloud = None
            for repeat in range(args.repeat + 1):
                result = scan(scene, args.sensor, pose, ideal=True, threads=threads, fields=["geometry_id"])
                if repeat:  # the first is the warm-up
                    best = min(best, result.seconds["cast"])
                cloud = result.cloud
            assert cloud is not None
            figures[name] = (best, int(np.count_nonzero(cloud["geometry_id"] >= 1)), result.beams.ray_count)
        stats = moving.stats
        static_bytes = static.stats["bytes"]
        moving_bytes = (
            stats["bytes_static"] + stats["bytes_meshes"] + stats["moving_actors"] * stats["bytes_per_instance"]
        )
        print(f"threads {threads}: {figures['static'][2]:,} beams a scan")
        rows = (("static", static_bytes, built_static), ("moving", moving_bytes, built_moving))
        for name, size, built in rows:
            seconds, on_cars, rays = figures[name]
            print(
                f"  {name:7s} {seconds * 1e3:8.1f} ms  {rays / seconds / 1e6:6.2f} Mrays/s  points on cars "
                f"{on_cars:,}  build {built * 1e3:.0f} ms  {size / 2**20:.1f} MiB"
            )
        ratio = figures["moving"][0] / figures["static"][0]
        print(
            f"  ratio moving / static {ratio:.2f} (target <= {TARGET_RATIO}), memory {moving_bytes / static_bytes:.2f}"
        )
    return 0
