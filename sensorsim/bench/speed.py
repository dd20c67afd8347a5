"""``sensorsim bench speed``: sensorsim against Embree as reached from Python, side by side.

One run builds the procedural street (~300k triangles) and terrain (~2M triangles), builds each
engine's scene over them and casts the same rays through every engine at the same thread count:
a 128 x 2048 LiDAR sweep and a 1280 x 720 camera frame from the scene's sensor pose, and 1M
random rays from inside the scene's bounds. It prints build time, memory per triangle and
end-to-end Mrays/s (NumPy arrays in, NumPy t_hit and primitive ids out, every conversion
counted; best of K after a warm-up run), the ratios sensorsim / anchor, and how often sensorsim
and each anchor agree on hit or miss (a sanity check: a figure is worth nothing if the answers
differ). Ratios, not absolute figures, are what carry over between runs on a shared machine.
"""

from __future__ import annotations

import argparse
import gc
import json
import sys
import textwrap
import time
from typing import Any

import numpy as np

from sensorsim.bench.engines import EMBREEX_CHUNK
from sensorsim.commands.arguments import positive_int

SCENE_TRIANGLES = {"street": 300_000, "terrain": 2_000_000}
QUICK_SCENE_TRIANGLES = {"street": 20_000, "terrain": 100_000}
WORKLOADS = ("lidar", "camera", "random")
ANCHOR_NAMES = ("open3d", "embreex", "mitsuba", "mitsuba-coherent")
SEED = 0


def _name_list(choices: tuple[str, ...]):
    def parse(text: str) -> list[str]:
        names = [name.strip() for name in text.split(",") if name.strip()]
        unknown = [name for name in names if name not in choices]
        if unknown or not names:
            raise argparse.ArgumentTypeError(
                f"expected a comma-separated list of {', '.join(choices)}; got {text!r}"
            )
        return list(dict.fromkeys(names))

    return parse


def _thread_counts(text: str) -> list[int]:
    counts = [positive_int(part) for part in text.split(",")]
    return list(dict.fromkeys(counts))


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--threads", type=_thread_counts, default=[2],
        help="threads for every engine; several, comma-separated (1,2), run the whole table at each "
        "(default 2)",
    )
    parser.add_argument(
        "--repeat", type=positive_int, default=3, help="timed runs per figure, best kept (default 3)"
    )
    parser.add_argument(
        "--scenes", type=_name_list(tuple(SCENE_TRIANGLES)), default=list(SCENE_TRIANGLES),
        help="comma-separated: street,terrain (default both)",
    )
    parser.add_argument(
        "--workloads", type=_name_list(WORKLOADS), default=list(WORKLOADS),
        help="comma-separated: lidar,camera,random (default all)",
    )
    parser.add_argument(
        "--anchors", type=_name_list(ANCHOR_NAMES), default=list(ANCHOR_NAMES),
        help="comma-separated: open3d,embreex,mitsuba,mitsuba-coherent (default all; missing ones are reported)",
    )
    parser.add_argument("--quick", action="store_true", help="small scenes and ray sets: a smoke run")
    parser.add_argument(
        "--no-rss", dest="rss", action="store_false",
        help="skip the per-engine memory probes (each builds the scene again in a child process)",
    )
    parser.add_argument("--json", metavar="FILE", default=None, help="also write every figure to FILE")


def _workload(name: str, mesh, quick: bool) -> tuple[str, np.ndarray, np.ndarray, tuple[int, int] | None]:
    """``(label, origins, directions, grid)`` of one workload over one scene; grid: (rows,
    columns) of a sweep or a frame (row-major, as their rays come), None for random rays."""
    from sensorsim.bench import rays

    if name == "lidar":
        channels, columns = (32, 512) if quick else (128, 2048)
        return f"{channels}x{columns}", *rays.lidar_sweep(mesh.sensor_origin, channels, columns), (channels, columns)
    if name == "camera":
        width, height = (320, 180) if quick else (1280, 720)
        return f"{width}x{height}", *rays.camera_frame(mesh.sensor_origin, mesh.look_at, width, height), (height, width)
    n = 50_000 if quick else 1_000_000
    return "random", *rays.random_rays(mesh.bounds, n, seed=SEED), None


def _progress(message: str) -> None:
    print(message, file=sys.stderr, flush=True)


def _timed(function, *args) -> tuple[float, Any]:
    """One call, timed with the garbage collector held off (as timeit does)."""
    gc.collect()
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        start = time.perf_counter()
        result = function(*args)
        seconds = time.perf_counter() - start
    finally:
        if was_enabled:
            gc.enable()
    return seconds, result


def _agreement(reference: tuple[np.ndarray, np.ndarray], other: tuple[np.ndarray, np.ndarray]) -> dict:
    t_ref, id_ref = reference
    t_other, id_other = other
    hit_ref, hit_other = np.isfinite(t_ref), np.isfinite(t_other)
    both = hit_ref & hit_other
    result = {
        "hit_agreement": float(np.mean(hit_ref == hit_other)),
        "primitive_agreement": float(np.mean(id_ref[both] == id_other[both])) if both.any() else None,
    }
    if both.any():
        relative = np.abs(t_ref[both].astype(np.float64) - t_other[both]) / np.maximum(t_other[both], 1e-30)
        result["t_relative_difference_p99"] = float(np.quantile(relative, 0.99))
    return result


def run(args: argparse.Namespace) -> int:
    """The whole table at each thread count asked for, one after the other in this process."""
    counts = args.threads if isinstance(args.threads, list) else [args.threads]
    documents = []
    for threads in counts:
        one = argparse.Namespace(**{**vars(args), "threads": threads, "json": None})
        code, document = _run_once(one)
        if code != 0:
            return code
        documents.append(document)
    if args.json:
        with open(args.json, "w") as out:
            json.dump(documents[0] if len(documents) == 1 else {"runs": documents}, out, indent=2, default=float)
    return 0


def _run_once(args: argparse.Namespace) -> tuple[int, dict]:
    from sensorsim.bench import engines as engine_module
    from sensorsim.scenes import SCENES

    threads, repeat = args.threads, args.repeat
    wanted = ["sensorsim"] + list(args.anchors)
    loaded: dict[str, Any] = {}
    status: dict[str, str] = {}
    for name in wanted:
        engine, why = engine_module.load_engine(name)
        status[name] = why
        if engine is not None:
            loaded[name] = engine
    if not loaded:
        for name in wanted:
            print(f"{name}: {status[name]}")
        print("sensorsim bench speed: no engine to measure", file=sys.stderr)
        return 1, {}
    reference = "sensorsim" if "sensorsim" in loaded else next(iter(loaded))
    targets = QUICK_SCENE_TRIANGLES if args.quick else SCENE_TRIANGLES

    build_rows: list[dict] = []
    cast_rows: list[dict] = []
    try:
        for scene_name in args.scenes:
            mesh = SCENES[scene_name](targets[scene_name], SEED)
            triangles = int(mesh.faces.shape[0])
            _progress(f"{scene_name}: {triangles:,} triangles")
            built: dict[str, Any] = {}
            for name, engine in loaded.items():
                row = {"scene": scene_name, "triangles": triangles, "engine": name,
                       "build_note": engine.build_note}
                try:
                    times = []
                    for _ in range(repeat):
                        built.pop(name, None)  # free the previous build before timing the next
                        seconds, built[name] = _timed(engine.build, mesh.vertices, mesh.faces, threads)
                        times.append(seconds)
                    row["build_s"] = min(times)
                    row["build_times_s"] = times
                    row["reported_bytes_per_triangle"] = engine.reported_bytes_per_triangle(built[name])
                except Exception as error:  # one engine failing must not hide the others' figures
                    built.pop(name, None)
                    row["error"] = f"{type(error).__name__}: {error}"
                if args.rss and "error" not in row:
                    probe = engine_module.measure_build_rss(
                        name, scene_name, targets[scene_name], SEED, threads
                    )
                    if "rss_bytes" in probe:
                        row["rss_bytes"] = probe["rss_bytes"]
                        row["rss_bytes_untrimmed"] = probe["rss_bytes_untrimmed"]
                        row["rss_bytes_per_triangle"] = probe["rss_bytes"] / probe["triangles"]
                        mine, child = row["reported_bytes_per_triangle"], probe["reported_bytes_per_triangle"]
                        if mine is not None and child is not None and abs(mine - child) > 1e-9 * mine:
                            row["rss_error"] = (
                                f"the child's build reports {child:.1f} B/tri, this one {mine:.1f}: "
                                "the extension changed during the run"
                            )
                    else:
                        row["rss_error"] = probe.get("error", "unknown")
                build_rows.append(row)
                _progress(f"  {name}: build {row.get('build_s', float('nan')):.3f} s {row.get('error', '')}")

            for workload in args.workloads:
                label, origins, directions, grid = _workload(workload, mesh, args.quick)
                cast_rows.append(
                    _measure_workload(scene_name, triangles, workload, label, origins, directions, grid,
                                      loaded, built, reference, threads, repeat)
                )
                _progress(f"  {workload}: done")
            built.clear()
            gc.collect()
    finally:
        for engine in loaded.values():
            engine.close()

    report = _report(args, status, reference, build_rows, cast_rows, targets)
    print(report, flush=True)
    document = {
        "threads": threads,
        "repeat": repeat,
        "quick": bool(args.quick),
        "seed": SEED,
        "engines": status,
        "agreement_reference": reference,
        "build": build_rows,
        "cast": cast_rows,
    }
    return 0, document


def _measure_workload(scene_name, triangles, workload, label, origins, directions, grid,
                      loaded, built, reference, threads, repeat) -> dict:
    """Warm-up cast per engine, then ``repeat`` rounds over all engines in turn (so a noisy
    moment of the machine spreads over every engine rather than hitting one), best time kept."""
    n = int(origins.shape[0])
    row: dict[str, Any] = {"scene": scene_name, "triangles": triangles, "workload": workload,
                           "rays_label": label, "rays": n, "engines": {}}
    results: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    times: dict[str, list[float]] = {}
    for name in built:
        try:
            results[name] = loaded[name].cast(built[name], origins, directions, threads, grid)
            times[name] = []
        except Exception as error:
            row["engines"][name] = {"error": f"{type(error).__name__}: {error}"}
    for _ in range(repeat):
        for name in list(times):
            try:
                seconds, _ = _timed(loaded[name].cast, built[name], origins, directions, threads, grid)
                times[name].append(seconds)
            except Exception as error:
                row["engines"][name] = {"error": f"{type(error).__name__}: {error}"}
                del times[name]
    for name, samples in times.items():
        best = min(samples)
        t_hit, _ = results[name]
        entry = {"mrays_s": n / best / 1e6, "best_s": best, "times_s": samples,
                 "hit_fraction": float(np.mean(np.isfinite(t_hit)))}
        if name != reference and reference in results:
            entry.update(_agreement(results[reference], results[name]))
        row["engines"][name] = entry
    speeds = {name: e["mrays_s"] for name, e in row["engines"].items() if "mrays_s" in e}
    if "sensorsim" in speeds:
        for name, speed in speeds.items():
            if name != "sensorsim":
                row["engines"][name]["ratio_sensorsim_over_this"] = speeds["sensorsim"] / speed
        anchors = {name: speed for name, speed in speeds.items() if name != "sensorsim"}
        if anchors:
            best_anchor = max(anchors, key=anchors.get)
            row["best_anchor"] = best_anchor
            row["ratio_sensorsim_over_best_anchor"] = speeds["sensorsim"] / anchors[best_anchor]
    return row


# --- the printed report ---------------------------------------------------------------------------

def _table(columns: list[tuple[str, str]], rows: list[list[str]]) -> list[str]:
    """Right-aligned columns under a two-line header: group names over their columns' span."""
    widths = [max(len(label), *(len(r[i]) for r in rows)) if rows else len(label)
              for i, (_, label) in enumerate(columns)]
    spans: list[tuple[str, int, int]] = []  # group, first column, last column
    for i, (group, _) in enumerate(columns):
        if spans and spans[-1][0] == group:
            spans[-1] = (group, spans[-1][1], i)
        else:
            spans.append((group, i, i))
    # Widen a group's last column if its name does not fit over the span.
    for group, first, last in spans:
        span = sum(widths[first:last + 1]) + 2 * (last - first)
        if len(group) > span:
            widths[last] += len(group) - span
    separator = " | "

    def join(cells: list[str], starts: list[int]) -> str:
        out = ""
        for i, cell in enumerate(cells):
            if i and i in starts:
                out += separator
            elif i:
                out += "  "
            out += cell.rjust(widths[i])
        return out

    starts = [first for _, first, _ in spans]
    group_line = ""
    for k, (group, first, last) in enumerate(spans):
        span = sum(widths[first:last + 1]) + 2 * (last - first)
        group_line += (separator if k else "") + group.center(span)
    lines = [group_line.rstrip(), join([label for _, label in columns], starts)]
    lines.append("-" * len(lines[1]))
    lines += [join(r, starts) for r in rows]
    return lines


def _f(value, digits: int = 2, suffix: str = "") -> str:
    if value is None:
        return "-"
    return f"{value:.{digits}f}{suffix}"


def _report(args, status, reference, build_rows, cast_rows, targets) -> str:
    engines = [name for name in ["sensorsim"] + list(args.anchors)]
    present = [name for name in engines if status[name] == "ok"]
    lines = [
        f"sensorsim bench speed: {args.threads} thread(s), best of {args.repeat} after a warm-up run; "
        f"NumPy arrays in, NumPy t_hit and primitive ids out, all conversions counted"
        + (" [--quick: small scenes and ray sets]" if args.quick else ""),
    ]
    for name in engines:
        if status[name] != "ok":
            lines.append(f"  {name}: {status[name]}")
    lines.append("")

    # Build and memory, one row per scene.
    columns = [("", "scene"), ("", "triangles")]
    for name in present:
        mark = "" if name == "sensorsim" else "*"
        columns.append((name, f"build s{mark}"))
        if name == "sensorsim":
            columns.append((name, "B/tri"))
        if args.rss:
            columns.append((name, "RSS B/tri"))
    rows = []
    for scene_name in args.scenes:
        scene_rows = {r["engine"]: r for r in build_rows if r["scene"] == scene_name}
        if not scene_rows:
            continue
        triangles = next(iter(scene_rows.values()))["triangles"]
        row = [scene_name, f"{triangles:,}"]
        for name in present:
            r = scene_rows.get(name, {})
            if "error" in r:
                row.append("error")
            else:
                row.append(_f(r.get("build_s"), 3))
            if name == "sensorsim":
                row.append(_f(r.get("reported_bytes_per_triangle"), 1))
            if args.rss:
                row.append(_f(r.get("rss_bytes_per_triangle"), 1))
        rows.append(row)
    lines.append("Build time and memory")
    lines += _table(columns, rows)
    lines.append("")

    # Throughput, one row per scene and workload.
    anchors = [name for name in present if name != "sensorsim"]
    columns = [("", "scene"), ("", "workload"), ("", "rays"), ("", "hits")]
    for name in present:
        columns.append((name, "Mrays/s"))
        if name != "sensorsim":
            if "sensorsim" in present:
                columns.append((name, "ratio"))
            if name != reference:
                columns.append((name, "hit agree"))
    if "sensorsim" in present and anchors:
        columns += [("vs best anchor", "anchor"), ("vs best anchor", "ratio")]
    rows = []
    for r in cast_rows:
        entries = r["engines"]
        reference_entry = entries.get(reference, {})
        rays = r["rays_label"] if r["workload"] != "random" else f"{r['rays']:,}"
        hits = reference_entry.get("hit_fraction")
        row = [r["scene"], r["workload"], rays, _f(None if hits is None else 100 * hits, 1, "%")]
        for name in present:
            e = entries.get(name, {})
            row.append("error" if "error" in e else _f(e.get("mrays_s"), 2))
            if name != "sensorsim":
                if "sensorsim" in present:
                    ratio = e.get("ratio_sensorsim_over_this")
                    row.append(_f(ratio, 2, "x"))
                if name != reference:
                    agree = e.get("hit_agreement")
                    row.append(_f(None if agree is None else 100 * agree, 3, "%"))
        if "sensorsim" in present and anchors:
            row += [r.get("best_anchor", "-"), _f(r.get("ratio_sensorsim_over_best_anchor"), 2, "x")]
        rows.append(row)
    lines.append("End-to-end throughput")
    lines += _table(columns, rows)
    lines.append("")

    errors = [f"  {r['engine']} on {r['scene']}: {r['error']}" for r in build_rows if "error" in r]
    errors += [f"  {name} on {r['scene']} {r['workload']}: {e['error']}"
               for r in cast_rows for name, e in r["engines"].items() if "error" in e]
    errors += [f"  {r['engine']} on {r['scene']}: RSS probe failed: {r['rss_error']}"
               for r in build_rows if "rss_error" in r]
    if errors:
        lines.append("Errors:")
        lines += errors
        lines.append("")

    notes = ["Notes:"]
    described = {"street": "procedural street", "terrain": "jittered closed terrain"}
    scenes = ", ".join(f"{described[name]} ({targets[name]:,} target)" for name in args.scenes)
    notes.append(
        f"  scenes: {scenes}, seed {SEED}; rays: LiDAR sweep and camera frame from the scene's sensor "
        "pose, random rays with origins inside the scene's bounds."
    )
    if anchors:
        notes.append("  * build s of the anchors = construct + first cast of 1 ray: they build lazily.")
    if "embreex" in present:
        notes.append(
            "  embreex: run(O, D, output=1) on N Python threads pulling chunks of "
            f"{EMBREEX_CHUNK:,} rays (it releases the GIL); its build uses Embree's default thread count."
        )
    if "mitsuba" in present or "mitsuba-coherent" in present:
        notes.append(
            "  mitsuba: Mitsuba 3 llvm_ad_rgb (Embree 3 inside), scene.ray_intersect_preliminary(ray, "
            "coherent=False | True), Dr.Jit's thread pool at N threads; the kernel is compiled on the first "
            "cast and cached, so the best of the repeats leaves the compilation out."
        )
    if "sensorsim" in present:
        notes.append(
            "  B/tri: sensorsim's own count, scene.stats['bytes_per_triangle']; sensorsim traces with "
            "scene.stats['simd'] (the best instruction set of this CPU)."
        )
        notes.append(
            "  sensorsim gets the sweep and the frame as grids, (rows, columns, 3) views of the same "
            "arrays (as the sensors pass their rays), and traces them in tiles of neighbours; every "
            "engine casts the same rays in the same order."
        )
    if args.rss:
        notes.append(
            "  RSS B/tri: growth of the resident set (/proc/self/statm) across build + first cast, in a "
            "fresh child interpreter after a warm-up build, both readings after malloc_trim(0), divided by "
            "triangles; includes the engine's copy of the vertices and indices (the growth before the "
            "trim, which also counts build scratch the allocator kept, is in --json as rss_bytes_untrimmed)."
        )
    if "sensorsim" in present and anchors:
        notes.append("  ratio = sensorsim Mrays/s / that engine's (above 1: sensorsim is faster).")
    if len(present) > 1:
        notes.append(
            f"  hits = share of rays that hit ({reference}); hit agree = share of rays on which {reference} "
            "and that engine agree on hit or miss."
        )
    lines.append(notes[0])
    lines += [textwrap.fill(note, 100, initial_indent="", subsequent_indent="    ") for note in notes[1:]]
    return "\n".join(lines)
