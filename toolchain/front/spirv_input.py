"""SPIR-V modules as a source (`prism compile shader.frag.spv`, or a vertex + fragment pair of them):
SPIR-V in, every other target out, as SPIRV-Cross and naga users do.

Each file is read through the front door (a regular file, at most `MAX_SOURCE_BYTES`), must be a
whole number of 32-bit words starting with the SPIR-V magic (little-endian), and is validated by
spirv-val in the native core for the Vulkan environment asked for, before anything else reads it.
Its stage comes from its one `OpEntryPoint` (Vertex, Fragment, GLCompute, Geometry); the program is
named after the file's stem (`lit.frag.spv` -> `lit`). Reflection comes from the module itself (the
hub reads bindings and interfaces from SPIR-V whatever the source was). The module's clip space is
Vulkan's (y down, z 0..1): the spirv target gets no fix-up and the GL targets get theirs, so Prism's
own spirv outputs compiled again give the other targets' outputs of the original source.
"""
from __future__ import annotations

import os
import struct

from .._native_loader import native
from ..errors import error
from .model import ProgramSource, SourceUnit, StageSource, empty_options
from .reading import _read_bytes, clip

MAGIC = 0x07230203
OP_ENTRY_POINT = 15
EXECUTION_MODELS = {0: "vertex", 3: "geometry", 4: "fragment", 5: "compute"}


def is_spirv_path(path) -> bool:
    return str(path).lower().endswith(".spv")


def _program_name(path: str) -> str:
    name = os.path.basename(path)
    while True:  # lit.frag.spv -> lit
        stem, ext = os.path.splitext(name)
        if not ext:
            return stem
        name = stem


def _entry_points(path: str, data: bytes) -> list[tuple[str, str]]:
    """(stage, entry point name) of every OpEntryPoint of a module spirv-val accepted."""
    words = struct.unpack(f"<{len(data) // 4}I", data)
    out, i = [], 5
    while i < len(words):
        count, op = words[i] >> 16, words[i] & 0xFFFF
        if count == 0:
            break
        if op == OP_ENTRY_POINT:
            model = words[i + 1]
            raw = struct.pack(f"<{count - 3}I", *words[i + 3:i + count])
            name = raw.split(b"\0", 1)[0].decode("utf-8", "replace")
            if model not in EXECUTION_MODELS:
                raise error(path, 0, 0, f"entry point '{clip(name)}' has execution model {model}, which Prism "
                                        f"does not compile (vertex, fragment, compute or geometry)")
            out.append((EXECUTION_MODELS[model], name))
        i += count
    return out


def load_spirv_stage(path: str, vulkan_version: str) -> tuple[StageSource, bytes]:
    try:
        data = _read_bytes(path)
    except OSError as e:
        raise error(path, 0, 0, f"cannot read file: {e.strerror}") from None
    if len(data) < 20 or len(data) % 4 or struct.unpack_from("<I", data)[0] != MAGIC:
        raise error(path, 0, 0, "not a SPIR-V module (expected 32-bit words starting with the magic number "
                                "0x07230203, little-endian)")
    problem = native().spirv_validate(data, "vulkan" + vulkan_version)
    if problem:
        raise error(path, 0, 0, f"spirv-val rejected the module (Vulkan {vulkan_version}): {problem}")
    entries = _entry_points(path, data)
    if len(entries) != 1:
        raise error(path, 0, 0, f"a SPIR-V source must have one entry point, this one has {len(entries)}"
                                f"{': ' + ', '.join(f'{n} ({s})' for s, n in entries) if entries else ''}")
    stage, name = entries[0]
    st = StageSource(name, stage, "", [], empty_options(), path)
    st.spirv = data
    return st, data


def load_spirv(paths, vulkan_version: str = "1.1") -> SourceUnit:
    """One program from one SPIR-V module, or from one module per stage."""
    paths = [str(p) for p in ([paths] if isinstance(paths, (str, os.PathLike)) else paths)]
    stages: dict[str, StageSource] = {}
    for p in paths:
        st, _ = load_spirv_stage(p, vulkan_version)
        if st.stage in stages:
            raise error(p, 0, 0, f"two {st.stage} modules given ('{stages[st.stage].file}' and '{p}')")
        stages[st.stage] = st
    if "compute" in stages and len(stages) > 1:
        raise error(stages["compute"].file, 0, 0, "a compute module cannot be combined with graphics stages")
    order = [s for s in ("vertex", "geometry", "fragment", "compute") if s in stages]
    first = stages[order[0]]
    name = _program_name(first.file)
    if not name.isidentifier():
        name = "program"
    prog = ProgramSource(name, {s: stages[s] for s in order}, first.file, 1, [])
    return SourceUnit(path=first.file, kind="spirv", module=name, programs=[prog],
                      dependencies=[os.path.abspath(p) for p in paths])
