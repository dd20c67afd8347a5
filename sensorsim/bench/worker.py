"""One engine of the speed benchmark in a process of its own, driven over a pipe.

Engines keep thread pools (Embree's TBB workers, Dr.Jit's pool, Open3D's) that can go on
spinning or holding memory after a call returns; in one process they would tax whichever engine
is timed next. So ``sensorsim bench speed`` starts one worker per engine and times each call
inside it, while the driver interleaves the engines round by round and keeps only one busy at a
time.

Protocol: the driver sends ``(command, *arguments)`` tuples and reads one reply per command,
``("ok", value)`` or ``("error", "Type: message")``:

- ``("build", vertices_path, faces_path, threads, repeat)`` -> ``{"times_s", "reported_bytes_per_triangle"}``:
  the scene built ``repeat`` times from ``.npy`` files (each build freed before the next), the last kept;
- ``("rays", origins_path, directions_path)`` -> None: the rays of the next casts;
- ``("cast", threads, grid, want_result)`` -> ``{"seconds", "result"}``: one timed cast of those rays
  (``grid``: (rows, columns) to hand sensorsim a grid, else None; ``result`` is
  ``(t_hit, primitive_ids)`` when asked for, else None);
- ``("drop",)`` -> None: forget the scene and the rays; ``("close",)``: reply and exit.

The first reply, before any command, is ``(status, describe() or None)``.
"""

from __future__ import annotations

import gc
import time
import traceback
from typing import Any

import numpy as np


def timed(function, *args) -> tuple[float, Any]:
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


def serve(connection, engine_name: str) -> None:
    """The worker's main loop (the target of its process)."""
    from sensorsim.bench.engines import load_engine

    engine, status = load_engine(engine_name)
    connection.send((status, engine.describe() if engine is not None else None))
    if engine is None:
        connection.close()
        return
    scene: Any = None
    rays: tuple[np.ndarray, np.ndarray] | None = None
    try:
        while True:
            command, *arguments = connection.recv()
            try:
                if command == "close":
                    connection.send(("ok", None))
                    return
                if command == "build":
                    vertices_path, faces_path, threads, repeat = arguments
                    vertices, faces = np.load(vertices_path), np.load(faces_path)
                    times = []
                    for _ in range(repeat):
                        scene = None  # free the previous build before timing the next
                        gc.collect()
                        seconds, scene = timed(engine.build, vertices, faces, threads)
                        times.append(seconds)
                    del vertices, faces
                    reply = {"times_s": times, "reported_bytes_per_triangle": engine.reported_bytes_per_triangle(scene)}
                elif command == "rays":
                    rays = (np.load(arguments[0]), np.load(arguments[1]))
                    reply = None
                elif command == "cast":
                    threads, grid, want_result = arguments
                    if scene is None or rays is None:
                        raise RuntimeError("cast before build and rays")
                    seconds, result = timed(engine.cast, scene, rays[0], rays[1], threads, grid)
                    reply = {"seconds": seconds, "result": result if want_result else None}
                elif command == "drop":
                    scene, rays = None, None
                    gc.collect()
                    reply = None
                else:
                    raise ValueError(f"unknown command {command!r}")
                connection.send(("ok", reply))
            except Exception as error:  # one failed call must not end the worker
                first = str(error).splitlines()[0] if str(error) else ""
                connection.send(("error", f"{type(error).__name__}: {first}", traceback.format_exc(limit=3)))
    except (EOFError, KeyboardInterrupt):
        return
    finally:
        engine.close()
