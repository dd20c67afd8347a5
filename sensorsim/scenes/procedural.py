"""The result of a procedural scene generator: one triangle mesh plus a natural sensor pose."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class ProceduralMesh:
    """A generated scene as one triangle mesh.

    vertices : (N, 3) float64, metres, z up.
    faces : (M, 3) int32 indices into ``vertices``; counter-clockwise seen from outside, so
        ``(B - A) x (C - A)`` points out of closed parts and up on open ground.
    sensor_origin : (3,) float64, a sensible place for a LiDAR or camera in this scene.
    look_at : (3,) float64, a sensible point for a camera at ``sensor_origin`` to look at.
    parts : name -> number of triangles of that kind, in face order (for reports).

    Unpacks like a pair: ``vertices, faces = street()``; it also has the ``vertices`` and
    ``faces`` attributes that ``Scene.from_meshes`` and trimesh look for.
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    sensor_origin: np.ndarray
    look_at: np.ndarray
    parts: dict = field(default_factory=dict)

    def __iter__(self) -> Iterator[np.ndarray]:
        yield self.vertices
        yield self.faces

    @property
    def triangle_count(self) -> int:
        return int(self.faces.shape[0])

    @property
    def bounds(self) -> np.ndarray:
        """(2, 3) float64: the lower and upper corner of the vertices' axis-aligned box."""
        return np.stack([self.vertices.min(axis=0), self.vertices.max(axis=0)])


class MeshAssembly:
    """Collects solids and sheets into one vertex and face array, counting triangles per kind."""

    def __init__(self) -> None:
        self._parts: list[tuple[str, np.ndarray, np.ndarray]] = []  # kind, vertices, local faces

    def add(self, kind: str, vertices: np.ndarray, faces: np.ndarray) -> None:
        """Append one part; ``faces`` index into its own ``vertices``."""
        self._parts.append((kind, np.asarray(vertices, dtype=np.float64), np.asarray(faces, dtype=np.int64)))

    def extend(self, other: MeshAssembly) -> None:
        """Append every part of ``other``, in its order."""
        self._parts.extend(other._parts)

    @property
    def triangle_count(self) -> int:
        return sum(faces.shape[0] for _, _, faces in self._parts)

    def arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """``(vertices (N, 3) float64, faces (M, 3) int64)`` of all parts, faces offset to match."""
        if not self._parts:
            return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
        counts = np.array([vertices.shape[0] for _, vertices, _ in self._parts])
        offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
        vertices = np.concatenate([v for _, v, _ in self._parts])
        faces = np.concatenate([f + offset for (_, _, f), offset in zip(self._parts, offsets)])
        return vertices, faces

    def finish(self, name: str, sensor_origin, look_at) -> ProceduralMesh:
        vertices, faces = self.arrays()
        if vertices.shape[0] >= 2**31:
            raise ValueError(f"{name}: {vertices.shape[0]} vertices do not fit int32 face indices")
        parts: dict[str, int] = {}
        for kind, _, f in self._parts:
            parts[kind] = parts.get(kind, 0) + int(f.shape[0])
        return ProceduralMesh(
            name=name,
            vertices=np.ascontiguousarray(vertices),
            faces=np.ascontiguousarray(faces, dtype=np.int32),
            sensor_origin=np.asarray(sensor_origin, dtype=np.float64),
            look_at=np.asarray(look_at, dtype=np.float64),
            parts=parts,
        )
