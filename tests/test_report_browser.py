"""The matrix report at a glance (issue #17): one small real run crafted to contain every kind of cell,
its summary.md, and its index.html checked in headless Chromium (screenshots, element counts per kind,
the page's height, the detail panel scrolled into view, the "failures only" filter).

The corpus (in a temporary directory, run from there with relative paths), two renderers, two targets:
- cube.glsl: drawn on lavapipe, 3 frames that pass — frame 2 listed as failing: an unexpected pass;
- blur.glsl: the fullscreen blur, passes;
- tampered.glsl: the blur with a tampered golden: an image mismatch;
- broken.glsl: the blur with `#error` under PRISM_SPIRV: a compile failure (on the `unplugged` renderer
  listed in the expectations file: an expected failure);
- badscene.glsl: the blur with a scene file that is not TOML: a render error, never drawn;
- noscene.glsl: the blur without a scene: no scene, never drawn;
- `unplugged`, a throwaway renderer module for spirv (PRISM_RENDER_BACKENDS_EXTRA) that is unavailable,
  and `spirv-norender`, a throwaway target profile (PRISM_TARGETS_DIR) no renderer draws: not rendered.
"""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from toolchain.render.compare import read_png, write_png

from .conftest import ROOT, SHADERS, prism
from .report_page import needs_chromium, open_report

UNPLUGGED = '''"""A throwaway renderer for spirv that is never available (the report's "not rendered")."""
from toolchain.render.backends import RendererUnavailable

TARGETS = ("spirv",)


def render(request):
    raise RendererUnavailable("renderer unplugged unavailable: it is a test's throwaway module")
'''
EXPECTATIONS = '''
[[expected]]
shader = "broken.glsl"
target = "spirv"
renderer = "unplugged"
reason = "#error under PRISM_SPIRV (a test's expected failure)"

[[expected]]
shader = "cube.glsl"
target = "spirv"
renderer = "lavapipe"
frame = 2
reason = "believed broken, but it passes (a test's unexpected pass)"
'''
COLUMNS = ("spirv/lavapipe", "spirv/unplugged", "spirv-norender/none")
# The worst kind of each shader's cell per column: what the grid must show.
GRID = {
    "badscene.glsl": ("error", "error", "not-rendered"),
    "blur.glsl": ("pass", "not-rendered", "not-rendered"),
    "broken.glsl": ("compile", "expected", "not-rendered"),
    "cube.glsl": ("unexpected-pass", "not-rendered", "not-rendered"),
    "noscene.glsl": ("no-scene", "no-scene", "not-rendered"),
    "tampered.glsl": ("mismatch", "not-rendered", "not-rendered"),
}
NEVER_DRAWN = {"badscene.glsl", "broken.glsl", "noscene.glsl"}


def _blur_variant(d: Path, name: str, *, scene: str | None = "copy", error_for: str | None = None) -> None:
    src = (SHADERS / "fullscreen_blur.glsl").read_text()
    if error_for:
        src = src.replace("@fs fs\n", f"@fs fs\n#ifdef {error_for}\n#error not for this target\n#endif\n")
    (d / f"{name}.glsl").write_text(src)
    if scene == "copy":
        shutil.copy(SHADERS / "fullscreen_blur.scene.toml", d / f"{name}.scene.toml")
    elif scene is not None:
        (d / f"{name}.scene.toml").write_text(scene)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """(work dir, report dir, CompletedProcess) of the crafted run."""
    root = tmp_path_factory.mktemp("kinds")
    work = root / "work"
    work.mkdir()
    shutil.copy(SHADERS / "cube.glsl", work)
    shutil.copy(SHADERS / "cube.scene.toml", work)
    shutil.copytree(SHADERS / "golden" / "cube" / "cube", work / "golden" / "cube" / "cube")
    _blur_variant(work, "blur")
    shutil.copytree(SHADERS / "golden" / "fullscreen_blur" / "fullscreen_blur", work / "golden" / "blur" / "fullscreen_blur")
    _blur_variant(work, "tampered")
    golden = work / "golden" / "tampered" / "fullscreen_blur"
    golden.mkdir(parents=True)
    img = read_png(SHADERS / "golden" / "fullscreen_blur" / "fullscreen_blur" / "lavapipe-spirv-f0.png")
    img[40:80, 40:80, :3] = [255, 0, 0]
    write_png(golden / "lavapipe-spirv-f0.png", img)
    _blur_variant(work, "broken", error_for="PRISM_SPIRV")
    _blur_variant(work, "badscene", scene="this is [not toml\n")
    _blur_variant(work, "noscene", scene=None)
    (work / "expectations.toml").write_text(EXPECTATIONS)
    renderers = root / "renderers"
    renderers.mkdir()
    (renderers / "unplugged.py").write_text(UNPLUGGED)
    targets = root / "targets"
    shutil.copytree(ROOT / "targets", targets)
    profile = (ROOT / "targets" / "spirv.toml").read_text()
    profile = profile.replace('name = "spirv"', 'name = "spirv-norender"').replace('renderers = ["lavapipe"]', "renderers = []") \
        .replace('file_tag = ""', 'file_tag = "norender"')
    (targets / "spirv-norender.toml").write_text(profile + "default = false\n")
    env = {"PRISM_RENDER_BACKENDS_EXTRA": str(renderers), "PRISM_TARGETS_DIR": str(targets)}
    r = prism("matrix", ".", "-o", "report", "--renderers", "lavapipe,unplugged", "--targets", "spirv,spirv-norender",
              "--expectations", "expectations.toml", "--jobs", "2", cwd=work, env=env, timeout=600)
    return work, work / "report", r


def _cells(report: Path) -> list[dict]:
    return json.loads((report / "matrix.json").read_text())["cells"]


def test_every_kind_of_cell_is_told_apart(run):
    work, report, r = run
    assert r.returncode == 1, r.stdout + r.stderr  # unexpected failures and an unexpected pass
    assert "Traceback" not in r.stderr
    grid: dict[str, list[str]] = {}
    from toolchain.matrix.model import KINDS

    for c in _cells(report):
        assert c["kind"] in KINDS, c
        grid.setdefault(c["shader"], {}).setdefault(f"{c['target']}/{c['renderer']}", []).append(c["kind"])
    worst = {s: tuple(next(k for k in KINDS if k in by_col[col]) for col in COLUMNS) for s, by_col in grid.items()}
    assert worst == GRID
    assert grid["cube.glsl"]["spirv/lavapipe"] == ["pass", "pass", "unexpected-pass"]
    unplugged = next(c for c in _cells(report) if c["renderer"] == "unplugged" and c["shader"] == "cube.glsl")
    assert unplugged["not_drawn"] == "unavailable" and "throwaway module" in " ".join(unplugged["diagnostics"])
    norender = next(c for c in _cells(report) if c["renderer"] == "none" and c["shader"] == "cube.glsl")
    assert norender["not_drawn"] == "no-renderer" and norender["status"] == "unsupported"
    import jsonschema

    from toolchain.matrix.report_json import SCHEMA_FILE

    schema = json.loads(SCHEMA_FILE.read_text())
    jsonschema.validate(json.loads((report / "matrix.json").read_text()), schema)
    cell_schema = schema["properties"]["cells"]["items"]["properties"]
    assert cell_schema["kind"]["enum"] == list(KINDS)  # the schema names the same kinds, in the same order
    from toolchain.matrix.model import NOT_DRAWN

    assert cell_schema["not_drawn"]["enum"] == [*NOT_DRAWN, None]


def test_judging_reports_progress(run):
    _work, _report, r = run
    assert "judging" in r.stdout and "prism matrix: judged" in r.stdout and "FLIP" in r.stdout, r.stdout


def test_summary_markdown_tells_the_kinds_apart_and_never_says_ok_for_undrawn_shaders(run):
    from toolchain.matrix.model import KINDS

    _work, report, _r = run
    md = (report / "summary.md").read_text()
    head = md.splitlines()[0]
    assert "FAILED" in head and "OK" not in head
    assert "3 of 6 shaders never drawn" in md and all(s in md.split("\n\n")[1] for s in NEVER_DRAWN)
    for k in KINDS.values():  # the legend: every kind, its mark and colour, and its count
        assert f"{k.square} {k.mark} {k.label} **" in md, k
    header = next(ln for ln in md.splitlines() if ln.startswith("| shader |"))
    cols = [c.strip() for c in header.strip("|").split("|")]
    rows = {ln.split("|")[1].strip().strip("`"): [c.strip() for c in ln.strip("|").split("|")]
            for ln in md.splitlines() if ln.startswith("| `")}
    assert set(rows) == set(GRID)
    for shader, kinds in GRID.items():
        for col, kind in zip(COLUMNS, kinds):
            k = KINDS[kind]
            assert rows[shader][cols.index(col)].startswith(f"{k.square} {k.mark}"), (shader, col, rows[shader])
    assert rows["cube.glsl"][cols.index("spirv/lavapipe")].startswith("🟦 ✓! unexpected pass 1/3")


def test_headline_is_not_ok_when_a_shader_was_never_drawn(tmp_path):
    """Nothing unexpected, but nothing drawn: exit 0 (the expectations decide) and no OK headline."""
    shutil.copy(SHADERS / "fullscreen_blur.glsl", tmp_path / "lonely.glsl")
    r = prism("matrix", "lonely.glsl", "-o", "rep", "--renderers", "lavapipe", "--targets", "spirv",
              "--no-expectations", cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "prism matrix: warning: lonely.glsl was never drawn (no scene)" in r.stdout
    md = (tmp_path / "rep" / "summary.md").read_text()
    assert md.startswith("## Prism compatibility matrix — **NOT ALL DRAWN**"), md
    assert "1 of 1 shaders never drawn: lonely.glsl (no scene)" in md
    page = (tmp_path / "rep" / "index.html").read_text()
    assert 'id="verdict" class="verdict v-NOT-ALL-DRAWN"' in page


def _non_blank_png(path: Path, min_w: int, min_h: int) -> np.ndarray:
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    img = read_png(path)
    assert img.shape[1] >= min_w and img.shape[0] >= min_h, img.shape
    assert len(np.unique(img.reshape(-1, 4)[::7], axis=0)) > 50  # thumbnails, colours, text: not blank
    return img


@needs_chromium
def test_index_html_layout_in_headless_chromium(run, tmp_path):
    from toolchain.matrix.model import KINDS

    _work, report, _r = run
    cells = _cells(report)
    with open_report(report / "index.html", width=1280, height=560) as (page, errors, requests):
        assert page.evaluate("Array.from(document.images).every(i => i.naturalWidth > 0)")
        assert all(u.startswith(("file://", "data:")) for u in requests), requests
        assert page.locator("#verdict").inner_text() == "FAILED"
        assert "3 of 6 shaders never drawn" in page.locator("#headline").inner_text()
        # one row per program, frames side by side in one cell
        assert page.locator("tr.row").count() == len({(c["shader"], c["program"]) for c in cells}) == len(GRID)
        cube = page.locator('td.cell[data-group="cube.glsl/cube/spirv/lavapipe"]')
        assert cube.locator(".frame").count() == 3 and cube.locator(".frame img").count() == 3
        assert cube.locator(".frame.k-unexpected-pass").count() == 1
        # element counts per kind: the grid's cells and the legend's counts
        for name in KINDS:
            want = sum(kinds.count(name) for kinds in GRID.values())
            assert page.locator(f"td.cell.k-{name}").count() == want, name
            n = sum(c["kind"] == name for c in cells)
            assert page.locator(f'#legend li[data-kind="{name}"] .count').inner_text() == str(n), name
        assert page.locator("th.row.undrawn").count() == len(NEVER_DRAWN)
        # colour tells them apart: each kind's cell background (under its label) differs from the others'
        colours = {}
        for name in KINDS:
            shot = tmp_path / f"kind-{name}.png"
            page.locator(f"td.cell.k-{name} .st").first.screenshot(path=str(shot))
            px = read_png(shot)[..., :3].reshape(-1, 3)
            values, counts = np.unique(px, axis=0, return_counts=True)
            colours[name] = tuple(values[counts.argmax()])
        assert len(set(colours.values())) == len(KINDS), colours
        # the page is as tall as its rows, not as its frames
        full = tmp_path / "full.png"
        page.screenshot(path=str(full), full_page=True)
        heights = page.eval_on_selector_all("tr.row", "rs => rs.map(r => r.getBoundingClientRect().height)")
        top = page.evaluate("document.querySelector('table.grid tbody').getBoundingClientRect().top + scrollY")
        height = page.evaluate("document.documentElement.scrollHeight")
        assert max(heights) < 130, heights
        assert height < top + 1.5 * len(heights) * max(heights), (height, top, heights)
        img = _non_blank_png(full, 600, 300)
        assert img.shape[0] == height
        # the detail opens right below the clicked row, scrolled into view
        assert page.locator("#detail").count() == 0
        page.locator('td.cell[data-group="tampered.glsl/fullscreen_blur/spirv/lavapipe"]').click()
        detail = page.locator("#detail")
        detail.wait_for()
        assert page.evaluate("document.querySelector('tr.detail-row').previousElementSibling"
                             ".querySelector('td.selected') !== null")
        box, vh = detail.bounding_box(), page.viewport_size["height"]
        assert page.evaluate("scrollY") > 0
        assert 0 <= box["y"] and box["y"] + box["height"] <= vh, (box, vh)
        assert "image mismatch" in page.locator("#detail-status").inner_text()
        page.wait_for_function("Array.from(document.querySelectorAll('#detail img')).every(i => i.complete && i.naturalWidth > 0)")
        srcs = page.eval_on_selector_all("#detail img", "els => els.map(e => e.getAttribute('src'))")
        assert len(srcs) == 3 and any("heatmap" in s for s in srcs) and any("/golden/" in s for s in srcs)
        shot = tmp_path / "detail.png"
        page.screenshot(path=str(shot))
        _non_blank_png(shot, 1280, 560)
        # a frame of a multi-frame cell opens that frame; the detail steps through the others
        page.evaluate("scrollTo(0, 0)")
        page.locator('.frame[data-key="cube.glsl/cube/spirv/lavapipe/f1"]').click()
        assert page.locator("tr.detail-row").count() == 1
        assert "cube.glsl/cube/spirv/lavapipe/f1" in page.locator("#detail h2").inner_text()
        page.locator('#detail .detail-frames button[data-key="cube.glsl/cube/spirv/lavapipe/f2"]').click()
        assert "unexpected pass" in page.locator("#detail-status").inner_text()
        # failures and never-drawn only: the passing row goes, the never-drawn ones stay
        page.check("#failures-only")
        visible = page.eval_on_selector_all("tr.row:not([hidden]) th.row", "ths => ths.map(t => t.textContent)")
        assert sorted(v.split("glsl")[0] + "glsl" for v in visible) == sorted(set(GRID) - {"blur.glsl"})
        assert not errors, errors
