"""Prism's own SPIR-V passes, run on the hub module between glslang and the emitters.

- `classify_resources`: which global variables are uniform blocks, storage buffers, textures,
  samplers or combined image-samplers, with their source set/binding.
- `remap_bindings`: move each resource to the set/binding the target needs.
- `clip_space_fixup`: negate y and/or remap z from GL's −w..w to 0..w at the end of the vertex entry
  point (see docs/reflection.md, "Clip space").
"""
from __future__ import annotations

import struct
from dataclasses import dataclass

from .spirv import BUILTIN_POSITION, SC, Dec, Instruction, Module, Op


@dataclass
class Resource:
    """A descriptor-bound global variable of one stage's SPIR-V."""

    var_id: int
    name: str
    kind: str  # uniform_block | storage_buffer | texture | storage_image | sampler | combined
    set: int
    binding: int
    type_id: int  # pointee type (arrays unwrapped in `array`)
    array: list[int]
    used: bool


def _unwrap_arrays(types: dict[int, Instruction], type_id: int) -> tuple[int, list[int]]:
    dims = []
    t = types[type_id]
    while t.opcode in (Op.TypeArray, Op.TypeRuntimeArray):
        if t.opcode == Op.TypeArray:
            length = types.get(t.operands[2])
            dims.append(length.operands[2] if length is not None and length.opcode == Op.Constant else 0)
        else:
            dims.append(0)
        type_id = t.operands[1]
        t = types[type_id]
    return type_id, dims


DIM_SUBPASS_DATA = 6  # SPIR-V's Dim of an input attachment (`subpassInput`)


def is_storage_image(t) -> bool:
    """Whether an OpTypeImage is a storage image: its Sampled operand (operands: result id, sampled type,
    Dim, Depth, Arrayed, MS, Sampled, Format) is 2 and it is not an input attachment, whose Sampled is 2
    too (a subpass input is read as a texture everywhere but Vulkan: HLSL's t registers, Metal's
    textures). (Reading the Format operand instead made every storage image but an rgba16f one a sampled
    texture; counting the input attachments among them put each at one HLSL register, t0.)"""
    return t.operands[6] == 2 and t.operands[2] != DIM_SUBPASS_DATA


def classify_resources(mod: Module) -> list[Resource]:
    """All descriptor resources (not push constants, not stage I/O) of a module."""
    types = mod.types()
    decos = mod.decorations()
    names = mod.names()
    used = mod.used_ids()
    out = []
    for var in mod.global_variables():
        ptr_type, var_id, storage = var.operands[0], var.operands[1], var.operands[2]
        if storage not in (SC.UniformConstant, SC.Uniform, SC.StorageBuffer):
            continue
        pointee = types[ptr_type].operands[2]
        if pointee not in types:  # a type Prism has no resource kind for (acceleration structures)
            continue
        base, dims = _unwrap_arrays(types, pointee)
        t = types[base]
        d = decos.get(var_id, {})
        base_decos = decos.get(base, {})
        if storage == SC.StorageBuffer or (storage == SC.Uniform and Dec.BufferBlock in base_decos):
            kind = "storage_buffer"
        elif storage == SC.Uniform:
            kind = "uniform_block"
        elif t.opcode == Op.TypeSampler:
            kind = "sampler"
        elif t.opcode == Op.TypeSampledImage:
            kind = "combined"
        elif t.opcode == Op.TypeImage:
            kind = "storage_image" if is_storage_image(t) else "texture"
        else:
            continue
        name = names.get(var_id, "")
        if kind in ("uniform_block", "storage_buffer") and not name:
            name = names.get(base, "")
        out.append(Resource(var_id, name, kind, d.get(Dec.DescriptorSet, [0])[0], d.get(Dec.Binding, [0])[0],
                            base, dims, var_id in used))
    return out


def remap_bindings(mod: Module, mapping: dict[int, tuple[int, int]]) -> None:
    """Set DescriptorSet/Binding of each variable id in `mapping` to (set, binding)."""
    for var_id, (dset, binding) in mapping.items():
        mod.set_decoration(var_id, Dec.DescriptorSet, dset)
        mod.set_decoration(var_id, Dec.Binding, binding)


def _float_word(value: float) -> int:
    return struct.unpack("<I", struct.pack("<f", value))[0]


def clip_space_fixup(mod: Module, *, flip_y: bool, z: str | None) -> bool:
    """Rewrite gl_Position at every return of the vertex entry point: negate y (`flip_y`) and map z
    `"to_zero_one"` (z' = (z + w) / 2) or `"to_minus_one_one"` (z' = 2z − w). Returns False if the
    module writes no gl_Position."""
    remap_z = z is not None
    if not (flip_y or remap_z):
        return True
    entries = [e for e in mod.entry_points() if e[0] == "vertex"]
    if not entries:
        return False
    entry_fn = entries[0][2]
    types = mod.types()
    decos = mod.decorations()
    mdecos = mod.member_decorations()

    # Find the Position output: a plain variable, or a member of the gl_PerVertex block.
    target_var, member = None, None
    for var in mod.global_variables():
        if var.operands[2] != SC.Output:
            continue
        var_id = var.operands[1]
        pointee = types[var.operands[0]].operands[2]
        if decos.get(var_id, {}).get(Dec.BuiltIn) == [BUILTIN_POSITION]:
            target_var = var_id
            break
        if types[pointee].opcode == Op.TypeStruct:
            for m in range(len(types[pointee].operands) - 1):
                if mdecos.get((pointee, m), {}).get(Dec.BuiltIn) == [BUILTIN_POSITION]:
                    target_var, member = var_id, m
                    break
        if target_var:
            break
    if target_var is None:
        return False

    f32 = mod.find_or_add_type(Op.TypeFloat, 32)
    v4 = mod.find_or_add_type(Op.TypeVector, f32, 4)
    ptr_v4 = mod.find_or_add_type(Op.TypePointer, SC.Output, v4)
    factor = mod.add_constant(f32, _float_word(0.5 if z == "to_zero_one" else 2.0)) if remap_z else None
    index_const = None
    if member is not None:
        i32 = mod.find_or_add_type(Op.TypeInt, 32, 1)
        index_const = mod.add_constant(i32, member)

    def fixup() -> list[Instruction]:
        code = []
        ptr = target_var
        if member is not None:
            ptr = mod.new_id()
            code.append(Instruction(Op.AccessChain, [ptr_v4, ptr, target_var, index_const]))
        v = mod.new_id()
        code.append(Instruction(Op.Load, [v4, v, ptr]))
        if remap_z:
            zi, wi, s, h, v2 = (mod.new_id() for _ in range(5))
            code += [Instruction(Op.CompositeExtract, [f32, zi, v, 2]),
                     Instruction(Op.CompositeExtract, [f32, wi, v, 3])]
            if z == "to_zero_one":  # (z + w) * 0.5
                code += [Instruction(Op.FAdd, [f32, s, zi, wi]), Instruction(Op.FMul, [f32, h, s, factor])]
            else:  # z * 2 - w
                code += [Instruction(Op.FMul, [f32, s, zi, factor]), Instruction(Op.FSub, [f32, h, s, wi])]
            code.append(Instruction(Op.CompositeInsert, [v4, v2, h, v, 2]))
            v = v2
        if flip_y:
            y, ny, v2 = (mod.new_id() for _ in range(3))
            code += [Instruction(Op.CompositeExtract, [f32, y, v, 1]),
                     Instruction(Op.FNegate, [f32, ny, y]),
                     Instruction(Op.CompositeInsert, [v4, v2, ny, v, 1])]
            v = v2
        code.append(Instruction(Op.Store, [ptr, v]))
        return code

    out: list[Instruction] = []
    in_entry = False
    for ins in mod.instructions:
        if ins.opcode == Op.Function:
            in_entry = ins.operands[1] == entry_fn
        elif ins.opcode == Op.FunctionEnd:
            in_entry = False
        if in_entry and ins.opcode == Op.Return:
            out.extend(fixup())
        out.append(ins)
    mod.instructions = out
    return True


def strip_unused_inputs(mod: Module) -> list[str]:
    """Remove vertex inputs the entry point never reads (variable, names, decorations, interface
    entry), so no target declares them and no vertex layout needs them. Returns their names."""
    if not any(e[0] == "vertex" for e in mod.entry_points()):
        return []
    decos = mod.decorations()
    names = mod.names()
    used = mod.used_ids()
    dead = {v.operands[1] for v in mod.global_variables()
            if v.operands[2] == SC.Input and Dec.BuiltIn not in decos.get(v.operands[1], {})
            and v.operands[1] not in used}
    if not dead:
        return []
    remove_variables(mod, dead)
    return sorted(names.get(d, f"_{d}") for d in dead)


def remove_variables(mod: Module, dead: set[int]) -> None:
    """Drop the global variables `dead` (unused: no access chain or load names them), their names and
    decorations, and their places in the entry points' interfaces."""
    kept = []
    for ins in mod.instructions:
        if ins.opcode == Op.Variable and ins.operands[1] in dead:
            continue
        if ins.opcode in (Op.Name, Op.Decorate) and ins.operands[0] in dead:
            continue
        if ins.opcode == Op.EntryPoint:
            _, after = ins.string_at(2)
            ins.operands[after:] = [i for i in ins.operands[after:] if i not in dead]
        kept.append(ins)
    mod.instructions = kept


def strip_unused_resources(spirv: bytes) -> bytes:
    """The module without the resource variables (uniform blocks, textures, samplers, storage, push
    constants) its entry points never access: reflection lists only used resources, so a target whose
    code declares every variable (HLSL's registers, checked against the root signature) must not see
    the others. Returns `spirv` itself when nothing is unused."""
    mod = Module.from_bytes(spirv)
    used = mod.used_ids()
    kinds = (SC.UniformConstant, SC.Uniform, SC.StorageBuffer, SC.PushConstant)
    dead = {v.operands[1] for v in mod.global_variables() if v.operands[2] in kinds and v.operands[1] not in used}
    if not dead:
        return spirv
    remove_variables(mod, dead)
    return mod.to_bytes()
