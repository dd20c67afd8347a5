"""Explained points (issue 14, part 5), range images with physics on, and the service's ray limit
counting footprint sub-rays. A beam's reason is told from the scene: a near wall (a point, or lost
to dropout), a wall beyond the range limit, the open sky, a weak wall below detection.
"""

from __future__ import annotations

import io
import json
import math

import numpy as np
import pytest
import yaml
from api_support import assert_error, make_client, upload, wall_obj

from sensorsim import Scene
from sensorsim.api import Settings, create_app
from sensorsim.cli import main
from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.detection import DetectionModel
from sensorsim.sensors.explain import REASON_NAMES, Reason, reason_counts
from sensorsim.sensors.scan import scan
from sensorsim.service import framing


def quad(x: float, y0: float, y1: float, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    vertices = np.array([[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]], dtype=float)
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def raster_config(columns: int = 90, **fields) -> object:
    """A flash raster, 1 row over 90 degrees of azimuth (+45 .. -45, column 0 on the +y side)."""
    data = dict(
        type="pattern_lidar",
        name="raster",
        scan_duration_s=0.0,
        range_min_m=0.5,
        range_max_m=50.0,
        pattern=dict(kind="raster", h_fov_deg=90.0, v_fov_deg=1.0, rows=1, columns=columns),
    )
    data.update(fields)
    return load_sensor(data)


@pytest.fixture(scope="module")
def three_ways():
    """Left (+y): a wall at 20 m; middle: open sky; right (-y): a wall at 80 m, beyond range_max_m."""
    near = quad(20.0, 2.0, 40.0, -5.0, 5.0)  # azimuth about 5.7 .. 63 deg
    far = quad(80.0, -200.0, -10.0, -20.0, 20.0)  # azimuth about -68 .. -7 deg
    return Scene.from_meshes([near, far])


def test_thin_beams_are_explained_and_the_points_are_those_of_an_unexplained_scan(three_ways):
    config = raster_config(dropout_probability=0.3, range_noise_sigma_m=0.01)
    azimuth = 45.0 - (np.arange(90) + 0.5)  # the grid cells' centres, 1 degree apart
    cloud = scan(three_ways, config, Pose(), seed=4, explain=True).cloud
    reason = cloud["reason"]
    assert cloud.shape[0] == 90  # organized: every beam
    near = azimuth > 6.0
    assert set(reason[near]) == {Reason.RETURN, Reason.DROPOUT}
    assert 0.15 < np.mean(reason[near] == Reason.DROPOUT) < 0.45
    sky = (azimuth < 5.0) & (azimuth > -6.5)
    assert np.all(reason[sky] == Reason.NO_HIT) and np.all(np.isnan(cloud["range_true"][sky]))
    far = azimuth < -8.0
    assert np.all(reason[far] == Reason.OUT_OF_RANGE)
    expected = 80.0 / np.cos(np.radians(azimuth[far]))
    assert cloud["range_true"][far] == pytest.approx(expected, rel=1e-5)  # the surface beyond the limit
    lost = reason != Reason.RETURN
    assert np.all(np.isnan(cloud["x"][lost])) and np.all(np.isfinite(cloud["x"][~lost]))
    assert np.all(cloud["sigma_m"][reason == Reason.RETURN] == pytest.approx(0.01))
    # explaining changes no point: the same seed gives the same records as an organized scan
    plain = scan(three_ways, config, Pose(), seed=4, organized=True, fields=["range"]).cloud
    for name in plain.dtype.names:
        assert np.array_equal(plain[name], cloud[name], equal_nan=True), name


def test_a_weak_wall_is_below_detection_with_its_snr():
    # OS1 calibration (10 % at 40 m): a 10 % wall at 60 m has SNR 5.0006 (40/60)^2 = 2.2225 and
    # P_d = Phi(2.2225 - 3.719) = 0.067 (physics note 2.3)
    physics = dict(detection=dict(range_m=40.0, reflectivity=0.1))
    config = raster_config(columns=400, physics=physics, range_max_m=200.0)
    config = load_sensor(
        {**config.model_dump(), "pattern": dict(kind="raster", h_fov_deg=2.0, v_fov_deg=2.0, rows=20, columns=20)}
    )
    scene = Scene(*quad(60.0, -30.0, 30.0, -30.0, 30.0))
    cloud = scan(scene, config, Pose(), seed=2, explain=True, reflectivity=0.1).cloud
    reason = cloud["reason"]
    assert set(reason) <= {Reason.RETURN, Reason.BELOW_DETECTION}
    assert np.mean(reason == Reason.RETURN) == pytest.approx(0.067, abs=0.04)
    lost = reason == Reason.BELOW_DETECTION
    model = DetectionModel.from_config(config.physics.detection)
    distance = cloud["range_true"][lost].astype(np.float64)
    expected_snr = model.snr(0.1 * (60.0 / distance) / distance**2)  # rho cos(theta) / R^2, a head-on wall at 60 m
    assert cloud["snr"][lost] == pytest.approx(expected_snr, rel=1e-4)
    assert np.mean(cloud["snr"][lost]) == pytest.approx(2.2225, rel=0.01)
    assert np.all((distance >= 60.0) & (distance < 60.0 / math.cos(math.radians(1.5))))
    assert np.all(cloud["surface_reflectivity"][lost] == pytest.approx(0.1))


def test_dual_mode_beams_with_one_echo_explain_their_second_record(three_ways):
    physics = dict(divergence_mrad=3.0, subrays=7, return_mode="dual", dual="strongest_last")
    config = raster_config(physics=physics)
    cloud = scan(three_ways, config, Pose(), seed=0, explain=True).cloud
    assert cloud.shape[0] == 180  # two records a beam
    pairs = cloud["reason"].reshape(90, 2)
    single = pairs[:, 0] == Reason.RETURN
    assert single.any() and np.all(pairs[single, 1] == Reason.NO_FURTHER_ECHO)
    assert np.all(pairs[~single, 0] == pairs[~single, 1])  # a beam without a point: one reason twice
    counts = reason_counts(cloud["reason"], 2)
    assert set(counts) == set(REASON_NAMES.values()) and sum(counts.values()) == 90
    assert counts["return"] == int(single.sum()) and counts["no_further_echo"] == 0


def test_cli_explain_prints_the_reasons_and_refuses_a_file_without_nan(tmp_path, capsys):
    wall = tmp_path / "wall.obj"
    wall.write_bytes(wall_obj(20.0, half=10.0))
    out = tmp_path / "explained.npy"
    args = ["scan", "--scene", str(wall), "--sensor", "velodyne_vlp16", "--pose", "0,0,0", "--explain"]
    assert main([*args, "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    cloud = np.load(out)
    assert cloud.shape[0] == 16 * 1800 and "reason" in cloud.dtype.names
    counts = reason_counts(cloud["reason"], 1)
    line = next(text for text in printed.splitlines() if text.startswith("explain:"))
    assert f"return {counts['return']:,}" in line and f"no_hit {counts['no_hit']:,}" in line
    assert counts["return"] > 0 and counts["no_hit"] > 0
    for bad in ("a.las", "a.exr"):
        assert main([*args, "--out", str(tmp_path / bad)]) == 2
        assert "--explain" in capsys.readouterr().err


def test_http_frames_carry_the_reasons_and_count_them_at_the_end(tmp_path):
    app = create_app(Settings(data_dir=tmp_path / "data"))
    with make_client(app) as client:
        wall = upload(client, wall_obj(20.0, half=10.0), "wall.obj").json()["id"]
        request = dict(sensor="velodyne_vlp16", pose={"position": [0, 0, 0]}, seed=1, explain=True)
        response = client.post(f"/v1/scenes/{wall}/scan", json=request)
        assert response.status_code == 200, response.text[:300]
        frames = list(framing.read_frames(io.BytesIO(response.content)))
        header = json.loads(frames[0][1])
        assert header["explain"] and header["organized"] and "reason" in header["fields"]
        dtype = np.dtype([tuple(item) for item in header["dtype"]])
        records = np.frombuffer(b"".join(p for kind, p in frames if kind == framing.DATA), dtype=dtype)
        end = json.loads(frames[-1][1])
        assert frames[-1][0] == framing.END and end["reasons"] == reason_counts(records["reason"], 1)
        assert records.shape[0] == 16 * 1800 and end["reasons"]["return"] > 0
        body = assert_error(client.post(f"/v1/scenes/{wall}/scan", json={**request, "format": "las"}), 422)
        assert body["field"] == "organized"


def test_range_image_with_physics_holds_each_beams_nearest_point():
    # a half-plane at 20 m over a wall at 25 m: dual beams at the edge hold both; the image the nearest
    near = quad(20.0, 0.0, 20.0, -20.0, 20.0)
    far = quad(25.0, -30.0, 30.0, -30.0, 30.0)
    scene = Scene.from_meshes([near, far])
    physics = dict(
        divergence_mrad={"horizontal": 3.0, "vertical": 1.5}, subrays=19, return_mode="dual", dual="strongest_last"
    )
    config = load_sensor(
        dict(
            type="pattern_lidar",
            name="edge",
            scan_duration_s=0.0,
            range_min_m=0.5,
            range_max_m=100.0,
            pattern=dict(kind="raster", h_fov_deg=0.6, v_fov_deg=0.2, rows=3, columns=301),
            physics=physics,
        )
    )
    result = scan(
        scene, config, Pose(), seed=0, organized=True, products=("cloud", "image"), fields=["range", "intensity"]
    )
    pairs = result.cloud["range"].reshape(-1, 2)
    assert np.any(np.isfinite(pairs[:, 1]))  # some beams gave two points
    image = result.image.values.reshape(-1)
    assert np.array_equal(image, pairs[:, 0], equal_nan=True)
    assert np.array_equal(
        result.image.channels["intensity"].reshape(-1), result.cloud["intensity"].reshape(-1, 2)[:, 0]
    )
    # and the image alone is the same image
    alone = scan(scene, config, Pose(), seed=0, products=("image",)).image
    assert np.array_equal(alone.values, result.image.values, equal_nan=True)
    with pytest.raises(InvalidInputError) as error:
        scan(scene, config, Pose(), seed=0, products=("image",), explain=True)
    assert error.value.field == "explain"


def test_the_service_counts_footprint_subrays_against_the_ray_limit(tmp_path):
    # the VLP-16's 28,800 beams with 19 sub-rays are 547,200 rays: over a limit of 100,000, ideal not
    sensor = load_sensor("velodyne_vlp16").model_dump()
    sensor["physics"]["enabled"] = True
    app = create_app(Settings(data_dir=tmp_path / "data", max_rays_per_request=100_000))
    with make_client(app) as client:
        wall = upload(client, wall_obj(5.0), "wall.obj").json()["id"]
        request = dict(sensor=sensor, pose={"position": [0, 0, 0]}, seed=0, format="npy")
        body = assert_error(client.post(f"/v1/scenes/{wall}/scan", json=request), 413)
        assert "547200" in body["detail"] and "sub-rays" in body["detail"]
        response = client.post(f"/v1/scenes/{wall}/scan", json={**request, "ideal": True})
        assert response.status_code == 200, response.text[:300]
        assert np.load(io.BytesIO(response.content)).shape[0] > 1000
        depth = dict(sensor=sensor, pose={"position": [0, 0, 0]}, seed=0)
        body = assert_error(client.post(f"/v1/scenes/{wall}/depth", json=depth), 413)
        assert "547200" in body["detail"]


def test_a_job_explains_its_frames_and_refuses_a_format_without_nan(tmp_path, capsys):
    (tmp_path / "wall.obj").write_bytes(wall_obj(20.0, half=10.0))
    out = tmp_path / "frame_{frame}.npy"
    job = dict(scene="wall.obj", sensors=["velodyne_vlp16"], poses=[[0, 0, 0]], output=str(out), explain=True)
    path = tmp_path / "job.yaml"
    path.write_text(yaml.safe_dump(job))
    assert main(["run", str(path), "--quiet"]) == 0
    cloud = np.load(tmp_path / "frame_0.npy")
    assert cloud.shape[0] == 16 * 1800
    counts = reason_counts(cloud["reason"], 1)
    assert counts["return"] > 0 and counts["no_hit"] > 0 and counts["return"] + counts["no_hit"] == 16 * 1800
    path.write_text(yaml.safe_dump({**job, "output": str(tmp_path / "frame_{frame}.las")}))
    assert main(["run", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "explain" in err and ".las" in err
