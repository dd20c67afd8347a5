"""``sensorsim view``: a bad file is one error line (exit 2) before any server starts; a good one
is served on a free port whose address is printed, with the file's points as a frames stream."""

from __future__ import annotations

import json
import re
import subprocess
import sys

import numpy as np
import pytest
from api_support import decode_frames, direct_open

from sensorsim.io import write_cloud, write_image
from sensorsim.io.cloud import CloudMeta, cloud_dtype
from sensorsim.io.image import ImageMeta

pytestmark = pytest.mark.server


def _view(*args: str, cwd) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "sensorsim.cli", "view", *args, "--no-browser"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        cwd=cwd,
    )


@pytest.mark.parametrize(
    ("make", "args", "words"),
    [
        (lambda d: (d / "a.txt").write_text("1 2 3"), ["a.txt"], "FILE: 'a.txt': the viewer shows"),
        (lambda d: None, ["missing.pcd"], "FILE: cannot read 'missing.pcd'"),
        (lambda d: (d / "a.exr").write_bytes(b"nope"), ["a.exr"], "FILE: 'a.exr' is not an OpenEXR file"),
        (lambda d: (d / "a.npy").write_bytes(b"\x93NUMPY"), ["a.npy"], "FILE: 'a.npy' is not a readable npy"),
        (lambda d: np.save(d / "b.npy", np.zeros((2, 3))), ["b.npy", "--scene", "none.obj"], "--scene: no such"),
        (lambda d: np.save(d / "c.npy", np.zeros((2, 3))), ["c.npy", "--port", "70000"], "--port: must be 0..65535"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, make, args, words):
    make(tmp_path)
    process = _view(*args, cwd=tmp_path)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 2, (out, err)
    assert err.count("\n") == 1 and err.startswith("sensorsim: error: ") and words in err, err


def test_a_cloud_is_served_as_frames_and_an_image_as_exr(tmp_path):
    cloud = np.zeros(1000, dtype=cloud_dtype())
    cloud["x"] = np.linspace(1, 50, 1000)
    cloud["ring"] = np.arange(1000) % 16
    write_cloud(tmp_path / "scan.ply", cloud, CloudMeta(position=(5.0, 0.0, 2.0)))
    depth = np.full((4, 6), 3.5, dtype=np.float32)
    depth[1, 2] = np.nan
    write_image(tmp_path / "depth.exr", depth, meta=ImageMeta(kind="range", sensor="test"))
    for name in ("scan.ply", "depth.exr"):
        process = _view(name, cwd=tmp_path)
        try:
            line = process.stdout.readline()
            url = re.search(r"http://127\.0\.0\.1:(\d+)/viewer\?local=1", line)
            assert url and int(url.group(1)) > 0, line
            base = url.group(0).split("/viewer")[0]
            with direct_open(base + "/viewer/local/info") as response:
                info = json.loads(response.read())
            assert info == {"name": name, "kind": "cloud" if name.endswith("ply") else "image", "mesh": False}
            with direct_open(base + "/viewer") as response:
                assert b"/viewer/assets/viewer.js" in response.read()
            if name == "scan.ply":
                with direct_open(base + "/viewer/local/cloud") as response:
                    header, sweeps, clouds, end, _ = decode_frames(response.read())
                assert end["points"] == 1000 and sweeps[0]["position"] == [5.0, 0.0, 2.0]
                np.testing.assert_array_equal(clouds[0]["x"], cloud["x"])
                np.testing.assert_array_equal(clouds[0]["ring"], cloud["ring"])
            else:
                with direct_open(base + "/viewer/local/image") as response:
                    assert response.read() == (tmp_path / "depth.exr").read_bytes()
        finally:
            process.terminate()
            process.wait(timeout=15)
