"""The ray casters the speed benchmark compares, behind one small interface.

Each engine takes NumPy arrays in and gives NumPy arrays out, and everything in between (dtype
conversions, tensor wrapping, splitting over threads, mapping the miss values to ``inf`` and
``-1``) is part of what is timed:

- ``build(vertices (N,3) float64, faces (M,3) int32, threads)`` -> a scene ready to cast (a lazy
  build is forced by casting one ray);
- ``cast(scene, origins (R,3) float32, directions (R,3) float32, threads)`` ->
  ``(t_hit (R,) float32, inf on a miss; primitive_ids (R,) int32, -1 on a miss)``;
- ``describe()`` -> the package versions, the settings used and the outputs the engine computes
  per ray (some compute more than the two returned: that work is part of their figure).

Each adapter uses its engine as that engine's own documentation and examples do for speed; the
rays come in whatever order the caller chose (``sensorsim.bench.rays.ORDERS``). Engines that
cannot be imported are reported with a reason instead of raising.
"""

from __future__ import annotations

import gc
import importlib.metadata
import json
import os
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

INSTALL_HINT = "not installed (pip install 'sensorsim[bench]')"
#: Rays per embreex call: small enough that N Python threads pulling chunks stay balanced when
#: one part of a sweep is all sky and another all ground, large enough to hide the call overhead.
EMBREEX_CHUNK = 16_384

_PROBE_RAY = (np.zeros((1, 3), np.float32), np.array([[0.0, 0.0, 1.0]], np.float32))


class Engine:
    name = ""
    #: What "build s" covers for this engine, for the table's notes.
    build_note = ""

    def build(self, vertices: np.ndarray, faces: np.ndarray, threads: int):
        raise NotImplementedError

    def cast(self, scene, origins: np.ndarray, directions: np.ndarray, threads: int, grid=None):
        """(t_hit, primitive_ids) of (R, 3) rays. grid: (rows, columns) when the rays are a
        row-major grid of neighbours (a sweep, a frame), for an engine whose API takes one;
        the others cast the same rays in the same order."""
        raise NotImplementedError

    def reported_bytes_per_triangle(self, scene) -> float | None:
        """The engine's own count of its memory per triangle, if it keeps one."""
        return None

    def describe(self) -> dict:
        """``{"versions": {package: version}, "settings": str, "outputs": [names computed per ray]}``."""
        return {"versions": {}, "settings": "", "outputs": []}

    def close(self) -> None:
        """Release worker threads and the like."""


class SensorsimEngine(Engine):
    name = "sensorsim"
    build_note = "sensorsim.Scene(v, f, threads=N), validation and conversions included"

    def __init__(self) -> None:
        from sensorsim import Scene
        from sensorsim.geometry.scene import require_core

        require_core()  # NativeCoreMissingError when the extension is not built

        self._scene_class = Scene

    def build(self, vertices, faces, threads):
        return self._scene_class(vertices, faces, threads=threads)

    def cast(self, scene, origins, directions, threads, grid=None):
        # Only the two outputs every engine returns here; sensorsim skips the others entirely.
        # A grid goes in as its shape (rows, columns, 3), as the sensors pass their rays.
        if grid is not None:
            origins, directions = origins.reshape(*grid, 3), directions.reshape(*grid, 3)
        hits = scene.cast_rays(origins, directions, outputs=("primitive_ids",), threads=threads)
        return hits.t_hit.reshape(-1), hits.primitive_ids.reshape(-1)

    def reported_bytes_per_triangle(self, scene):
        return float(scene.stats["bytes_per_triangle"])

    def describe(self):
        return {
            "versions": _versions("sensorsim", "numpy"),
            "settings": "Scene(v, f, threads=N); cast_rays(..., outputs=('primitive_ids',), threads=N): "
            "flat (R, 3) rays, or a sweep / frame as its (rows, columns, 3) grid",
            "outputs": ["t_hit", "primitive_ids"],
        }


class Open3DEngine(Engine):
    name = "open3d"
    build_note = "RaycastingScene(nthreads=N) + add_triangles + first cast of 1 ray (the build is lazy)"

    def __init__(self) -> None:
        import open3d

        self._o3d = open3d

    def build(self, vertices, faces, threads):
        o3d = self._o3d
        scene = o3d.t.geometry.RaycastingScene(nthreads=threads)
        scene.add_triangles(
            o3d.core.Tensor.from_numpy(np.ascontiguousarray(vertices, dtype=np.float32)),
            o3d.core.Tensor.from_numpy(np.ascontiguousarray(faces, dtype=np.uint32)),
        )
        self.cast(scene, *_PROBE_RAY, threads)
        return scene

    def cast(self, scene, origins, directions, threads, grid=None):
        rays = np.empty((origins.shape[0], 6), dtype=np.float32)
        rays[:, :3] = origins
        rays[:, 3:] = directions
        result = scene.cast_rays(self._o3d.core.Tensor.from_numpy(rays), nthreads=threads)
        t_hit = result["t_hit"].numpy()
        # INVALID_ID is 2**32 - 1: as int32 that is exactly the -1 the others use.
        primitive_ids = result["primitive_ids"].numpy().view(np.int32)
        return t_hit, primitive_ids

    def describe(self):
        return {
            "versions": _versions("open3d-cpu", "open3d"),
            "settings": "t.geometry.RaycastingScene(nthreads=N).cast_rays(one (R, 6) float32 tensor, nthreads=N)",
            # cast_rays has no way to ask for fewer: it always fills all five.
            "outputs": ["t_hit", "geometry_ids", "primitive_ids", "primitive_uvs", "primitive_normals"],
        }


class EmbreexEngine(Engine):
    name = "embreex"
    build_note = (
        "EmbreeScene() + TriangleMesh + first run of 1 ray (the commit is lazy); "
        "Embree's own thread count, embreex has no device config"
    )

    def __init__(self) -> None:
        from embreex import mesh_construction, rtcore_scene

        self._rtcore_scene = rtcore_scene
        self._mesh_construction = mesh_construction
        self._pool: ThreadPoolExecutor | None = None
        self._pool_threads = 0

    def build(self, vertices, faces, threads):
        scene = self._rtcore_scene.EmbreeScene()
        self._mesh_construction.TriangleMesh(
            scene,
            np.ascontiguousarray(vertices, dtype=np.float32),
            np.ascontiguousarray(faces, dtype=np.int32),
        )
        scene.run(*_PROBE_RAY, output=1)
        return scene

    def _executor(self, threads: int) -> ThreadPoolExecutor:
        if self._pool is None or self._pool_threads != threads:
            self.close()
            self._pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="embreex")
            self._pool_threads = threads
        return self._pool

    def cast(self, scene, origins, directions, threads, grid=None):
        n = origins.shape[0]
        if threads == 1 or n <= EMBREEX_CHUNK:
            parts = [scene.run(origins, directions, output=1)]
        else:
            # run() loops over its rays on one thread with the GIL released: N Python threads
            # pulling chunks give the N-thread figure.
            starts = range(0, n, EMBREEX_CHUNK)

            def one(start: int):
                stop = min(start + EMBREEX_CHUNK, n)
                return scene.run(origins[start:stop], directions[start:stop], output=1)

            parts = list(self._executor(threads).map(one, starts))
        t_hit = np.concatenate([p["tfar"] for p in parts]) if len(parts) > 1 else parts[0]["tfar"]
        primitive_ids = np.concatenate([p["primID"] for p in parts]) if len(parts) > 1 else parts[0]["primID"]
        t_hit = np.asarray(t_hit, dtype=np.float32)
        t_hit[primitive_ids < 0] = np.inf  # embreex leaves tfar at its 1e37 start value on a miss
        return t_hit, np.asarray(primitive_ids, dtype=np.int32)

    def describe(self):
        return {
            "versions": _versions("embreex"),
            "settings": f"EmbreeScene + TriangleMesh; run(O, D, output=1) (rtcIntersect1 per ray) on N Python "
            f"threads pulling chunks of {EMBREEX_CHUNK:,} rays (run releases the GIL)",
            "outputs": ["tfar", "primID", "geomID", "u", "v", "Ng"],
        }

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None


class MitsubaEngine(Engine):
    """Mitsuba 3's LLVM variant (Dr.Jit; Embree 3 inside): ``scene.ray_intersect_preliminary``.

    ``coherent=False`` is Mitsuba's default (Embree's one-ray path over Dr.Jit's wide lanes);
    ``coherent=True`` asks Embree for its packet traversal. Dr.Jit compiles the kernel on the
    first cast and caches it, so the best of repeated casts leaves the compilation out.
    """

    name = "mitsuba"
    build_note = "mi.Mesh + mi.load_dict + first cast of 1 ray, Dr.Jit's pool at N threads"
    coherent = False

    def __init__(self) -> None:
        import drjit
        import mitsuba

        mitsuba.set_variant("llvm_ad_rgb")  # raises when the LLVM backend is not usable here
        self._mi = mitsuba
        self._dr = drjit

    def _threads(self, threads: int) -> None:
        if self._dr.thread_count() != threads:
            self._dr.set_thread_count(threads)

    def build(self, vertices, faces, threads):
        mi = self._mi
        self._threads(threads)
        v = np.ascontiguousarray(vertices, dtype=np.float32)
        f = np.ascontiguousarray(faces, dtype=np.uint32)
        mesh = mi.Mesh("mesh", len(v), len(f), has_vertex_normals=False, has_vertex_texcoords=False)
        params = mi.traverse(mesh)
        params["vertex_positions"] = mi.Float(v.ravel())
        params["faces"] = mi.UInt32(f.ravel())
        params.update()
        scene = mi.load_dict({"type": "scene", "mesh": mesh})
        self.cast(scene, *_PROBE_RAY, threads)
        return scene

    def cast(self, scene, origins, directions, threads, grid=None):
        mi, dr = self._mi, self._dr
        self._threads(threads)
        # One contiguous transfer per array; unravel's gather fuses into the trace kernel.
        o = mi.Float(np.ascontiguousarray(origins, dtype=np.float32).reshape(-1))
        d = mi.Float(np.ascontiguousarray(directions, dtype=np.float32).reshape(-1))
        ray = mi.Ray3f(dr.unravel(mi.Point3f, o), dr.unravel(mi.Vector3f, d))
        hit = scene.ray_intersect_preliminary(ray, coherent=self.coherent)
        # Both outputs in one kernel: converting hit.t and then hit.prim_index one after the other
        # would make Dr.Jit evaluate each on its own, tracing every ray twice.
        dr.eval(hit.t, hit.prim_index)
        t_hit = np.array(hit.t.numpy(), dtype=np.float32)  # copies: Dr.Jit's buffers may be shared
        primitive_ids = np.array(hit.prim_index.numpy()).view(np.int32)
        missed = ~np.isfinite(t_hit)
        t_hit[missed] = np.inf
        primitive_ids[missed] = -1
        return t_hit, primitive_ids

    def describe(self):
        return {
            "versions": _versions("mitsuba", "drjit"),
            "settings": f"variant llvm_ad_rgb, dr.set_thread_count(N); scene.ray_intersect_preliminary(ray, "
            f"coherent={self.coherent}); dr.eval(t, prim_index) once, then .numpy()",
            "outputs": ["t", "prim_index", "shape", "instance", "prim_uv"],
        }


class MitsubaCoherentEngine(MitsubaEngine):
    name = "mitsuba-coherent"
    coherent = True


ENGINE_CLASSES = {
    "sensorsim": SensorsimEngine,
    "open3d": Open3DEngine,
    "embreex": EmbreexEngine,
    "mitsuba": MitsubaEngine,
    "mitsuba-coherent": MitsubaCoherentEngine,
}
ANCHORS = ("open3d", "embreex", "mitsuba", "mitsuba-coherent")
#: The module each anchor needs (its install hint names the extra that brings it).
ANCHOR_MODULES = {"open3d": "open3d", "embreex": "embreex", "mitsuba": "mitsuba", "mitsuba-coherent": "mitsuba"}


def load_engine(name: str) -> tuple[Engine | None, str]:
    """``(engine, "ok")`` or ``(None, why it is unavailable)``."""
    try:
        return ENGINE_CLASSES[name](), "ok"
    except ImportError as error:
        if name == "sensorsim":
            return None, f"not available ({error})"
        missing = (error.name or "").split(".")[0] if isinstance(error, ModuleNotFoundError) else ""
        if missing and missing in (ANCHOR_MODULES.get(name), "drjit"):
            return None, INSTALL_HINT
        first_line = str(error).splitlines()[0] if str(error) else type(error).__name__
        return None, f"not importable ({first_line})"
    except OSError as error:  # a shared library the anchor needs is missing
        return None, f"not importable ({error})"
    except Exception as error:  # e.g. Mitsuba without a usable LLVM backend
        first_line = str(error).splitlines()[0] if str(error) else type(error).__name__
        return None, f"not usable ({first_line})"


def _versions(*packages: str) -> dict[str, str]:
    """The installed version of each distribution that is installed."""
    found = {}
    for package in packages:
        try:
            found[package] = importlib.metadata.version(package)
        except importlib.metadata.PackageNotFoundError:
            continue
    return found


# --- memory: RSS growth around one build, measured in a fresh interpreter ------------------------


def resident_bytes() -> int | None:
    """This process's resident set size from /proc/self/statm, or None where there is none."""
    try:
        with open("/proc/self/statm") as statm:
            return int(statm.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError, AttributeError):
        return None


def _release_free_heap() -> None:
    """Hand memory that is free but still cached by glibc's malloc back to the system.

    Without it, the growth counts scratch a build freed but the allocator kept (per-thread arenas
    keep a lot), and a build that reuses heap freed before it is under-counted. Not glibc: no-op.
    """
    try:
        import ctypes

        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass


def measure_build_rss(engine: str, scene: str, triangles_target: int, seed: int, threads: int) -> dict:
    """Build ``scene`` with ``engine`` in a child interpreter; report its RSS growth.

    A child starts with a clean heap, so freed memory of earlier builds cannot hide this one's.
    Before measuring it imports the engine and builds a small warm-up scene, so code pages and
    thread stacks touched on first use are not counted, and both readings follow a
    ``malloc_trim``, so what is counted is what the scene holds.
    Returns ``{"rss_bytes", "rss_bytes_untrimmed", "triangles", "reported_bytes_per_triangle"}``
    or ``{"error": str}``; the untrimmed figure also counts build scratch the allocator kept, and
    the engine's own figure lets the caller check that the child ran the same build it did.
    """
    package_root = str(Path(__file__).resolve().parents[2])
    env = dict(os.environ)
    env["PYTHONPATH"] = package_root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    code = "import sys; from sensorsim.bench.engines import _rss_child; _rss_child(sys.argv[1:])"
    args = [engine, scene, str(triangles_target), str(seed), str(threads)]
    try:
        done = subprocess.run(
            [sys.executable, "-c", code, *args],
            env=env,
            capture_output=True,
            text=True,
            timeout=900,
            cwd=tempfile.gettempdir(),  # `-c` puts the working folder first on sys.path: not a checkout
        )
    except (OSError, subprocess.SubprocessError) as error:
        return {"error": str(error)}
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        tail = (done.stderr.strip().splitlines() or ["no output"])[-1]
        return {"error": f"exit {done.returncode}: {tail}"}
    return json.loads(lines[-1])


def _rss_child(argv: list[str]) -> None:
    from sensorsim.scenes import SCENES

    engine_name, scene_name, target, seed, threads = argv
    engine, status = load_engine(engine_name)
    if engine is None:
        print(json.dumps({"error": status}))
        return
    warm = SCENES["terrain"](2_000, 0)
    warm_scene = engine.build(warm.vertices, warm.faces, int(threads))
    engine.cast(warm_scene, *_PROBE_RAY, int(threads))
    del warm_scene, warm
    mesh = SCENES[scene_name](int(target), int(seed))
    gc.collect()
    _release_free_heap()
    before = resident_bytes()
    scene = engine.build(mesh.vertices, mesh.faces, int(threads))
    gc.collect()
    untrimmed = resident_bytes()
    _release_free_heap()
    after = resident_bytes()
    if before is None or after is None or untrimmed is None:
        print(json.dumps({"error": "no /proc/self/statm here"}))
        return
    print(
        json.dumps(
            {
                "rss_bytes": after - before,
                "rss_bytes_untrimmed": untrimmed - before,
                "triangles": int(mesh.faces.shape[0]),
                "reported_bytes_per_triangle": engine.reported_bytes_per_triangle(scene),
            }
        )
    )
    del scene
