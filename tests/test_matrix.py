"""`prism matrix` (issue 5): real renders of a small corpus (the cube with one tampered golden, the
fullscreen blur, a shader that cannot compile for WGSL), one frame, lavapipe + OSMesa + cpu-msl (+ wgpu
only where its compile fails, so nothing is drawn there). Checks the five outputs (schema, JUnit parser,
Markdown table, the HTML in headless Chromium, the plot), expectations, shard/merge round trips."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from toolchain.render.compare import read_png, write_png

from .conftest import SHADERS, prism
from .report_page import needs_chromium, open_report

RENDERERS = "lavapipe,osmesa,wgpu,cpu-msl"
TARGETS = ("--targets", "spirv,glsl330,glsl450,wgsl,msl")  # (default: every profile)
BASE = ("--renderers", RENDERERS, *TARGETS, "--frames", "0", "--jobs", "2", "--no-expectations")
TAMPERED = "cube.glsl/cube/spirv/lavapipe/f0"
PASSING = "cube.glsl/cube/glsl330/osmesa/f0"
NO_WGSL = "blur_nowgsl.glsl/fullscreen_blur/wgsl/wgpu/f0"


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("corpus")
    for name in ("cube", "fullscreen_blur"):
        shutil.copy(SHADERS / f"{name}.glsl", d)
        shutil.copy(SHADERS / f"{name}.scene.toml", d)
    shutil.copytree(SHADERS / "include", d / "include")
    golden = d / "golden" / "cube" / "cube"
    golden.mkdir(parents=True)
    for f in ("lavapipe-spirv-f0.png", "osmesa-glsl330-f0.png", "osmesa-glsl450-f0.png"):
        shutil.copy(SHADERS / "golden" / "cube" / "cube" / f, golden)
    img = read_png(golden / "lavapipe-spirv-f0.png")
    img[100:140, 100:140, :3] = [0, 200, 255]  # a tampered golden: lavapipe/spirv must fail against it
    write_png(golden / "lavapipe-spirv-f0.png", img)
    src = (SHADERS / "fullscreen_blur.glsl").read_text()
    src = src.replace("@module fullscreen_blur", "@module blur_nowgsl")
    src = src.replace("@fs fs\n", "@fs fs\n#ifdef PRISM_WGSL\n#error this shader is not meant for WGSL\n#endif\n")
    (d / "blur_nowgsl.glsl").write_text(src)
    shutil.copy(SHADERS / "fullscreen_blur.scene.toml", d / "blur_nowgsl.scene.toml")
    return d


def _cells(report_dir: Path) -> dict[str, dict]:
    return {c["key"]: c for c in json.loads((report_dir / "matrix.json").read_text())["cells"]}


@pytest.fixture(scope="module")
def base(corpus, tmp_path_factory):
    """One unsharded run without expectations: the tampered cell and the WGSL cell fail unexpectedly."""
    out = tmp_path_factory.mktemp("base")
    r = prism("matrix", corpus, "-o", out, *BASE)
    return out, r


def test_run_writes_all_outputs_and_fails_on_unexpected_failures(base):
    out, r = base
    assert r.returncode == 1, r.stdout + r.stderr
    for f in ("matrix.json", "summary.md", "junit.xml", "index.html", "speed_vs_error.png"):
        assert (out / f).stat().st_size > 0, f
    # plain progress lines without a terminal, and one line per unexpected result
    assert "[1/" in r.stdout
    unexpected = [ln for ln in r.stdout.splitlines() if ln.startswith("UNEXPECTED")]
    assert len(unexpected) == 2 and any(TAMPERED in ln for ln in unexpected) and any(NO_WGSL in ln for ln in unexpected)
    cells = _cells(out)
    # lavapipe/spirv + osmesa/glsl330,glsl450 + wgpu/wgsl + cpu-msl/msl, for 3 shaders x 1 frame
    assert len(cells) == 15
    assert cells[TAMPERED]["status"] == "fail" and cells[TAMPERED]["golden_status"] == "fail"
    assert any("golden" in d for d in cells[TAMPERED]["diagnostics"])
    assert cells[TAMPERED]["heatmap"] and (out / cells[TAMPERED]["heatmap"]).exists()
    assert cells[NO_WGSL]["status"] == "fail" and "not meant for WGSL" in " ".join(cells[NO_WGSL]["diagnostics"])
    assert cells["blur_nowgsl.glsl/fullscreen_blur/spirv/lavapipe/f0"]["status"] == "pass"  # only WGSL failed
    msl = cells["cube.glsl/cube/msl/cpu-msl/f0"]   # drawn and judged like the others (issue 14)
    assert msl["status"] == "pass" and msl["cross_metrics"]["flip_mean"] < 0.04
    assert msl["compile_ms"] > 0
    assert cells[PASSING]["status"] == "pass" and cells[PASSING]["golden_status"] == "pass"
    assert cells["cube.glsl/cube/wgsl/wgpu/f0"]["status"] == "pass"  # cross tier against the consensus
    assert cells["cube.glsl/cube/wgsl/wgpu/f0"]["cross_metrics"]["flip_mean"] is not None


def test_matrix_json_validates_against_its_schema(base):
    import jsonschema

    from toolchain.matrix.report_json import SCHEMA_FILE

    out, _ = base
    doc = json.loads((out / "matrix.json").read_text())
    jsonschema.validate(doc, json.loads(SCHEMA_FILE.read_text()))
    assert doc["schema"] == "prism-matrix/1"
    assert {"prism", "glslang", "naga"} <= set(doc["tool_versions"])
    assert {"lavapipe", "osmesa"} <= set(doc["renderers"]) and doc["renderers"]["lavapipe"]["device"]
    cell = _cells(out)[PASSING]
    assert {"max_diff", "mae", "psnr", "flip_mean", "flip_p99", "tolerant_fail_share"} <= set(cell["golden_metrics"])
    for key in ("image", "golden"):
        assert not Path(cell[key]).is_absolute() and (out / cell[key]).exists()
    bad = dict(doc, cells=[dict(doc["cells"][0], status="sort of")])
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(bad, json.loads(SCHEMA_FILE.read_text()))


def test_junit_has_one_testcase_per_cell_and_failures_carry_diagnostics(base):
    from junitparser import Error, Failure, JUnitXml

    out, _ = base
    cells = _cells(out)
    xml = JUnitXml.fromfile(str(out / "junit.xml"))
    cases = {}
    for suite in xml:
        for case in suite:
            target, renderer = case.classname.split(".")[-2:]
            shader, program, frame = case.name.split("/")
            cases[f"{shader}/{program}/{target}/{renderer}/{frame}"] = case
    assert set(cases) == set(cells)
    failed = {k: c for k, c in cases.items() if any(isinstance(r, (Failure, Error)) for r in c.result)}
    assert set(failed) == {TAMPERED, NO_WGSL}
    res = next(r for r in failed[NO_WGSL].result if isinstance(r, Failure))
    assert "not meant for WGSL" in res.message and "blur_nowgsl.glsl:" in res.text
    res = next(r for r in failed[TAMPERED].result if isinstance(r, Failure))
    assert "golden" in res.message
    assert not cases["cube.glsl/cube/msl/cpu-msl/f0"].result  # passed


def test_summary_markdown_table(base):
    out, _ = base
    md = (out / "summary.md").read_text()
    assert "FAILED" in md
    rows = {ln.split("|")[1].strip(): ln for ln in md.splitlines() if ln.startswith("| `")}
    assert set(rows) == {"`cube.glsl`", "`fullscreen_blur.glsl`", "`blur_nowgsl.glsl`"}
    header = next(ln for ln in md.splitlines() if ln.startswith("| shader |"))
    cols = [c.strip() for c in header.strip("|").split("|")]
    cube = [c.strip() for c in rows["`cube.glsl`"].strip("|").split("|")]
    assert cube[cols.index("spirv/lavapipe")].startswith("🟥 ≠ image mismatch")
    assert cube[cols.index("glsl330/osmesa")].startswith("🟩 ✓")
    assert cube[cols.index("msl/cpu-msl")].startswith("🟩 ✓")
    nowgsl = [c.strip() for c in rows["`blur_nowgsl.glsl`"].strip("|").split("|")]
    assert nowgsl[cols.index("wgsl/wgpu")].startswith("🟪 ✗ compile failure")
    assert "init ms" in md and TAMPERED in md


@needs_chromium
def test_index_html_in_headless_chromium(base):
    """The report of the base run (the layout and every kind of cell: tests/test_report_browser.py)."""
    out, _ = base
    with open_report(out / "index.html") as (page, errors, requests):
        n_images = page.evaluate("document.images.length")
        assert n_images >= 9
        assert page.evaluate("Array.from(document.images).every(i => i.complete && i.naturalWidth > 0)")
        assert all(u.startswith(("file://", "data:")) for u in requests), requests
        assert page.locator("tr.row").count() == 3  # one row per program
        # the failing cell: golden vs result vs heatmap
        page.click(f'.frame[data-key="{TAMPERED}"]')
        detail = page.locator("#detail")
        assert detail.is_visible()
        assert TAMPERED in detail.inner_text() and "fail" in page.locator("#detail-status").inner_text()
        page.wait_for_function("Array.from(document.querySelectorAll('#detail img'))"
                               ".every(i => i.complete && i.naturalWidth > 0)")
        srcs = page.eval_on_selector_all("#detail img", "els => els.map(e => e.getAttribute('src'))")
        assert len(srcs) == 3 and any("heatmap" in s for s in srcs) and any("/golden/" in s for s in srcs)
        assert "flip_mean" in detail.inner_text() and "golden" in page.locator("#detail pre").inner_text()
        # failures only: rows where everything passes disappear
        rows_before = page.locator("tr.row:visible").count()
        page.check("#failures-only")
        rows_after = page.locator("tr.row:visible").count()
        assert 0 < rows_after < rows_before
        assert page.locator(f'.frame[data-key="{TAMPERED}"]').is_visible()
        assert not errors, errors


def test_speed_vs_error_plot(base):
    from toolchain.matrix.plot import points
    from toolchain.matrix.report_json import load

    out, _ = base
    im = read_png(out / "speed_vs_error.png")
    assert im.shape[0] > 200 and im.shape[1] > 300 and len(np.unique(im.reshape(-1, 4), axis=0)) > 10
    pts = {label: (x, y) for label, x, y, _n in points(load(out)["cells"])}
    assert set(pts) == {"spirv/lavapipe", "glsl330/osmesa", "glsl450/osmesa", "wgsl/wgpu", "msl/cpu-msl"}
    assert pts["spirv/lavapipe"][1] > 0 and all(x > 0 for x, _y in pts.values())


def _write_expectations(path: Path, entries: list[dict]) -> Path:
    text = ""
    for e in entries:
        text += "[[expected]]\n" + "".join(f"{k} = {json.dumps(v)}\n" for k, v in e.items()) + "\n"
    path.write_text(text)
    return path


def test_expectations_expected_fail_unexpected_pass_and_update(corpus, tmp_path):
    known = [{"shader": "cube.glsl", "target": "spirv", "renderer": "lavapipe", "reason": "tampered golden"},
             {"shader": "blur_nowgsl", "target": "wgsl", "renderer": "*", "reason": "#error under PRISM_WGSL"}]
    # listed and failing -> exit 0, status expected-fail
    exp = _write_expectations(tmp_path / "exp.toml", known)
    args = ("--renderers", RENDERERS, *TARGETS, "--frames", "0", "--expectations", exp)
    r = prism("matrix", corpus, "-o", tmp_path / "a", *args)
    assert r.returncode == 0, r.stdout + r.stderr
    cells = _cells(tmp_path / "a")
    assert cells[TAMPERED]["status"] == "expected-fail" and cells[TAMPERED]["raw_status"] == "fail"
    assert cells[TAMPERED]["expectation"] == "tampered golden"
    assert cells[NO_WGSL]["status"] == "expected-fail"
    assert "UNEXPECTED" not in r.stdout

    # a listed cell that passes -> exit 1, "unexpected pass"
    exp = _write_expectations(tmp_path / "exp.toml", known + [
        {"shader": "cube.glsl", "program": "cube", "target": "glsl330", "renderer": "osmesa", "frame": 0,
         "reason": "believed broken"}])
    r = prism("matrix", corpus, "-o", tmp_path / "b", *args)
    assert r.returncode == 1
    assert f"UNEXPECTED PASS {PASSING}" in r.stdout
    cells = _cells(tmp_path / "b")
    assert cells[PASSING]["status"] == "pass" and cells[PASSING]["unexpected"] == "pass"
    assert "unexpected pass" in (tmp_path / "b" / "junit.xml").read_text()

    # --update-expectations rewrites the file: the stale entry goes, the true ones keep their reasons
    r = prism("matrix", corpus, "-o", tmp_path / "c", *args, "--update-expectations")
    assert r.returncode == 0, r.stdout + r.stderr
    text = exp.read_text()
    assert "believed broken" not in text and "glsl330" not in text
    assert "tampered golden" in text and "#error under PRISM_WGSL" in text
    r = prism("matrix", corpus, "-o", tmp_path / "d", *args)
    assert r.returncode == 0, r.stdout + r.stderr


def test_update_expectations_records_measured_reasons(base, tmp_path):
    """New failures get entries whose reason is the measured error (via merge: no re-render)."""
    import tomllib

    out, _ = base
    exp = tmp_path / "new.toml"
    r = prism("matrix", "merge", out, "-o", tmp_path / "m", "--expectations", exp, "--update-expectations")
    assert r.returncode == 0, r.stdout + r.stderr
    entries = tomllib.loads(exp.read_text())["expected"]
    by = {(e["shader"], e["target"], e["renderer"]): e for e in entries}
    assert set(by) == {("cube.glsl", "spirv", "lavapipe"), ("blur_nowgsl.glsl", "wgsl", "wgpu")}
    assert "golden" in by[("cube.glsl", "spirv", "lavapipe")]["reason"]
    assert "max_diff" in by[("cube.glsl", "spirv", "lavapipe")]["reason"]
    r = prism("matrix", "merge", out, "-o", tmp_path / "m2", "--expectations", exp)
    assert r.returncode == 0, r.stdout + r.stderr


def _comparable(report_dir: Path) -> dict:
    return {k: (c["status"], c["raw_status"], c["golden_status"], c["cross_status"], c["cross_reference"])
            for k, c in _cells(report_dir).items()}


def test_shard_and_renderer_splits_merge_back_to_one_run(base, corpus, tmp_path):
    out, _ = base
    whole = _comparable(out)
    for i in (1, 2):
        r = prism("matrix", corpus, "-o", tmp_path / f"part{i}", *BASE, "--shard", f"{i}/2", "--exit-zero")
        assert r.returncode == 0, r.stdout + r.stderr
    p1, p2 = _cells(tmp_path / "part1"), _cells(tmp_path / "part2")
    assert p1 and p2 and not set(p1) & set(p2) and set(p1) | set(p2) == set(whole)
    r = prism("matrix", "merge", tmp_path / "part1", tmp_path / "part2", "-o", tmp_path / "merged", "--no-expectations")
    assert r.returncode == 1  # the same unexpected failures as the unsharded run
    assert _comparable(tmp_path / "merged") == whole
    doc = json.loads((tmp_path / "merged" / "matrix.json").read_text())
    assert sorted(doc["shards"]) == ["1/2", "2/2"]
    # merged images are the report's own (relative) files
    for c in doc["cells"]:
        for key in ("image", "golden", "heatmap"):
            assert c[key] is None or (tmp_path / "merged" / c[key]).exists()

    # sharded by renderer, as the CI workflow does: the cross tier is judged again over all parts
    parts = []
    for renderer in ("lavapipe", "osmesa", "cpu-msl"):
        part = tmp_path / f"part-{renderer}"
        r = prism("matrix", corpus, "-o", part, "--renderers", renderer, *TARGETS, "--frames", "0", "--no-expectations",
                  "--exit-zero", "-q")
        assert r.returncode == 0 and r.stdout == "", r.stdout + r.stderr
        parts.append(part)
    part = tmp_path / "part-wgpu"
    r = prism("matrix", corpus, "-o", part, "--renderers", "wgpu", *TARGETS, "--frames", "0", "--no-expectations", "--exit-zero")
    assert r.returncode == 0
    parts.append(part)
    r = prism("matrix", "merge", *parts, "-o", tmp_path / "merged-r", "--no-expectations")
    assert _comparable(tmp_path / "merged-r") == whole


def test_bad_arguments_are_diagnostics(corpus, tmp_path):
    r = prism("matrix", corpus, "-o", tmp_path / "x", "--shard", "3/2")
    assert r.returncode == 1 and "error: --shard wants I/N" in r.stderr
    r = prism("matrix", corpus, "-o", tmp_path / "x", "--renderers", "vulkan9")
    assert r.returncode == 1 and "unknown renderer 'vulkan9'" in r.stderr
    r = prism("matrix", "merge", tmp_path / "nothing", "-o", tmp_path / "y")
    assert r.returncode == 1 and "matrix.json" in r.stderr


def test_matrix_report_includes_the_precision_probes(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    shutil.copy(SHADERS / "hard" / "depth_coplanar.glsl", src)
    shutil.copy(SHADERS / "hard" / "depth_coplanar.scene.toml", src)
    out = tmp_path / "rep"
    r = prism("matrix", src, "--renderers", "lavapipe", "--targets", "spirv", "-o", out, "--precision",
              "--no-expectations", "-q", timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    m = json.loads((out / "matrix.json").read_text())
    by = m["precision"]["summary"]["by_status"]
    assert by.get("pass", 0) > 20 and set(by) <= {"pass", "fail", "undefined"}
    assert (out / "precision" / "precision.md").read_text().startswith("# Prism precision report")
    assert "Precision probes" in (out / "summary.md").read_text()
    assert 'href="precision/precision.md"' in (out / "index.html").read_text()


def test_a_scene_without_program_draws_the_first_program(tmp_path):
    """docs/scenes.md: `program` defaults to the first program (issue #17: this was a TypeError traceback)."""
    import shutil

    shutil.copy(SHADERS / "cube.glsl", tmp_path / "cube.glsl")
    shutil.copytree(SHADERS / "golden" / "cube", tmp_path / "golden" / "cube")
    text = (SHADERS / "cube.scene.toml").read_text()
    (tmp_path / "cube.scene.toml").write_text("\n".join(ln for ln in text.splitlines() if not ln.startswith("program")))
    r = prism("matrix", "cube.glsl", "--renderers", "lavapipe", "--targets", "spirv", "-o", "rep", "--no-expectations",
              cwd=tmp_path, timeout=300)
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stdout + r.stderr
    cells = json.loads((tmp_path / "rep" / "matrix.json").read_text())["cells"]
    assert [c["program"] for c in cells] == ["cube"] * 3 and all(c["status"] == "pass" for c in cells)
    assert all(c["golden_status"] == "pass" for c in cells)  # the cube's goldens, found beside the source
