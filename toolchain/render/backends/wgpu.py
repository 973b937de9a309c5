"""wgpu: wgpu-py (wgpu-native) on its Vulkan backend over lavapipe.

Context creation (`_create_context`): the Vulkan loader is pointed at lavapipe's ICD (as in
`lavapipe`), the wgpu-native instance is limited to the Vulkan backend (`set_instance_extras`), then `wgpu.gpu.enumerate_adapters_sync()` is
searched for the adapter whose info names llvmpipe/lavapipe with backend_type Vulkan (any
llvmpipe adapter second; `request_adapter_sync(force_fallback_adapter=True)` last), and a device
is requested from it. Targets (`_create_target`): an rgba8unorm texture (RENDER_ATTACHMENT |
COPY_SRC) + depth32float; `_readback` uses `queue.read_texture` (row padding removed) ->
uint8 (H, W, 4), top row first.

Note: this module is named `wgpu` inside `toolchain.render.backends`; `from __future__ import
annotations` plus absolute imports mean `import wgpu` below is the wgpu-py package.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass

import numpy as np

from toolchain.render.backends import RendererUnavailable, clear_params, output_path, use_lavapipe_icd

NAME = "wgpu"
TARGETS = ("wgsl", "wgsl-wgpu")
INSTALL = "renderer wgpu unavailable: install mesa-vulkan-drivers libvulkan1 (and the Python package wgpu)"


def _wgpu():
    use_lavapipe_icd()
    os.environ.setdefault("WGPU_BACKEND_TYPE", "Vulkan")
    try:
        import wgpu  # the wgpu-py package (absolute import)
    except (ImportError, OSError) as e:
        raise RendererUnavailable(f"{INSTALL} ({type(e).__name__}: {e})") from None
    try:  # only the Vulkan backend: skips probing EGL/GL adapters (faster, and no second llvmpipe adapter)
        from wgpu.backends.wgpu_native.extras import set_instance_extras
        set_instance_extras(backends=["Vulkan"])
    except Exception:  # noqa: BLE001 — older wgpu-py, or the instance already exists: enumerate all
        pass
    return wgpu


@dataclass
class WgpuContext:
    wgpu: object
    adapter: object
    device: object
    info: dict

    def destroy(self) -> None:
        try:
            self.device.destroy()
        except Exception:  # noqa: BLE001
            pass


def _is_lavapipe(info) -> bool:
    text = f"{info.get('device', '')} {info.get('vendor', '')} {info.get('description', '')}".lower()
    return "llvmpipe" in text or "lavapipe" in text


def _create_context() -> WgpuContext:
    wgpu = _wgpu()
    try:
        adapters = wgpu.gpu.enumerate_adapters_sync()
    except Exception as e:  # noqa: BLE001
        raise RendererUnavailable(f"{INSTALL} (enumerate_adapters failed: {type(e).__name__}: {e})") from None
    seen = [f"{a.info.get('device', '?')} [{a.info.get('backend_type', '?')}]" for a in adapters]
    chosen = next((a for a in adapters if _is_lavapipe(a.info) and a.info.get("backend_type") == "Vulkan"), None)
    chosen = chosen or next((a for a in adapters if _is_lavapipe(a.info)), None)
    if chosen is None:
        try:
            a = wgpu.gpu.request_adapter_sync(force_fallback_adapter=True)
            if a is not None and _is_lavapipe(a.info):
                chosen = a
        except Exception:  # noqa: BLE001
            pass
    if chosen is None:
        raise RendererUnavailable(f"{INSTALL} (no llvmpipe/lavapipe adapter; adapters: {seen or 'none'})")
    device = chosen.request_device_sync()
    return WgpuContext(wgpu, chosen, device, dict(chosen.info))


@dataclass
class Target:
    width: int
    height: int
    color: object
    depth: object | None
    format: str


def _create_target(c: WgpuContext, w: int, h: int, *, depth: bool = True) -> Target:
    wgpu = c.wgpu
    color = c.device.create_texture(size=(w, h, 1), format=wgpu.TextureFormat.rgba8unorm,
                                    usage=wgpu.TextureUsage.RENDER_ATTACHMENT | wgpu.TextureUsage.COPY_SRC)
    d = None
    if depth:
        d = c.device.create_texture(size=(w, h, 1), format=wgpu.TextureFormat.depth32float,
                                    usage=wgpu.TextureUsage.RENDER_ATTACHMENT)
    return Target(w, h, color, d, "rgba8unorm")


def begin_render_pass(c: WgpuContext, encoder, target: Target, clear):
    wgpu = c.wgpu
    kw = {}
    if target.depth is not None:
        kw["depth_stencil_attachment"] = {"view": target.depth.create_view(), "depth_clear_value": 1.0,
                                          "depth_load_op": wgpu.LoadOp.clear, "depth_store_op": wgpu.StoreOp.discard}
    return encoder.begin_render_pass(color_attachments=[{
        "view": target.color.create_view(), "resolve_target": None, "clear_value": tuple(clear),
        "load_op": wgpu.LoadOp.clear, "store_op": wgpu.StoreOp.store}], **kw)


def _readback(c: WgpuContext, target: Target) -> np.ndarray:
    w, h = target.width, target.height
    data = c.device.queue.read_texture({"texture": target.color, "mip_level": 0, "origin": (0, 0, 0)},
                                       {"offset": 0, "bytes_per_row": w * 4}, (w, h, 1))
    arr = np.frombuffer(bytes(data), np.uint8)
    row = arr.size // h
    return arr.reshape(h, row)[:, :w * 4].reshape(h, w, 4).copy()


def _info(c: WgpuContext, init_ms: float) -> dict:
    i = c.info
    return {"renderer": NAME, "device": i.get("device", ""), "driver": i.get("description", ""),
            "api_version": f"wgpu-py {c.wgpu.__version__} ({i.get('backend_type', '?')} backend)",
            "adapter": {k: (v if isinstance(v, (str, int, float, bool)) else str(v)) for k, v in i.items()},
            "init_ms": round(init_ms, 3)}


def probe() -> dict:
    t0 = time.perf_counter()
    c = _create_context()
    ms = (time.perf_counter() - t0) * 1000.0
    try:
        return _info(c, ms)
    finally:
        c.destroy()


def render(request: dict) -> dict:
    op = request.get("op", "probe")
    if op == "probe":
        return probe()
    if op == "clear":
        from toolchain.render.compare import write_png
        w, h, clear = clear_params(request)
        out = output_path(request, NAME, "clear")
        t0 = time.perf_counter()
        c = _create_context()
        init_ms = (time.perf_counter() - t0) * 1000.0
        try:
            t1 = time.perf_counter()
            target = _create_target(c, w, h)
            enc = c.device.create_command_encoder()
            rp = begin_render_pass(c, enc, target, clear)
            rp.end()
            c.device.queue.submit([enc.finish()])
            img = _readback(c, target)
            render_ms = (time.perf_counter() - t1) * 1000.0
            write_png(out, img)
            return {**_info(c, init_ms), "image": out, "width": w, "height": h, "render_ms": round(render_ms, 3)}
        finally:
            c.destroy()
    raise ValueError(f"renderer {NAME}: unsupported op {op!r} (supported: probe, clear)")
