"""Actors in a scan request: stored scenes that move through the scanned scene on trajectories.

A request's ``actors`` name stored scenes (their ids) as the actors' meshes, each with a
trajectory of timed poses (or one pose without ``time_s``: standing still). The scanned scene is
the stored scene plus these actors (:class:`sensorsim.geometry.actors.ActorScene`): its static
geometry and every actor mesh come built from the store's cache, each mesh once however many
actors use it. Errors name the actor's field: ``actors[1].scene``, ``actors[0].trajectory[2].time_s``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

from pydantic import BaseModel, ConfigDict, Field

from sensorsim.errors import InvalidInputError, NotFoundError
from sensorsim.geometry.actors import Actor, ActorScene
from sensorsim.geometry.scene import Scene
from sensorsim.sensors.pose import Pose, TimedPose, motion_of
from sensorsim.service.store import SceneStore

#: more actors than this in one request is refused (each is a top-level instance of every cast)
MAX_ACTORS = 10_000


class ActorRequest(BaseModel):
    """One actor of a scan request."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)

    scene: str = Field(min_length=1, description="id of a stored scene: the actor's mesh")
    name: str | None = Field(None, min_length=1, description="its geometry name (default the stored scene's)")
    trajectory: list[TimedPose] = Field(
        min_length=1, max_length=100_000, description="timed poses (time_s each), or one pose without time_s: still"
    )


def actor_scene(store: SceneStore, static: Scene, static_name: str, actors: Sequence[ActorRequest]) -> ActorScene:
    """The stored scene ``static`` plus ``actors`` (see the module docstring)."""
    if len(actors) > MAX_ACTORS:
        raise InvalidInputError("actors", f"at most {MAX_ACTORS} actors a request, got {len(actors)}")
    meshes: list[Scene] = []
    slot: dict[str, int] = {}
    placed: list[Actor] = []
    for index, request in enumerate(actors):
        key = f"actors[{index}]"
        try:
            record = store.get(request.scene)
            if record.id not in slot:
                slot[record.id] = len(meshes)
                meshes.append(store.scene(record.id))
        except (NotFoundError, InvalidInputError) as error:
            raise type(error)(f"{key}.scene", error.message) from None
        try:
            motion = motion_of(request.trajectory, field=f"{key}.trajectory")
        except InvalidInputError as error:
            numbered = re.fullmatch(r"trajectory\.times_s\[(\d+)\]", error.field or "")
            if numbered:
                raise InvalidInputError(f"{key}.trajectory[{numbered.group(1)}].time_s", error.message) from None
            raise
        name = request.name or record.name or f"actor{index}"
        if isinstance(motion, Pose):
            p, q = motion.position, motion.orientation
            placed.append(
                Actor(
                    slot[record.id],
                    None,
                    (float(p[0]), float(p[1]), float(p[2])),
                    (float(q[0]), float(q[1]), float(q[2]), float(q[3])),
                    name=name,
                    key=key,
                )
            )
        else:
            placed.append(Actor(slot[record.id], motion, name=name, key=key))
    scene = ActorScene(static, meshes, placed)
    names = static.geometry_names or [static_name or f"static{i}" for i in range(static.geometry_count)]
    scene.geometry_names = list(names) + [actor.name for actor in placed]
    return scene
