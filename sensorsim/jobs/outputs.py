"""A scan result to a file: the extension says what is written and how.

``.pcd .ply .las .npy .npz .pointcloud2`` get the point cloud (``sensorsim.io.write_cloud``); ``.exr`` gets the
image: a depth camera's z-depth image, or a LiDAR's range image (rows = channels, row 0 the
highest), NaN where there is no return (``sensorsim.io.write_image``). A depth camera may also
write a cloud (its valid pixels as points); a LiDAR an image. The formats are those of the one
registry, :mod:`sensorsim.io.formats`.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io import write_cloud, write_image
from sensorsim.io.formats import FORMATS, Product, of_path
from sensorsim.sensors.scan import ScanResult

EXTENSIONS = tuple(f.extension for f in FORMATS.values())


def product_of(path: str | os.PathLike[str], key: str = "out") -> Product:
    """``"cloud"`` or ``"image"``: what a file of this name holds; InvalidInputError naming ``key`` otherwise."""
    return of_path(path, key=key).product


def write_result(
    path: str | os.PathLike[str],
    result: ScanResult,
    key: str = "out",
    threads: int | None = None,
    frame_id: str | None = None,
) -> int:
    """Writes ``result`` to ``path``, making missing parent folders; returns the number of points
    (cloud) or valid pixels (image) written. threads : the scan's thread count, for the writers
    that compress on threads (EXR). frame_id : the sensor's ROS frame, for a PointCloud2 file."""
    product = product_of(path, key)
    target = Path(path)
    cloud, image = result.cloud, result.image
    if (cloud if product == "cloud" else image) is None:
        raise InvalidInputError(key, f"{os.fspath(path)!r} holds the {product}, and the scan did not make one")
    try:
        target.parent.mkdir(parents=True, exist_ok=True)
        if cloud is not None and product == "cloud":
            options = {"frame_id": frame_id} if of_path(path, key=key).takes_frame_id else {}
            write_cloud(target, cloud, result.meta, **options)
            return int(cloud.shape[0])
        if image is not None:
            write_image(target, image, threads=threads)
            return int(np.count_nonzero(np.isfinite(image.values)))
    except OSError as error:
        raise InvalidInputError(key, f"cannot write {os.fspath(path)!r}: {error.strerror or error}") from None
    raise AssertionError("unreachable: the product was checked above")
