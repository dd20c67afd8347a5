"""``sensorsim bench service``: the HTTP service measured from outside, against a real server.

It starts ``sensorsim serve`` in a subprocess on a free loopback port with a temporary data
folder, uploads the Delft block (``tests/data/delft.obj``) and then, as a client would:

1. **First byte.** One ``ouster_os1_128`` sweep (128 x 2048 rays) from a street pose, as PCD
   (misses dropped: the whole sweep is cast and gated before the header, which declares the point
   count, can be written; the records then stream block by block), as organized PCD (the header
   leaves before any ray is cast) and as the ``frames`` stream: time to the response headers, to
   the first body byte, and to the last byte. Both PCD bodies must read back with pypcd4 with
   x, y, z, intensity, ring, time and more than 100k returns.
2. **Memory.** Trajectories of 10 and of 100 poses (one sweep per pose), alternately, twice
   each, each streamed in one ``frames`` request and read as it arrives: the server's peak
   resident memory during each (``VmHWM`` reset through ``/proc/PID/clear_refs`` before it,
   plus ``VmRSS`` samples). The peak must not grow with the number of poses.
3. **Concurrency.** 12 scan requests at once: every one answers 200 and a complete body.
4. **Load.** 1, 4 and 16 clients, each sending scans back to back on its own keep-alive
   connection for ``--duration`` seconds: requests/s and Mrays/s over the wall time, latency.
5. **Crash.** A second scene is uploaded, then an upload is begun and the server is killed
   with SIGKILL while its body is half sent; after a restart on the same data folder every
   acknowledged scene is listed and scannable, and nothing of the half upload is left.

Every check that fails is printed as ``FAIL`` and makes the exit code 1; timings are printed,
never checked (the machine is shared, and the client competes with the server for its cores).
Nothing leaves 127.0.0.1.
"""

from __future__ import annotations

import argparse
import http.client
import io
import json
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sensorsim
from sensorsim.service import framing

SENSOR = "ouster_os1_128"
#: a street of the Delft block (RD New coordinates); the sensor goes SENSOR_HEIGHT_M above the road
DELFT_STREET_XY = (84927.82, 447597.52)
SENSOR_HEIGHT_M = 1.8
#: the second acknowledged scene of the crash test: a closed box room of this half size, scanned from its centre
ROOM_HALF_SIZE_M = 10.0
REQUIRED_FIELDS = ("x", "y", "z", "intensity", "ring", "time")
MIN_PCD_POINTS = 100_000
#: the 100-pose peak may exceed the 10-pose peak by this much and still count as "not growing"
#: (one sweep of OS1-128 records alone is ~6 MB; 100 sweeps kept would be ~90 times more)
MEMORY_SLACK_BYTES = 64 * 2**20
CONCURRENT = 12
LOAD_CLIENTS = (1, 4, 16)
#: bounds of every loop that waits or repeats
SERVER_START_S = 60.0
REQUEST_TIMEOUT_S = 300.0
MAX_REQUESTS_PER_CLIENT = 10_000


@dataclass(frozen=True)
class Plan:
    repeat: int  # timed runs of each first-byte case (median printed)
    poses: tuple[int, int]  # trajectory lengths compared for memory
    concurrent: int
    duration_s: float  # per load level


FULL = Plan(repeat=3, poses=(10, 100), concurrent=CONCURRENT, duration_s=10.0)
QUICK = Plan(repeat=1, poses=(3, 12), concurrent=CONCURRENT, duration_s=1.0)


def _default_mesh() -> Path:
    # A checkout's tests/data/delft.obj: beside the package in a source tree, or under the
    # working folder when the package is installed and the command runs from the checkout.
    beside = Path(sensorsim.__file__).resolve().parent.parent / "tests" / "data" / "delft.obj"
    return beside if beside.exists() else Path.cwd() / "tests" / "data" / "delft.obj"


def _positive_seconds(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = 0.0
    if not 0.0 < value <= 3600.0:
        raise argparse.ArgumentTypeError(f"must be a number of seconds in (0, 3600], got {text!r}")
    return value


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--quick", action="store_true", help="smaller numbers: a smoke run of every check")
    parser.add_argument(
        "--duration",
        type=_positive_seconds,
        default=None,
        metavar="S",
        help=f"seconds of each load level (default {FULL.duration_s:g}, {QUICK.duration_s:g} with --quick)",
    )
    parser.add_argument("--mesh", default=None, help="the Delft OBJ (default: the repository's tests/data/delft.obj)")


# --------------------------------------------------------------------------------- checks


class Checks:
    """Each check's outcome, printed as it is made; ``failed`` lists the failures."""

    def __init__(self) -> None:
        self.passed = 0
        self.failed: list[str] = []

    def __call__(self, ok: bool, what: str) -> bool:
        if ok:
            self.passed += 1
            print(f"  ok    {what}")
        else:
            self.failed.append(what)
            print(f"  FAIL  {what}")
        sys.stdout.flush()
        return ok


# --------------------------------------------------------------------------------- the server


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class Server:
    """``sensorsim serve`` (this package, one worker) in a subprocess on 127.0.0.1."""

    def __init__(self, data_dir: Path, log_path: Path):
        self.data_dir = data_dir
        self.log_path = log_path
        self.port = 0
        self.process: subprocess.Popen | None = None

    @property
    def pid(self) -> int:
        assert self.process is not None
        return self.process.pid

    def start(self) -> Server:
        self.port = _free_port()
        package_root = str(Path(sensorsim.__file__).resolve().parent.parent)
        env = {k: v for k, v in os.environ.items() if not k.startswith("SENSORSIM_")}
        env["PYTHONPATH"] = package_root + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
        with open(self.log_path, "ab") as log:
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
                    "--workers",
                    "1",
                ],
                env=env,
                stdout=log,
                stderr=subprocess.STDOUT,
                stdin=subprocess.DEVNULL,
                # not the caller's folder: `python -m` puts it first on sys.path, and a checkout's
                # sensorsim/ there would shadow the installed package (and its native module)
                cwd=str(self.data_dir.parent),
            )
        deadline = time.monotonic() + SERVER_START_S
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise RuntimeError(f"the server exited with code {self.process.returncode}: {self.log_tail()}")
            try:
                status, _, _ = request(self.port, "GET", "/healthz", timeout=2.0)
                if status == 200:
                    return self
            except OSError:
                pass
            time.sleep(0.1)
        self.kill()
        raise RuntimeError(f"the server did not answer /healthz within {SERVER_START_S:g} s: {self.log_tail()}")

    def alive(self) -> bool:
        if self.process is None or self.process.poll() is not None:
            return False
        try:
            return request(self.port, "GET", "/healthz", timeout=10.0)[0] == 200
        except OSError:
            return False

    def stop(self) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=10)

    def kill(self) -> None:
        """SIGKILL, to this process only."""
        if self.process is not None and self.process.poll() is None:
            os.kill(self.process.pid, signal.SIGKILL)
            self.process.wait(timeout=10)

    def log_tail(self, size: int = 2000) -> str:
        try:
            return self.log_path.read_text(errors="replace")[-size:]
        except OSError:
            return ""


def _server_problems(log_path: Path) -> list[str]:
    """Log lines of the server's runs that report a 5xx answer or an error."""
    problems = []
    try:
        lines = log_path.read_text(errors="replace").splitlines()
    except OSError:
        return ["the server log is missing"]
    for line in lines:
        try:
            entry = json.loads(line)
        except ValueError:
            if "Traceback" in line:
                problems.append(line.strip()[:200])
            continue
        status = entry.get("status")
        if (isinstance(status, int) and status >= 500) or entry.get("level") in ("error", "critical"):
            problems.append(line.strip()[:300])
    return problems


# --------------------------------------------------------------------------------- HTTP


def request(
    port: int,
    method: str,
    path: str,
    body: bytes | None = None,
    *,
    content_type: str | None = None,
    timeout: float = REQUEST_TIMEOUT_S,
) -> tuple[int, dict[str, str], bytes]:
    """(status, headers, body) of one request on a new connection to 127.0.0.1:port."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    try:
        headers = {"Content-Type": content_type} if content_type else {}
        connection.request(method, path, body=body, headers=headers)
        response = connection.getresponse()
        return response.status, {k.lower(): v for k, v in response.getheaders()}, response.read()
    finally:
        connection.close()


def _scan_body(
    position: tuple[float, ...] | None = None,
    *,
    trajectory: list[dict] | None = None,
    format: str = "frames",
    **options: Any,
) -> bytes:
    body: dict[str, Any] = {"sensor": SENSOR, "format": format, **options}
    if trajectory is not None:
        body["trajectory"] = trajectory
    else:
        body["pose"] = {"position": list(position or (0.0, 0.0, 0.0)), "orientation": [0.0, 0.0, 0.0, 1.0]}
    return json.dumps(body).encode()


@dataclass
class Timed:
    status: int
    headers_s: float  # request sent -> status line and headers read
    first_s: float  # -> first body byte
    total_s: float  # -> last body byte
    rays: int
    body: bytes = b""
    error: str = ""


def timed_scan(port: int, scene_id: str, body: bytes, connection: http.client.HTTPConnection | None = None) -> Timed:
    """One scan, timed, its whole body kept."""
    own = connection is None
    connection = connection or http.client.HTTPConnection("127.0.0.1", port, timeout=REQUEST_TIMEOUT_S)
    try:
        started = time.perf_counter()
        connection.request(
            "POST", f"/v1/scenes/{scene_id}/scan", body=body, headers={"Content-Type": "application/json"}
        )
        response = connection.getresponse()
        headers_s = time.perf_counter() - started
        first = response.read(1)
        first_s = time.perf_counter() - started
        rest = response.read()
        total_s = time.perf_counter() - started
        rays = int(response.getheader("X-Sensorsim-Rays") or 0)
        return Timed(response.status, headers_s, first_s, total_s, rays, first + rest)
    finally:
        if own:
            connection.close()


@dataclass
class FrameTotals:
    complete: bool = False  # ended with a Z frame
    points: int = 0
    sweeps: int = 0
    end: dict = field(default_factory=dict)
    error: str = ""


def read_frame_stream(stream: Any) -> FrameTotals:
    """Walk a ``frames`` body (anything with ``read(n)``) without keeping it: points, sweeps, end."""
    totals = FrameTotals()
    itemsize = 0
    try:
        for kind, payload in framing.read_frames(stream):
            if kind == framing.HEADER:
                itemsize = int(json.loads(payload)["itemsize"])
            elif kind == framing.SWEEP:
                totals.sweeps += 1
            elif kind == framing.DATA:
                totals.points += len(payload) // max(itemsize, 1)
            elif kind == framing.ERROR:
                totals.error = payload.decode("utf-8", errors="replace")
                return totals
            elif kind == framing.END:
                totals.end = json.loads(payload)
                totals.complete = True
                return totals
    except (ValueError, OSError, http.client.HTTPException) as error:
        totals.error = f"{type(error).__name__}: {error}"
    return totals


# --------------------------------------------------------------------------------- memory


def _status_kib(pid: int, key: str) -> int:
    with open(f"/proc/{pid}/status", encoding="ascii") as handle:
        for line in handle:
            if line.startswith(key + ":"):
                return int(line.split()[1])
    raise KeyError(key)


class PeakMemory:
    """The peak resident memory of process ``pid`` while the block runs: ``VmHWM`` after resetting
    it (``/proc/PID/clear_refs``, Linux >= 4.0), and ``VmRSS`` sampled every 10 ms as a floor (or
    the only figure, when the reset is not allowed)."""

    def __init__(self, pid: int, max_seconds: float):
        self.pid = pid
        self.max_seconds = max_seconds
        self.before = 0
        self.sampled = 0
        self.hwm: int | None = None
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._reset = False

    def __enter__(self) -> PeakMemory:
        self.before = _status_kib(self.pid, "VmRSS") * 1024
        try:
            with open(f"/proc/{self.pid}/clear_refs", "w", encoding="ascii") as handle:
                handle.write("5")
            self._reset = True
        except OSError:
            self._reset = False
        self.sampled = self.before
        self._thread = threading.Thread(target=self._sample, daemon=True)
        self._thread.start()
        return self

    def _sample(self) -> None:
        deadline = time.monotonic() + self.max_seconds
        while not self._stop.wait(0.01) and time.monotonic() < deadline:
            try:
                self.sampled = max(self.sampled, _status_kib(self.pid, "VmRSS") * 1024)
            except (OSError, KeyError):
                return

    def __exit__(self, *exc: Any) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
        if self._reset:
            try:
                self.hwm = _status_kib(self.pid, "VmHWM") * 1024
            except (OSError, KeyError):
                self.hwm = None

    @property
    def peak(self) -> int:
        return max(self.sampled, self.hwm or 0)

    @property
    def source(self) -> str:
        return "VmHWM" if self.hwm is not None else "VmRSS samples"


def _mib(n: float) -> str:
    return f"{n / 2**20:.1f} MiB"


# --------------------------------------------------------------------------------- the sections


def _street_pose(mesh: Path) -> tuple[float, float, float]:
    """SENSOR_HEIGHT_M above the road at DELFT_STREET_XY (the ground found by casting down)."""
    import numpy as np

    from sensorsim.geometry.loading import load_meshes
    from sensorsim.geometry.scene import Scene

    meshes = load_meshes(mesh)
    scene = Scene.from_meshes([(m.vertices, m.faces) for m in meshes])
    top = 100.0
    t = float(scene.cast_rays(np.array([[*DELFT_STREET_XY, top]]), np.array([[0.0, 0.0, -1.0]])).t_hit[0])
    ground = top - t if np.isfinite(t) else 0.0
    return (DELFT_STREET_XY[0], DELFT_STREET_XY[1], ground + SENSOR_HEIGHT_M)


def first_byte(server: Server, scene_id: str, pose: tuple[float, float, float], plan: Plan, check: Checks) -> None:
    print(f"\n1. One {SENSOR} sweep from the street: time to first byte and total (median of {plan.repeat})")
    warm = timed_scan(server.port, scene_id, _scan_body(pose))  # thread pools, first-call costs
    check(warm.status == 200, f"warm-up scan answers 200 (got {warm.status})")
    cases: tuple[tuple[str, str, dict[str, Any]], ...] = (
        ("pcd", "PCD (misses dropped)", {"format": "pcd", "seed": 1}),
        ("pcd-organized", "PCD organized (NaN misses)", {"format": "pcd", "organized": True, "seed": 1}),
        ("frames", "frames stream", {"format": "frames", "seed": 1}),
    )
    print(f"  {'format':<28}{'status':>7}{'headers':>10}{'first byte':>12}{'total':>9}{'first/total':>13}{'bytes':>11}")
    kept: dict[str, Timed] = {}
    ratios: dict[str, float] = {}
    for key, label, options in cases:
        runs = [timed_scan(server.port, scene_id, _scan_body(pose, **options)) for _ in range(plan.repeat)]
        statuses = sorted({r.status for r in runs})
        headers_s = statistics.median(r.headers_s for r in runs)
        first_s = statistics.median(r.first_s for r in runs)
        total_s = statistics.median(r.total_s for r in runs)
        print(
            f"  {label:<28}{','.join(map(str, statuses)):>7}{headers_s * 1e3:>8.0f}ms{first_s * 1e3:>10.0f}ms"
            f"{total_s * 1e3:>7.0f}ms{first_s / total_s if total_s else 0:>13.2f}{len(runs[-1].body):>11,}"
        )
        check(statuses == [200], f"{label}: every run answers 200")
        kept[key] = runs[-1]
        ratios[key] = first_s / total_s if total_s else 0.0

    import numpy as np
    import pypcd4

    for key, expect_all in (("pcd", False), ("pcd-organized", True)):
        try:
            cloud = pypcd4.PointCloud.from_fileobj(io.BufferedReader(io.BytesIO(kept[key].body)))
            fields, points = tuple(cloud.fields), int(cloud.points)
        except Exception as error:  # noqa: BLE001 - any reader failure is the finding
            check(False, f"{key}: pypcd4 reads the body ({type(error).__name__}: {error})")
            continue
        check(set(REQUIRED_FIELDS) <= set(fields), f"{key}: pypcd4 reads fields {', '.join(fields)}")
        if expect_all:
            check(points == kept[key].rays, f"{key}: {points:,} points, one per ray ({kept[key].rays:,})")
            returned = int(np.count_nonzero(~np.isnan(cloud.numpy(("x",))[:, 0])))
            check(returned > MIN_PCD_POINTS, f"{key}: {returned:,} of them are returns, not NaN (> {MIN_PCD_POINTS:,})")
        else:
            check(points > MIN_PCD_POINTS, f"{key}: pypcd4 reads {points:,} points (> {MIN_PCD_POINTS:,})")
    totals = read_frame_stream(io.BytesIO(kept["frames"].body))
    check(
        totals.complete and totals.sweeps == 1 and totals.points == totals.end.get("points"),
        f"frames: decodes to {totals.points:,} points in {totals.sweeps} sweep, end frame present",
    )
    print("  note: PCD without misses declares its point count in its header, so the whole sweep is cast and gated")
    print(f"        before the first byte, and the records follow block by block (first/total {ratios['pcd']:.2f});")
    print(
        f"        organized PCD ({ratios['pcd-organized']:.2f}, one point per ray) and frames ({ratios['frames']:.2f}) "
        "send their header before any ray is cast"
    )


def _trajectory(pose: tuple[float, float, float], count: int, sweep_s: float) -> list[dict]:
    """``count`` poses, 0.1 m apart along x, timed so that they make ``count`` sweeps."""
    span = count * sweep_s
    step = span / (count - 1) if count > 1 else 0.0
    return [
        {
            "position": [pose[0] + 0.1 * k, pose[1], pose[2]],
            "orientation": [0.0, 0.0, 0.0, 1.0],
            "time_s": round(k * step, 9),
        }
        for k in range(count)
    ]


def memory(server: Server, scene_id: str, pose: tuple[float, float, float], plan: Plan, check: Checks) -> None:
    from sensorsim.sensors import load_sensor

    config = load_sensor(SENSOR)
    # a spinning head; until the pipeline refactor gives every sensor model its own timing
    sweep_s = 1.0 / float(config.rotation_hz)  # type: ignore[union-attr]
    few, many = plan.poses
    print(f"\n2. Server memory during one streamed trajectory request: {few} poses vs {many} poses, each twice")
    print(f"  {'poses':>6}{'sweeps':>8}{'points':>13}{'Mrays':>8}{'seconds':>9}{'RSS before':>13}{'peak':>12}  source")
    peaks: dict[int, int] = {few: 0, many: 0}
    for count in (few, many, few, many):  # alternating, so that neither size gains from coming last
        body = _scan_body(trajectory=_trajectory(pose, count, sweep_s), seed=2)
        connection = http.client.HTTPConnection("127.0.0.1", server.port, timeout=REQUEST_TIMEOUT_S)
        try:
            with PeakMemory(server.pid, max_seconds=REQUEST_TIMEOUT_S) as measured:
                started = time.perf_counter()
                connection.request(
                    "POST", f"/v1/scenes/{scene_id}/scan", body=body, headers={"Content-Type": "application/json"}
                )
                response = connection.getresponse()
                status = response.status
                sweeps_header = int(response.getheader("X-Sensorsim-Sweeps") or 0)
                rays = int(response.getheader("X-Sensorsim-Rays") or 0)
                totals = (
                    read_frame_stream(response) if status == 200 else FrameTotals(error=response.read()[:300].decode())
                )
                seconds = time.perf_counter() - started
        finally:
            connection.close()
        peaks[count] = max(peaks[count], measured.peak)
        print(
            f"  {count:>6}{totals.sweeps:>8}{totals.points:>13,}{rays / 1e6:>8.1f}{seconds:>9.2f}"
            f"{_mib(measured.before):>13}{_mib(measured.peak):>12}  {measured.source}"
        )
        check(
            status == 200 and totals.complete and totals.sweeps == count == sweeps_header,
            f"{count} poses: 200, {totals.sweeps} sweeps streamed to the end frame"
            f"{' ' + totals.error if totals.error else ''}",
        )
    growth = peaks[many] - peaks[few]
    check(
        growth <= MEMORY_SLACK_BYTES,
        f"peak memory does not grow with the poses: {many} poses peak {_mib(peaks[many])} vs {few} poses "
        f"{_mib(peaks[few])} (difference {_mib(growth)}, allowed {_mib(MEMORY_SLACK_BYTES)})",
    )


def concurrency(server: Server, scene_id: str, pose: tuple[float, float, float], plan: Plan, check: Checks) -> None:
    print(f"\n3. {plan.concurrent} scan requests at once (frames and PCD alternating)")

    def one(k: int) -> tuple[int, str, bool, float]:
        fmt = "frames" if k % 2 == 0 else "pcd"
        position = (pose[0] + 0.5 * k, pose[1], pose[2])
        try:
            timed = timed_scan(server.port, scene_id, _scan_body(position, format=fmt, seed=100 + k))
        except (OSError, http.client.HTTPException):
            return 0, fmt, False, 0.0
        if timed.status != 200:
            return timed.status, fmt, False, timed.total_s
        if fmt == "frames":
            complete = read_frame_stream(io.BytesIO(timed.body)).complete
        else:
            complete = timed.body.startswith(b"# .PCD") and len(timed.body) > 1000
        return timed.status, fmt, complete, timed.total_s

    started = time.perf_counter()
    with ThreadPoolExecutor(max_workers=plan.concurrent) as pool:
        results = list(pool.map(one, range(plan.concurrent)))
    wall = time.perf_counter() - started
    statuses = [r[0] for r in results]
    print(f"  statuses: {statuses}")
    print(
        f"  complete bodies: {sum(r[2] for r in results)} of {len(results)}; wall {wall:.2f} s, "
        f"slowest request {max(r[3] for r in results):.2f} s"
    )
    check(
        all(s == 200 for s in statuses) and all(r[2] for r in results),
        f"all {plan.concurrent} concurrent scans answer 200 with a complete body",
    )


def load(server: Server, scene_id: str, pose: tuple[float, float, float], plan: Plan, check: Checks) -> None:
    print(f"\n4. Load: clients sending {SENSOR} scans (frames) back to back for {plan.duration_s:g} s each")
    print(f"  {'clients':>7}{'requests':>10}{'errors':>8}{'req/s':>9}{'Mrays/s':>9}{'p50':>9}{'p95':>9}")
    body = _scan_body(pose, seed=3)
    for clients in LOAD_CLIENTS:
        deadline = time.perf_counter() + plan.duration_s
        lock = threading.Lock()
        latencies: list[float] = []
        rays = [0]
        errors: list[str] = []

        def client(k: int) -> None:
            connection = http.client.HTTPConnection("127.0.0.1", server.port, timeout=REQUEST_TIMEOUT_S)
            try:
                for sent in range(MAX_REQUESTS_PER_CLIENT):
                    if sent and time.perf_counter() >= deadline:  # every client sends at least one
                        return
                    started = time.perf_counter()
                    try:
                        connection.request(
                            "POST",
                            f"/v1/scenes/{scene_id}/scan",
                            body=body,
                            headers={"Content-Type": "application/json"},
                        )
                        response = connection.getresponse()
                        if response.status != 200:
                            response.read()
                            with lock:
                                errors.append(f"status {response.status}")
                            continue
                        totals = read_frame_stream(response)
                        response.read()  # the chunked body's end, so the connection can be reused
                    except (OSError, http.client.HTTPException) as error:
                        with lock:
                            errors.append(f"{type(error).__name__}: {error}")
                        connection.close()
                        connection = http.client.HTTPConnection("127.0.0.1", server.port, timeout=REQUEST_TIMEOUT_S)
                        continue
                    elapsed = time.perf_counter() - started
                    with lock:
                        if totals.complete:
                            latencies.append(elapsed)
                            rays[0] += int(totals.end.get("rays", 0))
                        else:
                            errors.append(f"incomplete body: {totals.error}")
                    if not totals.complete:
                        connection.close()
                        connection = http.client.HTTPConnection("127.0.0.1", server.port, timeout=REQUEST_TIMEOUT_S)
            finally:
                connection.close()

        started = time.perf_counter()
        with ThreadPoolExecutor(max_workers=clients) as pool:
            list(pool.map(client, range(clients)))
        wall = time.perf_counter() - started
        done = len(latencies)
        ordered = sorted(latencies) or [0.0]
        p95 = ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))]
        print(
            f"  {clients:>7}{done:>10}{len(errors):>8}{done / wall:>9.2f}{rays[0] / wall / 1e6:>9.2f}"
            f"{statistics.median(ordered):>8.2f}s{p95:>8.2f}s"
        )
        check(
            done > 0 and not errors, f"{clients} client(s): {done} scans, no errors{': ' + errors[0] if errors else ''}"
        )


def _begin_upload(port: int, data: bytes, file_name: str, sent: int) -> socket.socket:
    """An upload of ``data`` whose multipart body is declared whole but sent only ``sent`` bytes in."""
    boundary = "sensorsim-bench-crash"
    head = (
        f'--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="{file_name}"\r\n'
        "Content-Type: application/octet-stream\r\n\r\n"
    ).encode()
    tail = f"\r\n--{boundary}--\r\n".encode()
    sock = socket.create_connection(("127.0.0.1", port), timeout=30)
    sock.sendall(
        (
            f"POST /v1/scenes HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
            f"Content-Type: multipart/form-data; boundary={boundary}\r\n"
            f"Content-Length: {len(head) + len(data) + len(tail)}\r\n\r\n"
        ).encode()
        + head
        + data[:sent]
    )
    return sock


def _room_obj(half: float) -> bytes:
    """An OBJ of the closed box [-half, half]^3: 8 corners, 6 faces of 2 triangles."""
    corners = [(x, y, z) for x in (-half, half) for y in (-half, half) for z in (-half, half)]
    faces = ((1, 2, 4, 3), (5, 7, 8, 6), (1, 5, 6, 2), (3, 4, 8, 7), (1, 3, 7, 5), (2, 6, 8, 4))
    lines = [f"v {x} {y} {z}" for x, y, z in corners]
    for a, b, c, d in faces:
        lines += [f"f {a} {b} {c}", f"f {a} {c} {d}"]
    return ("\n".join(lines) + "\n").encode()


def crash(server: Server, data_dir: Path, scenes: dict[str, tuple[float, ...]], mesh: Path, check: Checks) -> Server:
    """Returns the restarted server."""
    from sensorsim.client import Client

    print("\n5. SIGKILL in the middle of an upload, then restart on the same data folder")
    record = Client(f"http://127.0.0.1:{server.port}").upload(_room_obj(ROOM_HALF_SIZE_M), file_name="room.obj")
    scenes[record["id"]] = (0.0, 0.0, 0.0)
    print(f"  acknowledged before the crash: {len(scenes)} scenes (the Delft block and a box room)")
    # the half upload: the same Delft bytes with one more line, so a different id if it ever completed
    data = mesh.read_bytes() + b"\n# half upload\n"
    scenes_dir = data_dir / "scenes"
    sock = _begin_upload(server.port, data, "half.obj", sent=len(data) // 2)
    deadline, seen = time.monotonic() + 20.0, 0
    while time.monotonic() < deadline:
        parts = [p for p in scenes_dir.iterdir() if p.name.startswith(".tmp-")]
        seen = max((p.stat().st_size for p in parts if p.exists()), default=0)
        if seen > 0:
            break
        time.sleep(0.02)
    check(seen > 0, f"the half upload reached the store ({seen:,} of {len(data):,} bytes in a temporary file)")
    pid = server.pid
    server.kill()
    sock.close()
    print(f"  killed server pid {pid} with SIGKILL; exit code {server.process.returncode if server.process else None}")
    debris = sorted(p.name for p in scenes_dir.iterdir() if p.name.startswith(".tmp-"))
    print(f"  left on disk by the crash: {len(debris)} temporary file(s)")

    restarted = Server(data_dir, server.log_path).start()
    client = Client(f"http://127.0.0.1:{restarted.port}")
    listed = sorted(s["id"] for s in client.scenes())
    print(f"  restarted on port {restarted.port}: {len(listed)} scene(s) listed, {len(scenes)} acknowledged before")
    check(listed == sorted(scenes), "every acknowledged scene is listed, and no other")
    names = sorted(p.name for p in scenes_dir.iterdir())
    expected = sorted(n for i in scenes for n in (f"{i}.json", f"{i}.obj"))
    check(
        names == expected,
        f"the store holds exactly the acknowledged scenes' files ({len(names)} files, no temporary file)",
    )
    for scene_id, position in scenes.items():
        status, _, _ = request(restarted.port, "GET", f"/v1/scenes/{scene_id}")
        connection = http.client.HTTPConnection("127.0.0.1", restarted.port, timeout=REQUEST_TIMEOUT_S)
        try:
            connection.request(
                "POST",
                f"/v1/scenes/{scene_id}/scan",
                body=_scan_body(position, seed=4),
                headers={"Content-Type": "application/json"},
            )
            response = connection.getresponse()
            totals = read_frame_stream(response) if response.status == 200 else FrameTotals()
            scan_status = response.status
        finally:
            connection.close()
        check(
            status == 200 and scan_status == 200 and totals.complete and totals.points > 0,
            f"scene {scene_id[:12]}: GET {status}, scan {scan_status}, {totals.points:,} points",
        )
    again = client.upload(data, file_name="half.obj")
    check(again["id"] not in scenes, "the interrupted file uploads whole after the restart, as a new scene")
    return restarted


# --------------------------------------------------------------------------------- run


def run(args: argparse.Namespace) -> int:
    from sensorsim.client import Client

    plan = QUICK if args.quick else FULL
    if args.duration is not None:
        plan = Plan(plan.repeat, plan.poses, plan.concurrent, float(args.duration))
    mesh = Path(args.mesh) if args.mesh else _default_mesh()
    if not mesh.is_file():
        print(f"sensorsim: error: --mesh: no file {mesh.name!r} (give the Delft OBJ with --mesh)", file=sys.stderr)
        return 2
    check = Checks()
    print(
        f"sensorsim bench service{' --quick' if args.quick else ''}: a real server on 127.0.0.1, "
        f"{os.cpu_count()} cores, scene {mesh.name}"
    )
    with tempfile.TemporaryDirectory(prefix="sensorsim-bench-service-") as folder:
        data_dir = Path(folder) / "data"
        log_path = Path(folder) / "server.log"
        server = Server(data_dir, log_path)
        try:
            server.start()
            print(f"server: pid {server.pid}, port {server.port}, one worker, temporary data folder")
            started = time.perf_counter()
            record = Client(f"http://127.0.0.1:{server.port}").upload(mesh)
            upload_s = time.perf_counter() - started
            stats = record["stats"]
            print(
                f"uploaded {mesh.name}: {record['bytes']:,} bytes, {stats['triangles']:,} triangles, "
                f"{upload_s:.2f} s (BVH build {stats['build_seconds']:.2f} s)"
            )
            scene_id = record["id"]
            pose = _street_pose(mesh)
            print(f"sensor pose: {pose[0]:.2f}, {pose[1]:.2f}, {pose[2]:.2f} (RD New, NAP), facing +x")
            sections: list[Callable[[], None]] = [
                lambda: first_byte(server, scene_id, pose, plan, check),
                lambda: memory(server, scene_id, pose, plan, check),
                lambda: concurrency(server, scene_id, pose, plan, check),
                lambda: load(server, scene_id, pose, plan, check),
            ]
            for section in sections:
                section()
                check(server.alive(), "the server is still up")
            server = crash(server, data_dir, {scene_id: pose}, mesh, check)
            check(server.alive(), "the restarted server is up")
        except Exception as error:  # noqa: BLE001 - report and fail, then stop the server
            check(False, f"the benchmark ran to its end ({type(error).__name__}: {error})")
            tail = server.log_tail()
            if tail:
                print("server log (end):\n" + tail)
        finally:
            server.stop()
        problems = _server_problems(log_path)
        print("\nserver log")
        for line in problems[:10]:
            print(f"  {line}")
        check(not problems, f"no 5xx answer or error in the server log ({len(problems)} found)")
    print(f"\n{check.passed} checks passed, {len(check.failed)} failed")
    for what in check.failed:
        print(f"  FAIL  {what}")
    return 1 if check.failed else 0
