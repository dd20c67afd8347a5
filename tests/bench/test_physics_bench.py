"""``sensorsim bench physics``: it runs, prints each section's figures beside the published ones,
writes them as JSON, takes more sections, and refuses an unknown one. No timing assertions (the
speed section's figures depend on the machine); the model's own claims are tested in
tests/sensors/test_physics*.py, and here only the figures the report prints for them.
"""

from __future__ import annotations

import importlib.util
import json

import pytest

from sensorsim.bench import physics
from sensorsim.cli import main

pytestmark = pytest.mark.bench


@pytest.mark.slow
def test_quick_report_prints_and_writes_the_figures(tmp_path, capsys):
    out = tmp_path / "physics.json"
    png = tmp_path / "physics.png"
    arguments = ["bench", "physics", "--quick", "--repeat", "1", "--json", str(out), "--png", str(png)]
    assert main([*arguments, "--sections", "footprint,echoes,detection,materials,speed"]) == 0
    printed = capsys.readouterr().out
    for title in ("Footprint sub-rays", "Dual returns at an edge", "Range at 90 % detection", "Built-in reflectances"):
        assert title in printed
    document = json.loads(out.read_text())
    figures = document["figures"]
    # RGL's VLP-16 footprint at 20 m: 30.0 x 15.0 mm (physics note 1.4)
    assert figures["footprint"]["half_width_mm"] == pytest.approx(30.0, abs=0.05)
    assert figures["footprint"]["half_height_mm"] == pytest.approx(15.0, abs=0.05)
    # two points only where the axis passes within the footprint's half-width of the edge (+-30 mm)
    assert -31.0 < figures["echoes"]["low_mm"] < -29.0 and 29.0 < figures["echoes"]["high_mm"] < 31.0
    # the measured share on walls follows the model's P_d (900 beams a row in --quick)
    for _, _, share, p_d in figures["detection"]["walls"]:
        assert share == pytest.approx(p_d, abs=0.05)
    cases = [case["case"] for case in figures["speed"]]
    assert cases[0] == "physics off" and "19 sub-rays" in cases
    assert all(case["echoes"] > 0.0 for case in figures["speed"][1:])
    rows = document["sections"]["detection"][0]["rows"]
    assert ["ouster_os1_64", "80%", "113.1", "120", "OS1 datasheet"] in rows
    assert png.exists() == (importlib.util.find_spec("matplotlib") is not None)


def test_more_sections_can_be_added_and_unknown_ones_are_refused(monkeypatch, capsys):
    def extra(context: physics.Context) -> list[physics.Table]:
        return [physics.Table("Extra", ("alpha",), [("0.06",)], "a section another module adds")]

    monkeypatch.setattr(physics, "SECTIONS", [*physics.SECTIONS, ("extra", extra)])
    assert main(["bench", "physics", "--sections", "extra"]) == 0
    assert "Extra" in capsys.readouterr().out
    assert main(["bench", "physics", "--sections", "footprint,fog"]) == 2
    err = capsys.readouterr().err
    assert "--sections[1]" in err and "fog" in err


def test_the_weather_and_depth_sections_print_their_checks(tmp_path, capsys):
    report = tmp_path / "physics.json"
    assert main(["bench", "physics", "--sections", "weather,depth", "--json", str(report)]) == 0
    out = capsys.readouterr().out
    assert "weather on a LiDAR" in out and "depth cameras by principle" in out
    figures = json.loads(report.read_text())["figures"]
    fog = [r for r in figures["weather"] if r["condition"].startswith("fog") and r["range_m"] == 40.0]
    assert fog and min(r["wall_share"] for r in fog) < 0.01 < max(r["wall_share"] for r in fog)
    stereo = [r for r in figures["depth"] if r["model"] == "D435 stereo RMS"]
    assert stereo and all(abs(r["ratio"] - 1.0) < 0.05 for r in stereo)
