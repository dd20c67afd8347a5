"""Request and response bodies of the HTTP API (pydantic models; the OpenAPI document shows them)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from sensorsim.sensors.pose import TimedPose
from sensorsim.service.actors import ActorRequest


class ErrorOut(BaseModel):
    """Every error answer."""

    error: str = Field(description="machine-readable code: invalid_input, not_found, limit_exceeded, ...")
    detail: str = Field(description="what is wrong, naming the value")
    field: str | None = Field(None, description="the offending field (dotted path), when there is one")


#: ``responses=`` for routes, so the OpenAPI document lists the error shape
ERRORS: dict[int | str, dict[str, Any]] = {
    status: {"model": ErrorOut, "description": text}
    for status, text in (
        (400, "malformed request (e.g. a body that is not JSON)"),
        (401, "missing or wrong X-API-Key (only when the server has a key)"),
        (404, "no such scene or sensor"),
        (413, "larger than a configured limit"),
        (415, "unsupported media type"),
        (422, "invalid input, field named"),
    )
}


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


#: a pose in a request: the one pose model of the sensor layer (what job files use too)
PoseIn = TimedPose


class _SensorRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    sensor: str | dict[str, Any] = Field(
        description="a preset name (GET /v1/sensors) or an inline sensor config (the YAML file's content as JSON)"
    )
    pose: PoseIn | None = Field(None, description="one pose (without time_s); give this or trajectory")
    trajectory: list[PoseIn] | None = Field(
        None,
        description="two or more timestamped poses (time_s each, increasing): back-to-back sweeps over their time "
        "span (a depth camera: one frame per pose)",
        min_length=2,
        max_length=100_000,
    )
    ideal: bool = Field(False, description="turn every random effect off (ground truth)")
    seed: int | None = Field(None, ge=0, le=2**63 - 1, description="seed of the random effects")

    @field_validator("pose")
    @classmethod
    def _single_pose_has_no_time(cls, value: PoseIn | None) -> PoseIn | None:
        if value is not None and value.time_s is not None:
            raise ValueError("time_s belongs to the poses of a trajectory; a single pose has none")
        return value

    @field_validator("trajectory")
    @classmethod
    def _timestamped_in_order(cls, value: list[PoseIn] | None) -> list[PoseIn] | None:
        if value is None:
            return value
        times = [p.time_s for p in value]
        if None in times:
            raise ValueError(f"every pose of a trajectory needs time_s; trajectory[{times.index(None)}] has none")
        for k in range(1, len(times)):
            if not times[k] > times[k - 1]:  # type: ignore[operator]
                raise ValueError(f"time_s must increase: trajectory[{k}] has {times[k]!r} after {times[k - 1]!r}")
        return value

    @model_validator(mode="after")
    def _one_of_pose_or_trajectory(self):
        if (self.pose is None) == (self.trajectory is None):
            raise ValueError("give exactly one of 'pose' and 'trajectory'")
        return self

    def poses(self) -> list[PoseIn]:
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
    actors: list[ActorRequest] = Field(
        default_factory=list,
        description="stored scenes moving through the scene on trajectories; each beam sees each where it is "
        "when the beam fires (fields actor_id, velocity)",
    )


class DepthRequest(_SensorRequest):
    fields: list[str] | None = Field(
        None, description="extra EXR channels: intensity, range, primitive_id, geometry_id, normal, ...", max_length=16
    )
