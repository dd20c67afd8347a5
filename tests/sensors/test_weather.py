"""Weather on LiDAR (issue 18, part 1): the extinction of fog, rain and snow against their
published laws, Hahner et al.'s fog model against the paper's numbers (physics note 3.2, which
re-integrated the paper's lookup tables), and whole scans in fog, rain and snow: a wall lost in
dense fog, its false returns a few metres out, the same wall as in clear air at 1 km visibility.
Bad weather input is refused at every entry point, naming the key and the value.
"""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
import yaml
from api_support import assert_error, make_client, upload, wall_obj

from sensorsim import Scene
from sensorsim.api import Settings, create_app
from sensorsim.cli import main
from sensorsim.errors import InvalidInputError
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.detection import DetectionModel
from sensorsim.sensors.explain import Reason
from sensorsim.sensors.scan import scan, scan_blocks
from sensorsim.sensors.weather import (
    Weather,
    as_weather,
    fog_extinction_per_m,
    fog_return,
    geometric_extinction_per_m,
    gunn_marshall,
    hahner_fog_point,
    marshall_palmer,
    parse_weather,
    rain_extinction_per_m,
    snow_extinction_per_m,
)

# ---------------------------------------------------------------- extinction


def test_fog_extinction_is_koschmieder_and_kims_wavelength_law():
    # Koschmieder: V = 3.912 / alpha at 550 nm; Kim et al. 2001: q = 0 below 500 m (fog is grey),
    # q = V - 0.5 between 0.5 and 1 km, 0.16 V + 0.34 from 1 to 6 km, 1.3 to 50 km, 1.6 beyond.
    assert fog_extinction_per_m(50.0, 550.0) == pytest.approx(3.912 / 50.0, rel=1e-12)
    assert fog_extinction_per_m(50.0, 905.0) == pytest.approx(3.912 / 50.0, rel=1e-12)
    assert fog_extinction_per_m(1000.0, 905.0) == pytest.approx(3.912e-3 * (905 / 550) ** -0.5, rel=1e-12)
    # the note's example: V = 23 km at 905 nm gives 0.0890 per km (q = 1.3)
    assert fog_extinction_per_m(23_000.0, 905.0) * 1000.0 == pytest.approx(0.0890, abs=5e-4)


def test_rain_extinction_follows_ulbrich_atlas_and_costs_the_note_range():
    # Ulbrich & Atlas 1985: 1.45 R^0.64 dB/km; note 3b: 10 mm/h gives alpha = 1.457e-3 per metre.
    assert rain_extinction_per_m(10.0) == pytest.approx(1.457e-3, rel=1e-3)
    for rate in (1.0, 2.5, 25.0, 50.0):
        db_per_km = 10.0 * math.log10(math.exp(rain_extinction_per_m(rate) * 1000.0))
        assert db_per_km == pytest.approx(1.45 * rate**0.64, rel=1e-12)
    assert rain_extinction_per_m(0.0) == 0.0
    # T-RAIN: a 90 % target detected (P_d 0.9) to 100 m in clear air reaches 88.0 m in 10 mm/h
    # (and 94.5 / 80.9 / 73.9 m at 2.5 / 25 / 50 mm/h, note 3.5).
    model = DetectionModel(threshold=3.719, snr_ref=5.0006, reference_power=0.9 / 100.0**2, extinction_per_m=0.0)
    for rate, expected in ((10.0, 88.0), (2.5, 94.5), (25.0, 80.9), (50.0, 73.9)):
        assert _range_at_p90(model, 0.9, rain_extinction_per_m(rate)) == pytest.approx(expected, abs=0.15)


def _range_at_p90(model: DetectionModel, reflectivity: float, alpha: float) -> float:
    """The range where SNR_ref rho exp(-2 alpha R) / (R^2 P_ref) equals that of P_d = 0.9 (bisection)."""
    target = model.threshold + 1.2815515655446004
    low, high = 1.0, 1000.0
    for _ in range(100):
        middle = 0.5 * (low + high)
        snr = model.snr_ref * reflectivity * math.exp(-2.0 * alpha * middle) / (middle**2 * model.reference_power)
        low, high = (middle, high) if snr > target else (low, middle)
    return low


def test_snow_extinction_from_gunn_marshall_and_the_same_rule_on_rain():
    # Gunn-Marshall mean diameters 1 / Lambda: 0.609 mm at 2.5 mm/h and 0.392 mm at 1 mm/h (note 3.6)
    assert 1.0 / gunn_marshall(2.5)[1] == pytest.approx(0.609, abs=1e-3)
    assert 1.0 / gunn_marshall(1.0)[1] == pytest.approx(0.392, abs=1e-3)
    # alpha = pi 1e-6 N0 / Lambda^3 (Q_ext = 2): the same rule on Marshall-Palmer rain lands within
    # 10 % of Ulbrich-Atlas's measured law from 1 to 20 mm/h (Mie alpha, LISA's check, does the same)
    for rate in (1.0, 5.0, 10.0, 20.0):
        geometric = geometric_extinction_per_m(*marshall_palmer(rate))
        assert geometric == pytest.approx(rain_extinction_per_m(rate), rel=0.10)
    n0, slope = gunn_marshall(2.5)
    assert snow_extinction_per_m(2.5) == pytest.approx(math.pi * 1e-6 * n0 / slope**3, rel=1e-12)
    assert snow_extinction_per_m(2.5) > rain_extinction_per_m(2.5)  # snow dims more than rain at one rate


# ---------------------------------------------------------------- Hahner et al.'s fog


@pytest.mark.parametrize(
    "alpha, integral, peak_m",
    # note 3.2 (c): the paper's lookup tables, their integral T and where it peaks (on the tables'
    # 0.1 m grid; the peak of the continuous curve lies within a grid step of it)
    [(0.005, 4.568e-9, 4.702), (0.01, 4.493e-9, 4.702), (0.03, 4.206e-9, 4.702), (0.06, 3.816e-9, 4.602),
     (0.10, 3.362e-9, 4.602), (0.20, 2.476e-9, 4.502)],
)  # fmt: skip
def test_fog_soft_return_matches_the_papers_tables(alpha, integral, peak_m):
    table = fog_return(alpha)
    t, peak = table.at(np.array([100.0]))
    assert t[0] == pytest.approx(integral, rel=2e-3)
    assert peak[0] == pytest.approx(peak_m, abs=0.1)


def test_fog_model_numbers_for_the_papers_parameters():
    table = fog_return(0.06)
    # beta = 0.046 / MOR, MOR = ln(20) / alpha = 49.93 m: 9.213e-4; K = T beta / beta_0 = 1.104e-5
    assert table.beta() == pytest.approx(9.213e-4, rel=1e-3)
    ratio, _ = table.relative_power(np.array([50.0]))
    assert ratio[0] == pytest.approx(1.104e-5, rel=2e-3)
    # T-FOG1: noise 0, I = 100: at 30 m kept with I = 3; at 40 m moved to the fog at 4.6 m, I = 1.767
    assert hahner_fog_point(30.0, 100.0, 0.06) == (30.0, 3.0, False)
    moved_range, moved_intensity, moved = hahner_fog_point(40.0, 100.0, 0.06)
    assert (
        moved and moved_intensity == pytest.approx(1.767, abs=0.005) and moved_range == pytest.approx(4.602, abs=0.05)
    )
    # the continuous crossover I R0^2 K = I exp(-2 alpha R0): 35.6 m (0.06), 62.4 (0.03), 23.6 (0.10)
    for alpha, crossover in ((0.06, 35.6), (0.03, 62.4), (0.10, 23.6)):
        r0 = np.arange(5.0, 200.0, 0.01)
        soft, _ = fog_return(alpha).relative_power(r0)
        assert r0[np.argmax(soft * r0**2 > np.exp(-2.0 * alpha * r0))] == pytest.approx(crossover, abs=0.15)


def test_no_hard_return_survives_beyond_39_5_m_at_alpha_006():
    # T-FOG2: every integer intensity 1..255 (the paper's rounding of the hard return): the last
    # point kept at its own range is at 39.5 m (I = 58); I = 255 gives 35.7 m, I = 1 gives 5.7 m.
    table = fog_return(0.06)
    r0 = np.round(np.arange(1.0, 100.0, 0.1), 1)[:, None]
    intensity = np.arange(1, 256)[None, :].astype(np.float64)
    ratio, _ = table.relative_power(r0[:, 0])
    hard = np.round(np.exp(-2.0 * 0.06 * r0) * intensity)
    soft = np.minimum(255.0, ratio[:, None] * intensity * r0**2)
    kept = ~(soft > hard)
    last = np.where(kept.any(axis=0), r0[:, 0][::-1][np.argmax(kept[::-1], axis=0)], 0.0)
    assert last.max() == pytest.approx(39.5, abs=0.2) and int(np.argmax(last)) + 1 == pytest.approx(58, abs=3)
    assert last[254] == pytest.approx(35.7, abs=0.2) and last[0] == pytest.approx(5.7, abs=0.2)


# ---------------------------------------------------------------- scans in weather


def _raster(**physics) -> object:
    """A 100 x 100 raster LiDAR looking down +x, detection calibrated to 200 m at 10 % (Hesai
    Pandar64's figure; P_d 0.9, P_fa 1e-4 as the preset assumes), physics off as presets have it."""
    return load_sensor(
        {
            "type": "pattern_lidar",
            "name": "raster",
            "pattern": {"kind": "raster", "h_fov_deg": 10.0, "v_fov_deg": 10.0, "columns": 100, "rows": 100},
            "scan_duration_s": 0.1,
            "range_min_m": 0.3,
            "range_max_m": 200.0,
            "physics": {"enabled": False, "detection": {"range_m": 200.0, "reflectivity": 0.1}, **physics},
        }
    )


@pytest.fixture(scope="module")
def wall_40m() -> Scene:
    vertices = np.array([[40.0, -100, -100], [40.0, 100, -100], [40.0, 100, 100], [40.0, -100, 100]])
    return Scene(vertices, np.array([[0, 1, 2], [0, 2, 3]]))


def _shares(scene: Scene, weather, seed: int = 1) -> tuple[float, float, np.ndarray]:
    """(wall share, weather-return share, weather returns' ranges); no weather: the detection model in clear air."""
    config = _raster(enabled=weather is None)
    pose = Pose([0.0, 0.0, 0.0])
    cloud = scan(scene, config, pose, seed=seed, reflectivity=0.5, weather=weather, fields="range").cloud
    flags = cloud["weather_return"] if weather is not None else np.zeros(cloud.shape[0], np.uint8)
    wall = np.count_nonzero((flags == 0) & (np.abs(cloud["range"] - 40.0) < 0.5)) / 10_000
    return wall, np.count_nonzero(flags) / 10_000, cloud["range"][flags == 1]


def test_dense_fog_loses_the_wall_at_40_m_and_returns_from_a_few_metres(wall_40m):
    clear_wall, _, _ = _shares(wall_40m, None)
    assert clear_wall == 1.0
    wall, false, ranges = _shares(wall_40m, {"fog_visibility_m": 50.0})
    # alpha = 0.078 per metre: the wall's echo falls to SNR 0.05 (P_d ~ P_fa); the fog's soft
    # return (K = 1.36e-5, SNR 27 for this sensor) wins every beam, at its peak 4.6 m out
    assert wall <= 0.002
    assert false >= 0.99
    assert np.all((ranges > 3.0) & (ranges < 6.0)) and np.median(ranges) == pytest.approx(4.62, abs=0.1)


def test_at_1_km_visibility_the_wall_is_seen_as_in_clear_air(wall_40m):
    clear_wall, _, _ = _shares(wall_40m, None)
    wall, false, _ = _shares(wall_40m, {"fog_visibility_m": 1000.0})
    assert wall == pytest.approx(clear_wall, abs=0.005)
    assert false <= 0.005  # the haze's soft return (SNR 1.4) loses to the wall's echo


def test_rain_and_snow_return_from_particles_near_the_sensor(wall_40m):
    last = 0.0
    for rate in (2.5, 10.0, 50.0):
        wall, false, ranges = _shares(wall_40m, {"rain_mm_h": rate})
        assert 0.0 < false < 0.1 and wall == pytest.approx(1.0 - false, abs=0.01)
        assert np.all(ranges < 20.0) and np.median(ranges) < 5.0  # drops near the sensor, where the beam is narrow
        assert false > last  # more rain, more false returns
        last = false
    wall, false, ranges = _shares(wall_40m, {"snow_mm_h": 2.5})
    assert 0.0 < false < 0.1 and np.median(ranges) < 5.0


def test_weather_scans_are_seeded_and_blocks_equal_the_whole(wall_40m):
    weather = Weather(rain_mm_h=20.0, fog_visibility_m=200.0)
    pose = Pose([0.0, 0.0, 0.0])
    whole = scan(wall_40m, _raster(), pose, seed=5, weather=weather).cloud
    again = scan(wall_40m, _raster(), pose, seed=5, weather=weather).cloud
    blocks = np.concatenate(
        [b.cloud for b in scan_blocks(wall_40m, _raster(), pose, seed=5, weather=weather, columns_per_block=7)]
    )
    assert whole.tobytes() == again.tobytes() == blocks.tobytes()
    assert whole["weather_return"].any()
    other = scan(wall_40m, _raster(), pose, seed=6, weather=weather).cloud
    assert other.tobytes() != whole.tobytes()


def test_without_weather_the_cloud_is_unchanged_and_has_no_flag(wall_40m):
    pose = Pose([0.0, 0.0, 0.0])
    plain = scan(wall_40m, _raster(enabled=True), pose, seed=3).cloud
    assert "weather_return" not in plain.dtype.names
    asked = scan(wall_40m, _raster(enabled=True), pose, seed=3, fields="weather_return").cloud
    assert not asked["weather_return"].any()
    for name in plain.dtype.names:
        assert plain[name].tobytes() == asked[name].tobytes()


# ---------------------------------------------------------------- what is refused


@pytest.mark.parametrize(
    "text, field, shown",
    [
        ("fog=50", "--weather fog", "fog"),
        ("fog_visibility_m=fifty", "--weather fog_visibility_m", "fifty"),
        ("rain_mm_h=-1", "--weather rain_mm_h", "-1"),
        ("fog_visibility_m=nan", "--weather fog_visibility_m", "nan"),
        ("snow_mm_h=1,snow_mm_h=2", "--weather snow_mm_h", "twice"),
        ("rain_mm_h", "--weather", "KEY=VALUE"),
        ("", "--weather", "at least one"),
    ],
)
def test_weather_text_is_refused_naming_the_key(text, field, shown):
    with pytest.raises(InvalidInputError) as caught:
        parse_weather(text)
    assert caught.value.field == field and shown in str(caught.value)


def test_weather_mapping_is_refused_naming_the_key():
    with pytest.raises(InvalidInputError, match="weather.rain_mm_h"):
        as_weather({"rain_mm_h": "heavy"})
    with pytest.raises(InvalidInputError, match="unknown weather key"):
        as_weather({"hail_mm_h": 1.0})
    with pytest.raises(InvalidInputError, match="mapping"):
        as_weather([50.0])
    assert as_weather({"fog_visibility_m": 50}) == Weather(fog_visibility_m=50.0)


def test_weather_needs_the_detection_model_and_not_ideal(wall_40m):
    pose = Pose([0.0, 0.0, 0.0])
    with pytest.raises(InvalidInputError, match="ideal") as caught:
        scan(wall_40m, _raster(), pose, ideal=True, weather={"rain_mm_h": 1.0})
    assert caught.value.field == "weather"
    data = _raster().model_dump()
    data["physics"] = None
    with pytest.raises(InvalidInputError, match="physics.detection") as caught:
        scan(wall_40m, load_sensor(data), pose, seed=1, weather={"rain_mm_h": 1.0})
    assert caught.value.field == "weather"
    # a depth camera is not affected by weather
    wall = Scene(np.array([[3.0, -9, -9], [3.0, 9, -9], [3.0, 9, 9], [3.0, -9, 9]]), np.array([[0, 1, 2], [0, 2, 3]]))
    dry = scan(wall, "realsense_d435", pose, seed=4).image
    wet = scan(wall, "realsense_d435", pose, seed=4, weather={"rain_mm_h": 50.0}).image
    assert np.isfinite(dry.values).mean() > 0.9
    assert dry.values.tobytes() == wet.values.tobytes()


def test_cli_scans_in_fog_and_refuses_a_bad_key(tmp_path, capsys):
    out = tmp_path / "fog.npy"
    base = ["scan", "--scene", "builtin:street", "--sensor", "hesai_pandar64", "--pose", "0,0,2", "--out"]
    assert main([*base, str(out), "--weather", "fog_visibility_m=30", "--seed", "1"]) == 0
    cloud = np.load(out)
    # the beams that reach past the fog's return (the street's ground is near for the lower ones)
    assert cloud["weather_return"].mean() > 0.2
    assert np.all(np.hypot(np.hypot(cloud["x"], cloud["y"]), cloud["z"])[cloud["weather_return"] == 1] < 8.0)
    code = main([*base, str(tmp_path / "b.npy"), "--weather", "fog_visibility_m=30,hail_mm_h=3"])
    err = capsys.readouterr().err
    assert code == 2 and "--weather hail_mm_h" in err and "unknown weather key" in err
    assert not (tmp_path / "b.npy").exists()
    code = main([*base, str(tmp_path / "c.npy"), "--weather", "rain_mm_h=5", "--ideal"])
    err = capsys.readouterr().err
    assert code == 2 and "--weather" in err and "ideal" in err


def test_job_file_weather_is_checked_and_applied(tmp_path, capsys):
    job = tmp_path / "job.yaml"
    spec = dict(scene="builtin:street", sensors=["hesai_pandar64"], poses=[[0, 0, 2]], output=str(tmp_path / "a.npy"))
    job.write_text(yaml.safe_dump({**spec, "weather": {"rain_mm_h": -3}}))
    assert main(["run", str(job), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "weather.rain_mm_h" in err and "-3" in err
    job.write_text(yaml.safe_dump({**spec, "weather": {"fog_visibility_m": 30}, "seed": 2}))
    assert main(["run", str(job), "--quiet"]) == 0
    assert np.load(tmp_path / "a.npy")["weather_return"].mean() > 0.2


def test_http_scan_in_weather_and_its_errors(tmp_path):
    app = create_app(Settings(data_dir=tmp_path / "data"))
    with make_client(app) as client:
        wall = upload(client, wall_obj(40.0, 200.0), "wall.obj").json()["id"]
        request = dict(sensor=_raster().model_dump(), pose={"position": [0, 0, 0]}, seed=1, format="npy")
        response = client.post(f"/v1/scenes/{wall}/scan", json={**request, "weather": {"fog_visibility_m": -5}})
        body = assert_error(response, 422, error="invalid_input")
        assert body["field"] == "weather.fog_visibility_m" and "-5" in body["detail"]
        response = client.post(f"/v1/scenes/{wall}/scan", json={**request, "weather": {"mist": 1}})
        assert assert_error(response, 422)["field"] == "weather.mist"
        response = client.post(f"/v1/scenes/{wall}/scan", json={**request, "weather": {"fog_visibility_m": 50}})
        assert response.status_code == 200, response.text[:300]
        cloud = np.load(io.BytesIO(response.content))
        assert cloud["weather_return"].mean() > 0.99
        frames = client.post(
            f"/v1/scenes/{wall}/scan", json={**request, "format": "frames", "weather": {"rain_mm_h": 9}}
        )
        assert frames.status_code == 200


@pytest.mark.parametrize("distance_m, share, tolerance", [(26.2, 0.904, 0.01), (30.0, 0.099, 0.01), (35.0, 0.0, 0.004)])
def test_fog_of_alpha_006_through_the_os1_detection_model(distance_m, share, tolerance):
    # T-FOG3: the OS1 calibration (10 % at 40 m, P_d 0.9, P_fa 1e-4), a white wall head-on in fog of
    # alpha = 0.06 (Koschmieder visibility 3.912 / 0.06 = 65.2 m): P_d = 0.904 at 26.2 m, 0.099 at
    # 30 m, 3.1e-3 at 35 m (note 2.3). The fog's echo (SNR 0.88 for this sensor) is weaker than the
    # wall's and rarely detected, so the wall's share is its P_d.
    sensor = load_sensor(
        {
            "type": "pattern_lidar",
            "name": "os1_like",
            "pattern": {"kind": "raster", "h_fov_deg": 2.0, "v_fov_deg": 2.0, "columns": 100, "rows": 100},
            "scan_duration_s": 0.1,
            "range_min_m": 0.8,
            "range_max_m": 120.0,
            "physics": {"enabled": False, "detection": {"range_m": 40.0, "reflectivity": 0.1}},
        }
    )
    vertices = np.array([[distance_m, -9, -9], [distance_m, 9, -9], [distance_m, 9, 9], [distance_m, -9, 9]])
    wall = Scene(vertices, np.array([[0, 1, 2], [0, 2, 3]]))
    weather = Weather(fog_visibility_m=3.912 / 0.06)
    assert weather.extinction_per_m() == pytest.approx(0.06, rel=1e-12)
    seen = 0
    for seed in range(10):
        cloud = scan(wall, sensor, Pose([0.0, 0.0, 0.0]), seed=seed, reflectivity=1.0, weather=weather).cloud
        seen += int(np.count_nonzero(cloud["weather_return"] == 0))
    assert seen / 100_000 == pytest.approx(share, abs=tolerance)


def test_explained_beams_in_fog_carry_the_weather_reason(wall_40m):
    # the explanation (sensors.explain) and the weather's echoes meet in the echo stage: a point
    # the fog made is explained as weather, every other point as a return
    cloud = scan(wall_40m, "ouster_os1_64", Pose([0.0, 0.0, 0.0]), seed=1, explain=True,
                 weather={"fog_visibility_m": 50.0}).cloud  # fmt: skip
    assert cloud is not None
    from_fog = cloud["weather_return"] == 1
    assert from_fog.any()
    assert np.all(cloud["reason"][from_fog] == Reason.WEATHER)
    points = np.isfinite(cloud["x"])
    assert np.all(cloud["reason"][points & ~from_fog] == Reason.RETURN)
    assert np.all(np.isnan(cloud["surface_reflectivity"][from_fog]))
