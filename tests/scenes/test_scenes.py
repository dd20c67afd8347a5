"""Properties of the procedural scenes: deterministic, on budget, no zero-area triangles, closed solids."""

from __future__ import annotations

import numpy as np
import pytest

from sensorsim.scenes import ProceduralMesh, street, terrain

# Small enough to keep the suite quick; the benchmark sizes are checked once each below.
CASES = [
    (street, 20_000),
    (street, 300_000),
    (terrain, 50_000),
    (terrain, 2_000_000),
]


def _areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    a, b, c = (vertices[faces[:, k]] for k in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def _edge_uses(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(uses per undirected edge, uses per directed edge)."""
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]).astype(np.int64)
    _, undirected_uses = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    _, directed_uses = np.unique(directed, axis=0, return_counts=True)
    return undirected_uses, directed_uses


@pytest.fixture(scope="module", params=CASES, ids=lambda case: f"{case[0].__name__}-{case[1]}")
def generated(request):
    generator, target = request.param
    return generator, target, generator(target, seed=0)


def test_arrays_have_the_documented_types(generated):
    _, _, mesh = generated
    assert isinstance(mesh, ProceduralMesh)
    vertices, faces = mesh  # unpacks as a pair
    assert vertices.dtype == np.float64 and vertices.ndim == 2 and vertices.shape[1] == 3
    assert faces.dtype == np.int32 and faces.ndim == 2 and faces.shape[1] == 3
    assert vertices.flags.c_contiguous and faces.flags.c_contiguous
    assert faces.min() >= 0 and faces.max() < vertices.shape[0]
    assert np.all(np.isfinite(vertices))
    assert sum(mesh.parts.values()) == faces.shape[0]
    assert mesh.sensor_origin.shape == (3,) and mesh.look_at.shape == (3,)


def test_triangle_count_is_within_15_percent_of_the_target(generated):
    _, target, mesh = generated
    assert abs(mesh.faces.shape[0] - target) <= 0.15 * target


def test_no_triangle_has_zero_area_or_repeats_a_vertex(generated):
    _, _, mesh = generated
    faces = mesh.faces
    for a, b in ((0, 1), (1, 2), (2, 0)):
        assert np.all(faces[:, a] != faces[:, b])
    areas = _areas(mesh.vertices, faces)
    assert areas.min() > 1e-6  # m^2; the smallest by design is about 5e-4 (a lamp pole's cap)


def test_the_same_seed_gives_the_same_scene_and_another_seed_does_not():
    for generator, target in ((street, 20_000), (terrain, 20_000)):
        first, again, other = generator(target, seed=3), generator(target, seed=3), generator(target, seed=4)
        assert np.array_equal(first.vertices, again.vertices)
        assert np.array_equal(first.faces, again.faces)
        assert np.array_equal(first.sensor_origin, again.sensor_origin)
        assert not (first.vertices.shape == other.vertices.shape and np.array_equal(first.vertices, other.vertices))


def test_street_solids_are_closed_and_the_ground_is_one_clean_sheet():
    mesh = street(20_000, seed=0)
    ground = mesh.parts["ground"]  # the ground comes first in face order
    solids = mesh.faces[ground:]
    undirected, directed = _edge_uses(solids)
    assert np.all(undirected == 2), "every edge of a solid is shared by exactly two of its triangles"
    assert np.all(directed == 1), "and walked in opposite directions by them (consistent winding)"
    undirected, directed = _edge_uses(mesh.faces[:ground])
    assert set(np.unique(undirected)) <= {1, 2} and np.all(directed == 1)
    # Outward winding: the divergence theorem gives the solids a positive volume.
    v = mesh.vertices
    volume = np.einsum("ij,ij->i", v[solids[:, 0]], np.cross(v[solids[:, 1]], v[solids[:, 2]])).sum() / 6.0
    assert volume > 0


def test_street_ground_faces_up_and_spans_the_street():
    mesh = street(20_000, seed=0)
    ground = mesh.faces[: mesh.parts["ground"]]
    v = mesh.vertices
    normals = np.cross(v[ground[:, 1]] - v[ground[:, 0]], v[ground[:, 2]] - v[ground[:, 0]])
    assert np.all(normals[:, 2] >= 0)  # up, or horizontal on the curbs
    curbs = normals[:, 2] == 0
    assert curbs.any() and np.all(np.abs(v[ground[curbs]][..., 1]) == 6.0)
    low, high = mesh.bounds
    assert high[0] - low[0] == pytest.approx(200.0)


@pytest.mark.parametrize("closed", [True, False])
def test_terrain_is_watertight_when_closed(closed):
    mesh = terrain(20_000, seed=1, size_m=300.0, closed=closed)
    undirected, directed = _edge_uses(mesh.faces)
    assert np.all(directed == 1)
    if closed:
        assert np.all(undirected == 2)
        v, f = mesh.vertices, mesh.faces
        volume = np.einsum("ij,ij->i", v[f[:, 0]], np.cross(v[f[:, 1]], v[f[:, 2]])).sum() / 6.0
        assert volume > 0
    else:
        assert 1 in set(np.unique(undirected))
    low, high = mesh.bounds
    assert np.allclose([low[0], low[1], high[0], high[1]], [-150.0, -150.0, 150.0, 150.0])


def test_terrain_sensor_origin_is_about_two_metres_above_the_ground():
    mesh = terrain(200_000, seed=0)  # cells of about 3 m
    v = mesh.vertices
    near = np.linalg.norm(v[:, :2] - mesh.sensor_origin[:2], axis=1) < 5.0
    assert near.sum() >= 3
    assert 0.5 < mesh.sensor_origin[2] - v[near, 2].mean() < 4.0


def test_bad_arguments_are_rejected():
    with pytest.raises(ValueError, match="triangles_target"):
        street(0)
    with pytest.raises(ValueError, match="size_m"):
        terrain(1_000, size_m=-1.0)
