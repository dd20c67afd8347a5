"""The trimesh-compatible ray engine, against trimesh's own r-tree engine.

One suite, parametrised over three engines:

- ``trimesh``: ``trimesh.ray.ray_triangle.RayMeshIntersector``, the reference behaviour (these
  tests passing for it is what makes them a statement about trimesh's interface);
- ``reference``: our RayMeshIntersector over the float64 NumPy ReferenceScene;
- ``native``: our RayMeshIntersector over the native sensorsim.Scene (built by default).

Expected hits come from trimesh's engine on the same mesh and rays; "inside" comes from the
generalised winding number, with points near the surface left out.
"""

from __future__ import annotations

import functools
import pickle
from pathlib import Path

import numpy as np
import pytest
import trimesh
from trimesh.ray.ray_triangle import RayMeshIntersector as TrimeshIntersector

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.trimesh_engine import RayMeshIntersector, attach

LOCATION_TOL = 1e-5
DATA = Path(__file__).resolve().parents[1] / "data"


# ------------------------------------------------------------------------------- meshes and rays


def _soup(seed: int = 11, count: int = 150) -> trimesh.Trimesh:
    """Random triangles in the unit cube: many hits per ray, at no particular order."""
    rng = np.random.default_rng(seed)
    centres = rng.random((count, 1, 3))
    triangles = centres + 0.25 * rng.normal(size=(count, 3, 3))
    return trimesh.Trimesh(triangles.reshape(-1, 3), np.arange(3 * count).reshape(-1, 3), process=False)


MESHES = {
    "icosphere": lambda: trimesh.creation.icosphere(subdivisions=2),
    "box": lambda: trimesh.creation.box(extents=(1.0, 2.0, 3.0)),
    "torus": lambda: trimesh.creation.torus(major_radius=1.0, minor_radius=0.3, major_sections=32, minor_sections=16),
    "soup": _soup,
    # far from the origin, where float32 world coordinates would be centimetres off
    "far_sphere": lambda: trimesh.creation.icosphere(subdivisions=2, radius=2.0).apply_translation(
        [412345.0, -5311234.0, 80.0]
    ),
}
CLOSED = ["icosphere", "box", "torus", "far_sphere"]


@functools.cache
def mesh_of(name: str) -> trimesh.Trimesh:
    mesh = MESHES[name]()
    if name in CLOSED:
        assert mesh.is_watertight
    return mesh


@functools.cache
def rays_of(name: str, count: int = 400, seed: int = 5) -> tuple[np.ndarray, np.ndarray]:
    return make_rays(mesh_of(name), count, seed)


def make_rays(mesh, count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Origins around the mesh; 3/4 aimed into its box (mostly hits), 1/4 anywhere (mostly
    misses); direction lengths from 0.01 to 100 (results must not depend on them)."""
    rng = np.random.default_rng(seed)
    lo, hi = mesh.bounds
    centre, size = (lo + hi) / 2, float(np.linalg.norm(hi - lo))
    around = rng.normal(size=(count, 3))
    origins = centre + 1.5 * size * around / np.linalg.norm(around, axis=1, keepdims=True)
    aimed = (3 * count) // 4
    targets = lo + (hi - lo) * rng.random((aimed, 3))
    directions = np.concatenate([targets - origins[:aimed], rng.normal(size=(count - aimed, 3))])
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    directions *= 10.0 ** rng.uniform(-2, 2, (count, 1))
    return origins, directions


@functools.cache
def expected_of(name: str):
    """trimesh's own answers on the mesh and rays."""
    mesh = mesh_of(name)
    origins, directions = rays_of(name)
    intersector = TrimeshIntersector(mesh)
    tri, ray, loc = intersector.intersects_id(origins, directions, multiple_hits=True, return_locations=True)
    return {
        "pairs": sorted(zip(ray.tolist(), tri.tolist())),
        "locations": {(r, t): p for r, t, p in zip(ray.tolist(), tri.tolist(), loc)},
        "first": intersector.intersects_first(origins, directions),
        "any": intersector.intersects_any(origins, directions),
    }


def winding_numbers(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Generalised winding number (1 inside a closed outward mesh, 0 outside): the sum of the
    triangles' signed solid angles (Van Oosterom and Strackee, 1983) over 4 pi."""
    out = np.empty(len(points))
    for start in range(0, len(points), 64):
        r = triangles[None, :, :, :] - points[start : start + 64, None, None, :]
        a, b, c = r[:, :, 0], r[:, :, 1], r[:, :, 2]
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        top = np.einsum("ijk,ijk->ij", a, np.cross(b, c))
        bottom = (
            la * lb * lc
            + np.einsum("ijk,ijk->ij", a, b) * lc
            + np.einsum("ijk,ijk->ij", b, c) * la
            + np.einsum("ijk,ijk->ij", c, a) * lb
        )
        out[start : start + 64] = 2.0 * np.arctan2(top, bottom).sum(axis=1) / (4.0 * np.pi)
    return out


# ------------------------------------------------------------------------------- engines


def _trimesh(mesh):
    return TrimeshIntersector(mesh)


def _reference(mesh):
    reference = pytest.importorskip("sensorsim.geometry.reference", reason="ReferenceScene not written yet")
    return RayMeshIntersector(mesh, engine=reference.ReferenceScene(mesh.vertices, mesh.faces))


def _native(mesh):
    pytest.importorskip("sensorsim._core", reason="the native core is not built")
    return RayMeshIntersector(mesh)  # builds sensorsim.Scene(mesh.vertices, mesh.faces)


ENGINES = {"trimesh": _trimesh, "reference": _reference, "native": _native}
OURS = ["reference", "native"]


@pytest.fixture(params=list(ENGINES))
def engine(request):
    """A factory: mesh -> intersector of the parametrised kind."""
    factory = ENGINES[request.param]
    factory.kind = request.param
    return factory


@pytest.fixture(params=OURS)
def ours(request):
    factory = ENGINES[request.param]
    factory.kind = request.param
    return factory


@pytest.fixture(params=list(MESHES))
def mesh_name(request):
    return request.param


def _check_id_types(index_tri, index_ray):
    assert index_tri.dtype == np.int64 and index_ray.dtype == np.int64
    assert index_tri.ndim == 1 and index_tri.shape == index_ray.shape


def _check_locations(locations, count, intersector=None):
    """(count, 3) float64, also when empty, as trimesh's embree engine; trimesh's r-tree engine
    returns (0,) when no triangle was near a ray and (0, 3) when some were but none was hit."""
    assert locations.dtype == np.float64
    if count == 0 and isinstance(intersector, TrimeshIntersector):
        assert locations.shape in ((0,), (0, 3))
    else:
        assert locations.shape == (count, 3)


# ------------------------------------------------------------------------------- hits


def test_intersects_id_all_hits(engine, mesh_name):
    mesh, (origins, directions) = mesh_of(mesh_name), rays_of(mesh_name)
    index_tri, index_ray = engine(mesh).intersects_id(origins, directions)
    _check_id_types(index_tri, index_ray)
    assert np.all(np.diff(index_ray) >= 0), "hits are ordered by ray"
    assert sorted(zip(index_ray.tolist(), index_tri.tolist())) == expected_of(mesh_name)["pairs"]


@pytest.mark.parametrize("method", ["intersects_id", "intersects_location"])
def test_hit_locations(engine, mesh_name, method):
    mesh, (origins, directions) = mesh_of(mesh_name), rays_of(mesh_name)
    intersector = engine(mesh)
    if method == "intersects_id":
        index_tri, index_ray, locations = intersector.intersects_id(
            origins, directions, multiple_hits=True, return_locations=True
        )
    else:
        locations, index_ray, index_tri = intersector.intersects_location(origins, directions)
    _check_id_types(index_tri, index_ray)
    _check_locations(locations, len(index_tri))
    expected = expected_of(mesh_name)
    assert sorted(zip(index_ray.tolist(), index_tri.tolist())) == expected["pairs"]
    want = np.array([expected["locations"][(r, t)] for r, t in zip(index_ray.tolist(), index_tri.tolist())])
    np.testing.assert_allclose(locations, want, rtol=0, atol=LOCATION_TOL)
    # and each location is on its ray
    unit = directions[index_ray] / np.linalg.norm(directions[index_ray], axis=1, keepdims=True)
    offset = locations - origins[index_ray]
    along = np.einsum("ij,ij->i", offset, unit)
    assert np.all(along > -1e-6 * np.linalg.norm(mesh.extents))
    np.testing.assert_allclose(offset - along[:, None] * unit, 0.0, atol=LOCATION_TOL)


def test_first_hits(engine, mesh_name):
    mesh, (origins, directions) = mesh_of(mesh_name), rays_of(mesh_name)
    intersector = engine(mesh)
    expected = expected_of(mesh_name)

    first = intersector.intersects_first(origins, directions)
    assert first.dtype == np.int64 and first.shape == (len(origins),)
    np.testing.assert_array_equal(first, expected["first"])

    hit_rays = np.flatnonzero(expected["first"] >= 0)
    index_tri, index_ray = intersector.intersects_id(origins, directions, multiple_hits=False)
    _check_id_types(index_tri, index_ray)
    np.testing.assert_array_equal(index_ray, hit_rays)  # one per ray that hits, by ray
    np.testing.assert_array_equal(index_tri, expected["first"][index_ray])

    # with locations, trimesh's own order is that of its location dedupe (a hash): compare by ray
    index_tri, index_ray, locations = intersector.intersects_id(
        origins, directions, multiple_hits=False, return_locations=True
    )
    _check_id_types(index_tri, index_ray)
    _check_locations(locations, len(index_tri))
    order = np.argsort(index_ray)
    index_tri, index_ray, locations = index_tri[order], index_ray[order], locations[order]
    np.testing.assert_array_equal(index_ray, hit_rays)
    np.testing.assert_array_equal(index_tri, expected["first"][index_ray])
    want = np.array([expected["locations"][(r, t)] for r, t in zip(index_ray.tolist(), index_tri.tolist())])
    np.testing.assert_allclose(locations, want, rtol=0, atol=LOCATION_TOL)

    single = intersector.intersects_location(origins, directions, multiple_hits=False)
    order = np.argsort(single[1])
    np.testing.assert_array_equal(single[1][order], index_ray)
    np.testing.assert_array_equal(single[2][order], index_tri)


def test_intersects_any(engine, mesh_name):
    mesh, (origins, directions) = mesh_of(mesh_name), rays_of(mesh_name)
    hit = engine(mesh).intersects_any(origins, directions)
    assert hit.dtype == np.bool_ and hit.shape == (len(origins),)
    np.testing.assert_array_equal(hit, expected_of(mesh_name)["any"])


def test_lists_and_float32_inputs(engine):
    mesh = mesh_of("soup")
    origins, directions = rays_of("soup", count=60, seed=9)
    origins, directions = (
        origins.astype(np.float32).astype(np.float64),
        directions.astype(np.float32).astype(np.float64),
    )
    intersector = engine(mesh)
    base = intersector.intersects_id(origins, directions)
    for other in (
        intersector.intersects_id(origins.tolist(), directions.tolist()),
        intersector.intersects_id(origins.astype(np.float32), directions.astype(np.float32)),
    ):
        np.testing.assert_array_equal(other[0], base[0])
        np.testing.assert_array_equal(other[1], base[1])


def test_direction_length_does_not_matter(ours):
    """trimesh's r-tree engine accepts hits up to 1e-6 / |d| behind the origin, so its answers
    change with |d| (this fails for it: two of these 60 rays then see a triangle behind them)."""
    mesh = mesh_of("soup")
    origins, directions = rays_of("soup", count=60, seed=9)
    intersector = ours(mesh)
    base = intersector.intersects_id(origins, directions, return_locations=True)
    for scale in (1e-3, 1e3):
        other = intersector.intersects_id(origins, directions * scale, return_locations=True)
        np.testing.assert_array_equal(other[0], base[0])
        np.testing.assert_array_equal(other[1], base[1])
        np.testing.assert_allclose(other[2], base[2], rtol=0, atol=LOCATION_TOL)
        np.testing.assert_array_equal(
            intersector.intersects_first(origins, directions * scale), intersector.intersects_first(origins, directions)
        )


# ------------------------------------------------------------------------------- empty results


def test_empty_input_shapes(engine):
    intersector = engine(mesh_of("icosphere"))
    none = np.zeros((0, 3))
    index_tri, index_ray = intersector.intersects_id(none, none)
    _check_id_types(index_tri, index_ray)
    assert index_tri.shape == (0,)
    index_tri, index_ray, locations = intersector.intersects_id(none, none, return_locations=True)
    _check_id_types(index_tri, index_ray)
    _check_locations(locations, 0, intersector)
    locations, index_ray, index_tri = intersector.intersects_location(none, none)
    _check_id_types(index_tri, index_ray)
    _check_locations(locations, 0, intersector)
    first = intersector.intersects_first(none, none)
    assert first.dtype == np.int64 and first.shape == (0,)
    hit = intersector.intersects_any(none, none)
    assert hit.dtype == np.bool_ and hit.shape == (0,)
    inside = intersector.contains_points(none)
    assert inside.dtype == np.bool_ and inside.shape == (0,)


@pytest.mark.parametrize("multiple_hits", [True, False])
def test_all_miss_shapes(engine, multiple_hits):
    intersector = engine(mesh_of("icosphere"))
    origins = np.array([[5.0, 5.0, 5.0], [0.0, 0.0, 3.0], [0.9, 0.9, 0.0]])
    directions = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.2, 0.1]])  # away, away, outward
    index_tri, index_ray = intersector.intersects_id(origins, directions, multiple_hits=multiple_hits)
    _check_id_types(index_tri, index_ray)
    assert index_tri.shape == (0,)
    index_tri, index_ray, locations = intersector.intersects_id(
        origins, directions, multiple_hits=multiple_hits, return_locations=True
    )
    _check_locations(locations, 0, intersector)
    locations, index_ray, index_tri = intersector.intersects_location(origins, directions, multiple_hits=multiple_hits)
    _check_id_types(index_tri, index_ray)
    _check_locations(locations, 0, intersector)
    np.testing.assert_array_equal(intersector.intersects_first(origins, directions), [-1, -1, -1])
    np.testing.assert_array_equal(intersector.intersects_any(origins, directions), [False, False, False])


# ------------------------------------------------------------------------------- closed meshes


@pytest.mark.parametrize("name", CLOSED)
def test_contains_points(engine, name):
    mesh = mesh_of(name)
    rng = np.random.default_rng(3)
    lo, hi = mesh.bounds
    points = lo - 0.2 * (hi - lo) + 1.4 * (hi - lo) * rng.random((300, 3))
    winding = winding_numbers(points - mesh.centroid, mesh.triangles - mesh.centroid)
    inside = np.abs(winding - 1.0) < 1e-6
    outside = np.abs(winding) < 1e-6
    _, distance, _ = trimesh.proximity.closest_point(mesh, points)
    clear = (inside | outside) & (distance > 1e-4 * np.linalg.norm(mesh.extents))
    assert clear.sum() > 250 and inside[clear].sum() > 30
    found = engine(mesh).contains_points(points[clear])
    assert found.dtype == np.bool_ and found.shape == (int(clear.sum()),)
    np.testing.assert_array_equal(found, inside[clear])


def _targets(mesh) -> np.ndarray:
    """Every vertex and every edge midpoint: the rays no watertight engine may let through."""
    return np.concatenate([mesh.vertices, mesh.vertices[mesh.edges_unique].mean(axis=1)])


@pytest.mark.parametrize("name", ["icosphere", "box", "far_sphere"])
def test_no_leaks_at_vertices_and_edges(engine, name, request):
    """From the centre of a closed convex mesh, a ray at a vertex or an edge must hit."""
    if engine.kind == "trimesh" and name == "far_sphere":
        request.applymarker(
            pytest.mark.xfail(strict=True, reason="trimesh's r-tree engine leaks at vertices 5e6 m from the origin")
        )
    mesh = mesh_of(name)
    targets = _targets(mesh)
    centre = np.repeat(mesh.bounds.mean(axis=0)[None], len(targets), axis=0)
    intersector = engine(mesh)
    assert intersector.intersects_any(centre, targets - centre).all()
    assert (intersector.intersects_first(centre, targets - centre) >= 0).all()
    _, index_ray, _ = intersector.intersects_location(centre, targets - centre)
    assert set(index_ray.tolist()) == set(range(len(targets)))


@pytest.mark.parametrize("name", ["icosphere", "box", "far_sphere"])
def test_through_vertices_and_edges_each_surface_counts_once(ours, name):
    """Entering at a vertex or an edge of a closed convex mesh and leaving on the other side:
    exactly two hit locations, one at the target (trimesh's own engine may report more, one
    per triangle around the point, and dedupes locations only to 8 digits)."""
    mesh = mesh_of(name)
    targets = _targets(mesh)
    centre = mesh.bounds.mean(axis=0)
    origins = centre + 3.0 * (targets - centre)
    directions = targets - origins
    locations, index_ray, _ = ours(mesh).intersects_location(origins, directions)
    np.testing.assert_array_equal(np.bincount(index_ray, minlength=len(targets)), 2)
    first = np.flatnonzero(np.diff(np.concatenate([[-1], index_ray])))  # first hit of each ray
    np.testing.assert_allclose(locations[first], targets, rtol=0, atol=LOCATION_TOL)


# ------------------------------------------------------------------------------- ours only


@pytest.mark.parametrize("method", ["intersects_id", "intersects_location"])
def test_hits_are_ordered_by_ray_then_distance(ours, method):
    """trimesh's r-tree engine orders a ray's hits by its r-tree and, with locations, all hits
    by a hash; ours are always by ray, then along the ray."""
    mesh, (origins, directions) = mesh_of("soup"), rays_of("soup")
    intersector = ours(mesh)
    if method == "intersects_id":
        index_tri, index_ray, locations = intersector.intersects_id(origins, directions, return_locations=True)
    else:
        locations, index_ray, index_tri = intersector.intersects_location(origins, directions)
    assert np.all(np.diff(index_ray) >= 0)
    _, first_ray, _ = intersector.intersects_id(origins, directions, multiple_hits=False, return_locations=True)
    assert np.all(np.diff(first_ray) > 0)
    distance = np.einsum("ij,ij->i", locations - origins[index_ray], directions[index_ray])
    distance /= np.linalg.norm(directions[index_ray], axis=1)
    same_ray = np.diff(index_ray) == 0
    assert same_ray.sum() > 200, "the soup should give many rays with several hits"
    assert np.all(np.diff(distance)[same_ray] > 0)


def test_max_hits(ours):
    mesh, (origins, directions) = mesh_of("soup"), rays_of("soup")
    intersector = ours(mesh)
    all_tri, all_ray = intersector.intersects_id(origins, directions, max_hits=None)
    assert np.bincount(all_ray).max() > 3
    for cap in (1, 2, 3):
        tri, ray = intersector.intersects_id(origins, directions, max_hits=cap)
        keep = np.concatenate([np.flatnonzero(all_ray == r)[:cap] for r in np.unique(all_ray)])
        np.testing.assert_array_equal(ray, all_ray[keep])
        np.testing.assert_array_equal(tri, all_tri[keep])
    # the default cap is 100, as trimesh's embree engine: a ray through 120 stacked triangles
    stack = np.array([[[0.0, 0.0, z], [1.0, 0.0, z], [0.0, 1.0, z]] for z in 0.01 * np.arange(120)])
    stack = trimesh.Trimesh(stack.reshape(-1, 3), np.arange(360).reshape(-1, 3), process=False)
    through = ([[0.2, 0.2, -1.0]], [[0.0, 0.0, 1.0]])
    assert len(ours(stack).intersects_id(*through)[0]) == 100
    np.testing.assert_array_equal(ours(stack).intersects_id(*through, max_hits=None)[0], np.arange(120))
    for bad in (0, -1, 2.5, True):
        with pytest.raises(InvalidInputError) as caught:
            intersector.intersects_id(origins, directions, max_hits=bad)
        assert caught.value.field == "max_hits"


def test_bad_rays(ours):
    intersector = ours(mesh_of("icosphere"))
    with pytest.raises(ValueError) as caught:
        intersector.intersects_id(np.zeros((2, 3)), np.ones((3, 3)))
    assert caught.value.field == "ray_directions"
    with pytest.raises(ValueError) as caught:
        intersector.intersects_first(np.zeros((2, 2)), np.ones((2, 2)))
    assert caught.value.field == "ray_origins"
    # zero-length and NaN rays are misses, not errors
    origins = np.array([[0.0, 0.0, -3.0], [np.nan, 0.0, -3.0], [0.1, 0.0, -3.0]])
    directions = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    np.testing.assert_array_equal(intersector.intersects_any(origins, directions), [False, False, True])
    assert (intersector.intersects_first(origins, directions) >= 0).tolist() == [False, False, True]
    _, index_ray = intersector.intersects_id(origins, directions)
    np.testing.assert_array_equal(index_ray, [2, 2])


def test_attach_plugs_into_trimesh(ours):
    mesh = mesh_of("torus").copy()
    plugged = attach(mesh, engine=ours(mesh).engine)
    assert mesh.ray is plugged and isinstance(mesh.ray, RayMeshIntersector)
    points = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, -1.0, 0.1], [0.0, 0.0, 2.0]])
    np.testing.assert_array_equal(mesh.contains(points), [True, False, True, False])
    locations, index_ray, _ = mesh.ray.intersects_location([[-3.0, 0.0, 0.0]], [[1.0, 0.0, 0.0]])
    np.testing.assert_allclose(np.sort(locations[:, 0]), [-1.3, -0.7, 0.7, 1.3], atol=0.02)


def test_engine_must_hold_one_geometry():
    pytest.importorskip("sensorsim._core", reason="the native core is not built")
    from sensorsim import Scene

    mesh = mesh_of("box")
    two = Scene.from_meshes([mesh, mesh])
    with pytest.raises(InvalidInputError) as caught:
        RayMeshIntersector(mesh, engine=two)
    assert caught.value.field == "engine"
    with pytest.raises(InvalidInputError):
        RayMeshIntersector(mesh, engine=object())


def test_default_engine_follows_the_mesh_and_pickles():
    pytest.importorskip("sensorsim._core", reason="the native core is not built")
    mesh = trimesh.creation.icosphere(subdivisions=1)
    intersector = attach(mesh)
    ray = ([[0.0, 0.0, -5.0]], [[0.0, 0.0, 1.0]])
    before = intersector.intersects_location(*ray)[0]
    np.testing.assert_allclose(before[:, 2], [-1.0, 1.0], atol=1e-9)
    mesh.apply_translation([0.0, 0.0, 0.5])  # changes trimesh's content hash: the Scene is rebuilt
    after = intersector.intersects_location(*ray)[0]
    np.testing.assert_allclose(after[:, 2], [-0.5, 1.5], atol=1e-9)
    copy = pickle.loads(pickle.dumps(intersector))
    np.testing.assert_allclose(copy.intersects_location(*ray)[0], after, atol=0)


@pytest.fixture(scope="module")
def city():
    """36,271 triangles of Delft at about (8.5e4, 4.5e5) m, as in the file (open shells, mixed
    winding, walls shared by neighbouring buildings), 150 rays, and trimesh's hits on them."""
    mesh = trimesh.load(DATA / "delft.obj", process=False)
    origins, directions = make_rays(mesh, 150, seed=21)
    with np.errstate(divide="ignore", invalid="ignore"):  # trimesh on the file's two zero-area faces
        expected_loc, expected_ray, _ = TrimeshIntersector(mesh).intersects_location(origins, directions)
    return mesh, origins, directions, expected_loc, expected_ray


def test_city_scene_far_from_origin_agrees_with_trimesh(ours, city):
    """Every surface along each ray, against trimesh's engine. Coplanar triangles (shared
    walls) are one surface for ours (the re-cast steps past both) and two hits for trimesh, so
    trimesh's hits closer together than our step are merged before comparing distances."""
    mesh, origins, directions, expected_loc, expected_ray = city
    locations, index_ray, index_tri = ours(mesh).intersects_location(origins, directions, max_hits=None)
    _check_id_types(index_tri, index_ray)
    _check_locations(locations, len(index_tri))
    step = 1e-6 * float(np.linalg.norm(mesh.extents))
    unit = directions / np.linalg.norm(directions, axis=1, keepdims=True)
    several = 0
    for ray in range(len(origins)):
        want = np.sort((expected_loc[expected_ray == ray] - origins[ray]) @ unit[ray])
        want = want[np.concatenate([[True], np.diff(want) > step])] if len(want) else want
        got = (locations[index_ray == ray] - origins[ray]) @ unit[ray]
        assert len(got) == len(want), f"ray {ray}: {got} != {want}"
        np.testing.assert_allclose(got, want, rtol=0, atol=LOCATION_TOL)
        several += len(got) > 2
    assert several >= 5 and len(index_ray) > 50, (several, len(index_ray))


# ------------------------------------------------------------------------------- as trimesh's embree engine


def test_a_lazily_built_primitive_is_read_on_first_query():
    """trimesh's primitives make their ray engine in their constructor, before they have
    vertices: the intersector must not read the mesh until it is asked something."""
    pytest.importorskip("sensorsim._core", reason="the native core is not built")
    box = trimesh.primitives.Box(extents=(2.0, 2.0, 2.0))
    intersector = RayMeshIntersector(box)  # reads nothing yet
    locations, index_ray, _ = intersector.intersects_location([[0.0, 0.0, -5.0]], [[0.0, 0.0, 1.0]])
    np.testing.assert_allclose(locations[:, 2], [-1.0, 1.0], atol=1e-9)
    np.testing.assert_array_equal(index_ray, [0, 0])


def test_embree_constructor_arguments():
    mesh = mesh_of("box")
    for intersector in (
        RayMeshIntersector(mesh, scale_to_box=False),
        RayMeshIntersector(geometry=mesh, scale_to_box=np.bool_(True)),
        RayMeshIntersector(mesh, True),
    ):
        assert intersector.mesh is mesh
    assert RayMeshIntersector(mesh, scale_to_box=False).scale_to_box is False
    for bad in ("yes", 1, None):
        with pytest.raises(InvalidInputError) as caught:
            RayMeshIntersector(mesh, scale_to_box=bad)
        assert caught.value.field == "scale_to_box" and repr(bad) in str(caught.value)
    with pytest.raises(InvalidInputError) as caught:
        RayMeshIntersector(mesh, geometry=mesh)
    assert caught.value.field == "geometry"
    for bad in (None, object(), np.zeros((3, 3))):
        with pytest.raises(InvalidInputError) as caught:
            RayMeshIntersector(bad)
        assert caught.value.field == "mesh" and type(bad).__name__ in str(caught.value)


def test_a_malformed_mesh_is_refused_on_first_query():
    from types import SimpleNamespace

    intersector = RayMeshIntersector(SimpleNamespace(vertices=np.zeros((4, 2)), faces=[[0, 1, 2]]))
    with pytest.raises(InvalidInputError) as caught:
        intersector.intersects_any([[0.0, 0.0, 0.0]], [[0.0, 0.0, 1.0]])
    assert caught.value.field == "mesh.vertices" and "(4, 2)" in str(caught.value)
    intersector = RayMeshIntersector(SimpleNamespace(vertices=np.zeros((3, 3)), faces=[[0, 1, 3]]))
    with pytest.raises(InvalidInputError) as caught:
        intersector.intersects_first([[0.0, 0.0, 0.0]], [[0.0, 0.0, 1.0]])
    assert caught.value.field == "mesh.faces"


def test_install_makes_it_trimeshs_embree_engine():
    import sys

    import trimesh.ray

    from sensorsim.geometry import trimesh_engine

    before = (
        trimesh.ray.has_embree,
        trimesh.ray.__dict__.get("ray_pyembree"),
        sys.modules.get("trimesh.ray.ray_pyembree"),
    )
    trimesh_engine.install()
    try:
        trimesh_engine.install()  # twice is once
        assert trimesh.ray.has_embree
        from trimesh.ray.ray_pyembree import RayMeshIntersector as Installed

        assert Installed is RayMeshIntersector
        assert isinstance(trimesh.creation.icosphere().ray, RayMeshIntersector)
        assert isinstance(trimesh.primitives.Box().ray, RayMeshIntersector)
        assert isinstance(trimesh.creation.icosphere(use_embree=False).ray, TrimeshIntersector)
    finally:
        trimesh_engine.uninstall()
    after = (
        trimesh.ray.has_embree,
        trimesh.ray.__dict__.get("ray_pyembree"),
        sys.modules.get("trimesh.ray.ray_pyembree"),
    )
    assert after[0] == before[0] and after[1] is before[1] and after[2] is before[2]
    assert not isinstance(trimesh.creation.icosphere().ray, RayMeshIntersector)


@pytest.mark.parametrize("scale", [1e-4, 0.1, 0.3, 1.0, 7.7, 123.4, 1e4, 1e8])
def test_a_ray_starting_on_the_surface_hits_it(ours, scale):
    """trimesh's test_embree_duplicate_hits (it runs only where embreex is installed): from a
    vertex on the top of a box, straight down, exactly two hits. Without the back-off, the Scene's
    float32 rounding put the top face behind the origin at scales 0.1, 0.3 and 123.4."""
    mesh = trimesh.creation.box().subdivide().subdivide()
    mesh.apply_scale(scale)
    intersector = ours(mesh)
    origin, down = [[0.0, 0.0, scale / 2.0]], [[0.0, 0.0, -1.0]]
    index_tri, _, locations = intersector.intersects_id(origin, down, return_locations=True)
    assert len(index_tri) == 2, (scale, index_tri)
    np.testing.assert_allclose(locations[:, 2], [scale / 2.0, -scale / 2.0], rtol=1e-12, atol=0)
    assert intersector.intersects_first(origin, down)[0] == index_tri[0]
    assert intersector.intersects_any(origin, down)[0]
    # and a ray nudged off the surface by 1e-6 of the box's size, pointing away, misses
    assert not intersector.intersects_any([[0.0, 0.0, scale / 2.0 * (1 + 2e-6)]], [[0.0, 0.0, 1.0]])[0]
