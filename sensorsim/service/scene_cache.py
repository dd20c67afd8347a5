"""A bounded least-recently-used cache of built :class:`~sensorsim.Scene` objects.

Building a scene (parse + BVH) costs far more than a scan of it, so a stored scene is built once
and kept while it is in use. The bound is a count of scenes, not bytes: scenes are limited in
triangles by the service settings, so count × triangle limit bounds the memory.

Thread-safe. Two requests that miss on the same id at once build it once: the second waits for
the first's build instead of starting its own.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Callable
from typing import Generic, TypeVar

Value = TypeVar("Value")


class LruCache(Generic[Value]):
    """``capacity`` entries at most (0 disables caching: every get builds)."""

    def __init__(self, capacity: int):
        if capacity < 0:
            raise ValueError(f"capacity must be >= 0, got {capacity}")
        self.capacity = capacity
        self._entries: OrderedDict[str, Value] = OrderedDict()
        self._lock = threading.Lock()
        self._building: dict[str, threading.Lock] = {}
        self.hits = 0
        self.misses = 0

    def __len__(self) -> int:
        with self._lock:
            return len(self._entries)

    def __contains__(self, key: str) -> bool:
        with self._lock:
            return key in self._entries

    def get_or_build(self, key: str, build: Callable[[], Value]) -> Value:
        """The cached value for ``key``, or ``build()``'s result (then cached). Exceptions from
        ``build`` propagate and nothing is cached."""
        with self._lock:
            if key in self._entries:
                self._entries.move_to_end(key)
                self.hits += 1
                return self._entries[key]
            key_lock = self._building.setdefault(key, threading.Lock())
        with key_lock:
            with self._lock:  # another thread may have built it while this one waited
                if key in self._entries:
                    self._entries.move_to_end(key)
                    self.hits += 1
                    return self._entries[key]
                self.misses += 1
            try:
                value = build()
            finally:
                with self._lock:
                    self._building.pop(key, None)
            self.put(key, value)
            return value

    def put(self, key: str, value: Value) -> None:
        with self._lock:
            if self.capacity == 0:
                return
            self._entries[key] = value
            self._entries.move_to_end(key)
            while len(self._entries) > self.capacity:
                self._entries.popitem(last=False)

    def discard(self, key: str) -> None:
        with self._lock:
            self._entries.pop(key, None)

    def clear(self) -> None:
        with self._lock:
            self._entries.clear()
