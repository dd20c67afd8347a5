"""The job file: a typed model of ``sensorsim run JOB.yaml``, validated in full before any ray is cast.

A job names a scene, one or more sensors, where they are (a list of poses, or a trajectory)
and where each frame goes::

    scene: builtin:street            # or a mesh file, relative to the job file
    sensors:
      - velodyne_vlp16               # a preset name, a YAML file (relative to the job file) ...
      - sensor: realsense_d435       # ... or a mapping: the sensor, and its own output pattern
        output: out/{sensor}_{frame:04d}.exr
    poses:                           # frame k is a scan from pose k: [x, y, z], [x, y, z, qx, qy, qz, qw]
      - [0.0, -2.2, 1.97]            #   or {position: [...], orientation: [...]} (ROS order x, y, z, w)
    # trajectory:                    # or: timestamped poses, scans back to back along them
    #   poses: [{time_s: 0.0, position: [...]}, {time_s: 1.0, position: [...]}]
    #   frame_period_s: 0.1          # default: each sensor's scan duration (a camera needs one)
    #   max_frames: 10               # optional cap per sensor
    output: out/{sensor}_{frame:04d}.pcd   # placeholders {sensor}, {frame}, {time} (scan start, s)
    seed: 0                          # frame k of sensor i draws from default_rng([seed, i, k])
    frame: sensor                    # or world: the coordinate frame of the points
    fields: [range]                  # optional point fields / image channels
    ideal: false                     # true: no noise, dropout or quantisation (ground truth)
    explain: false                   # true: every beam's records with their reason (sensorsim.sensors.explain)
    reflectivity: 0.5                # an albedo in [0, 1], or {geometry name or id: albedo, default: albedo}
    materials: {road: asphalt, sign: retroreflective_sheeting}   # geometry name or id -> material
                                     #   (built-in name or {reflectivity, retroreflective, retro_gain, ...})
    threads: null                    # cast threads (default: all cores)
    weather: {fog_visibility_m: 50}  # optional: fog, rain_mm_h, snow_mm_h on every LiDAR
    layout: sensorsim                # or a driver's point record: velodyne, ouster_original, ouster_native, livox
    depth_encoding: 32FC1            # a bag's depth images: 32FC1 (metres) or 16UC1 (millimetres)

An ``output`` ending in ``.mcap`` makes the job one ROS 2 bag of every sensor
(:mod:`sensorsim.jobs.bag`) instead of a file per frame.
    cluster: null                    # local, local:N or tcp://HOST:PORT: run on Dask (sensorsim.jobs.cluster)
    actors:                          # optional: meshes that move through the scene
      - mesh: car.obj                #   a mesh file (relative to the job file), or scene: builtin:NAME / a file
        name: car                    #   optional: what geometry names and reflectivity call it
        trajectory:                  #   timed poses (position linear, orientation slerp), or one
          - {time_s: 0.0, position: [0, 5, 0]}   # pose without time_s: an actor standing still
          - {time_s: 1.0, position: [20, 5, 0]}

The format of each file follows its extension (``sensorsim.jobs.outputs``). Mesh and sensor
paths are relative to the job file; output paths are relative to the current directory (where
the job is run from), and missing folders are made.

:func:`load_job` turns every problem into one :class:`~sensorsim.errors.InvalidInputError` whose
field is the key path in the file (``sensors[1].output``, ``trajectory.poses[2].time_s``, or a
sensor config's own key path behind ``sensors[i].``), so the CLI prints one line, never a traceback.
"""

from __future__ import annotations

import re
import string
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from sensorsim.errors import InvalidInputError
from sensorsim.io.formats import of_path
from sensorsim.io.layouts import DEFAULT_LAYOUT, PointLayout, fields_for, point_layout
from sensorsim.jobs.bag import check_bag_outputs, is_bag
from sensorsim.jobs.cluster import parse_cluster
from sensorsim.jobs.outputs import product_of
from sensorsim.jobs.runner import Frame, plan_frames
from sensorsim.jobs.scenes import check_scene_spec, scene_path
from sensorsim.sensors.actor_points import split_fields
from sensorsim.sensors.config import SensorConfig, invalid_input, is_sensor_path, load_sensor, read_yaml
from sensorsim.sensors.materials import check_albedos, check_materials
from sensorsim.sensors.measure import optional_fields, reflectivity_table
from sensorsim.sensors.pose import Pose, TimedPose, Trajectory, motion_of, trajectory_of
from sensorsim.sensors.scan import weather_physics
from sensorsim.sensors.sensor_models import sensor_model
from sensorsim.sensors.weather import Weather, as_weather

PLACEHOLDERS = ("sensor", "frame", "time")


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


class TrajectoryEntry(_Model):
    poses: list[TimedPose] = Field(min_length=2, description="timed poses (time_s each)")
    frame_period_s: float | None = Field(default=None, gt=0.0, description="time between frame starts")
    max_frames: int | None = Field(default=None, ge=1, description="at most this many frames per sensor")


class SensorEntry(_Model):
    sensor: str | dict[str, Any] = Field(description="preset name, YAML path, or an inline config")
    output: str | None = Field(default=None, min_length=1, description="this sensor's output pattern")
    name: str | None = Field(default=None, min_length=1, description="what {sensor} stands for")


class ActorEntry(_Model):
    """An actor: a mesh file or a scene (builtin:NAME or a file), and how it moves."""

    mesh: str | None = Field(default=None, min_length=1, description="a mesh file")
    scene: str | None = Field(default=None, min_length=1, description="builtin:NAME or a scene file")
    name: str | None = Field(default=None, min_length=1, description="its geometry name")
    trajectory: list[TimedPose] = Field(min_length=1, description="timed poses, or one pose without time_s")


class JobFile(_Model):
    """The job file's schema (after :func:`_normalise`: sensors and poses as mappings)."""

    scene: str = Field(min_length=1)
    sensors: list[SensorEntry] = Field(min_length=1)
    poses: list[TimedPose] | None = Field(default=None, min_length=1, description="poses without time_s")
    trajectory: TrajectoryEntry | None = None
    output: str | None = Field(default=None, min_length=1)
    seed: int = Field(default=0, ge=0)
    frame: Literal["sensor", "world"] = "sensor"
    fields: list[str] = Field(default_factory=list)
    ideal: bool = False
    explain: bool = False
    reflectivity: float | dict[int | str, float] | None = None
    materials: dict[int | str, str | dict[str, Any]] | None = None
    threads: int | None = Field(default=None, ge=1)
    weather: dict[str, Any] | None = Field(default=None, description="fog_visibility_m, rain_mm_h, snow_mm_h")
    layout: str = Field(default=DEFAULT_LAYOUT, description="point layout: sensorsim, or a driver's")
    depth_encoding: Literal["32FC1", "16UC1"] = Field(default="32FC1", description="a bag's depth images")
    cluster: str | None = Field(default=None, description="local, local:N, tcp://HOST:PORT or none")
    actors: list[ActorEntry] = Field(default_factory=list)


# ---------------------------------------------------------------- the resolved job


@dataclass(frozen=True)
class JobSensor:
    """One sensor of a job: the name ``{sensor}`` stands for, its config, its output pattern."""

    name: str
    config: SensorConfig
    output: str
    key: str  # where it is in the file, "sensors[i]"


@dataclass(frozen=True)
class JobActor:
    """One actor of a job: where its mesh comes from (a path or builtin:NAME), its motion."""

    name: str
    source: str
    motion: Pose | Trajectory
    key: str  # where it is in the file, "actors[i]"


@dataclass(frozen=True)
class Job:
    """A validated job, every path resolved and every frame planned (``frames``, see ``runner``)."""

    scene: str  # builtin:NAME or a mesh path
    sensors: tuple[JobSensor, ...]
    poses: tuple[Pose, ...] | None
    trajectory: Trajectory | None
    frame_period_s: float | None
    max_frames: int | None
    seed: int
    frame: str
    fields: tuple[str, ...]
    ideal: bool
    reflectivity: Any
    threads: int | None
    source: Path | None = None
    materials: Any = None
    explain: bool = False
    cluster: str | None = None  # as given: local[:N], tcp://HOST:PORT or none (see jobs.cluster)
    frames: tuple[Frame, ...] = field(default=())
    weather: Weather | None = None
    layout: PointLayout | None = None  # a driver's point record (None: sensorsim's own)
    depth_encoding: str = "32FC1"
    bag: Path | None = None  # the ROS 2 bag every frame goes to (None: a file per frame)
    actors: tuple[JobActor, ...] = ()


def load_job(source: Any, *, base_dir: str | Path | None = None) -> Job:
    """A :class:`Job` from a YAML file path or a mapping (``base_dir``: what relative paths are
    relative to, default the file's folder or the current directory). InvalidInputError on any problem."""
    path = None
    if isinstance(source, (str, Path)):
        path = Path(source)
        if not path.is_file():
            raise InvalidInputError("job", f"no such job file: {path}")
        try:
            data = read_yaml(path)
        except InvalidInputError as error:
            raise InvalidInputError("job" if error.field == "sensor" else error.field, error.message) from None
        base = Path(base_dir) if base_dir is not None else path.parent
    elif isinstance(source, Mapping):
        data = source
        base = Path(base_dir) if base_dir is not None else Path.cwd()
    else:
        raise InvalidInputError("job", f"must be a YAML file path or a mapping, got {type(source).__name__}")
    if not isinstance(data, Mapping):
        raise InvalidInputError("job", f"a job file holds a mapping of keys, got {type(data).__name__}")
    data = _normalise(dict(data))
    try:
        model = JobFile.model_validate(data)
    except ValidationError as error:
        raise invalid_input(error, data, path.name if path else None, root="job") from None
    job = _resolve(model, base, path)
    job = replace(job, bag=check_bag_outputs(job))
    return replace(job, frames=tuple(plan_frames(job)))


# ---------------------------------------------------------------- before pydantic: short forms


def _normalise(data: dict) -> dict:
    """Short forms to the schema's mappings: ``sensors: [name]`` and ``poses: [[x, y, z, ...]]``."""
    sensors = data.get("sensors")
    if isinstance(sensors, str):
        sensors = [sensors]
    if isinstance(sensors, list):
        for index, entry in enumerate(sensors):
            if not isinstance(entry, (str, Mapping)):
                raise InvalidInputError(
                    f"sensors[{index}]", f"must be a preset name, a YAML file or a mapping with sensor:, got {entry!r}"
                )
        data["sensors"] = [{"sensor": s} if isinstance(s, str) else s for s in sensors]
    poses = data.get("poses")
    if isinstance(poses, list):
        normalised = []
        for index, pose in enumerate(poses):
            if isinstance(pose, list):
                if len(pose) == 3:
                    pose = {"position": pose}
                elif len(pose) == 7:
                    pose = {"position": pose[:3], "orientation": pose[3:]}
                else:
                    raise InvalidInputError(
                        f"poses[{index}]", f"must be [x, y, z] or [x, y, z, qx, qy, qz, qw], got {len(pose)} numbers"
                    )
            normalised.append(pose)
        data["poses"] = normalised
    return data


# ---------------------------------------------------------------- after pydantic: meaning


def _resolve(model: JobFile, base: Path, path: Path | None) -> Job:
    if model.cluster is not None:
        parse_cluster(model.cluster, "cluster")
    scene = scene_path(model.scene, base)
    check_scene_spec(scene, "scene")
    layout = point_layout(model.layout, "layout")
    measured, actor_fields = split_fields(model.fields)  # actor_id, velocity: sensors.actor_points
    fields = fields_for(layout, optional_fields(measured, key="fields"), "fields") + actor_fields
    if isinstance(model.reflectivity, Mapping):  # names are resolved against the scene when it is open
        reflectivity_table(
            {(k if not isinstance(k, str) or k == "default" else 0): v for k, v in model.reflectivity.items()}
        )
    else:
        reflectivity_table(model.reflectivity)
    check_albedos(model.reflectivity)  # albedos in [0, 1]: a retroreflector is a material
    check_materials(model.materials)

    sensors = []
    for index, entry in enumerate(model.sensors):
        key = f"sensors[{index}]"
        spec = entry.sensor
        if isinstance(spec, str) and is_sensor_path(spec):
            spec = str(base / spec) if not Path(spec).is_absolute() else spec
        try:
            config = load_sensor(spec)
        except InvalidInputError as error:
            raise error.under(key, replacing="sensor") from None
        if entry.name is not None:
            name = entry.name
        elif isinstance(entry.sensor, str) and spec == entry.sensor:
            name = entry.sensor  # a preset
        else:
            name = config.name
        output = entry.output or model.output
        if output is None:
            raise InvalidInputError(f"{key}.output", "no output pattern: give output: for the job or for this sensor")
        output_key = f"{key}.output" if entry.output else "output"
        _check_pattern(output, output_key)
        if not is_bag(output):
            sample = output.format(sensor=name, frame=0, time=0.0)
            product = product_of(sample, output_key)
            if model.explain and (product != "cloud" or not of_path(sample, key=output_key).organized):
                raise InvalidInputError(
                    "explain",
                    f"explains every beam, NaN points included: {output_key} {output!r} is not a point cloud "
                    "that holds them",
                )
            if layout is not None and sample.lower().endswith(".las"):
                raise InvalidInputError(output_key, f"LAS holds sensorsim's fields only, not layout {layout.name!r}")
        sensors.append(JobSensor(name=name, config=config, output=output, key=key))
    weather = as_weather(model.weather, "weather")
    for sensor in sensors:
        weather_physics(sensor_model(sensor.config), weather, model.ideal)

    if (model.poses is None) == (model.trajectory is None):
        both = model.poses is not None
        raise InvalidInputError(
            "trajectory" if both else "poses",
            "give either poses (a list) or a trajectory, not both"
            if both
            else "is missing: give poses (a list) or a trajectory",
        )
    poses = None
    trajectory = None
    period = max_frames = None
    if model.poses is not None:
        for i, p in enumerate(model.poses):
            if p.time_s is not None:
                raise InvalidInputError(f"poses[{i}].time_s", "poses have no time; give timed poses as a trajectory")
        poses = tuple(p.pose(field=f"poses[{i}]") for i, p in enumerate(model.poses))
    elif model.trajectory is not None:
        try:
            trajectory = trajectory_of(model.trajectory.poses, field="trajectory.poses")
        except InvalidInputError as error:
            if error.field and error.field.startswith("trajectory.poses"):
                raise  # names the pose already
            numbered = re.fullmatch(r"trajectory\.times_s\[(\d+)\]", error.field or "")
            key = f"trajectory.poses[{numbered.group(1)}].time_s" if numbered else "trajectory.poses"
            raise InvalidInputError(key, error.message) from None
        period = model.trajectory.frame_period_s
        max_frames = model.trajectory.max_frames
    return Job(
        actors=_actors(model.actors, base),
        scene=scene,
        sensors=tuple(sensors),
        poses=poses,
        trajectory=trajectory,
        frame_period_s=period,
        max_frames=max_frames,
        seed=model.seed,
        frame=model.frame,
        fields=fields,
        ideal=model.ideal,
        reflectivity=model.reflectivity,
        threads=model.threads,
        source=path,
        materials=model.materials,
        explain=model.explain,
        weather=weather,
        layout=layout,
        depth_encoding=model.depth_encoding,
        cluster=model.cluster,
    )


def _actors(entries: list[ActorEntry], base: Path) -> tuple[JobActor, ...]:
    actors = []
    for index, entry in enumerate(entries):
        key = f"actors[{index}]"
        if (entry.mesh is None) == (entry.scene is None):
            raise InvalidInputError(
                key, "give either mesh: (a mesh file) or scene: (builtin:NAME or a file), one of them"
            )
        source_key = f"{key}.mesh" if entry.mesh is not None else f"{key}.scene"
        source = scene_path(entry.mesh or entry.scene or "", base)
        if entry.mesh is not None and source.startswith("builtin:"):
            raise InvalidInputError(
                source_key, f"is a mesh file; a built-in scene goes under scene:, got {entry.mesh!r}"
            )
        check_scene_spec(source, source_key)
        try:
            motion = motion_of(entry.trajectory, field=f"{key}.trajectory")
        except InvalidInputError as error:
            if error.field and error.field.startswith(key):
                raise  # names the pose already
            numbered = re.fullmatch(r"trajectory\.times_s\[(\d+)\]", error.field or "")
            where = f"{key}.trajectory[{numbered.group(1)}].time_s" if numbered else f"{key}.trajectory"
            raise InvalidInputError(where, error.message) from None
        name = entry.name or Path(source.removeprefix("builtin:")).stem
        actors.append(JobActor(name=name, source=source, motion=motion, key=key))
    return tuple(actors)


def _check_pattern(pattern: str, key: str) -> None:
    try:
        parsed = list(string.Formatter().parse(pattern))
    except ValueError as error:
        raise InvalidInputError(key, f"{pattern!r} is not a valid pattern: {error}") from None
    for _, name, _, _ in parsed:
        if name is not None and name not in PLACEHOLDERS:
            known = ", ".join("{" + p + "}" for p in PLACEHOLDERS)
            raise InvalidInputError(key, f"unknown placeholder {{{name}}} in {pattern!r}; known: {known}")
    try:
        pattern.format(sensor="sensor", frame=0, time=0.0)
    except (ValueError, TypeError) as error:
        raise InvalidInputError(key, f"{pattern!r} cannot be filled in: {error}") from None
