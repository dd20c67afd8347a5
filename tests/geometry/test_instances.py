"""Instancing in the native core (src/core/instances.h) through ActorScene: the numerics cases of
the static suite run on instanced copies (closed meshes from inside, far from the origin, turned),
degenerate input, many instances of one mesh, time interpolation, and the static path untouched."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from sensorsim import Scene
from sensorsim.bench import numerics_cases as cases
from sensorsim.errors import InvalidInputError
from sensorsim.geometry.actors import Actor, ActorScene
from sensorsim.geometry.reference import ReferenceScene
from sensorsim.sensors.pose import Trajectory, rotate

FIELDS = ("t_hit", "primitive_ids", "geometry_ids", "primitive_uvs", "primitive_normals")
#: a turn about a skew axis (about 1.2 rad): nothing axis-aligned survives it
TURN = np.array([0.3, -0.5, 0.4, 0.7]) / np.linalg.norm([0.3, -0.5, 0.4, 0.7])


def still_trajectory(position, orientation=(0.0, 0.0, 0.0, 1.0), times=(0.0, 1.0)):
    """A trajectory that stands still: moving in the core's sense (an instance), at one pose."""
    return Trajectory.from_arrays(list(times), [position] * len(times), [orientation] * len(times))


def instanced(vertices, faces, position, orientation=(0.0, 0.0, 0.0, 1.0), static=()):
    return ActorScene(list(static), [(vertices, faces)], [Actor(0, still_trajectory(position, orientation))])


def world_rays(origins, directions, position, orientation):
    """Local rays posed in the world (double): o -> R o + p, d -> R d."""
    q = np.asarray(orientation, dtype=np.float64)
    return rotate(q, origins) + np.asarray(position, dtype=np.float64), rotate(q, directions)


CLOSED = {
    "sphere": lambda: cases.sphere_case(2, 128),
    "block": lambda: cases.block_case(600, 128),
    "slivers": lambda: cases.slivers_case(1, 128),
}


@pytest.fixture(scope="module")
def closed_cases():
    return {name: build() for name, build in CLOSED.items()}


@pytest.mark.parametrize("name", list(CLOSED))
@pytest.mark.parametrize("offset", [0.0, 1e3, 1e6, 1e7], ids=["0", "1e3", "1e6", "1e7"])
def test_an_instance_at_a_whole_metre_offset_traces_bit_identically_to_its_mesh_alone(closed_cases, name, offset):
    # The closed case's mesh as an instance at a whole-metre offset without a turn, its rays moved
    # with it (exact in float64). Expected: bit-identical results to the mesh cast alone: the ray
    # is mapped back into the mesh's frame in double, exactly, then into the mesh's anchored frame
    # as a static scene's ray is, so the instance traces the very float rays of the mesh alone.
    case = closed_cases[name]
    shift = cases.shift_for(offset)
    alone = Scene(case.vertices, case.faces).cast_rays(case.origins, case.directions)
    scene = instanced(case.vertices, case.faces, shift)
    hits = scene.cast_rays(case.origins + shift, case.directions)
    for field in FIELDS:
        a, b = getattr(hits, field), getattr(alone, field)
        if field == "geometry_ids":
            b = np.where(b >= 0, 0, -1).astype(np.int32)  # the one actor is geometry 0 of a scene without static meshes
        assert np.array_equal(np.asarray(a).view(np.uint8), np.asarray(b).view(np.uint8)), f"{name}: {field}"
    assert np.all(hits.actor_ids == np.where(alone.t_hit < np.inf, 0, -1))


@pytest.mark.parametrize("name", list(CLOSED))
@pytest.mark.parametrize("offset", [0.0, 1e6, 5e6], ids=["0", "1e6", "5e6"])
def test_rays_from_inside_a_turned_instance_never_leak(closed_cases, name, offset):
    # The closed case's rays from inside (aimed at every vertex and edge midpoint, and random),
    # posed in the world by a skew turn and a translation far from the origin. Mapping them back
    # rounds, so they pass within rounding of the vertices and edges: exactly where a test that
    # is not watertight leaks. Expected: every ray hits (the mesh's own record test, bounds and
    # watertight fallback see one consistent ray in its frame), and no ray reports a hit farther
    # than the mesh's extent.
    case = closed_cases[name]
    position = cases.shift_for(offset) + np.array([0.25, -0.5, 0.125])
    origins, directions = world_rays(case.origins, case.directions, position, TURN)
    hits = instanced(case.vertices, case.faces, position, TURN).cast_rays(origins, directions)
    leaked = np.flatnonzero(hits.t_hit == np.inf)
    assert leaked.size == 0, f"{name} at {offset:g} m: {leaked.size} of {hits.t_hit.size} rays leaked"
    extent = np.linalg.norm(case.vertices.max(0) - case.vertices.min(0))
    assert np.all(hits.t_hit * np.linalg.norm(directions, axis=1) <= extent * 1.0001)


def test_the_same_rays_leak_through_a_mesh_without_the_guard_so_the_leak_test_can_fail(closed_cases):
    # The leak test above is only worth something if such rays do find the gaps of a test that
    # is not watertight: the unguarded record kernel, instanced and turned the same way.
    case = closed_cases["block"]
    position = np.array([0.25, -0.5, 0.125])
    origins, directions = world_rays(case.origins, case.directions, position, TURN)
    scene = ActorScene(
        [], [(case.vertices, case.faces)], [Actor(0, still_trajectory(position, TURN))], kernel="record-unguarded"
    )
    assert np.count_nonzero(scene.cast_rays(origins, directions).t_hit == np.inf) > 0


@pytest.mark.parametrize("offset", [0.0, 1e6, 5e6], ids=["0", "1e6", "5e6"])
def test_range_error_of_a_far_turned_instance_matches_the_float64_reference(offset):
    # A jittered height field (the road case) as an instance, turned and placed `offset` m from
    # the origin, cast from above; truth: the float64 reference engine on the world-posed mesh.
    # Expected: hits agree with the reference but for rays within float resolution of an edge,
    # and the p99 range error is within the record kernel's promise (0.1 mm within 1 km of the
    # anchor, at any offset): the instance's ray is put into the mesh's anchored frame in double.
    case = cases.road_case(24, 90)
    position = cases.shift_for(offset) + np.array([3.0, 1.0, 2.0])
    origins, directions = world_rays(case.origins, case.directions, position, TURN)
    hits = instanced(case.vertices, case.faces, position, TURN).cast_rays(origins, directions)
    world = rotate(TURN, case.vertices) + position
    truth = ReferenceScene(world, case.faces).cast_rays(origins, directions)
    both = np.isfinite(hits.t_hit) & np.isfinite(truth.t_hit)
    agree = np.isfinite(hits.t_hit) == np.isfinite(truth.t_hit)
    assert both.sum() > 0.5 * hits.t_hit.size
    assert agree.mean() > 0.999
    error = np.abs(hits.t_hit[both].astype(np.float64) - truth.t_hit[both]) * np.linalg.norm(directions[both], axis=1)
    assert np.percentile(error, 99) <= 1e-4, f"p99 range error {np.percentile(error, 99):.3g} m at {offset:g} m"


def test_hundred_instances_store_one_mesh_and_find_what_a_scene_of_copies_finds():
    # 100 actors of one car-sized mesh on a grid, each turned its own way. Expected: one
    # bottom-level mesh, its bytes those of the mesh built alone (the instances add only their
    # poses); and the closest hits equal those of one static scene holding the 100 copies
    # (same hit or miss but for rays within rounding of an edge, the same distance to 1e-5).
    mesh = trimesh.creation.capsule(height=2.5, radius=0.9, count=[10, 10])
    rng = np.random.default_rng(5)
    yaw = rng.uniform(0, 2 * np.pi, 100)
    orientations = np.column_stack([np.zeros(100), np.zeros(100), np.sin(yaw / 2), np.cos(yaw / 2)])
    positions = np.column_stack([np.repeat(np.arange(10), 10) * 6.0, np.tile(np.arange(10), 10) * 4.0, np.ones(100)])
    actors = [Actor(0, still_trajectory(positions[i], orientations[i])) for i in range(100)]
    scene = ActorScene([], [(mesh.vertices, mesh.faces)], actors)
    alone = Scene(mesh.vertices, mesh.faces)
    assert scene.stats["meshes"] == 1 and scene.stats["moving_actors"] == 100
    assert scene.stats["bytes_meshes"] == alone.stats["bytes"]
    copies = [(rotate(orientations[i], mesh.vertices) + positions[i], mesh.faces) for i in range(100)]
    baked = Scene.from_meshes(copies)
    origins = np.column_stack([rng.uniform(-5, 60, 20000), rng.uniform(-5, 40, 20000), np.full(20000, 8.0)])
    directions = np.column_stack([rng.normal(0, 0.3, 20000), rng.normal(0, 0.3, 20000), -np.ones(20000)])
    hits = scene.cast_rays(origins, directions)
    expected = baked.cast_rays(origins, directions)
    assert np.isfinite(hits.t_hit).sum() > 2000  # the test sees many instances hit
    same = np.isfinite(hits.t_hit) == np.isfinite(expected.t_hit)
    assert same.mean() > 0.9995
    both = np.isfinite(hits.t_hit) & np.isfinite(expected.t_hit)
    assert np.allclose(hits.t_hit[both], expected.t_hit[both], rtol=1e-5, atol=1e-5)
    assert np.mean(hits.actor_ids[both] == expected.geometry_ids[both]) > 0.999


def test_a_moving_instance_is_where_its_trajectory_puts_it_at_each_ray_time():
    # A unit cube on a trajectory of three poses (a turn at the middle one, and a yaw) and rays at
    # times spread over both segments, each straight down onto its centre. Expected: each ray's
    # distance equals the distance to the cube placed (in float64) at that ray's time by
    # Trajectory.at, to 1e-5 m: the rays are grouped by segment, and within one the core's
    # per-ray interpolation is the trajectory's.
    cube = trimesh.creation.box((1.0, 1.0, 1.0))
    yaw = np.array([0.0, 0.6, -0.4])
    trajectory = Trajectory.from_arrays(
        [0.0, 0.05, 0.1],
        [[0, 0, 0], [1.0, 0.5, 0.2], [2.0, 0.0, -0.1]],
        np.column_stack([np.zeros(3), np.zeros(3), np.sin(yaw / 2), np.cos(yaw / 2)]),
    )
    scene = ActorScene([], [(cube.vertices, cube.faces)], [Actor(0, trajectory)])
    times = np.linspace(0.0, 0.1, 41)
    poses = trajectory.at(times)
    offsets = np.array([0.3, 0.2, 0.0])  # off the centre, so that the turn matters too
    origins = poses.positions + rotate(poses.orientations, np.tile(offsets, (41, 1))) + np.array([0, 0, 5.0])
    directions = np.tile([0.0, 0.0, -1.0], (41, 1))
    hits = scene.cast_rays(origins, directions, times=times)
    for i in range(41):
        placed = Scene(rotate(poses.orientations[i], cube.vertices) + poses.positions[i], cube.faces)
        expected = placed.cast_rays(origins[i : i + 1], directions[i : i + 1]).t_hit[0]
        assert abs(hits.t_hit[i] - expected) <= 1e-5, f"ray {i} at {times[i]} s"
    # and at the sweep's start pose (what a cast without per-ray times would see) they differ
    start = Scene(rotate(poses.orientations[0], cube.vertices) + poses.positions[0], cube.faces)
    assert np.sum(start.cast_rays(origins, directions).t_hit != hits.t_hit) > 30


def test_degenerate_input_to_an_instance_misses_on_purpose():
    # A mesh with a NaN vertex and a zero-area triangle instanced; rays with a NaN, an infinity
    # or a zero direction, and an empty interval. Expected: the bad triangles are left out (the
    # good one still hits), the bad rays miss, nothing crashes, and bad motions are refused.
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [np.nan, 0, 0], [2, 0, 0], [3, 0, 0]], dtype=np.float64)
    faces = np.array([[0, 1, 2], [0, 3, 1], [0, 4, 5]])
    scene = instanced(vertices, faces, [10.0, 0.0, 0.0])
    origins = np.tile([10.2, 0.2, 1.0], (5, 1))
    directions = np.array([[0, 0, -1.0], [np.nan, 0, -1], [np.inf, 0, -1], [0, 0, 0], [0, 0, -1.0]])
    hits = scene.cast_rays(origins, directions)
    assert hits.t_hit[0] == pytest.approx(1.0) and hits.primitive_ids[0] == 0
    assert np.all(hits.t_hit[1:4] == np.inf) and np.all(hits.actor_ids[1:4] == -1)
    assert scene.cast_rays(origins[:1], directions[:1], 2.0, 3.0).t_hit[0] == np.inf  # outside the interval
    with pytest.raises(InvalidInputError, match="times"):
        scene.cast_rays(origins, directions, times=[np.nan] * 5)
    with pytest.raises(InvalidInputError, match=r"actors\[0\]\.trajectory"):
        scene.cast_rays(origins, directions, times=5.0)  # beyond the trajectory
    with pytest.raises(InvalidInputError, match=r"actors\[0\]\.mesh"):
        ActorScene([], [(vertices, faces)], [Actor(1, still_trajectory([0, 0, 0]))])


def test_the_core_refuses_bad_instances_with_an_error_not_a_crash():
    cube = trimesh.creation.box((1.0, 1.0, 1.0))
    scene = instanced(cube.vertices, cube.faces, [0.0, 0.0, 0.0])
    native = scene._instances
    o = np.zeros((1, 3))
    d = np.array([[1.0, 0, 0]])
    t = np.empty(1, np.float32)
    pose = np.array([[0, 0, 0, 0, 0, 0, 1.0]])
    bad = np.array([[0, 0, 0, 0, 0, 0, 0.0]])
    with pytest.raises(ValueError, match="mesh"):
        native.cast(o, d, np.zeros(1), None, 0.0, np.inf, np.array([3], np.int32), pose, pose, 0.0, 0.0,
                    t, None, None, None, None, None, 1)  # fmt: skip
    with pytest.raises(ValueError, match="quaternion"):
        native.cast(o, d, np.zeros(1), None, 0.0, np.inf, np.array([0], np.int32), bad, pose, 0.0, 0.0,
                    t, None, None, None, None, None, 1)  # fmt: skip
    nan_pose = np.array([[np.nan, 0, 0, 0, 0, 0, 1.0]])
    with pytest.raises(ValueError, match="finite"):
        native.cast(o, d, np.zeros(1), None, 0.0, np.inf, np.array([0], np.int32), nan_pose, pose, 0.0, 0.0,
                    t, None, None, None, None, None, 1)  # fmt: skip
    with pytest.raises(ValueError, match="row"):
        native.cast(o, d, np.zeros(1), np.array([1], np.int64), 0.0, np.inf, np.array([0], np.int32), pose, pose,
                    0.0, 0.0, t, None, None, None, None, None, 1)  # fmt: skip
    with pytest.raises(ValueError, match="span"):
        native.cast(o, d, np.zeros(1), None, 0.0, np.inf, np.array([0], np.int32), pose, pose, 1.0, 0.0,
                    t, None, None, None, None, None, 1)  # fmt: skip


def test_static_hits_are_those_of_the_static_scene_alone_and_threads_change_no_bit():
    # A static street-like scene plus an actor that some rays hit. Expected: every ray that does
    # not hit the actor returns the static scene's own results bit for bit (the static path is
    # cast as ever); and the whole result is the same at one and at two threads.
    rng = np.random.default_rng(3)
    ground = trimesh.creation.box((80, 80, 0.2))
    wall = trimesh.creation.box((1, 60, 8))
    wall.apply_translation([10, 0, 4])
    static = [(ground.vertices, ground.faces), (wall.vertices, wall.faces)]
    cube = trimesh.creation.box((2.0, 2.0, 2.0))
    trajectory = Trajectory.from_arrays([0.0, 1.0], [[4, -5, 1.2], [4, 5, 1.2]], [[0, 0, 0, 1], [0, 0, 0.4, 0.9165]])
    scene = ActorScene(static, [(cube.vertices, cube.faces)], [Actor(0, trajectory)])
    alone = Scene.from_meshes(static)
    n = 40000
    origins = np.tile([0.0, 0.0, 1.5], (n, 1))
    directions = np.column_stack([np.ones(n), rng.uniform(-2, 2, n), rng.uniform(-0.5, 0.1, n)])
    times = rng.uniform(0.0, 1.0, n)
    one = scene.cast_rays(origins, directions, times=times, threads=1)
    two = scene.cast_rays(origins, directions, times=times, threads=2)
    for field in (*FIELDS, "actor_ids"):
        assert np.array_equal(
            np.asarray(getattr(one, field)).view(np.uint8), np.asarray(getattr(two, field)).view(np.uint8)
        )
    expected = alone.cast_rays(origins, directions)
    on_actor = one.actor_ids >= 0
    assert 500 < on_actor.sum() < n - 500
    for field in FIELDS:
        a, b = getattr(one, field)[~on_actor], getattr(expected, field)[~on_actor]
        assert np.array_equal(np.asarray(a).view(np.uint8), np.asarray(b).view(np.uint8)), field
    assert np.all(one.geometry_ids[on_actor] == 2)  # static ids 0 and 1, then the actor
    assert np.all(one.t_hit[on_actor] <= expected.t_hit[on_actor])


def test_a_still_actor_is_static_geometry():
    # An actor without a trajectory. Expected: no instance at all (no mesh of its own, nothing per
    # cast) and the hits of the mesh placed in the world, with the actor's geometry id and actor id.
    cube = trimesh.creation.box((1.0, 1.0, 1.0))
    ground = trimesh.creation.box((20, 20, 0.1))
    scene = ActorScene(
        [(ground.vertices, ground.faces)],
        [(cube.vertices, cube.faces)],
        [Actor(0, None, position=(3.0, 0.0, 1.0), orientation=(0.0, 0.0, 0.3826834, 0.9238795))],
    )
    assert scene.stats["meshes"] == 0 and scene.stats["moving_actors"] == 0
    hits = scene.cast_rays([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]], [[1.0, 0, 0], [0, 0, -1.0]])
    assert hits.t_hit[0] == pytest.approx(3.0 - np.sqrt(0.5), abs=1e-5)
    assert hits.actor_ids.tolist() == [0, -1] and hits.geometry_ids.tolist() == [1, 0]


def test_trajectories_sharing_pose_times_are_interpolated_together_as_each_alone():
    # Several actors on trajectories with the same pose times (batched) and one with its own.
    # Expected: the poses the core is given equal each trajectory's own Trajectory.sample, to
    # rounding (quaternions up to sign), including a turn past 180 degrees (the shorter arc).
    rng = np.random.default_rng(9)
    cube = trimesh.creation.box((1.0, 1.0, 1.0))
    times = [0.0, 0.4, 1.0]
    trajectories = []
    for _ in range(5):
        q = rng.normal(size=(3, 4))
        q[2] = -q[1]  # the same rotation as the middle one, the other sign: no turn, the shorter arc
        trajectories.append(Trajectory.from_arrays(times, rng.normal(size=(3, 3)), q))
    trajectories.append(Trajectory.from_arrays([0.0, 2.0], [[0, 0, 0], [1, 1, 1]], [[0, 0, 0, 1.0]] * 2))
    scene = ActorScene([], [(cube.vertices, cube.faces)], [Actor(0, t) for t in trajectories])
    at = np.linspace(0.0, 1.0, 23)
    rows = scene._poses(at)
    for slot, trajectory in enumerate(trajectories):
        positions, orientations = trajectory.sample(at)
        assert np.allclose(rows[slot, :, :3], positions, atol=1e-12)
        same_sign = np.sign(np.sum(rows[slot, :, 3:] * orientations, axis=1))[:, None]
        assert np.allclose(rows[slot, :, 3:] * same_sign, orientations, atol=1e-12)


def test_a_bar_turning_170_degrees_within_one_cast_is_found_halfway_outside_both_end_bounds():
    # A 10 m bar along x turning 170 degrees about z over 4 ms (one core call: within MAX_SPAN_S).
    # Halfway it lies along y, outside the union of its bounds at the two ends (both along x):
    # the top level's swept bounds must be padded for the turn (instances.h). Expected: a ray
    # from above at the halfway time onto the bar's end there hits it, at the distance of the bar
    # placed by the trajectory at that time.
    bar = trimesh.creation.box((10.0, 0.2, 0.2))
    half = np.radians(170.0) / 2
    trajectory = Trajectory.from_arrays(
        [0.0, 0.004], [[0, 0, 0], [0, 0, 0]], [[0, 0, 0, 1.0], [0, 0, np.sin(half), np.cos(half)]]
    )
    scene = ActorScene([], [(bar.vertices, bar.faces)], [Actor(0, trajectory)])
    pose = trajectory.at(0.002)
    end = rotate(pose.orientation, np.array([4.5, 0.0, 0.0]))
    assert abs(end[1]) > 4.0  # halfway the bar's end is far off the x axis
    origins = np.array([end + [0, 0, 5.0], [4.5, 0, 5.0]])
    directions = np.array([[0, 0, -1.0], [0, 0, -1.0]])
    hits = scene.cast_rays(origins, directions, times=[0.002, 0.0])
    assert hits.t_hit[0] == pytest.approx(4.9, abs=1e-5) and hits.actor_ids[0] == 0
    assert hits.t_hit[1] == pytest.approx(4.9, abs=1e-5)  # at the start it lies along x


def test_rays_given_as_a_grid_give_the_same_bits_as_given_flat():
    # A grid of rays (a sweep's columns x beams) over moving instances: traced in 4 x 4 tiles of
    # it (packets), flat ray by ray. Expected: bit-identical results.
    cube = trimesh.creation.box((1.0, 1.0, 1.0))
    ground = trimesh.creation.box((40, 40, 0.1))
    actors = [
        Actor(0, Trajectory.from_arrays([0.0, 1.0], [[x, 3.0, 0.5], [x + 2.0, 3.0, 0.5]], [[0, 0, 0, 1.0]] * 2))
        for x in (-4.0, -1.0, 2.0)
    ]
    scene = ActorScene([(ground.vertices, ground.faces)], [(cube.vertices, cube.faces)], actors)
    azimuth, elevation = np.meshgrid(np.linspace(0.3, 2.8, 300), np.radians(np.linspace(-15, 5, 32)), indexing="ij")
    directions = np.stack(
        [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)], -1
    )
    origins = np.broadcast_to([0.0, 0.0, 0.8], directions.shape)
    times = np.broadcast_to(np.linspace(0.0, 1.0, 300)[:, None], directions.shape[:2])
    grid = scene.cast_rays(origins, directions, times=times)
    flat = scene.cast_rays(origins.reshape(-1, 3), directions.reshape(-1, 3), times=times.reshape(-1))
    assert np.count_nonzero(grid.actor_ids >= 0) > 300
    for field in (*FIELDS, "actor_ids"):
        a, b = np.asarray(getattr(grid, field)), np.asarray(getattr(flat, field))
        assert np.array_equal(a.reshape(b.shape).view(np.uint8), b.view(np.uint8)), field
