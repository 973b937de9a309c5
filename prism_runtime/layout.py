"""A normalised view of reflection's uniform-block layout, shared by the Python and C code generators and
the run-time structs (`prism_runtime.structs`)."""
from __future__ import annotations

import keyword
import re
from dataclasses import dataclass, field

from .shapes import scalar_size, type_shape

_HOST = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_ ]*?)\s*((?:\[\s*\d+\s*\])*)\s*$")
HOST_SCALARS = {"float": ("float", 4), "double": ("double", 8), "int": ("int", 4), "int32_t": ("int", 4),
                "uint": ("uint", 4), "uint32_t": ("uint", 4), "unsigned": ("uint", 4),
                "unsigned int": ("uint", 4), "uint8_t": ("u8", 1), "int8_t": ("i8", 1)}


class CodegenError(ValueError):
    """The reflection cannot be expressed (e.g. an @ctype whose size does not match the member)."""


@dataclass
class HostType:
    """An @ctype host type: `float[16]` (base float, dims [16]) or an opaque name (`hmm_mat4`)."""

    text: str
    base: str | None = None  # float|double|int|uint|u8|i8 when parseable
    dims: list[int] = field(default_factory=list)

    @property
    def parsed(self) -> bool:
        return self.base is not None

    def size(self) -> int | None:
        if not self.parsed:
            return None
        n = HOST_SCALARS_BY_BASE[self.base]
        for d in self.dims:
            n *= d
        return n


HOST_SCALARS_BY_BASE = {"float": 4, "double": 8, "int": 4, "uint": 4, "u8": 1, "i8": 1}


def parse_host(text: str) -> HostType:
    m = _HOST.match(text)
    if m:
        name = " ".join(m.group(1).split())
        if name in HOST_SCALARS:
            dims = [int(d) for d in re.findall(r"\d+", m.group(2))]
            return HostType(text, HOST_SCALARS[name][0], dims)
    return HostType(text.strip())


@dataclass
class Member:
    name: str
    glsl_type: str
    offset: int
    kind: str  # scalar | vector | matrix | struct
    base: str  # float | int | uint | bool | double | struct
    comps: int = 1  # vector components
    cols: int = 0
    rows: int = 0
    matrix_stride: int = 0
    row_major: bool = False
    array: list[int] = field(default_factory=list)
    array_stride: int = 0
    size: int = 0  # total bytes, as reflection reports
    fields: list["Member"] = field(default_factory=list)
    struct_size: int = 0  # one element of a struct member
    struct_name: str = ""  # the generated type's name (struct members)
    host: HostType | None = None  # @ctype of the element type

    @property
    def scalar_size(self) -> int:
        return scalar_size(self.base)

    @property
    def count(self) -> int:
        n = 1
        for d in self.array:
            n *= d
        return n

    def element_size(self) -> int:
        """Bytes of one element as the layout stores it (matrix columns padded to the matrix stride)."""
        if self.kind == "struct":
            return self.struct_size
        if self.kind == "matrix":
            return (self.rows if self.row_major else self.cols) * self.matrix_stride
        return self.comps * self.scalar_size

    def slot_size(self) -> int:
        """Bytes one element occupies (the array stride for arrays)."""
        return self.array_stride if self.array else self.element_size()


@dataclass
class Block:
    name: str
    ident: str  # a safe identifier
    size: int
    slot: int | None
    instance: str
    programs: list[str]
    members: list[Member]
    structs: list[Member]  # nested struct members, innermost first (one per generated type)
    hlsl_register: int | None = None  # the cbuffer register bN in the HLSL targets (when compiled)


def ident(name: str) -> str:
    s = re.sub(r"[^A-Za-z0-9_]", "_", name) or "_"
    if s[0].isdigit():
        s = "_" + s
    return s + "_" if keyword.iskeyword(s) else s


def _member(raw: dict, ctypes: dict, owner: str, structs: list[Member]) -> Member:
    t = raw.get("type", "")
    base = raw.get("base_type", "float")
    m = Member(name=raw["name"], glsl_type=t, offset=int(raw.get("offset", 0)), kind="scalar", base=base,
               matrix_stride=int(raw.get("matrix_stride") or 0), row_major=bool(raw.get("row_major")),
               array=[int(d) for d in raw.get("array") or []], array_stride=int(raw.get("array_stride") or 0),
               size=int(raw.get("size", 0)))
    if base == "struct" or raw.get("members"):
        m.kind, m.base = "struct", "struct"
        m.struct_name = f"{owner}_{ident(t or m.name)}"
        m.fields = [_member(f, ctypes, m.struct_name, structs) for f in raw.get("members", [])]
        m.struct_size = m.array_stride if m.array else m.size
        if not any(s.struct_name == m.struct_name for s in structs):
            structs.append(m)
    else:
        try:
            _scalar, cols, rows = type_shape(t, base)
        except ValueError:
            cols, rows = 1, 1
        if cols > 1:
            m.kind, m.cols, m.rows = "matrix", cols, rows
            if not m.matrix_stride:
                m.matrix_stride = 16
        elif rows > 1:
            m.kind, m.comps = "vector", rows
    if t in ctypes and m.kind != "struct":
        host = parse_host(ctypes[t])
        want = m.element_size()
        if host.parsed and host.size() != want:
            raise CodegenError(f"@ctype {t} {ctypes[t]} is {host.size()} bytes but member '{m.name}' of "
                               f"'{owner}' needs {want} bytes ({t} as laid out)")
        m.host = host
    return m


def blocks_of(reflection: dict, ctypes: dict | None = None, kind: str = "uniform_blocks") -> list[Block]:
    """The module's uniform blocks (one per name; a same-named block with another layout in another
    program gets the program name appended)."""
    ctypes = ctypes or reflection.get("ctypes") or {}  # the source's @ctype lines, recorded in reflection
    out: list[Block] = []
    seen: dict[str, tuple] = {}
    for pname, prog in (reflection.get("programs") or {}).items():
        for raw in prog.get(kind, []):
            sig = (raw.get("size"), repr(raw.get("members")))
            name = raw["name"]
            if name in seen:
                if seen[name][0] == sig:
                    seen[name][1].programs.append(pname)
                    continue
                name = f"{name}_{pname}"
            structs: list[Member] = []
            bid = ident(name)
            members = [_member(m, ctypes, bid, structs) for m in raw.get("members", [])]
            b = Block(name=name, ident=bid, size=int(raw.get("size", 0)), slot=raw.get("slot"),
                      instance=raw.get("instance", ""), programs=[pname], members=members, structs=structs,
                      hlsl_register=_hlsl_register(prog, raw["name"]))
            seen[name] = (sig, b)
            out.append(b)
    return out


def block_defaults(reflection: dict, block_name: str) -> dict:
    """Declared default values (GL-style `uniform float k = 1.0;`) of a generated block's members,
    by member name, from any program of the module."""
    out: dict = {}
    for prog in (reflection.get("programs") or {}).values():
        for u in (prog.get("glstyle") or {}).get("uniforms", []):
            if u.get("default") is None:
                continue
            if any(w.get("block") == block_name for w in u.get("blocks", {}).values()):
                out.setdefault(u["name"], u["default"])
    return out


def _hlsl_register(prog: dict, block: str) -> int | None:
    """The `register(bN)` of a uniform block in the program's HLSL targets (reflection bindings)."""
    for table in (prog.get("bindings") or {}).values():
        reg = (table.get(block) or {}).get("register", "")
        if reg.startswith("b"):
            return int(reg[1:])
    return None
