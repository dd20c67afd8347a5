"""POST /v1/scenes/{id}/scan and /depth against the app: frames, whole files, EXR, trajectories."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from api_support import assert_error, decode_frames, make_client, room_obj, upload, wall_obj

from sensorsim.api import Settings, create_app
from sensorsim.service import framing

ROOM = 10.0


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data")))
    with make_client(app) as client:
        room = upload(client, room_obj(ROOM)).json()["id"]
        wall = upload(client, wall_obj(3.0), "wall.obj").json()["id"]
        yield client, room, wall


def scan(client, scene, **body):
    if "trajectory" not in body:
        body.setdefault("pose", {"position": [0.0, 0.0, 0.0]})
    response = client.post(f"/v1/scenes/{scene}/scan", json=body)
    assert response.status_code == 200, response.text[:500]
    return response


def test_frames_stream_of_one_sweep(served):
    client, room, _ = served
    response = scan(client, room, sensor="velodyne_vlp16", fields=["range", "primitive_id"], ideal=True)
    assert response.headers["content-type"] == framing.MEDIA_TYPE
    header, sweeps, clouds, end, problem = decode_frames(response.content)
    assert problem is None and end is not None
    assert header["fields"][:6] == ["x", "y", "z", "intensity", "ring", "time"]
    assert "range" in header["fields"] and "primitive_id" in header["fields"]
    assert header["shape"] == [16, 1800] and header["sweeps"] == 1
    (cloud,) = clouds
    # inside a closed room every beam returns, within the VLP-16's 100 m
    assert cloud.shape[0] == 16 * 1800 == end["points"] == end["rays"]
    assert set(np.unique(cloud["ring"])) == set(range(16))
    assert float(cloud["time"].min()) >= 0.0 and float(cloud["time"].max()) < 0.1
    # points lie on the walls: the largest coordinate magnitude is the room's half size
    xyz = np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=1).astype(np.float64)
    np.testing.assert_allclose(np.abs(xyz).max(axis=1), ROOM, rtol=1e-5)
    np.testing.assert_allclose(np.linalg.norm(xyz, axis=1), cloud["range"], rtol=1e-5)
    assert (cloud["primitive_id"] >= 0).all() and (cloud["primitive_id"] < 12).all()
    # several data frames: the body is produced block by block
    kinds = [kind for kind, _ in framing.read_frames(io.BytesIO(response.content))]
    assert kinds[0] == framing.HEADER and kinds[1] == framing.SWEEP and kinds[-1] == framing.END
    assert kinds.count(framing.DATA) >= 1


def test_world_frame_and_pose(served):
    client, room, _ = served
    # turned 90 degrees about z and raised 1 m: sensor-frame and world-frame points differ by the pose
    q = [0.0, 0.0, np.sin(np.pi / 4), np.cos(np.pi / 4)]
    pose = {"position": [1.0, 2.0, 1.0], "orientation": q}
    _, _, (sensor_cloud,), _, _ = decode_frames(
        scan(client, room, sensor="velodyne_vlp16", pose=pose, ideal=True).content
    )
    _, _, (world_cloud,), _, _ = decode_frames(
        scan(client, room, sensor="velodyne_vlp16", pose=pose, frame="world", ideal=True).content
    )
    assert world_cloud.dtype["x"] == np.float64
    assert np.array_equal(sensor_cloud["ring"], world_cloud["ring"])
    # body x maps to world y after the turn: world = R p + t
    np.testing.assert_allclose(world_cloud["x"], 1.0 - sensor_cloud["y"], atol=2e-4)
    np.testing.assert_allclose(world_cloud["y"], 2.0 + sensor_cloud["x"], atol=2e-4)
    np.testing.assert_allclose(world_cloud["z"], 1.0 + sensor_cloud["z"], atol=2e-4)


def test_a_quaternion_of_any_finite_scale_is_normalised(served):
    client, room, _ = served
    clouds = []
    for q in ([0.0, 0.0, 1.0, 1.0], [0.0, 0.0, 1e200, 1e200], [0.0, 0.0, 1e-8, 1e-8]):
        pose = {"position": [1.0, 2.0, 1.0], "orientation": q}
        _, (sweep,), (cloud,), _, _ = decode_frames(
            scan(client, room, sensor="velodyne_vlp16", pose=pose, frame="world", ideal=True).content
        )
        clouds.append((sweep["orientation"], np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=1)))
    for orientation, xyz in clouds[1:]:
        np.testing.assert_allclose(orientation, clouds[0][0], rtol=1e-12)
        np.testing.assert_allclose(xyz, clouds[0][1], atol=1e-9)


def test_trajectory_streams_one_sweep_after_another(served):
    client, room, _ = served
    trajectory = [{"position": [0.1 * i, 0.0, 0.0], "time_s": 0.1 * i} for i in range(6)]
    header, sweeps, clouds, end, _ = decode_frames(
        scan(client, room, sensor="velodyne_vlp16", trajectory=trajectory).content
    )
    assert header["sweeps"] == 5 == len(sweeps) == len(clouds) == end["sweeps"]
    assert [s["sweep"] for s in sweeps] == list(range(5))
    np.testing.assert_allclose([s["scan_start_s"] for s in sweeps], [0.0, 0.1, 0.2, 0.3, 0.4], atol=1e-9)
    np.testing.assert_allclose([s["position"][0] for s in sweeps], [0.0, 0.1, 0.2, 0.3, 0.4], atol=1e-9)
    assert all(c.shape[0] == 16 * 1800 for c in clouds)


@pytest.mark.parametrize("organized", [False, True])
def test_pcd_reads_back_with_pypcd4(served, organized):
    pypcd4 = pytest.importorskip("pypcd4")
    client, _, wall = served
    # the wall covers only the forward half of the view: misses exist
    response = scan(client, wall, sensor="velodyne_vlp16", format="pcd", organized=organized, ideal=True)
    assert response.headers["content-disposition"].endswith('filename="scan.pcd"')
    cloud = pypcd4.PointCloud.from_fileobj(io.BytesIO(response.content))
    assert {"x", "y", "z", "intensity", "ring", "time"} <= set(cloud.fields)
    points = cloud.numpy(("x", "y", "z"))
    if organized:
        assert points.shape[0] == 16 * 1800 and np.isnan(points[:, 0]).any()
    else:
        assert 0 < points.shape[0] < 16 * 1800 and not np.isnan(points).any()
        np.testing.assert_allclose(points[:, 0], 3.0, atol=1e-4)


def test_every_format_reports_the_same_noisy_returns(served):
    # frames measure each block as it is cast; PCD without misses casts and gates the whole sweep
    # first (for the count in its header), then makes the records; organized PCD keeps every ray
    client, _, wall = served
    body = dict(sensor="velodyne_vlp16", seed=5, fields=["range"])
    _, _, (streamed,), _, _ = decode_frames(scan(client, wall, **body).content)
    whole = np.load(io.BytesIO(scan(client, wall, format="npy", **body).content))
    organized = np.load(io.BytesIO(scan(client, wall, format="npy", organized=True, **body).content))
    assert 0 < streamed.shape[0] < 16 * 1800
    assert whole.tobytes() == streamed.tobytes()
    returned = organized[~np.isnan(organized["x"])]
    assert returned.tobytes() == streamed.tobytes()


def test_organized_header_leaves_before_any_ray_is_cast_and_plain_after_every_block(tmp_path):
    from sensorsim.geometry.scene import Scene
    from sensorsim.sensors import Pose
    from sensorsim.service import scans, sensors

    vertices = np.array([[3.0, -50.0, -50.0], [3.0, 50.0, -50.0], [3.0, 0.0, 50.0]])
    scene = Scene(vertices, np.array([[0, 1, 2]]))
    casts = []

    class Counting:
        def cast_rays(self, *args, **kwargs):
            casts.append(1)
            return scene.cast_rays(*args, **kwargs)

    config = sensors.resolve("ouster_os1_128")
    blocks = -(-config.ray_count // scans.BLOCK_RAYS)

    def chunks(organized):
        plan = scans.ScanPlan(
            scene=Counting(),
            config=config,
            sensor_name="ouster_os1_128",
            sweeps=[scans.Sweep(0, 0.0, Pose())],
            dtype=scans.cloud_dtype_for(None, "sensor"),
            fields=None,
            format="pcd",
            frame="sensor",
            organized=organized,
            ideal=False,
            seed=3,
            rays_per_sweep=config.ray_count,
            limits=scans.Limits(10**9, 60.0, 1),
        )
        return scans.scan_chunks(plan)

    casts.clear()
    stream = chunks(True)
    assert next(stream).startswith(b"# .PCD") and not casts
    assert sum(len(chunk) for chunk in stream) > 0 and len(casts) == blocks
    casts.clear()
    stream = chunks(False)
    header = next(stream)
    assert header.startswith(b"# .PCD") and len(casts) == blocks
    declared = int(next(line for line in header.decode().splitlines() if line.startswith("POINTS")).split()[1])
    body = b"".join(stream)
    assert 0 < declared < config.ray_count and len(body) == declared * scans.cloud_dtype_for(None, "sensor").itemsize


@pytest.mark.parametrize("fmt", ["ply", "npy", "npz", "las"])
def test_other_file_formats(served, fmt):
    client, room, _ = served
    response = scan(client, room, sensor="velodyne_vlp16", format=fmt)
    data = response.content
    if fmt == "ply":
        plyfile = pytest.importorskip("plyfile")
        vertices = plyfile.PlyData.read(io.BytesIO(data))["vertex"]
        assert vertices.count == 16 * 1800
    elif fmt == "npy":
        assert np.load(io.BytesIO(data)).shape == (16 * 1800,)
    elif fmt == "npz":
        with np.load(io.BytesIO(data)) as archive:
            assert any(archive[name].shape == (16 * 1800,) for name in archive.files)
    else:
        laspy = pytest.importorskip("laspy")
        assert len(laspy.read(io.BytesIO(data)).points) == 16 * 1800


def test_depth_exr_of_a_wall(served):
    OpenEXR = pytest.importorskip("OpenEXR")
    client, _, wall = served
    response = client.post(
        f"/v1/scenes/{wall}/depth", json={"sensor": "realsense_d435", "pose": {"position": [0, 0, 0]}, "ideal": True}
    )
    assert response.status_code == 200, response.text[:300]
    assert response.headers["content-type"] == "image/x-exr"
    with OpenEXR.File(io.BytesIO(response.content)) as exr:
        z = np.array(exr.channels()["Z"].pixels)
        header = set(exr.header())
    sensor = client.get("/v1/sensors/realsense_d435").json()
    assert z.shape == tuple(sensor["shape"])
    np.testing.assert_allclose(z, 3.0, atol=1e-4)  # z-depth, not range along the ray
    assert {"fx", "fy", "cx", "cy", "position", "orientation_xyzw"} <= header


def test_range_image_of_a_lidar(served):
    OpenEXR = pytest.importorskip("OpenEXR")
    client, room, _ = served
    response = client.post(
        f"/v1/scenes/{room}/depth",
        json={"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0]}, "ideal": True, "fields": ["geometry_id"]},
    )
    assert response.status_code == 200
    with OpenEXR.File(io.BytesIO(response.content)) as exr:
        z = np.array(exr.channels()["Z"].pixels)
        geometry = np.array(exr.channels()["geometry_id"].pixels)
    assert z.shape == (16, 1800) and geometry.shape == (16, 1800) and (geometry == 0).all()
    assert np.isfinite(z).all() and float(z.min()) >= ROOM - 1e-3


def test_inline_sensor_config(served):
    client, room, _ = served
    config = client.get("/v1/sensors/velodyne_vlp16").json()["config"]
    config["columns_per_rotation"] = 360
    _, _, (cloud,), end, _ = decode_frames(scan(client, room, sensor=config).content)
    assert cloud.shape[0] == 16 * 360 == end["rays"]


def test_a_long_rosette_streams_in_blocks_of_at_most_block_rays(served):
    # a rosette is one row: a row longer than a block is cut, not sent whole
    from sensorsim.service.scans import BLOCK_RAYS

    client, room, _ = served
    config = client.get("/v1/sensors/livox_mid40").json()["config"]
    config["pattern"]["points_per_second"] = 1.5e6  # 150,000 rays in its 0.1 s
    body = scan(client, room, sensor=config, ideal=True).content
    sizes = [len(payload) for kind, payload in framing.read_frames(io.BytesIO(body)) if kind == framing.DATA]
    _, _, (cloud,), end, _ = decode_frames(body)
    assert end["rays"] == 150_000 == cloud.shape[0]
    assert len(sizes) == -(-150_000 // BLOCK_RAYS) and max(sizes) <= BLOCK_RAYS * cloud.dtype.itemsize


def test_scan_with_an_evicted_scene_rebuilds_it(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path, scene_cache_size=0))) as client:
        room = upload(client, room_obj()).json()["id"]
        assert len(client.app.state.store.cache) == 0
        _, _, (cloud,), _, _ = decode_frames(scan(client, room, sensor="velodyne_vlp16").content)
        assert cloud.shape[0] == 16 * 1800


def test_time_limit_ends_the_stream_with_an_error_frame(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path, request_timeout_s=1e-6))) as client:
        room = upload(client, room_obj()).json()["id"]
        header, _, _, end, problem = decode_frames(scan(client, room, sensor="velodyne_vlp16").content)
        assert header is not None and end is None
        assert problem["error"] == "timeout" and problem["field"] == "request"
        assert json.loads(json.dumps(problem))  # plain JSON


@pytest.mark.parametrize(
    "fmt, organized", [("pcd", False), ("pcd", True), ("ply", False), ("npy", False), ("las", False)]
)
def test_time_limit_of_a_whole_file_format_is_a_json_error(tmp_path, fmt, organized):
    # these formats check the time limit (and most cast the sweep) before their first byte: the status can still say so
    with make_client(create_app(Settings(data_dir=tmp_path, request_timeout_s=1e-6))) as client:
        room = upload(client, room_obj()).json()["id"]
        response = client.post(
            f"/v1/scenes/{room}/scan",
            json={
                "sensor": "velodyne_vlp16",
                "pose": {"position": [0.0, 0.0, 0.0]},
                "format": fmt,
                "organized": organized,
            },
        )
        assert_error(response, 504, field="request", error="timeout")
        assert client.get("/healthz").status_code == 200


def test_noise_is_seeded_and_ideal_turns_it_off(served):
    client, room, _ = served
    one = scan(client, room, sensor="velodyne_vlp16", seed=7, fields=["range"]).content
    two = scan(client, room, sensor="velodyne_vlp16", seed=7, fields=["range"]).content
    other = scan(client, room, sensor="velodyne_vlp16", seed=8, fields=["range"]).content
    exact = scan(client, room, sensor="velodyne_vlp16", ideal=True, fields=["range"]).content
    _, _, (noisy,), _, _ = decode_frames(one)
    _, _, (again,), _, _ = decode_frames(two)
    _, _, (different,), _, _ = decode_frames(other)
    assert noisy.tobytes() == again.tobytes() and noisy.tobytes() != different.tobytes()
    _, _, (ideal,), _, _ = decode_frames(exact)
    xyz = np.stack([ideal["x"], ideal["y"], ideal["z"]], axis=1).astype(np.float64)
    np.testing.assert_allclose(np.abs(xyz).max(axis=1), ROOM, rtol=1e-5)
    sigma = client.get("/v1/sensors/velodyne_vlp16").json()["config"]["range_noise_sigma_m"]
    assert sigma > 0
    error = noisy["range"].astype(np.float64) - ideal["range"]
    assert abs(error.std() - sigma) < 0.1 * sigma


def test_unknown_depth_channel(served):
    client, room, _ = served
    response = client.post(
        f"/v1/scenes/{room}/depth",
        json={"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0]}, "fields": ["colour"]},
    )
    assert response.status_code == 422 and response.json()["field"] == "fields[0]"
