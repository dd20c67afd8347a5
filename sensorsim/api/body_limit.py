"""A bound on request bodies other than scene uploads (scan and depth requests, trajectories).

FastAPI reads a JSON body whole, and parses and validates it on the event loop, before a route
runs: without a bound, one request could make the server hold gigabytes and stall every other
request while it parses them. This pure ASGI middleware answers 413 in the common error shape
(field ``body``) when a declared ``Content-Length`` is past the limit, and when a body without
one (chunked) passes it while it is read. Scene uploads are left alone: :mod:`sensorsim.api.uploads`
streams them to disk under their own limit.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from fastapi.responses import JSONResponse

from sensorsim.api.errors import error_body


class BodyLimitMiddleware:
    """``max_bytes`` : the largest body; ``exempt(scope)`` : True for requests not to check."""

    def __init__(self, app: Any, max_bytes: int, exempt: Callable[[dict], bool]):
        self.app = app
        self.max_bytes = max_bytes
        self.exempt = exempt

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] != "http" or self.exempt(scope):
            await self.app(scope, receive, send)
            return
        declared = _content_length(scope)
        if declared is not None:  # the server holds the body to its declared length
            if declared > self.max_bytes:
                await self._refuse(scope, receive, send, f"the request body ({declared} bytes) is")
                return
            await self.app(scope, receive, send)
            return
        parts, size = [], 0
        while True:
            message = await receive()
            if message["type"] != "http.request":  # the client left before the body ended
                return
            size += len(message.get("body", b""))
            if size > self.max_bytes:
                await self._refuse(scope, receive, send, "the request body is")
                return
            parts.append(message.get("body", b""))
            if not message.get("more_body", False):
                break
        body: dict[str, object] | None = {"type": "http.request", "body": b"".join(parts), "more_body": False}

        async def replay() -> dict:
            nonlocal body
            if body is not None:
                message, body = body, None
                return message
            return await receive()

        await self.app(scope, replay, send)

    async def _refuse(self, scope: dict, receive: Callable, send: Callable, what: str) -> None:
        detail = f"{what} larger than the limit of {self.max_bytes} bytes"
        # the rest of the body is never read, so the connection cannot serve another request
        response = JSONResponse(
            error_body("limit_exceeded", detail, "body"), status_code=413, headers={"Connection": "close"}
        )
        await response(scope, receive, send)


def _content_length(scope: dict) -> int | None:
    for name, value in scope.get("headers", []):
        if name == b"content-length":
            text = value.decode("latin-1").strip()
            return int(text) if text.isdigit() else None
    return None
