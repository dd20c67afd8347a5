"""The service's compute threads: a fixed set that every scan, depth image and upload runs on.

Starlette's default thread pool has 40 threads, and each block of a streamed scan would be
pulled on whichever was free. Every thread that allocates gets a glibc malloc arena of its own,
and a freed NumPy buffer stays in the arena that made it, so a long trajectory spread its sweeps
over many arenas and the server's resident memory crept up request after request (measured by
``sensorsim bench service``: 208 -> 287 MiB over eight trajectory requests, and a 12-pose
request peaking 69 MiB above a 3-pose one).

Here there are ``compute_threads`` threads (default: one per core), each a lane with its own
queue. A request takes the least busy lane and runs all of its work there, block after block,
so its buffers are freed and reused in one arena; the number of requests computing at once is
bounded by the lanes, and the others wait their turn between blocks on the event loop.
"""

from __future__ import annotations

import asyncio
import functools
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from typing import Any, Callable, Iterator, TypeVar

import anyio

T = TypeVar("T")


class Lane:
    """One compute thread. ``await lane.run(fn, ...)`` runs ``fn`` there and waits for its end
    even when the request is cancelled (as Starlette's ``run_in_threadpool`` does: a thread
    cannot be stopped, and what it holds must not be closed under it)."""

    def __init__(self, index: int):
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"sensorsim-compute-{index}")
        self.users = 0  # requests holding this lane

    async def run(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        future = self.executor.submit(functools.partial(fn, *args, **kwargs))
        with anyio.CancelScope(shield=True):
            return await asyncio.wrap_future(future)


class ComputePool:
    """``threads`` lanes (``None``: one per core)."""

    def __init__(self, threads: int | None):
        self.lanes = [Lane(k) for k in range(threads or os.cpu_count() or 1)]
        self._lock = threading.Lock()

    @contextmanager
    def lane(self) -> Iterator[Lane]:
        """The least busy lane, held for the block."""
        with self._lock:
            lane = min(self.lanes, key=lambda candidate: candidate.users)
            lane.users += 1
        try:
            yield lane
        finally:
            with self._lock:
                lane.users -= 1

    async def run(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """``fn(*args, **kwargs)`` on the least busy lane."""
        with self.lane() as lane:
            return await lane.run(fn, *args, **kwargs)

    def shutdown(self) -> None:
        for lane in self.lanes:
            lane.executor.shutdown(wait=True, cancel_futures=True)
