"""Actors over HTTP: POST /v1/scenes/{id}/scan with actors (stored scenes on trajectories)."""

from __future__ import annotations

import io

import numpy as np
import pytest
import trimesh
from api_support import assert_error, decode_frames, make_client, room_obj, upload

from sensorsim.api import Settings, create_app

ROOM = 10.0


def box_obj() -> bytes:
    buffer = io.BytesIO()
    trimesh.creation.box((1.0, 1.0, 1.0)).export(buffer, file_type="obj")
    return buffer.getvalue()


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    app = create_app(Settings(data_dir=tmp_path_factory.mktemp("data")))
    with make_client(app) as client:
        room = upload(client, room_obj(ROOM)).json()["id"]
        box = upload(client, box_obj(), "box.obj").json()["id"]
        yield client, room, box


def _scan(client, room, actors, **body):
    body = {"sensor": "velodyne_vlp16", "pose": {"position": [0.0, 0.0, 0.0]}, "ideal": True, **body}
    return client.post(f"/v1/scenes/{room}/scan", json={**body, "actors": actors})


def test_a_scan_with_a_moving_actor_streams_its_points_with_ids_and_velocities(served):
    # A unit box crossing the room at 5 m/s, 3 m to the sensor's left. Expected: its points carry
    # actor 0, geometry id 1 (the room is 0) and velocity (5, 0, 0), and each lies on the box
    # where it was at its firing time; the header declares the actor fields.
    client, room, box = served
    trajectory = [{"time_s": 0.0, "position": [-0.25, 3.0, 0.0]}, {"time_s": 0.1, "position": [0.25, 3.0, 0.0]}]
    response = _scan(
        client, room, [{"scene": box, "trajectory": trajectory}], fields=["actor_id", "velocity", "geometry_id"],
        frame="world",
    )  # fmt: skip
    assert response.status_code == 200, response.text[:300]
    header, _, clouds, end, problem = decode_frames(response.content)
    assert problem is None and end is not None
    assert header["fields"][-4:] == ["actor_id", "velocity_x", "velocity_y", "velocity_z"]
    (cloud,) = clouds
    on_box = cloud["actor_id"] == 0
    assert on_box.sum() > 20 and np.all(cloud["geometry_id"][on_box] == 1)
    assert np.allclose(cloud["velocity_x"][on_box], 5.0, atol=1e-4)
    centre_x = -0.25 + 5.0 * cloud["time"][on_box].astype(np.float64)
    local = np.column_stack([cloud["x"][on_box] - centre_x, cloud["y"][on_box] - 3.0, cloud["z"][on_box]])
    assert np.abs(np.abs(local).max(axis=1) - 0.5).max() <= 1e-3


@pytest.mark.parametrize(
    ("actor", "field"),
    [
        ({"scene": "0" * 64, "trajectory": [{"position": [0, 3, 0]}]}, "actors[0].scene"),
        ({"scene": "not-an-id", "trajectory": [{"position": [0, 3, 0]}]}, "actors[0].scene"),
        ({"trajectory": [{"position": [0, 3, 0]}]}, "actors[0].scene"),
        ({"scene": "BOX", "trajectory": []}, "actors[0].trajectory"),
        (
            {
                "scene": "BOX",
                "trajectory": [{"time_s": 1.0, "position": [0, 3, 0]}, {"time_s": 0.5, "position": [1, 3, 0]}],
            },
            "actors[0].trajectory[1].time_s",
        ),
        (
            {"scene": "BOX", "trajectory": [{"time_s": 0.0, "position": [0, 3, 0]}, {"position": [1, 3, 0]}]},
            "actors[0].trajectory[1].time_s",
        ),
        (
            {"scene": "BOX", "trajectory": [{"position": [0, 3, 0], "orientation": [0, 0, 0, 0]}]},
            "actors[0].trajectory[0].orientation",
        ),
        ({"scene": "BOX", "trajectory": [{"position": [0, 3, 0]}], "speed": 1}, "actors[0].speed"),
    ],
)
def test_bad_actors_are_refused_with_a_4xx_naming_the_field(served, actor, field):
    client, room, box = served
    if actor.get("scene") == "BOX":
        actor = {**actor, "scene": box}
    response = _scan(client, room, [actor])
    assert 400 <= response.status_code < 500, response.text[:300]
    body = response.json()
    assert body.get("field", "").startswith(field), body


def test_a_trajectory_that_does_not_cover_the_sweep_is_an_error_frame_naming_the_actor(served):
    client, room, box = served
    late = [{"time_s": 5.0, "position": [0, 3, 0]}, {"time_s": 6.0, "position": [1, 3, 0]}]
    response = _scan(client, room, [{"scene": box, "trajectory": late}])
    if response.status_code == 200:
        _, _, _, _, problem = decode_frames(response.content)
        assert problem is not None and problem["field"] == "actors[0].trajectory"
    else:
        assert_error(response, 422, field="actors[0].trajectory")
