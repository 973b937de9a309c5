"""Vulkan GLSL stage files (`.vert` / `.frag` / `.comp`).

One ProgramSource named after the file stem (for a pair, the common stem; when the stems differ,
the vertex file's stem). No location rewriting: Vulkan GLSL has explicit locations and glslang
reports missing ones itself. A file without `#version` gets `#version 450` prepended (the
line_map maps it to line 1).
"""
from __future__ import annotations

import os
import re

from ..errors import error
from . import limits
from .includes import expand_includes
from .reading import STDIN, clip, read_utf8
from .model import ProgramSource, SourceUnit, StageSource, empty_options

STAGE_EXTENSIONS = {".vert": "vertex", ".frag": "fragment", ".comp": "compute", ".geom": "geometry"}
_VERSION_RE = re.compile(r"^[ \t]*#[ \t]*version\b", re.M)


def _stem(path: str) -> str:
    """The program name of a stage file: its stem (`<stdin>` is a program named "stdin")."""
    return "stdin" if path == STDIN else os.path.splitext(os.path.basename(path))[0]


def load_stage_file(path, include_dirs=(), stage: str | None = None) -> StageSource:
    """Read one stage file into a StageSource (stage from the extension unless given; `#include` expanded)."""
    path = str(path)
    ext = os.path.splitext(path)[1].lower()
    stage = stage or STAGE_EXTENSIONS.get(ext)
    if stage is None:
        raise error(path, 0, 0, f"unknown stage file extension '{clip(ext)}' (expected .vert, .frag, .comp or .geom)")
    text = read_utf8(path)
    limits.check_glsl(text, limits.text_locator(path, text))
    lines, line_map, _deps = expand_includes(path, include_dirs, text=text)
    if not any(ln.strip() for ln in lines):
        raise error(path, 0, 0, "file is empty")
    if not _VERSION_RE.search("\n".join(lines)):
        lines.insert(0, "#version 450")
        line_map.insert(0, (path, 1))
    glsl = "\n".join(lines) + "\n"
    return StageSource(os.path.basename(path), stage, glsl, line_map, empty_options(), path)


def load_stage_files(paths, include_dirs=(), stage: str | None = None) -> SourceUnit:
    """One program from one or more stage files (at most one per stage; compute stands alone).
    `stage`: the stage of the one file given, whatever its suffix (`prism compile -S`)."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    paths = [str(p) for p in paths]
    if not paths:
        raise ValueError("load_stage_files: no paths given")
    stages: dict[str, StageSource] = {}
    for p in paths:
        ext = os.path.splitext(p)[1].lower()
        kind = stage or STAGE_EXTENSIONS.get(ext)
        if kind is None:
            raise error(p, 0, 0, f"unknown stage file extension '{clip(ext)}' (expected .vert, .frag, .comp or "
                                 f".geom, or give the stage with -S)")
        if kind in stages:
            raise error(p, 0, 0, f"two {kind} stage files given ('{stages[kind].file}' and '{p}')")
        stages[kind] = load_stage_file(p, include_dirs, stage=kind)
    if "compute" in stages and len(stages) > 1:
        raise error(stages["compute"].file, 0, 0, "a .comp file cannot be combined with graphics stage files")
    stems = {_stem(p) for p in paths}
    first = next(stages[s] for s in ("vertex", "compute", "geometry", "fragment") if s in stages)
    name = stems.pop() if len(stems) == 1 else _stem(first.file)
    order = [s for s in ("vertex", "geometry", "fragment", "compute") if s in stages]
    prog = ProgramSource(name, {s: stages[s] for s in order}, first.file, 1, [])
    return SourceUnit(
        path=first.file,
        kind="stages",
        module=name,
        programs=[prog],
        dependencies=[d for s in order for d in expand_includes(stages[s].file, include_dirs)[2]],
    )
