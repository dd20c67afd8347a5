"""A LiDAR's physics (issue 14, parts 1-3): the footprint's sub-rays, echoes and return modes,
and the detection model from the laser radar equation, against the published figures gathered
in the shared physics note (each test names its source). Physics off must leave every scan as
it was: tests/test_scan_hashes.py pins those bytes, and one test here checks that ``ideal``
with physics on gives the exact geometric answer, byte for byte.
"""

from __future__ import annotations

import hashlib
import io
import math

import numpy as np
import pytest
import yaml
from api_support import assert_error, make_client, upload, wall_obj

from sensorsim import Scene
from sensorsim.api import Settings, create_app
from sensorsim.cli import main
from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, load_sensor, make_beams
from sensorsim.sensors.detection import DetectionModel, RangeSigma
from sensorsim.sensors.footprint import footprint_diameter_m, ring_sizes, subray_directions, subray_layout
from sensorsim.sensors.measure import measure
from sensorsim.sensors.scan import scan, scan_blocks

OS1_SIGMA_TABLE = [[12.0, 0.10], [100.0, 0.03], [250.0, 0.015]]


def quad(x: float, y0: float, y1: float, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    """A rectangle in the plane x = ``x`` (two triangles)."""
    vertices = np.array([[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]], dtype=float)
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def with_physics(preset: str, **physics) -> object:
    """The preset with its physics block turned on (and any of its keys replaced)."""
    data = load_sensor(preset).model_dump()
    data["physics"] = {**(data["physics"] or {}), "enabled": True, **physics}
    return load_sensor(data)


# ---------------------------------------------------------------- footprint


def test_subray_rings_follow_helios_counts_and_share_the_energy():
    # HELIOS++ ScanningDevice::prepareSimulation: ring k has floor(2 pi k) sub-rays, 1 at k = 0,
    # so Q = 1..5 rings give 1, 7, 19, 37, 62 (physics note 1.2, check T-BD1).
    assert [sum(ring_sizes(q)) for q in range(1, 6)] == [1, 7, 19, 37, 62]
    offsets, weights = subray_layout(19, 3.0e-3, 1.5e-3)
    assert offsets.shape == (19, 2) and weights.shape == (19,)
    assert weights.sum() == pytest.approx(1.0, abs=1e-15)
    assert np.all(offsets[0] == 0.0)
    # rings at 0, 1/2 and 1 of the half-divergence: the outer ring on the 1/e^2 edge (as RGL)
    assert np.max(np.abs(offsets[:, 0])) == pytest.approx(1.5e-3, rel=1e-12)
    assert np.max(np.abs(offsets[:, 1])) == pytest.approx(0.75e-3, rel=1e-3)
    # a Gaussian beam: the axis sub-ray carries the most energy
    assert weights[0] == weights.max()


def test_footprint_at_20_m_from_the_vlp16_divergence():
    # Physics note 1.1 / 1.4: D(R) = D0 + 2 R tan(theta / 2); VLP-16 3.0 x 1.5 mrad (RGL's
    # multi-return test constants): the outer ring at 20 m is 30.0 mm x 15.0 mm in radius.
    assert footprint_diameter_m(20.0, 3.0e-3) == pytest.approx(0.060, abs=1e-7)
    assert footprint_diameter_m(100.0, 3.0e-3) == pytest.approx(0.300, abs=1e-6)
    vertices, faces = quad(20.0, -5.0, 5.0, -5.0, 5.0)
    scene = Scene(vertices, faces)
    offsets, _ = subray_layout(19, 3.0e-3, 1.5e-3)
    directions = subray_directions(np.array([[1.0, 0.0, 0.0]]), np.array([0.0, 0.0, 1.0]), offsets)
    hits = scene.cast_rays(np.zeros_like(directions), directions)
    points = directions * hits.t_hit[:, None].astype(np.float64)
    assert np.all(np.isfinite(hits.t_hit))
    half_width = 0.5 * (points[:, 1].max() - points[:, 1].min())
    half_height = 0.5 * (points[:, 2].max() - points[:, 2].min())
    assert half_width == pytest.approx(20.0 * math.tan(1.5e-3), abs=2e-5)  # 30.0 mm
    assert half_height == pytest.approx(20.0 * math.tan(0.75e-3), rel=2e-2)  # 15.0 mm (19 points on the ellipse)


# ---------------------------------------------------------------- detection model


def test_os1_calibration_reproduces_the_note_figures():
    # Physics note 2.2-2.3 (derived from the OS1 datasheet: 10 % at 40 m, P_fa 1e-4, P_d 0.9):
    # k = 3.7190, SNR_ref = 5.0006; 80 % reaches R90 = 113.1 m; P_d of 10 % at 45/50/60 m is
    # 0.592/0.302/0.067; 10 % at 60 degrees (cos 0.5): R90 = 28.3 m.
    model = DetectionModel.from_config(load_sensor("ouster_os1_64").physics.detection)
    assert model.threshold == pytest.approx(3.7190, abs=1e-4)
    assert model.snr_ref == pytest.approx(5.0006, abs=1e-4)
    assert model.range_at(0.8, 0.9) == pytest.approx(113.1, abs=0.05)
    assert model.range_at(0.1, 0.9, cosine=0.5) == pytest.approx(28.3, abs=0.05)
    power = 0.1 / np.array([45.0, 50.0, 60.0]) ** 2
    assert model.probability(model.snr(power)) == pytest.approx([0.592, 0.302, 0.067], abs=1e-3)
    # Livox Mid-40 calibrated at 10 % @ 90 m: 127.3 m at 20 % (manual 130 m), 254.6 m at 80 % (260 m)
    livox = DetectionModel.from_config(load_sensor("livox_mid40").physics.detection)
    assert livox.range_at(0.2, 0.9) == pytest.approx(127.3, abs=0.05)
    assert livox.range_at(0.8, 0.9) == pytest.approx(254.6, abs=0.05)


def test_range_sigma_follows_the_os1_table():
    # OS1 Gen1 datasheet repeatability (physics note 2.2 step 3, check 2b and T-SIG): SNR 12 ->
    # 0.10 m, 100 -> 0.03 m, >= 250 -> 0.015 m; log-log between, slope -0.568 below 12.
    sigma = RangeSigma(snr=(12.0, 100.0, 250.0), sigma_m=(0.10, 0.03, 0.015))
    assert sigma(np.array([12.0, 100.0, 250.0, 300.0, 1e6])) == pytest.approx([0.10, 0.03, 0.015, 0.015, 0.015])
    slope = math.log(0.03 / 0.10) / math.log(100.0 / 12.0)
    assert slope == pytest.approx(-0.568, abs=1e-3)
    assert sigma(np.array([6.0]))[0] == pytest.approx(0.10 * 2.0**-slope, rel=1e-12)
    assert np.all(np.diff(sigma(np.geomspace(1.0, 1000.0, 50))) <= 0.0)  # sigma falls as SNR grows


def _wall_share(config, distance: float, reflectivity: float, seeds: range) -> float:
    """Share of the beams aimed at the inner part of a head-on square wall (+-5 deg) that are detected."""
    half = distance * math.tan(math.radians(5.0))
    vertices, faces = quad(distance, -half, half, -half, half)
    scene = Scene(vertices, faces)
    pose = Pose([0.0, 0.0, 0.0])
    exact = scan(scene, config, pose, ideal=True, organized=True).cloud
    inner = (np.abs(exact["y"]) < 0.8 * half) & (np.abs(exact["z"]) < 0.8 * half)
    assert inner.sum() > 100
    detected = 0
    for seed in seeds:
        cloud = scan(scene, config, pose, seed=seed, organized=True, reflectivity=reflectivity).cloud
        detected += int(np.count_nonzero(np.isfinite(cloud["x"][inner])))
    return detected / (inner.sum() * len(seeds))


@pytest.mark.parametrize(
    "reflectivity, inside_m, at_m, beyond_m",
    [
        # OS1 datasheet: 40 m at 10 %. Note 2.3: P_d(10 %, 60 m) = 0.067.
        (0.1, 30.0, 40.0, 60.0),
        # 80 %: R90 = 113.1 m from the same calibration (note 2.3); P_d at 170 m = Phi(40 (40/170)^2 - 3.719) = 0.066.
        (0.8, 90.0, 113.1, 170.0),
    ],
)
def test_a_head_on_wall_is_detected_inside_the_datasheet_range_and_lost_beyond(reflectivity, inside_m, at_m, beyond_m):
    # The OS1-64 preset's own physics (19 sub-rays, its datasheet calibration), at 512 columns (a
    # datasheet mode) to keep the test short, and the range gate opened to 250 m so that the
    # detection model, not range_max_m, is what loses the far wall.
    data = with_physics("ouster_os1_64").model_dump()
    data.update(columns_per_rotation=512, range_max_m=250.0)
    config = load_sensor(data)
    assert _wall_share(config, inside_m, reflectivity, range(2)) >= 0.9
    assert _wall_share(config, beyond_m, reflectivity, range(4)) <= 0.1
    # at the calibration point itself: P_d = 0.9 (measured 0.903 over ~1100 beams; the inner
    # beams are up to 5.7 deg off axis, which costs 1 % of the SNR)
    assert _wall_share(config, at_m, reflectivity, range(4)) == pytest.approx(0.90, abs=0.03)


@pytest.mark.parametrize("snr, expected_sigma_m", [(12.0, 0.100), (100.0, 0.030), (300.0, 0.015)])
def test_range_noise_sigma_against_snr(snr, expected_sigma_m):
    # T-SIG of the physics note: the sample sigma of the range is the OS1 table's at that SNR
    # (0.100 / 0.030 / 0.015 m). A raster of 60 x 60 beams in 1 x 1 deg, calibrated as the OS1
    # (10 % at 40 m), without quantisation, sees an 80 % wall at the range that gives that SNR:
    # SNR = 5.0006 * 8 * (40 / R)^2.
    config = load_sensor(
        dict(
            type="pattern_lidar",
            name="raster_os1",
            scan_duration_s=0.0,
            range_min_m=0.5,
            range_max_m=200.0,
            pattern=dict(kind="raster", h_fov_deg=1.0, v_fov_deg=1.0, rows=60, columns=60),
            physics=dict(detection=dict(range_m=40.0, reflectivity=0.1), range_sigma_snr=OS1_SIGMA_TABLE),
        )
    )
    snr_ref = DetectionModel.from_config(config.physics.detection).snr_ref
    distance = 40.0 * math.sqrt(snr_ref * 8.0 / snr)
    vertices, faces = quad(distance, -5.0, 5.0, -5.0, 5.0)
    scene = Scene(vertices, faces)
    pose = Pose([0.0, 0.0, 0.0])
    exact = scan(scene, config, pose, ideal=True, organized=True, fields=["range"]).cloud["range"].astype(np.float64)
    noisy = scan(scene, config, pose, seed=11, organized=True, fields=["range"], reflectivity=0.8).cloud["range"]
    kept = np.isfinite(noisy)
    assert kept.mean() > 0.99
    residual = noisy[kept].astype(np.float64) - exact[kept]
    assert abs(residual.mean()) < 4.0 * expected_sigma_m / math.sqrt(kept.sum())
    assert residual.std() == pytest.approx(expected_sigma_m, rel=0.05)


# ---------------------------------------------------------------- echoes and return modes


@pytest.fixture(scope="module")
def edge_scene():
    """A half-plane at x = 20 m (y >= EDGE) over a wall at x = 25 m (geometry 0 and 1)."""
    near = quad(20.0, EDGE, 20.0, -20.0, 20.0)
    far = quad(25.0, -30.0, 30.0, -30.0, 30.0)
    return Scene.from_meshes([near, far])


EDGE = 0.013  # off any column's azimuth


def test_dual_returns_on_the_beams_that_straddle_an_edge(edge_scene):
    # Physics note 1.6 test 2 (T-BD2): the VLP-16's footprint (3.0 x 1.5 mrad, outer ring at
    # +-30.0 mm horizontally at 20 m) straddles the half-plane's edge when the beam's axis passes
    # within that half-width of it: those beams report both surfaces (20 m and 25 m, 5 m apart,
    # beyond the 1 m echo separation) in the Velodyne dual mode; every other beam one point.
    config = with_physics("velodyne_vlp16", return_mode="dual")
    pose = Pose([0.0, 0.0, 0.0])
    fields = ["range", "geometry_id", "return_number", "number_of_returns"]
    exact = scan(edge_scene, config, pose, ideal=True, organized=True, fields=fields).cloud
    cloud = scan(edge_scene, config, pose, seed=0, organized=True, fields=fields).cloud
    assert cloud.shape[0] == 2 * exact.shape[0]  # two records per beam, organized
    first, second = cloud[0::2], cloud[1::2]
    # the beams within 2 m of the edge where their axis crosses x = 20 m (the half-plane's other
    # edges, 20 m away, straddle nothing behind them)
    with np.errstate(invalid="ignore"):
        hit = np.isfinite(exact["x"]) & (exact["x"] > 0.0) & (np.abs(exact["y"] * 20.0 / exact["x"] - EDGE) < 2.0)
    scale = 20.0 / exact["x"][hit].astype(np.float64)
    lateral = exact["y"][hit] * scale - EDGE
    along = exact["range"][hit] * scale
    half_width = along * math.tan(1.5e-3)
    margin = 0.004
    straddles = np.abs(lateral) < half_width - margin
    clear = np.abs(lateral) > half_width + margin
    count = first["number_of_returns"][hit]
    assert straddles.sum() >= 8  # about one beam per ring
    assert np.all(count[straddles] == 2)
    assert np.all(count[clear] == 1)
    assert np.all(np.isnan(second["x"][hit][clear]))
    # the two points: the half-plane first (return 1), the wall behind it (return 2)
    one, two = first[hit][straddles], second[hit][straddles]
    assert np.all(one["return_number"] == 1) and np.all(two["return_number"] == 2)
    assert np.all(one["geometry_id"] == 0) and np.all(two["geometry_id"] == 1)
    np.testing.assert_allclose(one["range"], along[straddles], atol=0.15)  # 5 sigma of the 3 cm noise
    np.testing.assert_allclose(two["range"], along[straddles] * 25.0 / 20.0, atol=0.15)
    # strongest mode: one point per beam, everywhere
    strongest = scan(edge_scene, with_physics("velodyne_vlp16"), pose, seed=0, fields=fields).cloud
    assert np.all(strongest["number_of_returns"] == 1)


def test_close_surfaces_merge_into_one_echo_between_them():
    # Physics note 1.6 test 3: echoes closer than the separation merge; the echo's range is the
    # power-weighted mean of its sub-rays' (a mixed pixel). A 0.5 m step under a 1 m separation
    # gives one echo between 20.0 and 20.5 m on a straddling beam; under 0.3 m, two.
    # Without range noise, a point on either surface has x = 20.0 or 20.5 m (to the 2 mm step);
    # a mixed echo's point lies on its beam's axis between them.
    scene = Scene.from_meshes([quad(20.0, 0.0, 20.0, -20, 20), quad(20.5, -30.0, 30.0, -30.0, 30.0)])
    pose = Pose([0.0, 0.0, 0.0])
    fields = ["range", "number_of_returns"]

    def sensor(separation: float):
        data = with_physics("velodyne_vlp16", return_mode="dual", echo_separation_m=separation).model_dump()
        data["range_noise_sigma_m"] = 0.0
        return load_sensor(data)

    merged = scan(scene, sensor(1.0), pose, seed=0, fields=fields).cloud
    split = scan(scene, sensor(0.3), pose, seed=0, fields=fields).cloud
    assert np.all(merged["number_of_returns"] == 1)
    assert np.count_nonzero(split["number_of_returns"] == 2) >= 16
    between = (merged["x"] > 20.05) & (merged["x"] < 20.45)
    assert between.sum() >= 4
    y = merged["y"][between]
    assert np.all(
        (np.abs(y) < 0.05) | (np.abs(y - 20.0) < 0.3)
    )  # at the step's edges only (y = 20 m is seen at 45 deg)
    assert not np.any((split["x"] > 20.05) & (split["x"] < 20.45))  # two echoes: no mixed point


def test_first_and_last_pick_the_near_and_far_surface(edge_scene):
    pose = Pose([0.0, 0.0, 0.0])
    fields = ["geometry_id", "number_of_returns"]
    first = scan(
        edge_scene, with_physics("velodyne_vlp16", return_mode="first"), pose, seed=0, fields=fields, organized=True
    ).cloud
    last = scan(
        edge_scene, with_physics("velodyne_vlp16", return_mode="last"), pose, seed=0, fields=fields, organized=True
    ).cloud
    both = (first["geometry_id"] >= 0) & (last["geometry_id"] >= 0)
    differ = both & (first["geometry_id"] != last["geometry_id"])
    assert differ.sum() >= 8
    assert np.all(first["geometry_id"][differ] == 0) and np.all(last["geometry_id"][differ] == 1)


def test_dual_needs_the_sensors_dual_mode():
    data = load_sensor("livox_mid40").model_dump()  # the Mid-40 reports one return
    data["physics"].update(enabled=True, return_mode="dual")
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(data)
    assert caught.value.field == "physics.return_mode"


# ---------------------------------------------------------------- determinism, physics off, ideal


def _digest(cloud: np.ndarray) -> str:
    return hashlib.sha256(repr(cloud.dtype.descr).encode() + cloud.tobytes()).hexdigest()


def test_same_seed_same_bytes_and_blocks_equal_the_whole(edge_scene):
    config = with_physics("velodyne_vlp16", return_mode="dual")
    pose = Pose([0.0, 0.0, 0.0])
    fields = ["range", "return_number", "number_of_returns", "normal"]
    one = scan(edge_scene, config, pose, seed=3, fields=fields).cloud
    two = scan(edge_scene, config, pose, seed=3, fields=fields).cloud
    other = scan(edge_scene, config, pose, seed=4, fields=fields).cloud
    assert _digest(one) == _digest(two)
    assert _digest(one) != _digest(other)
    blocks = np.concatenate(
        [b.cloud for b in scan_blocks(edge_scene, config, pose, seed=3, fields=fields, columns_per_block=97)]
    )
    assert _digest(blocks) == _digest(one)
    # the same with detection (OS1: draws for detection, noise from SNR), one thread or all
    os1 = with_physics("ouster_os1_64", return_mode="dual")
    a = scan(edge_scene, os1, pose, seed=5, threads=1).cloud
    b = scan(edge_scene, os1, pose, seed=5).cloud
    assert _digest(a) == _digest(b)


def test_physics_off_or_ideal_is_the_exact_geometric_answer(edge_scene):
    # ideal with physics on: exactly the ideal scan without physics (the stored hashes of
    # tests/test_scan_hashes.py pin the presets, whose physics is off)
    pose = Pose([0.0, 0.0, 0.0])
    fields = ["range", "primitive_id", "return_number", "number_of_returns"]
    plain = scan(edge_scene, "velodyne_vlp16", pose, ideal=True, fields=fields, organized=True).cloud
    physics = scan(
        edge_scene, with_physics("velodyne_vlp16", return_mode="dual"), pose, ideal=True, fields=fields, organized=True
    ).cloud
    assert _digest(plain) == _digest(physics)
    off = scan(edge_scene, "velodyne_vlp16", pose, seed=2, fields=fields).cloud
    data = load_sensor("velodyne_vlp16").model_dump()
    data.pop("physics")
    assert _digest(off) == _digest(scan(edge_scene, load_sensor(data), pose, seed=2, fields=fields).cloud)


def test_the_thin_ray_measure_refuses_physics_on(edge_scene):
    config = with_physics("velodyne_vlp16")
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    hits = edge_scene.cast_rays(beams.origins, beams.directions, outputs=["t_hit", "primitive_normals"])
    with pytest.raises(InvalidInputError) as caught:
        measure(beams, hits, rng=np.random.default_rng(0))
    assert caught.value.field == "physics"
    measure(beams, hits, ideal=True)  # the exact answer needs no sub-rays


def test_physics_presets_carry_their_datasheet_figures():
    # every LiDAR preset with a physics block: off by default, and the figures of the note
    expected = {
        "velodyne_vlp16": ((3.0, 1.5), None),
        "velodyne_hdl64e": ((3.4, 3.4), (50.0, 0.1)),
        "ouster_os1_64": ((3.86, 3.86), (40.0, 0.1)),
        "ouster_os1_128": ((5.34, 5.34), (40.0, 0.1)),
        "livox_mid40": ((0.524, 4.887), (90.0, 0.1)),
        "hesai_pandar64": ((0.0, 0.0), (200.0, 0.1)),
    }
    for name, (divergence, detection) in expected.items():
        physics = load_sensor(name).physics
        assert physics is not None and physics.enabled is False, name
        assert physics.divergence_pair_mrad == divergence, name
        got = None if physics.detection is None else (physics.detection.range_m, physics.detection.reflectivity)
        assert got == detection, name
    # the laser wavelengths of the datasheets, at which materials are read
    wavelengths = {name: load_sensor(name).physics.wavelength_nm for name in expected}
    assert wavelengths == {
        "velodyne_vlp16": 903.0,
        "velodyne_hdl64e": 905.0,
        "ouster_os1_64": 850.0,
        "ouster_os1_128": 850.0,
        "livox_mid40": 905.0,
        "hesai_pandar64": 905.0,
    }


# ---------------------------------------------------------------- bad values, through every door


def _bad_vlp16(**physics) -> dict:
    data = load_sensor("velodyne_vlp16").model_dump()
    data["physics"].update(physics)
    return data


def test_cli_refuses_a_negative_divergence(tmp_path, capsys):
    sensor = tmp_path / "bad.yaml"
    sensor.write_text(yaml.safe_dump(_bad_vlp16(divergence_mrad=-1.0)))
    code = main(
        [
            "scan",
            "--scene",
            "builtin:street",
            "--sensor",
            str(sensor),
            "--pose",
            "0,0,2",
            "--out",
            str(tmp_path / "a.pcd"),
        ]
    )
    err = capsys.readouterr().err
    assert code == 2
    assert "physics.divergence_mrad" in err and "-1.0" in err
    assert not (tmp_path / "a.pcd").exists()


def test_job_refuses_an_unknown_return_mode(tmp_path, capsys):
    job = tmp_path / "job.yaml"
    job.write_text(
        yaml.safe_dump(
            dict(
                scene="builtin:street",
                sensors=[{"sensor": _bad_vlp16(return_mode="loudest")}],
                poses=[[0, 0, 2]],
                output=str(tmp_path / "a.pcd"),
            )
        )
    )
    code = main(["run", str(job), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2
    assert "physics.return_mode" in err and "loudest" in err


def test_http_refuses_a_reflectivity_outside_0_1(tmp_path):
    app = create_app(Settings(data_dir=tmp_path / "data"))
    with make_client(app) as client:
        wall = upload(client, wall_obj(3.0), "wall.obj").json()["id"]
        sensor = _bad_vlp16(detection=dict(range_m=50.0, reflectivity=1.5))
        response = client.post(f"/v1/scenes/{wall}/scan", json=dict(sensor=sensor, pose={"position": [0, 0, 0]}))
        body = assert_error(response, 422, error="invalid_input")
        assert body["field"].endswith("physics.detection.reflectivity") and "1.5" in body["detail"]
        # and a good one is accepted, its dual returns numbered (a wall 3 m away: one point a beam,
        # but where the beam grazes it, at 85+ degrees, the footprint spans more than the 1 m
        # echo separation in range and gives two)
        good = _bad_vlp16(enabled=True, return_mode="dual")
        response = client.post(
            f"/v1/scenes/{wall}/scan",
            json=dict(
                sensor=good,
                pose={"position": [0, 0, 0]},
                seed=1,
                format="npy",
                fields=["return_number", "number_of_returns"],
            ),
        )
        assert response.status_code == 200, response.text[:300]
        cloud = np.load(io.BytesIO(response.content))
        assert cloud.shape[0] > 1000
        assert set(np.unique(cloud["number_of_returns"])) <= {1, 2}
        assert np.mean(cloud["number_of_returns"] == 1) > 0.95
        assert np.all(cloud["return_number"] <= cloud["number_of_returns"]) and np.all(cloud["return_number"] >= 1)
