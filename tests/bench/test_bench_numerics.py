"""Smoke test of ``sensorsim bench numerics --quick``: it runs, writes its files, prints its table.

No timing assertions: run times depend on the machine and its load. The accuracy claims
themselves are tested in test_numerics_suite.py.
"""

from __future__ import annotations

import importlib.util
import json

import pytest
from conftest import DATA

from sensorsim.cli import main
from sensorsim.geometry.scene import KERNELS

pytestmark = pytest.mark.bench

FIELDS = (
    "kernel",
    "scene",
    "offset_m",
    "rays",
    "leaks",
    "false_hits",
    "wrong_primitive_rate",
    "range_err_median_m",
    "range_err_p99_m",
    "range_err_max_m",
    "mrays_s",
)


@pytest.mark.slow
def test_quick_run_writes_json_and_chart_and_prints_the_table(tmp_path, capsys):
    delft = DATA / "delft.obj"
    arguments = ["bench", "numerics", "--out", str(tmp_path), "--quick", "--repeat", "1", "--delft", str(delft)]
    assert main(arguments) == 0
    printed = capsys.readouterr().out
    rows = json.loads((tmp_path / "numerics.json").read_text())["rows"]
    if importlib.util.find_spec("matplotlib") is not None:  # the chart is optional (the bench extra)
        assert (tmp_path / "numerics.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        assert "chart: not written" in printed
    scenes = {row["scene"] for row in rows}
    assert scenes == {"sphere", "block", "slivers", "road", "delft"}
    for scene in scenes:
        offsets = {row["offset_m"] for row in rows if row["scene"] == scene}
        if scene != "delft":
            assert offsets == {0.0, 1e3, 1e5, 1e6, 5e6}
        for offset in offsets:
            assert {r["kernel"] for r in rows if r["scene"] == scene and r["offset_m"] == offset} == set(KERNELS)
    for row in rows:
        for field in FIELDS:
            assert field in row, field
        assert row["mrays_s"] > 0 and row["rays"] > 0
        assert f"{row['kernel']:<16}" in printed
    assert "default kernel (record)" in printed
