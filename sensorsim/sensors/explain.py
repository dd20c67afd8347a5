"""Explained points: why each beam gave a point or not, with what the measurement computed on the way.

A scan with ``explain`` on (CLI ``--explain``, a job's or request's ``explain: true``) is organized
(one record per beam, K per beam in a dual mode, in firing order; the beams without a point hold
NaN x, y, z as an organized cloud does) and every record carries, after the cloud's fields:

=====================  =======  ============================================================
field                  dtype    meaning
=====================  =======  ============================================================
reason                 uint8    a :class:`Reason` code (``REASON_NAMES`` gives its name)
range_true             float32  the noiseless range of the surface the record stands for (the
                                echo's power-weighted range with physics on); NaN if none
sigma_m                float32  the range noise's sigma applied (0 without noise); NaN if none
snr                    float32  the echo's SNR from the detection model (physics on with a
                                detection model; for a beam lost below detection, its strongest
                                echo's); NaN where not computed
surface_reflectivity   float32  the reflectivity the surface hit had at the sensor's wavelength
                                (a retroreflector's gain above 1); NaN if none
=====================  =======  ============================================================

and the optional fields ``range``, ``geometry_id``, ``return_number``, ``number_of_returns`` and
``incidence_deg`` (``EXPLAIN_OPTIONAL``). A beam's records share its reason, except the second
record of a dual-mode beam that gave one point (``no_further_echo``).

Reasons are told apart in this order: nothing hit along the beam, even beyond ``range_max_m``
(the beams that hit nothing within it are cast again without that limit: a surface beyond it
makes the reason ``out_of_range``, with its range); every hit outside the range gate; echoes
there but none detected (``below_detection``, physics on); the reported range (after noise and
quantisation) outside the gate; lost to ``dropout_probability``; else a point. ``weather`` is
kept for the weather model's false returns (points from fog, rain or snow rather than a surface).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from enum import IntEnum

import numpy as np


class Reason(IntEnum):
    """Why a record is what it is (see the module docstring)."""

    RETURN = 0  # a point
    NO_HIT = 1  # nothing along the beam, at any range
    OUT_OF_RANGE = 2  # a surface, outside range_min_m .. range_max_m (before or after noise)
    BELOW_DETECTION = 3  # echoes, none detected (the detection model's P_d draw)
    DROPOUT = 4  # lost to the random dropout_probability
    WEATHER = 5  # reserved: a weather false return (the weather model adds it)
    NO_FURTHER_ECHO = 6  # a dual-mode beam's second record when the beam gave one point or none


#: code -> name, as the summary and the frames stream's end frame write them
REASON_NAMES: dict[int, str] = {int(r): r.name.lower() for r in Reason}

#: the fields an explained record adds after the cloud's own (see the module docstring)
EXPLAIN_FIELDS: dict[str, np.dtype] = {
    "reason": np.dtype("u1"),
    "range_true": np.dtype("<f4"),
    "sigma_m": np.dtype("<f4"),
    "snr": np.dtype("<f4"),
    "surface_reflectivity": np.dtype("<f4"),
}

#: optional cloud fields an explained scan always has
EXPLAIN_OPTIONAL = ("range", "geometry_id", "return_number", "number_of_returns", "incidence_deg")


@dataclass
class Explanation:
    """Per entry of a :class:`~sensorsim.sensors.measure.Returns` (arrays of its length)."""

    reason: np.ndarray  # (n,) uint8
    range_true: np.ndarray  # (n,) float64
    sigma_m: np.ndarray  # (n,) float64
    snr: np.ndarray  # (n,) float64
    surface_reflectivity: np.ndarray  # (n,) float64

    def refine_misses(self, beyond: np.ndarray, entries: np.ndarray) -> None:
        """``entries`` (NO_HIT so far) whose beams hit a surface ``beyond`` (finite) the range
        limit become OUT_OF_RANGE, with that range."""
        far = np.isfinite(beyond)
        rows = entries[far]
        self.reason[rows] = Reason.OUT_OF_RANGE
        self.range_true[rows] = beyond[far]


def explained_fields(fields: tuple[str, ...]) -> tuple[str, ...]:
    """``fields`` with the optional fields of an explained scan added."""
    return tuple(dict.fromkeys((*fields, *EXPLAIN_OPTIONAL)))


def thin_explanation(
    t_hit: np.ndarray,
    range_m: np.ndarray,
    valid: np.ndarray,
    range_min_m: float,
    range_max_m: float,
    sigma_m: float,
    reflectivity: np.ndarray,
) -> Explanation:
    """The explanation of thin beams (physics off): ``t_hit`` as cast, ``range_m`` and ``valid``
    as measured (the range reported before the gate, for every ray), ``reflectivity`` (n,) of
    the surface each ray hit."""
    t = np.asarray(t_hit, dtype=np.float64)
    hit = np.isfinite(t)
    with np.errstate(invalid="ignore"):
        gated = (range_m >= range_min_m) & (range_m <= range_max_m)
    reason = np.full(t.shape, Reason.RETURN, dtype=np.uint8)
    reason[~valid] = Reason.DROPOUT
    reason[~gated] = Reason.OUT_OF_RANGE
    reason[~hit] = Reason.NO_HIT
    nan = np.full(t.shape, np.nan)
    return Explanation(
        reason=reason,
        range_true=np.where(hit, t, np.nan),
        sigma_m=np.where(hit, sigma_m, np.nan),
        snr=nan,
        surface_reflectivity=np.where(hit, reflectivity, np.nan),
    )


def with_explanation(cloud: np.ndarray, explanation: Explanation) -> np.ndarray:
    """The organized ``cloud`` (one record per entry) with the explanation's fields after its own."""
    out = np.empty(cloud.shape[0], dtype=explained_dtype(cloud.dtype))
    for name in cloud.dtype.names or ():
        out[name] = cloud[name]
    for name in EXPLAIN_FIELDS:
        out[name] = getattr(explanation, name)
    return out


def explained_dtype(dtype: np.dtype) -> np.dtype:
    """The record dtype of an explained scan whose cloud has ``dtype``."""
    own = [(name, dtype[name]) for name in dtype.names or ()]
    return np.dtype([*own, *EXPLAIN_FIELDS.items()])


def reason_counts(reason: np.ndarray, records_per_beam: int) -> dict[str, int]:
    """How many beams ended for each reason (a beam's reason: the lowest code of its records, so a
    beam with a point counts as ``return``), every reason listed."""
    per_beam = np.asarray(reason).reshape(-1, records_per_beam).min(axis=1)
    counts = np.bincount(per_beam, minlength=len(REASON_NAMES))
    return {REASON_NAMES[code]: int(counts[code]) for code in REASON_NAMES}


def summary(counts: Mapping[str, int]) -> str:
    """``"262,144 beams: return 200,000 (76.3 %), no_hit ..."``, the reasons that occur."""
    total = sum(counts.values())
    parts = [f"{name} {count:,} ({100.0 * count / total:.1f} %)" for name, count in counts.items() if count and total]
    return f"{total:,} beams: " + ", ".join(parts)
