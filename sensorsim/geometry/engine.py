"""The interface of a ray engine: what the sensor layer and the trimesh adapter cast rays with.

``sensorsim.Scene`` (the native core) and ``sensorsim.geometry.reference.ReferenceScene`` (pure
NumPy) both satisfy it, so that one can stand in for the other in tests (STYLE, principle 6).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np

from sensorsim.geometry.hits import RayHits


class RayEngine(Protocol):
    """Batch ray queries on a scene of triangles; the arrays' contracts are ``Scene.cast_rays``'."""

    def cast_rays(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        outputs: Sequence[str] | None = None,
        threads: int | None = None,
    ) -> RayHits:
        """Closest hit of every ray: origins, directions S + (3,) float; ``t_hit`` inf on a miss."""
        ...

    def test_occlusions(
        self,
        origins: Any,
        directions: Any,
        t_min: float = 0.0,
        t_max: float = np.inf,
        *,
        threads: int | None = None,
    ) -> np.ndarray:
        """S bool: whether anything is hit within ``[t_min, t_max]``."""
        ...


if TYPE_CHECKING:  # both engines satisfy the interface: the type checker holds them to it
    from sensorsim.geometry.reference import ReferenceScene
    from sensorsim.geometry.scene import Scene

    _native: type[RayEngine] = Scene
    _reference: type[RayEngine] = ReferenceScene
