"""Sensor presets and inline configs for the API, through the sensor layer (``sensorsim.sensors``).

A request may name a preset or give a config inline; it may never name a file on the server:
names are checked against a strict pattern and against the preset list before the sensor layer
(whose ``load_sensor`` also reads paths) sees them.
"""

from __future__ import annotations

import logging
import re
from typing import Any

from sensorsim.errors import FeatureUnavailableError, InvalidInputError, NotFoundError

log = logging.getLogger("sensorsim.sensors")

PRESET_NAME = re.compile(r"^[a-z0-9][a-z0-9_-]{0,63}$")


def sensor_layer() -> Any:
    """The ``sensorsim.sensors`` module, or FeatureUnavailableError (501) if it is not installed."""
    try:
        import sensorsim.sensors as layer
    except ImportError as error:
        raise FeatureUnavailableError("sensor", f"the sensor layer is not available in this installation ({error})") from None
    return layer


def preset_names() -> list[str]:
    return list(sensor_layer().list_presets())


def describe(config: Any) -> dict:
    """Summary of a config: type, rays per scan, image shape, and the config itself (JSON)."""
    summary: dict[str, Any] = {"type": getattr(config, "type", type(config).__name__)}
    for key, attribute in (("rays_per_scan", "ray_count"), ("shape", "shape"), ("scan_duration_s", "scan_duration_s")):
        try:
            value = getattr(config, attribute)
        except Exception:  # a property that does not apply to this kind
            continue
        summary[key] = list(value) if isinstance(value, tuple) else value
    summary["config"] = config.model_dump(mode="json")
    return summary


def list_sensors() -> list[dict]:
    """Every preset that loads, with its summary (a preset that fails to load is logged and left out)."""
    layer = sensor_layer()
    result = []
    for name in layer.list_presets():
        try:
            config = layer.load_sensor(name)
        except InvalidInputError as error:
            log.warning("preset does not load", extra={"fields": {"preset": name, "error": str(error)}})
            continue
        result.append({"name": name, **describe(config)})
    return result


def preset(name: Any, *, field: str = "name") -> Any:
    """The validated config of preset ``name`` (InvalidInputError for a malformed name,
    NotFoundError for an unknown one)."""
    layer = sensor_layer()
    if not isinstance(name, str) or not PRESET_NAME.match(name):
        raise InvalidInputError(field, f"a preset name is lower-case letters, digits, '_' and '-', got {name!r}")
    names = layer.list_presets()
    if name not in names:
        raise NotFoundError(field, f"unknown sensor preset {name!r} (presets: {', '.join(names) or 'none'})")
    return layer.load_sensor(name)  # parsed once per process (the sensor layer keeps presets)


def resolve(spec: Any, *, field: str = "sensor") -> Any:
    """A validated sensor config from a preset name or an inline mapping; errors name
    ``sensor`` or ``sensor.<key path>``."""
    if isinstance(spec, str):
        return preset(spec, field=field)
    if isinstance(spec, dict):
        layer = sensor_layer()
        try:
            return layer.load_sensor(spec)
        except InvalidInputError as error:
            inner = error.field
            qualified = inner if inner == field or inner.startswith(field + ".") else f"{field}.{inner}"
            raise InvalidInputError(qualified, error.message) from None
    raise InvalidInputError(field, f"must be a preset name or a config mapping, got {type(spec).__name__}")
