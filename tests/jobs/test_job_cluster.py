"""Jobs on a Dask LocalCluster (worker processes): the same bytes as in-process, whatever the
workers or the order, a worker killed mid-job, outputs on fsspec URLs, and the errors."""

from __future__ import annotations

import json
import os
import signal
import socket
import sys
import time
from pathlib import Path

import pytest
from job_support import SPIN16, digests, job_spec, make_job

pytest.importorskip("distributed")
from distributed import Client, LocalCluster  # noqa: E402  (after the skip: the [cluster] extra)

from sensorsim.cli import main  # noqa: E402
from sensorsim.errors import InvalidInputError  # noqa: E402
from sensorsim.jobs import cluster, run_job  # noqa: E402
from sensorsim.jobs.cluster import DaskExecutor, check_cluster_outputs, choose_cluster, parse_cluster  # noqa: E402
from sensorsim.jobs.manifest import MANIFEST_NAME  # noqa: E402
from sensorsim.jobs.runner import scene_source  # noqa: E402
from sensorsim.jobs.storage import PARTIAL_MARK  # noqa: E402


@pytest.fixture(scope="module")
def client():
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as local,
        Client(local, set_as_default=False) as connected,
    ):
        yield connected


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The in-process run of the small job: its folder (out/ and its manifest)."""
    folder = tmp_path_factory.mktemp("in_process")
    here = os.getcwd()
    os.chdir(folder)
    try:
        run = run_job(make_job(folder))
    finally:
        os.chdir(here)
    assert len(run.written) == 8
    return folder


def _run_in(folder: Path, job_kwargs: dict, **run_kwargs):
    here = os.getcwd()
    os.chdir(folder)
    try:
        return run_job(make_job(folder, **job_kwargs), **run_kwargs)
    finally:
        os.chdir(here)


def test_two_workers_write_the_bytes_and_manifest_of_the_in_process_run(client, reference, tmp_path):
    run = _run_in(tmp_path, {}, executor=DaskExecutor(client, threads=1))
    assert len(run.written) == 8
    assert digests(tmp_path) == digests(reference), "same files, same bytes, same manifest"
    manifest = json.loads((tmp_path / "out" / MANIFEST_NAME).read_text())
    assert sorted(manifest["files"]) == sorted(p.name for p in (reference / "out").iterdir() if p.name != MANIFEST_NAME)
    # each worker opened the scene once and keeps it under its content digest
    kept = client.run(lambda: list(cluster._scenes))
    assert len(kept) == 2 and all(len(digests_) == 1 for digests_ in kept.values()), kept


def test_the_order_of_the_frames_does_not_change_a_byte(client, reference, tmp_path):
    job = make_job(tmp_path)
    executor = DaskExecutor(client, threads=2)
    here = os.getcwd()
    os.chdir(tmp_path)
    try:
        reversed_runs = list(executor(job, list(reversed(job.frames)), scene_source(job.scene)))
    finally:
        os.chdir(here)
    assert len(reversed_runs) == len(job.frames)
    assert digests(tmp_path) == {k: v for k, v in digests(reference).items() if not k.endswith(MANIFEST_NAME)}


@pytest.mark.slow
def test_a_worker_killed_mid_job_costs_nothing_but_time(tmp_path):
    heavy = {**SPIN16, "name": "spin64", "columns_per_rotation": 1500}
    heavy["channels"] = [{"elevation_deg": -20.0 + 0.6 * i} for i in range(64)]
    kwargs = {"frames": 6, "lidar": heavy}
    expected_folder = tmp_path / "in_process"
    expected_folder.mkdir()
    _run_in(expected_folder, kwargs)
    folder = tmp_path / "cluster"
    folder.mkdir()
    killed: list[int] = []

    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as local,
        Client(local, set_as_default=False) as connected,
    ):

        def kill_a_busy_worker(frame, written):
            if killed:
                return
            deadline = time.monotonic() + 30
            while time.monotonic() < deadline:
                busy = connected.run(lambda dask_worker: (os.getpid(), dask_worker.state.executing_count))
                running = [pid for pid, executing in busy.values() if executing > 0]
                if running:
                    os.kill(running[0], signal.SIGKILL)
                    killed.append(running[0])
                    return
                time.sleep(0.01)
            raise AssertionError("no worker was running a frame")

        run = _run_in(folder, kwargs, executor=DaskExecutor(connected, threads=1), on_frame=kill_a_busy_worker)
        assert killed, "a worker was killed while it ran a frame"
        with pytest.raises(ProcessLookupError):
            os.kill(killed[0], 0)
        assert len(run.written) == 12

        expected = digests(expected_folder)
        assert digests(folder) == expected, "every file complete and identical, the manifest too, no partial file"
        assert not [p for p in folder.rglob("*") if PARTIAL_MARK in p.name]
        manifest = json.loads((folder / "out" / MANIFEST_NAME).read_text())
        for name, entry in manifest["files"].items():
            data = (folder / "out" / name).read_bytes()
            assert entry["size"] == len(data) and entry["sha256"] == expected[f"out/{name}"]

        stamps = {p: p.stat().st_mtime_ns for p in folder.rglob("*")}
        called = []
        again = _run_in(
            folder, kwargs, executor=DaskExecutor(connected, threads=1), on_frame=lambda *a: called.append(a)
        )
        assert again.written == [] and again.skipped == 12 and called == []
        assert {p: p.stat().st_mtime_ns for p in folder.rglob("*")} == stamps, "a rerun touches nothing"


def test_outputs_to_a_file_url_from_the_cluster(client, reference, tmp_path):
    url = (tmp_path / "urls").as_uri()
    run = _run_in(tmp_path, {"output": url}, executor=DaskExecutor(client, threads=1))
    assert [w.path.startswith("file://") for w in run.files] == [True] * 8
    produced = digests(tmp_path / "urls")
    expected = digests(reference / "out")
    assert {k: v for k, v in produced.items() if k != MANIFEST_NAME} == {
        k: v for k, v in expected.items() if k != MANIFEST_NAME
    }
    manifest = json.loads((tmp_path / "urls" / MANIFEST_NAME).read_text())
    assert {name: entry["sha256"] for name, entry in manifest["files"].items()} == {
        k: v for k, v in expected.items() if k != MANIFEST_NAME
    }


def test_a_frame_that_cannot_be_written_is_one_error_naming_the_output(client, tmp_path):
    (tmp_path / "blocker").write_text("a file where the job wants a folder")
    with pytest.raises(InvalidInputError, match="cannot write") as raised:
        _run_in(tmp_path, {"output": "blocker/out", "frames": 1}, executor=DaskExecutor(client, threads=1))
    assert raised.value.field == "output"


def test_memory_urls_run_in_process_and_not_on_a_cluster(reference, tmp_path):
    fsspec = pytest.importorskip("fsspec")
    job = make_job(tmp_path, output="memory://sensorsim-test/out")
    run = run_job(job)
    memory = fsspec.filesystem("memory")
    expected = digests(reference / "out")
    for written in run.files:
        name = written.path.rsplit("/", 1)[1]
        with memory.open(written.path, "rb") as f:
            assert __import__("hashlib").sha256(f.read()).hexdigest() == expected[name]
    assert memory.isfile("memory://sensorsim-test/out/" + MANIFEST_NAME)
    assert run_job(job).written == [], "the manifest in memory:// makes a rerun skip every frame"
    with pytest.raises(InvalidInputError, match="memory://"):
        check_cluster_outputs(job, "--cluster")


@pytest.mark.slow
def test_the_cli_runs_a_job_on_a_local_cluster_with_its_progress(tmp_path, monkeypatch, capsys, reference):
    monkeypatch.chdir(tmp_path)
    job = tmp_path / "job.yaml"
    job.write_text(json.dumps(job_spec()))
    code = main(["run", str(job), "--cluster", "local:2"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "cluster local:2: 2 workers" in err
    assert "8/8 frames" in err and "/s," in err, "frames done/total and the rate, as in-process"
    assert "wrote 8 files" in out
    assert digests(tmp_path / "out") == digests(reference / "out")
    code = main(["run", str(job), "--cluster", "local:1", "--quiet"])
    out, err = capsys.readouterr()
    assert code == 0 and "wrote 0 files" in out and "8 found complete" in out, (out, err)


# ---------------------------------------------------------------- choosing the cluster, and its errors


def test_the_flag_beats_the_variable_which_beats_the_job():
    environ = {"SENSORSIM_CLUSTER": "local:3"}
    assert str(choose_cluster("tcp://example.org:8786", "local:1", environ)) == "tcp://example.org:8786"
    assert str(choose_cluster(None, "local:1", environ)) == "local:3"
    assert str(choose_cluster(None, "local:1", {})) == "local:1"
    assert choose_cluster(None, None, {}) is None
    assert choose_cluster("none", "local:1", environ) is None, "--cluster none runs in-process"
    assert parse_cluster("local").workers == (os.cpu_count() or 1)


def _assert_one_line(code: int, err: str, *needles: str) -> None:
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sensorsim: error: "), err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])


@pytest.mark.parametrize(
    "value", ["local:0", "local:two", "lokal", "http://127.0.0.1:8786", "tcp://nohost", "tcp://h:0"]
)
def test_a_bad_cluster_value_is_one_line_naming_it(value, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("SENSORSIM_CLUSTER", raising=False)
    job = tmp_path / "job.yaml"
    job.write_text(json.dumps(job_spec()))
    _assert_one_line(main(["run", str(job), "--cluster", value]), capsys.readouterr().err, "--cluster", repr(value))
    monkeypatch.setenv("SENSORSIM_CLUSTER", value)
    _assert_one_line(main(["run", str(job)]), capsys.readouterr().err, "SENSORSIM_CLUSTER", repr(value))
    monkeypatch.delenv("SENSORSIM_CLUSTER")
    job.write_text(json.dumps(job_spec(cluster=value)))
    _assert_one_line(main(["run", str(job)]), capsys.readouterr().err, "cluster", repr(value))
    assert not (tmp_path / "out").exists()


def test_without_the_extra_the_error_names_it(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed -> ImportError
    job = tmp_path / "job.yaml"
    job.write_text(json.dumps(job_spec()))
    _assert_one_line(main(["run", str(job), "--cluster", "local:2"]), capsys.readouterr().err, "sensorsim[cluster]")


def test_an_unreachable_scheduler_is_one_line(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(cluster, "CONNECT_TIMEOUT_S", 1.0)
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]  # closed again: nothing listens there
    job = tmp_path / "job.yaml"
    job.write_text(json.dumps(job_spec()))
    address = f"tcp://127.0.0.1:{port}"
    code = main(["run", str(job), "--cluster", address])
    _assert_one_line(code, capsys.readouterr().err, "cannot reach the Dask scheduler", address)
