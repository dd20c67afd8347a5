"""What ``sensorsim view`` reads: every cloud format sensorsim writes read back field by field
with its metadata, other tools' variants (ASCII PCD and PLY, big-endian PLY, a bare (N, 3)
NPY), the frames stream made of it, and bad files refused naming the file."""

from __future__ import annotations

import io

import numpy as np
import pytest
from api_support import decode_frames

from sensorsim.errors import InvalidInputError
from sensorsim.io import write_cloud
from sensorsim.io.cloud import CloudMeta, cloud_dtype
from sensorsim.service import framing
from sensorsim.viewer.local_files import cloud_frames, kind_of, read_cloud, read_image

META = CloudMeta(frame="sensor", sensor="velodyne_vlp16", scan_start_s=12.5, position=(1.0, -2.0, 1.9),
                 orientation=(0.0, 0.0, 0.38268343, 0.92387953))  # fmt: skip


def _cloud(n: int = 500, optional=("range", "return_number", "number_of_returns")) -> np.ndarray:
    rng = np.random.default_rng(3)
    cloud = np.zeros(n, dtype=cloud_dtype(optional))
    for axis in "xyz":
        cloud[axis] = rng.uniform(-40, 40, n)
    cloud["intensity"] = rng.uniform(0, 1, n)
    cloud["ring"] = rng.integers(0, 16, n)
    cloud["time"] = np.linspace(0, 0.1, n)
    if "range" in optional:
        cloud["range"] = np.sqrt(cloud["x"] ** 2 + cloud["y"] ** 2 + cloud["z"] ** 2)
    if "return_number" in optional:
        cloud["number_of_returns"] = 2
        cloud["return_number"] = rng.integers(1, 3, n)
    return cloud


@pytest.mark.parametrize("extension", ["pcd", "ply", "npz", "las"])
def test_sensorsim_files_read_back(tmp_path, extension):
    cloud = _cloud()
    path = tmp_path / f"scan.{extension}"
    write_cloud(path, cloud, META)
    got = read_cloud(path)
    assert got.meta == META
    assert len(got.points) == len(cloud)
    tolerance = 1e-3 if extension == "las" else 0.0  # LAS stores millimetres
    for axis in "xyz":
        np.testing.assert_allclose(got.points[axis], cloud[axis], atol=tolerance + 1e-9, rtol=0)
    np.testing.assert_allclose(got.points["intensity"], cloud["intensity"], atol=1e-4 if extension == "las" else 0)
    np.testing.assert_array_equal(got.points["ring"], cloud["ring"])
    np.testing.assert_array_equal(got.points["return_number"], cloud["return_number"])
    np.testing.assert_allclose(got.points["time"], cloud["time"], atol=1e-6 if extension == "las" else 0)


def test_npy_and_a_bare_xyz_array(tmp_path):
    cloud = _cloud(optional=())
    write_cloud(tmp_path / "scan.npy", cloud, META)
    got = read_cloud(tmp_path / "scan.npy")
    np.testing.assert_array_equal(got.points["ring"], cloud["ring"])
    assert got.meta == CloudMeta()  # NPY holds no metadata
    xyz = np.arange(30, dtype=np.float64).reshape(10, 3)
    np.save(tmp_path / "xyz.npy", xyz)
    bare = read_cloud(tmp_path / "xyz.npy").points
    np.testing.assert_array_equal(np.column_stack([bare["x"], bare["y"], bare["z"]]), xyz)


def test_ascii_pcd_with_a_multi_count_field(tmp_path):
    text = (
        "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb normal\nSIZE 4 4 4 4 4\nTYPE F F F U F\nCOUNT 1 1 1 1 3\n"
        "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
        "1 2 3 7 0 0 1\nnan 5 6 8 1 0 0\n"
    )
    (tmp_path / "a.pcd").write_text(text)
    points = read_cloud(tmp_path / "a.pcd").points
    assert points.dtype.names == ("x", "y", "z", "rgb", "normal_0", "normal_1", "normal_2")
    assert points["y"].tolist() == [2.0, 5.0] and np.isnan(points["x"][1]) and points["normal_0"].tolist() == [0, 1]


def test_ascii_and_big_endian_ply_with_faces_after_the_vertices(tmp_path):
    ascii_ply = (
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\nelement face 1\n"
        "property list uchar int vertex_indices\nend_header\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"
    )
    (tmp_path / "a.ply").write_text(ascii_ply)
    points = read_cloud(tmp_path / "a.ply").points
    assert points["x"].tolist() == [0, 1, 0] and points["normal_z"].tolist() == [1, 1, 1]
    body = np.array([(1.5, -2.0, 3.0), (4.0, 5.0, -6.25)], dtype=">f8").tobytes()
    header = b"ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
    (tmp_path / "b.ply").write_bytes(header + b"property double z\nend_header\n" + body)
    points = read_cloud(tmp_path / "b.ply").points
    assert points["x"].tolist() == [1.5, 4.0] and points["z"].tolist() == [3.0, -6.25]
    assert points.dtype["x"].byteorder in ("<", "=")  # repacked little-endian for the stream


def test_the_frames_stream_holds_the_points_and_the_pose(tmp_path):
    cloud = _cloud(70_000)  # more than one block
    write_cloud(tmp_path / "scan.pcd", cloud, META)
    shown = read_cloud(tmp_path / "scan.pcd")
    body = b"".join(cloud_frames(shown, "scan.pcd"))
    header, sweeps, clouds, end, problem = decode_frames(body)
    assert problem is None and end["points"] == len(cloud) == header["rays_per_sweep"]
    assert header["frame"] == "sensor" and header["sensor"] == "velodyne_vlp16"
    assert sweeps[0]["position"] == list(META.position) and sweeps[0]["orientation"] == list(META.orientation)
    for name in cloud.dtype.names:
        np.testing.assert_array_equal(clouds[0][name], cloud[name])
    data_frames = [kind for kind, _ in framing.read_frames(io.BytesIO(body)) if kind == framing.DATA]
    assert len(data_frames) == 2


@pytest.mark.parametrize(
    ("name", "content", "words"),
    [
        ("a.xyz", b"1 2 3", "shows"),
        ("a.pcd", b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 9\nDATA binary\n" + b"\0" * 12, "bytes"),
        ("a.pcd", b"FIELDS x\nSIZE 4\nTYPE F\nPOINTS 1\nDATA binary_compressed\n", "binary_compressed"),
        ("a.ply", b"not a ply", "readable ply"),
        ("a.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float a\nend_header\n1\n", "no x, y, z"),
        ("a.npz", b"PK not a zip", "readable npz"),
        ("a.npy", b"\x93NUMPY garbage", "readable npy"),
        ("a.las", b"LASF too short", "readable LAS"),
    ],
)
def test_bad_files_name_the_file(tmp_path, name, content, words):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(InvalidInputError) as caught:
        read_cloud(path, key="FILE")
    assert caught.value.field == "FILE"
    assert words in str(caught.value)


def test_images_are_checked_and_passed_as_bytes(tmp_path):
    (tmp_path / "a.exr").write_bytes(b"not an exr")
    with pytest.raises(InvalidInputError, match="not an OpenEXR file"):
        read_image(tmp_path / "a.exr")
    assert kind_of("x.EXR") == "image" and kind_of("x.Ply") == "cloud"
    with pytest.raises(InvalidInputError, match="no such|cannot read"):
        read_cloud(tmp_path / "missing.pcd")
