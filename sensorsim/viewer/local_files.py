"""The files ``sensorsim view`` shows: point clouds read into one structured array with their
``CloudMeta`` (PCD, PLY, LAS, NPZ, NPY), re-sent to the page as the service's frames stream,
and depth or range images (EXR), sent as they are (the page decodes them).

The readers take what sensorsim writes (its ``# sensorsim {json}`` metadata is read back, so a
sensor-frame cloud is placed at its pose) and the common variants of other tools' files: PCD
``ascii`` and ``binary`` (not ``binary_compressed``), PLY ascii and binary of either byte order
(a ``vertex`` element of scalar properties; ``nx ny nz`` read as the normal), LAS through laspy,
NPY/NPZ holding a structured array with x, y, z or an (N, 3) array. Anything else is an
InvalidInputError naming the file.
"""

from __future__ import annotations

import io
import json
import os
import zipfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import CloudMeta
from sensorsim.service import framing

CLOUD_EXTENSIONS = (".pcd", ".ply", ".las", ".npz", ".npy")
IMAGE_EXTENSIONS = (".exr",)
EXR_MAGIC = (20000630).to_bytes(4, "little")
BLOCK_POINTS = 65_536

Kind = Literal["cloud", "image"]

_PCD_TYPES = {("F", 4): "<f4", ("F", 8): "<f8", ("U", 1): "u1", ("U", 2): "<u2", ("U", 4): "<u4", ("U", 8): "<u8",
              ("I", 1): "i1", ("I", 2): "<i2", ("I", 4): "<i4", ("I", 8): "<i8"}  # fmt: skip
_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
              "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
              "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}  # fmt: skip
_PLY_NAMES = {"nx": "normal_x", "ny": "normal_y", "nz": "normal_z"}


@dataclass(frozen=True)
class LocalCloud:
    """points : (N,) structured array, packed little-endian, with x, y, z; meta : its frame and pose."""

    points: np.ndarray
    meta: CloudMeta


def kind_of(path: str | os.PathLike[str], key: str = "file") -> Kind:
    """ "cloud" or "image" by the file's extension; InvalidInputError naming ``key`` otherwise."""
    extension = Path(path).suffix.lower()
    if extension in CLOUD_EXTENSIONS:
        return "cloud"
    if extension in IMAGE_EXTENSIONS:
        return "image"
    known = ", ".join(CLOUD_EXTENSIONS + IMAGE_EXTENSIONS)
    raise InvalidInputError(key, f"{os.fspath(path)!r}: the viewer shows {known} files")


def _read(path: Path, key: str) -> bytes:
    try:
        return path.read_bytes()
    except OSError as error:
        raise InvalidInputError(key, f"cannot read {os.fspath(path)!r}: {error.strerror or error}") from None


def read_image(path: str | os.PathLike[str], key: str = "file") -> bytes:
    """The EXR file's bytes, after a check that it is one."""
    data = _read(Path(path), key)
    if not data.startswith(EXR_MAGIC):
        raise InvalidInputError(key, f"{os.fspath(path)!r} is not an OpenEXR file")
    return data


def read_cloud(path: str | os.PathLike[str], key: str = "file") -> LocalCloud:
    """The points and metadata of a cloud file (see the module docstring)."""
    path = Path(path)
    extension = path.suffix.lower()
    if kind_of(path, key) != "cloud":
        raise InvalidInputError(key, f"{os.fspath(path)!r} is an image, not a point cloud")
    if extension == ".las":
        points, meta = _read_las(path, key)
    else:
        data = _read(path, key)
        try:
            reader = {".pcd": _read_pcd, ".ply": _read_ply, ".npz": _read_npz, ".npy": _read_npy}[extension]
            points, meta = reader(data)
        except (ValueError, KeyError, IndexError, zipfile.BadZipFile, UnicodeDecodeError) as error:
            raise InvalidInputError(
                key, f"{os.fspath(path)!r} is not a readable {extension[1:]} file: {error}"
            ) from None
    missing = [name for name in ("x", "y", "z") if points.dtype.names is None or name not in points.dtype.names]
    if missing:
        raise InvalidInputError(key, f"{os.fspath(path)!r} has no {', '.join(missing)} field")
    try:
        cloud_meta = CloudMeta(**{k: v for k, v in meta.items() if k in CloudMeta.__dataclass_fields__})
    except (InvalidInputError, TypeError) as error:
        raise InvalidInputError(key, f"{os.fspath(path)!r} has unusable sensorsim metadata: {error}") from None
    return LocalCloud(_packed(points), cloud_meta)


def _packed(points: np.ndarray) -> np.ndarray:
    """The same fields, packed, little-endian, scalar (a sub-array field becomes name_0, name_1...)."""
    columns: list[tuple[str, np.ndarray]] = []
    for name in points.dtype.names or ():
        column = points[name]
        if column.ndim == 1:
            columns.append((name, column))
        else:
            columns.extend((f"{name}_{k}", column.reshape(len(points), -1)[:, k]) for k in range(column[0].size))
    dtype = np.dtype([(name, column.dtype.newbyteorder("<")) for name, column in columns])
    out = np.empty(len(points), dtype=dtype)
    for name, column in columns:
        out[name] = column
    return out


def _meta_comment(lines: list[str], prefix: str) -> dict[str, Any]:
    for line in lines:
        if line.startswith(prefix):
            try:
                value = json.loads(line[len(prefix) :])
            except ValueError:
                return {}
            return value if isinstance(value, dict) else {}
    return {}


def _read_pcd(data: bytes) -> tuple[np.ndarray, dict[str, Any]]:
    header: dict[str, list[str]] = {}
    comments: list[str] = []
    at = 0
    while True:
        end = data.index(b"\n", at)
        line = data[at:end].decode("ascii").strip()
        at = end + 1
        if line.startswith("#"):
            comments.append(line)
            continue
        if not line:
            continue
        word, *values = line.split()
        header[word.upper()] = values
        if word.upper() == "DATA":
            break
    names = header["FIELDS"]
    sizes = [int(s) for s in header["SIZE"]]
    types = header["TYPE"]
    counts = [int(c) for c in header.get("COUNT", ["1"] * len(names))]
    if not (len(names) == len(sizes) == len(types) == len(counts)):
        raise ValueError("FIELDS, SIZE, TYPE and COUNT differ in length")
    points = int(header["POINTS"][0]) if "POINTS" in header else int(header["WIDTH"][0]) * int(header["HEIGHT"][0])
    dtype = np.dtype(
        [
            (name if name != "_" else f"_pad{k}", _PCD_TYPES[(t.upper(), s)], (c,) if c > 1 else ())
            for k, (name, s, t, c) in enumerate(zip(names, sizes, types, counts))
        ]
    )
    mode = header["DATA"][0].lower()
    if mode == "binary":
        if len(data) - at < points * dtype.itemsize:
            raise ValueError(f"the data holds {len(data) - at} bytes, not {points} points of {dtype.itemsize}")
        cloud = np.frombuffer(data, dtype=dtype, count=points, offset=at)
    elif mode == "ascii":
        table = np.loadtxt(io.StringIO(data[at:].decode("ascii")), dtype=np.float64, ndmin=2)
        if table.shape[0] != points:
            raise ValueError(f"the data holds {table.shape[0]} rows, not {points}")
        cloud = np.empty(points, dtype=dtype)
        column = 0
        for name, count in zip(dtype.names or (), counts):
            block = table[:, column : column + count]
            cloud[name] = block[:, 0] if count == 1 else block
            column += count
    else:
        raise ValueError(f"DATA {mode} is not read here (binary and ascii are; save without compression)")
    keep = [n for n in dtype.names or () if not n.startswith("_pad")]
    return cloud[keep], _meta_comment(comments, "# sensorsim ")


def _read_ply(data: bytes) -> tuple[np.ndarray, dict[str, Any]]:
    end = data.index(b"end_header")
    lines = data[:end].decode("ascii").splitlines()
    body = end + len(b"end_header")
    body += 2 if data[body : body + 2] == b"\r\n" else 1
    if not lines or lines[0].strip() != "ply":
        raise ValueError("no 'ply' magic line")
    fmt = ""
    elements: list[tuple[str, int, list[tuple[str, str]]]] = []
    comments = []
    for line in lines[1:]:
        words = line.split()
        if not words:
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "comment":
            comments.append(line.strip())
        elif words[0] == "element":
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property":
            if words[1] == "list":
                elements[-1][2].append(("list", words[-1]))
            else:
                elements[-1][2].append((_PLY_TYPES[words[1]], words[2]))
    order = {"binary_little_endian": "<", "binary_big_endian": ">", "ascii": ""}[fmt]
    names = [e[0] for e in elements]
    if "vertex" not in names:
        raise ValueError("no vertex element")
    skipped = 0
    cloud = None
    for name, count, properties in elements:
        if any(t == "list" for t, _ in properties):
            raise ValueError(f"element {name} (up to the vertices) has list properties; the viewer reads scalar ones")
        dtype = np.dtype([(_PLY_NAMES.get(p, p), order + t) for t, p in properties])
        if name == "vertex":
            if fmt == "ascii":
                lines_of_vertices = data[body:].decode("ascii").splitlines()[skipped : skipped + count]
                table = np.zeros((0, len(properties)))
                if count:
                    table = np.loadtxt(lines_of_vertices, dtype=np.float64, ndmin=2)
                cloud = np.empty(count, dtype=dtype)
                for k, field in enumerate(dtype.names or ()):
                    cloud[field] = table[:, k]
            else:
                cloud = np.frombuffer(data, dtype=dtype, count=count, offset=body + skipped)
            break
        skipped += count if fmt == "ascii" else count * dtype.itemsize
    assert cloud is not None  # the vertex element exists (checked above)
    return cloud, _meta_comment(comments, "comment sensorsim ")


def _from_array(array: np.ndarray) -> np.ndarray:
    if array.dtype.names:
        return array.reshape(-1)
    if array.ndim == 2 and array.shape[1] == 3 and array.dtype.kind == "f":
        cloud = np.empty(len(array), dtype=[("x", array.dtype), ("y", array.dtype), ("z", array.dtype)])
        cloud["x"], cloud["y"], cloud["z"] = array[:, 0], array[:, 1], array[:, 2]
        return cloud
    raise ValueError(f"an array of shape {array.shape} and type {array.dtype} is not a point cloud")


def _read_npy(data: bytes) -> tuple[np.ndarray, dict[str, Any]]:
    return _from_array(np.load(io.BytesIO(data), allow_pickle=False)), {}


def _read_npz(data: bytes) -> tuple[np.ndarray, dict[str, Any]]:
    with np.load(io.BytesIO(data), allow_pickle=False) as archive:
        meta: dict[str, Any] = {}
        if "meta" in archive.files:
            try:
                meta = json.loads(str(archive["meta"]))
            except ValueError:
                meta = {}
        name = "points" if "points" in archive.files else archive.files[0]
        return _from_array(archive[name]), meta if isinstance(meta, dict) else {}


def _read_las(path: Path, key: str) -> tuple[np.ndarray, dict[str, Any]]:
    import laspy

    try:
        las = laspy.read(path)
    except Exception as error:  # laspy raises many kinds (LaspyException, ValueError, OSError...)
        raise InvalidInputError(key, f"{os.fspath(path)!r} is not a readable LAS file: {error}") from None
    notes: dict[str, Any] = {}
    for vlr in las.header.vlrs:
        if getattr(vlr, "user_id", "") == "sensorsim" and getattr(vlr, "record_id", None) == 1:
            try:
                notes = json.loads(bytes(vlr.record_data))
            except ValueError:
                notes = {}
    meta = notes.get("meta", {}) if isinstance(notes.get("meta"), dict) else {}
    dimensions = set(las.point_format.dimension_names)
    columns: list[tuple[str, np.ndarray]] = [(axis, np.asarray(getattr(las, axis), dtype=np.float64)) for axis in "xyz"]
    if "intensity" in dimensions:
        full = float(notes.get("intensity_max", 1.0)) if isinstance(notes.get("intensity_max"), (int, float)) else 1.0
        columns.append(("intensity", (np.asarray(las.intensity, dtype=np.float64) / 65535.0 * full).astype(np.float32)))
    for name in ("return_number", "number_of_returns"):
        if name in dimensions:
            columns.append((name, np.asarray(las[name], dtype=np.uint8)))
    if "gps_time" in dimensions:
        start = float(meta.get("scan_start_s", 0.0)) if isinstance(meta.get("scan_start_s"), (int, float)) else 0.0
        columns.append(("time", (np.asarray(las.gps_time, dtype=np.float64) - start).astype(np.float32)))
    for name in las.point_format.extra_dimension_names:
        columns.append((name, np.asarray(las[name])))
    cloud = np.empty(len(las.points), dtype=[(name, column.dtype) for name, column in columns])
    for name, column in columns:
        cloud[name] = column
    return cloud, meta


def cloud_frames(cloud: LocalCloud, name: str) -> Iterator[bytes]:
    """The frames stream (``sensorsim.service.framing``) of a cloud read from a file: one sweep."""
    points = cloud.points
    meta = cloud.meta
    organized = bool(len(points)) and not bool(np.isfinite(points["x"]).all())
    yield framing.json_frame(
        framing.HEADER,
        {
            "version": framing.VERSION,
            "dtype": [[field, points.dtype[field].str] for field in points.dtype.names or ()],
            "itemsize": points.dtype.itemsize,
            "fields": list(points.dtype.names or ()),
            "sensor": meta.sensor or name,
            "frame": meta.frame,
            "sweeps": 1,
            "rays_per_sweep": len(points),
            "shape": [1, len(points)],
            "organized": organized,
        },
    )
    yield framing.json_frame(
        framing.SWEEP,
        {
            "sweep": 0,
            "scan_start_s": meta.scan_start_s,
            "position": list(meta.position),
            "orientation": list(meta.orientation),
        },
    )
    for start in range(0, len(points), BLOCK_POINTS):
        yield framing.frame(framing.DATA, points[start : start + BLOCK_POINTS].tobytes())
    yield framing.json_frame(framing.END, {"points": len(points), "rays": len(points), "sweeps": 1, "seconds": 0.0})
