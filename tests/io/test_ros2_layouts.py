"""Driver-exact point layouts: every field's offset, type and the point step against the drivers'
sources (and against the C compiler's struct rules, by ctypes), the values converted, the files."""

from __future__ import annotations

import ctypes
import io

import numpy as np
import pytest

from sensorsim.errors import InvalidInputError
from sensorsim.io import CloudMeta, cloud_dtype, write_cloud
from sensorsim.io.layouts import LAYOUTS, fields_for, point_layout
from sensorsim.io.pointcloud2 import FLOAT32, UINT8, UINT16, UINT32, pointcloud2_fields

# (name, offset, PointField datatype), and point_step, read from each driver's source:
# velodyne_pointcloud src/conversions/pointcloudXYZIRT.cc (setPointCloud2Fields packs the six),
# ouster-ros include/ouster_ros/os_point.h (ouster_ros::Point) and sensor_point_types.h
# (Point_RNG19_RFL8_SIG16_NIR16), livox_ros_driver msg/CustomPoint.msg.
EXPECTED = {
    "velodyne": (
        [("x", 0, FLOAT32), ("y", 4, FLOAT32), ("z", 8, FLOAT32), ("intensity", 12, FLOAT32), ("ring", 16, UINT16),
         ("time", 18, FLOAT32)],
        22,
    ),
    "ouster_original": (
        [("x", 0, FLOAT32), ("y", 4, FLOAT32), ("z", 8, FLOAT32), ("intensity", 16, FLOAT32), ("t", 20, UINT32),
         ("reflectivity", 24, UINT16), ("ring", 26, UINT16), ("ambient", 28, UINT16), ("range", 32, UINT32)],
        48,
    ),
    "ouster_native": (
        [("x", 0, FLOAT32), ("y", 4, FLOAT32), ("z", 8, FLOAT32), ("t", 16, UINT32), ("ring", 20, UINT16),
         ("range", 24, UINT32), ("signal", 28, UINT16), ("reflectivity", 30, UINT8), ("flags", 31, UINT8),
         ("near_ir", 32, UINT16), ("window", 34, UINT8)],
        48,
    ),
    "livox": (
        [("offset_time", 0, UINT32), ("x", 4, FLOAT32), ("y", 8, FLOAT32), ("z", 12, FLOAT32),
         ("reflectivity", 16, UINT8), ("tag", 17, UINT8), ("line", 18, UINT8)],
        20,
    ),
}  # fmt: skip

_C_TYPES = {FLOAT32: ctypes.c_float, UINT8: ctypes.c_uint8, UINT16: ctypes.c_uint16, UINT32: ctypes.c_uint32}


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_each_layout_has_the_drivers_fields_offsets_types_and_point_step(name):
    fields, step = EXPECTED[name]
    layout = LAYOUTS[name]
    assert layout.dtype.itemsize == step
    declared = [(f.name, f.offset, f.datatype, f.count) for f in pointcloud2_fields(layout.dtype)]
    assert declared == [(n, o, t, 1) for n, o, t in fields]


def _c_struct(name: str) -> type[ctypes.Structure]:
    """The driver's point as a C compiler lays it out: natural alignment; for the PCL points
    PCL_ADD_POINT4D's float[4] first and EIGEN_ALIGN16's size rounded up to 16."""
    fields, _ = EXPECTED[name]
    pcl = name.startswith("ouster")
    members: list[tuple[str, type]] = [("data", ctypes.c_float * 4)] if pcl else []
    members += [(n, _C_TYPES[t]) for n, _, t in fields if not (pcl and n in "xyz")]
    return type(name, (ctypes.Structure,), {"_fields_": members})


@pytest.mark.parametrize("name", ["ouster_original", "ouster_native", "livox"])
def test_the_padded_layouts_match_the_c_structs(name):
    struct = _c_struct(name)
    size = ctypes.sizeof(struct)
    if name.startswith("ouster"):
        size = -(-size // 16) * 16  # EIGEN_ALIGN16
    layout = LAYOUTS[name]
    assert layout.dtype.itemsize == size
    for field in layout.dtype.names:
        c_name = "data" if name.startswith("ouster") and field in "xyz" else field
        offset = getattr(struct, c_name).offset + (4 * "xyz".index(field) if c_name == "data" else 0)
        assert layout.dtype.fields[field][1] == offset, field


def _cloud(n: int = 5) -> np.ndarray:
    cloud = np.zeros(n, dtype=cloud_dtype(["range"]))
    cloud["x"] = np.arange(n) + 0.25
    cloud["y"] = -np.arange(n) * 2.0
    cloud["z"] = 0.5
    cloud["intensity"] = np.linspace(0.0, 1.0, n)
    cloud["ring"] = np.arange(n) % 4
    cloud["time"] = np.arange(n) * 1e-3 + 1.5e-9
    cloud["range"] = np.arange(n) * 1.2345 + 1.0
    return cloud


def test_velodyne_values():
    cloud = _cloud()
    out = LAYOUTS["velodyne"].records(cloud, rows=4)
    for axis in "xyz":
        np.testing.assert_array_equal(out[axis], cloud[axis])
    np.testing.assert_array_equal(out["intensity"], np.rint(255 * cloud["intensity"].astype(np.float64)))
    np.testing.assert_array_equal(out["ring"], cloud["ring"])  # 0 = lowest, as sensorsim
    np.testing.assert_array_equal(out["time"], cloud["time"])


def test_ouster_original_values_and_zero_padding():
    cloud = _cloud()
    cloud["range"][2] = np.nan  # a miss of an organised cloud
    cloud["time"][1] = 0.0625  # exact in float32
    out = LAYOUTS["ouster_original"].records(cloud, rows=4)
    np.testing.assert_array_equal(out["t"], np.rint(cloud["time"].astype(np.float64) * 1e9).astype(np.uint32))
    assert out["t"][1] == 62_500_000
    np.testing.assert_array_equal(out["ring"], 3 - cloud["ring"])  # Ouster: 0 = the highest beam
    expected_mm = np.rint(cloud["range"].astype(np.float64) * 1e3)
    assert out["range"][2] == 0
    np.testing.assert_array_equal(np.delete(out["range"], 2), np.delete(expected_mm, 2))
    np.testing.assert_array_equal(out["reflectivity"], np.rint(255 * cloud["intensity"].astype(np.float64)))
    np.testing.assert_array_equal(out["intensity"], np.rint(65535 * cloud["intensity"].astype(np.float64)))
    assert (out["ambient"] == 0).all()
    raw = np.frombuffer(out.tobytes(), dtype=np.uint8).reshape(len(out), 48)
    assert (raw[:, 12:16] == 0).all() and (raw[:, 30:32] == 0).all() and (raw[:, 36:] == 0).all()


def test_ouster_native_values():
    cloud = _cloud()
    out = LAYOUTS["ouster_native"].records(cloud, rows=8)
    np.testing.assert_array_equal(out["ring"], 7 - cloud["ring"])
    np.testing.assert_array_equal(out["signal"], np.rint(65535 * cloud["intensity"].astype(np.float64)))
    np.testing.assert_array_equal(out["reflectivity"], np.rint(255 * cloud["intensity"].astype(np.float64)))
    np.testing.assert_array_equal(out["range"], np.rint(cloud["range"].astype(np.float64) * 1e3))
    assert (out["near_ir"] == 0).all() and (out["flags"] == 0).all() and (out["window"] == 0).all()


def test_livox_values():
    cloud = _cloud()
    out = LAYOUTS["livox"].records(cloud, rows=4)
    np.testing.assert_array_equal(out["offset_time"], np.rint(cloud["time"].astype(np.float64) * 1e9))
    np.testing.assert_array_equal(out["line"], cloud["ring"])
    np.testing.assert_array_equal(out["reflectivity"], np.rint(255 * cloud["intensity"].astype(np.float64)))
    assert (out["tag"] == 0).all()


def test_a_world_frame_cloud_is_rounded_to_float32():
    cloud = np.zeros(2, dtype=cloud_dtype([], xyz=np.float64))
    cloud["x"] = [1e5 + 0.123456789, 2.0]
    out = LAYOUTS["velodyne"].records(cloud, rows=1)
    assert out.dtype.fields["x"][0] == np.float32 and out["x"][0] == np.float32(1e5 + 0.123456789)


def test_bad_input_is_refused_with_the_field_named():
    cloud = _cloud()
    with pytest.raises(InvalidInputError) as caught:
        LAYOUTS["ouster_original"].records(np.zeros(2, dtype=cloud_dtype()), rows=4)
    assert caught.value.field == "cloud.range"
    late = cloud.copy()
    late["time"][0] = 5.0  # past uint32 nanoseconds
    with pytest.raises(InvalidInputError) as caught:
        LAYOUTS["livox"].records(late, rows=4)
    assert caught.value.field == "cloud.time"
    negative = cloud.copy()
    negative["time"][0] = np.nan
    with pytest.raises(InvalidInputError):
        LAYOUTS["ouster_native"].records(negative, rows=4)
    with pytest.raises(InvalidInputError, match="rows"):
        LAYOUTS["ouster_native"].records(cloud, rows=2)  # ring 3 of a 2-row sensor
    many = cloud.copy()
    many["ring"][0] = 300
    with pytest.raises(InvalidInputError, match="uint8"):
        LAYOUTS["livox"].records(many, rows=400)
    with pytest.raises(InvalidInputError) as caught:
        point_layout("ouster_legacy", "layout")
    assert caught.value.field == "layout" and "ouster_original" in caught.value.message
    with pytest.raises(InvalidInputError) as caught:
        fields_for(LAYOUTS["velodyne"], ["normal_x"], "fields")
    assert caught.value.field == "fields"
    assert fields_for(LAYOUTS["ouster_native"], ["range"]) == ("range",)
    assert fields_for(None, ["range", "primitive_id"]) == ("range", "primitive_id")
    assert point_layout("sensorsim") is None and point_layout(None) is None


@pytest.mark.parametrize("name", sorted(LAYOUTS))
def test_files_hold_the_layouts_fields(name, tmp_path):
    pypcd4 = pytest.importorskip("pypcd4")
    plyfile = pytest.importorskip("plyfile")
    records = LAYOUTS[name].records(_cloud(), rows=4)
    meta = CloudMeta(sensor="test")
    names = list(records.dtype.names)
    write_cloud(tmp_path / "a.pcd", records, meta)
    pcd = pypcd4.PointCloud.from_path(tmp_path / "a.pcd")
    assert list(pcd.fields) == names
    for field in names:
        np.testing.assert_array_equal(pcd.numpy((field,))[:, 0], records[field].astype(np.float64))
    write_cloud(tmp_path / "a.ply", records, meta)
    vertex = plyfile.PlyData.read(str(tmp_path / "a.ply"))["vertex"]
    assert [p.name for p in vertex.properties] == names
    for field in names:
        np.testing.assert_array_equal(vertex[field], records[field])
    buffer = io.BytesIO()
    write_cloud(buffer, records, meta, format="npy")
    loaded = np.load(io.BytesIO(buffer.getvalue()))
    assert loaded.dtype == LAYOUTS[name].packed
    for field in names:
        np.testing.assert_array_equal(loaded[field], records[field])
