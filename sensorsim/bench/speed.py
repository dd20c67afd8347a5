"""``sensorsim bench speed``: sensorsim against Embree as reached from Python, side by side.

One run builds the procedural street (~300k triangles) and terrain (~2M triangles), builds each
engine's scene over them and casts the same rays through every engine at the same thread count:
a 128 x 2048 LiDAR sweep and a 1280 x 720 camera frame from the scene's sensor pose, and 1M
random rays from inside the scene's bounds. The sweep and the frame go to every engine in each
order that helps one (row-major, and 4 x 4 tiles of neighbours flattened tile by tile), and to
sensorsim also as its grid; each engine is reported in its best order.

Each engine runs in a worker process of its own (``sensorsim.bench.worker``), so that no
engine's idle thread pool taxes another's figure; the driver interleaves the engines round by
round, one busy at a time. It prints build time, memory per triangle and end-to-end Mrays/s
(NumPy arrays in, NumPy t_hit and primitive ids out, every conversion counted; the median of
``--repeat`` rounds after a warm-up cast, with the spread), the ratios sensorsim / anchor, and
how far each anchor agrees with sensorsim on hit or miss, triangle and distance (a figure is
worth nothing if the answers differ). Ratios, not absolute figures, carry over between runs on a
shared machine.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import sys
import tempfile
import textwrap
import time
from pathlib import Path
from typing import Any

import numpy as np

from sensorsim.bench import rays as rays_module
from sensorsim.commands.arguments import positive_int, positive_int_list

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
            raise argparse.ArgumentTypeError(f"expected a comma-separated list of {', '.join(choices)}; got {text!r}")
        return list(dict.fromkeys(names))

    return parse


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--threads",
        type=positive_int_list,
        default=(2,),
        help="threads for every engine; several, comma-separated (1,2), run the whole table at each (default 2)",
    )
    parser.add_argument(
        "--repeat",
        type=positive_int,
        default=5,
        help="timed rounds per figure after a warm-up; the median is reported with the spread (default 5)",
    )
    parser.add_argument(
        "--scenes",
        type=_name_list(tuple(SCENE_TRIANGLES)),
        default=list(SCENE_TRIANGLES),
        help="comma-separated: street,terrain (default both)",
    )
    parser.add_argument(
        "--workloads",
        type=_name_list(WORKLOADS),
        default=list(WORKLOADS),
        help="comma-separated: lidar,camera,random (default all)",
    )
    parser.add_argument(
        "--anchors",
        type=_name_list(ANCHOR_NAMES),
        default=list(ANCHOR_NAMES),
        help="comma-separated: open3d,embreex,mitsuba,mitsuba-coherent (default all; missing ones are reported)",
    )
    parser.add_argument("--quick", action="store_true", help="small scenes and ray sets: a smoke run")
    parser.add_argument(
        "--no-rss",
        dest="rss",
        action="store_false",
        help="skip the per-engine memory probes (each builds the scene again in a child process)",
    )
    parser.add_argument("--json", metavar="FILE", default=None, help="also write every figure to FILE")


def _workload(name: str, mesh, quick: bool) -> tuple[str, np.ndarray, np.ndarray, tuple[int, int] | None]:
    """``(label, origins, directions, grid)`` of one workload over one scene; grid: (rows,
    columns) of a sweep or a frame (row-major, as their rays come), None for random rays."""
    rays = rays_module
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


def _agreement(reference: tuple[np.ndarray, np.ndarray], other: tuple[np.ndarray, np.ndarray]) -> dict:
    """How far ``other``'s (t_hit, primitive_ids) agree with ``reference``'s on the same rays."""
    t_ref, id_ref = reference
    t_other, id_other = other
    hit_ref, hit_other = np.isfinite(t_ref), np.isfinite(t_other)
    both = hit_ref & hit_other
    result: dict[str, Any] = {
        "hit_agreement": float(np.mean(hit_ref == hit_other)),
        "primitive_agreement": float(np.mean(id_ref[both] == id_other[both])) if both.any() else None,
    }
    if both.any():
        relative = np.abs(t_ref[both].astype(np.float64) - t_other[both]) / np.maximum(t_other[both], 1e-30)
        result["t_relative_difference_p99"] = float(np.quantile(relative, 0.99))
    return result


class EngineProcess:
    """The driver's handle on one engine's worker process (``sensorsim.bench.worker``)."""

    def __init__(self, name: str, context) -> None:
        from sensorsim.bench.worker import serve

        self.name = name
        self._connection, child = context.Pipe()
        self._process = context.Process(target=serve, args=(child, name), name=f"bench-{name}", daemon=True)
        self._process.start()
        child.close()
        try:
            self.status, self.description = self._receive()
        except EngineError as error:
            self.status, self.description = f"not usable ({error})", None
        if self.description is None:
            self.close()

    @property
    def usable(self) -> bool:
        return self.description is not None

    def _receive(self):
        if not self._connection.poll(WORKER_TIMEOUT_S):
            self._process.kill()
            raise EngineError(f"no answer within {WORKER_TIMEOUT_S} s")
        try:
            return self._connection.recv()
        except EOFError:
            self._process.join(5)
            raise EngineError(f"the worker process ended (exit code {self._process.exitcode})") from None

    def call(self, *command):
        """Run one command in the worker; its reply value, or EngineError."""
        if not self._process.is_alive():
            raise EngineError(f"the worker process ended (exit code {self._process.exitcode})")
        self._connection.send(command)
        answer = self._receive()
        if answer[0] != "ok":
            raise EngineError(answer[1])
        return answer[1]

    def close(self) -> None:
        if self._process.is_alive():
            try:
                self._connection.send(("close",))
                self._connection.poll(10) and self._connection.recv()
            except (OSError, EOFError):
                pass
            self._process.join(10)
            if self._process.is_alive():
                self._process.kill()
        self._connection.close()


class EngineError(RuntimeError):
    """An engine's call failed (the message says how); the other engines go on."""


#: Pause before each timed cast: long enough for the thread pools of the engine timed before
#: (in their own processes) to stop spinning and sleep, so that they take no core from this one.
SETTLE_S = 0.1

#: How long a worker may take over one command (a build of the 2M terrain takes seconds).
WORKER_TIMEOUT_S = 900


def _spread(samples: list[float]) -> dict:
    """Median of the samples and their spread: (max - min) / median."""
    median = float(np.median(samples))
    return {
        "median_s": median,
        "min_s": float(min(samples)),
        "max_s": float(max(samples)),
        "spread": (max(samples) - min(samples)) / median if median > 0 else 0.0,
    }


def run(args: argparse.Namespace) -> int:
    """The whole table at each thread count asked for, one after the other."""
    counts = list(args.threads) if isinstance(args.threads, (list, tuple)) else [args.threads]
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


def _orders(workload: str) -> tuple[str, ...]:
    return rays_module.ORDERS if workload in ("lidar", "camera") else ("as drawn",)


def _run_once(args: argparse.Namespace) -> tuple[int, dict]:
    from sensorsim.bench import engines as engine_module
    from sensorsim.scenes import SCENES

    threads, repeat = args.threads, args.repeat
    wanted = ["sensorsim"] + list(args.anchors)
    context = multiprocessing.get_context("spawn")
    workers: dict[str, EngineProcess] = {}
    status: dict[str, str] = {}
    descriptions: dict[str, dict] = {}
    for name in wanted:
        worker = EngineProcess(name, context)
        status[name] = worker.status
        if worker.usable:
            workers[name] = worker
            descriptions[name] = worker.description
    if not workers:
        for name in wanted:
            print(f"{name}: {status[name]}")
        print("sensorsim bench speed: no engine to measure", file=sys.stderr)
        return 1, {}
    reference = "sensorsim" if "sensorsim" in workers else next(iter(workers))
    targets = QUICK_SCENE_TRIANGLES if args.quick else SCENE_TRIANGLES

    build_rows: list[dict] = []
    cast_rows: list[dict] = []
    try:
        with tempfile.TemporaryDirectory(prefix="sensorsim-bench-speed-") as folder:
            for scene_name in args.scenes:
                mesh = SCENES[scene_name](targets[scene_name], SEED)
                triangles = int(mesh.faces.shape[0])
                _progress(f"{scene_name}: {triangles:,} triangles")
                vertices_path, faces_path = Path(folder) / "vertices.npy", Path(folder) / "faces.npy"
                np.save(vertices_path, np.ascontiguousarray(mesh.vertices, dtype=np.float64))
                np.save(faces_path, np.ascontiguousarray(mesh.faces, dtype=np.int32))
                built: list[str] = []
                for name, worker in workers.items():
                    row = _build_row(
                        worker,
                        engine_module,
                        scene_name,
                        triangles,
                        str(vertices_path),
                        str(faces_path),
                        threads,
                        repeat,
                        args.rss,
                        targets,
                    )
                    build_rows.append(row)
                    if "error" not in row:
                        built.append(name)
                    _progress(f"  {name}: build {row.get('build_s', float('nan')):.3f} s {row.get('error', '')}")
                for workload in args.workloads:
                    label, origins, directions, grid = _workload(workload, mesh, args.quick)
                    cast_rows.append(
                        _measure_workload(
                            scene_name,
                            triangles,
                            workload,
                            label,
                            origins,
                            directions,
                            grid,
                            {name: workers[name] for name in built},
                            reference,
                            threads,
                            repeat,
                            Path(folder),
                        )
                    )
                    _progress(f"  {workload}: done")
                for name in built:
                    try:
                        workers[name].call("drop")
                    except EngineError:
                        pass
    finally:
        for worker in workers.values():
            worker.close()

    report = _report(args, status, descriptions, reference, build_rows, cast_rows, targets)
    print(report, flush=True)
    document = {
        "threads": threads,
        "repeat": repeat,
        "quick": bool(args.quick),
        "seed": SEED,
        "statistic": f"median of {repeat} rounds after a warm-up cast; spread = (max - min) / median",
        "engines": status,
        "engine_descriptions": descriptions,
        "agreement_reference": reference,
        "build": build_rows,
        "cast": cast_rows,
    }
    return 0, document


def _build_row(
    worker, engine_module, scene_name, triangles, vertices_path, faces_path, threads, repeat, rss, targets
) -> dict:
    row: dict[str, Any] = {
        "scene": scene_name,
        "triangles": triangles,
        "engine": worker.name,
        "build_note": _build_note(worker.name),
    }
    try:
        built = worker.call("build", vertices_path, faces_path, threads, repeat)
        stats = _spread(built["times_s"])
        row["build_s"] = stats["median_s"]
        row["build_spread"] = stats["spread"]
        row["build_times_s"] = built["times_s"]
        row["reported_bytes_per_triangle"] = built["reported_bytes_per_triangle"]
    except EngineError as error:
        row["error"] = str(error)
    if rss and "error" not in row:
        probe = engine_module.measure_build_rss(worker.name, scene_name, targets[scene_name], SEED, threads)
        if "rss_bytes" in probe:
            row["rss_bytes"] = probe["rss_bytes"]
            row["rss_bytes_untrimmed"] = probe["rss_bytes_untrimmed"]
            row["rss_bytes_per_triangle"] = probe["rss_bytes"] / probe["triangles"]
            mine, child = row["reported_bytes_per_triangle"], probe["reported_bytes_per_triangle"]
            if mine is not None and child is not None and abs(mine - child) > 1e-9 * mine:
                row["rss_error"] = (
                    f"the probe's build reports {child:.1f} B/tri, the timed one {mine:.1f}: "
                    "the extension changed during the run"
                )
        else:
            row["rss_error"] = probe.get("error", "unknown")
    return row


def _build_note(name: str) -> str:
    from sensorsim.bench.engines import ENGINE_CLASSES

    return ENGINE_CLASSES[name].build_note


def _measure_workload(
    scene_name, triangles, workload, label, origins, directions, grid, workers, reference, threads, repeat, folder: Path
) -> dict:
    """Every engine casts the same rays in every order of the workload (and sensorsim its grid):
    a warm-up cast each (its result kept for the agreement check), then ``repeat`` rounds over
    all engines in turn, so that a noisy moment of the machine spreads over every engine rather
    than hitting one. Each engine's figure is the median of its best order."""
    n = int(origins.shape[0])
    row: dict[str, Any] = {
        "scene": scene_name,
        "triangles": triangles,
        "workload": workload,
        "rays_label": label,
        "rays": n,
        "engines": {},
    }
    results: dict[tuple[str, str], tuple[np.ndarray, np.ndarray]] = {}
    samples: dict[tuple[str, str], list[float]] = {}
    errors: dict[str, str] = {}
    for order in _orders(workload):
        permutation = rays_module.tile_order(*grid) if order == "tiles" else None
        # (engine, order, permutation, grid) of each cast of this order; sensorsim's grid goes with row-major
        these = [(name, order, permutation, None) for name in workers]
        if order == "row-major" and "sensorsim" in workers:
            these.append(("sensorsim", "grid", None, grid))
        o_path, d_path = folder / "origins.npy", folder / "directions.npy"
        np.save(o_path, origins if permutation is None else origins[permutation])
        np.save(d_path, directions if permutation is None else directions[permutation])
        for name in workers:
            if name in errors:
                continue
            try:
                workers[name].call("rays", str(o_path), str(d_path))
            except EngineError as error:
                errors[name] = str(error)
        live = [run for run in these if run[0] not in errors]
        for name, run_order, run_permutation, run_grid in live:  # warm-up, and the answers
            try:
                cast = workers[name].call("cast", threads, run_grid, True)
            except EngineError as error:
                errors[name] = str(error)
                continue
            t_hit, primitive_ids = cast["result"]
            if run_permutation is not None:  # back to the row-major order of the rays as made
                inverse = np.argsort(run_permutation)
                t_hit, primitive_ids = t_hit[inverse], primitive_ids[inverse]
            results[(name, run_order)] = (t_hit, primitive_ids)
            samples[(name, run_order)] = []
        for _ in range(repeat):
            for name, run_order, _, run_grid in live:
                if name in errors:
                    continue
                try:
                    time.sleep(SETTLE_S)
                    # An untimed cast first puts this engine's scene and rays back in the caches
                    # that the engine before it used: each is timed warm, as a loop of scans runs.
                    workers[name].call("cast", threads, run_grid, False)
                    samples[(name, run_order)].append(workers[name].call("cast", threads, run_grid, False)["seconds"])
                except EngineError as error:
                    errors[name] = str(error)
    for name in workers:
        if name in errors:
            row["engines"][name] = {"error": errors[name]}
            continue
        orders = {}
        for (engine, order), times in samples.items():
            if engine != name or not times:
                continue
            stats = _spread(times)
            orders[order] = {"mrays_s": n / stats["median_s"] / 1e6, "spread": stats["spread"], "times_s": times}
        if not orders:
            continue
        best = max(orders, key=lambda order: orders[order]["mrays_s"])
        t_hit, _ = results[(name, best)]
        entry: dict[str, Any] = {
            "mrays_s": orders[best]["mrays_s"],
            "order": best,
            "spread": orders[best]["spread"],
            "orders": orders,
            "hit_fraction": float(np.mean(np.isfinite(t_hit))),
        }
        reference_key = (reference, "row-major") if (reference, "row-major") in results else (reference, "as drawn")
        if reference_key in results:
            if name != reference:
                worst = None
                for (engine, order), answer in results.items():
                    if engine == name:
                        agreement = _agreement(results[reference_key], answer)
                        if worst is None or agreement["hit_agreement"] < worst["hit_agreement"]:
                            worst = {**agreement, "agreement_order": order}
                entry.update(worst or {})
            else:  # the same engine in another order must give the very same answers
                entry["orders_identical"] = all(
                    np.array_equal(results[reference_key][0], answer[0])
                    and np.array_equal(results[reference_key][1], answer[1])
                    for (engine, _), answer in results.items()
                    if engine == name
                )
        if name == "sensorsim":
            flat = [o for o in orders if o != "grid"]
            if flat:
                best_flat = max(flat, key=lambda order: orders[order]["mrays_s"])
                entry["flat_mrays_s"], entry["flat_order"] = orders[best_flat]["mrays_s"], best_flat
        row["engines"][name] = entry
    speeds = {name: e["mrays_s"] for name, e in row["engines"].items() if "mrays_s" in e}
    if "sensorsim" in speeds:
        mine = samples[("sensorsim", row["engines"]["sensorsim"]["order"])]
        for name in speeds:
            if name != "sensorsim":
                theirs = samples[(name, row["engines"][name]["order"])]
                # Each round's ratio of the two engines' times, cast moments apart: the machine's
                # slow drifts cancel in it, which they do not in a ratio of two medians.
                ratios = [other / own for own, other in zip(mine, theirs)]
                row["engines"][name]["ratio_sensorsim_over_this"] = float(np.median(ratios))
                row["engines"][name]["ratio_rounds"] = ratios
        anchors = {name: speed for name, speed in speeds.items() if name != "sensorsim"}
        if anchors:
            best_anchor = max(anchors, key=lambda name: anchors[name])
            row["best_anchor"] = best_anchor
            row["ratio_sensorsim_over_best_anchor"] = row["engines"][best_anchor]["ratio_sensorsim_over_this"]
            rounds = row["engines"][best_anchor]["ratio_rounds"]
            row["ratio_best_anchor_range"] = [float(min(rounds)), float(max(rounds))]
            if "flat_mrays_s" in row["engines"]["sensorsim"]:
                mine_flat = samples[("sensorsim", row["engines"]["sensorsim"]["flat_order"])]
                theirs = samples[(best_anchor, row["engines"][best_anchor]["order"])]
                row["ratio_sensorsim_flat_over_best_anchor"] = float(
                    np.median([b / a for a, b in zip(mine_flat, theirs)])
                )
    return row


# --- the printed report ---------------------------------------------------------------------------


def _table(columns: list[tuple[str, str]], rows: list[list[str]]) -> list[str]:
    """Right-aligned columns under a two-line header: group names over their columns' span."""
    widths = [
        max(len(label), *(len(r[i]) for r in rows)) if rows else len(label) for i, (_, label) in enumerate(columns)
    ]
    spans: list[tuple[str, int, int]] = []  # group, first column, last column
    for i, (group, _) in enumerate(columns):
        if spans and spans[-1][0] == group:
            spans[-1] = (group, spans[-1][1], i)
        else:
            spans.append((group, i, i))
    # Widen a group's last column if its name does not fit over the span.
    for group, first, last in spans:
        span = sum(widths[first : last + 1]) + 2 * (last - first)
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
        span = sum(widths[first : last + 1]) + 2 * (last - first)
        group_line += (separator if k else "") + group.center(span)
    lines = [group_line.rstrip(), join([label for _, label in columns], starts)]
    lines.append("-" * len(lines[1]))
    lines += [join(r, starts) for r in rows]
    return lines


def _f(value, digits: int = 2, suffix: str = "") -> str:
    if value is None:
        return "-"
    return f"{value:.{digits}f}{suffix}"


_SHORT_ORDER = {"row-major": "rows", "tiles": "tiles", "grid": "grid", "as drawn": "-"}


def _report(args, status, descriptions, reference, build_rows, cast_rows, targets) -> str:
    engines = [name for name in ["sensorsim"] + list(args.anchors)]
    present = [name for name in engines if status[name] == "ok"]
    lines = [
        f"sensorsim bench speed: {args.threads} thread(s), median of {args.repeat} rounds after a warm-up cast, "
        "each engine in its own process; NumPy arrays in, NumPy t_hit and primitive ids out, all conversions "
        "counted" + (" [--quick: small scenes and ray sets]" if args.quick else ""),
    ]
    for name in engines:
        if status[name] != "ok":
            lines.append(f"  {name}: {status[name]}")
    lines.append("")

    # Build and memory, one row per scene.
    columns = [("", "scene"), ("", "triangles")]
    for name in present:
        mark = "" if name == "sensorsim" else "*"
        columns += [(name, f"build s{mark}"), (name, "spread")]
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
            row.append("error" if "error" in r else _f(r.get("build_s"), 3))
            row.append(_f(None if "build_spread" not in r else 100 * r["build_spread"], 0, "%"))
            if name == "sensorsim":
                row.append(_f(r.get("reported_bytes_per_triangle"), 1))
            if args.rss:
                row.append(_f(r.get("rss_bytes_per_triangle"), 1))
        rows.append(row)
    lines.append("Build time (median) and memory")
    lines += _table(columns, rows)
    lines.append("")

    # Throughput, one row per scene and workload, every engine in its best order.
    anchors = [name for name in present if name != "sensorsim"]
    columns = [("", "scene"), ("", "workload"), ("", "rays"), ("", "hits")]
    for name in present:
        columns += [(name, "Mrays/s"), (name, "order")]
        if name != "sensorsim" and "sensorsim" in present:
            columns.append((name, "ratio"))
    if "sensorsim" in present and anchors:
        columns += [
            ("vs best anchor", "anchor"),
            ("vs best anchor", "ratio"),
            ("vs best anchor", "rounds"),
            ("vs best anchor", "flat ratio"),
        ]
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
            row.append(_SHORT_ORDER.get(e.get("order"), "-"))
            if name != "sensorsim" and "sensorsim" in present:
                row.append(_f(e.get("ratio_sensorsim_over_this"), 2, "x"))
        if "sensorsim" in present and anchors:
            spread = r.get("ratio_best_anchor_range")
            row += [
                r.get("best_anchor", "-"),
                _f(r.get("ratio_sensorsim_over_best_anchor"), 2, "x"),
                "-" if spread is None else f"{spread[0]:.2f}-{spread[1]:.2f}",
                _f(r.get("ratio_sensorsim_flat_over_best_anchor"), 2, "x"),
            ]
        rows.append(row)
    lines.append("End-to-end throughput, each engine in its best order (median Mrays/s)")
    lines += _table(columns, rows)
    lines.append("")

    # Agreement with the reference engine, each anchor's worst order.
    compared = [name for name in present if name != reference]
    if compared:
        columns = [("", "scene"), ("", "workload")]
        for name in compared:
            columns += [(name, "hit/miss"), (name, "same prim"), (name, "t p99")]
        rows = []
        for r in cast_rows:
            row = [r["scene"], r["workload"]]
            for name in compared:
                e = r["engines"].get(name, {})
                row += [
                    _f(None if e.get("hit_agreement") is None else 100 * e["hit_agreement"], 3, "%"),
                    _f(None if e.get("primitive_agreement") is None else 100 * e["primitive_agreement"], 3, "%"),
                    "-" if e.get("t_relative_difference_p99") is None else f"{e['t_relative_difference_p99']:.1e}",
                ]
            rows.append(row)
        lines.append(f"Agreement with {reference} on the same rays (each engine's worst order)")
        lines += _table(columns, rows)
        lines.append("")

    # Every order of the coherent workloads.
    order_names = ["grid", "row-major", "tiles"]
    columns = [("", "scene"), ("", "workload"), ("", "engine")]
    for order in order_names:
        columns += [(order, "Mrays/s"), (order, "spread")]
    rows = []
    for r in cast_rows:
        if r["workload"] == "random":
            continue
        for name in present:
            orders = r["engines"].get(name, {}).get("orders", {})
            if not orders:
                continue
            row = [r["scene"], r["workload"], name]
            for order in order_names:
                o = orders.get(order)
                row += [
                    _f(None if o is None else o["mrays_s"], 2),
                    _f(None if o is None else 100 * o["spread"], 0, "%"),
                ]
            rows.append(row)
    if rows:
        lines.append("Every order of the sweep and the frame (median Mrays/s)")
        lines += _table(columns, rows)
        lines.append("")

    errors = [f"  {r['engine']} on {r['scene']}: {r['error']}" for r in build_rows if "error" in r]
    errors += [
        f"  {name} on {r['scene']} {r['workload']}: {e['error']}"
        for r in cast_rows
        for name, e in r["engines"].items()
        if "error" in e
    ]
    errors += [
        f"  {r['engine']} on {r['scene']}: RSS probe failed: {r['rss_error']}" for r in build_rows if "rss_error" in r
    ]
    errors += [
        f"  sensorsim on {r['scene']} {r['workload']}: the orders gave different answers"
        for r in cast_rows
        if r["engines"].get("sensorsim", {}).get("orders_identical") is False
    ]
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
    notes.append(
        "  orders: every engine casts the sweep and the frame as flat (R, 3) arrays twice, row-major (rows) "
        f"and in {rays_module.TILE}x{rays_module.TILE} tiles of neighbours, tile by tile (tiles); sensorsim "
        "also as its (rows, columns, 3) grid (grid), which it traces in tiles itself. Each engine's figure is "
        "its best order; 'flat ratio' is sensorsim's best flat order against the best anchor."
    )
    if anchors:
        notes.append("  * build s of the anchors = construct + first cast of 1 ray: they build lazily.")
    for name in present:
        description = descriptions.get(name) or {}
        versions = ", ".join(f"{k} {v}" for k, v in description.get("versions", {}).items())
        notes.append(
            f"  {name} ({versions}): {description.get('settings', '')}; computes "
            f"{', '.join(description.get('outputs', []))}."
        )
    if args.rss:
        notes.append(
            "  RSS B/tri: growth of the resident set (/proc/self/statm) across build + first cast, in a "
            "fresh child interpreter after a warm-up build, both readings after malloc_trim(0), divided by "
            "triangles; includes the engine's copy of the vertices and indices (the growth before the "
            "trim, which also counts build scratch the allocator kept, is in --json as rss_bytes_untrimmed)."
        )
    if "sensorsim" in present and anchors:
        notes.append(
            "  ratio = the median over the rounds of that engine's time / sensorsim's in the same round, "
            "each in its best order (above 1: sensorsim is faster); rounds = the lowest and highest "
            "of those ratios; spread = (max - min) / median of an engine's times."
        )
    if len(present) > 1:
        notes.append(
            f"  hits = share of rays that hit ({reference}); hit/miss = share of rays on which {reference} "
            "and that engine agree on hit or miss; same prim = share of the rays both hit on which they "
            "report the same triangle; t p99 = 99th percentile of |t - t_ref| / t over those rays."
        )
    lines.append(notes[0])
    lines += [textwrap.fill(note, 100, initial_indent="", subsequent_indent="    ") for note in notes[1:]]
    return "\n".join(lines)
