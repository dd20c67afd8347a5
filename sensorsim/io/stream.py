"""Writing a cloud block by block: the shape every streaming writer shares.

A format whose header only needs the fields and the point count (PCD, PLY, NPY) is a
``BlockEncoder``: header bytes, then one chunk per block of points, then trailer bytes. The
same encoder makes a whole file (one block), a file written as points arrive
(``StreamWriter``), and a generator of byte chunks for an HTTP response (``iter_chunks``), so
the three give the same bytes by construction.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterable, Iterator
from typing import Any, Protocol

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.io.cloud import conform, layout


class ByteSink(Protocol):
    """Where a writer puts its bytes: a binary file, a spooled temporary file, a socket's file, or
    a collector that hands the chunks on. Only ``write`` is asked for; the sink stays open."""

    def write(self, data: bytes | memoryview, /) -> object: ...


class BlockEncoder:
    """Encodes ``count`` points of one dtype, given in blocks of any size (empty ones too).

    fields : a cloud dtype, or a list of known field names; put in ``layout`` order.
    count : the number of points the header declares; writing more, or fewer by the end, raises
        ``InvalidInputError("count", ...)``.
    """

    def __init__(self, fields: Any, count: int):
        self.dtype = layout(fields)
        count = int(count)
        if count < 0:
            raise InvalidInputError("count", f"must be >= 0, got {count}")
        self.count = count
        self.written = 0

    def header(self) -> bytes:
        raise NotImplementedError

    def encode(self, block: np.ndarray) -> bytes | memoryview:
        """The bytes of one block, after the header and the blocks before it."""
        block = conform(block, self.dtype, name="block")
        if self.written + block.shape[0] > self.count:
            raise InvalidInputError(
                "count", f"declared {self.count} points, given {self.written + block.shape[0]} so far"
            )
        self.written += block.shape[0]
        return block.data.cast("B") if block.size else b""

    def trailer(self) -> bytes:
        if self.written != self.count:
            raise InvalidInputError("count", f"declared {self.count} points, given {self.written}")
        return b""


class StreamWriter:
    """Writes a ``BlockEncoder``'s output to a binary file as blocks arrive.

    The header is written at once; ``write`` adds a block; ``close`` (or leaving the ``with``
    block without an exception) checks the count and writes the trailer. The file is not closed:
    it belongs to the caller.
    """

    def __init__(self, file: ByteSink, encoder: BlockEncoder):
        self.file = file
        self.encoder = encoder
        self.closed = False
        file.write(encoder.header())

    @property
    def dtype(self) -> np.dtype:
        return self.encoder.dtype

    def write(self, block: np.ndarray) -> None:
        if self.closed:
            raise InvalidInputError("block", "the writer is closed")
        self.file.write(self.encoder.encode(block))

    def close(self) -> None:
        if not self.closed:
            self.closed = True
            self.file.write(self.encoder.trailer())

    def __enter__(self) -> StreamWriter:
        return self

    def __exit__(self, kind, value, traceback) -> None:
        if kind is None:
            self.close()


def iter_chunks(encoder: BlockEncoder, blocks: Iterable[np.ndarray]) -> Iterator[bytes]:
    """The header, then one chunk per non-empty block, then the trailer (if any), as bytes."""
    yield encoder.header()
    for block in blocks:
        chunk = encoder.encode(block)
        if len(chunk):
            yield bytes(chunk)
    trailer = encoder.trailer()
    if trailer:
        yield trailer


def write_whole(file: Any, encoder: BlockEncoder, cloud: np.ndarray) -> None:
    """A whole file from one cloud (``encoder`` declared with ``len(cloud)`` points)."""
    with output(file) as f, StreamWriter(f, encoder) as writer:
        writer.write(cloud)


@contextlib.contextmanager
def output(path_or_file: Any) -> Iterator[ByteSink]:
    """A binary file to write to: opened (and closed) here for a path, as given for a file object."""
    if isinstance(path_or_file, (str, os.PathLike)):
        with open(path_or_file, "wb") as f:
            yield f
    else:
        if not hasattr(path_or_file, "write"):
            kind = type(path_or_file).__name__
            raise InvalidInputError("path", f"must be a path or a binary file object, got {kind}")
        yield path_or_file
