"""Coverage-guided fuzzing of the targets in ``targets.py`` with atheris (the ``[fuzz]`` extra).

    python tests/fuzz/run.py TARGET [libFuzzer options, e.g. -max_total_time=60]

Starts from the checked-in seeds (``corpus/TARGET/``) and keeps what it learns in a scratch
folder (``$SENSORSIM_FUZZ_WORK``, default a temporary one), never in the checkout. Every Python
function loaded with the targets (sensorsim's, the mesh readers', PyYAML's) is instrumented for
coverage. A finding is written as
``crash-*`` / ``timeout-*`` / ``oom-*`` into the scratch folder and the run exits non-zero; add
the file to ``regressions/TARGET/`` and fix it (the tests replay that folder).
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import atheris

HERE = Path(__file__).resolve().parent

sys.path.insert(0, str(HERE))
import targets  # noqa: E402 - after the path it is found on

atheris.instrument_all()  # every Python function loaded by now: sensorsim, trimesh, PyYAML, ...


def main() -> int:
    if len(sys.argv) < 2 or sys.argv[1] not in targets.TARGETS:
        print(f"usage: run.py TARGET [libFuzzer options]; targets: {', '.join(targets.TARGETS)}", file=sys.stderr)
        return 2
    name, options = sys.argv[1], sys.argv[2:]
    work = Path(os.environ.get("SENSORSIM_FUZZ_WORK") or tempfile.mkdtemp(prefix="sensorsim-fuzz-")) / name
    work.mkdir(parents=True, exist_ok=True)
    seeds = HERE / "corpus" / name
    argv = [sys.argv[0], f"-artifact_prefix={work}/", *options, str(work), str(seeds)]
    atheris.Setup(argv, targets.TARGETS[name])
    atheris.Fuzz()
    return 0


if __name__ == "__main__":
    sys.exit(main())
