"""The scan API's ROS 2 outputs: ``format: pointcloud2`` (one serialized PointCloud2, read by
rosbags' deserializer) and ``layout`` (a driver's point record) on the frames stream and files."""

from __future__ import annotations

import io

import numpy as np
import pytest
from api_support import assert_error, decode_frames, make_client, room_obj, upload

from sensorsim.api import Settings, create_app
from sensorsim.client import decode_scan
from sensorsim.io.layouts import LAYOUTS
from sensorsim.sensors import load_sensor
from sensorsim.service import framing

typesys = pytest.importorskip("rosbags.typesys")
STORE = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data")))
    with make_client(app) as client:
        room = upload(client, room_obj(10.0)).json()["id"]
        yield client, room


def _post(client, scene, **body):
    body.setdefault("pose", {"position": [0.0, 0.0, 0.0]})
    return client.post(f"/v1/scenes/{scene}/scan", json=body)


def test_pointcloud2_in_ouster_original_equals_the_frames_stream(served):
    client, room = served
    body = {"sensor": "ouster_os1_64", "layout": "ouster_original", "ideal": True}
    response = _post(client, room, format="pointcloud2", **body)
    assert response.status_code == 200, response.text[:300]
    assert response.headers["content-type"] == "application/x-ros2-pointcloud2"
    message = STORE.deserialize_cdr(response.content, "sensor_msgs/msg/PointCloud2")
    assert message.header.frame_id == "ouster_os1_64" and message.point_step == 48
    assert [(f.name, f.offset) for f in message.fields] == [
        (name, LAYOUTS["ouster_original"].dtype.fields[name][1]) for name in LAYOUTS["ouster_original"].dtype.names
    ]
    records = np.frombuffer(bytes(message.data), dtype=LAYOUTS["ouster_original"].dtype)
    frames = _post(client, room, format="frames", **body)
    header, _, (streamed,), _, _ = decode_frames(frames.content)
    assert header["layout"] == "ouster_original"
    assert np.lib.format.descr_to_dtype([tuple(d) for d in header["dtype"]]) == LAYOUTS["ouster_original"].dtype
    assert message.width == len(records) == len(streamed) == 64 * 2048  # a closed room: every beam returns
    for field in records.dtype.names:
        np.testing.assert_array_equal(records[field], streamed[field])
    # the client's decoder reads the padded record as the server sent it (padding entries unnamed)
    scan = decode_scan(framing.read_frames(io.BytesIO(frames.content)))
    assert scan.cloud.dtype.names == records.dtype.names  # (NumPy's concatenation packs the record)
    for field in records.dtype.names:
        np.testing.assert_array_equal(scan.cloud[field], records[field])
    # Ouster numbers rings top-down and ranges in millimetres: the room's walls are 10..17.3 m away
    assert set(np.unique(records["ring"])) == set(range(64))
    assert 10_000 <= int(records["range"].min()) and int(records["range"].max()) <= 17_321
    npy = np.load(io.BytesIO(_post(client, room, format="npy", **body).content))
    assert npy.dtype == LAYOUTS["ouster_original"].packed
    np.testing.assert_array_equal(npy["t"], records["t"])


def test_the_frame_id_comes_from_the_sensor_config(served):
    client, room = served
    config = load_sensor("velodyne_vlp16").model_dump(exclude_none=True)
    response = _post(client, room, sensor={**config, "frame_id": "roof/lidar"}, format="pointcloud2")
    assert response.status_code == 200, response.text[:300]
    message = STORE.deserialize_cdr(response.content, "sensor_msgs/msg/PointCloud2")
    assert message.header.frame_id == "roof/lidar" and message.point_step == 22
    world = _post(client, room, sensor="velodyne_vlp16", format="pointcloud2", frame="world")
    assert STORE.deserialize_cdr(world.content, "sensor_msgs/msg/PointCloud2").header.frame_id == "world"


@pytest.mark.parametrize(
    ("body", "field"),
    [
        ({"layout": "ouster_legacy"}, "layout"),
        ({"layout": "velodyne", "format": "las"}, "layout"),
        ({"layout": "ouster_native", "fields": ["normal"]}, "fields"),
        ({"sensor": {"type": "depth_camera", "width_px": 4, "height_px": 4, "hfov_deg": 60.0, "depth_min_m": 0.1,
                     "depth_max_m": 5.0, "frame_id": "/cam"}}, "sensor.frame_id"),
    ],
)  # fmt: skip
def test_bad_layouts_and_frames_are_422_naming_the_field(served, body, field):
    client, room = served
    body = {"sensor": "velodyne_vlp16", **body}
    assert_error(_post(client, room, **body), 422, field=field)
