"""Where a scan's scene comes from: a mesh file, or ``builtin:NAME`` for a generated scene.

``builtin:street`` is the seeded procedural street canyon at its demo size (``street(20_000)``,
the scene of ``sensorsim demo``), so a job on it runs on a fresh machine with nothing downloaded;
``builtin:terrain`` is the hilly heightfield at 100k triangles.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.actors import Actor, ActorScene
from sensorsim.geometry.loading import load_meshes
from sensorsim.geometry.scene import Scene
from sensorsim.scenes import SCENES
from sensorsim.sensors.pose import Pose

BUILTIN_PREFIX = "builtin:"
#: builtin scene name -> triangles_target (seed 0)
BUILTIN_SCENES = {"street": 20_000, "terrain": 100_000}


def scene_path(spec: str, base_dir: Path | None = None) -> str:
    """``spec`` as given for a builtin scene; a mesh path made absolute against ``base_dir`` if relative."""
    if spec.startswith(BUILTIN_PREFIX) or base_dir is None or Path(spec).is_absolute():
        return spec
    return str(base_dir / spec)


def check_scene_spec(spec: Any, key: str = "scene") -> None:
    """Raises InvalidInputError naming ``key`` for an unknown builtin or a mesh file that is not there."""
    if not isinstance(spec, str) or not spec:
        raise InvalidInputError(key, f"must be a mesh file path or builtin:NAME, got {spec!r}")
    if spec.startswith(BUILTIN_PREFIX):
        name = spec[len(BUILTIN_PREFIX) :]
        if name not in BUILTIN_SCENES:
            known = ", ".join(BUILTIN_PREFIX + n for n in BUILTIN_SCENES)
            raise InvalidInputError(key, f"unknown built-in scene {spec!r}; known: {known}")
        return
    path = Path(spec)
    if not path.is_file():
        raise InvalidInputError(key, f"no such mesh file: {spec}")


def open_scene(
    spec: str, *, threads: int | None = None, key: str = "scene", actors: Sequence[Any] = ()
) -> Scene | ActorScene:
    """The :class:`~sensorsim.geometry.scene.Scene` of ``spec`` (a path or ``builtin:NAME``), or
    with ``actors`` (``sensorsim.jobs.model.JobActor``: name, source, motion, key) the
    :class:`~sensorsim.geometry.actors.ActorScene` of that static scene and those actors, each
    distinct source loaded once.

    Every problem (unknown builtin, missing or unreadable file) is an InvalidInputError naming ``key``
    (an actor's: ``actors[i].mesh``).
    """
    if not actors:
        check_scene_spec(spec, key)
        if spec.startswith(BUILTIN_PREFIX):
            name = spec[len(BUILTIN_PREFIX) :]
            mesh = SCENES[name](BUILTIN_SCENES[name], 0)
            scene = Scene(mesh.vertices, mesh.faces, threads=threads)
            scene.geometry_names = [name]
            return scene
        try:
            return Scene.from_file(spec, threads=threads)
        except InvalidInputError as error:
            raise InvalidInputError(key, error.message) from None
    static, names = _meshes(spec, key)
    sources: dict[str, int] = {}
    meshes: list[tuple[np.ndarray, np.ndarray]] = []
    placed: list[Actor] = []
    for actor in actors:
        if actor.source not in sources:
            parts, _ = _meshes(actor.source, actor.key)
            sources[actor.source] = len(meshes)
            meshes.append(_joined(parts))
        motion = actor.motion
        if isinstance(motion, Pose):  # standing still: static geometry
            p, q = motion.position, motion.orientation
            position = (float(p[0]), float(p[1]), float(p[2]))
            orientation = (float(q[0]), float(q[1]), float(q[2]), float(q[3]))
            placed.append(Actor(sources[actor.source], None, position, orientation, name=actor.name, key=actor.key))
        else:
            placed.append(Actor(sources[actor.source], motion, name=actor.name, key=actor.key))
    return ActorScene(static, meshes, placed, static_names=names, threads=threads)


def _meshes(spec: str, key: str) -> tuple[list[tuple[np.ndarray, np.ndarray]], list[str]]:
    """The meshes of ``spec`` (a path or ``builtin:NAME``) and their names."""
    check_scene_spec(spec, key)
    if spec.startswith(BUILTIN_PREFIX):
        name = spec[len(BUILTIN_PREFIX) :]
        mesh = SCENES[name](BUILTIN_SCENES[name], 0)
        return [(np.asarray(mesh.vertices), np.asarray(mesh.faces))], [name]
    try:
        loaded = load_meshes(spec)
    except InvalidInputError as error:
        raise InvalidInputError(key, error.message) from None
    return [(np.asarray(m.vertices), np.asarray(m.faces)) for m in loaded], [m.name for m in loaded]


def _joined(parts: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """Several meshes as one (an actor is one geometry, whatever its file holds)."""
    offsets = np.cumsum([0] + [v.shape[0] for v, _ in parts])
    vertices = np.concatenate([np.asarray(v, dtype=np.float64).reshape(-1, 3) for v, _ in parts])
    faces = np.concatenate([np.asarray(f, dtype=np.int64).reshape(-1, 3) + o for (_, f), o in zip(parts, offsets)])
    return vertices, faces
