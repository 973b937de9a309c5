"""Open a report's index.html in headless Chromium for the report tests: Debian's Chromium as the browser
renderers launch it (`toolchain.render.backends._browser`: the same binary and flags), driven by
playwright; page errors, console errors and every requested URL are collected."""
from __future__ import annotations

import contextlib
import os
from pathlib import Path

import pytest


def chromium() -> str:
    from toolchain.render.backends._browser import chromium_path

    return chromium_path()


needs_chromium = pytest.mark.skipif(not os.access(chromium(), os.X_OK), reason="needs Debian's chromium")


@contextlib.contextmanager
def open_report(index: Path, width: int = 1280, height: int = 800):
    """Yields (page, errors, requests) with `index` loaded (every image complete)."""
    from playwright.sync_api import sync_playwright

    from toolchain.render.backends._browser import FLAGS

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=chromium(), args=list(FLAGS))
        try:
            page = browser.new_page(viewport={"width": width, "height": height})
            errors: list[str] = []
            requests: list[str] = []
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("request", lambda req: requests.append(req.url))
            page.goto(Path(index).resolve().as_uri())
            page.wait_for_load_state("load")
            page.wait_for_function("Array.from(document.images).every(i => i.complete)")
            yield page, errors, requests
        finally:
            browser.close()
