"""A progress bar on stderr for multi-frame jobs, with nothing but the standard library.

On a terminal one line is redrawn in place; into a file or pipe (a log) a line is printed every
tenth of the way, so logs stay short. Each line says frames done / total, the rate (frames/s),
the time so far and an estimate of the time left. ``enabled=False`` prints nothing. The same bar
serves a cluster run: the client advances it as each frame's file is complete.
"""

from __future__ import annotations

import sys
import time
from typing import TextIO

WIDTH = 28


class Progress:
    def __init__(self, total: int, *, stream: TextIO | None = None, enabled: bool = True, label: str = "frames"):
        self.total = max(int(total), 0)
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = enabled and self.total > 1
        self.label = label
        self.done = 0
        self.started = time.monotonic()
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.skipped = 0  # done before this run: not in the rate
        self._last_tenth = -1

    def skip(self, count: int, note: str = "") -> None:
        """``count`` frames were done before this run (a manifest says so): counted, not timed."""
        if count <= 0:
            return
        self.skipped += count
        self.done += count - 1
        self.advance(note)

    def advance(self, note: str = "") -> None:
        self.done += 1
        if not self.enabled:
            return
        fraction = self.done / self.total
        elapsed = time.monotonic() - self.started
        timed = self.done - self.skipped
        rate = timed / elapsed if elapsed > 0 and timed > 0 else 0.0
        remaining = (self.total - self.done) / rate if rate > 0 else 0.0
        text = (
            f"{self.done}/{self.total} {self.label} ({rate:.2f}/s, {elapsed:.1f} s, ~{remaining:.0f} s left) {note}"
        ).rstrip()
        if self.tty:
            filled = int(round(WIDTH * fraction))
            self.stream.write(f"\r[{'#' * filled}{'.' * (WIDTH - filled)}] {text}\x1b[K")
            if self.done == self.total:
                self.stream.write("\n")
        else:
            tenth = int(10 * fraction)
            if tenth == self._last_tenth and self.done != self.total:
                return
            self._last_tenth = tenth
            self.stream.write(f"[{100 * fraction:3.0f}%] {text}\n")
        self.stream.flush()
