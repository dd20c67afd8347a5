"""Every seed of the fuzz targets, and every input a fuzzer once found a fault with, replayed
through the same target functions (no atheris needed): a fixed finding stays fixed."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import targets  # noqa: E402 - found on the path just added

INPUTS = sorted(
    (name, path)
    for name in targets.TARGETS
    for folder in ("corpus", "regressions")
    for path in (HERE / folder / name).glob("*")
    if path.is_file()
)


def test_every_target_has_seeds():
    assert {name for name, _ in INPUTS} == set(targets.TARGETS)


@pytest.mark.parametrize("name, path", INPUTS, ids=[f"{n}/{p.parent.name}/{p.name[:24]}" for n, p in INPUTS])
def test_an_input_is_handled(name, path):
    targets.TARGETS[name](path.read_bytes())
