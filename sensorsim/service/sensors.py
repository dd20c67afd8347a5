"""Sensor presets and inline configs for the API, through the sensor layer (``sensorsim.sensors``).

A request may name a preset or give a config inline; it may never name a file on the server:
names are checked against a strict pattern and against the preset list before the sensor layer
(whose ``load_sensor`` also reads paths) sees them.
"""

from __future__ import annotations

import logging
import re

from sensorsim.errors import InvalidInputError, NotFoundError
from sensorsim.sensors import SensorConfig, list_presets, load_sensor
from sensorsim.sensors.sensor_models import sensor_model

log = logging.getLogger("sensorsim.sensors")

PRESET_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]{0,63}$")


def describe(config: SensorConfig) -> dict[str, object]:
    """Summary of a config: type, rays per scan, image shape, scan duration (0 for a sensor whose
    beams all fire at once), and the config itself (JSON)."""
    model = sensor_model(config)
    return {
        "type": model.kind,
        "rays_per_scan": model.ray_count,
        "shape": list(model.shape),
        "scan_duration_s": model.scan_duration_s,
        "config": config.model_dump(mode="json"),
    }


def list_sensors() -> list[dict[str, object]]:
    """Every preset that loads, with its summary (a preset that fails to load is logged and left out)."""
    result = []
    for name in list_presets():
        try:
            config = load_sensor(name)
        except InvalidInputError as error:
            log.warning("preset does not load", extra={"fields": {"preset": name, "error": str(error)}})
            continue
        result.append({"name": name, **describe(config)})
    return result


def preset(name: object, *, field: str = "name") -> SensorConfig:
    """The validated config of preset ``name`` (InvalidInputError for a malformed name,
    NotFoundError for an unknown one)."""
    if not isinstance(name, str) or not PRESET_NAME.match(name):
        raise InvalidInputError(field, f"a preset name is lower-case letters, digits, '_' and '-', got {name!r}")
    names = list_presets()
    if name not in names:
        raise NotFoundError(field, f"unknown sensor preset {name!r} (presets: {', '.join(names) or 'none'})")
    return load_sensor(name)  # parsed once per process (the sensor layer keeps presets)


def resolve(spec: object, *, field: str = "sensor") -> SensorConfig:
    """A validated sensor config from a preset name or an inline mapping; errors name
    ``sensor`` or ``sensor.<key path>``."""
    if isinstance(spec, str):
        return preset(spec, field=field)
    if isinstance(spec, dict):
        try:
            return load_sensor(spec)
        except InvalidInputError as error:
            raise error.under(field) from None
    raise InvalidInputError(field, f"must be a preset name or a config mapping, got {type(spec).__name__}")
