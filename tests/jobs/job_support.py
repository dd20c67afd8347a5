"""Small jobs on the built-in street for the job tests: a 16-channel LiDAR and a tiny depth camera."""

from __future__ import annotations

import hashlib
from pathlib import Path

from sensorsim.jobs import Job, load_job

SPIN16 = {
    "type": "spinning_lidar",
    "name": "spin16",
    "rotation_hz": 10.0,
    "columns_per_rotation": 400,
    "range_min_m": 0.3,
    "range_max_m": 80.0,
    "range_noise_sigma_m": 0.02,
    "dropout_probability": 0.05,
    "channels": [{"elevation_deg": -15.0 + 2.0 * i} for i in range(16)],
}
CAMERA = {
    "type": "depth_camera",
    "name": "cam",
    "width_px": 64,
    "height_px": 48,
    "hfov_deg": 80.0,
    "depth_min_m": 0.2,
    "depth_max_m": 20.0,
    "axial_noise_c2_per_m": 0.002,
}


def job_spec(output: str = "out", frames: int = 4, lidar: dict | None = None, **changes: object) -> dict:
    """A job of ``frames`` frames per sensor along the street, files under ``output`` (a folder or URL)."""
    spec: dict = {
        "scene": "builtin:street",
        "sensors": [
            {"sensor": lidar or SPIN16, "output": output + "/{sensor}_{frame:03d}.pcd"},
            {"sensor": CAMERA, "output": output + "/{sensor}_{frame:03d}.exr"},
        ],
        "trajectory": {
            "poses": [{"time_s": 0.0, "position": [-3.0, -2.2, 1.97]}, {"time_s": 2.0, "position": [3.0, -2.2, 1.97]}],
            "frame_period_s": 0.1,
            "max_frames": frames,
        },
        "seed": 3,
        "fields": ["range"],
    }
    spec.update(changes)
    return spec


def make_job(folder: Path, **kwargs: object) -> Job:
    return load_job(job_spec(**kwargs), base_dir=folder)  # type: ignore[arg-type]


def digests(folder: Path) -> dict[str, str]:
    """sha256 of every file under ``folder``, by path relative to it."""
    return {
        str(path.relative_to(folder)): hashlib.sha256(path.read_bytes()).hexdigest()
        for path in sorted(folder.rglob("*"))
        if path.is_file()
    }
