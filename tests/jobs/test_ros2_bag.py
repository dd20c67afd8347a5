"""A job writing an MCAP bag of a VLP-16 and a depth camera on a trajectory, read back by both
readers (rosbags' rosbag2 Reader with its deserializer, and mcap with mcap-ros2-support):
message counts, stamps, fields (the clouds and images equal a scan of the same frame), /tf."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

import numpy as np
import pytest
import yaml

from sensorsim.errors import InvalidInputError
from sensorsim.io.layouts import LAYOUTS
from sensorsim.jobs import load_job
from sensorsim.jobs.bag import OPTICAL_ROTATION
from sensorsim.jobs.runner import run_job
from sensorsim.jobs.scenes import open_scene
from sensorsim.sensors.scan import scan

rosbag2 = pytest.importorskip("rosbags.rosbag2")
typesys = pytest.importorskip("rosbags.typesys")
mcap_reader = pytest.importorskip("mcap.reader")
mcap_ros2_decoder = pytest.importorskip("mcap_ros2.decoder")

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "configs" / "jobs" / "street_bag.yaml"
FRAMES = 3
TOPICS = {
    "/velodyne_vlp16/points": "sensor_msgs/msg/PointCloud2",
    "/realsense_d435/depth/image": "sensor_msgs/msg/Image",
    "/realsense_d435/depth/camera_info": "sensor_msgs/msg/CameraInfo",
    "/tf": "tf2_msgs/msg/TFMessage",
    "/tf_static": "tf2_msgs/msg/TFMessage",
}


def _stamp(header) -> float:
    return header.stamp.sec + 1e-9 * header.stamp.nanosec


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    """The example job, its frames capped, written to a temporary folder."""
    folder = tmp_path_factory.mktemp("bag")
    data = yaml.safe_load(EXAMPLE.read_text())
    data["trajectory"]["max_frames"] = FRAMES
    data["output"] = str(folder / "street.mcap")
    job = load_job(data, base_dir=EXAMPLE.parent)
    run_job(job)
    return job, folder / "street.mcap"


def _rosbags_messages(path: Path) -> dict[str, list[tuple[int, object]]]:
    store = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
    messages = defaultdict(list)
    with rosbag2.Reader(path.parent) as reader:
        assert {c.topic: c.msgtype for c in reader.connections} == TOPICS
        (static,) = [c for c in reader.connections if c.topic == "/tf_static"]
        (qos,) = static.ext.offered_qos_profiles  # latched, as tf2's static broadcaster publishes
        assert qos.durability.name == "TRANSIENT_LOCAL" and qos.depth == 1
        for connection, time_ns, raw in reader.messages():
            messages[connection.topic].append((time_ns, store.deserialize_cdr(raw, connection.msgtype)))
        assert reader.message_count == sum(len(m) for m in messages.values())
    return messages


def _mcap_messages(path: Path) -> dict[str, list[tuple[int, object]]]:
    messages = defaultdict(list)
    with open(path, "rb") as file:
        reader = mcap_reader.make_reader(file, decoder_factories=[mcap_ros2_decoder.DecoderFactory()])
        assert reader.get_header().profile == "ros2"
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            assert TOPICS[channel.topic] == schema.name and channel.message_encoding == "cdr"
            messages[channel.topic].append((message.log_time, decoded))
    return messages


def _scan(job, sensor_index: int, frame: int):
    """The job's frame scanned again, independently of the bag writer."""
    sensor = job.sensors[sensor_index]
    return scan(
        open_scene(job.scene),
        sensor.config,
        job.trajectory,
        frame=job.frame,
        fields=job.fields,
        seed=[job.seed, sensor_index, frame],
        start_time_s=frame * 0.1,
        products=("cloud",) if sensor_index == 0 else ("image",),
    )


@pytest.mark.parametrize("read", [_rosbags_messages, _mcap_messages], ids=["rosbags", "mcap"])
def test_a_job_writing_an_mcap_bag_of_a_vlp16_and_a_depth_camera_read_back(bag, read):
    job, path = bag
    assert job.bag == path and not path.with_name(path.name + ".partial").exists()
    messages = read(path)
    counts = {topic: len(items) for topic, items in messages.items()}
    assert counts == {**{t: FRAMES for t in TOPICS if t.startswith("/r") or t.startswith("/v")}, "/tf": 2 * FRAMES,
                      "/tf_static": 1}  # fmt: skip
    stamps = [k * 0.1 for k in range(FRAMES)]

    clouds = messages["/velodyne_vlp16/points"]
    layout = LAYOUTS["velodyne"]
    for k, (time_ns, cloud) in enumerate(clouds):
        assert time_ns == round(stamps[k] * 1e9) and _stamp(cloud.header) == pytest.approx(stamps[k], abs=1e-9)
        assert cloud.header.frame_id == "velodyne_vlp16" and cloud.point_step == 22 and cloud.height == 1
        assert [(f.name, f.offset, f.datatype) for f in cloud.fields] == [
            ("x", 0, 7), ("y", 4, 7), ("z", 8, 7), ("intensity", 12, 7), ("ring", 16, 4), ("time", 18, 7)
        ]  # fmt: skip
        points = np.frombuffer(bytes(cloud.data), dtype=layout.dtype)
        expected = layout.records(_scan(job, 0, k).cloud, rows=16)
        assert cloud.width == len(expected) > 10_000
        for field in layout.dtype.names:
            np.testing.assert_array_equal(points[field], expected[field])

    images = messages["/realsense_d435/depth/image"]
    infos = messages["/realsense_d435/depth/camera_info"]
    for k, ((time_ns, image), (_, info)) in enumerate(zip(images, infos)):
        assert time_ns == round(stamps[k] * 1e9) and _stamp(image.header) == pytest.approx(stamps[k], abs=1e-9)
        assert image.header.frame_id == info.header.frame_id == "realsense_d435_optical"
        assert image.encoding == "32FC1" and image.step == 4 * image.width
        depth = np.frombuffer(bytes(image.data), dtype="<f4").reshape(image.height, image.width)
        expected = _scan(job, 1, k).image
        np.testing.assert_array_equal(depth, expected.values)
        intrinsics = expected.meta.intrinsics
        assert list(info.k) == [intrinsics.fx, 0.0, intrinsics.cx, 0.0, intrinsics.fy, intrinsics.cy, 0.0, 0.0, 1.0]
        assert info.distortion_model == "plumb_bob" and (info.height, info.width) == depth.shape

    by_child = defaultdict(list)
    for time_ns, message in messages["/tf"]:
        for transform in message.transforms:
            assert transform.header.frame_id == "world"
            assert round(_stamp(transform.header) * 1e9) == time_ns
            by_child[transform.child_frame_id].append(transform)
    assert sorted(by_child) == ["realsense_d435", "velodyne_vlp16"]
    for transforms in by_child.values():
        assert [_stamp(t.header) for t in transforms] == pytest.approx(stamps, abs=1e-9)
        for t, when in zip(transforms, stamps):
            position = job.trajectory.at(when).position  # the trajectory at the frame's stamp
            translation = t.transform.translation
            assert [translation.x, translation.y, translation.z] == pytest.approx(list(position), abs=1e-12)
            assert translation.x == pytest.approx(-2.5 + 10.0 * when, abs=1e-9)
    ((_, static),) = messages["/tf_static"]
    (optical,) = static.transforms
    assert (optical.header.frame_id, optical.child_frame_id) == ("realsense_d435", "realsense_d435_optical")
    q = optical.transform.rotation
    assert (q.x, q.y, q.z, q.w) == OPTICAL_ROTATION


def test_the_optical_rotation_turns_the_camera_axes():
    x, y, z, w = OPTICAL_ROTATION
    rotation = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    # optical z (forward) is body x, optical x (right) is body -y, optical y (down) is body -z
    np.testing.assert_allclose(rotation @ [0, 0, 1], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(rotation @ [1, 0, 0], [0, -1, 0], atol=1e-15)
    np.testing.assert_allclose(rotation @ [0, 1, 0], [0, 0, -1], atol=1e-15)


def _job(tmp_path, **changes):
    data = yaml.safe_load(EXAMPLE.read_text())
    data["output"] = str(tmp_path / "a.mcap")
    data.update(changes)
    return data


@pytest.mark.parametrize(
    ("changes", "field"),
    [
        ({"output": "out/{frame}.mcap"}, "sensors[0].output"),
        ({"sensors": ["velodyne_vlp16", {"sensor": "realsense_d435", "output": "c{frame}.exr"}]}, "sensors[1].output"),
        ({"sensors": [{"sensor": "velodyne_vlp16", "name": "a"}, {"sensor": "velodyne_vlp16", "name": "a"}]},
         "sensors[1].frame_id"),
        ({"trajectory": {"poses": [{"time_s": -1.0, "position": [0, 0, 2]}, {"time_s": 0.0, "position": [1, 0, 2]}],
                         "frame_period_s": 0.1}}, "trajectory.poses[0].time_s"),
        ({"layout": "ouster_legacy"}, "layout"),
        ({"layout": "velodyne", "fields": ["normal"]}, "fields"),
        ({"depth_encoding": "mono8"}, "depth_encoding"),
    ],
)  # fmt: skip
def test_bad_bag_jobs_name_the_key(tmp_path, changes, field):
    with pytest.raises(InvalidInputError) as caught:
        load_job(_job(tmp_path, **changes), base_dir=EXAMPLE.parent)
    assert caught.value.field == field, caught.value


def test_a_failed_bag_job_leaves_no_file(tmp_path, monkeypatch):
    job = load_job(_job(tmp_path), base_dir=EXAMPLE.parent)
    import sensorsim.jobs.runner as runner

    calls = []

    def failing_scan(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise RuntimeError("the second frame fails")
        return scan(*args, **kwargs)

    monkeypatch.setattr(runner, "scan", failing_scan)
    with pytest.raises(RuntimeError):
        run_job(job)
    assert list(tmp_path.iterdir()) == []


def test_a_poses_bag_in_the_world_frame_with_16uc1_depth_and_the_livox_layout(tmp_path):
    camera = {"type": "depth_camera", "name": "cam", "frame_id": "front/depth", "width_px": 32, "height_px": 24,
              "hfov_deg": 70.0, "depth_min_m": 0.2, "depth_max_m": 60.0}  # fmt: skip
    data = {
        "scene": "builtin:street",
        "sensors": ["livox_mid40", {"sensor": camera}],
        "poses": [[0.0, -2.2, 1.97], [1.0, -2.2, 1.97]],
        "output": str(tmp_path / "poses.mcap"),
        "frame": "world",
        "layout": "livox",
        "depth_encoding": "16UC1",
    }
    job = load_job(data, base_dir=tmp_path)
    run_job(job)
    store = typesys.get_typestore(typesys.Stores.ROS2_HUMBLE)
    messages = defaultdict(list)
    with rosbag2.Reader(tmp_path) as reader:
        for connection, time_ns, raw in reader.messages():
            messages[connection.topic].append((time_ns, store.deserialize_cdr(raw, connection.msgtype)))
    assert sorted(messages) == ["/cam/depth/camera_info", "/cam/depth/image", "/livox_mid40/points", "/tf",
                                "/tf_static"]  # fmt: skip
    assert {time_ns for items in messages.values() for time_ns, _ in items} == {0}  # poses: every frame at 0
    for k, (_, cloud) in enumerate(messages["/livox_mid40/points"]):
        assert cloud.header.frame_id == "world" and cloud.point_step == 20
        points = np.frombuffer(bytes(cloud.data), dtype=LAYOUTS["livox"].dtype)
        result = scan(open_scene(job.scene), job.sensors[0].config, job.poses[k], frame="world", seed=[0, 0, k])
        expected = LAYOUTS["livox"].records(result.cloud, rows=1)
        for field in expected.dtype.names:
            np.testing.assert_array_equal(points[field], expected[field])
    for k, (_, image) in enumerate(messages["/cam/depth/image"]):
        assert image.encoding == "16UC1" and image.header.frame_id == "front/depth_optical"
        depth = np.frombuffer(bytes(image.data), dtype="<u2").reshape(24, 32)
        values = scan(open_scene(job.scene), job.sensors[1].config, job.poses[k], seed=[0, 1, k]).image.values
        expected = np.where(np.isfinite(values), np.rint(np.nan_to_num(values) * 1e3), 0).astype(np.uint16)
        np.testing.assert_array_equal(depth, expected)
        assert (depth > 0).any()
    children = [t.child_frame_id for _, m in messages["/tf"] for t in m.transforms]
    assert sorted(children) == ["front/depth", "front/depth", "livox_mid40", "livox_mid40"]
