"""Smoke tests of ``sensorsim bench service --quick``: a real server, every section, every check.

No timing assertions: the figures depend on the machine and its load. What is asserted is that
the program's own checks (PCD read back, memory not growing, concurrent and load requests all
200, crash recovery) pass, and that a failing check makes the exit code non-zero.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from sensorsim.bench import service
from sensorsim.cli import main

pytestmark = [pytest.mark.bench, pytest.mark.server]

pytest.importorskip("pypcd4")

# The test's own copy of the mesh (the installed package has no tests/ beside it).
DELFT = str(Path(__file__).resolve().parents[1] / "data" / "delft.obj")


@pytest.mark.slow
def test_quick_run_passes_every_check(capsys):
    code = main(["bench", "service", "--quick", "--mesh", DELFT])
    printed = capsys.readouterr().out
    assert "FAIL" not in printed, printed
    assert code == 0, printed
    for heading in (
        "1. One ouster_os1_128 sweep",
        "2. Server memory",
        "3. 12 scan requests at once",
        "4. Load",
        "5. SIGKILL in the middle of an upload",
    ):
        assert heading in printed, printed
    for clients in service.LOAD_CLIENTS:
        assert f"{clients} client(s):" in printed
    assert "every acknowledged scene is listed, and no other" in printed
    assert " 0 failed" in printed


@pytest.mark.slow
def test_a_failing_check_makes_the_exit_code_non_zero(monkeypatch, capsys):
    # a small run whose PCD point threshold cannot be met (by either PCD body)
    monkeypatch.setattr(service, "QUICK", service.Plan(repeat=1, poses=(2, 3), concurrent=2, duration_s=0.2))
    monkeypatch.setattr(service, "LOAD_CLIENTS", (1,))
    monkeypatch.setattr(service, "MIN_PCD_POINTS", 10**9)
    code = main(["bench", "service", "--quick", "--mesh", DELFT])
    printed = capsys.readouterr().out
    assert code == 1, printed
    assert "FAIL  pcd: pypcd4 reads" in printed and "FAIL  pcd-organized: " in printed
    assert " 2 failed" in printed


def test_a_missing_mesh_is_a_one_line_error(tmp_path, capsys):
    code = main(["bench", "service", "--quick", "--mesh", str(tmp_path / "none.obj")])
    assert code == 2
    assert capsys.readouterr().err.startswith("sensorsim: error: --mesh:")


@pytest.mark.parametrize("value", ["0", "-1", "nan", "x"])
def test_duration_must_be_positive(value, capsys):
    with pytest.raises(SystemExit) as raised:
        main(["bench", "service", "--duration", value])
    assert raised.value.code == 2
    assert "--duration" in capsys.readouterr().err
