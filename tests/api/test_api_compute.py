"""The service computes on a fixed set of compute threads, each request on one of them.

A streamed scan's blocks are pulled one by one; when they were pulled on whichever of
Starlette's 40 pool threads was free, a trajectory's NumPy buffers were spread over as many
malloc arenas and the server's memory crept up with every request. These tests pin the
contract that prevents that: every block of one request is computed on the same compute
thread, requests share out the lanes, and the lanes are bounded by ``compute_threads``.
"""

from __future__ import annotations

import asyncio
import threading

from api_support import make_client, room_obj, upload

from sensorsim.api import Settings, create_app
from sensorsim.api.compute import ComputePool
from sensorsim.service import scans


def _recording_chunks(threads: list[tuple[int, str]]):
    real = scans.scan_chunks

    def chunks(plan, stop=None, on_rays=lambda n: None):
        for chunk in real(plan, stop, on_rays):
            threads.append((threading.get_ident(), threading.current_thread().name))
            yield chunk

    return chunks


def test_every_block_of_a_streamed_trajectory_is_computed_on_one_compute_thread(tmp_path, monkeypatch):
    threads: list[tuple[int, str]] = []
    monkeypatch.setattr(scans, "scan_chunks", _recording_chunks(threads))
    with make_client(create_app(Settings(data_dir=tmp_path, compute_threads=2))) as client:
        room = upload(client, room_obj(10.0)).json()["id"]
        trajectory = [{"position": [0.1 * k, 0.0, 0.0], "time_s": 0.1 * k} for k in range(6)]
        for _ in range(3):
            threads.clear()
            response = client.post(
                f"/v1/scenes/{room}/scan", json={"sensor": "velodyne_vlp16", "trajectory": trajectory}
            )
            assert response.status_code == 200, response.text[:300]
            assert len(threads) > 6  # a header, blocks of every sweep, an end frame
            assert len(set(threads)) == 1, sorted(set(threads))
            assert threads[0][1].startswith("sensorsim-compute-")


def test_requests_take_the_least_busy_lane_and_give_it_back():
    pool = ComputePool(3)
    try:
        with pool.lane() as first, pool.lane() as second, pool.lane() as third:
            assert len({id(first), id(second), id(third)}) == 3
            with pool.lane() as fourth:  # all busy: shares one
                assert fourth in (first, second, third) and fourth.users == 2
        assert [lane.users for lane in pool.lanes] == [0, 0, 0]
        with pool.lane() as again:
            assert again.users == 1
    finally:
        pool.shutdown()


def test_no_more_threads_compute_than_the_setting():
    pool = ComputePool(2)
    seen: set[str] = set()

    def work() -> str:
        seen.add(threading.current_thread().name)
        return threading.current_thread().name

    async def many() -> list[str]:
        return await asyncio.gather(*(pool.run(work) for _ in range(20)))

    try:
        names = asyncio.run(many())
    finally:
        pool.shutdown()
    assert len(names) == 20 and 1 <= len(seen) <= 2
    assert all(name.startswith("sensorsim-compute-") for name in seen)


def test_after_shutdown_calls_run_inline_and_shutdown_can_be_repeated():
    # uvicorn cancels requests still streaming when its graceful shutdown times out, then runs
    # the lifespan's end; the cancelled stream's closing comes after the pool has shut down
    pool = ComputePool(1)
    assert asyncio.run(pool.run(lambda: threading.current_thread().name)).startswith("sensorsim-compute-")
    pool.shutdown()
    pool.shutdown()
    assert asyncio.run(pool.lanes[0].run(lambda: threading.current_thread().name)) == threading.current_thread().name


def test_one_off_jobs_avoid_a_lane_with_work_queued():
    pool = ComputePool(2)
    release = threading.Event()
    try:

        async def scenario() -> str:
            busy = asyncio.ensure_future(pool.run(release.wait, 5))  # a long job on one lane
            await asyncio.sleep(0.05)
            with pool.lane() as stream:  # a stream holding the other lane, idle between blocks
                await asyncio.sleep(0)
                name = await pool.run(lambda: threading.current_thread().name)  # goes to the stream's lane
                held = stream
            release.set()
            await busy
            return name, held

        name, held = asyncio.run(scenario())
        assert name.startswith(f"sensorsim-compute-{pool.lanes.index(held)}_"), name
    finally:
        release.set()
        pool.shutdown()
