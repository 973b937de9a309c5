"""bench/msl_edit_loop.py: every run compiles MSL no run had before, and a failed run fails its row (issue 33)."""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
from honest import Timed  # noqa: E402
from msl_edit_loop import Table, edited  # noqa: E402


def test_each_edit_is_new_in_every_stage(tmp_path):
    src = ROOT / "shaders" / "cube.glsl"
    first = edited(src, tmp_path).read_text()
    second = edited(src, tmp_path).read_text()
    assert first != second and first.count("float prism_edit_") == src.read_text().count("void main()") == 2


def test_a_failed_run_fails_the_row():
    t = Table()
    t.add("cold", "a.glsl", Timed(10.0, 12.0, "", None))
    assert t.cell("cold").split()[:2] == ["10.0", "12.0"]
    t.add("cold", "b.glsl", Timed(None, None, "the MSL check's cache did not miss", None))
    assert t.cell("cold") == "failed (b.glsl: the MSL check's cache did not miss)"
    t.skip("sokol-shdc", "not run: no sokol-shdc built here")
    assert t.cell("sokol-shdc") == "not run: no sokol-shdc built here"
