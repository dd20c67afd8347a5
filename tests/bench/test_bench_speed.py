"""Smoke tests of ``sensorsim bench speed --quick``: the program runs and prints its tables.

No timing assertions: the figures depend on the machine and its load.
"""

from __future__ import annotations

import importlib.util
import json

import pytest

from sensorsim.bench import engines
from sensorsim.cli import main

pytestmark = pytest.mark.bench

FOUND_ANCHORS = [name for name in engines.ANCHORS if importlib.util.find_spec(engines.ANCHOR_MODULES[name]) is not None]


def _core_built() -> bool:
    return engines.load_engine("sensorsim")[0] is not None


def _anchor_arguments() -> list[str]:
    return ["--anchors", ",".join(FOUND_ANCHORS or list(engines.ANCHORS))]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    if not _core_built() and not FOUND_ANCHORS:
        pytest.skip("neither sensorsim._core nor any anchor is available")
    out = tmp_path_factory.mktemp("bench") / "speed.json"
    return out


@pytest.mark.slow
def test_quick_run_prints_both_tables_and_writes_json(quick_run, capsys):
    arguments = ["bench", "speed", "--quick", "--repeat", "1", *_anchor_arguments(), "--json", str(quick_run)]
    code = main(arguments)
    printed = capsys.readouterr().out
    assert code == 0
    assert "Build time (median) and memory" in printed and "End-to-end throughput" in printed
    assert "Every order of the sweep and the frame" in printed
    for scene in ("street", "terrain"):
        assert scene in printed
    for workload in ("lidar", "camera", "random"):
        assert workload in printed
    document = json.loads(quick_run.read_text())
    assert document["quick"] is True and document["threads"] == 2
    assert len(document["cast"]) == 6
    assert document["engine_descriptions"]["sensorsim"]["outputs"] == ["t_hit", "primitive_ids"]
    for row in document["cast"]:
        for name, entry in row["engines"].items():
            assert "error" not in entry, (name, entry)
            assert entry["mrays_s"] > 0
            # Every engine gets the coherent rays in both orders (sensorsim its grid too), and its
            # figure is the median of its best order.
            expected = {"lidar": {"row-major", "tiles"}, "camera": {"row-major", "tiles"}, "random": {"as drawn"}}
            orders = set(entry["orders"])
            assert orders == expected[row["workload"]] | (
                {"grid"} if name == "sensorsim" and row["workload"] != "random" else set()
            )
            assert entry["mrays_s"] == max(o["mrays_s"] for o in entry["orders"].values())
            assert entry["orders"][entry["order"]]["mrays_s"] == entry["mrays_s"]  # the order named is the best
            assert all(len(o["times_s"]) == 1 for o in entry["orders"].values())
            if name == "sensorsim":
                assert entry["orders_identical"] is True  # the same bits in every order
            else:  # one ratio per round, of the two engines' times in that round
                assert len(entry["ratio_rounds"]) == 1
                mine = row["engines"]["sensorsim"]
                ratio = entry["orders"][entry["order"]]["times_s"][0] / mine["orders"][mine["order"]]["times_s"][0]
                assert entry["ratio_sensorsim_over_this"] == pytest.approx(ratio, rel=1e-12)
            if "hit_agreement" in entry:
                # Same scene, same rays: engines must nearly always agree on hit or miss.
                assert entry["hit_agreement"] > 0.99, (row["scene"], row["workload"], name)
    for row in document["build"]:
        assert "error" not in row, row
        assert row["build_s"] > 0


def test_a_missing_anchor_is_reported_not_raised(monkeypatch, tmp_path, capsys):
    if not _core_built() and "open3d" not in FOUND_ANCHORS:
        pytest.skip("needs one engine besides the one pretended missing")
    # Each engine loads in a worker process, which gets this process's sys.path: a stand-in
    # package first on it makes the worker's import of embreex fail as a missing one does.
    fake = tmp_path / "embreex"
    fake.mkdir()
    (fake / "__init__.py").write_text("raise ModuleNotFoundError(\"No module named 'embreex'\", name='embreex')\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    code = main(
        [
            "bench",
            "speed",
            "--quick",
            "--repeat",
            "1",
            "--no-rss",
            "--scenes",
            "street",
            "--workloads",
            "random",
            "--anchors",
            "open3d,embreex",
        ]
    )
    printed = capsys.readouterr().out
    assert code == 0
    assert "embreex: not installed (pip install 'sensorsim[bench]')" in printed


def test_unknown_names_are_rejected_by_the_parser(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["bench", "speed", "--scenes", "street,moon"])
    assert exit_info.value.code == 2
    assert "moon" in capsys.readouterr().err


@pytest.mark.slow
def test_several_thread_counts_run_the_table_at_each(tmp_path, capsys):
    if not _core_built():
        pytest.skip("needs sensorsim._core")
    out = tmp_path / "speed.json"
    code = main(
        [
            "bench",
            "speed",
            "--quick",
            "--repeat",
            "1",
            "--no-rss",
            "--scenes",
            "street",
            "--workloads",
            "random",
            "--anchors",
            "open3d",
            "--threads",
            "1,2",
            "--json",
            str(out),
        ]
    )
    printed = capsys.readouterr().out
    assert code == 0
    assert "1 thread(s)" in printed and "2 thread(s)" in printed
    runs = json.loads(out.read_text())["runs"]
    assert [run["threads"] for run in runs] == [1, 2]
    assert all(run["cast"][0]["engines"]["sensorsim"]["mrays_s"] > 0 for run in runs)


def test_a_bad_thread_count_is_rejected_naming_it(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["bench", "speed", "--threads", "1,zero"])
    assert exit_info.value.code == 2
    assert "--threads" in capsys.readouterr().err
