"""``POST /v1/scenes/{id}/scan`` (a streamed point cloud) and ``POST /v1/scenes/{id}/depth`` (an EXR)."""

from __future__ import annotations

import threading
from collections.abc import Generator, Iterator
from typing import Any, cast

import anyio
from fastapi import APIRouter
from fastapi.responses import Response, StreamingResponse
from starlette.types import Receive, Scope, Send

from sensorsim.api.compute import ComputePool, Lane
from sensorsim.api.deps import ComputeDep, MetricsDep, SceneId, SettingsDep, StoreDep
from sensorsim.api.errors import domain_error_response
from sensorsim.api.schemas import DepthRequest, PoseIn, ScanRequest, errors
from sensorsim.api.settings import Settings
from sensorsim.errors import SensorsimError
from sensorsim.service import framing, scans

router = APIRouter(prefix="/v1/scenes", tags=["scans"])

_SCAN_DESCRIPTION = f"""\
Casts one sweep of the sensor from `pose` (or back-to-back sweeps along `trajectory`) and
streams the measured points. The request is checked completely before the body starts, so every
bad input is a JSON 4xx; after that the status is 200 and the body streams.

`format`: `frames` (default, `{framing.MEDIA_TYPE}`) — length-prefixed frames, one per block
of columns, readable incrementally by any HTTP client (framing below); `pcd`, `ply`, `npy`, `npz`,
`las` — one sweep as a whole file. With `organized: true` every ray gives a point (NaN where
nothing was measured) and the file's first bytes leave before the cast is done; otherwise the
sweep is cast, then sent.

Frames: `kind` (1 ASCII byte) + `length` (uint32 little-endian) + payload. `H` header (JSON,
with the NumPy `dtype` of the records), `S` sweep start (JSON pose), `D` packed records, `E`
error (JSON, last), `Z` end (JSON totals, last). A body without `Z` or `E` was cut off.

A client that hangs up stops the work after the block being cast.
"""


def _limits(settings: Settings) -> scans.Limits:
    return scans.Limits(
        max_rays_per_request=settings.max_rays_per_request,
        request_timeout_s=settings.request_timeout_s,
        threads=settings.threads,
    )


class ProducerStream(StreamingResponse):
    """Streams a blocking generator of chunks, pulled chunk by chunk on one compute lane.

    The first chunk is pulled before the status line is sent, so that an error raised before it
    (a whole-file format is cast before its header: the time limit) is still a JSON error
    answer rather than a 200 with an empty body. The client's disconnect is watched for all
    along: when it comes (or sending fails), ``stop`` is set so that the producer ends at its
    next check, and the generator is closed; a client gone before the first chunk is sent
    nothing (the request is counted as 499).
    """

    def __init__(
        self,
        chunks: Iterator[bytes],
        stop: threading.Event,
        pool: ComputePool,
        *,
        media_type: str,
        headers: dict[str, str],
    ):
        # StreamingResponse's own iterator is not used: __call__ pulls ``chunks`` itself
        super().__init__(iter(()), status_code=200, headers=headers, media_type=media_type)
        # a generator (service.scans.scan_chunks): closing it stops the scan
        self.chunks = cast(Generator[bytes, None, None], chunks)
        self.stop = stop
        self.pool = pool

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        with self.pool.lane() as lane:  # every block of this request on one compute thread
            await self._stream(lane, scope, receive, send)

    async def _stream(self, lane: Lane, scope: Scope, receive: Receive, send: Send) -> None:
        async def watch_disconnect(cancel: anyio.CancelScope) -> None:
            while True:
                message = await receive()
                if message["type"] == "http.disconnect":
                    self.stop.set()
                    cancel.cancel()
                    return

        done = object()

        def pull() -> Any:
            if self.stop.is_set():
                return done
            return next(self.chunks, done)

        try:
            async with anyio.create_task_group() as group:
                group.start_soon(watch_disconnect, group.cancel_scope)
                try:
                    try:
                        chunk = await lane.run(pull)
                    except SensorsimError as error:
                        await domain_error_response(error)(scope, receive, send)
                        group.cancel_scope.cancel()
                        return
                    if self.stop.is_set():  # the client left before the first byte: nothing to start
                        group.cancel_scope.cancel()
                        return
                    await send({"type": "http.response.start", "status": self.status_code, "headers": self.raw_headers})
                    while chunk is not done:
                        await send({"type": "http.response.body", "body": bytes(chunk), "more_body": True})
                        chunk = await lane.run(pull)
                    if not self.stop.is_set():
                        await send({"type": "http.response.body", "body": b"", "more_body": False})
                except OSError:
                    self.stop.set()
                group.cancel_scope.cancel()
        finally:
            self.stop.set()
            await lane.run(self.chunks.close)


@router.post(
    "/{scene_id}/scan",
    summary="what a sensor measures from a pose (streamed)",
    description=_SCAN_DESCRIPTION,
    responses={
        200: {"content": {framing.MEDIA_TYPE: {}, "application/x-pcd": {}}, "description": "the scan"},
        **errors(400, 404, 413, 422, 503, 504),
    },
    response_class=Response,
)
async def scan(
    scene_id: SceneId, body: ScanRequest, store: StoreDep, settings: SettingsDep, metrics: MetricsDep, pool: ComputeDep
) -> Response:
    plan = await pool.run(
        scans.plan_scan,
        store,
        scene_id,
        sensor=body.sensor,
        poses=body.poses(),
        format=body.format,
        fields=body.fields,
        frame=body.frame,
        organized=body.organized,
        layout=body.layout,
        ideal=body.ideal,
        seed=body.seed,
        limits=_limits(settings),
        reflectivity=body.reflectivity,
        materials=body.materials,
        explain=body.explain,
        weather=body.weather,
        actors=body.actors,
    )
    stop = threading.Event()
    chunks = scans.scan_chunks(plan, stop, on_rays=metrics.rays_cast.inc)
    headers = {
        "Content-Disposition": f'attachment; filename="{plan.file_name}"',
        "X-Sensorsim-Rays": str(plan.total_rays),
        "X-Sensorsim-Sweeps": str(len(plan.sweeps)),
        "Cache-Control": "no-store",
    }
    return ProducerStream(chunks, stop, pool, media_type=plan.media_type, headers=headers)


@router.post(
    "/{scene_id}/depth",
    summary="a depth image (depth camera) or range image (LiDAR) as OpenEXR",
    description=(
        "OpenEXR, float32 channel `Z` in metres: z-depth along the optical axis for a depth camera "
        "(fx, fy, cx, cy in the header), range along the beam for a LiDAR (rows = channels, row 0 the "
        "highest). NaN where nothing was measured. The header also holds the sensor name, scan start "
        "and pose (`position`, `orientation_xyzw`)."
    ),
    responses={
        200: {"content": {scans.EXR_MEDIA_TYPE: {}}, "description": "the image"},
        **errors(400, 404, 413, 422, 503, 504),
    },
    response_class=Response,
)
async def depth(
    scene_id: SceneId, body: DepthRequest, store: StoreDep, settings: SettingsDep, metrics: MetricsDep, pool: ComputeDep
) -> Response:
    data = await pool.run(
        scans.depth_exr,
        store,
        scene_id,
        sensor=body.sensor,
        poses=body.poses(),
        limits=_limits(settings),
        fields=body.fields,
        ideal=body.ideal,
        seed=body.seed,
        on_rays=metrics.rays_cast.inc,
        reflectivity=body.reflectivity,
        materials=body.materials,
    )
    return Response(
        data,
        media_type=scans.EXR_MEDIA_TYPE,
        headers={"Content-Disposition": 'attachment; filename="depth.exr"', "Cache-Control": "no-store"},
    )


__all__ = ["router", "ProducerStream", "PoseIn"]
