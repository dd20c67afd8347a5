"""The viewer's routes on the service: the page and its bundle (open, no address outside the
server), built-in scenes stored by id, and a scene's display mesh (404 for an unknown id)."""

from __future__ import annotations

import io
import json
import re
import struct

import numpy as np
import pytest
import trimesh
from api_support import assert_error, make_client, room_obj, upload

from sensorsim.api import Settings, create_app
from sensorsim.geometry.loading import load_meshes
from sensorsim.jobs.scenes import open_scene
from sensorsim.scenes import street
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.scan import scan
from sensorsim.viewer import STATIC_DIR

KEY = "viewer-key-1"


@pytest.fixture()
def client(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path))) as client:
        yield client


@pytest.fixture()
def locked(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path, api_key=KEY))) as client:
        yield client


def test_the_static_files_ship_with_the_package():
    # CI runs this on the installed wheel: the page, the bundle and three.js's license are in it
    for name in ("index.html", "viewer.css", "viewer.js", "three-LICENSE.txt"):
        assert (STATIC_DIR / name).stat().st_size > 0, name
    assert "three.js authors" in (STATIC_DIR / "three-LICENSE.txt").read_text()


def test_the_page_and_its_assets_load_nothing_from_elsewhere(locked):
    page = locked.get("/viewer")  # open even with the key on: the page holds no data
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    csp = page.headers["content-security-policy"]
    assert "default-src 'self'" in csp and "connect-src 'self'" in csp
    sources = re.findall(r'(?:src|href)="([^"]+)"', page.text)
    assert sources and all(s.startswith("/viewer/assets/") or s.startswith("data:") for s in sources), sources
    bundle = locked.get("/viewer/assets/viewer.js")
    assert bundle.status_code == 200 and "javascript" in bundle.headers["content-type"]
    assert not re.search(
        r"https?://(?!101arrowz|github\.com/101arrowz)[a-z0-9.-]+\.[a-z]{2,}/[^\s\"']*\.(js|css|wasm)", bundle.text
    )
    assert locked.get("/viewer/assets/three-LICENSE.txt").status_code == 200
    assert_error(locked.get("/viewer/assets/../../api/app.py"), 404)


def test_builtin_street_is_stored_once_with_the_generated_mesh(client, tmp_path):
    first = client.post("/v1/scenes/builtin/street")
    assert first.status_code == 201, first.text
    record = first.json()
    again = client.post("/v1/scenes/builtin/street")
    assert again.status_code == 200 and again.json()["id"] == record["id"]
    assert client.get(f"/v1/scenes/{record['id']}").json()["stats"]["triangles"] == record["stats"]["triangles"]
    # the stored bytes are the generated street exactly
    [stored] = load_meshes(tmp_path / "scenes" / f"{record['id']}.ply")
    mesh = street(20_000, 0)
    np.testing.assert_array_equal(stored.vertices, mesh.vertices)
    np.testing.assert_array_equal(stored.faces, mesh.faces)


def test_a_scan_of_the_stored_builtin_equals_the_cli_scene(client):
    scene_id = client.post("/v1/scenes/builtin/street").json()["id"]
    body = {"sensor": "velodyne_vlp16", "pose": {"position": [0, -3, 1.9]}, "format": "npy", "seed": 0}
    response = client.post(f"/v1/scenes/{scene_id}/scan", json=body)
    assert response.status_code == 200, response.text
    served = np.load(io.BytesIO(response.content))
    local = scan(open_scene("builtin:street"), load_sensor("velodyne_vlp16"), Pose(position=(0, -3, 1.9)), seed=[0, 0])
    assert len(served) == len(local.cloud) > 10_000
    np.testing.assert_array_equal(served["x"], local.cloud["x"])


def test_unknown_builtin_is_404_naming_it(client):
    body = assert_error(client.post("/v1/scenes/builtin/moon"), 404, field="name", error="not_found")
    assert "moon" in body["detail"] and "street" in body["detail"]


def _glb_document(data: bytes) -> dict:
    magic, version, length = struct.unpack_from("<III", data)
    assert (magic, version, length) == (0x46546C67, 2, len(data))
    return json.loads(data[20 : 20 + struct.unpack_from("<I", data, 12)[0]])


def test_scene_mesh_is_a_glb_of_the_upload(client):
    scene_id = upload(client, room_obj()).json()["id"]
    response = client.get(f"/v1/scenes/{scene_id}/mesh")
    assert response.status_code == 200 and response.headers["content-type"] == "model/gltf-binary"
    document = _glb_document(response.content)
    assert document["asset"]["extras"]["triangles_shown"] == 12
    scene = trimesh.load(io.BytesIO(response.content), file_type="glb")
    assert sum(len(g.faces) for g in scene.geometry.values()) == 12
    # decimated on request, and said so
    big = client.post("/v1/scenes/builtin/street").json()["id"]
    small = _glb_document(client.get(f"/v1/scenes/{big}/mesh", params={"max_triangles": 2000}).content)
    extras = small["asset"]["extras"]
    assert extras["decimated"] and extras["triangles_shown"] <= 2000 < extras["triangles"]


def test_scene_mesh_errors(client, locked):
    assert_error(client.get(f"/v1/scenes/{'a' * 64}/mesh"), 404, field="scene_id", error="not_found")
    assert_error(client.get("/v1/scenes/not-an-id/mesh"), 422, field="scene_id")
    scene_id = upload(client, room_obj()).json()["id"]
    for bad in ("0", "-1", "many", "1e9"):
        assert_error(
            client.get(f"/v1/scenes/{scene_id}/mesh", params={"max_triangles": bad}), 422, field="max_triangles"
        )
    assert_error(locked.get(f"/v1/scenes/{scene_id}/mesh"), 401, field="X-API-Key")
    assert_error(locked.post("/v1/scenes/builtin/street"), 401, field="X-API-Key")
    assert locked.post("/v1/scenes/builtin/street", headers={"X-API-Key": KEY}).status_code == 201


def test_openapi_documents_the_new_routes(client):
    paths = client.get("/openapi.json").json()["paths"]
    mesh = paths["/v1/scenes/{scene_id}/mesh"]["get"]
    assert "model/gltf-binary" in mesh["responses"]["200"]["content"] and "404" in mesh["responses"]
    assert any(p["name"] == "max_triangles" for p in mesh["parameters"])
    assert "404" in paths["/v1/scenes/builtin/{name}"]["post"]["responses"]
    assert "/viewer" in paths
