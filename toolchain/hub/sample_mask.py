"""The sample-mask builtin between SPIR-V's shape and WGSL's: Vulkan SPIR-V declares gl_SampleMask /
gl_SampleMaskIn as an array of one 32-bit int, WGSL's `@builtin(sample_mask)` is one u32.

    scalar_sample_mask(spirv)   # for naga's SPIR-V front end (GLSL sources -> WGSL)
    array_sample_mask(spirv)    # for the hub (WGSL sources: naga writes the scalar, spirv-val wants the array)
"""
from __future__ import annotations

from .spirv import Dec, Instruction, Module, Op

_BUILTIN_SAMPLE_MASK = 20
_OP_BITCAST = 124


def scalar_sample_mask(spirv: bytes) -> bytes:
    """`spirv` with every array-of-one sample-mask builtin turned into a scalar u32 (see above)."""
    mod = Module.from_bytes(spirv)
    decos = mod.decorations()
    masks = [v for v in mod.global_variables()
             if decos.get(v.operands[1], {}).get(Dec.BuiltIn) == [_BUILTIN_SAMPLE_MASK]]
    types = mod.types()
    masks = [v for v in masks if types[types[v.operands[0]].operands[2]].opcode == Op.TypeArray]
    if not masks:
        return spirv
    uint = next((i.operands[0] for i in mod.instructions if i.opcode == Op.TypeInt and i.operands[1:] == [32, 0]), None)
    first_var = mod.instructions.index(masks[0])
    if uint is None:
        uint = mod.new_id()
        mod.instructions.insert(first_var, Instruction(Op.TypeInt, [uint, 32, 0]))
    elem_of: dict[int, int] = {}  # mask variable -> its array's element type
    for v in masks:
        storage = types[v.operands[0]].operands[1]
        elem_of[v.operands[1]] = types[types[v.operands[0]].operands[2]].operands[1]
        ptr = next((i.operands[0] for i in mod.instructions[:mod.instructions.index(v)]
                    if i.opcode == Op.TypePointer and i.operands[1:] == [storage, uint]), None)
        if ptr is None:
            ptr = mod.new_id()
            mod.instructions.insert(mod.instructions.index(v), Instruction(Op.TypePointer, [ptr, storage, uint]))
        v.operands[0] = ptr
    chain_of: dict[int, int] = {}  # access chain result -> mask variable
    out: list[Instruction] = []
    for ins in mod.instructions:
        if ins.opcode in (Op.AccessChain, Op.InBoundsAccessChain) and ins.operands[2] in elem_of:
            chain_of[ins.operands[1]] = ins.operands[2]
            continue
        if ins.opcode == Op.Load and ins.operands[2] in chain_of:
            var = chain_of[ins.operands[2]]
            if elem_of[var] == uint:
                out.append(Instruction(Op.Load, [uint, ins.operands[1], var, *ins.operands[3:]]))
            else:
                tmp = mod.new_id()
                out += [Instruction(Op.Load, [uint, tmp, var, *ins.operands[3:]]),
                        Instruction(_OP_BITCAST, [ins.operands[0], ins.operands[1], tmp])]
            continue
        if ins.opcode == Op.Store and ins.operands[0] in chain_of:
            var = chain_of[ins.operands[0]]
            if elem_of[var] == uint:
                out.append(Instruction(Op.Store, [var, *ins.operands[1:]]))
            else:
                tmp = mod.new_id()
                out += [Instruction(_OP_BITCAST, [uint, tmp, ins.operands[1]]),
                        Instruction(Op.Store, [var, tmp, *ins.operands[2:]])]
            continue
        out.append(ins)
    mod.instructions = out
    return mod.to_bytes()


def array_sample_mask(spirv: bytes) -> bytes:
    """`spirv` with every scalar sample-mask builtin made an array of one (Vulkan's shape): loads and
    stores of the variable go through an access chain to element 0."""
    mod = Module.from_bytes(spirv)
    decos = mod.decorations()
    types = mod.types()
    masks = [v for v in mod.global_variables()
             if decos.get(v.operands[1], {}).get(Dec.BuiltIn) == [_BUILTIN_SAMPLE_MASK]
             and types[types[v.operands[0]].operands[2]].opcode == Op.TypeInt]
    if not masks:
        return spirv
    uint = next(i.operands[0] for i in mod.instructions if i.opcode == Op.TypeInt and i.operands[1:] == [32, 0])
    elem_ptr: dict[int, int] = {}  # mask variable -> pointer-to-element type
    for v in masks:
        storage, elem = types[v.operands[0]].operands[1], types[v.operands[0]].operands[2]
        at = mod.instructions.index(v)
        one = next((i.operands[1] for i in mod.instructions[:at] if i.opcode == Op.Constant
                    and i.operands[0] == uint and i.operands[2:] == [1]), None)
        new: list[Instruction] = []
        if one is None:
            one = mod.new_id()
            new.append(Instruction(Op.Constant, [uint, one, 1]))
        arr, ptr = mod.new_id(), mod.new_id()
        new += [Instruction(Op.TypeArray, [arr, elem, one]), Instruction(Op.TypePointer, [ptr, storage, arr])]
        eptr = v.operands[0]
        mod.instructions[at:at] = new
        v.operands[0] = ptr
        elem_ptr[v.operands[1]] = eptr
    zero = None
    for i in mod.instructions:
        if i.opcode == Op.Constant and i.operands[0] == uint and i.operands[2:] == [0]:
            zero = i.operands[1]
            break
    if zero is None:
        zero = mod.new_id()
        first = next(k for k, i in enumerate(mod.instructions) if i.opcode == Op.TypeInt and i.operands[0] == uint)
        mod.instructions.insert(first + 1, Instruction(Op.Constant, [uint, zero, 0]))
    out: list[Instruction] = []
    for ins in mod.instructions:
        if ins.opcode == Op.Load and ins.operands[2] in elem_ptr:
            ac = mod.new_id()
            out += [Instruction(Op.AccessChain, [elem_ptr[ins.operands[2]], ac, ins.operands[2], zero]),
                    Instruction(Op.Load, [ins.operands[0], ins.operands[1], ac, *ins.operands[3:]])]
            continue
        if ins.opcode == Op.Store and ins.operands[0] in elem_ptr:
            ac = mod.new_id()
            out += [Instruction(Op.AccessChain, [elem_ptr[ins.operands[0]], ac, ins.operands[0], zero]),
                    Instruction(Op.Store, [ac, *ins.operands[1:]])]
            continue
        out.append(ins)
    mod.instructions = out
    return mod.to_bytes()
