"""Materials: what a surface gives back to a LiDAR at its wavelength, and the per-scan surface table.

A :class:`Material` is a Lambertian reflectance spectrum (albedo 0..1 at a few wavelengths,
interpolated linearly in wavelength and held beyond the ends, as HELIOS++'s
``SpectralLibrary::readFileAster`` reads the ASTER spectra), with two departures from Lambert:

- **retroreflective** (road signs, licence plates): the surface sends the pulse back toward its
  source; its Lambertian-equivalent reflectance is ``retro_gain`` = pi * R_A (R_A the sheeting's
  coefficient of retroreflection in cd lx^-1 m^-2; physics note 5.1: Type I sheeting, R_A about
  70 at 0.2 deg observation (unverified), gives about 220). Such an echo saturates the detector
  (its intensity is 1, its SNR far above any threshold) and blooms: the footprint's outer
  sub-rays, whose energy share is small, still make it the strongest echo of a beam whose axis
  misses the sign, so a sign looks larger by up to the footprint's radius.
- **specular** (water, polished metal): the Phong model of Jutzi & Gross 2009 as HELIOS++ codes
  it (physics note 1.2), the fraction ``specular_fraction`` k_s of the albedo in a lobe of
  exponent ``specular_exponent`` n about the mirror direction. For a monostatic LiDAR the mirror
  direction is 2 theta from the way back, so the factor that multiplies ``rho`` in the received
  power is ``(1 - k_s) cos theta + k_s max(cos 2 theta, 0)**n`` (HELIOS takes ``|cos 2 theta|``,
  which lights grazing beams; the clamp does not).

:data:`BUILTIN_MATERIALS` holds measured reflectances at 850, 905 and 1550 nm (the physics note's
table 5.1, ASTER spectra read as HELIOS++ reads them), a calibration target and the two kinds
above. Names are looked up lower case, with spaces and dashes as underscores.

:func:`surface_table` resolves everything a scan knows about its surfaces into one
:class:`SurfaceTable` (per geometry id; per face where a file gives per-face values), in this
order, the first that applies winning: the scan's ``reflectivity`` for that geometry (a number),
the scan's ``materials`` for it (a name or an inline material), then what the file says (per-face
values, the mesh's ``extras``, its material's name), then the default (``reflectivity``'s
``default``, else 0.5). A material name that is neither built in nor defined falls back to the
default, said once per name in the log. A scene and a scan without materials never get here: the
scan keeps today's number-per-geometry path (:func:`~sensorsim.sensors.measure.reflectivity_table`).
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.surfaces import FileSurface
from sensorsim.sensors.measure import DEFAULT_REFLECTIVITY, reflectivity_table

log = logging.getLogger("sensorsim.materials")

#: The wavelength of a LiDAR whose physics block gives none (most automotive units), nm.
DEFAULT_WAVELENGTH_NM = 905.0


@dataclass(frozen=True)
class Material:
    """A surface as a LiDAR sees it (see the module docstring).

    spectrum : ((wavelength_nm, albedo), ...) increasing in wavelength, albedo in [0, 1].
    retroreflective, retro_gain : a retroreflector and its Lambertian-equivalent reflectance (> 1).
    specular_fraction, specular_exponent : Phong k_s in [0, 1] and n >= 1.
    """

    name: str
    spectrum: tuple[tuple[float, float], ...]
    retroreflective: bool = False
    retro_gain: float = 0.0
    specular_fraction: float = 0.0
    specular_exponent: float = 1.0
    source: str = ""

    def albedo_at(self, wavelength_nm: float) -> float:
        """The Lambertian albedo at ``wavelength_nm``: linear between the spectrum's points, held beyond."""
        waves = [w for w, _ in self.spectrum]
        values = [v for _, v in self.spectrum]
        return float(np.interp(wavelength_nm, waves, values))

    def reflectivity_at(self, wavelength_nm: float) -> float:
        """The factor the received power takes: ``retro_gain`` for a retroreflector, else the albedo."""
        return self.retro_gain if self.retroreflective else self.albedo_at(wavelength_nm)


def _aster(name: str, at_850: float, at_905: float, at_1550: float, what: str) -> Material:
    spectrum = ((850.0, at_850 / 100.0), (905.0, at_905 / 100.0), (1550.0, at_1550 / 100.0))
    return Material(name, spectrum, source=f"ASTER {what}, read as HELIOS++ reads it (physics note 5.1)")


#: Built-in materials (see the module docstring), by name.
BUILTIN_MATERIALS: dict[str, Material] = {
    m.name: m
    for m in (
        _aster("asphalt", 26.87, 27.76, 36.16, "asphaltic concrete (asphalt.txt)"),
        _aster("grass", 49.67, 50.86, 24.27, "green rye grass (grass.txt)"),
        _aster("dry_grass", 56.61, 59.77, 56.89, "dry grass"),
        _aster("conifer", 51.51, 51.51, 18.78, "conifer"),
        _aster("deciduous", 54.95, 55.39, 25.25, "deciduous"),
        _aster("pine_wood", 91.65, 91.83, 56.49, "pine wood (lumber)"),
        _aster("aluminium_weathered", 53.81, 59.57, 81.32, "aluminium, weathered"),
        _aster("copper_aged", 50.67, 54.45, 78.11, "copper, ten years old"),
        _aster("slate_shingle", 19.05, 18.94, 17.30, "slate shingle, grey"),
        _aster("red_asphalt_shingle", 6.71, 7.03, 7.01, "red asphalt shingle"),
        Material(
            "spectralon",
            ((750.0, 0.985), (1600.0, 0.985)),
            source="Spectralon 99 %: 0.975-0.995 over 750-1600 nm (Labsphere datasheet; physics note 5.1), mid value",
        ),
        Material(
            "water",
            ((850.0, 0.02), (1550.0, 0.02)),
            specular_fraction=1.0,
            specular_exponent=1000.0,
            source="Fresnel reflectance at normal incidence for n = 1.33 (2.0 %), all of it specular (physics note "
            "5.1); the lobe's exponent is APPROXIMATE (a calm surface)",
        ),
        Material(
            "retroreflective_sheeting",
            ((850.0, 0.8), (1550.0, 0.8)),
            retroreflective=True,
            retro_gain=math.pi * 70.0,
            source="road signs and licence plates: Type I sheeting R_A about 70 cd/lx/m^2 at 0.2 deg observation, "
            "pi * R_A = 220 (physics note 5.1; UNVERIFIED figure)",
        ),
    )
}


def _canonical(name: str) -> str:
    return name.strip().lower().replace(" ", "_").replace("-", "_")


def builtin_material(name: str) -> Material | None:
    """The built-in material of that name (case, spaces and dashes aside), or None."""
    return BUILTIN_MATERIALS.get(_canonical(name))


# ---------------------------------------------------------------- inline materials (jobs, requests, files)

_INLINE_KEYS = ("reflectivity", "retroreflective", "retro_gain", "specular_fraction", "specular_exponent")


def _number(key: str, value: Any, low: float, high: float | None = None, *, open_low: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InvalidInputError(key, f"must be a number, got {value!r}")
    number = float(value)
    too_low = number <= low if open_low else number < low
    if not math.isfinite(number) or too_low or (high is not None and number > high):
        bounds = f"{'>' if open_low else '>='} {low:g}" + ("" if high is None else f" and <= {high:g}")
        raise InvalidInputError(key, f"must be a finite number {bounds}, got {value!r}")
    return number


def albedo(key: str, value: Any) -> float:
    """A Lambertian albedo: a finite number in [0, 1] (InvalidInputError naming ``key`` otherwise;
    a retroreflector's > 1 is a material's ``retro_gain``)."""
    if (
        not isinstance(value, bool)
        and isinstance(value, (int, float, np.integer, np.floating))
        and math.isfinite(float(value))
        and float(value) > 1.0
    ):
        raise InvalidInputError(
            key,
            f"must be an albedo in [0, 1], got {value!r} (a retroreflector: a material with retroreflective: true "
            "and its retro_gain, or 'retroreflective_sheeting')",
        )
    return _number(key, value, 0.0, 1.0)


def _spectrum(key: str, value: Any) -> tuple[tuple[float, float], ...]:
    """A number (the same at every wavelength) or ``{wavelength_nm: albedo, ...}``."""
    if isinstance(value, Mapping):
        if not value:
            raise InvalidInputError(key, "give at least one wavelength_nm: albedo pair")
        pairs = []
        for wave, number in value.items():
            try:
                wavelength = float(wave)
            except (TypeError, ValueError):
                raise InvalidInputError(f"{key}.{wave}", "keys are wavelengths in nm") from None
            pairs.append((_number(f"{key}.{wave}", wavelength, 0.0, open_low=True), albedo(f"{key}.{wave}", number)))
        return tuple(sorted(pairs))
    number = albedo(key, value)
    return ((DEFAULT_WAVELENGTH_NM, number),)


def inline_material(key: str, spec: Any, name: str = "inline") -> Material:
    """A material from a mapping (``reflectivity``: a number or ``{wavelength_nm: albedo}``;
    optional ``retroreflective``, ``retro_gain``, ``specular_fraction``, ``specular_exponent``).
    InvalidInputError naming ``key.<entry>`` for a bad entry."""
    if not isinstance(spec, Mapping):
        raise InvalidInputError(key, f"must be a material name or a mapping of {', '.join(_INLINE_KEYS)}")
    unknown = [k for k in spec if k not in _INLINE_KEYS]
    if unknown:
        raise InvalidInputError(f"{key}.{unknown[0]}", f"unknown key; known: {', '.join(_INLINE_KEYS)}")
    retro = spec.get("retroreflective", False)
    if not isinstance(retro, bool):
        raise InvalidInputError(f"{key}.retroreflective", f"must be true or false, got {retro!r}")
    if "reflectivity" not in spec and not retro:
        raise InvalidInputError(f"{key}.reflectivity", "is required (an albedo in [0, 1], or {wavelength_nm: albedo})")
    spectrum = _spectrum(f"{key}.reflectivity", spec.get("reflectivity", DEFAULT_REFLECTIVITY))
    gain = 0.0
    if retro:
        if "retro_gain" not in spec:
            raise InvalidInputError(f"{key}.retro_gain", "a retroreflector needs its gain (pi * R_A, above 1)")
        gain = _number(f"{key}.retro_gain", spec["retro_gain"], 1.0, open_low=True)
    elif "retro_gain" in spec:
        raise InvalidInputError(f"{key}.retro_gain", "applies to a retroreflector only (retroreflective: true)")
    fraction = _number(f"{key}.specular_fraction", spec.get("specular_fraction", 0.0), 0.0, 1.0)
    exponent = _number(f"{key}.specular_exponent", spec.get("specular_exponent", 1.0), 1.0)
    return Material(name, spectrum, retro, gain, fraction, exponent, source="inline")


def material_of(key: str, spec: Any) -> Material | None:
    """A material from a name (built in; None if unknown) or an inline mapping (checked)."""
    if isinstance(spec, str):
        if not spec.strip():
            raise InvalidInputError(key, "must name a material, got an empty string")
        return builtin_material(spec)
    return inline_material(key, spec)


def check_albedos(spec: Any, key: str = "reflectivity") -> None:
    """Checks a scan's ``reflectivity`` as the CLI, jobs and HTTP take it: a number, a list, or a
    mapping ``{geometry name or id, or "default": value}``, every value an albedo in [0, 1]."""
    if spec is None:
        return
    if isinstance(spec, Mapping):
        for name, value in spec.items():
            albedo(f"{key}.{name}", value)
    elif isinstance(spec, (list, tuple)):
        for position, value in enumerate(spec):
            albedo(f"{key}[{position}]", value)
    else:
        albedo(key, spec)


def check_materials(spec: Any, key: str = "materials") -> None:
    """Checks a scan's ``materials`` mapping ``{geometry name or id: material name or mapping}``."""
    if spec is None:
        return
    if not isinstance(spec, Mapping):
        raise InvalidInputError(key, f"must map geometry names or ids to materials, got {type(spec).__name__}")
    for name, value in spec.items():
        if (
            isinstance(name, bool)
            or not isinstance(name, (str, int, np.integer))
            or (not isinstance(name, str) and name < 0)
        ):
            raise InvalidInputError(f"{key}.{name}", "keys are geometry names or ids (integers >= 0) or 'default'")
        material_of(f"{key}.{name}", value)


# ---------------------------------------------------------------- the per-scan table


@dataclass(frozen=True, eq=False)
class SurfaceTable:
    """The surfaces of one scan at its wavelength, per geometry id (arrays of the scene's
    geometry count G; a geometry id beyond them, or -1, takes ``default``).

    reflectivity : (G,) the power's factor (albedo, or a retroreflector's gain).
    retroreflective : (G,) bool. specular_fraction, specular_exponent : (G,) Phong k_s, n.
    face_start : (G,) int64, where geometry g's per-face values start in ``face_values``, -1 for none.
    face_values : (F,) float64 per-face reflectivity of the geometries that have them.
    """

    default: float
    reflectivity: np.ndarray
    retroreflective: np.ndarray
    specular_fraction: np.ndarray
    specular_exponent: np.ndarray
    face_start: np.ndarray
    face_values: np.ndarray

    @property
    def specular(self) -> bool:
        return bool(np.any(self.specular_fraction > 0.0))

    def per_geometry(self) -> tuple[float, np.ndarray]:
        """``(default, table)`` as :func:`~sensorsim.sensors.measure.reflectivity_table` gives it:
        what a measurement without physics uses (per geometry: no per-face values, no specular lobe;
        a retroreflector's gain saturates the intensity)."""
        return self.default, self.reflectivity

    def _index(self, geometry: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        count = self.reflectivity.shape[0]
        known = (geometry >= 0) & (geometry < count)
        return known, np.clip(geometry, 0, max(count - 1, 0))

    def lookup(self, geometry: np.ndarray, primitive: np.ndarray | None) -> tuple[np.ndarray, ...]:
        """``(reflectivity, retroreflective, specular_fraction, specular_exponent)`` of hits on
        ``geometry`` ids (any shape; ``primitive`` their triangle within it, needed when
        ``face_values`` is not empty)."""
        if self.reflectivity.shape[0] == 0:  # a scene without geometries: the default everywhere
            shape = geometry.shape
            return np.full(shape, self.default), np.zeros(shape, dtype=bool), np.zeros(shape), np.ones(shape)
        known, g = self._index(geometry)
        reflectivity = np.where(known, self.reflectivity[g], self.default)
        if self.face_values.shape[0] and primitive is not None:
            start = np.where(known, self.face_start[g], -1)
            has = (start >= 0) & (primitive >= 0)
            where = np.clip(start + primitive, 0, self.face_values.shape[0] - 1)
            reflectivity = np.where(has, self.face_values[where], reflectivity)
        retro = known & self.retroreflective[g]
        fraction = np.where(known, self.specular_fraction[g], 0.0)
        exponent = np.where(known, self.specular_exponent[g], 1.0)
        return reflectivity, retro, fraction, exponent

    @property
    def needs_primitives(self) -> bool:
        return bool(self.face_values.shape[0])


def brdf_factor(cosine: np.ndarray, fraction: np.ndarray, exponent: np.ndarray) -> np.ndarray:
    """The Phong factor ``(1 - k_s) cos theta + k_s max(cos 2 theta, 0)**n`` (module docstring);
    ``cos theta`` alone where ``k_s`` is 0."""
    cos_2theta = np.maximum(2.0 * cosine * cosine - 1.0, 0.0)
    with np.errstate(under="ignore"):
        lobe = np.power(cos_2theta, exponent)
    return (1.0 - fraction) * cosine + fraction * lobe


_warned: set[str] = set()


def _unknown(name: str, default: float, where: str) -> None:
    """Says once per process and name that a material is unknown and takes the default."""
    if name not in _warned:
        _warned.add(name)
        log.warning(
            "unknown material %r (%s): the default reflectivity %g is used; built in: %s",
            name,
            where,
            default,
            ", ".join(BUILTIN_MATERIALS),
        )


def file_surfaces(scene: Any) -> Sequence[FileSurface | None]:
    """What the scene's file said about each geometry (``scene.geometry_surfaces``), or nothing."""
    surfaces = getattr(scene, "geometry_surfaces", None)
    return surfaces or ()


def has_surfaces(scene: Any, materials: Any) -> bool:
    """True when a scan has any material to look up: the scan names some, or its file does."""
    return bool(materials) or any(s is not None and not s.empty for s in file_surfaces(scene))


def surface_table(
    reflectivity: Any,
    materials: Mapping[Any, Any] | None,
    scene: Any,
    wavelength_nm: float,
    geometry_count: int,
) -> SurfaceTable:
    """The :class:`SurfaceTable` of a scan (the module docstring gives the order). ``reflectivity``
    is the scan's, its names already resolved to ids (:func:`~sensorsim.sensors.measure.reflectivity_table`
    gives its default and numbers); ``materials`` maps geometry names or ids (and ``default``) to a
    material name or an inline mapping."""
    default, numbers = reflectivity_table(reflectivity)
    names_of_scene = list(getattr(scene, "geometry_names", None) or [])
    chosen: dict[int, Material] = {}
    default_material: Material | None = None
    for key, spec in (materials or {}).items():
        where = f"materials.{key}"
        material = material_of(where, spec)
        if material is None:
            _unknown(str(spec), default, where)
            continue
        if key == "default":
            default_material = material
            continue
        if isinstance(key, str):
            if key not in names_of_scene:
                raise InvalidInputError(
                    where, f"no geometry of that name in the scene ({', '.join(names_of_scene[:5])})"
                )
            chosen[names_of_scene.index(key)] = material
        elif int(key) >= geometry_count:
            raise InvalidInputError(where, f"no geometry {key} in the scene (it has {geometry_count})")
        else:
            chosen[int(key)] = material
    given_default = isinstance(reflectivity, (int, float)) or (
        isinstance(reflectivity, Mapping) and "default" in reflectivity
    )
    if default_material is not None and not given_default:
        default = default_material.reflectivity_at(wavelength_nm)

    count = geometry_count
    rho = np.full(count, default)
    retro = np.zeros(count, dtype=bool)
    fraction = np.zeros(count)
    exponent = np.ones(count)
    start = np.full(count, -1, dtype=np.int64)
    faces: list[np.ndarray] = []
    offset = 0
    surfaces = list(file_surfaces(scene))
    for g in range(count):
        explicit = (
            numbers is not None
            and g < numbers.shape[0]
            and (not isinstance(reflectivity, Mapping) or g in reflectivity)
        )
        if explicit:
            assert numbers is not None
            rho[g] = numbers[g]
            continue
        material = chosen.get(g)
        surface = surfaces[g] if g < len(surfaces) else None
        if material is None and surface is not None:
            if surface.face_albedo is not None:
                start[g] = offset
                faces.append(surface.face_albedo)
                offset += surface.face_albedo.shape[0]
            if surface.extras is not None:
                label = names_of_scene[g] if g < len(names_of_scene) else str(g)
                material = inline_material(f"scene.{label}.extras.sensorsim", surface.extras, name=label)
            elif surface.material is not None:
                material = builtin_material(surface.material)
                if material is None and surface.face_albedo is None:
                    _unknown(surface.material, default, f"geometry {g}'s material in the scene file")
        if material is None:
            continue
        rho[g] = material.reflectivity_at(wavelength_nm)
        retro[g] = material.retroreflective
        fraction[g] = material.specular_fraction
        exponent[g] = material.specular_exponent
    values = np.concatenate(faces) if faces else np.zeros(0)
    return SurfaceTable(default, rho, retro, fraction, exponent, start, values)
