"""ROS 2 messages in CDR: our bytes equal rosbags' serializer's for the same message, and decode
with rosbags and with mcap-ros2-support (two independent implementations)."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest

from sensorsim.errors import InvalidInputError
from sensorsim.io import CloudMeta, DepthImage, ImageMeta, Intrinsics, cloud_dtype, ros2, write_cloud
from sensorsim.io.layouts import LAYOUTS
from sensorsim.io.pointcloud2 import pointcloud2_fields

rosbags_typesys = pytest.importorskip("rosbags.typesys")
mcap_ros2_decoder = pytest.importorskip("mcap_ros2.decoder")
mcap_records = pytest.importorskip("mcap.records")

STORE = rosbags_typesys.get_typestore(rosbags_typesys.Stores.ROS2_HUMBLE)


def _types(*names):
    return [STORE.types[name] for name in names]


def _header(seconds: float, frame_id: str):
    Header, Time = _types("std_msgs/msg/Header", "builtin_interfaces/msg/Time")
    sec, nanosec = ros2.stamp(seconds)
    return Header(stamp=Time(sec=sec, nanosec=nanosec), frame_id=frame_id)


def _cloud(n: int = 7) -> np.ndarray:
    cloud = np.zeros(n, dtype=cloud_dtype(["range"]))
    cloud["x"] = np.linspace(-1.0, 3.0, n)
    cloud["y"] = 2.0
    cloud["z"] = -0.5
    cloud["intensity"] = np.linspace(0.0, 1.0, n)
    cloud["ring"] = np.arange(n) % 3
    cloud["time"] = np.arange(n) * 1e-4
    cloud["range"] = np.linspace(1.0, 5.0, n)
    return cloud


def _rosbags_pointcloud2(records: np.ndarray, seconds: float, frame_id: str) -> bytes:
    PointCloud2, PointField = _types("sensor_msgs/msg/PointCloud2", "sensor_msgs/msg/PointField")
    message = PointCloud2(
        header=_header(seconds, frame_id),
        height=1,
        width=len(records),
        fields=[PointField(name=f.name, offset=f.offset, datatype=f.datatype, count=f.count)
                for f in pointcloud2_fields(records.dtype)],
        is_bigendian=False,
        point_step=records.dtype.itemsize,
        row_step=records.dtype.itemsize * len(records),
        data=np.frombuffer(records.tobytes(), dtype=np.uint8),
        is_dense=bool(np.isfinite(records["x"]).all()),
    )  # fmt: skip
    return bytes(STORE.serialize_cdr(message, "sensor_msgs/msg/PointCloud2", little_endian=True))


@pytest.mark.parametrize("layout", [None, *sorted(LAYOUTS)])
def test_pointcloud2_bytes_equal_rosbags_serializer(layout):
    cloud = _cloud()
    records = cloud if layout is None else LAYOUTS[layout].records(cloud, rows=3)
    meta = CloudMeta(sensor="lidar", scan_start_s=12.25)
    ours = ros2.pointcloud2_cdr(records, meta, "lidar_top")
    assert ours[:4] == b"\x00\x01\x00\x00"
    assert ours == _rosbags_pointcloud2(records, 12.25, "lidar_top")
    message = STORE.deserialize_cdr(ours, "sensor_msgs/msg/PointCloud2")
    assert (message.header.stamp.sec, message.header.stamp.nanosec) == (12, 250_000_000)
    assert message.header.frame_id == "lidar_top" and message.point_step == records.dtype.itemsize
    decoded = np.frombuffer(bytes(message.data), dtype=records.dtype)
    for field in records.dtype.names:
        np.testing.assert_array_equal(decoded[field], records[field])
    assert message.is_dense


def test_pointcloud2_chunks_equal_the_whole_message_and_check_the_count():
    cloud = _cloud(10)
    cloud["x"][4] = np.nan  # an organised cloud's miss: not dense
    meta = CloudMeta(scan_start_s=0.5)
    whole = ros2.pointcloud2_cdr(cloud, meta, "a")
    blocks = [cloud[:3], cloud[3:3], cloud[3:]]
    assert b"".join(ros2.pointcloud2_chunks(blocks, cloud.dtype, 10, meta, "a")) == whole
    assert whole[-1:] == b"\x00"  # is_dense False
    records = LAYOUTS["ouster_original"].records(cloud, rows=3)
    padded = b"".join(ros2.pointcloud2_chunks([records[:5], records[5:]], records.dtype, 10, meta, "a"))
    assert padded == ros2.pointcloud2_cdr(records, meta, "a")
    with pytest.raises(InvalidInputError, match="declared 9"):
        b"".join(ros2.pointcloud2_chunks([cloud], cloud.dtype, 9, meta, "a"))
    with pytest.raises(InvalidInputError, match="declared 11"):
        b"".join(ros2.pointcloud2_chunks([cloud], cloud.dtype, 11, meta, "a"))


def test_pointcloud2_file_format(tmp_path):
    cloud = _cloud()
    records = LAYOUTS["ouster_native"].records(cloud, rows=3)
    meta = CloudMeta(sensor="os 1", scan_start_s=3.0)
    write_cloud(tmp_path / "a.pointcloud2", records, meta, frame_id="os1")
    data = (tmp_path / "a.pointcloud2").read_bytes()
    assert data == ros2.pointcloud2_cdr(records, meta, "os1")
    buffer = io.BytesIO()
    write_cloud(buffer, cloud, meta, format="pointcloud2")  # no frame given: the sensor's name
    assert STORE.deserialize_cdr(buffer.getvalue(), "sensor_msgs/msg/PointCloud2").header.frame_id == "os_1"


def _depth_image() -> DepthImage:
    values = np.array([[1.0, np.nan, 2.5], [0.0004, 70.0, 65.5349]], dtype=np.float32)
    meta = ImageMeta(kind="depth", sensor="cam", scan_start_s=7.000000001, intrinsics=Intrinsics(100.0, 90.0, 1.0, 0.5))
    return DepthImage(values, meta)


def test_depth_image_32fc1_and_16uc1_equal_rosbags_serializer():
    image = _depth_image()
    Image = STORE.types["sensor_msgs/msg/Image"]
    expected_mm = np.array([[1000, 0, 2500], [0, 0, 65535]], dtype=np.uint16)  # NaN, < 0.5 mm and > 65.535 m: 0
    for encoding, pixels in (("32FC1", image.values.astype("<f4")), ("16UC1", expected_mm)):
        ours = ros2.image_cdr(image, "cam_optical", encoding)
        message = Image(
            header=_header(7.000000001, "cam_optical"),
            height=2,
            width=3,
            encoding=encoding,
            is_bigendian=0,
            step=3 * pixels.itemsize,
            data=np.frombuffer(pixels.tobytes(), dtype=np.uint8),
        )
        assert ours == bytes(STORE.serialize_cdr(message, "sensor_msgs/msg/Image", little_endian=True))
        decoded = STORE.deserialize_cdr(ours, "sensor_msgs/msg/Image")
        assert decoded.header.stamp.nanosec == 1 and decoded.encoding == encoding
        np.testing.assert_array_equal(np.frombuffer(bytes(decoded.data), pixels.dtype).reshape(2, 3), pixels)
    with pytest.raises(InvalidInputError) as caught:
        ros2.image_cdr(image, "cam", "mono8")
    assert caught.value.field == "depth_encoding"


def test_camera_info_equals_rosbags_serializer():
    image = _depth_image()
    CameraInfo, Roi = _types("sensor_msgs/msg/CameraInfo", "sensor_msgs/msg/RegionOfInterest")
    message = CameraInfo(
        header=_header(7.000000001, "cam_optical"),
        height=2,
        width=3,
        distortion_model="plumb_bob",
        d=np.zeros(5),
        k=np.array([100.0, 0.0, 1.0, 0.0, 90.0, 0.5, 0.0, 0.0, 1.0]),
        r=np.eye(3).ravel(),
        p=np.array([100.0, 0.0, 1.0, 0.0, 0.0, 90.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.0]),
        binning_x=0,
        binning_y=0,
        roi=Roi(x_offset=0, y_offset=0, height=0, width=0, do_rectify=False),
    )
    ours = ros2.camera_info_cdr(image, "cam_optical")
    assert ours == bytes(STORE.serialize_cdr(message, "sensor_msgs/msg/CameraInfo", little_endian=True))


def test_tf_message_equals_rosbags_serializer():
    transforms = [
        ros2.Transform(1.5, "world", "lidar", (1.0, -2.0, 3.0), (0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5))),
        ros2.Transform(2.0, "world", "cam", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)),
    ]
    TF, TS, Transform, Vector3, Quaternion = _types(
        "tf2_msgs/msg/TFMessage", "geometry_msgs/msg/TransformStamped", "geometry_msgs/msg/Transform",
        "geometry_msgs/msg/Vector3", "geometry_msgs/msg/Quaternion",
    )  # fmt: skip
    message = TF(
        transforms=[
            TS(
                header=_header(t.time_s, t.parent),
                child_frame_id=t.child,
                transform=Transform(translation=Vector3(*t.translation), rotation=Quaternion(*t.rotation)),
            )
            for t in transforms
        ]
    )
    ours = ros2.tf_message_cdr(transforms)
    assert ours == bytes(STORE.serialize_cdr(message, "tf2_msgs/msg/TFMessage", little_endian=True))


@pytest.mark.parametrize("name", sorted(ros2.SCHEMAS))
def test_schemas_decode_our_messages_with_mcap_ros2(name):
    schema = mcap_records.Schema(id=1, name=name, encoding="ros2msg", data=ros2.SCHEMAS[name].encode())
    decode = mcap_ros2_decoder.DecoderFactory().decoder_for("cdr", schema)
    image = _depth_image()
    data = {
        "sensor_msgs/msg/PointCloud2": lambda: ros2.pointcloud2_cdr(_cloud(), CloudMeta(scan_start_s=1.0), "l"),
        "sensor_msgs/msg/Image": lambda: ros2.image_cdr(image, "c", "16UC1"),
        "sensor_msgs/msg/CameraInfo": lambda: ros2.camera_info_cdr(image, "c"),
        "tf2_msgs/msg/TFMessage": lambda: ros2.tf_message_cdr(
            [ros2.Transform(1.0, "world", "l", (1, 2, 3), (0, 0, 0, 1))]
        ),
    }[name]()
    message = decode(data)
    if name == "tf2_msgs/msg/TFMessage":
        assert message.transforms[0].transform.translation.z == 3.0
    elif name == "sensor_msgs/msg/CameraInfo":
        assert list(message.k) == [100.0, 0.0, 1.0, 0.0, 90.0, 0.5, 0.0, 0.0, 1.0]
    elif name == "sensor_msgs/msg/Image":
        assert (message.height, message.width, message.step) == (2, 3, 6)
    else:
        assert message.width == 7 and [f.name for f in message.fields][:3] == ["x", "y", "z"]


def test_stamps_and_frame_names():
    assert ros2.stamp(1.9999999999) == (2, 0)  # rounds up into the next second
    assert ros2.stamp(-0.25) == (-1, 750_000_000)
    with pytest.raises(InvalidInputError):
        ros2.stamp(float("nan"))
    with pytest.raises(InvalidInputError, match="int32"):
        ros2.stamp(3e9)
    for bad in ("", "/lidar", "9lidar", "a b", "lidar/"):
        with pytest.raises(InvalidInputError):
            ros2.check_frame_id(bad)
    assert ros2.check_frame_id("rig/lidar_top") == "rig/lidar_top"
    assert ros2.frame_name("velodyne-vlp16 #2") == "velodyne_vlp16__2" and ros2.frame_name("3d") == "_3d"
