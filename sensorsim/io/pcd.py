"""PCD v0.7, binary: the Velodyne XYZIRT layout, then any other fields.

Fields go in ``cloud.layout`` order: x y z intensity (float32), ring (uint16), time (float32),
then the optional and extra fields, packed little-endian, one unorganised row
(``WIDTH = POINTS``, ``HEIGHT 1``). Format: PCL's "The PCD (Point Cloud Data) file format"
(pointclouds.org documentation, v0.7).

VIEWPOINT is, as PCL defines it, the acquisition viewpoint in the points' own frame
(``tx ty tz qw qx qy qz``): the sensor pose for a world-frame cloud, the identity for a
sensor-frame one (the points are already relative to the sensor). The whole ``CloudMeta``, pose
included, is in a ``# sensorsim {json}`` comment line, which PCL and pypcd4 skip.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from sensorsim.io.cloud import CloudMeta, field_dtype, field_names, validate_cloud
from sensorsim.io.stream import BlockEncoder, ByteSink, StreamWriter, iter_chunks, write_whole

_TYPE = {"f": "F", "i": "I", "u": "U"}


class PcdEncoder(BlockEncoder):
    """PCD bytes for ``count`` points of ``fields`` (see ``BlockEncoder``)."""

    def __init__(self, fields: Any, count: int, meta: CloudMeta):
        super().__init__(fields, count)
        self.meta = meta

    def header(self) -> bytes:
        types = [field_dtype(self.dtype, name) for name in field_names(self.dtype)]
        meta = self.meta
        if meta.frame == "world":
            qx, qy, qz, qw = meta.orientation
            viewpoint = (*meta.position, qw, qx, qy, qz)
        else:
            viewpoint = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)
        lines = [
            "# .PCD v0.7 - Point Cloud Data file format",
            "# sensorsim " + json.dumps(meta.to_dict(), separators=(",", ":")),
            "VERSION 0.7",
            "FIELDS " + " ".join(field_names(self.dtype)),
            "SIZE " + " ".join(str(t.itemsize) for t in types),
            "TYPE " + " ".join(_TYPE[t.kind] for t in types),
            "COUNT " + " ".join("1" for _ in types),
            f"WIDTH {self.count}",
            "HEIGHT 1",
            "VIEWPOINT " + " ".join(repr(float(v)) for v in viewpoint),
            f"POINTS {self.count}",
            "DATA binary",
        ]
        return ("\n".join(lines) + "\n").encode("ascii")


class PcdStreamWriter(StreamWriter):
    """Writes a PCD file to ``file`` as blocks of points arrive; ``count`` is declared up front."""

    def __init__(self, file: ByteSink, fields: Any, count: int, meta: CloudMeta):
        super().__init__(file, PcdEncoder(fields, count, meta))


def pcd_chunks(blocks: Iterable[np.ndarray], fields: Any, count: int, meta: CloudMeta) -> Iterator[bytes]:
    """A PCD file as byte chunks: the header first, then one chunk per block."""
    return iter_chunks(PcdEncoder(fields, count, meta), blocks)


def write_pcd(path_or_file: Any, cloud: np.ndarray, meta: CloudMeta) -> None:
    """Writes a whole cloud as binary PCD."""
    cloud = validate_cloud(cloud)
    write_whole(path_or_file, PcdEncoder(cloud.dtype, cloud.shape[0], meta), cloud)
