"""What the OpenAPI document cannot say, told to schemathesis's generator.

Two kinds of rule of a request have no JSON Schema form, and generated cases that break them are
left out, in every phase:

- a trajectory's ``time_s`` strictly increase (the schema's description says it);
- a pose's quaternion is a rotation: not (close to) zero, whatever its scale;
- the cross-field rules of an inline sensor config (a maximum range above the minimum, a whole
  number of columns, a scan's ray count under the limit, a firing offset inside its column...):
  the sensor layer's own validator is asked, and a config it refuses is left out;
- weather needs some fog, rain or snow, a LiDAR with a detection model, and noise on (not ideal):
  the scan pipeline's own check is asked.

Every field-level constraint (types, ranges, enums, lengths, required keys) is in the document,
generated from the same pydantic models that validate, and stays checked. The rules left out here
are tested by the service's and the sensor configs' own tests (tests/api, tests/sensors).
"""

from __future__ import annotations

import math
from typing import Any

import schemathesis

from sensorsim.errors import InvalidInputError, NotFoundError
from sensorsim.sensors.config import load_sensor, validate_sensor
from sensorsim.sensors.pose import MIN_QUATERNION_NORM
from sensorsim.sensors.scan import weather_physics
from sensorsim.sensors.sensor_models import sensor_model
from sensorsim.sensors.weather import as_weather


@schemathesis.hook
def filter_case(context: Any, case: Any) -> bool:
    # a case, not a body: the coverage phase builds its cases without the body strategies
    body = case.body
    if not isinstance(body, dict):
        return True
    poses = (
        [body.get("pose"), *(body.get("trajectory") or ())]
        if isinstance(body.get("trajectory"), list)
        else [body.get("pose")]
    )
    return (
        _times_increase(body.get("trajectory"))
        and all(_is_rotation(pose) for pose in poses)
        and _config_rules_hold(body.get("sensor"))
        and _weather_rules_hold(body)
    )


def _times_increase(trajectory: Any) -> bool:
    if not isinstance(trajectory, list):
        return True
    times = [pose.get("time_s") if isinstance(pose, dict) else None for pose in trajectory]
    if not all(isinstance(t, (int, float)) and not isinstance(t, bool) for t in times):
        return True  # a schema violation of its own: let it through
    return all(later > earlier for earlier, later in zip(times, times[1:]))


def _is_rotation(pose: Any) -> bool:
    orientation = pose.get("orientation") if isinstance(pose, dict) else None
    if not (isinstance(orientation, list) and all(isinstance(c, float | int) for c in orientation)):
        return True  # absent (the identity), or a schema violation of its own
    return math.hypot(*orientation) > MIN_QUATERNION_NORM


def _config_rules_hold(sensor: Any) -> bool:
    if not isinstance(sensor, dict):
        return True
    try:
        validate_sensor(sensor)
    except InvalidInputError:
        return False
    return True


def _weather_rules_hold(body: dict) -> bool:
    if not isinstance(body.get("weather"), dict):
        return True
    try:
        weather = as_weather(body["weather"])
        sensor = body.get("sensor")
        config = load_sensor(sensor) if isinstance(sensor, (str, dict)) else None
    except (InvalidInputError, NotFoundError):
        return False
    if config is None:
        return True
    try:
        weather_physics(sensor_model(config), weather, bool(body.get("ideal")))
    except InvalidInputError:
        return False
    return True
