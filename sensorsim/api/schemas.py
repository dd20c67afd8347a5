"""Request and response bodies of the HTTP API (pydantic models; the OpenAPI document shows them)."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, field_validator, model_validator
from pydantic.json_schema import JsonDict

from sensorsim.io.layouts import LAYOUT_NAMES
from sensorsim.sensors.config import SensorConfig
from sensorsim.sensors.pose import TimedPose
from sensorsim.sensors.weather import Weather
from sensorsim.service.actors import ActorRequest
from sensorsim.service.sensors import PRESET_NAME


class ErrorOut(BaseModel):
    """Every error answer."""

    error: str = Field(description="machine-readable code: invalid_input, not_found, limit_exceeded, ...")
    detail: str = Field(description="what is wrong, naming the value")
    field: str | None = Field(None, description="the offending field (dotted path), when there is one")


#: what each error status means, for the OpenAPI document
_ERROR_TEXT: dict[int, str] = {
    400: "malformed request (e.g. a body that is not JSON)",
    401: "missing or wrong X-API-Key (only when the server has a key)",
    404: "no such scene or sensor",
    413: "larger than a configured limit",
    415: "unsupported media type",
    422: "invalid input, field named",
    503: "the native ray caster is not installed",
    504: "the scan took longer than the configured limit",
    507: "the server's disk is full: nothing was stored",
}


def errors(*statuses: int) -> dict[int | str, dict[str, Any]]:
    """``responses=`` of a route: the error statuses it can answer, each with the error shape
    (every route under ``/v1`` also answers 401 when the server has a key)."""
    return {status: {"model": ErrorOut, "description": _ERROR_TEXT[status]} for status in (401, *statuses)}


class SceneStats(BaseModel):
    model_config = ConfigDict(extra="allow")

    triangles: int
    triangles_kept: int
    left_out_nonfinite: int
    left_out_zero_area: int
    vertices: int
    geometries: int
    geometry_names: list[str] | None = Field(None, description="name of each geometry id (left out of listings)")
    bvh_nodes: int
    memory_bytes: int
    anchor: list[float]
    build_seconds: float
    bounds_min: list[float] | None = None
    bounds_max: list[float] | None = None


class SceneOut(BaseModel):
    id: str = Field(description="sha256 of the format and the uploaded bytes' sha256, 64 hex digits")
    name: str = Field(description="the uploaded file's name (display only)")
    format: str
    bytes: int
    sha256: str = Field(description="sha256 of the uploaded bytes")
    created: str = Field(description="ISO 8601 UTC time the scene was first stored")
    stats: SceneStats


class SceneList(BaseModel):
    scenes: list[SceneOut]


class PoseIn(TimedPose):
    """The pose of a sensor standing still: the one pose model of the sensor layer (what job
    files use too), without a time."""

    time_s: None = Field(None, description="not given: a single pose has no time (a trajectory's poses do)")

    @field_validator("time_s", mode="before")
    @classmethod
    def _no_time(cls, value: object) -> None:
        if value is not None:
            raise ValueError("time_s belongs to the poses of a trajectory; a single pose has none")
        return None


class StampedPoseIn(TimedPose):
    """A pose of a trajectory: the sensor layer's pose model, with its time required."""

    time_s: float = Field(description="seconds; increasing along the trajectory")


#: an albedo (Lambertian reflectivity); a retroreflector is a material, not an albedo above 1
_Albedo = Annotated[float, Field(ge=0.0, le=1.0)]

#: a preset name, as ``GET /v1/sensors`` lists them
_PRESET = Field(min_length=1, max_length=64, pattern=PRESET_NAME.pattern)


#: ``pose`` or ``trajectory``, exactly one of them (not null), as JSON Schema says it
_ONE_MOTION: JsonDict = {
    "oneOf": [
        {
            "required": [given],
            "properties": {given: {"type": "object" if given == "pose" else "array"}, other: {"type": "null"}},
        }
        for given, other in (("pose", "trajectory"), ("trajectory", "pose"))
    ]
}


class _SensorRequest(BaseModel):
    model_config = ConfigDict(extra="forbid", json_schema_extra=_ONE_MOTION)

    sensor: Annotated[str, _PRESET] | dict[str, Any] = Field(
        description="a preset name (GET /v1/sensors) or an inline sensor config (the YAML file's content as JSON)"
    )
    pose: PoseIn | None = Field(None, description="one pose (without time_s); give this or trajectory")
    trajectory: list[StampedPoseIn] | None = Field(
        None,
        description="two or more timestamped poses (time_s each, strictly increasing): back-to-back sweeps over "
        "their time span (a depth camera: one frame per pose)",
        min_length=2,
        max_length=100_000,
    )
    ideal: bool = Field(False, description="turn every random effect off (ground truth)")
    seed: int | None = Field(
        None,
        ge=0,
        le=2**53 - 1,
        description="seed of the random effects (at most 2^53 - 1: exact in every JSON reader)",
    )
    reflectivity: _Albedo | dict[str, _Albedo] | None = Field(
        None,
        description="albedo in [0, 1] of every surface, or {geometry name: albedo, default: albedo}; "
        "a retroreflector is a material",
    )
    materials: dict[str, str | dict[str, Any]] | None = Field(
        None,
        description="{geometry name or 'default': a built-in material name (asphalt, grass, water, "
        "retroreflective_sheeting, ...) or {reflectivity, retroreflective, retro_gain, specular_fraction, "
        "specular_exponent}}",
    )

    @field_validator("sensor", mode="before")
    @classmethod
    def _preset_name_or_config(cls, value: object) -> object:
        # one clear message instead of one per member of the union
        if isinstance(value, str) and not PRESET_NAME.match(value):
            raise ValueError("a preset name is 1 to 64 lower-case letters, digits, '_' and '-'")
        if not isinstance(value, (str, dict)):
            raise ValueError("must be a preset name or a sensor config (a JSON object)")
        return value

    @field_validator("trajectory")
    @classmethod
    def _times_increase(cls, value: list[StampedPoseIn] | None) -> list[StampedPoseIn] | None:
        # the one rule of a request that JSON Schema cannot say (the CI's schemathesis run is told it)
        for k in range(1, len(value or ())):
            earlier, later = value[k - 1].time_s, value[k].time_s  # type: ignore[index]
            if not later > earlier:
                raise ValueError(f"time_s must increase: trajectory[{k}] has {later!r} after {earlier!r}")
        return value

    @model_validator(mode="after")
    def _one_of_pose_or_trajectory(self):
        if (self.pose is None) == (self.trajectory is None):
            raise ValueError("give exactly one of 'pose' and 'trajectory'")
        return self

    def poses(self) -> list[TimedPose]:
        return [self.pose] if self.pose is not None else list(self.trajectory or [])


class ScanRequest(_SensorRequest):
    format: str = Field(
        "frames",
        description="frames (length-prefixed blocks, see the framing doc) or a file format: pcd, ply, npy, ...",
    )
    fields: list[str] | None = Field(
        None, description="per-point fields (default: x, y, z, intensity, ring, time)", max_length=64
    )
    frame: Literal["sensor", "world"] = Field("sensor", description="frame of x, y, z")
    organized: bool = Field(False, description="one point per ray, NaN where nothing was measured (not for las)")
    explain: bool = Field(
        False,
        description="every beam's records (organized), each with its reason code (0 return, 1 no_hit, "
        "2 out_of_range, 3 below_detection, 4 dropout, 5 weather, 6 no_further_echo) and the range_true, "
        "sigma_m, snr and surface_reflectivity computed for it; the end frame counts the beams per reason",
    )
    weather: dict[str, Any] | None = Field(
        None,
        description="weather on a LiDAR: fog_visibility_m, rain_mm_h, snow_mm_h (turns its detection model on; "
        "the points gain weather_return, 1 for a return of the medium)",
    )
    layout: str = Field(
        "sensorsim",
        description="point record: sensorsim's, or a ROS driver's (velodyne, ouster_original, ouster_native, livox; "
        "their fields only: give no fields), for frames, pointcloud2 and the pcd, ply, npy, npz files",
    )
    actors: list[ActorRequest] = Field(
        default_factory=list,
        description="stored scenes moving through the scene on trajectories; each beam sees each where it is "
        "when the beam fires (fields actor_id, velocity)",
    )


class DepthRequest(_SensorRequest):
    fields: list[str] | None = Field(
        None, description="extra EXR channels: intensity, range, primitive_id, geometry_id, normal, ...", max_length=16
    )


def document_sensor_configs(openapi: dict[str, Any]) -> None:
    """Put the sensor config models into an OpenAPI document: a request's inline ``sensor`` is
    validated by the sensor layer (so that its errors name the key path, as for a file), and so
    is typed as a JSON object in the route; the document shows the configs themselves."""
    configs = TypeAdapter(SensorConfig).json_schema(ref_template="#/components/schemas/{model}")
    components = openapi.setdefault("components", {}).setdefault("schemas", {})
    components.update(configs.pop("$defs"))
    components["SensorConfig"] = configs
    for request in ("ScanRequest", "DepthRequest"):
        _refer(components[request]["properties"]["sensor"], "SensorConfig")
    # the weather, as the sensor layer's model says it (validated there too, naming weather.KEY)
    components["Weather"] = Weather.model_json_schema(ref_template="#/components/schemas/{model}")
    _refer(components["ScanRequest"]["properties"]["weather"], "Weather")
    components["ScanRequest"]["properties"]["layout"]["enum"] = list(LAYOUT_NAMES)


def _refer(schema: dict[str, Any], name: str) -> None:
    """``schema``'s JSON-object branch replaced by a reference to the component ``name``."""
    schema["anyOf"] = [
        branch if branch.get("type") != "object" else {"$ref": f"#/components/schemas/{name}"}
        for branch in schema["anyOf"]
    ]
