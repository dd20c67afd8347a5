"""Domain exceptions of sensorsim, in one place.

Every validation error is a ``ValueError`` subclass, so callers that only know the Python
contract (``ValueError`` naming the argument) keep working; the HTTP layer maps each class to
one status code.
"""

from __future__ import annotations


class SensorsimError(Exception):
    """Base class of every error sensorsim raises on purpose."""


class InvalidInputError(SensorsimError, ValueError):
    """An argument, field or file does not satisfy its contract.

    ``field`` names the offending argument (``"origins"``, ``"faces"``, ``"pose.orientation"``),
    so that a message and an HTTP error body can point at it.
    """

    def __init__(self, field: str, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}")


class NativeCoreMissingError(SensorsimError, ImportError):
    """The compiled ``sensorsim._core`` extension is not importable (a broken or source-only install)."""
