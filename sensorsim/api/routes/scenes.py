"""``/v1/scenes``: upload, list, describe, delete stored scenes, and a scene's mesh for display."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query, Request, Response
from fastapi.responses import JSONResponse
from starlette.concurrency import run_in_threadpool

from sensorsim.api.deps import ComputeDep, SceneId, StoreDep
from sensorsim.api.schemas import SceneList, SceneOut, errors
from sensorsim.api.uploads import receive_upload, upload_openapi
from sensorsim.viewer.glb import DEFAULT_MAX_TRIANGLES
from sensorsim.viewer.scene_mesh import MESH_MEDIA_TYPE, stored_scene_glb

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


@router.get(
    "/{scene_id}/mesh",
    summary="the scene's mesh for display (binary glTF, decimated beyond max_triangles)",
    description=(
        "A GLB (`model/gltf-binary`): one glTF mesh per geometry, float32 positions relative to an "
        "anchor held in the nodes' `translation`, uint32 indices; the root node turns the scene's z up "
        "into glTF's y up. Beyond `max_triangles` the mesh is decimated by vertex clustering "
        "(`asset.extras`: `triangles`, `triangles_shown`, `decimated`, `cell_m`). For display, not for "
        "scanning: the scans use the stored mesh itself."
    ),
    response_class=Response,
    responses={200: {"content": {MESH_MEDIA_TYPE: {}}, "description": "the mesh"}, **errors(404, 422)},
)
async def get_scene_mesh(
    scene_id: SceneId,
    store: StoreDep,
    pool: ComputeDep,
    max_triangles: Annotated[
        int, Query(ge=1, le=50_000_000, description="most triangles sent (the mesh is decimated beyond)")
    ] = DEFAULT_MAX_TRIANGLES,
) -> Response:
    data = await pool.run(stored_scene_glb, store, scene_id, max_triangles=max_triangles)
    return Response(data, media_type=MESH_MEDIA_TYPE, headers={"Cache-Control": "no-cache"})
