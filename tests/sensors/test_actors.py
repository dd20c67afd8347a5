"""Actors in scans and jobs: a box crossing a VLP-16's view at 20 m/s, point ids and velocities,
and bad actor input refused with the field named."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.actors import Actor, ActorScene
from sensorsim.jobs.model import load_job
from sensorsim.jobs.runner import run_job
from sensorsim.sensors.pose import Pose, Trajectory, rotate
from sensorsim.sensors.scan import scan

HALF = np.array([2.0, 1.0, 0.75])  # a car-sized box, 4 x 2 x 1.5 m
SPEED = 20.0  # m/s along +x


@pytest.fixture(scope="module")
def crossing():
    """Ground, and the box crossing the VLP-16's left side (y = 8 m) at 20 m/s over the sweep."""
    ground = trimesh.creation.box((200.0, 200.0, 0.2))
    ground.apply_translation([0, 0, -0.1])
    box = trimesh.creation.box(2 * HALF)
    times = [-0.05, 0.15]
    start = np.array([-1.0, 8.0, 0.75])
    positions = [start + SPEED * np.array([t, 0.0, 0.0]) for t in times]
    trajectory = Trajectory.from_arrays(times, positions, [[0, 0, 0, 1.0]] * 2)
    scene = ActorScene(
        [(ground.vertices, ground.faces)], [(box.vertices, box.faces)], [Actor(0, trajectory, name="box")]
    )
    result = scan(
        scene,
        "velodyne_vlp16",
        Pose([0.0, 0.0, 1.0]),
        frame="world",
        ideal=True,
        fields=["geometry_id", "actor_id", "velocity"],
    )
    return scene, trajectory, result.cloud


def box_distance(points, centres):
    """Signed distance of points to the axis-aligned box of half size HALF around each centre
    (0 on its surface): the largest per-axis excess, exact on the faces."""
    local = np.abs(points - centres) - HALF
    return local.max(axis=1)


def test_points_on_a_box_at_20_m_per_s_lie_where_the_box_was_at_their_firing_time(crossing):
    # Expected: every point the box returns lies on the box placed where it was at that point's
    # firing time, within 1 mm; placed where it was at the sweep's start they would be up to
    # metres off (the box moves 2 m during the sweep), so the test can tell the two apart.
    _, trajectory, cloud = crossing
    on_box = cloud["actor_id"] == 0
    assert on_box.sum() > 100  # the box is seen, by many beams over many columns
    points = np.column_stack([cloud["x"], cloud["y"], cloud["z"]]).astype(np.float64)[on_box]
    times = cloud["time"][on_box].astype(np.float64)
    at_fire = trajectory.at(times).positions
    error = np.abs(box_distance(points, at_fire))
    assert error.max() <= 1e-3, f"worst point {error.max() * 1e3:.3f} mm off the box at its firing time"
    at_start = np.tile(trajectory.at(0.0).position, (points.shape[0], 1))
    assert np.abs(box_distance(points, at_start)).max() > 0.05
    spread = times.max() - times.min()
    assert spread * SPEED > 0.05  # the box's points were fired over a span it moved through


def test_box_points_carry_the_actor_id_its_geometry_id_and_its_velocity(crossing):
    # Expected: points on the box: actor 0, geometry id 1 (the ground is 0), velocity (20, 0, 0);
    # every other point: actor -1, geometry 0, velocity 0.
    _, _, cloud = crossing
    on_box = cloud["actor_id"] == 0
    assert np.all(cloud["geometry_id"][on_box] == 1)
    assert np.all(cloud["geometry_id"][~on_box] == 0) and np.all(cloud["actor_id"][~on_box] == -1)
    velocity = np.column_stack([cloud["velocity_x"], cloud["velocity_y"], cloud["velocity_z"]])
    assert np.allclose(velocity[on_box], [SPEED, 0.0, 0.0], atol=1e-4)
    assert np.all(velocity[~on_box] == 0.0)


def test_velocity_of_a_turning_actor_is_the_derivative_of_its_surface_points():
    # A trajectory that moves and yaws (and pitches) at once. Expected: the velocity of a point fixed
    # on the actor equals the central difference of its world position along the trajectory.
    cube = trimesh.creation.box((1.0, 1.0, 1.0))
    q1 = np.array([0.1, 0.0, 0.3, 0.95]) / np.linalg.norm([0.1, 0.0, 0.3, 0.95])
    trajectory = Trajectory.from_arrays([0.0, 1.0], [[0, 0, 0], [3.0, -1.0, 0.5]], [[0, 0, 0, 1.0], q1])
    scene = ActorScene([], [(cube.vertices, cube.faces)], [Actor(0, trajectory)])
    local = np.array([[0.5, 0.2, -0.1], [-0.3, 0.5, 0.4]])
    t = np.array([0.3, 0.7])
    h = 1e-6

    def world(time):
        poses = trajectory.at(time)
        return rotate(poses.orientations, local) + poses.positions

    expected = (world(t + h) - world(t - h)) / (2 * h)
    got = scene.velocities(world(t), np.zeros(2, np.int32), t)
    assert np.allclose(got, expected, atol=1e-6)


def test_a_scene_without_actors_gives_actor_fields_of_none():
    # Asked of a plain scene, the actor fields are there and say "static": -1 and 0.
    from sensorsim import Scene

    ground = trimesh.creation.box((50.0, 50.0, 0.2))
    cloud = scan(
        Scene(ground.vertices, ground.faces), "velodyne_vlp16", Pose([0, 0, 1.0]), ideal=True,
        fields=["actor_id", "velocity"],
    ).cloud  # fmt: skip
    assert cloud.shape[0] > 1000
    assert np.all(cloud["actor_id"] == -1) and np.all(cloud["velocity_x"] == 0)


# ------------------------------------------------------------------ jobs


def _job(tmp_path, actors):
    box = trimesh.creation.box((4.0, 2.0, 1.5))
    box.export(tmp_path / "box.obj")
    return {
        "scene": "builtin:street",
        "sensors": ["velodyne_vlp16"],
        "poses": [[0.0, -2.2, 1.97]],
        "output": str(tmp_path / "out_{frame}.npz"),
        "fields": ["actor_id", "geometry_id"],
        "ideal": True,
        "actors": actors,
    }


def test_a_job_with_actors_runs_and_its_points_carry_the_actor(tmp_path):
    # Two actors of one mesh file (stored once), one moving past the sensor and one standing still.
    moving = {
        "mesh": "box.obj",
        "name": "car",
        "trajectory": [{"time_s": 0.0, "position": [-1.0, 3.0, 0.75]}, {"time_s": 0.2, "position": [3.0, 3.0, 0.75]}],
    }
    still = {"mesh": "box.obj", "trajectory": [{"position": [0.0, -8.0, 0.75]}]}
    job = load_job(_job(tmp_path, [moving, still]), base_dir=tmp_path)
    assert [a.name for a in job.actors] == ["car", "box"] and isinstance(job.actors[1].motion, Pose)
    written = run_job(job)
    points = np.load(written.files[0].path)["points"]
    assert set(np.unique(points["actor_id"]).tolist()) >= {-1, 0, 1}
    assert set(np.unique(points["geometry_id"][points["actor_id"] >= 0]).tolist()) == {1, 2}  # street 0, actors 1, 2


@pytest.mark.parametrize(
    ("actor", "field"),
    [
        ({"trajectory": [{"position": [0, 0, 0]}]}, "actors[0]"),
        ({"mesh": "missing.obj", "trajectory": [{"position": [0, 0, 0]}]}, "actors[0].mesh"),
        ({"mesh": "box.obj", "scene": "builtin:street", "trajectory": [{"position": [0, 0, 0]}]}, "actors[0]"),
        ({"scene": "builtin:nowhere", "trajectory": [{"position": [0, 0, 0]}]}, "actors[0].scene"),
        ({"mesh": "box.obj"}, "actors[0].trajectory"),
        ({"mesh": "box.obj", "trajectory": []}, "actors[0].trajectory"),
        (
            {
                "mesh": "box.obj",
                "trajectory": [{"time_s": 1.0, "position": [0, 0, 0]}, {"time_s": 0.5, "position": [1, 0, 0]}],
            },
            "actors[0].trajectory[1].time_s",
        ),
        (
            {"mesh": "box.obj", "trajectory": [{"time_s": 0.0, "position": [0, 0, 0]}, {"position": [1, 0, 0]}]},
            "actors[0].trajectory[1].time_s",
        ),
        ({"mesh": "box.obj", "trajectory": [{"position": [0, 0, "x"]}]}, "actors[0].trajectory[0].position[2]"),
        (
            {"mesh": "box.obj", "trajectory": [{"position": [0, 0, 0], "orientation": [0, 0, 0, 0]}]},
            "actors[0].trajectory[0].orientation",
        ),
        ({"mesh": "box.obj", "trajectory": [{"position": [0, 0, 0]}], "speed": 3}, "actors[0].speed"),
    ],
)
def test_bad_actors_in_a_job_are_refused_naming_the_field(tmp_path, actor, field):
    with pytest.raises(InvalidInputError) as caught:
        load_job(_job(tmp_path, [actor]), base_dir=tmp_path)
    assert caught.value.field == field, caught.value


def test_a_scan_outside_an_actors_trajectory_is_refused_naming_the_actor(tmp_path):
    late = {
        "mesh": "box.obj",
        "trajectory": [{"time_s": 5.0, "position": [0, 3, 0]}, {"time_s": 6.0, "position": [1, 3, 0]}],
    }
    job = load_job(_job(tmp_path, [late]), base_dir=tmp_path)
    with pytest.raises(InvalidInputError) as caught:
        run_job(job)
    assert caught.value.field == "actors[0].trajectory"
