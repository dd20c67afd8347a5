"""``sensorsim bench numerics``: how far each ray/triangle kernel can be trusted, and what it costs.

Every kernel of :data:`sensorsim.geometry.scene.KERNELS` casts the same rays through the same
scenes (numerics_cases: closed meshes from inside at every vertex and edge midpoint, a mesh of
needles and slivers, a grazing LiDAR sweep over a road, the Delft block), near the origin and
moved to 1e3 .. 5e6 m. Its answers are compared with the truth on the original float64
geometry: the float64 reference engine, and exact rational arithmetic (exact.py) for every ray
the reference cannot decide or an engine disagrees on. One row per kernel, scene and offset:

- ``leaks``: rays the truth hits and the kernel misses (on a closed case, from inside, every
  ray the kernel misses); ``false_hits``: rays the kernel hits and the truth misses;
- ``wrong_primitive_rate``: among rays both hit, the kernel's triangle is not one of those hit
  at the exact closest distance (so a ray through a shared edge may report either neighbour);
- ``range_err_*_m``: |kernel - truth| distance in metres over the rays both hit (median, p99,
  max), and ``range_err_p99_float_inputs_m`` against the float64 reference run on the very
  float32 vertices and rays the kernel sees (its arithmetic alone, on a fixed subsample);
- ``mrays_s``: end-to-end cast speed on that ray set (repeated to at least 200k rays), NumPy
  in and out, measured in this run (best of ``--repeat``, all kernels in turn each round), and
  ``speed_vs_record``. Only the default kernel traces coherent rays in packets of four, which
  is part of its speed on the road sweep.

Rays aimed at a vertex or edge where the surface only touches them (numerics_cases.Case.posed)
count for leaks but not for range or primitive errors. ``range_err_p99_output_floor_m`` is what
rounding the true distance to float32 (the type of ``t_hit``) alone costs.

Writes ``DIR/numerics.json`` (``{"rows": [...], ...}``) and ``DIR/numerics.png`` (error against
run time, log axes, one point per kernel and scene), and prints the table.
"""

from __future__ import annotations

import argparse
import gc
import hashlib
import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from sensorsim.commands.arguments import positive_int

#: Rays per case on which the float64 reference is also run on the kernels' float32 inputs.
FLOAT_INPUT_SAMPLE = 4000
QUICK_FLOAT_INPUT_SAMPLE = 1000
#: Rays per timed cast: each case's rays repeated up to at least this many.
TIMING_RAYS = 200_000
QUICK_TIMING_RAYS = 30_000
#: The default kernel's promise checked in the summary: p99 range error for scenes that lie
#: within this distance of their anchor.
PROMISE_P99_M = 1e-4
PROMISE_EXTENT_M = 1000.0


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", required=True, metavar="DIR", help="directory for numerics.json and numerics.png")
    parser.add_argument("--quick", action="store_true", help="smaller scenes and ray sets: a smoke run (~10 s)")
    parser.add_argument("--threads", type=positive_int, default=2, help="threads for every kernel (default 2)")
    parser.add_argument(
        "--repeat", type=positive_int, default=None, help="timed casts per figure, best kept (default 7, quick 3)"
    )
    parser.add_argument(
        "--delft",
        metavar="FILE",
        default=None,
        help="the Delft mesh (default: tests/data/delft.obj of the source checkout; left out if missing)",
    )


def _progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def _timed(function, *args, **kwargs) -> float:
    """One call, timed with the garbage collector held off."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        start = time.perf_counter()
        function(*args, **kwargs)
        return time.perf_counter() - start
    finally:
        if enabled:
            gc.enable()


def native_float_rays(
    origins: np.ndarray, directions: np.ndarray, anchor: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The float32 ray a native scene traces, and |d|: the same operations as ray.h's make_ray.

    Origin minus the anchor in double, rounded once; direction times the reciprocal of its
    largest component, times the reciprocal of that vector's norm, in double, rounded once.
    Returns (origins f32, unit directions f32, |d| f64). (If make_ray changes, this follows.)
    """
    o = (origins - anchor).astype(np.float32)
    m = np.abs(directions).max(axis=1)
    s = directions * (1.0 / m)[:, None]
    n = np.sqrt(s[:, 0] * s[:, 0] + s[:, 1] * s[:, 1] + s[:, 2] * s[:, 2])
    return o, (s * (1.0 / n)[:, None]).astype(np.float32), m * n


def _digest(*arrays: np.ndarray) -> str:
    h = hashlib.sha256()
    for a in arrays:
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def cast_kernel(case, kernel: str | None, offset_m: float, threads: int | None = None) -> dict[str, Any]:
    """Build ``case`` moved to ``offset_m`` with ``kernel`` (None: the default) and cast its rays.

    Returns the scene and what the rows are computed from: t (float64 copy of t_hit), prim,
    anchor, stats, and the moved vertices and origins.
    """
    from sensorsim.bench.numerics_cases import moved
    from sensorsim.geometry.scene import Scene

    vertices, origins = moved(case, offset_m) if case.movable else (case.vertices, case.origins)
    options = {} if kernel is None else {"kernel": kernel}
    scene = Scene(vertices, case.faces, threads=threads, **options)
    hits = scene.cast_rays(origins, case.directions, outputs=["primitive_ids"], threads=threads)
    assert hits.primitive_ids is not None  # asked for
    return {
        "scene": scene,
        "t": hits.t_hit.astype(np.float64),
        "prim": hits.primitive_ids.astype(np.int64),
        "anchor": scene.anchor,
        "stats": scene.stats,
        "vertices": vertices,
        "origins": origins,
    }


def case_truth(case, engine_primitive_ids: list):
    """The truth of ``case`` on its float64 geometry (exact.decide); the same at every offset,
    since the moves are exact. Raises if a ray from inside a closed case is not hit."""
    from sensorsim.geometry.reference import ReferenceScene
    from sensorsim.testing.exact import decide

    reference = ReferenceScene(case.vertices, case.faces)
    truth = decide(case.vertices, case.faces, case.origins, case.directions, reference, engine_primitive_ids)
    if case.closed and not (truth.primitive_ids >= 0).all():
        raise RuntimeError(f"{case.name}: the truth misses {int((truth.primitive_ids < 0).sum())} rays from inside")
    return truth


def _distance_from_origin(vertices: np.ndarray) -> float:
    """How far a case that is not moved lies from the origin: its bounds' centre, rounded."""
    finite = vertices[np.isfinite(vertices).all(axis=1)]
    return float(f"{np.linalg.norm(0.5 * (finite.min(axis=0) + finite.max(axis=0))):.3g}")


def row_for(case, kernel: str, offset_m: float, run: dict, truth, t_float_inputs=None, sample=None) -> dict:
    """One row of the report: the kernel's answers ``run`` (cast_kernel) against ``truth``.

    t_float_inputs : the float64 reference's t on the kernel's float32 inputs for the rays
    ``sample`` (optional; gives range_err_p99_float_inputs_m).
    """
    length = np.linalg.norm(case.directions, axis=1)
    posed = case.posed()
    truth_hit = truth.primitive_ids >= 0
    t, prim = run["t"], run["prim"]
    hit = prim >= 0
    both = hit & truth_hit & posed
    error = np.abs(t[both] - truth.t[both]) * length[both]
    wrong = ~truth.accepts(np.flatnonzero(both), prim[both])
    judged = truth_hit & posed
    # What any engine returning float32 distances is off by at least: the truth rounded to float32.
    floor = np.abs(truth.t[judged].astype(np.float32).astype(np.float64) - truth.t[judged]) * length[judged]
    error32 = np.zeros(0)
    if t_float_inputs is not None:
        ok = hit[sample] & np.isfinite(t_float_inputs) & posed[sample]
        error32 = np.abs(t[sample][ok] * length[sample][ok] - t_float_inputs[ok])
    stats = run["stats"]

    def pct(x, q):
        return float(np.percentile(x, q)) if x.size else 0.0

    return {
        "kernel": kernel,
        "scene": case.name,
        "offset_m": float(offset_m) if case.movable else _distance_from_origin(case.vertices),
        "rays": int(t.size),
        "leaks": int((truth_hit & ~hit).sum()),
        "false_hits": int((hit & ~truth_hit).sum()),
        "wrong_primitive_rate": float(wrong.mean()) if wrong.size else 0.0,
        "range_err_median_m": pct(error, 50),
        "range_err_p99_m": pct(error, 99),
        "range_err_max_m": float(error.max()) if error.size else 0.0,
        "range_err_p99_float_inputs_m": pct(error32, 99),
        "range_err_p99_output_floor_m": pct(floor, 99),
        "hits": int(hit.sum()),
        "truth_hits": int(truth_hit.sum()),
        "touching_rays": int((~posed).sum()),
        "triangles_kept": int(stats["triangles_kept"]),
        "triangles_left_out": int(stats["left_out_zero_area"] + stats["left_out_nonfinite"]),
        "anchor": [float(x) for x in run["anchor"]],
        "extent_from_anchor_m": float(np.linalg.norm(run["vertices"] - run["anchor"], axis=1).max()),
        "closed": case.closed,
        "truth_arbitrated_rays": truth.arbitrated,
        "truth_exact_pairs": truth.exact_pairs,
        "truth_exact_ties": len(truth.ties),
        "truth_reference_corrected": truth.reference_corrected,
        "truth_undecided": truth.undecided,
    }


def _measure_case(case, kernels, offsets, threads: int, repeat: int, timing_rays: int, sample) -> list[dict]:
    from sensorsim.geometry.reference import ReferenceScene

    runs: dict[tuple[str, float], dict[str, Any]] = {}
    for offset in offsets:
        batch = {k: cast_kernel(case, k, offset, threads) for k in kernels}
        # Timed on the ray set repeated to at least timing_rays rays, in rounds over all kernels
        # (a noisy moment of the machine spreads over every kernel instead of hitting one).
        origins = batch[kernels[0]]["origins"]
        copies = max(1, -(-timing_rays // origins.shape[0]))
        timed_o, timed_d = np.tile(origins, (copies, 1)), np.tile(case.directions, (copies, 1))
        times: dict[str, list[float]] = {k: [] for k in kernels}
        for _ in range(repeat):
            for k, run in batch.items():
                seconds = _timed(run["scene"].cast_rays, timed_o, timed_d, outputs=["primitive_ids"], threads=threads)
                times[k].append(seconds)
        for k, run in batch.items():
            run["seconds_per_ray"] = min(times[k]) / timed_o.shape[0]
            del run["scene"]
            runs[(k, offset)] = run

    truth = case_truth(case, [r["prim"] for r in runs.values()])
    # The float64 reference on each kernel's float32 inputs (shared where the inputs are equal).
    float_refs: dict[str, np.ndarray] = {}
    rows = []
    for (k, offset), run in runs.items():
        o32, d32, _ = native_float_rays(run["origins"][sample], case.directions[sample], run["anchor"])
        v32 = (run["vertices"] - run["anchor"]).astype(np.float32)
        key = _digest(v32, o32, d32)
        if key not in float_refs:
            reference = ReferenceScene(v32.astype(np.float64), case.faces)
            float_refs[key] = reference.cast_rays(o32, d32, outputs=["t_hit"]).t_hit
        row = row_for(case, k, offset, run, truth, float_refs[key], sample)
        row["mrays_s"] = 1e-6 / run["seconds_per_ray"]
        rows.append(row)
    for row in rows:
        base = next(r for r in rows if r["kernel"] == "record" and r["offset_m"] == row["offset_m"])
        row["speed_vs_record"] = row["mrays_s"] / base["mrays_s"]
    return rows


def run(args: argparse.Namespace) -> int:
    from sensorsim.bench.numerics_cases import DELFT, OFFSETS, report_cases
    from sensorsim.geometry.scene import KERNELS

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    repeat = args.repeat or (3 if args.quick else 7)
    kernels = list(KERNELS)
    start = time.perf_counter()
    delft = args.delft or DELFT
    cases = report_cases(args.quick, delft=delft)
    rows: list[dict] = []
    notes = []
    if not any(c.name == "delft" for c in cases):
        notes.append(f"delft: {delft} not found (a source checkout has it; or pass --delft FILE); left out")
    size = QUICK_FLOAT_INPUT_SAMPLE if args.quick else FLOAT_INPUT_SAMPLE
    timing = QUICK_TIMING_RAYS if args.quick else TIMING_RAYS
    for case in cases:
        _progress(f"{case.name}: {case.faces.shape[0]:,} triangles, {case.origins.shape[0]:,} rays")
        sample = np.sort(np.random.default_rng(0).permutation(case.origins.shape[0])[:size])
        offsets = OFFSETS if case.movable else (0.0,)
        rows += _measure_case(case, kernels, offsets, args.threads, repeat, timing, sample)
    seconds = time.perf_counter() - start
    document = {
        "rows": rows,
        "threads": args.threads,
        "repeat": repeat,
        "quick": bool(args.quick),
        "seconds": seconds,
        "cases": {c.name: c.description for c in cases},
        "notes": notes,
    }
    with open(out / "numerics.json", "w") as handle:
        json.dump(document, handle, indent=1)
    chart = write_chart(rows, out / "numerics.png")
    print(report(rows, document, chart))
    return 0


# --------------------------------------------------------------------------- printing


def _g(value: float) -> str:
    return "0" if value == 0 else f"{value:.2g}"


def report(rows: list[dict], document: dict, chart: str | None) -> str:
    columns = [
        ("kernel", "kernel", lambda r: r["kernel"]),
        ("scene", "scene", lambda r: r["scene"]),
        ("offset_m", "offset m", lambda r: f"{r['offset_m']:.3g}"),
        ("rays", "rays", lambda r: f"{r['rays']}"),
        ("leaks", "leaks", lambda r: f"{r['leaks']}"),
        ("false_hits", "false", lambda r: f"{r['false_hits']}"),
        ("wrong_primitive_rate", "wrong prim", lambda r: f"{r['wrong_primitive_rate']:.2%}"),
        ("range_err_median_m", "err med m", lambda r: _g(r["range_err_median_m"])),
        ("range_err_p99_m", "err p99 m", lambda r: _g(r["range_err_p99_m"])),
        ("range_err_max_m", "err max m", lambda r: _g(r["range_err_max_m"])),
        ("range_err_p99_float_inputs_m", "p99 f32-in m", lambda r: _g(r["range_err_p99_float_inputs_m"])),
        ("mrays_s", "Mrays/s", lambda r: f"{r['mrays_s']:.1f}"),
        ("speed_vs_record", "x record", lambda r: f"{r['speed_vs_record']:.2f}"),
    ]
    cells = [[fmt(r) for _, _, fmt in columns] for r in rows]
    widths = [max(len(label), *(len(c[i]) for c in cells)) for i, (_, label, _) in enumerate(columns)]
    lines = [
        f"sensorsim bench numerics: {document['threads']} thread(s), best of {document['repeat']}"
        + (" [--quick]" if document["quick"] else "")
        + f"; truth = float64 reference + exact arithmetic on the float64 geometry; {document['seconds']:.0f} s",
    ]

    def line(texts: list[str]) -> str:  # kernel and scene left-aligned, figures right-aligned
        return "  ".join(x.rjust(w) if i > 1 else x.ljust(w) for i, (x, w) in enumerate(zip(texts, widths)))

    header = line([label for _, label, _ in columns])
    lines += [header, "-" * len(header)]
    previous = None
    for r, c in zip(rows, cells):
        group = (r["scene"], r["offset_m"])
        if previous is not None and group != previous:
            lines.append("")
        previous = group
        lines.append(line(c))
    lines.append("")
    lines.append("scenes: " + "; ".join(f"{k}: {v}" for k, v in document["cases"].items()))
    seen = set()
    for r in rows:
        if r["scene"] not in seen:
            seen.add(r["scene"])
            lines.append(
                f"truth for {r['scene']}: {r['truth_arbitrated_rays']} rays decided exactly "
                f"({r['truth_exact_pairs']} pairs), "
                f"{r['truth_exact_ties']} exact ties, float64 reference corrected on {r['truth_reference_corrected']}, "
                f"undecided {r['truth_undecided']}"
            )
    lines += promise_lines(rows)
    lines += document["notes"]
    lines.append(f"chart: {chart}" if chart else "chart: not written (pip install matplotlib)")
    return "\n".join(lines)


def promise_lines(rows: list[dict]) -> list[str]:
    """The default kernel's promise, checked on every row of the run."""
    default = [r for r in rows if r["kernel"] == "record"]
    leaks = sum(r["leaks"] for r in default)
    false_hits = sum(r["false_hits"] for r in default)
    near = [r for r in default if r["extent_from_anchor_m"] <= PROMISE_EXTENT_M]
    over = [r for r in near if r["range_err_p99_m"] > PROMISE_P99_M]
    worst = max(near, key=lambda r: r["range_err_p99_m"]) if near else None
    text = [
        f"default kernel (record): {leaks} leaks, {false_hits} false hits over {len(default)} rows; "
        f"p99 range error <= {PROMISE_P99_M * 1e3:g} mm on {len(near) - len(over)} of {len(near)} rows within "
        f"{PROMISE_EXTENT_M:g} m of their anchor"
        + (f" (worst {worst['range_err_p99_m']:.2g} m: {worst['scene']} at {worst['offset_m']:.3g} m)" if worst else "")
    ]
    for r in over:
        text.append(f"  over the promise: {r['scene']} at {r['offset_m']:.3g} m: p99 {r['range_err_p99_m']:.2g} m")
    return text


# --------------------------------------------------------------------------- chart


def write_chart(rows: list[dict], path: Path) -> str | None:
    """Error against run time, log axes, one point per kernel, scene and offset."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.lines import Line2D
        from matplotlib.ticker import FuncFormatter
    except ImportError:
        return None
    kernels = list(dict.fromkeys(r["kernel"] for r in rows))
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    offsets = sorted({r["offset_m"] for r in rows if r["scene"] != "delft"})
    colours = dict(zip(kernels, plt.get_cmap("tab10")(np.arange(10))))  # tab10's ten colours, RGBA
    markers = dict(zip(scenes, "osD^vP*X"))
    floor_err, floor_rate = 1e-8, 1e-6
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.5))
    for r in rows:
        ns = 1e3 / r["mrays_s"]
        size = 18 + 10 * (offsets.index(r["offset_m"]) if r["offset_m"] in offsets else 2)
        style = dict(color=colours[r["kernel"]], marker=markers[r["scene"]], s=size, alpha=0.75, linewidths=0.5)
        left.scatter(ns, max(r["range_err_p99_m"], floor_err), edgecolors="k", **style)
        rate = (r["leaks"] + r["false_hits"]) / r["rays"]
        right.scatter(ns, max(rate, floor_rate), edgecolors="k", **style)
    for axis, floor, label in (
        (left, floor_err, "p99 range error vs float64 geometry (m)"),
        (right, floor_rate, "(leaks + false hits) / rays"),
    ):
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.axhline(floor, color="0.6", lw=0.8, ls=":")
        axis.set_xlabel("run time (ns per ray, 2 threads, NumPy in and out)")
        axis.set_ylabel(label)
        axis.grid(True, which="both", alpha=0.25)
        axis.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        axis.xaxis.set_minor_formatter(FuncFormatter(lambda v, _: f"{v:g}" if str(f"{v:g}")[0] in "1235" else ""))
    left.axhline(PROMISE_P99_M, color="tab:red", lw=0.8, ls="--")
    left.text(left.get_xlim()[0], PROMISE_P99_M * 1.15, " 0.1 mm", color="tab:red", fontsize=8)
    left.text(left.get_xlim()[0], floor_err * 1.15, " zero (drawn at 1e-8)", color="0.4", fontsize=8)
    right.text(right.get_xlim()[0], floor_rate * 1.15, " zero (drawn at 1e-6)", color="0.4", fontsize=8)
    handles = [Line2D([], [], color=colours[k], marker="o", ls="", label=k) for k in kernels]
    handles += [Line2D([], [], color="0.3", marker=markers[s], ls="", label=s) for s in scenes]
    right.legend(handles=handles, fontsize=8, loc="center", title="kernel / scene (size: offset)", title_fontsize=8)
    fig.suptitle("sensorsim bench numerics: accuracy against run time, every kernel, scene and offset (0 .. 5e6 m)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return str(path)
