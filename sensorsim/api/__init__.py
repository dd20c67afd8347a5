"""The HTTP service (the only package that imports FastAPI): ``create_app(settings)``."""

from sensorsim.api.app import create_app
from sensorsim.api.settings import Settings

__all__ = ["create_app", "Settings"]
