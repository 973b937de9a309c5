"""What the WGSL emitter does to hub SPIR-V before naga, and to naga's WGSL after it, so that portable
WGSL is accepted by naga and by Tint (Chromium's WebGPU compiler) alike.

- Functions taking a texture or sampler (`float pcf(sampler2DShadow s, ...)`, sokol's
  `sample_shadow_pcf(texture2D t, sampler s, ...)`): naga rejects the split sampler reaching a function
  parameter ("Function [1] 'sample_shadow_pcf(t21;p1;vf3;' is invalid"). Inlining every call into
  the entry point (SPIRV-Tools' exhaustive inliner) leaves only the globals, which WGSL passes well.
- `textureSample` in non-uniform control flow: naga accepts it, Tint rejects it. Every module starts
  with `diagnostic(off, derivative_uniformity);` (as sokol-shdc's WGSL does); the derivatives are
  then undefined only where the source's already were.
"""
from __future__ import annotations

from .._native_loader import native
from ..hub.spirv import Module, Op

DIAGNOSTIC = "diagnostic(off, derivative_uniformity);\n"
_OPAQUE = (Op.TypeImage, Op.TypeSampler, Op.TypeSampledImage)


def takes_resources(mod: Module) -> bool:
    """Whether some function has a texture, sampler or combined parameter (or a pointer to one)."""
    types = mod.types()
    for ins in mod.instructions:
        if ins.opcode != Op.FunctionParameter:
            continue
        t = types.get(ins.operands[0])
        if t is not None and t.opcode == Op.TypePointer:
            t = types.get(t.operands[2])
        if t is not None and t.opcode in _OPAQUE:
            return True
    return False


def inline_resource_functions(spirv: bytes, env: str) -> bytes:
    """`spirv` with every function call inlined when a function takes a texture or sampler."""
    if not takes_resources(Module.from_bytes(spirv)):
        return spirv
    return native().spirv_run_passes(spirv, ["--inline-entry-points-exhaustive", "--eliminate-dead-functions"], env)


def with_diagnostics(code: str) -> str:
    return code if code.startswith(DIAGNOSTIC) else DIAGNOSTIC + code
