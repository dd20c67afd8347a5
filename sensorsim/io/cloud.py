"""The point-cloud data model that every writer takes: a structured array plus ``CloudMeta``.

A cloud is a 1-D NumPy structured array, one record per point, whose field names and types
follow the ROS drivers (Velodyne's ``PointXYZIRT``, with Ouster's and PCL's names for the rest):

=================  =========  ==========================================================
field              dtype      meaning
=================  =========  ==========================================================
x, y, z            float32    metres, in ``meta.frame``; float64 is accepted (all three
                              alike) for world-frame clouds far from the origin, where
                              float32's spacing is 0.5 m at 5.5e6 m
intensity          float32    the measurement model's intensity (dimensionless, 0..1)
ring               uint16     channel, 0 = lowest elevation (as the Velodyne driver numbers it)
time               float32    seconds since ``meta.scan_start_s``
range              float32    metres along the beam (optional)
primitive_id       int32      triangle hit, -1 for none (optional)
geometry_id        int32      mesh hit, -1 for none (optional)
return_number      uint8      1-based, 1 = first return, as in LAS (optional)
number_of_returns  uint8      returns of this pulse (optional; LAS wants it with the above)
normal_x/y/z       float32    unit surface normal at the hit (optional)
incidence_deg      float32    angle between the beam and the normal (optional)
=================  =========  ==========================================================

Any other numeric scalar field is carried through as an extra, after the known ones. Points
that are misses in an organised cloud are NaN in x, y, z; formats that cannot hold NaN (LAS)
reject them. Writers put the fields in this table's order, then the extras in their own order,
packed and little-endian (``layout``); a cloud already in that layout is written without a copy.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.layouts import packed_driver_dtype

#: Fields every cloud has, in the order the Velodyne XYZIRT layout puts them.
REQUIRED_FIELDS: dict[str, np.dtype] = {
    "x": np.dtype("<f4"),
    "y": np.dtype("<f4"),
    "z": np.dtype("<f4"),
    "intensity": np.dtype("<f4"),
    "ring": np.dtype("<u2"),
    "time": np.dtype("<f4"),
}

#: Fields a cloud has on request, in the order writers put them after the required ones.
OPTIONAL_FIELDS: dict[str, np.dtype] = {
    "range": np.dtype("<f4"),
    "primitive_id": np.dtype("<i4"),
    "geometry_id": np.dtype("<i4"),
    "return_number": np.dtype("u1"),
    "number_of_returns": np.dtype("u1"),
    "normal_x": np.dtype("<f4"),
    "normal_y": np.dtype("<f4"),
    "normal_z": np.dtype("<f4"),
    "incidence_deg": np.dtype("<f4"),
    "weather_return": np.dtype("u1"),
}

KNOWN_FIELDS: dict[str, np.dtype] = {**REQUIRED_FIELDS, **OPTIONAL_FIELDS}
_COORDINATES = ("x", "y", "z")
#: Types an extra field may have: the ones PCD, PLY, LAS and PointCloud2 all hold.
_EXTRA_TYPES = tuple(np.dtype(t).newbyteorder("<") for t in ("i1", "u1", "i2", "u2", "i4", "u4", "f4", "f8"))
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
FRAMES = ("sensor", "world")


@dataclass(frozen=True)
class CloudMeta:
    """What a cloud's records do not say: its frame, its sensor, when and where it was taken.

    frame : "sensor" (x forward, y left, z up at scan start, REP 103) or "world".
    sensor : the sensor's name (a preset name or the config's), free text.
    scan_start_s : the scan's start time in seconds; per-point ``time`` is relative to it.
    position : (3,) metres, the sensor's position in the world at scan start.
    orientation : (4,) unit quaternion (x, y, z, w), ROS order, the sensor's attitude at scan start.
    A quaternion within 1e-3 of unit length is normalised; anything else is rejected.
    """

    frame: str = "sensor"
    sensor: str = ""
    scan_start_s: float = 0.0
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)

    def __post_init__(self) -> None:
        if self.frame not in FRAMES:
            raise InvalidInputError("meta.frame", f"must be one of {', '.join(FRAMES)}, got {self.frame!r}")
        if not math.isfinite(self.scan_start_s):
            raise InvalidInputError("meta.scan_start_s", f"must be finite, got {self.scan_start_s}")
        object.__setattr__(self, "scan_start_s", float(self.scan_start_s))
        object.__setattr__(self, "position", finite_vector("meta.position", self.position, 3))
        object.__setattr__(self, "orientation", unit_quaternion("meta.orientation", self.orientation))

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready values (lists for the vectors)."""
        d = asdict(self)
        d["position"], d["orientation"] = list(self.position), list(self.orientation)
        return d


def field_names(dtype: np.dtype) -> tuple[str, ...]:
    """A record dtype's field names in order; none for a plain dtype."""
    return dtype.names or ()


def field_dtype(dtype: np.dtype, name: str) -> np.dtype:
    """The dtype of field ``name`` of a record dtype (KeyError if it has no such field)."""
    if dtype.fields is None:
        raise KeyError(name)
    return dtype.fields[name][0]


def finite_vector(name: str, value: Any, n: int) -> tuple[float, ...]:
    """``value`` as a tuple of ``n`` finite floats, or ``InvalidInputError(name, ...)``."""
    try:
        v = tuple(float(c) for c in value)
    except (TypeError, ValueError):
        raise InvalidInputError(name, f"must be {n} numbers, got {value!r}") from None
    if len(v) != n or not all(math.isfinite(c) for c in v):
        raise InvalidInputError(name, f"must be {n} finite numbers, got {value!r}")
    return v


def unit_quaternion(name: str, value: Any) -> tuple[float, float, float, float]:
    """``value`` (x, y, z, w) normalised, if within 1e-3 of unit length; else ``InvalidInputError``."""
    q = finite_vector(name, value, 4)
    norm = math.sqrt(sum(c * c for c in q))
    if abs(norm - 1.0) > 1e-3:
        raise InvalidInputError(name, f"must be a unit quaternion (x, y, z, w), has norm {norm:.6g}")
    x, y, z, w = (c / norm for c in q)
    return x, y, z, w


def cloud_dtype(optional: Iterable[str] = (), *, xyz: Any = np.float32) -> np.dtype:
    """The packed little-endian dtype of a cloud with the required fields and ``optional`` ones.

    optional : names from ``OPTIONAL_FIELDS``, any order (they are put in the table's order).
    xyz : float32 (the default) or float64 for x, y, z.
    """
    optional = list(optional)
    for name in optional:
        if name not in OPTIONAL_FIELDS:
            raise InvalidInputError("fields", f"unknown optional field {name!r}; known: {', '.join(OPTIONAL_FIELDS)}")
    coordinate = np.dtype(xyz).newbyteorder("<")
    if coordinate not in (np.dtype("<f4"), np.dtype("<f8")):
        raise InvalidInputError("xyz", f"must be float32 or float64, got {np.dtype(xyz)}")
    fields = [(n, coordinate if n in _COORDINATES else t) for n, t in REQUIRED_FIELDS.items()]
    fields += [(n, t) for n, t in OPTIONAL_FIELDS.items() if n in optional]
    return np.dtype(fields)


def layout(dtype: Any) -> np.dtype:
    """The dtype writers put a cloud of this dtype in: checked, canonical order, packed, little-endian.

    A driver layout's record (:mod:`sensorsim.io.layouts`, padded or not) is taken as it is, packed.
    Raises ``InvalidInputError`` naming ``cloud.FIELD`` for a missing required field, a known
    field of the wrong type, or an extra that is not a numeric scalar with a plain name.
    """
    if isinstance(dtype, (list, tuple)):
        dtype = _dtype_from_names(dtype)
    dtype = np.dtype(dtype)
    if dtype.names is None:
        raise InvalidInputError("cloud", f"must be a structured array with named fields, got dtype {dtype}")
    driver = packed_driver_dtype(dtype)
    if driver is not None:  # a driver's record (sensorsim.io.layouts): its fields as they are, packed
        return driver
    present = {name: field_dtype(dtype, name) for name in field_names(dtype)}
    missing = [name for name in REQUIRED_FIELDS if name not in present]
    if missing:
        raise InvalidInputError(
            f"cloud.{missing[0]}", f"missing required field; a cloud needs {', '.join(REQUIRED_FIELDS)}"
        )
    coordinate = present["x"].newbyteorder("<")
    if coordinate not in (np.dtype("<f4"), np.dtype("<f8")):
        raise InvalidInputError("cloud.x", f"must be float32 or float64, got {present['x']}")
    fields = []
    for name, expected in KNOWN_FIELDS.items():
        if name not in present:
            continue
        if name in _COORDINATES:
            expected = coordinate
        got = present[name]
        if got.newbyteorder("<") != expected:
            hint = " like x" if name in _COORDINATES else ""
            raise InvalidInputError(f"cloud.{name}", f"must be {expected.name}{hint}, got {got}")
        fields.append((name, expected))
    for name, got in present.items():
        if name in KNOWN_FIELDS:
            continue
        if not _NAME.fullmatch(name):
            raise InvalidInputError(f"cloud.{name}", "an extra field's name must be letters, digits and _")
        if got.shape != () or got.newbyteorder("<") not in _EXTRA_TYPES:
            raise InvalidInputError(
                f"cloud.{name}", f"an extra field must be a scalar (u)int8/16/32 or float32/64, got {got}"
            )
        fields.append((name, got.newbyteorder("<") if got.itemsize > 1 else got))
    return np.dtype(fields)


def _dtype_from_names(names: Iterable[str]) -> np.dtype:
    """A dtype from field names, all of which must be known (``["x", ..., "time", "range"]``)."""
    fields = []
    for name in names:
        if name not in KNOWN_FIELDS:
            raise InvalidInputError("fields", f"unknown field {name!r}; give a dtype for extra fields")
        fields.append((name, KNOWN_FIELDS[name]))
    return np.dtype(fields)


def conform(cloud: Any, dtype: np.dtype, *, name: str = "cloud") -> np.ndarray:
    """``cloud`` as a C-contiguous 1-D array of exactly ``dtype`` (a ``layout`` result).

    No copy when it already is one; otherwise fields are copied by name, so a block with the
    same fields in another order or byte order is accepted, and one with other fields is not.
    """
    if not isinstance(cloud, np.ndarray) or cloud.dtype.names is None:
        raise InvalidInputError(name, "must be a NumPy structured array (one record per point)")
    if cloud.ndim != 1:
        raise InvalidInputError(name, f"must be one-dimensional (one record per point), got shape {cloud.shape}")
    if cloud.dtype == dtype and cloud.flags.c_contiguous:
        return cloud
    have, want = set(field_names(cloud.dtype)), set(field_names(dtype))
    if have != want:
        extra, lacking = sorted(have - want), sorted(want - have)
        field = f"{name}.{(lacking or extra)[0]}"
        raise InvalidInputError(field, f"fields differ from the declared ones (missing {lacking}, unexpected {extra})")
    out = np.empty(cloud.shape[0], dtype=dtype)
    for field in field_names(dtype):
        source = field_dtype(cloud.dtype, field)
        target = field_dtype(dtype, field)
        if source.newbyteorder("<") != target.newbyteorder("<"):
            raise InvalidInputError(f"{name}.{field}", f"must be {target.name}, got {source}")
        out[field] = cloud[field]
    return out


def validate_cloud(cloud: Any) -> np.ndarray:
    """A cloud in its writers' layout (see ``layout`` and ``conform``)."""
    if not isinstance(cloud, np.ndarray) or cloud.dtype.names is None:
        raise InvalidInputError("cloud", "must be a NumPy structured array (one record per point)")
    return conform(cloud, layout(cloud.dtype))
