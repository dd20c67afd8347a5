"""A scan result to a file: the extension says what is written and how.

``.pcd .ply .las .npy .npz`` get the point cloud (``sensorsim.io.write_cloud``); ``.exr`` gets the
image: a depth camera's z-depth image, or a LiDAR's range image (rows = channels, row 0 the
highest), NaN where there is no return (``sensorsim.io.write_image``). A depth camera may also
write a cloud (its valid pixels as points); a LiDAR an image.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from sensorsim.errors import InvalidInputError
from sensorsim.io import CLOUD_FORMATS, IMAGE_FORMATS, write_cloud, write_image

EXTENSIONS = tuple("." + name for name in (*CLOUD_FORMATS, *IMAGE_FORMATS))


def product_of(path: str | os.PathLike, key: str = "out") -> str:
    """``"cloud"`` or ``"image"``: what a file of this name holds; InvalidInputError naming ``key`` otherwise."""
    extension = Path(path).suffix.lower()
    if extension.lstrip(".") in CLOUD_FORMATS:
        return "cloud"
    if extension.lstrip(".") in IMAGE_FORMATS:
        return "image"
    shown = repr(extension) if extension else "no extension"
    raise InvalidInputError(key, f"{os.fspath(path)!r} has {shown}; the format follows the extension: {', '.join(EXTENSIONS)}")


def write_result(path: str | os.PathLike, result: Any, key: str = "out", threads: int | None = None) -> int:
    """Writes ``result`` (a :class:`~sensorsim.sensors.scan.ScanResult`) to ``path``, making missing
    parent folders; returns the number of points (cloud) or valid pixels (image) written.
    threads : the scan's thread count, for the writers that compress on threads (EXR)."""
    product = product_of(path, key)
    target = Path(path)
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        if product == "cloud":
            write_cloud(target, result.cloud, result.meta)
            return int(result.cloud.shape[0])
        write_image(target, result.image, threads=threads)
    except OSError as error:
        raise InvalidInputError(key, f"cannot write {os.fspath(path)!r}: {error.strerror or error}") from None
    import numpy as np

    return int(np.count_nonzero(np.isfinite(result.image.values)))
