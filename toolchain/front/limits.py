"""Prism's limits on what a source may ask of the compiler, each checked before a library sees it.

The libraries behind the hub (glslang, naga, SPIRV-Cross) have no limits of their own that fail
politely: a 2^31-element array makes naga panic, a 100k-term expression overflows its stack, an
include chain can expand exponentially. These limits are far above what real shaders use; crossing one
is a located error. (What no front-end check can see — a macro that expands exponentially — is stopped
by the time and memory budget of the compile worker, `toolchain/pool.py`.)"""
from __future__ import annotations

import re
TYPE_CHECKING = False  # (typing only for type checkers: ~4 ms of every compile worker's imports)
if TYPE_CHECKING:
    from typing import Callable

from ..errors import error

MAX_INCLUDE_DEPTH = 32  # @include / @include_block nesting
MAX_INCLUDES = 4096  # @include expansions in one source (the same file may be included many times)
MAX_EXPANDED_BYTES = 64 << 20  # the text of a source with every @include expanded
MAX_PROGRAMS = 256  # @program lines in one source
MAX_LOCATIONS = 64  # locations one vertex input / varying may take (GPUs offer 16-32)
MAX_ARRAY_ELEMENTS = 1 << 20  # elements of one fixed-size array (all dimensions together)
MAX_NESTING = 256  # nested braces in a GLSL stage; nested { ( [ in a WGSL module
MAX_STATEMENT_OPERATORS = 2000  # binary operators in one WGSL statement (naga recurses on each)

Locate = "Callable[[int], tuple[str, int, int]]"  # (an annotation: where in the file an offset is)



def _lazy(pattern: str, flags: int = 0):
    """A pattern compiled on its first use: most sources never reach the close looks below (a GLSL
    source without a large or multi-dimensional array needs none of these; ~2 ms of a worker's imports)."""
    from functools import cache

    return cache(lambda: re.compile(pattern, flags))


_COMMENT_RE = _lazy(r"//[^\n]*|/\*.*?(?:\*/|\Z)", re.S)
_INT = r"(?:0[xX][0-9a-fA-F]+|\d+)"
_DIMS = rf"(?:\[\s*{_INT}\s*[uU]?\s*\]\s*)+"
_GLSL_ARRAY_RE = _lazy(rf"\b([A-Za-z_]\w*)\s*(?:{_DIMS})?\s+([A-Za-z_]\w*)\s*({_DIMS})|"
                       rf"\b([A-Za-z_]\w*)\s*({_DIMS})\s*[A-Za-z_]")
_NOT_TYPES = {"return", "else", "case", "do"}
_DIM_RE = _lazy(_INT)
_WGSL_ARRAY_RE = _lazy(rf"\barray\s*<[^;{{}}]*?,\s*({_INT})[iu]?\s*>")
_NEST_RE = _lazy(r"[{}()\[\]]")
_WGSL_OPERATOR_RE = _lazy(r"[;{}]|&&|\|\||<<|>>|[-+*/%&|^]|[<>]=?|[!=]=")


def blank_comments(text: str) -> str:
    """`text` with comments replaced by spaces (newlines kept, so every offset still points home)."""
    return _COMMENT_RE().sub(lambda m: "".join(c if c == "\n" else " " for c in m.group(0)), text)


def _elements(dims: str) -> int:
    n = 1
    for m in _DIM_RE().finditer(dims):
        n *= int(m.group(0), 0)
    return n


def _too_large(n: int) -> str:
    return f"array of {n} elements is larger than Prism's limit of {MAX_ARRAY_ELEMENTS} elements"


def _nesting(code: str, locate: Locate, start: int = 0) -> None:
    depth = 0
    for m in _NEST_RE().finditer(code, start):
        if m.group(0) in "{([":
            depth += 1
            if depth > MAX_NESTING:
                raise error(*locate(m.start()), f"nested more than {MAX_NESTING} deep (Prism's limit)")
        elif depth:
            depth -= 1


_GLSL_CANDIDATE_RE = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)|\[\s*(?:0[xX][0-9a-fA-F]+|\d{7,})|\]\s*\[", re.S)


def check_glsl(text: str, locate: Locate, start: int = 0) -> None:
    """Array sizes of GLSL `text` (from offset `start`); `locate(offset)` -> FILE, LINE, COL. (Brace
    nesting is checked by the interface scan, which counts braces anyway.) Only statements with a large
    literal size or several dimensions are looked at closely, so this stays cheap on large sources."""
    done = -1
    for c in _GLSL_CANDIDATE_RE.finditer(text, start):
        if c.group(0)[0] == "/" or c.start() < done:
            continue
        a = max(text.rfind(";", 0, c.start()), text.rfind("{", 0, c.start()), text.rfind("}", 0, c.start())) + 1
        ends = [i for i in (text.find(";", c.end()), text.find("{", c.end())) if i >= 0]
        b = min(ends) if ends else len(text)
        done = b
        code = blank_comments(text[a:b])
        for m in _GLSL_ARRAY_RE().finditer(code):
            if m.group(3) is not None:
                if m.group(1) in _NOT_TYPES:
                    continue
                n, at = _elements(m.group(3)) * _elements(m.group(0)[:m.start(2) - m.start()]), m.start(3)
            else:
                n, at = _elements(m.group(5)), m.start(5)
            if n > MAX_ARRAY_ELEMENTS:
                raise error(*locate(a + at), _too_large(n))


def check_wgsl(text: str, locate: Locate) -> None:
    """Array sizes, nesting and statement length of WGSL `text`."""
    code = blank_comments(text)
    for m in _WGSL_ARRAY_RE().finditer(code):
        n = int(m.group(1), 0)
        if n > MAX_ARRAY_ELEMENTS:
            raise error(*locate(m.start(1)), _too_large(n))
    _nesting(code, locate)
    count, first = 0, 0
    for m in _WGSL_OPERATOR_RE().finditer(code):
        if m.group(0) in ";{}":
            count = 0
            continue
        if count == 0:
            first = m.start()
        count += 1
        if count > MAX_STATEMENT_OPERATORS:
            raise error(*locate(first), f"expression with more than {MAX_STATEMENT_OPERATORS} operators "
                                        f"(Prism's limit; split it into several statements)")


def text_locator(path: str, text: str) -> Locate:
    """A `Locate` for a whole file's text."""
    import bisect

    starts = [0]
    i = text.find("\n")
    while i >= 0:
        starts.append(i + 1)
        i = text.find("\n", i + 1)

    def locate(offset: int) -> tuple[str, int, int]:
        i = bisect.bisect_right(starts, offset) - 1
        return path, i + 1, offset - starts[i] + 1

    return locate
