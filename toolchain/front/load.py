"""The front end's entry point: `load_source` dispatches a source file to its reader.

    load_source(path, *, include_dirs=(), defines={}) -> SourceUnit

dispatches on the extension: `.glsl` (annotated GLSL, sokol-shdc syntax; without annotations a GL-style
stage), `.vert`/`.frag`/`.comp` (Vulkan GLSL stage files; a list of paths makes one program of a
.vert+.frag pair), `.vs`/`.fs`/`.gs`/`.vsh`/`.fsh` and `.vert`/`.frag`/`.geom` written for OpenGL
(GL-style, toolchain.front.glstyle), `.wgsl`.
`defines` are not applied here: the compiler passes them to glslang.
"""
from __future__ import annotations

import os

from ..errors import error
from .annotated import load_annotated
from .glstyle import GL_ONLY_EXTENSIONS, is_annotated, is_gl_style, load_glstyle
from .reading import clip, read_utf8
from .model import PipelineLine, ProgramSource, SourceUnit, StageSource
from .stagefiles import STAGE_EXTENSIONS, load_stage_file, load_stage_files
from .wgsl import load_wgsl

__all__ = [
    "load_source", "load_annotated", "load_glstyle", "load_stage_files", "load_stage_file", "load_wgsl",
    "SourceUnit", "ProgramSource", "StageSource", "PipelineLine",
]


def load_source(path, *, include_dirs=(), defines={},  # noqa: B006 - never mutated
                allow_include_outside: bool = False) -> SourceUnit:
    """Load one source. `path` may also be a list/tuple of stage files (e.g. a .vert + .frag pair).
    `allow_include_outside`: let `@include` read files outside the source's project and `include_dirs`."""
    if isinstance(path, (list, tuple)):
        if len(path) == 1:
            path = path[0]
        elif any(is_gl_style(str(p)) for p in path):
            return load_glstyle(path, include_dirs)
        else:
            return load_stage_files(path, include_dirs)
    p = str(path)
    ext = os.path.splitext(p)[1].lower()
    if ext == ".glsl":
        if not os.path.isfile(p) or is_annotated(read_utf8(p)):
            return load_annotated(p, include_dirs=include_dirs, defines=defines,
                                  allow_include_outside=allow_include_outside)
        return load_glstyle([p], include_dirs)
    if ext in GL_ONLY_EXTENSIONS or (ext in STAGE_EXTENSIONS and is_gl_style(p)):
        return load_glstyle([p], include_dirs)
    if ext in STAGE_EXTENSIONS:
        return load_stage_files([p], include_dirs)
    if ext == ".wgsl":
        return load_wgsl(p)
    raise error(p, 0, 0, f"unknown source file extension '{clip(ext)}' (expected .glsl, .vert, .frag, .comp, .geom, .vs, .fs, .gs, .vsh, .fsh or .wgsl)")
