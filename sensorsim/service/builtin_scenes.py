"""Built-in scenes in the store, so that every route takes them by id as it takes an upload.

``builtin:street`` and ``builtin:terrain`` are the generated scenes of the command line and of
jobs (``sensorsim.jobs.scenes``: seed 0, the same size everywhere). Stored on request, each is
written as binary PLY and committed through the store like any upload. The generator and the
writer are deterministic, so the bytes and hence the id are the same every time, and storing
one again answers the record already there.
"""

from __future__ import annotations

import functools

import numpy as np

from sensorsim.errors import NotFoundError
from sensorsim.jobs.scenes import BUILTIN_PREFIX, BUILTIN_SCENES
from sensorsim.scenes import SCENES
from sensorsim.service.store import SceneRecord, SceneStore

__all__ = ["BUILTIN_NAMES", "builtin_ply", "store_builtin"]

BUILTIN_NAMES = tuple(BUILTIN_SCENES)


def _check(name: object) -> str:
    if not isinstance(name, str) or name not in BUILTIN_SCENES:
        known = ", ".join(BUILTIN_NAMES)
        raise NotFoundError("name", f"no built-in scene {name!r}; known: {known}")
    return name


@functools.lru_cache(maxsize=len(BUILTIN_SCENES))
def builtin_ply(name: str) -> bytes:
    """The binary little-endian PLY of built-in scene ``name`` (float64 vertices, int32 faces)."""
    name = _check(name)
    mesh = SCENES[name](BUILTIN_SCENES[name], 0)
    vertices = np.ascontiguousarray(mesh.vertices, dtype="<f8")
    faces = np.asarray(mesh.faces, dtype="<i4")
    header = "\n".join(
        [
            "ply",
            "format binary_little_endian 1.0",
            f"comment sensorsim {BUILTIN_PREFIX}{name} (seed 0, {BUILTIN_SCENES[name]} triangles targeted)",
            f"element vertex {len(vertices)}",
            "property double x",
            "property double y",
            "property double z",
            f"element face {len(faces)}",
            "property list uchar int vertex_indices",
            "end_header",
            "",
        ]
    ).encode("ascii")
    rows = np.empty(len(faces), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    rows["n"] = 3
    rows["v"] = faces
    return header + vertices.tobytes() + rows.tobytes()


def store_builtin(store: SceneStore, name: object) -> tuple[SceneRecord, bool]:
    """(record, created) of built-in scene ``name`` in ``store``; NotFoundError (field ``name``)
    for an unknown name. Blocking (generates, parses, builds): call it off the event loop."""
    name = _check(name)
    data = builtin_ply(name)
    upload = store.begin_upload(f"{name}.ply")
    with upload:
        upload.write(data)
        return store.commit(upload)
