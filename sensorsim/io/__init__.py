"""File outputs: point clouds (PCD, PLY, LAS, NPY, NPZ, a ROS 2 PointCloud2 message), range and depth images (OpenEXR).

``write_cloud`` and ``write_image`` pick the format from the file name's extension, or from
``format=``, in the one registry of formats (:mod:`sensorsim.io.formats`). Each format's module
also has a streaming writer for points that arrive in blocks (see ``sensorsim.io.stream``) and a
generator of byte chunks for an HTTP response. A format's third-party library is imported only
when that format is written.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import CloudMeta, cloud_dtype, layout, validate_cloud
from sensorsim.io.formats import CLOUD_FORMATS, FORMATS, IMAGE_FORMATS, FileFormat
from sensorsim.io.image import DepthImage, ImageMeta, Intrinsics, RangeImage, SensorImage


def format_of(path_or_file: Any, format: str | None, formats: Mapping[str, Any]) -> str:
    """The format to write: ``format`` if given, else the extension of the path (or file's name)."""
    known = ", ".join(formats)
    if format is not None:
        name = str(format).lower().lstrip(".")
        if name not in formats:
            raise InvalidInputError("format", f"unknown format {format!r}; known: {known}")
        return name
    path = path_or_file if isinstance(path_or_file, (str, os.PathLike)) else getattr(path_or_file, "name", None)
    if not isinstance(path, (str, os.PathLike)):
        raise InvalidInputError("format", f"a file object without a name needs format= (one of {known})")
    extension = os.path.splitext(os.fspath(path))[1].lower()
    if extension.lstrip(".") not in formats:
        shown = repr(extension) if extension else "no extension"
        raise InvalidInputError("path", f"unknown extension {shown} in {os.fspath(path)!r}; known: {known}")
    return extension.lstrip(".")


def write_cloud(
    path_or_file: Any, cloud: np.ndarray, meta: CloudMeta, format: str | None = None, **options: Any
) -> None:
    """Writes a cloud (structured array, see ``sensorsim.io.cloud``) with its metadata.

    path_or_file : a path, or a binary file object (its ``name`` gives the extension if
        ``format`` is not given). format : "pcd", "ply", "las", "npy", "npz" or "pointcloud2".
    options : passed to the format's writer (LAS: ``scale``, ``offset``, ``intensity_max``,
        ``creation_date``; NPZ: ``compress``; PointCloud2: ``frame_id``).
    Raises ``InvalidInputError`` naming "format" or "path" for an unknown format and
    "cloud.FIELD" for a missing or mistyped field.
    """
    name = format_of(path_or_file, format, CLOUD_FORMATS)
    if not isinstance(meta, CloudMeta):
        raise InvalidInputError("meta", f"must be a CloudMeta, got {type(meta).__name__}")
    file_format = CLOUD_FORMATS[name]
    if not file_format.keeps_padding:  # the format checks the records itself (a driver layout's, padded)
        cloud = validate_cloud(cloud)
    writer = file_format.writer_function()
    if name == "npy":
        writer(path_or_file, cloud, **options)
    else:
        writer(path_or_file, cloud, meta, **options)


def write_image(
    path_or_file: Any,
    image: Any,
    channels: Mapping[str, np.ndarray] | None = None,
    meta: ImageMeta | None = None,
    format: str | None = None,
    threads: int | None = None,
) -> None:
    """Writes a range or depth image as OpenEXR.

    image : a ``RangeImage`` / ``DepthImage`` (then ``channels`` and ``meta`` come from it), or
        an (H, W) array of metres with ``meta`` given and optional ``channels``.
    threads : threads that compress it (None: OpenEXR's pool as it is).
    """
    name = format_of(path_or_file, format, IMAGE_FORMATS)
    if not isinstance(image, SensorImage):
        if meta is None:
            raise InvalidInputError("meta", "an image given as an array needs an ImageMeta")
        image = SensorImage(image, meta, channels or {})
    elif channels is not None or meta is not None:
        raise InvalidInputError("channels", "give channels and meta in the image object or beside an array, not both")
    IMAGE_FORMATS[name].writer_function()(path_or_file, image, threads)


__all__ = [
    "CloudMeta",
    "ImageMeta",
    "Intrinsics",
    "RangeImage",
    "DepthImage",
    "SensorImage",
    "cloud_dtype",
    "layout",
    "validate_cloud",
    "write_cloud",
    "write_image",
    "format_of",
    "CLOUD_FORMATS",
    "FORMATS",
    "FileFormat",
    "IMAGE_FORMATS",
]
