"""Faults of the machine under the service (issue 20): a disk that fills up during an upload."""

from __future__ import annotations

import os
import subprocess

import pytest
from api_support import assert_error, make_client, room_obj, upload

from sensorsim.api import Settings, create_app

#: a tmpfs this small fills with one upload of a few hundred KiB (the first scene takes ~2 KiB)
DISK_BYTES = 256 * 1024


@pytest.fixture()
def small_disk(tmp_path):
    """A tmpfs of DISK_BYTES mounted for the test (root only; CI runs as root and asks for it)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    mounted = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={DISK_BYTES}", "tmpfs", str(disk)], capture_output=True, text=True
    )
    if mounted.returncode != 0:
        if os.environ.get("SENSORSIM_REQUIRE_FAULT_TESTS") == "1":
            pytest.fail(f"cannot mount a tmpfs for the full-disk test: {mounted.stderr.strip()}")
        pytest.skip(f"cannot mount a tmpfs here (root only): {mounted.stderr.strip()}")
    try:
        yield disk
    finally:
        subprocess.run(["umount", str(disk)], check=True)


def test_a_full_disk_during_an_upload_is_507_and_the_store_stays_whole(small_disk):
    app = create_app(Settings(data_dir=small_disk / "data", max_upload_bytes=4 << 20))
    with make_client(app) as client:
        first = upload(client, room_obj())
        assert first.status_code == 201, first.text
        big = b"".join(b"v %d 0 0\n" % i for i in range(60_000))  # ~0.6 MB: more than the disk holds
        assert len(big) > DISK_BYTES
        body = assert_error(upload(client, big, "big.obj"), 507, field="file", error="insufficient_storage")
        assert "not stored" in body["detail"]
        # nothing half-written, every earlier scene intact and served
        scene_id = first.json()["id"]
        assert sorted(os.listdir(small_disk / "data" / "scenes")) == [f"{scene_id}.json", f"{scene_id}.obj"]
        assert [s["id"] for s in client.get("/v1/scenes").json()["scenes"]] == [scene_id]
        assert client.get(f"/v1/scenes/{scene_id}").json()["stats"]["triangles"] == 12
        scan = client.post(
            f"/v1/scenes/{scene_id}/depth", json={"sensor": "realsense_d435", "pose": {"position": [0, 0, 0]}}
        )
        assert scan.status_code == 200, scan.text
        # the space came back with the partial file: a small upload is stored again
        again = upload(client, room_obj(size=5.0))
        assert again.status_code == 201, again.text
