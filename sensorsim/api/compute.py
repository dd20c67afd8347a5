"""The service's compute threads: a fixed set that every scan, depth image and upload runs on.

Starlette's default thread pool has 40 threads, and each block of a streamed scan would be
pulled on whichever was free. Every thread that allocates gets a glibc malloc arena of its own,
and a freed NumPy buffer stays in the arena that made it, so a long trajectory spread its sweeps
over many arenas and the server's resident memory crept up request after request (measured by
``sensorsim bench service``: 208 -> 287 MiB over eight trajectory requests, and a 12-pose
request peaking 69 MiB above a 3-pose one).

Here there are ``compute_threads`` threads (default: the cores this process may use), each a
lane with its own queue. A streamed scan takes the least busy lane and pulls all of its blocks
there, so its buffers are freed and reused in one arena; one-off jobs (a scan's plan, a depth
image, an upload) take the least busy lane for their one call. The number of jobs computing at
once is bounded by the lanes; the others wait their turn on the event loop.
"""

from __future__ import annotations

import asyncio
import functools
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from typing import Any, TypeVar

import anyio

T = TypeVar("T")


class Lane:
    """One compute thread."""

    def __init__(self, index: int):
        self.executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=f"sensorsim-compute-{index}")
        self.users = 0  # streams and jobs holding this lane
        self.queued = 0  # calls submitted and not yet finished

    async def run(self, fn: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """``fn(*args, **kwargs)`` on this lane, awaited to its end even when anyio cancels the
        request (as Starlette's ``run_in_threadpool`` does: a thread cannot be stopped, and what
        it holds must not be closed under it). A plain asyncio cancellation of the task (uvicorn's
        at the end of a graceful shutdown) still goes through, and drops a call not yet started.
        Once the pool is shut down, calls run inline: nothing else runs on the lane any more
        (a stream's closing, when its request was cancelled at shutdown)."""
        call = functools.partial(fn, *args, **kwargs)
        try:
            future = self.executor.submit(call)
        except RuntimeError:  # shut down
            return call()
        self.queued += 1
        try:
            with anyio.CancelScope(shield=True):
                result = await asyncio.wrap_future(future)
            return result
        finally:
            self.queued -= 1


class ComputePool:
    """``threads`` lanes (``None``: one per core this process may use)."""

    def __init__(self, threads: int | None):
        from sensorsim.geometry.scene import default_threads

        self.lanes = [Lane(k) for k in range(threads or default_threads())]
        self._lock = threading.Lock()

    @contextmanager
    def lane(self) -> Iterator[Lane]:
        """The least busy lane, held for the block: the fewest calls waiting or running, then
        the fewest holders."""
        with self._lock:
            lane = min(self.lanes, key=lambda candidate: (candidate.queued, candidate.users))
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
        """Waits for the calls running and queued, then closes every lane (idempotent)."""
        for lane in self.lanes:
            lane.executor.shutdown(wait=True)
