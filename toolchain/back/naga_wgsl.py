"""`naga_wgsl` emitter: hub SPIR-V -> WGSL through naga's SPIR-V front end and WGSL back end.

The portable profile validates with no optional naga capabilities and rejects wgpu-only constructs
(enable directives other than the standard ones, read_write storage in a vertex stage)."""
from __future__ import annotations

import re

from ..hub.passes import clip_space_fixup
from ..hub.spirv import Module
from . import CannotExpress, EmitRequest, Emitted
from .._native_loader import native
from .spirv import _resources
from .wgsl_lowering import prepare, with_diagnostics  # noqa: F401 - prepare: the driver's hook

# `enable` extensions that WebGPU implementations (browsers) define.
_STANDARD_ENABLES = {"f16", "clip_distances", "dual_source_blending", "subgroups", "primitive_index"}


class NotPortable(Exception):
    """The shader needs something portable WGSL cannot express (`resource`: the one to blame)."""

    def __init__(self, message: str, resource: str | None = None):
        super().__init__(message)
        self.resource = resource


def emit(req: EmitRequest) -> Emitted:
    data = req.spirv
    if req.stage == "vertex" and (req.fixup["flip_y"] or req.fixup["z"]):
        mod = Module.from_bytes(data)
        clip_space_fixup(mod, flip_y=req.fixup["flip_y"], z=req.fixup["z"])
        data = mod.to_bytes()
    portable = bool(req.target.options.get("portable", True))
    if portable:
        for r in req.program.get("textures", []):
            if r.get("dim") == "cube" and r.get("arrayed") and req.stage in r.get("stages", []):
                raise CannotExpress("cube map arrays", r["name"], "Prism's naga validates portable WGSL without "
                                    "the cube-array capability (WebGPU core has texture_cube_array; wgsl-wgpu "
                                    "takes it)")
    code = native().spirv_to_wgsl(data, portable)
    if portable:
        for ext in re.findall(r"^\s*enable\s+([\w, ]+);", code, re.M):
            for e in (x.strip() for x in ext.split(",")):
                if e and e not in _STANDARD_ENABLES:
                    raise NotPortable(f"not expressible in portable WGSL: needs the wgpu-only extension '{e}'")
        if req.stage == "vertex":
            for sb in req.program.get("storage_buffers", []):
                if "vertex" in sb.get("stages", []) and not sb.get("readonly", False):
                    raise NotPortable(f"not expressible in portable WGSL: storage buffer '{sb['name']}' is "
                                      "read_write in the vertex stage (WebGPU allows only read-only there)", sb["name"])
    code = with_diagnostics(_align_struct_members(code, req.program))
    return Emitted(code=code, entry=req.program["stages"][req.stage]["entry"])


def _align_struct_members(code: str, program: dict) -> str:
    """std140 puts a struct member of a uniform block on a 16-byte boundary and pads it to a multiple
    of 16; naga writes the member with WGSL's natural layout. Say it explicitly (`@align(16) @size(N)`),
    so `uniform vec3 viewPos; uniform Material material;` (Material: one float) lines up."""
    for block in program.get("uniform_blocks", []):
        members = [m for m in block.get("members", []) if m.get("members") and not m.get("array")]
        if not members:
            continue
        head = re.search(rf"^struct {re.escape(block['name'])} \{{\n(.*?)^\}}", code, re.M | re.S)
        if head is None:
            continue
        body = head.group(1)
        for m in members:
            size = (int(m["size"]) + 15) // 16 * 16
            body = re.sub(rf"^(\s*)({re.escape(m['name'])}: )", rf"\1@align(16) @size({size}) \2", body, count=1,
                          flags=re.M)
        code = code[:head.start(1)] + body + code[head.end(1):]
    return code


def binding_table(program: dict, target) -> dict:
    return {r["name"]: {"group": r["set"], "binding": r["binding"]} for r in _resources(program)}


def post_check(prog, target, outputs: dict, reflection: dict) -> None:
    """Cross-target layout check: naga's WGSL struct offsets must equal the hub's (std140) offsets."""
    from ..errors import error
    from ..hub.lines import declaration_line

    layouts: dict[str, list] = {}
    for out in outputs.values():
        for name, fields in native().wgsl_layouts(out.code):
            layouts.setdefault(name, fields)
    for block in reflection["uniform_blocks"]:
        fields = layouts.get(block["name"])
        if fields is None:
            continue
        wgsl = {f[0]: f[1] for f in fields}
        for m in block["members"]:
            if m["name"] in wgsl and wgsl[m["name"]] != m["offset"]:
                st = prog.stages[block["stages"][0]] if block.get("stages") else next(iter(prog.stages.values()))
                f, ln = declaration_line(st, block["name"])
                narrow = next((a for a in block["members"] if a["array"] and a["array_stride"] == 16
                               and re.fullmatch(r"(?:float|int|uint|bool|[iub]?vec2)", a["type"])), None)
                if narrow is not None:  # what WGSL cannot express: Prism's sentence, not an offset puzzle
                    loose = {u["name"]: u for u in (getattr(prog, "glstyle", None) or {}).get("uniforms", [])}
                    if narrow["name"] in loose:
                        f, ln, _col = loose[narrow["name"]]["_where"]
                    dims = "".join(f"[{d}]" for d in narrow["array"])
                    raise error(f, ln, 1, f"target {target.name} cannot express uniform array '{narrow['name']}' "
                                          f"({narrow['type']}{dims}): std140 strides its elements by 16 bytes, "
                                          f"WGSL uniform arrays of {narrow['type']} cannot (uniform block "
                                          f"'{block['name']}' member '{m['name']}' is at offset "
                                          f"{wgsl[m['name']]} in {target.name} but {m['offset']} in SPIR-V); "
                                          f"use vec4 elements")
                raise error(f, ln, 1, f"uniform block '{block['name']}' member '{m['name']}' is at offset "
                                      f"{wgsl[m['name']]} in {target.name} but {m['offset']} in SPIR-V")
