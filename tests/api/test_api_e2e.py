"""End to end against a real ``sensorsim serve`` process on a free loopback port: what was
acknowledged survives restarts and SIGKILL, a half upload leaves nothing, a client that hangs up
stops the work."""

from __future__ import annotations

import json
import os
import signal
import socket
import time

import numpy as np
import pytest
from api_support import ServerProcess, direct_open, room_obj, running_server

from sensorsim.client import ApiError, Client

pytestmark = pytest.mark.server


def requests_answered(url: str) -> dict:
    """{(method, route, status): count} of sensorsim_requests_total."""
    from prometheus_client.parser import text_string_to_metric_families

    with direct_open(url + "/metrics") as response:
        text = response.read().decode()
    counts = {}
    for family in text_string_to_metric_families(text):
        for sample in family.samples:
            if sample.name == "sensorsim_requests_total":
                labels = sample.labels
                counts[(labels["method"], labels["route"], labels["status"])] = sample.value
    return counts


def rays_cast(url: str) -> float:
    with direct_open(url + "/metrics") as response:
        for line in response.read().decode().splitlines():
            if line.startswith("sensorsim_rays_cast_total "):
                return float(line.split()[1])
    return 0.0


@pytest.mark.slow
def test_start_upload_scan_restart_scan(tmp_path):
    data = tmp_path / "data"
    with running_server(data) as server:
        client = Client(server.url)
        assert client.health() == {"status": "ok"}
        scene = client.upload(room_obj(), file_name="room.obj")
        points = client.scan(scene["id"], "velodyne_vlp16", position=[0.0, 0.0, 0.0], seed=3)
        assert points.shape == (16 * 1800,)
        assert {"x", "y", "z", "intensity", "ring", "time"} <= set(points.dtype.names)
        pcd = client.scan_bytes(scene["id"], "velodyne_vlp16", position=[0.0, 0.0, 0.0], format="pcd")
        assert pcd.startswith(b"# .PCD")
        with pytest.raises(ApiError) as raised:
            client.scan("0" * 64, "velodyne_vlp16", position=[0.0, 0.0, 0.0])
        assert raised.value.status == 404 and raised.value.field == "scene_id"
        # depth images take the request's options too: ground truth, or seeded noise
        ideal = client.depth(scene["id"], "realsense_d435", position=np.array([7.0, 0.0, 0.0]), ideal=True)
        np.testing.assert_allclose(ideal, 3.0, rtol=1e-5)  # z-depth to the wall at x = 10
        noisy = [client.depth(scene["id"], "realsense_d435", position=[7.0, 0.0, 0.0], seed=s) for s in (5, 5, 6)]
        assert np.array_equal(noisy[0], noisy[1]) and not np.array_equal(noisy[0], noisy[2])
        assert not np.array_equal(noisy[0], ideal)
    with running_server(data) as server:  # a new process on a new port, same data
        client = Client(server.url)
        assert [s["id"] for s in client.scenes()] == [scene["id"]]
        again = client.scan(scene["id"], "velodyne_vlp16", position=[0.0, 0.0, 0.0], seed=3)
        assert np.array_equal(again, points)  # same scene, same rays, same bits


@pytest.mark.slow
def test_several_workers_serve_and_log(tmp_path):
    data = tmp_path / "data"
    with running_server(data, env={"SENSORSIM_WORKERS": "2"}) as server:
        client = Client(server.url)
        scene = client.upload(room_obj(), file_name="room.obj")
        for _ in range(4):  # new connections, so both workers may take some
            assert client.scan(scene["id"], "velodyne_vlp16", position=[0.0, 0.0, 0.0]).shape == (16 * 1800,)
        deadline = time.monotonic() + 10.0
        while True:  # every request is one JSON line on the server's stderr, whichever worker answered
            lines = [json.loads(line) for line in server.log.read_text().splitlines() if line.startswith("{")]
            logged = [line for line in lines if line.get("message") == "request" and line.get("route") != "/healthz"]
            if len(logged) >= 5 or time.monotonic() > deadline:
                break
            time.sleep(0.2)
        assert [line["status"] for line in logged] == [201, 200, 200, 200, 200], lines[-10:]
        assert {line["route"] for line in logged} == {"/v1/scenes", "/v1/scenes/{scene_id}/scan"}


def _start_upload(port: int, total: int, sent: int) -> socket.socket:
    """An upload whose body is ``total`` bytes long, of which only ``sent`` are sent."""
    boundary = "crashtest"
    head = (f'--{boundary}\r\nContent-Disposition: form-data; name="file"; filename="half.obj"\r\n\r\n').encode()
    tail = f"\r\n--{boundary}--\r\n".encode()
    body_length = len(head) + total + len(tail)
    sock = socket.create_connection(("127.0.0.1", port), timeout=10)
    request = (
        f"POST /v1/scenes HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
        f"Content-Type: multipart/form-data; boundary={boundary}\r\nContent-Length: {body_length}\r\n\r\n"
    ).encode()
    sock.sendall(request + head + (b"v 0 0 0\n" * (sent // 8)))
    return sock


@pytest.mark.slow
def test_sigkill_during_an_upload_leaves_no_half_scene(tmp_path):
    data = tmp_path / "data"
    server = ServerProcess(data).start()
    try:
        client = Client(server.url)
        acknowledged = [client.upload(room_obj(s), file_name=f"room{s}.obj")["id"] for s in (4.0, 8.0)]
        sock = _start_upload(server.port, total=4_000_000, sent=200_000)
        deadline = time.monotonic() + 10
        while not any(n.startswith(".tmp-") for n in os.listdir(data / "scenes")):
            assert time.monotonic() < deadline, "the upload never reached the store"
            time.sleep(0.02)
        os.kill(server.process.pid, signal.SIGKILL)
        server.process.wait(timeout=10)
        sock.close()
    finally:
        server.kill()
    assert any(n.startswith(".tmp-") for n in os.listdir(data / "scenes"))  # the crash left debris

    with running_server(data) as server:
        client = Client(server.url)
        assert sorted(s["id"] for s in client.scenes()) == sorted(acknowledged)
        assert not any(n.startswith(".tmp-") for n in os.listdir(data / "scenes"))
        assert sorted(os.listdir(data / "scenes")) == sorted(
            [f"{i}.obj" for i in acknowledged] + [f"{i}.json" for i in acknowledged]
        )
        for scene_id in acknowledged:
            assert client.scan(scene_id, "velodyne_vlp16", position=[0.0, 0.0, 0.0]).shape == (16 * 1800,)


def test_a_client_that_leaves_before_the_answer_is_no_server_error(tmp_path):
    with running_server(tmp_path / "data") as server:
        scene = Client(server.url).upload(room_obj(), file_name="room.obj")
        # an upload whose body stops half way, then the connection closes
        sock = _start_upload(server.port, total=400_000, sent=40_000)
        time.sleep(0.3)
        sock.close()
        # a whole-file scan (cast before its first byte: about a second for 4.2 M rays) left at once
        camera = {
            "type": "depth_camera",
            "width_px": 2048,
            "height_px": 2048,
            "hfov_deg": 90.0,
            "depth_min_m": 0.1,
            "depth_max_m": 100.0,
        }
        body = json.dumps({"sensor": camera, "pose": {"position": [0, 0, 0]}, "format": "pcd"}).encode()
        sock = socket.create_connection(("127.0.0.1", server.port), timeout=10)
        sock.sendall(
            f"POST /v1/scenes/{scene['id']}/scan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(body)}\r\n\r\n".encode()
            + body
        )
        time.sleep(0.05)
        sock.close()
        scan_route = ("POST", "/v1/scenes/{scene_id}/scan", "499")
        deadline = time.monotonic() + 15.0
        while requests_answered(server.url).get(scan_route) != 1:  # once the block being cast ends
            assert time.monotonic() < deadline, requests_answered(server.url)
            time.sleep(0.2)
        counts = requests_answered(server.url)
        assert counts.get(("POST", "/v1/scenes", "499")) == 1, counts
        assert not [key for key in counts if key[2].startswith("5")], counts
        assert not any(n.startswith(".tmp-") for n in os.listdir(tmp_path / "data" / "scenes"))
        assert Client(server.url).health() == {"status": "ok"}
    logged = [json.loads(line) for line in server.log.read_text().splitlines() if line.startswith("{")]
    assert not [line for line in logged if line["level"] in ("error", "critical")], logged[-5:]


def test_client_that_hangs_up_stops_the_scan(tmp_path):
    with running_server(tmp_path / "data") as server:
        client = Client(server.url)
        scene = client.upload(room_obj(), file_name="room.obj")
        sweeps = 1000  # 28.8 M rays if it ran to the end
        trajectory = [
            {"position": [0.0, 0.0, 0.0], "time_s": 0.0},
            {"position": [0.0, 0.0, 0.0], "time_s": 0.1 * sweeps},
        ]
        body = json.dumps({"sensor": "velodyne_vlp16", "trajectory": trajectory}).encode()
        sock = socket.create_connection(("127.0.0.1", server.port), timeout=10)
        sock.sendall(
            f"POST /v1/scenes/{scene['id']}/scan HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(body)}\r\n\r\n".encode()
            + body
        )
        first = sock.recv(65536)
        assert first.startswith(b"HTTP/1.1 200")
        sock.close()  # hang up after the first bytes
        total = sweeps * 16 * 1800
        previous, deadline = -1.0, time.monotonic() + 10.0
        while time.monotonic() < deadline:  # the block being cast may finish; then nothing more
            time.sleep(0.5)
            settled = rays_cast(server.url)
            if settled == previous:
                break
            previous = settled
        else:
            raise AssertionError(f"the scan went on after the client left ({previous:.0f} of {total} rays)")
        assert settled < 0.2 * total
        assert client.health() == {"status": "ok"}
