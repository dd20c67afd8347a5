"""The core's answers on a few hand-made rays, written down as literal floats (the pbrt habit).

Each expected value is worked out by hand in the comment beside it, and is stored to the bit: a
change of the triangle test, the ray setup or the traversal that moves any of them by one ulp
fails here, in every instruction-set variant the machine has. Where the exact answer is not a
float32, the literal is its correctly rounded float32 (written in hex).
"""

from __future__ import annotations

import numpy as np
import pytest

from sensorsim import Scene
from sensorsim.errors import InvalidInputError

# Three triangles: two halves of the unit square in z = 0 sharing the diagonal x + y = 1, and
# one in the plane x + y + z = 3 (normal (1, 1, 1) / sqrt 3).
VERTICES = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 2], [0, 1, 2], [0, 0, 3]], dtype=np.float64)
FACES = np.array([[0, 1, 2], [1, 3, 2], [4, 5, 6]])

# (origin, direction, t_hit, primitive, (u, v), normal); u, v: P = A + u (B - A) + v (C - A).
CASES = [
    # straight down onto the first half at (0.25, 0.25): one unit away
    ((0.25, 0.25, 1), (0, 0, -1), 1.0, 0, (0.25, 0.25), (0, 0, 1)),
    # |direction| = sqrt 21, and t counts in units of it: z = 1 - 4 t = 0 at t = 1/4, at (0.25, 0.5)
    ((0, 0, 1), (1, 2, -4), 0.25, 0, (0.25, 0.5), (0, 0, 1)),
    # outside the square: a miss (t = inf, primitive -1, u, v and normal zero)
    ((2, 2, 1), (0, 0, -1), np.inf, -1, (0, 0), (0, 0, 0)),
    # through the shared diagonal: both halves at t = 1; the tie goes to the lower id
    ((0.5, 0.5, 1), (0, 0, -1), 1.0, 0, (0.5, 0.5), (0, 0, 1)),
    # grazing: in the plane of both halves, never a hit
    ((-1, 0.5, 0), (1, 0, 0), np.inf, -1, (0, 0), (0, 0, 0)),
    # up onto the tilted triangle: x + y + z = 3 at z = 2.6, t = 2.1 -> float32 0x1.0ccccc p+1;
    # P = (1 - u - v, u, 2 + v): u = 0.2, v = 0.6, one and two floats below (the record's float terms)
    (
        (0.2, 0.2, 0.5),
        (0, 0, 1),
        float.fromhex("0x1.0ccccc0p+1"),
        2,
        (float.fromhex("0x1.9999980p-3"), float.fromhex("0x1.3333300p-1")),
        (float.fromhex("0x1.279a740p-1"),) * 3,
    ),
    # up onto the second half from below at (0.75, 0.75): A = (1, 0), B = (1, 1), C = (0, 1)
    # give u = 0.5, v = 0.25; the normal follows the winding, (0, 0, 1)
    ((0.75, 0.75, -1), (0, 0, 1), 1.0, 1, (0.5, 0.25), (0, 0, 1)),
]


@pytest.fixture(scope="module", params=["auto", "sse2", "avx2", "avx512"])
def scene(request):
    try:
        return Scene(VERTICES, FACES, simd=request.param)
    except InvalidInputError as error:  # an instruction set this CPU lacks
        pytest.skip(str(error))


def test_literal_answers(scene):
    origins = np.array([c[0] for c in CASES], dtype=np.float64)
    directions = np.array([c[1] for c in CASES], dtype=np.float64)
    hits = scene.cast_rays(origins, directions)
    for i, (_, _, t, prim, uv, normal) in enumerate(CASES):
        assert hits.t_hit[i] == np.float32(t), f"case {i}: t {float(hits.t_hit[i]).hex()} != {float(t).hex()}"
        assert hits.primitive_ids[i] == prim, f"case {i}: primitive {hits.primitive_ids[i]} != {prim}"
        assert np.array_equal(hits.primitive_uvs[i], np.float32(uv)), f"case {i}: uv {hits.primitive_uvs[i]} != {uv}"
        assert np.array_equal(hits.primitive_normals[i], np.float32(normal)), f"case {i}: normal"


def test_interval_is_inclusive_to_the_bit(scene):
    # the first case hits at exactly t = 1: t_max = 1 keeps it, one float below loses it
    origin, direction = np.array([CASES[0][0]], float), np.array([CASES[0][1]], float)
    assert scene.cast_rays(origin, direction, t_max=1.0).t_hit[0] == 1.0
    below = float(np.nextafter(np.float32(1.0), np.float32(0.0)))
    assert scene.cast_rays(origin, direction, t_max=below).t_hit[0] == np.inf
    assert scene.cast_rays(origin, direction, t_min=1.0).t_hit[0] == 1.0
    above = float(np.nextafter(np.float32(1.0), np.float32(2.0)))
    assert scene.cast_rays(origin, direction, t_min=above).t_hit[0] == np.inf


def test_far_from_the_origin_to_the_bit():
    # the first half of the square moved to national-grid-like coordinates: every coordinate
    # here is exact in double, the ray starts 5 above the plane z = 12
    offset = np.array([123456.25, 456789.5, 12.0])
    scene = Scene(VERTICES[:3] + offset, FACES[:1])
    hits = scene.cast_rays(np.array([offset + [0.25, 0.25, 5.0]]), np.array([[0.0, 0.0, -1.0]]))
    assert hits.t_hit[0] == 5.0
    assert np.array_equal(hits.primitive_uvs[0], np.float32([0.25, 0.25]))
    assert np.array_equal(hits.primitive_normals[0], np.float32([0, 0, 1]))
