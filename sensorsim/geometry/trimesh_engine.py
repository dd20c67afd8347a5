"""A trimesh ray engine backed by a sensorsim Scene.

``RayMeshIntersector(mesh)`` answers the queries of trimesh's ray engines
(``intersects_id``, ``intersects_location``, ``intersects_first``, ``intersects_any``,
``contains_points``) with the same argument names and the same return types, dtypes and shapes,
empty results included: an empty ``locations`` is float64 of shape ``(0, 3)``, as trimesh's
embree engine returns it (its r-tree engine returns ``(0,)`` or ``(0, 3)`` depending on why
nothing was hit). Plug it into one mesh with :func:`attach`, or make it trimesh's embree engine
for every mesh made afterwards with :func:`install`; ``mesh.contains(points)`` and friends then
use it.

It takes the constructor arguments of trimesh's embree engine,
``RayMeshIntersector(geometry, scale_to_box=True)``. ``scale_to_box`` is checked and kept but
changes nothing: embree scales a mesh to a box of about 100 units because it casts in float32
world coordinates, whereas sensorsim's Scene stores vertices relative to the centre of their
bounds and recomputes distances in double, and the re-cast step below is already relative to the
mesh's size. The mesh is not read until the first query, because trimesh's primitives
(``trimesh.primitives.Box()``) make their ``ray`` before they have vertices.

How it differs from trimesh's own engines, on purpose:

- Hits are ordered by ray index, then by distance along the ray (trimesh's r-tree engine
  orders the hits of one ray by its r-tree, and ``intersects_location`` by a hash).
- ``multiple_hits=True`` re-casts every ray from just past its last hit, as trimesh's embree
  engine does: the new origin is the hit point plus ``max(1e-8, 1e-6 * scale)`` along the unit
  direction (``scale``: the diagonal of the mesh's bounding box), so two surfaces closer than
  that along a ray count once. A re-cast that finds the same triangle again, or a hit behind the
  new origin, is rounding in the engine: the step doubles (up to 12 times) and the hit is not
  counted. ``max_hits`` caps the hits per ray (default 100, as trimesh's embree engine;
  ``None``: no cap).
- Every query starts a ray ``2**-21 * h`` behind its origin (``h``: half the diagonal of the
  mesh's bounding box), so a surface through the origin is hit whatever way the Scene rounded it:
  the Scene stores vertices in float32 relative to the centre of the bounds, which moves a
  surface by up to about ``2**-24 * h``, and a ray starting on it then sees it at ``t`` a little
  below 0 or not at all. Surfaces at most that far behind the origin count as at the origin
  (trimesh's r-tree engine takes hits up to ``1e-6 / |direction|`` behind it).
- A ray through an edge shared by two triangles reports one of them (the engine is
  watertight), where the r-tree engine reports both in ``intersects_id``.
- Hit locations are the ray's intersection with the hit triangle's plane, computed in float64
  (the engine's distance is float32).

The engine is any object with the ``cast_rays`` / ``test_occlusions`` interface of
:class:`sensorsim.Scene` holding the mesh's faces as its only geometry (default: a
``sensorsim.Scene`` built from ``mesh.vertices, mesh.faces`` on the first query, and rebuilt
when a trimesh mesh's content hash changes). An engine passed in is used as given.
"""

from __future__ import annotations

import sys
import types
from types import SimpleNamespace
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.engine import RayEngine

__all__ = ["RayMeshIntersector", "attach", "install", "uninstall"]

#: The re-cast step past a hit: max(_OFFSET_FLOOR, _OFFSET_FACTOR * bounding-box diagonal).
_OFFSET_FACTOR = 1e-6
_OFFSET_FLOOR = 1e-8
#: Consecutive step doublings a ray stuck on a hit gets before it is dropped.
_MAX_STUCK = 12
#: How far behind its origin every ray starts, as a fraction of half the bounding-box diagonal:
#: eight float32 ulps at the mesh's extent, above the Scene's rounding of its vertices.
_BACK_OFF_FACTOR = 2.0**-21
#: Below this |cos| between a ray and the hit triangle's normal, the plane intersection is
#: ill-conditioned and the engine's own distance is used for the location.
_GRAZING_COS = 1e-9

#: trimesh's embree engine's default cap on hits per ray in ``intersects_id``.
_DEFAULT_MAX_HITS = 100

_EMPTY_INT = np.zeros(0, dtype=np.int64)


class _MeshState:
    """What the queries need from the mesh, built once per mesh content."""

    def __init__(self, mesh: Any, engine: RayEngine | None):
        vertices = np.asarray(mesh.vertices, dtype=np.float64)
        faces = np.asarray(mesh.faces, dtype=np.int64).reshape(-1, 3)
        if vertices.ndim != 2 or vertices.shape[1] != 3:
            raise InvalidInputError("mesh.vertices", f"must have shape (N, 3), got {vertices.shape}")
        if faces.size and (faces.min() < 0 or faces.max() >= len(vertices)):
            raise InvalidInputError("mesh.faces", f"holds indices out of range for {len(vertices)} vertices")
        if engine is None:
            from sensorsim.geometry.scene import Scene

            engine = Scene(vertices, faces)
        self.engine: RayEngine = engine
        self.face_count = len(faces)
        a = vertices[faces[:, 0]]
        self.plane_origins = a
        self.plane_normals = np.cross(vertices[faces[:, 1]] - a, vertices[faces[:, 2]] - a)
        used = vertices[np.unique(faces)] if faces.size else np.zeros((0, 3))
        used = used[np.isfinite(used).all(axis=1)]
        if len(used):
            self.bounds = np.array([used.min(axis=0), used.max(axis=0)])
            diagonal = float(np.linalg.norm(self.bounds[1] - self.bounds[0]))
        else:
            self.bounds = np.zeros((2, 3))
            diagonal = 0.0
        scale = diagonal if np.isfinite(diagonal) and diagonal > 0 else 1.0
        self.step = max(_OFFSET_FLOOR, _OFFSET_FACTOR * scale)
        self.back_off = _BACK_OFF_FACTOR * scale / 2.0


class RayMeshIntersector:
    """trimesh's ray queries on a mesh, answered by a sensorsim Scene.

    mesh : a ``trimesh.Trimesh`` (or any object with ``vertices`` (N, 3) and ``faces`` (M, 3)),
        read on the first query, not here. ``geometry=`` is the same argument under the name
        trimesh's embree engine gives it.
    scale_to_box : bool, trimesh's embree engine's argument; accepted and kept, no effect (see
        the module's docstring).
    engine : an already-built Scene-like object (``cast_rays``, ``test_occlusions``) holding
        exactly ``mesh.faces`` as one geometry; default: a ``sensorsim.Scene`` of the mesh.
    """

    def __init__(self, mesh: Any = None, scale_to_box: bool = True, *, engine: Any = None, geometry: Any = None):
        if geometry is not None:
            if mesh is not None:
                raise InvalidInputError("geometry", "is another name for mesh: pass one of them, not both")
            mesh = geometry
        # a declared attribute, not a read one: a trimesh primitive computes its vertices lazily
        # and has none yet while its constructor makes its ray engine
        missing = [name for name in ("vertices", "faces") if not _declares(mesh, name)]
        if missing:
            raise InvalidInputError(
                "mesh", f"must have vertices and faces, got {type(mesh).__name__} without {' and '.join(missing)}"
            )
        if not isinstance(scale_to_box, (bool, np.bool_)):
            raise InvalidInputError("scale_to_box", f"must be True or False, got {scale_to_box!r}")
        if engine is not None:
            for method in ("cast_rays", "test_occlusions"):
                if not callable(getattr(engine, method, None)):
                    raise InvalidInputError("engine", f"must have a {method}() method like sensorsim.Scene")
            count = getattr(engine, "geometry_count", 1)
            if count != 1:
                raise InvalidInputError("engine", f"must hold the mesh as its only geometry, got {count} geometries")
        self.mesh = mesh
        self.scale_to_box = bool(scale_to_box)
        self._engine = engine
        self._key: Any = None
        self._state: _MeshState | None = None

    # -- the engine ---------------------------------------------------------------------------

    @property
    def engine(self) -> RayEngine:
        """The Scene answering the queries (built on first use unless one was passed in)."""
        return self._current().engine

    def _current(self) -> _MeshState:
        key = _content_key(self.mesh)
        if self._state is None or key != self._key:
            self._state = _MeshState(self.mesh, self._engine)
            self._key = key
        return self._state

    def _closest(self, state: _MeshState, origins: np.ndarray, directions: np.ndarray):
        hits = state.engine.cast_rays(origins, directions, outputs=("t_hit", "primitive_ids"))
        triangles = np.asarray(hits.primitive_ids, dtype=np.int64).reshape(-1)
        distances = np.asarray(hits.t_hit, dtype=np.float64).reshape(-1)
        return triangles, distances

    # -- trimesh's queries --------------------------------------------------------------------

    def intersects_id(
        self,
        ray_origins: Any,
        ray_directions: Any,
        multiple_hits: bool = True,
        max_hits: int | None = _DEFAULT_MAX_HITS,
        return_locations: bool = False,
    ):
        """Triangles hit by each ray.

        ray_origins, ray_directions : (n, 3) float.
        multiple_hits : every hit along each ray (True) or only the first (False).
        max_hits : at most this many hits per ray when ``multiple_hits`` (None: no cap).
        return_locations : also return the hit points.

        Returns ``index_tri (h,) int64, index_ray (h,) int64`` and, with ``return_locations``,
        ``locations (h, 3) float64`` (``(0, 3)`` when nothing was hit). Hits are ordered by
        ray, then by distance along the ray.
        """
        origins, directions = _rays(ray_origins, ray_directions)
        cap = _max_hits(max_hits)
        state = self._current()
        if cap is None:
            cap = max(1, state.face_count)
        count = len(origins)

        length = np.linalg.norm(directions, axis=1)
        usable = np.isfinite(length) & (length > 0) & np.isfinite(origins).all(axis=1)
        unit = np.zeros_like(directions)
        unit[usable] = directions[usable] / length[usable, None]

        found_tri: list[np.ndarray] = []
        found_ray: list[np.ndarray] = []
        found_loc: list[np.ndarray] = []
        position = origins - state.back_off * unit
        live = np.flatnonzero(usable)
        last = np.full(count, -1, dtype=np.int64)
        hits_so_far = np.zeros(count, dtype=np.int64)
        stuck = np.zeros(count, dtype=np.int64)
        step = np.full(count, state.step)
        first_pass = True

        while live.size:
            triangles, distances = self._closest(state, position[live], unit[live])
            hit = triangles >= 0
            rays = live[hit]
            if rays.size == 0:
                break
            triangles, distances = triangles[hit], distances[hit]
            distances = self._plane_distances(state, position[rays], unit[rays], triangles, distances)
            locations = position[rays] + distances[:, None] * unit[rays]
            if first_pass or not multiple_hits:
                good = np.ones(rays.size, dtype=bool)
            else:
                # the same triangle again, or a hit behind the stepped origin, is rounding
                good = (triangles != last[rays]) & (distances >= 0.0)
            found_tri.append(triangles[good])
            found_ray.append(rays[good])
            found_loc.append(locations[good])
            if not multiple_hits:
                break
            first_pass = False

            advanced = rays[good]
            hits_so_far[advanced] += 1
            last[advanced] = triangles[good]
            stuck[advanced] = 0
            step[advanced] = state.step
            position[advanced] = locations[good] + state.step * unit[advanced]

            held = rays[~good]
            stuck[held] += 1
            step[held] *= 2.0
            position[held] += step[held, None] * unit[held]

            live = np.concatenate([advanced[hits_so_far[advanced] < cap], held[stuck[held] <= _MAX_STUCK]])

        if not found_ray or sum(len(r) for r in found_ray) == 0:
            if return_locations:
                return _EMPTY_INT.copy(), _EMPTY_INT.copy(), np.zeros((0, 3), dtype=np.float64)
            return _EMPTY_INT.copy(), _EMPTY_INT.copy()
        index_tri = np.concatenate(found_tri)
        index_ray = np.concatenate(found_ray)
        # passes are in distance order along each ray, so a stable sort by ray finishes the job
        order = np.argsort(index_ray, kind="stable")
        index_tri, index_ray = index_tri[order], index_ray[order]
        if return_locations:
            return index_tri, index_ray, np.concatenate(found_loc)[order]
        return index_tri, index_ray

    def intersects_location(self, ray_origins: Any, ray_directions: Any, multiple_hits: bool = True, **kwargs):
        """Hit points: ``locations (h, 3) float64, index_ray (h,) int64, index_tri (h,) int64``.

        kwargs go to :meth:`intersects_id` (``max_hits``).
        """
        index_tri, index_ray, locations = self.intersects_id(
            ray_origins, ray_directions, multiple_hits=multiple_hits, return_locations=True, **kwargs
        )
        return locations, index_ray, index_tri

    def intersects_first(self, ray_origins: Any, ray_directions: Any) -> np.ndarray:
        """(n,) int64: the first triangle each ray hits, -1 where it hits nothing."""
        origins, directions = _rays(ray_origins, ray_directions)
        result = np.full(len(origins), -1, dtype=np.int64)
        if len(origins):
            state = self._current()
            triangles, _ = self._closest(state, _backed_off(state, origins, directions), directions)
            result[:] = triangles
        return result

    def intersects_any(self, ray_origins: Any, ray_directions: Any) -> np.ndarray:
        """(n,) bool: whether each ray hits the mesh at all."""
        origins, directions = _rays(ray_origins, ray_directions)
        if not len(origins):
            return np.zeros(0, dtype=bool)
        state = self._current()
        occluded = state.engine.test_occlusions(_backed_off(state, origins, directions), directions)
        return np.asarray(occluded, dtype=bool).reshape(-1)

    def contains_points(self, points: Any) -> np.ndarray:
        """(n,) bool: whether each point is inside the (closed) mesh; undefined on the surface.

        trimesh's own ray-parity test (``trimesh.ray.ray_util.contains_points``), fed with every
        hit along each ray (no ``max_hits`` cap, so deep meshes keep the right parity).
        """
        from trimesh.ray.ray_util import contains_points

        return contains_points(_AllHits(self), points)

    # -- helpers ------------------------------------------------------------------------------

    @staticmethod
    def _plane_distances(state, origins, unit, triangles, fallback):
        """Distance along the unit ray to each hit triangle's plane, in float64."""
        normals = state.plane_normals[triangles]
        along = np.einsum("ij,ij->i", normals, unit)
        across = np.einsum("ij,ij->i", normals, state.plane_origins[triangles] - origins)
        size = np.linalg.norm(normals, axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            distances = across / along
        exact = np.isfinite(distances) & (np.abs(along) > _GRAZING_COS * size)
        return np.where(exact, distances, fallback)

    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        if self._engine is None:  # a Scene we built is rebuilt after unpickling
            state["_state"] = None
            state["_key"] = None
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)

    def __repr__(self) -> str:
        engine = type(self._engine).__name__ if self._engine is not None else "Scene (default)"
        return f"RayMeshIntersector(faces={len(self.mesh.faces)}, engine={engine})"


class _AllHits:
    """What trimesh's parity test needs: ``mesh.bounds`` and uncapped ``intersects_location``."""

    def __init__(self, intersector: RayMeshIntersector):
        self._intersector = intersector
        self.mesh = SimpleNamespace(bounds=intersector._current().bounds)

    def intersects_location(self, ray_origins, ray_directions, multiple_hits=True):
        return self._intersector.intersects_location(
            ray_origins, ray_directions, multiple_hits=multiple_hits, max_hits=None
        )


def attach(mesh: Any, engine: RayEngine | None = None) -> RayMeshIntersector:
    """Make ``mesh.ray`` a sensorsim-backed :class:`RayMeshIntersector` and return it.

    trimesh creates a fresh ``ray`` for copies of the mesh; attach those again.
    """
    intersector = RayMeshIntersector(mesh, engine=engine)
    mesh.ray = intersector
    return intersector


#: What :func:`install` replaced, for :func:`uninstall`: (trimesh.ray's ray_pyembree attribute,
#: sys.modules' entry, has_embree); None while not installed.
_replaced: tuple[Any, Any, bool] | None = None
_EMBREE_MODULE = "trimesh.ray.ray_pyembree"


def install() -> None:
    """Make this adapter trimesh's embree engine, for the rest of the process.

    Afterwards ``trimesh.ray.has_embree`` is True and ``trimesh.ray.ray_pyembree`` (the
    attribute and the importable module) holds this :class:`RayMeshIntersector`, so every mesh
    made from then on with trimesh's default ``use_embree=True`` casts with sensorsim; meshes
    made before keep the engine they have. trimesh's own ``ray_pyembree`` (it needs ``embreex``)
    is set aside, not imported. Calling it twice is the same as once; :func:`uninstall` undoes it.
    """
    global _replaced
    import trimesh.ray

    if _replaced is not None:
        return
    module = types.ModuleType(
        _EMBREE_MODULE, "trimesh's embree engine, answered by sensorsim (trimesh_engine.install)."
    )
    module.__dict__["RayMeshIntersector"] = RayMeshIntersector
    _replaced = (trimesh.ray.__dict__.get("ray_pyembree"), sys.modules.get(_EMBREE_MODULE), trimesh.ray.has_embree)
    trimesh.ray.ray_pyembree = module
    sys.modules[_EMBREE_MODULE] = module
    trimesh.ray.has_embree = True


def uninstall() -> None:
    """Put back trimesh's embree engine (or its absence) as :func:`install` found it."""
    global _replaced
    import trimesh.ray

    if _replaced is None:
        return
    attribute, entry, has_embree = _replaced
    trimesh.ray.ray_pyembree = attribute
    if entry is None:
        sys.modules.pop(_EMBREE_MODULE, None)
    else:
        sys.modules[_EMBREE_MODULE] = entry
    trimesh.ray.has_embree = has_embree
    _replaced = None


def _declares(mesh: Any, name: str) -> bool:
    """Whether ``mesh`` has attribute ``name`` without reading it (a property is not run)."""
    if mesh is None:
        return False
    return name in getattr(mesh, "__dict__", {}) or hasattr(type(mesh), name)


def _content_key(mesh: Any) -> Any:
    """Changes when a trimesh mesh's arrays change (trimesh hashes content); identity otherwise."""
    try:
        return hash(mesh)
    except TypeError:
        return id(mesh)


def _backed_off(state: _MeshState, origins: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """The origins moved ``state.back_off`` against their directions (unchanged where a direction
    is zero or not finite: those rays miss anyway)."""
    length = np.linalg.norm(directions, axis=1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = np.where(np.isfinite(length) & (length > 0), directions / length, 0.0)
    return origins - state.back_off * unit


def _rays(ray_origins: Any, ray_directions: Any) -> tuple[np.ndarray, np.ndarray]:
    origins = _float_array("ray_origins", ray_origins)
    directions = _float_array("ray_directions", ray_directions)
    if origins.size == 0 and directions.size == 0:
        return np.zeros((0, 3)), np.zeros((0, 3))
    if origins.ndim != 2 or origins.shape[1] != 3:
        raise InvalidInputError("ray_origins", f"must have shape (n, 3), got {origins.shape}")
    if directions.shape != origins.shape:
        raise InvalidInputError(
            "ray_directions", f"shape {directions.shape} does not match ray_origins {origins.shape}"
        )
    return np.ascontiguousarray(origins), np.ascontiguousarray(directions)


def _float_array(name: str, value: Any) -> np.ndarray:
    try:
        return np.array(value, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise InvalidInputError(name, f"cannot be read as an (n, 3) float array ({error})") from None


def _max_hits(value: Any) -> int | None:
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
        raise InvalidInputError("max_hits", f"must be a positive integer or None, got {value!r}")
    return int(value)
