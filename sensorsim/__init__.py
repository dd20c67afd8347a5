"""sensorsim: LiDAR and depth-sensor simulation on a native BVH ray caster."""

from sensorsim.errors import InvalidInputError, NativeCoreMissingError, SensorsimError
from sensorsim.geometry.hits import RayHits
from sensorsim.geometry.scene import Scene

__all__ = ["Scene", "RayHits", "SensorsimError", "InvalidInputError", "NativeCoreMissingError"]
__version__ = "0.1.0"
