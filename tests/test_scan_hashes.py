"""Scans pinned by hashes: the same seed gives the same bits, whatever the implementation becomes.

The digests below were taken on the NumPy measurement model (commit ad8540d) before the native
measurement kernel existed; every later implementation of the model (native or fused) must
reproduce them bit for bit. They cover every kind of sensor, noise and ``ideal=True``, a Pose and
a moving Trajectory, the sensor and the world frame, organized and not, optional fields, images,
streamed blocks and the state a generator passed in is left in. These digests are over the
records' bytes and dtype (and an image's values and channels), not over a file.

The cast is part of what is pinned (the native Scene is deterministic across thread counts and
instruction sets). NumPy's vectorised ``log1p``, ``tan``, ``arctan``, ... differ in a last bit on a
CPU with AVX-512, whose loops (SVML) round otherwise (see sensorsim.sensors.measure,
"Randomness"): tests/conftest.py turns those loops off, so that a machine with AVX-512 computes
the bits of one without. (``livox_ideal_world_moving_organized`` was taken with them on, and
retaken without.)

The second half of the file pins what a user gets out of the product's three doors, file bytes
included: the command line (``sensorsim scan``), a YAML job (``sensorsim run``) and HTTP (the
app through its TestClient), so that a change in how a scan is orchestrated (the pipeline the
CLI, the job runner and the service share) must give the same bytes. Those digests were taken
before that change (on the commit that added them). They cover every sensor kind (a spinning
head with firing offsets, a rosette and a raster pattern, a depth camera), noise on and
``ideal``, a fixed pose and a trajectory (motion during the sweep), and PCD, NPZ and EXR files
(plus the service's frames stream). A PCD, NPZ or EXR file is hashed whole: none carries a
timestamp (NPZ members carry zip's fixed epoch date; the EXR header holds the sensor, pose and
intrinsics, and the file is the same at any compression thread count). A frames stream is hashed
frame by frame, kind and payload, leaving out only the closing frame's ``seconds``, the wall time
of the request. LAS is not pinned: its header holds the day the file was written. The sensors are
small (a few thousand rays; one OS1-128 sweep over HTTP, for a stream of several blocks) and the
scene is a small street written to an OBJ file by the test, the same file for all three doors, so
this half runs in a few seconds.
"""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from api_support import make_client

from sensorsim import Scene
from sensorsim.api import Settings, create_app
from sensorsim.cli import main
from sensorsim.scenes import street
from sensorsim.sensors import Pose, Trajectory, load_sensor
from sensorsim.sensors.scan import scan, scan_blocks
from sensorsim.service import framing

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
    "livox_ideal_world_moving_organized": "31bfbbd2fbe7dea32e360f632137ee2ba993ccd48ab56483ee773a9ed7e923b9",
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


# ================================================================ through the CLI, a job and HTTP

SPINNING = {
    "type": "spinning_lidar",
    "name": "spin8",
    "columns_per_rotation": 300,
    "rotation_hz": 10.0,
    "range_min_m": 0.3,
    "range_max_m": 80.0,
    "range_resolution_m": 0.004,
    "range_noise_sigma_m": 0.02,
    "dropout_probability": 0.05,
    "channels": [
        {"elevation_deg": e, "azimuth_offset_deg": a, "firing_offset_us": f}
        for e, a, f in (
            (-15.0, 1.2, 0.0),
            (10.0, -1.2, 2.3),
            (-11.0, 1.2, 4.6),
            (6.0, -1.2, 6.9),
            (-7.0, 1.2, 9.2),
            (2.0, -1.2, 11.5),
            (-3.0, 1.2, 13.8),
            (-1.0, -1.2, 16.1),
        )
    ],
}
ROSETTE = {
    "type": "pattern_lidar",
    "name": "rosette",
    "scan_duration_s": 0.1,
    "range_min_m": 1.0,
    "range_max_m": 90.0,
    "range_noise_sigma_m": 0.02,
    "dropout_probability": 0.02,
    "pattern": {
        "kind": "rosette",
        "rotor_frequencies_hz": [77.3, -53.1],
        "rotor_phases_deg": [0.0, 30.0],
        "points_per_second": 30000.0,
        "fov_deg": 38.4,
    },
}
RASTER = {
    "type": "pattern_lidar",
    "name": "raster",
    "scan_duration_s": 0.05,
    "range_min_m": 0.5,
    "range_max_m": 60.0,
    "range_resolution_m": 0.01,
    "range_noise_sigma_m": 0.01,
    "pattern": {"kind": "raster", "h_fov_deg": 70.0, "v_fov_deg": 24.0, "rows": 16, "columns": 96},
}
CAMERA = {
    "type": "depth_camera",
    "name": "cam",
    "width_px": 64,
    "height_px": 48,
    "hfov_deg": 87.0,
    "depth_min_m": 0.2,
    "depth_max_m": 12.0,
    "axial_noise_c0_m": 0.001,
    "axial_noise_c2_per_m": 0.002,
    "dropout_probability": 0.01,
}
SENSORS = {"spin": SPINNING, "rosette": ROSETTE, "raster": RASTER, "cam": CAMERA}

QUARTER = [0.0, 0.0, float(np.sin(0.3)), float(np.cos(0.3))]  # turned 34 degrees left


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    """(folder, OBJ path, sensor YAML paths by name, the street's sensor position)."""
    folder = tmp_path_factory.mktemp("hashes")
    mesh = street(triangles_target=4000, seed=0)
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in mesh.vertices.tolist()]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in mesh.faces.tolist()]
    obj = folder / "street.obj"
    obj.write_text("\n".join(lines) + "\n")
    paths = {}
    for name, config in SENSORS.items():
        paths[name] = folder / f"{name}.yaml"
        paths[name].write_text(yaml.safe_dump(config))
    return folder, obj, paths, [float(v) for v in mesh.sensor_origin]


def file_digest(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def frames_digest(body: bytes) -> str:
    """sha256 of a frames stream, frame by frame; the end frame without its wall time."""
    digest = hashlib.sha256()
    for kind, payload in framing.read_frames(io.BytesIO(body)):
        if kind == framing.END:
            end = json.loads(payload)
            end.pop("seconds")
            payload = json.dumps(end, sort_keys=True).encode()
        assert kind != framing.ERROR, payload
        digest.update(kind + len(payload).to_bytes(8, "little") + bytes(payload))
    return digest.hexdigest()


# ---------------------------------------------------------------- the command line

#: name -> (sensor, output extension, extra arguments); every scan also gets --threads 2
CLI_CASES = {
    "spin_noise_pcd": ("spin", "pcd", ["--seed", "3", "--fields", "range,primitive_id"]),
    "spin_ideal_world_npz": ("spin", "npz", ["--ideal", "--frame", "world", "--fields", "range,normal"]),
    "spin_noise_range_image_exr": ("spin", "exr", ["--seed", "2", "--fields", "intensity,range"]),
    "rosette_noise_npz": ("rosette", "npz", ["--seed", "5", "--fields", "range,incidence_deg"]),
    "raster_ideal_pcd": ("raster", "pcd", ["--ideal", "--reflectivity", "0.8"]),
    "cam_noise_exr": ("cam", "exr", ["--seed", "7", "--fields", "intensity,range,normal"]),
    "cam_ideal_world_pcd": ("cam", "pcd", ["--ideal", "--frame", "world", "--fields", "range"]),
}

CLI_DIGESTS = {
    "cam_ideal_world_pcd": "f250577335dab095575860a30887747ef7185363283d9d217b9a0a1812892e78",
    "cam_noise_exr": "cc96cc120ed63adea21a17b0cf1d3041cb22eac641c968913398c1e142f179ad",
    "raster_ideal_pcd": "7a4e2e00b823aefdd58efd2a931899374f2269a3d6d8504020e3d9082ae782d3",
    "rosette_noise_npz": "9eb8a6565d8144111ec0c5ecdc8ef52919c55ad96e6c52304fbf312a424d755d",
    "spin_ideal_world_npz": "94c4fd012890394736d5d871bb347b6fb212f3b80fde44ba49dbe81e89c86181",
    "spin_noise_pcd": "ee1fc2372705b35e053fc89b087d82f6c1290802eedea7b2e306510494c0ba88",
    "spin_noise_range_image_exr": "2b32fe303a773d19a1b15c7246be81f477370ec36636595262394403c4c26f93",
}


@pytest.mark.parametrize("name", sorted(CLI_CASES))
def test_cli_scan_reproduces_its_stored_digest(world, name, capsys):
    folder, obj, paths, origin = world
    sensor, extension, extra = CLI_CASES[name]
    out = folder / f"cli_{name}.{extension}"
    pose = ",".join(repr(v) for v in [*origin, *QUARTER])
    code = main(
        [
            "scan",
            "--scene",
            str(obj),
            "--sensor",
            str(paths[sensor]),
            "--pose",
            pose,
            "--out",
            str(out),
            "--threads",
            "2",
            *extra,
        ]
    )
    assert code == 0, capsys.readouterr().err
    assert file_digest(out) == CLI_DIGESTS[name]


# ---------------------------------------------------------------- a YAML job


def _trajectory(origin, end_s: float, count: int) -> list[dict]:
    """Driving +x at 8 m/s while turning left, ``count`` timed poses from 0 to ``end_s``."""
    poses = []
    for k in range(count):
        t = end_s * k / (count - 1)
        yaw = 0.9 * t
        poses.append(
            {
                "time_s": t,
                "position": [origin[0] + 8.0 * t, origin[1] + 0.5 * t, origin[2]],
                "orientation": [0.0, 0.0, float(np.sin(yaw / 2)), float(np.cos(yaw / 2))],
            }
        )
    return poses


def _jobs(folder: Path, paths: dict, origin: list[float]) -> dict[str, dict]:
    out = str(folder / "job_{sensor}_{frame}")
    return {
        "trajectory_noise": {
            "scene": "street.obj",
            "sensors": [
                {"sensor": paths["spin"].name, "output": out + ".pcd"},
                {"sensor": paths["rosette"].name, "output": out + ".npz"},
                {"sensor": paths["cam"].name, "output": out + ".exr"},
            ],
            "trajectory": {"poses": _trajectory(origin, 0.25, 6), "frame_period_s": 0.1, "max_frames": 2},
            "seed": 4,
            "fields": ["range"],
        },
        "poses_ideal_world": {
            "scene": "street.obj",
            "sensors": [
                {"sensor": paths["spin"].name, "output": out + ".npz"},
                {"sensor": paths["raster"].name, "output": out + ".pcd"},
                {"sensor": paths["cam"].name, "output": out + ".exr"},
            ],
            "poses": [origin, [*origin[:2], origin[2] + 0.5, *QUARTER]],
            "ideal": True,
            "frame": "world",
            "fields": ["range", "geometry_id"],
            "threads": 2,
        },
    }


#: job -> file name -> digest
JOB_DIGESTS: dict[str, dict[str, str]] = {
    "poses_ideal_world": {
        "job_cam_0.exr": "208b45c86cb31e4f09d39ab827a63736a0ba94e5bd049f79344d9496f82c241e",
        "job_cam_1.exr": "9210f909e8471e91f104dd2c291ac824bb1adaff455bd26b8ef594f19ad0f5cc",
        "job_raster_0.pcd": "bebe1c3df089986ccb6bf983bd9f21b6ba9d9fa607bcb35cc961fecd66e0921c",
        "job_raster_1.pcd": "c10a576576cce917411209f06810a5edf51df1725b4715c1a35906ca881e0cbb",
        "job_spin8_0.npz": "feaa0a809ee54de1e58aef784dbe8660b4c779c166d4b46da1b5d12412922b76",
        "job_spin8_1.npz": "3962e9f37b0b063bb61304f1c9bcaaf845456b9fb29eb4afa612f2e5720284cf",
    },
    "trajectory_noise": {
        "job_cam_0.exr": "5fcb98609ce1bebad56fbb9846c189edad19a7c60b7ccf3c73a5a52e20ffeecb",
        "job_cam_1.exr": "b00186df5c090d8b8dfc7523f5a7f8e8bd6c26c71dd94c74000442d159d3a83c",
        "job_rosette_0.npz": "83ee58f7fd1a0b26b4ef86df20d77c103c4092693193d72a23d3ca9de209514c",
        "job_rosette_1.npz": "0c2509118975813cd0cd79564927bd2cee0da0c725045f30e101b0774e0b7169",
        "job_spin8_0.pcd": "34dd9a029d454f199db0125acbf41794f3dcc06fd0cf0927d96daf327ca5c8fc",
        "job_spin8_1.pcd": "c9fb02f0d246ef424852bd0efa688bc813cb23861ad48d27212505547d55e030",
    },
}


@pytest.mark.parametrize("name", sorted(JOB_DIGESTS))
def test_job_reproduces_its_stored_digests(world, name, capsys):
    folder, _, paths, origin = world
    job = folder / f"{name}.yaml"
    job.write_text(yaml.safe_dump(_jobs(folder, paths, origin)[name]))
    for old in folder.glob("job_*"):
        old.unlink()
    code = main(["run", str(job), "--quiet"])
    assert code == 0, capsys.readouterr().err
    written = {path.name: file_digest(path) for path in sorted(folder.glob("job_*"))}
    assert written == JOB_DIGESTS[name]


# ---------------------------------------------------------------- HTTP


@pytest.fixture(scope="module")
def served(world, tmp_path_factory):
    _, obj, _, _ = world
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data"), threads=2))
    with make_client(app) as client:
        response = client.post("/v1/scenes", files={"file": ("street.obj", obj.read_bytes())})
        assert response.status_code == 201, response.text
        yield client, response.json()["id"]


#: name -> (route, request body without the scene); a body's "pose" or "trajectory" is filled in
HTTP_CASES = {
    "spin_noise_trajectory_frames": ("scan", dict(sensor=SPINNING, trajectory=0.25, seed=9, fields=["range"])),
    "spin_noise_pose_pcd": (
        "scan",
        dict(sensor=SPINNING, pose=True, seed=1, format="pcd", fields=["range", "primitive_id"]),
    ),
    "spin_ideal_pose_organized_world_npz": (
        "scan",
        dict(sensor=SPINNING, pose=True, ideal=True, format="npz", organized=True, frame="world"),
    ),
    "rosette_noise_pose_organized_pcd": (
        "scan",
        dict(sensor=ROSETTE, pose=True, seed=3, format="pcd", organized=True, fields=["range", "normal"]),
    ),
    "raster_noise_trajectory_npz": (
        "scan",
        dict(sensor=RASTER, trajectory=0.07, seed=5, format="npz", fields=["incidence_deg"]),
    ),
    "cam_noise_trajectory_frames": ("scan", dict(sensor=CAMERA, trajectory=0.1, seed=6, fields=["range"])),
    "cam_noise_pose_exr": ("depth", dict(sensor=CAMERA, pose=True, seed=2, fields=["intensity", "range"])),
    "spin_ideal_trajectory_range_image_exr": ("depth", dict(sensor=SPINNING, trajectory=0.15, ideal=True)),
    "spin_noise_pose_range_image_exr": ("depth", dict(sensor=SPINNING, pose=True, seed=8, fields=["range"])),
    # a preset by name, and a sweep of several blocks (more rays than the service's BLOCK_RAYS)
    "os1_128_noise_pose_frames": ("scan", dict(sensor="ouster_os1_128", pose=True, seed=10, fields=["range"])),
}

HTTP_DIGESTS = {
    "cam_noise_pose_exr": "28b56faf6c75d556deba1cfa31d8cb25bebd612af7593819daa49344ddca6576",
    "cam_noise_trajectory_frames": "8d5f0bcce8b08c5b7ee543161d193a466d2b1e13391dd3ab5fc20e5b68747952",
    "os1_128_noise_pose_frames": "d6469fe7b8a0e4eea2fad75020d366667b2276bd398fe46e88bd1c64aa206cd7",
    "raster_noise_trajectory_npz": "626a61b7c925a5f333ac69441cbbca0bb08d2292c1e9ba45eb4cbf2faad3a480",
    "rosette_noise_pose_organized_pcd": "dd8a196342b5615013f14f08f997e4423710961b7e4a5cf250bf8e6010b36a0d",
    "spin_ideal_pose_organized_world_npz": "245f97e9d71575bcf678a30d86693e6222ac4199370d5bbc56bdbe13aef612ee",
    "spin_ideal_trajectory_range_image_exr": "fc511eedfa43e95e296b40cb39bb9abcecd05d62a2db25d67483b78227f4764c",
    "spin_noise_pose_pcd": "d695f1cd113a919ead675e8d5f9f5169acab08e8948821561e59e2ebcf70de30",
    "spin_noise_pose_range_image_exr": "d7183df87d409d7aeb653e1748a0668ceca0e4306e1803cb2e9f0fc2270b17c7",
    "spin_noise_trajectory_frames": "ae2327ec3450df51168325986968474b3675102c6cf228cb6a4468bdc5d359a8",
}


@pytest.mark.parametrize("name", sorted(HTTP_CASES))
def test_http_scan_reproduces_its_stored_digest(world, served, name):
    _, _, _, origin = world
    client, scene = served
    route, body = HTTP_CASES[name]
    body = dict(body)
    if body.pop("pose", None):
        body["pose"] = {"position": origin, "orientation": QUARTER}
    if "trajectory" in body:
        body["trajectory"] = _trajectory(origin, body.pop("trajectory"), 4)
    response = client.post(f"/v1/scenes/{scene}/{route}", json=body)
    assert response.status_code == 200, response.text[:500]
    if body.get("format", "frames") == "frames" and route == "scan":
        assert frames_digest(response.content) == HTTP_DIGESTS[name]
    else:
        assert hashlib.sha256(response.content).hexdigest() == HTTP_DIGESTS[name]
