"""The service's settings: one pydantic-settings class, read from ``SENSORSIM_*`` variables.

Every limit the service enforces is here, so an operator sets them in one place (environment,
``sensorsim serve`` flags, or ``Settings(...)`` in code and tests).
"""

from __future__ import annotations

import os
from pathlib import Path

from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict


def default_data_dir() -> Path:
    """``$XDG_DATA_HOME/sensorsim`` (``~/.local/share/sensorsim`` when unset)."""
    base = os.environ.get("XDG_DATA_HOME") or os.path.join(os.path.expanduser("~"), ".local", "share")
    return Path(base) / "sensorsim"


class Settings(BaseSettings):
    """Service settings; each field reads ``SENSORSIM_<NAME>`` (e.g. ``SENSORSIM_PORT=9000``)."""

    model_config = SettingsConfigDict(env_prefix="SENSORSIM_", extra="ignore", validate_default=True)

    host: str = Field("127.0.0.1", description="address to bind (the docker image sets 0.0.0.0)")
    port: int = Field(8000, ge=0, le=65535, description="TCP port (0: any free port)")
    workers: int = Field(1, ge=1, le=64, description="uvicorn worker processes")
    data_dir: Path = Field(default_factory=default_data_dir, description="where scenes are stored")
    api_key: SecretStr | None = Field(None, description="when set, /v1 requests need header X-API-Key")
    max_upload_bytes: int = Field(256 * 2**20, ge=1, description="largest scene upload (413 beyond)")
    max_request_bytes: int = Field(
        32 * 2**20, ge=1, description="largest other request body, e.g. a scan with its trajectory (413 beyond)"
    )
    max_triangles: int = Field(20_000_000, ge=1, description="most triangles in one scene (413 beyond)")
    max_rays_per_request: int = Field(
        50_000_000, ge=1, description="most rays one scan or depth request may cast (413 beyond)"
    )
    request_timeout_s: float = Field(300.0, gt=0, description="longest a scan or depth computation may run")
    scene_cache_size: int = Field(8, ge=0, description="built scenes kept in memory (LRU)")
    threads: int | None = Field(None, ge=1, description="threads per ray cast and BVH build (default: all cores)")
    compute_threads: int | None = Field(
        None,
        ge=1,
        le=256,
        description="requests computed at once: scans (block by block), depth images, uploads (default: the cores)",
    )
    log_level: str = Field("info", description="debug, info, warning, error")
    log_json: bool = Field(True, description="structured JSON log lines (False: plain text)")

    @field_validator("api_key", mode="before")
    @classmethod
    def _empty_key_is_none(cls, value):
        # SENSORSIM_API_KEY= (empty) means "no key", as an unset variable does
        if value is None or (isinstance(value, str) and not value.strip()):
            return None
        return value

    @field_validator("log_level")
    @classmethod
    def _known_level(cls, value: str) -> str:
        level = value.strip().lower()
        if level not in ("debug", "info", "warning", "error", "critical"):
            raise ValueError(f"unknown log level {value!r}")
        return level
