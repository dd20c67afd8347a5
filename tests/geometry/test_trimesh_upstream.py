"""trimesh's own ray tests, with sensorsim's adapter installed as trimesh's embree engine.

``tests/test_ray.py`` and ``tests/test_ray_upstream.py`` come from trimesh's source distribution
on PyPI, for the trimesh version that is installed (``pip download``, kept in the user's cache:
``$XDG_CACHE_HOME`` or ``~/.cache``, then ``sensorsim/trimesh-sdist``). They run in a pytest of
their own, in a fresh process, with ``trimesh_upstream/conftest_installed.py`` as their
conftest (it calls :func:`sensorsim.geometry.trimesh_engine.install`) and
``trimesh_upstream/generic.py`` for the ``generic`` helper the source distribution lacks.

The source distribution carries no ``models/`` or ``tests/data/``: the tests that load one of
those files are skipped, unless ``SENSORSIM_TRIMESH_CHECKOUT`` names a trimesh checkout that
has them. Every other outcome than a pass, or such a skip, fails this test.

If the download fails, this test is skipped, or fails when ``SENSORSIM_REQUIRE_TRIMESH_TESTS=1``.
Select it alone with ``pytest tests/geometry/test_trimesh_upstream.py`` (about half a minute).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tarfile
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import pytest
import trimesh

HERE = Path(__file__).resolve().parent
FILES = ("tests/test_ray.py", "tests/test_ray_upstream.py")
REQUIRED = os.environ.get("SENSORSIM_REQUIRE_TRIMESH_TESTS") == "1"
#: what the reason of a skip for a missing model holds (trimesh_upstream/generic.py's MISSING)
MISSING = "not in trimesh's source distribution:"


def _cache() -> Path:
    root = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(root) / "sensorsim" / "trimesh-sdist"


def _unavailable(why: str) -> None:
    if REQUIRED:
        pytest.fail(f"trimesh's ray tests are required here (SENSORSIM_REQUIRE_TRIMESH_TESTS=1) but {why}")
    pytest.skip(why)


def _sdist(version: str) -> Path:
    """trimesh's source distribution of ``version``, downloaded once into the cache."""
    folder = _cache()
    archive = folder / f"trimesh-{version}.tar.gz"
    if archive.is_file():
        return archive
    folder.mkdir(parents=True, exist_ok=True)
    command = [sys.executable, "-m", "pip", "download", "--quiet", "--no-binary", ":all:", "--no-deps"]
    command += [f"trimesh=={version}", "-d", str(folder)]
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=600)
    except subprocess.TimeoutExpired:
        _unavailable(f"downloading trimesh {version}'s source distribution took over 600 s")
    if done.returncode != 0 or not archive.is_file():
        _unavailable(f"trimesh {version}'s source distribution could not be downloaded: {done.stderr.strip()[-800:]}")
    return archive


def _unpack(archive: Path, version: str, into: Path) -> None:
    """trimesh's ray tests, our ``generic`` and our conftest, as one folder of tests."""
    tests = into / "tests"
    tests.mkdir(parents=True)
    with tarfile.open(archive) as tar:
        for name in FILES:
            member = tar.extractfile(f"trimesh-{version}/{name}")
            if member is None:
                pytest.fail(f"trimesh {version}'s source distribution has no {name}")
            (into / name).write_bytes(member.read())
    shutil.copy(HERE / "trimesh_upstream" / "generic.py", tests / "generic.py")
    shutil.copy(HERE / "trimesh_upstream" / "conftest_installed.py", tests / "conftest.py")
    (into / "pytest.ini").write_text("[pytest]\n")  # their rootdir: none of sensorsim's options


@pytest.mark.slow
def test_trimeshs_ray_tests_pass_with_the_adapter(tmp_path):
    pytest.importorskip("sensorsim._core", reason="the native core is not built")
    version = trimesh.__version__
    _unpack(_sdist(version), version, tmp_path)
    report = tmp_path / "report.xml"
    command = [sys.executable, "-m", "pytest", *FILES, "-q", "-rs", "-p", "no:cacheprovider", f"--junitxml={report}"]
    done = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=1800)
    if not report.is_file():
        pytest.fail(
            f"trimesh's ray tests did not run (exit {done.returncode}):\n{done.stdout[-4000:]}\n{done.stderr[-2000:]}"
        )

    outcomes: dict[str, list[str]] = {"passed": [], "skipped": [], "failed": []}
    for case in ElementTree.parse(report).iter("testcase"):
        name = f"{case.get('classname')}.{case.get('name')}"
        skipped, broken = case.find("skipped"), case.find("failure")
        if broken is None:
            broken = case.find("error")
        if broken is not None:
            outcomes["failed"].append(name)
        elif skipped is not None and MISSING in (skipped.get("message") or ""):
            outcomes["skipped"].append(name)
        elif skipped is not None:
            outcomes["failed"].append(f"{name} (skipped: {skipped.get('message')})")
        else:
            outcomes["passed"].append(name)
    counts = {outcome: len(names) for outcome, names in outcomes.items()}
    print(f"trimesh {version}'s ray tests with sensorsim as its embree engine: {counts}")
    assert not outcomes["failed"], f"{counts}; failed: {outcomes['failed']}\n{done.stdout[-6000:]}"
    assert done.returncode == 0, done.stdout[-4000:]
    assert {name.split(".")[-2] for name in outcomes["passed"]} == {"test_ray", "test_ray_upstream"}
    if os.environ.get("SENSORSIM_TRIMESH_CHECKOUT"):
        assert not outcomes["skipped"], f"{counts}; skipped: {outcomes['skipped']}"
