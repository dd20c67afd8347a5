"""A scene's mesh for display, as binary glTF 2.0 (GLB): what ``GET /v1/scenes/{id}/mesh`` and
``sensorsim view --scene`` send to the viewer.

One glTF mesh per geometry of the scene, each with float32 ``POSITION`` and uint32 indices.
Positions are relative to an anchor (the bounds' centre, rounded to a metre) held as the
node's ``translation`` in double precision, so a scene far from the origin keeps its shape in
float32. The root node turns the scene's z up (REP 103) into glTF's y up, so any glTF viewer
shows it upright; sensorsim's viewer draws in the scene's own frame and reads the anchor.

Meshes of more than ``max_triangles`` triangles are decimated by vertex clustering (Rossignac
and Borrel, "Multi-resolution 3D approximations for rendering complex scenes", 1993): vertices
are merged per cell of a grid, the triangles that collapse dropped, and the cell is grown until
the count fits. ``asset.extras`` says what was sent: ``triangles`` (of the scene),
``triangles_shown``, ``decimated``, ``cell_m``.
"""

from __future__ import annotations

import json
import math
import struct
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sensorsim.errors import InvalidInputError

DEFAULT_MAX_TRIANGLES = 1_000_000
#: glTF constants: component types, buffer view targets, the triangles mode
_FLOAT, _UINT = 5126, 5125
_ARRAY_BUFFER, _ELEMENT_ARRAY_BUFFER = 34962, 34963
_TRIANGLES = 4
#: -90 degrees about x: (x, y, z) -> (x, z, -y), z up becomes y up
_Z_UP_TO_Y_UP = [-math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)]


@dataclass(frozen=True)
class DisplayMesh:
    """One geometry: (N, 3) float vertices, (M, 3) integer faces into them."""

    name: str
    vertices: np.ndarray
    faces: np.ndarray


def check_max_triangles(value: object, key: str = "max_triangles") -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise InvalidInputError(key, f"must be a whole number of at least 1, got {value!r}")
    return value


def _clean(mesh: DisplayMesh) -> tuple[np.ndarray, np.ndarray]:
    """float64 vertices and the faces whose three vertices exist and are finite."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(mesh.faces, dtype=np.int64).reshape(-1, 3)
    inside = ((faces >= 0) & (faces < len(vertices))).all(axis=1)
    faces = faces[inside]
    if len(faces):
        finite = np.asarray(np.isfinite(vertices).all(axis=1))
        faces = faces[finite[faces].all(axis=1)]
    return vertices, faces


def _cluster(vertices: np.ndarray, faces: np.ndarray, cell: float, low: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vertices merged per grid cell (their mean), faces renumbered, collapsed and repeated ones dropped."""
    used, inverse = np.unique(faces, return_inverse=True)
    keys = np.floor((vertices[used] - low) / cell).astype(np.int64)
    _, cluster_of, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    cluster_of = cluster_of.reshape(-1)
    merged = np.zeros((len(counts), 3))
    np.add.at(merged, cluster_of, vertices[used])
    merged /= counts[:, None]
    new_faces = cluster_of[inverse.reshape(-1)].reshape(-1, 3)
    keep = (
        (new_faces[:, 0] != new_faces[:, 1])
        & (new_faces[:, 1] != new_faces[:, 2])
        & (new_faces[:, 0] != new_faces[:, 2])
    )
    new_faces = new_faces[keep]
    if len(new_faces):
        # a triangle and its rotations are one; its mirror (other winding) is kept
        start = np.argmin(new_faces, axis=1)
        rows = np.arange(len(new_faces))[:, None]
        rolled = new_faces[rows, (start[:, None] + np.arange(3)) % 3]
        _, first = np.unique(rolled, axis=0, return_index=True)
        new_faces = new_faces[np.sort(first)]
    return merged, new_faces


def decimate(
    meshes: Sequence[DisplayMesh], max_triangles: int
) -> tuple[list[tuple[str, np.ndarray, np.ndarray]], int, float | None]:
    """(name, vertices, faces) per mesh with at most ``max_triangles`` triangles in all, the
    scene's triangle count, and the cell size used (None when nothing was decimated)."""
    cleaned = [(m.name, *_clean(m)) for m in meshes]
    total = sum(len(f) for _, _, f in cleaned)
    if total <= max_triangles:
        return [(n, v, f) for n, v, f in cleaned], total, None
    used = [v[np.unique(f)] for _, v, f in cleaned if len(f)]
    low = np.min([u.min(axis=0) for u in used], axis=0)
    high = np.max([u.max(axis=0) for u in used], axis=0)
    extent = high - low
    # a triangle count t spread over the bounding box's area suggests cells of sqrt(area / t)
    area = max(extent[0] * extent[1] + extent[1] * extent[2] + extent[0] * extent[2], 1e-12)
    cell = max(math.sqrt(2.0 * area / max_triangles), float(extent.max()) * 1e-6, 1e-9)
    while True:
        out = [(n, *_cluster(v, f, cell, low)) if len(f) else (n, v[:0], f) for n, v, f in cleaned]
        if sum(len(f) for _, _, f in out) <= max_triangles:
            return out, total, cell
        cell *= 1.5


def glb_bytes(meshes: Sequence[DisplayMesh], *, max_triangles: int = DEFAULT_MAX_TRIANGLES) -> bytes:
    """The GLB of ``meshes`` (see the module docstring); empty meshes are left out."""
    max_triangles = check_max_triangles(max_triangles)
    parts, total, cell = decimate(meshes, max_triangles)
    parts = [(n, v, f) for n, v, f in parts if len(f)]
    anchor = [0.0, 0.0, 0.0]
    if parts:
        low = np.min([v[np.unique(f)].min(axis=0) for _, v, f in parts], axis=0)
        high = np.max([v[np.unique(f)].max(axis=0) for _, v, f in parts], axis=0)
        anchor = [float(x) for x in np.round((low + high) / 2.0)]
    binary = bytearray()
    accessors: list[dict] = []
    views: list[dict] = []
    gltf_meshes: list[dict] = []
    nodes: list[dict] = [{"name": "z up to y up", "rotation": _Z_UP_TO_Y_UP, "children": []}]

    def add_view(data: bytes, target: int) -> int:
        views.append({"buffer": 0, "byteOffset": len(binary), "byteLength": len(data), "target": target})
        binary.extend(data)
        binary.extend(b"\0" * (-len(binary) % 4))
        return len(views) - 1

    for name, vertices, faces in parts:
        used, inverse = np.unique(faces, return_inverse=True)
        local = (vertices[used] - np.asarray(anchor)).astype("<f4")
        indices = inverse.reshape(-1).astype("<u4")
        accessors.append(
            {
                "bufferView": add_view(local.tobytes(), _ARRAY_BUFFER),
                "componentType": _FLOAT,
                "count": len(local),
                "type": "VEC3",
                "min": local.min(axis=0).astype(float).tolist(),
                "max": local.max(axis=0).astype(float).tolist(),
            }
        )
        accessors.append(
            {
                "bufferView": add_view(indices.tobytes(), _ELEMENT_ARRAY_BUFFER),
                "componentType": _UINT,
                "count": len(indices),
                "type": "SCALAR",
            }
        )
        gltf_meshes.append(
            {
                "name": name,
                "primitives": [
                    {"attributes": {"POSITION": len(accessors) - 2}, "indices": len(accessors) - 1, "mode": _TRIANGLES}
                ],
            }
        )
        nodes[0]["children"].append(len(nodes))
        nodes.append({"name": name, "mesh": len(gltf_meshes) - 1, "translation": anchor})
    shown = sum(len(f) for _, _, f in parts)
    document = {
        "asset": {
            "version": "2.0",
            "generator": "sensorsim",
            "extras": {"triangles": total, "triangles_shown": shown, "decimated": cell is not None, "cell_m": cell},
        },
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": nodes,
        "meshes": gltf_meshes,
        "accessors": accessors,
        "bufferViews": views,
    }
    if binary:
        document["buffers"] = [{"byteLength": len(binary)}]
    text = json.dumps(document, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), 0x4E4F534A) + text
    if binary:
        chunks += struct.pack("<II", len(binary), 0x004E4942) + bytes(binary)
    return struct.pack("<III", 0x46546C67, 2, 12 + len(chunks)) + chunks
