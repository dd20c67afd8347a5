"""What a mesh file says about a mesh's surface for a LiDAR: its material's name, its
``extras.sensorsim`` entry, per-face albedo. Read by :mod:`sensorsim.geometry.loading`; the sensor
layer turns it into reflectivity (:mod:`sensorsim.sensors.materials`)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class FileSurface:
    """One mesh's surface as its file describes it (any part may be missing).

    material : the name of the mesh's material (glTF ``material.name``).
    extras : the mesh's ``extras.sensorsim`` mapping (glTF mesh extras), an inline material, unchecked.
    face_albedo : (faces,) float64 read-only, a per-face albedo in [0, 1] (a ``_REFLECTIVITY``
        vertex attribute averaged over each face's vertices, or a PLY face property ``reflectivity``).
    """

    material: str | None = None
    extras: Mapping[str, Any] | None = None
    face_albedo: np.ndarray | None = field(default=None, compare=False)

    @property
    def empty(self) -> bool:
        return self.material is None and self.extras is None and self.face_albedo is None
