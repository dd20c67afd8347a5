"""Where a job's files go: a local (or shared) path, or an fsspec URL (``s3://``, ``file://``, ``memory://`` ...).

Every file is written atomically: the bytes go to a temporary name beside the target
(``.NAME.part-TOKEN``), which is then renamed to the target, so a reader, a rerun or a worker
killed mid-write never sees half a file under the target's name. A killed writer can leave its
temporary file behind; :func:`remove_partials` clears those of one target.

A URL needs fsspec (a dependency of the ``[cluster]`` extra's Dask) and the filesystem's own
package (``s3fs`` for ``s3://`` ...); local paths need neither.
"""

from __future__ import annotations

import hashlib
import os
import posixpath
import secrets
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from sensorsim.errors import InvalidInputError

if TYPE_CHECKING:  # fsspec is optional: imported where a URL is met
    from fsspec import AbstractFileSystem

PARTIAL_MARK = ".part-"


def is_url(path: str) -> bool:
    """Whether ``path`` names a file through fsspec (``protocol://...``) rather than the local filesystem."""
    return "://" in path


def protocol_of(path: str) -> str | None:
    """``"s3"``, ``"memory"``, ``"file"`` ... for a URL; None for a local path."""
    return path.split("://", 1)[0].lower() if is_url(path) else None


def _filesystem(url: str, key: str) -> tuple[AbstractFileSystem, str]:
    try:
        import fsspec.core  # optional: only outputs given as URLs need it
    except ImportError:
        raise InvalidInputError(
            key, f"{url!r} is a URL: writing to it needs fsspec (pip install 'sensorsim[cluster]' or fsspec)"
        ) from None
    try:
        return fsspec.core.url_to_fs(url)
    except (ImportError, ValueError) as error:
        raise InvalidInputError(key, f"cannot open {url!r}: {error}") from None


def _partial_name(path: str) -> str:
    folder, name = posixpath.split(path) if is_url(path) else os.path.split(path)
    partial = f".{name}{PARTIAL_MARK}{secrets.token_hex(6)}"
    return posixpath.join(folder, partial) if is_url(path) else os.path.join(folder, partial)


def write_atomic(path: str, data: bytes, key: str = "output") -> None:
    """Writes ``data`` to ``path`` (local path or URL) under a temporary name, then renames it to
    ``path``; missing folders are made. InvalidInputError naming ``key`` if it cannot be written."""
    partial = _partial_name(path)
    try:
        if not is_url(path):
            Path(path).parent.mkdir(parents=True, exist_ok=True)
            try:
                with open(partial, "wb") as f:
                    f.write(data)
                os.replace(partial, path)
            finally:
                if os.path.exists(partial):
                    os.unlink(partial)
            return
        fs, target = _filesystem(path, key)
        _, fs_partial = _filesystem(partial, key)
        parent = posixpath.dirname(target)
        if parent:
            fs.makedirs(parent, exist_ok=True)
        with fs.open(fs_partial, "wb") as f:
            f.write(data)
        fs.mv(fs_partial, target)
    except OSError as error:
        raise InvalidInputError(key, f"cannot write {path!r}: {error.strerror or error}") from None


def read_digest(path: str, key: str = "output") -> tuple[str, int] | None:
    """``(sha256 hex, size)`` of the file at ``path``, or None when there is none."""
    digest = hashlib.sha256()
    size = 0
    try:
        if is_url(path):
            fs, target = _filesystem(path, key)
            if not fs.isfile(target):
                return None
            opened = fs.open(target, "rb")
        else:
            if not os.path.isfile(path):
                return None
            opened = open(path, "rb")
        with opened as f:
            while chunk := f.read(1 << 20):
                digest.update(chunk)
                size += len(chunk)
    except FileNotFoundError:
        return None
    return digest.hexdigest(), size


def read_text(path: str, key: str = "output") -> str | None:
    """The text of the file at ``path``, or None when there is none."""
    try:
        if is_url(path):
            fs, target = _filesystem(path, key)
            if not fs.isfile(target):
                return None
            with fs.open(target, "rb") as f:
                return f.read().decode("utf-8")
        return Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        return None


def remove_partials(paths: Iterable[str], key: str = "output") -> int:
    """Removes the temporary files that writers of ``paths`` left behind (killed mid-write),
    listing each folder once; returns how many were removed."""
    by_folder: dict[str, set[str]] = {}
    for path in paths:
        by_folder.setdefault(folder_of(path), set()).add(name_of(path))
    removed = 0
    for folder, names in by_folder.items():
        if is_url(folder):
            fs, listed = _filesystem(folder, key)
            entries = fs.ls(listed, detail=False) if fs.isdir(listed) else []
            remove = fs.rm
        else:
            listed = folder or "."
            entries = [os.path.join(listed, name) for name in os.listdir(listed)] if os.path.isdir(listed) else []
            remove = os.unlink
        for entry in entries:
            name = posixpath.basename(entry) if is_url(folder) else os.path.basename(entry)
            target, mark, _ = name.partition(PARTIAL_MARK)
            if mark and target.startswith(".") and target[1:] in names:
                remove(entry)
                removed += 1
    return removed


def folder_of(path: str) -> str:
    """The folder holding ``path`` (a URL's folder is a URL)."""
    return posixpath.dirname(path) if is_url(path) else os.path.dirname(path)


def join(folder: str, name: str) -> str:
    """``name`` inside ``folder`` (a local folder or a URL)."""
    if is_url(folder):
        return f"{folder.rstrip('/')}/{name}"
    return os.path.join(folder, name)


def name_of(path: str) -> str:
    """The file name of ``path`` (without its folder)."""
    return posixpath.basename(path) if is_url(path) else os.path.basename(path)
