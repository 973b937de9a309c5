"""Reading emitted MSL as C++: the mechanical preparation clang needs, and the stage interface.

`prepare(text)` returns the text clang compiles against the shim (`shim/metal_stdlib`), line for
line the same as the emitted file:

- floating literals without a suffix get `f` (`0.5` -> `0.5f`, `1.0h` -> `1.0f`): MSL has no
  double, so its unsuffixed literals are float; in C++ they would be double, making `max(x, 0.0)`
  ambiguous and computing mixed expressions in double precision;
- member functions qualified for another address space (`device T& operator[](size_t) device`, as
  in SPIRV-Cross's `spvUnsafeArray`) are blanked: with empty address spaces they would redeclare
  the `thread` overloads.

`Prepared.column(line, col)` maps a column of the prepared text back to the emitted one.

`interface(text, entry)` parses what SPIRV-Cross declares for an entry point — the entry point's
parameters with their attributes (`[[stage_in]]`, `[[buffer(n)]]`, `[[texture(n)]]`,
`[[sampler(n)]]`, `[[vertex_id]]`, `[[instance_id]]`, `[[position]]`, `[[front_facing]]`, ...) and the
members of its stage-in and output structs (`[[attribute(n)]]`, `[[user(locnN)]]` with `flat` /
`center_no_perspective`, `[[position]]`, `[[color(n)]]`, `[[depth(any)]]`).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field

_FLOAT_LITERAL = re.compile(
    r"(?<![\w.])((?:\d+\.\d*|\.\d+)(?:[eE][+-]?\d+)?|\d+[eE][+-]?\d+)([fFhH]?)(?![\w.])")
_OTHER_SPACE_MEMBER = re.compile(r"^\s*(?:constexpr\s+)?(?:const\s+)?(?:device|constant|threadgroup)\s+\S.*"
                                 r"\)\s*(?:const\s+)?(?:device|constant|threadgroup)\s*$")


class MslSourceError(ValueError):
    """The emitted MSL does not have the shape the harness generator reads (line 0: unknown)."""

    def __init__(self, message: str, line: int = 0):
        super().__init__(message)
        self.line = line


@dataclass
class Prepared:
    """An MSL stage made ready for the harness, and where its text was changed."""

    text: str
    inserts: dict[int, list[int]] = field(default_factory=dict)  # line -> emitted columns (1-based) of inserted 'f's

    def column(self, line: int, col: int) -> int:
        """A 1-based column of the prepared line -> the emitted line's column."""
        out = col
        for c in self.inserts.get(line, []):
            if c < out:
                out -= 1
        return max(1, out)


def prepare(text: str) -> Prepared:
    lines = text.split("\n")
    inserts: dict[int, list[int]] = {}
    skip_body = False
    depth = 0
    for i, line in enumerate(lines):
        if skip_body:  # blank the body of an address-space overload, braces counted
            depth += line.count("{") - line.count("}")
            lines[i] = ""
            if depth <= 0 and "}" in line:
                skip_body = False
            continue
        if _OTHER_SPACE_MEMBER.match(line):
            lines[i] = ""
            skip_body, depth = True, 0
            continue
        if "//" in line:
            code, sep, comment = line.partition("//")
        else:
            code, sep, comment = line, "", ""
        cols: list[int] = []
        pieces = []
        pos = 0
        for m in _FLOAT_LITERAL.finditer(code):
            suffix = m.group(2)
            if suffix in ("f", "F"):
                continue
            pieces.append(code[pos:m.end(1)])
            pieces.append("f")
            if not suffix:
                cols.append(m.end(1) + 1)  # 1-based column just past the literal in the emitted line
            pos = m.end()
        if pieces:
            pieces.append(code[pos:])
            lines[i] = "".join(pieces) + sep + comment
            if cols:
                inserts[i + 1] = cols
    return Prepared("\n".join(lines), inserts)


# ---------------------------------------------------------------- interface
@dataclass
class Member:
    """One member of an MSL struct."""

    type: str
    name: str
    attrs: list[str]

    def attr(self, kind: str) -> str | None:
        """The argument of attribute `kind` (`attribute(3)` -> "3", `position` -> "")."""
        for a in self.attrs:
            m = re.fullmatch(rf"{kind}(?:\((.*)\))?", a)
            if m:
                return m.group(1) or ""
        return None

    @property
    def interpolation(self) -> str:
        """smooth | flat | noperspective, from the attribute list of a [[user(locnN)]] member."""
        if "flat" in self.attrs:
            return "flat"
        if any("no_perspective" in a for a in self.attrs):
            return "noperspective"
        return "smooth"


@dataclass
class Interface:
    """An MSL entry point's interface structs."""

    stage: str                   # vertex | fragment
    entry: str
    returns: str                 # the return type's name (main0_out) or "void"
    params: list[Member]         # in order
    structs: dict[str, list[Member]]

    def stage_in(self) -> list[Member]:
        p = next((p for p in self.params if p.attr("stage_in") is not None), None)
        return self.structs.get(p.type, []) if p else []

    def outputs(self) -> list[Member]:
        return self.structs.get(self.returns, [])


_STRUCT = re.compile(r"^struct\s+(\w+)\s*\n\{\n(.*?)\n\};", re.S | re.M)
_MEMBER = re.compile(r"^\s*(.+?)\s+(\w+)(\s*\[\d+\])?\s*(?:\[\[(.*?)\]\])?\s*;\s*$")


def struct_name(param_type: str) -> str:
    """`constant Scene&` -> `Scene`, `const device Buf*` -> `Buf`."""
    words = [w for w in re.findall(r"\w+", param_type) if w not in ("const", "constant", "device", "thread",
                                                                    "threadgroup", "volatile")]
    return words[-1] if words else ""


def _split_attrs(s: str) -> list[str]:
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
            continue
        depth += ch == "("
        depth -= ch == ")"
        cur += ch
    if cur.strip():
        out.append(cur.strip())
    return out


def _split_params(s: str) -> list[str]:
    out, depth, cur = [], 0, ""
    for ch in s:
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
            continue
        if ch in "(<[":
            depth += 1
        elif ch in ")>]":
            depth -= 1
        cur += ch
    if cur.strip():
        out.append(cur.strip())
    return out


def interface(text: str, entry: str) -> Interface:
    structs: dict[str, list[Member]] = {}
    for m in _STRUCT.finditer(text):
        members = []
        for line in m.group(2).split("\n"):
            mm = _MEMBER.match(line)
            if mm:
                members.append(Member(mm.group(1).strip(), mm.group(2), _split_attrs(mm.group(4) or "")))
        structs[m.group(1)] = members
    head = re.search(rf"^(vertex|fragment)\s+(\w+)\s+{re.escape(entry)}\s*\(", text, re.M)
    if head is None:
        raise MslSourceError(f"no vertex or fragment function `{entry}` in the emitted MSL")
    line = text.count("\n", 0, head.start()) + 1
    depth, i = 1, head.end()
    while i < len(text) and depth:
        depth += (text[i] == "(") - (text[i] == ")")
        i += 1
    params = []
    for p in _split_params(text[head.end():i - 1]):
        mm = re.fullmatch(r"(.+?)\s*\b(\w+)\s*\[\[(.*)\]\]", p, re.S)
        if mm is None:
            raise MslSourceError(f"entry point parameter `{p}` of `{entry}` has no [[attribute]]", line)
        params.append(Member(mm.group(1).strip(), mm.group(2), _split_attrs(mm.group(3))))
    return Interface(head.group(1), entry, head.group(2), params, structs)


_VEC = re.compile(r"(?:packed_)?(float|half|int|uint|short|ushort|char|uchar|bool)([234]?)")


def components(type_name: str) -> tuple[str, int]:
    """`float3` -> ("float", 3), `packed_float3` -> ("float", 3), `uint` -> ("uint", 1)."""
    m = _VEC.fullmatch(type_name.strip())
    if m is None:
        raise MslSourceError(f"unsupported MSL interface type `{type_name}`")
    return m.group(1), int(m.group(2) or 1)
