"""Liveness, readiness and metrics (open: no API key)."""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import JSONResponse, Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from sensorsim.api.deps import MetricsDep, StoreDep
from sensorsim.geometry.scene import core_available

router = APIRouter(tags=["operations"])


@router.get("/healthz", summary="the process answers")
async def healthz() -> dict:
    return {"status": "ok"}


@router.get("/readyz", summary="the store is open and the native ray caster loads", responses={503: {}})
async def readyz(request: Request, store: StoreDep) -> JSONResponse:
    checks = {"store": store.is_open, "native_core": core_available()}
    ready = all(checks.values())
    return JSONResponse(
        {"status": "ready" if ready else "not_ready", "checks": checks}, status_code=200 if ready else 503
    )


@router.get("/metrics", summary="Prometheus metrics", response_class=Response)
async def metrics(metrics: MetricsDep) -> Response:
    return Response(generate_latest(metrics.registry), media_type=CONTENT_TYPE_LATEST)
