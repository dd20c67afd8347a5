"""Poses and trajectories: REP 103 axes, ROS quaternion order, validation, slerp.

scipy's Rotation (scalar-last quaternions, the same (x, y, z, w) order) is the oracle for matrices
and interpolation.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError
from scipy.spatial.transform import Rotation, Slerp

from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, PoseArray, Trajectory
from sensorsim.sensors.pose import TimedPose, motion_of, trajectory_of


def _yaw(angle_rad: float) -> list[float]:
    return [0.0, 0.0, math.sin(angle_rad / 2), math.cos(angle_rad / 2)]


def test_identity_pose():
    pose = Pose()
    np.testing.assert_array_equal(pose.position, [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(pose.orientation, [0.0, 0.0, 0.0, 1.0])
    np.testing.assert_array_equal(pose.rotation_matrix, np.eye(3))


def test_a_yaw_of_90_degrees_turns_forward_into_left():
    pose = Pose([1.0, 2.0, 3.0], _yaw(math.pi / 2))
    np.testing.assert_allclose(pose.rotate_vectors([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(pose.rotate_vectors([0.0, 1.0, 0.0]), [-1.0, 0.0, 0.0], atol=1e-15)
    np.testing.assert_allclose(pose.transform_points([1.0, 0.0, 0.0]), [1.0, 3.0, 3.0], atol=1e-15)


def test_rotation_matrix_agrees_with_scipy_for_random_quaternions():
    rng = np.random.default_rng(3)
    for q in rng.normal(size=(50, 4)):
        pose = Pose(rng.normal(size=3), q)
        expected = Rotation.from_quat(q).as_matrix()
        np.testing.assert_allclose(pose.rotation_matrix, expected, atol=1e-14)
        points = rng.normal(size=(5, 3))
        np.testing.assert_allclose(pose.transform_points(points), points @ expected.T + pose.position, atol=1e-13)
        np.testing.assert_allclose(pose.inverse_transform_points(pose.transform_points(points)), points, atol=1e-13)


def test_orientation_is_normalised_and_arrays_are_read_only():
    pose = Pose([0, 0, 0], [0.0, 0.0, 0.0, 2.0])
    np.testing.assert_array_equal(pose.orientation, [0.0, 0.0, 0.0, 1.0])
    with pytest.raises(ValueError):
        pose.position[0] = 1.0


@pytest.mark.parametrize(
    "position, orientation, field",
    [
        ([0, 0, 0], [0, 0, 0, 0], "pose.orientation"),
        ([0, 0, 0], [0, float("nan"), 0, 1], "pose.orientation"),
        ([0, 0, 0], [0, 0, 1], "pose.orientation"),
        ([0, float("inf"), 0], [0, 0, 0, 1], "pose.position"),
        ([0, 0], [0, 0, 0, 1], "pose.position"),
        ("here", [0, 0, 0, 1], "pose.position"),
    ],
)
def test_bad_poses_are_rejected_naming_the_field(position, orientation, field):
    with pytest.raises(InvalidInputError) as caught:
        Pose(position, orientation)
    assert caught.value.field == field


def test_from_values_takes_three_or_seven_numbers():
    assert Pose.from_values([1, 2, 3]).position.tolist() == [1.0, 2.0, 3.0]
    pose = Pose.from_values([1, 2, 3, 0, 0, 1, 1])
    np.testing.assert_allclose(pose.orientation, [0, 0, math.sqrt(0.5), math.sqrt(0.5)])
    with pytest.raises(InvalidInputError):
        Pose.from_values([1, 2, 3, 4])


# ---------------------------------------------------------------- trajectories


def _trajectory(seed: int = 0, count: int = 6) -> tuple[Trajectory, np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.1, 1.0, count))
    positions = rng.normal(scale=5.0, size=(count, 3))
    quats = Rotation.random(count, random_state=seed).as_quat()
    return Trajectory(times, [Pose(p, q) for p, q in zip(positions, quats)]), times, positions, quats


def test_trajectory_passes_through_its_poses():
    trajectory, times, positions, quats = _trajectory()
    poses = trajectory.at(times)
    assert isinstance(poses, PoseArray) and len(poses) == times.size
    np.testing.assert_allclose(poses.positions, positions, atol=1e-12)
    dots = np.abs(np.sum(poses.orientations * quats, axis=1))  # q and -q are the same rotation
    np.testing.assert_allclose(dots, 1.0, atol=1e-12)


def test_trajectory_interpolates_position_linearly_and_orientation_by_slerp():
    trajectory, times, positions, quats = _trajectory(seed=1)
    rng = np.random.default_rng(11)
    samples = np.sort(rng.uniform(times[0], times[-1], 200))
    poses = trajectory.at(samples)
    for axis in range(3):
        np.testing.assert_allclose(poses.positions[:, axis], np.interp(samples, times, positions[:, axis]), atol=1e-12)
    expected = Slerp(times, Rotation.from_quat(quats))(samples).as_matrix()
    np.testing.assert_allclose(poses.rotation_matrices, expected, atol=1e-10)


def test_slerp_turns_at_a_constant_rate_along_the_shorter_arc():
    # 0 to 300 degrees of yaw the long way is 60 degrees the short way (-60 deg).
    trajectory = Trajectory([0.0, 1.0], [Pose(orientation=_yaw(0.0)), Pose(orientation=_yaw(math.radians(300.0)))])
    samples = np.linspace(0.0, 1.0, 11)
    forward = trajectory.at(samples).rotation_matrices[:, :, 0]
    yaw = np.degrees(np.arctan2(forward[:, 1], forward[:, 0]))
    np.testing.assert_allclose(yaw, -60.0 * samples, atol=1e-9)


def test_scalar_time_gives_a_pose():
    trajectory = Trajectory([0.0, 2.0], [Pose([0, 0, 0]), Pose([4, 0, 0])])
    pose = trajectory.at(0.5)
    assert isinstance(pose, Pose)
    np.testing.assert_allclose(pose.position, [1.0, 0.0, 0.0])


def test_times_outside_the_trajectory_are_rejected_not_clamped():
    trajectory = Trajectory([0.0, 1.0], [Pose(), Pose([1, 0, 0])])
    for t in (-0.01, 1.01, [0.5, 1.5]):
        with pytest.raises(InvalidInputError) as caught:
            trajectory.at(t)
        assert caught.value.field == "time_s"
    np.testing.assert_allclose(trajectory.at(1.0 + 1e-12).position, [1.0, 0.0, 0.0])  # rounding at the end is fine


@pytest.mark.parametrize(
    "times, poses, field",
    [
        ([0.0], 1, "trajectory.times_s"),
        ([0.0, 0.0], 2, "trajectory.times_s[1]"),
        ([1.0, 0.5], 2, "trajectory.times_s[1]"),
        ([0.0, float("nan")], 2, "trajectory.times_s"),
        ([0.0, 1.0, 2.0], 2, "trajectory.poses"),
    ],
)
def test_bad_trajectories_are_rejected(times, poses, field):
    with pytest.raises(InvalidInputError) as caught:
        Trajectory(times, [Pose([float(k), 0.0, 0.0]) for k in range(poses)])
    assert caught.value.field == field
    assert "np." not in caught.value.message  # plain numbers, not NumPy reprs


def test_times_out_of_order_are_named_with_plain_numbers():
    with pytest.raises(InvalidInputError, match=r"got 0\.5 after 1\.0$"):
        Trajectory([1.0, 0.5], [Pose(), Pose()])


def test_from_arrays_validates_and_normalises():
    trajectory = Trajectory.from_arrays([0, 1], [[0, 0, 0], [1, 1, 1]], [[0, 0, 0, 3], [0, 0, 2, 0]])
    np.testing.assert_allclose(np.linalg.norm(trajectory.orientations, axis=1), 1.0)
    with pytest.raises(InvalidInputError) as caught:
        Trajectory.from_arrays([0, 1], [[0, 0, 0], [1, 1, 1]], [[0, 0, 0, 1], [0, 0, 0, 0]])
    assert caught.value.field == "trajectory.orientations[1]"


# ---------------------------------------------------------------- the pose model of files and requests


def test_a_timed_pose_normalises_a_quaternion_of_any_finite_scale():
    for scale in (1e-8, 1.0, 1e200):
        entry = TimedPose.model_validate({"position": [1, 2, 3], "orientation": [0.0, 0.0, scale, scale]})
        assert entry.orientation == pytest.approx((0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)), rel=1e-15)
        pose = entry.pose()
        assert isinstance(pose, Pose) and pose.position.tolist() == [1.0, 2.0, 3.0]
    assert TimedPose(position=(0, 0, 0)).orientation == (0.0, 0.0, 0.0, 1.0)


@pytest.mark.parametrize(
    ("data", "location"),
    [
        ({"position": [0, 0]}, ("position", 2)),
        ({"position": [0, 0, "1"]}, ("position", 2)),
        ({"position": [0, 0, float("nan")]}, ("position", 2)),
        ({"position": [0, 0, 0], "orientation": [0, 0, 0, 0]}, ("orientation",)),
        ({"position": [0, 0, 0], "orientation": [0, float("inf"), 0, 1]}, ("orientation", 1)),
        ({"position": [0, 0, 0], "time_s": float("nan")}, ("time_s",)),
        ({"position": [0, 0, 0], "colour": "red"}, ("colour",)),
    ],
)
def test_a_timed_pose_refuses_bad_values_where_they_are(data, location):
    with pytest.raises(ValidationError) as error:
        TimedPose.model_validate(data)
    assert error.value.errors()[0]["loc"] == location


def test_timed_poses_become_a_pose_or_a_trajectory():
    still = motion_of([TimedPose(position=(1, 0, 0))])
    assert isinstance(still, Pose) and still.position.tolist() == [1.0, 0.0, 0.0]
    timed = [TimedPose(position=(0, 0, 0), time_s=0.0), TimedPose(position=(2, 0, 0), time_s=1.0)]
    moving = motion_of(timed)
    assert isinstance(moving, Trajectory) and moving.at(0.5).position.tolist() == [1.0, 0.0, 0.0]
    assert still.at(123.0) is still  # a still pose answers for any time, as a trajectory does
    with pytest.raises(InvalidInputError) as error:
        trajectory_of([timed[0], TimedPose(position=(1, 0, 0))], field="trajectory.poses")
    assert error.value.field == "trajectory.poses[1].time_s"
