"""Writers, each read back by an independent reader: pypcd4 (PCD), plyfile (PLY), laspy (LAS),
numpy (NPY, NPZ), OpenEXR (EXR); the same points from every format within its precision;
empty clouds; streamed output byte for byte the whole file; bad input rejected by field name."""

from __future__ import annotations

import datetime
import io
import json

import laspy
import numpy as np
import OpenEXR
import plyfile
import pypcd4
import pytest

from sensorsim.errors import InvalidInputError
from sensorsim.io import (
    CloudMeta,
    DepthImage,
    ImageMeta,
    Intrinsics,
    RangeImage,
    cloud_dtype,
    formats,
    write_cloud,
    write_image,
)
from sensorsim.io.formats import CLOUD_FORMATS, FORMATS, IMAGE_FORMATS
from sensorsim.io.las import LasStreamWriter, las_chunks, write_las
from sensorsim.io.npz import NpyStreamWriter, NpzStreamWriter, npy_chunks, npz_chunks
from sensorsim.io.pcd import PcdStreamWriter, pcd_chunks
from sensorsim.io.ply import PlyStreamWriter, ply_chunks
from sensorsim.io.pointcloud2 import FLOAT32, FLOAT64, INT32, UINT8, UINT16, pointcloud2, pointcloud2_fields

OPTIONAL = ["range", "primitive_id", "geometry_id", "return_number", "number_of_returns",
            "normal_x", "normal_y", "normal_z", "incidence_deg"]  # fmt: skip
DATE = datetime.date(2024, 5, 17)
SCALE = 0.001
POSE = dict(position=(4.5e5 + 0.123456, 5.5e6 - 7.654321, 12.5), orientation=(0.0, 0.0, 0.38268343, 0.92387953))


def scan(n: int, *, seed: int = 3, world: bool = False, optional=OPTIONAL) -> np.ndarray:
    """A VLP-16-like cloud with every field set: points 1..100 m from the sensor; in the world
    frame (float64) around POSE's position, with sub-millimetre digits everywhere."""
    rng = np.random.default_rng(seed)
    cloud = np.zeros(n, cloud_dtype(optional, xyz=np.float64 if world else np.float32))
    ring = rng.integers(0, 16, n)
    elevation = np.radians(-15.0 + 2.0 * ring)
    azimuth = rng.uniform(-np.pi, np.pi, n)
    distance = rng.uniform(1.0, 100.0, n)
    xyz = distance[:, None] * np.stack(
        [np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)], axis=1
    )
    if world:
        xyz = xyz + np.asarray(POSE["position"])
    cloud["x"], cloud["y"], cloud["z"] = xyz.T
    cloud["intensity"] = rng.random(n)
    cloud["ring"] = ring
    cloud["time"] = np.sort(rng.uniform(0.0, 0.1, n))
    normal = rng.normal(size=(n, 3))
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    primitive = np.where(rng.random(n) < 0.1, -1, rng.integers(0, 36_271, n))
    returns = rng.integers(1, 3, n)
    values = {
        "range": distance,
        "primitive_id": primitive,
        "geometry_id": np.where(primitive < 0, -1, rng.integers(0, 4, n)),
        "return_number": returns,
        "number_of_returns": np.maximum(returns, rng.integers(1, 3, n)),
        "normal_x": normal[:, 0], "normal_y": normal[:, 1], "normal_z": normal[:, 2],
        "incidence_deg": rng.uniform(0.0, 90.0, n),
    }  # fmt: skip
    for name in optional:
        cloud[name] = values[name]
    return cloud


def sensor_meta() -> CloudMeta:
    return CloudMeta(frame="sensor", sensor="velodyne_vlp16", scan_start_s=1_700_000_000.25, **POSE)


def world_meta() -> CloudMeta:
    return CloudMeta(frame="world", sensor="velodyne_vlp16", scan_start_s=1_700_000_000.25, **POSE)


def assert_same_records(got: np.ndarray, want: np.ndarray) -> None:
    """Same field names, and every field bit for bit (NaN included)."""
    assert got.dtype.names == want.dtype.names
    for name in want.dtype.names:
        assert got[name].dtype.newbyteorder("<") == want[name].dtype.newbyteorder("<"), name
        assert got[name].tobytes() == want[name].astype(got[name].dtype).tobytes(), name


# ---------------------------------------------------------------- each format by its reader


def test_pcd_is_velodyne_xyzirt_and_read_by_pypcd4(tmp_path):
    cloud = scan(500)
    write_cloud(tmp_path / "scan.pcd", cloud, sensor_meta())
    pc = pypcd4.PointCloud.from_path(tmp_path / "scan.pcd")
    m = pc.metadata
    assert m.version == "0.7" and m.data.value == "binary"
    assert m.fields[:6] == ("x", "y", "z", "intensity", "ring", "time")
    assert m.type[:6] == ("F", "F", "F", "F", "U", "F") and m.size[:6] == (4, 4, 4, 4, 2, 4)
    assert m.fields[6:] == tuple(OPTIONAL)
    assert m.points == m.width == 500 and m.height == 1
    # A sensor-frame cloud is seen from its own origin (PCL's meaning of VIEWPOINT).
    assert m.viewpoint == (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)
    assert_same_records(pc.pc_data, cloud)


def test_pcd_viewpoint_is_the_pose_in_the_world_frame(tmp_path):
    cloud, meta = scan(50, world=True), world_meta()
    write_cloud(tmp_path / "scan.pcd", cloud, meta)
    pc = pypcd4.PointCloud.from_path(tmp_path / "scan.pcd")
    qx, qy, qz, qw = meta.orientation
    assert pc.metadata.viewpoint == (*meta.position, qw, qx, qy, qz)
    assert pc.metadata.type[:3] == ("F", "F", "F") and pc.metadata.size[:3] == (8, 8, 8)
    assert_same_records(pc.pc_data, cloud)
    comment = (tmp_path / "scan.pcd").read_bytes().split(b"\n")[1].decode()
    assert json.loads(comment.removeprefix("# sensorsim ")) == meta.to_dict()


def test_ply_read_by_plyfile(tmp_path):
    cloud, meta = scan(400), sensor_meta()
    write_cloud(tmp_path / "scan.ply", cloud, meta)
    ply = plyfile.PlyData.read(tmp_path / "scan.ply")
    assert ply.text is False and ply.byte_order == "<"
    vertex = ply["vertex"].data
    assert vertex.dtype.names[:6] == ("x", "y", "z", "intensity", "ring", "time")
    assert ("nx", "ny", "nz") == vertex.dtype.names[-4:-1]  # the names PLY viewers read as normals
    renamed = vertex.copy()
    renamed.dtype.names = [{"nx": "normal_x", "ny": "normal_y", "nz": "normal_z"}.get(n, n) for n in vertex.dtype.names]
    assert_same_records(renamed, cloud)
    assert json.loads(ply.comments[0].removeprefix("sensorsim ")) == meta.to_dict()


def test_las_read_by_laspy(tmp_path):
    cloud, meta = scan(600), sensor_meta()
    write_cloud(tmp_path / "scan.las", cloud, meta)
    las = laspy.read(tmp_path / "scan.las")
    assert str(las.header.version) == "1.4" and las.header.point_format.id == 6
    assert las.header.point_count == 600
    assert np.all(las.header.scales == SCALE) and np.all(las.header.offsets == 0.0)  # sensor frame
    for axis in ("x", "y", "z"):
        assert np.max(np.abs(np.asarray(las[axis]) - cloud[axis])) <= 0.5 * SCALE * (1 + 1e-9)
    assert np.array_equal(las.intensity, np.round(cloud["intensity"].astype(np.float64) * 65535).astype(np.uint16))
    assert np.allclose(las.gps_time - meta.scan_start_s, cloud["time"], rtol=0, atol=1e-6)
    assert np.array_equal(las.return_number, cloud["return_number"])
    assert np.array_equal(las.number_of_returns, cloud["number_of_returns"])
    by_return = np.bincount(cloud["return_number"], minlength=16)[1:]
    assert np.array_equal(las.header.number_of_points_by_return, by_return)
    for name in ["ring", *[n for n in OPTIONAL if n not in ("return_number", "number_of_returns")]]:
        assert np.asarray(las[name]).tobytes() == cloud[name].tobytes(), name
    assert las.header.global_encoding.wkt
    vlr = las.vlrs.get_by_id("sensorsim", [1])[0]
    notes = json.loads(vlr.record_data)
    assert notes["meta"] == meta.to_dict() and notes["intensity_max"] == 1.0


def test_las_world_frame_far_from_origin_keeps_millimetres(tmp_path):
    cloud, meta = scan(2000, world=True), world_meta()
    assert cloud["x"].min() > 4.4e5 and cloud["y"].min() > 5.4e6
    write_cloud(tmp_path / "world.las", cloud, meta)
    las = laspy.read(tmp_path / "world.las")
    assert np.array_equal(las.header.offsets, np.round(meta.position))
    for axis in ("x", "y", "z"):
        error = np.max(np.abs(np.asarray(las[axis]) - cloud[axis]))
        assert error < 1e-3 and error <= 0.5 * SCALE + 1e-9, (axis, error)


def test_las_whole_file_moves_the_offset_when_the_pose_does_not_cover_the_points(tmp_path):
    cloud = scan(100, world=True)
    meta = CloudMeta(frame="world")  # the pose left at the origin, 5.5e6 m from the points
    write_las(tmp_path / "far.las", cloud, meta)
    las = laspy.read(tmp_path / "far.las")
    assert np.max(np.abs(np.asarray(las.y) - cloud["y"])) <= 0.5 * SCALE + 1e-9
    with pytest.raises(InvalidInputError) as error, LasStreamWriter(io.BytesIO(), cloud.dtype, meta) as writer:
        writer.write(cloud)  # a stream cannot move its offset after the header is out
    assert error.value.field == "cloud.y"


def test_las_rejects_what_it_cannot_hold(tmp_path):
    cloud = scan(10, optional=())
    cloud["x"][3] = np.nan
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "nan.las", cloud, sensor_meta())
    assert error.value.field == "cloud.x"
    multi = scan(10, optional=["return_number"])
    multi["return_number"] = 2
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "multi.las", multi, sensor_meta())
    assert error.value.field == "cloud.number_of_returns"
    with pytest.raises(InvalidInputError) as error:
        LasStreamWriter(_ForwardOnly(), scan(1).dtype, sensor_meta())
    assert error.value.field == "file"


def test_las_single_return_cloud_is_one_of_one(tmp_path):
    write_cloud(tmp_path / "single.las", scan(20, optional=()), sensor_meta())
    las = laspy.read(tmp_path / "single.las")
    assert np.all(las.return_number == 1) and np.all(las.number_of_returns == 1)
    assert np.asarray(las.ring).dtype == np.uint16


def test_npy_and_npz_read_by_numpy(tmp_path):
    cloud, meta = scan(300), sensor_meta()
    write_cloud(tmp_path / "scan.npy", cloud, meta)
    write_cloud(tmp_path / "scan.npz", cloud, meta)
    assert_same_records(np.load(tmp_path / "scan.npy", allow_pickle=False), cloud)
    reference = io.BytesIO()
    np.save(reference, cloud)
    assert (tmp_path / "scan.npy").read_bytes() == reference.getvalue()
    with np.load(tmp_path / "scan.npz", allow_pickle=False) as z:
        assert sorted(z.files) == ["meta", "points"]
        assert_same_records(z["points"], cloud)
        assert json.loads(str(z["meta"])) == meta.to_dict()
    write_cloud(tmp_path / "small.npz", cloud, meta, compress=True)
    with np.load(tmp_path / "small.npz", allow_pickle=False) as z:
        assert_same_records(z["points"], cloud)
    assert (tmp_path / "small.npz").stat().st_size < (tmp_path / "scan.npz").stat().st_size


def test_exr_depth_image_read_by_openexr(tmp_path):
    height, width = 48, 64
    z = np.full((height, width), 3.0, dtype=np.float64)
    z[:5, :7] = np.nan
    z[10, 10] = np.inf  # a raw miss: written as NaN
    intensity = np.linspace(0.0, 1.0, height * width, dtype=np.float32).reshape(height, width)
    ids = np.arange(height * width).reshape(height, width)
    ids[:5, :7] = -1
    intrinsics = Intrinsics(fx=385.5123456789, fy=385.25, cx=319.75, cy=241.125)
    meta = ImageMeta("depth", sensor="realsense_d435", scan_start_s=1_700_000_000.0333, intrinsics=intrinsics, **POSE)
    write_image(tmp_path / "depth.exr", DepthImage(z, meta, {"intensity": intensity, "primitive_id": ids}))

    exr = OpenEXR.File(str(tmp_path / "depth.exr"), separate_channels=True)
    header, channels = exr.header(), exr.channels()
    assert set(channels) == {"Z", "intensity", "primitive_id"}
    got_z = channels["Z"].pixels
    assert got_z.dtype == np.float32 and got_z.shape == (height, width)
    invalid = ~np.isfinite(z)
    assert np.all(np.isnan(got_z[invalid])) and np.array_equal(got_z[~invalid], z[~invalid].astype(np.float32))
    assert np.array_equal(channels["intensity"].pixels, intensity)
    assert channels["primitive_id"].pixels.dtype == np.uint32
    assert np.array_equal(channels["primitive_id"].pixels.view(np.int32), ids)
    assert header["int32_channels"] == ["primitive_id"]
    assert header["kind"] == "depth" and header["units"] == "m" and header["sensor"] == "realsense_d435"
    for name in ("fx", "fy", "cx", "cy"):
        assert float(header[name][0]) == getattr(intrinsics, name)  # doubles: exact
    assert float(header["scan_start_s"][0]) == meta.scan_start_s
    assert np.array_equal(header["position"], np.array(meta.position))
    assert np.allclose(header["orientation_xyzw"], meta.orientation, rtol=0, atol=1e-7)


def test_exr_compressed_on_threads_is_the_same_file():
    from sensorsim.io.exr import exr_bytes

    ranges = np.random.default_rng(2).uniform(1.0, 100.0, (720, 1280)).astype(np.float32)
    ranges[:200] = np.nan
    image = RangeImage(ranges, ImageMeta("range", sensor="any"))
    one = exr_bytes(image, threads=1)
    assert exr_bytes(image, threads=2) == one == exr_bytes(image, threads=3)
    for bad in (0, -1, 1.5, True):
        with pytest.raises(InvalidInputError) as error:
            exr_bytes(image, threads=bad)
        assert error.value.field == "threads"


def test_exr_range_image_has_no_intrinsics(tmp_path):
    ranges = np.random.default_rng(1).uniform(1.0, 100.0, (16, 1800)).astype(np.float32)
    ranges[::3, ::7] = np.nan
    write_image(tmp_path / "range.exr", ranges, {"intensity": np.ones_like(ranges)}, ImageMeta("range", sensor="vlp16"))
    exr = OpenEXR.File(str(tmp_path / "range.exr"), separate_channels=True)
    assert exr.header()["kind"] == "range" and "fx" not in exr.header()
    assert np.array_equal(exr.channels()["Z"].pixels, ranges, equal_nan=True)
    with pytest.raises(InvalidInputError) as error:
        RangeImage(ranges, ImageMeta("depth", intrinsics=Intrinsics(1, 1, 0, 0)))
    assert error.value.field == "meta.kind"
    with pytest.raises(InvalidInputError) as error:
        ImageMeta("depth")
    assert error.value.field == "meta.intrinsics"
    with pytest.raises(InvalidInputError) as error:
        write_image(tmp_path / "empty.exr", np.zeros((0, 4), np.float32), meta=ImageMeta("range"))
    assert error.value.field == "image"


# ---------------------------------------------------------------- across formats


def read_back(path) -> dict[str, np.ndarray]:
    """x, y, z (float64), ring and time as each format's own reader gives them."""
    suffix = path.suffix
    if suffix == ".pcd":
        data = pypcd4.PointCloud.from_path(path).pc_data
    elif suffix == ".ply":
        data = plyfile.PlyData.read(path)["vertex"].data
    elif suffix == ".npy":
        data = np.load(path, allow_pickle=False)
    elif suffix == ".npz":
        with np.load(path, allow_pickle=False) as z:
            data = z["points"]
    else:
        las = laspy.read(path)
        meta = json.loads(las.vlrs.get_by_id("sensorsim", [1])[0].record_data)["meta"]
        return {
            "x": np.asarray(las.x), "y": np.asarray(las.y), "z": np.asarray(las.z),
            "ring": np.asarray(las.ring), "time": las.gps_time - meta["scan_start_s"],
        }  # fmt: skip
    return {name: np.asarray(data[name]) for name in ("x", "y", "z", "ring", "time")}


@pytest.mark.parametrize("world", [False, True], ids=["sensor-frame", "world-frame"])
def test_every_format_holds_the_same_points(tmp_path, world):
    cloud = scan(1000, world=world)
    meta = world_meta() if world else sensor_meta()
    for suffix in (".pcd", ".ply", ".las", ".npy", ".npz"):
        path = tmp_path / f"scan{suffix}"
        write_cloud(path, cloud, meta)
        got = read_back(path)
        assert np.array_equal(got["ring"], cloud["ring"]), suffix
        if suffix == ".las":
            for axis in ("x", "y", "z"):
                assert np.max(np.abs(got[axis] - cloud[axis])) <= 0.5 * SCALE + 1e-9, (suffix, axis)
            assert np.allclose(got["time"], cloud["time"], rtol=0, atol=1e-6)
        else:
            for name in ("x", "y", "z", "time"):
                assert got[name].dtype == cloud[name].dtype and np.array_equal(got[name], cloud[name]), (suffix, name)


@pytest.mark.parametrize("suffix", [".pcd", ".ply", ".las", ".npy", ".npz"])
def test_empty_cloud(tmp_path, suffix):
    path = tmp_path / f"empty{suffix}"
    write_cloud(path, scan(0), sensor_meta())
    got = read_back(path)
    assert all(values.shape == (0,) for values in got.values())
    if suffix == ".las":
        assert laspy.read(path).header.point_count == 0


# ---------------------------------------------------------------- streaming


class _ForwardOnly:
    """A write-only destination, like an HTTP response body."""

    def __init__(self):
        self.buffer = io.BytesIO()

    def write(self, data):
        return self.buffer.write(data)

    def seekable(self):
        return False


def blocks_of(cloud: np.ndarray, sizes) -> list[np.ndarray]:
    """Uneven blocks covering the cloud, an empty one among them."""
    edges = np.cumsum([0, *sizes])
    assert edges[-1] == cloud.shape[0]
    return [cloud[a:b] for a, b in zip(edges[:-1], edges[1:])]


STREAMS = {
    ".pcd": (PcdStreamWriter, pcd_chunks, b"DATA binary\n"),
    ".ply": (PlyStreamWriter, ply_chunks, b"end_header\n"),
    ".npy": (None, npy_chunks, b"\n"),
}


@pytest.mark.parametrize("suffix", [".pcd", ".ply", ".npy", ".npz"])
@pytest.mark.parametrize("n", [0, 777])
def test_streamed_output_is_the_whole_file(tmp_path, suffix, n):
    cloud, meta = scan(n), sensor_meta()
    write_cloud(tmp_path / f"whole{suffix}", cloud, meta)
    whole = (tmp_path / f"whole{suffix}").read_bytes()
    blocks = blocks_of(cloud, [0, 1, 300, 0, 476] if n else [0])
    fields = cloud.dtype
    if suffix == ".npz":
        chunks = list(npz_chunks(blocks, fields, n, meta))
        sink = _ForwardOnly()
        with NpzStreamWriter(sink, fields, n, meta) as writer:
            for block in blocks:
                writer.write(block)
        assert sink.buffer.getvalue() == whole
    else:
        writer_class, chunks_of, header_end = STREAMS[suffix]
        arguments = (fields, n) if suffix == ".npy" else (fields, n, meta)
        chunks = list(chunks_of(blocks, *arguments))
        assert chunks[0].endswith(header_end)  # the header goes out alone, before any point
        assert len(chunks[0]) == len(whole) - n * cloud.dtype.itemsize
        sink = _ForwardOnly()
        with (writer_class or NpyStreamWriter)(sink, *arguments) as writer:
            for block in blocks:
                writer.write(block)
        assert sink.buffer.getvalue() == whole
    assert b"".join(chunks) == whole
    assert all(chunks)  # no empty chunk: an HTTP server may read one as the end


def test_streamed_las_is_the_whole_file(tmp_path):
    cloud, meta = scan(777, world=True), world_meta()
    write_las(tmp_path / "whole.las", cloud, meta, creation_date=DATE)
    whole = (tmp_path / "whole.las").read_bytes()
    blocks = blocks_of(cloud, [0, 1, 300, 0, 476])
    file = io.BytesIO()
    with LasStreamWriter(file, cloud.dtype, meta, creation_date=DATE) as writer:
        for block in blocks:
            writer.write(block)
    assert file.getvalue() == whole
    assert b"".join(las_chunks(blocks, cloud.dtype, meta, creation_date=DATE)) == whole
    sink = _ForwardOnly()  # a whole-file write to a forward-only destination goes through the spool
    write_las(sink, cloud, meta, creation_date=DATE)
    assert sink.buffer.getvalue() == whole


def test_streamed_blocks_may_come_in_another_field_order():
    cloud, meta = scan(10), sensor_meta()
    reordered = cloud[list(reversed(cloud.dtype.names))]
    same = b"".join(pcd_chunks([cloud], cloud.dtype, 10, meta))
    assert b"".join(pcd_chunks([reordered], cloud.dtype, 10, meta)) == same


def test_stream_count_is_enforced():
    cloud, meta = scan(10), sensor_meta()
    with pytest.raises(InvalidInputError) as error:
        list(pcd_chunks([cloud], cloud.dtype, 9, meta))
    assert error.value.field == "count"
    writer = PlyStreamWriter(io.BytesIO(), cloud.dtype, 11, meta)
    writer.write(cloud)
    with pytest.raises(InvalidInputError) as error:
        writer.close()
    assert error.value.field == "count"
    with pytest.raises(InvalidInputError) as error:
        list(npy_chunks([scan(3, optional=())], cloud.dtype, 3))  # a block without the declared fields
    assert error.value.field.startswith("block.")


def test_stream_fields_may_be_named():
    meta = sensor_meta()
    header = PcdStreamWriter(io.BytesIO(), ["x", "y", "z", "intensity", "ring", "time", "range"], 0, meta)
    assert header.dtype == cloud_dtype(["range"])


# ---------------------------------------------------------------- PointCloud2


def test_pointcloud2_layout_is_velodyne_xyzirt():
    cloud = scan(25)
    body = pointcloud2(cloud)
    first = [(f.name, f.offset, f.datatype, f.count) for f in body.fields[:6]]
    assert first == [("x", 0, FLOAT32, 1), ("y", 4, FLOAT32, 1), ("z", 8, FLOAT32, 1),
                     ("intensity", 12, FLOAT32, 1), ("ring", 16, UINT16, 1), ("time", 18, FLOAT32, 1)]  # fmt: skip
    by_name = {f.name: f for f in body.fields}
    assert by_name["primitive_id"].datatype == INT32 and by_name["return_number"].datatype == UINT8
    assert body.point_step == cloud.dtype.itemsize and body.row_step == 25 * body.point_step
    assert (body.height, body.width, body.is_bigendian, body.is_dense) == (1, 25, False, True)
    # Decode the bytes from the PointField list alone, as a ROS consumer would.
    numpy_type = {FLOAT32: "<f4", FLOAT64: "<f8", UINT16: "<u2", INT32: "<i4", UINT8: "u1"}
    decoded = np.frombuffer(
        body.data,
        dtype=np.dtype({
            "names": [f.name for f in body.fields],
            "formats": [numpy_type[f.datatype] for f in body.fields],
            "offsets": [f.offset for f in body.fields],
            "itemsize": body.point_step,
        }),
    )  # fmt: skip
    assert_same_records(decoded, cloud)


def test_pointcloud2_fields_of_an_aligned_dtype():
    names = ("x", "y", "z", "intensity", "ring", "time")
    aligned = np.dtype([(n, "<u2" if n == "ring" else "<f4") for n in names], align=True)
    fields = pointcloud2_fields(aligned)
    assert [f.offset for f in fields] == [0, 4, 8, 12, 16, 20]
    organised = scan(4, optional=())
    organised["x"][1] = np.nan
    assert pointcloud2(organised).is_dense is False


# ---------------------------------------------------------------- bad input


def test_unknown_extension_is_rejected_naming_the_field(tmp_path):
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "scan.xyz", scan(3), sensor_meta())
    assert error.value.field == "path" and "'.xyz'" in error.value.message
    assert not (tmp_path / "scan.xyz").exists()
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "scan.pcd", scan(3), sensor_meta(), format="e57")
    assert error.value.field == "format"
    with pytest.raises(InvalidInputError) as error:
        write_cloud(io.BytesIO(), scan(3), sensor_meta())
    assert error.value.field == "format"
    with pytest.raises(InvalidInputError) as error:
        write_image(tmp_path / "depth.tiff", np.ones((2, 2)), meta=ImageMeta("range"))
    assert error.value.field == "path"


def test_a_file_object_with_a_format(tmp_path):
    buffer = io.BytesIO()
    write_cloud(buffer, scan(5), sensor_meta(), format="PCD")
    path = tmp_path / "from_buffer.pcd"
    path.write_bytes(buffer.getvalue())
    assert pypcd4.PointCloud.from_path(path).metadata.points == 5


def test_missing_or_mistyped_fields_are_rejected_naming_the_field(tmp_path):
    cloud = scan(5, optional=())
    without_ring = cloud[["x", "y", "z", "intensity", "time"]]
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "scan.pcd", without_ring, sensor_meta())
    assert error.value.field == "cloud.ring"
    wide_ring = np.zeros(5, [(n, "<i8" if n == "ring" else "<f4") for n in cloud.dtype.names])
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "scan.ply", wide_ring, sensor_meta())
    assert error.value.field == "cloud.ring" and "uint16" in error.value.message
    with pytest.raises(InvalidInputError) as error:
        write_cloud(tmp_path / "scan.npy", np.zeros((5, 3), np.float32), sensor_meta())
    assert error.value.field == "cloud"
    with pytest.raises(InvalidInputError) as error:
        CloudMeta(frame="map")
    assert error.value.field == "meta.frame"
    with pytest.raises(InvalidInputError) as error:
        CloudMeta(orientation=(0.0, 0.0, 0.0, 2.0))
    assert error.value.field == "meta.orientation"


def test_extra_fields_are_carried_after_the_known_ones(tmp_path):
    base = scan(8, optional=["range"])
    fields = [("reflectivity", "<u2"), *[(n, base.dtype.fields[n][0]) for n in base.dtype.names]]
    cloud = np.zeros(8, fields)
    for name in base.dtype.names:
        cloud[name] = base[name]
    cloud["reflectivity"] = np.arange(8)
    write_cloud(tmp_path / "extra.pcd", cloud, sensor_meta())
    pc = pypcd4.PointCloud.from_path(tmp_path / "extra.pcd")
    assert pc.metadata.fields == ("x", "y", "z", "intensity", "ring", "time", "range", "reflectivity")
    assert np.array_equal(pc.pc_data["reflectivity"], np.arange(8))
    write_cloud(tmp_path / "extra.las", cloud, sensor_meta())
    assert np.array_equal(laspy.read(tmp_path / "extra.las").reflectivity, np.arange(8))


# ---------------------------------------------------------------- the format registry


def test_one_registry_names_every_format_its_product_media_type_and_writers():
    assert list(FORMATS) == ["pcd", "ply", "las", "npy", "npz", "pointcloud2", "exr", "png"]
    assert set(CLOUD_FORMATS) | set(IMAGE_FORMATS) == set(FORMATS) and set(IMAGE_FORMATS) == {"exr", "png"}
    for file_format in FORMATS.values():
        assert file_format.extension == "." + file_format.name and "/" in file_format.media_type
        assert callable(file_format.writer_function())
        assert (file_format.chunks is not None) == (file_format.product == "cloud")
    assert not FORMATS["las"].organized and FORMATS["las"].needs_every_point
    assert not FORMATS["las"].driver_layouts and FORMATS["pointcloud2"].takes_frame_id
    assert formats.named(".PCD") is FORMATS["pcd"] and formats.of_path("out/a.Npz") is FORMATS["npz"]
    assert FORMATS["exr"].bytes_function() is not None


@pytest.mark.parametrize("path", ["scan.xyz", "scan"])
def test_the_registry_refuses_an_unknown_extension_naming_the_key(path):
    with pytest.raises(InvalidInputError) as error:
        formats.of_path(path, key="--out")
    assert error.value.field == "--out" and ".pcd" in error.value.message
    with pytest.raises(InvalidInputError) as error:
        formats.named("xyz")
    assert error.value.field == "format"


def test_every_cloud_format_streams_the_bytes_it_writes_whole(tmp_path):
    cloud = scan(7, optional=("range",))
    meta = sensor_meta()
    for name, file_format in CLOUD_FORMATS.items():
        if name == "las":
            continue  # its header holds the day it is written
        path = tmp_path / f"a.{name}"
        write_cloud(path, cloud, meta)
        streamed = b"".join(file_format.chunks([cloud[:3], cloud[3:]], cloud.dtype, 7, meta))
        assert streamed == path.read_bytes(), name
