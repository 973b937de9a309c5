"""The compile pipeline, as a straight line of small stages (each raising located `PrismError`s):

    front.load_source  ->  glslang (per stage)  ->  hub passes (binding remap, sampler split)
    ->  spirv-val  ->  optimizer  ->  reflection  ->  emitters (per target)  ->  layout check

`compile_source()` returns a `Bundle`; `toolchain.bundle` writes it atomically.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

from . import targets as targets_mod
from ._native_loader import native
from .back import EmitRequest, emitter
from .bundle import Bundle, ProgramBundle, StageOutput
from .errors import Diagnostic, PrismError, error
from .front import load_source
from .front.model import ProgramSource, SourceUnit, StageSource
from .hub.optimize import optimize
from .hub.passes import Resource, classify_resources, remap_bindings, strip_unused_inputs
from .hub.reflect import reflect_stage, struct_signature, vertex_format
from .hub.spirv import Module, Op

SPACE = {"uniform_block": "uniform", "storage_buffer": "texture", "texture": "texture",
         "storage_image": "texture", "combined": "texture", "sampler": "sampler"}
SPACE_LIMIT = {"uniform": 8, "texture": 32, "sampler": 12}
SAMPLER_BINDING_BASE = 32  # spirv/wgsl: samplers live at set/group 1, binding 32 + slot
KIND_KEY = {"uniform_block": "uniform_blocks", "storage_buffer": "storage_buffers", "texture": "textures",
            "storage_image": "storage_images", "sampler": "samplers"}
SOURCE_CLIP = {"annotated": {"y": "up", "z": "-1..1"}, "stages": {"y": "up", "z": "-1..1"},
               "wgsl": {"y": "up", "z": "0..1"}}
_TARGET_MACRO = re.compile(r"\b(?:SOKOL|PRISM)_[A-Z0-9_]+\b")
_GLSLANG_LINE = re.compile(r"^(ERROR|WARNING): (?:[^:]*):(\d+):(?:(\d+):)? (.*)$")
_GLSLANG_NOISE = ("compilation terminated", "compilation errors", "No code generated", "linking")


@dataclass
class CompileOptions:
    """What `prism compile` takes besides the sources."""

    targets: list[str] | None = None  # None: the default targets
    optimize: str = "O0"  # O0 | O | Os
    defines: dict[str, str] = field(default_factory=dict)
    include_dirs: list[str] = field(default_factory=list)
    spirv_version: str = "1.3"
    vulkan_version: str = "1.1"
    msl_version: str = "2.1"
    msl_ios: bool = False
    # The glslang re-parse of GLSL outputs is left to the caller (toolchain.glsl_check runs it in a
    # parallel process); it does not change any output, so it is not part of as_dict().
    defer_glsl_checks: bool = False

    def as_dict(self) -> dict:
        return {"targets": self.targets, "optimize": self.optimize, "defines": dict(self.defines),
                "include_dirs": list(self.include_dirs), "spirv_version": self.spirv_version,
                "vulkan_version": self.vulkan_version, "msl_version": self.msl_version, "msl_ios": self.msl_ios}


class InternalError(Exception):
    """A linked library failed on input the front end accepted (a Prism or library bug)."""


def compile_source(paths: str | list[str], options: CompileOptions | None = None) -> Bundle:
    """Compile one source (an annotated .glsl, a .wgsl, or one/two Vulkan stage files)."""
    options = options or CompileOptions()
    unit = load_source(paths if isinstance(paths, (list, tuple)) and len(paths) > 1 else
                       (paths[0] if isinstance(paths, (list, tuple)) else paths),
                       include_dirs=options.include_dirs, defines=options.defines)
    targets = targets_mod.resolve(options.targets)
    programs = {p.name: _compile_program(unit, p, targets, options) for p in unit.programs}
    return Bundle(source=unit.path, module=unit.module, programs=programs, options=options.as_dict(),
                  dependencies=list(unit.dependencies), versions=tool_versions(), unit=unit)


def tool_versions() -> dict:
    from . import __version__
    return {"prism": __version__, **native().versions()}


# ---- per program -----------------------------------------------------------------------------

def _compile_program(unit: SourceUnit, prog: ProgramSource, targets: list, options: CompileOptions) -> ProgramBundle:
    for t in targets:
        for stage in prog.stages:
            if stage not in t.stages:
                raise error(prog.file, prog.line, 1,
                            f"target {t.name} cannot express {stage} shaders (program '{prog.name}')")
    uses_macros = unit.kind != "wgsl" and any(_TARGET_MACRO.search(s.glsl) for s in prog.stages.values())
    variants: dict[str, list] = {}
    for t in targets:
        variants.setdefault(t.name if uses_macros else "", []).append(t)

    bundle = ProgramBundle(name=prog.name)
    for key, group in variants.items():
        defines = dict(options.defines)
        if key:
            t = group[0]
            defines.update({t.sokol_define: "1", t.define: "1"} if t.sokol_define else {t.define: "1"})
        hub, reflection = _build_hub(unit, prog, defines, options)
        for t in group:
            _emit_target(unit, prog, t, hub, reflection, options, bundle)
        if not bundle.reflection:
            bundle.reflection = reflection
        else:  # another variant of the same program: same resources, more targets
            bundle.reflection["bindings"].update(reflection["bindings"])
            bundle.reflection["clip_space"].update(reflection["clip_space"])
    bundle.reflection["pipeline"] = [
        {"key": p.key, "value": p.value, "file": p.file, "line": p.line, "col": p.col} for p in prog.pipeline]
    return bundle


def _emit_target(unit, prog, t, hub: dict[str, bytes], reflection: dict, options, bundle: ProgramBundle) -> None:
    src = SOURCE_CLIP[unit.kind]
    fixup = {"flip_y": src["y"] != t.clip_space.get("y", "up"),
             "z": None if src["z"] == t.clip_space.get("z", src["z"]) else
             ("to_zero_one" if t.clip_space["z"] == "0..1" else "to_minus_one_one")}
    mod = emitter(t.emitter)
    for stage, spv in hub.items():
        st = prog.stages[stage]
        req = EmitRequest(target=t, stage=stage, spirv=spv, program=reflection, fixup=fixup,
                          stage_options=st.options, options=options)
        try:
            out = mod.emit(req)
        except PrismError:
            raise
        except Exception as exc:  # noqa: BLE001 - library failures become located errors
            msg = str(exc)
            if msg.startswith("not expressible"):
                resource = getattr(exc, "resource", None)
                f, ln = _declaration_line(st, resource) if resource else (st.file, _first_line(st))
                raise error(f, ln, 1, f"target {t.name}: {msg}") from None
            raise error(st.file, _first_line(st), 1, f"target {t.name} ({stage}): {msg}") from None
        bundle.outputs.setdefault(t.name, {})[stage] = StageOutput(
            target=t.name, stage=stage, code=out.code, entry=out.entry,
            file=f"{prog.name}/{stage}.{t.name}.{t.extension}")
    reflection["bindings"][t.name] = mod.binding_table(reflection, t)
    # Two y mirrors cancel: the target's NDC convention vs the source's, and a flip in the code (Prism's
    # fix-up, or the user's @glsl_options/@msl_options flip_vert_y). A mirrored image needs the opposite
    # front face in the descriptors.
    user_flip = "flip_vert_y" in prog.stages.get("vertex", next(iter(prog.stages.values()))).options.get(
        {"spirv_cross_glsl": "glsl", "spirv_cross_msl": "msl"}.get(t.emitter, ""), set())
    mirrored = (src["y"] != t.clip_space.get("y", "up")) != (fixup["flip_y"] != user_flip)
    reflection["clip_space"][t.name] = {"y": t.clip_space.get("y"), "z": t.clip_space.get("z"),
                                        "flip_y": fixup["flip_y"], "remap_z": fixup["z"] or False,
                                        "mirrored": mirrored}
    if t.emitter == "naga_wgsl":
        _check_wgsl_layouts(prog, t, bundle, reflection)


def _first_line(st: StageSource) -> int:
    return st.origin(1)[1]


# ---- the SPIR-V hub ----------------------------------------------------------------------------

def _glslang(st: StageSource, defines: dict, options: CompileOptions) -> bytes:
    try:
        return native().glsl_to_spirv(st.glsl, st.stage, list(defines.items()),
                                      options.vulkan_version, options.spirv_version)
    except native().NativeError as exc:
        raise PrismError(_glslang_diagnostics(str(exc), st)) from None


def _glslang_diagnostics(log: str, st: StageSource) -> list[Diagnostic]:
    out = []
    for raw in log.splitlines():
        m = _GLSLANG_LINE.match(raw.strip())
        if not m:
            continue
        sev, line, col, msg = m.groups()
        if any(n in msg for n in _GLSLANG_NOISE):
            continue
        file, oline = st.origin(int(line))
        out.append(Diagnostic(file, oline, int(col or 1), _tidy(msg), "error" if sev == "ERROR" else "warning"))
    if not any(d.severity == "error" for d in out):
        first = next((ln for ln in log.splitlines() if ln.strip()), "glslang failed")
        out.append(Diagnostic(st.file, _first_line(st), 1, _tidy(first.replace("ERROR: ", ""))))
    return out


def _tidy(msg: str) -> str:
    msg = re.sub(r"\s+:\s+", ": ", msg.strip())
    return re.sub(r"^'': ", "", msg).strip()


def _declaration_line(st: StageSource, name: str) -> tuple[str, int]:
    pat = re.compile(rf"\b{re.escape(name)}\b")
    for i, text in enumerate(st.glsl.splitlines(), start=1):
        if "uniform" in text or "buffer" in text:
            if pat.search(text):
                return st.origin(i)
    return st.file, _first_line(st)


def _wgsl_hub(unit: SourceUnit, prog: ProgramSource, options: CompileOptions) -> dict[str, bytes]:
    out = {}
    for stage, st in prog.stages.items():
        try:
            out[stage] = native().wgsl_to_spirv(unit.wgsl, stage, st.name, options.spirv_version)
        except native().NativeError as exc:
            m = re.match(r"(\d+):(\d+): (.*)", str(exc), re.S)
            line, col, msg = (int(m.group(1)), int(m.group(2)), m.group(3)) if m else (1, 1, str(exc))
            raise error(unit.path, max(line, 1), max(col, 1), msg.strip().splitlines()[0]) from None
    return out


def _build_hub(unit: SourceUnit, prog: ProgramSource, defines: dict, options: CompileOptions):
    if unit.kind == "wgsl":
        spv = _wgsl_hub(unit, prog, options)
    else:
        spv = {stage: _glslang(st, defines, options) for stage, st in prog.stages.items()}
    mods = {stage: Module.from_bytes(b) for stage, b in spv.items()}
    if "vertex" in mods:
        strip_unused_inputs(mods["vertex"])  # attributes never read are in no target and no layout
    resources = {stage: classify_resources(m) for stage, m in mods.items()}
    slots = _assign_slots(unit, prog, resources)
    if unit.kind == "annotated":
        for stage, mod in mods.items():
            remap_bindings(mod, {r.var_id: _hub_binding(r.kind, slots[(SPACE[r.kind], r.name)])
                                 for r in resources[stage]})
    pairs = _split_combined(unit, prog, mods, resources, slots, options)
    hub = {}
    for stage, mod in mods.items():
        data = mod.to_bytes()
        problem = native().spirv_validate(data, "vulkan" + options.vulkan_version)
        if problem:
            st = prog.stages[stage]
            raise error(st.file, _first_line(st), 1, f"internal error: spirv-val rejected the hub SPIR-V of "
                                                       f"{stage} stage: {problem}")
        hub[stage] = data
    reflection = _reflect_program(unit, prog, hub, slots, pairs)  # the layout as the source declares it
    if options.optimize in ("O", "Os"):
        hub = {stage: optimize(data, options.optimize, "vulkan" + options.vulkan_version)
               for stage, data in hub.items()}
    return hub, reflection


def _hub_binding(kind: str, slot: int) -> tuple[int, int]:
    if kind == "uniform_block":
        return 0, slot
    if kind == "sampler":
        return 1, SAMPLER_BINDING_BASE + slot
    return 1, slot


def _assign_slots(unit: SourceUnit, prog: ProgramSource, resources: dict[str, list[Resource]]) -> dict:
    """(space, name) -> slot. Annotated sources: the `layout(binding=N)` slot, checked per space;
    other sources: the resource's index within its space, by (set, binding)."""
    slots: dict[tuple[str, str], int] = {}
    owner: dict[tuple[str, int], str] = {}
    if unit.kind != "annotated":
        seen = sorted({(SPACE[r.kind], r.set, r.binding, r.name) for rs in resources.values() for r in rs})
        counters: dict[str, int] = {}
        for space, _s, _b, name in seen:
            if (space, name) not in slots:
                slots[(space, name)] = counters.get(space, 0)
                counters[space] = counters.get(space, 0) + 1
        return slots
    for stage, rs in resources.items():
        st = prog.stages[stage]
        for r in rs:
            space = SPACE[r.kind]
            key = (space, r.name)
            if r.binding >= SPACE_LIMIT[space]:
                f, ln = _declaration_line(st, r.name)
                raise error(f, ln, 1, f"binding {r.binding} of '{r.name}' is outside the {space} binding space "
                                      f"0..{SPACE_LIMIT[space] - 1}")
            if key in slots and slots[key] != r.binding:
                f, ln = _declaration_line(st, r.name)
                raise error(f, ln, 1, f"'{r.name}' has binding {r.binding} here but {slots[key]} in another stage "
                                      f"of program '{prog.name}'")
            other = owner.get((space, r.binding))
            if other is not None and other != r.name:
                f, ln = _declaration_line(st, r.name)
                raise error(f, ln, 1, f"binding {r.binding} of '{r.name}' is already used by '{other}' "
                                      f"in the {space} binding space of program '{prog.name}'")
            slots[key] = r.binding
            owner[(space, r.binding)] = r.name
    return slots


def _split_combined(unit, prog, mods: dict[str, Module], resources, slots, options) -> list[dict]:
    """Split every combined image-sampler (SPIRV-Tools split-combined-image-sampler) and give the new
    sampler a name (`TEX_smp`) and a slot of its own. Returns the texture/sampler pairs."""
    combined = {r.name for rs in resources.values() for r in rs if r.kind == "combined"}
    if not combined:
        return _separate_pairs(mods, resources)
    used_sampler_slots = {s for (space, _n), s in slots.items() if space == "sampler"}
    sampler_slot: dict[str, int] = {}
    for name in sorted(combined, key=lambda n: slots.get(("texture", n), 0)):
        free = next(i for i in range(64) if i not in used_sampler_slots)
        used_sampler_slots.add(free)
        sampler_slot[name] = free
    for stage in list(mods):
        if not any(r.kind == "combined" for r in resources[stage]):
            continue
        data = native().spirv_run_passes(mods[stage].to_bytes(), ["--split-combined-image-sampler"],
                                         "vulkan" + options.vulkan_version)
        mod = Module.from_bytes(data)
        rs = classify_resources(mod)
        by_binding: dict[tuple[int, int], list[Resource]] = {}
        for r in rs:
            by_binding.setdefault((r.set, r.binding), []).append(r)
        for group in by_binding.values():
            images = [r for r in group if r.kind == "texture"]
            samplers = [r for r in group if r.kind == "sampler"]
            if len(images) == 1 and len(samplers) == 1:
                tex, smp = images[0], samplers[0]
                # The SPIRV-Tools pass names the parts NAME_image / NAME_sampler: keep the source name.
                for original in combined:
                    if tex.name in (original, f"{original}_image") or smp.name == f"{original}_sampler":
                        tex.name = original
                        break
                smp_name = f"{tex.name}_smp"
                mod.set_name(smp.var_id, smp_name)
                mod.set_name(tex.var_id, tex.name)
                slot = sampler_slot.get(tex.name, 0)
                slots[("sampler", smp_name)] = slot
                slots[("texture", tex.name)] = slots.pop(("texture", tex.name), tex.binding)
                if unit.kind == "annotated":
                    remap_bindings(mod, {smp.var_id: _hub_binding("sampler", slot)})
                else:
                    top = max(r.binding for r in rs if r.set == smp.set)
                    remap_bindings(mod, {smp.var_id: (smp.set, top + 1 + slot)})
        mods[stage] = mod
        resources[stage] = classify_resources(mod)
    pairs = _separate_pairs(mods, resources)
    for p in pairs:
        if p["texture"] in combined and p["sampler"] == f"{p['texture']}_smp":
            p["glsl_name"] = p["texture"]  # GLSL keeps the source's combined sampler name
    return pairs


def _separate_pairs(mods: dict[str, Module], resources) -> list[dict]:
    """(texture, sampler) pairs combined by OpSampledImage, traced through loads and access chains."""
    pairs: dict[tuple[str, str], set[str]] = {}
    for stage, mod in mods.items():
        names = {r.var_id: r.name for r in resources[stage]}
        origin: dict[int, int] = {}
        for ins in mod.instructions:
            if ins.opcode in (Op.Load, Op.AccessChain, Op.InBoundsAccessChain):
                base = ins.operands[2]
                origin[ins.operands[1]] = origin.get(base, base)
            elif ins.opcode == Op.SampledImage:
                img = names.get(origin.get(ins.operands[2], ins.operands[2]))
                smp = names.get(origin.get(ins.operands[3], ins.operands[3]))
                if img and smp:
                    pairs.setdefault((img, smp), set()).add(stage)
    return [{"texture": t, "sampler": s, "glsl_name": f"{t}_{s}", "stages": sorted(st)}
            for (t, s), st in sorted(pairs.items())]


# ---- reflection --------------------------------------------------------------------------------

def _reflect_program(unit: SourceUnit, prog: ProgramSource, hub: dict[str, bytes], slots, pairs) -> dict:
    stages = {stage: reflect_stage(Module.from_bytes(data)) for stage, data in hub.items()}
    out: dict = {"stages": {s: {"entry": r["entry"], "block": prog.stages[s].name} for s, r in stages.items()},
                 "vertex_inputs": [], "varyings": [], "fragment_outputs": [], "uniform_blocks": [],
                 "storage_buffers": [], "textures": [], "storage_images": [], "samplers": [],
                 "texture_sampler_pairs": pairs, "push_constants": [], "bindings": {}, "clip_space": {}}
    if "vertex" in stages:
        for v in stages["vertex"]["inputs"]:
            out["vertex_inputs"].append({**{k: v[k] for k in ("name", "location", "type", "base_type", "components")},
                                         "format": vertex_format(v["base_type"], v["components"])})
        out["varyings"] = [{k: v[k] for k in ("name", "location", "type", "interpolation")}
                           for v in stages["vertex"]["outputs"]]
    if "fragment" in stages:
        out["fragment_outputs"] = [{k: v[k] for k in ("name", "location", "type", "base_type", "components")}
                                   for v in stages["fragment"]["outputs"]]
    merged: dict[tuple[str, str], dict] = {}
    for stage, r in stages.items():
        for res in r["resources"]:
            key = (res["kind"], res["name"])
            item = merged.get(key)
            if item is None:
                item = merged[key] = _resource_entry(unit, res, slots)
            elif res["kind"] in ("uniform_block", "storage_buffer") and \
                    struct_signature(item["members"]) != struct_signature(res["members"]):
                st = prog.stages[stage]
                f, ln = _declaration_line(st, res["name"])
                raise error(f, ln, 1, f"uniform block '{res['name']}' has a different layout in the {stage} stage")
            if res["used"]:
                item["stages"].append(stage)
        for pc in r["push_constants"]:
            if not any(p["name"] == pc["name"] for p in out["push_constants"]):
                out["push_constants"].append({**pc, "stages": []})
            next(p for p in out["push_constants"] if p["name"] == pc["name"])["stages"].append(stage)
    for (kind, _name), item in merged.items():
        if kind == "combined" or not item["stages"]:
            continue  # resources no entry point uses do not appear
        out[KIND_KEY[kind]].append(item)
    for key in ("uniform_blocks", "storage_buffers", "textures", "storage_images", "samplers"):
        out[key].sort(key=lambda e: e["slot"])
    from .back.spirv_cross_msl import vertex_buffer_base
    out["msl_vertex_buffer_base"] = vertex_buffer_base(out)
    return out


def _resource_entry(unit: SourceUnit, res: dict, slots) -> dict:
    kind = res["kind"]
    item = {"name": res["name"], "slot": slots.get((SPACE[kind], res["name"]), res["binding"]),
            "set": res["set"], "binding": res["binding"], "stages": []}
    if kind in ("uniform_block", "storage_buffer"):
        size = res["size"]
        if kind == "uniform_block":  # std140: a block's size rounds up to its 16-byte alignment
            size = (size + 15) // 16 * 16
        item.update({"instance": res.get("instance", ""), "size": size, "members": res["members"]})
        if kind == "storage_buffer":
            item["readonly"] = res.get("readonly", False)
    elif kind in ("texture", "storage_image"):
        default = {"float": "float", "int": "sint", "uint": "uint"}.get(res.get("sample_base"), "float")
        if res.get("depth"):
            default = "depth"
        item.update({"dim": res["dim"], "arrayed": res["arrayed"], "multisampled": res["multisampled"],
                     "sample_type": unit.image_sample_types.get(res["name"], default)})
    elif kind == "sampler":
        item["sampler_type"] = unit.sampler_types.get(res["name"], "filtering")
    if "array" in res:
        item["array"] = res["array"]
    return item


def _check_wgsl_layouts(prog: ProgramSource, t, bundle: ProgramBundle, reflection: dict) -> None:
    """Cross-target layout check: naga's WGSL struct offsets must equal the hub's (std140) offsets."""
    layouts: dict[str, list] = {}
    for out in bundle.outputs.get(t.name, {}).values():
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
                f, ln = _declaration_line(st, block["name"])
                raise error(f, ln, 1, f"uniform block '{block['name']}' member '{m['name']}' is at offset "
                                      f"{wgsl[m['name']]} in {t.name} but {m['offset']} in SPIR-V")
