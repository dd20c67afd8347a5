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


class MalformedRequestError(InvalidInputError):
    """A request body that cannot be read at all: not JSON, not multipart, truncated.

    Distinct from :class:`InvalidInputError` (well-formed but wrong) so that the HTTP layer can
    answer 400 for the first and 422 for the second.
    """


class NotFoundError(SensorsimError, LookupError):
    """A named thing (a stored scene, a sensor preset) does not exist.

    ``field`` names where the name came from (``"scene_id"``, ``"sensor"``).
    """

    def __init__(self, field: str, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}")


class LimitExceededError(SensorsimError, ValueError):
    """A request is well-formed but larger than a configured limit (upload bytes, triangles,
    rays per request). ``limit`` is the configured bound, ``value`` what was asked for (or seen so
    far, when reading stopped at the limit)."""

    def __init__(self, field: str, message: str, *, limit: float | None = None, value: float | None = None):
        self.field = field
        self.message = message
        self.limit = limit
        self.value = value
        super().__init__(f"{field}: {message}")


class UnsupportedMediaError(SensorsimError, ValueError):
    """A file or body in a format this service does not take (a mesh type it cannot read, a
    request content type it does not parse)."""

    def __init__(self, field: str, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}")


class RequestTimeoutError(SensorsimError, TimeoutError):
    """A request's computation ran past the configured time limit and was stopped."""

    def __init__(self, field: str, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}")


class FeatureUnavailableError(SensorsimError):
    """A feature this installation does not have (yet): e.g. scans before the sensor layer exists."""

    def __init__(self, field: str | None, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}" if field else message)
