"""The scene store: uploaded meshes kept on disk, content-addressed, written atomically.

Layout under ``data_dir`` (nothing else is written there)::

    .lock                      flock(2) target: commits share it, recovery and deletes take it alone
    scenes/<id>.<format>       the uploaded bytes, exactly as received
    scenes/<id>.json           the sidecar: name, format, size, sha256, time, statistics
    scenes/.tmp-<random>       an upload or sidecar being written (never read as a scene)

**Identity.** ``id = sha256(format ":" sha256(bytes))`` in hex (64 characters): the same bytes in
the same format are one scene, whoever uploads them and however often. Ids are checked against
``^[0-9a-f]{64}$`` before they are used in a path, so no id can name a file outside ``scenes/``.

**Durability.** A scene is acknowledged (the upload answers) only once both files are durable:
the mesh is streamed to a temporary file in ``scenes/`` and fsynced, renamed to its final name,
the directory fsynced; then the sidecar is written the same way. The sidecar is the commit
record: a mesh without one was never acknowledged. A crash at any point leaves either the old
state or the new one plus files that :meth:`SceneStore.open` removes (temporary files, meshes
without a sidecar).

**Several processes** (uvicorn workers) may share one ``data_dir``: every in-progress temporary
file is flock'ed by its writer, so recovery removes only those whose writer has died; recovery
and deletes hold ``.lock`` exclusively and commits hold it shared, so recovery never takes a
committed mesh for an orphan while its sidecar is being written.
"""

from __future__ import annotations

import datetime as _dt
import errno
import fcntl
import hashlib
import json
import logging
import os
import re
import secrets
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError, LimitExceededError, NotFoundError, StorageFullError
from sensorsim.geometry.loading import load_meshes
from sensorsim.geometry.scene import Scene
from sensorsim.service.formats import MESH_FORMATS, SNIFF_BYTES, format_from_name, sniff_format
from sensorsim.service.scene_cache import LruCache

__all__ = ["SceneRecord", "SceneStore", "PendingUpload", "SCENE_ID_PATTERN", "check_scene_id"]

log = logging.getLogger("sensorsim.store")

SCENE_ID_PATTERN = re.compile(r"^[0-9a-f]{64}$")
_TEMP_PREFIX = ".tmp-"
_SIDECAR_VERSION = 1
_NAME_LIMIT = 255


def check_scene_id(scene_id: Any) -> str:
    """``scene_id`` if it is a well-formed id, else InvalidInputError (field ``scene_id``)."""
    if not isinstance(scene_id, str) or not SCENE_ID_PATTERN.match(scene_id):
        shown = scene_id if not isinstance(scene_id, str) or len(scene_id) <= 80 else scene_id[:77] + "..."
        raise InvalidInputError("scene_id", f"must be 64 lower-case hex digits (a sha256), got {shown!r}")
    return scene_id


@dataclass(frozen=True)
class SceneRecord:
    """What the store knows about one acknowledged scene (the sidecar's content)."""

    id: str
    name: str
    format: str
    bytes: int
    sha256: str
    created: str
    stats: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return {
            "id": self.id,
            "name": self.name,
            "format": self.format,
            "bytes": self.bytes,
            "sha256": self.sha256,
            "created": self.created,
            "stats": dict(self.stats),
        }

    @classmethod
    def from_dict(cls, data: dict) -> SceneRecord:
        return cls(
            id=check_scene_id(data["id"]),
            name=str(data["name"]),
            format=str(data["format"]),
            bytes=int(data["bytes"]),
            sha256=str(data["sha256"]),
            created=str(data["created"]),
            stats=dict(data.get("stats") or {}),
        )


class PendingUpload:
    """An upload being streamed into a temporary file of the store (see :meth:`SceneStore.begin_upload`).

    ``write`` enforces the size limit as bytes arrive; ``abort`` removes the file. Either
    :meth:`SceneStore.commit` or ``abort`` must end it (it is also a context manager that aborts
    on leaving unless committed).
    """

    def __init__(self, directory: Path, file_name: str | None, max_bytes: int):
        self.file_name = file_name
        self.max_bytes = max_bytes
        self.size = 0
        self.head = b""
        self._hash = hashlib.sha256()
        self.path = directory / f"{_TEMP_PREFIX}{secrets.token_hex(8)}.part"
        try:
            fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o644)
        except OSError as error:
            if _is_disk_full(error):  # no inode left
                raise _storage_full() from None
            raise
        # held until the file is renamed or removed: tells recovery in another process that
        # this file's writer is alive (the lock dies with the process)
        fcntl.flock(fd, fcntl.LOCK_EX)
        self._file = os.fdopen(fd, "wb")
        self.done = False

    def write(self, data: bytes) -> None:
        if self.done:
            raise RuntimeError("upload already finished")
        if self.size + len(data) > self.max_bytes:
            self.abort()
            raise LimitExceededError(
                "file",
                f"the upload is larger than the limit of {self.max_bytes} bytes",
                limit=self.max_bytes,
                value=self.size + len(data),
            )
        if len(self.head) < SNIFF_BYTES:
            self.head += data[: SNIFF_BYTES - len(self.head)]
        self._hash.update(data)
        with _disk_full_aborts(self):
            self._file.write(data)
        self.size += len(data)

    @property
    def sha256(self) -> str:
        return self._hash.hexdigest()

    def _finish_writing(self) -> None:
        with _disk_full_aborts(self):
            self._file.flush()
            os.fsync(self._file.fileno())

    def _close(self) -> None:
        if not self._file.closed:
            self._file.close()  # releases the flock

    def abort(self) -> None:
        if self.done:
            return
        self.done = True
        try:
            self._close()
        except OSError:
            pass  # the buffered rest could not be written (a full disk): the file goes anyway
        try:
            os.unlink(self.path)
        except FileNotFoundError:
            pass

    def __enter__(self) -> PendingUpload:
        return self

    def __exit__(self, *exc: Any) -> None:
        self.abort()


class SceneStore:
    """Scenes on disk plus a bounded cache of built :class:`~sensorsim.Scene` objects.

    data_dir : folder of the store (created if missing).
    max_upload_bytes : largest upload accepted (LimitExceededError, field ``file``, while reading).
    max_triangles : most triangles in one scene (LimitExceededError, field ``file``, after parsing).
    cache_size : built scenes kept in memory (least recently used dropped first).
    threads : threads for BVH builds (None: every core).
    """

    def __init__(
        self,
        data_dir: str | os.PathLike,
        *,
        max_upload_bytes: int = 256 * 2**20,
        max_triangles: int = 20_000_000,
        cache_size: int = 8,
        threads: int | None = None,
    ):
        self.data_dir = Path(data_dir)
        self.scenes_dir = self.data_dir / "scenes"
        self.max_upload_bytes = int(max_upload_bytes)
        self.max_triangles = int(max_triangles)
        self.threads = threads
        self.cache: LruCache[Any] = LruCache(cache_size)
        self._opened = False
        self._lock = threading.Lock()

    # ----------------------------------------------------------------------------- lifecycle

    def open(self) -> SceneStore:
        """Create the folders and recover from a crash: remove temporary files whose writer is
        gone, meshes without a sidecar, and sidecars without a mesh. Returns self."""
        self.scenes_dir.mkdir(parents=True, exist_ok=True)
        with self._store_lock(exclusive=True):
            removed = self._recover()
        if removed:
            log.info("store recovery", extra={"fields": {"removed": removed, "data_dir_entries": len(self._entries())}})
        self._opened = True
        return self

    def close(self) -> None:
        self.cache.clear()
        self._opened = False

    @property
    def is_open(self) -> bool:
        return self._opened

    def _recover(self) -> list[str]:
        removed: list[str] = []
        names = set(self._entries())
        for name in sorted(names):
            path = self.scenes_dir / name
            if name.startswith(_TEMP_PREFIX):
                if self._writer_gone(path):
                    _unlink(path)
                    removed.append(name)
                continue
            stem, _, suffix = name.partition(".")
            if not SCENE_ID_PATTERN.match(stem):
                continue  # not ours: leave it alone
            if suffix in MESH_FORMATS and f"{stem}.json" not in names:
                _unlink(path)
                removed.append(name)
            elif suffix == "json" and not any(f"{stem}.{fmt}" in names for fmt in MESH_FORMATS):
                _unlink(path)
                removed.append(name)
        if removed:
            _fsync_dir(self.scenes_dir)
        return removed

    @staticmethod
    def _writer_gone(path: Path) -> bool:
        try:
            fd = os.open(path, os.O_RDONLY | os.O_CLOEXEC)
        except FileNotFoundError:
            return False
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as error:
            if error.errno in (errno.EWOULDBLOCK, errno.EAGAIN, errno.EACCES):
                return False
            raise
        finally:
            os.close(fd)
        return True

    def _entries(self) -> list[str]:
        try:
            return os.listdir(self.scenes_dir)
        except FileNotFoundError:
            return []

    @contextmanager
    def _store_lock(self, *, exclusive: bool) -> Iterator[None]:
        fd = os.open(self.data_dir / ".lock", os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH)
            yield
        finally:
            os.close(fd)

    # ----------------------------------------------------------------------------- uploads

    def begin_upload(self, file_name: str | None) -> PendingUpload:
        """A temporary file to stream an upload into. The format named by ``file_name``'s
        extension is checked now (UnsupportedMediaError before any byte is stored)."""
        format_from_name(file_name)
        return PendingUpload(self.scenes_dir, file_name, self.max_upload_bytes)

    def commit(self, upload: PendingUpload) -> tuple[SceneRecord, bool]:
        """Parse, check and store a finished upload; returns (record, created).

        ``created`` is False when the same content was already stored (the upload is dropped and
        the existing record returned). Raises InvalidInputError (field ``file``) for an empty or
        unparseable mesh, UnsupportedMediaError when the format cannot be told,
        LimitExceededError for too many triangles; in every failure the upload is removed.
        Blocking (parses and builds): call it off the event loop.
        """
        try:
            if upload.size == 0:
                raise InvalidInputError("file", "the upload is empty")
            upload._finish_writing()
            fmt = format_from_name(upload.file_name) or sniff_format(upload.head, upload.size)
            scene_id = hashlib.sha256(f"{fmt}:{upload.sha256}".encode()).hexdigest()
            existing = self._read_sidecar(scene_id)
            if existing is not None:
                upload.abort()
                return existing, False
            scene, shape = self._build(upload.path, fmt, _clean_name(upload.file_name) or "the upload")
            stats = _scene_stats(scene, shape)
            record = SceneRecord(
                id=scene_id,
                name=_clean_name(upload.file_name) or f"scene.{fmt}",
                format=fmt,
                bytes=upload.size,
                sha256=upload.sha256,
                created=_dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
                stats=stats,
            )
            with self._store_lock(exclusive=False):
                final = self._mesh_path(scene_id, fmt)
                os.replace(upload.path, final)
                upload.done = True
                upload._close()
                try:
                    _fsync_dir(self.scenes_dir)
                    self._write_sidecar(record)
                except BaseException as error:
                    _unlink(final)  # a mesh without its sidecar is no scene: back to what was stored
                    if _is_disk_full(error):
                        raise _storage_full() from None
                    raise
            self.cache.put(scene_id, scene)
            return record, True
        finally:
            upload.abort()  # no-op once committed

    def _build(self, path: Path, fmt: str, label: str) -> tuple[Any, dict]:
        """(built Scene, {names, vertices, bounds}) of a mesh file; raises as ``commit`` does."""
        with open(path, "rb") as handle:
            # the reader names the client's file in messages, never the server's path
            meshes = load_meshes(_LabelledFile(handle, label), file_type=fmt)
        triangles = sum(int(m.faces.shape[0]) for m in meshes)
        if triangles > self.max_triangles:
            raise LimitExceededError(
                "file",
                f"the mesh has {triangles} triangles, more than the limit of {self.max_triangles}",
                limit=self.max_triangles,
                value=triangles,
            )
        try:
            scene = Scene.from_meshes([(m.vertices, m.faces) for m in meshes], threads=self.threads)
        except InvalidInputError as error:
            raise InvalidInputError("file", f"the mesh is not valid: {error}") from None
        scene.geometry_names = [m.name for m in meshes]
        shape: dict[str, Any] = {"names": [m.name for m in meshes], "vertices": sum(len(m.vertices) for m in meshes)}
        finite = [m.vertices[np.isfinite(m.vertices).all(axis=1)] for m in meshes]
        finite = [v for v in finite if len(v)]
        if finite:
            shape["bounds_min"] = np.min([v.min(axis=0) for v in finite], axis=0).tolist()
            shape["bounds_max"] = np.max([v.max(axis=0) for v in finite], axis=0).tolist()
        return scene, shape

    # ----------------------------------------------------------------------------- reading

    def list(self) -> list[SceneRecord]:
        """Every acknowledged scene, oldest first (then by id)."""
        records = []
        for name in self._entries():
            stem, _, suffix = name.partition(".")
            if suffix == "json" and SCENE_ID_PATTERN.match(stem):
                record = self._read_sidecar(stem)
                if record is not None:
                    records.append(record)
        return sorted(records, key=lambda r: (r.created, r.id))

    def get(self, scene_id: Any) -> SceneRecord:
        """The record of a stored scene: InvalidInputError for a malformed id, NotFoundError for
        an id that is not stored."""
        scene_id = check_scene_id(scene_id)
        record = self._read_sidecar(scene_id)
        if record is None:
            raise NotFoundError("scene_id", f"no scene with id {scene_id!r}")
        return record

    def scene(self, scene_id: Any) -> Any:
        """The built :class:`~sensorsim.Scene` of a stored scene (from the cache, or built now)."""
        record = self.get(scene_id)

        def build() -> Any:
            path = self._mesh_path(record.id, record.format)
            if not path.exists():
                raise NotFoundError("scene_id", f"no scene with id {record.id!r}")
            return self._build(path, record.format, record.name)[0]

        return self.cache.get_or_build(record.id, build)

    def delete(self, scene_id: Any) -> SceneRecord:
        """Remove a stored scene (the sidecar first, so a crash midway leaves no half scene)."""
        scene_id = check_scene_id(scene_id)
        with self._store_lock(exclusive=True):
            record = self.get(scene_id)
            _unlink(self._sidecar_path(scene_id))
            _fsync_dir(self.scenes_dir)
            _unlink(self._mesh_path(scene_id, record.format))
            _fsync_dir(self.scenes_dir)
        self.cache.discard(scene_id)
        return record

    def stored_count(self) -> int:
        return sum(1 for name in self._entries() if name.endswith(".json") and SCENE_ID_PATTERN.match(name[:-5]))

    # ----------------------------------------------------------------------------- files

    def _mesh_path(self, scene_id: str, fmt: str) -> Path:
        check_scene_id(scene_id)
        if fmt not in MESH_FORMATS:
            raise InvalidInputError("format", f"unknown stored format {fmt!r}")
        return self.scenes_dir / f"{scene_id}.{fmt}"

    def _sidecar_path(self, scene_id: str) -> Path:
        return self.scenes_dir / f"{check_scene_id(scene_id)}.json"

    def _read_sidecar(self, scene_id: str) -> SceneRecord | None:
        path = self._sidecar_path(scene_id)
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            record = SceneRecord.from_dict(data)
        except FileNotFoundError:
            return None
        except (OSError, ValueError, KeyError, TypeError) as error:
            log.warning("unreadable sidecar ignored", extra={"fields": {"file": path.name, "error": str(error)}})
            return None
        if record.id != scene_id or record.format not in MESH_FORMATS:
            log.warning("sidecar does not match its name, ignored", extra={"fields": {"file": path.name}})
            return None
        mesh = self.scenes_dir / f"{scene_id}.{record.format}"
        try:
            if mesh.stat().st_size != record.bytes:
                log.warning("mesh size differs from its sidecar, ignored", extra={"fields": {"file": mesh.name}})
                return None
        except FileNotFoundError:
            return None
        return record

    def _write_sidecar(self, record: SceneRecord) -> None:
        payload = json.dumps({"version": _SIDECAR_VERSION, **record.to_dict()}, indent=1, sort_keys=True)
        _atomic_write(self._sidecar_path(record.id), payload.encode("utf-8"))


# --------------------------------------------------------------------------------- helpers


class _LabelledFile:
    """A binary file whose ``name`` (what readers quote in messages) is a label of ours."""

    def __init__(self, handle: Any, name: str):
        self._handle = handle
        self.name = name

    def read(self, *args: Any) -> bytes:
        return self._handle.read(*args)


def _is_disk_full(error: BaseException) -> bool:
    return isinstance(error, OSError) and error.errno in (errno.ENOSPC, errno.EDQUOT)


def _storage_full() -> StorageFullError:
    return StorageFullError("file", "the server's disk is full: the upload was not stored (stored scenes are intact)")


@contextmanager
def _disk_full_aborts(upload: PendingUpload) -> Iterator[None]:
    """A full disk while writing ``upload``: the partial file removed, StorageFullError raised."""
    try:
        yield
    except OSError as error:
        if not _is_disk_full(error):
            raise
        upload.abort()
        raise _storage_full() from None


def _atomic_write(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` so that a reader (or a crash) sees the old file or the new one:
    a temporary file in the same folder, fsync, rename over, fsync the folder."""
    temp = path.parent / f"{_TEMP_PREFIX}{secrets.token_hex(8)}.json"
    fd = os.open(temp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o644)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temp, path)
    except BaseException:
        _unlink(temp)
        raise
    _fsync_dir(path.parent)


def _fsync_dir(directory: Path) -> None:
    fd = os.open(directory, os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _unlink(path: Path) -> None:
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass


def _clean_name(file_name: str | None) -> str:
    """A client's file name for display only (never used as a path): the last path component,
    control characters removed, at most 255 characters."""
    if not file_name:
        return ""
    base = file_name.replace("\\", "/").rsplit("/", 1)[-1]
    base = "".join(ch for ch in base if ch.isprintable())
    return base[:_NAME_LIMIT]


def _scene_stats(scene: Any, shape: dict) -> dict:
    """JSON-ready statistics of a built scene and the meshes it was built from."""
    stats = scene.stats
    result = {
        "triangles": int(stats.get("triangles_in", 0)),
        "triangles_kept": int(stats.get("triangles_kept", 0)),
        "left_out_nonfinite": int(stats.get("left_out_nonfinite", 0)),
        "left_out_zero_area": int(stats.get("left_out_zero_area", 0)),
        "vertices": int(shape["vertices"]),
        "geometries": int(stats.get("geometries", len(shape["names"]))),
        "geometry_names": list(shape["names"]),
        "bvh_nodes": int(stats.get("nodes", 0)),
        "memory_bytes": int(stats.get("bytes", 0)),
        "anchor": [float(x) for x in stats.get("anchor", (0.0, 0.0, 0.0))],
        "build_seconds": float(stats.get("build_seconds", 0.0)),
    }
    if "bounds_min" in shape:
        result["bounds_min"] = shape["bounds_min"]
        result["bounds_max"] = shape["bounds_max"]
    return result
