"""Copied next to trimesh's ray tests as their ``conftest.py``: sensorsim's adapter becomes
trimesh's embree engine before the tests import anything of trimesh's ray module, and every
mesh trimesh makes by default then casts with sensorsim (checked before the first test)."""

import trimesh

from sensorsim.geometry import trimesh_engine

trimesh_engine.install()

if not isinstance(trimesh.creation.box().ray, trimesh_engine.RayMeshIntersector):
    raise RuntimeError("trimesh_engine.install() did not make sensorsim trimesh's default ray engine")
