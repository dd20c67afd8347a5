"""Exact ray/triangle decisions: the arbiter of the numerics report where float64 cannot decide.

The float64 reference engine (:class:`sensorsim.geometry.reference.ReferenceScene`) is right for
every ray that passes more than a few float64 ulps from the edges of the triangles it meets. A
ray aimed exactly at a shared vertex or edge, or one that grazes an edge, is not: there the
report decides with exact rational arithmetic on the double inputs. Three pieces:

- :func:`exact_pairs` — the exact test of (ray, triangle) pairs. Every double is a dyadic
  rational m 2^e, so positions and directions are scaled to Python integers (one power of two
  per pair for the four points, one for the direction) and the Moller-Trumbore system

      T = o - A, E1 = B - A, E2 = C - A, P = d x E2, Q = T x E1, det = E1 . P,
      u = T . P / det, v = d . Q / det, t = E2 . Q / det

  (Cramer's rule for o + t d = A + u E1 + v E2; T. Moller, B. Trumbore, "Fast, Minimum Storage
  Ray/Triangle Intersection", JGT 2(1), 1997) is evaluated with no rounding at all. The hit
  distance comes back as a :class:`fractions.Fraction`. The triangle is closed (edges and
  vertices belong to it); det = 0 (a ray parallel to the plane or lying in it, or a zero-area
  triangle) is a miss, which is the engines' contract.
- :func:`filtered_pairs` — the same system in float64 with a forward error bound per quantity:
  a pair is a certain hit or a certain miss when every test clears its bound, and uncertain
  otherwise. Only uncertain pairs need :func:`exact_pairs`.
- :func:`decide` — the truth for a batch of rays: the reference's answer where it is certain and
  every engine under test agrees with it, and otherwise the exact closest hit among the
  candidates (the reference's triangle, every engine's triangle and the triangles sharing a
  vertex position with any of them). Exact ties (a ray through a shared edge or vertex, where
  several triangles are hit at the same exact distance) are recorded, so that a report can tell
  a wrong primitive from an equally right one.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

# The error bound of filtered_pairs: every quantity is a sum of at most three products of
# differences of doubles, so each carries at most ten roundings of relative size 2^-53 (gamma_10
# in Higham's notation, "Accuracy and Stability of Numerical Algorithms", 3.1), bounded by its
# magnitude (the same expression with every term replaced by its absolute value). The factor 2
# covers the second-order terms and the rounding of the bound's own evaluation.
_U64 = 2.0**-53
_GAMMA = 2.0 * (10 * _U64) / (1.0 - 10 * _U64)


# --------------------------------------------------------------------------- exact test


def _as_integers(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows of doubles as Python integers on one power of two per row: values = ints * 2**exp."""
    mantissa, exponent = np.frexp(values)  # values = mantissa 2^exponent, 0.5 <= |mantissa| < 1
    ints = (mantissa * 2.0**53).astype(np.int64)  # exact: a mantissa has 53 significant bits
    lowest = exponent.astype(np.int64) - 53  # the weight of the integer's last bit
    nonzero = values != 0.0
    big = np.iinfo(np.int64).max
    row_exp = np.where(nonzero, lowest, big).min(axis=1)
    row_exp = np.where(row_exp == big, 0, row_exp)
    shift = np.where(nonzero, lowest - row_exp[:, None], 0)
    return ints.astype(object) << shift.astype(object), row_exp


def _cross(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.stack(
        [
            x[:, 1] * y[:, 2] - x[:, 2] * y[:, 1],
            x[:, 2] * y[:, 0] - x[:, 0] * y[:, 2],
            x[:, 0] * y[:, 1] - x[:, 1] * y[:, 0],
        ],
        axis=1,
    )


def _dot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return x[:, 0] * y[:, 0] + x[:, 1] * y[:, 1] + x[:, 2] * y[:, 2]


def exact_pairs(
    origins: np.ndarray,
    directions: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    c: np.ndarray,
    t_min: float = 0.0,
    t_max: float = np.inf,
) -> tuple[np.ndarray, list]:
    """Exact test of n (ray, triangle) pairs, all arrays (n, 3) finite float64.

    Returns ``(hit (n,) bool, t)`` where ``t[i]`` is the exact hit distance (a Fraction, in
    units of |d|) when ``hit[i]`` and None otherwise. Hit: det != 0, u >= 0, v >= 0, u + v <= 1
    and t_min <= t <= t_max, all decided exactly.
    """
    n = origins.shape[0]
    if n == 0:
        return np.zeros(0, dtype=bool), []
    arrays = [np.asarray(x, dtype=np.float64) for x in (origins, directions, a, b, c)]
    if not all(np.isfinite(x).all() for x in arrays):
        raise ValueError("exact_pairs: inputs must be finite")
    points, point_exp = _as_integers(np.concatenate([arrays[0], arrays[2], arrays[3], arrays[4]], axis=1))
    d, dir_exp = _as_integers(arrays[1])
    o, pa, pb, pc = points[:, 0:3], points[:, 3:6], points[:, 6:9], points[:, 9:12]
    tt, e1, e2 = o - pa, pb - pa, pc - pa
    p = _cross(d, e2)
    det = _dot(e1, p)
    u_num = _dot(tt, p)
    q = _cross(tt, e1)
    v_num = _dot(d, q)
    t_num = _dot(e2, q)
    sign = np.sign(det).astype(np.int64).astype(object)
    abs_det = det * sign
    su, sv = u_num * sign, v_num * sign
    inside = (sign != 0) & (su >= 0) & (sv >= 0) & (su + sv <= abs_det)
    inside = inside.astype(bool)
    hit = np.zeros(n, dtype=bool)
    t_out: list = [None] * n
    low, high = Fraction(t_min), (None if np.isinf(t_max) else Fraction(t_max))
    for i in np.flatnonzero(inside):
        # t = t_num / det in units of 2^(point_exp - dir_exp): positions carry 2^point_exp three
        # times in t_num, the direction once and positions twice in det.
        t = Fraction(int(t_num[i]), int(det[i]))
        k = int(point_exp[i]) - int(dir_exp[i])
        t = t * (Fraction(2) ** k)
        if t >= low and (high is None or t <= high):
            hit[i] = True
            t_out[i] = t
    return hit, t_out


# --------------------------------------------------------------------------- float64 filter


def _abs_cross(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return np.stack(
        [
            x[:, 1] * y[:, 2] + x[:, 2] * y[:, 1],
            x[:, 2] * y[:, 0] + x[:, 0] * y[:, 2],
            x[:, 0] * y[:, 1] + x[:, 1] * y[:, 0],
        ],
        axis=1,
    )


def filtered_pairs(
    origins: np.ndarray,
    directions: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    c: np.ndarray,
    t_min: float = 0.0,
    t_max: float = np.inf,
) -> np.ndarray:
    """(n,) int8: +1 a certain hit, -1 a certain miss, 0 uncertain (only exact_pairs can tell).

    The same system as :func:`exact_pairs` in float64; each of det, u det, v det, (1 - u - v)
    det and t is compared with zero (or the interval's ends) only where it clears its error
    bound. A non-finite value anywhere makes the pair uncertain.
    """
    with np.errstate(all="ignore"):
        tt, e1, e2 = origins - a, b - a, c - a
        p = np.cross(directions, e2)
        q = np.cross(tt, e1)
        det = np.einsum("ij,ij->i", e1, p)
        u_num = np.einsum("ij,ij->i", tt, p)
        v_num = np.einsum("ij,ij->i", directions, q)
        t_num = np.einsum("ij,ij->i", e2, q)
        p_abs = _abs_cross(np.abs(directions), np.abs(e2))
        q_abs = _abs_cross(np.abs(tt), np.abs(e1))
        err_det = _GAMMA * np.einsum("ij,ij->i", np.abs(e1), p_abs)
        err_u = _GAMMA * np.einsum("ij,ij->i", np.abs(tt), p_abs)
        err_v = _GAMMA * np.einsum("ij,ij->i", np.abs(directions), q_abs)
        err_t_num = _GAMMA * np.einsum("ij,ij->i", np.abs(e2), q_abs)
        sign = np.sign(det)
        w_num = det - u_num - v_num  # (1 - u - v) det
        err_w = err_det + err_u + err_v + _GAMMA * (np.abs(det) + np.abs(u_num) + np.abs(v_num))
        det_known = np.abs(det) > err_det
        tests = [(u_num * sign, err_u), (v_num * sign, err_v), (w_num * sign, err_w)]
        fails = np.zeros(det.shape, dtype=bool)
        passes = det_known.copy()
        for value, err in tests:
            fails |= det_known & (value < -err)
            passes &= value > err
        fails |= np.abs(det) + err_det == 0.0  # every term exactly zero: det is exactly 0
        # t = t_num / det, with the errors of both carried to first order.
        t = t_num / det
        err_t = (err_t_num + np.abs(t) * err_det) / (np.abs(det) - err_det) + 4 * _U64 * np.abs(t)
        in_range = (t - err_t >= t_min) & (t + err_t <= t_max)
        out_range = (t + err_t < t_min) | (t - err_t > t_max)
        fails |= det_known & out_range
        passes &= in_range
    status = np.zeros(det.shape, dtype=np.int8)
    status[passes & ~fails] = 1
    status[fails] = -1
    return status


# --------------------------------------------------------------------------- truth for a batch


class Fans:
    """The triangles sharing a vertex position with a given triangle (itself included).

    Positions, not indices: meshes such as Delft repeat a vertex under several indices.
    """

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        _, position = np.unique(np.asarray(vertices, dtype=np.float64), axis=0, return_inverse=True)
        corner_position = position.reshape(-1)[np.asarray(faces, dtype=np.int64)]  # (m, 3)
        face_of_corner = np.repeat(np.arange(faces.shape[0]), 3)
        order = np.argsort(corner_position.ravel(), kind="stable")
        self._faces_by_position = face_of_corner[order]
        counts = np.bincount(corner_position.ravel(), minlength=int(position.max()) + 1 if position.size else 0)
        self._start = np.concatenate([[0], np.cumsum(counts)])
        self._corner_position = corner_position

    def around(self, triangles: np.ndarray, owners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pairs (owner, triangle) for every triangle of every fan of ``triangles`` (not unique)."""
        positions = self._corner_position[triangles].ravel()
        owner = np.repeat(owners, 3)
        start, stop = self._start[positions], self._start[positions + 1]
        count = stop - start
        total = int(count.sum())
        if total == 0:
            return np.zeros(0, np.int64), np.zeros(0, np.int64)
        first = np.cumsum(count) - count
        step = np.arange(total) - np.repeat(first, count)
        return np.repeat(owner, count), self._faces_by_position[np.repeat(start, count) + step]


@dataclass
class Truth:
    """The answer for every ray, decided exactly where float64 could not.

    t : (R,) float64, the closest hit distance in units of |d| (inf on a miss);
    primitive_ids : (R,) int64, the lowest id among the triangles hit at that distance (-1);
    ties : ray -> every triangle hit at exactly that distance, for the rays where that is more
    than one; arbitrated / exact_pairs : how many rays and pairs the exact test decided;
    reference_corrected : rays on which the float64 reference's answer was not among the exact
    closest; undecided : rays kept at the reference's answer because no candidate settled them.
    """

    t: np.ndarray
    primitive_ids: np.ndarray
    ties: dict = field(default_factory=dict)
    arbitrated: int = 0
    exact_pairs: int = 0
    reference_corrected: int = 0
    undecided: int = 0

    def accepts(self, ray_ids: np.ndarray, primitive_ids: np.ndarray) -> np.ndarray:
        """Whether each given primitive is one of the closest (tied) triangles of its ray."""
        ok = primitive_ids == self.primitive_ids[ray_ids]
        for k in np.flatnonzero(~ok):
            tied = self.ties.get(int(ray_ids[k]))
            if tied is not None and int(primitive_ids[k]) in tied:
                ok[k] = True
        return ok


def decide(
    vertices: np.ndarray,
    faces: np.ndarray,
    origins: np.ndarray,
    directions: np.ndarray,
    reference,
    engine_primitive_ids: list,
    *,
    fans: Fans | None = None,
) -> Truth:
    """The truth for rays (origins, directions) (R, 3) float64 on the mesh (vertices, faces).

    reference : a ReferenceScene of the same mesh; engine_primitive_ids : the (R,) primitive ids
    (-1 on a miss) that each engine under test reported. A ray is decided by the reference
    alone when the reference's triangle is a certain hit under :func:`filtered_pairs` and every
    engine reported that triangle. Every other ray is decided exactly over its candidates; if
    none of them is hit, the reference is asked again from just beyond the distance it gave
    (the ray may have slipped past an edge there and hit something farther), up to three times.
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    fans = fans if fans is not None else Fans(vertices, faces)
    hits = reference.cast_rays(origins, directions, outputs=["primitive_ids"])
    reference_t = np.asarray(hits.t_hit, dtype=np.float64)
    reference_prim = np.asarray(hits.primitive_ids, dtype=np.int64)
    n = reference_t.shape[0]
    hit = reference_prim >= 0
    certain = np.zeros(n, dtype=bool)
    if hit.any():
        k = np.flatnonzero(hit)
        tri = faces[reference_prim[k]]
        corners = [vertices[tri[:, j]] for j in range(3)]
        status = filtered_pairs(origins[k], directions[k], *corners)
        certain[k] = status == 1
    agree = np.ones(n, dtype=bool)
    for other in engine_primitive_ids:
        agree &= np.asarray(other, dtype=np.int64) == reference_prim
    todo = np.flatnonzero(~(certain & agree))
    truth = Truth(t=reference_t.copy(), primitive_ids=reference_prim.copy())
    if todo.size == 0:
        return truth
    # Candidates: the reference's and every engine's triangle, and their fans.
    owners, triangles = [], []
    for ids in [reference_prim] + [np.asarray(x, dtype=np.int64) for x in engine_primitive_ids]:
        chosen = ids[todo]
        keep = chosen >= 0
        owners.append(todo[keep])
        triangles.append(chosen[keep])
    fan_owner, fan_triangle = fans.around(np.concatenate(triangles), np.concatenate(owners))
    best_t, best_set, counted = _closest_exact(vertices, faces, origins, directions, fan_owner, fan_triangle)
    # Rays the reference hit but whose candidates are all missed: the ray slipped past an edge
    # there. Ask the reference again from just beyond that distance.
    asked_t = reference_t.copy()
    for _ in range(3):
        lost = np.array([r for r in todo.tolist() if r not in best_t and np.isfinite(asked_t[r])], dtype=np.int64)
        if lost.size == 0:
            break
        again_prim = np.full(lost.size, -1, dtype=np.int64)
        for j, r in enumerate(lost.tolist()):
            low = asked_t[r] * (1.0 + 1e-12) + 1e-12
            again = reference.cast_rays(origins[r : r + 1], directions[r : r + 1], t_min=low, outputs=["primitive_ids"])
            asked_t[r] = float(again.t_hit[0])
            again_prim[j] = int(again.primitive_ids[0])
        found = again_prim >= 0
        if found.any():
            o2, t2 = fans.around(again_prim[found], lost[found])
            more_t, more_set, more = _closest_exact(vertices, faces, origins, directions, o2, t2)
            best_t.update(more_t)
            best_set.update(more_set)
            counted += more
    for r in todo.tolist():
        if r in best_t:
            tied = best_set[r]
            truth.t[r] = float(best_t[r])
            truth.primitive_ids[r] = min(tied)
            if len(tied) > 1:
                truth.ties[r] = frozenset(tied)
            truth.reference_corrected += int(int(reference_prim[r]) not in tied)
        elif np.isfinite(asked_t[r]):
            truth.undecided += 1  # still hit by the reference after three retries: keep its answer
        else:
            truth.reference_corrected += int(reference_prim[r] >= 0)
            truth.t[r] = np.inf
            truth.primitive_ids[r] = -1
    truth.arbitrated = int(todo.size)
    truth.exact_pairs = counted
    return truth


def _closest_exact(vertices, faces, origins, directions, owner, triangle):
    """Per ray, the exact closest distance among its candidate triangles and who attains it."""
    key = np.unique(owner.astype(np.int64) * faces.shape[0] + triangle)  # one pair per (ray, triangle)
    ray, tri = key // faces.shape[0], key % faces.shape[0]
    corners = faces[tri]
    a, b, c = vertices[corners[:, 0]], vertices[corners[:, 1]], vertices[corners[:, 2]]
    status = filtered_pairs(origins[ray], directions[ray], a, b, c)
    open_pairs = np.flatnonzero(status >= 0)
    chosen = ray[open_pairs]
    ok, exact_t = exact_pairs(origins[chosen], directions[chosen], a[open_pairs], b[open_pairs], c[open_pairs])
    best_t: dict = {}
    best_set: dict = {}
    for k, is_hit, value in zip(open_pairs, ok, exact_t):
        if not is_hit:
            continue
        r, p = int(ray[k]), int(tri[k])
        if r not in best_t or value < best_t[r]:
            best_t[r] = value
            best_set[r] = {p}
        elif value == best_t[r]:
            best_set[r].add(p)
    return best_t, best_set, int(open_pairs.size)
