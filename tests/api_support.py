"""Shared helpers of the HTTP service tests: small meshes written as files, app clients, and a
real server process on a free loopback port."""

from __future__ import annotations

import contextlib
import json
import os
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
import warnings
from collections.abc import Iterator
from pathlib import Path

import numpy as np

import sensorsim

DATA = Path(__file__).resolve().parent / "data"


def room_obj(size: float = 10.0) -> bytes:
    """An OBJ of a closed box room [-size, size]^3 (12 triangles, 8 vertices): every ray from
    inside hits a wall."""
    s = size
    corners = [(x, y, z) for x in (-s, s) for y in (-s, s) for z in (-s, s)]
    quads = [(1, 3, 4, 2), (5, 6, 8, 7), (1, 2, 6, 5), (3, 7, 8, 4), (1, 5, 7, 3), (2, 4, 8, 6)]
    lines = [f"v {x} {y} {z}" for x, y, z in corners]
    for a, b, c, d in quads:
        lines += [f"f {a} {b} {c}", f"f {a} {c} {d}"]
    return ("\n".join(lines) + "\n").encode()


def wall_obj(x: float = 3.0, half: float = 50.0) -> bytes:
    """An OBJ of one big square wall in the plane x = ``x`` (two triangles)."""
    h = half
    return (f"v {x} {-h} {-h}\nv {x} {h} {-h}\nv {x} {h} {h}\nv {x} {-h} {h}\nf 1 2 3\nf 1 3 4\n").encode()


def make_client(app):
    from fastapi.testclient import TestClient

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # starlette's notice about httpx2
        return TestClient(app)


def upload(client, data: bytes, name: str = "room.obj", **kwargs):
    return client.post("/v1/scenes", files={"file": (name, data)}, **kwargs)


def assert_error(response, status: int, *, field: str | None | type(...) = ..., error: str | None = None) -> dict:
    """The response is a JSON error of the common shape with this status (and field, code)."""
    assert response.status_code == status, (response.status_code, response.text[:500])
    assert response.headers["content-type"].startswith("application/json"), response.headers["content-type"]
    body = response.json()
    assert set(body) == {"error", "detail", "field"}, body
    assert isinstance(body["detail"], str) and body["detail"]
    if field is not ...:
        assert body["field"] == field, body
    if error is not None:
        assert body["error"] == error, body
    return body


def decode_frames(body: bytes):
    """(header, [sweep dicts], [per-sweep structured arrays], end dict or None, error dict or None)."""
    import io

    from sensorsim.service import framing

    header, sweeps, points, end, problem = None, [], [], None, None
    dtype = None
    for kind, payload in framing.read_frames(io.BytesIO(body)):
        if kind == framing.HEADER:
            header = json.loads(payload)
            dtype = np.dtype([tuple(item) for item in header["dtype"]])
        elif kind == framing.SWEEP:
            sweeps.append(json.loads(payload))
            points.append([])
        elif kind == framing.DATA:
            points[-1].append(np.frombuffer(payload, dtype=dtype))
        elif kind == framing.END:
            end = json.loads(payload)
        elif kind == framing.ERROR:
            problem = json.loads(payload)
    clouds = [np.concatenate(p) if p else np.zeros(0, dtype) for p in points]
    return header, sweeps, clouds, end, problem


# ------------------------------------------------------------------------- a real server


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ServerProcess:
    """``sensorsim serve`` in a subprocess on 127.0.0.1:port (the package the tests import)."""

    def __init__(self, data_dir: Path, port: int | None = None, env: dict | None = None):
        self.data_dir = Path(data_dir)
        self.port = port or free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        self.env = dict(env or {})
        self.process: subprocess.Popen | None = None
        self.log = self.data_dir.parent / f"server-{self.port}.log"

    def start(self, timeout: float = 30.0) -> ServerProcess:
        package_root = str(Path(sensorsim.__file__).resolve().parent.parent)
        env = {k: v for k, v in os.environ.items() if not k.startswith("SENSORSIM_")}
        env["PYTHONPATH"] = package_root + os.pathsep + env.get("PYTHONPATH", "")
        env.update(self.env)
        self._log_file = open(self.log, "ab")
        self.process = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "sensorsim.cli",
                "serve",
                "--host",
                "127.0.0.1",
                "--port",
                str(self.port),
                "--data-dir",
                str(self.data_dir),
            ],
            env=env,
            stdout=self._log_file,
            stderr=subprocess.STDOUT,
            # not the checkout: `python -m` puts the working folder first on sys.path, and the
            # checkout's sensorsim/ has no native module when the package is installed
            cwd=self.data_dir.parent,
        )
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise AssertionError(f"server exited with {self.process.returncode}: {self.log.read_text()[-2000:]}")
            try:
                with direct_open(self.url + "/healthz", timeout=1.0) as response:
                    if response.status == 200:
                        return self
            except (urllib.error.URLError, ConnectionError, OSError):
                time.sleep(0.1)
        self.kill()
        raise AssertionError(f"server did not answer /healthz in {timeout} s: {self.log.read_text()[-2000:]}")

    def stop(self) -> None:
        if self.process and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=15)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=5)
        self._close_log()

    def kill(self) -> None:
        if self.process and self.process.poll() is None:
            self.process.kill()
            self.process.wait(timeout=10)
        self._close_log()

    def _close_log(self) -> None:
        log = getattr(self, "_log_file", None)
        if log is not None and not log.closed:
            log.close()


@contextlib.contextmanager
def running_server(data_dir: Path, **kwargs) -> Iterator[ServerProcess]:
    server = ServerProcess(data_dir, **kwargs).start()
    try:
        yield server
    finally:
        server.stop()


def direct_open(
    url: str,
    data: bytes | None = None,
    *,
    method: str | None = None,
    headers: dict | None = None,
    timeout: float = 30.0,
):
    """urlopen without any proxy from the environment (the server is on loopback)."""
    request = urllib.request.Request(url, data=data, method=method, headers=headers or {})
    opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))
    return opener.open(request, timeout=timeout)
