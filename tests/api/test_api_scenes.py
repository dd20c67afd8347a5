"""POST/GET/DELETE /v1/scenes against the app: storing, listing, limits and bad uploads."""

from __future__ import annotations

import os

import pytest
from api_support import DATA, assert_error, make_client, room_obj, upload, wall_obj

from sensorsim.api import Settings, create_app


@pytest.fixture()
def client(tmp_path):
    app = create_app(Settings(data_dir=tmp_path / "data", max_upload_bytes=400_000, max_triangles=10_000))
    with make_client(app) as c:
        yield c


def test_upload_list_get_delete(client, tmp_path):
    response = upload(client, room_obj())
    assert response.status_code == 201, response.text
    scene = response.json()
    assert len(scene["id"]) == 64 and scene["format"] == "obj" and scene["name"] == "room.obj"
    assert scene["stats"]["triangles"] == 12 and scene["stats"]["triangles_kept"] == 12
    assert scene["stats"]["bounds_min"] == [-10.0, -10.0, -10.0]
    assert response.headers["location"] == f"/v1/scenes/{scene['id']}"

    listed = client.get("/v1/scenes").json()["scenes"]
    assert [s["id"] for s in listed] == [scene["id"]]
    got = client.get(f"/v1/scenes/{scene['id']}").json()
    assert got["id"] == scene["id"] and got["sha256"] == scene["sha256"]

    assert client.delete(f"/v1/scenes/{scene['id']}").status_code == 204
    assert client.get("/v1/scenes").json()["scenes"] == []
    assert_error(client.get(f"/v1/scenes/{scene['id']}"), 404, field="scene_id", error="not_found")
    assert_error(client.delete(f"/v1/scenes/{scene['id']}"), 404, field="scene_id")
    assert os.listdir(tmp_path / "data" / "scenes") == []


def test_same_content_is_one_scene(client):
    first = upload(client, room_obj(), "a.obj")
    again = upload(client, room_obj(), "b.obj")
    assert first.status_code == 201 and again.status_code == 200
    assert again.json()["id"] == first.json()["id"]
    other = upload(client, room_obj(5.0), "a.obj")
    assert other.status_code == 201 and other.json()["id"] != first.json()["id"]
    assert len(client.get("/v1/scenes").json()["scenes"]) == 2


def test_format_from_content_when_the_name_says_nothing(client):
    response = upload(client, room_obj(), "upload.bin")
    assert response.status_code == 201, response.text
    assert response.json()["format"] == "obj"
    ply = (DATA / "spot.obj").read_bytes()[:0]  # keep the test small: a generated binary STL instead
    import trimesh

    stl = trimesh.creation.box().export(file_type="stl")
    response = upload(client, stl + ply, "nameless")
    assert response.status_code == 201, response.text
    assert response.json()["format"] == "stl"


def test_real_mesh_file(client):
    response = upload(client, (DATA / "spot.obj").read_bytes(), "spot.obj")
    assert response.status_code == 201, response.text
    assert response.json()["stats"]["triangles"] == 5856


@pytest.mark.parametrize(
    "name, data, status, field",
    [
        ("room.png", b"\x89PNG....", 415, "file"),  # an extension that names another format
        ("nameless", b"\x00\x01\x02" * 100, 415, "file"),  # no extension, content says nothing
        ("room.obj", b"", 422, "file"),  # empty
        ("room.obj", b"this is not a mesh at all\n", 422, "file"),
        ("room.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999\nend_header\n", 422, "file"),
        ("room.glb", b"glTF\x02\x00\x00\x00garbage", 422, "file"),
        ("room.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 7\n", 422, "file"),  # face index out of range
    ],
)
def test_bad_meshes_are_json_4xx(client, tmp_path, name, data, status, field):
    body = assert_error(upload(client, data, name), status, field=field)
    assert "tmp" not in body["detail"] and str(tmp_path) not in body["detail"]  # no server paths leak
    assert client.get("/healthz").status_code == 200
    assert client.get("/v1/scenes").json()["scenes"] == []
    assert [n for n in os.listdir(tmp_path / "data" / "scenes")] == []  # nothing half-stored


def test_upload_size_limit_by_content_length(client, tmp_path):
    big = b"v 0 0 0\n" * 60_000  # 480 kB > 400 kB
    assert_error(upload(client, big, "big.obj"), 413, field="file", error="limit_exceeded")
    assert os.listdir(tmp_path / "data" / "scenes") == []


def test_upload_size_limit_while_streaming(client, tmp_path):
    """A chunked body (no Content-Length) is stopped once it passes the limit."""
    boundary = "b0undary"
    seen = []

    def body():
        yield (f'--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="big.obj"\r\n\r\n').encode()
        for _ in range(100):  # 100 x 8 kB = 800 kB
            seen.append(1)
            yield b"v 0 0 0\n" * 1024
        yield f"\r\n--{boundary}--\r\n".encode()

    response = client.post(
        "/v1/scenes", content=body(), headers={"content-type": f"multipart/form-data; boundary={boundary}"}
    )
    assert_error(response, 413, field="file")
    assert os.listdir(tmp_path / "data" / "scenes") == []


def test_upload_size_limit_holds_for_the_other_fields_too(client, tmp_path):
    """A chunked body whose bytes are mostly not the file is stopped at the limit as well."""
    boundary = "b0undary"

    def body():
        yield f'--{boundary}\r\nContent-Disposition: form-data; name="padding"\r\n\r\n'.encode()
        for _ in range(1000):  # 1000 x 8 kB = 8 MB, 20 times the limit
            yield b"x" * 8192
        yield (f'\r\n--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="room.obj"\r\n\r\n').encode()
        yield room_obj() + f"\r\n--{boundary}--\r\n".encode()

    response = client.post(
        "/v1/scenes", content=body(), headers={"content-type": f"multipart/form-data; boundary={boundary}"}
    )
    assert_error(response, 413, field="file", error="limit_exceeded")
    assert os.listdir(tmp_path / "data" / "scenes") == []


def test_triangle_limit(client):
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=6)  # 81,920 triangles > 10,000
    data = sphere.export(file_type="stl")
    assert len(data) < 400_000 * 20
    app_limit = create_app(Settings(data_dir=client.app.state.settings.data_dir, max_triangles=10_000))
    with make_client(app_limit) as big_client:
        body = assert_error(upload(big_client, data, "sphere.stl"), 413, field="file", error="limit_exceeded")
        assert "81920" in body["detail"]


@pytest.mark.parametrize(
    "content, content_type, status, field",
    [
        (b'{"file": "x"}', "application/json", 415, "Content-Type"),
        (
            b'--x\r\nContent-Disposition: form-data; name="other"\r\n\r\nhello\r\n--x--\r\n',
            "multipart/form-data; boundary=x",
            422,
            "file",
        ),
        (
            b'--x\r\nContent-Disposition: form-data; name="file"; filename="a.obj"\r\n\r\nv 0 0 0',
            "multipart/form-data; boundary=x",
            400,
            "body",
        ),
        (b"whatever", "multipart/form-data", 400, "Content-Type"),
    ],
)
def test_bad_upload_bodies(client, tmp_path, content, content_type, status, field):
    assert_error(
        client.post("/v1/scenes", content=content, headers={"content-type": content_type}), status, field=field
    )
    assert os.listdir(tmp_path / "data" / "scenes") == []


def test_two_file_fields_are_refused(client):
    files = [("file", ("a.obj", room_obj())), ("file", ("b.obj", wall_obj()))]
    assert_error(client.post("/v1/scenes", files=files), 422, field="file")


@pytest.mark.parametrize(
    "scene_id, status",
    [
        ("abc", 422),
        ("A" * 64, 422),  # upper case is not an id
        ("0" * 63 + "g", 422),
        ("..%2F..%2Fetc%2Fpasswd", 404),  # decoded to a path with slashes: no route
        ("%2E%2E", 422),
        ("0" * 64 + ".json", 422),
        ("0" * 64, 404),
    ],
)
def test_scene_ids_are_checked(client, scene_id, status):
    for method in ("get", "delete"):
        body = assert_error(getattr(client, method)(f"/v1/scenes/{scene_id}"), status)
        if status == 422:
            assert body["field"] == "scene_id"


def test_listing_leaves_geometry_names_out(client):
    upload(client, room_obj())
    (entry,) = client.get("/v1/scenes").json()["scenes"]
    assert "geometry_names" not in entry["stats"]
    assert client.get(f"/v1/scenes/{entry['id']}").json()["stats"]["geometry_names"] == ["geometry"]
