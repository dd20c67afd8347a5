"""Fixtures of the viewer's browser tests: Debian's Chromium driven by Playwright.

Chromium runs headless without a GPU: WebGL through SwiftShader (ANGLE's software renderer),
and every background connection off (this machine's network is closed; without those flags
Chromium waits on connections that never answer). A missing browser or driver skips the
tests, or fails them where ``SENSORSIM_REQUIRE_BROWSER=1`` (CI).
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterator
from typing import Any

import pytest

REQUIRE = os.environ.get("SENSORSIM_REQUIRE_BROWSER") == "1"
CHROMIUM = os.environ.get("SENSORSIM_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = [
    "--no-sandbox",  # CI runs as root
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",  # WebGL on SwiftShader without the GPU process's blessing
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
VIEWPORT = {"width": 1200, "height": 720}


def need(reason: str) -> None:
    if REQUIRE:
        pytest.fail(f"{reason} (SENSORSIM_REQUIRE_BROWSER=1)")
    pytest.skip(reason)


@pytest.fixture(scope="session")
def chromium(tmp_path_factory) -> Iterator[Any]:
    """A factory of fresh browser contexts: each has its own new, empty profile folder."""
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        need("the browser tests need the [viewer-test] extra (playwright)")
    if not os.path.exists(CHROMIUM):
        need(f"the browser tests need Chromium at {CHROMIUM} (Debian: apt-get install chromium)")
    contexts = []
    with sync_playwright() as playwright:

        def new_context() -> Any:
            context = playwright.chromium.launch_persistent_context(
                str(tmp_path_factory.mktemp("chromium-profile")),
                executable_path=CHROMIUM,
                headless=True,  # Playwright passes --headless
                args=FLAGS,
                viewport=VIEWPORT,
            )
            context.set_default_timeout(90_000)
            contexts.append(context)
            return context

        yield new_context
        for context in contexts:
            context.close()
