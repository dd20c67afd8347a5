"""The fuzz targets (issue 20, part 2): each takes bytes and must either succeed or raise one of
the errors its entry point promises; anything else (another exception, a crash of the native
core, a hang, a memory blow-up) is a finding. ``run.py`` drives them with atheris; the tests
(``test_fuzz_corpus.py``) replay every seed and every past finding through the same functions.
"""

from __future__ import annotations

import io
import struct
from collections.abc import Callable

import numpy as np
import yaml

from sensorsim.client import ApiError, decode_scan
from sensorsim.errors import InvalidInputError, LimitExceededError, UnsupportedMediaError
from sensorsim.geometry.loading import load_meshes
from sensorsim.geometry.scene import Scene
from sensorsim.jobs.model import load_job
from sensorsim.sensors.config import validate_sensor
from sensorsim.service import framing

#: what a file loader or a config promises to raise for bad input
_REFUSED = (InvalidInputError, LimitExceededError, UnsupportedMediaError)

MESH_TYPES = ("obj", "ply", "stl", "glb", "gltf")


def mesh(data: bytes) -> None:
    """A mesh file of any format (the first byte picks which), as an upload or ``--scene`` reads it."""
    if not data:
        return
    file_type = MESH_TYPES[data[0] % len(MESH_TYPES)]
    try:
        meshes = load_meshes(io.BytesIO(data[1:]), file_type=file_type)
    except _REFUSED:
        return
    try:  # what the loader returns, the core builds or refuses by name, as an upload does
        Scene.from_meshes(meshes, threads=1)
    except _REFUSED:
        return


def _yaml(data: bytes) -> object:
    return yaml.safe_load(data.decode("utf-8", errors="replace"))


def sensor_config(data: bytes) -> None:
    """A sensor config, parsed from YAML as ``--sensor FILE`` does, then validated."""
    try:
        document = _yaml(data)
    except yaml.YAMLError:
        return
    try:
        validate_sensor(document)
    except InvalidInputError:
        return


def job_file(data: bytes) -> None:
    """A job file's mapping (its paths left unresolved: a scene that does not exist is refused too)."""
    try:
        document = _yaml(data)
    except yaml.YAMLError:
        return
    if not isinstance(document, dict):
        return
    try:
        load_job(document, base_dir="/nonexistent-fuzz-base")
    except InvalidInputError:
        return


def frames(data: bytes) -> None:
    """A ``frames`` response body as a client receives it (from a broken or hostile server)."""
    try:
        decode_scan(framing.read_frames(io.BytesIO(data)))
    except ApiError:
        return


def native_scene(data: bytes) -> None:
    """The native ``Scene`` and ``cast_rays`` on arbitrary arrays: vertices, faces and rays from
    the bytes (NaN, infinities, huge and negative indices among them)."""
    if len(data) < 3:
        return
    n_vertices, n_faces, n_rays = (1 + b % 16 for b in data[:3])
    body = data[3:]
    vertices = _floats(body, 3 * n_vertices).reshape(-1, 3)
    faces = _ints(body[len(body) // 3 :], 3 * n_faces).reshape(-1, 3)
    rays = _floats(body[2 * len(body) // 3 :], 6 * n_rays).reshape(-1, 6)
    try:
        scene = Scene(vertices, faces, threads=1)
    except InvalidInputError:
        return
    try:
        hits = scene.cast_rays(rays[:, :3], rays[:, 3:], threads=1)
    except InvalidInputError:
        return
    assert hits.t_hit.shape == (len(rays),)


def _floats(data: bytes, count: int) -> np.ndarray:
    padded = (data + bytes(8 * count))[: 8 * count]
    return np.frombuffer(padded, dtype="<f8").astype(np.float64)


def _ints(data: bytes, count: int) -> np.ndarray:
    padded = (data + bytes(4 * count))[: 4 * count]
    return np.array(struct.unpack(f"<{count}i", padded), dtype=np.int64)


TARGETS: dict[str, Callable[[bytes], None]] = {
    "mesh": mesh,
    "sensor_config": sensor_config,
    "job_file": job_file,
    "frames": frames,
    "native_scene": native_scene,
}
