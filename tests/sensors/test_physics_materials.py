"""Materials (issue 14, part 4): reflectances at the sensor's wavelength from a table of measured
values, from glTF materials, mesh extras and per-vertex attributes, from PLY face properties and
from the scan; retroreflectors that saturate and bloom; a specular lobe; bad values refused.
Expected numbers come from the shared physics note (section 5, ASTER spectra as HELIOS++ reads
them; check T-MAT) unless a test says otherwise.
"""

from __future__ import annotations

import logging
import math

import numpy as np
import pytest
import trimesh
import yaml
from api_support import assert_error, make_client, upload, wall_obj
from trimesh.visual.material import PBRMaterial

from sensorsim import Scene
from sensorsim.api import Settings, create_app
from sensorsim.cli import main
from sensorsim.errors import InvalidInputError
from sensorsim.geometry.loading import load_meshes
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.materials import BUILTIN_MATERIALS, brdf_factor, builtin_material, inline_material
from sensorsim.sensors.scan import scan


def quad_mesh(x: float, y0: float, y1: float, z0: float, z1: float) -> trimesh.Trimesh:
    vertices = np.array([[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]], dtype=float)
    return trimesh.Trimesh(vertices, [[0, 1, 2], [0, 2, 3]], process=False)


def raster(rows: int, columns: int, h_fov_deg: float, v_fov_deg: float, **physics) -> object:
    """A flash raster with the OS1's calibration (10 % at 40 m) and its physics block on."""
    block = {"detection": dict(range_m=40.0, reflectivity=0.1), "subrays": 1, **physics}
    return load_sensor(
        dict(
            type="pattern_lidar",
            name="raster_os1",
            scan_duration_s=0.0,
            range_min_m=0.5,
            range_max_m=300.0,
            pattern=dict(kind="raster", h_fov_deg=h_fov_deg, v_fov_deg=v_fov_deg, rows=rows, columns=columns),
            physics=block,
        )
    )


def test_builtin_reflectances_are_the_aster_values_at_the_wavelength():
    # Physics note table 5.1: asphalt 27.76 %, grass 50.86 %, conifer 51.51 %, pine wood 91.83 % at 905 nm
    for name, expected in (("asphalt", 0.2776), ("grass", 0.5086), ("conifer", 0.5151), ("pine_wood", 0.9183)):
        assert BUILTIN_MATERIALS[name].albedo_at(905.0) == pytest.approx(expected, abs=1e-12)
    asphalt = builtin_material("Asphalt")  # looked up case-blind
    assert asphalt is not None and asphalt.albedo_at(1550.0) == pytest.approx(0.3616, abs=1e-12)
    # linear between the table's wavelengths, held beyond them
    assert asphalt.albedo_at(0.5 * (905.0 + 1550.0)) == pytest.approx(0.5 * (0.2776 + 0.3616), abs=1e-12)
    assert asphalt.albedo_at(400.0) == pytest.approx(0.2687) and asphalt.albedo_at(3000.0) == pytest.approx(0.3616)
    assert builtin_material("no such thing") is None


def _gltf_scene(tmp_path) -> Scene:
    """Three walls side by side at x = 10 m: "road" of material asphalt, "board" with mesh extras
    sensorsim.reflectivity 0.3, "panel" with a _REFLECTIVITY vertex attribute (faces 0.2 and 0.5)."""
    road = quad_mesh(10.0, 2.0, 6.0, -2.0, 2.0)
    road.visual = trimesh.visual.TextureVisuals(material=PBRMaterial(name="asphalt"))
    board = quad_mesh(10.0, -2.0, 2.0, -2.0, 2.0)
    board.metadata["sensorsim"] = {"reflectivity": {"905": 0.3, "1550": 0.1}}
    panel = quad_mesh(10.0, -6.0, -2.0, -2.0, 2.0)
    # face 0 is (0, 1, 2), face 1 is (0, 2, 3): vertex values that average to 0.2 and 0.5
    panel.vertex_attributes["_REFLECTIVITY"] = np.array([0.3, 0.1, 0.2, 1.0], dtype=np.float32)
    scene = trimesh.Scene()
    for name, mesh in (("road", road), ("board", board), ("panel", panel)):
        scene.add_geometry(mesh, geom_name=name)
    path = tmp_path / "walls.glb"
    path.write_bytes(scene.export(file_type="glb"))
    return Scene.from_file(path)


def test_gltf_materials_extras_and_vertex_attribute_give_each_point_its_reflectivity(tmp_path):
    # Physics note check T-MAT: per-point rho equals the source; material name "asphalt" gives 0.2776.
    scene = _gltf_scene(tmp_path)
    assert scene.geometry_names == ["road", "board", "panel"]
    surfaces = scene.geometry_surfaces
    assert surfaces[0].material == "asphalt" and surfaces[1].extras == {"reflectivity": {"905": 0.3, "1550": 0.1}}
    assert surfaces[2].face_albedo == pytest.approx([0.2, 0.5], abs=1e-7)
    config = raster(40, 120, 60.0, 20.0)
    cloud = scan(scene, config, Pose(), seed=0, explain=True).cloud
    hit = np.isfinite(cloud["range_true"])
    geometry = cloud["geometry_id"]
    rho = cloud["surface_reflectivity"]
    assert np.all(rho[hit & (geometry == 0)] == pytest.approx(0.2776, abs=1e-6))
    assert np.all(rho[hit & (geometry == 1)] == pytest.approx(0.3, abs=1e-6))
    panel = rho[hit & (geometry == 2)]
    assert np.unique(panel) == pytest.approx([0.2, 0.5], abs=1e-6)
    # the intensity of a return is rho cos(theta) (the beam fills the wall)
    kept = cloud["reason"] == 0
    cosine = np.cos(np.radians(cloud["incidence_deg"][kept]))
    assert cloud["intensity"][kept] == pytest.approx(rho[kept] * cosine, rel=1e-4, abs=1e-6)
    # the extras' spectrum is read at the sensor's wavelength
    at_1550 = raster(40, 120, 60.0, 20.0, wavelength_nm=1550.0)
    cloud = scan(scene, at_1550, Pose(), seed=0, explain=True).cloud
    board = cloud["surface_reflectivity"][np.isfinite(cloud["range_true"]) & (cloud["geometry_id"] == 1)]
    assert board.size and np.all(board == pytest.approx(0.1, abs=1e-6))


def test_the_scan_overrides_the_file_and_a_number_overrides_a_material(tmp_path):
    scene = _gltf_scene(tmp_path)
    config = raster(20, 60, 60.0, 20.0)
    cloud = scan(
        scene, config, Pose(), seed=0, explain=True, materials={"road": "pine_wood"}, reflectivity={"board": 0.05}
    ).cloud
    rho, geometry = cloud["surface_reflectivity"], cloud["geometry_id"]
    hit = np.isfinite(cloud["range_true"])
    assert np.all(rho[hit & (geometry == 0)] == pytest.approx(0.9183, abs=1e-6))
    assert np.all(rho[hit & (geometry == 1)] == pytest.approx(0.05, abs=1e-6))


def test_physics_off_reads_one_reflectivity_per_geometry(tmp_path):
    # a thin beam's intensity: rho cos(theta) (10 / max(r, 10))^2 with the material's rho per geometry
    scene = _gltf_scene(tmp_path)
    config = load_sensor({**raster(20, 60, 60.0, 20.0).model_dump(), "physics": None})
    cloud = scan(scene, config, Pose(), ideal=True, fields=["geometry_id", "incidence_deg", "range"]).cloud
    road = cloud["geometry_id"] == 0
    expected = (
        0.2776 * np.cos(np.radians(cloud["incidence_deg"][road])) * (10.0 / np.maximum(cloud["range"][road], 10.0)) ** 2
    )
    assert road.any() and cloud["intensity"][road] == pytest.approx(expected, rel=1e-4)


def test_an_unknown_material_takes_the_default_and_is_said_once(tmp_path, caplog):
    mesh = quad_mesh(10.0, -5.0, 5.0, -5.0, 5.0)
    mesh.visual = trimesh.visual.TextureVisuals(material=PBRMaterial(name="unobtainium_paint"))
    path = tmp_path / "odd.glb"
    path.write_bytes(trimesh.Scene([mesh]).export(file_type="glb"))
    scene = Scene.from_file(path)
    config = raster(10, 10, 10.0, 10.0)
    with caplog.at_level(logging.WARNING, logger="sensorsim.materials"):
        first = scan(scene, config, Pose(), seed=0, explain=True, reflectivity=0.35).cloud
        scan(scene, config, Pose(), seed=0, explain=True)
    said = [r for r in caplog.records if "unobtainium_paint" in r.getMessage()]
    assert len(said) == 1
    assert np.all(first["surface_reflectivity"][first["reason"] == 0] == pytest.approx(0.35, abs=1e-6))


def test_ply_face_property_reflectivity_is_read_per_face(tmp_path):
    text = (
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
        "element face 2\nproperty list uchar int vertex_indices\nproperty float reflectivity\nend_header\n"
        "10 -5 -5\n10 5 -5\n10 5 5\n10 -5 5\n3 0 1 2 0.15\n3 0 2 3 0.85\n"
    )
    path = tmp_path / "wall.ply"
    path.write_text(text)
    (mesh,) = load_meshes(path)
    assert mesh.surface.face_albedo == pytest.approx([0.15, 0.85])
    cloud = scan(Scene.from_file(path), raster(20, 20, 40.0, 40.0), Pose(), seed=0, explain=True).cloud
    seen = np.unique(cloud["surface_reflectivity"][cloud["reason"] == 0])
    assert seen == pytest.approx([0.15, 0.85], abs=1e-6)
    path.write_text(text.replace("0.85", "1.5"))
    with pytest.raises(InvalidInputError) as error:
        load_meshes(path)
    assert error.value.field == "path" and "face 1" in error.value.message and "1.5" in error.value.message


def _sign_scene() -> Scene:
    """A 0.6 m square sign at 50 m (geometry 0) before a wall at 60 m (geometry 1)."""
    sign = quad_mesh(50.0, -0.3, 0.3, -0.3, 0.3)
    wall = quad_mesh(60.0, -30.0, 30.0, -30.0, 30.0)
    return Scene.from_meshes([(sign.vertices, sign.faces), (wall.vertices, wall.faces)])


def test_a_retroreflective_sign_saturates_and_blooms_by_the_footprint():
    # The OS1-64's footprint (3.86 mrad full 1/e^2, 19 sub-rays): 0.193 m across at 50 m. The
    # sheeting's gain (pi * 70, physics note 5.1) makes the sign the strongest echo of every beam
    # whose footprint touches it: it looks wider, by up to the footprint, and its intensity is 1.
    columns = 241
    half_span = math.atan(0.6 / 50.0)
    physics = dict(divergence_mrad=3.86, subrays=19, echo_separation_m=0.9)
    config = raster(1, columns, 2.0 * math.degrees(half_span), 0.01, **physics)
    step = 2.0 * half_span / columns
    across = 50.0 * np.tan(half_span - (np.arange(columns) + 0.5) * step)  # the raster's cell centres
    footprint = 2.0 * 50.0 * math.tan(0.5 * 3.86e-3)

    def seen(materials):
        cloud = scan(_sign_scene(), config, Pose(), seed=0, organized=True, materials=materials, fields=["range"]).cloud
        return cloud, cloud["range"] < 55.0

    diffuse, on_diffuse = seen({0: {"reflectivity": 0.8}, 1: {"reflectivity": 0.8}})
    retro, on_retro = seen({0: "retroreflective_sheeting", 1: {"reflectivity": 0.8}})
    width_diffuse = np.ptp(across[on_diffuse])
    width_retro = np.ptp(across[on_retro])
    assert 0.6 - 0.02 <= width_diffuse < 0.6 + 0.5 * footprint
    assert 0.6 + 0.9 * footprint <= width_retro <= 0.6 + footprint + 0.01
    assert np.all(retro["intensity"][on_retro] == 1.0)  # saturated
    assert np.all(diffuse["intensity"][on_diffuse] <= 0.8 + 1e-6)


def test_a_retroreflector_is_detected_far_beyond_a_white_target():
    # OS1 calibration: an 80 % wall's P_d at 250 m is Phi(5.0006 * 8 * (40/250)^2 - 3.719) = 0.0015;
    # the sheeting's gain of 220 gives an SNR of 281 there.
    config = raster(20, 20, 1.0, 1.0)
    wall = quad_mesh(250.0, -20.0, 20.0, -20.0, 20.0)
    scene = Scene(wall.vertices, wall.faces)
    white = scan(scene, config, Pose(), seed=3, organized=True, materials={0: {"reflectivity": 0.8}}).cloud
    retro = scan(scene, config, Pose(), seed=3, organized=True, materials={0: "retroreflective_sheeting"}).cloud
    assert np.isfinite(white["x"]).mean() < 0.02
    assert np.isfinite(retro["x"]).all()


def test_a_specular_surface_answers_head_on_only():
    # Phong, as HELIOS++ (Jutzi & Gross 2009), with the lobe clamped: (1 - k_s) cos t + k_s max(cos 2t, 0)^n
    cosine = np.cos(np.radians([0.0, 10.0, 45.0, 80.0]))
    assert brdf_factor(cosine, np.zeros(4), np.ones(4)) == pytest.approx(cosine)
    lobe = brdf_factor(cosine, np.ones(4), np.full(4, 1000.0))
    assert lobe[0] == 1.0 and lobe[1] == pytest.approx(np.cos(np.radians(20.0)) ** 1000) and lobe[2] == 0.0
    assert lobe[3] == 0.0  # HELIOS's |cos 2t| would light this grazing beam
    # water (2 %, all specular) 5 m away: SNR 64 head on; tilted 20 degrees, the lobe is gone
    config = raster(5, 5, 0.5, 0.5)
    for tilt, detected in ((0.0, True), (20.0, False)):
        t = math.radians(tilt)
        vertices = np.array(
            [
                [5.0 - 3 * math.sin(t), -3 * math.cos(t), -3],
                [5.0 + 3 * math.sin(t), 3 * math.cos(t), -3],
                [5.0 + 3 * math.sin(t), 3 * math.cos(t), 3],
                [5.0 - 3 * math.sin(t), -3 * math.cos(t), 3],
            ]
        )
        scene = Scene(vertices, np.array([[0, 1, 2], [0, 2, 3]]))
        cloud = scan(scene, config, Pose(), seed=0, organized=True, materials={0: "water"}).cloud
        assert np.isfinite(cloud["x"]).all() == detected and (np.isfinite(cloud["x"]).any() == detected)


@pytest.mark.parametrize(
    "spec, field",
    [
        ({"reflectivity": 1.5}, "m.reflectivity"),
        ({"reflectivity": float("nan")}, "m.reflectivity"),
        ({"reflectivity": {"905": -0.1}}, "m.reflectivity.905"),
        ({"reflectivity": 0.5, "specular_fraction": 2.0}, "m.specular_fraction"),
        ({"retroreflective": True}, "m.retro_gain"),
        ({"reflectivity": 0.5, "retro_gain": 100.0}, "m.retro_gain"),
        ({"reflectivity": 0.5, "glow": 1}, "m.glow"),
    ],
)
def test_bad_inline_materials_are_refused_naming_the_key(spec, field):
    with pytest.raises(InvalidInputError) as error:
        inline_material("m", spec)
    assert error.value.field == field


def test_cli_refuses_a_reflectivity_above_1(tmp_path, capsys):
    wall = tmp_path / "wall.obj"
    wall.write_bytes(wall_obj(5.0))
    base = [
        "scan",
        "--scene",
        str(wall),
        "--sensor",
        "velodyne_vlp16",
        "--pose",
        "0,0,0",
        "--out",
        str(tmp_path / "a.npy"),
    ]
    with pytest.raises(SystemExit) as stopped:
        main([*base, "--reflectivity", "1.5"])
    assert stopped.value.code == 2
    err = capsys.readouterr().err
    assert "--reflectivity" in err and "1.5" in err and "retroreflect" in err


def test_job_refuses_a_reflectivity_above_1_and_an_unknown_geometry(tmp_path, capsys):
    (tmp_path / "wall.obj").write_bytes(wall_obj(5.0))
    job = dict(scene="wall.obj", sensors=["velodyne_vlp16"], poses=[[0, 0, 0]], output=str(tmp_path / "o.npy"))
    path = tmp_path / "job.yaml"
    path.write_text(yaml.safe_dump({**job, "reflectivity": {"wall": 1.2}}))
    assert main(["run", str(path), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "reflectivity.wall" in err and "1.2" in err
    path.write_text(yaml.safe_dump({**job, "materials": {"wall": {"reflectivity": 0.5, "specular_fraction": -1}}}))
    assert main(["run", str(path), "--quiet"]) == 2
    assert "materials.wall.specular_fraction" in capsys.readouterr().err


def test_http_takes_materials_and_refuses_bad_reflectivity(tmp_path):
    import io

    app = create_app(Settings(data_dir=tmp_path / "data"))
    with make_client(app) as client:
        wall = upload(client, wall_obj(5.0), "wall.obj").json()["id"]
        request = dict(sensor="velodyne_vlp16", pose={"position": [0, 0, 0]}, ideal=True, format="npy")
        body = assert_error(client.post(f"/v1/scenes/{wall}/scan", json={**request, "reflectivity": 1.5}), 422)
        assert body["field"] == "reflectivity" and "1.5" in body["detail"]
        body = assert_error(
            client.post(f"/v1/scenes/{wall}/scan", json={**request, "materials": {"no_such_mesh": "asphalt"}}), 422
        )
        assert body["field"] == "materials.no_such_mesh"
        response = client.post(f"/v1/scenes/{wall}/scan", json={**request, "materials": {"geometry": "pine_wood"}})
        assert response.status_code == 200, response.text[:300]
        cloud = np.load(io.BytesIO(response.content))
        near = cloud["intensity"][np.hypot(cloud["x"], cloud["y"]) < 5.2]  # head on, within 10 m: rho cos
        assert near.max() == pytest.approx(0.9183, abs=2e-3)
