"""Prism's own sentences for what a target cannot express (toolchain/hub/features.py + the profiles'
`[cannot]` / `[drop]` tables), through the CLI from a temporary directory with relative paths."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from toolchain.hub.features import used_features

from .conftest import ROOT, prism

CORPUS = ROOT / "tests" / "corpus"


def _copy(name: str, tmp_path: Path) -> str:
    shutil.copy(CORPUS / name, tmp_path / name)
    return name


def _line_of(name: str, text: str) -> int:
    return next(i for i, t in enumerate((CORPUS / name).read_text().splitlines(), 1) if text in t)


def test_point_coord_on_wgsl_is_prisms_sentence_at_the_use(tmp_path):
    src = _copy("point_coord.frag", tmp_path)
    r = prism("compile", src, "--targets", "wgsl", "-o", "out", cwd=tmp_path)
    assert r.returncode == 1, r.stderr
    line = _line_of(src, "gl_PointCoord * 2.0")
    assert r.stderr.strip() == (
        f"{src}:{line}:14: error: target wgsl cannot express point coordinates (builtin 'gl_PointCoord', "
        f"{src}:{line}): WebGPU points are always one pixel, with no point coordinate"), r.stderr
    assert "Traceback" not in r.stderr and "naga" not in r.stderr and "Unsupported builtin" not in r.stderr
    assert not (tmp_path / "out").exists()


def test_subpass_inputs_reach_every_target(tmp_path):
    """SPIRV-Cross reads a subpass input as a texel at the fragment's position for GL, Metal and D3D;
    the WGSL emitter does the same before naga (WebGPU has no input attachments)."""
    src = _copy("deferred_composition.frag", tmp_path)
    r = prism("compile", src, "-o", "out", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "out"
    assert "texelFetch(samplerPosition, ivec2(gl_FragCoord.xy), 0)" in \
        (out / "deferred_composition.frag.glsl450.glsl").read_text()
    wgsl = (out / "deferred_composition.frag.wgsl").read_text()
    assert "var samplerPosition: texture_2d<f32>;" in wgsl and "textureLoad(samplerPosition, vec2<i32>(" in wgsl
    assert "@builtin(position)" in wgsl


def test_point_size_write_is_dropped_with_a_located_warning(tmp_path):
    src = _copy("point_sprite.vert", tmp_path)
    r = prism("compile", src, "--targets", "wgsl,glsl330", "-o", "out", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    line = _line_of(src, "gl_PointSize =")
    assert (f"{src}:{line}:5: warning: target wgsl cannot express point sizes: the write to gl_PointSize is "
            "dropped (WebGPU points are always one pixel)") in r.stderr, r.stderr
    assert "glsl330" not in r.stderr.split("prism:")[0]  # GL keeps it: no warning for glsl330
    wgsl = (tmp_path / "out" / "point_sprite.vert.wgsl").read_text()
    assert "gl_PointSize =" not in wgsl and "@builtin(position)" in wgsl
    assert "gl_PointSize = " in (tmp_path / "out" / "point_sprite.vert.glsl330.glsl").read_text()


def test_the_refusal_is_the_profiles_data(tmp_path):
    """A profile that lists a feature in `[cannot]` refuses it, with no code change: here a copy of the
    SPIR-V profile that cannot express point coordinates."""
    targets = tmp_path / "targets"
    shutil.copytree(ROOT / "targets", targets)
    spirv = targets / "spirv.toml"
    spirv.write_text(spirv.read_text() + '\n[cannot]\npoint_coord = "this profile says so"\n')
    src = _copy("point_coord.frag", tmp_path)
    r = prism("compile", src, "--targets", "spirv", "-o", "out", cwd=tmp_path, env={"PRISM_TARGETS_DIR": str(targets)})
    assert r.returncode == 1
    line = _line_of(src, "gl_PointCoord * 2.0")
    assert (f"{src}:{line}:14: error: target spirv cannot express point coordinates (builtin 'gl_PointCoord', "
            f"{src}:{line}): this profile says so") in r.stderr, r.stderr
    assert prism("compile", src, "--targets", "spirv", "-o", "out", cwd=tmp_path).returncode == 0


def test_declared_builtins_are_not_uses(tmp_path):
    """glslang declares gl_PointSize and gl_ClipDistance in every gl_PerVertex: only written ones count."""
    out = tmp_path / "o"
    assert prism("compile", CORPUS / "fullscreen_triangle.vert", "--targets", "spirv", "-o", out).returncode == 0
    spv = (out / "fullscreen_triangle.vert.spv").read_bytes()
    assert used_features(spv) == {}
    assert prism("compile", CORPUS / "clip_distance.vert", "--targets", "spirv", "-o", out).returncode == 0
    found = used_features((out / "clip_distance.vert.spv").read_bytes())
    assert set(found) == {"clip_distance"} and found["clip_distance"].ident == "gl_ClipDistance"


def test_dual_source_blending_is_one_colour_target(tmp_path):
    """Two outputs at location 0 (index 0 and 1): reflection marks the second `blend_src: 1`, the
    descriptors have one colour target, WGSL writes `@blend_src`, GLSL 330 keeps the index qualifier."""
    import json

    (tmp_path / "dual.glsl").write_text(
        "@module dual\n@vs vs\nin vec2 position;\nvoid main() { gl_Position = vec4(position, 0.0, 1.0); }\n@end\n"
        "@fs fs\nlayout(location = 0, index = 0) out vec4 color;\nlayout(location = 0, index = 1) out vec4 coverage;\n"
        "void main() { color = vec4(1.0); coverage = vec4(0.5); }\n@end\n@program dual vs fs\n")
    r = prism("compile", "dual.glsl", "--targets", "spirv,glsl330,wgsl", "-o", "out", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "out"
    outputs = json.loads((out / "reflection.json").read_text())["programs"]["dual"]["fragment_outputs"]
    assert [(o["name"], o["location"], o.get("blend_src", 0)) for o in outputs] == [("color", 0, 0), ("coverage", 0, 1)]
    assert len(json.loads((out / "dual.pipeline.webgpu.json").read_text())["fragment"]["targets"]) == 1
    wgsl = (out / "dual.frag.wgsl").read_text()
    assert "enable dual_source_blending;" in wgsl and "@blend_src(1)" in wgsl
    assert "layout(location = 0, index = 1) out vec4 coverage;" in (out / "dual.frag.glsl330.glsl").read_text()
    r = prism("compile", "dual.glsl", "--targets", "essl300", "-o", "out2", cwd=tmp_path)
    assert r.returncode == 1 and "dual.glsl:8:22: error: target essl300 cannot express dual-source blending " \
                                  "(output 'coverage', dual.glsl:8)" in r.stderr, r.stderr


def test_wgsl_source_sample_mask_reaches_spirv(tmp_path):
    """naga writes WGSL's u32 sample mask as a scalar SPIR-V builtin, which Vulkan (spirv-val) refuses:
    the hub makes it the array of one Vulkan wants (was "internal error: spirv-val rejected ...")."""
    (tmp_path / "m.wgsl").write_text(
        "@vertex\nfn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {\n"
        "    return vec4<f32>(f32(i), 0.0, 0.0, 1.0);\n}\n\n@fragment\n"
        "fn fs(@builtin(sample_mask) m: u32) -> @location(0) vec4<f32> {\n"
        "    return vec4<f32>(f32(m & 1u), 0.0, 0.0, 1.0);\n}\n")
    r = prism("compile", "m.wgsl", "--targets", "spirv,wgsl,msl,glsl450", "-o", "out", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    spv = tmp_path / "out" / "m.frag.spv"
    assert subprocess.run(["spirv-val", "--target-env", "vulkan1.1", str(spv)], capture_output=True).returncode == 0
    assert "@builtin(sample_mask)" in (tmp_path / "out" / "m.frag.wgsl").read_text()
    assert "gl_SampleMaskIn[0u]" in (tmp_path / "out" / "m.frag.glsl450.glsl").read_text()
