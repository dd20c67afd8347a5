"""The sensor layer: configs and presets, poses and trajectories, and the rays of one scan.

NumPy and pydantic, plus the native row copies and measurement kernel that the geometry package
offers (the only way it reaches the core): a config becomes a sensor model (:func:`sensor_model`,
one class per kind behind :class:`SensorModel`), which makes rays (:func:`make_beams` ->
:class:`BeamSet`) and turns hits into measurements, and never casts them. One scan, from plan to
records, is :class:`sensorsim.sensors.scan.ScanPipeline`.

    from sensorsim.sensors import load_sensor, make_beams, Pose
    beams = make_beams(load_sensor("velodyne_vlp16"), Pose([0, 0, 1.8]))
    hits = scene.cast_rays(beams.origins, beams.directions)
"""

from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.config import (
    MAX_RAYS_PER_SCAN,
    ChannelConfig,
    DepthCameraConfig,
    DetectionConfig,
    DivergenceConfig,
    PatternLidarConfig,
    PhysicsConfig,
    RasterPattern,
    RosettePattern,
    SensorConfig,
    SpinningLidarConfig,
    list_presets,
    load_sensor,
    presets_dir,
    validate_sensor,
)
from sensorsim.sensors.pose import Pose, PoseArray, TimedPose, Trajectory
from sensorsim.sensors.sensor_models import SensorModel, make_beams, sensor_model

__all__ = [
    "BeamSet",
    "ChannelConfig",
    "DepthCameraConfig",
    "DetectionConfig",
    "DivergenceConfig",
    "MAX_RAYS_PER_SCAN",
    "PatternLidarConfig",
    "PhysicsConfig",
    "Pose",
    "PoseArray",
    "RasterPattern",
    "RosettePattern",
    "SensorConfig",
    "SensorModel",
    "SpinningLidarConfig",
    "TimedPose",
    "Trajectory",
    "list_presets",
    "load_sensor",
    "make_beams",
    "presets_dir",
    "sensor_model",
    "validate_sensor",
]
