"""``/v1/scenes``: upload, list, describe, delete stored scenes."""

from __future__ import annotations

from fastapi import APIRouter, Request, Response
from fastapi.responses import JSONResponse
from starlette.concurrency import run_in_threadpool

from sensorsim.api.deps import ComputeDep, SceneId, StoreDep
from sensorsim.api.schemas import SceneList, SceneOut, errors
from sensorsim.api.uploads import receive_upload, upload_openapi

router = APIRouter(prefix="/v1/scenes", tags=["scenes"])


@router.post(
    "",
    status_code=201,
    response_model=SceneOut,
    summary="store a mesh as a scene",
    description=(
        "Multipart form field `file`: OBJ, PLY, STL, GLB or glTF. Answers 201 with the new scene, "
        "or 200 with the existing one when the same bytes in the same format were stored before "
        "(the id is content-addressed). The scene is durable on disk before the answer leaves."
    ),
    responses={200: {"model": SceneOut, "description": "already stored"}, **errors(400, 413, 415, 422, 503, 507)},
    openapi_extra=upload_openapi(),
)
async def upload_scene(request: Request, store: StoreDep, pool: ComputeDep) -> JSONResponse:
    upload = await receive_upload(request, store)
    record, created = await pool.run(store.commit, upload)
    return JSONResponse(
        record.to_dict(),
        status_code=201 if created else 200,
        headers={"Location": f"/v1/scenes/{record.id}"},
    )


@router.get(
    "", response_model=SceneList, response_model_exclude_none=True, summary="every stored scene", responses=errors()
)
async def list_scenes(store: StoreDep) -> dict:
    records = await run_in_threadpool(store.list)
    listed = []
    for record in records:
        entry = record.to_dict()
        entry["stats"].pop("geometry_names", None)  # can be thousands long: GET one scene for it
        listed.append(entry)
    return {"scenes": listed}


@router.get("/{scene_id}", response_model=SceneOut, summary="one stored scene", responses=errors(404, 422))
async def get_scene(scene_id: SceneId, store: StoreDep) -> dict:
    return (await run_in_threadpool(store.get, scene_id)).to_dict()


@router.delete("/{scene_id}", status_code=204, summary="remove a stored scene", responses=errors(404, 422))
async def delete_scene(scene_id: SceneId, store: StoreDep) -> Response:
    await run_in_threadpool(store.delete, scene_id)
    return Response(status_code=204)
