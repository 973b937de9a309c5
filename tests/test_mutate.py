"""`prism validate --mutate` (issue #13): every render-affecting descriptor and reflection field is changed
one at a time; a mutant is detected when validation of the cell drawing it fails."""
from __future__ import annotations

import json
import shutil

from toolchain.render import mutate

from .conftest import SHADERS, prism


def test_the_mutants_of_a_program(tmp_path):
    from toolchain.build_one import compile_to_dir
    from toolchain.options import CompileOptions

    compile_to_dir([str(SHADERS / "cube.glsl")], str(tmp_path / "art"), CompileOptions(targets=["spirv", "glsl330"]))
    ms = mutate.mutants(tmp_path / "art", "cube")
    fields = {(m.api, m.field) for m in ms}
    for want in [("vulkan", "rasterizationState.frontFace"), ("vulkan", "depthStencilState.depthCompareOp"),
                 ("vulkan", "vertexInputState.attributes.*.offset"), ("gl", "state.glFrontFace"),
                 ("reflection", "programs.cube.uniform_blocks.*.members.*.offset")]:
        assert want in fields, want
    assert all(m.old != m.new for m in ms)
    # a mutant is a copy of the artifacts with one field changed; the original is untouched
    m = next(m for m in ms if m.field == "rasterizationState.frontFace")
    mutate._materialise(tmp_path / "art", m, tmp_path / "mutant")
    orig = json.loads((tmp_path / "art" / "cube.pipeline.vulkan.json").read_text())
    new = json.loads((tmp_path / "mutant" / "cube.pipeline.vulkan.json").read_text())
    assert orig["rasterizationState"]["frontFace"] != new["rasterizationState"]["frontFace"]
    assert {k: v for k, v in orig.items() if k != "rasterizationState"} == \
        {k: v for k, v in new.items() if k != "rasterizationState"}


def test_depth_state_survives_on_the_cube_and_is_detected_by_the_crossing_quads(tmp_path):
    """The convex, culled cube cannot show depth state (survivors are listed, the run fails); the
    crossing quads of depth_overlap detect every mutant, depth included."""
    for name in ("cube", "depth_overlap"):
        shutil.copy(SHADERS / f"{name}.glsl", tmp_path)
        shutil.copy(SHADERS / f"{name}.scene.toml", tmp_path)
    r = prism("validate", "--mutate", "cube.glsl", "--renderers", "lavapipe", cwd=tmp_path, timeout=600)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "survived: cube.pipeline.vulkan.json:depthStencilState.depthCompareOp" in r.stdout
    assert "unproven: vulkan depthStencilState.depthCompareOp" in r.stdout
    r = prism("validate", "--mutate", "depth_overlap.glsl", "--renderers", "lavapipe", cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "survived" not in r.stdout
    assert "field coverage" in r.stdout and "= 100.0%" in r.stdout.splitlines()[-1]
