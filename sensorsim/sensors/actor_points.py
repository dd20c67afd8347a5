"""What a scan needs of a scene with actors: each ray's time, and the actor fields of its points.

A scene that moves (``scene.moves``, :class:`sensorsim.geometry.actors.ActorScene`) is cast with
each ray's firing time on the trajectories' clock (``start_time_s + time_s``), so every beam sees
every actor where it is when that beam fires. Two point fields come with it, asked for like any
other (``fields: [actor_id, velocity]``) and written as extra fields of the cloud:

- ``actor_id`` (int32): the actor's index in the scene's actors, -1 for static geometry;
- ``velocity`` (``velocity_x``, ``velocity_y``, ``velocity_z``, float32, m/s, world frame): the
  velocity of the surface point at its firing time, 0 for static geometry.

A scene without actors gives -1 and 0 for every point.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import numpy as np
from numpy.lib import recfunctions

from sensorsim.errors import InvalidInputError

#: the actor fields and the record fields each one adds
ACTOR_FIELDS: dict[str, tuple[tuple[str, str], ...]] = {
    "actor_id": (("actor_id", "<i4"),),
    "velocity": (("velocity_x", "<f4"), ("velocity_y", "<f4"), ("velocity_z", "<f4")),
}


def split_fields(fields: Any) -> tuple[Any, tuple[str, ...]]:
    """``fields`` without the actor fields (for the measurement), and the actor fields asked for."""
    if fields is None:
        return None, ()
    if isinstance(fields, str):
        names: list[Any] = [name.strip() for name in fields.split(",") if name.strip()]
    elif isinstance(fields, Iterable):
        names = list(fields)
    else:
        return fields, ()  # the measurement's own check names the problem
    actor = tuple(name for name in ACTOR_FIELDS if name in names)
    rest = [name for name in names if not (isinstance(name, str) and name in ACTOR_FIELDS)]
    return rest, actor


def with_actor_fields(dtype: np.dtype, wanted: tuple[str, ...]) -> np.dtype:
    """The record dtype ``dtype`` becomes with the actor fields ``wanted`` (as :func:`add_actor_fields` makes it)."""
    names = [name for field in ACTOR_FIELDS if field in wanted for name, _ in ACTOR_FIELDS[field]]
    types = [np.dtype(kind) for field in ACTOR_FIELDS if field in wanted for _, kind in ACTOR_FIELDS[field]]
    if not names:
        return dtype
    empty = np.zeros(0, dtype=dtype)
    return recfunctions.append_fields(empty, names, [np.zeros(0, t) for t in types], usemask=False).dtype


def moves(scene: Any) -> bool:
    """True for a scene whose geometry moves (it takes ray times)."""
    return bool(getattr(scene, "moves", False))


def add_actor_fields(
    cloud: np.ndarray,
    wanted: tuple[str, ...],
    scene: Any,
    hits: Any,
    rays: tuple[np.ndarray, np.ndarray],
    times: np.ndarray | None,
    rows: np.ndarray,
) -> np.ndarray:
    """``cloud`` with the actor fields ``wanted`` appended; ``rows`` are the entries of ``hits``,
    ``rays`` and ``times`` its records were made from, in its order."""
    if not wanted:
        return cloud
    if rows.shape[0] != cloud.shape[0]:
        raise InvalidInputError("fields", "actor fields need one record per return entry")
    actor_ids = getattr(hits, "actor_ids", None)
    ids = np.full(rows.shape[0], -1, dtype=np.int32) if actor_ids is None else np.asarray(actor_ids)[rows]
    names: list[str] = []
    columns: list[np.ndarray] = []
    if "actor_id" in wanted:
        names.append("actor_id")
        columns.append(ids.astype(np.int32))
    if "velocity" in wanted:
        velocity = np.zeros((rows.shape[0], 3))
        if moves(scene) and times is not None and np.any(ids >= 0):
            t = np.asarray(hits.t_hit, dtype=np.float64)[rows]
            hit = ids >= 0
            points = rays[0][rows[hit]] + t[hit, None] * rays[1][rows[hit]]
            velocity[hit] = scene.velocities(points, ids[hit], times[rows[hit]])
        for axis, (name, _) in enumerate(ACTOR_FIELDS["velocity"]):
            names.append(name)
            columns.append(velocity[:, axis].astype(np.float32))
    return recfunctions.append_fields(cloud, names, columns, usemask=False)
