"""Running the service on uvicorn: ``sensorsim serve`` calls :func:`serve`.

Command-line options override ``SENSORSIM_*`` variables. They are passed to the app as
environment variables, so that with ``--workers N`` every worker process (which builds its own
app through :func:`app_from_environment`) sees the same settings.
"""

from __future__ import annotations

import os
from typing import Any

from sensorsim.api.settings import Settings


def app_from_environment() -> Any:
    """The app factory uvicorn calls in each worker (settings from the environment).

    It sets up the logs too: with ``--workers N`` each worker is a new interpreter, which does
    not inherit the logging that :func:`serve` set up in the parent."""
    from sensorsim.api.app import create_app
    from sensorsim.api.logs import configure_logging

    settings = Settings()
    configure_logging(settings.log_level, json_lines=settings.log_json)
    return create_app(settings)


def serve(
    *,
    host: str | None = None,
    port: int | None = None,
    data_dir: str | None = None,
    workers: int | None = None,
    api_key: str | None = None,
) -> int:
    """Run the server until it is stopped (SIGINT/SIGTERM). Returns the exit code."""
    import uvicorn

    from sensorsim.api.logs import configure_logging

    overrides = {"HOST": host, "PORT": port, "DATA_DIR": data_dir, "WORKERS": workers, "API_KEY": api_key}
    for name, value in overrides.items():
        if value is not None:
            os.environ[f"SENSORSIM_{name}"] = str(value)
    settings = Settings()  # validates the whole configuration once, before any worker starts
    configure_logging(settings.log_level, json_lines=settings.log_json)
    uvicorn.run(
        "sensorsim.api.server:app_from_environment",
        factory=True,
        host=settings.host,
        port=settings.port,
        workers=settings.workers,
        log_config=None,
        access_log=False,
        timeout_graceful_shutdown=10,
        proxy_headers=False,
    )
    return 0
