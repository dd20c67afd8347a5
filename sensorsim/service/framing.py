"""The ``frames`` stream: a scan as length-prefixed frames that a plain HTTP client can read
incrementally, block by block, as a real LiDAR's packets arrive.

Media type ``application/vnd.sensorsim.frames``. The body is a sequence of frames::

    frame := kind (1 byte, ASCII)  length (uint32, little-endian)  payload (length bytes)

========  =====================================================================================
kind      payload
========  =====================================================================================
``H``     first frame, once. JSON: ``version`` (1), ``dtype`` (NumPy descr: a list of
          ``[name, type]`` pairs, packed little-endian, e.g. ``["x", "<f4"]``), ``itemsize``,
          ``fields``, ``sensor``, ``frame`` ("sensor" or "world"), ``sweeps``, ``rays_per_sweep``,
          ``shape`` ([rows, columns] of one sweep), ``organized`` (misses kept as NaN points)
``S``     start of a sweep. JSON: ``sweep`` (0-based), ``scan_start_s``, ``position`` [x, y, z],
          ``orientation`` [qx, qy, qz, qw] (the sensor pose at the sweep's start)
``D``     points of one block of the current sweep: ``length / itemsize`` records of
          ``dtype`` (may be empty), in firing order: a spinning head's block is whole columns,
          column by column, each column's channels in ring order (0 = lowest); other sensors'
          blocks are whole rows of their pattern or image, row by row
``E``     an error after the stream started (e.g. the time limit): JSON ``{"error", "detail",
          "field"}``; it is the last frame
``Z``     the end, last frame. JSON: ``points``, ``rays``, ``sweeps``, ``seconds``
========  =====================================================================================

A body that ends without ``Z`` or ``E`` was cut off. Reading it needs nothing but the socket::

    kind, length = body[0:1], int.from_bytes(body[1:5], "little"); payload = body[5:5 + length]

(:func:`read_frames` below and :mod:`sensorsim.client` do exactly that.)
"""

from __future__ import annotations

import json
import struct
from collections.abc import Iterator
from typing import Any, BinaryIO

MEDIA_TYPE = "application/vnd.sensorsim.frames"
VERSION = 1

HEADER = b"H"
SWEEP = b"S"
DATA = b"D"
ERROR = b"E"
END = b"Z"

_PREFIX = struct.Struct("<cI")
PREFIX_BYTES = _PREFIX.size  # 5


def frame(kind: bytes, payload: bytes | memoryview) -> bytes:
    """One frame's bytes."""
    if len(payload) >= 2**32:
        raise ValueError("a frame's payload must be shorter than 4 GiB")
    return _PREFIX.pack(kind, len(payload)) + bytes(payload)


def json_frame(kind: bytes, value: Any) -> bytes:
    return frame(kind, json.dumps(value, separators=(",", ":"), allow_nan=False).encode("utf-8"))


#: the most one ``read`` asks for: a frame's declared length (up to 4 GiB) is not allocated up front
READ_CHUNK = 1 << 20


class FrameError(ValueError):
    """A frame stream that ends inside a frame."""


def read_frames(stream: BinaryIO) -> Iterator[tuple[bytes, bytes]]:
    """(kind, payload) of each frame of a binary stream (anything with ``read(n)``); raises
    FrameError (a ValueError) on a frame cut short."""
    while True:
        prefix = _read_exactly(stream, PREFIX_BYTES, allow_eof=True)
        if prefix is None:
            return
        kind, length = _PREFIX.unpack(prefix)
        payload = _read_exactly(stream, length, allow_eof=False)
        yield kind, payload  # type: ignore[misc]


def _read_exactly(stream: BinaryIO, count: int, *, allow_eof: bool) -> bytes | None:
    parts, have = [], 0
    while have < count:
        chunk = stream.read(min(count - have, READ_CHUNK))
        if not chunk:
            if allow_eof and have == 0:
                return None
            raise FrameError(f"the frame stream ends inside a frame ({have} of {count} bytes)")
        parts.append(chunk)
        have += len(chunk)
    return b"".join(parts)
