"""16-bit PNG of a depth (or range) image: ROS's 16UC1 millimetres (REP 118), 0 where invalid.

The file is a plain greyscale PNG of bit depth 16 (PNG 1.2: big-endian samples, one filter byte
per row, zlib deflate), which OpenCV's ``imread(..., IMREAD_ANYDEPTH)``, Pillow and
``cv_bridge`` read as the 16UC1 image ROS depth drivers publish. Text chunks hold what the pixels
do not: ``units`` (mm), ``kind``, ``sensor`` and, for a depth image, ``fx fy cx cy``.
"""

from __future__ import annotations

import struct
import zlib
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.image import SensorImage, depth_16uc1
from sensorsim.io.stream import output

_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def _text(key: str, value: str) -> bytes:
    return _chunk(b"tEXt", key.encode("latin-1") + b"\x00" + value.encode("latin-1", "replace"))


def png_bytes(image: SensorImage, threads: int | None = None) -> bytes:
    """The 16UC1 PNG of ``image`` (``threads`` is accepted as every image writer's, unused)."""
    height, width = image.shape
    if height == 0 or width == 0:
        raise InvalidInputError("image", f"a PNG image needs at least one pixel, got shape {image.shape}")
    millimetres = depth_16uc1(image).astype(">u2")
    rows = np.zeros((height, 1 + 2 * width), dtype=np.uint8)  # filter byte 0 (none) then the row
    rows[:, 1:] = millimetres.view(np.uint8).reshape(height, 2 * width)
    header = struct.pack(">IIBBBBB", width, height, 16, 0, 0, 0, 0)
    meta = image.meta
    texts = [_text("units", "mm"), _text("kind", meta.kind), _text("sensor", meta.sensor)]
    if meta.intrinsics is not None:
        k = meta.intrinsics
        texts.append(_text("intrinsics", f"fx={k.fx!r} fy={k.fy!r} cx={k.cx!r} cy={k.cy!r}"))
    return b"".join(
        [
            _SIGNATURE,
            _chunk(b"IHDR", header),
            *texts,
            _chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)),
            _chunk(b"IEND", b""),
        ]
    )


def write_png(path_or_file: Any, image: SensorImage, threads: int | None = None) -> None:
    """Writes ``image`` as a 16UC1 millimetre PNG (see the module docstring)."""
    data = png_bytes(image, threads)
    with output(path_or_file) as f:
        f.write(data)
