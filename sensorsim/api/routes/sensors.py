"""``/v1/sensors``: the sensor presets and their configs."""

from __future__ import annotations

from fastapi import APIRouter
from starlette.concurrency import run_in_threadpool

from sensorsim.api.deps import PresetName
from sensorsim.api.schemas import errors
from sensorsim.service import sensors as sensor_service

router = APIRouter(prefix="/v1/sensors", tags=["sensors"])


@router.get("", summary="the sensor presets", responses=errors())
async def list_sensors() -> dict:
    return {"sensors": await run_in_threadpool(sensor_service.list_sensors)}


@router.get("/{name}", summary="one preset's config", responses=errors(404, 422))
async def get_sensor(name: PresetName) -> dict:
    config = await run_in_threadpool(sensor_service.preset, name)
    return {"name": name, **sensor_service.describe(config)}
