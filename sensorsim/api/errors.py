"""The one place where errors become HTTP responses.

Every error the service answers is JSON ``{"error": CODE, "detail": TEXT, "field": NAME or null}``:

=====================================  ======  ============================
exception                              status  ``error``
=====================================  ======  ============================
MalformedRequestError                  400     ``malformed_request``
request body that is not JSON          400     ``malformed_request``
ApiKeyError (missing or wrong key)     401     ``unauthorized``
NotFoundError, unknown route           404     ``not_found``
method not allowed                     405     ``method_not_allowed``
LimitExceededError                     413     ``limit_exceeded``
UnsupportedMediaError                  415     ``unsupported_media_type``
InvalidInputError, request validation  422     ``invalid_input``
StorageFullError (the disk is full)    507     ``insufficient_storage``
FeatureUnavailableError                501     ``not_implemented``
NativeCoreMissingError                 503     ``native_core_missing``
RequestTimeoutError                    504     ``timeout``
any other SensorsimError               400     ``bad_request``
ClientDisconnect (the client left)     499     none: it cannot arrive (counted, logged as info)
anything else (a bug)                  500     ``internal_error`` (logged with its traceback)
=====================================  ======  ============================

Exception classes are matched most specific first (``MalformedRequestError`` is an
``InvalidInputError``, and answers 400, not 422).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.requests import ClientDisconnect
from starlette.responses import Response
from starlette.routing import Match

from sensorsim.errors import (
    FeatureUnavailableError,
    InvalidInputError,
    LimitExceededError,
    MalformedRequestError,
    NativeCoreMissingError,
    NotFoundError,
    RequestTimeoutError,
    SensorsimError,
    StorageFullError,
    UnsupportedMediaError,
)

log = logging.getLogger("sensorsim.api")


class ApiKeyError(SensorsimError):
    """The request lacks the configured API key, or carries a wrong one (HTTP only)."""

    field = "X-API-Key"

    def __init__(self, message: str):
        self.message = message
        super().__init__(message)


#: (exception class, status, error code), most specific first
STATUS_OF: Sequence[tuple[type[BaseException], int, str]] = (
    (MalformedRequestError, 400, "malformed_request"),
    (ApiKeyError, 401, "unauthorized"),
    (NotFoundError, 404, "not_found"),
    (LimitExceededError, 413, "limit_exceeded"),
    (UnsupportedMediaError, 415, "unsupported_media_type"),
    (InvalidInputError, 422, "invalid_input"),
    (FeatureUnavailableError, 501, "not_implemented"),
    (NativeCoreMissingError, 503, "native_core_missing"),
    (RequestTimeoutError, 504, "timeout"),
    (StorageFullError, 507, "insufficient_storage"),
    (SensorsimError, 400, "bad_request"),
)

_HTTP_CODES = {
    400: "malformed_request",
    401: "unauthorized",
    404: "not_found",
    405: "method_not_allowed",
    413: "limit_exceeded",
    415: "unsupported_media_type",
    422: "invalid_input",
}


def error_body(error: str, detail: str, field: str | None = None) -> dict:
    return {"error": error, "detail": detail, "field": field}


def status_of(exc: BaseException) -> tuple[int, str]:
    for cls, status, code in STATUS_OF:
        if isinstance(exc, cls):
            return status, code
    return 500, "internal_error"


def domain_error_response(exc: BaseException) -> JSONResponse:
    """The JSON response for any exception (also used inside streamed bodies' first step)."""
    status, code = status_of(exc)
    if status == 500:
        return JSONResponse(error_body(code, "internal server error", None), status_code=500)
    detail = getattr(exc, "message", None) or str(exc)
    field = getattr(exc, "field", None)
    headers = {"WWW-Authenticate": 'ApiKey header="X-API-Key"'} if status == 401 else None
    return JSONResponse(error_body(code, detail, field), status_code=status, headers=headers)


def validation_field(loc: Sequence[Any]) -> str | None:
    """``("body", "pose", "position", 1)`` -> ``"pose.position[1]"``."""
    parts = list(loc)
    if parts and parts[0] in ("body", "path", "query", "header", "cookie"):
        parts = parts[1:]
    text = ""
    for part in parts:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += ("." if text else "") + str(part)
    return text or None


def _safe_input(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."


def validation_response(errors: Sequence[dict]) -> JSONResponse:
    """A FastAPI/pydantic validation failure in the common error shape (first error's field)."""
    errors = list(errors) or [{"loc": (), "msg": "invalid request", "type": "value_error"}]
    if any(e.get("type") in ("json_invalid", "json_type") for e in errors):
        first = next(e for e in errors if e.get("type") in ("json_invalid", "json_type"))
        detail = "the request body is not valid JSON"
        if first.get("ctx", {}).get("error"):
            detail += f": {first['ctx']['error']}"
        return JSONResponse(error_body("malformed_request", detail, None), status_code=400)
    whole_body = [e for e in errors if tuple(e.get("loc", ())) == ("body",)]
    for e in whole_body:
        if e.get("type") == "missing":
            return JSONResponse(
                error_body("malformed_request", "the request body is empty; send a JSON object", None), status_code=400
            )
        if isinstance(e.get("input"), (bytes, bytearray)):
            return JSONResponse(
                error_body(
                    "malformed_request", "the request body must be a JSON object (Content-Type: application/json)", None
                ),
                status_code=400,
            )
    messages = []
    for e in errors[:5]:
        field = validation_field(e.get("loc", ()))
        message = str(e.get("msg", "invalid"))
        if message.startswith("Value error, "):
            message = message[len("Value error, ") :]
        if field is not None and "input" in e and e.get("type") not in ("missing",):
            message += f" (got {_safe_input(e['input'])})"
        messages.append(f"{field}: {message}" if field else message)
    if len(errors) > 5:
        messages.append(f"... and {len(errors) - 5} more")
    field = validation_field(errors[0].get("loc", ()))
    return JSONResponse(error_body("invalid_input", "; ".join(messages), field), status_code=422)


def allowed_methods(request: Request) -> list[str]:
    """Every method some route of the app (``app.state.routes``) takes at this request's path.
    (Starlette's own ``Allow`` names only the first route whose path matches: ``GET`` for a path
    that also takes ``DELETE``.)"""
    methods: set[str] = set()
    for route in request.app.state.routes:
        match, _ = route.matches(request.scope)
        if match is not Match.NONE:
            methods.update(getattr(route, "methods", None) or ())
    return sorted(methods)


def install_error_handlers(app: FastAPI) -> None:
    """Route every exception through the table above."""

    @app.exception_handler(SensorsimError)
    async def _domain(request: Request, exc: SensorsimError) -> JSONResponse:
        return domain_error_response(exc)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        return validation_response(exc.errors())

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        code = _HTTP_CODES.get(exc.status_code, "http_error")
        detail = exc.detail if isinstance(exc.detail, str) else str(exc.detail)
        headers = exc.headers
        if exc.status_code == 404 and detail == "Not Found":
            detail = f"no route {request.method} {request.url.path}"
        elif exc.status_code == 405:
            allowed = allowed_methods(request)
            detail = f"{request.method} is not allowed on {request.url.path}; allowed: {', '.join(allowed)}"
            headers = {**(headers or {}), "Allow": ", ".join(allowed)}
        return JSONResponse(error_body(code, detail, None), status_code=exc.status_code, headers=headers)

    @app.exception_handler(ClientDisconnect)
    async def _client_left(request: Request, exc: ClientDisconnect) -> Response:
        # not a failure of ours: an upload's partial file is already removed, and no answer arrives
        log.info("client left before its request body ended", extra={"fields": {"path": request.url.path}})
        return Response(status_code=499)

    @app.exception_handler(Exception)
    async def _bug(request: Request, exc: Exception) -> JSONResponse:
        log.error("unhandled error", exc_info=exc, extra={"fields": {"path": request.url.path}})
        return domain_error_response(exc)
