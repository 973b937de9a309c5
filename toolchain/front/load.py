"""The front end's entry point: `load_source` dispatches a source file to its reader.

    load_source(path, *, include_dirs=(), defines={}) -> SourceUnit

dispatches on the extension: `.glsl` (annotated GLSL, sokol-shdc syntax; without annotations a GL-style
stage), `.vert`/`.frag`/`.comp` (Vulkan GLSL stage files; a list of paths makes one program of a
.vert+.frag pair), `.vs`/`.fs`/`.gs`/`.vsh`/`.fsh` and `.vert`/`.frag`/`.geom` written for OpenGL
(GL-style, toolchain.front.glstyle), `.wgsl`, `.hlsl` (and `language="hlsl"`, `-x hlsl`: toolchain.front.hlsl),
`.spv` (SPIR-V modules), `-` (stdin).
`defines` are not applied here: the compiler passes them to glslang.
"""
from __future__ import annotations

import os
import re

from ..errors import error
from .annotated import load_annotated
from .reading import STDIN, clip, is_hlsl_path, read_utf8
from .model import PipelineLine, ProgramSource, SourceUnit, StageSource
from .spirv_input import is_spirv_path, load_spirv
from .stagefiles import STAGE_EXTENSIONS, load_stage_file, load_stage_files

__all__ = [
    "load_source", "load_annotated", "load_glstyle", "load_stage_files", "load_stage_file", "load_wgsl",
    "SourceUnit", "ProgramSource", "StageSource", "PipelineLine",
]
_ANNOTATION = re.compile(r"^[ \t]*(?:#[ \t]*pragma[ \t]+(?:sokol|prism)[ \t]+)?@[A-Za-z_]", re.M)


def __getattr__(name: str):
    if name == "load_glstyle":  # the GL-style and WGSL readers load when a source needs them
        from .glstyle import load_glstyle

        return load_glstyle
    if name == "load_wgsl":
        from .wgsl import load_wgsl

        return load_wgsl
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def is_annotated(text: str) -> bool:
    """Whether a `.glsl` file uses Prism's / sokol-shdc's annotations (then it is not GL-style)."""
    # any sokol/Prism tag at a line start (a file of only `@include`s is annotated too); GLSL has no `@`
    return _ANNOTATION.search(text) is not None


def load_source(path, *, include_dirs=(), defines={},  # noqa: B006 - never mutated
                allow_include_outside: bool = False, stage: str | None = None,
                vulkan_version: str = "1.1", entries=(), profile: str | None = None,
                language: str | None = None) -> SourceUnit:
    """Load one source. `path` may also be a list/tuple of stage files (e.g. a .vert + .frag pair).
    `allow_include_outside`: let `@include` read files outside the source's project and `include_dirs`.
    `stage` (`prism compile -S`): the one source is a Vulkan GLSL stage file of that stage, whatever its
    suffix. `<stdin>` (see `reading.provide`) is that, or annotated GLSL. `.spv` files are SPIR-V modules
    (`front.spirv_input`, validated for Vulkan `vulkan_version`)."""
    paths = [path] if isinstance(path, (str, os.PathLike)) else list(path)
    if language == "hlsl" or any(is_hlsl_path(p) for p in paths):
        from .hlsl import load_hlsl  # `.hlsl`, `-x hlsl`: glslang's HLSL front end (front.hlsl)

        return load_hlsl(paths, entries, profile, stage, x_hlsl=language == "hlsl")
    if entries or profile:
        raise error("<command line>", 0, 0, f"{'-E' if entries else '-T'} names an HLSL entry point or profile "
                                             f"(DXC's meaning; Prism has no preprocess-only mode): it needs an HLSL "
                                             f"source (.hlsl, or -x hlsl)")
    if any(is_spirv_path(p) for p in paths):
        if not all(is_spirv_path(p) for p in paths):
            raise error(str(paths[0]), 0, 0, "SPIR-V modules (.spv) cannot be combined with other source files")
        return load_spirv(paths, vulkan_version)
    if stage is not None:
        paths = [path] if isinstance(path, (str, os.PathLike)) else list(path)
        if len(paths) != 1:
            raise error("", 0, 0, f"-S {stage} names the stage of one source file, not of {len(paths)}")
        return load_stage_files(paths, include_dirs, stage=stage)
    if str(path) == STDIN:
        if is_annotated(read_utf8(STDIN)):
            return load_annotated(STDIN, include_dirs=include_dirs, defines=defines,
                                  allow_include_outside=allow_include_outside)
        raise error(STDIN, 0, 0, "a source read from standard input needs -S STAGE (vert, frag, comp, geom) "
                                 "unless it is annotated GLSL (@vs/@fs/@program)")
    if isinstance(path, (list, tuple)):
        if len(path) == 1:
            path = path[0]
        else:
            from .glstyle import is_gl_style, load_glstyle

            if any(is_gl_style(str(p)) for p in path):
                return load_glstyle(path, include_dirs, defines)
            return load_stage_files(path, include_dirs)
    p = str(path)
    ext = os.path.splitext(p)[1].lower()
    if ext == ".glsl" and (not os.path.isfile(p) or is_annotated(read_utf8(p))):
        return load_annotated(p, include_dirs=include_dirs, defines=defines,
                              allow_include_outside=allow_include_outside)
    if ext == ".wgsl":
        from .wgsl import load_wgsl

        return load_wgsl(p)
    from .glstyle import GL_ONLY_EXTENSIONS, is_gl_style, load_glstyle  # (its scanner: not for annotated GLSL)

    if ext == ".glsl":
        return load_glstyle([p], include_dirs, defines)
    if ext in GL_ONLY_EXTENSIONS or (ext in STAGE_EXTENSIONS and is_gl_style(p)):
        return load_glstyle([p], include_dirs, defines)
    if ext in STAGE_EXTENSIONS:
        return load_stage_files([p], include_dirs)
    raise error(p, 0, 0, f"unknown source file extension '{clip(ext)}' (expected .glsl, .vert, .frag, .comp, .geom, .vs, .fs, .gs, .vsh, .fsh, .wgsl, .hlsl or .spv; -S STAGE for a stage file of another suffix)")
