"""cpu-msl (issue 14): the emitted MSL compiled by clang against Prism's Metal-stdlib shim and drawn by
the CPU rasterizer. Every bundled scene passes against lavapipe (and the cube against its goldens);
tampering with the MSL or pipeline.metal.json fails exactly the MSL cells; the harness cache, the
unavailable/rejected/unbound error paths and `prism compile`'s clang check are exercised for real."""
from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import pytest

from toolchain.build_one import compile_to_dir
from toolchain.options import CompileOptions
from toolchain.render.compare import compare, read_png
from toolchain.back.msl.clang import clang
from toolchain.render.runner import run_renderer
from toolchain.render.validate import validate

from .conftest import SHADERS, prism

pytestmark = pytest.mark.skipif(clang() is None, reason="clang is not installed (ci/bootstrap installs clang-14)")

CUBE = SHADERS / "cube.glsl"
GOLDEN = SHADERS / "golden" / "cube" / "cube"
SCENES = sorted(p.name.removesuffix(".scene.toml") for p in SHADERS.glob("*.scene.toml"))


@pytest.fixture(scope="module", autouse=True)
def harness_cache(tmp_path_factory):
    """A cache of built harnesses for this module only, so the cold build is what gets tested."""
    old = os.environ.get("PRISM_CACHE_DIR")
    os.environ["PRISM_CACHE_DIR"] = str(tmp_path_factory.mktemp("prism-cache"))
    yield Path(os.environ["PRISM_CACHE_DIR"])
    if old is None:
        os.environ.pop("PRISM_CACHE_DIR", None)
    else:
        os.environ["PRISM_CACHE_DIR"] = old


@pytest.fixture(scope="module")
def cube_artifacts(tmp_path_factory):
    out = tmp_path_factory.mktemp("cube") / "art"
    compile_to_dir([str(CUBE)], str(out), CompileOptions())
    return out


def _msl_cells(report):
    return [c for c in report.cells if c.renderer == "cpu-msl"]


def test_cube_passes_on_cpu_msl_against_its_goldens_and_lavapipes(cube_artifacts, tmp_path):
    report = validate(str(cube_artifacts), renderers=["lavapipe", "cpu-msl"], golden_dir=str(GOLDEN),
                      out_dir=str(tmp_path / "rep"))
    assert report.passed, [(c.name, c.reasons) for c in report.cells if c.status != "pass"]
    cells = _msl_cells(report)
    assert [c.frame for c in cells] == [0, 1, 2]
    for c in cells:
        assert c.golden_metrics["max_diff"] <= 1 and c.cross_reference.startswith("lavapipe/")
        lavapipe_golden = read_png(str(GOLDEN / f"lavapipe-spirv-f{c.frame}.png"))
        m = compare(lavapipe_golden, read_png(c.image))
        assert m.max_diff <= 1 and m.over_threshold_count == 0, m.to_dict()


@pytest.mark.parametrize("scene", SCENES)
def test_every_bundled_scene_renders_on_cpu_msl(scene, tmp_path):
    report = validate(str(SHADERS / f"{scene}.glsl"), renderers=["lavapipe", "cpu-msl"], targets=["spirv", "msl"],
                      out_dir=str(tmp_path / "rep"))
    cells = _msl_cells(report)
    assert cells and report.passed, [(c.name, c.status, c.reasons) for c in report.cells if c.status != "pass"]
    for c in cells:  # judged against its golden and against lavapipe's image of the same frame
        assert c.golden_metrics is not None and c.golden_metrics["max_diff"] <= 1, c.reasons
        assert c.cross_reference.startswith("lavapipe/") and c.cross_metrics["tolerant_fail_share"] == 0.0


# --------------------------------------------------------------------------- tampering
def _edit(path: Path, old: str, new: str, count: int = 1) -> None:
    text = path.read_text()
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, count))


def _tamper_fragment_sign(art):
    _edit(art / "cube.frag.metal", "fast::max(dot(n, l), 0.0)", "fast::max(-dot(n, l), 0.0)")


def _tamper_attribute_offset(art):
    p = art / "cube.pipeline.metal.json"
    d = json.loads(p.read_text())
    normal = next(a for a in d["vertexDescriptor"]["attributes"] if a["name"] == "normal")
    assert normal["offset"] == 12
    normal["offset"] = 0   # the normal fetched from the position's bytes
    p.write_text(json.dumps(d))


def _tamper_packed_float3(art):
    for stage in ("vert", "frag"):  # the uniform struct as both stages declare it
        _edit(art / f"cube.{stage}.metal", "packed_float3 light_pos;", "float3 light_pos;")


@pytest.mark.parametrize("tamper,warning", [
    (_tamper_fragment_sign, None),
    (_tamper_attribute_offset, None),
    (_tamper_packed_float3, "the fragment MSL struct for Scene ([[buffer(0)]]) puts `time` at byte 208, reflection at 204"),
], ids=["msl-fragment-sign", "metal-attribute-offset", "packed-float3-as-float3"])
def test_tampered_msl_fails_exactly_the_msl_cells(cube_artifacts, tmp_path, tamper, warning):
    art = tmp_path / "art"
    shutil.copytree(cube_artifacts, art)
    tamper(art)
    report = validate(str(art), golden_dir=str(GOLDEN), out_dir=str(tmp_path / "report"))   # every renderer
    failed = {f"{c.renderer}/{c.target}" for c in report.cells if c.status != "pass"}
    assert failed == {"cpu-msl/msl"}, [(c.name, c.status, c.reasons) for c in report.cells if c.status != "pass"]
    for c in _msl_cells(report):
        assert c.status == "fail" and any(r.startswith("golden:") for r in c.reasons), c.reasons
    layout = [w for w in report.warnings if "MSL struct" in w]
    assert (warning in " ".join(layout)) if warning else not layout, layout


def _compile(tmp_path: Path, source: Path, targets=("spirv", "msl")) -> Path:
    art = tmp_path / "art"
    compile_to_dir([str(source)], str(art), CompileOptions(targets=list(targets)))
    return art


def test_swapped_buffer_indices_fail_the_msl_cells(tmp_path):
    art = _compile(tmp_path, SHADERS / "multi_block.glsl")
    p = art / "multi_block.pipeline.metal.json"
    d = json.loads(p.read_text())
    bufs = d["arguments"]["vertex"]["buffers"]
    assert [b["name"] for b in bufs] == ["Transform", "Animation"]
    bufs[0]["index"], bufs[1]["index"] = bufs[1]["index"], bufs[0]["index"]   # Transform at 1, Animation at 0
    p.write_text(json.dumps(d))
    report = validate(str(art), renderers=["lavapipe", "cpu-msl"], scene=str(SHADERS / "multi_block.scene.toml"),
                      out_dir=str(tmp_path / "rep"))
    assert {c.renderer for c in report.cells if c.status == "pass"} == {"lavapipe"}
    assert all(c.status == "fail" and c.cross_reference.startswith("lavapipe/") for c in _msl_cells(report))


NEAR_SCENE = """# The cube seen from close by: its front face is nearer than 2·near·far/(near+far), where GL's
# clip-space z is negative, so without Metal's z fix-up that face is clipped away.
program = "cube"
resolution = [128, 128]
frames = [0.0]
[mesh]
primitive = "cube"
[camera]
eye = [0.3, 0.2, 2.2]
target = [0.0, 0.0, 0.0]
fov = 60.0
near = 1.0
far = 10.0
[uniforms]
"Scene.model" = "$model"
"Scene.view" = "$view"
"Scene.projection" = "$projection"
"Scene.light_pos" = [2.0, 4.0, 3.0]
"Scene.time" = "$time"
"Scene.light_color" = [1.0, 1.0, 1.0]
"Scene.object_color" = [1.0, 0.5, 0.2]
"""


def test_dropped_clip_space_z_fixup_fails_the_msl_cells(tmp_path):
    art = _compile(tmp_path, CUBE, ("spirv", "glsl330", "msl"))
    scene = tmp_path / "near.scene.toml"
    scene.write_text(NEAR_SCENE)
    # three API families, no goldens: Vulkan and GL outvote the broken Metal cells (two alone would be
    # "no consensus", issue #13)
    kw = dict(renderers=["lavapipe", "osmesa", "cpu-msl"], scene=str(scene), golden_dir=str(tmp_path / "no-goldens"))
    ok = validate(str(art), out_dir=str(tmp_path / "ok"), **kw)
    assert ok.passed, [(c.name, c.reasons) for c in ok.cells]   # near-plane clipping agrees with lavapipe
    _edit(art / "cube.vert.metal",
          "out.gl_Position.z = (out.gl_Position.z + out.gl_Position.w) * 0.5;", "")
    bad = validate(str(art), out_dir=str(tmp_path / "bad"), **kw)
    assert {c.renderer for c in bad.cells if c.status == "pass"} == {"lavapipe", "osmesa"}
    assert all(c.status == "fail" for c in _msl_cells(bad))


# --------------------------------------------------------------------------- harness, cache, errors
def _draw(art: Path, out: Path, env: dict | None = None) -> dict:
    req = {"op": "draw", "artifacts": str(art), "target": "msl", "scene": str(SHADERS / "cube.scene.toml"),
           "frames": [0.0], "out_dir": str(out)}
    return run_renderer("cpu-msl", req, timeout=300, env={**os.environ, **(env or {})})


def test_harness_is_built_once_per_content_and_then_cached(tmp_path):
    art = _compile(tmp_path, CUBE)
    env = {"PRISM_CACHE_DIR": str(tmp_path / "cache")}
    cold = _draw(art, tmp_path / "a", env)
    warm = _draw(art, tmp_path / "b", env)
    assert cold["status"] == "ok" and warm["status"] == "ok", (cold.get("message"), warm.get("message"))
    assert cold["harness"]["cached"] is False and cold["harness"]["build_ms"] > 0
    assert warm["harness"]["cached"] is True and warm["harness"]["key"] == cold["harness"]["key"]
    assert (read_png(cold["images"][0]) == read_png(warm["images"][0])).all()
    assert list((tmp_path / "cache" / "cpu-msl").glob("*/harness.so"))
    _edit(art / "cube.frag.metal", "0.100000001490116119384765625", "0.2")
    changed = _draw(art, tmp_path / "c", env)
    assert changed["harness"]["cached"] is False and changed["harness"]["key"] != cold["harness"]["key"]


def test_without_clang_the_renderer_is_unavailable(tmp_path):
    art = _compile(tmp_path, CUBE)
    r = _draw(art, tmp_path / "out", {"PRISM_CLANG": "no-such-clang++"})
    assert r["status"] == "unavailable" and "install clang" in r["message"]


def test_msl_clang_rejects_is_an_error_naming_the_line(tmp_path):
    art = _compile(tmp_path, CUBE)
    _edit(art / "cube.frag.metal", "float3 n = fast::normalize(in.v_normal);",
          "float3 n = fast::normalize(in.v_normal, in.v_world);")
    r = _draw(art, tmp_path / "out")
    assert r["status"] == "error" and "clang rejected the MSL of cube" in r["message"]
    assert "\n" not in r["message"]   # one line: what validate's cell reason shows
    assert "cube.frag.metal:31:16: no matching function for call to 'normalize'" in r["message"]


def test_a_buffer_the_descriptor_does_not_bind_is_an_error(tmp_path):
    art = _compile(tmp_path, CUBE)
    p = art / "cube.pipeline.metal.json"
    d = json.loads(p.read_text())
    d["arguments"]["fragment"]["buffers"][0]["index"] = 3
    p.write_text(json.dumps(d))
    r = _draw(art, tmp_path / "out")
    assert r["status"] == "error"
    assert "the fragment function reads [[buffer(0)]] (`scene`), but pipeline.metal.json binds no buffer at " \
           "fragment index 0" in r["message"]


# --------------------------------------------------------------------------- prism compile's check
def test_prism_compile_checks_msl_with_clang(tmp_path):
    shutil.copy(CUBE, tmp_path / "cube.glsl")
    r = prism("compile", "cube.glsl", "-o", "out", "--targets", "msl", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = prism("compile", "cube.glsl", "-o", "out2", "--targets", "msl", "--no-msl-check", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out2" / "cube.frag.metal").is_file()
    r = prism("compile", "cube.glsl", "-o", "out3", "--targets", "msl", cwd=tmp_path, env={"PRISM_CLANG": "no-such"})
    assert r.returncode == 0, r.stderr   # no clang: no check, the compile goes on


def test_rejected_msl_is_located_at_the_emitted_and_the_source_line():
    import toolchain
    from toolchain.errors import PrismError
    from toolchain.back.msl.check import check_bundle

    bundle = toolchain.compile(str(CUBE), targets=["msl"])
    out = bundle.programs["cube"].outputs["msl"]["fragment"]
    out.code = out.code.replace("fast::normalize(in.v_normal)", "fast::normalize(in.v_normal, 2)")
    with pytest.raises(PrismError) as exc:
        check_bundle(bundle)
    d = exc.value.diagnostics[0]
    source_line = next(i for i, line in enumerate(CUBE.read_text().splitlines(), 1) if "normalize(v_normal)" in line)
    assert (Path(d.file).name, d.line) == ("cube.glsl", source_line)
    assert "cube.frag.metal:31:16: no matching function for call to 'normalize'" in d.message


def test_probe_and_clear(tmp_path):
    r = run_renderer("cpu-msl", {"op": "probe"}, timeout=120)
    assert r["status"] == "ok" and r["renderer"] == "cpu-msl" and "clang" in r["driver"], r
    out = tmp_path / "clear.png"
    r = run_renderer("cpu-msl", {"op": "clear", "resolution": [48, 20], "clear": [0.2, 0.4, 0.6, 1.0], "out": str(out)},
                     timeout=120)
    assert r["status"] == "ok", r
    img = read_png(out)
    assert img.shape == (20, 48, 4) and (img == [51, 102, 153, 255]).all()


def test_the_msl_checks_shared_digest_follows_an_edited_shim(tmp_path, monkeypatch):
    """The digest every MSL check shares (compiler, shim files) is made once per process, but a shim
    file edited meanwhile (a long-lived compile server) gives a new one, so no stale verdict is served."""
    import sys

    from toolchain.back.msl import check, clang

    shim = tmp_path / "shim"
    shim.mkdir()
    (shim / "metal_stdlib").write_text("// v1\n")
    monkeypatch.setattr(clang, "SHIM", shim)
    monkeypatch.setattr(check, "_checker_keys", {})
    cxx = sys.executable  # (any file: the compiler enters the digest by its path and stats)
    first = check._key(cxx, "kernel text")
    assert check._key(cxx, "kernel text") == first and check._key(cxx, "other text") != first
    (shim / "metal_stdlib").write_text("// v2\n")
    st = os.stat(shim / "metal_stdlib")
    os.utime(shim / "metal_stdlib", ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))
    assert check._key(cxx, "kernel text") != first
