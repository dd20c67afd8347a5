"""Hits to measurements: what a sensor reports for the rays of a BeamSet (the model and its NumPy reference).

``measure`` turns the hits of a BeamSet's rays into a point cloud (the structured array of
:mod:`sensorsim.io.cloud`) with its :class:`~sensorsim.io.cloud.CloudMeta`; ``measure_image``
turns them into a :class:`~sensorsim.io.image.RangeImage` (LiDARs: rows x columns of
``BeamSet.shape``, range along the beam) or a :class:`~sensorsim.io.image.DepthImage` (depth
cameras: z-depth). Both take the hits as ``Scene.cast_rays`` (or ``ReferenceScene.cast_rays``)
returns them, cast with ``t_min = 0`` and ``t_max = beams.range_max_m``, asking only for
``cast_outputs(...)``. The sensor layer never casts: the caller brings the hits.

Which rays. ``index`` (default: every ray, in the BeamSet's row-major order) lists the rays the
hits belong to, ``hits[k]`` being the hit of ray ``index[k]``. Points come out in ``index``'s
order, so a caller that casts a scan block by block, in one fixed order, gets the same points
as one that casts it whole (random draws included, see below).

What each ray reports, in this order (each effect only when the config has it and ``ideal`` is
False; ``ideal=True`` reports the exact geometry):

1. LiDAR: range ``r = t_hit`` (the beams are unit vectors), plus Gaussian noise of
   ``range_noise_sigma_m``, then rounded to a multiple of ``range_resolution_m``.
   Depth camera: z-depth ``z = t_hit * axial_factor`` plus Gaussian noise of standard deviation
   ``axial_noise_c0_m + axial_noise_c1 * z + axial_noise_c2_per_m * z**2`` (z the true depth);
   the point then lies on the ray at ``r = z / axial_factor``.
2. Gate: a LiDAR return is kept when ``range_min_m <= r <= range_max_m``; a depth pixel when
   ``depth_min_m <= z <= depth_max_m``. Outside, it is dropped (a miss). A hit beyond the far
   limit is a miss already: the cast stops at ``range_max_m``. A near object still blocks the
   beam (the cast starts at 0), so nothing behind it is seen.
3. Dropout: each kept return is lost with ``dropout_probability``.

A LiDAR config whose ``physics`` is on measures differently: each beam's footprint is cast as
sub-rays and made into echoes, detected from the laser radar equation and selected by
``return_mode`` (:mod:`sensorsim.sensors.echoes`), which only the scan pipeline
(:mod:`sensorsim.sensors.scan`) does; the functions here refuse such a config unless ``ideal``
(:func:`echo_image` makes the range image of the echoes' returns).
The records are still made here, from the echoes' returns (which carry their own intensity and
return numbers).

Intensity (dimensionless, 0..1), the model of a Lambertian target filling the beam::

    intensity = clip(rho * cos(theta) * (R_ref / max(r, R_ref))**2, 0, 1)

with ``rho`` the reflectivity of the geometry hit, ``theta`` the angle between the beam and the
surface normal (either side of the surface: ``cos = |n . d|``), ``r`` the reported range and
``R_ref = INTENSITY_REFERENCE_RANGE_M``: received power falls as ``1 / r**2`` beyond it, and a
detector is taken as saturated (the range term is 1) nearer than it. Reflectivity: a number for
every geometry, or per geometry id (a mapping ``{id: value}``, optionally with ``"default"``, or a
sequence indexed by id); ``DEFAULT_REFLECTIVITY`` where nothing is given.

Randomness. Every random number comes from the ``numpy.random.Generator`` passed in, and each
ray uses a fixed number of draws whether or not it hit (two uniforms for range noise, made
Gaussian by the Box-Muller transform; one for dropout), so the draws of ray ``index[k]`` depend
only on the generator's state and ``k``: measuring a scan whole or in consecutive blocks with
one generator gives the same numbers. A config with random effects and ``ideal=False`` needs a
generator (``rng=None`` is an error, never a silent fallback). A seed gives the same scan every
time on one machine; on a CPU with other SIMD extensions NumPy may pick other vectorised loops
for ``log1p`` (here) and for the ``tan``/``arctan`` of depth-camera rays, whose results can
differ in the last bit (a 1e-16 relative change, below any range resolution).

Engines. The model runs on the native kernel (``engine="native"``,
:mod:`~sensorsim.sensors.measure_native`, on ``threads`` threads: no Python per point) or on the
NumPy code of this module (``engine="numpy"``), which is its reference: the two give the same
bits. ``"auto"`` (the default) takes the native kernel when the core is built and the hits are
``Scene.cast_rays``'s float32 ones (the float64 ``ReferenceScene``'s go to NumPy). The native
kernel draws a PCG64 generator's numbers itself (the same stream, then moves the generator on as
``random`` would), and leaves to NumPy the two steps whose NumPy loops round unlike libm:
``log1p`` above and the ``arctan2`` of the incidence angle.

Fields. Every cloud has x, y, z, intensity, ring, time; ``fields`` adds optional ones:
``range`` (reported, metres along the beam from the origin it fired from), ``primitive_id`` and
``geometry_id`` (-1 for none), ``return_number`` and ``number_of_returns`` (single return: 1, 1;
with physics on, each beam's points nearest first),
``normal_x/y/z`` (``"normal"`` for all three: the unit geometric normal of the surface hit,
turned to face the sensor, in the cloud's frame) and ``incidence_deg`` (``theta``, 0..90).
x, y, z are float32 in the sensor frame at scan start (REP 103, ``beams.pose``), or float64 in
the world frame (``frame="world"``; float32 would lose centimetres at national-grid coordinates).
``time`` is float32 seconds since scan start. With ``organized=True`` every ray gives a record
(in ``index`` order) and the rays without a return have NaN x, y, z, range, normal and incidence,
intensity 0 and ids -1; otherwise only the returns are kept.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.hits import RayHits
from sensorsim.geometry.ray_rows import rotate_rows_numpy as rotate_rows
from sensorsim.geometry.scene import core_available, thread_count
from sensorsim.io.cloud import FRAMES, OPTIONAL_FIELDS, REQUIRED_FIELDS, CloudMeta, cloud_dtype
from sensorsim.io.image import DepthImage, ImageMeta, RangeImage
from sensorsim.sensors import measure_native
from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.explain import Explanation
from sensorsim.sensors.return_models import Measurement
from sensorsim.sensors.sensor_models import SensorModel, is_sensor_config, sensor_model

#: Reflectivity of a geometry that no mapping names (a mid-grey Lambertian surface).
DEFAULT_REFLECTIVITY = 0.5

#: Range below which the intensity's range term saturates at 1 (see the module docstring), metres.
INTENSITY_REFERENCE_RANGE_M = 10.0

#: Short names a caller may use in ``fields``.
FIELD_ALIASES = {"normal": ("normal_x", "normal_y", "normal_z")}

#: Extra channels an image can have (``fields`` of ``measure_image``).
IMAGE_CHANNELS = (
    "intensity",
    "range",
    "primitive_id",
    "geometry_id",
    "normal_x",
    "normal_y",
    "normal_z",
    "incidence_deg",
)

_NORMAL_FIELDS = ("normal_x", "normal_y", "normal_z")

#: The implementations of the model a caller may choose (see "Engines" above).
ENGINES = ("auto", "native", "numpy")

#: What ``fields`` may be: None, a comma-separated string, or names (see :func:`optional_fields`).
Fields = str | Iterable[str] | None

#: What ``reflectivity`` may be (see :func:`reflectivity_table`); a scan may also name geometries (str keys).
Reflectivity = float | Mapping[int | str, float] | Sequence[float] | np.ndarray | None


# ---------------------------------------------------------------- what to ask for


def optional_fields(
    fields: Any, *, allowed: Sequence[str] = tuple(OPTIONAL_FIELDS), key: str = "fields"
) -> tuple[str, ...]:
    """The optional fields named in ``fields``, in the cloud layout's order.

    fields : None, a comma-separated string, or an iterable of names. Required names (x, y, z,
        intensity, ring, time) are accepted and left out; ``"normal"`` stands for the three normal
        components. Raises InvalidInputError naming ``fields[i]`` for an unknown name.
    """
    if fields is None:
        return ()
    if isinstance(fields, str):
        names = [name.strip() for name in fields.split(",") if name.strip()]
    elif isinstance(fields, Iterable):
        names = list(fields)
    else:
        raise InvalidInputError(key, f"must be a list of field names, got {type(fields).__name__}")
    wanted: set[str] = set()
    for position, name in enumerate(names):
        if not isinstance(name, str):
            raise InvalidInputError(f"{key}[{position}]", f"must be a field name, got {name!r}")
        expanded = FIELD_ALIASES.get(name, (name,))
        for one in expanded:
            if one in REQUIRED_FIELDS and one not in allowed:
                continue  # always in a cloud (and not a channel of an image)
            if one not in allowed:
                known = ", ".join([*allowed, *FIELD_ALIASES])
                raise InvalidInputError(f"{key}[{position}]", f"unknown field {name!r}; known: {known}")
            wanted.add(one)
    return tuple(name for name in allowed if name in wanted)


def cast_outputs(fields: Any = None, reflectivity: Any = None, *, intensity: bool = True) -> list[str]:
    """The ``cast_rays`` outputs a measurement with these ``fields`` and ``reflectivity`` needs.

    ``t_hit`` always; normals for the intensity (``intensity=False`` for an image without an
    intensity channel), the normal fields and the incidence angle; primitive ids for
    ``primitive_id``; geometry ids for ``geometry_id`` and for a per-geometry reflectivity.
    """
    names = set(optional_fields(fields, allowed=(*OPTIONAL_FIELDS, "intensity")))
    wanted = ["t_hit"]
    if intensity or "intensity" in names or names & {*_NORMAL_FIELDS, "incidence_deg"}:
        wanted.append("primitive_normals")
    if "primitive_id" in names:
        wanted.append("primitive_ids")
    _, table = reflectivity_table(reflectivity)
    if "geometry_id" in names or (table is not None and (intensity or "intensity" in names)):
        wanted.append("geometry_ids")
    return wanted


def reflectivity_table(spec: Any) -> tuple[float, np.ndarray | None]:
    """``(default, table)``: the reflectivity of geometry ``g`` is ``table[g]`` if ``g < len(table)``, else ``default``.

    spec : None (``DEFAULT_REFLECTIVITY`` everywhere), a number, a mapping ``{geometry id: value}``
        (with an optional ``"default"`` key), or a sequence indexed by geometry id. Values are
        finite and >= 0: the factor the received power takes, above 1 for a retroreflector's gain
        (what materials resolve to; the intensity is clipped at 1). The CLI, jobs and HTTP take
        albedos in [0, 1] (:func:`sensorsim.sensors.materials.check_albedos`).
    """
    if spec is None:
        return DEFAULT_REFLECTIVITY, None
    if _is_number(spec):
        return _reflectivity_value("reflectivity", spec), None
    if isinstance(spec, Mapping):
        default = _reflectivity_value("reflectivity.default", spec.get("default", DEFAULT_REFLECTIVITY))
        ids: dict[int, float] = {}
        for key, value in spec.items():
            if key == "default":
                continue
            if isinstance(key, bool) or not isinstance(key, (int, np.integer)) or key < 0:
                raise InvalidInputError(
                    f"reflectivity.{key}", "keys are geometry ids (integers >= 0) or 'default' (resolve names first)"
                )
            ids[int(key)] = _reflectivity_value(f"reflectivity.{key}", value)
        if not ids:
            return default, None
        table = np.full(max(ids) + 1, default, dtype=np.float64)
        for key, value in ids.items():
            table[key] = value
        return default, table
    if isinstance(spec, (Sequence, np.ndarray)) and not isinstance(spec, str):
        values = [_reflectivity_value(f"reflectivity[{i}]", v) for i, v in enumerate(spec)]
        return DEFAULT_REFLECTIVITY, np.array(values, dtype=np.float64)
    raise InvalidInputError(
        "reflectivity", f"must be a number, a mapping of geometry ids or a list, got {type(spec).__name__}"
    )


def _is_number(value: Any) -> bool:
    return not isinstance(value, bool) and isinstance(value, (int, float, np.integer, np.floating))


def _reflectivity_value(key: str, value: Any) -> float:
    if not _is_number(value) or not math.isfinite(float(value)) or float(value) < 0.0:
        raise InvalidInputError(key, f"must be a finite number >= 0, got {value!r}")
    return float(value)


# ---------------------------------------------------------------- per-ray returns


@dataclass
class Returns:
    """What each ray of ``index`` reports (arrays of length n, in ``index`` order): the first half
    of a measurement (effects 1-3 of the module docstring), made by :func:`measure_returns`."""

    index: np.ndarray  # (n,) intp rays of the BeamSet
    valid: np.ndarray  # (n,) bool: the ray gives a return
    range_m: np.ndarray  # (n,) float64, reported range (meaningful where valid; inf or NaN elsewhere)
    depth_m: np.ndarray | None  # (n,) float64 z-depth, depth cameras only (same rule)
    pixels: np.ndarray | None = None  # (n,) float32 an image's values (depth or range, NaN without a return), when made
    # With physics on (sensorsim.sensors.echoes), per entry: the echo's intensity and its place
    # among its beam's points; the records take these instead of the thin-beam model's.
    intensity: np.ndarray | None = None  # (n,) float32
    return_number: np.ndarray | None = None  # (n,) uint8, 1 = nearest, 0 without a return
    number_of_returns: np.ndarray | None = None  # (n,) uint8
    # With explain on: why each entry is what it is (sensorsim.sensors.explain)
    explanation: Explanation | None = None

    @property
    def count(self) -> int:
        """The number of returns: the points of these rays' cloud (``organized=False``)."""
        return int(np.count_nonzero(self.valid))


def _thin_beams(model: SensorModel, ideal: bool) -> None:
    """Physics on (and not ideal) needs every beam's sub-rays, which only the scan pipeline casts."""
    measurement = model.measurement
    if not ideal and getattr(measurement, "physics", None) is not None:
        raise InvalidInputError(
            "physics",
            "the sensor's physics is on: its beams' sub-rays are cast and measured by "
            "sensorsim.sensors.scan (ScanPipeline, scan); use it, or ideal=True",
        )


def _model_of(beams: BeamSet, config: Any) -> SensorModel:
    """The model whose measurement applies: of ``config``, default the BeamSet's."""
    config = beams.config if config is None else config
    if not is_sensor_config(config):
        raise InvalidInputError(
            "config", f"must be a sensor config (the BeamSet has none), got {type(config).__name__}"
        )
    model = sensor_model(config)
    if (model.measurement.image_kind == "depth") != (beams.axial_factor is not None):
        raise InvalidInputError(
            "config", "a depth camera config needs a depth camera's BeamSet, and a LiDAR's a LiDAR's"
        )
    return model


def _ray_index(beams: BeamSet, index: Any) -> np.ndarray:
    if index is None:
        return np.arange(beams.ray_count, dtype=np.intp)
    index = np.asarray(index)
    if index.ndim != 1 or (index.size and index.dtype.kind not in "iu"):
        raise InvalidInputError("index", f"must be a 1-D array of ray indices, got {index.dtype}{index.shape}")
    if index.size and (index.min() < 0 or index.max() >= beams.ray_count):
        raise InvalidInputError("index", f"ray indices must lie in 0..{beams.ray_count - 1}")
    return index.astype(np.intp, copy=False)


def _hit_array(hits: Any, name: str, count: int, tail: tuple[int, ...] = ()) -> np.ndarray:
    array = getattr(hits, name, None)
    if array is None:
        raise InvalidInputError(f"hits.{name}", "was not cast; cast with outputs=cast_outputs(fields, reflectivity)")
    array = np.asarray(array)
    array = array.reshape((-1, *tail))
    if array.shape[0] != count:
        raise InvalidInputError(f"hits.{name}", f"holds {array.shape[0]} rays, expected {count} (one per ray of index)")
    return array


def _engine(engine: Any, hits: Any) -> str:
    """ "native" or "numpy": the implementation that measures these hits (see "Engines" above)."""
    if not isinstance(engine, str) or engine not in ENGINES:
        raise InvalidInputError("engine", f"must be one of {', '.join(ENGINES)}, got {engine!r}")
    if engine == "numpy":
        return engine
    fits = core_available() and measure_native.fits(hits)
    if engine == "native" and not fits:
        raise InvalidInputError(
            "engine", "the native kernel needs the built core and float32 hits as Scene.cast_rays gives them"
        )
    return "native" if fits else "numpy"


def _random_effects(measurement: Measurement, ideal: bool, rng: Any) -> tuple[bool, bool]:
    """(noisy, dropout): the random effects that apply; ``rng`` must be a Generator if any does."""
    noisy = bool(not ideal and measurement.noisy)
    dropout = bool(not ideal and measurement.dropout_probability > 0.0)
    if (noisy or dropout) and not isinstance(rng, np.random.Generator):
        effects = " and ".join(n for n, on in (("noise", noisy), ("dropout", dropout)) if on)
        raise InvalidInputError(
            "rng", f"the sensor config has {effects}: pass a numpy.random.Generator (seeded) or ideal=True"
        )
    return noisy, dropout


def _uniforms(measurement: Measurement, ideal: bool, rng: Any, count: int) -> tuple[np.ndarray | None, bool, bool]:
    """(uniform draws (count, columns) or None, noisy, dropout): ``2 * noisy + dropout`` draws per ray."""
    noisy, dropout = _random_effects(measurement, ideal, rng)
    columns = 2 * noisy + dropout
    if columns == 0:
        return None, False, False
    return rng.random((count, columns)), noisy, dropout


def _draws(measurement: Measurement, ideal: bool, rng: Any, count: int) -> tuple[np.ndarray | None, np.ndarray | None]:
    """(standard normals or None, dropout uniforms or None) for ``count`` rays: a fixed number per ray."""
    uniform, noisy, dropout = _uniforms(measurement, ideal, rng, count)
    if uniform is None:
        return None, None
    normal = None
    if noisy:
        # Box-Muller: 1 - u lies in (0, 1], so the logarithm is finite. The cosine is float64 on
        # a contiguous copy (NumPy's vectorised loop wants one). float32's, faster still, is not
        # used: NumPy's vectorised float32 cosine gives other last bits on other CPUs, where its
        # float64 sine and cosine do not (see "Randomness" above for log1p; docs/decisions.md).
        angle = np.multiply(uniform[:, 1], 2.0 * np.pi)
        normal = np.sqrt(-2.0 * np.log1p(-uniform[:, 0]))
        normal *= np.cos(angle, out=angle)
    return normal, (uniform[:, -1] if dropout else None)


def measure_returns(
    beams: BeamSet,
    hits: Any,
    *,
    config: Any = None,
    ideal: bool = False,
    rng: np.random.Generator | None = None,
    index: Any = None,
    threads: int | None = None,
    engine: str = "auto",
) -> Returns:
    """Which rays ``beams[index]`` give a return, and their reported range: the part of
    :func:`measure` that decides how many points there are (and draws every random number).

    :func:`measure_records` then makes the cloud's records without drawing again, so a writer
    can learn a cloud's point count before any record is made (a PCD header declares it).
    Arguments as :func:`measure`."""
    model = _model_of(beams, config)
    _thin_beams(model, bool(ideal))
    index = _ray_index(beams, index)
    engine = _engine(engine, hits)
    return _returns(beams, hits, model.measurement, index, bool(ideal), rng, engine, thread_count(threads))


def _returns(
    beams: BeamSet,
    hits: Any,
    measurement: Measurement,
    index: np.ndarray,
    ideal: bool,
    rng: Any,
    engine: str = "numpy",
    threads: int = 1,
    image: bool = False,
) -> Returns:
    count = index.shape[0]
    m = measurement
    if engine == "native":
        t = _hit_array(hits, "t_hit", count)
        noisy, dropout = _random_effects(m, ideal, rng)
        valid, range_m, depth, pixels = measure_native.returns(
            m, ideal, t, index, beams.axial_factor, rng, noisy, dropout, threads, image
        )
        return Returns(index=index, valid=valid, range_m=range_m, depth_m=depth, pixels=pixels)
    t = _hit_array(hits, "t_hit", count).astype(np.float64)  # a copy; inf on a miss
    normal, dropout_u = _draws(m, ideal, rng, count)
    axial = None if beams.axial_factor is None else beams.axial_factor[index]
    # A miss stays inf (or becomes NaN: inf times a zero draw); both fail the gate.
    with np.errstate(invalid="ignore"):
        valid, range_m, depth = m.gate(t, axial, normal, ideal)
    if dropout_u is not None:
        valid &= dropout_u >= m.dropout_probability
    return Returns(index=index, valid=valid, range_m=range_m, depth_m=depth)


def _intensity(
    returns: Returns, rows: np.ndarray, cosine: np.ndarray, hits: Any, reflectivity: Any, count: int
) -> np.ndarray:
    """Intensity of the records ``rows`` (positions in the returns) that are valid."""
    default, table = reflectivity_table(reflectivity)
    if table is None:
        rho = default
    else:
        geometry = _hit_array(hits, "geometry_ids", count)[rows]
        known = (geometry >= 0) & (geometry < table.shape[0])
        rho = np.where(known, table[np.clip(geometry, 0, table.shape[0] - 1)], default)
    reach = INTENSITY_REFERENCE_RANGE_M / np.maximum(returns.range_m[rows], INTENSITY_REFERENCE_RANGE_M)
    return np.clip(rho * cosine * reach * reach, 0.0, 1.0)


class _Surface:
    """The chosen records' beam directions (world) and, when first asked for, their surface normals,
    cosines and incidence angles."""

    def __init__(
        self,
        beams: BeamSet,
        hits: Any,
        rays: np.ndarray,
        rows: np.ndarray,
        count: int,
        directions: np.ndarray | None = None,
    ):
        self._beams, self._rays = beams, rays
        self._hits, self._rows, self._count = hits, rows, count
        self._directions = directions
        self._normals: np.ndarray | None = None
        self._dot: np.ndarray | None = None

    @property
    def directions(self) -> np.ndarray:
        """(m, 3) float64 world unit beam directions of the records."""
        if self._directions is None:
            self._directions = np.take(self._beams.directions, self._rays, axis=0)
        return self._directions

    def _compute(self) -> None:
        normals = np.take(_hit_array(self._hits, "primitive_normals", self._count, (3,)), self._rows, axis=0)
        d = self.directions
        self._dot = normals[:, 0] * d[:, 0] + normals[:, 1] * d[:, 1] + normals[:, 2] * d[:, 2]
        self._normals = normals  # float32, as cast

    @property
    def cosine(self) -> np.ndarray:
        if self._dot is None:
            self._compute()
        return np.minimum(np.abs(self._dot), 1.0)

    def facing_normals(self) -> np.ndarray:
        """(m, 3) float64 world normals turned toward the sensor (n . d <= 0)."""
        if self._dot is None:
            self._compute()
        normals = self._normals.astype(np.float64)
        return np.where((self._dot > 0.0)[:, None], -normals, normals)

    def incidence_deg(self) -> np.ndarray:
        """atan2(|n x d|, |n . d|): accurate near 0 degrees too, where arccos of a rounded cosine is not."""
        if self._dot is None:
            self._compute()
        across = np.linalg.norm(np.cross(self._normals.astype(np.float64), self.directions), axis=1)
        return np.degrees(np.arctan2(across, np.abs(self._dot)))


# ---------------------------------------------------------------- clouds


def measure(
    beams: BeamSet,
    hits: Any,
    *,
    config: Any = None,
    frame: str = "sensor",
    fields: Any = None,
    ideal: bool = False,
    rng: np.random.Generator | None = None,
    reflectivity: Any = None,
    index: Any = None,
    organized: bool = False,
    scan_start_s: float = 0.0,
    threads: int | None = None,
    engine: str = "auto",
) -> tuple[np.ndarray, CloudMeta]:
    """The point cloud that the rays ``beams[index]`` measure, given their ``hits``: what
    :func:`measure_returns` and then :func:`measure_records` give, with the cloud's metadata.

    beams : the scan's :class:`BeamSet`. hits : a ``RayHits`` with one ray per entry of ``index``
        (at least the outputs ``cast_outputs(fields, reflectivity)``), cast with ``t_min = 0`` and
        ``t_max = beams.range_max_m``.
    config : the sensor config whose effects apply (default ``beams.config``); a LiDAR's or a
        depth camera's (whose cloud holds its valid pixels).
    frame : "sensor" (float32 x, y, z in the body frame at scan start) or "world" (float64).
    fields : optional fields to add (see the module docstring). ideal : no effects at all.
    rng : the generator every random effect draws from (needed when one is configured and not ideal).
    reflectivity : see :func:`reflectivity_table`. index : (n,) ray indices (default: all rays).
    organized : one record per ray, NaN where there is no return. scan_start_s : for the meta.
    threads : the native kernel's threads (default: every core, as ``Scene.cast_rays``).
    engine : "auto", "native" or "numpy" (see "Engines" in the module docstring).
    Returns ``(cloud, meta)``: a structured array in the layout of ``sensorsim.io.cloud``.
    """
    model = _model_of(beams, config)
    _thin_beams(model, bool(ideal))
    _check_frame(frame)
    optional = optional_fields(fields)
    index = _ray_index(beams, index)
    engine = _engine(engine, hits)
    threads = thread_count(threads)
    returns = _returns(beams, hits, model.measurement, index, bool(ideal), rng, engine, threads)
    cloud = _records(beams, hits, returns, optional, frame, organized, reflectivity, None, engine, threads)
    return cloud, cloud_meta(beams, frame=frame, scan_start_s=scan_start_s, config=model.config)


def measure_records(
    beams: BeamSet,
    hits: Any,
    returns: Returns,
    *,
    frame: str = "sensor",
    fields: Any = None,
    organized: bool = False,
    reflectivity: Any = None,
    rays: tuple[np.ndarray, np.ndarray] | None = None,
    threads: int | None = None,
    engine: str = "auto",
) -> np.ndarray:
    """The cloud records of the rays ``returns`` were made for (by :func:`measure_returns`, from
    these ``beams`` and ``hits``): the second half of :func:`measure`, which draws nothing. A
    caller that needs the point count before any record is made (a PCD header declares it)
    makes the returns of every block first and the records later.

    rays : ``(origins, directions)``, the (n, 3) rays of ``returns.index`` in its order, as they
        were cast (a caller that copied them out for the cast saves gathering them again); default:
        from ``beams``. Other arguments as :func:`measure`.
    """
    _check_frame(frame)
    optional = optional_fields(fields)
    if not isinstance(returns, Returns):
        raise InvalidInputError("returns", f"must be what measure_returns gives, got {type(returns).__name__}")
    count = returns.index.shape[0]
    t_hit = getattr(hits, "t_hit", None)
    if t_hit is not None and np.size(t_hit) != count:
        raise InvalidInputError("returns", f"were made for {count} rays; the hits hold {np.size(t_hit)}")
    if rays is not None and any(np.shape(a) != (count, 3) for a in rays):
        raise InvalidInputError("rays", f"must be (origins, directions) of shape ({count}, 3), one ray per return")
    engine = _engine(engine, hits)
    return _records(beams, hits, returns, optional, frame, organized, reflectivity, rays, engine, thread_count(threads))


def cloud_meta(beams: BeamSet, *, frame: str, scan_start_s: float, config: Any = None) -> CloudMeta:
    """The metadata of a cloud of ``beams`` (the sensor's name and its pose at scan start)."""
    pose = beams.pose
    return CloudMeta(
        frame=frame,
        sensor=_model_of(beams, config).name,
        scan_start_s=scan_start_s,
        position=tuple(float(v) for v in pose.position),
        orientation=tuple(float(v) for v in pose.orientation),
    )


def _check_frame(frame: Any) -> None:
    if frame not in FRAMES:
        raise InvalidInputError("frame", f"must be one of {', '.join(FRAMES)}, got {frame!r}")


def _records(
    beams: BeamSet,
    hits: Any,
    returns: Returns,
    optional: tuple[str, ...],
    frame: str,
    organized: bool,
    reflectivity: Any,
    rays: tuple[np.ndarray, np.ndarray] | None,
    engine: str,
    threads: int,
) -> np.ndarray:
    if engine == "native":
        cloud = _native_cloud(beams, hits, returns, optional, frame, organized, reflectivity, rays, threads)
    else:
        cloud = _numpy_cloud(beams, hits, returns, optional, frame, organized, reflectivity, rays)
    if returns.intensity is not None:
        _echo_fields(cloud, returns, organized)
    return cloud


def _echo_fields(cloud: np.ndarray, returns: Returns, organized: bool) -> None:
    """Puts the echoes' intensity and return numbers (physics on) into the records."""
    rows = slice(None) if organized else np.flatnonzero(returns.valid)
    kept = returns.valid[rows]
    for name, values, missing in (
        ("intensity", returns.intensity, 0.0),
        ("return_number", returns.return_number, 0),
        ("number_of_returns", returns.number_of_returns, 0),
    ):
        if values is not None and name in cloud.dtype.names:
            cloud[name] = np.where(kept, values[rows], missing)


def _flat_hits(hits: Any, names: Sequence[str], count: int) -> dict[str, np.ndarray]:
    """The named cast outputs, checked (``_hit_array``) in the order given, flat and C-contiguous."""
    arrays: dict[str, np.ndarray] = {}
    for name in names:
        tail = (3,) if name == "primitive_normals" else ()
        arrays[name] = np.ascontiguousarray(_hit_array(hits, name, count, tail))
    return arrays


def _native_cloud(beams, hits, returns, optional, frame, organized, reflectivity, rays, threads) -> np.ndarray:
    """The cloud of :func:`measure` from the native kernel (the cast outputs checked in the order
    the NumPy path reads them, so a missing one is reported alike)."""
    count = returns.index.shape[0]
    names = ["primitive_normals"]  # the intensity's cosine
    _, table = reflectivity_table(reflectivity)
    if table is not None:
        names.append("geometry_ids")
    names += [
        output
        for field, output in (("primitive_id", "primitive_ids"), ("geometry_id", "geometry_ids"))
        if field in optional
    ]
    arrays = _flat_hits(hits, dict.fromkeys(names), count)
    dtype = cloud_dtype(optional, xyz=np.float64 if frame == "world" else np.float32)
    cloud = np.empty(count if organized else returns.count, dtype=dtype)
    measure_native.cloud_records(
        cloud,
        beams,
        returns,
        arrays,
        reflectivity_table(reflectivity),
        reference_range_m=INTENSITY_REFERENCE_RANGE_M,
        frame=frame,
        organized=organized,
        rays=rays,
        threads=threads,
    )
    if "incidence_deg" in optional:
        rows = np.arange(count) if organized else np.flatnonzero(returns.valid)
        given = None if rays is None else np.take(rays[1], rows, axis=0)
        surface = _Surface(beams, hits, returns.index[rows], rows, count, given)
        incidence = surface.incidence_deg()
        cloud["incidence_deg"] = np.where(returns.valid[rows], incidence, np.nan) if organized else incidence
    return cloud


def _numpy_cloud(beams, hits, returns, optional, frame, organized, reflectivity, rays) -> np.ndarray:
    """The cloud of :func:`measure`, in NumPy: the reference implementation of the model."""
    index = returns.index
    count = index.shape[0]
    rows = np.arange(count) if organized else np.flatnonzero(returns.valid)
    kept = returns.valid[rows]
    chosen = index[rows]
    given = None if rays is None else np.take(rays[1], rows, axis=0)
    surface = _Surface(beams, hits, chosen, rows, count, given)

    pose = beams.pose
    rotation = pose.rotation_matrix
    distance = returns.range_m[rows]
    if organized:
        distance = np.where(kept, distance, np.nan)
    if frame == "sensor" and beams.still:
        # Every ray left pose.position along R d_sensor: in the sensor frame the return is t d_sensor.
        points = np.take(beams.directions_sensor, chosen, axis=0)
        points *= distance[:, None]
    else:
        points = np.take(beams.origins, chosen, axis=0) if rays is None else np.take(rays[0], rows, axis=0)
        points += surface.directions * distance[:, None]
        if frame == "sensor":
            points -= pose.position
            points = rotate_rows(points, rotation)  # R^T (p - position), row by row

    dtype = cloud_dtype(optional, xyz=np.float64 if frame == "world" else np.float32)
    cloud = np.empty(rows.shape[0], dtype=dtype)
    cloud["x"], cloud["y"], cloud["z"] = points[:, 0], points[:, 1], points[:, 2]
    intensity = _intensity(returns, rows, surface.cosine, hits, reflectivity, count)
    cloud["intensity"] = np.where(kept, intensity, 0.0) if organized else intensity
    cloud["ring"] = beams.ring[chosen]
    cloud["time"] = beams.time_s[chosen]
    _fill_optional(
        cloud, optional, kept, organized, distance, surface, hits, rows, count, rotation if frame == "sensor" else None
    )
    return cloud


def _fill_optional(out, names, kept, organized, distance, surface, hits, rows, count, rotation) -> None:
    """Optional fields of the records (``out`` a structured array or a dict of channels)."""

    def put(name, values, missing):
        out[name] = np.where(kept, values, missing) if organized else values

    if "range" in names:
        put("range", distance, np.nan)
    for name, output in (("primitive_id", "primitive_ids"), ("geometry_id", "geometry_ids")):
        if name in names:
            put(name, _hit_array(hits, output, count)[rows], -1)
    for name in ("return_number", "number_of_returns"):
        if name in names:
            put(name, np.ones(rows.shape[0], np.uint8), 0)
    if any(name in names for name in _NORMAL_FIELDS):
        normals = surface.facing_normals()
        if rotation is not None:
            normals = rotate_rows(normals, rotation)
        for axis, name in enumerate(_NORMAL_FIELDS):
            if name in names:
                put(name, normals[:, axis], np.nan)
    if "incidence_deg" in names:
        put("incidence_deg", surface.incidence_deg(), np.nan)


# ---------------------------------------------------------------- images


def measure_image(
    beams: BeamSet,
    hits: Any,
    *,
    config: Any = None,
    fields: Any = None,
    ideal: bool = False,
    rng: np.random.Generator | None = None,
    reflectivity: Any = None,
    index: Any = None,
    scan_start_s: float = 0.0,
    threads: int | None = None,
    engine: str = "auto",
) -> RangeImage | DepthImage:
    """The image the rays measure: a DepthImage (z-depth) for a depth camera, a RangeImage for a LiDAR.

    The image has ``beams.shape`` (rows x columns: a spinning LiDAR's row 0 is its highest channel;
    a camera's row 0 the top of the picture); NaN where a pixel gives no return (a miss, gated out
    or dropped) and for rays not in ``index``. ``fields`` names extra channels from
    ``IMAGE_CHANNELS`` (``"normal"`` for the three normal components, in the sensor frame at scan
    start); they hold NaN (ids: -1, intensity: 0) where the image does. Other arguments as :func:`measure`;
    the same rays with the same generator state give the same numbers as ``measure``.
    """
    model = _model_of(beams, config)
    _thin_beams(model, bool(ideal))
    measurement = model.measurement
    channels_wanted = optional_fields(fields, allowed=IMAGE_CHANNELS)
    in_order = index is None  # every ray in BeamSet order: the kernel can write the image in place
    index = _ray_index(beams, index)
    engine = _engine(engine, hits)
    threads = thread_count(threads)
    returns = _returns(beams, hits, measurement, index, bool(ideal), rng, engine, threads, image=True)
    depth = measurement.image_kind == "depth"
    if engine == "native":
        image, channels = _native_image(beams, hits, depth, returns, channels_wanted, reflectivity, in_order, threads)
    else:
        image, channels = _numpy_image(beams, hits, depth, returns, channels_wanted, reflectivity)
    return _image_of(model, beams, image, channels, scan_start_s)


def echo_image(
    beams: BeamSet,
    hits: Any,
    returns: Returns,
    reports: int,
    *,
    config: Any = None,
    fields: Any = None,
    reflectivity: Any = None,
    scan_start_s: float = 0.0,
) -> RangeImage:
    """The range image of a LiDAR measured with physics on (:mod:`sensorsim.sensors.echoes`):
    ``returns`` and ``hits`` hold ``reports`` entries per beam (a beam's points nearest first),
    and each pixel is its beam's first entry, the nearest point it reported (in a dual mode the
    second point is in the cloud only). The intensity channel is the echo's; other channels as
    :func:`measure_image`."""
    model = _model_of(beams, config)
    channels_wanted = optional_fields(fields, allowed=IMAGE_CHANNELS)
    rows = np.arange(0, returns.index.shape[0], reports)
    first = Returns(index=returns.index[rows], valid=returns.valid[rows], range_m=returns.range_m[rows], depth_m=None)

    def take(array: Any) -> Any:
        return None if array is None else np.asarray(array)[rows]

    first_hits = RayHits(
        t_hit=take(hits.t_hit),
        primitive_ids=take(hits.primitive_ids),
        geometry_ids=take(hits.geometry_ids),
        primitive_normals=take(hits.primitive_normals),
    )
    image, channels = _numpy_image(beams, first_hits, False, first, channels_wanted, reflectivity)
    if "intensity" in channels and returns.intensity is not None:
        values = np.zeros(beams.ray_count, dtype=np.float32)
        values[first.index] = np.where(first.valid, returns.intensity[rows], 0.0)
        channels["intensity"] = values.reshape(beams.shape)
    result = _image_of(model, beams, image, channels, scan_start_s)
    assert isinstance(result, RangeImage)
    return result


def _image_of(
    model: SensorModel, beams: BeamSet, image: np.ndarray, channels: dict[str, np.ndarray], scan_start_s: float
) -> RangeImage | DepthImage:
    """The image of ``model`` from its values (R,) and channels, with its metadata."""
    measurement = model.measurement
    depth = measurement.image_kind == "depth"
    shape = beams.shape
    pose = beams.pose
    common = dict(
        sensor=model.name,
        scan_start_s=scan_start_s,
        position=tuple(float(v) for v in pose.position),
        orientation=tuple(float(v) for v in pose.orientation),
    )
    meta = ImageMeta(kind=measurement.image_kind, intrinsics=measurement.intrinsics, **common)
    return (DepthImage if depth else RangeImage)(image.reshape(shape), meta, channels)


def _channel_fill(name: str) -> tuple[Any, Any]:
    """(dtype, value where there is no return) of an image channel."""
    if name in ("primitive_id", "geometry_id"):
        return np.int32, -1
    return np.float32, (0.0 if name == "intensity" else np.nan)


def _native_image(beams, hits, depth, returns, channels_wanted, reflectivity, in_order, threads):
    """The image and channels of :func:`measure_image` from the native kernel: written in place
    when the rays come in BeamSet order, else per ray and then put where ``index`` says (as the
    NumPy path does, so a repeated index ends the same way)."""
    index = returns.index
    count = index.shape[0]
    names = []
    table_spec = (DEFAULT_REFLECTIVITY, None)
    if "intensity" in channels_wanted:
        names.append("primitive_normals")
        table_spec = reflectivity_table(reflectivity)
        if table_spec[1] is not None:
            names.append("geometry_ids")
    names += [
        output
        for field, output in (("primitive_id", "primitive_ids"), ("geometry_id", "geometry_ids"))
        if field in channels_wanted
    ]
    if any(name in channels_wanted for name in (*_NORMAL_FIELDS, "incidence_deg")):
        names.append("primitive_normals")
    arrays = _flat_hits(hits, dict.fromkeys(names), count)
    source = returns.depth_m if depth else returns.range_m
    per_ray = {name: np.empty(count, dtype=_channel_fill(name)[0]) for name in channels_wanted}
    values = returns.pixels
    if channels_wanted or values is None:  # the returns kernel made the values alone
        values = np.empty(count, dtype=np.float32)
        measure_native.image_pixels(
            values,
            per_ray,
            beams,
            returns,
            arrays,
            table_spec,
            reference_range_m=INTENSITY_REFERENCE_RANGE_M,
            source=source,
            threads=threads,
        )
    if "incidence_deg" in channels_wanted:
        rows = np.arange(count)
        incidence = _Surface(beams, hits, index, rows, count).incidence_deg()
        per_ray["incidence_deg"][:] = np.where(returns.valid, incidence, np.nan)
    if in_order:
        return values, {name: per_ray[name].reshape(beams.shape) for name in channels_wanted}
    return _placed(beams, index, values, per_ray, channels_wanted)


def _placed(
    beams: BeamSet, index: np.ndarray, values: np.ndarray, per_ray: Mapping[str, np.ndarray], names: Sequence[str]
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The image (R,) float32 and its channels (``beams.shape`` each) with ray ``index[k]``'s
    values from entry k, and no return (NaN, 0 or -1 as ``_channel_fill`` says) for rays not in
    ``index``; a repeated index ends with its last entry."""
    image = np.full(beams.ray_count, np.nan, dtype=np.float32)
    image[index] = values
    channels = {}
    for name in names:
        dtype, missing = _channel_fill(name)
        full = np.full(beams.ray_count, missing, dtype=dtype)
        full[index] = per_ray[name]
        channels[name] = full.reshape(beams.shape)
    return image, channels


def _numpy_image(beams, hits, depth, returns, channels_wanted, reflectivity):
    """The image and channels of :func:`measure_image`, in NumPy: the reference implementation."""
    index = returns.index
    count = index.shape[0]
    rows = np.arange(count)
    kept = returns.valid
    surface = _Surface(beams, hits, index, rows, count)
    values = returns.depth_m if depth else returns.range_m
    per_ray: dict[str, np.ndarray] = {}
    if "intensity" in channels_wanted:
        with np.errstate(invalid="ignore"):
            intensity = _intensity(returns, rows, surface.cosine, hits, reflectivity, count)
        per_ray["intensity"] = np.where(kept, intensity, 0.0)
    distance = np.where(kept, returns.range_m, np.nan)
    _fill_optional(
        per_ray, channels_wanted, kept, True, distance, surface, hits, rows, count, beams.pose.rotation_matrix
    )
    return _placed(beams, index, np.where(kept, values, np.nan), per_ray, channels_wanted)
