"""The optional API key: off by default, required on /v1 when set, never on the probes."""

from __future__ import annotations

import pytest
from api_support import assert_error, make_client, room_obj, upload

from sensorsim.api import Settings, create_app


def test_no_key_configured_means_open(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path))) as client:
        assert client.get("/v1/scenes").status_code == 200
        assert upload(client, room_obj()).status_code == 201


@pytest.fixture()
def locked(tmp_path):
    with make_client(create_app(Settings(data_dir=tmp_path, api_key="s3cret-key"))) as client:
        yield client


def test_key_required_on_v1(locked):
    for method, path in [
        ("get", "/v1/scenes"),
        ("get", "/v1/sensors"),
        ("get", f"/v1/scenes/{'0' * 64}"),
        ("delete", f"/v1/scenes/{'0' * 64}"),
    ]:
        body = assert_error(getattr(locked, method)(path), 401, error="unauthorized", field="X-API-Key")
        assert "s3cret" not in body["detail"]
    assert_error(upload(locked, room_obj()), 401)
    assert_error(locked.get("/v1/scenes", headers={"X-API-Key": "wrong"}), 401)
    assert_error(locked.get("/v1/scenes", headers={"X-API-Key": ""}), 401)


def test_key_checked_before_the_body_is_read(locked, tmp_path):
    assert_error(upload(locked, room_obj()), 401)
    assert list((tmp_path / "scenes").iterdir()) == []


def test_right_key_passes(locked):
    headers = {"X-API-Key": "s3cret-key"}
    assert locked.get("/v1/scenes", headers=headers).status_code == 200
    assert upload(locked, room_obj(), headers=headers).status_code == 201
    assert locked.get("/v1/sensors", headers=headers).status_code == 200


def test_probes_stay_open(locked):
    assert locked.get("/healthz").status_code == 200
    assert locked.get("/readyz").status_code == 200
    assert locked.get("/metrics").status_code == 200


def test_empty_key_setting_means_no_key(tmp_path, monkeypatch):
    monkeypatch.setenv("SENSORSIM_API_KEY", "")
    monkeypatch.setenv("SENSORSIM_DATA_DIR", str(tmp_path))
    settings = Settings()
    assert settings.api_key is None
    with make_client(create_app(settings)) as client:
        assert client.get("/v1/scenes").status_code == 200
