"""OpenEXR: a range or depth image as a float32 ``Z`` channel, extra channels, metadata attributes.

One scanline part, ZIP-compressed (lossless). Channels: ``Z`` (FLOAT, metres; range along the
beam for a range image, z-depth for a depth image; NaN where invalid), then the extras by name:
float32 as FLOAT, float16 as HALF, unsigned as UINT, and signed ones (ids, -1 for none) as UINT
holding the int32's bits (so -1 reads as 0xFFFFFFFF; ``pixels.view(np.int32)`` gives it back),
listed in the ``int32_channels`` attribute.

Header attributes (EXR types in brackets): ``kind`` and ``units`` ("m") [string], ``sensor``
[string], ``scan_start_s`` [double], ``position`` [v3d, metres], ``orientation_xyzw``
[floatvector, a unit quaternion in ROS order; float32 is ~1e-7 rad], and for a depth image
``fx fy cx cy`` [double, pixels].

An EXR file is written whole: its line-offset table comes before the pixels, and the OpenEXR
library fills it in by seeking back. ``exr_bytes`` gives the file as bytes for a response.
``threads`` (the scan's thread count) sets OpenEXR's global pool, which compresses blocks of
scanlines side by side; None leaves the pool as it is.
"""

from __future__ import annotations

import io
from typing import Any

import numpy as np
import OpenEXR

from sensorsim.errors import InvalidInputError
from sensorsim.io.image import SensorImage
from sensorsim.io.stream import output


def _double(value: float) -> np.ndarray:
    # The OpenEXR bindings store a Python float as a 32-bit float attribute and a length-1
    # float64 array as a double one.
    return np.array([value], dtype=np.float64)


def exr_header(image: SensorImage) -> dict[str, Any]:
    meta = image.meta
    header: dict[str, Any] = {
        "compression": OpenEXR.ZIP_COMPRESSION,
        "type": OpenEXR.scanlineimage,
        "kind": meta.kind,
        "units": meta.units,
        "sensor": meta.sensor,
        "scan_start_s": _double(meta.scan_start_s),
        "position": np.array(meta.position, dtype=np.float64),
        "orientation_xyzw": [float(q) for q in meta.orientation],
    }
    if meta.intrinsics is not None:
        for name in ("fx", "fy", "cx", "cy"):
            header[name] = _double(getattr(meta.intrinsics, name))
    signed = [name for name, channel in image.channels.items() if channel.dtype == np.int32]
    if signed:
        header["int32_channels"] = signed
    return header


def _compression_threads(threads: Any) -> None:
    if threads is None:
        return
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise InvalidInputError("threads", f"must be a positive integer, got {threads!r}")
    # One thread compresses in the caller (no pool); more are pool workers while the caller waits.
    OpenEXR.set_global_thread_count(0 if threads == 1 else int(threads))


def exr_bytes(image: SensorImage, threads: int | None = None) -> bytes:
    """The EXR file of ``image``, whole, compressed on ``threads`` threads (None: as the pool is)."""
    _compression_threads(threads)
    height, width = image.shape
    if height == 0 or width == 0:
        raise InvalidInputError("image", f"an EXR image needs at least one pixel, got shape {image.shape}")
    channels = {"Z": image.values}
    for name, channel in image.channels.items():
        channels[name] = channel.view(np.uint32) if channel.dtype == np.int32 else channel
    buffer = io.BytesIO()
    OpenEXR.File(exr_header(image), channels).write(buffer)
    return buffer.getvalue()


def write_exr(path_or_file: Any, image: SensorImage, threads: int | None = None) -> None:
    """Writes ``image`` as an OpenEXR file (``threads`` as :func:`exr_bytes`)."""
    data = exr_bytes(image, threads)
    with output(path_or_file) as f:
        f.write(data)
