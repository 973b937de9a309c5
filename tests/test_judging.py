"""Judging you can trust (issue #13): each tampering fails exactly the cells that consume the tampered
artifact — with the goldens present and without them (then the cells fail on the scene's expectations
or are "no consensus", never the correct ones): one vote per API family, so the five GL cells cannot
outvote Vulkan and WebGPU; and a fault common to every target fails every cell."""
from __future__ import annotations

import json
import re
import shutil

import pytest

from toolchain.build_one import compile_to_dir
from toolchain.options import CompileOptions
from toolchain.render.validate import validate

from .conftest import SHADERS

GL = {"osmesa/glsl330", "osmesa/glsl450", "egl/glsl330", "egl/glsl450", "egl/essl300"}
ALL = GL | {"lavapipe/spirv", "wgpu/wgsl"}
RENDERERS = ["lavapipe", "osmesa", "egl", "wgpu"]


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    base = tmp_path_factory.mktemp("judging")
    out = {}
    for name in ("cube", "alpha_blend", "depth_overlap"):
        compile_to_dir([str(SHADERS / f"{name}.glsl")], str(base / name), CompileOptions(targets=["spirv", "glsl330", "glsl450", "essl300", "wgsl"]))
        out[name] = base / name
    return out


def _json(path, edit):
    d = json.loads(path.read_text())
    edit(d)
    path.write_text(json.dumps(d))


def gl_blend_source_one(art):
    def edit(d):
        assert d["state"]["glBlendFuncSeparate"][0] == "GL_SRC_ALPHA"
        d["state"]["glBlendFuncSeparate"][0] = "GL_ONE"
    _json(art / "alpha_blend.pipeline.gl.json", edit)


def gl_blend_off(art):
    _json(art / "alpha_blend.pipeline.gl.json", lambda d: d["state"].update(GL_BLEND=False))


def gl_front_face_cw(art):
    _json(art / "cube.pipeline.gl.json", lambda d: d["state"].update(glFrontFace="GL_CW"))


def diffuse_x102_on_glsl330(art):
    p = art / "cube.frag.glsl330.glsl"
    code = p.read_text()
    new = re.sub(r"\+ diffuse\)", "+ diffuse * 1.02)", code, count=1)
    assert new != code
    p.write_text(new)


def webgpu_depth_always(art):
    def edit(d):
        assert d["depthStencil"]["depthCompare"] == "less"
        d["depthStencil"]["depthCompare"] = "always"
    _json(art / "overlap.pipeline.webgpu.json", edit)


def moved_uniform_offset_in_reflection(art):
    """The shared reflection says object_color sits 4 bytes later: every renderer packs it there."""
    def edit(d):
        block = d["programs"]["cube"]["uniform_blocks"][0]
        m = next(m for m in block["members"] if m["name"] == "object_color")
        m["offset"] += 4
    _json(art / "reflection.json", edit)


CASES = [
    ("alpha_blend", gl_blend_source_one, GL),
    ("alpha_blend", gl_blend_off, GL),
    ("cube", gl_front_face_cw, GL),
    ("cube", diffuse_x102_on_glsl330, {"osmesa/glsl330", "egl/glsl330"}),
    ("depth_overlap", webgpu_depth_always, {"wgpu/wgsl"}),
    ("cube", moved_uniform_offset_in_reflection, ALL),
]


@pytest.mark.parametrize("goldens", [True, False], ids=["goldens", "no-goldens"])
@pytest.mark.parametrize("scene, tamper, affected", CASES, ids=[c[1].__name__ for c in CASES])
def test_tampering_fails_exactly_the_affected_cells(compiled, tmp_path, scene, tamper, affected, goldens):
    art = tmp_path / "art"
    shutil.copytree(compiled[scene], art)
    tamper(art)
    golden_dir = next((SHADERS / "golden" / scene).glob("*/")) if goldens else tmp_path / "no-goldens"
    report = validate(str(art), golden_dir=str(golden_dir), renderers=RENDERERS)
    report.cleanup()
    cells = {}
    for c in report.cells:
        cells.setdefault(f"{c.renderer}/{c.target}", set()).add(c.status)
    assert set(cells) == ALL
    bad = {k for k, st in cells.items() if st != {"pass"}}
    assert bad == affected, {k: (st, [c.reasons for c in report.cells if f"{c.renderer}/{c.target}" == k])
                             for k, st in cells.items()}
    for k in affected:
        assert cells[k] <= {"fail", "no-consensus"}, (k, cells[k])
    if goldens:
        assert all(cells[k] == {"fail"} for k in affected)


def test_untampered_scenes_pass_without_goldens(compiled):
    """Without goldens the cross tier and the scene's expectations alone pass the correct artifacts."""
    for scene in compiled:
        report = validate(str(compiled[scene]), golden_dir="/nonexistent", renderers=RENDERERS)
        report.cleanup()
        assert report.passed, [(c.name, c.status, c.reasons) for c in report.cells if c.status != "pass"]


def test_two_families_that_disagree_with_no_golden_are_no_consensus(compiled, tmp_path):
    """Vulkan against WebGPU, no golden, and no expectation the tampering breaks: nobody can say which
    is right, so both are 'no consensus' instead of one being blamed."""
    art = tmp_path / "art"
    shutil.copytree(compiled["depth_overlap"], art)
    webgpu_depth_always(art)
    scene = tmp_path / "bare.scene.toml"  # the same scene without its [[expect]] entries
    text = (SHADERS / "depth_overlap.scene.toml").read_text()
    scene.write_text(text[: text.index("# What a correct image shows")])
    report = validate(str(art), golden_dir=str(tmp_path / "none"), renderers=["lavapipe", "wgpu"], scene=str(scene))
    report.cleanup()
    assert {c.status for c in report.cells} == {"no-consensus"}, [(c.name, c.status, c.reasons) for c in report.cells]
    assert all("no consensus" in " ".join(c.reasons) for c in report.cells)
