"""/healthz, /readyz and the Prometheus metrics."""

from __future__ import annotations

from api_support import make_client, room_obj, upload
from prometheus_client.parser import text_string_to_metric_families

from sensorsim.api import Settings, create_app


def samples(client) -> dict:
    text = client.get("/metrics").text
    out = {}
    for family in text_string_to_metric_families(text):
        for sample in family.samples:
            out[(sample.name, tuple(sorted(sample.labels.items())))] = sample.value
    return out


def value(metrics: dict, name: str, **labels) -> float:
    return metrics.get((name, tuple(sorted(labels.items()))), 0.0)


def test_health_and_readiness(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path))) as client:
        assert client.get("/healthz").json() == {"status": "ok"}
        ready = client.get("/readyz").json()
        assert ready["status"] == "ready" and ready["checks"] == {"store": True, "native_core": True}


def test_requests_rays_and_cache_are_counted(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path, scene_cache_size=1))) as client:
        before = samples(client)
        assert value(before, "sensorsim_scenes_cached") == 0
        first = upload(client, room_obj()).json()["id"]
        second = upload(client, room_obj(5.0)).json()["id"]
        client.get("/v1/scenes/" + "0" * 64)
        response = client.post(
            f"/v1/scenes/{first}/scan", json={"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0]}}
        )
        assert response.status_code == 200
        after = samples(client)
        route = "/v1/scenes/{scene_id}"
        assert value(after, "sensorsim_requests_total", method="POST", route="/v1/scenes", status="201") == 2
        assert value(after, "sensorsim_requests_total", method="GET", route=route, status="404") == 1
        assert value(after, "sensorsim_request_seconds_count", method="POST", route="/v1/scenes/{scene_id}/scan") == 1
        assert value(after, "sensorsim_rays_cast_total") == 16 * 1800
        assert value(after, "sensorsim_scenes_cached") == 1  # the cache holds one scene
        assert value(after, "sensorsim_scenes_stored") == 2
        assert value(after, "sensorsim_scene_cache_misses_total") == 1  # the scan rebuilt the evicted scene
        assert second != first


def test_request_id_is_echoed(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path))) as client:
        assert client.get("/healthz", headers={"X-Request-ID": "abc-123"}).headers["x-request-id"] == "abc-123"
        assert len(client.get("/healthz").headers["x-request-id"]) == 16
        assert client.get("/healthz", headers={"X-Request-ID": "bad id\x01"}).headers["x-request-id"] != "bad id\x01"
