"""Annotated GLSL (sokol-shdc syntax) parser.

Pipeline:
  1. `_Flattener` reads the top-level file, expands `@include` (recursively) into one list of
     lines, each remembering its original (file, line), and recognises tag lines.
  2. `_Parser` walks those lines: @vs/@fs/@cs/@block bodies, @program, metadata tags.
  3. Each stage body is expanded (@include_block, recursively) into generated lines + line_map.
  4. `_scan_interface` finds global-scope `in`/`out` declarations; `_assign_locations` rewrites
     them in place (`layout(location=N) ` inserted on the same line) per (program, stage).

Everything is linear in the input size: lines are scanned once, the stage text is scanned with one
regex pass over "structural" characters (; { } comments, preprocessor lines).
"""
from __future__ import annotations

import bisect
import os
import re
from dataclasses import dataclass, field

from ..errors import error
from .model import (
    PipelineLine,
    ProgramSource,
    SourceUnit,
    StageSource,
    empty_options,
)

# --------------------------------------------------------------------------------------------
# reading


def read_utf8(path: str, display: str | None = None, *, loc: tuple[str, int, int] | None = None) -> str:
    """Read `path` as UTF-8 text. Errors point at `display` (or `loc`, for a failed open)."""
    display = display or path
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        if loc is not None:
            raise error(loc[0], loc[1], loc[2], f"cannot read '{display}': {e.strerror}") from None
        raise error(display, 0, 0, f"cannot read file: {e.strerror}") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line_start = data.rfind(b"\n", 0, e.start) + 1
        line = data.count(b"\n", 0, e.start) + 1
        col = len(data[line_start:e.start].decode("utf-8", "replace")) + 1
        raise error(display, line, col,
                    f"invalid UTF-8 byte 0x{data[e.start]:02x} (source files must be UTF-8)") from None
    if text.startswith("\ufeff"):
        text = text[1:]
    return text


def split_lines(text: str) -> list[str]:
    """Split on '\\n' only (as compilers count lines); strip a trailing '\\r'; no final empty line."""
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    if "\r" in text:
        lines = [ln[:-1] if ln.endswith("\r") else ln for ln in lines]
    return lines


# --------------------------------------------------------------------------------------------
# tags

_TAG_RE = re.compile(r"[ \t]*(?:#[ \t]*pragma[ \t]+(?:sokol|prism)[ \t]+)?@([A-Za-z_]\w*)(.*)")
_ARG_RE = re.compile(r"\S+")

KNOWN_TAGS = {
    "vs", "fs", "cs", "block", "end", "program", "include", "include_block", "ctype", "header",
    "module", "glsl_options", "msl_options", "hlsl_options", "image_sample_type", "sampler_type",
    "pipeline",
}
STAGE_TAGS = {"vs": "vertex", "fs": "fragment", "cs": "compute"}
OPTION_TAGS = {"glsl_options": "glsl", "msl_options": "msl", "hlsl_options": "hlsl"}
OPTIONS = ("fixup_clipspace", "flip_vert_y")
IMAGE_SAMPLE_TYPES = ("float", "unfilterable_float", "sint", "uint", "depth")
SAMPLER_TYPES = ("filtering", "nonfiltering", "comparison")
CTYPE_TYPES = {
    "float", "vec2", "vec3", "vec4", "int", "ivec2", "ivec3", "ivec4", "uint", "uvec2", "uvec3",
    "uvec4", "mat2", "mat3", "mat4", "mat2x2", "mat3x3", "mat4x4", "bool",
}
_IDENT_RE = re.compile(r"[A-Za-z_]\w*\Z")


@dataclass
class _Tag:
    name: str
    col: int  # column of '@'
    args: list[tuple[str, int]]  # (token, column)
    rest: str  # raw text after the tag name, stripped


@dataclass
class _Line:
    text: str
    origin: tuple[str, int]
    tag: _Tag | None = None


def _parse_tag(line: str) -> _Tag | None:
    s = line.lstrip()
    if not s or (s[0] != "@" and s[0] != "#"):
        return None
    m = _TAG_RE.match(line)
    if m is None:
        return None
    name = m.group(1)
    rest = m.group(2)
    base = m.start(2)
    if name != "header":
        # a trailing // comment on a tag line is not an argument
        cut = rest.find("//")
        if cut >= 0:
            rest = rest[:cut]
    args = [(a.group(0), base + a.start() + 1) for a in _ARG_RE.finditer(rest)]
    return _Tag(name, m.start(1), args, rest.strip())


# --------------------------------------------------------------------------------------------
# 1. flatten @include


class _Flattener:
    def __init__(self, top_display: str, include_dirs):
        self.top_dir = os.path.dirname(top_display)
        self.include_dirs = [str(d) for d in include_dirs]
        self.lines: list[_Line] = []
        self.dependencies: list[str] = []
        self._deps_seen: set[str] = set()

    def add_file(self, display: str, stack: list[tuple[str, str]],
                 loc: tuple[str, int, int] | None = None) -> int:
        real = os.path.realpath(display)
        absp = os.path.abspath(display)
        if absp not in self._deps_seen:
            self._deps_seen.add(absp)
            self.dependencies.append(absp)
        text = read_utf8(display, display, loc=loc)
        stack.append((real, display))
        out = self.lines
        n0 = len(out)
        for i, raw in enumerate(split_lines(text), 1):
            s = raw.lstrip()
            if not s or (s[0] != "@" and s[0] != "#"):
                out.append(_Line(raw, (display, i)))
                continue
            tag = _parse_tag(raw)
            if tag is not None and tag.name == "include":
                self._include(tag, display, i, stack)
                continue
            out.append(_Line(raw, (display, i), tag))
        stack.pop()
        return len(out) - n0

    def _include(self, tag: _Tag, file: str, line: int, stack) -> None:
        if not tag.args:
            raise error(file, line, tag.col, "@include needs a file path")
        if len(tag.args) > 1:
            raise error(file, line, tag.args[1][1], "@include takes one path (no whitespace)")
        rel, col = tag.args[0]
        candidates = [os.path.join(self.top_dir, rel)] + [os.path.join(d, rel) for d in self.include_dirs]
        found = next((os.path.normpath(c) for c in candidates if os.path.isfile(c)), None)
        if found is None:
            raise error(file, line, col, f"include file '{rel}' not found")
        real = os.path.realpath(found)
        for r, _ in stack:
            if r == real:
                names = [d for _, d in stack[[s[0] for s in stack].index(real):]] + [found]
                raise error(file, line, col, "include cycle: " + " -> ".join(names))
        self.add_file(found, stack, loc=(file, line, col))


# --------------------------------------------------------------------------------------------
# 2. parse the tag structure


@dataclass
class _Snippet:
    kind: str  # "vs" | "fs" | "cs" | "block"
    name: str
    file: str
    line: int
    col: int
    items: list = field(default_factory=list)  # int (line index) | ("blank", idx) | ("inc", name, idx, col)
    options: dict[str, set[str]] = field(default_factory=empty_options)


@dataclass
class _Program:
    name: str
    file: str
    line: int
    col: int
    args: list[tuple[str, int]]


class _Parser:
    def __init__(self, lines: list[_Line]):
        self.lines = lines
        self.snippets: dict[str, _Snippet] = {}
        self.programs: dict[str, _Program] = {}
        self.pipeline: list[tuple[PipelineLine, int]] = []  # (line, col of program name)
        self.ctypes: dict[str, str] = {}
        self.headers: list[str] = []
        self.module: str | None = None
        self.image_sample_types: dict[str, str] = {}
        self.sampler_types: dict[str, str] = {}
        self._meta_loc: dict[tuple[str, str], tuple[str, int]] = {}

    def run(self) -> None:
        cur: _Snippet | None = None
        lines = self.lines
        for idx, ln in enumerate(lines):
            tag = ln.tag
            if tag is None:
                if cur is not None:
                    cur.items.append(idx)
                continue
            file, line = ln.origin
            name = tag.name
            if name not in KNOWN_TAGS:
                raise error(file, line, tag.col, f"unknown tag '@{name}'")
            if name in STAGE_TAGS or name == "block":
                if cur is not None:
                    raise error(file, line, tag.col,
                                f"@{name} inside @{cur.kind} '{cur.name}' (missing @end?)")
                sname = self._one_name(tag, file, line)
                prev = self.snippets.get(sname)
                if prev is not None:
                    raise error(file, line, tag.args[0][1],
                                f"duplicate name '{sname}' (already used by @{prev.kind} at "
                                f"{prev.file}:{prev.line})")
                cur = _Snippet(name, sname, file, line, tag.col)
                self.snippets[sname] = cur
            elif name == "end":
                if cur is None:
                    raise error(file, line, tag.col, "@end without an open @vs/@fs/@cs/@block")
                cur = None
            elif name == "include_block":
                if cur is None:
                    raise error(file, line, tag.col, "@include_block outside of a @vs/@fs/@cs/@block")
                bname = self._one_name(tag, file, line)
                cur.items.append(("inc", bname, idx, tag.args[0][1]))
            elif name in OPTION_TAGS:
                if cur is None or cur.kind != "vs":
                    where = "outside any block" if cur is None else f"inside @{cur.kind} '{cur.name}'"
                    raise error(file, line, tag.col, f"@{name} is only allowed inside a @vs block, not {where}")
                if not tag.args:
                    raise error(file, line, tag.col, f"@{name} needs at least one of: {', '.join(OPTIONS)}")
                for opt, col in tag.args:
                    if opt not in OPTIONS:
                        raise error(file, line, col,
                                    f"unknown @{name} option '{opt}' (expected {' or '.join(OPTIONS)})")
                    cur.options[OPTION_TAGS[name]].add(opt)
                cur.items.append(("blank", idx))
            elif name == "program":
                if cur is not None:
                    raise error(file, line, tag.col, f"@program inside @{cur.kind} '{cur.name}' (missing @end?)")
                self._program(tag, file, line)
            else:
                self._meta(tag, file, line)
                if cur is not None:
                    cur.items.append(("blank", idx))
        if cur is not None:
            raise error(cur.file, cur.line, cur.col, f"missing @end for @{cur.kind} '{cur.name}'")

    @staticmethod
    def _one_name(tag: _Tag, file: str, line: int) -> str:
        if not tag.args:
            raise error(file, line, tag.col, f"@{tag.name} needs a name")
        if len(tag.args) > 1:
            raise error(file, line, tag.args[1][1], f"unexpected '{tag.args[1][0]}' after @{tag.name} name")
        name, col = tag.args[0]
        if not _IDENT_RE.match(name):
            raise error(file, line, col, f"invalid name '{name}' for @{tag.name}")
        return name

    def _program(self, tag: _Tag, file: str, line: int) -> None:
        if len(tag.args) not in (2, 3):
            col = tag.args[3][1] if len(tag.args) > 3 else tag.col
            raise error(file, line, col, "expected '@program NAME VS FS' or '@program NAME CS'")
        pname, pcol = tag.args[0]
        if not _IDENT_RE.match(pname):
            raise error(file, line, pcol, f"invalid program name '{pname}'")
        prev = self.programs.get(pname)
        if prev is not None:
            raise error(file, line, pcol, f"duplicate program '{pname}' (first defined at {prev.file}:{prev.line})")
        self.programs[pname] = _Program(pname, file, line, tag.col, tag.args[1:])

    def _set_unique(self, table: dict, kind: str, key: str, value: str, file: str, line: int, col: int):
        old = table.get(key)
        if old is not None and old != value:
            f0, l0 = self._meta_loc[(kind, key)]
            raise error(file, line, col, f"conflicting @{kind} for '{key}': '{value}' vs '{old}' ({f0}:{l0})")
        table[key] = value
        self._meta_loc.setdefault((kind, key), (file, line))

    def _meta(self, tag: _Tag, file: str, line: int) -> None:
        name, args = tag.name, tag.args
        if name == "header":
            self.headers.append(tag.rest)
        elif name == "module":
            mname = self._one_name(tag, file, line)
            if self.module is not None and self.module != mname:
                raise error(file, line, args[0][1], f"conflicting @module '{mname}' (already '{self.module}')")
            self.module = mname
        elif name == "ctype":
            if len(args) < 2:
                raise error(file, line, tag.col, "expected '@ctype GLSLTYPE HOSTTYPE'")
            gt, gcol = args[0]
            if gt not in CTYPE_TYPES:
                raise error(file, line, gcol, f"@ctype: unsupported GLSL type '{gt}'")
            host = tag.rest[len(gt):].strip()
            self._set_unique(self.ctypes, "ctype", gt, host, file, line, args[1][1])
        elif name == "image_sample_type":
            self._typed(tag, file, line, IMAGE_SAMPLE_TYPES, self.image_sample_types, "TEX")
        elif name == "sampler_type":
            self._typed(tag, file, line, SAMPLER_TYPES, self.sampler_types, "SMP")
        elif name == "pipeline":
            if not args:
                raise error(file, line, tag.col, "expected '@pipeline PROGRAM key=value ...'")
            prog, pcol = args[0]
            if not _IDENT_RE.match(prog) or "=" in prog:
                raise error(file, line, pcol, f"expected a program name after @pipeline, got '{prog}'")
            for tok, col in args[1:]:
                key, eq, value = tok.partition("=")
                if not eq:
                    raise error(file, line, col, f"expected key=value in @pipeline, got '{tok}'")
                if not key:
                    raise error(file, line, col, f"missing key before '=' in @pipeline '{tok}'")
                self.pipeline.append((PipelineLine(prog, key, value, file, line, col), pcol))
        else:  # pragma: no cover - KNOWN_TAGS and this dispatch must agree
            raise error(file, line, tag.col, f"unknown tag '@{name}'")

    def _typed(self, tag, file, line, allowed, table, what) -> None:
        if len(tag.args) != 2:
            col = tag.args[2][1] if len(tag.args) > 2 else tag.col
            raise error(file, line, col, f"expected '@{tag.name} {what} {'|'.join(allowed)}'")
        (obj, _), (typ, tcol) = tag.args
        if typ not in allowed:
            raise error(file, line, tcol, f"unknown @{tag.name} '{typ}' (expected {'|'.join(allowed)})")
        self._set_unique(table, tag.name, obj, typ, file, line, tcol)


# --------------------------------------------------------------------------------------------
# 3. expand @include_block


def _expand(snip: _Snippet, parser: _Parser, lines: list[_Line], texts: list[str],
            origins: list[tuple[str, int]], stack: list[str]) -> None:
    stack.append(snip.name)
    for it in snip.items:
        if type(it) is int:
            ln = lines[it]
            texts.append(ln.text)
            origins.append(ln.origin)
        elif it[0] == "blank":
            texts.append("")
            origins.append(lines[it[1]].origin)
        else:
            _, bname, idx, col = it
            file, line = lines[idx].origin
            blk = parser.snippets.get(bname)
            if blk is None:
                raise error(file, line, col, f"unknown block '{bname}'")
            if blk.kind != "block":
                raise error(file, line, col, f"'{bname}' is a @{blk.kind}, not a @block")
            if bname in stack:
                raise error(file, line, col,
                            "@include_block cycle: " + " -> ".join(stack[stack.index(bname):] + [bname]))
            _expand(blk, parser, lines, texts, origins, stack)
    stack.pop()


# --------------------------------------------------------------------------------------------
# 4. interface scanning and location assignment

_EVENT_RE = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)|#(?:\\\r?\n|[^\n])*|[;{}]", re.S)
_BODY_EVENT_RE = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)|#(?:\\\r?\n|[^\n])*|[{}]", re.S)
_COMMENT_RE = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)", re.S)
_CAND_RE = re.compile(r"\b(?:in|out|struct)\b")
_TOK_RE = re.compile(r"[A-Za-z_]\w*|\d[\w.]*|\S")
_VERSION_RE = re.compile(r"#\s*version\b")
_INTERP = {"flat", "smooth", "noperspective"}
_OTHER_QUALS = {"centroid", "sample", "patch", "invariant", "precise", "highp", "mediump", "lowp",
                "const", "precision"}
_NON_IO = {"inout", "uniform", "buffer", "shared", "attribute", "varying"}
_VEC_RE = re.compile(r"([dbiu]?)vec([234])\Z")
_MAT_RE = re.compile(r"(d?)mat([234])(?:x([234]))?\Z")


@dataclass
class _Decl:
    storage: str  # "in" | "out"
    key: tuple[str, str]  # ("var", name) | ("block", block name)
    name: str  # variable or block name, for messages
    type_sig: str
    interp: str
    location: int | None  # explicit location, when given and evaluable
    explicit: bool
    size: int
    insert_at: int
    in_layout: bool  # insert inside an existing layout( ... )
    layout_empty: bool
    name_offset: int


def _int_literal(tok: str) -> int | None:
    t = tok.rstrip("uU")
    try:
        return int(t, 0)
    except ValueError:
        return None


class _Interface:
    def __init__(self, text: str, stage_kind: str, starts: list[int], origins):
        self.text = text
        self.stage_kind = stage_kind
        self.starts = starts
        self.origins = origins
        self.structs: dict[str, int] = {}
        self.decls: list[_Decl] = []

    def where(self, offset: int) -> tuple[str, int, int]:
        i = bisect.bisect_right(self.starts, offset) - 1
        file, line = self.origins[i]
        return file, line, offset - self.starts[i] + 1

    def type_size(self, typ: str) -> int:
        m = _VEC_RE.match(typ)
        if m:
            return 2 if m.group(1) == "d" and m.group(2) in "34" else 1
        m = _MAT_RE.match(typ)
        if m:
            cols = int(m.group(2))
            rows = int(m.group(3) or m.group(2))
            return cols * (2 if m.group(1) and rows > 2 else 1)
        return self.structs.get(typ, 1)

    # statement parsing ------------------------------------------------------------------

    def _tokens(self, spans) -> list[tuple[str, int]]:
        text = self.text
        out = []
        for a, b in spans:
            out.extend((m.group(0), m.start()) for m in _TOK_RE.finditer(text, a, b))
        return out

    @staticmethod
    def _arrays(toks, i) -> tuple[int, str, int]:
        mult, sig = 1, ""
        while i < len(toks) and toks[i][0] == "[":
            j = i + 1
            inner = []
            while j < len(toks) and toks[j][0] != "]":
                inner.append(toks[j][0])
                j += 1
            n = _int_literal(inner[0]) if len(inner) == 1 else None
            mult *= n if n else 1
            sig += "[" + "".join(inner) + "]"
            i = j + 1
        return mult, sig, i

    def _members(self, body: str) -> tuple[int, str]:
        """Location count and normalised signature of a struct / interface block body."""
        body = _COMMENT_RE.sub(" ", body)
        total, sig = 0, []
        for stmt in body.split(";"):
            toks = [(m.group(0), m.start()) for m in _TOK_RE.finditer(stmt)]
            i = 0
            while i < len(toks):
                t = toks[i][0]
                if t == "layout" and i + 1 < len(toks) and toks[i + 1][0] == "(":
                    depth, i = 0, i + 1
                    while i < len(toks):
                        depth += toks[i][0] == "("
                        depth -= toks[i][0] == ")"
                        i += 1
                        if depth == 0:
                            break
                elif t in _INTERP or t in _OTHER_QUALS:
                    i += 1
                else:
                    break
            if i >= len(toks):
                continue
            typ = toks[i][0]
            tmult, tsig, i = self._arrays(toks, i + 1)
            size = self.type_size(typ) * tmult
            while i < len(toks):
                name = toks[i][0]
                mult, asig, i = self._arrays(toks, i + 1)
                total += size * mult
                sig.append(f"{typ}{tsig} {name}{asig}")
                if i < len(toks) and toks[i][0] == ",":
                    i += 1
                else:
                    break
        return total, "; ".join(sig)

    def statement(self, header, body, trailer) -> None:
        text = self.text
        if not any(_CAND_RE.search(text, a, b) for a, b in header):
            return
        toks = self._tokens(header)
        if not toks:
            return
        if toks[0][0] == "struct":
            if body is not None and len(toks) >= 2:
                self.structs[toks[1][0]] = self._members(text[body[0]:body[1]])[0]
            return
        i, n = 0, len(toks)
        storage, interp = None, "smooth"
        layout_lparen = None
        location, explicit = None, False
        while i < n:
            t = toks[i][0]
            if t == "layout" and i + 1 < n and toks[i + 1][0] == "(":
                layout_lparen = toks[i + 1][1]
                j, depth = i + 1, 0
                inner = []
                while j < n:
                    tj = toks[j][0]
                    depth += tj == "("
                    depth -= tj == ")"
                    j += 1
                    if depth == 0:
                        break
                    inner.append(tj)
                inner = inner[1:]
                for k, tk in enumerate(inner):
                    if tk == "location":
                        explicit = True
                        if k + 2 < len(inner) and inner[k + 1] == "=":
                            location = _int_literal(inner[k + 2])
                layout_empty = not inner
                i = j
            elif t == "in" or t == "out":
                storage = t
                i += 1
            elif t in _INTERP:
                interp = t
                i += 1
            elif t in _OTHER_QUALS:
                i += 1
            elif t in _NON_IO:
                return
            else:
                break
        if storage is None or i >= n:
            return  # not an interface variable, or e.g. `layout(local_size_x=8) in;`
        start = toks[0][1]
        in_layout = layout_lparen is not None and not explicit
        insert_at = layout_lparen + 1 if in_layout else start
        lempty = in_layout and layout_empty
        if body is not None:
            bname, boff = toks[i]
            if bname.startswith("gl_"):
                return
            size, sig = self._members(text[body[0]:body[1]])
            self.decls.append(_Decl(storage, ("block", bname), bname, "{" + sig + "}", interp, location,
                                    explicit, max(size, 1), insert_at, in_layout, lempty, boff))
            return
        typ = toks[i][0]
        tmult, tsig, i = self._arrays(toks, i + 1)
        if i >= n:
            return
        name, noff = toks[i]
        if name.startswith("gl_") or not _IDENT_RE.match(name):
            return
        mult, asig, i = self._arrays(toks, i + 1)
        if i < n and toks[i][0] == ",":
            f, l, c = self.where(toks[i + 1][1] if i + 1 < n else toks[i][1])
            raise error(f, l, c, f"declare one {'input' if storage == 'in' else 'output'} per statement "
                                 f"(needed to assign locations automatically)")
        self.decls.append(_Decl(storage, ("var", name), name, typ + tsig + asig, interp, location,
                                explicit, self.type_size(typ) * tmult * mult, insert_at, in_layout,
                                lempty, noff))


def _scan_interface(texts: list[str], origins, stage_kind: str) -> tuple[str, _Interface]:
    text = "\n".join(texts)
    starts = [0] * len(texts)
    pos = 0
    for k, t in enumerate(texts):
        starts[k] = pos
        pos += len(t) + 1
    iface = _Interface(text, stage_kind, starts, origins)
    depth = 0
    spans: list[tuple[int, int]] = []
    header: list[tuple[int, int]] | None = None
    body: tuple[int, int] | None = None
    func = False
    body_start = 0
    seg = starts[1] if len(starts) > 1 else len(text)  # skip our own '#version 450' line
    search_top, search_body = _EVENT_RE.search, _BODY_EVENT_RE.search
    pos = seg
    while True:
        m = (search_top if depth == 0 else search_body)(text, pos)
        if m is None:
            break
        pos = m.end()
        s = m.start()
        c = text[s]
        if depth == 0:
            if s > seg:
                spans.append((seg, s))
            seg = m.end()
            if c == ";":
                if header is not None:
                    iface.statement(header, body, spans)
                else:
                    iface.statement(spans, None, [])
                spans, header, body = [], None, None
            elif c == "{":
                last = ""
                for a, b in reversed(spans):
                    chunk = text[a:b].rstrip()
                    if chunk:
                        last = chunk[-1]
                        break
                func = last == ")"
                header = spans
                spans = []
                depth = 1
                body_start = m.end()
            elif c == "#":
                if _VERSION_RE.match(text, s):
                    f, l, col = iface.where(s)
                    raise error(f, l, col, "#version is not allowed in a stage block (Prism adds '#version 450')")
            elif c == "}":
                spans = []  # stray '}': glslang reports it
        else:
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    seg = m.end()
                    if func:
                        spans, header, body = [], None, None
                    else:
                        body = (body_start, s)
    return text, iface


def _place(assigned: dict[int, int], used: set[int], auto: list[_Decl]) -> None:
    nxt = 0
    for d in auto:
        while any((nxt + k) in used for k in range(d.size)):
            nxt += 1
        assigned[id(d)] = nxt
        used.update(range(nxt, nxt + d.size))
        nxt += d.size


def _auto_locations(decls: list[_Decl]) -> dict[int, int]:
    """Locations for `decls` (one storage class): explicit ones kept, others in declaration order."""
    used: set[int] = set()
    for d in decls:
        if d.explicit and d.location is not None:
            used.update(range(d.location, d.location + d.size))
    assigned: dict[int, int] = {}
    _place(assigned, used, [d for d in decls if not d.explicit])
    for d in decls:
        if d.explicit and d.location is not None:
            assigned[id(d)] = d.location
    return assigned


def _rewrite(text: str, inserts: list[tuple[int, str]]) -> str:
    if not inserts:
        return text
    inserts.sort()
    out, prev = [], 0
    for off, s in inserts:
        out.append(text[prev:off])
        out.append(s)
        prev = off
    out.append(text[prev:])
    return "".join(out)


def _insertion(d: _Decl, loc: int) -> tuple[int, str]:
    if d.in_layout:
        return d.insert_at, f"location={loc}" + ("" if d.layout_empty else ", ")
    return d.insert_at, f"layout(location={loc}) "


@dataclass
class _StageText:
    snip: _Snippet
    text: str
    origins: list[tuple[str, int]]
    iface: _Interface

    def locations(self, storage: str) -> tuple[list[_Decl], dict[int, int]]:
        decls = [d for d in self.iface.decls if d.storage == storage]
        return decls, _auto_locations(decls)


def _stage_text(snip: _Snippet, parser: _Parser, lines: list[_Line]) -> _StageText:
    texts = ["#version 450"]
    origins = [(snip.file, snip.line)]
    _expand(snip, parser, lines, texts, origins, [])
    text, iface = _scan_interface(texts, origins, snip.kind)
    return _StageText(snip, text, origins, iface)


def _finish(st: _StageText, text: str) -> StageSource:
    if not text.endswith("\n"):
        text += "\n"
    return StageSource(st.snip.name, STAGE_TAGS[st.snip.kind], text, st.origins,
                       {k: set(v) for k, v in st.snip.options.items()}, st.snip.file)


def _vertex_source(st: _StageText) -> tuple[StageSource, dict[tuple[str, str], tuple[_Decl, int]]]:
    inserts = []
    outputs: dict[tuple[str, str], tuple[_Decl, int | None]] = {}
    for storage in ("in", "out"):
        decls, locs = st.locations(storage)
        for d in decls:
            loc = locs.get(id(d))
            if not d.explicit:
                inserts.append(_insertion(d, loc))
            if storage == "out":
                outputs[d.key] = (d, loc)
    return _finish(st, _rewrite(st.text, inserts)), outputs


def _fragment_source(st: _StageText, vs_outputs, program: str) -> StageSource:
    inserts = []
    for d in (d for d in st.iface.decls if d.storage == "in"):
        what = "block" if d.key[0] == "block" else "input"
        vo = vs_outputs.get(d.key)
        if vo is None:
            if d.explicit:
                continue
            f, l, c = st.iface.where(d.name_offset)
            raise error(f, l, c, f"fragment {what} '{d.name}' has no matching vertex output in program '{program}'")
        vd, vloc = vo
        if vd.type_sig != d.type_sig:
            f, l, c = st.iface.where(d.name_offset)
            if d.key[0] == "block":
                msg = (f"fragment input block '{d.name}' {d.type_sig} does not match vertex output block "
                       f"{vd.type_sig} in program '{program}'")
            else:
                msg = (f"fragment input '{d.name}' type {d.type_sig} does not match vertex output type "
                       f"{vd.type_sig} in program '{program}'")
            raise error(f, l, c, msg)
        if vd.interp != d.interp:
            f, l, c = st.iface.where(d.name_offset)
            raise error(f, l, c, f"fragment {what} '{d.name}' is {d.interp} but the vertex output is "
                                 f"{vd.interp} in program '{program}'")
        if d.explicit:
            continue
        if vloc is None:
            f, l, c = st.iface.where(d.name_offset)
            raise error(f, l, c, f"cannot determine the location of vertex output '{d.name}' "
                                 f"(use an integer literal location)")
        inserts.append(_insertion(d, vloc))
    decls, locs = st.locations("out")
    for d in decls:
        if not d.explicit:
            inserts.append(_insertion(d, locs[id(d)]))
    return _finish(st, _rewrite(st.text, inserts))


# --------------------------------------------------------------------------------------------
# entry point


def load_annotated(path, *, include_dirs=(), defines=None) -> SourceUnit:
    """Parse an annotated GLSL file. `defines` are applied by the compiler (glslang), not here."""
    display = str(path)
    fl = _Flattener(display, include_dirs)
    fl.add_file(display, [])
    lines = fl.lines
    if not any(ln.text.strip() for ln in lines):
        raise error(display, 0, 0, "file is empty")
    parser = _Parser(lines)
    parser.run()
    if not parser.programs:
        raise error(display, 0, 0, "no @program in file")

    snippets = parser.snippets
    prog_list: list[ProgramSource] = []
    texts: dict[str, _StageText] = {}
    vs_cache: dict[str, tuple[StageSource, dict]] = {}

    def stage_text(name):
        st = texts.get(name)
        if st is None:
            st = texts[name] = _stage_text(snippets[name], parser, lines)
        return st

    for prog in parser.programs.values():
        want = ("vs", "fs") if len(prog.args) == 2 else ("cs",)
        for (sname, col), kind in zip(prog.args, want):
            sn = snippets.get(sname)
            if sn is None:
                raise error(prog.file, prog.line, col, f"@program '{prog.name}': no @{kind} named '{sname}'")
            if sn.kind != kind:
                hint = " (use '@program NAME VS FS' for vertex/fragment)" if kind == "cs" else ""
                raise error(prog.file, prog.line, col,
                            f"@program '{prog.name}': '{sname}' is a @{sn.kind}, expected a @{kind}{hint}")
        stages: dict[str, StageSource] = {}
        if want == ("cs",):
            st = stage_text(prog.args[0][0])
            stages["compute"] = _finish(st, st.text)
        else:
            vname, fname = prog.args[0][0], prog.args[1][0]
            if vname not in vs_cache:
                vs_cache[vname] = _vertex_source(stage_text(vname))
            vsrc, vouts = vs_cache[vname]
            stages["vertex"] = vsrc
            stages["fragment"] = _fragment_source(stage_text(fname), vouts, prog.name)
        prog_list.append(ProgramSource(prog.name, stages, prog.file, prog.line, []))

    by_name = {p.name: p for p in prog_list}
    for pl, pcol in parser.pipeline:
        p = by_name.get(pl.program)
        if p is None:
            raise error(pl.file, pl.line, pcol, f"@pipeline names unknown program '{pl.program}'")
        p.pipeline.append(pl)

    module = parser.module or os.path.splitext(os.path.basename(display))[0]
    return SourceUnit(
        path=display,
        kind="annotated",
        module=module,
        programs=prog_list,
        ctypes=parser.ctypes,
        headers=parser.headers,
        image_sample_types=parser.image_sample_types,
        sampler_types=parser.sampler_types,
        dependencies=fl.dependencies,
    )
