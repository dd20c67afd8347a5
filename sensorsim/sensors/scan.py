"""The scan pipeline: plan -> blocks in firing order -> cast -> measure -> records.

:class:`ScanPipeline` is one scan of one sensor from one pose or trajectory, checked in full when
it is made (the config, the motion, frame, fields, reflectivity) before any ray is. It then hands
out the scan in the order the sensor fires: its rays in blocks (:func:`firing_blocks`), each
block cast (only the outputs the measurement needs) and gated (:class:`CastBlock`: every random
number drawn), then made into records. The CLI and the job runner take a whole scan
(:func:`scan`, an image and/or a cloud), the HTTP service takes it block by block
(:meth:`ScanPipeline.record_blocks`, or :meth:`ScanPipeline.cast_blocks` first and
:meth:`ScanPipeline.records` later when a file's header must declare the point count); all run
the same steps. No I/O: callers write what they get wherever they need it. The scene is a
parameter: anything with the ``cast_rays(origins, directions, t_min, t_max, *, outputs,
threads)`` of :class:`sensorsim.geometry.scene.Scene` (the float64 ``ReferenceScene`` stands in
for tests).

Point order. A cloud lists its points in firing order (see :mod:`sensorsim.sensors.firing`).
Blocks cut that same order and draw random numbers from one generator in that order, so the
concatenated blocks equal ``scan``'s cloud bit for bit, noise included.

Seeds. ``seed`` is an int (or a sequence of ints, as ``numpy.random.default_rng`` takes them:
a job passes ``[seed, sensor, frame]``, the service ``[seed, sweep]``), a
``numpy.random.Generator`` used as is, or None for fresh OS entropy (not reproducible).
``ideal=True`` draws nothing.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from sensorsim.errors import InvalidInputError
from sensorsim.geometry.hits import RayHits
from sensorsim.io.cloud import FRAMES, CloudMeta
from sensorsim.io.image import DepthImage, RangeImage
from sensorsim.sensors.actor_points import add_actor_fields, moves, split_fields
from sensorsim.sensors.beams import BeamSet
from sensorsim.sensors.config import DepthCameraConfig, PatternLidarConfig, SpinningLidarConfig
from sensorsim.sensors.depth_models import DepthView, apply_principle, needs_surface
from sensorsim.sensors.echoes import echo_returns, subray_outputs
from sensorsim.sensors.explain import Reason, explained_fields, thin_explanation, with_explanation
from sensorsim.sensors.firing import (
    FiringBlock,
    RayCaster,
    cast_runs,
    fires_in_beamset_order,
    firing_blocks,
)
from sensorsim.sensors.footprint import subray_directions
from sensorsim.sensors.lidar_physics import LidarPhysics, lidar_physics
from sensorsim.sensors.materials import (
    DEFAULT_WAVELENGTH_NM,
    SurfaceTable,
    check_materials,
    has_surfaces,
    surface_table,
)
from sensorsim.sensors.measure import (
    IMAGE_CHANNELS,
    INTENSITY_REFERENCE_RANGE_M,
    Fields,
    Reflectivity,
    Returns,
    cast_outputs,
    cloud_meta,
    echo_image,
    measure_image,
    measure_records,
    measure_returns,
    optional_fields,
    reflectivity_table,
)
from sensorsim.sensors.pose import Pose, Trajectory
from sensorsim.sensors.return_models import RangeReturns
from sensorsim.sensors.sensor_models import SensorModel, SensorSpec, make_beams, sensor_model
from sensorsim.sensors.weather import REASON_WEATHER_RETURN, Weather, WeatherModel, as_weather

PRODUCTS = ("cloud", "image")

#: What ``seed`` may be (see the module docstring).
Seed = int | Sequence[int] | np.random.Generator | None

#: What ``products`` may be: "cloud", "image", both, or None for the sensor's own.
Products = str | Sequence[str] | None


@dataclass(frozen=True)
class ScanResult:
    """What one scan measured.

    beams : the BeamSet that was cast. cloud : the point cloud (structured array) or None if not
    asked for. meta : the cloud's metadata (also for an image-only scan). image : the RangeImage
    (LiDAR) or DepthImage (depth camera), or None. seconds : wall time of each stage, ``rays``
    (make_beams and the firing order), ``cast`` and ``measure`` (with physics on: ``subrays``, the
    footprint's ray directions, before the cast; and ``echoes``, sub-ray hits to returns, and
    ``records`` instead of ``measure``).
    """

    beams: BeamSet
    cloud: np.ndarray | None
    meta: CloudMeta
    image: RangeImage | DepthImage | None
    seconds: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class ScanBlock:
    """One block of a streamed scan: ``cloud`` holds the points of firing-order positions
    ``start .. stop - 1`` (``stop - start`` rays cast), ``meta`` is the whole scan's."""

    cloud: np.ndarray
    meta: CloudMeta
    start: int
    stop: int


def make_rng(seed: Seed) -> np.random.Generator:
    """The generator of a scan (see the module docstring for what ``seed`` may be)."""
    if isinstance(seed, np.random.Generator):
        return seed
    if seed is not None:
        values = [seed] if not isinstance(seed, (Sequence, np.ndarray)) else list(seed)
        for value in values:
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
                raise InvalidInputError("seed", f"must be a non-negative integer (or a list of them), got {seed!r}")
    return np.random.default_rng(seed)


def resolve_reflectivity(spec: Reflectivity, scene: RayCaster) -> Reflectivity:
    """``spec`` with geometry names (str keys) turned into ids via ``scene.geometry_names``."""
    if not isinstance(spec, Mapping) or not any(isinstance(key, str) and key != "default" for key in spec):
        return spec
    names = list(getattr(scene, "geometry_names", None) or [])
    resolved: dict[int | str, float] = {}
    for key, value in spec.items():
        if isinstance(key, str) and key != "default":
            if key not in names:
                shown = ", ".join(names[:5]) + (" ..." if len(names) > 5 else "") if names else "the scene has no names"
                raise InvalidInputError(f"reflectivity.{key}", f"no geometry of that name in the scene ({shown})")
            resolved[names.index(key)] = value
        else:
            resolved[key] = value
    return resolved


def _surfaces(
    model: SensorModel, reflectivity: Reflectivity, materials: Mapping | None, scene: RayCaster
) -> SurfaceTable | None:
    """The scan's materials at the sensor's wavelength, or None when neither the scan nor the
    scene's file names any (today's number-per-geometry path, which never looks them up)."""
    check_materials(materials)
    if not has_surfaces(scene, materials):
        return None
    physics = getattr(model.config, "physics", None)
    wavelength = DEFAULT_WAVELENGTH_NM if physics is None else physics.wavelength_nm
    names = getattr(scene, "geometry_names", None) or []
    count = int(getattr(scene, "geometry_count", len(names)))
    return surface_table(reflectivity, materials, scene, wavelength, count)


def records_per_beam(sensor: SensorSpec | SensorModel, ideal: bool) -> int:
    """Records an organized scan has per beam: 2 for a LiDAR whose physics reports dual returns
    (and not ideal), else 1."""
    measurement = sensor_model(sensor).measurement
    physics = measurement.physics if isinstance(measurement, RangeReturns) else None
    return 1 if ideal or physics is None else physics.reports


def subrays_per_beam(sensor: SensorSpec | SensorModel, ideal: bool) -> int:
    """Rays a scan casts per beam: its footprint's sub-rays with physics on (and not ideal), else 1."""
    measurement = sensor_model(sensor).measurement
    physics = measurement.physics if isinstance(measurement, RangeReturns) else None
    return 1 if ideal or physics is None else physics.subrays


def _products(model: SensorModel, products: Products) -> tuple[str, ...]:
    if products is None:
        return (model.default_product,)
    wanted = (products,) if isinstance(products, str) else tuple(products)
    unknown = [p for p in wanted if p not in PRODUCTS]
    if unknown or not wanted:
        raise InvalidInputError("products", f"must name some of {', '.join(PRODUCTS)}, got {products!r}")
    return wanted


def _prepare(
    sensor: SensorSpec | SensorModel,
    pose_or_trajectory: Pose | Trajectory,
    reflectivity: Reflectivity,
    scene: RayCaster,
    frame: str,
    fields: Fields,
) -> tuple[SensorModel, Reflectivity]:
    """Everything checked before a ray is made: the sensor, the motion, the frame, fields, reflectivity."""
    model = sensor_model(sensor)
    if frame not in FRAMES:
        raise InvalidInputError("frame", f"must be one of {', '.join(FRAMES)}, got {frame!r}")
    optional_fields(fields)
    if not isinstance(pose_or_trajectory, (Pose, Trajectory)):
        raise InvalidInputError("pose", f"must be a Pose or a Trajectory, got {type(pose_or_trajectory).__name__}")
    reflectivity = resolve_reflectivity(reflectivity, scene)
    reflectivity_table(reflectivity)  # checked before any ray is made
    return model, reflectivity


def weather_physics(model: SensorModel, weather: Weather | None, ideal: bool) -> LidarPhysics | None:
    """The physics a scan of ``model`` in ``weather`` measures with: None without weather or for a
    depth camera (weather acts on LiDARs only); else the sensor's physics, turned on with its
    config's figures when the config has it off. Refuses an ideal scan and a LiDAR without
    ``physics.detection`` (weather enters through the detection model), naming ``weather``."""
    if weather is None or not isinstance(model.measurement, RangeReturns):
        return None
    if ideal:
        raise InvalidInputError("weather", "an ideal scan has no weather: leave out ideal or weather")
    config = getattr(model.config, "physics", None)
    if config is None or config.detection is None:
        raise InvalidInputError(
            "weather",
            f"needs the sensor's detection model, and sensor {model.name!r} has no physics.detection "
            "(give it one, e.g. {range_m: 100.0, reflectivity: 0.1}, or leave out weather)",
        )
    if model.measurement.physics is not None:
        return model.measurement.physics
    return lidar_physics(config.model_copy(update={"enabled": True}))


def principle_camera(model: SensorModel, ideal: bool) -> DepthCameraConfig | None:
    """The config of a depth camera whose principle model runs (it has one enabled and the scan
    is not ideal), else None. Such a camera makes its image only."""
    config = model.config
    if ideal or not isinstance(config, DepthCameraConfig):
        return None
    if config.principle is None or not config.principle.enabled:
        return None
    return config


@dataclass(frozen=True)
class CastBlock:
    """One block of a scan, cast and gated: its rays (``block``, firing order), their hits and
    their returns (which rays return, every random number drawn). ``count`` is its points
    without misses; :meth:`ScanPipeline.records` makes its records."""

    block: FiringBlock
    hits: RayHits
    returns: Returns
    #: (origins, directions) of each entry of ``returns`` when they are not the block's rays
    #: (physics on: one entry per reportable echo, each on its beam's axis)
    rays: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def start(self) -> int:
        return self.block.start

    @property
    def stop(self) -> int:
        return self.block.stop

    @property
    def count(self) -> int:
        return self.returns.count


class ScanPipeline:
    """One scan of ``scene`` by ``sensor`` from ``pose_or_trajectory``, planned (see the module docstring).

    sensor : a model, a config, a preset name, a YAML path or a mapping (:func:`sensor_model`).
    pose_or_trajectory : a Pose (standing still) or a Trajectory covering the scan (motion distortion).
    frame, fields, ideal, reflectivity, organized : as in :func:`sensorsim.sensors.measure.measure`
        (``reflectivity`` may also name geometries by ``scene.geometry_names``).
    explain : every beam gives its records, each with its reason and figures
        (:mod:`sensorsim.sensors.explain`): organized, with the explained fields added.
    materials : ``{geometry name or id, or "default": material name or inline material}``
        (:mod:`sensorsim.sensors.materials`); with the scene file's own materials, resolved at
        the sensor's wavelength into :attr:`surfaces`.
    seed : see the module docstring. threads : for every native stage, ray generation, cast and
        measurement alike (default: all cores). start_time_s : scan start on the trajectory's clock.
    weather : None, a :class:`~sensorsim.sensors.weather.Weather` or a mapping of its keys; on a
        LiDAR it needs the detection model and turns the sensor's physics on with its config's
        figures (a config without ``physics.detection`` is refused), and the cloud gains the
        ``weather_return`` field; a depth camera is not affected; an ideal scan refuses it.

    Every argument is checked here; the BeamSet is made when first needed (:attr:`beams`), and
    rays are cast only as blocks are asked for.
    """

    def __init__(
        self,
        scene: RayCaster,
        sensor: SensorSpec | SensorModel,
        pose_or_trajectory: Pose | Trajectory,
        *,
        frame: str = "sensor",
        fields: Fields = None,
        ideal: bool = False,
        seed: Seed = None,
        threads: int | None = None,
        start_time_s: float = 0.0,
        reflectivity: Reflectivity = None,
        organized: bool = False,
        materials: Mapping | None = None,
        explain: bool = False,
        weather: object = None,
    ):
        fields, self.actor_fields = split_fields(fields)
        self.explain = bool(explain)
        if self.explain:
            organized = True
            fields = explained_fields(optional_fields(fields))
        self.model, self.reflectivity = _prepare(sensor, pose_or_trajectory, reflectivity, scene, frame, fields)
        #: the scan's materials (None: none anywhere, the plain reflectivity applies)
        self.surfaces = _surfaces(self.model, self.reflectivity, materials, scene)
        if self.surfaces is not None:  # what a thin beam (physics off) reads: one number per geometry
            default, table = self.surfaces.per_geometry()
            self.reflectivity = {**{g: float(v) for g, v in enumerate(table)}, "default": default}
        self.weather = as_weather(weather)
        weather_physics(self.model, self.weather, bool(ideal))  # checked before any ray is made
        self.scene = scene
        self.motion = pose_or_trajectory
        self.frame = frame
        self.fields = fields
        self.ideal = bool(ideal)
        self.rng = None if ideal else make_rng(seed)
        self.threads = threads
        self.start_time_s = start_time_s
        self.organized = organized
        measurement = self.model.measurement
        #: the footprint, echo and detection model when the config turns it on and not ideal
        self.physics: LidarPhysics | None = None
        if not self.ideal and isinstance(measurement, RangeReturns):
            self.physics = measurement.physics
        #: the weather's effects on this LiDAR (None: no weather, or not a LiDAR)
        self.weather_model: WeatherModel | None = None
        if self.weather is not None and isinstance(measurement, RangeReturns):
            self._weather_on(measurement)
        if self.actor_fields and self.physics is not None:
            raise InvalidInputError(
                "fields",
                f"{', '.join(self.actor_fields)} with the sensor's physics on (echoes) are not made yet: set ideal",
            )

    def _weather_on(self, measurement: RangeReturns) -> None:
        """Weather acts through the detection model (:func:`weather_physics`); its particles draw
        from a key taken once from the scan's generator."""
        physics = weather_physics(self.model, self.weather, self.ideal)
        assert physics is not None and physics.detection is not None and self.weather is not None
        self.physics = physics
        config = self.model.config
        assert isinstance(config, (SpinningLidarConfig, PatternLidarConfig)) and config.physics is not None
        self.fields = tuple(optional_fields(self.fields)) + (REASON_WEATHER_RETURN,)
        assert self.rng is not None
        self.weather_model = WeatherModel(
            self.weather,
            detection=physics.detection,
            divergence_rad=1e-3 * float(np.mean(config.physics.divergence_pair_mrad)),
            range_min_m=measurement.range_min_m,
            range_max_m=measurement.range_max_m,
            key=self.rng.integers(0, 2**63, size=2, dtype=np.uint64),
        )

    @cached_property
    def beams(self) -> BeamSet:
        """The scan's rays (made once, whole: every block needs its pose)."""
        return make_beams(self.model, self.motion, self.start_time_s, self.threads)

    def meta(self) -> CloudMeta:
        """The cloud's metadata: the sensor and its pose at scan start."""
        return cloud_meta(self.beams, frame=self.frame, scan_start_s=self.start_time_s, config=self.model.config)

    def block_rays(self, about: int) -> int:
        """About ``about`` rays in whole runs (columns of a spinning head, rows of pixels or of a
        pattern otherwise); a run longer than that (a rosette's one row) is cut into ``about``."""
        run = self.model.firing_run
        return about if run > about else max(1, about // run) * run

    def _times(self, index: np.ndarray | None) -> np.ndarray | None:
        """The firing times (trajectory clock) of BeamSet rays ``index`` (None: all, in BeamSet
        order) when the scene moves (:mod:`sensorsim.sensors.actor_points`), else None."""
        if not moves(self.scene):
            return None
        time_s = self.beams.time_s if index is None else self.beams.time_s[index]
        return self.start_time_s + np.asarray(time_s, dtype=np.float64)

    def _cast(self, block: FiringBlock, outputs: list[str]) -> RayHits:
        return cast_runs(
            self.scene,
            block.origins,
            block.directions,
            block.run,
            float(self.beams.range_max_m),
            outputs,
            self.threads,
            self._times(block.index),
        )

    def cast_blocks(self, rays_per_block: int, proceed: Callable[[], bool] | None = None) -> Iterator[CastBlock]:
        """Each block of ``rays_per_block`` rays of the firing order (a spinning head's: whole
        columns), cast and gated when it is asked for. ``proceed()`` is asked before each block is
        cast; False ends the scan there (a client that has gone)."""
        self._no_principle_cloud()
        outputs = cast_outputs(self.fields, self.reflectivity)
        for block in firing_blocks(self.beams, rays_per_block, self.threads):
            if proceed is not None and not proceed():
                return
            yield self._cast_block(block, outputs)

    def _cast_block(self, block: FiringBlock, outputs: list[str]) -> CastBlock:
        """One block cast and gated: one ray per beam, or (physics on) every beam's sub-rays."""
        if self.physics is not None:
            return self._cast_echoes(block, self.physics)
        hits = self._cast(block, outputs)
        return CastBlock(block, hits, self._thin_returns(block, hits))

    def _thin_returns(self, block: FiringBlock, hits: RayHits) -> Returns:
        """The returns of one ray per beam, explained when asked."""
        returns = measure_returns(
            self.beams, hits, ideal=self.ideal, rng=self.rng, index=block.index, threads=self.threads
        )
        if self.explain:
            measurement = self.model.measurement
            low, high = (
                (measurement.range_min_m, measurement.range_max_m)
                if isinstance(measurement, RangeReturns)
                else (measurement.depth_min_m, measurement.depth_max_m)
            )
            gauge = returns.range_m if returns.depth_m is None else returns.depth_m
            sigma = measurement.noise_sigma_m if isinstance(measurement, RangeReturns) and not self.ideal else 0.0
            default, table = reflectivity_table(self.reflectivity)
            rho = np.full(block.index.shape[0], default)
            if table is not None and hits.geometry_ids is not None:
                geometry = np.asarray(hits.geometry_ids)
                known = (geometry >= 0) & (geometry < table.shape[0])
                rho = np.where(known, table[np.clip(geometry, 0, table.shape[0] - 1)], default)
            returns.explanation = thin_explanation(hits.t_hit, gauge, returns.valid, low, high, sigma, rho)
            self._refine_misses(returns, block.origins, block.directions, 1)
        return returns

    def _refine_misses(self, returns: Returns, origins: np.ndarray, directions: np.ndarray, reports: int) -> None:
        """The beams that hit nothing within the range limit, cast again without it: a surface
        beyond makes their reason out_of_range (see :mod:`sensorsim.sensors.explain`)."""
        explanation = returns.explanation
        assert explanation is not None
        missed = np.flatnonzero(explanation.reason == Reason.NO_HIT)
        if missed.shape[0] == 0:
            return
        beams = missed // reports
        again = self.scene.cast_rays(
            origins[beams], directions[beams], 0.0, np.inf, outputs=["t_hit"], threads=self.threads
        )
        explanation.refine_misses(np.asarray(again.t_hit, dtype=np.float64), missed)

    def _cast_echoes(self, block: FiringBlock, physics: LidarPhysics) -> CastBlock:
        """Every beam's sub-rays cast adjacent (so the core's packets form), then made into echoes
        and returns (:mod:`sensorsim.sensors.echoes`)."""
        hits, directions = self._cast_subrays(block, physics)
        return self._echo_block(block, physics, hits, directions)

    def _cast_subrays(self, block: FiringBlock, physics: LidarPhysics) -> tuple[RayHits, np.ndarray]:
        """The hits of the block's sub-rays (N per beam, beam-major) and their directions."""
        origins, directions = self._subray_rays(block, physics)
        return self._cast_subray_rays(block, physics, origins, directions), directions

    def _subray_rays(self, block: FiringBlock, physics: LidarPhysics) -> tuple[np.ndarray, np.ndarray]:
        """(origins, directions) of the block's sub-rays, N per beam, beam-major."""
        count = physics.subrays
        if count == 1:
            return block.origins, block.directions
        up = self.beams.pose.rotation_matrix[:, 2]
        return np.repeat(block.origins, count, axis=0), subray_directions(block.directions, up, physics.offsets)

    def _cast_subray_rays(
        self, block: FiringBlock, physics: LidarPhysics, origins: np.ndarray, directions: np.ndarray
    ) -> RayHits:
        outputs = subray_outputs(optional_fields(self.fields), self.reflectivity, self.surfaces)
        times = self._times(block.index)  # each ray's firing time, for a scene whose actors move
        return cast_runs(
            self.scene,
            origins,
            directions,
            block.run * physics.subrays,
            float(self.beams.range_max_m),
            outputs,
            self.threads,
            None if times is None else np.repeat(times, physics.subrays),
        )

    def _echo_block(
        self, block: FiringBlock, physics: LidarPhysics, hits: RayHits, directions: np.ndarray
    ) -> CastBlock:
        measurement = self.model.measurement
        assert isinstance(measurement, RangeReturns)
        weather = None
        if self.weather_model is not None:
            beam_t = np.asarray(hits.t_hit, dtype=np.float64).reshape(block.index.shape[0], physics.subrays)
            positions = block.start + np.arange(block.index.shape[0])
            weather = self.weather_model.echoes(
                np.max(np.where(np.isfinite(beam_t), beam_t, np.inf), axis=1), positions
            )
        point_hits, returns = echo_returns(
            measurement,
            physics,
            block.index,
            hits,
            directions,
            self.reflectivity,
            self.rng,
            self.surfaces,
            explain=self.explain,
            weather=weather,
        )
        reports = physics.reports
        if self.explain:
            self._refine_misses(returns, block.origins, block.directions, reports)
        rays = (block.origins, block.directions)
        if reports > 1:
            rays = (np.repeat(block.origins, reports, axis=0), np.repeat(block.directions, reports, axis=0))
        return CastBlock(block, point_hits, returns, rays)

    def records(self, cast: CastBlock) -> np.ndarray:
        """The cloud records of a cast block (its points in firing order)."""
        block = cast.block
        rays = cast.rays if cast.rays is not None else (block.origins, block.directions)
        cloud = measure_records(
            self.beams,
            cast.hits,
            cast.returns,
            frame=self.frame,
            fields=self.fields,
            organized=self.organized,
            reflectivity=self.reflectivity,
            rays=rays,
            threads=self.threads,
        )
        if cast.returns.explanation is not None:
            cloud = with_explanation(cloud, cast.returns.explanation)
        if not self.actor_fields:
            return cloud
        valid = cast.returns.valid
        rows = np.arange(valid.shape[0]) if self.organized else np.flatnonzero(valid)
        return add_actor_fields(cloud, self.actor_fields, self.scene, cast.hits, rays, self._times(block.index), rows)

    def record_blocks(self, rays_per_block: int, proceed: Callable[[], bool] | None = None) -> Iterator[ScanBlock]:
        """The cloud, block by block, each block cast and measured when it is asked for."""
        meta: CloudMeta | None = None
        for cast in self.cast_blocks(rays_per_block, proceed):
            if meta is None:
                meta = self.meta()
            yield ScanBlock(cloud=self.records(cast), meta=meta, start=cast.start, stop=cast.stop)

    @cached_property
    def principle(self) -> DepthCameraConfig | None:
        """The depth camera's config when its principle model runs (:func:`principle_camera`)."""
        return principle_camera(self.model, self.ideal)

    def _surface_channels(self) -> tuple[str, ...]:
        """The image channels the principle model reads (they leave the image unless asked for)."""
        config = self.principle
        if config is None:
            return ()
        reflectance, incidence = needs_surface(config)
        return (("intensity", "range") if reflectance else ()) + (("incidence_deg",) if incidence else ())

    def _image_fields(self) -> tuple[str, ...]:
        return tuple(optional_fields(self.fields, allowed=IMAGE_CHANNELS)) + self._surface_channels()

    def _no_principle_cloud(self) -> None:
        if self.principle is not None:
            raise InvalidInputError(
                "products",
                f"depth camera {self.model.name!r} models its principle "
                f"({self.principle.principle.kind if self.principle.principle else ''}) in its image: "
                "ask for the image, or set ideal",
            )

    def _principled(self, image: DepthImage, config: DepthCameraConfig) -> DepthImage:
        """``image`` as the config's principle model reports it (:mod:`sensorsim.sensors.depth_models`)."""
        channels = dict(image.channels)
        reflectance = incidence = None
        if "intensity" in self._surface_channels():
            # the intensity channel is rho cos(theta) (R_ref / max(r, R_ref))**2: undo the range term
            distance = np.asarray(channels["range"], dtype=np.float64)
            scale = (
                np.maximum(np.nan_to_num(distance, nan=0.0), INTENSITY_REFERENCE_RANGE_M) / INTENSITY_REFERENCE_RANGE_M
            ) ** 2
            reflectance = np.asarray(channels["intensity"], dtype=np.float64) * scale
        if "incidence_deg" in self._surface_channels():
            incidence = np.radians(np.asarray(channels["incidence_deg"], dtype=np.float64))
        pose = self.beams.pose
        t_max = float(self.beams.range_max_m)

        def cast(origins: np.ndarray, directions: np.ndarray) -> np.ndarray:
            hits = cast_runs(self.scene, origins, directions, 1, t_max, ["t_hit"], self.threads)
            return np.asarray(hits.t_hit, dtype=np.float64)

        view = DepthView(
            depth_m=np.asarray(image.values, dtype=np.float64),
            intrinsics=config.intrinsics,
            position=np.asarray(pose.position, dtype=np.float64),
            rotation=np.asarray(pose.rotation_matrix, dtype=np.float64),
            cast=cast,
            reflectance=reflectance,
            incidence_rad=incidence,
        )
        assert self.rng is not None
        values = apply_principle(config, view, self.rng)
        asked = optional_fields(self.fields, allowed=IMAGE_CHANNELS)
        kept = {name: channel for name, channel in channels.items() if name in asked}
        return DepthImage(values, image.meta, kept)

    def image(self, *, in_firing_order: bool = True) -> RangeImage | DepthImage:
        """The scan's image: a depth camera's z-depth, a LiDAR's range image. The rays draw their
        random numbers in firing order, as :func:`scan` does, or (``in_firing_order=False``) in the
        image's row-major order, as the service's depth route always has (the two differ only for
        a spinning head with noise or dropout)."""
        beams = self.beams
        outputs = cast_outputs(self._image_fields(), self.reflectivity, intensity=False)
        if self.physics is not None:  # drawn in firing order, as the cloud's points are
            block = next(firing_blocks(beams, beams.ray_count, self.threads))
            return self._echo_image(self._cast_echoes(block, self.physics))
        if in_firing_order:
            block = next(firing_blocks(beams, beams.ray_count, self.threads))
            return self._image(self._cast(block, outputs), block.index)
        hits = cast_runs(
            self.scene,
            beams.origins,
            beams.directions,
            beams.shape[1],
            float(beams.range_max_m),
            outputs,
            self.threads,
            self._times(None),
        )
        return self._image(hits, None)

    def _echo_image(self, cast: CastBlock) -> RangeImage:
        """The range image of a block cast with physics on: each beam's nearest reported point
        (:func:`~sensorsim.sensors.measure.echo_image`)."""
        assert self.physics is not None
        return echo_image(
            self.beams,
            cast.hits,
            cast.returns,
            self.physics.reports,
            fields=optional_fields(self.fields, allowed=IMAGE_CHANNELS),
            reflectivity=self.reflectivity,
            scan_start_s=self.start_time_s,
        )

    def _image(self, hits: RayHits, order: np.ndarray | None) -> RangeImage | DepthImage:
        """``order`` None: the hits are in the BeamSet's order; else the firing order they were cast in."""
        index = None if order is None or fires_in_beamset_order(self.beams) else order
        image = measure_image(  # index None: the BeamSet's order, which lets the image be written in place
            self.beams,
            hits,
            fields=self._image_fields(),
            ideal=self.ideal,
            rng=self.rng,
            reflectivity=self.reflectivity,
            index=index,
            scan_start_s=self.start_time_s,
            threads=self.threads,
        )
        config = self.principle
        if config is not None and isinstance(image, DepthImage):
            return self._principled(image, config)
        return image

    def result(self, products: Products = None) -> ScanResult:
        """The whole scan, cast once: the cloud, the image or both (``products``; default the
        sensor's own, a LiDAR's cloud or a camera's image); ``fields`` are the cloud's optional
        fields and the image's extra channels alike."""
        wanted = _products(self.model, products)
        if "image" in wanted:
            if self.explain:
                raise InvalidInputError("explain", "explains the records of a point cloud: ask for the cloud")
        if "cloud" in wanted:
            self._no_principle_cloud()
        started = time.perf_counter()
        beams = self.beams
        block = next(firing_blocks(beams, beams.ray_count, self.threads))
        made = time.perf_counter()

        if self.physics is not None:  # one cast and one draw of the echoes for the cloud and the image alike
            origins, directions = self._subray_rays(block, self.physics)
            footprint = time.perf_counter()
            subray_hits = self._cast_subray_rays(block, self.physics, origins, directions)
            cast = time.perf_counter()
            echoes = self._echo_block(block, self.physics, subray_hits, directions)
            measured = time.perf_counter()
            physics_cloud = self.records(echoes) if "cloud" in wanted else None
            physics_image = self._echo_image(echoes) if "image" in wanted else None
            done = time.perf_counter()
            seconds = {
                "rays": made - started,
                "subrays": footprint - made,
                "cast": cast - footprint,
                "echoes": measured - cast,
                "records": done - measured,
            }
            return ScanResult(beams=beams, cloud=physics_cloud, meta=self.meta(), image=physics_image, seconds=seconds)
        fields = self._image_fields() if "image" in wanted and self.principle is not None else self.fields
        hits = self._cast(block, cast_outputs(fields, self.reflectivity, intensity="cloud" in wanted))
        cast = time.perf_counter()

        cloud, image = None, None
        rng = self.rng
        state = rng.bit_generator.state if rng is not None and len(wanted) > 1 else None
        if "cloud" in wanted:
            cloud = self.records(CastBlock(block, hits, self._thin_returns(block, hits)))
        if "image" in wanted:
            if state is not None and rng is not None:
                rng.bit_generator.state = state  # the image reports the very returns the cloud holds
            image = self._image(hits, block.index)
        meta = self.meta()
        done = time.perf_counter()
        seconds = {"rays": made - started, "cast": cast - made, "measure": done - cast}
        return ScanResult(beams=beams, cloud=cloud, meta=meta, image=image, seconds=seconds)


def scan(
    scene: RayCaster,
    sensor: SensorSpec | SensorModel,
    pose_or_trajectory: Pose | Trajectory,
    *,
    frame: str = "sensor",
    fields: Fields = None,
    ideal: bool = False,
    seed: Seed = None,
    threads: int | None = None,
    start_time_s: float = 0.0,
    reflectivity: Reflectivity = None,
    products: Products = None,
    organized: bool = False,
    materials: Mapping | None = None,
    explain: bool = False,
    weather: object = None,
) -> ScanResult:
    """Scan ``scene`` once with ``sensor`` from ``pose_or_trajectory``: :meth:`ScanPipeline.result`.

    Arguments as :class:`ScanPipeline` (``weather`` included); products : "cloud", "image" or both (default: the cloud
    for a LiDAR, the image for a depth camera).
    """
    pipeline = ScanPipeline(
        scene,
        sensor,
        pose_or_trajectory,
        frame=frame,
        fields=fields,
        ideal=ideal,
        seed=seed,
        threads=threads,
        start_time_s=start_time_s,
        reflectivity=reflectivity,
        organized=organized,
        materials=materials,
        explain=explain,
        weather=weather,
    )
    return pipeline.result(products)


def scan_blocks(
    scene: RayCaster,
    sensor: SensorSpec | SensorModel,
    pose_or_trajectory: Pose | Trajectory,
    *,
    columns_per_block: int = 256,
    frame: str = "sensor",
    fields: Fields = None,
    ideal: bool = False,
    seed: Seed = None,
    threads: int | None = None,
    start_time_s: float = 0.0,
    reflectivity: Reflectivity = None,
    organized: bool = False,
    materials: Mapping | None = None,
    explain: bool = False,
    weather: object = None,
) -> Iterator[ScanBlock]:
    """The cloud of one scan, block by block, each block cast and measured when it is asked for.

    A block is ``columns_per_block * rows`` consecutive rays of the firing order: for a spinning
    LiDAR, exactly ``columns_per_block`` whole columns (the last block may be shorter). Arguments
    as :func:`scan`; the blocks put together equal ``scan(...).cloud``.
    """
    if (
        isinstance(columns_per_block, bool)
        or not isinstance(columns_per_block, (int, np.integer))
        or columns_per_block < 1
    ):
        raise InvalidInputError("columns_per_block", f"must be a positive integer, got {columns_per_block!r}")
    pipeline = ScanPipeline(
        scene,
        sensor,
        pose_or_trajectory,
        frame=frame,
        fields=fields,
        ideal=ideal,
        seed=seed,
        threads=threads,
        start_time_s=start_time_s,
        reflectivity=reflectivity,
        organized=organized,
        materials=materials,
        explain=explain,
        weather=weather,
    )
    yield from pipeline.record_blocks(int(columns_per_block) * pipeline.model.shape[0])
