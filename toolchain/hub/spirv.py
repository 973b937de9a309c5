"""A small editable view of a SPIR-V binary: instructions, names, decorations, types, variables.

This is the hub's data structure. The native libraries produce and consume SPIR-V bytes; Prism's own
passes (binding remap, clip-space fix-up, sampler naming) and reflection work on a `Module` parsed
from those bytes and serialised back with `Module.to_bytes()`.
"""
from __future__ import annotations

import struct
from dataclasses import dataclass, field

MAGIC = 0x07230203

# Opcodes used by Prism (SPIR-V 1.6 unified spec numbering).
class Op:
    Name, MemberName, String, Line = 5, 6, 7, 8
    EntryPoint, ExecutionMode, Capability = 15, 16, 17
    TypeVoid, TypeBool, TypeInt, TypeFloat, TypeVector, TypeMatrix = 19, 20, 21, 22, 23, 24
    TypeImage, TypeSampler, TypeSampledImage, TypeArray, TypeRuntimeArray = 25, 26, 27, 28, 29
    TypeStruct, TypePointer, TypeFunction = 30, 32, 33
    Constant, ConstantComposite = 43, 44
    Function, FunctionParameter, FunctionEnd, FunctionCall = 54, 55, 56, 57
    Variable, ImageTexelPointer, Load, Store, CopyMemory = 59, 60, 61, 62, 63
    AccessChain, InBoundsAccessChain, ArrayLength = 65, 66, 68
    Decorate, MemberDecorate = 71, 72
    CompositeExtract, CompositeInsert = 81, 82
    SampledImage = 86
    FNegate, FAdd, FSub, FMul = 127, 129, 131, 133
    Label, Return, ReturnValue = 248, 253, 254


class Dec:
    RelaxedPrecision, Block, BufferBlock, RowMajor, ColMajor = 0, 2, 3, 4, 5
    ArrayStride, MatrixStride, BuiltIn, NoPerspective, Flat = 6, 7, 11, 13, 14
    NonWritable, NonReadable, Location, Binding, DescriptorSet, Offset = 24, 25, 30, 33, 34, 35


class SC:  # storage classes
    UniformConstant, Input, Uniform, Output, Private, Function, PushConstant, StorageBuffer = 0, 1, 2, 3, 6, 7, 9, 12


EXECUTION_MODELS = {0: "vertex", 1: "tess_control", 2: "tess_evaluation", 3: "geometry", 4: "fragment", 5: "compute"}
BUILTIN_POSITION = 0

# Opcodes whose operand at the given word index (1-based within the instruction) is a pointer id
# that "uses" a global variable.
_POINTER_USES = {
    Op.Load: (3,), Op.Store: (1,), Op.CopyMemory: (1, 2), Op.AccessChain: (3,),
    Op.InBoundsAccessChain: (3,), Op.ArrayLength: (3,), Op.ImageTexelPointer: (3,),
}


@dataclass
class Instruction:
    """One SPIR-V instruction: opcode and operand words."""

    opcode: int
    operands: list[int]

    def string_at(self, index: int) -> tuple[str, int]:
        """Decode a nul-terminated literal string starting at operand `index`; returns (text, next index)."""
        raw = bytearray()
        i = index
        while i < len(self.operands):
            chunk = struct.pack("<I", self.operands[i])
            i += 1
            if 0 in chunk:
                raw += chunk[: chunk.index(0)]
                break
            raw += chunk
        return raw.decode("utf-8", "replace"), i


@dataclass
class Module:
    """Parsed SPIR-V. Edit `instructions` (and `bound`) then call `to_bytes()`."""

    version: int
    generator: int
    bound: int
    instructions: list[Instruction] = field(default_factory=list)

    # ---- parsing / serialisation -------------------------------------------------------------
    @classmethod
    def from_bytes(cls, data: bytes) -> "Module":
        if len(data) % 4 or len(data) < 20:
            raise ValueError("not a SPIR-V binary (length)")
        words = struct.unpack(f"<{len(data) // 4}I", data)
        if words[0] != MAGIC:
            raise ValueError("not a SPIR-V binary (magic)")
        mod = cls(version=words[1], generator=words[2], bound=words[3])
        i, n = 5, len(words)
        append = mod.instructions.append
        while i < n:
            head = words[i]
            count = head >> 16
            if count == 0:
                raise ValueError(f"corrupt SPIR-V at word {i}")
            append(Instruction(head & 0xFFFF, list(words[i + 1 : i + count])))
            i += count
        return mod

    def to_bytes(self) -> bytes:
        out = [MAGIC, self.version, self.generator, self.bound, 0]
        for ins in self.instructions:
            out.append(((len(ins.operands) + 1) << 16) | ins.opcode)
            out.extend(ins.operands)
        return struct.pack(f"<{len(out)}I", *out)

    def new_id(self) -> int:
        self.bound += 1
        return self.bound - 1

    @property
    def spirv_version(self) -> str:
        return f"{(self.version >> 16) & 0xFF}.{(self.version >> 8) & 0xFF}"

    # ---- indexes ---------------------------------------------------------------------------
    def names(self) -> dict[int, str]:
        return {i.operands[0]: i.string_at(1)[0] for i in self.instructions if i.opcode == Op.Name}

    def member_names(self) -> dict[tuple[int, int], str]:
        return {(i.operands[0], i.operands[1]): i.string_at(2)[0]
                for i in self.instructions if i.opcode == Op.MemberName}

    def decorations(self) -> dict[int, dict[int, list[int]]]:
        out: dict[int, dict[int, list[int]]] = {}
        for i in self.instructions:
            if i.opcode == Op.Decorate:
                out.setdefault(i.operands[0], {})[i.operands[1]] = i.operands[2:]
        return out

    def member_decorations(self) -> dict[tuple[int, int], dict[int, list[int]]]:
        out: dict[tuple[int, int], dict[int, list[int]]] = {}
        for i in self.instructions:
            if i.opcode == Op.MemberDecorate:
                out.setdefault((i.operands[0], i.operands[1]), {})[i.operands[2]] = i.operands[3:]
        return out

    def types(self) -> dict[int, Instruction]:
        """Result id -> declaring instruction, for types and constants."""
        out = {}
        for i in self.instructions:
            if Op.TypeVoid <= i.opcode <= Op.TypeFunction:
                out[i.operands[0]] = i
            elif i.opcode in (Op.Constant, Op.ConstantComposite):
                out[i.operands[1]] = i
        return out

    def global_variables(self) -> list[Instruction]:
        out = []
        for i in self.instructions:
            if i.opcode == Op.Function:
                break
            if i.opcode == Op.Variable:
                out.append(i)
        return out

    def entry_points(self) -> list[tuple[str, str, int]]:
        """(stage, name, function id) for each OpEntryPoint."""
        out = []
        for i in self.instructions:
            if i.opcode == Op.EntryPoint:
                name, _ = i.string_at(2)
                out.append((EXECUTION_MODELS.get(i.operands[0], str(i.operands[0])), name, i.operands[1]))
        return out

    def used_ids(self) -> set[int]:
        """Ids that function bodies reach through loads, stores, access chains and calls."""
        used: set[int] = set()
        in_function = False
        for i in self.instructions:
            if i.opcode == Op.Function:
                in_function = True
            elif not in_function:
                continue
            idx = _POINTER_USES.get(i.opcode)
            if idx:
                for k in idx:
                    if k - 1 < len(i.operands):
                        used.add(i.operands[k - 1])
            elif i.opcode == Op.FunctionCall:
                used.update(i.operands[3:])
        return used

    # ---- editing helpers ---------------------------------------------------------------------
    def set_decoration(self, target: int, decoration: int, value: int) -> None:
        """Set (or add) a one-operand decoration on `target`."""
        for i in self.instructions:
            if i.opcode == Op.Decorate and i.operands[0] == target and i.operands[1] == decoration:
                i.operands[2:] = [value]
                return
        self.instructions.insert(self._annotation_index(), Instruction(Op.Decorate, [target, decoration, value]))

    def set_name(self, target: int, name: str) -> None:
        enc = name.encode() + b"\0"
        enc += b"\0" * (-len(enc) % 4)
        words = list(struct.unpack(f"<{len(enc) // 4}I", enc))
        for i in self.instructions:
            if i.opcode == Op.Name and i.operands[0] == target:
                i.operands[1:] = words
                return
        pos = next(k for k, i in enumerate(self.instructions) if i.opcode in (Op.Decorate, Op.MemberDecorate)
                   or Op.TypeVoid <= i.opcode <= Op.TypeFunction)
        self.instructions.insert(pos, Instruction(Op.Name, [target] + words))

    def _annotation_index(self) -> int:
        for k, i in enumerate(self.instructions):
            if Op.TypeVoid <= i.opcode <= Op.TypeFunction or i.opcode in (Op.Constant, Op.Variable):
                return k
        return len(self.instructions)

    def _globals_end(self) -> int:
        for k, i in enumerate(self.instructions):
            if i.opcode == Op.Function:
                return k
        return len(self.instructions)

    def find_or_add_type(self, opcode: int, *operands: int) -> int:
        """The id of an existing type declared as `opcode operands…`, else a newly appended one."""
        for i in self.instructions:
            if i.opcode == opcode and i.operands[1:] == list(operands):
                return i.operands[0]
        new = self.new_id()
        self.instructions.insert(self._globals_end(), Instruction(opcode, [new, *operands]))
        return new

    def add_constant(self, type_id: int, word: int) -> int:
        for i in self.instructions:
            if i.opcode == Op.Constant and i.operands[0] == type_id and i.operands[2:] == [word]:
                return i.operands[1]
        new = self.new_id()
        self.instructions.insert(self._globals_end(), Instruction(Op.Constant, [type_id, new, word]))
        return new
