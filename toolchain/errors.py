"""Diagnostics: every error Prism reports points at a line of a file the user wrote.

A `Diagnostic` is one message; a `PrismError` carries one or more of them and is the only
exception type the CLI turns into `FILE:LINE:COL: error: …` output (exit 1, no traceback).
"""
from __future__ import annotations

import json
from collections.abc import Iterable

_FIELDS = ("file", "line", "col", "message", "severity")


class Diagnostic:
    """One located message. `line`/`col` are 1-based; 0 means "whole file". Immutable and compared by
    value. (A plain class, not a dataclass: every `prism` process imports this module, and dataclasses
    would bring `inspect` and its imports into a cache hit that otherwise needs none of them.)"""

    __match_args__ = _FIELDS

    def __init__(self, file: str, line: int, col: int, message: str, severity: str = "error"):
        # "error" | "warning" | "note"
        for k, v in zip(_FIELDS, (file, line, col, message, severity)):
            object.__setattr__(self, k, v)

    file: str
    line: int
    col: int
    message: str
    severity: str

    def __setattr__(self, name, value):
        raise AttributeError(f"cannot assign to field '{name}' (a Diagnostic is immutable)")

    def __delattr__(self, name):
        raise AttributeError(f"cannot delete field '{name}' (a Diagnostic is immutable)")

    def _key(self) -> tuple:
        return tuple(getattr(self, k) for k in _FIELDS)

    def __eq__(self, other) -> bool:
        return self._key() == other._key() if type(other) is Diagnostic else NotImplemented

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        return "Diagnostic(" + ", ".join(f"{k}={getattr(self, k)!r}" for k in _FIELDS) + ")"

    def as_dict(self) -> dict:
        return {k: getattr(self, k) for k in _FIELDS}

    def format(self, errfmt: str = "gcc") -> str:
        """Render as `gcc` (FILE:LINE:COL: error: msg), `msvc` (FILE(LINE,COL): error: msg) or `json`."""
        if errfmt == "json":
            return json.dumps(self.as_dict())
        # one line per diagnostic, whatever a library's log holds (tools parse these line by line)
        message = "; ".join(ln.strip() for ln in self.message.splitlines() if ln.strip()) or self.message
        if errfmt == "msvc":
            return f"{self.file}({self.line},{self.col}): {self.severity}: {message}"
        return f"{self.file}:{self.line}:{self.col}: {self.severity}: {message}"


class PrismError(Exception):
    """A user-facing failure: one or more diagnostics, at least one of them an error."""

    def __init__(self, diagnostics: Diagnostic | Iterable[Diagnostic]):
        if isinstance(diagnostics, Diagnostic):
            diagnostics = [diagnostics]
        self.diagnostics: list[Diagnostic] = list(diagnostics)
        super().__init__(str(self))

    def __str__(self) -> str:
        return "\n".join(d.format() for d in self.diagnostics)

    def __repr__(self) -> str:
        return f"PrismError(diagnostics={self.diagnostics!r})"

    def __eq__(self, other) -> bool:
        return self.diagnostics == other.diagnostics if type(other) is PrismError else NotImplemented

    __hash__ = None  # type: ignore[assignment] - compared by value, like the diagnostics it holds

    def __reduce__(self):  # across a worker's pipe: rebuilt from the diagnostics, not from str(self)
        return (PrismError, (self.diagnostics,))


def error(file: str, line: int, col: int, message: str) -> PrismError:
    """Shorthand for a PrismError holding one error diagnostic."""
    return PrismError(Diagnostic(str(file), line, col, message))
