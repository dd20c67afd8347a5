"""The job's record of finished files: ``manifest.json`` in each folder a job writes to.

For each file in that folder it holds the file's sha256, size, point count and the frame's key:
a digest of everything that decides the file's bytes (the scene's content, the sensor's config,
the frame's pose or trajectory, index and start, the job's seed and settings, sensorsim's
version). A rerun skips a frame when its file is there, its bytes hash to the recorded sha256
and the recorded key is the frame's key now: an edited job, a changed scene or a truncated file
is scanned again. Only the process that runs the job (the client, on a cluster) writes
manifests, atomically; entries of files that this job does not write are kept. An unreadable
manifest counts as empty: its frames are scanned again and the manifest is rewritten.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np
from pydantic import BaseModel

from sensorsim import __version__
from sensorsim.jobs import storage
from sensorsim.jobs.outputs import Written

if TYPE_CHECKING:  # the model imports the runner, which imports this module
    from sensorsim.jobs.model import Job
    from sensorsim.jobs.runner import Frame

MANIFEST_NAME = "manifest.json"
FORMAT = "sensorsim-job-manifest"
VERSION = 1


def canonical(value: object) -> object:
    """``value`` as JSON-ready data that is equal exactly when the values are: floats by their
    repr, arrays by dtype, shape and a digest of their bytes, objects by their fields or slots."""
    if isinstance(value, BaseModel):
        return canonical(value.model_dump(mode="python"))
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {f.name: canonical(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, np.ndarray):
        array = np.ascontiguousarray(value)
        return [str(array.dtype), list(array.shape), hashlib.sha256(array.tobytes()).hexdigest()]
    if isinstance(value, Mapping):
        return {str(k): canonical(v) for k, v in sorted(value.items(), key=lambda item: str(item[0]))}
    if isinstance(value, (list, tuple)):
        return [canonical(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (bool, int, str)) or value is None:
        return value
    if isinstance(value, np.integer):
        return int(value)
    slots = [name for cls in type(value).__mro__ for name in getattr(cls, "__slots__", ())]
    if slots:
        return {"type": type(value).__name__, **{name: canonical(getattr(value, name)) for name in slots}}
    raise TypeError(f"no canonical form for {type(value).__name__}")


def frame_key(job: Job, frame: Frame, scene_id: str) -> str:
    """The digest of everything that decides ``frame``'s file (``scene_id``: the scene's content digest)."""
    sensor = job.sensors[frame.sensor_index]
    identity = {
        "sensorsim": __version__,
        "scene": scene_id,
        "sensor": canonical(sensor.config),
        "sensor_name": sensor.name,
        "sensor_index": frame.sensor_index,
        "frame": frame.index,
        "start_time_s": repr(frame.start_time_s),
        "motion": canonical(frame.motion),
        "path": frame.path,
        "seed": job.seed,
        "coordinates": job.frame,
        "fields": list(job.fields),
        "ideal": job.ideal,
        "reflectivity": canonical(job.reflectivity),
        "materials": canonical(job.materials),
        "explain": job.explain,
        "weather": canonical(job.weather),
        "layout": None if job.layout is None else job.layout.name,
        "actors": canonical(job.actors),
    }
    return hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()


class Manifests:
    """The manifests of the folders a job writes to: which files are done, and recording new ones."""

    def __init__(self, paths: Iterable[str]):
        self._files: dict[str, dict[str, dict[str, object]]] = {}  # folder -> file name -> entry
        self._changed: set[str] = set()
        for path in paths:
            folder = storage.folder_of(path)
            if folder not in self._files:
                self._files[folder] = _read(storage.join(folder, MANIFEST_NAME))

    def done(self, path: str, key: str) -> Written | None:
        """The recorded file at ``path`` if it is there, complete, and made for the frame ``key``."""
        entry = self._files.get(storage.folder_of(path), {}).get(storage.name_of(path))
        if entry is None or entry.get("frame_key") != key:
            return None
        found = storage.read_digest(path)
        if found is None or found != (entry.get("sha256"), entry.get("size")):
            return None
        points = entry.get("points")
        return Written(path, found[0], found[1], points if isinstance(points, int) else 0)

    def record(self, written: Written, key: str) -> None:
        folder = storage.folder_of(written.path)
        self._files.setdefault(folder, {})[storage.name_of(written.path)] = {
            "sha256": written.sha256,
            "size": written.size,
            "points": written.points,
            "frame_key": key,
        }
        self._changed.add(folder)

    def save(self) -> None:
        """Writes the manifests that changed since the last save (atomically)."""
        for folder in sorted(self._changed):
            document = {"format": FORMAT, "version": VERSION, "files": dict(sorted(self._files[folder].items()))}
            text = json.dumps(document, indent=1) + "\n"
            storage.write_atomic(storage.join(folder, MANIFEST_NAME), text.encode("utf-8"), key="output")
        self._changed.clear()


def _read(path: str) -> dict[str, dict[str, object]]:
    try:
        text = storage.read_text(path)
        document = json.loads(text) if text is not None else None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return {}
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        return {}
    files = document.get("files")
    if not isinstance(files, dict):
        return {}
    return {name: entry for name, entry in files.items() if isinstance(entry, dict)}
