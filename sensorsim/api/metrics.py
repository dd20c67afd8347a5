"""Prometheus metrics of one app, in a registry of its own (so several apps in one process, as
in tests, do not collide), and the ASGI middleware that times and logs every request.

Exposed at ``GET /metrics``:

- ``sensorsim_requests_total{method, route, status}`` — requests answered;
- ``sensorsim_request_seconds{method, route}`` — latency histogram, until the last body byte
  (so a streamed scan counts its whole duration);
- ``sensorsim_rays_cast_total`` — rays cast by scans and depth images;
- ``sensorsim_scenes_cached`` / ``sensorsim_scenes_stored`` — built scenes in memory / on disk;
- ``sensorsim_scene_cache_hits_total`` / ``..._misses_total``.

``route`` is the route's template (``/v1/scenes/{scene_id}``), never the raw path, so ids do
not multiply the series. A request whose client left before any answer was sent is counted
with status 499 (as nginx logs it, "client closed request").
"""

from __future__ import annotations

import logging
import re
import secrets
import time
from collections.abc import Callable
from typing import Any

from prometheus_client import CollectorRegistry, Counter, Histogram
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily

log = logging.getLogger("sensorsim.api.access")

_REQUEST_ID = re.compile(r"^[A-Za-z0-9._-]{1,64}$")

#: the status recorded for a request whose client left before an answer started
CLIENT_CLOSED_REQUEST = 499


class _StoreCollector:
    """Reads the store's numbers when scraped."""

    def __init__(self, store_of: Callable[[], Any]):
        self._store_of = store_of

    def collect(self):
        store = self._store_of()
        cached = GaugeMetricFamily("sensorsim_scenes_cached", "built scenes held in memory")
        stored = GaugeMetricFamily("sensorsim_scenes_stored", "scenes stored on disk")
        hits = CounterMetricFamily("sensorsim_scene_cache_hits", "scene cache hits")
        misses = CounterMetricFamily("sensorsim_scene_cache_misses", "scene cache misses (builds)")
        if store is not None and store.is_open:
            cached.add_metric([], len(store.cache))
            stored.add_metric([], store.stored_count())
            hits.add_metric([], store.cache.hits)
            misses.add_metric([], store.cache.misses)
        yield from (cached, stored, hits, misses)


class Metrics:
    def __init__(self, store_of: Callable[[], Any]):
        self.registry = CollectorRegistry(auto_describe=True)
        self.requests = Counter(
            "sensorsim_requests", "requests answered", ["method", "route", "status"], registry=self.registry
        )
        self.latency = Histogram(
            "sensorsim_request_seconds",
            "request latency until the last byte",
            ["method", "route"],
            buckets=(0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 120, 300),
            registry=self.registry,
        )
        self.rays_cast = Counter("sensorsim_rays_cast", "rays cast by scans and depth images", registry=self.registry)
        self.registry.register(_StoreCollector(store_of))


class RequestMiddleware:
    """Pure ASGI (it must not buffer streamed bodies): request id, metrics, one access log line."""

    def __init__(self, app: Any, metrics: Metrics):
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: dict, receive: Callable, send: Callable) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        start = time.perf_counter()
        request_id = None
        for name, value in scope.get("headers", []):
            if name == b"x-request-id":
                text = value.decode("latin-1")
                request_id = text if _REQUEST_ID.match(text) else None
        request_id = request_id or secrets.token_hex(8)
        status = {"code": 500, "bytes": 0, "started": False, "client_left": False}

        async def receive_wrapper() -> dict:
            message = await receive()
            if message["type"] == "http.disconnect":
                status["client_left"] = True
            return message

        async def send_wrapper(message: dict) -> None:
            if message["type"] == "http.response.start":
                status["started"] = True
                status["code"] = message["status"]
                message = dict(message)
                message["headers"] = list(message.get("headers", [])) + [(b"x-request-id", request_id.encode())]
            elif message["type"] == "http.response.body":
                status["bytes"] += len(message.get("body", b""))
            await send(message)

        try:
            await self.app(scope, receive_wrapper, send_wrapper)
        finally:
            if status["client_left"] and not status["started"]:
                status["code"] = CLIENT_CLOSED_REQUEST
            seconds = time.perf_counter() - start
            route = scope.get("route")
            template = getattr(route, "path", None) or "unmatched"
            method = scope.get("method", "")
            self.metrics.requests.labels(method, template, str(status["code"])).inc()
            self.metrics.latency.labels(method, template).observe(seconds)
            log.info(
                "request",
                extra={
                    "fields": {
                        "request_id": request_id,
                        "method": method,
                        "path": scope.get("path", ""),
                        "route": template,
                        "status": status["code"],
                        "bytes_out": status["bytes"],
                        "ms": round(seconds * 1e3, 2),
                        "client": (scope.get("client") or ("", 0))[0],
                    }
                },
            )
