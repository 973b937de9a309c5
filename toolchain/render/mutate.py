"""Descriptor and reflection mutation testing (`prism validate --mutate`): is every render-affecting
field that Prism emits proven to matter by a scene?

For each program (a shader with a scene): compile once, then change one field of one emitted artifact
at a time — a pipeline descriptor (`PROGRAM.pipeline.API.json`) or the shared `reflection.json` —
and draw the mutant on a renderer that consumes it. A mutant is *detected* when validation of that
cell would fail: the renderer refuses or crashes, the image breaks the scene's `[[expect]]`, or it
differs from the cell's golden (from the unmutated image where there is no golden) beyond the
golden tier's threshold. The mutation score is detected ÷ run; a survivor names a field no scene
exercises. What counts as render-affecting is listed in docs/validation.md (`FIELDS` below).

One renderer per API draws the mutants (the first registered renderer with a target of that API;
reflection mutants go to the first renderer of all): a detected mutant fails validation on at least
that cell, which is what the score claims.
"""
from __future__ import annotations

import copy
import json
import os
import shutil
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from prism_runtime import read_manifest

# ---- what is mutated -----------------------------------------------------------------------------

# A format mutant reads the same bytes as another type (float32 data as half floats): more or fewer
# float components alone can be invisible (a quad's z is 0, an alpha is 1, extra components are unread).
_VK_FORMAT_OTHER = {"VK_FORMAT_R32_SFLOAT": "VK_FORMAT_R16G16_SFLOAT",
                    "VK_FORMAT_R32G32_SFLOAT": "VK_FORMAT_R16G16B16A16_SFLOAT",
                    "VK_FORMAT_R32G32B32_SFLOAT": "VK_FORMAT_R16G16B16A16_SFLOAT",
                    "VK_FORMAT_R32G32B32A32_SFLOAT": "VK_FORMAT_R16G16B16A16_SFLOAT"}
_WGPU_FORMAT_OTHER = {"float32": "float16x2", "float32x2": "float16x4", "float32x3": "float16x4",
                      "float32x4": "float16x4"}
_GL_TYPE_OTHER = {"GL_FLOAT": "GL_HALF_FLOAT"}


@dataclass
class Mutant:
    """One changed field of one artifact file."""

    file: str              # relative to the artifact directory
    api: str               # vulkan | webgpu | gl | metal | ... | reflection
    path: tuple            # JSON path to the field
    old: object
    new: object
    renderer: str = ""
    target: str = ""
    detected: bool | None = None
    why: str = ""

    @property
    def field(self) -> str:
        """The field's path with indices folded ("vertexInputState.attributes.*.offset")."""
        paths = self.path if self.path and isinstance(self.path[0], tuple) else [self.path]
        return "+".join(".".join("*" if isinstance(p, int) else str(p) for p in path) for path in paths)

    @property
    def name(self) -> str:
        paths = self.path if self.path and isinstance(self.path[0], tuple) else [self.path]
        where = "+".join(".".join(str(p) for p in path) for path in paths)
        return f"{self.file}:{where} {self.old!r} -> {self.new!r}"


def _get(d, path):
    for p in path:
        d = d[p]
    return d


def _set(d, path, value):
    for p in path[:-1]:
        if isinstance(d, dict) and p not in d:
            d[p] = {}
        d = d[p]
    d[path[-1]] = value


def _vulkan(d: dict):
    vis = d.get("vertexInputState", {})
    for i, b in enumerate(vis.get("bindings", [])):
        yield ("vertexInputState", "bindings", i, "stride"), b["stride"] + 4
        yield ("vertexInputState", "bindings", i, "inputRate"), (
            "VK_VERTEX_INPUT_RATE_INSTANCE" if b["inputRate"].endswith("VERTEX") else "VK_VERTEX_INPUT_RATE_VERTEX")
    attrs = vis.get("attributes", [])
    for i, a in enumerate(attrs):
        yield ("vertexInputState", "attributes", i, "offset"), a["offset"] + 4
        if a["format"] in _VK_FORMAT_OTHER:
            yield ("vertexInputState", "attributes", i, "format"), _VK_FORMAT_OTHER[a["format"]]
        if len(attrs) > 1:
            yield ("vertexInputState", "attributes", i, "location"), attrs[(i + 1) % len(attrs)]["location"]
    yield ("inputAssemblyState", "topology"), "VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP"
    rs = d["rasterizationState"]
    yield ("rasterizationState", "cullMode"), "VK_CULL_MODE_FRONT_BIT" if rs["cullMode"] != "VK_CULL_MODE_FRONT_BIT" \
        else "VK_CULL_MODE_BACK_BIT"
    yield ("rasterizationState", "frontFace"), "VK_FRONT_FACE_CLOCKWISE" if rs["frontFace"].endswith("COUNTER_CLOCKWISE") \
        else "VK_FRONT_FACE_COUNTER_CLOCKWISE"
    ds = d.get("depthStencilState", {})
    if ds.get("depthTestEnable"):
        yield ("depthStencilState", "depthTestEnable"), False
        yield ("depthStencilState", "depthCompareOp"), "VK_COMPARE_OP_ALWAYS" \
            if ds["depthCompareOp"] != "VK_COMPARE_OP_ALWAYS" else "VK_COMPARE_OP_LESS"
        yield ("depthStencilState", "depthWriteEnable"), not ds.get("depthWriteEnable")
    for i, t in enumerate(d.get("colorBlendState", {}).get("attachments", [])):
        base = ("colorBlendState", "attachments", i)
        if not t.get("blendEnable"):
            yield [base + ("blendEnable",), base + ("srcColorBlendFactor",), base + ("dstColorBlendFactor",),
                   base + ("colorBlendOp",)], [True, "VK_BLEND_FACTOR_ONE", "VK_BLEND_FACTOR_ONE", "VK_BLEND_OP_ADD"]
        else:
            yield base + ("blendEnable",), False
            yield base + ("srcColorBlendFactor",), "VK_BLEND_FACTOR_ONE" \
                if t["srcColorBlendFactor"] != "VK_BLEND_FACTOR_ONE" else "VK_BLEND_FACTOR_ZERO"
            yield base + ("dstColorBlendFactor",), "VK_BLEND_FACTOR_ONE" \
                if t["dstColorBlendFactor"] != "VK_BLEND_FACTOR_ONE" else "VK_BLEND_FACTOR_ZERO"
            yield base + ("colorBlendOp",), "VK_BLEND_OP_REVERSE_SUBTRACT"
        yield base + ("colorWriteMask",), [m for m in t.get("colorWriteMask", []) if not m.endswith("R_BIT")]
    for s, layout in enumerate(d.get("descriptorSetLayouts", [])):
        bs = layout.get("bindings", [])
        for j, b in enumerate(bs):
            other = bs[(j + 1) % len(bs)]["binding"] if len(bs) > 1 else b["binding"] + 1
            yield ("descriptorSetLayouts", s, "bindings", j, "binding"), other


def _webgpu(d: dict):
    for i, b in enumerate(d.get("vertex", {}).get("buffers", [])):
        base = ("vertex", "buffers", i)
        yield base + ("arrayStride",), b["arrayStride"] + 4
        yield base + ("stepMode",), "vertex" if b.get("stepMode") == "instance" else "instance"
        attrs = b["attributes"]
        for j, a in enumerate(attrs):
            yield base + ("attributes", j, "offset"), a["offset"] + 4
            if a["format"] in _WGPU_FORMAT_OTHER:
                yield base + ("attributes", j, "format"), _WGPU_FORMAT_OTHER[a["format"]]
            if len(attrs) > 1:
                yield base + ("attributes", j, "shaderLocation"), attrs[(j + 1) % len(attrs)]["shaderLocation"]
    prim = d.get("primitive", {})
    yield ("primitive", "topology"), "triangle-strip" if prim.get("topology", "triangle-list") == "triangle-list" \
        else "triangle-list"
    yield ("primitive", "cullMode"), "front" if prim.get("cullMode", "none") != "front" else "back"
    yield ("primitive", "frontFace"), "cw" if prim.get("frontFace", "ccw") == "ccw" else "ccw"
    ds = d.get("depthStencil")
    if ds:
        yield ("depthStencil", "depthCompare"), "always" if ds.get("depthCompare", "always") != "always" else "less"
        yield ("depthStencil", "depthWriteEnabled"), not ds.get("depthWriteEnabled", False)
    for i, t in enumerate(d.get("fragment", {}).get("targets", [])):
        base = ("fragment", "targets", i)
        if t.get("blend"):
            c = t["blend"].get("color", {})
            yield base + ("blend",), None
            yield base + ("blend", "color", "srcFactor"), "one" if c.get("srcFactor", "one") != "one" else "zero"
            yield base + ("blend", "color", "dstFactor"), "one" if c.get("dstFactor", "zero") != "one" else "zero"
            yield base + ("blend", "color", "operation"), "reverse-subtract"
        else:
            yield base + ("blend",), {"color": {"srcFactor": "one", "dstFactor": "one"}, "alpha": {}}
        yield base + ("writeMask",), 0xE  # no red
    for g, layout in enumerate(d.get("bindGroupLayouts", [])):
        es = layout.get("entries", [])
        for j, e in enumerate(es):
            other = es[(j + 1) % len(es)]["binding"] if len(es) > 1 else e["binding"] + 1
            yield ("bindGroupLayouts", g, "entries", j, "binding"), other


def _gl(d: dict):
    # GL hosts bind attributes by name and choose uniform-block bindings and texture units themselves
    # (the renderer applies the descriptor's numbers consistently), so locations, block bindings and
    # units are not mutated; a buffer's stride and divisor are, for all of its attributes at once.
    attrs = d.get("attributes", [])
    for i, a in enumerate(attrs):
        yield ("attributes", i, "offset"), a["offset"] + 4
        if a.get("type") in _GL_TYPE_OTHER:
            yield ("attributes", i, "type"), _GL_TYPE_OTHER[a["type"]]
    for b in sorted({a["buffer"] for a in attrs}):
        idx = [i for i, a in enumerate(attrs) if a["buffer"] == b]
        yield [("attributes", i, "stride") for i in idx], [attrs[i]["stride"] + 4 for i in idx]
        yield [("attributes", i, "divisor") for i in idx], [0 if attrs[i].get("divisor") else 1 for i in idx]
    yield ("mode",), "GL_TRIANGLE_STRIP" if d.get("mode") == "GL_TRIANGLES" else "GL_TRIANGLES"
    st = d.get("state", {})
    yield ("state", "GL_CULL_FACE"), not st.get("GL_CULL_FACE")
    if st.get("GL_CULL_FACE"):
        yield ("state", "glCullFace"), "GL_FRONT" if st.get("glCullFace", "GL_BACK") == "GL_BACK" else "GL_BACK"
    yield ("state", "glFrontFace"), "GL_CW" if st.get("glFrontFace", "GL_CCW") == "GL_CCW" else "GL_CCW"
    if st.get("GL_DEPTH_TEST"):
        yield ("state", "GL_DEPTH_TEST"), False
        yield ("state", "glDepthFunc"), "GL_ALWAYS" if st.get("glDepthFunc") != "GL_ALWAYS" else "GL_LESS"
        yield ("state", "glDepthMask"), not st.get("glDepthMask", True)
    if st.get("GL_BLEND"):
        yield ("state", "GL_BLEND"), False
        fn = st["glBlendFuncSeparate"]
        yield ("state", "glBlendFuncSeparate", 0), "GL_ONE" if fn[0] != "GL_ONE" else "GL_ZERO"
        yield ("state", "glBlendFuncSeparate", 1), "GL_ONE" if fn[1] != "GL_ONE" else "GL_ZERO"
        yield ("state", "glBlendEquationSeparate", 0), "GL_FUNC_REVERSE_SUBTRACT"
    else:  # an opaque program blended additively
        yield [("state", "GL_BLEND"), ("state", "glBlendEquationSeparate"), ("state", "glBlendFuncSeparate")], \
            [True, ["GL_FUNC_ADD", "GL_FUNC_ADD"], ["GL_ONE", "GL_ONE", "GL_ONE", "GL_ONE"]]


def _reflection(d: dict, program: str):
    prog = d["programs"][program]
    base = ("programs", program)
    for i, b in enumerate(prog.get("uniform_blocks", [])):
        for j, m in enumerate(b.get("members", [])):
            yield base + ("uniform_blocks", i, "members", j, "offset"), m["offset"] + 4
    for i, s in enumerate(prog.get("samplers", [])):
        yield base + ("samplers", i, "sampler_type"), "nonfiltering" if s.get("sampler_type") != "nonfiltering" \
            else "filtering"


_MTL_FORMAT_OTHER = {"MTLVertexFormatFloat": "MTLVertexFormatHalf2", "MTLVertexFormatFloat2": "MTLVertexFormatHalf4",
                     "MTLVertexFormatFloat3": "MTLVertexFormatHalf4", "MTLVertexFormatFloat4": "MTLVertexFormatHalf4"}
_DXGI_FORMAT_OTHER = {"DXGI_FORMAT_R32_FLOAT": "DXGI_FORMAT_R16G16_FLOAT",
                      "DXGI_FORMAT_R32G32_FLOAT": "DXGI_FORMAT_R16G16B16A16_FLOAT",
                      "DXGI_FORMAT_R32G32B32_FLOAT": "DXGI_FORMAT_R16G16B16A16_FLOAT",
                      "DXGI_FORMAT_R32G32B32A32_FLOAT": "DXGI_FORMAT_R16G16B16A16_FLOAT"}


def _metal(d: dict):
    vd = d.get("vertexDescriptor", {})
    for i, a in enumerate(vd.get("attributes", [])):
        yield ("vertexDescriptor", "attributes", i, "offset"), a["offset"] + 4
        if a["format"] in _MTL_FORMAT_OTHER:
            yield ("vertexDescriptor", "attributes", i, "format"), _MTL_FORMAT_OTHER[a["format"]]
    layouts = vd.get("layouts", [])
    for i, lay in enumerate(layouts):
        yield ("vertexDescriptor", "layouts", i, "stride"), lay["stride"] + 4
        yield ("vertexDescriptor", "layouts", i, "stepFunction"), "MTLVertexStepFunctionPerVertex" \
            if lay.get("stepFunction") == "MTLVertexStepFunctionPerInstance" else "MTLVertexStepFunctionPerInstance"
    yield ("primitiveType",), "MTLPrimitiveTypeTriangleStrip" if d.get("primitiveType") == "MTLPrimitiveTypeTriangle" \
        else "MTLPrimitiveTypeTriangle"
    yield ("cullMode",), "MTLCullModeFront" if d.get("cullMode", "MTLCullModeNone") != "MTLCullModeFront" else "MTLCullModeBack"
    yield ("frontFacingWinding",), "MTLWindingClockwise" if d.get("frontFacingWinding", "MTLWindingClockwise") \
        != "MTLWindingClockwise" else "MTLWindingCounterClockwise"
    ds = d.get("depthStencil")
    if ds:
        yield ("depthStencil", "depthCompareFunction"), "MTLCompareFunctionAlways" \
            if ds.get("depthCompareFunction") != "MTLCompareFunctionAlways" else "MTLCompareFunctionLess"
        yield ("depthStencil", "depthWriteEnabled"), not ds.get("depthWriteEnabled", False)
    for i, c in enumerate(d.get("colorAttachments", [])):
        base = ("colorAttachments", i)
        if c.get("blendingEnabled"):
            yield base + ("blendingEnabled",), False
            yield base + ("sourceRGBBlendFactor",), "MTLBlendFactorOne" \
                if c.get("sourceRGBBlendFactor") != "MTLBlendFactorOne" else "MTLBlendFactorZero"
            yield base + ("destinationRGBBlendFactor",), "MTLBlendFactorOne" \
                if c.get("destinationRGBBlendFactor") != "MTLBlendFactorOne" else "MTLBlendFactorZero"
        else:
            yield [base + ("blendingEnabled",), base + ("sourceRGBBlendFactor",), base + ("destinationRGBBlendFactor",)], \
                [True, "MTLBlendFactorOne", "MTLBlendFactorOne"]
    for stage, args in d.get("arguments", {}).items():
        bufs = args.get("buffers", [])
        for i, b in enumerate(bufs):
            yield ("arguments", stage, "buffers", i, "index"), bufs[(i + 1) % len(bufs)]["index"] if len(bufs) > 1 \
                else b["index"] + 1


def _d3d12(d: dict):
    els = d.get("InputLayout", {}).get("pInputElementDescs", [])
    for i, e in enumerate(els):
        base = ("InputLayout", "pInputElementDescs", i)
        yield base + ("AlignedByteOffset",), e["AlignedByteOffset"] + 4
        if e["Format"] in _DXGI_FORMAT_OTHER:
            yield base + ("Format",), _DXGI_FORMAT_OTHER[e["Format"]]
        if len(els) > 1:
            yield base + ("SemanticIndex",), els[(i + 1) % len(els)]["SemanticIndex"]
    slots = sorted({e["InputSlot"] for e in els})
    for slot in slots:
        idx = [i for i, e in enumerate(els) if e["InputSlot"] == slot]
        inst = els[idx[0]]["InputSlotClass"].endswith("PER_INSTANCE_DATA")
        yield [("InputLayout", "pInputElementDescs", i, k) for i in idx for k in ("InputSlotClass", "InstanceDataStepRate")], \
            [v for _ in idx for v in (("D3D12_INPUT_CLASSIFICATION_PER_VERTEX_DATA", 0) if inst else
                                       ("D3D12_INPUT_CLASSIFICATION_PER_INSTANCE_DATA", 1))]
    for i, v in enumerate(d.get("VertexBufferViews", [])):
        yield ("VertexBufferViews", i, "StrideInBytes"), v["StrideInBytes"] + 4
    yield ("PrimitiveTopology",), "D3D_PRIMITIVE_TOPOLOGY_TRIANGLESTRIP" \
        if d.get("PrimitiveTopology") == "D3D_PRIMITIVE_TOPOLOGY_TRIANGLELIST" else "D3D_PRIMITIVE_TOPOLOGY_TRIANGLELIST"
    rs = d.get("RasterizerState", {})
    yield ("RasterizerState", "CullMode"), "D3D12_CULL_MODE_FRONT" if rs.get("CullMode") != "D3D12_CULL_MODE_FRONT" \
        else "D3D12_CULL_MODE_BACK"
    yield ("RasterizerState", "FrontCounterClockwise"), not rs.get("FrontCounterClockwise", False)
    ds = d.get("DepthStencilState", {})
    if ds.get("DepthEnable"):
        yield ("DepthStencilState", "DepthEnable"), False
        yield ("DepthStencilState", "DepthFunc"), "D3D12_COMPARISON_FUNC_ALWAYS" \
            if ds.get("DepthFunc") != "D3D12_COMPARISON_FUNC_ALWAYS" else "D3D12_COMPARISON_FUNC_LESS"
        yield ("DepthStencilState", "DepthWriteMask"), "D3D12_DEPTH_WRITE_MASK_ZERO" \
            if ds.get("DepthWriteMask") != "D3D12_DEPTH_WRITE_MASK_ZERO" else "D3D12_DEPTH_WRITE_MASK_ALL"
    for i, t in enumerate(d.get("BlendState", {}).get("RenderTarget", [])):
        base = ("BlendState", "RenderTarget", i)
        if t.get("BlendEnable"):
            yield base + ("BlendEnable",), False
            yield base + ("SrcBlend",), "D3D12_BLEND_ONE" if t.get("SrcBlend") != "D3D12_BLEND_ONE" else "D3D12_BLEND_ZERO"
            yield base + ("DestBlend",), "D3D12_BLEND_ONE" if t.get("DestBlend") != "D3D12_BLEND_ONE" else "D3D12_BLEND_ZERO"
            yield base + ("BlendOp",), "D3D12_BLEND_OP_REV_SUBTRACT"
        else:
            yield [base + ("BlendEnable",), base + ("SrcBlend",), base + ("DestBlend",), base + ("BlendOp",)], \
                [True, "D3D12_BLEND_ONE", "D3D12_BLEND_ONE", "D3D12_BLEND_OP_ADD"]
    params = d.get("RootSignature", {}).get("Parameters", [])
    for i, prm in enumerate(params):
        if "Descriptor" in prm:
            yield ("RootSignature", "Parameters", i, "Descriptor", "ShaderRegister"), prm["Descriptor"]["ShaderRegister"] + 1


FIELDS = {"vulkan": _vulkan, "webgpu": _webgpu, "gl": _gl, "metal": _metal, "d3d12": _d3d12}
"""API -> the generator of its render-affecting mutations (documented in docs/validation.md)."""


def mutants(art: Path, program: str) -> list[Mutant]:
    """Every mutant of one compiled program (an artifact directory from `prism compile`)."""
    manifest = read_manifest(art)
    out = []
    for api, rel in sorted(manifest["programs"][program].get("descriptors", {}).items()):
        gen = FIELDS.get(api)
        if gen is None:
            continue
        d = json.loads((art / rel).read_text())
        for path, new in gen(d):
            paths = path if isinstance(path, list) else [path]
            news = new if isinstance(path, list) else [new]
            olds = []
            for p in paths:
                try:
                    olds.append(_get(d, p))
                except (KeyError, IndexError, TypeError):
                    olds.append(None)  # a default the descriptor leaves out
            if olds != news:
                out.append(Mutant(rel, api, tuple(tuple(p) for p in paths), olds, news) if isinstance(path, list)
                           else Mutant(rel, api, tuple(path), olds[0], new))
    refl = json.loads((art / "reflection.json").read_text())
    for path, new in _reflection(refl, program):
        out.append(Mutant("reflection.json", "reflection", tuple(path), _get(refl, path), new))
    return out


def _materialise(art: Path, m: Mutant, dest: Path) -> None:
    """A copy of `art` (hard links) with one file replaced by the mutated JSON."""
    shutil.copytree(art, dest, copy_function=os.link)
    target = dest / m.file
    d = json.loads(target.read_text())
    d = copy.deepcopy(d)
    changes = zip(m.path, m.new) if m.path and isinstance(m.path[0], tuple) else [(m.path, m.new)]
    for path, new in changes:
        if new is None:
            _get(d, path[:-1]).pop(path[-1], None)
        else:
            _set(d, path, new)
    target.unlink()  # never write through a hard link into the original
    target.write_text(json.dumps(d))


# ---- running -------------------------------------------------------------------------------------

@dataclass
class ProgramResult:
    source: str
    program: str
    mutants: list[Mutant] = field(default_factory=list)
    error: str = ""
    seconds: float = 0.0

    @property
    def detected(self) -> int:
        return sum(1 for m in self.mutants if m.detected)


def _representatives(compiled: set[str], renderers: list[str] | None) -> dict[str, tuple[str, str]]:
    """API -> (renderer, target) that draws that API's mutants; "reflection" -> the first of all."""
    from . import registry

    out: dict[str, tuple[str, str]] = {}
    for r, info in registry.renderers().items():
        if renderers and r not in renderers:
            continue
        for t in info.targets:
            if t in compiled:
                out.setdefault(registry.api(t), (r, t))
                out.setdefault("reflection", (r, t))
    return out


def mutate_program(source: str, work: Path, *, renderers: list[str] | None = None,
                   timeout: float = 20.0, log=None) -> ProgramResult:
    """Compile `source`, draw its baseline and every mutant; returns the per-mutant verdicts."""
    from ..build_one import compile_to_dir
    from ..options import CompileOptions
    from . import judge
    from .compare import read_png
    from .runner import run_renderer
    from .scene import load_scene
    from .validate import _scene_path, default_golden_dir

    t0 = time.perf_counter()
    art = work / "artifacts"
    compile_to_dir([source], str(art), CompileOptions(), isolate=True)
    manifest = read_manifest(art)
    scene_file = _scene_path(None, manifest, source)
    sc = load_scene(scene_file)
    program = sc.program or next(iter(manifest["programs"]))
    res = ProgramResult(source, program)
    reps = _representatives(set(manifest["programs"][program]["targets"]), renderers)
    golden = default_golden_dir(manifest, program)
    res.mutants = [m for m in mutants(art, program) if m.api in reps]
    for m in res.mutants:
        m.renderer, m.target = reps[m.api]
    # one worker per renderer: the baseline first, then every mutant it draws
    by_renderer: dict[str, list] = {}
    for api, (r, t) in reps.items():
        by_renderer.setdefault(r, [])
    compare = judge.Comparer()
    for r in by_renderer:
        targets = sorted({t for (rr, t) in reps.values() if rr == r})
        items = [("baseline", t, art) for t in targets]
        for k, m in enumerate(res.mutants):
            if m.renderer == r:
                dest = work / "mutants" / f"{k:04d}"
                _materialise(art, m, dest)
                items.append((k, m.target, dest))
        reqs = [{"op": "draw", "artifacts": str(a), "program": program, "target": t, "scene": scene_file,
                 "frames": list(sc.frames), "out_dir": str(work / "images" / str(key))} for key, t, a in items]
        out = run_renderer(r, {"op": "batch", "requests": reqs}, timeout=timeout * len(reqs))
        if out.get("status") == "ok":
            results = out["results"]
        else:  # a mutant crashed the driver and took the batch with it: one process per request then
            results = [run_renderer(r, req, timeout=timeout) for req in reqs]
        baseline: dict[str, list] = {}
        for (key, t, _a), one in zip(items, results):
            if key == "baseline":
                if one.get("status") != "ok":
                    raise RuntimeError(f"{r}/{t} cannot draw the unmutated program: "
                                       f"{one.get('message', one.get('status'))}")
                baseline[t] = [read_png(p) for p in one["images"]]
                continue
            m = res.mutants[key]
            m.detected, m.why = _verdict(one, baseline[t], golden, r, t, sc.expect, compare)
            if log:
                log(f"{'detected' if m.detected else 'SURVIVED'}  {m.name}  [{r}/{t}] {m.why}")
    shutil.rmtree(work / "mutants", ignore_errors=True)
    res.seconds = time.perf_counter() - t0
    return res


def _verdict(one: dict, baseline: list, golden: Path, r: str, t: str, expect, compare) -> tuple[bool, str]:
    from . import judge
    from .compare import judge as within, read_png

    if one.get("status") != "ok":
        return True, f"the renderer refuses it ({one.get('status')}: {str(one.get('message', ''))[:120]})"
    images = [read_png(p) for p in one["images"]]
    broken = judge.content(expect, images)
    if broken:
        return True, next(iter(broken.values()))[0]
    for i, img in enumerate(images):
        g = golden / f"{r}-{t}-f{i}.png"
        ref = read_png(str(g)) if g.exists() else baseline[i]
        if ref.shape != img.shape:
            return True, f"frame {i}: image size changed"
        ok, why = within(compare(ref, img, flip=False), judge.thresholds(t, "golden"))
        if not ok:
            return True, f"frame {i} vs {'golden' if g.exists() else 'unmutated image'}: {why[0]}"
    return False, "the image is unchanged"


def sources_in(paths: list[str]) -> list[str]:
    """Shader sources with a scene beside them: files as given, directories searched (not recursively)."""
    out = []
    for p in map(Path, paths):
        if p.is_dir():
            out += [str(f) for f in sorted(p.iterdir()) if f.is_file() and not f.name.endswith(".scene.toml")
                    and f.with_suffix(".scene.toml").exists()]
        else:
            out.append(str(p))
    return out


def run(paths: list[str], *, renderers: list[str] | None = None, log=None) -> list[ProgramResult]:
    """Mutation testing over shaders (files or directories); one result per program drawn."""
    results = []
    with tempfile.TemporaryDirectory(prefix="prism-mutate-") as tmp:
        for k, src in enumerate(sources_in(paths)):
            work = Path(tmp) / str(k)
            work.mkdir()
            try:
                results.append(mutate_program(src, work, renderers=renderers, log=log))
            except Exception as exc:  # noqa: BLE001 - reported per program, the others go on
                from ..errors import PrismError
                msg = str(exc) if isinstance(exc, (PrismError, RuntimeError)) else f"{type(exc).__name__}: {exc}"
                results.append(ProgramResult(src, "", error=msg))
    return results


def field_coverage(results: list[ProgramResult]) -> dict[str, bool]:
    """"API field" -> whether some program's scene detects a mutant of it."""
    out: dict[str, bool] = {}
    for r in results:
        for m in r.mutants:
            key = f"{m.api} {m.field}"
            out[key] = out.get(key, False) or bool(m.detected)
    return dict(sorted(out.items()))


def format_report(results: list[ProgramResult]) -> str:
    lines = [f"{'program':<40} {'mutants':>7} {'detected':>8} {'score':>7} {'seconds':>8}"]
    for r in results:
        name = f"{Path(r.source).name}:{r.program}" if r.program else Path(r.source).name
        if r.error:
            lines.append(f"{name:<40} error: {r.error}")
            continue
        score = r.detected / len(r.mutants) if r.mutants else 1.0
        lines.append(f"{name:<40} {len(r.mutants):>7} {r.detected:>8} {score:>7.1%} {r.seconds:>8.1f}")
        for m in r.mutants:
            if not m.detected:
                lines.append(f"    survived: {m.name} [{m.renderer}/{m.target}]")
    n = sum(len(r.mutants) for r in results)
    d = sum(r.detected for r in results)
    cov = field_coverage(results)
    unproven = [k for k, ok in cov.items() if not ok]
    lines.append(f"mutation score {d}/{n} = {d / n if n else 1:.1%} over {len(results)} program(s), "
                 f"{sum(r.seconds for r in results):.1f} s")
    lines.append(f"field coverage {len(cov) - len(unproven)}/{len(cov)} = "
                 f"{(len(cov) - len(unproven)) / len(cov) if cov else 1:.1%} of the render-affecting fields are "
                 f"proven by some scene" + (f"; unproven: {', '.join(unproven)}" if unproven else ""))
    return "\n".join(lines)
