"""Which mesh formats the service stores, and how an upload's format is told.

The file name's extension wins when it names a format this service takes; otherwise (no
extension, or one that says nothing such as ``.bin``/``.dat``) the first bytes of the content
decide. An extension that names some other kind of file (``.png``, ``.exe``, ``.fbx``) is refused
as an unsupported media type rather than guessed around.
"""

from __future__ import annotations

import json
import struct

from sensorsim.errors import UnsupportedMediaError

#: formats a scene upload may be in (the issue's list), lower case, as ``load_meshes`` names them
MESH_FORMATS = ("obj", "ply", "stl", "glb", "gltf")

# extensions that carry no format information: fall through to sniffing the content
_NEUTRAL_EXTENSIONS = {"", "bin", "dat", "mesh", "tmp", "upload"}

#: bytes of the upload's start that :func:`sniff_format` needs
SNIFF_BYTES = 512


def extension_of(file_name: str | None) -> str:
    """Lower-case extension of a client's file name, without the dot ("" when there is none)."""
    if not file_name:
        return ""
    base = file_name.replace("\\", "/").rsplit("/", 1)[-1].lower()
    if "." not in base.strip("."):
        return ""
    return base.rsplit(".", 1)[-1]


def format_from_name(file_name: str | None) -> str | None:
    """The format named by the file's extension, None if the extension says nothing.

    Raises UnsupportedMediaError (field ``file``) for an extension that names another format.
    """
    extension = extension_of(file_name)
    if extension in MESH_FORMATS:
        return extension
    if extension in _NEUTRAL_EXTENSIONS:
        return None
    raise UnsupportedMediaError(
        "file",
        f"file type {extension!r} of {file_name!r} is not a mesh format this service takes ({', '.join(MESH_FORMATS)})",
    )


def sniff_format(head: bytes, total_size: int) -> str:
    """The format of a mesh from its first bytes (at least ``SNIFF_BYTES`` if the file is that long).

    Raises UnsupportedMediaError (field ``file``) when nothing matches.
    """
    if head.startswith(b"glTF"):
        return "glb"
    if head[:3] == b"ply" and head[3:4] in (b"\n", b"\r"):
        return "ply"
    stripped = head.lstrip()
    if stripped.startswith(b"{"):
        try:
            start = json.loads(head.decode("utf-8")) if total_size <= len(head) else None
        except ValueError:
            start = None
        if (start is not None and isinstance(start, dict) and "asset" in start) or b'"asset"' in head:
            return "gltf"
    if stripped[:5].lower() == b"solid" and b"facet" in head:
        return "stl"
    # binary STL: an 80-byte header, a uint32 triangle count, 50 bytes per triangle
    if total_size >= 84 and len(head) >= 84:
        (count,) = struct.unpack_from("<I", head, 80)
        if 84 + 50 * count == total_size:
            return "stl"
    if _looks_like_obj(head):
        return "obj"
    raise UnsupportedMediaError(
        "file",
        f"cannot tell the mesh format from the file name or the content; name the file with one of "
        f"the extensions {', '.join('.' + f for f in MESH_FORMATS)}",
    )


def _looks_like_obj(head: bytes) -> bool:
    text = head.decode("utf-8", errors="replace")
    lines = [line.strip() for line in text.splitlines()[:-1] or text.splitlines()]
    keywords = {"v", "vt", "vn", "f", "o", "g", "s", "usemtl", "mtllib", "#", "l", "p"}
    meaningful = [line for line in lines if line]
    if not meaningful:
        return False
    first_words = [line.split(None, 1)[0] if not line.startswith("#") else "#" for line in meaningful]
    return all(word in keywords for word in first_words) and any(word == "v" for word in first_words)
