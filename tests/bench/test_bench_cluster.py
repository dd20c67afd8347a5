"""Smoke test of ``sensorsim bench cluster --quick``: every mode runs and the files agree (no timing asserted)."""

from __future__ import annotations

import pytest

from sensorsim.cli import main

pytestmark = pytest.mark.bench

pytest.importorskip("distributed")


def test_quick_run_prints_every_mode_and_identical_files(capsys):
    code = main(["bench", "cluster", "--quick"])
    printed = capsys.readouterr().out
    assert code == 0, printed
    for mode in ("in-process", "local:1", "local:2"):
        assert any(line.startswith(mode) for line in printed.splitlines()), printed
    assert "per-frame overhead of the cluster path" in printed
    assert "files byte-identical across the modes: yes" in printed
