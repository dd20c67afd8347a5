"""ROS 2 messages without ROS: sensor_msgs and tf2_msgs serialized as rmw does (CDR, little endian).

Each ``*_cdr`` function gives one message's bytes exactly as a ROS 2 publisher puts them on the
wire and rosbag2 stores them: the 4-byte encapsulation header ``00 01 00 00`` (CDR, little
endian), then the fields in declaration order, each aligned to its own size (at most 8) counted
from the end of that header; strings as a uint32 length (terminating NUL included), the bytes
and the NUL; sequences as a uint32 count and the elements. Format: OMG "Common Object Request
Broker Architecture, Part 2: Interoperability", chapter 9.3 (CDR).

Messages:

- ``sensor_msgs/msg/PointCloud2`` of a cloud in any layout (sensorsim's or a driver's,
  :mod:`sensorsim.io.layouts`): one row (``height`` 1), ``point_step`` the record's size,
  ``is_dense`` when no point has a non-finite coordinate. ``pointcloud2_chunks`` makes the same
  bytes from blocks of records as they arrive (the data's length is declared up front).
- ``sensor_msgs/msg/Image`` of a depth image, REP 118: ``32FC1`` metres, NaN where invalid, or
  ``16UC1`` millimetres, 0 where invalid (also past 65.535 m, which 16 bits cannot hold).
- ``sensor_msgs/msg/CameraInfo`` of pinhole intrinsics: ``plumb_bob`` with no distortion, K and P
  from fx, fy, cx, cy, R the identity.
- ``tf2_msgs/msg/TFMessage`` of ``geometry_msgs/msg/TransformStamped`` transforms.

``SCHEMAS`` holds each message's definition in the ``ros2msg`` text form (the ``.msg`` fields,
then each nested type after a ``MSG: pkg/msg/Type`` separator line), what an MCAP file names
its schemas with.

Stamps. A time in seconds is a ``builtin_interfaces/Time``: ``sec`` = floor, ``nanosec`` the
rest rounded to the nanosecond (0 .. 999999999); ``sec`` must fit int32.
"""

from __future__ import annotations

import math
import re
import struct
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import CloudMeta, conform, layout
from sensorsim.io.image import DepthImage, Intrinsics
from sensorsim.io.layouts import LAYOUTS
from sensorsim.io.pointcloud2 import PointField, pointcloud2_fields
from sensorsim.io.stream import output

#: the encapsulation header of CDR little endian (the representation identifier 0x0001, no options)
ENCAPSULATION = b"\x00\x01\x00\x00"

#: depth image encodings (REP 118)
DEPTH_ENCODINGS = ("32FC1", "16UC1")

#: a ROS frame name: words of letters, digits and _, joined by / (no leading /: tf2 refuses it)
FRAME_ID = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*")

_INT32 = 2**31


class CdrWriter:
    """Appends CDR fields to a byte buffer, aligning each to its size from the body's start."""

    def __init__(self) -> None:
        self.buffer = bytearray(ENCAPSULATION)

    def _align(self, size: int) -> None:
        offset = len(self.buffer) - len(ENCAPSULATION)
        self.buffer += b"\x00" * (-offset % size)

    def _pack(self, code: str, value: float | int) -> None:
        size = struct.calcsize("<" + code)
        self._align(size)
        self.buffer += struct.pack("<" + code, value)

    def uint8(self, value: int) -> None:
        self._pack("B", value)

    def boolean(self, value: bool) -> None:
        self._pack("B", 1 if value else 0)

    def int32(self, value: int) -> None:
        self._pack("i", value)

    def uint32(self, value: int) -> None:
        self._pack("I", value)

    def float64(self, value: float) -> None:
        self._pack("d", value)

    def float64s(self, values: Sequence[float]) -> None:
        """A fixed-size float64 array (no count)."""
        for value in values:
            self.float64(value)

    def string(self, text: str) -> None:
        data = text.encode("utf-8")
        self.uint32(len(data) + 1)
        self.buffer += data + b"\x00"

    def raw(self, data: bytes | memoryview) -> None:
        """Bytes as they are (a uint8 sequence's elements, after its count)."""
        self.buffer += data

    def bytes(self) -> bytes:
        return bytes(self.buffer)


# ---------------------------------------------------------------- common parts


def stamp(seconds: float, field: str = "stamp") -> tuple[int, int]:
    """``(sec, nanosec)`` of a ``builtin_interfaces/Time`` for a time in seconds."""
    if not math.isfinite(seconds):
        raise InvalidInputError(field, f"must be a finite time in seconds, got {seconds!r}")
    sec = math.floor(seconds)
    nanosec = int(round((seconds - sec) * 1e9))
    if nanosec >= 1_000_000_000:  # rounded up to the next second
        sec, nanosec = sec + 1, nanosec - 1_000_000_000
    if not -_INT32 <= sec < _INT32:
        raise InvalidInputError(field, f"{seconds!r} s does not fit a ROS time (int32 seconds)")
    return int(sec), nanosec


def check_frame_id(frame_id: str, field: str = "frame_id") -> str:
    """``frame_id`` if it is a ROS frame name (see ``FRAME_ID``), else InvalidInputError naming ``field``."""
    if not isinstance(frame_id, str) or not FRAME_ID.fullmatch(frame_id):
        raise InvalidInputError(
            field, f"must be a ROS frame name (letters, digits, _ and /, no leading /), got {frame_id!r}"
        )
    return frame_id


def frame_name(text: str) -> str:
    """A ROS frame name made from free text (a sensor's name): other characters become ``_``."""
    name = re.sub(r"[^A-Za-z0-9_]", "_", text) or "sensor"
    return name if not name[0].isdigit() else "_" + name


def _header(writer: CdrWriter, seconds: float, frame_id: str) -> None:
    sec, nanosec = stamp(seconds)
    writer.int32(sec)
    writer.uint32(nanosec)
    writer.string(check_frame_id(frame_id))


# ---------------------------------------------------------------- PointCloud2


def _records(cloud: np.ndarray) -> np.ndarray:
    """A cloud's records as they go in ``data``: a driver layout's record as it is (its padding
    too); any other (sensorsim's) checked and put in its writers' layout."""
    if not isinstance(cloud, np.ndarray) or cloud.dtype.names is None:
        raise InvalidInputError("cloud", "must be a NumPy structured array (one record per point)")
    if cloud.ndim != 1:
        raise InvalidInputError("cloud", f"must be one-dimensional, got shape {cloud.shape}")
    return conform(cloud, _record_dtype(cloud.dtype))


def _record_dtype(dtype: np.dtype) -> np.dtype:
    return dtype if any(dtype == driver.dtype for driver in LAYOUTS.values()) else layout(dtype)


def _pointcloud2_head(dtype: np.dtype, count: int, frame_id: str, seconds: float) -> CdrWriter:
    """A PointCloud2 up to its data's count (the records follow, then ``is_dense``)."""
    writer = CdrWriter()
    _header(writer, seconds, frame_id)
    writer.uint32(1)  # height: one row, an unorganised cloud
    writer.uint32(count)
    fields: list[PointField] = pointcloud2_fields(dtype)
    writer.uint32(len(fields))
    for f in fields:
        writer.string(f.name)
        writer.uint32(f.offset)
        writer.uint8(f.datatype)
        writer.uint32(f.count)
    writer.boolean(False)  # is_bigendian
    writer.uint32(dtype.itemsize)  # point_step
    writer.uint32(dtype.itemsize * count)  # row_step
    writer.uint32(dtype.itemsize * count)  # the data's length
    return writer


def _finite(records: np.ndarray) -> bool:
    return all(bool(np.all(np.isfinite(records[axis]))) for axis in ("x", "y", "z"))


def pointcloud2_cdr(cloud: np.ndarray, meta: CloudMeta, frame_id: str) -> bytes:
    """A serialized ``sensor_msgs/msg/PointCloud2`` of ``cloud``, stamped at ``meta.scan_start_s``."""
    records = _records(cloud)
    writer = _pointcloud2_head(records.dtype, records.shape[0], frame_id, meta.scan_start_s)
    writer.raw(records.data.cast("B") if records.size else b"")
    writer.boolean(_finite(records))
    return writer.bytes()


def pointcloud2_chunks(
    blocks: Iterable[np.ndarray], dtype: np.dtype, count: int, meta: CloudMeta, frame_id: str
) -> Iterator[bytes]:
    """The bytes of ``pointcloud2_cdr`` for ``count`` records of ``dtype`` given in blocks."""
    dtype = _record_dtype(np.dtype(dtype))
    yield _pointcloud2_head(dtype, count, frame_id, meta.scan_start_s).bytes()
    written, dense = 0, True
    for block in blocks:
        records = conform(block, dtype, name="block")
        written += records.shape[0]
        if written > count:
            raise InvalidInputError("count", f"declared {count} points, given {written} so far")
        dense = dense and _finite(records)
        if records.size:
            yield bytes(records.data.cast("B"))
    if written != count:
        raise InvalidInputError("count", f"declared {count} points, given {written}")
    yield b"\x01" if dense else b"\x00"


# ---------------------------------------------------------------- depth images


def depth_pixels(image: DepthImage, encoding: str) -> tuple[np.ndarray, int]:
    """The pixel array of an Image in ``encoding`` and its row step in bytes."""
    values = image.values
    if encoding == "32FC1":
        pixels = np.ascontiguousarray(values, dtype="<f4")
    elif encoding == "16UC1":
        mm = np.rint(np.nan_to_num(values.astype(np.float64), nan=0.0) * 1e3)
        mm[(mm < 0.0) | (mm > 65535.0)] = 0.0  # beyond what 16 bits hold: invalid, as REP 118 marks it
        pixels = np.ascontiguousarray(mm, dtype="<u2")
    else:
        raise InvalidInputError("depth_encoding", f"must be one of {', '.join(DEPTH_ENCODINGS)}, got {encoding!r}")
    return pixels, pixels.shape[1] * pixels.itemsize


def image_cdr(image: DepthImage, frame_id: str, encoding: str = "32FC1") -> bytes:
    """A serialized ``sensor_msgs/msg/Image`` of a depth image, stamped at its ``scan_start_s``."""
    pixels, step = depth_pixels(image, encoding)
    writer = CdrWriter()
    _header(writer, image.meta.scan_start_s, frame_id)
    writer.uint32(pixels.shape[0])
    writer.uint32(pixels.shape[1])
    writer.string(encoding)
    writer.uint8(0)  # is_bigendian
    writer.uint32(step)
    writer.uint32(pixels.nbytes)
    writer.raw(pixels.data.cast("B") if pixels.size else b"")
    return writer.bytes()


def camera_matrix(intrinsics: Intrinsics) -> tuple[float, ...]:
    """K, row-major 3 x 3."""
    i = intrinsics
    return (i.fx, 0.0, i.cx, 0.0, i.fy, i.cy, 0.0, 0.0, 1.0)


def projection_matrix(intrinsics: Intrinsics) -> tuple[float, ...]:
    """P, row-major 3 x 4 (a monocular camera: no translation)."""
    i = intrinsics
    return (i.fx, 0.0, i.cx, 0.0, 0.0, i.fy, i.cy, 0.0, 0.0, 0.0, 1.0, 0.0)


def camera_info_cdr(image: DepthImage, frame_id: str) -> bytes:
    """A serialized ``sensor_msgs/msg/CameraInfo`` for a depth image (its intrinsics and size)."""
    intrinsics = image.meta.intrinsics
    if intrinsics is None:
        raise InvalidInputError("meta.intrinsics", "a CameraInfo needs the image's intrinsics")
    height, width = image.shape
    writer = CdrWriter()
    _header(writer, image.meta.scan_start_s, frame_id)
    writer.uint32(height)
    writer.uint32(width)
    writer.string("plumb_bob")
    writer.uint32(5)  # d: k1, k2, t1, t2, k3, all 0 (a simulated pinhole has no distortion)
    writer.float64s((0.0,) * 5)
    writer.float64s(camera_matrix(intrinsics))
    writer.float64s((1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0))  # r: no rectification
    writer.float64s(projection_matrix(intrinsics))
    writer.uint32(0)  # binning_x
    writer.uint32(0)  # binning_y
    for _ in range(4):  # roi: x_offset, y_offset, height, width all 0 = the full image
        writer.uint32(0)
    writer.boolean(False)  # roi.do_rectify
    return writer.bytes()


# ---------------------------------------------------------------- transforms


@dataclass(frozen=True)
class Transform:
    """One ``geometry_msgs/TransformStamped``: ``child`` in ``parent`` at ``time_s``
    (translation metres, rotation a unit quaternion x, y, z, w)."""

    time_s: float
    parent: str
    child: str
    translation: tuple[float, float, float]
    rotation: tuple[float, float, float, float]


def tf_message_cdr(transforms: Sequence[Transform]) -> bytes:
    """A serialized ``tf2_msgs/msg/TFMessage``."""
    writer = CdrWriter()
    writer.uint32(len(transforms))
    for t in transforms:
        _header(writer, t.time_s, t.parent)
        writer.string(check_frame_id(t.child, "child_frame_id"))
        writer.float64s(t.translation)
        writer.float64s(t.rotation)
    return writer.bytes()


# ---------------------------------------------------------------- schemas (ros2msg)

_TIME = "int32 sec\nuint32 nanosec\n"
_HEADER = "builtin_interfaces/Time stamp\nstring frame_id\n"


def _schema(fields: str, *nested: tuple[str, str]) -> str:
    parts = [fields] + [f"{'=' * 80}\nMSG: {name}\n{text}" for name, text in nested]
    return "\n".join(parts)


SCHEMAS: dict[str, str] = {
    "sensor_msgs/msg/PointCloud2": _schema(
        "std_msgs/Header header\nuint32 height\nuint32 width\nsensor_msgs/PointField[] fields\n"
        "bool is_bigendian\nuint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
        ("std_msgs/Header", _HEADER),
        ("builtin_interfaces/Time", _TIME),
        (
            "sensor_msgs/PointField",
            "uint8 INT8=1\nuint8 UINT8=2\nuint8 INT16=3\nuint8 UINT16=4\nuint8 INT32=5\nuint8 UINT32=6\n"
            "uint8 FLOAT32=7\nuint8 FLOAT64=8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n",
        ),
    ),
    "sensor_msgs/msg/Image": _schema(
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\n"
        "uint32 step\nuint8[] data\n",
        ("std_msgs/Header", _HEADER),
        ("builtin_interfaces/Time", _TIME),
    ),
    "sensor_msgs/msg/CameraInfo": _schema(
        "std_msgs/Header header\nuint32 height\nuint32 width\nstring distortion_model\nfloat64[] d\n"
        "float64[9] k\nfloat64[9] r\nfloat64[12] p\nuint32 binning_x\nuint32 binning_y\n"
        "sensor_msgs/RegionOfInterest roi\n",
        ("std_msgs/Header", _HEADER),
        ("builtin_interfaces/Time", _TIME),
        (
            "sensor_msgs/RegionOfInterest",
            "uint32 x_offset\nuint32 y_offset\nuint32 height\nuint32 width\nbool do_rectify\n",
        ),
    ),
    "tf2_msgs/msg/TFMessage": _schema(
        "geometry_msgs/TransformStamped[] transforms\n",
        (
            "geometry_msgs/TransformStamped",
            "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform\n",
        ),
        ("std_msgs/Header", _HEADER),
        ("builtin_interfaces/Time", _TIME),
        ("geometry_msgs/Transform", "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation\n"),
        ("geometry_msgs/Vector3", "float64 x\nfloat64 y\nfloat64 z\n"),
        ("geometry_msgs/Quaternion", "float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n"),
    ),
}


# ---------------------------------------------------------------- as a file format


def default_frame_id(meta: CloudMeta) -> str:
    """The frame of a cloud whose caller names none: ``world`` for a world-frame cloud, else the
    sensor's name made a ROS name."""
    return "world" if meta.frame == "world" else frame_name(meta.sensor)


def write_pointcloud2(path_or_file: object, cloud: np.ndarray, meta: CloudMeta, frame_id: str | None = None) -> None:
    """Writes one serialized PointCloud2 message (``.pointcloud2``: the CDR bytes, nothing else)."""
    data = pointcloud2_cdr(cloud, meta, frame_id if frame_id is not None else default_frame_id(meta))
    with output(path_or_file) as file:
        file.write(data)


def file_chunks(
    blocks: Iterable[np.ndarray], dtype: np.dtype, count: int, meta: CloudMeta, frame_id: str | None = None
) -> Iterator[bytes]:
    """``pointcloud2_chunks`` as the format registry calls a cloud format's encoder."""
    return pointcloud2_chunks(blocks, dtype, count, meta, frame_id if frame_id is not None else default_frame_id(meta))
