"""Source front-end: turns a shader source file into a `SourceUnit`.

    load_source(path, *, include_dirs=(), defines={}) -> SourceUnit

dispatches on the extension (`toolchain.front.load`): `.glsl` (annotated GLSL, sokol-shdc syntax;
without annotations a GL-style stage), `.vert`/`.frag`/`.comp` (Vulkan GLSL stage files; a list of
paths makes one program of a .vert+.frag pair), `.vs`/`.fs`/`.gs`/`.vsh`/`.fsh` and
`.vert`/`.frag`/`.geom` written for OpenGL (GL-style, toolchain.front.glstyle), `.wgsl`.
`defines` are not applied here: the compiler passes them to glslang.

The names below load on first use, so that a light submodule (`front.reading`, `front.model`) is
imported without the readers' regular expressions.
"""
from __future__ import annotations

__all__ = [
    "load_source", "load_annotated", "load_glstyle", "load_stage_files", "load_stage_file", "load_wgsl",
    "SourceUnit", "ProgramSource", "StageSource", "PipelineLine",
]


def __getattr__(name: str):
    if name in __all__:
        from . import load

        return getattr(load, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
