"""`spirv` emitter: the hub SPIR-V with Vulkan's clip-space fix-up, validated by SPIRV-Tools."""
from __future__ import annotations

from ..hub.passes import clip_space_fixup
from ..hub.spirv import Module
from . import EmitRequest, Emitted
from .._native_loader import native


def emit(req: EmitRequest) -> Emitted:
    data = req.spirv
    if req.stage == "vertex" and (req.fixup["flip_y"] or req.fixup["z"]):
        mod = Module.from_bytes(data)
        clip_space_fixup(mod, flip_y=req.fixup["flip_y"], z=req.fixup["z"])
        data = mod.to_bytes()
    env = "vulkan" + req.target.options.get("vulkan", "1.1")
    if req.options is not None and req.options.vulkan_version:
        env = "vulkan" + req.options.vulkan_version
    problem = native().spirv_validate(data, env)
    if problem:
        raise RuntimeError(f"spirv-val rejected the {req.stage} SPIR-V: {problem}")
    return Emitted(code=data, entry="main")


def binding_table(program: dict, target) -> dict:
    return {r["name"]: {"set": r["set"], "binding": r["binding"]} for r in _resources(program)}


def _resources(program: dict):
    for key in ("uniform_blocks", "storage_buffers", "textures", "storage_images", "samplers"):
        yield from program.get(key, [])
