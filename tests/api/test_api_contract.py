"""The OpenAPI document is the contract (issue 20): schemathesis, with every check and every
phase (examples, coverage, fuzzing, stateful), against a real server holding one stored scene,
finds nothing. Bounded and repeatable: a fixed seed and example count (contract/schemathesis.toml);
contract/hooks.py tells the generator the one rule JSON Schema cannot say."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from api_support import room_obj, running_server

from sensorsim.client import Client

pytest.importorskip("schemathesis", reason="schemathesis is in the [test] extra")

pytestmark = [pytest.mark.server, pytest.mark.slow]

CONTRACT = Path(__file__).parent / "contract"


def test_schemathesis_finds_nothing(tmp_path):
    # with a key, so that its checks of authentication run too (the routes are the same without)
    api_key = "contract-key"
    env = {"SENSORSIM_API_KEY": api_key}
    with running_server(tmp_path / "data", env=env) as server:
        Client(server.url, api_key=api_key).upload(room_obj(), file_name="room.obj")
        command = [
            sys.executable,
            "-m",
            "schemathesis.cli",
            "--config-file",
            str(CONTRACT / "schemathesis.toml"),
            "run",
            f"{server.url}/openapi.json",
            "--checks",
            "all",
            "--no-color",
        ]
        command += ["--header", f"X-API-Key: {api_key}"]
        run_env = {**os.environ, "SCHEMATHESIS_HOOKS": str(CONTRACT / "hooks.py"), "NO_PROXY": "127.0.0.1"}
        done = subprocess.run(command, env=run_env, capture_output=True, text=True, timeout=900)
    report = done.stdout[-6000:] + done.stderr[-2000:]
    assert done.returncode == 0, report
    assert "No issues found" in done.stdout or " passed" in done.stdout, report
