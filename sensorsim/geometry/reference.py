"""A brute-force float64 ray caster in pure NumPy: the oracle the native Scene is tested against.

:class:`ReferenceScene` has the interface of :class:`sensorsim.geometry.scene.Scene` and the same
contract (inclusive ``t_min <= t <= t_max`` in units of |direction|, NaN / infinite / zero-length
rays miss, triangles with a non-finite vertex or an exactly zero cross product are left out,
equal-distance ties go to the lower global primitive id, the same miss values). It is meant to
be right, not fast: every candidate ray/triangle pair runs the watertight test of

    S. Woop, C. Benthin, I. Wald, "Watertight Ray/Triangle Intersection",
    Journal of Computer Graphics Techniques 2(1), 2013,

evaluated in float64. Per ray: the dominant direction axis kz, kx = (kz+1) mod 3, ky = (kx+1)
mod 3, swapped when d_kz < 0, and the shear (d_kx/d_kz, d_ky/d_kz, 1/d_kz). Per pair: the three
vertices are translated by -origin and sheared, and the 2-D edge functions U, V, W (the weights
of A, B, C) are evaluated. A triangle is hit when all three are >= 0 or all are <= 0 and their
sum det is not 0, so a ray through a shared edge or vertex hits at least one of the triangles
around it: the edge function of a shared edge is computed from the same two sheared vertices by
both neighbours and comes out bit-for-bit negated. Then t = (U Az + V Bz + W Cz) / det,
u = V / det, v = W / det.

To keep the oracle usable on scenes of tens of thousands of triangles, candidate pairs are
found with a two-level hierarchy of bounding spheres (groups of leaves of a median-split tree
over the triangles). The sphere test is padded by a relative 1e-9 of the magnitudes involved,
about six orders of magnitude more than the rounding error of either test, so it never drops a
pair the watertight test would accept: results are the same as testing every pair
(``cull=False`` does exactly that, and the tests compare the two).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry import validation
from sensorsim.geometry.hits import OUTPUTS, RayHits

#: Largest number of ray/triangle (or ray/sphere) pairs evaluated in one vectorised step. The
#: watertight test holds about 30 temporaries of this length: 5e5 pairs is about 120 MB.
_PAIRS_PER_STEP = 500_000

#: Triangles per leaf and leaves per group of the culling hierarchy.
_LEAF_SIZE = 32
_GROUP_SIZE = 16

#: Relative padding of the bounding-sphere test (see the module docstring).
_SPHERE_PAD = 1e-9


def _check_threads(threads: Any) -> None:
    """Same rule as the native Scene (the reference itself always runs on one thread)."""
    if threads is None:
        return
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise InvalidInputError("threads", f"must be a positive integer, got {threads!r}")


def _mesh_pair(index: int, mesh: Any) -> tuple[Any, Any]:
    if hasattr(mesh, "vertices") and hasattr(mesh, "faces"):
        return mesh.vertices, mesh.faces
    try:
        pair = tuple(mesh)
    except TypeError:
        pair = ()
    if len(pair) != 2:
        raise InvalidInputError(f"meshes[{index}]", "must be a (vertices, faces) pair or a mesh")
    return pair


def _expand_ranges(owner: np.ndarray, start: np.ndarray, count: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For every i, the pairs (owner[i], start[i] + j) for j in [0, count[i]), in order."""
    total = int(count.sum())
    if total == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    first = np.cumsum(count) - count
    step = np.arange(total, dtype=np.int64) - np.repeat(first, count)
    return np.repeat(owner, count), np.repeat(start, count) + step


class _Rays:
    """Rays of one shear class (same kz and sign), in float64, with their per-ray constants."""

    def __init__(self, origins: np.ndarray, directions: np.ndarray, axes: tuple[int, int, int]):
        kx, ky, kz = axes
        self.o = origins
        # For the sphere test only: the direction scaled so its largest component is 1 (no
        # overflow or underflow in its square), and that scale, to convert t.
        self.scale = np.abs(directions).max(axis=1)
        self.s = directions / self.scale[:, None]
        self.ss = np.einsum("ij,ij->i", self.s, self.s)
        self.o_perm = origins[:, [kx, ky, kz]]
        self.shear = np.stack(
            [directions[:, kx] / directions[:, kz], directions[:, ky] / directions[:, kz], 1.0 / directions[:, kz]],
            axis=1,
        )


class ReferenceScene:
    """Triangle meshes cast against by brute force in float64 (the test oracle).

    ``ReferenceScene(vertices, faces)`` builds one geometry (id 0): vertices (N, 3) real, faces
    (M, 3) integer indices into them, validated exactly as :class:`Scene` validates them.
    threads : accepted and checked like :class:`Scene`'s; the reference always uses one thread.
    cull : use the bounding-sphere hierarchy (default) or test every ray against every triangle.
    """

    def __init__(self, vertices: Any, faces: Any, *, threads: int | None = None, cull: bool = True):
        arrays = [validation.mesh_arrays(vertices, faces)]
        _check_threads(threads)
        self._build(arrays, cull)

    @classmethod
    def from_meshes(cls, meshes: Iterable[Any], *, threads: int | None = None, cull: bool = True) -> ReferenceScene:
        """One geometry per mesh, ids in the order given; primitive ids are local to each mesh.

        meshes : iterable of ``(vertices, faces)`` pairs or objects with ``vertices`` and ``faces``.
        """
        arrays = []
        for index, mesh in enumerate(meshes):
            pair = _mesh_pair(index, mesh)
            try:
                arrays.append(validation.mesh_arrays(*pair))
            except InvalidInputError as error:
                raise InvalidInputError(f"meshes[{index}].{error.field}", error.message) from None
        _check_threads(threads)
        scene = cls.__new__(cls)
        scene._build(arrays, cull)
        return scene

    # ------------------------------------------------------------------ build

    def _build(self, arrays: Sequence[tuple[np.ndarray, np.ndarray]], cull: bool) -> None:
        self._cull = bool(cull)
        corners = [np.zeros((0, 3), np.float64) for _ in range(3)]
        geometry_of_face = []
        local_of_face = []
        if arrays:
            corners = [np.concatenate([v[f[:, k]] for v, f in arrays]) for k in range(3)]
            geometry_of_face = [np.full(f.shape[0], g, np.int32) for g, (_, f) in enumerate(arrays)]
            local_of_face = [np.arange(f.shape[0], dtype=np.int32) for _, f in arrays]
        a, b, c = corners
        finite = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1) & np.isfinite(c).all(axis=1)
        with np.errstate(invalid="ignore", over="ignore"):
            cross = np.cross(b - a, c - a)
        zero_area = finite & np.all(cross == 0.0, axis=1)
        keep = finite & ~zero_area
        self.geometry_count = len(arrays)
        self._stats = {
            "triangles_in": int(a.shape[0]),
            "triangles_kept": int(keep.sum()),
            "left_out_nonfinite": int((~finite).sum()),
            "left_out_zero_area": int(zero_area.sum()),
            "geometries": len(arrays),
        }
        # Kept triangles, indexed 0..K-1 in ascending global id: comparing these indices is
        # comparing global primitive ids, which is how ties are broken.
        kept = np.flatnonzero(keep)
        self._geometry_ids = (np.concatenate(geometry_of_face) if arrays else np.zeros(0, np.int32))[kept]
        self._primitive_ids = (np.concatenate(local_of_face) if arrays else np.zeros(0, np.int32))[kept]
        n = cross[kept]
        with np.errstate(invalid="ignore", divide="ignore"):
            self._normals = n / np.linalg.norm(n, axis=1, keepdims=True)
        a, b, c = a[kept], b[kept], c[kept]
        # Triangles are stored in the leaf order of the culling tree; _order maps back.
        order = self._tree(a, b, c) if self._cull else np.arange(kept.size, dtype=np.int64)
        self._order = order
        self._a, self._b, self._c = a[order], b[order], c[order]
        if self._cull:
            self._spheres()

    def _tree(self, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Median split on the widest centroid axis down to leaves of at most _LEAF_SIZE."""
        centroid = (a + b + c) / 3.0
        order = np.arange(a.shape[0], dtype=np.int64)
        leaves = []
        stack = [(0, a.shape[0])]
        while stack:
            start, end = stack.pop()
            if end - start <= _LEAF_SIZE:
                if end > start:
                    leaves.append(start)
                continue
            part = centroid[order[start:end]]
            axis = int(np.argmax(part.max(axis=0) - part.min(axis=0)))
            half = (end - start) // 2
            order[start:end] = order[start:end][np.argpartition(part[:, axis], half)]
            stack.append((start + half, end))  # pushed first, so the left half is taken first
            stack.append((start, start + half))
        self._leaf_start = np.array(leaves, dtype=np.int64)
        self._leaf_count: np.ndarray = np.diff(np.append(self._leaf_start, a.shape[0]))
        return order

    def _spheres(self) -> None:
        a, b, c = self._a, self._b, self._c
        lo = np.minimum(np.minimum(a, b), c)
        hi = np.maximum(np.maximum(a, b), c)
        leaves = self._leaf_start.size
        if leaves == 0:
            self._leaf_center = np.zeros((0, 3))
            self._leaf_radius = np.zeros(0)
            self._group_leaf_start = np.zeros(0, np.int64)
            self._group_leaf_count = np.zeros(0, np.int64)
            self._group_center = np.zeros((0, 3))
            self._group_radius = np.zeros(0)
            return
        leaf_lo = np.minimum.reduceat(lo, self._leaf_start, axis=0)
        leaf_hi = np.maximum.reduceat(hi, self._leaf_start, axis=0)
        center = 0.5 * (leaf_lo + leaf_hi)
        per_triangle = np.repeat(center, self._leaf_count, axis=0)
        reach = np.maximum(
            np.maximum(np.linalg.norm(a - per_triangle, axis=1), np.linalg.norm(b - per_triangle, axis=1)),
            np.linalg.norm(c - per_triangle, axis=1),
        )
        self._leaf_center = center
        self._leaf_radius = np.maximum.reduceat(reach, self._leaf_start)
        group_start = np.arange(0, leaves, _GROUP_SIZE, dtype=np.int64)
        self._group_leaf_start = group_start
        self._group_leaf_count = np.diff(np.append(group_start, leaves))
        group_lo = np.minimum.reduceat(leaf_lo, group_start, axis=0)
        group_hi = np.maximum.reduceat(leaf_hi, group_start, axis=0)
        group_center = 0.5 * (group_lo + group_hi)
        # A sphere around the group's leaf spheres contains every triangle of the group.
        offset = np.linalg.norm(center - np.repeat(group_center, self._group_leaf_count, axis=0), axis=1)
        self._group_center = group_center
        self._group_radius = np.maximum.reduceat(offset + self._leaf_radius, group_start)

    @property
    def stats(self) -> dict:
        """Triangles in, kept, and left out (non-finite vertex, zero area); geometries."""
        return dict(self._stats)

    # ------------------------------------------------------------------ queries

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
        """Closest hit of every ray (see :meth:`Scene.cast_rays`); t_hit, uvs, normals are float64."""
        o, d, shape = validation.ray_arrays(origins, directions)
        low, high = validation.ray_interval(t_min, t_max)
        wanted = validation.outputs(outputs, OUTPUTS)
        _check_threads(threads)
        t, kept, uv = self._closest(o.astype(np.float64), d.astype(np.float64), low, high)
        hit = kept >= 0
        winner = kept[hit]

        def filled(values: np.ndarray, miss: Any, dtype: Any) -> np.ndarray:
            out = np.full((t.shape[0],) + values.shape[1:], miss, dtype=dtype)
            out[hit] = values
            return out.reshape(shape + values.shape[1:])

        prim = geom = uvs = normals = None
        if "primitive_ids" in wanted:
            prim = filled(self._primitive_ids[winner], -1, np.int32)
        if "geometry_ids" in wanted:
            geom = filled(self._geometry_ids[winner], -1, np.int32)
        if "primitive_uvs" in wanted:
            uvs = filled(uv[hit], 0.0, np.float64)
        if "primitive_normals" in wanted:
            normals = filled(self._normals[winner], 0.0, np.float64)
        return RayHits(t.reshape(shape), prim, geom, uvs, normals)

    def test_occlusions(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        threads: int | None = None,
    ) -> np.ndarray:
        """S bool: True where the ray hits anything with ``t_min <= t <= t_max``."""
        return self.cast_rays(origins, directions, t_min, t_max, outputs=["t_hit"], threads=threads).hit

    # ------------------------------------------------------------------ kernel

    def _closest(
        self, o: np.ndarray, d: np.ndarray, low: float, high: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Closest hit per ray: t (inf on a miss), kept-triangle index (-1), (u, v) (0)."""
        with np.errstate(all="ignore"):  # NaN and infinite rays are data here, not errors
            return self._closest_all(o, d, low, high)

    def _closest_all(
        self, o: np.ndarray, d: np.ndarray, low: float, high: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        n = o.shape[0]
        best_t = np.full(n, np.inf)
        best_kept = np.full(n, -1, dtype=np.int64)
        best_uv = np.zeros((n, 2))
        if n == 0 or self._a.shape[0] == 0:
            return best_t, best_kept, best_uv
        valid = np.isfinite(o).all(axis=1) & np.isfinite(d).all(axis=1) & (d != 0.0).any(axis=1)
        kz = np.argmax(np.abs(d), axis=1)
        negative = d[np.arange(n), kz] < 0.0
        for axis in range(3):
            for flip in (False, True):
                members = np.flatnonzero(valid & (kz == axis) & (negative == flip))
                if members.size == 0:
                    continue
                kx, ky = (axis + 1) % 3, (axis + 2) % 3
                if flip:  # keeps the winding's sign (Woop et al.); either sign is accepted anyway
                    kx, ky = ky, kx
                axes = (kx, ky, axis)
                verts = (self._a[:, axes], self._b[:, axes], self._c[:, axes])
                rays = _Rays(o[members], d[members], axes)
                t, kept, uv = self._closest_in_class(rays, verts, low, high)
                best_t[members], best_kept[members], best_uv[members] = t, kept, uv
        return best_t, best_kept, best_uv

    def _closest_in_class(
        self, rays: _Rays, verts: tuple[np.ndarray, ...], low: float, high: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        n = rays.o.shape[0]
        best = (np.full(n, np.inf), np.full(n, -1, np.int64), np.zeros((n, 2)))
        triangles = self._a.shape[0]
        if not self._cull:
            per_step = max(1, _PAIRS_PER_STEP // triangles)
            for start in range(0, n, per_step):
                ray = np.arange(start, min(n, start + per_step), dtype=np.int64)
                ray_of_pair = np.repeat(ray, triangles)
                tri_of_pair = np.tile(np.arange(triangles, dtype=np.int64), ray.size)
                self._test_pairs(rays, verts, ray_of_pair, tri_of_pair, low, high, best)
            return best
        groups = self._group_center.shape[0]
        per_step = max(1, _PAIRS_PER_STEP // groups)
        for start in range(0, n, per_step):
            ray = np.arange(start, min(n, start + per_step), dtype=np.int64)
            ray_of_pair = np.repeat(ray, groups)
            group_of_pair = np.tile(np.arange(groups, dtype=np.int64), ray.size)
            inside = self._near_sphere(
                rays, ray_of_pair, self._group_center[group_of_pair], self._group_radius[group_of_pair], low, high
            )
            self._descend_groups(rays, verts, ray_of_pair[inside], group_of_pair[inside], low, high, best)
        return best

    def _descend_groups(self, rays, verts, ray_of_pair, group_of_pair, low, high, best) -> None:
        for part in self._steps(self._group_leaf_count[group_of_pair]):
            ray, leaf = _expand_ranges(
                ray_of_pair[part],
                self._group_leaf_start[group_of_pair[part]],
                self._group_leaf_count[group_of_pair[part]],
            )
            inside = self._near_sphere(rays, ray, self._leaf_center[leaf], self._leaf_radius[leaf], low, high)
            ray, leaf = ray[inside], leaf[inside]
            for sub in self._steps(self._leaf_count[leaf]):
                pair_ray, tri = _expand_ranges(ray[sub], self._leaf_start[leaf[sub]], self._leaf_count[leaf[sub]])
                self._test_pairs(rays, verts, pair_ray, tri, low, high, best)

    @staticmethod
    def _steps(counts: np.ndarray) -> list[slice]:
        """Split items into consecutive slices whose expanded counts stay under _PAIRS_PER_STEP."""
        if counts.size == 0:
            return []
        total = np.cumsum(counts)
        cuts = [0]
        while cuts[-1] < counts.size:
            base = total[cuts[-1] - 1] if cuts[-1] else 0
            end = int(np.searchsorted(total, base + _PAIRS_PER_STEP, side="right"))
            cuts.append(max(end, cuts[-1] + 1))
        return [slice(s, e) for s, e in zip(cuts[:-1], cuts[1:])]

    @staticmethod
    def _near_sphere(rays: _Rays, ray: np.ndarray, center: np.ndarray, radius: np.ndarray, low, high) -> np.ndarray:
        """Pairs whose ray segment [low, high] may come within the (padded) sphere."""
        o, s, scale = rays.o[ray], rays.s[ray], rays.scale[ray]
        w = center - o
        # The closest point of the segment to the centre, in units of s (t = along / scale).
        along = np.clip(np.einsum("ij,ij->i", w, s) / rays.ss[ray], low * scale, high * scale)
        gap = w - along[:, None] * s
        reach = np.linalg.norm(w, axis=1) + np.abs(along) * np.sqrt(rays.ss[ray]) + radius
        limit = radius + _SPHERE_PAD * reach
        return np.einsum("ij,ij->i", gap, gap) <= limit * limit

    def _test_pairs(self, rays: _Rays, verts, ray: np.ndarray, tri: np.ndarray, low, high, best) -> None:
        """The watertight test on pairs (ray[i], tri[i]); merges accepted hits into ``best``."""
        if ray.size == 0:
            return
        origin = rays.o_perm[ray]
        shear = rays.shear[ray]
        sx, sy, sz = shear[:, 0], shear[:, 1], shear[:, 2]
        a = verts[0][tri] - origin
        b = verts[1][tri] - origin
        c = verts[2][tri] - origin
        ax, ay = a[:, 0] - sx * a[:, 2], a[:, 1] - sy * a[:, 2]
        bx, by = b[:, 0] - sx * b[:, 2], b[:, 1] - sy * b[:, 2]
        cx, cy = c[:, 0] - sx * c[:, 2], c[:, 1] - sy * c[:, 2]
        u_edge = cx * by - cy * bx
        v_edge = ax * cy - ay * cx
        w_edge = bx * ay - by * ax
        accept = ((u_edge >= 0) & (v_edge >= 0) & (w_edge >= 0)) | ((u_edge <= 0) & (v_edge <= 0) & (w_edge <= 0))
        det = u_edge + v_edge + w_edge
        accept &= det != 0.0
        if not accept.any():
            return
        index = np.flatnonzero(accept)
        det = det[index]
        t_scaled = (
            u_edge[index] * (sz[index] * a[index, 2])
            + v_edge[index] * (sz[index] * b[index, 2])
            + w_edge[index] * (sz[index] * c[index, 2])
        )
        t = t_scaled / det
        inside = (t >= low) & (t <= high)
        index, t, det = index[inside], t[inside], det[inside]
        if index.size == 0:
            return
        uv = np.stack([v_edge[index] / det, w_edge[index] / det], axis=1)
        self._merge(ray[index], t, self._order[tri[index]], uv, best)

    @staticmethod
    def _merge(ray: np.ndarray, t: np.ndarray, kept: np.ndarray, uv: np.ndarray, best) -> None:
        """Keep, per ray, the hit with the smallest (t, kept index) among ``best`` and these."""
        order = np.lexsort((kept, t, ray))
        ray, t, kept, uv = ray[order], t[order], kept[order], uv[order]
        first = np.ones(ray.size, dtype=bool)
        first[1:] = ray[1:] != ray[:-1]
        ray, t, kept, uv = ray[first], t[first], kept[first], uv[first]
        best_t, best_kept, best_uv = best
        old_t, old_kept = best_t[ray], best_kept[ray]
        better = (t < old_t) | ((t == old_t) & ((old_kept < 0) | (kept < old_kept)))
        ray = ray[better]
        best_t[ray], best_kept[ray], best_uv[ray] = t[better], kept[better], uv[better]

    def __repr__(self) -> str:
        s = self._stats
        return f"ReferenceScene(triangles={s['triangles_kept']}, geometries={s['geometries']})"
