"""Weather on LiDAR: the extinction of fog, rain and snow, and the false returns of the medium.

A scan's :class:`Weather` (``fog_visibility_m``, ``rain_mm_h``, ``snow_mm_h``) acts on every LiDAR
through its detection model (:mod:`sensorsim.sensors.detection`), in two ways (physics note 3):

**Extinction.** The medium's alpha [1/m] adds to the detection model's, so every echo's power
carries ``exp(-2 alpha R)``:

- fog: Koschmieder's visibility ``V = 3.912 / alpha`` (2 % contrast, at 550 nm), carried to the
  sensor's wavelength by Kim et al. 2001 (SPIE 4214): ``alpha = (3.912 / V) (lambda / 550 nm)**-q``
  with ``q`` = 1.6 (V > 50 km), 1.3 (6-50 km), 0.16 V + 0.34 (1-6 km), V - 0.5 (0.5-1 km) and
  0 below 500 m (V in km): fog is grey, haze is not;
- rain: Ulbrich & Atlas 1985 (J. Atmos. Oceanic Technol. 2), ``k = 1.45 R**0.64`` dB/km for a
  rain rate R in mm/h, one way; ``alpha = k ln(10) / 10 / 1000`` per metre (10 mm/h: 1.457e-3);
- snow: the Gunn-Marshall size distribution (J. Meteor. 15, 1958; as LISA codes it,
  ``N(D) = 7.6e3 R**-0.87 exp(-2.55 R**-0.48 D)`` per m^3 and mm, R the liquid-water rate in
  mm/h, D in mm) with the geometric-optics extinction efficiency 2 of flakes much larger than
  the wavelength: ``alpha = pi 1e-6 N0 / Lambda**3``. The same rule on Marshall-Palmer rain gives
  within 7 % of Ulbrich-Atlas at 10 mm/h (a check in the tests).

**Backscatter: false returns.** The medium near the sensor returns light that competes with the
target's echo; it joins the beam's echoes, is detected like any echo and selected by the sensor's
return mode, and a point it makes is flagged (``weather_return`` = 1, reason ``weather_return``):

- fog, Hahner et al., ICCV 2021 ("Fog simulation on real LiDAR point clouds"): the soft return
  of the fog up to the target, ``T(alpha, R0) = max_R int_0^{2 tau_H} sin^2(pi t / 2 tau_H)
  exp(-2 alpha r) xi(r) / r**2 H(R0 - r) dt`` with ``r = R - c t / 2``, the pulse's half-power
  width ``tau_H`` = 20 ns and the overlap ``xi`` 0 below 0.9 m, 1 beyond 1.0 m (the paper's
  defaults), peaks a few metres out (4.6 m at alpha = 0.06). Its power relative to a hard target
  is the paper's ``T beta / beta_0`` with ``beta = 0.046 / MOR`` (MOR = ln(20) / alpha) and the
  paper's hard target ``beta_0 = 1e-6 / pi``. The paper scales that by each point's own
  intensity times R0**2 (its stand-in for the sensor's constant); a ray caster knows the
  constant, so here the fog's echo has the power ``K = T beta / beta_0`` of the detection model's
  units (a white Lambertian target at 1 m gives 1) on every beam, hit or not: it does not depend
  on the target, and a white target at R0 loses to it exactly where the paper's criterion
  ``I R0**2 K > I exp(-2 alpha R0)`` says (35.6 m at alpha = 0.06).
- rain and snow, Kilic et al. 2021 (LISA, arXiv 2107.07004): the particles in the beam's cone
  (full angle: the sensor's divergence, else LISA's 3 mrad) up to the target, a Poisson number
  with the size distribution above (Marshall-Palmer ``N(D) = 8000 exp(-4.1 R**-0.21 D)`` for rain,
  diameters from 0.05 mm), each returning ``rho_F min(1, (D / D_beam)**2) xi(r) exp(-2 alpha r) /
  r**2`` with the Fresnel reflectance of water (n = 1.328: 0.0200) or ice (n = 1.3031: 0.0173).
  Only particles that could be detected are drawn: out to where the largest of 10^4 gives an SNR
  of 0.5 (the detector's false-alarm rate is larger than such an echo's chance). The four
  strongest of a beam join its echoes.

Not modelled: a fog echo's range noise beyond the detection model's, the paper's noise variants,
multiple scattering, wet-surface reflectance, a pulse width other than 20 ns, the partial
blocking of the beam by particles beyond the extinction's mean; echoes of particles merge with
others only as the sensor's echo separation says.

Randomness: the particles draw from a Philox generator keyed once from the scan's generator, at
a fixed place per beam (its position in the firing order), so a scan cast whole or block by block
draws the same particles. With no weather none of this runs and the scan's draws are unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from sensorsim.errors import InvalidInputError
from sensorsim.sensors.detection import DetectionModel

#: The weather keys a scan may set (CLI ``--weather KEY=VALUE[,KEY=VALUE]``, job and request field).
WEATHER_KEYS = ("fog_visibility_m", "rain_mm_h", "snow_mm_h")

#: The reason code of a point that the medium returned (``--explain``), and its cloud field.
REASON_WEATHER_RETURN = "weather_return"

#: The LiDAR wavelength the extinction is taken at when the sensor does not say (most automotive
#: LiDARs; Ouster's OS1 is 865 nm, which moves haze's alpha by 7 % and fog's not at all).
DEFAULT_WAVELENGTH_NM = 905.0

#: Speed of light, m/s.
SPEED_OF_LIGHT = 299_792_458.0

#: Hahner et al.'s defaults: half-power pulse width, overlap start and end, hard-target beta_0.
PULSE_HALF_WIDTH_S = 20e-9
OVERLAP_START_M = 0.9
OVERLAP_FULL_M = 1.0
HARD_TARGET_BETA = 1e-6 / math.pi
#: beta = FOG_BACKSCATTER_MOR / MOR (Hahner's ParameterSet default, 0.046 / MOR sr^-1 m^-1)
FOG_BACKSCATTER_MOR = 0.046

#: Fresnel reflectance at normal incidence, ((n - 1) / (n + 1))**2, of water and ice at 905 nm (LISA).
WATER_REFLECTANCE = ((1.328 - 1.0) / (1.328 + 1.0)) ** 2
ICE_REFLECTANCE = ((1.3031 - 1.0) / (1.3031 + 1.0)) ** 2
#: Smallest particle drawn, mm (LISA), and LISA's beam divergence when the sensor gives none, rad.
MIN_PARTICLE_MM = 0.05
DEFAULT_DIVERGENCE_RAD = 3e-3
#: Particle echoes of a beam that join its echoes (the detection takes the strongest few anyway).
PARTICLE_ECHOES = 4
#: A particle whose echo would have an SNR below this is not drawn (see the module docstring).
PARTICLE_SNR_FLOOR = 0.5
#: Beams whose particles are drawn at a time (memory: about 1.3 kB per beam and particle slot).
PARTICLE_CHUNK = 4096


class Weather(BaseModel):
    """A scan's weather: fog by its visibility, rain and snow by their rate (liquid water)."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)

    fog_visibility_m: float | None = Field(
        default=None, ge=5.0, le=1e6, description="Koschmieder visibility at 550 nm, metres (None: no fog)"
    )
    rain_mm_h: float = Field(default=0.0, ge=0.0, le=300.0, description="rain rate, mm/h")
    snow_mm_h: float = Field(default=0.0, ge=0.0, le=25.0, description="snowfall rate, liquid water equivalent, mm/h")

    @model_validator(mode="after")
    def _something(self) -> Weather:
        if self.fog_visibility_m is None and self.rain_mm_h == 0.0 and self.snow_mm_h == 0.0:
            raise ValueError(f"give at least one of {', '.join(WEATHER_KEYS)} (no fog, rain or snow is no weather)")
        return self

    def extinction_per_m(self, wavelength_nm: float = DEFAULT_WAVELENGTH_NM) -> float:
        """The medium's alpha, 1/m: fog, rain and snow added."""
        alpha = rain_extinction_per_m(self.rain_mm_h) + snow_extinction_per_m(self.snow_mm_h)
        if self.fog_visibility_m is not None:
            alpha += fog_extinction_per_m(self.fog_visibility_m, wavelength_nm)
        return alpha


def as_weather(value: Any, field: str = "weather") -> Weather | None:
    """``value`` (None, a Weather, a mapping of ``WEATHER_KEYS``) as a Weather, or InvalidInputError
    naming ``field.KEY`` and the value."""
    if value is None or isinstance(value, Weather):
        return value
    if not isinstance(value, Mapping):
        raise InvalidInputError(field, f"must be a mapping of {', '.join(WEATHER_KEYS)}, got {type(value).__name__}")
    data = dict(value)
    for key, number in data.items():
        if key not in WEATHER_KEYS:
            raise InvalidInputError(f"{field}.{key}", f"unknown weather key {key!r}; known: {', '.join(WEATHER_KEYS)}")
        if isinstance(number, int) and not isinstance(number, bool):
            data[key] = float(number)  # JSON and YAML give 50 for 50.0
    try:
        return Weather(**data)
    except ValidationError as error:
        problem = error.errors()[0]
        where = ".".join(str(part) for part in problem["loc"])
        key = f"{field}.{where}" if where else field
        given = data.get(where, value) if where else value
        raise InvalidInputError(key, f"{problem['msg']}, got {given!r}") from None


def parse_weather(text: str, field: str = "--weather") -> Weather:
    """``KEY=VALUE[,KEY=VALUE]`` (the CLI's form) as a Weather."""
    data: dict[str, float] = {}
    for part in str(text).split(","):
        if not part.strip():
            continue
        key, sep, number = part.partition("=")
        key = key.strip()
        if not sep:
            raise InvalidInputError(field, f"expected KEY=VALUE (keys: {', '.join(WEATHER_KEYS)}), got {part!r}")
        if key not in WEATHER_KEYS:
            raise InvalidInputError(f"{field} {key}", f"unknown weather key {key!r}; known: {', '.join(WEATHER_KEYS)}")
        if key in data:
            raise InvalidInputError(f"{field} {key}", "given twice")
        try:
            data[key] = float(number)
        except ValueError:
            raise InvalidInputError(f"{field} {key}", f"must be a number, got {number.strip()!r}") from None
    try:
        weather = as_weather(data, field)
    except InvalidInputError as error:  # "--weather KEY", as the parsing errors name it
        raise InvalidInputError(str(error.field).replace(f"{field}.", f"{field} ", 1), error.message) from None
    assert weather is not None
    return weather


# ---------------------------------------------------------------- extinction


def kim_exponent(visibility_m: float) -> float:
    """Kim et al. 2001's size-distribution exponent q of a visibility (see the module docstring)."""
    v_km = visibility_m / 1000.0
    if v_km > 50.0:
        return 1.6
    if v_km > 6.0:
        return 1.3
    if v_km > 1.0:
        return 0.16 * v_km + 0.34
    if v_km > 0.5:
        return v_km - 0.5
    return 0.0


def fog_extinction_per_m(visibility_m: float, wavelength_nm: float = DEFAULT_WAVELENGTH_NM) -> float:
    """alpha of fog or haze of Koschmieder ``visibility_m`` at ``wavelength_nm``, 1/m."""
    return 3.912 / visibility_m * (wavelength_nm / 550.0) ** (-kim_exponent(visibility_m))


def rain_extinction_per_m(rate_mm_h: float) -> float:
    """Ulbrich & Atlas's ``1.45 R**0.64`` dB/km as alpha, 1/m."""
    if rate_mm_h <= 0.0:
        return 0.0
    return 1.45 * rate_mm_h**0.64 * math.log(10.0) / 10.0 / 1000.0


def marshall_palmer(rate_mm_h: float) -> tuple[float, float]:
    """Rain's exponential size distribution ``(N0 per m^3 mm, Lambda per mm)``."""
    return 8000.0, 4.1 * rate_mm_h**-0.21


def gunn_marshall(rate_mm_h: float) -> tuple[float, float]:
    """Snow's exponential size distribution ``(N0 per m^3 mm, Lambda per mm)`` (liquid-water rate)."""
    return 7.6e3 * rate_mm_h**-0.87, 2.55 * rate_mm_h**-0.48


def geometric_extinction_per_m(n0: float, slope_per_mm: float) -> float:
    """alpha of particles ``N0 exp(-Lambda D)`` much larger than the wavelength (Q_ext = 2), 1/m."""
    return math.pi * 1e-6 * n0 / slope_per_mm**3


def snow_extinction_per_m(rate_mm_h: float) -> float:
    """alpha of snowfall of ``rate_mm_h`` (liquid water), 1/m."""
    if rate_mm_h <= 0.0:
        return 0.0
    return geometric_extinction_per_m(*gunn_marshall(rate_mm_h))


# ---------------------------------------------------------------- fog's soft return (Hahner et al.)


def overlap(r: np.ndarray) -> np.ndarray:
    """xi(r): the receiver's share of the transmitted beam, 0 to 0.9 m, linear to 1 at 1.0 m."""
    return np.clip((np.asarray(r, dtype=np.float64) - OVERLAP_START_M) / (OVERLAP_FULL_M - OVERLAP_START_M), 0.0, 1.0)


#: The fog's soft return is computed for targets up to this range (beyond, it no longer changes:
#: its peak lies a few metres out), metres, on steps of FOG_STEP_M.
FOG_TABLE_RANGE_M = 20.0
FOG_STEP_M = 0.02


@dataclass(frozen=True)
class FogReturn:
    """The soft return of fog of extinction ``alpha_per_m`` against the target's range R0:
    ``integral(R0)`` [s / m^2] (the module docstring's T) and ``range_m(R0)``, where it peaks."""

    alpha_per_m: float
    target_m: np.ndarray  # (K,) R0 grid
    integral: np.ndarray  # (K,) T
    peak_m: np.ndarray  # (K,) R_fog

    def at(self, target_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(T, R_fog) for targets at ``target_m`` (inf: none), by the grid step at or below."""
        r0 = np.nan_to_num(np.asarray(target_m, dtype=np.float64), nan=np.inf, posinf=np.inf)
        k = np.clip(np.floor(np.minimum(r0, FOG_TABLE_RANGE_M) / FOG_STEP_M + 1e-9), 0, self.target_m.shape[0] - 1)
        k = k.astype(np.intp)
        return self.integral[k], self.peak_m[k]

    def beta(self) -> float:
        """Fog's backscatter coefficient, 0.046 / MOR with MOR = ln(20) / alpha."""
        return FOG_BACKSCATTER_MOR * self.alpha_per_m / math.log(20.0)

    def relative_power(self, target_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(K, R_fog): the soft return's power ``T beta / beta_0`` and range for targets at ``target_m``."""
        integral, peak = self.at(target_m)
        return integral * self.beta() / HARD_TARGET_BETA, peak


@lru_cache(maxsize=32)
def fog_return(alpha_per_m: float) -> FogReturn:
    """The soft-return table of fog with extinction ``alpha_per_m`` (``alpha`` of the whole medium).

    On a grid r (step FOG_STEP_M) of scatterer ranges, the received power at range R is the sum of
    ``(2 / c) sin^2(pi (R - r) / (c tau_H)) g(r) dr`` over ``R - c tau_H <= r <= R`` (``t = 2 (R -
    r) / c``), with ``g = exp(-2 alpha r) xi(r) / r**2``; a target at R0 removes the fog behind it,
    so each R0 keeps the partial sums over r < R0 (a cumulative sum), maximised over R.
    """
    step = FOG_STEP_M
    r = np.arange(0.0, FOG_TABLE_RANGE_M + step / 2, step)
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.where(r > OVERLAP_START_M, np.exp(-2.0 * alpha_per_m * r) * overlap(r) / (r * r), 0.0)
    pulse_m = SPEED_OF_LIGHT * PULSE_HALF_WIDTH_S  # c tau_H: the pulse's length in range
    lag = np.arange(0.0, pulse_m + step / 2, step)
    weights = np.sin(np.pi * lag / pulse_m) ** 2
    # contribution of scatterer j to receive range i: weights[i - j] g[j], for 0 <= i - j < len(lag)
    i = np.arange(r.shape[0])[:, None]
    j = np.arange(r.shape[0])[None, :]
    offset = i - j
    inside = (offset >= 0) & (offset < lag.shape[0])
    contribution = np.where(inside, weights[np.clip(offset, 0, lag.shape[0] - 1)] * g[None, :], 0.0)
    partial = np.cumsum(contribution, axis=1) * (2.0 / SPEED_OF_LIGHT) * step  # (R_i, R0 = r_j + step)
    # T(R0) for R0 = r_k: the scatterers strictly nearer, r_j < R0, i.e. the partial sum to j = k - 1
    partial = np.concatenate([np.zeros((r.shape[0], 1)), partial[:, :-1]], axis=1)
    best = np.argmax(partial, axis=0)
    integral = partial[best, np.arange(r.shape[0])]
    return FogReturn(alpha_per_m=alpha_per_m, target_m=r, integral=integral, peak_m=r[best])


def hahner_fog_point(range_m: float, intensity: float, alpha_per_m: float) -> tuple[float, float, bool]:
    """The paper's point-cloud rule for one point of ``intensity`` (0-255) at ``range_m`` with no
    noise: ``(range, intensity, moved to the fog)``. The hard intensity is ``round(exp(-2 alpha R0)
    I)``; the soft ``min(255, T I R0**2 beta / beta_0)``; the point moves to the fog when the soft
    one is larger. For the tests and the bench (the scan applies the detection model instead)."""
    table = fog_return(alpha_per_m)
    ratio, peak = table.relative_power(np.array([range_m]))
    hard = float(round(math.exp(-2.0 * alpha_per_m * range_m) * intensity))
    soft = min(255.0, float(ratio[0]) * intensity * range_m**2)
    if soft > hard:
        return float(peak[0]), soft, True
    return range_m, hard, False


# ---------------------------------------------------------------- rain and snow particles (LISA)


@dataclass(frozen=True)
class Particles:
    """Rain or snow drawn per beam: ``density`` particles per m^3 (diameters from MIN_PARTICLE_MM),
    an exponential size law of ``slope_per_mm``, Fresnel ``reflectance``."""

    density_per_m3: float
    slope_per_mm: float
    reflectance: float

    @classmethod
    def of(cls, n0: float, slope_per_mm: float, reflectance: float) -> Particles:
        return cls(n0 / slope_per_mm * math.exp(-slope_per_mm * MIN_PARTICLE_MM), slope_per_mm, reflectance)


@dataclass(frozen=True)
class WeatherEchoes:
    """The medium's echoes of a block of beams: ``range_m`` (n, W) and ``power`` (n, W) (inf and 0
    where none), and ``extinction_per_m``, the alpha every other echo of the block carries too."""

    extinction_per_m: float
    range_m: np.ndarray
    power: np.ndarray

    def joined(self, t: np.ndarray, power: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The beams' sub-ray ranges and powers (n, N) with the medium's echoes as further columns
        (an echo whose strongest member is a column >= N is the medium's)."""
        return np.concatenate([t, self.range_m], axis=1), np.concatenate([power, self.power], axis=1)


class WeatherModel:
    """The weather of one scan on one LiDAR, ready to make each block's echoes.

    weather : the scan's. detection : the sensor's detection model (a particle echo below its SNR
    PARTICLE_SNR_FLOOR is not drawn). divergence_rad : the beam's full angle (cone of the particles).
    range_min_m, range_max_m : the sensor's gate. key : the Philox key of the particles' draws.
    """

    def __init__(
        self,
        weather: Weather,
        *,
        detection: DetectionModel,
        divergence_rad: float,
        range_min_m: float,
        range_max_m: float,
        key: np.ndarray,
        wavelength_nm: float = DEFAULT_WAVELENGTH_NM,
    ):
        self.weather = weather
        floor_power = PARTICLE_SNR_FLOOR * detection.reference_power / detection.snr_ref
        self.extinction_per_m = weather.extinction_per_m(wavelength_nm)
        self.fog = None
        if weather.fog_visibility_m is not None:
            self.fog = fog_return(self.extinction_per_m)
            self.fog_share = fog_extinction_per_m(weather.fog_visibility_m, wavelength_nm) / self.extinction_per_m
        self.divergence_rad = divergence_rad if divergence_rad > 0.0 else DEFAULT_DIVERGENCE_RAD
        self.range_min_m = max(range_min_m, OVERLAP_START_M)
        self.key = np.asarray(key, dtype=np.uint64)
        kinds = []
        if weather.rain_mm_h > 0.0:
            kinds.append(Particles.of(*marshall_palmer(weather.rain_mm_h), WATER_REFLECTANCE))
        if weather.snow_mm_h > 0.0:
            kinds.append(Particles.of(*gunn_marshall(weather.snow_mm_h), ICE_REFLECTANCE))
        self.particles = tuple(kinds)
        self.reach_m = min(range_max_m, max((self._reach(p, floor_power) for p in kinds), default=0.0))
        density = sum(p.density_per_m3 for p in kinds)
        cone = math.pi / 3.0 * (0.5 * math.tan(self.divergence_rad)) ** 2
        self.mean_count = density * cone * max(self.reach_m**3 - self.range_min_m**3, 0.0)
        # slots: a Poisson count above them has a chance below 1e-9 per beam
        self.slots = 0 if not kinds else int(math.ceil(self.mean_count + 6.0 * math.sqrt(self.mean_count) + 8.0))
        self.words = 4 * math.ceil((1 + 3 * self.slots) / 4)  # draws per beam, whole Philox blocks

    def _reach(self, particles: Particles, floor_power: float) -> float:
        """Farthest range at which one of 1e4 particles of this kind could still matter."""
        big_m = 1e-3 * (MIN_PARTICLE_MM + math.log(1e4) / particles.slope_per_mm)
        theta = math.tan(self.divergence_rad)
        full = math.sqrt(particles.reflectance / floor_power)  # the particle fills the beam
        if big_m >= theta * full:
            return full
        return (particles.reflectance * big_m**2 / (theta**2 * floor_power)) ** 0.25

    def echoes(self, target_m: np.ndarray, positions: np.ndarray) -> WeatherEchoes:
        """The medium's echoes of beams whose farthest sub-ray hit is at ``target_m`` (n,) (inf: a
        miss), at firing-order ``positions`` (n,) (consecutive)."""
        n = target_m.shape[0]
        columns = []
        if self.fog is not None:
            power, peak = self.fog.relative_power(target_m)
            power = power * self.fog_share  # beta is the fog's; the attenuation the whole medium's
            fog_range = np.where(peak >= self.range_min_m, peak, np.inf)
            columns.append((fog_range[:, None], np.where(np.isfinite(fog_range), power, 0.0)[:, None]))
        if self.particles:
            ranges = np.full((n, PARTICLE_ECHOES), np.inf)
            powers = np.zeros((n, PARTICLE_ECHOES))
            for start in range(0, n, PARTICLE_CHUNK):
                part = slice(start, min(n, start + PARTICLE_CHUNK))
                ranges[part], powers[part] = self._particle_echoes(target_m[part], int(positions[part][0]))
            columns.append((ranges, powers))
        return WeatherEchoes(
            extinction_per_m=self.extinction_per_m,
            range_m=np.concatenate([c[0] for c in columns], axis=1) if columns else np.zeros((n, 0)),
            power=np.concatenate([c[1] for c in columns], axis=1) if columns else np.zeros((n, 0)),
        )

    def _uniforms(self, first: int, count: int) -> np.ndarray:
        """(count, words) uniforms of the beams at firing-order positions ``first ..``: beam p's
        are the Philox stream's words p * words .. (p + 1) * words - 1, whatever the blocks."""
        bits = np.random.Philox(key=self.key)
        bits.advance(first * self.words // 4)  # Philox counts blocks of four 64-bit words
        return np.random.Generator(bits).random((count, self.words))

    def _particle_echoes(self, target_m: np.ndarray, first: int) -> tuple[np.ndarray, np.ndarray]:
        n = target_m.shape[0]
        u = self._uniforms(first, n)
        slots = self.slots
        # Poisson count by its CDF (the slots hold its tail to 1e-9)
        ks = np.arange(slots + 1)
        log_pmf = ks * math.log(max(self.mean_count, 1e-300)) - self.mean_count - np.cumsum(np.log(np.maximum(ks, 1)))
        cdf = np.cumsum(np.exp(log_pmf))
        count = np.minimum(np.searchsorted(cdf, u[:, 0], side="right"), slots)
        exists = np.arange(slots)[None, :] < count[:, None]
        # range uniform in the cone's volume between range_min and the reach
        low3, high3 = self.range_min_m**3, self.reach_m**3
        r = np.cbrt(low3 + u[:, 1 : 1 + slots] * (high3 - low3))
        # kind by its share of the particles, then its exponential diameter from MIN_PARTICLE_MM
        pick = u[:, 1 + slots : 1 + 2 * slots]
        size = u[:, 1 + 2 * slots : 1 + 3 * slots]
        total = sum(p.density_per_m3 for p in self.particles)
        slope = np.full(r.shape, self.particles[0].slope_per_mm)
        reflectance = np.full(r.shape, self.particles[0].reflectance)
        if len(self.particles) > 1:
            other = pick >= self.particles[0].density_per_m3 / total
            slope = np.where(other, self.particles[1].slope_per_mm, slope)
            reflectance = np.where(other, self.particles[1].reflectance, reflectance)
        diameter_m = 1e-3 * (MIN_PARTICLE_MM - np.log1p(-size) / slope)
        beam_m = math.tan(self.divergence_rad) * r
        share = np.minimum(1.0, (diameter_m / beam_m) ** 2)
        power = reflectance * share * overlap(r) * np.exp(-2.0 * self.extinction_per_m * r) / (r * r)
        seen = exists & (r < target_m[:, None])  # a particle behind the target is hidden by it
        power = np.where(seen, power, 0.0)
        keep = min(PARTICLE_ECHOES, slots)
        strongest = np.argsort(-power, axis=1, kind="stable")[:, :keep]
        best_power = np.take_along_axis(power, strongest, axis=1)
        best_range = np.where(best_power > 0.0, np.take_along_axis(r, strongest, axis=1), np.inf)
        ranges = np.full((n, PARTICLE_ECHOES), np.inf)
        powers = np.zeros((n, PARTICLE_ECHOES))
        ranges[:, :keep], powers[:, :keep] = best_range, best_power
        return ranges, powers
