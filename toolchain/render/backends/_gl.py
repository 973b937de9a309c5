"""Shared moderngl pieces for the GL renderers (osmesa, egl): offscreen RGBA8 target and readback."""
from __future__ import annotations

import numpy as np


def create_target(ctx, w: int, h: int, *, depth: bool = True):
    """An FBO with an RGBA8 colour renderbuffer (+ 32-bit float depth), bound and with the viewport set."""
    color = ctx.renderbuffer((w, h), components=4, dtype="f1")
    depth_rb = ctx.depth_renderbuffer((w, h)) if depth else None
    fbo = ctx.framebuffer(color_attachments=[color], depth_attachment=depth_rb)
    fbo.use()
    fbo.viewport = (0, 0, w, h)
    return fbo


def readback(fbo, w: int, h: int) -> np.ndarray:
    """uint8 (H, W, 4), row 0 = top of the image (GL's rows start at the bottom, so flip)."""
    data = fbo.read(viewport=(0, 0, w, h), components=4, alignment=1, dtype="f1")
    return np.frombuffer(data, np.uint8).reshape(h, w, 4)[::-1].copy()


def gl_info(ctx) -> dict:
    info = ctx.info
    return {"device": info.get("GL_RENDERER", ""), "driver": f"{info.get('GL_VENDOR', '')} {info.get('GL_VERSION', '')}".strip(),
            "api_version": f"{ctx.version_code // 100}.{ctx.version_code % 100 // 10}"}
