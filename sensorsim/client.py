"""A small client of the sensorsim HTTP service, for robotics scripts (standard library only).

    from sensorsim.client import Client
    client = Client("http://127.0.0.1:8000", api_key=None)
    scene = client.upload("street.glb")                      # {"id": ..., "stats": {...}}
    points = client.scan(scene["id"], "ouster_os1_128", position=[0, 0, 1.8])   # structured array
    pcd = client.scan_bytes(scene["id"], "velodyne_vlp16", position=[0, 0, 1.8], format="pcd")
    depth = client.depth(scene["id"], "realsense_d435", position=[0, 0, 1.0])  # (H, W) float32

Errors come back as :class:`ApiError` with the server's ``status``, ``error``, ``detail`` and
``field``.
"""

from __future__ import annotations

import io
import json
import os
import re
import secrets
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Iterable, Iterator, Sequence
from typing import Any

import numpy as np

from sensorsim.service import framing

__all__ = ["Client", "ApiError", "Scan", "decode_scan"]


class ApiError(Exception):
    """An error answer of the service (or a stream that ended with an ``E`` frame)."""

    def __init__(self, status: int, error: str, detail: str, field: str | None = None):
        self.status = status
        self.error = error
        self.detail = detail
        self.field = field
        where = f" [{field}]" if field else ""
        super().__init__(f"{status} {error}{where}: {detail}")


class Scan:
    """A decoded ``frames`` stream: one structured array per sweep, with the header and poses."""

    def __init__(self, header: dict, sweeps: list[dict], points: list[np.ndarray], end: dict):
        self.header = header
        self.sweeps = sweeps
        self.points = points
        self.end = end

    @property
    def cloud(self) -> np.ndarray:
        """All points of all sweeps, concatenated."""
        return np.concatenate(self.points) if self.points else np.zeros(0, dtype=_records_dtype(self.header["dtype"]))


def decode_scan(frames: Iterable[tuple[bytes, bytes]]) -> Scan:
    """The :class:`Scan` of a ``frames`` stream's (kind, payload) pairs. Raises ApiError for an
    ``E`` frame (the server's error), a stream cut before its ``Z`` frame (``truncated``) and
    anything else that is not a well-formed stream (``malformed_stream``, saying what): frames
    out of order, JSON that does not parse, records that do not fit the header's dtype."""
    header: dict | None = None
    sweeps: list[dict] = []
    points: list[list[np.ndarray]] = []
    dtype: np.dtype | None = None
    try:
        for kind, payload in frames:
            if kind == framing.ERROR:
                problem = _json_object(payload, "E")
                raise ApiError(
                    200, str(problem.get("error", "error")), str(problem.get("detail", "")), problem.get("field")
                )
            if kind == framing.HEADER:
                if header is not None:
                    raise _malformed("a second H frame")
                header = _json_object(payload, "H")
                dtype = _records_dtype(header.get("dtype"))
            elif dtype is None:
                raise _malformed(f"a {kind!r} frame before the H frame")
            elif kind == framing.SWEEP:
                sweeps.append(_json_object(payload, "S"))
                points.append([])
            elif kind == framing.DATA:
                if not points:
                    raise _malformed("a D frame before any S frame")
                if len(payload) % dtype.itemsize:
                    raise _malformed(f"a D frame of {len(payload)} bytes, not whole records of {dtype.itemsize}")
                points[-1].append(np.frombuffer(payload, dtype=dtype))
            elif kind == framing.END:
                per_sweep = [np.concatenate(p) if p else np.zeros(0, dtype=dtype) for p in points]
                assert header is not None, "dtype comes from the header"
                return Scan(header, sweeps, per_sweep, _json_object(payload, "Z"))
            else:
                raise _malformed(f"an unknown frame kind {kind!r}")
    except framing.FrameError as error:
        raise ApiError(200, "truncated", str(error)) from None
    raise ApiError(200, "truncated", "the scan stream ended before its end frame")


def _malformed(what: str) -> ApiError:
    return ApiError(200, "malformed_stream", f"the scan stream is not well formed: {what}")


def _json_object(payload: bytes, kind: str) -> dict:
    try:
        value = json.loads(payload)
    except (ValueError, RecursionError):  # UnicodeDecodeError is a ValueError
        raise _malformed(f"the {kind} frame is not JSON") from None
    if not isinstance(value, dict):
        raise _malformed(f"the {kind} frame is not a JSON object")
    return value


#: a record field's format in a header: a plain number, with its byte order (what NumPy's ``str``
#: of such a dtype gives: ``<f4``, ``<u2``, ``|u1``), or unnamed padding (``|V4``: a driver layout's,
#: see sensorsim.io.layouts); nothing else reaches NumPy's dtype parser
_NUMBER_FORMAT = re.compile(r"[<>|=]?(?:[iu][1248]|f[248]|b1)")
_PADDING_FORMAT = re.compile(r"\|V([1-9][0-9]{0,3})")


def _records_dtype(fields: Any) -> np.dtype:
    """The records' NumPy dtype from the header's ``[[name, format], ...]`` (NumPy's ``descr``):
    named plain numbers, and unnamed padding between them."""
    shown = str(fields)[:80]
    if not isinstance(fields, list) or not fields:
        raise _malformed(f"the H frame's dtype {shown!r} is not a list of [name, format]")
    items = []
    for field in fields:
        if not (isinstance(field, list) and len(field) == 2 and all(isinstance(part, str) for part in field)):
            raise _malformed(f"the H frame's dtype {shown!r} is not a list of [name, format]")
        name, code = field
        if not (name and _NUMBER_FORMAT.fullmatch(code)) and not (not name and _PADDING_FORMAT.fullmatch(code)):
            raise _malformed(f"the H frame's dtype field {field!r} is not a named number or padding")
        items.append((name, code))
    if all(not name for name, _ in items):
        raise _malformed(f"the H frame's dtype {shown!r} holds no field")
    try:
        return np.lib.format.descr_to_dtype(items)
    except (TypeError, ValueError):  # a name given twice
        raise _malformed(f"the H frame's dtype {shown!r} is not a record of named numbers") from None


class Client:
    """base_url : ``http://host:port``; api_key : sent as ``X-API-Key`` when given;
    timeout : seconds per socket operation."""

    def __init__(self, base_url: str, *, api_key: str | None = None, timeout: float = 300.0):
        self.base_url = base_url.rstrip("/")
        self.api_key = api_key
        self.timeout = timeout
        host = urllib.parse.urlsplit(self.base_url).hostname or ""
        # a server on this machine is reached directly, whatever proxy the environment names
        handlers = [urllib.request.ProxyHandler({})] if host in ("127.0.0.1", "localhost", "::1") else []
        self._opener = urllib.request.build_opener(*handlers)

    # ----------------------------------------------------------------------------- scenes

    def upload(self, mesh: str | os.PathLike | bytes, *, file_name: str | None = None) -> dict:
        """Store a mesh (a path, or bytes with ``file_name`` giving the format); its record."""
        if isinstance(mesh, (bytes, bytearray)):
            data, name = bytes(mesh), file_name or "scene"
        else:
            with open(mesh, "rb") as handle:
                data = handle.read()
            name = file_name or os.path.basename(os.fspath(mesh))
        boundary = secrets.token_hex(16)
        safe_name = name.replace('"', "").replace("\r", "").replace("\n", "")
        body = (
            (
                f'--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="{safe_name}"\r\n'
                f"Content-Type: application/octet-stream\r\n\r\n"
            ).encode()
            + data
            + f"\r\n--{boundary}--\r\n".encode()
        )
        return self._json("POST", "/v1/scenes", body, f"multipart/form-data; boundary={boundary}")

    def scenes(self) -> list[dict]:
        return self._json("GET", "/v1/scenes")["scenes"]

    def scene(self, scene_id: str) -> dict:
        return self._json("GET", f"/v1/scenes/{scene_id}")

    def delete(self, scene_id: str) -> None:
        with self._open("DELETE", f"/v1/scenes/{scene_id}"):
            pass

    def sensors(self) -> list[dict]:
        return self._json("GET", "/v1/sensors")["sensors"]

    def health(self) -> dict:
        return self._json("GET", "/healthz")

    # ----------------------------------------------------------------------------- scans

    def scan_bytes(
        self,
        scene_id: str,
        sensor: str | dict,
        *,
        position: Sequence[float] | None = None,
        orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        trajectory: Sequence[dict] | None = None,
        format: str = "frames",
        **options: Any,
    ) -> bytes:
        """The scan's response body as bytes (a PCD/PLY/LAS/NPY/NPZ file, or the frames stream)."""
        with self._open(
            "POST",
            f"/v1/scenes/{scene_id}/scan",
            self._scan_body(sensor, position, orientation, trajectory, format, options),
            "application/json",
        ) as r:
            return r.read()

    def iter_frames(
        self,
        scene_id: str,
        sensor: str | dict,
        *,
        position: Sequence[float] | None = None,
        orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        trajectory: Sequence[dict] | None = None,
        **options: Any,
    ) -> Iterator[tuple[bytes, bytes]]:
        """(kind, payload) of each frame as it arrives (see :mod:`sensorsim.service.framing`)."""
        body = self._scan_body(sensor, position, orientation, trajectory, "frames", options)
        with self._open("POST", f"/v1/scenes/{scene_id}/scan", body, "application/json") as response:
            yield from framing.read_frames(response)

    def scan_frames(self, scene_id: str, sensor: str | dict, **kwargs: Any) -> Scan:
        """A whole ``frames`` scan, decoded (raises ApiError for an ``E`` frame or a cut stream)."""
        return decode_scan(self.iter_frames(scene_id, sensor, **kwargs))

    def scan(self, scene_id: str, sensor: str | dict, **kwargs: Any) -> np.ndarray:
        """The points of a scan as one NumPy structured array (all sweeps)."""
        return self.scan_frames(scene_id, sensor, **kwargs).cloud

    def depth_bytes(
        self,
        scene_id: str,
        sensor: str | dict,
        *,
        position: Sequence[float],
        orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        **options: Any,
    ) -> bytes:
        """The OpenEXR file of a depth (or range) image; ``options`` are the request's other
        fields (``ideal``, ``seed``, ``fields``)."""
        body = json.dumps(
            {
                "sensor": sensor,
                "pose": {"position": [float(v) for v in position], "orientation": [float(v) for v in orientation]},
                **options,
            }
        ).encode()
        with self._open("POST", f"/v1/scenes/{scene_id}/depth", body, "application/json") as response:
            return response.read()

    def depth(
        self,
        scene_id: str,
        sensor: str | dict,
        *,
        position: Sequence[float],
        orientation: Sequence[float] = (0.0, 0.0, 0.0, 1.0),
        **options: Any,
    ) -> np.ndarray:
        """The (H, W) float32 ``Z`` channel of the image, metres, NaN where invalid (needs OpenEXR);
        ``options`` as for :meth:`depth_bytes`."""
        import OpenEXR

        data = self.depth_bytes(scene_id, sensor, position=position, orientation=orientation, **options)
        with OpenEXR.File(io.BytesIO(data)) as exr:
            return np.array(exr.channels()["Z"].pixels, dtype=np.float32)

    # ----------------------------------------------------------------------------- plumbing

    @staticmethod
    def _scan_body(sensor, position, orientation, trajectory, format, options) -> bytes:
        body: dict[str, Any] = {"sensor": sensor, "format": format, **options}
        if trajectory is not None:
            body["trajectory"] = list(trajectory)
        else:
            if position is None:
                raise ValueError("give position (and orientation) or trajectory")
            body["pose"] = {"position": [float(v) for v in position], "orientation": [float(v) for v in orientation]}
        return json.dumps(body).encode()

    def _json(self, method: str, path: str, body: bytes | None = None, content_type: str | None = None) -> Any:
        with self._open(method, path, body, content_type) as response:
            return json.loads(response.read())

    def _open(self, method: str, path: str, body: bytes | None = None, content_type: str | None = None):
        request = urllib.request.Request(self.base_url + path, data=body, method=method)
        if content_type:
            request.add_header("Content-Type", content_type)
        if self.api_key:
            request.add_header("X-API-Key", self.api_key)
        try:
            return self._opener.open(request, timeout=self.timeout)
        except urllib.error.HTTPError as error:
            raw = error.read()
            try:
                problem = json.loads(raw)
            except ValueError:
                problem = {"error": "http_error", "detail": raw.decode("utf-8", errors="replace")[:500]}
            raise ApiError(
                error.code, problem.get("error", "http_error"), problem.get("detail", ""), problem.get("field")
            ) from None
