"""Scenes that move: static geometry plus actors (a mesh on a trajectory), cast at each ray's time.

An :class:`ActorScene` holds the static triangles in one native Scene, as a scene without actors
has them, and every distinct actor mesh once, as a native Scene of its own (a bottom-level tree
with its own anchor); each moving actor is an instance of its mesh in the core's top level
(``src/core/instances.h``), so a mesh driven by a hundred actors is stored once. A still actor (a
pose, no trajectory) is static geometry: its triangles are placed in the world when the scene is
built, and it costs nothing per cast.

Time. :meth:`ActorScene.cast_rays` takes each ray's time (``times``, on the actors' trajectory
clock). The rays are grouped by the segments between the trajectories' pose times (the union of
every moving actor's ``times_s``); within one group every actor moves along one straight,
constant-rate segment of its trajectory, so the core, given each actor's pose at the group's
first and last ray time, interpolates every ray's own pose exactly as the trajectory does
(position linearly, orientation by slerp). Groups are also cut at ``MAX_SPAN_S``, which keeps the
top level's swept bounds tight (and changes results only by rounding). There is no block-time
approximation: the position error of a point on an actor is the float rounding of the cast
(micrometres), however fast the actor moves. A time outside an actor's trajectory is an error naming that actor.

Ids. Geometry ids number the static geometries first (0 .. G-1, as given), then one per actor
(G + its index in ``actors``); ``actor_ids`` in the hits is the actor's index, -1 for static
geometry and misses. A hit on an actor has the primitive id of its mesh's faces.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol, cast

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry import validation
from sensorsim.geometry.hits import OUTPUTS, RayHits
from sensorsim.geometry.rotations import slerp
from sensorsim.geometry.scene import Scene, native, thread_count

#: The longest time span one core call moves the actors over: the top level's bounds are swept
#: over it, so a shorter span gives tighter bounds (a car at 15 m/s grows its box by 7.5 cm) for a
#: call more (a 10 Hz sweep: 20). Each ray's pose stays its own time's: the cut changes results
#: only by the rounding of the interpolation between other end poses.
MAX_SPAN_S = 0.005


class Motion(Protocol):
    """A trajectory as the core reads one (``sensorsim.sensors.pose.Trajectory`` is one)."""

    @property
    def times_s(self) -> np.ndarray: ...

    def sample(self, times_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions (N, 3) and unit quaternions (N, 4), x, y, z, w, at times (N,)."""
        ...


class _Tabled(Protocol):
    """A motion that holds its poses as tables (a Trajectory): interpolated in batches."""

    times_s: np.ndarray
    positions: np.ndarray
    orientations: np.ndarray


@dataclass(frozen=True)
class Actor:
    """One actor: which mesh of the scene's ``meshes`` it is, and how it moves.

    motion : a trajectory, or None for a still actor at ``position`` / ``orientation`` (x, y, z, w).
    name : what reflectivity tables and errors call it. key : where it was given (``actors[2]``).
    """

    mesh: int
    motion: Motion | None = None
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    orientation: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    name: str = ""
    key: str = ""


@dataclass(frozen=True)
class ActorHits(RayHits):
    """:class:`RayHits` plus ``actor_ids`` (S int32): the actor hit, -1 for static geometry or none."""

    actor_ids: np.ndarray | None = None


def _rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Vectors (N, 3) turned by unit quaternions (x, y, z, w), (4,) or (N, 4)."""
    u, w = q[..., :3], q[..., 3:4]
    uv = np.cross(u, v)
    return v + 2.0 * (w * uv + np.cross(u, uv))


class ActorScene:
    """Static meshes plus actors on meshes of their own (see the module docstring).

    static : ``(vertices, faces)`` pairs, one geometry each. meshes : ``(vertices, faces)`` pairs,
    the actors' distinct meshes. actors : :class:`Actor`, each naming one of ``meshes``.
    static_names : names of the static geometries (reflectivity by name). threads, kernel, simd :
    as :class:`~sensorsim.geometry.scene.Scene`.
    """

    #: the scan pipeline passes each ray's time to a scene that says it moves
    moves = True

    def __init__(
        self,
        static: Sequence[tuple[Any, Any]] | Scene,
        meshes: Sequence[tuple[Any, Any] | Scene],
        actors: Sequence[Actor],
        *,
        static_names: Sequence[str] | None = None,
        threads: int | None = None,
        kernel: str = "auto",
        simd: str = "auto",
    ):
        built_static = static if isinstance(static, Scene) else None
        arrays = [] if built_static is not None else [validation.mesh_arrays(v, f) for v, f in static]  # type: ignore[union-attr]
        mesh_arrays: list[tuple[np.ndarray, np.ndarray] | Scene] = []
        for index, mesh in enumerate(meshes):
            if isinstance(mesh, Scene):
                mesh_arrays.append(mesh)
                continue
            try:
                mesh_arrays.append(validation.mesh_arrays(*mesh))
            except InvalidInputError as error:
                raise InvalidInputError(f"meshes[{index}].{error.field}", error.message) from None
        self.actors = tuple(actors)
        for index, actor in enumerate(self.actors):
            key = actor.key or f"actors[{index}]"
            if not isinstance(actor, Actor):
                raise InvalidInputError(key, f"must be an Actor, got {type(actor).__name__}")
            if isinstance(actor.mesh, bool) or not 0 <= actor.mesh < len(mesh_arrays):
                raise InvalidInputError(f"{key}.mesh", f"names mesh {actor.mesh!r}; the scene has {len(mesh_arrays)}")
        static_count = built_static.geometry_count if built_static is not None else len(arrays)
        # Still actors become static geometry (module docstring); their geometry ids are remapped
        # to the actor ids' range after each cast. A static scene given built (a service's cache)
        # cannot take them in: they are then instances that do not move.
        geometry_of_static = list(range(static_count))
        self._moving: list[int] = []
        self._motions: list[Motion] = []
        for index, actor in enumerate(self.actors):
            mesh = mesh_arrays[actor.mesh]
            if actor.motion is None and built_static is None and not isinstance(mesh, Scene):
                vertices, faces = mesh
                q = np.array(actor.orientation, dtype=np.float64)
                placed = _rotate(q / np.linalg.norm(q), vertices) + np.array(actor.position, dtype=np.float64)
                arrays.append((placed, faces))
                geometry_of_static.append(static_count + index)
            else:
                self._moving.append(index)
                self._motions.append(actor.motion or _Still(actor.position, actor.orientation))
        nthreads = thread_count(threads)
        if built_static is not None:
            self.static: Scene | None = built_static
        else:
            self.static = Scene.from_meshes(arrays, threads=nthreads, kernel=kernel, simd=simd) if arrays else None
        used = sorted({self.actors[i].mesh for i in self._moving})
        self._mesh_slot = {mesh: slot for slot, mesh in enumerate(used)}
        self.meshes = [_built(mesh_arrays[m], nthreads, kernel, simd) for m in used]
        self._instances = native.Instances([m._native for m in self.meshes]) if self.meshes else None
        self._geometry_of_static = np.array(geometry_of_static + [-1], dtype=np.int32)  # [-1]: a miss stays -1
        self.static_count = static_count
        self.geometry_count = static_count + len(self.actors)
        names = list(static_names) if static_names is not None else [f"static{i}" for i in range(static_count)]
        self.geometry_names: list[str] | None = names + [a.name or f"actor{i}" for i, a in enumerate(self.actors)]
        # moving actors whose trajectories share pose times, interpolated together (_poses)
        shared: dict[bytes, list[int]] = {}
        self._single: list[int] = []
        for slot, motion in enumerate(self._motions):
            if hasattr(motion, "positions") and hasattr(motion, "orientations") and len(motion.times_s) >= 2:
                shared.setdefault(np.asarray(motion.times_s, dtype=np.float64).tobytes(), []).append(slot)
            else:
                self._single.append(slot)
        self._batches = [
            (
                slots,
                np.asarray(self._motions[slots[0]].times_s, dtype=np.float64),
                np.stack([np.asarray(cast(_Tabled, self._motions[i]).positions, dtype=np.float64) for i in slots]),
                np.stack([np.asarray(cast(_Tabled, self._motions[i]).orientations, dtype=np.float64) for i in slots]),
            )
            for slots in shared.values()
        ]
        knots = [np.asarray(motion.times_s, dtype=np.float64) for motion in self._motions]
        self._knots = np.unique(np.concatenate(knots)) if knots else np.zeros(0)
        #: the time a cast without ``times`` sees the actors at
        self.time_s = float(self._knots[0]) if self._knots.size else 0.0

    @property
    def stats(self) -> dict:
        """The static scene's and the meshes' bytes, counts of actors and distinct meshes."""
        mesh_bytes = sum(m.stats["bytes"] for m in self.meshes)
        static_bytes = self.static.stats["bytes"] if self.static is not None else 0
        return {
            "actors": len(self.actors),
            "moving_actors": len(self._moving),
            "meshes": len(self.meshes),
            "bytes_static": static_bytes,
            "bytes_meshes": mesh_bytes,
            # per cast and moving actor, held while it runs: its two pose rows (2 x 7 doubles), the
            # core's InstanceMotion (120 B) and PreparedMotion (264 B), about two top-level nodes
            # (56 B each) and its place in the leaf order (4 B); plus 56 B per ray that enters its
            # bounds (the instance pass's lists and local rays), which depends on the rays
            "bytes_per_instance": 2 * 7 * 8 + 120 + 264 + 2 * 56 + 4,
            "triangles_kept": (self.static.stats["triangles_kept"] if self.static is not None else 0)
            + sum(m.stats["triangles_kept"] for m in self.meshes),
        }

    def cast_rays(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        outputs: Sequence[str] | None = None,
        threads: int | None = None,
        times: Any = None,
    ) -> ActorHits:
        """Closest hit of every ray, each actor where it is at the ray's time.

        times : S float (or one number) seconds on the actors' clock; default :attr:`time_s`.
        Everything else as :meth:`Scene.cast_rays`; ``actor_ids`` is always given.
        """
        o, d, shape = validation.ray_arrays(origins, directions)
        low, high = validation.ray_interval(t_min, t_max)
        wanted = validation.outputs(outputs, OUTPUTS)
        nthreads = thread_count(threads)
        n = o.shape[0]
        o = np.ascontiguousarray(o, dtype=np.float64)
        d = np.ascontiguousarray(d, dtype=np.float64)
        ray_times = self._times(times, shape, n)
        t_hit = np.empty(n, dtype=np.float32)
        prim = np.empty(n, dtype=np.int32) if "primitive_ids" in wanted else None
        geom = np.empty(n, dtype=np.int32)  # always: static ids are remapped (still actors), prim offsets
        uvs = np.empty((n, 2), dtype=np.float32) if "primitive_uvs" in wanted else None
        normals = np.empty((n, 3), dtype=np.float32) if "primitive_normals" in wanted else None
        instance = np.empty(n, dtype=np.int32)
        columns = shape[-1] if len(shape) >= 2 else 0
        # The static geometry first, on its own fast path, exactly as a scene without actors.
        if self.static is not None:
            self.static._native.cast(o, d, low, high, t_hit, prim, geom, uvs, normals, nthreads, columns)
        else:
            t_hit.fill(np.inf)
            geom.fill(-1)
            if prim is not None:
                prim.fill(-1)
            for array in (uvs, normals):
                if array is not None:
                    array.fill(0.0)
        instance.fill(-1)
        if self._instances is not None and n:
            self._cast_instances(o, d, ray_times, low, high, nthreads, (t_hit, prim, geom, uvs, normals, instance))
        on_actor = instance >= 0
        actor_of_instance = np.array(self._moving, dtype=np.int32)
        actor_ids = np.full(n, -1, dtype=np.int32)
        actor_ids[on_actor] = actor_of_instance[instance[on_actor]]
        on_static = (~on_actor) & (geom >= 0)
        if prim is not None and self.static is not None and self.static.geometry_count > 1:
            prim[on_static] -= self.static._face_offsets[geom[on_static]]
        geometry = self._geometry_of_static[geom]  # -1 (a miss) indexes the trailing -1
        still = on_static & (geometry >= self.static_count)
        actor_ids[still] = geometry[still] - self.static_count
        geometry[on_actor] = self.static_count + actor_ids[on_actor]

        def shaped(array: np.ndarray | None) -> np.ndarray | None:
            return None if array is None else array.reshape(shape + array.shape[1:])

        return ActorHits(
            t_hit.reshape(shape),
            shaped(prim),
            shaped(geometry) if "geometry_ids" in wanted else None,
            shaped(uvs),
            shaped(normals),
            actor_ids=actor_ids.reshape(shape),
        )

    def _times(self, times: Any, shape: tuple[int, ...], n: int) -> np.ndarray:
        if times is None:
            return np.full(n, self.time_s, dtype=np.float64)
        try:
            array = np.asarray(times, dtype=np.float64)
        except (TypeError, ValueError):
            raise InvalidInputError("times", "must be numbers (seconds)") from None
        if array.ndim == 0:
            array = np.full(n, float(array))
        elif array.shape != shape:
            raise InvalidInputError("times", f"must have the rays' shape {shape}, got {array.shape}")
        array = np.ascontiguousarray(array.reshape(-1))
        if not np.all(np.isfinite(array)):
            raise InvalidInputError("times", "must be finite")
        return array

    def _poses(self, times: np.ndarray) -> np.ndarray:
        """(moving actors, len(times), 7) rows x, y, z, qx, qy, qz, qw of every moving actor.

        Trajectories with the same pose times (``positions`` and ``orientations`` at ``times_s``,
        as a Trajectory holds them) are interpolated together, in one set of array operations;
        any other motion through its own ``sample``."""
        rows = np.empty((len(self._moving), times.shape[0], 7), dtype=np.float64)
        for slots, knots, positions, orientations in self._batches:
            slack = 1e-9 * max(1.0, abs(float(knots[0])), abs(float(knots[-1])))
            if times.size and (times.min() < knots[0] - slack or times.max() > knots[-1] + slack):
                index = self._moving[slots[0]]
                key = self.actors[index].key or f"actors[{index}]"
                raise InvalidInputError(
                    f"{key}.trajectory",
                    f"times {float(times.min())!r}..{float(times.max())!r} s fall outside the trajectory's "
                    f"{float(knots[0])!r}..{float(knots[-1])!r} s (a trajectory is not extrapolated; give poses "
                    "that cover the whole scan)",
                )
            rows[slots, :, :3], rows[slots, :, 3:] = _interpolate(knots, positions, orientations, times)
        for slot in self._single:
            index = self._moving[slot]
            try:
                positions, orientations = self._motions[slot].sample(times)
            except InvalidInputError as error:
                key = self.actors[index].key or f"actors[{index}]"
                raise InvalidInputError(f"{key}.trajectory", error.message) from None
            rows[slot, :, :3] = positions
            rows[slot, :, 3:] = orientations
        return rows

    def _cast_instances(
        self,
        o: np.ndarray,
        d: np.ndarray,
        times: np.ndarray,
        low: float,
        high: float,
        threads: int,
        out: tuple[np.ndarray | None, ...],
    ) -> None:
        """The instance pass over the static hits in ``out``, one core call per group of rays:
        within one segment of every trajectory (so the core's interpolation is the trajectory's)
        and at most MAX_SPAN_S long (so the actors' swept bounds stay tight)."""
        assert self._instances is not None
        segment = np.searchsorted(self._knots, times, side="right")
        start = float(times.min())
        window = np.floor((times - start) / MAX_SPAN_S).astype(np.int64)
        key = segment.astype(np.int64) * (int(window.max()) + 1) + window
        if key.min() == key.max():
            groups: list[np.ndarray | None] = [None]
            spans = [(start, float(times.max()))]
        else:
            order = np.argsort(key, kind="stable")
            cuts = np.flatnonzero(np.diff(key[order])) + 1
            groups = list(np.split(order.astype(np.int64), cuts))
            spans = [(float(times[g].min()), float(times[g].max())) for g in groups]
        ends = self._poses(np.array([t for span in spans for t in span]))  # one sampling per actor
        mesh = np.array([self._mesh_slot[self.actors[i].mesh] for i in self._moving], dtype=np.int32)
        t_hit, prim, geom, uvs, normals, instance = out
        for index, (rows, (t0, t1)) in enumerate(zip(groups, spans)):
            self._instances.cast(
                o,
                d,
                times,
                rows,
                low,
                high,
                mesh,
                np.ascontiguousarray(ends[:, 2 * index]),
                np.ascontiguousarray(ends[:, 2 * index + 1]),
                t0,
                t1,
                t_hit,
                prim,
                geom,
                uvs,
                normals,
                instance,
                threads,
            )

    def test_occlusions(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        threads: int | None = None,
        times: Any = None,
    ) -> np.ndarray:
        """S bool: whether anything, actors where they are at ``times``, is hit within [t_min, t_max]."""
        return self.cast_rays(origins, directions, t_min, t_max, outputs=(), threads=threads, times=times).hit

    def velocities(self, points: Any, actor_ids: Any, times: Any) -> np.ndarray:
        """(N, 3) float64 world velocity (m/s) of the surface points (N, 3) of actors ``actor_ids``
        (N; -1: static, velocity 0) at ``times`` (N): the actor's linear velocity plus its angular
        velocity crossed with the point's offset from the actor's origin, on the trajectory
        segment that holds the time (the right-hand one at a pose time)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        ids = np.asarray(actor_ids).reshape(-1)
        t = np.asarray(times, dtype=np.float64).reshape(-1)
        velocity = np.zeros_like(p)
        for index in np.unique(ids[ids >= 0]):
            actor = self.actors[int(index)]
            if actor.motion is None:
                continue
            rows = np.flatnonzero(ids == index)
            knots = np.asarray(actor.motion.times_s, dtype=np.float64)
            seg = np.clip(np.searchsorted(knots, t[rows], side="right") - 1, 0, knots.size - 2)
            t0, t1 = knots[seg], knots[seg + 1]
            (p0, q0), (p1, q1) = actor.motion.sample(t0), actor.motion.sample(t1)
            position, _ = actor.motion.sample(t[rows])
            linear = (p1 - p0) / (t1 - t0)[:, None]
            # the rotation from q0 to q1 (world frame, shorter arc) as an angular velocity
            q0_conj = q0 * np.array([-1.0, -1.0, -1.0, 1.0])
            rel = _multiply(q1, q0_conj)
            rel = np.where(rel[:, 3:4] < 0.0, -rel, rel)
            sin_half = np.linalg.norm(rel[:, :3], axis=1)
            angle = 2.0 * np.arctan2(sin_half, rel[:, 3])
            axis = np.divide(rel[:, :3], sin_half[:, None], out=np.zeros_like(rel[:, :3]), where=sin_half[:, None] > 0)
            omega = axis * (angle / (t1 - t0))[:, None]
            velocity[rows] = linear + np.cross(omega, p[rows] - position)
        return velocity


def _interpolate(
    knots: np.ndarray, positions: np.ndarray, orientations: np.ndarray, times: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Positions (A, T, 3) and unit quaternions (A, T, 4) of A trajectories with the same pose
    times ``knots`` (N,) (positions (A, N, 3), unit orientations (A, N, 4)) at ``times`` (T,)
    within them: positions linearly, orientations by slerp along the shorter arc, with
    the sensor's own slerp (sensorsim.geometry.rotations)."""
    t = np.clip(times, knots[0], knots[-1])
    index = np.clip(np.searchsorted(knots, t, side="right") - 1, 0, knots.shape[0] - 2)
    weight = ((t - knots[index]) / (knots[index + 1] - knots[index]))[None, :, None]
    p0, p1 = positions[:, index], positions[:, index + 1]
    q = slerp(orientations[:, index], orientations[:, index + 1], weight[..., 0])
    return p0 + weight * (p1 - p0), q


class _Still:
    """The motion of an instance that stands still (a still actor over a static scene given built)."""

    times_s = np.zeros(0)

    def __init__(self, position: Sequence[float], orientation: Sequence[float]):
        q = np.array(orientation, dtype=np.float64)
        self._position = np.array(position, dtype=np.float64)
        self._orientation = q / np.linalg.norm(q)

    def sample(self, times_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        count = np.asarray(times_s).reshape(-1).shape[0]
        return np.tile(self._position, (count, 1)), np.tile(self._orientation, (count, 1))


def _built(mesh: tuple[np.ndarray, np.ndarray] | Scene, threads: int, kernel: str, simd: str) -> Scene:
    return mesh if isinstance(mesh, Scene) else Scene.from_meshes([mesh], threads=threads, kernel=kernel, simd=simd)


def _multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton products a * b of quaternions (N, 4), x, y, z, w."""
    ax, ay, az, aw = np.moveaxis(a, -1, 0)
    bx, by, bz, bw = np.moveaxis(b, -1, 0)
    return np.stack(
        [
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz,
        ],
        axis=-1,
    )
