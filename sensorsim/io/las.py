"""LAS 1.4, point data format 6, written with laspy.

How the cloud's fields land in a LAS point (ASPRS "LAS Specification 1.4 - R15"):

- x, y, z: scaled int32, ``X = round((x - offset) / scale)``, computed in float64. The scale
  is 1 mm by default (``scale=``), so a coordinate is off by at most half of it. The offset is
  the sensor position rounded to whole metres for a world-frame cloud and 0 for a sensor-frame
  one; int32 then reaches +-2,147 km from it at 1 mm, so a city in UTM or national-grid
  coordinates (1e5..1e6 m) keeps millimetres. A whole-file write whose points do not fit around
  that offset uses the midpoint of their bounds instead; a streamed one cannot, and raises.
  NaN coordinates (misses in an organised cloud) cannot be stored and are rejected.
- intensity: ``round(clip(intensity / intensity_max, 0, 1) * 65535)`` as uint16, with
  ``intensity_max = 1.0`` by default (the measurement model's intensity is 0..1).
- time: ``gps_time = meta.scan_start_s + time`` in float64, in ``scan_start_s``'s own time base
  (the GPS-time-type bit is left at 0: no conversion to an adjusted GPS epoch is made).
- return_number / number_of_returns: copied (LAS wants both in 1..15). A cloud without them is
  single-return (1 of 1); one with ``return_number`` all 1 and no ``number_of_returns`` too.
- ring and every other field (range, ids, normals, incidence, extras): LAS extra-bytes
  dimensions of the same name and type, without min/max statistics. ``ring`` is not squeezed into ``user_data`` (8 bits)
  or ``point_source_id`` (which LAS reserves for the flight line).
- A VLR (user id ``sensorsim``, record 1) holds JSON: the ``CloudMeta`` and the intensity
  scale. The WKT bit is set, as the specification asks of formats 6..10; no CRS is written.

Streaming: laspy's ``LasWriter`` writes points in chunks, but it completes the header (point
count, bounds, counts by return) at the end by seeking back, so ``LasStreamWriter`` needs a
seekable file. A forward-only stream (HTTP) gets the whole file: ``las_chunks`` spools the
file (in memory up to 64 MiB, then on disk) and yields it once it is complete.
"""

from __future__ import annotations

import datetime
import json
import tempfile
from collections.abc import Iterable, Iterator
from typing import Any

import laspy
import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import CloudMeta, conform, field_dtype, field_names, layout, validate_cloud
from sensorsim.io.stream import ByteSink, output

POINT_FORMAT = 6
DEFAULT_SCALE_M = 0.001
INTENSITY_FULL_SCALE = 65535
#: Fields that map to LAS's own dimensions; every other field becomes an extra-bytes dimension.
_STANDARD = ("x", "y", "z", "intensity", "time", "return_number", "number_of_returns")
_DESCRIPTIONS = {
    "ring": "channel, 0 = lowest elevation",
    "range": "range along the beam, m",
    "primitive_id": "triangle hit, -1 for none",
    "geometry_id": "mesh hit, -1 for none",
    "normal_x": "surface normal x",
    "normal_y": "surface normal y",
    "normal_z": "surface normal z",
    "incidence_deg": "beam incidence angle, degrees",
}
_INT32 = np.iinfo(np.int32)
_SPOOL_BYTES = 64 * 2**20
_CHUNK_BYTES = 2**20


def default_offset(meta: CloudMeta) -> np.ndarray:
    """The offset a streamed file uses: the sensor position in whole metres (world frame), else 0."""
    if meta.frame == "world":
        return np.round(np.asarray(meta.position, dtype=np.float64))
    return np.zeros(3)


class LasStreamWriter:
    """Writes a LAS file to a seekable ``file`` as blocks of points arrive (laspy's ``LasWriter``).

    fields : a cloud dtype or a list of known field names (``cloud.layout``).
    offset : (3,) metres; default ``default_offset(meta)``. scale : metres per integer step.
    intensity_max : the intensity written as 65535. creation_date : the header's date (today).
    ``close()`` completes the header; the file is left open. Usable as a context manager.
    """

    def __init__(
        self,
        file: ByteSink,
        fields: Any,
        meta: CloudMeta,
        *,
        offset: Any = None,
        scale: float = DEFAULT_SCALE_M,
        intensity_max: float = 1.0,
        creation_date: datetime.date | None = None,
    ):
        seekable = getattr(file, "seekable", None)
        if seekable is None or not seekable():
            raise InvalidInputError(
                "file", "LAS needs a seekable file (its header is completed at the end); use las_chunks for a stream"
            )
        if not (scale > 0.0 and np.isfinite(scale)):
            raise InvalidInputError("scale", f"must be a positive number of metres, got {scale}")
        if not (intensity_max > 0.0 and np.isfinite(intensity_max)):
            raise InvalidInputError("intensity_max", f"must be positive, got {intensity_max}")
        self.dtype = layout(fields)
        self.meta = meta
        self.offset = default_offset(meta) if offset is None else _vector3("offset", offset)
        self.scale = float(scale)
        self.intensity_max = float(intensity_max)
        self.closed = False
        self.header = self._header(creation_date)
        self._writer = laspy.LasWriter(file, self.header, closefd=False)

    def _header(self, creation_date: datetime.date | None) -> laspy.LasHeader:
        header = laspy.LasHeader(version="1.4", point_format=POINT_FORMAT)
        header.offsets = self.offset
        header.scales = np.full(3, self.scale)
        header.global_encoding.wkt = True
        header.system_identifier = _ascii(self.meta.sensor or "sensorsim", 32)
        header.generating_software = "sensorsim"
        if creation_date is not None:
            header.creation_date = creation_date
        extra = [n for n in field_names(self.dtype) if n not in _STANDARD]
        header.add_extra_dims(
            [laspy.ExtraBytesParams(n, field_dtype(self.dtype, n), _DESCRIPTIONS.get(n, "")) for n in extra]
        )
        for vlr in header.vlrs.get("ExtraBytesVlr"):
            for struct in vlr.extra_bytes_structs:
                # laspy 2.7 fills an extra dimension's min/max from the first point of each chunk
                # (laspy issue #346); the statistics are optional in LAS, so claim none.
                struct.options &= ~(struct.MIN_BIT_MASK | struct.MAX_BIT_MASK)
        notes = {
            "meta": self.meta.to_dict(),
            "intensity": f"uint16 = round(clip(intensity / {self.intensity_max!r}, 0, 1) * {INTENSITY_FULL_SCALE})",
            "intensity_max": self.intensity_max,
            "gps_time": "meta.scan_start_s + time, s",
        }
        header.vlrs.append(
            laspy.VLR("sensorsim", 1, "cloud metadata, JSON", json.dumps(notes, separators=(",", ":")).encode())
        )
        return header

    def write(self, block: np.ndarray) -> None:
        if self.closed:
            raise InvalidInputError("block", "the writer is closed")
        block = conform(block, self.dtype, name="block")
        if block.shape[0]:
            self._writer.write_points(self._record(block))

    def _record(self, block: np.ndarray) -> laspy.PackedPointRecord:
        record = laspy.PackedPointRecord.zeros(block.shape[0], self.header.point_format)
        for axis, name in enumerate(("x", "y", "z")):
            record[name.upper()] = _scaled(name, block[name], self.offset[axis], self.scale)
        level = np.clip(block["intensity"].astype(np.float64) / self.intensity_max, 0.0, 1.0)
        record["intensity"] = np.round(np.nan_to_num(level) * INTENSITY_FULL_SCALE).astype(np.uint16)
        record["gps_time"] = self.meta.scan_start_s + block["time"].astype(np.float64)
        returns, count = _returns(block)
        record["return_number"], record["number_of_returns"] = returns, count
        for name in field_names(self.dtype):
            if name not in _STANDARD:
                record[name] = block[name]
        return record

    def close(self) -> None:
        if not self.closed:
            self.closed = True
            self._writer.close()

    def __enter__(self) -> LasStreamWriter:
        return self

    def __exit__(self, kind, value, traceback) -> None:
        if kind is None:
            self.close()


def _vector3(name: str, value: Any) -> np.ndarray:
    v = np.asarray(value, dtype=np.float64)
    if v.shape != (3,) or not np.all(np.isfinite(v)):
        raise InvalidInputError(name, f"must be 3 finite numbers, got {value!r}")
    return v


def _ascii(text: str, size: int) -> str:
    return text.encode("ascii", "replace").decode("ascii")[:size]


def _scaled(name: str, values: np.ndarray, offset: float, scale: float) -> np.ndarray:
    """int32 steps of ``scale`` from ``offset``; rejects NaN and what int32 cannot reach."""
    steps = np.round((values.astype(np.float64) - offset) / scale)
    if not np.all(np.isfinite(steps)):
        raise InvalidInputError(f"cloud.{name}", "LAS cannot store NaN or infinite coordinates; drop the misses first")
    if steps.size and (steps.min() < _INT32.min or steps.max() > _INT32.max):
        far = values[np.argmax(np.abs(steps))]
        raise InvalidInputError(
            f"cloud.{name}",
            f"{float(far)!r} m is too far from the LAS offset {offset!r} m for a scale of {scale!r} m (int32 steps)",
        )
    return steps.astype(np.int32)


def _returns(block: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    names = field_names(block.dtype)
    n = block.shape[0]
    if "return_number" not in names:
        if "number_of_returns" in names:
            raise InvalidInputError("cloud.return_number", "number_of_returns is given without return_number")
        return np.ones(n, np.uint8), np.ones(n, np.uint8)
    returns = block["return_number"]
    if "number_of_returns" in names:
        count = block["number_of_returns"]
    elif np.all(returns == 1):
        count = np.ones(n, np.uint8)
    else:
        raise InvalidInputError("cloud.number_of_returns", "LAS needs it for a cloud with return numbers other than 1")
    if np.any((returns < 1) | (returns > 15)):
        raise InvalidInputError("cloud.return_number", "LAS holds return numbers 1..15")
    if np.any((count < returns) | (count > 15)):
        raise InvalidInputError("cloud.number_of_returns", "must be in return_number..15 on every point")
    return returns, count


def _whole_file_offset(cloud: np.ndarray, meta: CloudMeta, scale: float) -> np.ndarray:
    """``default_offset(meta)`` if every point fits around it, else the midpoint of the bounds."""
    offset = default_offset(meta)
    finite = [v[np.isfinite(v)] for v in (cloud[n].astype(np.float64) for n in ("x", "y", "z"))]
    if any(v.size == 0 for v in finite):
        return offset  # nothing to fit (or NaN everywhere, which the writer rejects)
    lo, hi = np.array([v.min() for v in finite]), np.array([v.max() for v in finite])
    if np.all(np.maximum(np.abs(lo - offset), np.abs(hi - offset)) / scale < _INT32.max):
        return offset
    return np.round(0.5 * (lo + hi))


def write_las(path_or_file: Any, cloud: np.ndarray, meta: CloudMeta, **options: Any) -> None:
    """Writes a whole cloud as LAS 1.4 (options as for ``LasStreamWriter``)."""
    cloud = validate_cloud(cloud)
    scale = options.get("scale", DEFAULT_SCALE_M)
    if options.get("offset") is None and scale > 0.0:  # a bad scale is reported by the writer
        options["offset"] = _whole_file_offset(cloud, meta, float(scale))
    with output(path_or_file) as f:
        if getattr(f, "seekable", lambda: False)():
            with LasStreamWriter(f, cloud.dtype, meta, **options) as writer:
                writer.write(cloud)
        else:
            for chunk in las_chunks([cloud], cloud.dtype, meta, **options):
                f.write(chunk)


def las_chunks(blocks: Iterable[np.ndarray], fields: Any, meta: CloudMeta, **options: Any) -> Iterator[bytes]:
    """A LAS file as byte chunks, for a forward-only stream: all of them come once the last block
    is in (the header needs the count and bounds), the file spooled meanwhile."""
    with tempfile.SpooledTemporaryFile(max_size=_SPOOL_BYTES) as spool:
        with LasStreamWriter(spool, fields, meta, **options) as writer:
            for block in blocks:
                writer.write(block)
        spool.seek(0)
        while chunk := spool.read(_CHUNK_BYTES):
            yield chunk
