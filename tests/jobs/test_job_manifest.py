"""In-process jobs: files written atomically, the manifests beside them, and reruns that skip
exactly the frames whose files are complete and made by the same job."""

from __future__ import annotations

import hashlib
import io
import json
import os

import pytest
from job_support import digests, make_job
from job_support import job_spec as make_job_spec

from sensorsim.errors import InvalidInputError
from sensorsim.jobs import run_job, storage
from sensorsim.jobs.manifest import MANIFEST_NAME, canonical, frame_key
from sensorsim.jobs.progress import Progress
from sensorsim.jobs.storage import PARTIAL_MARK


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path


def _mtimes(folder):
    return {p: p.stat().st_mtime_ns for p in (folder / "out").iterdir()}


def test_the_manifest_records_each_file_and_a_rerun_skips_them(folder):
    job = make_job(folder)
    first = run_job(job)
    assert len(first.written) == 8 and first.skipped == 0
    manifest = json.loads((folder / "out" / MANIFEST_NAME).read_text())
    assert manifest["format"] == "sensorsim-job-manifest"
    on_disk = digests(folder / "out")
    for written in first.files:
        name = os.path.basename(written.path)
        entry = manifest["files"][name]
        assert (entry["sha256"], entry["size"]) == (on_disk[name], (folder / written.path).stat().st_size)
        assert entry["points"] == written.points > 0
    stamps = _mtimes(folder)
    again = run_job(job)
    assert again.written == [] and again.skipped == 8
    assert [w.sha256 for w in again.files] == [w.sha256 for w in first.files]
    assert _mtimes(folder) == stamps, "a rerun of a finished job writes nothing"


def test_a_truncated_or_missing_file_is_scanned_again_and_only_it(folder):
    job = make_job(folder)
    first = run_job(job)
    truncated, removed = first.files[1].path, first.files[4].path
    reference = {w.path: w.sha256 for w in first.files}
    with open(truncated, "r+b") as f:
        f.truncate(100)
    os.unlink(removed)
    again = run_job(job)
    assert sorted(w.path for w in again.written) == sorted([truncated, removed])
    assert {w.path: hashlib.sha256(open(w.path, "rb").read()).hexdigest() for w in again.files} == reference


def test_a_changed_job_is_scanned_again_and_force_scans_everything(folder):
    run_job(make_job(folder))
    assert len(run_job(make_job(folder, seed=4)).written) == 8, "another seed: other noise, every frame again"
    assert run_job(make_job(folder, seed=4)).written == []
    assert len(run_job(make_job(folder, seed=4), force=True).written) == 8


def test_an_unreadable_manifest_counts_as_empty(folder):
    job = make_job(folder)
    run_job(job)
    (folder / "out" / MANIFEST_NAME).write_text("{not json")
    again = run_job(job)
    assert len(again.written) == 8
    assert json.loads((folder / "out" / MANIFEST_NAME).read_text())["files"], "rewritten"


def test_entries_of_other_files_in_the_folder_are_kept(folder):
    run_job(make_job(folder, frames=2))
    other = make_job(folder, frames=2, sensors=[{"sensor": "velodyne_vlp16", "output": "out/other_{frame}.pcd"}])
    run_job(other)
    names = set(json.loads((folder / "out" / MANIFEST_NAME).read_text())["files"])
    assert names == {"spin16_000.pcd", "spin16_001.pcd", "cam_000.exr", "cam_001.exr", "other_0.pcd", "other_1.pcd"}


def test_a_failed_write_leaves_neither_the_file_nor_a_partial_one(folder, monkeypatch):
    job = make_job(folder, frames=2)

    def failing_replace(source, target):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(InvalidInputError, match="No space left on device"):
        run_job(job)
    assert not (folder / "out").exists() or [p.name for p in (folder / "out").iterdir()] == []


def test_partial_files_a_killed_writer_left_are_removed_at_the_end(folder):
    job = make_job(folder, frames=1)
    (folder / "out").mkdir()
    stale = folder / "out" / f".spin16_000.pcd{PARTIAL_MARK}0123456789ab"
    stale.write_bytes(b"half a file")
    unrelated = folder / "out" / f".notes.txt{PARTIAL_MARK}keep"
    unrelated.write_bytes(b"not ours")
    run_job(job)
    assert not stale.exists() and unrelated.exists()


def test_the_frame_key_sees_every_input_and_only_them(folder):
    job = make_job(folder)
    frame = job.frames[0]
    key = frame_key(job, frame, "scene-a")
    assert frame_key(make_job(folder), make_job(folder).frames[0], "scene-a") == key, "equal jobs, equal keys"
    assert frame_key(job, frame, "scene-b") != key
    assert frame_key(job, job.frames[2], "scene-a") != key
    assert frame_key(make_job(folder, fields=[]), make_job(folder, fields=[]).frames[0], "scene-a") != key
    assert canonical(0.1) != canonical(0.1 + 1e-17 + 2e-17), "floats by their exact value"


def test_storage_writes_urls_atomically(folder):
    fsspec = pytest.importorskip("fsspec")
    url = "memory://storage-test/a/b/file.bin"
    storage.write_atomic(url, b"payload")
    assert fsspec.filesystem("memory").cat(url) == b"payload"
    assert storage.read_digest(url) == (hashlib.sha256(b"payload").hexdigest(), 7)
    assert storage.read_digest("memory://storage-test/a/b/none.bin") is None
    assert [p for p in fsspec.filesystem("memory").ls("/storage-test/a/b", detail=False)] == [
        "/storage-test/a/b/file.bin"
    ]


def test_the_progress_counts_skipped_frames_but_does_not_time_them():
    stream = io.StringIO()
    progress = Progress(10, stream=stream)
    progress.skip(8, "8 found complete")
    assert progress.done == 8
    progress.advance("one")
    progress.advance("two")
    lines = stream.getvalue().splitlines()
    assert lines[0].startswith("[ 80%] 8/10 frames (0.00/s,"), lines[0]
    assert lines[-1].startswith("[100%] 10/10 frames ("), lines[-1]
    assert "/s," in lines[-1] and "(0.00/s," not in lines[-1]


def test_the_cli_keeps_finished_files_and_force_scans_them_again(folder, capsys):
    from sensorsim.cli import main

    job = folder / "job.yaml"
    job.write_text(json.dumps(make_job_spec()))
    assert main(["run", str(job), "--quiet"]) == 0
    assert "wrote 8 files" in capsys.readouterr().out
    assert main(["run", str(job), "--quiet"]) == 0
    assert "wrote 0 files (0 points)" in capsys.readouterr().out
    assert main(["run", str(job), "--quiet", "--force"]) == 0
    out = capsys.readouterr().out
    assert "wrote 8 files" in out and "found complete" not in out
