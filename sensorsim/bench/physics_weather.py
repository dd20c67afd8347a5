"""The weather table of ``sensorsim bench physics``: a LiDAR's hits and false returns in fog,
rain and snow, beside the published figures they follow (issue 18, part 3).

One 100 x 100 raster LiDAR (10 x 10 deg, detection calibrated to 200 m at 10 %, Hesai Pandar64's
figure) looks at a head-on wall of reflectivity 0.5 at 20, 40 and 80 m. Per condition and range:

- ``alpha``: the medium's extinction; beside it the published law's value (Koschmieder with Kim
  et al.'s exponent for fog, Ulbrich-Atlas for rain, Gunn-Marshall in the geometric limit for snow);
- ``wall``: the share of beams that report the wall; beside it ``P_d``, the detection model's
  probability for the wall's echo through that alpha (what the wall alone would give);
- ``false``: the share of beams whose point is the medium's (``weather_return``), and where they lie;
- for fog, Hahner et al.'s crossover: the range beyond which a white target loses to the fog's
  soft return (the paper's criterion ``R0**2 K = exp(-2 alpha R0)``), and the soft return's range.

``table(rows)`` prints it; ``chart(rows, path)`` writes a PNG when matplotlib is there; run it
alone with ``python -m sensorsim.bench.physics_weather [--out DIR]``.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from sensorsim.geometry.scene import Scene
from sensorsim.sensors.config import load_sensor
from sensorsim.sensors.detection import DetectionModel
from sensorsim.sensors.pose import Pose
from sensorsim.sensors.scan import scan
from sensorsim.sensors.weather import (
    Weather,
    fog_extinction_per_m,
    fog_return,
    rain_extinction_per_m,
    snow_extinction_per_m,
)

RANGES_M = (20.0, 40.0, 80.0)
REFLECTIVITY = 0.5
CONDITIONS: tuple[tuple[str, dict[str, float]], ...] = (
    ("clear", {}),
    ("fog V=30 m", {"fog_visibility_m": 30.0}),
    ("fog V=50 m", {"fog_visibility_m": 50.0}),
    ("fog V=100 m", {"fog_visibility_m": 100.0}),
    ("fog V=200 m", {"fog_visibility_m": 200.0}),
    ("fog V=1 km", {"fog_visibility_m": 1000.0}),
    ("rain 2.5 mm/h", {"rain_mm_h": 2.5}),
    ("rain 10 mm/h", {"rain_mm_h": 10.0}),
    ("rain 50 mm/h", {"rain_mm_h": 50.0}),
    ("snow 1 mm/h", {"snow_mm_h": 1.0}),
    ("snow 2.5 mm/h", {"snow_mm_h": 2.5}),
)


def _sensor(enabled: bool):
    return load_sensor(
        {
            "type": "pattern_lidar",
            "name": "raster_200m_at_10pc",
            "pattern": {"kind": "raster", "h_fov_deg": 10.0, "v_fov_deg": 10.0, "columns": 100, "rows": 100},
            "scan_duration_s": 0.1,
            "range_min_m": 0.3,
            "range_max_m": 200.0,
            "physics": {"enabled": enabled, "detection": {"range_m": 200.0, "reflectivity": 0.1}},
        }
    )


def _wall(distance_m: float) -> Scene:
    half = 2.0 * distance_m
    vertices = np.array([[distance_m, -half, -half], [distance_m, half, -half], [distance_m, half, half],
                         [distance_m, -half, half]])  # fmt: skip
    return Scene(vertices, np.array([[0, 1, 2], [0, 2, 3]]))


def _published_alpha(values: dict[str, float]) -> float:
    """The published law's alpha of one condition (one medium each)."""
    if "fog_visibility_m" in values:
        return fog_extinction_per_m(values["fog_visibility_m"])
    if "rain_mm_h" in values:
        return rain_extinction_per_m(values["rain_mm_h"])
    if "snow_mm_h" in values:
        return snow_extinction_per_m(values["snow_mm_h"])
    return 0.0


def _hahner(alpha: float) -> tuple[float, float]:
    """(crossover range for a white target, soft return's range) of fog with ``alpha``."""
    r0 = np.arange(1.0, 300.0, 0.01)
    power, peak = fog_return(alpha).relative_power(r0)
    wins = power * r0**2 > np.exp(-2.0 * alpha * r0)
    return (float(r0[np.argmax(wins)]) if wins.any() else math.inf), float(peak[-1])


def rows(seed: int = 1) -> list[dict]:
    """One row per condition and wall range (see the module docstring)."""
    clear = _sensor(True)
    assert clear.physics is not None and clear.physics.detection is not None
    detection = DetectionModel.from_config(clear.physics.detection)
    out = []
    for name, values in CONDITIONS:
        weather = Weather(**values) if values else None
        alpha = 0.0 if weather is None else weather.extinction_per_m()
        crossover, soft_m = _hahner(alpha) if "fog_visibility_m" in values else (math.nan, math.nan)
        for distance in RANGES_M:
            config = clear if weather is None else _sensor(False)
            cloud = scan(_wall(distance), config, Pose([0.0, 0.0, 0.0]), seed=seed, reflectivity=REFLECTIVITY,
                         weather=weather, fields="range").cloud  # fmt: skip
            assert cloud is not None
            flags = cloud["weather_return"] if weather is not None else np.zeros(cloud.shape[0], np.uint8)
            beams = float(config.ray_count)
            wall = np.count_nonzero((flags == 0) & (np.abs(cloud["range"] - distance) < 1.0)) / beams
            power = REFLECTIVITY / distance**2 * math.exp(-2.0 * alpha * distance)
            expected = float(detection.probability(detection.snr(np.array([power])))[0])
            false_ranges = cloud["range"][flags == 1]
            out.append(
                dict(
                    condition=name,
                    range_m=distance,
                    alpha_per_m=alpha,
                    published_alpha_per_m=_published_alpha(values),
                    wall_share=wall,
                    wall_p_d=expected,
                    false_share=false_ranges.shape[0] / beams,
                    false_median_m=float(np.median(false_ranges)) if false_ranges.size else math.nan,
                    hahner_crossover_m=crossover,
                    hahner_soft_m=soft_m,
                )
            )
    return out


def table(data: list[dict]) -> str:
    """The rows as text: measured beside published."""
    lines = [
        "weather on a LiDAR (raster 100 x 100, 200 m at 10 %; wall rho 0.5, head-on)",
        f"{'condition':<15}{'R m':>6}{'alpha 1/m':>11}{'published':>11}{'wall':>7}{'P_d':>7}{'false':>7}"
        f"{'at m':>7}{'Hahner R0* m':>14}{'soft at m':>10}",
    ]
    for r in data:
        lines.append(
            f"{r['condition']:<15}{r['range_m']:>6.0f}{r['alpha_per_m']:>11.3e}{r['published_alpha_per_m']:>11.3e}"
            f"{r['wall_share']:>7.3f}{r['wall_p_d']:>7.3f}{r['false_share']:>7.3f}{r['false_median_m']:>7.2f}"
            f"{r['hahner_crossover_m']:>14.1f}{r['hahner_soft_m']:>10.2f}"
        )
    lines.append(
        "published: alpha from Koschmieder + Kim et al. 2001 (fog), Ulbrich & Atlas 1985 (rain), Gunn-Marshall, "
        "Q_ext = 2 (snow); P_d = Phi(SNR - k) of the wall's echo alone; Hahner et al. 2021: R0* where a white "
        "target loses to the fog (alpha 0.06: 35.6 m), the soft return at 4.6 m"
    )
    return "\n".join(lines)


def chart(data: list[dict], path: Path) -> Path | None:
    """Wall and false-return shares against the condition, one line per range (None without matplotlib)."""
    try:
        import matplotlib  # optional: the [bench] extra

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    names = list(dict.fromkeys(r["condition"] for r in data))
    fig, axis = plt.subplots(figsize=(11, 4.5))
    for distance in RANGES_M:
        chosen = [r for r in data if r["range_m"] == distance]
        axis.plot(names, [r["wall_share"] for r in chosen], "o-", label=f"wall at {distance:.0f} m")
        axis.plot(names, [r["wall_p_d"] for r in chosen], "k:", linewidth=0.8)
        axis.plot(names, [r["false_share"] for r in chosen], "x--", label=f"false returns, wall at {distance:.0f} m")
    axis.set_ylabel("share of beams")
    axis.set_title("LiDAR in weather (dotted: P_d of the wall's echo from the detection model)")
    axis.tick_params(axis="x", rotation=30)
    axis.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m sensorsim.bench.physics_weather", description=__doc__)
    parser.add_argument("--out", type=Path, default=None, help="folder for physics_weather.png")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    data = rows(args.seed)
    print(table(data))
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        written = chart(data, args.out / "physics_weather.png")
        print(f"chart: {written}" if written else "chart: not written (pip install matplotlib)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
