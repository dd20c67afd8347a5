"""The display mesh (sensorsim.viewer.glb): read back by trimesh's glTF reader, the shape it was
given (anchor-relative float32), decimated within the bound, bad vertices left out."""

from __future__ import annotations

import io
import json
import struct

import numpy as np
import pytest
import trimesh

from sensorsim.errors import InvalidInputError
from sensorsim.scenes import street
from sensorsim.viewer.glb import DisplayMesh, glb_bytes


def _read(data: bytes) -> tuple[dict, list[tuple[np.ndarray, np.ndarray]]]:
    """(glTF JSON, [(world vertices, faces)]) through trimesh (its y-up turn undone by hand)."""
    length = struct.unpack_from("<I", data, 12)[0]
    document = json.loads(data[20 : 20 + length])
    scene = trimesh.load(io.BytesIO(data), file_type="glb")
    meshes = []
    for name in scene.graph.nodes_geometry:
        transform, geometry = scene.graph[name]
        mesh = scene.geometry[geometry].copy()
        mesh.apply_transform(transform)
        # glTF y up back to z up: (x, y, z) <- (x, -z, y)
        vertices = np.column_stack([mesh.vertices[:, 0], -mesh.vertices[:, 2], mesh.vertices[:, 1]])
        meshes.append((vertices, np.asarray(mesh.faces)))
    return document, meshes


def test_round_trip_keeps_the_mesh_far_from_the_origin():
    mesh = street(20_000, 0)
    offset = np.array([4.2e5, 5.7e6, 30.0])  # a UTM-sized position
    data = glb_bytes([DisplayMesh("street", mesh.vertices + offset, mesh.faces)])
    document, [(vertices, faces)] = _read(data)
    assert document["asset"]["extras"] == {
        "triangles": len(mesh.faces),
        "triangles_shown": len(mesh.faces),
        "decimated": False,
        "cell_m": None,
    }
    anchor = document["nodes"][1]["translation"]
    assert np.all(np.abs(np.asarray(anchor) - offset) < 200)  # the bounds' centre, near the street
    # each triangle's corners where they were, to float32 precision of anchor-relative metres
    assert faces.shape == mesh.faces.shape
    given = (mesh.vertices + offset)[mesh.faces]
    got = vertices[faces]
    assert np.abs(got - given).max() < 1e-4


def test_decimation_keeps_within_the_bound_and_the_bounds():
    mesh = street(60_000, 0)
    data = glb_bytes([DisplayMesh("street", mesh.vertices, mesh.faces)], max_triangles=5_000)
    document, [(vertices, faces)] = _read(data)
    extras = document["asset"]["extras"]
    assert extras["decimated"] is True and extras["triangles"] == len(mesh.faces)
    assert 1_000 < extras["triangles_shown"] == len(faces) <= 5_000
    # merged vertices are means of cells: inside the original bounds, and the extent is kept
    low, high = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    assert np.all(vertices.min(axis=0) >= low - 1e-6) and np.all(vertices.max(axis=0) <= high + 1e-6)
    assert np.all((vertices.max(axis=0) - vertices.min(axis=0)) > 0.8 * (high - low))
    # no collapsed triangle
    assert np.all((faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2]))


def test_non_finite_and_out_of_range_faces_are_left_out():
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [np.nan, 0, 0], [0, 0, 1]], dtype=float)
    faces = np.array([[0, 1, 2], [0, 1, 3], [0, 2, 9], [0, 1, 4]])
    document, [(_, got)] = _read(glb_bytes([DisplayMesh("m", vertices, faces)]))
    assert document["asset"]["extras"]["triangles"] == 2
    assert len(got) == 2


def test_no_triangles_is_a_valid_empty_glb():
    data = glb_bytes([DisplayMesh("empty", np.zeros((0, 3)), np.zeros((0, 3), dtype=int))])
    document, meshes = _read(data)
    assert meshes == [] and document["asset"]["extras"]["triangles_shown"] == 0


@pytest.mark.parametrize("bad", [0, -3, 2.5, True, "10"])
def test_max_triangles_is_checked(bad):
    with pytest.raises(InvalidInputError) as caught:
        glb_bytes([DisplayMesh("m", np.eye(3), np.array([[0, 1, 2]]))], max_triangles=bad)
    assert caught.value.field == "max_triangles"
