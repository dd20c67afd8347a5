"""Where a scan's scene comes from: a mesh file, or ``builtin:NAME`` for a generated scene.

``builtin:street`` is the seeded procedural street canyon at its demo size (``street(20_000)``,
the scene of ``sensorsim demo``), so a job on it runs on a fresh machine with nothing downloaded;
``builtin:terrain`` is the hilly heightfield at 100k triangles.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.scene import Scene
from sensorsim.scenes import SCENES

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


def open_scene(spec: str, *, threads: int | None = None, key: str = "scene") -> Scene:
    """The :class:`~sensorsim.geometry.scene.Scene` of ``spec`` (a path or ``builtin:NAME``).

    Every problem (unknown builtin, missing or unreadable file) is an InvalidInputError naming ``key``.
    """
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
