"""The optional API key: when ``SENSORSIM_API_KEY`` is set, every ``/v1`` request must carry it
in the ``X-API-Key`` header (compared in constant time). Health, readiness, metrics and the
OpenAPI document stay open so that probes and scrapers need no secret."""

from __future__ import annotations

import hmac

from fastapi import Request
from fastapi.security import APIKeyHeader

from sensorsim.api.errors import ApiKeyError

API_KEY_HEADER = "X-API-Key"

# declared for the OpenAPI document; auto_error=False so that a missing key is our JSON 401
_scheme = APIKeyHeader(name=API_KEY_HEADER, auto_error=False, description="needed when the server has a key set")


async def require_api_key(request: Request) -> None:
    expected = request.app.state.settings.api_key
    if expected is None:
        return
    given = await _scheme(request)
    if not given:
        raise ApiKeyError(f"this server needs an API key in the {API_KEY_HEADER} header")
    if not hmac.compare_digest(given.encode("utf-8"), expected.get_secret_value().encode("utf-8")):
        raise ApiKeyError(f"the {API_KEY_HEADER} header does not hold this server's key")
