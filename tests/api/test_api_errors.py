"""Every kind of bad request answers a JSON 4xx in the common shape, and the app stays up."""

from __future__ import annotations

import json

import pytest
from api_support import assert_error, make_client, room_obj, upload

from sensorsim.api import Settings, create_app
from sensorsim.api.errors import STATUS_OF, status_of
from sensorsim.errors import (
    InvalidInputError,
    LimitExceededError,
    MalformedRequestError,
    NotFoundError,
    UnsupportedMediaError,
)
from sensorsim.service import scans
from sensorsim.service.sensors import PRESET_NAME
from sensorsim.service.store import SCENE_ID_PATTERN

POSE = {"position": [0.0, 0.0, 0.0]}


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data"), max_rays_per_request=200_000))
    with make_client(app) as client:
        scene_id = upload(client, room_obj()).json()["id"]
        yield client, scene_id


def test_status_table_is_most_specific_first():
    assert status_of(MalformedRequestError("body", "x")) == (400, "malformed_request")
    assert status_of(InvalidInputError("f", "x")) == (422, "invalid_input")
    assert status_of(NotFoundError("f", "x"))[0] == 404
    assert status_of(LimitExceededError("f", "x"))[0] == 413
    assert status_of(UnsupportedMediaError("f", "x"))[0] == 415
    assert status_of(RuntimeError("bug"))[0] == 500
    classes = [cls for cls, _, _ in STATUS_OF]
    for i, cls in enumerate(classes):  # no class is shadowed by a base listed before it
        assert not any(issubclass(cls, earlier) for earlier in classes[:i]), cls


def test_unknown_route_and_method(served):
    client, _ = served
    assert_error(client.get("/v1/nothing"), 404, field=None, error="not_found")
    assert_error(client.put("/v1/scenes"), 405, error="method_not_allowed")


RAW_BODIES = [
    (b"{not json", 400, None),
    (b"", 400, None),
    (b"\xff\xfe\x00", 400, None),
    (b"[1, 2, 3]", 422, None),
    (b'{"sensor": "velodyne_vlp16", "pose": {"position": [NaN, 0, 0]}}', 422, "pose.position[0]"),
    (b'{"sensor": "velodyne_vlp16", "pose": {"position": [1e999, 0, 0]}}', 422, "pose.position[0]"),
    (
        b'{"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0], "orientation": [0, 0, 0, 0]}}',
        422,
        "pose.orientation",
    ),
    (
        b'{"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0], "orientation": [0, Infinity, 0, 1]}}',
        422,
        "pose.orientation[1]",
    ),
    (b'{"sensor": "velodyne_vlp16", "pose": {"position": [0, 0]}}', 422, "pose.position[2]"),
    (b'{"sensor": "velodyne_vlp16", "pose": {"position": ["a", 0, 0]}}', 422, "pose.position[0]"),
    (b'{"sensor": "velodyne_vlp16"}', 422, None),
    (b'{"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0]}, "colour": "red"}', 422, "colour"),
    (b'{"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0]}, "seed": -1}', 422, "seed"),
]


@pytest.mark.parametrize("route", ["scan", "depth"])
@pytest.mark.parametrize("raw, status, field", RAW_BODIES)
def test_bad_json_bodies(served, route, raw, status, field):
    client, scene_id = served
    response = client.post(f"/v1/scenes/{scene_id}/{route}", content=raw, headers={"content-type": "application/json"})
    assert_error(response, status, field=field)
    assert client.get("/healthz").status_code == 200


def test_body_that_is_not_json_at_all(served):
    client, scene_id = served
    response = client.post(f"/v1/scenes/{scene_id}/scan", content=b"hello", headers={"content-type": "text/plain"})
    assert_error(response, 400, error="malformed_request")


@pytest.mark.parametrize(
    "body, status, field",
    [
        ({"sensor": "no_such_sensor", "pose": POSE}, 404, "sensor"),
        ({"sensor": "../../etc/passwd", "pose": POSE}, 422, "sensor"),
        ({"sensor": "configs/sensors/velodyne_vlp16.yaml", "pose": POSE}, 422, "sensor"),
        ({"sensor": {"type": "warp_drive"}, "pose": POSE}, 422, "sensor.type"),
        ({"sensor": 17, "pose": POSE}, 422, "sensor"),
        ({"sensor": "velodyne_vlp16", "pose": POSE, "format": "xyz"}, 422, "format"),
        ({"sensor": "velodyne_vlp16", "pose": POSE, "fields": ["x", "bogus"]}, 422, "fields[1]"),
        ({"sensor": "velodyne_vlp16", "pose": POSE, "format": "las", "organized": True}, 422, "organized"),
        # an inline sensor asking for 4e10 rays: refused by the config's own bound, before any allocation
        (
            {
                "sensor": {
                    "type": "depth_camera",
                    "width_px": 60000,
                    "height_px": 60000,
                    "hfov_deg": 90.0,
                    "depth_min_m": 0.1,
                    "depth_max_m": 10.0,
                },
                "pose": POSE,
            },
            422,
            None,
        ),
        # within what a config may be, beyond this server's rays-per-request limit
        (
            {
                "sensor": {
                    "type": "depth_camera",
                    "width_px": 1000,
                    "height_px": 1000,
                    "hfov_deg": 90.0,
                    "depth_min_m": 0.1,
                    "depth_max_m": 10.0,
                },
                "pose": POSE,
            },
            413,
            "sensor",
        ),
        ({"sensor": "ouster_os1_128", "pose": POSE}, 413, "sensor"),
        (
            {
                "sensor": "velodyne_vlp16",
                "trajectory": [{"position": [0, 0, 0], "time_s": 0.0}, {"position": [1, 0, 0], "time_s": 0.05}],
            },
            422,
            "trajectory",
        ),
        (
            {
                "sensor": "velodyne_vlp16",
                "trajectory": [{"position": [0, 0, 0], "time_s": 0.0}, {"position": [1, 0, 0], "time_s": 0.0}],
            },
            422,
            "trajectory",
        ),
        (
            {"sensor": "velodyne_vlp16", "trajectory": [{"position": [0, 0, 0]}, {"position": [1, 0, 0]}]},
            422,
            "trajectory",
        ),
        ({"sensor": "velodyne_vlp16", "pose": {"position": [0, 0, 0], "time_s": 1.0}}, 422, "pose"),
        ({"sensor": "realsense_d435", "trajectory": [{"position": [0, 0, 0], "time_s": 1.0}]}, 422, "trajectory"),
        ({"sensor": "velodyne_vlp16", "trajectory": []}, 422, "trajectory"),
        # each time finite, the span not
        (
            {
                "sensor": "velodyne_vlp16",
                "trajectory": [{"position": [0, 0, 0], "time_s": -1e308}, {"position": [1, 0, 0], "time_s": 1e308}],
            },
            422,
            "trajectory",
        ),
    ],
)
def test_bad_scan_requests(served, body, status, field):
    client, scene_id = served
    response = client.post(f"/v1/scenes/{scene_id}/scan", json=body)
    problem = assert_error(response, status)
    if field is not None:
        assert problem["field"] == field or problem["field"].startswith(field), problem
    assert client.get("/healthz").status_code == 200


@pytest.mark.parametrize("route, status", [("scan", 413), ("depth", 422)])
def test_a_trajectory_of_years_is_refused_before_its_sweeps_are_made(served, monkeypatch, route, status):
    # 1e9 s of VLP-16 sweeps would be 1e10 of them: the limit must be checked before they are listed
    client, scene_id = served
    made = []
    sweep = scans.Sweep

    def counted(*args, **kwargs):
        made.append(1)
        assert len(made) <= 1000, "sweeps were listed before the request's limits were checked"
        return sweep(*args, **kwargs)

    monkeypatch.setattr(scans, "Sweep", counted)
    trajectory = [{"position": [0, 0, 0], "time_s": 0.0}, {"position": [1, 0, 0], "time_s": 1e9}]
    response = client.post(
        f"/v1/scenes/{scene_id}/{route}", json={"sensor": "velodyne_vlp16", "trajectory": trajectory}
    )
    assert_error(response, status, field="trajectory")
    assert not made
    assert client.get("/healthz").status_code == 200


def test_unknown_and_malformed_scene_in_scan(served):
    client, _ = served
    body = {"sensor": "velodyne_vlp16", "pose": POSE}
    assert_error(client.post(f"/v1/scenes/{'0' * 64}/scan", json=body), 404, field="scene_id")
    assert_error(client.post("/v1/scenes/not-an-id/scan", json=body), 422, field="scene_id")
    assert_error(client.post(f"/v1/scenes/{'0' * 64}/depth", json=body), 404, field="scene_id")


def test_sensor_routes(served):
    client, _ = served
    listed = client.get("/v1/sensors").json()["sensors"]
    names = {s["name"] for s in listed}
    assert "velodyne_vlp16" in names
    vlp = client.get("/v1/sensors/velodyne_vlp16").json()
    assert vlp["type"] == "spinning_lidar" and vlp["rays_per_scan"] == 16 * vlp["shape"][1]
    assert len(vlp["config"]["channels"]) == 16
    assert_error(client.get("/v1/sensors/no_such_sensor"), 404, field="name")
    assert_error(client.get("/v1/sensors/Bad.Name"), 422, field="name")


def test_openapi_document(served):
    client, _ = served
    spec = client.get("/openapi.json").json()
    assert "/v1/scenes" in spec["paths"] and "/v1/scenes/{scene_id}/scan" in spec["paths"]
    upload_body = spec["paths"]["/v1/scenes"]["post"]["requestBody"]["content"]
    assert "multipart/form-data" in upload_body


def test_request_bodies_past_the_limit_are_refused(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path, max_request_bytes=2000))) as client:
        scene_id = upload(client, room_obj(50.0) + b"# padding\n" * 300).json()["id"]  # uploads have their own limit
        small = {"sensor": "velodyne_vlp16", "pose": POSE}
        assert client.post(f"/v1/scenes/{scene_id}/scan", json=small).status_code == 200
        trajectory = [{"position": [0.0, 0.0, 0.0], "time_s": 0.1 * i} for i in range(100)]
        big = {"sensor": "velodyne_vlp16", "trajectory": trajectory}
        for route in ("scan", "depth"):
            response = client.post(f"/v1/scenes/{scene_id}/{route}", json=big)  # with a Content-Length
            body = assert_error(response, 413, field="body", error="limit_exceeded")
            assert "2000 bytes" in body["detail"]
        raw = json.dumps(big).encode()
        chunked = client.post(  # without one: refused once the body passes the limit
            f"/v1/scenes/{scene_id}/scan",
            content=iter([raw[i : i + 500] for i in range(0, len(raw), 500)]),
            headers={"content-type": "application/json"},
        )
        assert_error(chunked, 413, field="body")
        small_chunked = client.post(
            f"/v1/scenes/{scene_id}/scan",
            content=iter([json.dumps(small).encode()]),
            headers={"content-type": "application/json"},
        )
        assert small_chunked.status_code == 200
        assert client.get("/healthz").status_code == 200


@pytest.mark.parametrize(
    "method, path, allowed",
    [
        ("PUT", "/v1/scenes", "GET, POST"),
        ("OPTIONS", "/v1/scenes/" + "a" * 64, "DELETE, GET"),
        ("GET", "/v1/scenes/" + "a" * 64 + "/scan", "POST"),
        ("DELETE", "/v1/sensors/velodyne_vlp16", "GET"),
    ],
)
def test_405_allow_names_every_method_of_the_path(served, method, path, allowed):
    # Starlette names only the first route of the path: GET for a path that also takes DELETE
    client, _ = served
    response = client.request(method, path)
    body = assert_error(response, 405, error="method_not_allowed")
    assert response.headers["allow"] == allowed
    assert allowed in body["detail"]


def test_the_document_says_what_the_requests_must_be(served):
    client, _ = served
    document = client.get("/openapi.json").json()
    schemas = document["components"]["schemas"]
    request = schemas["ScanRequest"]
    assert {frozenset(branch["required"]) for branch in request["oneOf"]} == {
        frozenset({"pose"}),
        frozenset({"trajectory"}),
    }
    sensor = request["properties"]["sensor"]["anyOf"]
    assert sensor[0]["pattern"] == PRESET_NAME.pattern and sensor[0]["minLength"] == 1
    assert sensor[1] == {"$ref": "#/components/schemas/SensorConfig"}
    assert {ref["$ref"].rsplit("/", 1)[1] for ref in schemas["SensorConfig"]["oneOf"]} == {
        "SpinningLidarConfig",
        "PatternLidarConfig",
        "DepthCameraConfig",
    }
    assert schemas["SpinningLidarConfig"]["properties"]["rotation_hz"]["exclusiveMinimum"] == 0.0
    assert "time_s" in schemas["StampedPoseIn"]["required"]
    assert schemas["PoseIn"]["properties"]["time_s"]["type"] == "null"
    seed = next(b for b in request["properties"]["seed"]["anyOf"] if b.get("type") == "integer")
    assert seed["maximum"] == 2**53 - 1 and float(seed["maximum"]) == seed["maximum"]  # exact as a double
    upload_body = document["paths"]["/v1/scenes"]["post"]["requestBody"]["content"]["multipart/form-data"]
    assert upload_body["schema"]["properties"]["file"]["minLength"] == 1
    for path in ("/v1/scenes/{scene_id}", "/v1/scenes/{scene_id}/scan"):
        (parameter,) = [p for p in next(iter(document["paths"][path].values()))["parameters"] if p["in"] == "path"]
        assert parameter["schema"]["pattern"] == SCENE_ID_PATTERN.pattern


def test_each_route_documents_the_statuses_it_can_answer(served):
    client, _ = served
    paths = client.get("/openapi.json").json()["paths"]

    def statuses(path, method):
        return sorted(int(s) for s in paths[path][method]["responses"])

    assert statuses("/v1/scenes", "get") == [200, 401]
    assert statuses("/v1/scenes", "post") == [200, 201, 400, 401, 413, 415, 422, 503, 507]
    assert statuses("/v1/scenes/{scene_id}", "delete") == [204, 401, 404, 422]
    assert statuses("/v1/scenes/{scene_id}/scan", "post") == [200, 400, 401, 404, 413, 422, 503, 504]
    assert statuses("/v1/sensors/{name}", "get") == [200, 401, 404, 422]


@pytest.mark.parametrize(
    "body, field, words",
    [
        ({"sensor": "Velodyne VLP16", "pose": POSE}, "sensor", "lower-case"),
        ({"sensor": 16, "pose": POSE}, "sensor", "a preset name or a sensor config"),
        ({"sensor": "velodyne_vlp16", "pose": {**POSE, "time_s": 1.0}}, "pose.time_s", "a single pose has none"),
        ({"sensor": "velodyne_vlp16", "trajectory": [POSE, {**POSE, "time_s": 1.0}]}, "trajectory[0].time_s", ""),
        ({"sensor": "velodyne_vlp16", "pose": POSE, "seed": 2**53}, "seed", ""),
    ],
)
def test_request_rules_answer_one_clear_error(served, body, field, words):
    client, scene_id = served
    error = assert_error(client.post(f"/v1/scenes/{scene_id}/scan", json=body), 422, field=field)
    assert words in error["detail"] and error["detail"].startswith(f"{field}: ")
    assert "constrained-str" not in error["detail"] and "dict[" not in error["detail"]  # not one per union member
