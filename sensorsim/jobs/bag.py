"""A job's frames as a ROS 2 bag: rosbag2 with MCAP storage (a job whose ``output`` ends in ``.mcap``).

The MCAP file is written at the output path (Foxglove opens it as it is), and a rosbag2
``metadata.yaml`` beside it, so that its folder is a rosbag2 bag (``ros2 bag play FOLDER``;
one bag per folder). The file appears when the job is done: it is written as ``PATH.partial``
and renamed at the end (a failed job leaves no half bag under the name).

Topics (``NAME`` the job's name of the sensor, made a ROS name):

- a LiDAR: ``/NAME/points``, ``sensor_msgs/msg/PointCloud2`` in the job's ``layout``
  (:mod:`sensorsim.io.layouts`), ``frame_id`` the sensor's frame (``frame: world``: the world's);
- a depth camera: ``/NAME/depth/image`` (``sensor_msgs/msg/Image``, ``depth_encoding`` 32FC1 or
  16UC1) and ``/NAME/depth/camera_info`` (``sensor_msgs/msg/CameraInfo``), in the camera's
  optical frame ``FRAME_optical`` (z forward, x right, y down, REP 103), which ``/tf_static``
  places in the camera's body frame once;
- ``/tf`` (``tf2_msgs/msg/TFMessage``): at each frame's stamp, ``world -> FRAME``, the sensor's
  pose at the scan start (what the points are relative to).

Stamps are on the job's time base: a frame's header stamp and its log time are its scan start
(``Frame.start_time_s``: the trajectory's time; 0 for every frame of a ``poses`` job). A sensor's
frame is ``frame_id`` of its config, or its job name made a ROS name. The transform chain is
built by :func:`sensor_transforms`, the one place a base frame (a rig's mount) goes when mounts
come: ``world -> base -> FRAME``.
"""

from __future__ import annotations

import importlib
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from sensorsim.errors import InvalidInputError
from sensorsim.io import ros2
from sensorsim.io.formats import Product
from sensorsim.io.image import DepthImage
from sensorsim.io.layouts import PointLayout
from sensorsim.sensors.scan import ScanResult
from sensorsim.sensors.sensor_models import sensor_model

if TYPE_CHECKING:  # the job model imports this module's checks: imported for types only
    from sensorsim.jobs.model import Job

#: the extension that makes a job's output a bag
BAG_EXTENSION = ".mcap"

#: the fixed frame of every bag
WORLD_FRAME = "world"

#: rosbag2's record of a latched publisher's QoS (keep last 1, reliable, transient local; no
#: deadline, lifespan or lease: ROS's "infinite" durations), so that ``ros2 bag play`` republishes
#: /tf_static to subscribers that join late, as tf2's static broadcaster does
_LATCHED_QOS = yaml.safe_dump(
    [
        {
            "history": 1,
            "depth": 1,
            "reliability": 1,
            "durability": 1,
            **{key: {"sec": 2147483647, "nsec": 4294967295} for key in ("deadline", "lifespan")},
            "liveliness": 1,
            "liveliness_lease_duration": {"sec": 2147483647, "nsec": 4294967295},
            "avoid_ros_namespace_conventions": False,
        }
    ],
    sort_keys=False,
)

#: the camera body -> optical rotation (x, y, z, w): optical z = body x, x = -body y, y = -body z
OPTICAL_ROTATION = (-0.5, 0.5, -0.5, 0.5)


def is_bag(path: str | os.PathLike[str]) -> bool:
    """True when an output path names a bag (its extension is ``.mcap``, any case)."""
    return Path(path).suffix.lower() == BAG_EXTENSION


def sensor_transforms(time_s: float, frame_id: str, position: Any, orientation: Any) -> list[ros2.Transform]:
    """The ``/tf`` transforms of one frame: ``world -> frame_id`` at the sensor's pose.
    (With mounts, this becomes ``world -> base`` from the trajectory and ``base -> frame_id``.)"""
    return [
        ros2.Transform(
            time_s,
            WORLD_FRAME,
            frame_id,
            (float(position[0]), float(position[1]), float(position[2])),
            (float(orientation[0]), float(orientation[1]), float(orientation[2]), float(orientation[3])),
        )
    ]


@dataclass(frozen=True)
class BagSensor:
    """One sensor's place in the bag: its topics' root, its frame, how its messages are made."""

    topic: str  # "/NAME"
    frame_id: str
    product: Product  # "cloud" (a LiDAR) or "image" (a depth camera)
    rows: int
    layout: PointLayout | None


@dataclass
class _Channel:
    topic: str
    schema: str
    latched: bool = False
    id: int = -1
    count: int = 0

    @property
    def qos(self) -> str:
        """rosbag2's ``offered_qos_profiles`` ("": the default profile)."""
        return _LATCHED_QOS if self.latched else ""


@dataclass
class BagWriter:
    """Writes a job's frames to ``path`` (``add`` per scan, ``close`` at the end, ``abort`` on failure).

    cloud_frame : the job's ``frame``: "sensor" (points in the sensor frame) or "world".
    depth_encoding : "32FC1" (metres) or "16UC1" (millimetres).
    """

    path: Path
    sensors: list[BagSensor]
    cloud_frame: str = "sensor"
    depth_encoding: str = "32FC1"
    _channels: dict[str, _Channel] = field(default_factory=dict)
    _times_ns: list[int] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.depth_encoding not in ros2.DEPTH_ENCODINGS:
            raise InvalidInputError(
                "depth_encoding", f"must be one of {', '.join(ros2.DEPTH_ENCODINGS)}, got {self.depth_encoding!r}"
            )
        try:
            mcap_writer = importlib.import_module("mcap.writer")  # the [ros] extra, only when a bag is written
        except ImportError:
            raise InvalidInputError(
                "output", "writing a .mcap bag needs the mcap package: pip install 'sensorsim[ros]'"
            ) from None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._partial = self.path.with_name(self.path.name + ".partial")
        self._file = open(self._partial, "wb")
        self._writer = mcap_writer.Writer(self._file)
        self._writer.start(profile="ros2", library="sensorsim")
        self._schemas = {
            name: self._writer.register_schema(name=name, encoding="ros2msg", data=text.encode("utf-8"))
            for name, text in ros2.SCHEMAS.items()
        }
        self._channel("/tf", "tf2_msgs/msg/TFMessage")
        for sensor in self.sensors:
            if sensor.product == "cloud":
                self._channel(f"{sensor.topic}/points", "sensor_msgs/msg/PointCloud2")
            else:
                self._channel(f"{sensor.topic}/depth/image", "sensor_msgs/msg/Image")
                self._channel(f"{sensor.topic}/depth/camera_info", "sensor_msgs/msg/CameraInfo")
        optical = [
            ros2.Transform(0.0, s.frame_id, optical_frame(s.frame_id), (0.0, 0.0, 0.0), OPTICAL_ROTATION)
            for s in self.sensors
            if s.product == "image"
        ]
        if optical:
            self._channel("/tf_static", "tf2_msgs/msg/TFMessage", latched=True)
            self._message("/tf_static", 0, ros2.tf_message_cdr(optical))

    def _channel(self, topic: str, schema: str, latched: bool = False) -> None:
        channel = _Channel(topic, schema, latched)
        channel.id = self._writer.register_channel(  # the QoS in the channel too, as rosbag2's MCAP storage has it
            topic=topic,
            message_encoding="cdr",
            schema_id=self._schemas[schema],
            metadata={"offered_qos_profiles": channel.qos},
        )
        self._channels[topic] = channel

    def _message(self, topic: str, time_ns: int, data: bytes) -> None:
        channel = self._channels[topic]
        self._writer.add_message(
            channel_id=channel.id, log_time=time_ns, publish_time=time_ns, data=data, sequence=channel.count
        )
        channel.count += 1
        self._times_ns.append(time_ns)

    def add(self, sensor_index: int, time_s: float, result: ScanResult) -> int:
        """One frame of sensor ``sensor_index`` scanned at ``time_s``; returns its points (a cloud)
        or valid pixels (an image)."""
        sensor = self.sensors[sensor_index]
        sec, nanosec = ros2.stamp(time_s, "trajectory")
        time_ns = sec * 1_000_000_000 + nanosec
        if time_ns < 0:
            raise InvalidInputError("trajectory", f"a bag's times start at 0; this frame is at {time_s!r} s")
        meta = result.meta
        transforms = sensor_transforms(time_s, sensor.frame_id, meta.position, meta.orientation)
        self._message("/tf", time_ns, ros2.tf_message_cdr(transforms))
        if sensor.product == "cloud":
            cloud = result.cloud
            assert cloud is not None, "a LiDAR's frame of a bag is scanned for its cloud"
            records = cloud if sensor.layout is None else sensor.layout.records(cloud, rows=sensor.rows)
            frame_id = sensor.frame_id if self.cloud_frame == "sensor" else WORLD_FRAME
            self._message(f"{sensor.topic}/points", time_ns, ros2.pointcloud2_cdr(records, meta, frame_id))
            return int(records.shape[0])
        image = result.image
        if not isinstance(image, DepthImage):
            raise InvalidInputError("output", "a bag holds a camera's depth image; this sensor made none")
        frame_id = optical_frame(sensor.frame_id)
        self._message(f"{sensor.topic}/depth/image", time_ns, ros2.image_cdr(image, frame_id, self.depth_encoding))
        self._message(f"{sensor.topic}/depth/camera_info", time_ns, ros2.camera_info_cdr(image, frame_id))
        return int(np.count_nonzero(np.isfinite(image.values)))

    def close(self) -> None:
        """Finishes the MCAP file, renames it into place and writes ``metadata.yaml`` beside it."""
        self._writer.finish()
        self._file.close()
        os.replace(self._partial, self.path)
        (self.path.parent / "metadata.yaml").write_text(yaml.safe_dump(self._metadata(), sort_keys=False))

    def abort(self) -> None:
        """Closes and removes the unfinished file."""
        self._file.close()
        self._partial.unlink(missing_ok=True)

    def _metadata(self) -> dict[str, Any]:
        """rosbag2's ``metadata.yaml`` (version 5: what ROS 2 Humble writes and later releases read)."""
        start = min(self._times_ns, default=0)
        duration = max(self._times_ns, default=0) - start
        channels = list(self._channels.values())
        return {
            "rosbag2_bagfile_information": {
                "version": 5,
                "storage_identifier": "mcap",
                "duration": {"nanoseconds": duration},
                "starting_time": {"nanoseconds_since_epoch": start},
                "message_count": len(self._times_ns),
                "topics_with_message_count": [
                    {
                        "topic_metadata": {
                            "name": c.topic,
                            "type": c.schema,
                            "serialization_format": "cdr",
                            "offered_qos_profiles": c.qos,
                        },
                        "message_count": c.count,
                    }
                    for c in channels
                ],
                "compression_format": "",
                "compression_mode": "",
                "relative_file_paths": [self.path.name],
                "files": [
                    {
                        "path": self.path.name,
                        "starting_time": {"nanoseconds_since_epoch": start},
                        "duration": {"nanoseconds": duration},
                        "message_count": len(self._times_ns),
                    }
                ],
            }
        }


def optical_frame(frame_id: str) -> str:
    """The optical frame of a camera's body frame (REP 103's ``_optical`` suffix)."""
    return f"{frame_id}_optical"


def topic_name(name: str) -> str:
    """``/NAME``: a ROS topic root from a sensor's job name."""
    return "/" + ros2.frame_name(name)


def check_bag_outputs(job: Job) -> Path | None:
    """The bag of a job (None when it writes files); InvalidInputError for a bag pattern with
    placeholders, sensors writing to different bags or some to files, two sensors in one frame."""
    outputs = [(sensor.key, sensor.output) for sensor in job.sensors]
    bags = [(key, output) for key, output in outputs if is_bag(output)]
    if not bags:
        return None
    for key, output in outputs:
        if not is_bag(output) or output != bags[0][1]:
            raise InvalidInputError(
                f"{key}.output", f"a job writes one bag for all its sensors ({bags[0][1]!r}), got {output!r}"
            )
        if "{" in output:
            raise InvalidInputError(f"{key}.output", f"a bag is one file: no placeholders in {output!r}")
    frames: dict[str, str] = {}
    topics: dict[str, str] = {}
    for sensor in job.sensors:
        frame_id = bag_frame_id(sensor.name, sensor.config.frame_id)
        if frame_id in frames or frame_id == WORLD_FRAME:
            taken = frames.get(frame_id, "the world")
            raise InvalidInputError(
                f"{sensor.key}.frame_id", f"the frame {frame_id!r} is taken (by {taken}); give each sensor its own"
            )
        topic = topic_name(sensor.name)
        if topic in topics:
            raise InvalidInputError(
                f"{sensor.key}.name", f"the topic {topic!r} is taken (by {topics[topic]}); give each sensor a name"
            )
        frames[frame_id], topics[topic] = sensor.key, sensor.key
    if job.trajectory is not None and job.trajectory.start_s < 0.0:
        raise InvalidInputError(
            "trajectory.poses[0].time_s",
            f"a bag's stamps are the trajectory's times, which must not be negative; got {job.trajectory.start_s!r}",
        )
    return Path(bags[0][1])


def open_bag(job: Job) -> BagWriter | None:
    """The bag writer of a job whose output is a bag (``job.bag``), None otherwise."""
    if job.bag is None:
        return None
    sensors = []
    for sensor in job.sensors:
        model = sensor_model(sensor.config)
        sensors.append(
            BagSensor(
                topic=topic_name(sensor.name),
                frame_id=bag_frame_id(sensor.name, sensor.config.frame_id),
                product=model.default_product,
                rows=model.shape[0],
                layout=job.layout,
            )
        )
    return BagWriter(job.bag, sensors, cloud_frame=job.frame, depth_encoding=job.depth_encoding)


def bag_frame_id(name: str, frame_id: str | None) -> str:
    """A sensor's frame in a bag: its config's ``frame_id``, else its job name made a ROS name."""
    return frame_id if frame_id is not None else ros2.frame_name(name)
