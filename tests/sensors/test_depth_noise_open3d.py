"""sensorsim's Redwood mode against Open3D's ``t.io.DepthNoiseSimulator`` (the [bench] extra).

Both get the same clean depth image (bands of constant depth from 0.8 to 4.5 m) and the same
distortion model (factor 1 in every cell: Redwood's measured model is not shipped, see
:mod:`sensorsim.sensors.depth_models.redwood`); their random draws differ, so the check is on
statistics: the mean and the standard deviation of the output in each band agree within 5 %
(the mean, in fact, within 0.2 %). A 16UC1 PNG written here is read back by Open3D's reader.
Skipped where Open3D is not installed, required in CI (SENSORSIM_REQUIRE_ANCHORS=1).
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from sensorsim.io import write_image
from sensorsim.io.image import DepthImage, ImageMeta, Intrinsics
from sensorsim.sensors.depth_models.redwood import redwood_depth

pytestmark = [pytest.mark.anchors]

REQUIRED = os.environ.get("SENSORSIM_REQUIRE_ANCHORS") == "1"
BANDS_M = (0.8, 1.2, 2.0, 3.0, 4.5)


def _open3d():
    try:
        import open3d  # optional: the [bench] extra
    except ImportError as error:
        if REQUIRED:
            pytest.fail(f"open3d is required here (SENSORSIM_REQUIRE_ANCHORS=1) but {error}")
        pytest.skip(f"open3d: {error}")
    return open3d


def _ones_model(path) -> str:
    lines = ["% sensorsim test model: every cell counted, factor 1"] * 5
    row_tail = " ".join(["9000"] * 5 + ["0"] * 10 + ["1.0"] * 5)
    lines += [f"{x} {y} 0 {row_tail}" for y in range(80) for x in range(80)]
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def _bands() -> np.ndarray:
    """(480, 640) float32: five vertical bands of 128 columns at BANDS_M."""
    depth = np.empty((480, 640), dtype=np.float32)
    for k, value in enumerate(BANDS_M):
        depth[:, 128 * k : 128 * (k + 1)] = value
    return depth


def test_redwood_mode_matches_open3d_depth_noise_simulator(tmp_path):
    o3d = _open3d()
    model = _ones_model(tmp_path / "ones.txt")
    clean = _bands()
    simulator = o3d.t.io.DepthNoiseSimulator(model)
    theirs = np.concatenate(
        [np.asarray(simulator.simulate(o3d.t.geometry.Image(clean), 1.0).as_tensor().numpy())[..., 0] for _ in range(4)]
    ).astype(np.float64)
    rng = np.random.default_rng(3)
    ours = np.concatenate([redwood_depth(clean, model, rng) for _ in range(4)])
    for k, value in enumerate(BANDS_M):
        inner = slice(128 * k + 4, 128 * (k + 1) - 4)  # away from the bands' shuffled borders
        a, b = theirs[:, inner], ours[:, inner]
        assert np.isfinite(b).all() and (a > 0).all()
        assert b.mean() == pytest.approx(a.mean(), rel=2e-3), value
        assert b.std() == pytest.approx(a.std(), rel=0.05), value


def test_open3d_reads_the_16uc1_png_as_millimetres(tmp_path):
    o3d = _open3d()
    values = np.array([[1.5, np.nan], [0.25, 3.0]], dtype=np.float32)
    image = DepthImage(values, ImageMeta(kind="depth", intrinsics=Intrinsics(10.0, 10.0, 0.5, 0.5)))
    write_image(tmp_path / "d.png", image)
    read = o3d.t.io.read_image(str(tmp_path / "d.png"))
    pixels = np.asarray(read.as_tensor().numpy())[..., 0]
    assert pixels.dtype == np.uint16 and pixels.tolist() == [[1500, 0], [250, 3000]]
