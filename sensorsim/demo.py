"""The README's main job: a LiDAR sweep over the built-in street scene, with what it measured.

Nothing is read from disk or the network: the scene is generated (seeded), the sweep is a
32-channel, 1024-column turn from the scene's suggested roof-mounted pose. (The sensor models
of configs/sensors replace this fixed sweep once they exist.)
"""

from __future__ import annotations

import time

import numpy as np

from sensorsim.bench.rays import lidar_sweep
from sensorsim.geometry.scene import Scene, default_threads
from sensorsim.scenes import street


def run_demo(threads: int | None = None) -> int:
    threads = threads or default_threads()
    mesh = street(triangles_target=20_000, seed=0)
    scene = Scene(mesh.vertices, mesh.faces, threads=threads)
    stats = scene.stats
    origins, directions = lidar_sweep(
        mesh.sensor_origin, channels=32, columns=1024, fov_up_deg=15.0, fov_down_deg=-25.0
    )
    start = time.perf_counter()
    hits = scene.cast_rays(origins, directions, threads=threads)
    seconds = time.perf_counter() - start
    ranges = hits.t_hit[hits.hit]
    points = origins[hits.hit] + directions[hits.hit] * ranges[:, None]
    print("sensorsim demo: 32-channel LiDAR sweep over the built-in street scene")
    print(
        f"  scene      {stats['triangles_kept']} triangles, {stats['nodes']} BVH nodes, "
        f"{stats['bytes_per_triangle']:.1f} bytes/triangle, built in {stats['build_seconds'] * 1e3:.1f} ms"
    )
    print(
        f"  sensor at  ({', '.join(f'{c:.2f}' for c in mesh.sensor_origin)}) m, {len(origins)} beams, {threads} threads"
    )
    print(f"  returns    {len(ranges)} of {len(origins)} beams ({100.0 * len(ranges) / len(origins):.1f}%)")
    if len(ranges):
        print(f"  range      min {ranges.min():.2f} m, median {np.median(ranges):.2f} m, max {ranges.max():.2f} m")
        lo, hi = points.min(axis=0), points.max(axis=0)
        print(
            f"  points in  x [{lo[0]:.1f}, {hi[0]:.1f}]  y [{lo[1]:.1f}, {hi[1]:.1f}]  z [{lo[2]:.1f}, {hi[2]:.1f}] m"
        )
    print(f"  cast       {seconds * 1e3:.2f} ms ({len(origins) / seconds / 1e6:.2f} Mrays/s)")
    return 0
