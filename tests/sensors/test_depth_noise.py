"""Depth cameras by principle (issue 18, part 2) against the published figures gathered in the
physics note (section 4): Intel's D4xx RMS-error formula, MinZ and invalid band, the stereo
shadow of a near box; Nguyen et al.'s Kinect v1 noise; the Redwood model's deterministic values;
the Azure Kinect model's flying pixels and invalidation; 16UC1 millimetre output.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np
import pytest

from sensorsim import Scene
from sensorsim.errors import InvalidInputError
from sensorsim.io import write_image
from sensorsim.io.image import DepthImage, ImageMeta, Intrinsics, depth_16uc1
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.config import ActiveStereoConfig
from sensorsim.sensors.depth_models.redwood import distortion_model, redwood_depth
from sensorsim.sensors.depth_models.stereo import edge_band_px, min_z_m, rms_error_m
from sensorsim.sensors.depth_models.structured_light import nguyen_axial_sigma_m, nguyen_lateral_sigma_px
from sensorsim.sensors.scan import scan

ORIGIN = Pose([0.0, 0.0, 0.0])


def plane(x: float, y0: float = -50.0, y1: float = 50.0, z0: float = -50.0, z1: float = 50.0) -> tuple:
    """A rectangle in the plane x = ``x`` facing the camera (vertices, faces)."""
    vertices = np.array([[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]], dtype=float)
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def scene_of(*quads: tuple) -> Scene:
    vertices = np.concatenate([q[0] for q in quads])
    faces = np.concatenate([q[1] + 4 * k for k, q in enumerate(quads)])
    return Scene(vertices, faces)


def camera(principle: dict, width: int = 848, height: int = 480, hfov: float = 90.0, **extra):
    return load_sensor(
        {
            "type": "depth_camera",
            "name": "test",
            "width_px": width,
            "height_px": height,
            "hfov_deg": hfov,
            "depth_min_m": 0.0,
            "depth_max_m": 20.0,
            "principle": principle,
            **extra,
        }
    )


D435 = {"kind": "active_stereo", "baseline_m": 0.05}


# ---------------------------------------------------------------- active stereo (D4xx)


def test_d435_formulas_give_the_note_figures():
    # note 4.1: D435 at 848 px, HFOV 90 deg (f = 424 px), B = 50 mm, subpixel 0.08
    config = ActiveStereoConfig(**D435)
    assert rms_error_m(2.0, 424.0, config) == pytest.approx(0.01509, abs=1e-5)
    assert rms_error_m(2.0, 640.0, config) == pytest.approx(0.0100, abs=1e-5)  # the 1280 px figure
    assert min_z_m(424.0, config) == pytest.approx(0.1683, abs=1e-4)
    assert edge_band_px(1.0, 424.0, config) == pytest.approx(21.2, abs=1e-9)


@pytest.mark.parametrize("depth_m", [1.0, 2.0, 4.0])
def test_d435_rms_error_is_intels_formula_within_5_percent(depth_m):
    image = scan(scene_of(plane(depth_m)), camera(D435), ORIGIN, seed=11).image
    values = image.values[:, 60:].astype(np.float64)  # right of the invalid band
    assert np.isfinite(values).all()
    rms = np.sqrt(np.mean((values - depth_m) ** 2))
    expected = depth_m**2 * 0.08 / (424.0 * 0.05)  # 3.77 / 15.09 / 60.4 mm
    assert rms == pytest.approx(expected, rel=0.05)


def test_d435_min_z_from_the_disparity_search():
    # MinZ = f B / 126 = 168 mm: a plane at 0.15 m gives no depth at all, one at 0.18 m does
    near = scan(scene_of(plane(0.15)), camera(D435), ORIGIN, seed=1).image.values
    assert not np.isfinite(near).any()
    farther = scan(scene_of(plane(0.18)), camera(D435), ORIGIN, seed=1).image.values
    assert np.isfinite(farther[:, 150:]).mean() > 0.99


def test_d435_invalid_band_at_the_left_edge_is_b_f_over_z_wide():
    # D400 datasheet 4.5: B f / Z = 21.2 px at 1 m (42.4 at 0.5 m): columns 0..20 (0..41) give no depth
    for depth_m, first in ((1.0, 21), (0.5, 42)):
        values = scan(scene_of(plane(depth_m)), camera(D435), ORIGIN, seed=2).image.values
        valid_columns = np.isfinite(values).all(axis=0)
        assert not valid_columns[:first].any() and valid_columns[first:].all()


def test_d435_shadow_of_a_near_box_on_the_wall():
    # note 4.5: box face at 0.3 m, wall at 1.0 m, b = 50 mm, f = 424 px. The right imager cannot see
    # the wall for 117 mm beside the box's edge, 49.5 px at 1 m: the box fills the image's right
    # half (y <= 0), the shadow lies just left of its edge.
    scene = scene_of(plane(0.3, -5.0, 0.0, -5.0, 5.0), plane(1.0))
    shadowed = scan(scene, camera({**D435, "occlusion": True}), ORIGIN, seed=3).image.values
    row = shadowed[240]
    edge = int(np.ceil(423.5))  # the first column whose ray has y <= 0 (cx = 423.5)
    assert np.allclose(row[edge + 1 :], 0.3, atol=0.01)
    strip = np.flatnonzero(~np.isfinite(row[100:edge])) + 100
    assert strip.size == pytest.approx(49.5, abs=1.5)
    assert strip.max() == edge - 1 and np.all(np.diff(strip) == 1)  # one strip, against the box
    # without the second ray the same pixels see the wall
    plain = scan(scene, camera(D435), ORIGIN, seed=3).image.values[240]
    assert np.isfinite(plain[100:edge]).all()


# ---------------------------------------------------------------- structured light (Kinect v1)

KINECT = {"kind": "structured_light", "model": "nguyen"}


def test_nguyen_formulas_give_the_note_figures():
    theta = np.radians([0.0, 30.0, 60.0, 70.0, 80.0])
    assert nguyen_lateral_sigma_px(theta) == pytest.approx([0.800, 0.818, 0.870, 0.923, 1.080], abs=1e-3)
    assert nguyen_axial_sigma_m(np.array([0.5, 1.0, 2.0, 3.0]), np.zeros(4)) * 1e3 == pytest.approx(
        [1.22, 1.88, 6.06, 14.04], abs=0.01
    )
    steep = nguyen_axial_sigma_m(np.array([0.5, 1.0, 2.0, 3.0]), np.full(4, np.radians(80.0))) * 1e3
    assert steep == pytest.approx([10.27, 8.28, 10.59, 17.74], abs=0.01)


@pytest.mark.parametrize("depth_m, sigma_mm", [(1.0, 1.88), (2.0, 6.06)])
def test_kinect_axial_noise_on_a_plane(depth_m, sigma_mm):
    # T-KIN: a head-on plane, Nguyen's sigma_z (the lateral shift moves along a plane of one depth)
    image = scan(scene_of(plane(depth_m)), camera(KINECT, 640, 480, 57.0), ORIGIN, seed=5).image
    values = image.values.astype(np.float64)
    assert np.isfinite(values).all()
    assert np.std(values) * 1e3 == pytest.approx(sigma_mm, rel=0.03)
    assert np.mean(values) == pytest.approx(depth_m, abs=2e-4)


def test_kinect_lateral_noise_moves_the_edge_by_0_8_px():
    # Beside a depth edge, a pixel reports the far side when its 0.8 px lateral shift rounds across:
    # one column away, P(0.8 N >= 0.5) = 0.266 (theta = 0 on both planes)
    scene = scene_of(plane(1.0, -5.0, 0.0, -5.0, 5.0), plane(2.0))
    values = scan(scene, camera(KINECT, 640, 480, 57.0), ORIGIN, seed=6).image.values
    edge = 320  # cx = 319.5: columns >= 320 see the near plane
    beside = values[20:-20, edge - 1]  # far plane's last column
    assert np.mean(beside < 1.5) == pytest.approx(0.266, abs=0.03)
    assert np.mean(values[20:-20, edge - 4] < 1.5) < 0.002  # 3 px away: 3.1 sigma


# ---------------------------------------------------------------- Redwood (Open3D's DepthNoiseSimulator)


class ZeroNormals:
    """A generator stand-in whose normal draws are 0: Open3D's deterministic debug mode."""

    def standard_normal(self, shape):
        return np.zeros(shape)


def write_model(path, factor: float = 1.0) -> str:
    """A Redwood distortion model file (5 header lines, 80 x 80 cells of 23 numbers) with every
    cell counted (>= 8000) and every factor ``factor``."""
    lines = ["% header"] * 5
    for y in range(80):
        for x in range(80):
            lines.append(" ".join(map(str, [x, y, 0, *[9000] * 5, *[0] * 10, *[factor] * 5])))
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_redwood_deterministic_values(tmp_path):
    # note 4.3, deterministic mode with a factor-1 model: 0.5 / 1 / 2 / 3 / 5 m become these
    depth = np.array([[0.5, 0.5, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0, 5.0, 5.0]] * 2)
    expected = [0.500071, 1.000142, 1.993191, 2.989787, 5.018571]
    for path in (None, write_model(tmp_path / "ones.txt")):
        out = redwood_depth(depth, path, ZeroNormals())  # type: ignore[arg-type]
        assert out[0, ::2] == pytest.approx(expected, abs=2e-6)
    # a factor of 2 everywhere halves the depth before quantisation: 4 m reads as 2 m did
    twice = redwood_depth(np.full((2, 2), 4.0), write_model(tmp_path / "twos.txt", 2.0), ZeroNormals())  # type: ignore[arg-type]
    assert twice == pytest.approx(np.full((2, 2), 1.993191), abs=2e-6)
    # cells whose counts are all below 8000 give no depth
    lines = (tmp_path / "ones.txt").read_text().splitlines()
    lines[5] = " ".join(map(str, [0, 0, 0, *[10] * 5, *[0] * 10, *[1.0] * 5]))
    (tmp_path / "hole.txt").write_text("\n".join(lines))
    holed = redwood_depth(np.full((6, 8), 2.0), str(tmp_path / "hole.txt"), ZeroNormals())  # type: ignore[arg-type]
    assert np.isnan(holed).all()


def test_redwood_bad_model_files_are_refused(tmp_path):
    short = tmp_path / "short.txt"
    short.write_text("h\n" * 5 + "1 2 3\n")
    with pytest.raises(InvalidInputError, match="holds 3 numbers") as caught:
        distortion_model(str(short))
    assert caught.value.field == "principle.distortion_model_path"
    words = tmp_path / "words.txt"
    words.write_text("h\n" * 5 + "1 two 3\n")
    with pytest.raises(InvalidInputError, match="line 6"):
        distortion_model(str(words))
    with pytest.raises(InvalidInputError, match="cannot read"):
        distortion_model(str(tmp_path / "missing.txt"))


def test_redwood_noise_on_a_plane_is_the_quantised_disparity_noise():
    # sigma of the disparity noise: z^2 0.027778 / 35.13 = 3.16 mm at 2 m before the 14.2 mm
    # quantisation; the quantised output's sigma is the one Open3D gives (see the anchors test)
    image = scan(
        scene_of(plane(2.0)), camera({"kind": "structured_light", "model": "redwood"}, 640, 480, 57.0), ORIGIN, seed=8
    ).image
    values = image.values.astype(np.float64)
    levels = 35.130 * 8.0 / np.round(8.0 * 35.130 / values)  # every value is a level 35.13 * 8 / k
    assert np.allclose(values, levels, atol=2e-6)
    assert len(np.unique(np.round(values, 4))) >= 3  # the noise reaches the neighbouring levels
    assert 1.99 < values.mean() < 2.0
    assert 0.004 < values.std() < 0.008


# ---------------------------------------------------------------- time of flight (Azure Kinect)


def tof(**extra) -> dict:
    return {"kind": "time_of_flight", **extra}


def test_tof_flying_pixel_over_a_step_mixes_to_1_20_m_or_is_invalid():
    # T-TOF: a 1 m / 2 m step through the middle of pixel column 32 (fx 50 px, cx 31.5: that pixel
    # spans y = 0 .. -0.02 at 1 m, its sub-rays y = -0.005 and -0.015); 2 x 2 sub-rays, two on each
    # surface: (1 + 2 / 4) / (1 + 1 / 4) = 1.20 m
    scene = scene_of(plane(1.0, -0.012, 5.0, -5.0, 5.0), plane(2.0))
    intrinsics = dict(fx_px=50.0, fy_px=50.0, cx_px=31.5, cy_px=23.5)
    mixed = load_sensor(
        {"type": "depth_camera", "width_px": 64, "height_px": 48, **intrinsics, "depth_min_m": 0.1,
         "depth_max_m": 5.0, "principle": tof(sigma_ref_m=1e-9, edge_mode="mix", edge_samples=2)}
    )  # fmt: skip
    values = scan(scene, mixed, ORIGIN, seed=1).image.values
    assert values[24, 32] == pytest.approx(1.20, abs=1e-6)
    assert values[24, 20] == pytest.approx(1.0, abs=1e-6) and values[24, 45] == pytest.approx(2.0, abs=1e-6)
    invalidating = load_sensor({**mixed.model_dump(), "principle": tof(sigma_ref_m=1e-9)})
    values = scan(scene, invalidating, ORIGIN, seed=1).image.values
    assert np.isnan(values[24, 32:34]).all()  # the edge pixels: 0 in the SDK's image
    assert np.isfinite(values[24, [20, 31, 34, 45]]).all()


def test_tof_noise_and_low_signal_from_the_spec_corner():
    config = camera(tof(), 160, 120, 75.0)
    # 90 % at 1 m: sigma = 17 mm (1 / 3.86) sqrt(0.15 / 0.9) = 1.80 mm (note 4.4)
    # (the central 40 x 40 pixels, within 13 deg of the axis: cos theta > 0.97)
    values = scan(scene_of(plane(1.0)), config, ORIGIN, seed=2, reflectivity=0.9).image.values[40:80, 60:100]
    assert np.std(values) * 1e3 == pytest.approx(1.80, rel=0.05)
    # 2 % at 3 m: a quarter of the corner's signal is 2.5e-3; 0.02 / 9 = 2.2e-3 is too little
    dark = scan(scene_of(plane(3.0)), config, ORIGIN, seed=2, reflectivity=0.02).image.values
    assert not np.isfinite(dark).any()
    grey = scan(scene_of(plane(3.0)), config, ORIGIN, seed=2, reflectivity=0.1).image.values
    assert np.isfinite(grey[10:-10, 10:-10]).all()
    saturating = camera(tof(saturation_range_m=0.5), 160, 120, 75.0)
    near = scan(scene_of(plane(0.4)), saturating, ORIGIN, seed=2, reflectivity=0.9).image.values
    assert not np.isfinite(near).any()


# ---------------------------------------------------------------- configs, products, output


def test_principle_configs_are_checked():
    with pytest.raises(InvalidInputError, match="leave out axial_noise_c2_per_m") as caught:
        camera(D435, axial_noise_c2_per_m=0.002)
    assert caught.value.field == "principle"
    with pytest.raises(InvalidInputError) as caught:
        camera({"kind": "sonar"})
    assert caught.value.field.startswith("principle") and "sonar" in str(caught.value)
    with pytest.raises(InvalidInputError, match="redwood"):
        camera({"kind": "structured_light", "model": "nguyen", "distortion_model_path": "x.txt"})
    with pytest.raises(InvalidInputError) as caught:
        camera({"kind": "active_stereo", "baseline_m": -0.05})
    assert caught.value.field == "principle.baseline_m"


def test_a_principle_camera_gives_its_image_and_ideal_the_exact_depth():
    scene = scene_of(plane(2.0))
    with pytest.raises(InvalidInputError, match="ask for the image") as caught:
        scan(scene, camera(D435), ORIGIN, seed=1, products="cloud")
    assert caught.value.field == "products"
    exact = scan(scene, camera(D435), ORIGIN, ideal=True).image.values
    assert np.allclose(exact, 2.0, atol=1e-6)  # ideal: no band, no noise
    assert scan(scene, camera(D435), ORIGIN, ideal=True, products="cloud").cloud.shape[0] == 848 * 480


def test_depth_16uc1_is_millimetres_with_0_for_invalid(tmp_path):
    values = np.array([[1.2344, np.nan, 70.0], [-1.0, 0.0002, 65.535]], dtype=np.float32)
    meta = ImageMeta(kind="depth", intrinsics=Intrinsics(100.0, 100.0, 1.0, 0.5))
    image = DepthImage(values, meta)
    assert depth_16uc1(image).tolist() == [[1234, 0, 0], [0, 0, 65535]]
    assert depth_16uc1(image).dtype == np.uint16
    write_image(tmp_path / "d.png", image)
    data = (tmp_path / "d.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    chunks, position = {}, 8
    while position < len(data):  # every chunk's CRC, then the pixels
        (length,) = struct.unpack(">I", data[position : position + 4])
        kind, body = data[position + 4 : position + 8], data[position + 8 : position + 8 + length]
        (crc,) = struct.unpack(">I", data[position + 8 + length : position + 12 + length])
        assert crc == zlib.crc32(kind + body)
        chunks.setdefault(kind, []).append(body)
        position += 12 + length
    width, height, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][0][:10])
    assert (width, height, depth, colour) == (3, 2, 16, 0)
    raw = np.frombuffer(zlib.decompress(b"".join(chunks[b"IDAT"])), dtype=np.uint8).reshape(2, 7)
    assert (raw[:, 0] == 0).all()
    assert raw[:, 1:].copy().view(">u2").astype(int).tolist() == [[1234, 0, 0], [0, 0, 65535]]
    assert any(body.startswith(b"units\x00mm") for body in chunks[b"tEXt"])


def enabled(preset: str, **drop) -> object:
    """The preset with its principle turned on (and the named axial noise terms set to 0)."""
    data = load_sensor(preset).model_dump()
    data["principle"]["enabled"] = True
    data.update(drop)
    return load_sensor(data)


def test_depth_presets_carry_their_principle():
    d435 = load_sensor("realsense_d435")
    assert d435.principle is not None and not d435.principle.enabled
    assert (d435.principle.kind, d435.principle.baseline_m, d435.principle.subpixel_px) == ("active_stereo", 0.05, 0.08)
    with pytest.raises(InvalidInputError, match="axial_noise_c2_per_m"):
        enabled("realsense_d435")
    # at its 1280 px and 87 deg, f = 674.4 px: RMS 9.49 mm at 2 m, MinZ 0.268 m (the datasheet's 0.28 m)
    config = enabled("realsense_d435", axial_noise_c2_per_m=0.0)
    values = scan(scene_of(plane(2.0)), config, ORIGIN, seed=1).image.values[:, 100:].astype(np.float64)
    assert np.sqrt(np.nanmean((values - 2.0) ** 2)) == pytest.approx(4.0 * 0.08 / (674.42 * 0.05), rel=0.05)
    assert min_z_m(config.intrinsics[0], config.principle) == pytest.approx(0.268, abs=1e-3)
    azure = enabled("azure_kinect_nfov", axial_noise_c0_m=0.0)
    assert azure.principle.kind == "time_of_flight" and azure.principle.sigma_ref_m == 0.017
    image = scan(scene_of(plane(3.0)), azure, ORIGIN, seed=1, reflectivity=0.5).image.values
    assert 0.5 < np.isfinite(image).mean() and np.nanstd(image) < 0.017
    kinect = load_sensor("kinect_v1")
    assert kinect.principle.enabled and kinect.principle.model == "nguyen"
    values = scan(scene_of(plane(2.0)), kinect, ORIGIN, seed=1).image.values
    assert np.std(values) * 1e3 == pytest.approx(6.06, rel=0.03)


def test_http_depth_of_a_principle_camera_and_its_scan_refused(tmp_path):
    from api_support import assert_error, make_client, upload, wall_obj

    from sensorsim.api import Settings, create_app

    app = create_app(Settings(data_dir=tmp_path / "data"))
    with make_client(app) as client:
        wall = upload(client, wall_obj(2.0), "wall.obj").json()["id"]
        request = dict(sensor="kinect_v1", pose={"position": [0, 0, 0]}, seed=1)
        response = client.post(f"/v1/scenes/{wall}/scan", json={**request, "format": "npy"})
        body = assert_error(response, 422, error="invalid_input")
        assert body["field"] == "sensor" and "/depth" in body["detail"]
        response = client.post(f"/v1/scenes/{wall}/depth", json=request)
        assert response.status_code == 200 and response.content[:4] == b"v/1\x01"  # OpenEXR


def test_cli_writes_a_principle_cameras_16uc1_png(tmp_path, capsys):
    from sensorsim.cli import main

    out = tmp_path / "kinect.png"
    base = ["scan", "--scene", "builtin:street", "--sensor", "kinect_v1", "--pose", "0,0,1.5", "--seed", "1"]
    assert main([*base, "--out", str(out)]) == 0
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    assert struct.unpack(">IIBB", data[16:26]) == (640, 480, 16, 0)
    assert main([*base, "--out", str(tmp_path / "kinect.pcd")]) == 2  # its principle makes an image
    assert "ask for the image" in capsys.readouterr().err
