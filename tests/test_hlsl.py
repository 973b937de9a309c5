"""HLSL targets (issue 16): hlsl5 / hlsl6 through SPIRV-Cross, their reflection (registers, spaces,
semantics), pipeline.d3d12.json, and the d3d12-lavapipe renderer that proves them — every bundled scene
renders as on lavapipe, and tampering with the HLSL or its descriptor fails exactly the HLSL cells."""
from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import jsonschema
import numpy as np
import pytest

import toolchain
from toolchain.build_one import compile_to_dir
from toolchain.options import CompileOptions
from toolchain.render.compare import compare, read_png
from toolchain.render.backends import d3d12_lavapipe as D
from toolchain.targets import all_targets
from toolchain.render.validate import validate

from .conftest import SHADERS, prism

ROOT = SHADERS.parent
CUBE = SHADERS / "cube.glsl"
GOLDEN = SHADERS / "golden" / "cube" / "cube"
SCENES = sorted(SHADERS.glob("*.scene.toml"))
HLSL_CELLS = {"d3d12-lavapipe/hlsl5", "d3d12-lavapipe/hlsl6"}
ALL_CELLS = {"lavapipe/spirv", "osmesa/glsl330", "osmesa/glsl450", "egl/glsl330", "egl/glsl450",
             "egl/essl300", "wgpu/wgsl", "cpu-msl/msl", "chromium-webgpu/wgsl", "chromium-webgl2/essl300"} | HLSL_CELLS


def _schema(name: str) -> jsonschema.Draft202012Validator:
    s = json.loads((ROOT / "toolchain" / "schemas" / f"{name}.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(s)
    return jsonschema.Draft202012Validator(s)


@pytest.fixture(scope="module")
def cube():
    return toolchain.compile(str(CUBE), targets=["hlsl5", "hlsl6"])


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory):
    out = tmp_path_factory.mktemp("cube") / "art"
    compile_to_dir([str(CUBE)], str(out), CompileOptions())
    return out


# --------------------------------------------------------------------------- targets, code, reflection
def test_profiles():
    t5, t6 = all_targets()["hlsl5"], all_targets()["hlsl6"]
    for t, sm in ((t5, 50), (t6, 60)):
        assert t.emitter == "spirv_cross_hlsl" and t.descriptor == "d3d12" and t.default
        assert t.renderers == ("d3d12-lavapipe",) and t.options["shader_model"] == sm
        assert t.clip_space == {"y": "up", "z": "0..1"} and t.extension == "hlsl"
        assert t.thresholds["golden"]["max_diff"] == 1


def test_cube_code_registers_and_semantics(cube):
    out = cube.programs["cube"].outputs
    v5, v6 = out["hlsl5"]["vertex"].code, out["hlsl6"]["vertex"].code
    assert "cbuffer Scene : register(b0)\n" in v5            # SM 5.0: no register spaces
    assert "cbuffer Scene : register(b0, space0)" in v6      # SM 5.1+: explicit space
    assert re.search(r"float3 position : TEXCOORD0;\s*float3 normal : TEXCOORD1;", v5)
    assert "float scene_time : packoffset(c12.w);" in v5     # std140 offset 204 = c12.w
    assert "SV_Position" in v5 and "SV_Target0" in out["hlsl5"]["fragment"].code
    # D3D NDC z is 0..1: the GL-convention source is remapped, y is not flipped.
    assert "gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;" in v5
    assert "gl_Position.y = -gl_Position.y;" not in v5
    assert all(o.entry == "main" for stages in out.values() for o in stages.values())


def test_cube_reflection(cube):
    refl = cube.programs["cube"].reflection
    for t in ("hlsl5", "hlsl6"):
        assert refl["bindings"][t] == {"Scene": {"register": "b0", "space": 0},
                                       "position": {"semantic": "TEXCOORD", "semantic_index": 0},
                                       "normal": {"semantic": "TEXCOORD", "semantic_index": 1}}
        assert refl["clip_space"][t] == {"y": "up", "z": "0..1", "flip_y": False, "remap_z": "to_zero_one",
                                         "mirrored": False}
    doc = json.loads(json.dumps(cube.reflection()))
    _schema("reflection").validate(doc)
    doc["programs"]["cube"]["bindings"]["hlsl5"]["Scene"]["register"] = "c0"  # not a D3D register class
    with pytest.raises(jsonschema.ValidationError):
        _schema("reflection").validate(doc)


def test_textured_registers():
    b = toolchain.compile(str(SHADERS / "textured_separate.glsl"), targets=["hlsl5"])
    prog = b.programs["textured_separate"]
    code = prog.outputs["hlsl5"]["fragment"].code
    assert "Texture2D<float4> tex : register(t0);" in code and "SamplerState smp : register(s0);" in code
    assert prog.reflection["bindings"]["hlsl5"]["tex"] == {"register": "t0", "space": 0}
    assert prog.reflection["bindings"]["hlsl5"]["smp"] == {"register": "s0", "space": 0}


def test_hlsl_options_flip_vert_y_is_honoured(tmp_path):
    src = tmp_path / "flip.glsl"
    src.write_text(CUBE.read_text().replace("@vs vs\n", "@vs vs\n@hlsl_options flip_vert_y\n"))
    b = toolchain.compile(str(src), targets=["hlsl5", "spirv"])
    prog = b.programs["cube"]
    assert "gl_Position.y = -gl_Position.y;" in prog.outputs["hlsl5"]["vertex"].code
    assert prog.reflection["clip_space"]["hlsl5"]["mirrored"] is True
    # The image is upside down, so the visible winding flips: the descriptor says so.
    assert prog.descriptors["d3d12"]["RasterizerState"]["FrontCounterClockwise"] is False
    assert prog.reflection["clip_space"]["spirv"]["mirrored"] is False  # @hlsl_options touch HLSL only


def test_hlsl_options_fixup_clipspace_is_accepted_once(tmp_path):
    # D3D's z is 0..1, so the GL-convention source is remapped anyway; @hlsl_options fixup_clipspace
    # asks for the same SPIRV-Cross fix-up and must not remap twice.
    plain = toolchain.compile(str(CUBE), targets=["hlsl5"]).programs["cube"].outputs["hlsl5"]["vertex"].code
    src = tmp_path / "fix.glsl"
    src.write_text(CUBE.read_text().replace("@vs vs\n", "@vs vs\n@hlsl_options fixup_clipspace\n"))
    fixed = toolchain.compile(str(src), targets=["hlsl5"]).programs["cube"].outputs["hlsl5"]["vertex"].code
    assert fixed == plain and plain.count("(gl_Position.z + gl_Position.w) * 0.5") == 1


def test_geometry_stage_is_prisms_own_sentence(tmp_path):
    (tmp_path / "g.vert").write_text("#version 450\nvoid main() { gl_Position = vec4(0.0); }\n")
    (tmp_path / "g.geom").write_text("#version 450\nlayout(points) in;\nlayout(points, max_vertices = 1) out;\n"
                                     "void main() { gl_Position = gl_in[0].gl_Position; EmitVertex(); }\n")
    r = prism("compile", "g.vert", "g.geom", "--targets", "hlsl5", "-o", "out", cwd=tmp_path)
    assert r.returncode == 1 and "Traceback" not in r.stderr
    assert re.search(r"g\.\w+:\d+:\d+: error: target hlsl5 cannot express geometry shaders", r.stderr), r.stderr
    assert not (tmp_path / "out").exists()


def test_cli_compile_writes_hlsl_and_d3d12_descriptor(tmp_path):
    shutil.copy(CUBE, tmp_path / "cube.glsl")
    r = prism("compile", "cube.glsl", "--targets", "hlsl5,hlsl6", "-o", "out", "--codegen", "c,python", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    out = tmp_path / "out"
    assert (out / "cube.vert.hlsl5.hlsl").read_text().startswith("cbuffer Scene")
    assert (out / "cube.frag.hlsl6.hlsl").is_file()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["programs"]["cube"]["descriptors"] == {"d3d12": "cube.pipeline.d3d12.json"}
    assert manifest["programs"]["cube"]["targets"]["hlsl5"]["vertex"] == {"file": "cube.vert.hlsl5.hlsl",
                                                                         "entry": "main"}
    assert "#define CUBE_SCENE_HLSL_REGISTER 0" in (out / "cube_uniforms.h").read_text()
    assert "SCENE_HLSL_REGISTER = 0" in (out / "cube_uniforms.py").read_text()


# --------------------------------------------------------------------------- pipeline.d3d12.json
def test_cube_descriptor(cube):
    d = cube.programs["cube"].descriptors["d3d12"]
    _schema("pipeline.d3d12").validate(d)
    assert d["RootSignature"] == {
        "Flags": ["D3D12_ROOT_SIGNATURE_FLAG_ALLOW_INPUT_ASSEMBLER_INPUT_LAYOUT"],
        "Parameters": [{"ParameterType": "D3D12_ROOT_PARAMETER_TYPE_CBV",
                        "Descriptor": {"ShaderRegister": 0, "RegisterSpace": 0},
                        "ShaderVisibility": "D3D12_SHADER_VISIBILITY_ALL", "name": "Scene"}],
        "StaticSamplers": []}
    assert d["InputLayout"]["pInputElementDescs"] == [
        {"SemanticName": "TEXCOORD", "SemanticIndex": 0, "Format": "DXGI_FORMAT_R32G32B32_FLOAT", "InputSlot": 0,
         "AlignedByteOffset": 0, "InputSlotClass": "D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA",
         "InstanceDataStepRate": 0, "name": "position"},
        {"SemanticName": "TEXCOORD", "SemanticIndex": 1, "Format": "DXGI_FORMAT_R32G32B32_FLOAT", "InputSlot": 0,
         "AlignedByteOffset": 12, "InputSlotClass": "D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA",
         "InstanceDataStepRate": 0, "name": "normal"}]
    assert d["VertexBufferViews"] == [{"InputSlot": 0, "StrideInBytes": 24}]
    assert d["PrimitiveTopologyType"] == "D3D12_PRIMITIVE_TOPOLOGY_TYPE_TRIANGLE"
    assert d["PrimitiveTopology"] == "D3D_PRIMITIVE_TOPOLOGY_TRIANGLELIST"
    assert d["RasterizerState"]["CullMode"] == "D3D12_CULL_MODE_BACK"
    assert d["RasterizerState"]["FrontCounterClockwise"] is True
    assert d["DepthStencilState"] == {"DepthEnable": True, "DepthWriteMask": "D3D12_DEPTH_WRITE_MASK_ALL",
                                      "DepthFunc": "D3D12_COMPARISON_FUNC_LESS", "StencilEnable": False}
    assert d["RTVFormats"] == ["DXGI_FORMAT_R8G8B8A8_UNORM"] and d["DSVFormat"] == "DXGI_FORMAT_D32_FLOAT"
    assert set(d["shaders"]) == {"hlsl5", "hlsl6"}


def test_instanced_blended_textured_descriptor():
    b = toolchain.compile(str(ROOT / "tests" / "data" / "instanced.glsl"), targets=["hlsl6"])
    d = b.programs["instanced"].descriptors["d3d12"]
    _schema("pipeline.d3d12").validate(d)
    el = {e["name"]: e for e in d["InputLayout"]["pInputElementDescs"]}
    assert el["tint"] == {"SemanticName": "TEXCOORD", "SemanticIndex": 3, "Format": "DXGI_FORMAT_R8G8B8A8_UNORM",
                          "InputSlot": 1, "AlignedByteOffset": 12,
                          "InputSlotClass": "D3D12_INPUT_CLASSIFICATION_PER_INSTANCE_DATA",
                          "InstanceDataStepRate": 1, "name": "tint"}
    assert el["uv"]["AlignedByteOffset"] == 12 and el["uv"]["InputSlot"] == 0
    assert d["VertexBufferViews"] == [{"InputSlot": 0, "StrideInBytes": 20}, {"InputSlot": 1, "StrideInBytes": 16}]
    assert d["RasterizerState"]["FrontCounterClockwise"] is False  # front=cw
    assert d["BlendState"]["RenderTarget"] == [{
        "BlendEnable": True, "SrcBlend": "D3D12_BLEND_SRC_ALPHA", "DestBlend": "D3D12_BLEND_INV_SRC_ALPHA",
        "BlendOp": "D3D12_BLEND_OP_ADD", "SrcBlendAlpha": "D3D12_BLEND_ONE", "DestBlendAlpha": "D3D12_BLEND_INV_SRC_ALPHA",
        "BlendOpAlpha": "D3D12_BLEND_OP_ADD", "RenderTargetWriteMask": "D3D12_COLOR_WRITE_ENABLE_ALL"}]
    assert d["DepthStencilState"]["DepthWriteMask"] == "D3D12_DEPTH_WRITE_MASK_ZERO"
    assert d["DepthStencilState"]["DepthFunc"] == "D3D12_COMPARISON_FUNC_LESS_EQUAL"
    tables = [p for p in d["RootSignature"]["Parameters"]
              if p["ParameterType"] == "D3D12_ROOT_PARAMETER_TYPE_DESCRIPTOR_TABLE"]
    assert [p["DescriptorTable"]["DescriptorRanges"] for p in tables] == [
        [{"RangeType": "D3D12_DESCRIPTOR_RANGE_TYPE_SRV", "NumDescriptors": 1, "BaseShaderRegister": 0,
          "RegisterSpace": 0, "name": "tex", "OffsetInDescriptorsFromTableStart": 0}],
        [{"RangeType": "D3D12_DESCRIPTOR_RANGE_TYPE_SAMPLER", "NumDescriptors": 1, "BaseShaderRegister": 0,
          "RegisterSpace": 0, "name": "smp", "OffsetInDescriptorsFromTableStart": 0}]]
    assert all(p["ShaderVisibility"] == "D3D12_SHADER_VISIBILITY_PIXEL" for p in tables)


def test_schema_catches_wrong_enums(cube):
    d = cube.programs["cube"].descriptors["d3d12"]
    for mutate in (lambda x: x["RasterizerState"].__setitem__("CullMode", "D3D12_CULL_BACK"),
                   lambda x: x["InputLayout"]["pInputElementDescs"][0].__setitem__("Format", "DXGI_FORMAT_R32G32B32"),
                   lambda x: x.pop("RootSignature"),
                   lambda x: x["RootSignature"]["Parameters"][0].__setitem__("ParameterType", "CBV")):
        bad = json.loads(json.dumps(d))
        mutate(bad)
        with pytest.raises(jsonschema.ValidationError):
            _schema("pipeline.d3d12").validate(bad)


# --------------------------------------------------------------------------- the renderer's D3D12 rules
def test_entry_semantics_parse(cube):
    code = cube.programs["cube"].outputs["hlsl5"]["vertex"].code
    assert D.entry_semantics(code, "main") == {
        "in": {"position": "TEXCOORD0", "normal": "TEXCOORD1"},
        "out": {"v_normal": "TEXCOORD0", "v_world": "TEXCOORD1", "gl_Position": "SV_Position"}}
    assert D.entry_semantics("float4 main(float4 p : POSITION, uint i : SV_VertexID) : SV_Position { return p; }",
                             "main") == {"in": {"p": "POSITION", "i": "SV_VertexID"},
                                         "out": {"@entryPointOutput": "SV_Position"}}
    assert D.split_semantic("texcoord12") == ("TEXCOORD", 12) and D.split_semantic("COLOR") == ("COLOR", 0)
    with pytest.raises(ValueError, match="no entry point 'vs_main'"):
        D.entry_semantics(code, "vs_main")


# --------------------------------------------------------------------------- rendering
@pytest.mark.parametrize("scene", SCENES, ids=[p.name for p in SCENES])
def test_every_bundled_scene_renders_as_on_lavapipe(scene, tmp_path):
    src = SHADERS / (scene.name.split(".")[0] + ".glsl")
    report = validate(str(src), scene=str(scene), renderers=["lavapipe", "d3d12-lavapipe"],
                      targets=["spirv", "hlsl5", "hlsl6"], out_dir=str(tmp_path / "rep"))
    cells = {f"{c.renderer}/{c.target}" for c in report.cells}
    assert cells == {"lavapipe/spirv"} | HLSL_CELLS
    assert report.passed, [(c.name, c.status, c.reasons) for c in report.cells if c.status != "pass"]
    # Against lavapipe's image of the same frame directly, not only the consensus.
    ref = {c.frame: read_png(c.image) for c in report.cells if c.renderer == "lavapipe"}
    for c in report.cells:
        if c.renderer == "d3d12-lavapipe":
            img = read_png(c.image)
            m = compare(ref[c.frame], img)
            assert m.flip_mean < 0.04 and m.tolerant_fail_share <= 0.01, (c.name, m.to_dict())
            assert np.abs(img[..., :3].astype(int) - img[0, 0, :3]).max() > 8  # not an empty frame


def test_untouched_cube_passes_everywhere_with_hlsl_goldens(artifacts, tmp_path):
    report = validate(str(artifacts), golden_dir=str(GOLDEN), out_dir=str(tmp_path / "rep"))
    assert {f"{c.renderer}/{c.target}" for c in report.cells} == ALL_CELLS
    assert report.passed, [(c.name, c.reasons) for c in report.cells if c.status != "pass"]
    for c in report.cells:
        if c.renderer == "d3d12-lavapipe":
            assert c.golden_metrics["max_diff"] <= 1
            lv = read_png(str(GOLDEN / f"lavapipe-spirv-f{c.frame}.png"))
            assert compare(lv, read_png(c.image)).max_diff <= 1  # the golden matches lavapipe's


def _edit(path: Path, old: str, new: str, count: int = 1) -> None:
    text = path.read_text()
    assert text.count(old) >= count, (path, old)
    path.write_text(text.replace(old, new, count))


def _tamper_register(art):
    # The cube's cbuffer moved to b1: not in the root signature (D3D12 fails the pipeline).
    _edit(art / "cube.vert.hlsl5.hlsl", "register(b0)", "register(b1)")


def _tamper_semantic_index(art):
    p = art / "cube.vert.hlsl6.hlsl"
    _edit(p, "float3 position : TEXCOORD0;", "float3 position : TEXCOORD@;")
    _edit(p, "float3 normal : TEXCOORD1;", "float3 normal : TEXCOORD0;")
    _edit(p, "TEXCOORD@", "TEXCOORD1")


def _descriptor(art, mutate):
    p = art / "cube.pipeline.d3d12.json"
    d = json.loads(p.read_text())
    mutate(d)
    p.write_text(json.dumps(d))


def _tamper_offset(art):
    def mutate(d):
        el = d["InputLayout"]["pInputElementDescs"]
        assert el[1]["AlignedByteOffset"] == 12
        el[1]["AlignedByteOffset"] = 0
    _descriptor(art, mutate)


def _tamper_front_face(art):
    def mutate(d):
        assert d["RasterizerState"]["FrontCounterClockwise"] is True
        d["RasterizerState"]["FrontCounterClockwise"] = False
    _descriptor(art, mutate)


@pytest.mark.parametrize("tamper,affected,status", [
    (_tamper_register, {"d3d12-lavapipe/hlsl5"}, "error"),
    (_tamper_semantic_index, {"d3d12-lavapipe/hlsl6"}, "fail"),
    (_tamper_offset, HLSL_CELLS, "fail"),
    (_tamper_front_face, HLSL_CELLS, "fail"),
], ids=["wrong-register", "swapped-semantic-index", "aligned-byte-offset", "front-counter-clockwise"])
def test_tampered_hlsl_artifact_fails_exactly_its_cells(artifacts, tmp_path, tamper, affected, status):
    art = tmp_path / "art"
    shutil.copytree(artifacts, art)
    tamper(art)
    report = validate(str(art), golden_dir=str(GOLDEN), out_dir=str(tmp_path / "report"))
    failed = {f"{c.renderer}/{c.target}" for c in report.cells if c.status != "pass"}
    assert failed == affected, [(c.name, c.status, c.reasons) for c in report.cells if c.status != "pass"]
    for c in report.cells:
        if f"{c.renderer}/{c.target}" in affected:
            assert c.status == status, (c.name, c.status, c.reasons)
            if status == "fail":
                assert any(r.startswith("golden:") for r in c.reasons)
            else:
                assert any("register(b1, space0) is not declared by the root signature" in r for r in c.reasons)


def test_wrong_register_inside_the_root_signature_renders_wrong(tmp_path):
    """multi_block's vertex stage reads Transform (b0) and Animation (b1): swapping the two registers
    in the HLSL keeps both declared, so the pipeline builds and the image is wrong."""
    src = SHADERS / "multi_block.glsl"
    art = tmp_path / "art"
    compile_to_dir([str(src)], str(art), CompileOptions(targets=["spirv", "hlsl5", "hlsl6"]))
    p = art / "multi_block.vert.hlsl5.hlsl"
    text = p.read_text()
    assert "register(b0)" in text and "register(b1)" in text
    p.write_text(text.replace("register(b0)", "register(B)").replace("register(b1)", "register(b0)")
                 .replace("register(B)", "register(b1)"))
    report = validate(str(art), renderers=["lavapipe", "d3d12-lavapipe"], out_dir=str(tmp_path / "rep"))
    failed = {f"{c.renderer}/{c.target}" for c in report.cells if c.status != "pass"}
    assert failed == {"d3d12-lavapipe/hlsl5"}, [(c.name, c.status, c.reasons) for c in report.cells]
    assert all(c.status == "fail" for c in report.cells if c.target == "hlsl5")


def _drop_input_element(art):
    def mutate(d):
        d["InputLayout"]["pInputElementDescs"].pop(1)
    _descriptor(art, mutate)


@pytest.mark.parametrize("tamper,targets,message", [
    (lambda art: _edit(art / "cube.frag.hlsl5.hlsl", "float3 v_world : TEXCOORD1;",
                       "float3 v_world : TEXCOORD7;"),
     {"hlsl5"}, "pixel shader input 'v_world' (TEXCOORD7) is not written by the vertex shader"),
    (_drop_input_element, {"hlsl5", "hlsl6"},
     "vertex shader input 'normal' (TEXCOORD1) has no element in the input layout of pipeline.d3d12.json"),
    (lambda art: _edit(art / "cube.vert.hlsl6.hlsl", "vert_main();", "vert_main(;"),
     {"hlsl6"}, "glslang's HLSL front end rejected cube.vert.hlsl6.hlsl: "),
], ids=["pixel-input-not-written", "input-without-element", "hlsl-syntax"])
def test_d3d12_pipeline_errors_are_reported_per_cell(artifacts, tmp_path, tamper, targets, message):
    art = tmp_path / "art"
    shutil.copytree(artifacts, art)
    tamper(art)
    report = validate(str(art), renderers=["d3d12-lavapipe"], golden_dir=str(GOLDEN))
    report.cleanup()
    assert {c.target for c in report.cells if c.status != "pass"} == targets
    for c in report.cells:
        if c.target in targets:
            assert c.status == "error" and message in c.reasons[0], (c.name, c.reasons)


def test_every_corpus_program_gets_valid_hlsl_reflection_and_d3d12_descriptor():
    refl_schema, d3d_schema = _schema("reflection"), _schema("pipeline.d3d12")
    for src in sorted(SHADERS.glob("*.glsl")):
        bundle = toolchain.compile(str(src), targets=["hlsl5", "hlsl6"])
        refl_schema.validate(json.loads(json.dumps(bundle.reflection())))
        for name, prog in bundle.programs.items():
            assert sorted(prog.descriptors) == ["d3d12"], (src, name)
            d3d_schema.validate(prog.descriptors["d3d12"])
            assert prog.reflection["bindings"]["hlsl5"] == prog.reflection["bindings"]["hlsl6"]


PC_VERT = """#version 450
layout(location=0) in vec3 position;
layout(set=0, binding=0) uniform U { mat4 mvp; };
layout(push_constant) uniform PC { vec4 tint; float scale; } pc;
layout(location=0) out vec4 v_c;
void main() { v_c = pc.tint; gl_Position = mvp * vec4(position * pc.scale, 1.0); }
"""
PC_FRAG = """#version 450
layout(location=0) in vec4 v_c;
layout(location=0) out vec4 o;
layout(push_constant) uniform PC { vec4 tint; float scale; } pc;
void main() { o = v_c * pc.scale; }
"""
PC_SCENE = """resolution = [64, 64]
clear = [1.0, 1.0, 0.8, 1.0]
[mesh]
primitive = "cube"
[camera]
eye = [2.0, 2.0, 3.0]
target = [0.0, 0.0, 0.0]
[uniforms]
"U.mvp" = "$mvp"
"PC.tint" = [0.2, 0.6, 0.9, 1.0]
"PC.scale" = 0.8
"""


def test_push_constants_are_root_constants_and_render(tmp_path):
    (tmp_path / "p.vert").write_text(PC_VERT)
    (tmp_path / "p.frag").write_text(PC_FRAG)
    (tmp_path / "p.scene.toml").write_text(PC_SCENE)
    r = prism("compile", "p.vert", "p.frag", "--targets", "spirv,hlsl5,hlsl6", "-o", "art", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    prog = json.loads((tmp_path / "art" / "reflection.json").read_text())["programs"]
    (name, refl), = prog.items()
    assert refl["bindings"]["hlsl5"]["PC"] == {"register": "b1", "space": 0, "root_constants": True}
    code = (tmp_path / "art" / f"{name}.vert.hlsl6.hlsl").read_text()
    assert "cbuffer PC : register(b1, space0)" in code and "cbuffer U : register(b0, space0)" in code
    d = json.loads((tmp_path / "art" / f"{name}.pipeline.d3d12.json").read_text())
    assert {"ParameterType": "D3D12_ROOT_PARAMETER_TYPE_32BIT_CONSTANTS",
            "Constants": {"ShaderRegister": 1, "RegisterSpace": 0, "Num32BitValues": 5},
            "ShaderVisibility": "D3D12_SHADER_VISIBILITY_ALL", "name": "PC"} in d["RootSignature"]["Parameters"]
    report = validate(str(tmp_path / "art"), scene=str(tmp_path / "p.scene.toml"),
                      renderers=["lavapipe", "d3d12-lavapipe"], out_dir=str(tmp_path / "rep"))
    assert report.passed and len(report.cells) == 3, [(c.name, c.status, c.reasons) for c in report.cells]
    lv = next(read_png(c.image) for c in report.cells if c.renderer == "lavapipe")
    for c in report.cells:
        assert compare(lv, read_png(c.image)).max_diff <= 1


def test_glslang_rejecting_the_emitted_hlsl_is_a_located_error(monkeypatch, tmp_path):
    """The emitter's own check: glslang's HLSL front end re-parses every output (here made to reject it)."""
    from toolchain.back import spirv_cross_hlsl as H
    from toolchain.errors import PrismError

    real = H.native()

    class Rejecting:
        def __getattr__(self, name):
            if name == "hlsl_to_spirv":
                def reject(*_a, **_k):
                    raise real.NativeError("ERROR: 0:7:3: 'foo' : undeclared identifier\nERROR: 1 compilation errors.")
                return reject
            return getattr(real, name)

    monkeypatch.setattr(H, "native", lambda: Rejecting())
    with pytest.raises(PrismError) as e:
        toolchain.compile(str(CUBE), targets=["hlsl5"])
    msg = str(e.value)
    assert re.search(r"cube\.glsl:\d+:1: error: target hlsl5 \(vertex\): glslang's HLSL front end rejected the "
                     r"emitted hlsl5 vertex code: 7:3: 'foo' : undeclared identifier", msg), msg
    assert H.first_error("no error lines\n") == "no error lines"
