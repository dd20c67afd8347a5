"""The depth table of ``sensorsim bench physics``: each depth principle's error against depth,
beside the published or datasheet figure it should match (issue 18, part 3).

Head-on planes at 0.5 .. 4 m, scanned with each principle model:

- active stereo, D435 at 848 x 480, 90 deg, B = 50 mm, subpixel 0.08: the RMS error beside Intel's
  ``Z**2 subpixel / (f B)``; MinZ (the nearest plane with depth) beside ``f B / 126``; the left
  band's width beside ``B f / Z``;
- structured light, Kinect v1: the standard deviation beside Nguyen et al.'s ``sigma_z``; the
  Redwood mode's beside Open3D's DepthNoiseSimulator on the same image (when Open3D is installed);
- time of flight, Azure Kinect: the standard deviation for a 90 % and a 15 % target beside this
  project's signal law anchored at the datasheet's 17 mm (15 % at 3.86 m).

``table(rows)`` prints it; ``chart(rows, path)`` writes a PNG when matplotlib is there; run it
alone with ``python -m sensorsim.bench.physics_depth [--out DIR]``.
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import numpy as np

from sensorsim.geometry.scene import Scene
from sensorsim.sensors.config import ActiveStereoConfig, TimeOfFlightConfig, load_sensor
from sensorsim.sensors.depth_models.redwood import redwood_depth
from sensorsim.sensors.depth_models.stereo import edge_band_px, min_z_m, rms_error_m
from sensorsim.sensors.depth_models.structured_light import nguyen_axial_sigma_m
from sensorsim.sensors.depth_models.tof import tof_sigma_m
from sensorsim.sensors.pose import Pose
from sensorsim.sensors.scan import scan

DEPTHS_M = (0.5, 1.0, 2.0, 4.0)
ORIGIN = Pose([0.0, 0.0, 0.0])
STEREO: dict = {"kind": "active_stereo", "baseline_m": 0.05, "subpixel_px": 0.08}


def _plane(depth_m: float) -> Scene:
    h = 50.0
    vertices = np.array([[depth_m, -h, -h], [depth_m, h, -h], [depth_m, h, h], [depth_m, -h, h]])
    return Scene(vertices, np.array([[0, 1, 2], [0, 2, 3]]))


def _camera(principle: dict, width: int, height: int, hfov: float):
    return load_sensor(
        {"type": "depth_camera", "name": principle["kind"], "width_px": width, "height_px": height,
         "hfov_deg": hfov, "depth_min_m": 0.0, "depth_max_m": 20.0, "principle": principle}
    )  # fmt: skip


def _image(principle: dict, depth_m: float, width: int, height: int, hfov: float, **scan_args) -> np.ndarray:
    image = scan(_plane(depth_m), _camera(principle, width, height, hfov), ORIGIN, seed=1, **scan_args).image
    assert image is not None
    return np.asarray(image.values, dtype=np.float64)


def _open3d_sigma(depth_m: float, model_path: str) -> float:
    """Open3D's DepthNoiseSimulator's standard deviation on a 640 x 480 plane (NaN without Open3D)."""
    try:
        import open3d  # optional: the [bench] extra
    except ImportError:
        return math.nan
    clean = np.full((480, 640), depth_m, dtype=np.float32)
    simulator = open3d.t.io.DepthNoiseSimulator(Path(model_path))
    out = np.asarray(simulator.simulate(open3d.t.geometry.Image(clean), 1.0).as_tensor().numpy())[..., 0]
    return float(np.std(out[out > 0]))


def _ones_model(path: Path) -> str:
    tail = " ".join(["9000"] * 5 + ["0"] * 10 + ["1.0"] * 5)
    path.write_text(
        "\n".join(["% factor 1 everywhere"] * 5 + [f"{x} {y} 0 {tail}" for y in range(80) for x in range(80)])
    )
    return str(path)


def rows() -> list[dict]:
    """One row per model and depth: measured, expected, and what the expectation is."""
    out: list[dict] = []
    stereo = ActiveStereoConfig(kind="active_stereo", baseline_m=0.05, subpixel_px=0.08)
    for depth in DEPTHS_M:
        values = _image(STEREO, depth, 848, 480, 90.0)[:, 100:]
        measured = float(np.sqrt(np.nanmean((values - depth) ** 2)))
        out.append(dict(model="D435 stereo RMS", depth_m=depth, measured=measured,
                        expected=rms_error_m(depth, 424.0, stereo), source="Intel: Z^2 s / (f B)"))  # fmt: skip
        band = _image(STEREO, depth, 848, 480, 90.0)
        first = int(np.argmax(np.isfinite(band).all(axis=0)))
        out.append(dict(model="D435 left band px", depth_m=depth, measured=float(first),
                        expected=edge_band_px(depth, 424.0, stereo), source="D400 datasheet: B f / Z"))  # fmt: skip
    nearest = next(
        z for z in np.arange(0.150, 0.200, 0.001) if np.isfinite(_image(STEREO, float(z), 848, 48, 90.0)).mean() > 0.5
    )
    out.append(dict(model="D435 MinZ m", depth_m=math.nan, measured=float(nearest),
                    expected=min_z_m(424.0, stereo), source="Intel: f B / 126"))  # fmt: skip
    with tempfile.TemporaryDirectory() as folder:
        model = _ones_model(Path(folder) / "ones.txt")
        for depth in DEPTHS_M:
            values = _image({"kind": "structured_light"}, depth, 640, 480, 57.0)
            out.append(dict(model="Kinect v1 Nguyen sigma", depth_m=depth, measured=float(np.std(values)),
                            expected=float(nguyen_axial_sigma_m(np.array(depth), np.array(0.0))),
                            source="Nguyen et al. 2012 Eq. 3"))  # fmt: skip
            ours = redwood_depth(np.full((480, 640), depth), model, np.random.default_rng(1))
            out.append(dict(model="Redwood sigma", depth_m=depth, measured=float(np.nanstd(ours)),
                            expected=_open3d_sigma(depth, model), source="Open3D DepthNoiseSimulator"))  # fmt: skip
    tof = TimeOfFlightConfig(kind="time_of_flight")
    for reflectivity in (0.9, 0.15):
        for depth in (1.0, 2.0, 3.86):
            # the central 40 x 40 pixels, within 13 deg of the axis (cos theta > 0.97)
            values = _image({"kind": "time_of_flight"}, depth, 160, 120, 75.0, reflectivity=reflectivity)[40:80, 60:100]
            out.append(dict(model=f"Azure ToF sigma rho {reflectivity:g}", depth_m=depth,
                            measured=float(np.nanstd(values)),
                            expected=float(tof_sigma_m(np.array(depth), np.array(reflectivity), tof)),
                            source="17 mm at 15 %, 3.86 m; 1/sqrt(signal)"))  # fmt: skip
    return out


def table(data: list[dict]) -> str:
    lines = [
        "depth cameras by principle (head-on planes)",
        f"{'model':<26}{'Z m':>6}{'measured':>11}{'expected':>11}{'ratio':>7}  source",
    ]
    for r in data:
        ratio = r["measured"] / r["expected"] if r["expected"] else math.nan
        lines.append(
            f"{r['model']:<26}{r['depth_m']:>6.2f}{r['measured']:>11.5f}{r['expected']:>11.5f}{ratio:>7.3f}"
            f"  {r['source']}"
        )
    lines.append("sigma and RMS in metres; the band in pixels; MinZ: the nearest plane (1 mm steps) with depth")
    return "\n".join(lines)


def chart(data: list[dict], path: Path) -> Path | None:
    """Error against depth per model, measured (markers) and expected (lines); None without matplotlib."""
    try:
        import matplotlib  # optional: the [bench] extra

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, axis = plt.subplots(figsize=(7, 5))
    models = [m for m in dict.fromkeys(r["model"] for r in data) if "band" not in m and "MinZ" not in m]
    for name in models:
        chosen = [r for r in data if r["model"] == name]
        depths = [r["depth_m"] for r in chosen]
        (line,) = axis.plot(depths, [1e3 * r["expected"] for r in chosen], "-", linewidth=1)
        axis.plot(depths, [1e3 * r["measured"] for r in chosen], "o", color=line.get_color(), label=name)
    axis.set_xlabel("depth (m)")
    axis.set_ylabel("error, 1 sigma / RMS (mm)")
    axis.set_yscale("log")
    axis.set_title("depth error by principle (markers: sensorsim, lines: published)")
    axis.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m sensorsim.bench.physics_depth", description=__doc__)
    parser.add_argument("--out", type=Path, default=None, help="folder for physics_depth.png")
    args = parser.parse_args(argv)
    data = rows()
    print(table(data))
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)
        written = chart(data, args.out / "physics_depth.png")
        print(f"chart: {written}" if written else "chart: not written (pip install matplotlib)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
