"""``create_app(settings)``: the FastAPI application factory.

The lifespan opens the scene store (creating the data folder and recovering from a crash) and
closes it on shutdown, and starts the pool of compute threads (``sensorsim.api.compute``); routes
reach them, the settings and the metrics through ``app.state``.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

import anyio
from fastapi import Depends, FastAPI

from sensorsim import __version__
from sensorsim.allocator import tune_allocator
from sensorsim.api.body_limit import BodyLimitMiddleware
from sensorsim.api.compute import ComputePool
from sensorsim.api.errors import install_error_handlers
from sensorsim.api.metrics import Metrics, RequestMiddleware
from sensorsim.api.routes import health, scans, scenes, sensors
from sensorsim.api.schemas import document_sensor_configs
from sensorsim.api.security import require_api_key
from sensorsim.api.settings import Settings
from sensorsim.service.store import SceneStore

DESCRIPTION = """\
LiDAR and depth-sensor simulation over stored scenes.

Upload a mesh once (`POST /v1/scenes`), then ask what a sensor sees from a pose
(`POST /v1/scenes/{id}/scan`, `POST /v1/scenes/{id}/depth`). Every error is JSON
`{"error", "detail", "field"}`. When the server has an API key, `/v1` needs header `X-API-Key`.
"""


def create_app(settings: Settings | None = None) -> FastAPI:
    """A new app for ``settings`` (default: read from ``SENSORSIM_*`` environment variables)."""
    settings = settings if settings is not None else Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        tune_allocator()  # every worker process: freed arrays reused, not faulted in again (sensorsim.allocator)
        store = SceneStore(
            settings.data_dir,
            max_upload_bytes=settings.max_upload_bytes,
            max_triangles=settings.max_triangles,
            cache_size=settings.scene_cache_size,
            threads=settings.threads,
        )
        compute = app.state.compute = ComputePool(settings.compute_threads)
        app.state.store = store.open()
        try:
            yield
        finally:
            # the compute first (what is running may still read the store), off the event loop
            await anyio.to_thread.run_sync(compute.shutdown)
            store.close()

    app = FastAPI(title="sensorsim", version=__version__, description=DESCRIPTION, lifespan=lifespan)
    app.state.settings = settings
    app.state.store = None
    app.state.metrics = Metrics(lambda: app.state.store)
    install_error_handlers(app)

    app.include_router(health.router)
    protected = [Depends(require_api_key)]
    app.include_router(scenes.router, dependencies=protected)
    app.include_router(scans.router, dependencies=protected)
    app.include_router(sensors.router, dependencies=protected)
    # every route with its full path, for the Allow header of a 405 (sensorsim.api.errors)
    app.state.routes = [route for router in (health, scenes, scans, sensors) for route in router.router.routes]
    _document(app)
    app.add_middleware(BodyLimitMiddleware, max_bytes=settings.max_request_bytes, exempt=_is_upload)
    app.add_middleware(RequestMiddleware, metrics=app.state.metrics)  # outermost: times and logs everything
    return app


def _is_upload(scope: dict) -> bool:
    """A scene upload, which streams to disk under its own limit (``max_upload_bytes``)."""
    return scope.get("method") == "POST" and scope.get("path", "").rstrip("/") == "/v1/scenes"


def _document(app: FastAPI) -> None:
    """The app's OpenAPI document, with what FastAPI cannot infer added (once, when first asked)."""
    generate = app.openapi

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            document_sensor_configs(generate())
        assert app.openapi_schema is not None, "FastAPI keeps the document it generates"
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]
