"""The web viewer's routes: its page and assets (open, like /docs: they hold no data), the
built-in scenes stored on request (``/v1``, behind the key), and, for ``sensorsim view``, the
routes that serve one local file (included only by :func:`local_viewer_app`).
"""

from __future__ import annotations

from dataclasses import dataclass

from fastapi import APIRouter, FastAPI
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.staticfiles import StaticFiles

from sensorsim.api.deps import ComputeDep, StoreDep
from sensorsim.api.errors import install_error_handlers
from sensorsim.api.schemas import SceneOut, errors
from sensorsim.errors import NotFoundError
from sensorsim.service import framing
from sensorsim.service.builtin_scenes import BUILTIN_NAMES, store_builtin
from sensorsim.viewer import STATIC_DIR
from sensorsim.viewer.local_files import LocalCloud, cloud_frames

#: The page loads nothing from elsewhere: scripts, styles, data and images come from this server.
PAGE_HEADERS = {
    "Content-Security-Policy": (
        "default-src 'self'; img-src 'self' data: blob:; connect-src 'self'; style-src 'self'; "
        "script-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'"
    ),
    "Cache-Control": "no-cache",
}

page = APIRouter(tags=["viewer"])
builtin = APIRouter(prefix="/v1/scenes", tags=["scenes"])


@page.get(
    "/viewer",
    summary="the web viewer (a page; deep link: ?scene=ID|builtin:NAME&sensor=NAME&pose=x,y,z,qx,qy,qz,qw)",
    response_class=FileResponse,
    responses={200: {"content": {"text/html": {}}, "description": "the page"}},
)
async def viewer_page() -> FileResponse:
    return FileResponse(STATIC_DIR / "index.html", media_type="text/html", headers=PAGE_HEADERS)


def mount_assets(app: FastAPI) -> None:
    """Serves ``sensorsim/viewer/static`` at ``/viewer/assets``."""
    app.mount("/viewer/assets", StaticFiles(directory=STATIC_DIR), name="viewer-assets")


@builtin.post(
    "/builtin/{name}",
    response_model=SceneOut,
    status_code=201,
    summary="store a built-in scene (generated: " + ", ".join(BUILTIN_NAMES) + ") and give its record",
    description=(
        "The scenes that the CLI and jobs call `builtin:NAME`, stored like an upload (as binary PLY) "
        "so that the scan, depth and mesh routes take them by id. The bytes are the same each time, "
        "so the id is too: 201 when it was stored now, 200 when it was already there."
    ),
    responses={200: {"model": SceneOut, "description": "already stored"}, **errors(404, 413, 503, 507)},
)
async def store_builtin_scene(name: str, store: StoreDep, pool: ComputeDep) -> JSONResponse:
    record, created = await pool.run(store_builtin, store, name)
    return JSONResponse(
        record.to_dict(), status_code=201 if created else 200, headers={"Location": f"/v1/scenes/{record.id}"}
    )


@dataclass(frozen=True)
class LocalFile:
    """What ``sensorsim view`` shows: a cloud or an image (EXR bytes), and a scene's GLB or None."""

    name: str
    cloud: LocalCloud | None = None
    image: bytes | None = None
    mesh_glb: bytes | None = None


def local_viewer_app(shown: LocalFile) -> FastAPI:
    """An app with the viewer and one file's routes under ``/viewer/local`` (no store, no /v1)."""
    app = FastAPI(title="sensorsim view", docs_url=None, redoc_url=None, openapi_url=None)
    install_error_handlers(app)
    app.include_router(page)
    mount_assets(app)
    local = APIRouter(prefix="/viewer/local")

    @local.get("/info")
    async def info() -> dict:
        return {
            "name": shown.name,
            "kind": "image" if shown.image is not None else "cloud",
            "mesh": shown.mesh_glb is not None,
        }

    @local.get("/cloud")
    async def cloud() -> Response:
        if shown.cloud is None:
            raise NotFoundError("path", "this file is an image, not a cloud")
        return StreamingResponse(cloud_frames(shown.cloud, shown.name), media_type=framing.MEDIA_TYPE)

    @local.get("/image")
    async def image() -> Response:
        if shown.image is None:
            raise NotFoundError("path", "this file is a cloud, not an image")
        return Response(shown.image, media_type="image/x-exr")

    @local.get("/mesh")
    async def mesh() -> Response:
        if shown.mesh_glb is None:
            raise NotFoundError("path", "no --scene was given")
        return Response(shown.mesh_glb, media_type="model/gltf-binary")

    app.include_router(local)
    return app


__all__ = ["page", "builtin", "mount_assets", "LocalFile", "local_viewer_app"]
