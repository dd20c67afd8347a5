"""Keep freed memory for reuse: glibc's malloc settings for the processes that scan again and again.

A scan allocates tens of megabytes of arrays (rays, hits, records) and frees them at the end; with
glibc's defaults each large array is a fresh ``mmap`` whose pages fault in one by one when first
written, and on a virtual machine that costs as much as the work itself: about 6,500 page faults
and 20 ms of kernel time per 128 x 2048 sweep, of 47 ms (``tune_allocator`` brings it to about 30
faults). Raising the mmap threshold to ``MMAP_THRESHOLD_BYTES`` serves arrays up to that size from
the heap, where freed memory is reused, and raising the trim threshold to ``TRIM_THRESHOLD_BYTES``
keeps up to that much of it instead of handing it back to the kernel after every scan.

The server and the ``scan``, ``run`` and ``demo`` commands call :func:`tune_allocator` when they
start; importing sensorsim as a library changes nothing (a program that wants it calls it). The
benchmarks against other engines do not: their resident-memory figures would count memory kept
for reuse. A scene build still hands its scratch back (``malloc_trim`` after every build).
Setting ``MALLOC_MMAP_THRESHOLD_`` or ``MALLOC_TRIM_THRESHOLD_``, or any ``glibc.malloc`` tunable
in ``GLIBC_TUNABLES`` (glibc's own variables), leaves glibc's settings to you. The settings hold
for the rest of the process: there is no undoing them.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import platform

#: arrays up to this size come from the heap (glibc's ceiling for this setting on 64-bit)
MMAP_THRESHOLD_BYTES = 32 * 2**20
#: free memory kept at the top of the heap for the next scan
TRIM_THRESHOLD_BYTES = 128 * 2**20
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3


def tune_allocator() -> bool:
    """Apply the settings above; False (and nothing changed) off glibc, or when the user set glibc's own."""
    if platform.libc_ver()[0] != "glibc":
        return False
    if any(name in os.environ for name in ("MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_")):
        return False
    if "glibc.malloc." in os.environ.get("GLIBC_TUNABLES", ""):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        return bool(libc.mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)) and bool(
            libc.mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD_BYTES)
        )
    except (OSError, AttributeError):
        return False
