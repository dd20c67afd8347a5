"""A spinning head's body-frame rays in firing order, kept per config object.

A spinning head fires column by column, ring 0 first (see
:mod:`sensorsim.sensors.firing`), while its BeamSet is stored row-major like a range image, so
reading a per-ray array in firing order jumps a whole image row from one ray to the next. These
copies depend on the config alone, so they are made once per config object from the body-frame
rays that :mod:`~sensorsim.sensors.sensor_models` keeps for it: a still sensor's world directions
in firing order are then its fired directions turned by the pose, and the measurement reads
directions, rings and times in order. They are read-only and used only for a BeamSet made from
those very body-frame arrays.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.sensor_models import sensor_model

#: the fired copies kept, in bytes all told (a 128 x 2048 head's are about 10 MB)
FIRED_RAYS_CACHE_BYTES = 64 * 2**20
_cache: OrderedDict[int, tuple[object, FiredRays]] = OrderedDict()  # id(config) -> (config, fired)
_cache_lock = threading.Lock()


@dataclass(frozen=True, eq=False)
class FiredRays:
    """The body-frame arrays of a spinning head in firing order (R rays, read-only).

    order : (R,) intp BeamSet ray of each firing position (``firing_order``).
    directions : (R, 3) float64 ``directions_sensor[order]``. ring : (R,) uint16. time_s : (R,) float64.
    source : the body-frame directions they were taken from (a BeamSet uses them only if it holds these).
    """

    order: np.ndarray
    directions: np.ndarray
    ring: np.ndarray
    time_s: np.ndarray
    source: np.ndarray

    @property
    def nbytes(self) -> int:
        return sum(a.nbytes for a in (self.order, self.directions, self.ring, self.time_s))


def spinning_order(rows: int, columns: int) -> np.ndarray:
    """(rows * columns,) intp: column by column, and within a column the rows bottom-up (ring 0
    first, row 0 being the top ring in the BeamSet layout)."""
    row_of = np.arange(rows - 1, -1, -1, dtype=np.intp)
    # A copy that owns its memory: slices of it then have it as their base (see fired_slice).
    return (np.arange(columns, dtype=np.intp)[:, None] + row_of[None, :] * columns).reshape(-1).copy()


def fired_rays(beams: BeamSet) -> FiredRays | None:
    """The fired copies for ``beams``, or None where they do not apply: a sensor that fires in
    BeamSet order (anything but a spinning head of several rows), or a BeamSet whose body-frame
    arrays are not its config's kept ones."""
    config = beams.config
    rows, columns = beams.shape
    if config is None:
        return None
    model = sensor_model(config)
    if model.fires_in_beamset_order:
        return None
    with _cache_lock:
        entry = _cache.get(id(config))
        if entry is not None and entry[0] is config and entry[1].source is beams.directions_sensor:
            _cache.move_to_end(id(config))  # the config is held, so its id is not reused
            return entry[1]
    # Not kept, or kept for body-frame rays that have since been made again (the kept ones fell
    # out of sensor_models' budget): made anew from the ones this BeamSet holds, if they are its config's.
    body = model.body_rays()
    if not (body.directions is beams.directions_sensor and body.ring is beams.ring and body.time_s is beams.time_s):
        return None
    order = spinning_order(rows, columns)
    fired = FiredRays(
        order=order,
        directions=np.take(body.directions, order, axis=0),
        ring=body.ring[order],
        time_s=body.time_s[order],
        source=body.directions,
    )
    for array in (fired.order, fired.directions, fired.ring, fired.time_s):
        array.setflags(write=False)
    if fired.nbytes <= FIRED_RAYS_CACHE_BYTES:
        with _cache_lock:
            _cache[id(config)] = (config, fired)
            total = sum(kept.nbytes for _, kept in _cache.values())
            while total > FIRED_RAYS_CACHE_BYTES:
                _, (_, freed) = _cache.popitem(last=False)
                total -= freed.nbytes
    return fired


def fired_slice(beams: BeamSet, index: np.ndarray) -> tuple[FiredRays, int] | None:
    """``(fired, start)`` when ``index`` is a slice of the kept firing order itself (the very
    memory, as ``firing_blocks`` hands it out), so that ``index[k] == fired.order[start + k]``;
    else None."""
    fired = fired_rays(beams)
    if fired is None or not isinstance(index, np.ndarray) or index.dtype != fired.order.dtype:
        return None
    if index is fired.order:
        return fired, 0
    if index.base is not fired.order or index.ndim != 1 or index.strides != fired.order.strides:
        return None
    offset = index.__array_interface__["data"][0] - fired.order.__array_interface__["data"][0]
    start, remainder = divmod(offset, fired.order.itemsize)
    if remainder or start < 0 or start + index.shape[0] > fired.order.shape[0]:
        return None
    return fired, start
