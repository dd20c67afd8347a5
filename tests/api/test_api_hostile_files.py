"""Hostile uploads (issue 20, part 3): headers that lie, references far out of range, deep JSON,
other encodings, empty and truncated files. Each is a JSON 4xx within a stated memory bound,
nothing is stored, and the server goes on serving."""

from __future__ import annotations

import json
import struct
import tracemalloc

import pytest
from api_support import make_client, room_obj, upload

from sensorsim.api import Settings, create_app
from sensorsim.service.store import SceneStore

#: the stated bound: reading any of these files allocates at most this much (Python and NumPy
#: allocations, as tracemalloc sees them), whatever sizes their headers declare
PEAK_BYTES = 64 << 20


def _ply_lying_binary() -> bytes:
    header = (
        b"ply\nformat binary_little_endian 1.0\nelement vertex 2147483648\n"
        b"property float x\nproperty float y\nproperty float z\n"
        b"element face 1\nproperty list uchar int vertex_indices\nend_header\n"
    )
    return header + bytes(64)


def _ply_lying_ascii() -> bytes:
    return _ply_lying_binary().replace(b"binary_little_endian", b"ascii")[:-64] + b"0 0 0\n"


def _glb_declaring_4_gib() -> bytes:
    document = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": 1 << 32}],
        "bufferViews": [{"buffer": 0, "byteLength": 1 << 32}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 357913941, "type": "VEC3"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "nodes": [{"mesh": 0}],
        "scenes": [{"nodes": [0]}],
        "scene": 0,
    }
    text = json.dumps(document).encode()
    text += b" " * (-len(text) % 4)
    binary = bytes(16)
    total = 12 + 8 + len(text) + 8 + len(binary)
    return (
        b"glTF"
        + struct.pack("<II", 2, total)
        + struct.pack("<II", len(text), 0x4E4F534A)
        + text
        + struct.pack("<II", (1 << 32) - 1, 0x004E4942)  # a BIN chunk declaring 4 GiB, holding 16 bytes
        + binary
    )


def _gltf_nested(depth: int) -> bytes:
    return b'{"asset":{"version":"2.0"},"extras":' + b"[" * depth + b"]" * depth + b"}"


def _gltf_huge_json() -> bytes:
    # 4 MB of JSON that is valid but describes no mesh
    return json.dumps({"asset": {"version": "2.0"}, "extras": ["x" * 1000] * 4000}).encode()


def _stl_binary(count: int, body: int) -> bytes:
    return bytes(80) + struct.pack("<I", count) + bytes(body)


HOSTILE = {
    "ply declaring 2^31 vertices (binary)": ("lie.ply", _ply_lying_binary()),
    "ply declaring 2^31 vertices (ascii)": ("lie.ply", _ply_lying_ascii()),
    "glb declaring a 4 GiB buffer": ("big.glb", _glb_declaring_4_gib()),
    "obj face referencing vertex 10^12": ("far.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1000000000000\n"),
    "obj face referencing vertex -10^12": ("far.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -1000000000000\n"),
    "gltf nested 100000 deep": ("deep.gltf", _gltf_nested(100_000)),
    "gltf of 4 MB JSON and no mesh": ("huge.gltf", _gltf_huge_json()),
    "gltf that is not JSON": ("bad.gltf", b'{"asset": {"version": "2.0"'),
    "stl declaring 2^32 - 1 triangles": ("big.stl", _stl_binary(0xFFFFFFFF, 50)),
    "stl truncated after 2 of 10^6 triangles": ("cut.stl", _stl_binary(1_000_000, 100)),
    "zero bytes": ("empty.obj", b""),
    "obj of binary noise": ("noise.obj", bytes(range(256)) * 64),
    "ply truncated in its header": ("cut.ply", b"ply\nformat ascii 1.0\nelement vert"),
}


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data"), max_upload_bytes=8 << 20))
    with make_client(app) as client:
        kept = upload(client, room_obj()).json()["id"]
        yield client, kept


@pytest.mark.parametrize("name, data", HOSTILE.values(), ids=HOSTILE.keys())
def test_a_hostile_upload_is_a_json_4xx_and_stores_nothing(served, name, data):
    client, kept = served
    response = upload(client, data, name)
    assert 400 <= response.status_code < 500, (response.status_code, response.text[:300])
    body = response.json()
    assert set(body) == {"error", "detail", "field"} and body["field"] == "file", body
    assert [s["id"] for s in client.get("/v1/scenes").json()["scenes"]] == [kept]
    assert client.get("/healthz").json() == {"status": "ok"}


@pytest.mark.parametrize("name, data", HOSTILE.values(), ids=HOSTILE.keys())
def test_a_hostile_file_is_refused_within_the_memory_bound(tmp_path, name, data):
    store = SceneStore(tmp_path).open()
    pending = store.begin_upload(name)
    pending.write(data)
    tracemalloc.start()
    try:
        with pytest.raises(ValueError):  # InvalidInputError and its kin
            store.commit(pending)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < PEAK_BYTES, f"{name}: {peak / 2**20:.1f} MiB"
    assert store.list() == [] and [p.name for p in (tmp_path / "scenes").iterdir()] == []


@pytest.mark.parametrize(
    "name, data",
    [
        ("utf16.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".encode("utf-16")),
        ("latin1.obj", "# caf\xe9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".encode("latin-1")),
    ],
)
def test_other_encodings_of_a_good_mesh_are_read(served, name, data):
    client, _ = served
    response = upload(client, data, name)
    assert response.status_code == 201, response.text
    assert response.json()["stats"]["triangles"] == 1
    assert client.delete(f"/v1/scenes/{response.json()['id']}").status_code == 204
