"""The CLI: ``sensorsim sensors``, ``scan``, ``run`` and ``bench scan``.

Files are read back by independent readers (pypcd4, plyfile, laspy, OpenEXR, numpy). Bad input
must end with exit code 2 and exactly one line on stderr naming the key, never a traceback.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import laspy
import numpy as np
import OpenEXR
import plyfile
import pypcd4
import pytest
import yaml

import sensorsim
from sensorsim.cli import main
from sensorsim.errors import InvalidInputError
from sensorsim.jobs import load_job
from sensorsim.sensors import list_presets, load_sensor

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
JOBS = sorted((ROOT / "configs" / "jobs").glob("*.yaml"))
assert JOBS and DATA.is_dir(), f"the example jobs and the test data are not where this file expects them ({ROOT})"
#: A street of the Delft block, the sensor 1.8 m above its road (see test_measure.py)
DELFT_POSE = "84927.82,447597.52,2.264"


def run_cli(argv: list[str], capsys) -> tuple[int, str, str]:
    """Exit code, stdout and stderr of ``sensorsim ARGV`` run in this process."""
    try:
        code = main(argv)
    except SystemExit as exit_:
        code = exit_.code
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def assert_one_line_error(code: int, err: str, *needles: str) -> None:
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, f"expected one line, got:\n{err}"
    assert lines[0].startswith("sensorsim: error: "), lines[0]
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])


def wall_file(folder: Path, distance: float = 3.0) -> Path:
    """A wall in the plane x = distance, 100 m square, as an OBJ file."""
    path = folder / f"wall_{distance:g}.obj"
    half = 50.0
    path.write_text(
        f"v {distance} {-half} {-half}\nv {distance} {half} {-half}\n"
        f"v {distance} {half} {half}\nv {distance} {-half} {half}\n"
        "f 1 2 3\nf 1 3 4\n"
    )
    return path


# ---------------------------------------------------------------- sensors


def test_sensors_lists_every_preset(capsys):
    code, out, _ = run_cli(["sensors"], capsys)
    assert code == 0
    presets = list_presets()
    assert len(presets) >= 9
    for name in presets:
        assert name in out
    assert "spinning_lidar" in out and "depth_camera" in out and "pattern_lidar" in out
    code, out, _ = run_cli(["sensors", "--names"], capsys)
    assert out.split() == presets


# ---------------------------------------------------------------- scan: one scan, every format


@pytest.fixture(scope="module")
def delft_outputs(tmp_path_factory):
    """One ideal VLP-16 scan of the Delft street, written by the CLI as PCD, PLY, LAS and NPY."""
    folder = tmp_path_factory.mktemp("delft")
    paths = {}
    for extension in ("pcd", "ply", "las", "npy"):
        path = folder / f"scan.{extension}"
        code = main(_scan("--ideal", scene=str(DATA / "delft.obj"), pose=DELFT_POSE, out=str(path)))
        assert code == 0
        paths[extension] = path
    return paths


def test_scan_outputs_hold_the_same_points(delft_outputs):
    pcd = pypcd4.PointCloud.from_path(delft_outputs["pcd"]).pc_data
    ply = plyfile.PlyData.read(delft_outputs["ply"])["vertex"].data
    las = laspy.read(delft_outputs["las"])
    npy = np.load(delft_outputs["npy"])
    count = npy.shape[0]
    assert count > 20_000
    assert pcd.shape[0] == ply.shape[0] == las.header.point_count == count
    for name in ("x", "y", "z", "intensity", "ring", "time"):
        assert np.array_equal(pcd[name], npy[name]), name
        assert np.array_equal(ply[name], npy[name]), name
    # LAS: coordinates in 1 mm steps, intensity in 1/65535 steps, time as float64 GPS time.
    for name in ("x", "y", "z"):
        assert np.abs(np.asarray(las[name]) - npy[name]).max() <= 0.0005 + 1e-9, name
    assert np.abs(np.asarray(las.intensity) / 65535.0 - npy["intensity"]).max() <= 0.5 / 65535 + 1e-7
    assert np.array_equal(np.asarray(las.ring), npy["ring"])
    assert np.array_equal(np.asarray(las.gps_time).astype(np.float32), npy["time"])


def test_scan_of_a_wall_with_a_depth_camera_writes_z_depth_exr(tmp_path, capsys):
    out = tmp_path / "depth.exr"
    code, stdout, _ = run_cli(
        _scan(
            "--ideal", "--fields", "intensity", scene=str(wall_file(tmp_path)), sensor="realsense_d435", out=str(out)
        ),
        capsys,
    )
    assert code == 0 and "realsense_d435" in stdout
    exr = OpenEXR.File(str(out), separate_channels=True)
    channels = exr.channels()
    depth = channels["Z"].pixels
    assert depth.shape == (720, 1280)
    assert np.abs(depth - 3.0).max() < 1e-4
    assert "intensity" in channels
    header = exr.header()
    fx = load_sensor("realsense_d435").intrinsics[0]
    assert float(np.asarray(header["fx"]).ravel()[0]) == pytest.approx(fx)


def test_scan_of_a_lidar_to_exr_is_its_range_image(tmp_path, capsys):
    out = tmp_path / "range.exr"
    code, _, _ = run_cli(
        _scan("--seed", "1", pose="0,-2.2,1.97", out=str(out)),
        capsys,
    )
    assert code == 0
    values = OpenEXR.File(str(out), separate_channels=True).channels()["Z"].pixels
    assert values.shape == (16, 1800)
    assert 0.9 < np.isfinite(values).mean() <= 1.0
    assert np.nanmin(values) >= 0.4 and np.nanmax(values) <= 100.0


def test_scan_world_frame_npz_with_fields_and_a_negative_pose(tmp_path, capsys):
    out = tmp_path / "world.npz"
    code, _, _ = run_cli(
        _scan(
            "--frame",
            "world",
            "--fields",
            "range,normal,geometry_id",
            sensor="livox_mid40",
            pose="-5,-2.2,1.97",
            out=str(out),
        ),
        capsys,
    )
    assert code == 0
    with np.load(out, allow_pickle=False) as archive:
        cloud, meta = archive["points"], json.loads(str(archive["meta"]))
    assert meta["frame"] == "world" and meta["position"] == [-5.0, -2.2, 1.97]
    assert cloud["x"].dtype == np.float64
    assert {"range", "normal_x", "normal_y", "normal_z", "geometry_id"} <= set(cloud.dtype.names)
    assert np.all(cloud["x"] > -5.0), "the Mid-40 looks along +x from x = -5"


def test_same_seed_same_file_other_seed_other_file(tmp_path, capsys):
    outputs = []
    for index, seed in enumerate(("7", "7", "8")):
        out = tmp_path / f"noisy{index}.npy"
        code, _, _ = run_cli(
            _scan("--seed", seed, pose="0,-2.2,1.97", out=str(out)),
            capsys,
        )
        assert code == 0
        outputs.append(out.read_bytes())
    assert outputs[0] == outputs[1] and outputs[0] != outputs[2]


# ---------------------------------------------------------------- bad input: exit 2, one line


@pytest.fixture()
def bad_sensor_yaml(tmp_path) -> Path:
    path = tmp_path / "bad_sensor.yaml"
    config = yaml.safe_load((ROOT / "configs" / "sensors" / "velodyne_vlp16.yaml").read_text())
    config["channels"][3]["elevation_deg"] = 95.0
    path.write_text(yaml.safe_dump(config))
    return path


def _scan(*extra: str, scene="builtin:street", sensor="velodyne_vlp16", pose="0,0,0", out="a.pcd") -> list[str]:
    """``sensorsim scan`` arguments: a good command with the options given changed (None: left
    out), then ``extra``."""
    arguments = ["scan"]
    for flag, value in (("--scene", scene), ("--sensor", sensor), ("--pose", pose), ("--out", out)):
        if value is not None:
            arguments += [flag, value]
    return arguments + list(extra)


@pytest.mark.parametrize(
    ("arguments", "needles"),
    [
        (_scan(scene="missing.obj"), ["--scene", "missing.obj"]),
        (_scan(scene="builtin:moon"), ["--scene", "builtin:street"]),
        (_scan(sensor="velodyne_vlp99"), ["--sensor", "velodyne_vlp99"]),
        (_scan(pose="0,0"), ["--pose", "3 or 7"]),
        (_scan(pose="0,0,x"), ["--pose"]),
        (_scan(pose="0,0,0,0,0,0,0"), ["--pose.orientation"]),
        (_scan(out="a.xyz"), ["--out", ".xyz"]),
        (_scan(out=None), ["--out"]),
        (_scan("--frame", "map"), ["--frame", "map"]),
        (_scan("--fields", "range,colour"), ["--fields[1]", "colour"]),
        (_scan("--seed", "-1"), ["--seed"]),
        (_scan("--threads", "0"), ["--threads"]),
        (_scan("--bogus"), ["--bogus"]),
        (["scna"], ["scna"]),
        ([], ["command"]),
        (["run", "no_such_job.yaml"], ["job", "no_such_job.yaml"]),
    ],
    ids=lambda value: "_".join(value)[:60] if isinstance(value, list) else None,
)
def test_bad_arguments_exit_2_with_one_line(arguments, needles, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, _, err = run_cli(arguments, capsys)
    assert_one_line_error(code, err, *needles)
    assert not (tmp_path / "a.pcd").exists()


def test_a_bad_sensor_file_names_the_key(bad_sensor_yaml, capsys, tmp_path):
    code, _, err = run_cli(
        _scan(sensor=str(bad_sensor_yaml), pose="0,0,2", out=str(tmp_path / "a.pcd")),
        capsys,
    )
    assert_one_line_error(code, err, "channels[3].elevation_deg", "95")


def test_an_unwritable_output_is_reported_not_raised(capsys, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    code, _, err = run_cli(
        _scan(sensor="livox_mid40", pose="0,0,2", out=str(blocker / "a.pcd")),
        capsys,
    )
    assert_one_line_error(code, err, "--out")


def test_a_real_process_prints_one_line_for_bad_arguments(tmp_path):
    """The console entry point, argparse included, in a fresh interpreter."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(Path(sensorsim.__file__).resolve().parents[1]), env.get("PYTHONPATH", "")])
    bad_job = tmp_path / "job.yaml"
    bad_job.write_text(
        "scene: builtin:street\nsensors: [velodyne_vlp16]\nposes: [[0, 0, 2]]\noutput: a.pcd\nseeed: 1\n"
    )
    for arguments, needle in [
        (
            _scan(pose="1,2"),
            "--pose",
        ),
        (["run", str(bad_job)], "seeed"),
    ]:
        done = subprocess.run(
            [sys.executable, "-m", "sensorsim.cli", *arguments],
            cwd=tmp_path,
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
        assert_one_line_error(done.returncode, done.stderr, needle)


# ---------------------------------------------------------------- run: jobs


def test_every_example_job_validates():
    assert {path.name for path in JOBS} >= {"street_demo.yaml", "delft_vlp16.yaml"}
    for path in JOBS:
        job = load_job(path)
        assert job.frames, path.name


def test_the_street_demo_job_runs_on_the_builtin_scene(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli(["run", str(ROOT / "configs" / "jobs" / "street_demo.yaml")], capsys)
    assert code == 0, err
    assert "wrote 10 files" in out
    assert "10/10 frames" in err, "a progress line on a multi-frame job"
    folder = tmp_path / "out" / "street_demo"
    clouds = sorted(folder.glob("velodyne_vlp16_*.pcd"))
    images = sorted(folder.glob("azure_kinect_nfov_*.exr"))
    assert [p.name for p in clouds] == [f"velodyne_vlp16_{k:04d}.pcd" for k in range(5)]
    assert len(images) == 5
    first = pypcd4.PointCloud.from_path(clouds[0]).pc_data
    last = pypcd4.PointCloud.from_path(clouds[-1]).pc_data
    assert first.shape[0] > 20_000 and "range" in first.dtype.names
    assert not np.array_equal(first["x"][:100], last["x"][:100]), "the car moved between frames"
    depth = OpenEXR.File(str(images[0]), separate_channels=True).channels()["Z"].pixels
    assert depth.shape == (576, 640) and np.isfinite(depth).any()


def test_the_delft_job_runs_in_world_coordinates(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code, out, err = run_cli(["run", "--quiet", str(ROOT / "configs" / "jobs" / "delft_vlp16.yaml")], capsys)
    assert code == 0, err
    assert err == "", "--quiet: no progress"
    files = sorted((tmp_path / "out" / "delft").glob("*.las"))
    assert len(files) == 2
    las = laspy.read(files[0])
    assert las.header.point_count > 20_000
    assert 84_500 < np.asarray(las.x).mean() < 85_200 and 447_400 < np.asarray(las.y).mean() < 447_800
    assert "geometry_id" in las.point_format.extra_dimension_names


def test_a_job_on_a_trajectory_plans_back_to_back_scans(tmp_path):
    job = load_job(
        {
            "scene": "builtin:street",
            "sensors": ["velodyne_vlp16", {"sensor": "realsense_d435", "output": "cam_{frame}.exr"}],
            "trajectory": {
                "poses": [{"time_s": 0.0, "position": [0, 0, 2]}, {"time_s": 0.35, "position": [3.5, 0, 2]}],
                "frame_period_s": 0.1,
            },
            "output": "{sensor}/{frame:03d}_{time:.1f}.pcd",
        },
        base_dir=tmp_path,
    )
    lidar = [f for f in job.frames if f.sensor_index == 0]
    camera = [f for f in job.frames if f.sensor_index == 1]
    assert [f.start_time_s for f in lidar] == pytest.approx([0.0, 0.1, 0.2])  # a 0.1 s scan must fit in 0.35 s
    assert [f.start_time_s for f in camera] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert lidar[2].path == "velodyne_vlp16/002_0.2.pcd"
    times = [f.start_time_s for f in job.frames]
    assert times == sorted(times)


def _job(**changes) -> dict:
    job = {"scene": "builtin:street", "sensors": ["velodyne_vlp16"], "poses": [[0, 0, 2]], "output": "o.pcd"}
    job.update(changes)
    return {k: v for k, v in job.items() if v is not None}


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"sede": 1}, "sede"),
        ({"scene": None}, "scene"),
        ({"scene": "no/such/mesh.obj"}, "scene"),
        ({"sensors": ["velodyne_vlp16", "ouster_os1_64"]}, "output"),
        ({"poses": [[0, 0, 2], [1, 0, 2]]}, "output"),
        ({"output": "o_{sensr}.pcd"}, "output"),
        ({"output": "o.xyz"}, "output"),
        ({"poses": [[0, 0, 2, 1]]}, "poses[0]"),
        ({"poses": [[0, 0, "high"]]}, "poses[0].position[2]"),
        ({"poses": [{"position": [0, 0, 2], "time_s": 1.0}]}, "poses[0].time_s"),
        ({"poses": [{"position": [0, 0, 2], "orientation": [0, 0, 0, 0]}]}, "poses[0].orientation"),
        (
            {"poses": None, "trajectory": {"poses": [{"time_s": 0, "position": [0, 0, 2]}, {"position": [1, 0, 2]}]}},
            "trajectory.poses[1].time_s",
        ),
        ({"poses": None}, "poses"),
        (
            {"trajectory": {"poses": [{"time_s": 0, "position": [0, 0, 2]}, {"time_s": 1, "position": [1, 0, 2]}]}},
            "trajectory",
        ),
        (
            {
                "poses": None,
                "trajectory": {"poses": [{"time_s": 0, "position": [0, 0, 2]}, {"time_s": 0, "position": [1, 0, 2]}]},
            },
            "trajectory.poses[1].time_s",
        ),
        (
            {
                "sensors": [
                    {
                        "sensor": {
                            "type": "spinning_lidar",
                            "channels": [{"elevation_deg": 95.0}],
                            "rotation_hz": 10.0,
                            "columns_per_rotation": 100,
                            "range_min_m": 0.5,
                            "range_max_m": 50.0,
                        }
                    }
                ]
            },
            "sensors[0].channels[0].elevation_deg",
        ),
        ({"sensors": [{"sensor": "velodyne_vlp16", "outptu": "a.pcd"}]}, "sensors[0].outptu"),
        ({"sensors": [5]}, "sensors[0]"),
        ({"seed": -1}, "seed"),
        ({"seed": True}, "seed"),
        ({"fields": ["colour"]}, "fields[0]"),
        ({"frame": "map"}, "frame"),
        ({"reflectivity": {3: -1.0}}, "reflectivity.3"),
    ],
)
def test_bad_jobs_name_the_key(changes, field, tmp_path):
    with pytest.raises(InvalidInputError) as error:
        load_job(_job(**changes), base_dir=tmp_path)
    assert error.value.field == field, str(error.value)


def test_a_bad_job_file_is_one_line_on_the_command_line(tmp_path, capsys):
    path = tmp_path / "job.yaml"
    path.write_text(yaml.safe_dump(_job(sensors=["velodyne_vlp16", "ouster_os1_64"])))
    code, _, err = run_cli(["run", str(path)], capsys)
    assert_one_line_error(code, err, "output", "{sensor}")


def test_dry_run_lists_the_files_without_writing(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code, out, _ = run_cli(["run", "--dry-run", str(ROOT / "configs" / "jobs" / "street_demo.yaml")], capsys)
    assert code == 0
    assert out.count("out/street_demo/") == 10
    assert not (tmp_path / "out").exists()


# ---------------------------------------------------------------- bench scan


def test_bench_scan_prints_its_stage_table(capsys, tmp_path):
    report = tmp_path / "bench.json"
    code, out, _ = run_cli(
        ["bench", "scan", "--quick", "--repeat", "1", "--threads", "1,2", "--json", str(report)], capsys
    )
    assert code == 0
    for stage in ("ray generation", "casting", "measurement", "writing", "end to end"):
        assert stage in out
    assert "points/s" in out and "ouster_os1_128" in out
    assert "1 thread " in out and "2 threads" in out and "end to end / cast" in out
    figures = json.loads(report.read_text())
    assert figures["beams"] == 128 * 2048 and figures["points"] > 0
    assert all(figures["seconds"][k] > 0 for k in ("rays", "cast", "measure", "write"))
    assert [run["threads"] for run in figures["runs"]] == [1, 2]
    for run in figures["runs"]:
        ratio = run["seconds"]["total"] / run["seconds"]["cast"]
        assert run["end_to_end_over_cast"] == pytest.approx(ratio) and ratio > 1.0
        assert run["beams_per_s"] == pytest.approx(128 * 2048 / run["seconds"]["total"])
    code, _, err = run_cli(["bench", "scan", "--quick", "--threads", "1,0"], capsys)
    assert code == 2 and "--threads" in err


def test_job_errors_count_the_other_problems_but_not_the_other_members_of_a_union():
    from sensorsim.jobs.model import load_job

    base = {"scene": "builtin:street", "poses": [{"position": [0.0, 0.0, 0.0]}]}
    # `sensor` is a preset name or a mapping: 5 fails as both, which is one problem
    with pytest.raises(InvalidInputError) as one:
        load_job({**base, "sensors": [{"sensor": 5}]})
    assert one.value.field == "sensors[0].sensor" and "more problem" not in one.value.message
    with pytest.raises(InvalidInputError) as two:
        load_job({**base, "sensors": [{"sensor": 5}], "outptus": {}})
    assert two.value.field == "sensors[0].sensor" and two.value.message.endswith("[and 1 more problem]")
    with pytest.raises(InvalidInputError) as three:
        load_job({**base, "sensors": [{"sensor": 5}, {"sensor": 6}], "outptus": {}})
    assert three.value.message.endswith("[and 2 more problems]")
