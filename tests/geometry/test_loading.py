"""load_meshes: every mesh of a file, faces in the file's order, transforms in float64, and
clear InvalidInputErrors (naming the field) for everything that is not a triangle mesh file.

Files are written with trimesh's own exporters (or by hand where the layout matters); the
expected values come from the source arrays or from small parsers here, not from the loader.
"""

from __future__ import annotations

import dataclasses
import io
import json
import struct
from pathlib import Path

import numpy as np
import pytest
import trimesh

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.loading import LoadedMesh, load_meshes

DATA = Path(__file__).resolve().parents[1] / "data"


def random_mesh(seed: int, triangles: int = 40, vertices: int = 25, offset=(0.0, 0.0, 0.0)) -> trimesh.Trimesh:
    """Random triangles over random vertices: no structure a loader could 'fix' without us noticing.
    Includes repeated faces and one degenerate face, which process=True would remove."""
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(vertices, 3)) + np.asarray(offset)
    f = rng.integers(0, vertices, size=(triangles, 3))
    f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
    f = np.concatenate([f, f[:3], [[0, 0, 1]]])  # duplicates and a degenerate face at the end
    return trimesh.Trimesh(v, f, process=False)


def triangles_of(mesh) -> np.ndarray:
    return np.asarray(mesh.vertices)[np.asarray(mesh.faces)]


def check_types(meshes):
    assert isinstance(meshes, list) and meshes
    for m in meshes:
        assert isinstance(m, LoadedMesh)
        assert m.vertices.dtype == np.float64 and m.vertices.ndim == 2 and m.vertices.shape[1] == 3
        assert m.faces.dtype == np.int64 and m.faces.ndim == 2 and m.faces.shape[1] == 3
        assert isinstance(m.name, str) and m.name
        assert m.faces.min() >= 0 and m.faces.max() < len(m.vertices)


def parse_obj(text: str):
    """Tiny independent OBJ reader: {object name or None: triangles (k, 3, 3)} in file order,
    and the object order (by first face). Triangles and positive indices only."""
    vertices, per_object, order, current = [], {}, [], None
    for line in text.splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v":
            vertices.append([float(x) for x in parts[1:4]])
        elif parts[0] == "o":
            current = line[2:].strip()
        elif parts[0] == "f":
            index = [int(p.split("/")[0]) - 1 for p in parts[1:]]
            assert len(index) == 3
            if current not in per_object:
                per_object[current] = []
                order.append(current)
            per_object[current].append(index)
    v = np.array(vertices, dtype=np.float64)
    return order, {k: v[np.array(f)] for k, f in per_object.items()}


def glb_header(data: bytes) -> dict:
    length = struct.unpack("<I", data[12:16])[0]
    return json.loads(data[20 : 20 + length])


# ------------------------------------------------------------------------------- OBJ


def test_obj_two_objects_in_file_order_with_their_faces(tmp_path):
    first, second = random_mesh(1), random_mesh(2, offset=(4.0, 0.0, 0.0))
    scene = trimesh.Scene()
    # "zeta" before "alpha": the loader must keep the file's order, not sort names
    scene.add_geometry(first, geom_name="zeta", node_name="zeta")
    scene.add_geometry(second, geom_name="alpha", node_name="alpha")
    path = tmp_path / "two.obj"
    scene.export(path)  # trimesh's OBJ exporter writes `o zeta`, `o alpha` and vertex normals

    order, expected = parse_obj(path.read_text())
    assert order == ["zeta", "alpha"]
    meshes = load_meshes(path)
    check_types(meshes)
    assert [m.name for m in meshes] == ["zeta", "alpha"]
    for mesh, source in zip(meshes, (first, second)):
        assert mesh.faces.shape == source.faces.shape
        # the file's triangles, in the file's order, duplicates and degenerate ones included
        np.testing.assert_array_equal(triangles_of(mesh), expected[mesh.name])
        np.testing.assert_allclose(triangles_of(mesh), triangles_of(source), rtol=0, atol=1e-7)


HAND_OBJ = """\
# faces before any object, objects with interleaved vertex blocks, a material switch
# and a group line inside an object, and an object that comes back later
v 0 0 0
v 1 0 0
v 0 1 0
f 1 2 3
o beta
v 0 0 1
v 1 0 1
v 0 1 1
v 1 1 1
f 4 5 6
usemtl red
f 5 7 6
o alpha
v 0 0 2
v 1 0 2
v 0 1 2
f 8 9 10
g somegroup
f 10 9 4
o beta
f 4 6 10
"""


@pytest.mark.parametrize("as_path", [True, False])
def test_obj_objects_materials_groups_and_a_returning_object(tmp_path, as_path):
    order, expected = parse_obj(HAND_OBJ)
    assert order == [None, "beta", "alpha"]
    if as_path:
        path = tmp_path / "hand.obj"
        path.write_text(HAND_OBJ)
        meshes, unnamed = load_meshes(str(path)), "hand.obj"
    else:
        meshes, unnamed = load_meshes(io.BytesIO(HAND_OBJ.encode()), file_type="obj"), "geometry"
    check_types(meshes)
    # one mesh per `o`, ordered by first face; `usemtl` and `g` do not split an object
    assert [m.name for m in meshes] == [unnamed, "beta", "alpha"]
    for mesh, key in zip(meshes, order):
        np.testing.assert_array_equal(triangles_of(mesh), expected[key])
    assert [len(m.faces) for m in meshes] == [1, 3, 2]


def test_obj_real_file_with_570_objects_keeps_every_face_in_order():
    text = (DATA / "delft.obj").read_text()
    order, expected = parse_obj(text)
    meshes = load_meshes(DATA / "delft.obj")
    check_types(meshes)
    assert [m.name for m in meshes] == order
    assert len(meshes) == 570
    for mesh in meshes:
        np.testing.assert_array_equal(triangles_of(mesh), expected[mesh.name])
    assert sum(len(m.faces) for m in meshes) == 36271


def test_obj_all_quads_numbering_is_trimeshs():
    """Pins trimesh's triangulation of an all-quad file (documented in loading.py): quad k of
    n becomes triangles k and n + k. If trimesh changes this, the documentation must too."""
    text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n"
    (mesh,) = load_meshes(text.encode(), file_type="obj")
    quads = np.array([[0, 1, 2, 3], [1, 4, 5, 2]])
    expected_vertex_rows = np.concatenate([quads[:, [0, 1, 2]], quads[:, [2, 3, 0]]])
    v = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0], [2, 1, 0]], dtype=float)
    np.testing.assert_array_equal(triangles_of(mesh), v[expected_vertex_rows])


# ------------------------------------------------------------------------------- glTF / GLB


def test_glb_scene_meshes_transforms_and_an_instance(tmp_path):
    first, second = random_mesh(3), random_mesh(4)
    # a transform far from the origin: applied in float32 it would be off by centimetres
    transform = trimesh.transformations.rotation_matrix(0.7, [0.3, -0.2, 0.9])
    transform[:3, :3] *= 1.5
    transform[:3, 3] = [412345.25, -5311234.5, 123.125]
    scene = trimesh.Scene()
    scene.add_geometry(first, geom_name="zeta", node_name="zeta_node")
    scene.add_geometry(second, geom_name="alpha", node_name="moved", transform=transform)
    # the same mesh placed a second time, at the identity
    scene.graph.update(frame_from=scene.graph.base_frame, frame_to="again", geometry="alpha", matrix=np.eye(4))
    path = tmp_path / "scene.glb"
    scene.export(path)

    header = glb_header(path.read_bytes())
    assert [m["name"] for m in header["meshes"]] == ["zeta", "alpha"]
    meshes = load_meshes(path)
    check_types(meshes)
    # file mesh order; a mesh placed twice comes once per node (nodes by name) as "node/mesh"
    assert [m.name for m in meshes] == ["zeta", "again/alpha", "moved/alpha"]

    # GLB stores float32 positions; the node transform is applied to them in float64
    v_first = first.vertices.astype(np.float32).astype(np.float64)
    v_second = second.vertices.astype(np.float32).astype(np.float64)
    moved = v_second @ transform[:3, :3].T + transform[:3, 3]
    np.testing.assert_array_equal(meshes[0].faces, first.faces)
    np.testing.assert_array_equal(meshes[0].vertices, v_first)
    np.testing.assert_array_equal(meshes[1].faces, second.faces)
    np.testing.assert_array_equal(meshes[1].vertices, v_second)
    np.testing.assert_array_equal(meshes[2].faces, second.faces)
    np.testing.assert_allclose(meshes[2].vertices, moved, rtol=1e-15, atol=1e-9)


def test_glb_mirroring_transform_keeps_the_file_winding():
    mesh = random_mesh(5)
    mirror = np.diag([-1.0, 1.0, 1.0, 1.0])
    scene = trimesh.Scene()
    scene.add_geometry(mesh, geom_name="m", node_name="m", transform=mirror)
    (loaded,) = load_meshes(scene.export(file_type="glb"), file_type="glb")
    np.testing.assert_array_equal(loaded.faces, mesh.faces)  # trimesh's dump() would flip them
    np.testing.assert_array_equal(loaded.vertices, mesh.vertices.astype(np.float32) * [-1.0, 1.0, 1.0])


def test_gltf_text_with_embedded_buffer():
    mesh = random_mesh(6)
    scene = trimesh.Scene()
    scene.add_geometry(mesh, geom_name="solo", node_name="solo")
    text = trimesh.exchange.gltf.export_gltf(scene, embed_buffers=True)["model.gltf"]
    (loaded,) = load_meshes(io.BytesIO(text), file_type="gltf")
    assert loaded.name == "solo"
    np.testing.assert_array_equal(loaded.faces, mesh.faces)


# ------------------------------------------------------------------------------- PLY, STL, OFF


@pytest.mark.parametrize("encoding", ["binary", "ascii"])
def test_ply_vertices_and_faces_exactly_as_written(tmp_path, encoding):
    mesh = random_mesh(7)
    vertices = np.concatenate([mesh.vertices, [[9.0, 9.0, 9.0]]])  # an unreferenced vertex
    source = trimesh.Trimesh(vertices, mesh.faces, process=False)
    path = tmp_path / "mesh.ply"
    path.write_bytes(source.export(file_type="ply", encoding=encoding))
    (loaded,) = load_meshes(path)
    check_types([loaded])
    np.testing.assert_array_equal(loaded.faces, source.faces)
    # trimesh's PLY exporter writes float32 positions
    written = source.vertices.astype(np.float32).astype(np.float64)
    if encoding == "binary":
        np.testing.assert_array_equal(loaded.vertices, written)
    else:
        np.testing.assert_allclose(loaded.vertices, written, rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("file_type", ["stl", "stl_ascii"])
def test_stl_triangles_in_order(tmp_path, file_type):
    mesh = random_mesh(8)
    mesh = trimesh.Trimesh(mesh.vertices, mesh.faces[:-1], process=False)  # no zero-area face
    data = mesh.export(file_type=file_type)
    path = tmp_path / "mesh.stl"
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    (loaded,) = load_meshes(path)
    check_types([loaded])
    assert loaded.faces.shape == mesh.faces.shape
    expected = triangles_of(mesh).astype(np.float32).astype(np.float64)
    tol = 0 if file_type == "stl" else 1e-6
    np.testing.assert_allclose(triangles_of(loaded), expected, rtol=tol, atol=tol)


def test_ascii_stl_with_two_solids():
    text = (
        "solid first\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
        "endloop\nendfacet\nendsolid first\n"
        "solid second\nfacet normal 0 0 1\nouter loop\nvertex 0 0 1\nvertex 1 0 1\nvertex 0 1 1\n"
        "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 2\nvertex 1 0 2\nvertex 0 1 2\n"
        "endloop\nendfacet\nendsolid second\n"
    )
    meshes = load_meshes(text.encode(), file_type="stl")
    assert [m.name for m in meshes] == ["first", "second"]
    assert [len(m.faces) for m in meshes] == [1, 2]
    np.testing.assert_array_equal(triangles_of(meshes[1])[:, 0, 2], [1.0, 2.0])


def test_off_triangles(tmp_path):
    path = tmp_path / "tri.off"
    path.write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 3 1 0\n")
    (loaded,) = load_meshes(path)
    np.testing.assert_array_equal(loaded.faces, [[0, 1, 2], [3, 1, 0]])
    np.testing.assert_array_equal(loaded.vertices, [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])


# ------------------------------------------------------------------------------- sources


def test_sources_path_str_bytes_and_file_objects(tmp_path):
    mesh = random_mesh(9)
    data = mesh.export(file_type="ply")
    path = tmp_path / "m.ply"
    path.write_bytes(data)
    results = [
        load_meshes(path),
        load_meshes(str(path)),
        load_meshes(data, file_type="ply"),
        load_meshes(io.BytesIO(data), file_type=".PLY"),
        load_meshes(io.BytesIO(data), file_type="upload.ply"),
    ]
    with open(path, "rb") as handle:
        results.append(load_meshes(handle, file_type="ply"))
    for meshes in results:
        (loaded,) = meshes
        np.testing.assert_array_equal(loaded.faces, mesh.faces)
        np.testing.assert_array_equal(loaded.vertices, mesh.vertices.astype(np.float32))
    # a text stream of a text format works too
    (from_text,) = load_meshes(io.StringIO("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), file_type="obj")
    np.testing.assert_array_equal(from_text.faces, [[0, 1, 2]])


def test_loaded_mesh_is_frozen_and_read_only():
    (loaded,) = load_meshes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", file_type="obj")
    with pytest.raises(dataclasses.FrozenInstanceError):
        loaded.name = "other"
    with pytest.raises(ValueError):
        loaded.vertices[0, 0] = 5.0
    with pytest.raises(ValueError):
        loaded.faces[0, 0] = 1


# ------------------------------------------------------------------------------- bad input


def _point_cloud_ply() -> bytes:
    return trimesh.PointCloud(np.random.default_rng(0).normal(size=(10, 3))).export(file_type="ply")


def _dxf() -> bytes:
    data = trimesh.path.creation.circle(radius=1.0).export(file_type="dxf")
    return data.encode() if isinstance(data, str) else data


BAD_FILES = {
    "empty.obj": b"",
    "blank.stl": b"   \n\n  ",
    "garbage.ply": b"this is not a ply file at all",
    "garbage.glb": b"glTF\x02\x00\x00\x00garbage garbage",
    "garbage.stl": b"\x00\x01\x02 not an stl",
    "points.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\n",
    "points.ply": _point_cloud_ply(),
    "circle.dxf": _dxf(),
    "outofrange.obj": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n",
    "unknown.foo": b"v 0 0 0\n",
    "noextension": b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
}


def _assert_clean(error: InvalidInputError, field: str, *fragments: str):
    assert error.field == field
    assert isinstance(error, ValueError)
    text = str(error)
    assert text.startswith(f"{field}: ")
    for fragment in fragments:
        assert fragment in text, text
    assert "Traceback" not in text
    # no trimesh traceback chained to it
    assert error.__cause__ is None and (error.__context__ is None or error.__suppress_context__)


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_files_by_path_name_the_path(tmp_path, name):
    path = tmp_path / name
    path.write_bytes(BAD_FILES[name])
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(path)
    _assert_clean(caught.value, "path", name)


@pytest.mark.parametrize("name", sorted(n for n in BAD_FILES if "." in n and not n.endswith(".foo")))
def test_bad_uploads_name_the_file(name):
    file_type = name.rsplit(".", 1)[1]
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(io.BytesIO(BAD_FILES[name]), file_type=file_type)
    _assert_clean(caught.value, "file")


@pytest.mark.parametrize(
    "name, fragment",
    [("points.obj", "point cloud"), ("points.ply", "point cloud"), ("circle.dxf", "path"), ("empty.obj", "empty")],
)
def test_messages_say_what_was_found(tmp_path, name, fragment):
    path = tmp_path / name
    path.write_bytes(BAD_FILES[name])
    with pytest.raises(InvalidInputError, match=fragment):
        load_meshes(path)


def test_missing_file_and_directory(tmp_path):
    missing = tmp_path / "nowhere" / "scene.glb"
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(missing)
    _assert_clean(caught.value, "path", str(missing), "no such file")
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(tmp_path)
    _assert_clean(caught.value, "path", "directory")
    with pytest.raises(InvalidInputError) as caught:
        load_meshes("")
    _assert_clean(caught.value, "path")


def test_file_type_errors():
    data = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(io.BytesIO(data))
    _assert_clean(caught.value, "file_type", "required")
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(data)
    _assert_clean(caught.value, "file_type")
    for bad in ["foo", "", 3, None]:
        if bad is None:
            continue
        with pytest.raises(InvalidInputError) as caught:
            load_meshes(data, file_type=bad)
        _assert_clean(caught.value, "file_type", repr(bad))


def test_unknown_extension_lists_the_readable_types(tmp_path):
    path = tmp_path / "scene.foo"
    path.write_bytes(b"x")
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(path)
    _assert_clean(caught.value, "path", "'foo'", "glb", "obj", "ply", "stl")


def test_not_a_source():
    with pytest.raises(InvalidInputError) as caught:
        load_meshes(42)
    _assert_clean(caught.value, "path", "int")


# ------------------------------------------------------------------------------- Scene.from_file


def test_scene_from_file_gives_geometry_ids_and_names(tmp_path):
    pytest.importorskip("sensorsim._core", reason="the native core is not built")
    from sensorsim import Scene

    text = "o near\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 1 2 3\no far\nv 0 0 2\nv 1 0 2\nv 0 1 2\nv -1 0 2\nf 4 5 6\nf 4 6 7\n"
    path = tmp_path / "two.obj"
    path.write_text(text)
    scene = Scene.from_file(path)
    assert scene.geometry_names == ["near", "far"]
    origins = np.array([[0.2, 0.2, 0.0], [-0.2, 0.2, 0.0]])
    directions = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0]])
    hits = scene.cast_rays(origins, directions)
    np.testing.assert_array_equal(hits.geometry_ids, [0, 1])
    np.testing.assert_array_equal(hits.primitive_ids, [0, 1])  # face 1 of "far" is (4, 6, 7)
    np.testing.assert_allclose(hits.t_hit, [1.0, 2.0], rtol=1e-6)
