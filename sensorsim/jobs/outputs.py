"""A scan result to a file: the extension says what is written and how.

``.pcd .ply .las .npy .npz`` get the point cloud (``sensorsim.io.write_cloud``); ``.exr`` gets the
image: a depth camera's z-depth image, or a LiDAR's range image (rows = channels, row 0 the
highest), NaN where there is no return (``sensorsim.io.write_image``). A depth camera may also
write a cloud (its valid pixels as points); a LiDAR an image. The formats are those of the one
registry, :mod:`sensorsim.io.formats`. Each file is rendered in memory and then written
atomically (``sensorsim.jobs.storage``): to a local path, or to an fsspec URL.
"""

from __future__ import annotations

import hashlib
import io
import os
from dataclasses import dataclass

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io import write_cloud, write_image
from sensorsim.io.formats import FORMATS, Product, of_path
from sensorsim.jobs import storage
from sensorsim.sensors.scan import ScanResult

EXTENSIONS = tuple(f.extension for f in FORMATS.values())


def product_of(path: str | os.PathLike[str], key: str = "out") -> Product:
    """``"cloud"`` or ``"image"``: what a file of this name holds; InvalidInputError naming ``key`` otherwise."""
    return of_path(path, key=key).product


@dataclass(frozen=True)
class Written:
    """One file of a job as written (or found complete): where, its sha256 and size, its points
    (valid pixels for an image)."""

    path: str
    sha256: str
    size: int
    points: int


def render_result(
    path: str, result: ScanResult, key: str = "out", threads: int | None = None, frame_id: str | None = None
) -> tuple[bytes, int]:
    """The bytes of the file ``path`` names for ``result`` (its extension says the format), and its
    number of points (cloud) or valid pixels (image). threads : the scan's thread count, for the
    writers that compress on threads (EXR). frame_id : the sensor's ROS frame, for a PointCloud2 file."""
    product = product_of(path, key)
    cloud, image = result.cloud, result.image
    buffer = io.BytesIO()
    file_format = of_path(path, key=key)
    extension = file_format.extension
    if product == "cloud" and cloud is not None:
        options = {"frame_id": frame_id} if file_format.takes_frame_id and frame_id is not None else {}
        write_cloud(buffer, cloud, result.meta, format=extension, **options)
        return buffer.getvalue(), int(cloud.shape[0])
    if product == "image" and image is not None:
        write_image(buffer, image, format=extension, threads=threads)
        return buffer.getvalue(), int(np.count_nonzero(np.isfinite(image.values)))
    raise InvalidInputError(key, f"{path!r} holds the {product}, and the scan did not make one")


def write_frame_file(
    path: str, result: ScanResult, key: str = "output", threads: int | None = None, frame_id: str | None = None
) -> Written:
    """Writes ``result`` to ``path`` (a local path or an fsspec URL, see ``sensorsim.jobs.storage``)
    atomically, making missing folders: the one per-frame write of a job."""
    data, points = render_result(path, result, key, threads, frame_id)
    storage.write_atomic(path, data, key)
    return Written(path, hashlib.sha256(data).hexdigest(), len(data), points)


def write_result(
    path: str | os.PathLike[str],
    result: ScanResult,
    key: str = "out",
    threads: int | None = None,
    frame_id: str | None = None,
) -> int:
    """Writes ``result`` to ``path`` atomically, making missing parent folders; returns the number
    of points (cloud) or valid pixels (image) written. threads, frame_id : as :func:`render_result`."""
    return write_frame_file(os.fspath(path), result, key, threads, frame_id).points
