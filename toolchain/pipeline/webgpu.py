"""pipeline.webgpu.json: a GPURenderPipelineDescriptor (WebGPU spec member names, camelCase),
with `layout` and the shader `module`s left null for the host, plus the explicit
`bindGroupLayouts` (one GPUBindGroupLayoutDescriptor per group index) and one extension member,
`prism`, naming attributes, resources and shader files (WebIDL ignores unknown members; the host
helpers strip it). Members equal to the spec's defaults are not restated."""
from __future__ import annotations

from ._common import EmitContext, sorted_stages

API = "webgpu"
TARGETS = ("wgsl", "wgsl-wgpu")

TOPOLOGY = {"triangle_list": "triangle-list", "triangle_strip": "triangle-strip", "line_list": "line-list",
            "line_strip": "line-strip", "point_list": "point-list"}
COMPARE = {"never": "never", "less": "less", "equal": "equal", "less_equal": "less-equal",
           "greater": "greater", "not_equal": "not-equal", "greater_equal": "greater-equal", "always": "always"}
SAMPLE_TYPE = {"float": "float", "unfilterable_float": "unfilterable-float", "sint": "sint", "uint": "uint",
               "depth": "depth"}
SAMPLER_TYPE = {"filtering": "filtering", "nonfiltering": "non-filtering", "comparison": "comparison"}
BLEND_DEFAULT = {"operation": "add", "srcFactor": "one", "dstFactor": "zero"}
PRIMITIVE_DEFAULT = {"topology": "triangle-list", "cullMode": "none", "frontFace": "ccw"}


def view_dimension(r: dict) -> str:
    dim = r.get("dim", "2d")
    if r.get("arrayed"):
        return {"2d": "2d-array", "cube": "cube-array"}.get(dim, dim)
    return dim


def _component(c: tuple[str, str, str]) -> dict:
    full = {"operation": c[2], "srcFactor": c[0], "dstFactor": c[1]}
    return {k: v for k, v in full.items() if BLEND_DEFAULT[k] != v}


def _layout_entry(kind: str, r: dict) -> dict:
    if kind == "uniform_blocks":
        return {"buffer": {}}  # type "uniform" is the default
    if kind == "storage_buffers":
        return {"buffer": {"type": "read-only-storage" if r.get("readonly") else "storage"}}
    if kind == "textures":
        full = {"sampleType": SAMPLE_TYPE.get(r.get("sample_type", "float"), "float"),
                "viewDimension": view_dimension(r), "multisampled": bool(r.get("multisampled"))}
        return {"texture": {k: v for k, v in full.items()
                            if v != {"sampleType": "float", "viewDimension": "2d", "multisampled": False}[k]}}
    if kind == "samplers":
        t = SAMPLER_TYPE.get(r.get("sampler_type", "filtering"), "filtering")
        return {"sampler": {} if t == "filtering" else {"type": t}}
    tex = {"access": "read-write" if not r.get("readonly") else "read-only", "format": r.get("format", "rgba8unorm")}
    if view_dimension(r) != "2d":
        tex["viewDimension"] = view_dimension(r)
    return {"storageTexture": tex}


def emit(ctx: EmitContext) -> dict:
    st = ctx.state
    bindings = ctx.bindings()
    groups: dict[int, list] = {}
    resources = []
    for kind, r in ctx.resources():
        b = bindings.get(r["name"], {"group": r.get("set", 0), "binding": r.get("binding", 0)})
        groups.setdefault(b["group"], []).append(
            {"binding": b["binding"], "visibility": [s.upper() for s in sorted_stages(r["stages"])],
             **_layout_entry(kind, r)})
        resources.append({"name": r["name"], "kind": kind, "group": b["group"], "binding": b["binding"]})
    top = max(groups, default=-1)
    shaders = ctx.shaders()
    out: dict = {"label": st.program, "layout": None,
                 "bindGroupLayouts": [{"entries": sorted(groups.get(g, []), key=lambda e: e["binding"])}
                                      for g in range(top + 1)]}
    vertex: dict = {"module": None, "entryPoint": shaders["vertex"]["entry"]}
    buffers = []
    for b in st.buffers:
        layout: dict = {"arrayStride": b.stride}
        if b.step != "vertex":
            layout["stepMode"] = b.step
        layout["attributes"] = [{"format": a.format, "offset": a.offset, "shaderLocation": a.location}
                                for a in b.attributes]
        buffers.append(layout)
    if buffers:
        vertex["buffers"] = buffers
    out["vertex"] = vertex
    primitive = {k: v for k, v in {"topology": TOPOLOGY[st.topology], "cullMode": st.cull,
                                    "frontFace": ctx.front_face()}.items() if PRIMITIVE_DEFAULT[k] != v}
    if primitive:
        out["primitive"] = primitive
    if st.depth_format is not None:
        out["depthStencil"] = {"format": st.depth_format, "depthWriteEnabled": st.depth_write,
                               "depthCompare": COMPARE[st.depth]}
    if st.samples != 1:
        out["multisample"] = {"count": st.samples}
    if "fragment" in shaders:
        targets = []
        for t in st.targets:
            target: dict = {"format": t.format}
            if t.blend is not None:
                target["blend"] = {"color": _component(t.blend.color), "alpha": _component(t.blend.alpha)}
            targets.append(target)
        out["fragment"] = {"module": None, "entryPoint": shaders["fragment"]["entry"], "targets": targets}
    out["prism"] = {
        "program": st.program,
        "attributes": [{"name": a.name, "shaderLocation": a.location, "buffer": a.buffer} for a in st.attributes],
        "resources": resources,
        "shaders": {t: ctx.shaders(t) for t in ctx.targets},
    }
    return out
