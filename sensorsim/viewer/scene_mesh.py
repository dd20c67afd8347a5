"""A mesh file's, or a stored scene's, display GLB (:mod:`sensorsim.viewer.glb`)."""

from __future__ import annotations

import os

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.loading import load_meshes
from sensorsim.jobs.scenes import BUILTIN_PREFIX, BUILTIN_SCENES
from sensorsim.scenes import SCENES
from sensorsim.service.store import SceneStore
from sensorsim.viewer.glb import DEFAULT_MAX_TRIANGLES, DisplayMesh, glb_bytes

MESH_MEDIA_TYPE = "model/gltf-binary"


def mesh_file_glb(
    source: str | os.PathLike[str], *, file_type: str | None = None, max_triangles: int = DEFAULT_MAX_TRIANGLES
) -> bytes:
    """The GLB of a mesh file (any format the loader reads) or of ``builtin:NAME``."""
    text = os.fspath(source)
    if text.startswith(BUILTIN_PREFIX):
        name = text[len(BUILTIN_PREFIX) :]
        if name not in BUILTIN_SCENES:
            raise InvalidInputError("scene", f"unknown built-in scene {text!r}; known: {', '.join(BUILTIN_SCENES)}")
        mesh = SCENES[name](BUILTIN_SCENES[name], 0)
        return glb_bytes([DisplayMesh(name, mesh.vertices, mesh.faces)], max_triangles=max_triangles)
    meshes = load_meshes(source, file_type=file_type)
    return glb_bytes([DisplayMesh(m.name, m.vertices, m.faces) for m in meshes], max_triangles=max_triangles)


def stored_scene_glb(store: SceneStore, scene_id: object, *, max_triangles: int = DEFAULT_MAX_TRIANGLES) -> bytes:
    """The GLB of a stored scene: InvalidInputError for a malformed id, NotFoundError for an
    unknown one. Blocking (reads and parses the mesh): call it off the event loop."""
    record = store.get(scene_id)
    # the store's own path of the mesh (it has no public accessor for it)
    path = store._mesh_path(record.id, record.format)
    return mesh_file_glb(path, file_type=record.format, max_triangles=max_triangles)
