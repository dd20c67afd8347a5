"""What trimesh's ray tests import as ``generic`` (``from . import generic as g``).

trimesh's source distribution ships ``tests/test_ray.py`` and ``tests/test_ray_upstream.py`` but
not the ``tests/generic.py`` they import, nor the ``models/`` and ``tests/data/`` files they
read. This module gives them the part of trimesh's ``generic.py`` they use (``np``, ``trimesh``,
``time``, ``log``, ``random``, ``get_mesh``, ``data``), written to behave as trimesh's does:
``random`` is seeded the same way, ``get_mesh`` loads ``models/NAME`` with the same keyword
arguments, ``data[NAME]`` is ``tests/data/NAME.json``.

The models and data are read from a trimesh source checkout named by ``SENSORSIM_TRIMESH_CHECKOUT``
(the folder holding ``models/`` and ``tests/data/``). Without one, a test that needs a model is
skipped, and the reason starts with :data:`MISSING`.
"""

from __future__ import annotations

import json
import logging
import os
import time
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pytest
import trimesh

__all__ = ["MISSING", "data", "get_mesh", "log", "np", "random", "time", "trimesh"]

#: The start of the reason of every skip for a file trimesh's source distribution lacks.
MISSING = "not in trimesh's source distribution:"

log = logging.getLogger("trimesh")
log.addHandler(logging.NullHandler())


def _checkout_file(relative: str) -> Path:
    root = os.environ.get("SENSORSIM_TRIMESH_CHECKOUT")
    path = Path(root) / relative if root else None
    if path is None or not path.is_file():
        pytest.skip(f"{MISSING} {relative} (SENSORSIM_TRIMESH_CHECKOUT names a trimesh checkout that has it)")
    return path


def random(*args, **kwargs):
    """``np.random.random`` from the same seed on every call, as trimesh's ``generic.random``."""
    return np.random.RandomState(seed=1).random_sample(*args, **kwargs)


def get_mesh(file_name: str, *args: str, **kwargs):
    """``trimesh.load(models/NAME, **kwargs)``; a list when more names are given."""
    meshes = [trimesh.load(_checkout_file(f"models/{name}"), **kwargs) for name in (file_name, *args)]
    return meshes[0] if len(meshes) == 1 else meshes


class _Data(Mapping):
    """``data[NAME]``: trimesh's ``tests/data/NAME.json``, read when first asked for."""

    def __init__(self) -> None:
        self._loaded: dict[str, object] = {}

    def __getitem__(self, name: str):
        if name not in self._loaded:
            self._loaded[name] = json.loads(_checkout_file(f"tests/data/{name}.json").read_text())
        return self._loaded[name]

    def __iter__(self):
        return iter(self._loaded)

    def __len__(self) -> int:
        return len(self._loaded)


data = _Data()
