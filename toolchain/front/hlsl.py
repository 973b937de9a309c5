"""HLSL sources (docs/hlsl.md): kept as text for glslang's HLSL front end; this reader finds the entry
points, their stages, and the semantic of every stage input and output.

    load_hlsl(paths, entries=(), profile=None, stage=None) -> SourceUnit (kind "hlsl")

Entry points: those named with `-E` (DXC's meaning), else every function with a `[shader("…")]`
attribute, else the conventional names (`VSMain`/`PSMain`/`CSMain`, `vs_main`/`ps_main`/`fs_main`/
`cs_main`, `main`). A stage comes from the attribute, the name, `-T PROFILE` (`vs_6_0`, `ps_5_0`),
`-S STAGE`, the file's inner suffix (`x.vert.hlsl`, `x.ps.hlsl`; with `-x hlsl` the suffix `.vert`),
`[numthreads]`, or the signature (an `SV_Target` result: pixel; an `SV_Position` result: vertex).
Entry points are grouped into programs as WGSL's are (front.wgsl.programs); several files with one
entry point each make one program.
"""
from __future__ import annotations

import os
import re

from ..errors import error
from .model import ProgramSource, SourceUnit, StageSource, empty_options
from .reading import STDIN, clip, is_hlsl_path, read_utf8
from .wgsl import programs as group_programs

PROFILE_STAGES = {"vs": "vertex", "ps": "fragment", "cs": "compute", "gs": "geometry"}
_ATTR_STAGES = {"vertex": "vertex", "pixel": "fragment", "fragment": "fragment", "compute": "compute",
                "geometry": "geometry"}
_SUFFIX_STAGES = {"vert": "vertex", "vs": "vertex", "vertex": "vertex", "frag": "fragment", "ps": "fragment",
                  "fs": "fragment", "pixel": "fragment", "fragment": "fragment", "comp": "compute", "cs": "compute",
                  "compute": "compute", "geom": "geometry", "gs": "geometry"}
_NAME_STAGE = [(re.compile(r"^(?:vs|vert|vertex)_?main$|^main_?(?:vs|vert|vertex)$|^(?:vs|vert)$", re.I), "vertex"),
               (re.compile(r"^(?:ps|fs|frag|fragment|pixel)_?main$|^main_?(?:ps|fs|frag|pixel)$|^(?:ps|fs|frag)$",
                           re.I), "fragment"),
               (re.compile(r"^(?:cs|comp|compute)_?main$|^main_?(?:cs|comp)$|^cs$", re.I), "compute")]
_COMMENT_RE = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)", re.S)
_FUNC_RE = re.compile(r"\b([A-Za-z_][\w:<>, ]*?)\s+([A-Za-z_]\w*)\s*\(([^(){};]*(?:\([^(){};]*\)[^(){};]*)*)\)"
                      r"\s*(?::\s*([A-Za-z_]\w*))?\s*\{")
_STRUCT_RE = re.compile(r"\bstruct\s+([A-Za-z_]\w*)\s*\{([^{}]*)\}")
_LOCATION_RE = re.compile(r"\[\[\s*vk::location\s*\(\s*(\d+)\s*\)\s*\]\]")
_DECL_RE = re.compile(r"(?:\[\[[^\]]*\]\]\s*)*((?:\b(?:in|out|inout|uniform|nointerpolation|linear|centroid|"
                      r"noperspective|sample|precise|const)\s+)*)([A-Za-z_]\w*(?:\s*<[^>]*>)?)\s+([A-Za-z_]\w*)"
                      r"\s*(\[[^\]]*\])?\s*(?::\s*([A-Za-z_]\w*))?\s*$")
_KEYWORDS = {"if", "for", "while", "switch", "return", "else", "do"}


def _blank(m: re.Match) -> str:
    return "".join(c if c == "\n" else " " for c in m.group(0))


def profile_stage(profile: str) -> str:
    """The stage of a DXC/FXC profile (`vs_6_0`, `ps_5_0`, `cs_5_1`)."""
    m = re.fullmatch(r"(vs|ps|cs|gs)_\d+_\d+", profile.strip().lower())
    if m is None:
        raise error("<command line>", 0, 0, f"-T {clip(profile)}: not a profile Prism takes (vs_X_Y, ps_X_Y, cs_X_Y "
                                            f"or gs_X_Y, as DXC and FXC spell them)")
    return PROFILE_STAGES[m.group(1)]


def _split_params(text: str) -> list[str]:
    out, depth, cur = [], 0, ""
    for c in text:
        if c in "<(":
            depth += 1
        elif c in ">)":
            depth -= 1
        if c == "," and depth == 0:
            out.append(cur)
            cur = ""
        else:
            cur += c
    return [p.strip() for p in out + [cur] if p.strip()]


def _semantic(sem: str | None) -> dict | None:
    """`TEXCOORD1` -> {"name": "TEXCOORD", "index": 1} (DXC's split: trailing digits are the index)."""
    if not sem:
        return None
    m = re.fullmatch(r"(.*?)(\d*)", sem)
    return {"name": m.group(1).upper() if m.group(1).upper().startswith("SV_") else m.group(1),
            "index": int(m.group(2) or 0)}


def _members(body: str) -> list[dict]:
    out = []
    for piece in body.split(";"):
        loc = _LOCATION_RE.search(piece)
        m = _DECL_RE.search(piece.strip())
        if m:
            out.append({"name": m.group(3), "type": m.group(2), "semantic": _semantic(m.group(5)),
                        **({"location": int(loc.group(1))} if loc else {})})
    return out


class _Function:
    def __init__(self, m: re.Match, code: str, structs: dict[str, list[dict]]):
        self.name, self.result, self.result_semantic = m.group(2), m.group(1).split()[-1], m.group(4)
        self.line = code.count("\n", 0, m.start()) + 1
        head = code[max(code.rfind("}", 0, m.start()), code.rfind(";", 0, m.start())) + 1:m.start()]
        attr = re.search(r"\[\s*shader\s*\(\s*\"(\w+)\"\s*\)\s*\]", head)
        self.attr_stage = _ATTR_STAGES.get(attr.group(1).lower()) if attr else None
        self.numthreads = re.search(r"\[\s*numthreads\b", head) is not None
        self.params = []
        for p in _split_params(m.group(3)):
            loc = _LOCATION_RE.search(p)
            d = _DECL_RE.search(p)
            if d:
                self.params.append({"name": d.group(3), "type": d.group(2), "out": "out" in d.group(1).split(),
                                    "semantic": _semantic(d.group(5)),
                                    **({"location": int(loc.group(1))} if loc else {})})
        self.structs = structs

    def semantics(self) -> dict[str, dict]:
        """SPIR-V interface variable name (as glslang's HLSL front end names it) -> the HLSL semantic."""
        out: dict[str, dict] = {}
        for p in self.params:
            if p["type"] in self.structs:
                for mem in self.structs[p["type"]]:
                    if mem["semantic"]:
                        out[f"{p['name']}.{mem['name']}"] = mem["semantic"]
            elif p["semantic"]:
                out[p["name"]] = p["semantic"]
        if self.result in self.structs:
            for mem in self.structs[self.result]:
                if mem["semantic"]:
                    out[f"@entryPointOutput.{mem['name']}"] = mem["semantic"]
        elif self.result_semantic:
            out["@entryPointOutput"] = _semantic(self.result_semantic)
        return out

    def guessed_stage(self) -> str | None:
        if self.numthreads:
            return "compute"
        sems = [s["name"].upper() for s in self.semantics().values() if s]
        outs = [s["name"].upper() for k, s in self.semantics().items() if k.startswith("@entryPointOutput")]
        outs += [p["semantic"]["name"].upper() for p in self.params if p["out"] and p["semantic"]]
        if any(s in ("SV_TARGET", "SV_DEPTH") for s in outs):
            return "fragment"
        if "SV_POSITION" in outs:
            return "vertex"
        if any(s in ("SV_VERTEXID", "SV_INSTANCEID") for s in sems):
            return "vertex"
        return None


def _functions(code: str) -> dict[str, _Function]:
    structs = {m.group(1): _members(m.group(2)) for m in _STRUCT_RE.finditer(code)}
    out: dict[str, _Function] = {}
    for m in _FUNC_RE.finditer(code):
        if m.group(2) in _KEYWORDS or m.group(1).split()[-1] in _KEYWORDS:
            continue
        before = code[:m.start()]
        if before.count("{") != before.count("}"):  # not at file scope
            continue
        out.setdefault(m.group(2), _Function(m, code, structs))
    return out


def _file_stage(path: str, x_hlsl: bool) -> str | None:
    base = os.path.basename(path).lower()
    parts = base.split(".")
    if len(parts) >= 3 and parts[-2] in _SUFFIX_STAGES and is_hlsl_path(path):
        return _SUFFIX_STAGES[parts[-2]]
    if x_hlsl and len(parts) >= 2 and parts[-1] in _SUFFIX_STAGES:
        return _SUFFIX_STAGES[parts[-1]]
    return None


def _entries(path: str, text: str, names: list[str], profile: str | None, stage: str | None,
             x_hlsl: bool) -> list[tuple[str, _Function]]:
    """(stage, function) of each entry point of one file."""
    funcs = _functions(_COMMENT_RE.sub(_blank, text))
    implied = stage or (profile_stage(profile) if profile else None)
    if names:
        chosen = []
        for n in names:
            if n not in funcs:
                raise error(path, 0, 0, f"-E {clip(n)}: no function '{clip(n)}' is defined in this HLSL file")
            chosen.append(funcs[n])
    else:
        chosen = [f for f in funcs.values() if f.attr_stage]
        if not chosen:
            chosen = [f for f in funcs.values() if f.name == "main" or any(r.match(f.name) for r, _s in _NAME_STAGE)]
        if not chosen:
            raise error(path, 0, 0, "no entry point found in this HLSL file: name it with -E NAME (and its stage with "
                                    "-T PROFILE, e.g. -T ps_6_0), or mark it [shader(\"vertex\")]/[shader(\"pixel\")]"
                                    "/[shader(\"compute\")], or call it VSMain/PSMain/CSMain or main")
    out = []
    for f in chosen:
        by_name = next((s for r, s in _NAME_STAGE if r.match(f.name)), None)
        st = f.attr_stage or by_name or (implied if len(chosen) == 1 else None) or _file_stage(path, x_hlsl) \
            or f.guessed_stage()
        if st is None:
            raise error(path, f.line, 1, f"the stage of entry point '{f.name}' is not known: give it with -T PROFILE "
                                         f"(vs_6_0, ps_6_0, cs_6_0) or -S STAGE, or mark it [shader(\"vertex\")]")
        out.append((st, f))
    return out


_REGISTER_RE = re.compile(r"\b([A-Za-z_]\w*)\s*(?:\[[^\]]*\]\s*)?:\s*register\s*\(\s*([btsuBTSU])(\d+)"
                          r"(?:\s*,\s*space(\d+))?\s*\)")


def registers(text: str) -> dict[str, tuple[str, int, int]]:
    """name -> (register class, number, space) of each `NAME : register(xN[, spaceM])`."""
    code = _COMMENT_RE.sub(_blank, text)
    return {m.group(1): (m.group(2).lower(), int(m.group(3)), int(m.group(4) or 0))
            for m in _REGISTER_RE.finditer(code)}


_PUSH_RE = re.compile(r"(\[\[\s*vk::push_constant\s*\]\]\s*)([A-Za-z_]\w*)(\s+[A-Za-z_]\w*\s*;)")


def push_constants_as_buffers(text: str) -> str:
    """DXC's `[[vk::push_constant]] PushConsts pc;` (a struct-typed global) as glslang takes it:
    `[[vk::push_constant]] ConstantBuffer<PushConsts> pc;` (glslang would put the plain global in its
    `$Global` uniform block instead, silently). Lines are kept."""
    return _PUSH_RE.sub(lambda m: m.group(0) if m.group(2) in ("cbuffer", "ConstantBuffer")
                        else f"{m.group(1)}ConstantBuffer<{m.group(2)}>{m.group(3)}", text)


def load_hlsl(paths, entries=(), profile: str | None = None, stage: str | None = None,
              x_hlsl: bool = False) -> SourceUnit:
    """One source unit from one HLSL file (its entry points grouped into programs) or several (one entry
    point each: one program)."""
    paths = [str(p) for p in ([paths] if isinstance(paths, (str, os.PathLike)) else paths)]
    found: list[tuple[str, str, _Function, str]] = []  # (stage, path, function, text)
    for p in paths:
        text = read_utf8(p)
        if not text.strip():
            raise error(p, 0, 0, "file is empty")
        for st, f in _entries(p, text, list(entries), profile, stage if len(paths) == 1 else None, x_hlsl):
            found.append((st, p, f, text))
    module = "stdin" if paths[0] == STDIN else os.path.basename(paths[0]).split(".")[0]
    if len(paths) > 1:
        stems = {os.path.basename(p).split(".")[0] for p in paths}
        module = stems.pop() if len(stems) == 1 else module
        seen: dict[str, str] = {}
        for st, p, _f, _t in found:
            if st in seen:
                raise error(p, 0, 0, f"two {st} entry points given ('{seen[st]}' and '{p}')")
            seen[st] = p
        order = [s for s in ("vertex", "geometry", "fragment", "compute") if s in seen]
        progs = [ProgramSource(module, {}, paths[0], 1, [])]
    else:
        progs = group_programs(paths[0], module, [(st, f.name, f.line, f.params[0]["type"] if f.params else "",
                                                   f.result) for st, _p, f, _t in found])
    by_stage = {st: (p, f, t) for st, p, f, t in found} if len(paths) > 1 else None
    by_name = {f.name: (p, f, t) for _s, p, f, t in found}
    for prog in progs:
        stages = {s: by_stage[s] for s in order} if by_stage else \
            {s: by_name[ss.name] for s, ss in prog.stages.items()}
        prog.stages = {}
        prog.hlsl = {"registers": {}, "lines": {}}
        for s, (p, f, t) in stages.items():
            prog.stages[s] = StageSource(f.name, s, push_constants_as_buffers(t),
                                         [(p, i) for i in range(1, t.count("\n") + 2)],
                                         empty_options(), p)
            prog.hlsl[s] = f.semantics()
            prog.hlsl["registers"].update(registers(t))
            prog.hlsl["lines"][s] = f.line
        prog.line = min(f.line for _p, f, _t in stages.values())
    if "compute" in {s for prog in progs for s in prog.stages} and any(len(p.stages) > 1 for p in progs):
        raise error(paths[0], 0, 0, "a compute entry point cannot be combined with graphics entry points in one program")
    return SourceUnit(path=paths[0], kind="hlsl", module=module, programs=progs,
                      dependencies=[os.path.abspath(p) for p in paths if p != STDIN])
