"""The file formats sensorsim writes, in one registry: the command line, jobs and the HTTP
service all look a format up here (by name or by a file's extension).

Each :class:`FileFormat` says what it holds (a point cloud or an image), its media type for an
HTTP response, its whole-file writer (``write``) and, for a cloud, its encoder of byte chunks
for blocks of points as they arrive (``chunks``). A format's third-party library (laspy for LAS,
OpenEXR for EXR) is imported when that format is first written, not when this module is.
"""

from __future__ import annotations

import importlib
import os
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io import npz, pcd, ply, ros2
from sensorsim.io.cloud import CloudMeta

Product = Literal["cloud", "image"]

#: ``chunks(blocks, dtype, count, meta, **options)``: a file as byte chunks, for ``count`` points in
#: blocks (options: ``frame_id`` for a format that ``takes_frame_id``)
Chunks = Callable[..., Iterator[bytes]]


def _npy_chunks(blocks: Iterable[np.ndarray], dtype: np.dtype, count: int, meta: CloudMeta) -> Iterator[bytes]:
    return npz.npy_chunks(blocks, dtype, count)  # NPY has no room for the metadata


def _las_chunks(blocks: Iterable[np.ndarray], dtype: np.dtype, count: int, meta: CloudMeta) -> Iterator[bytes]:
    las = importlib.import_module("sensorsim.io.las")  # laspy only when a LAS file is written
    return las.las_chunks(blocks, dtype, meta)  # its header counts the points it is given


@dataclass(frozen=True)
class FileFormat:
    """One output format.

    name : also the file extension without the dot. product : "cloud" or "image".
    media_type : of an HTTP response holding one such file.
    module, writer : the module and function that write one whole (``write_cloud``/``write_image``).
    chunks : the encoder of a cloud arriving in blocks (None for an image, which is written whole).
    file_bytes : the function of ``module`` that gives one whole file as bytes (an image's).
    needs_every_point : the header needs every point first (LAS: the bounds), so a stream of it
        comes once the last block is in. organized : can hold an organized cloud's NaN points.
    takes_frame_id : its writer and encoder take ``frame_id=`` (the ROS frame, from the sensor's config).
    driver_layouts : can hold a driver's point record (:mod:`sensorsim.io.layouts`); keeps_padding :
        holds it with its padding (the others hold its fields packed).
    """

    name: str
    product: Product
    media_type: str
    module: str
    writer: str
    chunks: Chunks | None = None
    file_bytes: str | None = None
    needs_every_point: bool = False
    organized: bool = True
    takes_frame_id: bool = False
    driver_layouts: bool = True
    keeps_padding: bool = False

    @property
    def extension(self) -> str:
        return "." + self.name

    def writer_function(self) -> Callable[..., None]:
        """The whole-file writer (its module imported now)."""
        writer: Callable[..., None] = getattr(importlib.import_module(self.module), self.writer)
        return writer

    def bytes_function(self) -> Callable[..., bytes]:
        """The function that gives one whole file as bytes (its module imported now)."""
        if self.file_bytes is None:
            raise InvalidInputError("format", f"{self.name} is not made as bytes in one piece")
        function: Callable[..., bytes] = getattr(importlib.import_module(self.module), self.file_bytes)
        return function


FORMATS: dict[str, FileFormat] = {
    f.name: f
    for f in (
        FileFormat("pcd", "cloud", "application/x-pcd", "sensorsim.io.pcd", "write_pcd", pcd.pcd_chunks),
        FileFormat("ply", "cloud", "application/x-ply", "sensorsim.io.ply", "write_ply", ply.ply_chunks),
        FileFormat(
            "las",
            "cloud",
            "application/vnd.las",
            "sensorsim.io.las",
            "write_las",
            _las_chunks,
            needs_every_point=True,
            organized=False,
            driver_layouts=False,
        ),
        FileFormat("npy", "cloud", "application/x-npy", "sensorsim.io.npz", "write_npy", _npy_chunks),
        FileFormat("npz", "cloud", "application/x-npz", "sensorsim.io.npz", "write_npz", npz.npz_chunks),
        FileFormat(
            "pointcloud2",
            "cloud",
            "application/x-ros2-pointcloud2",  # one sensor_msgs/msg/PointCloud2 message, CDR (sensorsim.io.ros2)
            "sensorsim.io.ros2",
            "write_pointcloud2",
            ros2.file_chunks,
            takes_frame_id=True,
            keeps_padding=True,
        ),
        FileFormat("exr", "image", "image/x-exr", "sensorsim.io.exr", "write_exr", file_bytes="exr_bytes"),
        FileFormat("png", "image", "image/png", "sensorsim.io.png", "write_png", file_bytes="png_bytes"),
    )
}

#: the formats of each product, by name
CLOUD_FORMATS: dict[str, FileFormat] = {name: f for name, f in FORMATS.items() if f.product == "cloud"}
IMAGE_FORMATS: dict[str, FileFormat] = {name: f for name, f in FORMATS.items() if f.product == "image"}


def named(name: Any, *, formats: dict[str, FileFormat] = FORMATS, key: str = "format") -> FileFormat:
    """The format called ``name`` (any case, a leading dot allowed); InvalidInputError naming ``key``."""
    text = str(name).lower().lstrip(".")
    if text not in formats:
        raise InvalidInputError(key, f"unknown format {name!r}; known: {', '.join(formats)}")
    return formats[text]


def of_path(path: str | os.PathLike[str], *, formats: dict[str, FileFormat] = FORMATS, key: str = "path") -> FileFormat:
    """The format a file name's extension names; InvalidInputError naming ``key`` otherwise."""
    extension = Path(path).suffix.lower()
    if extension.lstrip(".") not in formats:
        shown = repr(extension) if extension else "no extension"
        known = ", ".join(f.extension for f in formats.values())
        raise InvalidInputError(key, f"{os.fspath(path)!r} has {shown}; the format follows the extension: {known}")
    return formats[extension.lstrip(".")]
