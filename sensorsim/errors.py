"""Domain exceptions of sensorsim, in one place.

Every validation error is a ``ValueError`` subclass, so callers that only know the Python
contract (``ValueError`` naming the argument) keep working; the HTTP layer maps each class to
one status code.
"""

from __future__ import annotations

from typing import TypeVar

_E = TypeVar("_E", bound="FieldError")


class SensorsimError(Exception):
    """Base class of every error sensorsim raises on purpose."""


class FieldError(SensorsimError):
    """An error that names where it came from: ``field`` (an argument, a dotted key path such as
    ``"pose.orientation"``, a CLI option) and ``message`` (what is wrong, with the value), so that
    a command line, a job and an HTTP error body can all point at it. The one constructor of
    every error class below."""

    def __init__(self, field: str | None, message: str):
        self.field = field
        self.message = message
        super().__init__(f"{field}: {message}" if field else message)

    def under(self: _E, prefix: str, *, replacing: str | None = None) -> _E:
        """The same error with its field placed under ``prefix``: ``sensor.channels[0]`` from
        ``channels[0]`` under ``sensor``. ``replacing`` names a root the field may already carry
        (``sensor`` itself, or ``sensor.*``), which ``prefix`` then stands for instead."""
        field = self.field or ""
        if replacing is not None and (field == replacing or field.startswith(replacing + ".")):
            field = field[len(replacing) :].lstrip(".")
        if field == prefix or field.startswith(prefix + "."):
            return self
        joined = prefix if not field else f"{prefix}{field}" if field.startswith("[") else f"{prefix}.{field}"
        error = type(self).__new__(type(self))  # not copy.copy: that calls __init__ with the one message
        error.__dict__.update(self.__dict__)  # a LimitExceededError's limit and value
        FieldError.__init__(error, joined, self.message)
        return error


class InvalidInputError(FieldError, ValueError):
    """An argument, field or file does not satisfy its contract.

    ``field`` names the offending argument (``"origins"``, ``"faces"``, ``"pose.orientation"``),
    so that a message and an HTTP error body can point at it.
    """


class NativeCoreMissingError(SensorsimError, ImportError):
    """The compiled ``sensorsim._core`` extension is not importable (a broken or source-only install)."""


class MalformedRequestError(InvalidInputError):
    """A request body that cannot be read at all: not JSON, not multipart, truncated.

    Distinct from :class:`InvalidInputError` (well-formed but wrong) so that the HTTP layer can
    answer 400 for the first and 422 for the second.
    """


class NotFoundError(FieldError, LookupError):
    """A named thing (a stored scene, a sensor preset) does not exist.

    ``field`` names where the name came from (``"scene_id"``, ``"sensor"``).
    """


class LimitExceededError(FieldError, ValueError):
    """A request is well-formed but larger than a configured limit (upload bytes, triangles,
    rays per request). ``limit`` is the configured bound, ``value`` what was asked for (or seen so
    far, when reading stopped at the limit)."""

    def __init__(self, field: str, message: str, *, limit: float | None = None, value: float | None = None):
        super().__init__(field, message)
        self.limit = limit
        self.value = value


class UnsupportedMediaError(FieldError, ValueError):
    """A file or body in a format this service does not take (a mesh type it cannot read, a
    request content type it does not parse)."""


class RequestTimeoutError(FieldError, TimeoutError):
    """A request's computation ran past the configured time limit and was stopped."""


class StorageFullError(FieldError, OSError):
    """The disk (or the quota) of a store is full: what was being written is removed again, and
    what was stored before stays as it was."""


class FeatureUnavailableError(FieldError):
    """A feature this installation does not have (yet): e.g. scans before the sensor layer exists."""
