"""Sub-ray hits to echoes to the returns a LiDAR reports: the measurement with physics on.

For each beam, its N sub-rays' hits (cast adjacent, beam-major: :mod:`~sensorsim.sensors.footprint`)
are measured in these steps (physics note 1.6 and 2.2):

1. Sub-ray power ``p_i = w_i * rho_i * |cos theta_i| / R_i**2 * exp(-2 alpha R_i)`` (``w_i`` the
   sub-ray's share of the footprint's energy, ``rho_i`` the reflectivity of the geometry hit);
   a sub-ray whose hit lies outside ``range_min_m .. range_max_m`` gives nothing. With materials
   (a :class:`~sensorsim.sensors.materials.SurfaceTable`) ``rho_i`` is the material's at the
   sensor's wavelength, per face where the file gives per-face values, a retroreflector's gain
   for a retroreflector, and ``|cos theta_i|`` becomes the Phong factor of a specular material.
2. Echoes: the hits sorted by range and grouped greedily, each echo taking every hit within
   ``echo_separation_m`` of its nearest one. An echo's range is the power-weighted mean of its
   hits' ranges (two surfaces closer than the separation make one mixed echo between them), its
   power their sum, its surface (normal, ids) its strongest hit's.
3. Detection: the ``MAX_ECHOES`` strongest echoes each detected with ``P_d = Phi(SNR - k)``
   (:mod:`~sensorsim.sensors.detection`; every echo when the config has no detection model).
4. Selection (``return_mode``) among the detected echoes: ``strongest``, ``first`` (nearest),
   ``last`` (farthest), or ``dual``, the sensor's own: ``strongest_last`` (Velodyne) and
   ``last_strongest`` (Hesai) report the strongest and the last echo, and the second strongest
   when the strongest is the last (VLP-16 manual section 9, Hesai QT128 manual); ``strongest_second``
   (Ouster) the two strongest. A beam with one detected echo gives one point (the Velodyne packet
   repeats it in both blocks; the cloud holds it once).
5. Each reported echo: range noise of sigma ``RangeSigma(SNR)`` (or the config's
   ``range_noise_sigma_m``), quantised to ``range_resolution_m``, gated to ``range_min_m ..
   range_max_m``, lost with ``dropout_probability``. The point lies on the beam's axis at that
   range (as HELIOS++ places it).

A beam's reported points come in range order: ``return_number`` 1 is the nearest (as LAS), and
``number_of_returns`` counts them. An organized cloud has K records per beam (K = 2 in a dual
mode, else 1), the missing ones NaN as a miss is. Intensity is the echo's range-compensated signal,
``min(1, P * R**2 * exp(2 alpha R))``: ``rho * cos(theta)`` times the share of the footprint that
hit (Velodyne's calibrated 0-100 % diffuse scale over 100; a retroreflector, rho > 1, saturates at 1).

Randomness: every beam draws the same number of uniforms, hit or not, in its order:
``MAX_ECHOES`` slots (fewer with fewer sub-rays) x (one for detection when there is a model, two
for the noise's Box-Muller when there is noise, one for dropout when there is dropout), so a
scan measured whole or block by block gives the same points.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.hits import RayHits
from sensorsim.sensors.explain import Explanation, Reason
from sensorsim.sensors.lidar_physics import LidarPhysics
from sensorsim.sensors.materials import SurfaceTable, brdf_factor
from sensorsim.sensors.measure import Returns, reflectivity_table
from sensorsim.sensors.return_models import RangeReturns


def subray_outputs(fields: tuple[str, ...], reflectivity: Any, surfaces: SurfaceTable | None = None) -> list[str]:
    """The cast outputs the echoes need: ranges and normals always (the power's cosine), geometry
    ids for a per-geometry reflectivity, materials or the field, primitive ids for the field and
    for per-face values."""
    wanted = ["t_hit", "primitive_normals"]
    _, table = reflectivity_table(reflectivity)
    if table is not None or surfaces is not None or "geometry_id" in fields:
        wanted.append("geometry_ids")
    if "primitive_id" in fields or (surfaces is not None and surfaces.needs_primitives):
        wanted.append("primitive_ids")
    return wanted


def _surface_factor(
    hits: RayHits, shape: tuple[int, int], cosine: np.ndarray, reflectivity: Any, surfaces: SurfaceTable | None
) -> tuple[np.ndarray, np.ndarray | float]:
    """``(factor, rho)``: (n, N) ``rho_i * cos theta_i`` (or its Phong form) of every sub-ray's
    hit, and ``rho_i`` (a number when it is one for all)."""
    if surfaces is not None:
        geometry = np.asarray(hits.geometry_ids).reshape(shape)
        primitive = None if hits.primitive_ids is None else np.asarray(hits.primitive_ids).reshape(shape)
        rho, _, fraction, exponent = surfaces.lookup(geometry, primitive)
        if surfaces.specular:
            return rho * brdf_factor(cosine, fraction, exponent), rho
        return rho * cosine, rho
    default, table = reflectivity_table(reflectivity)
    if table is None:
        return default * cosine, default
    geometry = np.asarray(hits.geometry_ids).reshape(shape)
    known = (geometry >= 0) & (geometry < table.shape[0])
    rho = np.where(known, table[np.clip(geometry, 0, table.shape[0] - 1)], default)
    return rho * cosine, rho


def _grouped(t: np.ndarray, power: np.ndarray, separation: float) -> tuple[np.ndarray, ...]:
    """Echoes of each beam (row): ``(exists, power, range, strongest sub-ray)``, each (n, N), echo
    ``g`` of a beam its g-th from the near end. ``t`` (n, N) is inf where a sub-ray gives nothing."""
    n, count = t.shape
    if count == 1:  # the beam's axis alone: an echo wherever it hit
        exists = np.isfinite(t)
        return exists, power, t, np.zeros((n, 1), dtype=np.intp)
    order = np.argsort(t, axis=1, kind="stable")
    ts = np.take_along_axis(t, order, axis=1)
    ps = np.take_along_axis(power, order, axis=1)
    # echo number of each sorted hit, one sub-ray position at a time over every beam (columns
    # made contiguous): a hit starts a new echo more than the separation beyond the echo's first
    columns = np.ascontiguousarray(ts.T)
    group = np.zeros((count, n), dtype=np.intp)
    start = columns[0].copy()
    current = np.zeros(n, dtype=np.intp)
    with np.errstate(invalid="ignore"):
        for j in range(1, count):
            new = columns[j] - start > separation  # False for inf - inf: the misses are one trailing group
            current += new
            np.copyto(start, columns[j], where=new)
            group[j] = current
    # Each beam's echoes are runs of consecutive entries of the row-major (n, N) arrays, as are
    # the beams: one reduceat per quantity over the runs.
    flat = (np.arange(n, dtype=np.intp)[:, None] * count + group.T).reshape(-1)
    size = flat.shape[0]
    starts = np.flatnonzero(np.concatenate(([True], flat[1:] != flat[:-1])))
    hit = np.isfinite(ts).reshape(-1)
    ranges = np.where(hit, ts.reshape(-1), 0.0)
    powers = ps.reshape(-1)
    members = np.add.reduceat(hit.astype(np.intp), starts)
    total = np.add.reduceat(powers, starts)
    weighted = np.add.reduceat(powers * ranges, starts)
    plain = np.add.reduceat(ranges, starts)
    peak = np.maximum.reduceat(powers, starts)
    lengths = np.diff(np.append(starts, size))
    first_peak = np.minimum.reduceat(np.where(powers == np.repeat(peak, lengths), np.arange(size), size), starts)
    row, echo = np.divmod(flat[starts], count)
    exists = np.zeros((n, count), dtype=bool)
    exists[row, echo] = members > 0
    echo_power = np.zeros((n, count))
    echo_power[row, echo] = total
    echo_range = np.full((n, count), np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        echo_range[row, echo] = np.where(members > 0, np.where(total > 0.0, weighted / total, plain / members), np.inf)
    strongest = np.zeros((n, count), dtype=np.intp)
    strongest[row, echo] = order.reshape(-1)[first_peak]  # the strongest hit of the echo (the nearest of equals)
    return exists, echo_power, echo_range, strongest


def _second(detected: np.ndarray) -> np.ndarray:
    """(n,) the second detected slot of each row (slots are strongest first), -1 if none."""
    rank = np.cumsum(detected, axis=1)
    second = (rank == 2) & detected
    return np.where(second.any(axis=1), np.argmax(second, axis=1), -1)


def _selected(physics: LidarPhysics, detected: np.ndarray, echo_range: np.ndarray) -> np.ndarray:
    """(n, K) candidate slot each reported point comes from (-1: none), per ``return_mode``."""
    n = detected.shape[0]
    any_detected = detected.any(axis=1)
    strongest = np.where(any_detected, np.argmax(detected, axis=1), -1)  # slots are strongest first
    near = np.where(any_detected, np.argmin(np.where(detected, echo_range, np.inf), axis=1), -1)
    far = np.where(any_detected, np.argmax(np.where(detected, echo_range, -np.inf), axis=1), -1)
    mode = physics.return_mode
    if mode == "strongest":
        return strongest[:, None]
    if mode == "first":
        return near[:, None]
    if mode == "last":
        return far[:, None]
    second = _second(detected)
    if physics.dual == "strongest_second":
        return np.stack([strongest, second], axis=1)
    other = np.where(far == strongest, second, far)  # strongest_last, last_strongest: the same pair
    out = np.stack([strongest, other], axis=1)
    out[~any_detected] = -1
    return out.reshape(n, 2)


def echo_returns(
    measurement: RangeReturns,
    physics: LidarPhysics,
    index: np.ndarray,
    hits: RayHits,
    subray_directions: np.ndarray,
    reflectivity: Any,
    rng: np.random.Generator | None,
    surfaces: SurfaceTable | None = None,
    explain: bool = False,
) -> tuple[RayHits, Returns]:
    """The returns of the beams ``index`` (n) from their sub-rays' ``hits`` (n * N, beam-major, cast
    along ``subray_directions``), as ``(hits, returns)`` with one entry per reportable point
    (n * K, K = ``physics.reports``, beam-major): ``returns.index`` repeats each beam K times and
    ``hits`` holds each point's range (t_hit), surface normal and ids, as
    :func:`~sensorsim.sensors.measure.measure_records` takes them. See the module docstring."""
    n = index.shape[0]
    count = physics.subrays
    t = np.asarray(hits.t_hit, dtype=np.float64).reshape(n, count).copy()
    cast_t = t.copy() if explain else t  # the hits before the gate, for the explanation
    normals = np.asarray(hits.primitive_normals).reshape(n, count, 3)
    directions = subray_directions.reshape(n, count, 3)
    cosine = np.minimum(np.abs(np.einsum("nij,nij->ni", normals.astype(np.float64), directions)), 1.0)
    factor, rho = _surface_factor(hits, (n, count), cosine, reflectivity, surfaces)
    usable = np.isfinite(t) & (t >= measurement.range_min_m) & (t <= measurement.range_max_m)
    t[~usable] = np.inf
    alpha = physics.extinction_per_m
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        power = np.where(usable, physics.weights[None, :] * factor / (t * t) * np.exp(-2.0 * alpha * t), 0.0)
    exists, echo_power, echo_range, strongest_hit = _grouped(t, power, physics.echo_separation_m)

    # the strongest echoes, strongest first (the nearest of equals), as the candidate slots
    slots = physics.candidates
    key = np.where(exists, echo_power, -np.inf)
    pick = np.argsort(-key, axis=1, kind="stable")[:, :slots]
    c_exists = np.take_along_axis(exists, pick, axis=1)
    c_power = np.take_along_axis(echo_power, pick, axis=1)
    c_range = np.take_along_axis(echo_range, pick, axis=1)
    c_hit = np.take_along_axis(strongest_hit, pick, axis=1)

    detection = physics.detection
    noisy = physics.sigma is not None or measurement.noise_sigma_m > 0.0
    dropout = measurement.dropout_probability > 0.0
    per_slot = int(detection is not None) + 2 * int(noisy) + int(dropout)
    if per_slot and not isinstance(rng, np.random.Generator):
        raise InvalidInputError(
            "rng", "the sensor's physics draws random numbers: pass a numpy.random.Generator (seeded) or ideal=True"
        )
    uniform = rng.random((n, slots, per_slot)) if per_slot and rng is not None else np.zeros((n, slots, 0))
    column = 0
    snr = None
    detected = c_exists
    if detection is not None:
        snr = detection.snr(c_power)
        chance = np.zeros(snr.shape)
        chance[c_exists] = detection.probability(snr[c_exists])  # Phi only where there is an echo
        detected = c_exists & (uniform[:, :, column] < chance)
        column += 1

    chosen = _selected(physics, detected, c_range)  # (n, K) slots
    reports = chosen.shape[1]
    some = chosen >= 0
    slot = np.where(some, chosen, 0)
    line = np.arange(n)[:, None]
    range_m = np.where(some, c_range[line, slot], np.inf)
    if noisy:
        if physics.sigma is not None and snr is not None:
            sigma = physics.sigma(snr[line, slot])
        else:
            sigma = np.full(range_m.shape, measurement.noise_sigma_m)
        u0 = uniform[:, :, column][line, slot]
        u1 = uniform[:, :, column + 1][line, slot]
        column += 2
        normal = np.sqrt(-2.0 * np.log1p(-u0)) * np.cos(2.0 * np.pi * u1)  # Box-Muller, as measure draws it
        with np.errstate(invalid="ignore"):
            range_m = range_m + sigma * normal
    if measurement.resolution_m > 0.0:
        step = measurement.resolution_m
        with np.errstate(invalid="ignore"):
            range_m = np.round(range_m / step) * step
    with np.errstate(invalid="ignore"):
        valid = some & (range_m >= measurement.range_min_m) & (range_m <= measurement.range_max_m)
    gated = valid
    if dropout:
        valid = valid & (uniform[:, :, column][line, slot] >= measurement.dropout_probability)
    explanation = None
    if explain:
        explanation = _explanation(
            measurement, cast_t, t, c_exists, detected, c_range, c_hit, snr, rho, some, gated, valid, slot
        )
        if noisy:
            explanation.sigma_m = np.where(some, sigma, np.nan)

    # a beam's points in range order, the valid ones first
    sort_key = np.where(valid, range_m, np.inf)
    order = np.argsort(sort_key, axis=1, kind="stable")
    valid = np.take_along_axis(valid, order, axis=1)
    range_m = np.take_along_axis(range_m, order, axis=1)
    slot = np.take_along_axis(slot, order, axis=1)
    if explanation is not None:
        for name in ("reason", "range_true", "sigma_m", "snr", "surface_reflectivity"):
            setattr(explanation, name, np.take_along_axis(getattr(explanation, name), order, axis=1).reshape(-1))
    number = np.cumsum(valid, axis=1).astype(np.uint8)
    total = np.repeat(number[:, -1:], reports, axis=1)

    noiseless = c_range[line, slot]
    with np.errstate(invalid="ignore", over="ignore"):
        intensity = np.clip(c_power[line, slot] * noiseless * noiseless * np.exp(2.0 * alpha * noiseless), 0.0, 1.0)
    sub = (np.arange(n)[:, None] * count + c_hit[line, slot]).reshape(-1)  # the sub-ray standing for each point

    def take(array: np.ndarray | None, missing: Any) -> np.ndarray | None:
        if array is None:
            return None
        values = np.asarray(array).reshape(n * count, *np.shape(array)[1:])[sub]
        return np.where(valid.reshape((-1,) + (1,) * (values.ndim - 1)), values, missing).astype(values.dtype)

    flat_valid = valid.reshape(-1)
    point_hits = RayHits(
        t_hit=np.where(flat_valid, range_m.reshape(-1), np.inf).astype(np.float32),
        primitive_ids=take(hits.primitive_ids, -1),
        geometry_ids=take(hits.geometry_ids, -1),
        primitive_normals=take(hits.primitive_normals, 0.0),
    )
    returns = Returns(
        index=np.repeat(index, reports),
        valid=flat_valid,
        range_m=range_m.reshape(-1),
        depth_m=None,
        intensity=intensity.reshape(-1).astype(np.float32),
        return_number=np.where(valid, number, 0).reshape(-1).astype(np.uint8),
        number_of_returns=np.where(valid, total, 0).reshape(-1).astype(np.uint8),
        explanation=explanation,
    )
    return point_hits, returns


def _explanation(
    measurement: RangeReturns,
    cast_t: np.ndarray,
    t: np.ndarray,
    c_exists: np.ndarray,
    detected: np.ndarray,
    c_range: np.ndarray,
    c_hit: np.ndarray,
    snr: np.ndarray | None,
    rho: np.ndarray | float,
    some: np.ndarray,
    gated: np.ndarray,
    valid: np.ndarray,
    slot: np.ndarray,
) -> Explanation:
    """(n, K) reasons and figures of each reported entry (see :mod:`sensorsim.sensors.explain`);
    ``t`` is inf where a sub-ray's hit is not usable (outside the gate), ``cast_t`` as cast."""
    n, reports = some.shape
    line = np.arange(n)[:, None]
    beam_hit = np.asarray(np.isfinite(cast_t).any(axis=1))[:, None]
    beam_usable = np.asarray(np.isfinite(t).any(axis=1))[:, None]
    beam_echo = np.asarray(c_exists.any(axis=1))[:, None]
    beam_detected = np.asarray(detected.any(axis=1))[:, None]
    reason = np.full((n, reports), Reason.NO_FURTHER_ECHO, dtype=np.uint8)
    reason[some & valid] = Reason.RETURN
    reason[some & gated & ~valid] = Reason.DROPOUT
    reason[some & ~gated] = Reason.OUT_OF_RANGE
    lost = np.broadcast_to(beam_echo & ~beam_detected, reason.shape)
    reason[lost] = Reason.BELOW_DETECTION
    reason[np.broadcast_to(~beam_usable, reason.shape)] = Reason.OUT_OF_RANGE
    reason[np.broadcast_to(~beam_hit, reason.shape)] = Reason.NO_HIT
    # the figures of the echo each entry stands for; a beam lost below detection: its strongest echo's
    source = np.where(some, slot, 0)
    stands = some | lost
    range_true = np.where(stands, c_range[line, source], np.nan)
    gated_out = np.broadcast_to(beam_hit & ~beam_usable, reason.shape)  # the nearest hit, outside the gate
    range_true = np.where(gated_out, np.min(cast_t, axis=1)[:, None], range_true)
    snr_entry = np.full((n, reports), np.nan) if snr is None else np.where(stands, snr[line, source], np.nan)
    sub = c_hit[line, source]
    rho_entry = np.broadcast_to(rho, t.shape)[line, sub]
    sigma = np.where(some, measurement.noise_sigma_m, np.nan)
    return Explanation(
        reason=reason,
        range_true=range_true,
        sigma_m=sigma,
        snr=snr_entry,
        surface_reflectivity=np.where(stands, rho_entry, np.nan),
    )
