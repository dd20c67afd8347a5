"""``sensorsim scan --layout`` and ``--out X.pointcloud2``; ``sensorsim run`` of the example bag job."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pypcd4
import pytest

from sensorsim.cli import main
from sensorsim.io.layouts import LAYOUTS

typesys = pytest.importorskip("rosbags.typesys")
STORE = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
ROOT = Path(__file__).resolve().parents[2]


def _run(argv, capsys):
    try:
        code = main(argv)
    except SystemExit as exit_:
        code = exit_.code
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def _wall(folder: Path) -> Path:
    path = folder / "wall.obj"
    path.write_text("v 3 -50 -50\nv 3 50 -50\nv 3 50 50\nv 3 -50 50\nf 1 2 3\nf 1 3 4\n")
    return path


def test_a_pointcloud2_file_in_the_livox_layout_and_the_same_points_as_pcd(tmp_path, capsys):
    wall = _wall(tmp_path)
    common = [
        "scan",
        "--scene",
        str(wall),
        "--sensor",
        "livox_mid40",
        "--pose",
        "0,0,0",
        "--ideal",
        "--layout",
        "livox",
    ]
    code, _, err = _run([*common, "--out", str(tmp_path / "a.pointcloud2")], capsys)
    assert code == 0, err
    message = STORE.deserialize_cdr((tmp_path / "a.pointcloud2").read_bytes(), "sensor_msgs/msg/PointCloud2")
    assert message.header.frame_id == "livox_mid40" and message.point_step == 20
    records = np.frombuffer(bytes(message.data), dtype=LAYOUTS["livox"].dtype)
    assert len(records) > 1000
    np.testing.assert_allclose(records["x"], 3.0, rtol=1e-5)  # every point on the wall x = 3
    code, _, err = _run([*common, "--out", str(tmp_path / "a.pcd")], capsys)
    assert code == 0, err
    pcd = pypcd4.PointCloud.from_path(tmp_path / "a.pcd")
    assert list(pcd.fields) == list(LAYOUTS["livox"].dtype.names)
    np.testing.assert_array_equal(pcd.numpy(("offset_time",))[:, 0], records["offset_time"])


@pytest.mark.parametrize(
    ("extra", "needle"),
    [
        (["--layout", "ouster_legacy", "--out", "a.pcd"], "--layout"),
        (["--layout", "velodyne", "--out", "a.las"], "--layout"),
        (["--layout", "velodyne", "--fields", "normal", "--out", "a.pcd"], "--fields"),
    ],
)
def test_bad_layout_arguments_are_one_line(tmp_path, capsys, extra, needle):
    wall = _wall(tmp_path)
    code, _, err = _run(["scan", "--scene", str(wall), "--sensor", "velodyne_vlp16", "--pose", "0,0,0", *extra], capsys)
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in err


def test_the_example_bag_job_runs(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code, _, err = _run(["run", "--quiet", str(ROOT / "configs" / "jobs" / "street_bag.yaml")], capsys)
    assert code == 0, err
    folder = tmp_path / "out" / "street_bag"
    assert sorted(p.name for p in folder.iterdir()) == ["metadata.yaml", "street.mcap"]
