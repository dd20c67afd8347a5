"""Deterministic procedural scenes for demos, tests and benchmarks (seeded, nothing downloaded).

``street(triangles_target=300_000, seed=0)`` is a 200 m street canyon (its 20k version is the
built-in demo scene); ``terrain(triangles_target=2_000_000, seed=0)`` a jittered hilly heightfield.
Both return a :class:`ProceduralMesh`, which unpacks as ``vertices, faces``.
"""

from sensorsim.scenes.procedural import ProceduralMesh
from sensorsim.scenes.street import street
from sensorsim.scenes.terrain import terrain

#: Generators by name, each called as ``generator(triangles_target, seed)``.
SCENES = {"street": street, "terrain": terrain}

__all__ = ["ProceduralMesh", "SCENES", "street", "terrain"]
