"""Reading mesh and scene files into plain arrays, through trimesh.

``load_meshes`` returns one :class:`LoadedMesh` per triangle mesh in a file, with the scene
graph's transforms baked into the vertices (in float64). It is the only place that knows how
trimesh's loaders behave; everything after it sees ``(vertices, faces, name)``.

What callers can rely on:

- **Faces are the file's faces, in the file's order.** Meshes are loaded with ``process=False``
  (no vertex merging, no removal of degenerate or duplicate faces, no reordering), so primitive
  id ``i`` of a mesh is triangle ``i`` of that mesh as written. Vertex indices may be
  renumbered (an OBJ vertex used with two texture coordinates becomes two vertices, unused
  vertices are dropped), but ``vertices[faces]`` is the file's triangles in the file's order.
  A node transform is applied to the vertices only: faces keep the file's winding even under
  a mirroring transform (trimesh's own ``Scene.dump`` would flip them).
- **Polygon faces** (quads and larger) are triangulated by trimesh, and its numbering is not
  "in place": in a file whose faces are all quads, quad ``k`` of ``n`` becomes triangles ``k``
  and ``n + k``; in a PLY or OFF file mixing triangles and polygons the triangles come first,
  then the quads, then larger polygons; in an OBJ mixing them each polygon's fan stays in place.
- **One LoadedMesh per mesh instance**, in a stable order: OBJ ``o`` objects in the order their
  first face appears in the file (faces before any ``o`` come first; ``g`` groups and
  ``usemtl`` changes do not split); for scene formats (glTF/GLB, ...) the order of the file's
  meshes (and glTF primitives), and for a mesh placed by several nodes, those nodes by name.
- **Names** are the file's names: the OBJ object name, the glTF mesh name (trimesh makes
  repeated names unique with a ``_1`` suffix), the file name for single-mesh formats. A mesh
  placed by several nodes gets ``"<node>/<mesh>"`` for each placement.
- **Surfaces** (:class:`~sensorsim.geometry.surfaces.FileSurface`, ``LoadedMesh.surface``): a
  glTF mesh's material name and its ``extras.sensorsim`` mapping (trimesh merges mesh extras
  into the mesh's metadata); a per-face albedo from a ``_REFLECTIVITY`` vertex attribute (glTF,
  averaged over each face's three vertices) or a PLY face property ``reflectivity`` (a PLY of
  triangles only: trimesh renumbers triangulated polygons). Per-face values must be finite and
  in [0, 1]. The sensor layer turns these into reflectivity at its wavelength
  (:mod:`sensorsim.sensors.materials`).
- Point clouds, paths and empty meshes inside a scene that also has triangle meshes are left
  out; a file with no triangles at all is an error.

Every failure (missing file, unknown extension, empty or unparseable bytes, a file with only
points or lines) raises :class:`~sensorsim.errors.InvalidInputError` with field ``"path"``
(a file path was given) or ``"file"`` (bytes or a file object), or ``"file_type"``.
"""

from __future__ import annotations

import io
import os
import re
from dataclasses import dataclass
from typing import Any, cast

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.surfaces import FileSurface

__all__ = ["LoadedMesh", "load_meshes", "readable_formats"]

# multi-part extensions trimesh knows about
_COMPOUND_EXTENSIONS = ("tar.gz", "tar.bz2")


@dataclass(frozen=True)
class LoadedMesh:
    """One triangle mesh from a file, in the file's (world) frame.

    name : the mesh's name in the file.
    vertices : (N, 3) float64, read-only, node transforms applied.
    faces : (M, 3) int64, read-only, the file's triangles in the file's order.
    surface : what the file says about its surface, None when nothing.
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    surface: FileSurface | None = None

    def __repr__(self) -> str:
        return f"LoadedMesh(name={self.name!r}, vertices={len(self.vertices)}, faces={len(self.faces)})"


def readable_formats() -> set[str]:
    """File types (extensions, lower case) this installation can read."""
    import trimesh

    return set(trimesh.available_formats())


def load_meshes(source: Any, file_type: str | None = None) -> list[LoadedMesh]:
    """Read every triangle mesh in a file.

    source : a file path (``str`` or ``os.PathLike``), ``bytes``, or a binary file object
        (anything with ``read()``, e.g. an HTTP upload).
    file_type : the format (``"obj"``, ``"glb"``, ``".ply"``...); required for bytes and file
        objects, taken from the extension for a path when not given.

    Returns a non-empty list of :class:`LoadedMesh` (see the module docstring for order, names
    and the face-order guarantee). Raises :class:`InvalidInputError` on anything unreadable.
    """
    import trimesh

    field, label, data, resolver, file_type = _read_source(source, file_type)
    if not data or data.isspace():
        raise InvalidInputError(field, f"{label} is empty")

    options: dict[str, Any] = {"file_type": file_type, "process": False}
    if file_type == "obj":
        # one mesh per `o` object, faces in file order: without split_objects trimesh merges
        # every object into one mesh, and group_material would regroup faces by material
        options.update(split_objects=True, split_groups=False, group_material=False, skip_materials=True)
    elif file_type in ("gltf", "glb"):
        # materials are read for their names (a LiDAR's reflectivity by material, see module docstring)
        options.update(skip_materials=False, merge_primitives=False)
    elif file_type == "ply":
        options.update(skip_materials=True, fix_texture=False)
    if resolver is not None:
        options["resolver"] = resolver

    try:
        scene = trimesh.load_scene(io.BytesIO(data), **options)
    except InvalidInputError:
        raise
    except Exception as error:  # a parser failing on bad bytes raises anything at all
        raise InvalidInputError(
            field, f"cannot read {label} as {file_type!r}: {type(error).__name__}: {_short(error)}"
        ) from None

    geometry_rank = _geometry_order(scene, file_type, data)
    instances: list[tuple[int, str, str, Any, np.ndarray]] = []
    skipped: dict[str, int] = {}
    graph = scene.graph
    for node in graph.nodes_geometry:
        transform, geometry_name = graph[node]
        geometry = scene.geometry.get(geometry_name)
        kind = _kind(geometry)
        if kind != "mesh":
            skipped[kind] = skipped.get(kind, 0) + 1
            continue
        label_node = _instance_label(graph, node)
        name = cast(str, geometry_name)  # trimesh types node data loosely; a mesh node names its geometry
        instances.append((geometry_rank.get(name, len(geometry_rank)), label_node, name, geometry, transform))

    if not instances:
        if skipped:
            kinds = ", ".join(f"{count} {kind}" for kind, count in sorted(skipped.items()))
            raise InvalidInputError(field, f"{label} holds no triangle mesh (found {kinds})")
        raise InvalidInputError(field, f"{label} holds no triangles (nothing in it reads as {file_type!r} faces)")

    instances.sort(key=lambda item: (item[0], item[1]))
    placements: dict[str, int] = {}
    for _, _, geometry_name, _, _ in instances:
        placements[geometry_name] = placements.get(geometry_name, 0) + 1

    result: list[LoadedMesh] = []
    used: set[str] = set()
    for _, label_node, geometry_name, geometry, transform in instances:
        name = geometry_name if placements[geometry_name] == 1 else f"{label_node}/{geometry_name}"
        name = _unique(str(name), used)
        vertices = _transformed(np.asarray(geometry.vertices, dtype=np.float64), transform)
        faces = np.array(geometry.faces, dtype=np.int64, copy=True).reshape(-1, 3)
        if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
            raise InvalidInputError(
                field, f"{label}: mesh {name!r} has a face index out of range for its {len(vertices)} vertices"
            )
        vertices.setflags(write=False)
        faces.setflags(write=False)
        surface = _surface(geometry, faces, field, f"{label}: mesh {name!r}")
        result.append(LoadedMesh(name=name, vertices=vertices, faces=faces, surface=surface))
    return result


# ---------------------------------------------------------------------------------------------
# surfaces


def _surface(geometry: Any, faces: np.ndarray, field: str, label: str) -> FileSurface | None:
    """What the file says about a mesh's surface (see the module docstring), None when nothing."""
    metadata = getattr(geometry, "metadata", None) or {}
    extras = metadata.get("sensorsim")
    if extras is not None and not isinstance(extras, dict):
        raise InvalidInputError(field, f"{label}: extras.sensorsim must be a mapping, got {type(extras).__name__}")
    material = getattr(getattr(getattr(geometry, "visual", None), "material", None), "name", None)
    material = material if isinstance(material, str) and material else None
    face_albedo = None
    attribute = getattr(geometry, "vertex_attributes", {}).get("_REFLECTIVITY")
    if attribute is not None:
        values = np.asarray(attribute, dtype=np.float64).reshape(-1)
        if values.shape[0] != len(geometry.vertices):
            raise InvalidInputError(
                field, f"{label}: _REFLECTIVITY has {values.shape[0]} values for {len(geometry.vertices)} vertices"
            )
        face_albedo = values[faces].mean(axis=1) if faces.size else np.zeros(0)
        where = "_REFLECTIVITY"
    else:
        raw = metadata.get("_ply_raw", {}).get("face", {}).get("data", {})
        if isinstance(raw, dict) and "reflectivity" in raw:
            values = np.asarray(raw["reflectivity"], dtype=np.float64).reshape(-1)
            if values.shape[0] != faces.shape[0]:
                raise InvalidInputError(
                    field,
                    f"{label}: the face property reflectivity has {values.shape[0]} values for {faces.shape[0]} "
                    "triangles (polygon faces are renumbered when triangulated: give triangles)",
                )
            face_albedo = values
            where = "the face property reflectivity"
    if face_albedo is not None:
        bad = ~(np.isfinite(face_albedo) & (face_albedo >= 0.0) & (face_albedo <= 1.0))
        if np.any(bad):
            first = int(np.flatnonzero(bad)[0])
            raise InvalidInputError(
                field, f"{label}: {where} of face {first} is {face_albedo[first]!r}, not an albedo in [0, 1]"
            )
        face_albedo = np.ascontiguousarray(face_albedo)
        face_albedo.setflags(write=False)
    surface = FileSurface(material=material, extras=extras, face_albedo=face_albedo)
    return None if surface.empty else surface


# ---------------------------------------------------------------------------------------------
# the source: a path, bytes or a file object


def _read_source(source: Any, file_type: Any) -> tuple[str, str, bytes, Any, str]:
    """Returns (field, label for messages, bytes, resolver or None, normalised file type)."""
    if isinstance(source, (str, os.PathLike)):
        path = os.fspath(source)
        if isinstance(path, bytes):
            path = os.fsdecode(path)
        field, label = "path", repr(path)
        if not path:
            raise InvalidInputError(field, "must name a file, got an empty string")
        if not os.path.exists(path):
            raise InvalidInputError(field, f"no such file: {path!r}")
        if os.path.isdir(path):
            raise InvalidInputError(field, f"{path!r} is a directory, not a mesh file")
        if file_type is None:
            extension = _extension(os.path.basename(path))
            if extension is None:
                raise InvalidInputError(
                    field, f"{path!r} has no file extension; pass file_type (readable: {_formats_text()})"
                )
            kind = _check_type(field, extension, f"{path!r} has an unknown file type {extension!r}")
        else:
            kind = _normalise_type(file_type)
        try:
            with open(path, "rb") as handle:
                data = handle.read()
        except OSError as error:
            raise InvalidInputError(field, f"cannot read {path!r}: {error.strerror or error}") from None
        import trimesh

        try:
            resolver = trimesh.resolvers.FilePathResolver(os.path.abspath(path))
        except Exception:
            resolver = None
        return field, label, data, resolver, kind

    field = "file"
    if isinstance(source, (bytes, bytearray, memoryview)):
        data = bytes(source)
        label = f"the {len(data)}-byte upload"
    elif hasattr(source, "read"):
        name = getattr(source, "name", None)
        label = f"file {name!r}" if isinstance(name, str) and name else f"the {type(source).__name__} file object"
        try:
            data = source.read()
        except Exception as error:
            raise InvalidInputError(field, f"cannot read {label}: {type(error).__name__}: {_short(error)}") from None
        if isinstance(data, str):
            data = data.encode("utf-8")
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise InvalidInputError(field, f"{label}.read() returned {type(data).__name__}, not bytes")
        data = bytes(data)
    else:
        raise InvalidInputError(
            "path", f"must be a file path, bytes or a binary file object, got {type(source).__name__}"
        )
    if file_type is None:
        raise InvalidInputError("file_type", f"is required when reading {label} (readable: {_formats_text()})")
    return field, label, data, None, _normalise_type(file_type)


def _extension(file_name: str) -> str | None:
    lower = file_name.lower()
    for compound in _COMPOUND_EXTENSIONS:
        if lower.endswith("." + compound):
            return compound
    if "." not in lower.strip("."):
        return None
    return lower.rsplit(".", 1)[-1]


def _normalise_type(file_type: Any) -> str:
    if not isinstance(file_type, str) or not file_type.strip().lstrip("."):
        raise InvalidInputError("file_type", f"must be a file extension such as 'obj' or 'glb', got {file_type!r}")
    text = file_type.strip().lower().lstrip(".")
    if "." in text:  # a whole file name was passed
        text = _extension(text) or text
    return _check_type("file_type", text, f"unknown file type {file_type!r}")


def _check_type(field: str, kind: str, message: str) -> str:
    if kind not in readable_formats():
        raise InvalidInputError(field, f"{message} (readable: {_formats_text()})")
    return kind


def _formats_text() -> str:
    return ", ".join(sorted(readable_formats()))


def _short(error: BaseException, limit: int = 200) -> str:
    text = str(error).strip() or "no detail"
    return text if len(text) <= limit else text[: limit - 3] + "..."


# ---------------------------------------------------------------------------------------------
# the scene: order, names, transforms


def _kind(geometry: Any) -> str:
    import trimesh

    if isinstance(geometry, trimesh.Trimesh):
        return "mesh" if len(geometry.faces) else "empty mesh"
    if isinstance(geometry, trimesh.PointCloud):
        return "point cloud"
    if geometry is None:
        return "missing geometry"
    if type(geometry).__name__ in ("Path2D", "Path3D", "Path"):
        return "path"
    return type(geometry).__name__


def _geometry_order(scene: Any, file_type: str, data: bytes) -> dict[str, int]:
    """Rank of each geometry name: the order the meshes appear in the file."""
    names = list(scene.geometry.keys())
    if file_type != "obj":
        # scene formats: trimesh fills `geometry` in the file's mesh (and primitive) order
        return {name: rank for rank, name in enumerate(names)}
    # trimesh's OBJ loader builds its geometry dict from the last object to the first, so
    # recover the file's order from the text: objects by their first face line
    first_face: dict[str | None, int] = {}
    current: str | None = None
    text = data.decode("utf-8", errors="replace").replace("\r\n", "\n")
    for line in text.split("\n"):
        if line.startswith("o ") or line == "o":
            current = line[2:].strip()
        elif line.startswith("f") and current not in first_face:
            first_face[current] = len(first_face)
    unnamed = first_face.get(None, -1)
    # a name that is not an object name is trimesh's name for faces before any `o` (the file
    # name or "geometry"); ties keep the file's order, i.e. trimesh's dict order reversed
    ranked = sorted(
        range(len(names)),
        key=lambda i: (first_face.get(names[i], unnamed), len(names) - i),
    )
    return {names[i]: rank for rank, i in enumerate(ranked)}


_SYNTHETIC_SUFFIX = re.compile(r"_[0-9A-Za-z]{6}$")


def _instance_label(graph: Any, node: str) -> str:
    """The node that places a mesh; trimesh's random per-primitive child frames map to their parent."""
    try:
        parent = graph.transforms.parents.get(node)
    except Exception:
        parent = None
    if isinstance(parent, str) and node.startswith(parent + "_") and _SYNTHETIC_SUFFIX.search(node):
        if len(node) == len(parent) + 7:
            return parent
    return str(node)


def _transformed(vertices: np.ndarray, transform: Any) -> np.ndarray:
    matrix = np.asarray(transform, dtype=np.float64)
    if matrix.shape != (4, 4) or np.array_equal(matrix, np.eye(4)):
        return np.array(vertices, dtype=np.float64, copy=True)
    moved = vertices @ matrix[:3, :3].T + matrix[:3, 3]
    if not np.array_equal(matrix[3], [0.0, 0.0, 0.0, 1.0]):  # projective: divide through
        w = vertices @ matrix[3, :3] + matrix[3, 3]
        moved = moved / w[:, None]
    return np.ascontiguousarray(moved, dtype=np.float64)


def _unique(name: str, used: set[str]) -> str:
    candidate, count = name, 1
    while candidate in used:
        candidate = f"{name}_{count}"
        count += 1
    used.add(candidate)
    return candidate
