"""The sensor_msgs/PointCloud2 layout of a cloud: PointField descriptions and the packed bytes.

No ROS dependency: ``pointcloud2_fields`` gives what a ``sensor_msgs/PointField`` list holds
(name, offset, datatype, count) for any structured dtype, with the datatype constants of
sensor_msgs/msg/PointField.msg, and ``pointcloud2`` the rest of the message body (an
unorganised cloud: height 1). The byte layout is the cloud's ``layout`` (packed, little-endian);
PointCloud2 allows any offsets, and a caller who wants aligned ones can pass a cloud of an
aligned dtype to ``pointcloud2_fields``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import validate_cloud

#: sensor_msgs/PointField datatype constants.
INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 = range(1, 9)
_DATATYPE = {
    np.dtype("i1"): INT8, np.dtype("u1"): UINT8, np.dtype("<i2"): INT16, np.dtype("<u2"): UINT16,
    np.dtype("<i4"): INT32, np.dtype("<u4"): UINT32, np.dtype("<f4"): FLOAT32, np.dtype("<f8"): FLOAT64,
}  # fmt: skip


@dataclass(frozen=True)
class PointField:
    """One sensor_msgs/PointField: a named scalar at a byte offset in each point."""

    name: str
    offset: int
    datatype: int
    count: int = 1


@dataclass(frozen=True)
class PointCloud2Layout:
    """The body of a sensor_msgs/PointCloud2 message, less its std_msgs/Header."""

    height: int
    width: int
    fields: list[PointField]
    is_bigendian: bool
    point_step: int
    row_step: int
    data: bytes
    is_dense: bool


def pointcloud2_fields(dtype: np.dtype) -> list[PointField]:
    """PointFields of a little-endian structured dtype (scalar fields of PointField's 8 types)."""
    dtype = np.dtype(dtype)
    if dtype.names is None:
        raise InvalidInputError("dtype", f"must be a structured dtype, got {dtype}")
    assert dtype.fields is not None  # a record dtype has both
    fields = []
    for name in dtype.names:
        field_type, offset = dtype.fields[name][:2]
        base, shape = field_type.base, field_type.shape
        if base.byteorder == ">" or base.newbyteorder("<") not in _DATATYPE:
            raise InvalidInputError(f"dtype.{name}", f"has no little-endian PointField datatype: {field_type}")
        fields.append(PointField(name, int(offset), _DATATYPE[base.newbyteorder("<")], int(np.prod(shape, dtype=int))))
    return fields


def pointcloud2(cloud: np.ndarray) -> PointCloud2Layout:
    """A cloud as the body of a PointCloud2 message (one row of ``len(cloud)`` points).

    ``is_dense`` is True when no point has a NaN or infinite coordinate.
    """
    cloud = validate_cloud(cloud)
    finite = all(bool(np.all(np.isfinite(cloud[axis]))) for axis in ("x", "y", "z"))
    step = cloud.dtype.itemsize
    return PointCloud2Layout(
        height=1,
        width=int(cloud.shape[0]),
        fields=pointcloud2_fields(cloud.dtype),
        is_bigendian=False,
        point_step=step,
        row_step=step * int(cloud.shape[0]),
        data=cloud.tobytes(),
        is_dense=finite,
    )
