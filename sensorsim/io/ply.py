"""PLY, binary little-endian: one ``vertex`` element with a property per field.

Properties follow ``cloud.layout`` order and keep the cloud's names, except the normal, which
is written as ``nx ny nz``, the names MeshLab, Open3D and CloudCompare read as normals. The
header is written here (so it can go out before the points); the ``CloudMeta`` is a
``comment sensorsim {json}`` line. Format: Greg Turk, "The PLY Polygon File Format".
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import CloudMeta, field_dtype, field_names, validate_cloud
from sensorsim.io.stream import BlockEncoder, ByteSink, StreamWriter, iter_chunks, write_whole

#: PLY's type names for the dtypes a cloud's fields may have.
_TYPE = {
    "i1": "char", "u1": "uchar", "i2": "short", "u2": "ushort",
    "i4": "int", "u4": "uint", "f4": "float", "f8": "double",
}  # fmt: skip

#: Cloud field names that PLY readers know by another name.
PLY_NAMES = {"normal_x": "nx", "normal_y": "ny", "normal_z": "nz"}


class PlyEncoder(BlockEncoder):
    """PLY bytes for ``count`` points of ``fields`` (see ``BlockEncoder``)."""

    def __init__(self, fields: Any, count: int, meta: CloudMeta):
        super().__init__(fields, count)
        self.meta = meta

    def header(self) -> bytes:
        lines = [
            "ply",
            "format binary_little_endian 1.0",
            "comment sensorsim " + json.dumps(self.meta.to_dict(), separators=(",", ":")),
            f"element vertex {self.count}",
        ]
        names = [PLY_NAMES.get(name, name) for name in field_names(self.dtype)]
        for name, ply_name in zip(field_names(self.dtype), names):
            if names.count(ply_name) > 1:
                raise InvalidInputError(f"cloud.{name}", f"is written to PLY as {ply_name!r}, which another field has")
            t = field_dtype(self.dtype, name)
            lines.append(f"property {_TYPE[t.kind + str(t.itemsize)]} {ply_name}")
        lines.append("end_header")
        return ("\n".join(lines) + "\n").encode("ascii")


class PlyStreamWriter(StreamWriter):
    """Writes a PLY file to ``file`` as blocks of points arrive; ``count`` is declared up front."""

    def __init__(self, file: ByteSink, fields: Any, count: int, meta: CloudMeta):
        super().__init__(file, PlyEncoder(fields, count, meta))


def ply_chunks(blocks: Iterable[np.ndarray], fields: Any, count: int, meta: CloudMeta) -> Iterator[bytes]:
    """A PLY file as byte chunks: the header first, then one chunk per block."""
    return iter_chunks(PlyEncoder(fields, count, meta), blocks)


def write_ply(path_or_file: Any, cloud: np.ndarray, meta: CloudMeta) -> None:
    """Writes a whole cloud as binary little-endian PLY."""
    cloud = validate_cloud(cloud)
    write_whole(path_or_file, PlyEncoder(cloud.dtype, cloud.shape[0], meta), cloud)
