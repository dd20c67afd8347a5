"""Vendor calibrations through every door: ``sensorsim sensors import`` (its YAML loads back to the
same config), ``--sensor FILE``, a job's ``sensor:``, and the HTTP API's inline ``sensor``
(4xx for a malformed one); and beam origins in the scan itself."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from sensorsim.cli import main
from sensorsim.errors import InvalidInputError
from sensorsim.geometry.reference import ReferenceScene
from sensorsim.sensors import Pose, load_sensor, make_beams
from sensorsim.sensors.scan import scan

CALIB = Path(__file__).resolve().parents[1] / "data" / "calib"
OUSTER = CALIB / "ouster_2_5_0_os-992146000760-128.json"
VLP16 = CALIB / "velodyne_VLP16db.yaml"
HDL64E = CALIB / "velodyne_64e_s3-xiesc.yaml"
FILES = [
    OUSTER,
    CALIB / "ouster_1_14_6cccd_os-882002000138-32U0_legacy.json",
    VLP16,
    HDL64E,
    CALIB / "velodyne_VeloView-VLP-32C.yaml",
    CALIB / "hesai_Pandar64_angle_correction.csv",
]


def run_cli(argv: list[str], capsys) -> tuple[int, str, str]:
    try:
        code = main(argv)
    except SystemExit as exit_:
        code = exit_.code
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.mark.parametrize("path", FILES, ids=lambda path: path.name)
def test_import_writes_yaml_that_loads_back_to_the_same_config(path, tmp_path, capsys):
    out = tmp_path / "imported.yaml"
    code, _, err = run_cli(["sensors", "import", str(path), "-o", str(out)], capsys)
    assert code == 0, err
    again = load_sensor(out)
    assert again == load_sensor(path)
    assert yaml.safe_load(out.read_text())["type"] == "spinning_lidar"
    # the same bytes on standard output
    code, printed, _ = run_cli(["sensors", "import", str(path)], capsys)
    assert code == 0 and printed == out.read_text()


def test_import_of_a_malformed_file_is_one_line_naming_the_key(tmp_path, capsys):
    document = json.loads(OUSTER.read_text())
    del document["beam_intrinsics"]["beam_azimuth_angles"]
    path = tmp_path / "broken.json"
    path.write_text(json.dumps(document))
    code, _, err = run_cli(["sensors", "import", str(path), "-o", str(tmp_path / "x.yaml")], capsys)
    assert code == 2
    assert err.strip().splitlines() == [
        "sensorsim: error: beam_intrinsics.beam_azimuth_angles: is required but missing (broken.json)"
    ]
    assert not (tmp_path / "x.yaml").exists()


def test_import_refuses_an_output_that_is_not_yaml(tmp_path, capsys):
    code, _, err = run_cli(["sensors", "import", str(VLP16), "-o", str(tmp_path / "x.json")], capsys)
    assert code == 2 and "out:" in err


def test_scan_cli_takes_a_calibration_file(tmp_path, capsys):
    out = tmp_path / "scan.npz"
    argv = ["scan", "--scene", "builtin:street", "--sensor", str(VLP16), "--pose", "0,0,2", "--ideal", "--out"]
    code, _, err = run_cli([*argv, str(out)], capsys)
    assert code == 0, err
    with np.load(out, allow_pickle=False) as data:
        assert data["points"].shape[0] > 1000


def test_a_job_takes_a_calibration_file_relative_to_it(tmp_path):
    from sensorsim.jobs import load_job

    (tmp_path / "calib").mkdir()
    (tmp_path / "calib" / "head.json").write_text(OUSTER.read_text())
    job_path = tmp_path / "job.yaml"
    job_path.write_text(
        "scene: builtin:street\nsensors:\n  - sensor: calib/head.json\nposes: [[0, 0, 2]]\noutput: out/{frame}.npz\n"
    )
    job = load_job(job_path)
    assert job.sensors[0].config == load_sensor(OUSTER)
    # a bare file name is a path too (not a preset), taken next to the job
    (tmp_path / "db.yaml").write_text(VLP16.read_text())
    job_path.write_text("scene: builtin:street\nsensors: [db.yaml]\nposes: [[0, 0, 2]]\noutput: out/{frame}.npz\n")
    assert load_job(job_path).sensors[0].config == load_sensor(VLP16)


def test_a_job_names_the_key_of_a_malformed_calibration(tmp_path):
    from sensorsim.jobs import load_job

    document = yaml.safe_load(VLP16.read_text())
    del document["lasers"][2]["vert_correction"]
    (tmp_path / "db.yaml").write_text(yaml.safe_dump(document))
    job_path = tmp_path / "job.yaml"
    job_path.write_text("scene: builtin:street\nsensors: [db.yaml]\nposes: [[0, 0, 2]]\noutput: out/{frame}.npz\n")
    with pytest.raises(InvalidInputError) as caught:
        load_job(job_path)
    assert caught.value.field == "sensors[0].lasers[2].vert_correction"


def test_scan_with_beam_origins_measures_from_them():
    """A head whose beams start 20 cm off the body origin, facing a wall: the range is measured
    from each beam's origin, and the point (sensor frame) is that origin + range * direction."""
    config = load_sensor(HDL64E)
    wall_x = 6.0
    vertices = np.array([[wall_x, -50, -50], [wall_x, 50, -50], [wall_x, 50, 50], [wall_x, -50, 50]], dtype=float)
    scene = ReferenceScene(vertices, np.array([[0, 1, 2], [0, 2, 3]]))
    result = scan(scene, config, Pose([0.0, 0.0, 0.0]), ideal=True, fields=["range"])
    cloud = result.cloud
    assert cloud.shape[0] > 1000
    points = np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=1).astype(np.float64)
    np.testing.assert_allclose(points[:, 0], wall_x, rtol=0, atol=1e-4)
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    # the range of each point is the distance from its beam's origin to the wall, not from the body origin
    with np.errstate(divide="ignore"):
        along = (wall_x - beams.origins[:, 0]) / beams.directions[:, 0]
    on_wall = beams.origins + along[:, None] * beams.directions
    hit = (
        (beams.directions[:, 0] > 0)
        & (np.abs(on_wall[:, 1:]).max(axis=1) < 50.0)
        & (along >= config.range_min_m)
        & (along <= config.range_max_m)
    )
    expected = along[hit]
    from_body = wall_x / beams.directions[hit, 0]
    ranges = np.sort(cloud["range"].astype(np.float64))
    assert ranges.shape[0] == expected.shape[0]
    np.testing.assert_allclose(ranges, np.sort(expected), rtol=0, atol=1e-4)
    assert np.abs(np.sort(from_body) - np.sort(expected)).max() > 0.01  # the origins make a difference


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    from api_support import make_client, room_obj, upload

    from sensorsim.api import Settings, create_app

    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data")))
    with make_client(app) as client:
        scene_id = upload(client, room_obj()).json()["id"]
        yield client, scene_id


def _scan_body(sensor) -> dict:
    return {"sensor": sensor, "pose": {"position": [0.0, 0.0, 1.0]}, "format": "npz", "ideal": True}


@pytest.mark.parametrize(
    "sensor",
    [
        json.loads(OUSTER.read_text()),
        yaml.safe_load(VLP16.read_text()),
        {"hesai_angle_correction_csv": (CALIB / "hesai_Pandar40P_angle_correction.csv").read_text(encoding="utf-8")},
    ],
    ids=["ouster", "velodyne", "hesai"],
)
def test_the_api_takes_a_calibration_inline(served, sensor):
    import io

    client, scene_id = served
    response = client.post(f"/v1/scenes/{scene_id}/scan", json=_scan_body(sensor))
    assert response.status_code == 200, response.text
    with np.load(io.BytesIO(response.content), allow_pickle=False) as data:
        assert data["points"].shape[0] > 100


def test_the_api_answers_4xx_naming_the_key_of_a_malformed_calibration(served):
    from api_support import assert_error

    client, scene_id = served
    document = json.loads(OUSTER.read_text())
    del document["config_params"]["lidar_mode"]
    response = client.post(f"/v1/scenes/{scene_id}/scan", json=_scan_body(document))
    assert_error(response, 422, field="sensor.config_params.lidar_mode")
    bad_csv = {"hesai_angle_correction_csv": "Channel,Elevation,Azimuth\n1,x,0\n"}
    assert_error(
        client.post(f"/v1/scenes/{scene_id}/scan", json=_scan_body(bad_csv)),
        422,
        field="sensor.hesai_angle_correction_csv",
    )
    assert client.get("/healthz").status_code == 200


# ---------------------------------------------------------------- the config keys behind them


def _head(**channel) -> dict:
    return {
        "type": "spinning_lidar",
        "channels": [{"elevation_deg": -5.0, **channel}, {"elevation_deg": 5.0, "azimuth_offset_deg": 1.5}],
        "columns_per_rotation": 360,
        "rotation_hz": 10.0,
        "range_min_m": 0.1,
        "range_max_m": 50.0,
    }


def test_a_head_without_origins_makes_the_rays_it_made_before():
    """No origin_m: no origins are made and the sensor stands still as before; an all-zero
    origin_m gives the same directions, bit for bit, and origins at the body position."""
    pose = Pose([1.0, 2.0, 3.0], [0.0, 0.0, 0.3826834323650898, 0.9238795325112867])
    plain = make_beams(load_sensor(_head()), pose)
    assert plain.still
    zero = make_beams(load_sensor(_head(origin_m=[0.0, 0.0, 0.0])), pose)
    assert not zero.still
    assert np.array_equal(zero.directions, plain.directions)
    assert np.array_equal(zero.directions_sensor, plain.directions_sensor)
    np.testing.assert_allclose(zero.origins, plain.origins, rtol=0, atol=1e-15)


def test_an_origin_turns_with_the_head():
    """A point 0.1 m forward of the axis at head angle 0 is 0.1 m along the head's angle later:
    with a clockwise spin, a quarter turn in puts it at -y."""
    config = load_sensor(_head(origin_m=[0.1, 0.0, 0.02]))
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    rows, columns = beams.shape
    origins = beams.origins.reshape(rows, columns, 3)[1]  # row 1: the lower channel, which has the origin
    np.testing.assert_allclose(origins[0], [0.1, 0.0, 0.02], rtol=0, atol=1e-15)
    np.testing.assert_allclose(origins[columns // 4], [0.0, -0.1, 0.02], rtol=0, atol=1e-15)
    np.testing.assert_allclose(beams.origins.reshape(rows, columns, 3)[0], 0.0)  # the other channel: none


@pytest.mark.parametrize(
    "channel, field",
    [
        ({"origin_m": [0.1, 0.0]}, "channels[0].origin_m"),
        ({"origin_m": [0.1, float("nan"), 0.0]}, "channels[0].origin_m[1]"),
        ({"origin_m": [0.1, float("inf"), 0.0]}, "channels[0].origin_m[1]"),
        ({"origin_m": ["0.1", 0.0, 0.0]}, "channels[0].origin_m[0]"),
        ({"origin_m": 0.1}, "channels[0].origin_m"),
    ],
)
def test_a_bad_origin_is_refused(channel, field):
    with pytest.raises(InvalidInputError) as caught:
        load_sensor(_head(**channel))
    assert caught.value.field == field, caught.value


@pytest.mark.parametrize("window", [[0], [0, 360], [-1, 5], [1, 2, 3], ["0", 5]])
def test_a_bad_column_window_is_refused(window):
    with pytest.raises(InvalidInputError) as caught:
        load_sensor({**_head(), "column_window": window})
    assert caught.value.field.startswith("column_window"), caught.value


def test_a_column_window_sets_the_shape():
    config = load_sensor({**_head(), "column_window": [350, 9]})  # wraps past column 0
    assert config.shape == (2, 20) and config.ray_count == 40
    beams = make_beams(config, Pose([0.0, 0.0, 0.0]))
    assert beams.column.reshape(beams.shape)[0].tolist() == [*range(10), *range(350, 360)]
