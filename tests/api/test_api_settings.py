"""The service's settings come from SENSORSIM_* variables, and ``sensorsim serve`` refuses a bad one
in one line (exit code 2) before it starts anything."""

from __future__ import annotations

from pathlib import Path

import pytest

from sensorsim.api import Settings
from sensorsim.cli import main


def test_every_setting_reads_its_variable(tmp_path, monkeypatch):
    values = {
        "HOST": "0.0.0.0",
        "PORT": "9123",
        "WORKERS": "3",
        "DATA_DIR": str(tmp_path / "scenes"),
        "API_KEY": "k3y",
        "MAX_UPLOAD_BYTES": "1000",
        "MAX_REQUEST_BYTES": "2000",
        "MAX_TRIANGLES": "30",
        "MAX_RAYS_PER_REQUEST": "4000",
        "REQUEST_TIMEOUT_S": "5.5",
        "SCENE_CACHE_SIZE": "2",
        "THREADS": "1",
        "COMPUTE_THREADS": "3",
        "LOG_LEVEL": "WARNING",
        "LOG_JSON": "false",
    }
    for name, value in values.items():
        monkeypatch.setenv(f"SENSORSIM_{name}", value)
    settings = Settings()
    assert (settings.host, settings.port, settings.workers) == ("0.0.0.0", 9123, 3)
    assert settings.data_dir == Path(tmp_path / "scenes")
    assert settings.api_key is not None and settings.api_key.get_secret_value() == "k3y"
    assert (settings.max_upload_bytes, settings.max_request_bytes, settings.max_triangles) == (1000, 2000, 30)
    assert (settings.max_rays_per_request, settings.request_timeout_s) == (4000, 5.5)
    assert (settings.scene_cache_size, settings.threads, settings.compute_threads) == (2, 1, 3)
    assert (settings.log_level, settings.log_json) == ("warning", False)
    assert set(Settings.model_fields) == {name.lower() for name in values}  # none left out above


@pytest.mark.parametrize(
    "variable, value, args",
    [
        ("SENSORSIM_PORT", "99999", []),
        ("SENSORSIM_MAX_RAYS_PER_REQUEST", "many", []),
        ("SENSORSIM_LOG_LEVEL", "loud", []),
        ("SENSORSIM_WORKERS", "1", ["--workers", "0"]),  # a command-line option overrides its variable
    ],
)
def test_serve_refuses_a_bad_setting_in_one_line(tmp_path, monkeypatch, capsys, variable, value, args):
    for name in ("SENSORSIM_PORT", "SENSORSIM_WORKERS", "SENSORSIM_DATA_DIR", "SENSORSIM_HOST"):
        monkeypatch.setenv(name, "")  # restored afterwards: serve() writes its options into the environment
        monkeypatch.delenv(name)
    monkeypatch.setenv(variable, value)

    def run(*args, **kwargs):
        raise AssertionError("the server was started with a bad setting")

    monkeypatch.setattr("uvicorn.run", run)
    assert main(["serve", "--data-dir", str(tmp_path), *args]) == 2
    message = capsys.readouterr().err.strip()
    assert message.startswith(f"sensorsim: error: {variable}: ") and "\n" not in message
