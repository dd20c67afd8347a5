"""NPY and NPZ: the cloud's structured array as NumPy stores it.

NPY is the array alone (``cloud.layout`` dtype, shape ``(count,)``), byte for byte what
``numpy.save`` writes for it; it has no room for metadata. NPZ is a zip archive of two NPY
members, ``points.npy`` (that array) and ``meta.npy`` (a 0-d string array holding the
``CloudMeta`` as JSON), both readable with ``numpy.load(..., allow_pickle=False)``:

    with np.load("scan.npz") as z:
        points, meta = z["points"], json.loads(str(z["meta"]))

Both stream: NPY's header only needs the count, and the NPZ archive is written forward only
(sizes and checksums in data descriptors after each member, as zip allows), so whole files and
streamed ones are the same bytes. Members are stored uncompressed unless ``compress=True``
(deflate, as ``numpy.savez_compressed``); their timestamps are fixed, so that equal clouds give
equal files.
"""

from __future__ import annotations

import io
import json
import zipfile
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from sensorsim.io.cloud import CloudMeta, validate_cloud
from sensorsim.io.stream import BlockEncoder, ByteSink, StreamWriter, iter_chunks, output, write_whole

#: Zip's earliest date: members carry it instead of the time of writing.
_ZIP_EPOCH = (1980, 1, 1, 0, 0, 0)


def npy_header(dtype: np.dtype, count: int) -> bytes:
    """The NPY header of a 1-D array of ``count`` records of ``dtype``, as ``numpy.save`` makes it."""
    header = {"descr": np.lib.format.dtype_to_descr(dtype), "fortran_order": False, "shape": (count,)}
    buffer = io.BytesIO()
    try:
        np.lib.format.write_array_header_1_0(buffer, header)
    except ValueError:  # a header over 64 KiB needs version 2.0, as numpy.save then chooses
        buffer = io.BytesIO()
        np.lib.format.write_array_header_2_0(buffer, header)
    return buffer.getvalue()


class NpyEncoder(BlockEncoder):
    """NPY bytes for ``count`` points of ``fields`` (see ``BlockEncoder``)."""

    def header(self) -> bytes:
        return npy_header(self.dtype, self.count)


class NpyStreamWriter(StreamWriter):
    """Writes an NPY file to ``file`` as blocks of points arrive; ``count`` is declared up front."""

    def __init__(self, file: ByteSink, fields: Any, count: int):
        super().__init__(file, NpyEncoder(fields, count))


def npy_chunks(blocks: Iterable[np.ndarray], fields: Any, count: int) -> Iterator[bytes]:
    """An NPY file as byte chunks: the header first, then one chunk per block."""
    return iter_chunks(NpyEncoder(fields, count), blocks)


def write_npy(path_or_file: Any, cloud: np.ndarray) -> None:
    """Writes a whole cloud as NPY (no metadata: use NPZ to keep it)."""
    cloud = validate_cloud(cloud)
    write_whole(path_or_file, NpyEncoder(cloud.dtype, cloud.shape[0]), cloud)


class _ForwardOnly:
    """A file seen without ``tell`` and ``seek``, so that zipfile writes the same bytes to any
    destination (data descriptors instead of going back to patch member headers)."""

    def __init__(self, file: ByteSink):
        self._file = file

    def write(self, data: bytes, /) -> int:
        self._file.write(data)
        return len(data)

    def flush(self) -> None:
        flush = getattr(self._file, "flush", None)
        if flush is not None:
            flush()

    def close(self) -> None:
        """Nothing: the file belongs to the caller (zipfile does not close a file it was given)."""


class NpzStreamWriter:
    """Writes an NPZ archive to ``file`` as blocks of points arrive; ``count`` is declared up front.

    ``write(block)`` adds points; ``close()`` checks the count and finishes the archive (its
    central directory); the file itself is left open. Usable as a context manager.
    """

    def __init__(self, file: ByteSink, fields: Any, count: int, meta: CloudMeta, *, compress: bool = False):
        self.encoder = NpyEncoder(fields, count)
        self.closed = False
        method = zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED
        self._zip = zipfile.ZipFile(_ForwardOnly(file), mode="w", compression=method, allowZip64=True)
        meta_text = np.array(json.dumps(meta.to_dict(), separators=(",", ":")))
        with self._zip.open(self._member("meta.npy", method), mode="w", force_zip64=True) as member:
            np.lib.format.write_array(member, meta_text, allow_pickle=False)
        self._points = self._zip.open(self._member("points.npy", method), mode="w", force_zip64=True)
        self._points.write(self.encoder.header())

    @staticmethod
    def _member(name: str, method: int) -> zipfile.ZipInfo:
        info = zipfile.ZipInfo(name, date_time=_ZIP_EPOCH)
        info.compress_type = method
        info.external_attr = 0o644 << 16
        return info

    @property
    def dtype(self) -> np.dtype:
        return self.encoder.dtype

    def write(self, block: np.ndarray) -> None:
        self._points.write(self.encoder.encode(block))

    def close(self) -> None:
        if not self.closed:
            self.closed = True
            self.encoder.trailer()  # raises if fewer points came than declared
            self._points.close()
            self._zip.close()

    def __enter__(self) -> NpzStreamWriter:
        return self

    def __exit__(self, kind, value, traceback) -> None:
        if kind is None:
            self.close()


class _Sink:
    """Collects what is written, for a generator to hand on."""

    def __init__(self):
        self.parts: list[bytes] = []

    def write(self, data) -> int:
        self.parts.append(bytes(data))
        return len(data)

    def take(self) -> bytes:
        data, self.parts = b"".join(self.parts), []
        return data


def npz_chunks(
    blocks: Iterable[np.ndarray], fields: Any, count: int, meta: CloudMeta, *, compress: bool = False
) -> Iterator[bytes]:
    """An NPZ archive as byte chunks: the metadata and array header first, then the blocks."""
    sink = _Sink()
    writer = NpzStreamWriter(sink, fields, count, meta, compress=compress)
    yield sink.take()
    for block in blocks:
        writer.write(block)
        chunk = sink.take()
        if chunk:
            yield chunk
    writer.close()
    yield sink.take()


def write_npz(path_or_file: Any, cloud: np.ndarray, meta: CloudMeta, *, compress: bool = False) -> None:
    """Writes a whole cloud and its metadata as NPZ."""
    cloud = validate_cloud(cloud)
    with output(path_or_file) as f, NpzStreamWriter(f, cloud.dtype, cloud.shape[0], meta, compress=compress) as writer:
        writer.write(cloud)
