"""The result of a batch ray cast: named arrays with a documented miss value."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Outputs a caller can ask ``cast_rays`` for; ``t_hit`` is always computed.
OUTPUTS = ("t_hit", "primitive_ids", "geometry_ids", "primitive_uvs", "primitive_normals")


@dataclass(frozen=True)
class RayHits:
    """Closest hits of a batch of rays; every array has the rays' leading shape ``S``.

    t_hit : S float32
        Distance to the hit in units of the ray direction's length; ``inf`` on a miss.
    primitive_ids : S int32 or None
        Index of the hit triangle in the faces of its geometry; ``-1`` on a miss.
    geometry_ids : S int32 or None
        Index of the hit geometry (0 for a scene made from one mesh); ``-1`` on a miss.
    primitive_uvs : S + (2,) float32 or None
        Barycentric ``(u, v)``: the hit point is ``(1-u-v) A + u B + v C``; ``0`` on a miss.
    primitive_normals : S + (3,) float32 or None
        Unit geometric normal ``(B-A) x (C-A)`` normalised (follows the winding); ``0`` on a miss.

    An output the caller did not ask for is ``None``: it was neither computed nor allocated.
    """

    t_hit: np.ndarray
    primitive_ids: np.ndarray | None = None
    geometry_ids: np.ndarray | None = None
    primitive_uvs: np.ndarray | None = None
    primitive_normals: np.ndarray | None = None

    @property
    def hit(self) -> np.ndarray:
        """S bool: True where the ray hit something."""
        return np.isfinite(self.t_hit)

    def __len__(self) -> int:
        return int(self.t_hit.shape[0]) if self.t_hit.ndim else 1
