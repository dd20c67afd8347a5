"""The native-backed Scene: the only module that imports ``sensorsim._core``."""

from __future__ import annotations

import os
import time
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from sensorsim.errors import InvalidInputError, NativeCoreMissingError
from sensorsim.geometry import validation
from sensorsim.geometry.hits import OUTPUTS, RayHits
from sensorsim.geometry.surfaces import FileSurface


def _core() -> Any:
    try:
        from sensorsim import _core
    except ImportError as error:  # a source checkout without a build, or a broken wheel
        raise NativeCoreMissingError(
            "the native ray caster sensorsim._core is not built; install the package with "
            f"`pip install .` (needs a C++17 compiler) ({error})"
        ) from None
    return _core


class _NativeOnFirstUse:
    """``sensorsim._core``, imported when one of its names is first used, so that a missing build
    is a readable NativeCoreMissingError there and not an import crash."""

    def __getattr__(self, name: str) -> Any:
        value = getattr(_core(), name)
        setattr(self, name, value)  # found directly from now on: no import per native call
        return value


if TYPE_CHECKING:
    # The type checker reads the module's generated stub (sensorsim/_core.pyi) through this name.
    from sensorsim import _core as native
else:
    native = _NativeOnFirstUse()


#: The ray/triangle kernels a Scene can be built with (src/core/kernel.h has each contract).
KERNELS = {
    "record": 0,  # anchored projection record, error-bounded edges, watertight fallback (default)
    "record-unguarded": 1,  # the same record without the bounds and the fallback: can leak at edges
    "record-absolute": 2,  # Wald's original: world float32 coordinates, no guard
    "moller-trumbore": 3,  # Moller-Trumbore 1997 on the anchored float32 vertices
    "watertight": 4,  # Woop, Benthin, Wald 2013 on every triangle
}


#: What each kernel promises, as measured by ``sensorsim bench numerics`` (README, Accuracy).
KERNEL_BOUNDS = {
    "record": "no leaks, no false hits; p99 range error <= 0.1 mm within 1 km of the anchor, at any offset",
    "record-unguarded": "p99 range error as record; rays through shared edges and vertices can leak",
    "record-absolute": "error grows with the distance from the origin (cm at 1e6 m); can leak",
    "moller-trumbore": "can leak at shared edges; poor distance on slivers",
    "watertight": "no leaks; distance poorly conditioned on slivers (sub-mm)",
}


def choose_kernel(kernel: Any) -> tuple[str, str]:
    """The kernel to build with and why. ``"auto"`` picks ``"record"`` for every scene: it is the
    only fast kernel with zero leaks, and the anchor that keeps far scenes precise costs nothing,
    so no scene is cheaper with another one (see README, Accuracy)."""
    if kernel is None or kernel == "auto":
        return "record", "auto: the only kernel that is both watertight and near the fastest"
    if not isinstance(kernel, str) or kernel not in KERNELS:
        raise InvalidInputError("kernel", f"unknown kernel {kernel!r}; known: auto, {', '.join(KERNELS)}")
    return kernel, "chosen by the caller"


#: The instruction sets the native traversal is compiled for (src/core/trace.h). Every one returns
#: the same bits; "auto" takes the fastest the CPU has.
SIMD = {"sse2": 0, "avx2": 1, "avx512": 2}


def choose_simd(simd: Any) -> int:
    """The native instruction-set id for ``simd`` ("auto", "sse2", "avx2" or "avx512"); one the
    CPU lacks is refused rather than silently replaced."""
    if simd is None or simd == "auto":
        return max(i for i in SIMD.values() if native.isa_available(i))
    if not isinstance(simd, str) or simd not in SIMD:
        raise InvalidInputError("simd", f"unknown instruction set {simd!r}; known: auto, {', '.join(SIMD)}")
    if not native.isa_available(SIMD[simd]):
        available = ", ".join(name for name, i in SIMD.items() if native.isa_available(i))
        raise InvalidInputError("simd", f"{simd!r} is not available on this CPU; available: {available}")
    return SIMD[simd]


#: More threads than this is a mistake, not a machine (each is a real OS thread per call).
MAX_THREADS = 1024


def default_threads() -> int:
    """Cores this process may use (affinity-aware)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def core_available() -> bool:
    """True when the native core is built (``_core()`` would not raise)."""
    try:
        _core()
    except ImportError:
        return False
    return True


def require_core() -> None:
    """Raises :class:`NativeCoreMissingError` (an ImportError) when the native core is not built,
    with the reason and the fix in its message."""
    _core()


def thread_count(threads: Any) -> int:
    """The worker threads for ``threads`` (None: every core this process may use), checked as
    ``Scene.cast_rays`` checks it: the one rule for every native call's ``threads``."""
    return _threads(threads)


def _threads(threads: Any) -> int:
    if threads is None:
        return default_threads()
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or not 1 <= threads <= MAX_THREADS:
        raise InvalidInputError("threads", f"must be an integer from 1 to {MAX_THREADS}, got {threads!r}")
    return int(threads)


class Scene:
    """Triangle meshes with a BVH, cast against in batches.

    ``Scene(vertices, faces)`` builds one geometry (id 0): vertices (N, 3) real, faces (M, 3)
    integer indices into them. Triangles with a NaN or infinite vertex, or of zero area, are left
    out (they never hit) and counted in :attr:`stats`. Coordinates are stored relative to an
    anchor chosen in double (the centre of the scene's bounds), so a scene a million metres from
    the origin keeps its precision.
    """

    def __init__(
        self, vertices: Any, faces: Any, *, threads: int | None = None, kernel: str = "auto", simd: str = "auto"
    ):
        self._build([validation.mesh_arrays(vertices, faces)], threads, kernel, simd)

    @classmethod
    def from_meshes(
        cls, meshes: Iterable[Any], *, threads: int | None = None, kernel: str = "auto", simd: str = "auto"
    ) -> Scene:
        """One geometry per mesh, ids in the order given.

        meshes : iterable of ``(vertices, faces)`` pairs or objects with ``vertices`` and
        ``faces`` attributes (``trimesh.Trimesh``).
        """
        arrays = []
        for index, mesh in enumerate(meshes):
            if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
                pair: tuple[Any, ...] = (mesh.vertices, mesh.faces)
            else:
                try:
                    pair = tuple(mesh)
                except TypeError:
                    pair = ()
                if len(pair) != 2:
                    raise InvalidInputError(f"meshes[{index}]", "must be a (vertices, faces) pair or a mesh")
            try:
                arrays.append(validation.mesh_arrays(*pair))
            except InvalidInputError as error:
                raise InvalidInputError(f"meshes[{index}].{error.field}", error.message) from None
        scene = cls.__new__(cls)
        scene._build(arrays, threads, kernel, simd)
        return scene

    @classmethod
    def from_file(cls, path: Any, *, threads: int | None = None, kernel: str = "auto", simd: str = "auto") -> Scene:
        """Load any mesh or scene file trimesh reads; each mesh in it becomes one geometry id."""
        from sensorsim.geometry.loading import load_meshes

        meshes = load_meshes(path)
        scene = cls.from_meshes([(m.vertices, m.faces) for m in meshes], threads=threads, kernel=kernel, simd=simd)
        scene.geometry_names = [m.name for m in meshes]
        scene.geometry_surfaces = [m.surface for m in meshes]  # materials, per-face albedo
        return scene

    def _build(
        self, arrays: Sequence[tuple[np.ndarray, np.ndarray]], threads: Any, kernel: Any, simd: Any = "auto"
    ) -> None:
        nthreads = _threads(threads)
        kernel_name, kernel_reason = choose_kernel(kernel)
        isa = choose_simd(simd)
        offsets = np.zeros(len(arrays) + 1, dtype=np.int64)
        vertex_offset = 0
        faces_all = []
        for index, (vertices, faces) in enumerate(arrays):
            faces_all.append(faces.astype(np.int64) + vertex_offset)
            vertex_offset += vertices.shape[0]
            offsets[index + 1] = offsets[index] + faces.shape[0]
        if vertex_offset >= 2**31 or offsets[-1] >= 2**31:
            raise InvalidInputError("faces", "at most 2**31 - 1 vertices and triangles are supported")
        vertices = np.concatenate([v for v, _ in arrays]) if arrays else np.zeros((0, 3), np.float64)
        faces = (
            np.ascontiguousarray(np.concatenate(faces_all), dtype=np.int32) if arrays else np.zeros((0, 3), np.int32)
        )
        geometry_of_face = np.repeat(np.arange(len(arrays), dtype=np.int32), np.diff(offsets))
        start = time.perf_counter()
        self._native = native.Scene(vertices, faces, geometry_of_face, nthreads, KERNELS[kernel_name], isa)
        build_seconds = time.perf_counter() - start
        self._face_offsets = offsets[:-1].astype(np.int32)
        self.geometry_count = len(arrays)
        self.geometry_names: list[str] | None = None
        #: what the file said about each geometry's surface (sensorsim.geometry.surfaces), or None
        self.geometry_surfaces: list[FileSurface | None] | None = None
        self._stats = dict(self._native.stats())
        self._stats.pop("kernel_id", None)
        self._stats["kernel"] = kernel_name
        self._stats["kernel_reason"] = kernel_reason
        self._stats["kernel_bound"] = KERNEL_BOUNDS[kernel_name]
        self._stats["geometries"] = len(arrays)
        self._stats["build_seconds"] = build_seconds
        self._stats["bytes_per_triangle"] = (
            self._stats["bytes"] / self._stats["triangles_kept"] if self._stats["triangles_kept"] else 0.0
        )

    @property
    def stats(self) -> dict:
        """Triangles kept and left out (and why), nodes, bytes, build seconds, anchor."""
        return dict(self._stats)

    @property
    def anchor(self) -> np.ndarray:
        """(3,) float64: the origin of the local frame the scene is stored in."""
        return np.array(self._stats["anchor"], dtype=np.float64)

    def cast_rays(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        outputs: Sequence[str] | None = None,
        threads: int | None = None,
    ) -> RayHits:
        """Closest hit of every ray.

        origins, directions : S + (3,) float (any leading shape S; float32 or float64, any strides).
            Rays given as a grid, S = (..., rows, columns) with neighbours next to each other (a
            sweep's beams x columns, a frame's pixels), are traced in tiles of neighbours, which
            is faster; the results are the same as for the same rays in any other shape.
        t_min, t_max : the accepted interval ``t_min <= t <= t_max``, in units of |direction|.
        outputs : names from ``OUTPUTS`` to compute (default all); ``t_hit`` always is.
        threads : worker threads (default: every core this process may use).
        Returns :class:`RayHits` whose arrays have leading shape S.
        """
        o, d, shape = validation.ray_arrays(origins, directions)
        low, high = validation.ray_interval(t_min, t_max)
        wanted = validation.outputs(outputs, OUTPUTS)
        n = o.shape[0]
        t_hit = np.empty(n, dtype=np.float32)
        prim = np.empty(n, dtype=np.int32) if "primitive_ids" in wanted else None
        geom = np.empty(n, dtype=np.int32) if "geometry_ids" in wanted else None
        uvs = np.empty((n, 2), dtype=np.float32) if "primitive_uvs" in wanted else None
        normals = np.empty((n, 3), dtype=np.float32) if "primitive_normals" in wanted else None
        geom_scratch: np.ndarray | None
        if geom is None and prim is not None and self.geometry_count > 1:
            geom_scratch = np.empty(n, dtype=np.int32)  # needed to make ids local to their geometry
        else:
            geom_scratch = geom
        columns = shape[-1] if len(shape) >= 2 else 0
        self._native.cast(o, d, low, high, t_hit, prim, geom_scratch, uvs, normals, _threads(threads), columns)
        if prim is not None and self.geometry_count > 1:
            assert geom_scratch is not None  # allocated above for this case
            hit = prim >= 0
            prim[hit] -= self._face_offsets[geom_scratch[hit]]

        def shaped(array):
            return None if array is None else array.reshape(shape + array.shape[1:])

        return RayHits(shaped(t_hit), shaped(prim), shaped(geom), shaped(uvs), shaped(normals))

    def test_occlusions(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        threads: int | None = None,
    ) -> np.ndarray:
        """S bool: True where the ray hits anything with ``t_min <= t <= t_max`` (any hit, early exit)."""
        o, d, shape = validation.ray_arrays(origins, directions)
        low, high = validation.ray_interval(t_min, t_max)
        occluded = np.empty(o.shape[0], dtype=np.bool_)
        self._native.occluded(o, d, low, high, occluded, _threads(threads))
        return occluded.reshape(shape)

    def __repr__(self) -> str:
        s = self._stats
        return f"Scene(triangles={s['triangles_kept']}, geometries={s['geometries']}, nodes={s['nodes']})"
