"""Dependencies of the routes, as ``Annotated`` aliases."""

from __future__ import annotations

from typing import Annotated

from fastapi import Depends, Path, Request

from sensorsim.api.compute import ComputePool
from sensorsim.api.metrics import Metrics
from sensorsim.api.settings import Settings
from sensorsim.service.sensors import PRESET_NAME
from sensorsim.service.store import SCENE_ID_PATTERN, SceneStore


def get_settings(request: Request) -> Settings:
    return request.app.state.settings


def get_store(request: Request) -> SceneStore:
    return request.app.state.store


def get_metrics(request: Request) -> Metrics:
    return request.app.state.metrics


def get_compute(request: Request) -> ComputePool:
    return request.app.state.compute


SettingsDep = Annotated[Settings, Depends(get_settings)]
StoreDep = Annotated[SceneStore, Depends(get_store)]
MetricsDep = Annotated[Metrics, Depends(get_metrics)]
ComputeDep = Annotated[ComputePool, Depends(get_compute)]

#: path parameters, with the patterns the service checks (so that the OpenAPI document says them)
SceneId = Annotated[
    str, Path(pattern=SCENE_ID_PATTERN.pattern, description="a stored scene's id: 64 lower-case hex digits")
]
PresetName = Annotated[
    str,
    Path(pattern=PRESET_NAME.pattern, description="a preset name: lower-case letters, digits, '_' and '-'"),
]
