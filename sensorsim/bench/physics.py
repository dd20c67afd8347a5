"""``sensorsim bench physics``: the LiDAR physics model's figures beside the published ones, and its cost.

The report is a list of sections (:data:`SECTIONS`, each a function of a :class:`Context` that
returns its tables and may add a chart); ``--sections`` picks some. Each table prints the model's
figure, or a figure measured from seeded scans of simple scenes, beside the datasheet's or the
reference code's (the physics note's checks, with their sources in the table's note):

- ``footprint``: sub-ray counts against HELIOS++'s, the VLP-16 footprint at 20 m against RGL's;
- ``echoes``: the band of beam offsets from an edge where the VLP-16's dual mode gives two points;
- ``detection``: each preset's range at 90 % detection against its datasheet figures, and the
  share of beams detected on a head-on wall measured against the model's P_d;
- ``sigma``: the range sigma against SNR, model and measured, against the OS1 datasheet's table;
- ``materials``: built-in reflectances against the ASTER values; a retroreflective sign's bloom;
- ``weather``: fog, rain and snow: extinction against the published laws, a wall's share and the
  false returns' share and range against visibility and rain rate (``physics_weather``);
- ``depth``: the depth cameras' principles: D4xx RMS, MinZ and edge band, Nguyen's and Redwood's
  sigma, the ToF sigma, each against its formula (``physics_depth``);
- ``speed``: Mbeams/s and Mrays/s with physics off and on (1, 7, 19 sub-rays, dual), the echo
  stage's share (best of ``--repeat``; the machine is shared: read ratios).

Another module adds a section by appending ``(name, function)`` to :data:`SECTIONS`. With
matplotlib installed (the ``[bench]`` extra), ``--png FILE`` draws the sections' charts.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from sensorsim.bench import physics_depth, physics_weather
from sensorsim.commands.arguments import name_list, positive_int
from sensorsim.errors import InvalidInputError
from sensorsim.geometry.scene import Scene
from sensorsim.scenes import street
from sensorsim.sensors import Pose, load_sensor
from sensorsim.sensors.detection import DetectionModel, RangeSigma
from sensorsim.sensors.footprint import subray_directions, subray_layout
from sensorsim.sensors.materials import BUILTIN_MATERIALS
from sensorsim.sensors.scan import scan

OS1_SIGMA_TABLE = ((12.0, 0.10), (100.0, 0.03), (250.0, 0.015))


@dataclass
class Table:
    """One printed table: its title, column names, rows of printed cells, and where its numbers come from."""

    title: str
    columns: tuple[str, ...]
    rows: Sequence[tuple[str, ...]]
    note: str = ""


@dataclass
class Context:
    """What every section gets: the run's options, and where it may leave a chart and figures."""

    quick: bool = False
    repeat: int = 3
    threads: int | None = None
    #: (title, draw(axes)) of the charts the PNG holds
    charts: list[tuple[str, Callable[[Any], None]]] = field(default_factory=list)
    #: figures for --json, by section
    figures: dict[str, Any] = field(default_factory=dict)


Section = Callable[[Context], list[Table]]


def quad(x: float, y0: float, y1: float, z0: float, z1: float) -> tuple[np.ndarray, np.ndarray]:
    """A rectangle in the plane x = ``x`` (two triangles)."""
    vertices = np.array([[x, y0, z0], [x, y1, z0], [x, y1, z1], [x, y0, z1]], dtype=float)
    return vertices, np.array([[0, 1, 2], [0, 2, 3]])


def raster(name: str, h_fov_deg: float, v_fov_deg: float, rows: int, columns: int, **fields: Any) -> Any:
    """A flash raster LiDAR config (all beams at once), with ``fields`` (physics, range gate...)."""
    data: dict[str, Any] = dict(
        type="pattern_lidar",
        name=name,
        scan_duration_s=0.0,
        range_min_m=0.5,
        range_max_m=300.0,
        pattern=dict(kind="raster", h_fov_deg=h_fov_deg, v_fov_deg=v_fov_deg, rows=rows, columns=columns),
    )
    data.update(fields)
    return load_sensor(data)


def detection_of(preset: str) -> DetectionModel:
    """The detection model of a preset's physics block."""
    physics = getattr(load_sensor(preset), "physics", None)
    if physics is None or physics.detection is None:
        raise InvalidInputError("preset", f"{preset} has no detection model")
    return DetectionModel.from_config(physics.detection)


def column_azimuths_deg(h_fov_deg: float, columns: int) -> np.ndarray:
    """The azimuth of each column of a raster: the centres of its grid cells, column 0 on the +y side."""
    return 0.5 * h_fov_deg - (np.arange(columns) + 0.5) * (h_fov_deg / columns)


def physics_of(preset: str, **changes: Any) -> dict[str, Any]:
    """A preset's physics block, turned on, with ``changes``."""
    physics = load_sensor(preset).model_dump()["physics"]
    return {**physics, "enabled": True, **changes}


# ---------------------------------------------------------------- sections


def footprint_section(context: Context) -> list[Table]:
    helios = {1: 1, 2: 7, 3: 19, 4: 37, 5: 62}  # ScanningDevice::prepareSimulation, physics note 1.2
    counts = Table(
        "Footprint sub-rays per ring count Q",
        ("Q", "sub-rays (model)", "HELIOS++"),
        [(str(q), str(subray_layout(n, 1e-3, 1e-3)[0].shape[0]), str(n)) for q, n in helios.items()],
        "HELIOS++ src/scanner/ScanningDevice.cpp: ring k holds floor(2 pi k) sub-rays, 1 at k = 0",
    )
    # VLP-16 3.0 x 1.5 mrad at 20 m, measured on a wall from the cast sub-rays
    wall = Scene(*quad(20.0, -5.0, 5.0, -5.0, 5.0))
    offsets, _ = subray_layout(19, 3.0e-3, 1.5e-3)
    directions = subray_directions(np.array([[1.0, 0.0, 0.0]]), np.array([0.0, 0.0, 1.0]), offsets)
    hits = wall.cast_rays(np.zeros_like(directions), directions)
    points = directions * hits.t_hit[:, None].astype(np.float64)
    width = 0.5 * (points[:, 1].max() - points[:, 1].min()) * 1e3
    height = 0.5 * (points[:, 2].max() - points[:, 2].min()) * 1e3
    spot = Table(
        "VLP-16 footprint at 20 m (3.0 x 1.5 mrad full 1/e^2): outer ring half-axes, mm",
        ("axis", "measured (cast sub-rays)", "RGL"),
        [("horizontal", f"{width:.2f}", "30.00"), ("vertical", f"{height:.2f}", "15.00")],
        "RGL test/src/graph/multiReturnTest.cpp constants (physics note 1.4); the outer ring lies on the 1/e^2 edge",
    )
    context.figures["footprint"] = {"half_width_mm": width, "half_height_mm": height}
    return [counts, spot]


def echoes_section(context: Context) -> list[Table]:
    # T-BD2 of the physics note: a half-plane at 20 m (y >= edge) before a wall at 25 m; beams
    # whose axis passes within the footprint's horizontal half-width (30.0 mm) of the edge give two
    # points in the Velodyne dual mode, every other beam one.
    edge = 0.0
    near = quad(20.0, edge, 20.0, -20.0, 20.0)
    far = quad(25.0, -30.0, 30.0, -30.0, 30.0)
    scene = Scene.from_meshes([near, far])
    columns = 241 if context.quick else 1201
    span_deg = math.degrees(math.atan(0.1 / 20.0)) * 2.0  # +-100 mm at 20 m
    physics = physics_of("velodyne_vlp16", return_mode="dual")
    config = raster("vlp16_edge", span_deg, 0.01, 1, columns, physics=physics, range_resolution_m=0.0)
    cloud = scan(scene, config, Pose(), seed=0, organized=True, fields=["number_of_returns"]).cloud
    assert cloud is not None
    axis = column_azimuths_deg(span_deg, columns)
    offset_mm = 20.0 * np.tan(np.radians(axis)) * 1e3
    twice = cloud["number_of_returns"].reshape(columns, 2)[:, 0] == 2
    low, high = (offset_mm[twice].min(), offset_mm[twice].max()) if twice.any() else (math.nan, math.nan)
    step = abs(offset_mm[1] - offset_mm[0])
    table = Table(
        "Dual returns at an edge (VLP-16, 20 m half-plane over a 25 m wall): axis offsets that give two points, mm",
        ("", "measured", "predicted"),
        [
            ("lowest offset", f"{low:.2f}", "-30.00"),
            ("highest offset", f"{high:.2f}", "30.00"),
            ("beams with two points", f"{int(twice.sum())} of {columns}", f"about {int(60.0 / step)}"),
        ],
        f"physics note 1.6 test 2 (RGL's 19-vertex ring: -29.59 .. 30.00 mm; ours: 12 sub-rays on the 1/e^2 "
        f"ring, +-30.00 mm); beams {step:.2f} mm apart at 20 m",
    )
    context.figures["echoes"] = {"low_mm": low, "high_mm": high, "two_point_beams": int(twice.sum())}
    return [table]


def _wall_share(config: Any, distance: float, reflectivity: float, seeds: int) -> float:
    """Share of a raster's beams detected on a head-on wall (filling every beam) at ``distance``."""
    scene = Scene(*quad(distance, -50.0, 50.0, -50.0, 50.0))
    detected = total = 0
    for seed in range(seeds):
        cloud = scan(scene, config, Pose(), seed=seed, organized=True, reflectivity=reflectivity).cloud
        assert cloud is not None
        detected += int(np.count_nonzero(np.isfinite(cloud["x"])))
        total += cloud.shape[0]
    return detected / total


def detection_section(context: Context) -> list[Table]:
    # datasheet "range at reflectivity" figures beside the calibrated model's R90 (physics note 2.3)
    published = [
        ("ouster_os1_64", 0.1, "40", "OS1 datasheet (calibration point)"),
        ("ouster_os1_64", 0.8, "120", "OS1 datasheet"),
        ("livox_mid40", 0.1, "90", "Mid series manual table 1.2.1 (calibration point)"),
        ("livox_mid40", 0.2, "130", "Mid series manual table 1.2.1"),
        ("livox_mid40", 0.8, "260", "Mid series manual table 1.2.1"),
        ("velodyne_hdl64e", 0.1, "50", "HDL-64E datasheet (calibration point)"),
        ("velodyne_hdl64e", 0.8, "120 (cars, foliage)", "HDL-64E datasheet"),
        ("hesai_pandar64", 0.1, "200", "Pandar64 manual (calibration point)"),
    ]
    rows = []
    for preset, rho, datasheet, source in published:
        model = detection_of(preset)
        rows.append((preset, f"{rho:.0%}", f"{model.range_at(rho, 0.9):.1f}", datasheet, source))
    ranges = Table(
        "Range at 90 % detection probability, head-on Lambertian target filling the beam, m",
        ("preset", "reflectivity", "model R90", "datasheet", "source"),
        rows,
        "P_d = Phi(SNR - k), SNR = SNR_ref (rho / rho_ref) (R_ref / R)^2, calibrated at the datasheet's 10 % figure",
    )
    # measured: the share of beams an OS1-calibrated raster detects on a head-on wall
    os1 = physics_of("ouster_os1_64", subrays=1)
    config = raster("os1_wall", 1.0, 1.0, 30 if context.quick else 60, 30 if context.quick else 60, physics=os1)
    model = detection_of("ouster_os1_64")
    seeds = 1 if context.quick else 3
    measured = []
    curve: list[tuple[float, float, float, float]] = []
    for rho, distances in ((0.1, (30.0, 40.0, 45.0, 50.0, 60.0)), (0.8, (90.0, 113.1, 120.0, 170.0))):
        for distance in distances:
            share = _wall_share(config, distance, rho, seeds)
            p_d = float(model.probability(model.snr(np.array([rho / distance**2])))[0])
            measured.append((f"{rho:.0%}", f"{distance:g}", f"{share:.3f}", f"{p_d:.3f}"))
            curve.append((rho, distance, share, p_d))
    walls = Table(
        "Share of beams detected on a head-on wall (OS1 calibration: 10 % at 40 m, P_fa 1e-4, P_d 0.9)",
        ("reflectivity", "range m", "measured", "model P_d"),
        measured,
        "physics note 2.3: P_d(10 %) = 0.592 / 0.302 / 0.067 at 45 / 50 / 60 m; 0.90 at 113.1 m and 0.766 at 120 m "
        f"for 80 %; measured over {config.ray_count * seeds} beams a row (1 sub-ray: the beam fills the wall)",
    )

    def draw(axes: Any) -> None:
        for rho in (0.1, 0.8):
            line = np.linspace(5.0, 200.0, 300)
            axes.plot(line, model.probability(model.snr(rho / line**2)), label=f"model, {rho:.0%}")
            points = [(d, s) for r, d, s, _ in curve if r == rho]
            axes.plot([d for d, _ in points], [s for _, s in points], "o", label=f"measured, {rho:.0%}")
        axes.set_xlabel("range, m")
        axes.set_ylabel("detection probability")
        axes.legend()

    context.charts.append(("OS1 calibration: detection against range", draw))
    context.figures["detection"] = {"walls": curve}
    return [ranges, walls]


def sigma_section(context: Context) -> list[Table]:
    sigma = RangeSigma(snr=tuple(s for s, _ in OS1_SIGMA_TABLE), sigma_m=tuple(m for _, m in OS1_SIGMA_TABLE))
    physics = dict(detection=dict(range_m=40.0, reflectivity=0.1), range_sigma_snr=[list(p) for p in OS1_SIGMA_TABLE])
    side = 30 if context.quick else 60
    config = raster("os1_sigma", 1.0, 1.0, side, side, physics=physics)
    model = detection_of("ouster_os1_64")  # the same calibration as the raster: 10 % at 40 m
    rows = []
    for snr, published in ((12.0, 0.10), (100.0, 0.03), (300.0, 0.015)):
        distance = 40.0 * math.sqrt(model.snr_ref * 8.0 / snr)  # an 80 % wall at that SNR
        scene = Scene(*quad(distance, -5.0, 5.0, -5.0, 5.0))
        exact = scan(scene, config, Pose(), ideal=True, organized=True, fields=["range"]).cloud
        noisy = scan(scene, config, Pose(), seed=11, organized=True, fields=["range"], reflectivity=0.8).cloud
        assert exact is not None and noisy is not None
        kept = np.isfinite(noisy["range"])
        residual = noisy["range"][kept].astype(np.float64) - exact["range"][kept].astype(np.float64)
        rows.append(
            (
                f"{snr:g}",
                f"{distance:.1f}",
                f"{float(sigma(np.array([snr]))[0]):.4f}",
                f"{residual.std():.4f}",
                f"{published:g}",
            )
        )
    return [
        Table(
            "Range sigma against SNR (OS1 calibration), m",
            ("SNR", "wall at m", "model", f"measured ({side * side} beams)", "OS1 datasheet"),
            rows,
            "OS1 Gen1 datasheet repeatability: +-10 cm at SNR 12, +-3 cm at 100, +-1.5 cm above 250 (physics note 2.2)",
        )
    ]


#: the physics note's table 5.1 (ASTER spectra as HELIOS++ reads them), percent
ASTER_TABLE = {
    "asphalt": (26.87, 27.76, 36.16),
    "grass": (49.67, 50.86, 24.27),
    "conifer": (51.51, 51.51, 18.78),
    "pine_wood": (91.65, 91.83, 56.49),
    "aluminium_weathered": (53.81, 59.57, 81.32),
    "red_asphalt_shingle": (6.71, 7.03, 7.01),
}


def materials_section(context: Context) -> list[Table]:
    rows = []
    for name, (a, b, c) in ASTER_TABLE.items():
        material = BUILTIN_MATERIALS[name]
        ours = [100.0 * material.albedo_at(w) for w in (850.0, 905.0, 1550.0)]
        rows.append((name, *(f"{v:.2f}" for v in ours), f"{a:.2f} / {b:.2f} / {c:.2f}"))
    table = Table(
        "Built-in reflectances, % at 850 / 905 / 1550 nm",
        ("material", "850", "905", "1550", "ASTER (note 5.1)"),
        rows,
        "HELIOS++ python/pyhelios/data/spectra, linear interpolation as SpectralLibrary::readFileAster",
    )
    # bloom: a 0.6 m square sign at 50 m before a wall at 60 m, seen by a fine raster with the
    # OS1-64's footprint (3.86 mrad: 19.3 cm across at 50 m); the strongest echo of each beam
    sign = quad(50.0, -0.3, 0.3, -0.3, 0.3)
    wall = quad(60.0, -30.0, 30.0, -30.0, 30.0)
    scene = Scene.from_meshes([sign, wall])
    columns = 81 if context.quick else 161
    span = math.degrees(math.atan(0.6 / 50.0)) * 2.0  # +-0.6 m at 50 m
    physics = physics_of("ouster_os1_64", return_mode="strongest")
    config = raster("os1_sign", span, 0.01, 1, columns, physics=physics, range_max_m=200.0)
    widths = []
    footprint = 2.0 * 50.0 * math.tan(0.5 * 3.86e-3)
    for label, materials in (
        ("white paint (diffuse 80 %)", {0: {"reflectivity": 0.8}, 1: {"reflectivity": 0.8}}),
        ("retroreflective sheeting", {0: "retroreflective_sheeting", 1: {"reflectivity": 0.8}}),
    ):
        cloud = scan(scene, config, Pose(), seed=0, organized=True, materials=materials, fields=["range"]).cloud
        assert cloud is not None
        on_sign = cloud["range"] < 55.0
        across = 50.0 * np.tan(np.radians(column_azimuths_deg(span, columns)))
        width = float(across[on_sign].max() - across[on_sign].min()) if on_sign.any() else 0.0
        peak = float(np.nanmax(cloud["intensity"][on_sign])) if on_sign.any() else math.nan
        widths.append((label, f"{width:.3f}", f"{peak:.2f}"))
    bloom = Table(
        "A 0.6 m sign at 50 m before a wall at 60 m (OS1-64 footprint, strongest return): apparent width, m",
        ("sign", "measured width", "peak intensity"),
        widths,
        f"geometric width 0.600 m; with the footprint ({footprint:.3f} m across at 50 m) a retroreflector blooms to "
        f"at most {0.6 + footprint:.3f} m; a diffuse sign of the wall's albedo, nearer, wins where its share of "
        "the energy over R^2 beats the wall's",
    )
    return [table, bloom]


def _timed(scene: Scene, config: Any, pose: Pose, repeat: int, threads: int | None) -> dict[str, float]:
    best: dict[str, float] | None = None
    scan(scene, config, pose, seed=0, threads=threads)  # warm-up
    for _ in range(repeat):
        started = time.perf_counter()
        result = scan(scene, config, pose, seed=0, threads=threads)
        seconds = dict(result.seconds)
        seconds["total"] = time.perf_counter() - started
        if best is None or seconds["total"] < best["total"]:
            best = seconds
    assert best is not None
    return best


def speed_section(context: Context) -> list[Table]:
    mesh = street(triangles_target=20_000 if context.quick else 300_000, seed=0)
    scene = Scene(mesh.vertices, mesh.faces, threads=context.threads)
    pose = Pose(mesh.sensor_origin)
    base = load_sensor("ouster_os1_64").model_dump()
    base["columns_per_rotation"] = 512 if context.quick else 1024
    cases: list[tuple[str, dict[str, Any] | None, int]] = [
        ("physics off", None, 1),
        ("1 sub-ray (detection)", physics_of("ouster_os1_64", subrays=1), 1),
        ("7 sub-rays", physics_of("ouster_os1_64", subrays=7), 7),
        ("19 sub-rays", physics_of("ouster_os1_64", subrays=19), 19),
        ("19 sub-rays, dual", physics_of("ouster_os1_64", subrays=19, return_mode="dual"), 19),
    ]
    rows = []
    figures = []
    off_total = None
    for label, physics, subrays in cases:
        data = dict(base)
        data["physics"] = physics if physics is not None else {**base["physics"], "enabled": False}
        config = load_sensor(data)
        beams = config.ray_count
        seconds = _timed(scene, config, pose, context.repeat, context.threads)
        total = seconds["total"]
        off_total = total if off_total is None else off_total
        echoes = seconds.get("echoes", 0.0)
        rows.append(
            (
                label,
                f"{total * 1e3:.0f}",
                f"{beams / total / 1e6:.2f}",
                f"{beams * subrays / seconds['cast'] / 1e6:.2f}",
                f"{seconds['cast'] / total:.0%}",
                f"{seconds.get('subrays', 0.0) / total:.0%}" if physics is not None else "-",
                f"{echoes / total:.0%}" if physics is not None else "-",
                f"{total / off_total:.1f}x",
            )
        )
        figures.append({"case": label, "beams": beams, "subrays": subrays, **seconds})
    context.figures["speed"] = figures
    return [
        Table(
            f"One OS1-64 sweep ({base['columns_per_rotation']} columns, {figures[0]['beams']:,} beams) over the street "
            f"({scene.stats['triangles_kept']:,} triangles), best of {context.repeat}",
            ("case", "scan ms", "Mbeams/s", "cast Mrays/s", "cast", "sub-ray rays", "echo stage", "vs off"),
            rows,
            "shares of the scan: the native cast; the footprint's ray directions (NumPy); the echo stage, sub-ray "
            "hits to returns (NumPy: grouping, detection, selection, noise)",
        )
    ]


def _cell(value: Any) -> str:
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def _rows_table(title: str, data: list[dict], note: str) -> Table:
    """A table of ``data``'s rows (dicts with the same keys), numbers to four figures."""
    columns = tuple(data[0]) if data else ()
    return Table(title, columns, [tuple(_cell(row[c]) for c in columns) for row in data], note)


def weather_section(context: Context) -> list[Table]:
    """Fog, rain and snow on a LiDAR (sensorsim.bench.physics_weather): wall and false-return shares."""
    data = physics_weather.rows()
    context.figures["weather"] = data
    note = (
        "alpha against Koschmieder + Kim et al. 2001 (fog), Ulbrich & Atlas 1985 (rain), Gunn-Marshall (snow); "
        "wall share against the detection model's P_d; Hahner et al. 2021's crossover and soft-return range"
    )
    return [_rows_table("weather on a LiDAR (raster 100 x 100; wall rho 0.5, head-on)", data, note)]


def depth_section(context: Context) -> list[Table]:
    """Depth cameras by principle (sensorsim.bench.physics_depth): sigma, MinZ and the edge band."""
    data = physics_depth.rows()
    context.figures["depth"] = data
    for row in data:
        row["ratio"] = row["measured"] / row["expected"] if row["expected"] else math.nan
    note = "sigma and RMS in metres, the band in pixels; Redwood's expected is Open3D's (NaN without [bench])"
    return [_rows_table("depth cameras by principle (head-on planes)", data, note)]


#: the report's sections, in order: (name, function); other modules may append theirs
SECTIONS: list[tuple[str, Section]] = [
    ("footprint", footprint_section),
    ("echoes", echoes_section),
    ("detection", detection_section),
    ("sigma", sigma_section),
    ("materials", materials_section),
    ("weather", weather_section),
    ("depth", depth_section),
    ("speed", speed_section),
]


# ---------------------------------------------------------------- the command


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--sections",
        type=name_list,
        default=None,
        metavar="NAME,...",
        help="sections to run (default all): " + ", ".join(name for name, _ in SECTIONS),
    )
    parser.add_argument("--quick", action="store_true", help="fewer beams and a small street: a smoke run")
    parser.add_argument("--repeat", type=positive_int, default=3, help="timed runs of the speed section, best kept")
    parser.add_argument("--threads", type=positive_int, default=None, help="threads (default: all cores)")
    parser.add_argument("--png", metavar="FILE", default=None, help="draw the charts to FILE (needs matplotlib)")
    parser.add_argument("--json", metavar="FILE", default=None, help="also write the figures to FILE")


def chosen_sections(names: list[str] | None) -> list[tuple[str, Section]]:
    """The sections named (all when None), in the report's order; InvalidInputError for an unknown one."""
    known = dict(SECTIONS)
    if names is None:
        return list(SECTIONS)
    for position, name in enumerate(names):
        if name not in known:
            raise InvalidInputError(f"--sections[{position}]", f"unknown section {name!r}; known: {', '.join(known)}")
    return [(name, section) for name, section in SECTIONS if name in names]


def print_table(table: Table) -> None:
    widths = [max(len(str(cell)) for cell in column) for column in zip(table.columns, *table.rows, strict=False)]
    print(f"\n{table.title}")
    print("  " + "  ".join(f"{name:<{width}}" for name, width in zip(table.columns, widths, strict=True)))
    for row in table.rows:
        print("  " + "  ".join(f"{cell:<{width}}" for cell, width in zip(row, widths, strict=True)))
    if table.note:
        print(f"  ({table.note})")


def draw_png(path: str, charts: list[tuple[str, Callable[[Any], None]]]) -> bool:
    """The charts to ``path``; False (and nothing written) without matplotlib."""
    try:  # optional: the [bench] extra
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    figure, axes = plt.subplots(1, max(1, len(charts)), figsize=(6 * max(1, len(charts)), 4.5), squeeze=False)
    for ax, (title, draw) in zip(axes[0], charts, strict=False):
        ax.set_title(title)
        draw(ax)
    figure.tight_layout()
    figure.savefig(path, dpi=110)
    plt.close(figure)
    return True


def run(args: argparse.Namespace) -> int:
    sections = chosen_sections(args.sections)
    context = Context(quick=args.quick, repeat=args.repeat, threads=args.threads)
    print("sensorsim bench physics: the model's figures beside the published ones" + (" (quick)" if args.quick else ""))
    tables: dict[str, list[Table]] = {}
    for name, section in sections:
        tables[name] = section(context)
        for table in tables[name]:
            print_table(table)
    if args.png:
        if draw_png(args.png, context.charts):
            print(f"\ncharts -> {args.png}")
        else:
            print("\nno charts: matplotlib is not installed (pip install 'sensorsim[bench]')")
    if args.json:
        document = {
            "sections": {name: [t.__dict__ for t in found] for name, found in tables.items()},
            "figures": context.figures,
        }
        Path(args.json).write_text(json.dumps(document, indent=2, default=float) + "\n")
    return 0
