"""The viewer in a real browser (headless Chromium, WebGL on SwiftShader) against a live server.

The deep link on the built-in street draws the scan: the page reports the scan's point count
(counted independently through the API), and the screenshot shows the cloud where the API's
points project through the page's camera. The API key is asked for once and kept in the tab's
sessionStorage only; a bad request shows the server's JSON error; a depth image shows the value
of the pixel under the cursor; ``sensorsim view`` shows a local file.
"""

from __future__ import annotations

import io
import json
import math
import os
import re
import subprocess
import sys
import urllib.parse
from pathlib import Path

import numpy as np
import pytest
from api_support import running_server

from sensorsim.client import ApiError, Client

pytestmark = [pytest.mark.browser, pytest.mark.server, pytest.mark.slow]

KEY = "browser-test-key"
SENSOR = "velodyne_vlp16"
POSE = (0.0, -3.0, 1.9, 0.0, 0.0, 0.0, 1.0)
CAMERA = (-22.0, -7.0, 13.0, 10.0, -2.0, 0.0)  # position, then the point looked at (world, m)
BACKGROUND = np.array([0x15, 0x18, 0x1D])
FOV_DEG = 60.0  # the page's PerspectiveCamera


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    with running_server(tmp_path_factory.mktemp("viewer-open") / "data") as server:
        yield server


@pytest.fixture(scope="module")
def locked_server(tmp_path_factory):
    with running_server(tmp_path_factory.mktemp("viewer-key") / "data", env={"SENSORSIM_API_KEY": KEY}) as server:
        yield server


@pytest.fixture(scope="module")
def browser(chromium):
    return chromium()


def deep_link(base: str, **extra: str) -> str:
    query = {"scene": "builtin:street", "sensor": SENSOR, "pose": ",".join(str(v) for v in POSE), **extra}
    return f"{base}/viewer?" + urllib.parse.urlencode(query, safe=",:")


def wait_done(page) -> None:
    page.wait_for_selector('#status[data-state="done"], #status[data-state="error"]', state="attached")
    if page.get_attribute("#status", "data-state") == "error":
        raise AssertionError("the page failed: " + page.inner_text("#error"))


def api_scan(base: str, key: str | None = None) -> np.ndarray:
    client = Client(base, api_key=key)
    scene_id = client._json("POST", "/v1/scenes/builtin/street")["id"]
    return client.scan(scene_id, SENSOR, position=POSE[:3], orientation=POSE[3:], seed=0, frame="world")


def project(points: np.ndarray, width: int, height: int) -> np.ndarray:
    """(N, 2) pixel (column, row) of world points seen by the page's camera (CAMERA, FOV_DEG, z up)."""
    eye, target = np.array(CAMERA[:3]), np.array(CAMERA[3:])
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    d = points - eye
    x, y, z = d @ right, d @ up, d @ forward
    ahead = z > 0.05
    scale = 1.0 / math.tan(math.radians(FOV_DEG) / 2)
    u = (x[ahead] * scale / (z[ahead] * width / height) + 1) / 2 * width
    v = (1 - y[ahead] * scale / z[ahead]) / 2 * height
    inside = (u >= 0) & (u < width) & (v >= 0) & (v < height)
    return np.column_stack([u[inside], v[inside]]).astype(int)


def test_deep_link_on_the_builtin_street_draws_the_scan(server, browser, tmp_path):
    from PIL import Image
    from scipy.ndimage import binary_dilation

    expected = api_scan(server.url)
    page = browser.new_page()
    page.goto(deep_link(server.url, seed="0", camera=",".join(str(v) for v in CAMERA)))
    wait_done(page)
    assert int(page.get_attribute("#point-count", "data-count")) == len(expected) > 10_000
    assert int(page.get_attribute("#point-count", "data-drawn")) == len(expected)  # no decimation
    assert "decimated" not in page.inner_text("#point-count")

    shot = os.environ.get("SENSORSIM_VIEWER_SCREENSHOT")  # the README's picture: mesh, cloud and rays
    page.screenshot(path=shot or str(tmp_path / "viewer.png"))

    # the cloud alone: the mesh and the rays off, then the canvas as the screen shows it
    page.click("#show-mesh")
    page.click("#show-rays")
    page.wait_for_timeout(500)
    pixels = np.asarray(Image.open(io.BytesIO(page.locator("#view").screenshot())).convert("RGB")).astype(int)
    height, width = pixels.shape[:2]
    lit = np.abs(pixels - BACKGROUND).max(axis=2) > 12
    world = np.column_stack([expected[axis].astype(np.float64) for axis in "xyz"])
    where = project(world, width, height)
    assert len(where) > 5_000  # the camera sees much of the cloud
    spots = np.zeros((height, width), dtype=bool)
    spots[where[:, 1], where[:, 0]] = True
    region = binary_dilation(spots, iterations=4)
    assert lit.sum() > 5_000
    # what is lit is the cloud (the sensor's marker aside), and where the cloud is, it is lit
    assert (lit & region).sum() / lit.sum() > 0.95
    assert (binary_dilation(lit, iterations=2) & spots).sum() / spots.sum() > 0.9
    # a wrong camera would not do: the same test against the image flipped fails
    assert (lit[::-1] & region).sum() / lit.sum() < 0.8
    page.close()


def test_beyond_the_limit_the_cloud_is_decimated_and_says_so(server, browser):
    expected = api_scan(server.url)
    rays = 16 * 1800
    page = browser.new_page()
    page.goto(deep_link(server.url, seed="0", max_points="5000"))
    wait_done(page)
    stride = math.ceil(rays / 5000)
    assert int(page.get_attribute("#point-count", "data-count")) == len(expected)
    assert int(page.get_attribute("#point-count", "data-drawn")) == math.ceil(len(expected) / stride)
    assert f"every {stride}th point" in page.inner_text("#point-count")
    page.close()


def test_the_key_is_asked_once_and_kept_in_the_tab_only(locked_server, browser):
    expected = api_scan(locked_server.url, KEY)
    page = browser.new_page()
    page.goto(deep_link(locked_server.url, seed="0"))
    page.wait_for_selector("#key-dialog:not([hidden])")
    page.fill("#key-input", "not-the-key")
    page.click("#key-submit")  # refused by the server: asked again
    page.wait_for_selector('#key-dialog[data-asked="2"]:not([hidden])', state="attached")
    page.fill("#key-input", KEY)
    page.click("#key-submit")
    wait_done(page)
    assert page.get_attribute("#key-dialog", "data-asked") == "2"  # not again for the presets, mesh, scan
    assert int(page.get_attribute("#point-count", "data-count")) == len(expected)
    # the same tab keeps it: a reload asks nothing
    page.reload()
    wait_done(page)
    assert page.get_attribute("#key-dialog", "data-asked") is None
    # nothing outlives the tab: no cookie, no localStorage; a new tab asks again
    state = browser.storage_state()
    assert state["cookies"] == [] and all(not origin.get("localStorage") for origin in state["origins"])
    second = browser.new_page()
    second.goto(deep_link(locked_server.url, seed="0"))
    second.wait_for_selector("#key-dialog:not([hidden])")
    second.close()
    page.close()


def test_without_a_key_nothing_is_asked(server, browser):
    page = browser.new_page()
    page.goto(deep_link(server.url, seed="0"))
    wait_done(page)
    assert page.get_attribute("#key-dialog", "data-asked") is None


@pytest.mark.parametrize(
    ("change", "status", "field"),
    [({"sensor": "no_such_lidar"}, 404, "sensor"), ({"pose": "0,-3,1.9,0,0,0,0"}, 422, "pose.orientation")],
)
def test_a_bad_request_shows_the_servers_json_error(server, browser, change, status, field):
    client = Client(server.url)
    scene_id = client._json("POST", "/v1/scenes/builtin/street")["id"]
    # the same request straight to the API, numbers as the page's JSON has them (0, not 0.0)
    pose = [
        int(v) if re.fullmatch(r"-?\d+", v) else float(v) for v in change.get("pose", "0,-3,1.9,0,0,0,1").split(",")
    ]
    body = {"sensor": change.get("sensor", SENSOR), "pose": {"position": pose[:3], "orientation": pose[3:]}}
    with pytest.raises(ApiError) as caught:
        client._json("POST", f"/v1/scenes/{scene_id}/scan", json.dumps(body).encode(), "application/json")
    page = browser.new_page()
    query = {"scene": "builtin:street", "sensor": SENSOR, "pose": "0,-3,1.9,0,0,0,1", **change}
    page.goto(f"{server.url}/viewer?" + urllib.parse.urlencode(query, safe=",:"))
    page.wait_for_selector('#status[data-state="error"]', state="attached")
    assert page.get_attribute("#error", "data-status") == str(status) == str(caught.value.status)
    assert page.get_attribute("#error", "data-field") == field == caught.value.field
    assert page.inner_text("#error-detail") == caught.value.detail
    page.close()


def test_a_depth_image_shows_the_value_under_the_cursor(server, browser):
    client = Client(server.url)
    scene_id = client._json("POST", "/v1/scenes/builtin/street")["id"]
    depth = client.depth(scene_id, "realsense_d435", position=POSE[:3], orientation=POSE[3:], seed=0)
    page = browser.new_page()
    page.goto(deep_link(server.url, sensor="realsense_d435", seed="0", mode="depth"))
    wait_done(page)
    assert not page.is_hidden("#colorbar")
    assert int(page.get_attribute("#depth-info", "data-valid")) == int(np.isfinite(depth).sum())
    image = page.locator("#depth-image")
    box = image.bounding_box()
    for fx, fy in [(0.3, 0.7), (0.62, 0.55), (0.5, 0.05)]:
        page.mouse.move(box["x"] + fx * box["width"], box["y"] + fy * box["height"])
        readout = page.locator("#depth-readout")
        u, v = int(readout.get_attribute("data-u")), int(readout.get_attribute("data-v"))
        # one screen pixel covers about 1.5 image pixels here (the image is scaled to fit)
        assert abs(u - fx * depth.shape[1]) <= 3 and abs(v - fy * depth.shape[0]) <= 3
        value = depth[v, u]
        shown = float(readout.get_attribute("data-value"))
        assert (math.isnan(shown) and math.isnan(value)) or shown == float(value), (u, v, shown, value)
    page.close()


def _view(path: Path, *extra: str) -> tuple[subprocess.Popen, str]:
    process = subprocess.Popen(
        [sys.executable, "-m", "sensorsim.cli", "view", str(path), "--no-browser", *extra],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=path.parent,
    )
    line = process.stdout.readline()
    found = re.search(r"(http://127\.0\.0\.1:\d+/viewer\?local=1)", line)
    if not found:
        process.kill()
        raise AssertionError(f"sensorsim view printed {line!r}: {process.communicate()[0][-2000:]}")
    return process, found.group(1)


def test_sensorsim_view_shows_a_local_cloud_over_its_scene(server, browser, tmp_path):
    client = Client(server.url)
    scene_id = client._json("POST", "/v1/scenes/builtin/street")["id"]
    path = tmp_path / "scan.pcd"
    path.write_bytes(client.scan_bytes(scene_id, SENSOR, position=POSE[:3], seed=0, format="pcd"))
    count = len(client.scan(scene_id, SENSOR, position=POSE[:3], seed=0))
    process, url = _view(path, "--scene", "builtin:street")
    try:
        page = browser.new_page()
        page.goto(url)
        wait_done(page)
        assert int(page.get_attribute("#point-count", "data-count")) == count
        assert "scan.pcd" in page.inner_text("#local-name")
        assert "20,024 triangles" in page.inner_text("#mesh-note")
        page.close()
    finally:
        process.terminate()
        process.wait(timeout=10)


def _scan_link_of(page, px: str, py: str) -> str:
    """The selector of the page's link once a scan from (px, py, 1.9) has finished."""
    pose = urllib.parse.quote(f"{px},{py},1.9,0,0,0,1", safe="")
    return f'#link[href*="pose={pose}"]'


def test_dragging_the_marker_moves_the_pose_and_scans_again(server, browser):
    page = browser.new_page()
    page.goto(deep_link(server.url, seed="0", camera=",".join(str(v) for v in CAMERA)))
    wait_done(page)
    canvas = page.locator("#view").bounding_box()
    [(u, v)] = project(np.array([POSE[:3]]), int(canvas["width"]), int(canvas["height"])).tolist()
    page.mouse.move(canvas["x"] + u + 0.5, canvas["y"] + v + 0.5)
    page.mouse.down()
    page.mouse.move(canvas["x"] + u + 40, canvas["y"] + v + 25, steps=5)
    page.mouse.up()
    px, py = page.input_value("#px"), page.input_value("#py")
    assert (float(px), float(py)) != (0.0, -3.0) and page.input_value("#pz") == "1.9"
    page.wait_for_selector(_scan_link_of(page, px, py), state="attached")
    wait_done(page)
    client = Client(server.url)
    scene_id = client._json("POST", "/v1/scenes/builtin/street")["id"]
    expected = client.scan(scene_id, SENSOR, position=[float(px), float(py), 1.9], seed=0)
    assert int(page.get_attribute("#point-count", "data-count")) == len(expected)
    page.close()


def test_an_upload_and_an_edited_preset_scan_as_the_api_does(server, browser, tmp_path):
    from api_support import room_obj

    path = tmp_path / "room.obj"
    path.write_bytes(room_obj(12.0))
    client = Client(server.url)
    page = browser.new_page()
    page.goto(f"{server.url}/viewer")
    page.wait_for_selector('#status[data-state="ready"]', state="attached")
    page.set_input_files("#upload", str(path))
    wait_done(page)  # "stored room.obj"
    scene_id = client.upload(path)["id"]  # the same bytes: the same id, already stored
    assert client.scene(scene_id)["name"] == "room.obj"
    assert page.input_value("#scene") == scene_id
    config = client._json("GET", f"/v1/sensors/{SENSOR}")["config"]
    config["range_max_m"] = 14.0  # the room's corners are farther: fewer points than the preset gives
    page.select_option("#sensor", SENSOR)
    page.click("#edit-preset")
    # the page asks the server for the preset first: wait until it has switched to the inline config
    page.wait_for_selector('#sensor option[value="(inline)"]:checked', state="attached")
    assert page.input_value("#sensor") == "(inline)"
    edited = json.loads(page.input_value("#config"))
    assert edited == client._json("GET", f"/v1/sensors/{SENSOR}")["config"]
    edited["range_max_m"] = 14.0
    page.click("details summary")
    page.fill("#config", json.dumps(edited))
    for field, value in zip(("px", "py", "pz"), ("1", "2", "0.5")):
        page.fill(f"#{field}", value)
    page.fill("#seed", "0")
    page.click("#scan")
    page.wait_for_selector('#point-count[data-done="1"]', state="attached")
    wait_done(page)
    expected = client.scan(scene_id, config, position=[1, 2, 0.5], seed=0)
    preset = client.scan(scene_id, SENSOR, position=[1, 2, 0.5], seed=0)
    assert 0 < len(expected) < len(preset)
    assert int(page.get_attribute("#point-count", "data-count")) == len(expected)
    page.close()
