"""Scans pinned by hashes: the same seed gives the same bits, whatever the implementation becomes.

The digests below were taken on the NumPy measurement model (commit ad8540d) before the native
measurement kernel existed; every later implementation of the model (native or fused) must
reproduce them bit for bit. They cover every kind of sensor, noise and ``ideal=True``, a Pose and
a moving Trajectory, the sensor and the world frame, organized and not, optional fields, images,
streamed blocks and the state a generator passed in is left in. A digest is over the records'
bytes and dtype (and an image's values and channels), never over a file (files hold timestamps).

The cast is part of what is pinned (the native Scene is deterministic across thread counts and
instruction sets); NumPy's vectorised ``log1p`` and ``tan``/``arctan`` may differ in a last bit on
a CPU with other SIMD extensions (see sensorsim.sensors.measure, "Randomness"), which can change a
digest there without anything being wrong.
"""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from sensorsim import Scene
from sensorsim.scenes import street
from sensorsim.sensors import Pose, Trajectory, load_sensor
from sensorsim.sensors.scan import scan, scan_blocks

STREET_TRIANGLES = 20_000


@pytest.fixture(scope="module")
def street_scene():
    mesh = street(triangles_target=STREET_TRIANGLES, seed=0)
    half = mesh.faces.shape[0] // 2
    one = Scene(mesh.vertices, mesh.faces)
    two = Scene.from_meshes([(mesh.vertices, mesh.faces[:half]), (mesh.vertices, mesh.faces[half:])])
    return mesh, one, two


def _update(digest, array: np.ndarray) -> None:
    digest.update(repr((array.dtype.descr, array.shape)).encode())
    digest.update(np.ascontiguousarray(array).tobytes())


def result_digest(result) -> str:
    """sha256 over the cloud (bytes and dtype) and the image (values and each channel, by name)."""
    digest = hashlib.sha256()
    if result.cloud is not None:
        _update(digest, result.cloud)
    if result.image is not None:
        _update(digest, result.image.values)
        for name in sorted(result.image.channels):
            digest.update(name.encode())
            _update(digest, result.image.channels[name])
    return digest.hexdigest()


def _moving(origin) -> Trajectory:
    """Driving +x at 10 m/s while turning 20 degrees left over 0.2 s (covers a 0.1 s sweep)."""
    yaw = np.radians(20.0)
    end = Pose(np.asarray(origin) + [2.0, 0.3, 0.05], [0.0, 0.0, np.sin(yaw / 2), np.cos(yaw / 2)])
    return Trajectory([0.0, 0.2], [Pose(origin), end])


def _turned(origin) -> Pose:
    return Pose(origin, [0.02, -0.01, np.sin(0.35), np.cos(0.35)])


def _noisy_vlp16():
    data = load_sensor("velodyne_vlp16").model_dump()
    data.update(dropout_probability=0.2, name="vlp16_dropout")
    return load_sensor(data)


#: name -> (scene key, sensor, motion, keyword arguments of scan)
CASES = {
    "os1_128_noise_sensor": ("one", "ouster_os1_128", "pose", dict(seed=0)),
    "os1_128_ideal_organized": (
        "one",
        "ouster_os1_128",
        "turned",
        dict(ideal=True, organized=True, fields=["range", "primitive_id"]),
    ),
    "os1_128_noise_world_moving": (
        "one",
        "ouster_os1_128",
        "moving",
        dict(seed=1, frame="world", fields=["range", "normal"]),
    ),
    "vlp16_noise_moving_sensor_fields": (
        "one",
        "velodyne_vlp16",
        "moving",
        dict(seed=3, fields=["range", "normal", "incidence_deg", "primitive_id"]),
    ),
    "vlp16_dropout_organized_reflectivity": (
        "two",
        "vlp16_dropout",
        "turned",
        dict(
            seed=4,
            organized=True,
            reflectivity={0: 0.2, 1: 0.9, "default": 0.4},
            fields=[
                "range",
                "primitive_id",
                "geometry_id",
                "return_number",
                "number_of_returns",
                "normal",
                "incidence_deg",
            ],
        ),
    ),
    "vlp16_dropout_world_organized_moving": (
        "two",
        "vlp16_dropout",
        "moving",
        dict(seed=5, organized=True, frame="world", reflectivity=[0.1, 2.0], fields=["range", "geometry_id", "normal"]),
    ),
    "vlp16_cloud_and_image": (
        "one",
        "velodyne_vlp16",
        "pose",
        dict(seed=6, products=("cloud", "image"), fields=["range", "incidence_deg", "normal", "primitive_id"]),
    ),
    "vlp16_ideal_image": (
        "two",
        "velodyne_vlp16",
        "moving",
        dict(ideal=True, products=("image",), reflectivity={1: 0.7}, fields=["intensity", "geometry_id", "range"]),
    ),
    "livox_noise_sensor": ("one", "livox_mid40", "turned", dict(seed=7, fields=["range", "normal", "incidence_deg"])),
    "livox_ideal_world_moving_organized": (
        "one",
        "livox_mid40",
        "moving",
        dict(ideal=True, frame="world", organized=True, fields=["range", "primitive_id"]),
    ),
    "d435_noise_image": (
        "one",
        "realsense_d435",
        "turned",
        dict(seed=8, fields=["intensity", "range", "normal", "incidence_deg", "primitive_id"]),
    ),
    "d435_ideal_cloud_and_image_world": (
        "two",
        "realsense_d435",
        "pose",
        dict(ideal=True, frame="world", products=("cloud", "image"), fields=["range", "geometry_id"]),
    ),
    "d435_noise_moving_cloud_organized": (
        "one",
        "realsense_d435",
        "moving",
        dict(seed=9, organized=True, products=("cloud",), fields=["range", "normal"]),
    ),
    "kinect_noise_image_and_cloud": (
        "one",
        "azure_kinect_nfov",
        "turned",
        dict(seed=10, products=("image", "cloud"), fields=["range", "incidence_deg"]),
    ),
}

DIGESTS = {
    "d435_ideal_cloud_and_image_world": "087b7271a3cead860b13c4ebab8fb600d5875d782660fb99b235b0b8d56c6694",
    "d435_noise_image": "ab92665aaf6bbbb4482ac7ffd51a6090a54c1273294ddeabcf4a6de27cfd5c6e",
    "d435_noise_moving_cloud_organized": "e23d4999be0e6fe16b2d64e2d961a77731a625dc98bc967752f6450c2c10d039",
    "kinect_noise_image_and_cloud": "899f4b7d73f06944767f20d2ca65c862466e4077e0d09973350135f6ed34782e",
    "livox_ideal_world_moving_organized": "3e37c7815d85fec38da8c3d775d5b8c8b6d3fa4b352363af750bd69e8080b847",
    "livox_noise_sensor": "3fa2431aed2fbdae28943de4b1a3ec7338fd85f257537e0799a53c0a087cb658",
    "os1_128_ideal_organized": "703c488ccc04a3f23bed3e46859df0e9f9dbe790cd2550d0768b933027521b23",
    "os1_128_noise_sensor": "553319aa4991a763338fb8c9c1f9e6f2bdfe650ce66c8dbf54e40ea0c56146f3",
    "os1_128_noise_world_moving": "47c76c4c3d796987075904cc188b2a16cdb2c352e7d6652305f38e7e30023d1a",
    "vlp16_cloud_and_image": "f0cb0b5ef3007f6d072f4ff997bcce93212d680b0a89a44f7754d8684b1c1531",
    "vlp16_dropout_organized_reflectivity": "1ef227673a5d1bf758b3d11d6daef0b2d74e32e08efbc413fb37ea63122d4bc4",
    "vlp16_dropout_world_organized_moving": "5bfad9d5b7e6e4bbc3b96affbb3b86466d0ecefc4827188458a0c8543b80ab51",
    "vlp16_ideal_image": "31b8c46933f819ddd38bc7a2d4d5be8d8193bf148c4e09cc020f48735d52d5a0",
    "vlp16_noise_moving_sensor_fields": "da6eb3eb465b47a456e44de93d5a204ceec0647582d8b65ebd06e5bf290e297c",
    "blocks": "0ec2da888524b5648cdfe8c892d24b31c5821eddc1b2ace48f7e466f7da18a23",
    "generator": "bb72fcc7b1994193f9f7732173e834e02cc4726cf3cadaf5727d318d9fb8f1f6",
}


def _run(street_scene, name):
    mesh, one, two = street_scene
    scene_key, sensor, motion, kwargs = CASES[name]
    scene = one if scene_key == "one" else two
    sensor = _noisy_vlp16() if sensor == "vlp16_dropout" else sensor
    origin = mesh.sensor_origin
    where = {"pose": Pose(origin), "turned": _turned(origin), "moving": _moving(origin)}[motion]
    return scan(scene, sensor, where, threads=2, **kwargs)


@pytest.mark.parametrize("name", sorted(CASES))
def test_scan_reproduces_its_stored_digest(street_scene, name):
    assert result_digest(_run(street_scene, name)) == DIGESTS[name]


def test_streamed_blocks_reproduce_their_stored_digest(street_scene):
    mesh, _, two = street_scene
    blocks = scan_blocks(
        two,
        _noisy_vlp16(),
        _moving(mesh.sensor_origin),
        seed=11,
        columns_per_block=97,
        fields=["range", "normal"],
        reflectivity={0: 0.3},
        threads=1,
    )
    digest = hashlib.sha256()
    for block in blocks:
        digest.update(repr((block.start, block.stop)).encode())
        _update(digest, block.cloud)
    assert digest.hexdigest() == DIGESTS["blocks"]


def test_a_generator_passed_in_ends_in_its_stored_state(street_scene):
    mesh, one, _ = street_scene
    rng = np.random.default_rng(12)
    rng.integers(0, 2**32, dtype=np.uint32)  # leaves half a 64-bit draw buffered in the bit generator
    result = scan(one, _noisy_vlp16(), Pose(mesh.sensor_origin), seed=rng, fields=["range"])
    digest = hashlib.sha256(result.cloud.tobytes())
    digest.update(repr(rng.bit_generator.state).encode())
    digest.update(rng.integers(0, 2**32, size=4, dtype=np.uint32).tobytes())
    digest.update(rng.random(3).tobytes())
    assert digest.hexdigest() == DIGESTS["generator"]
