"""Diagnostics: every error Prism reports points at a line of a file the user wrote.

A `Diagnostic` is one message; a `PrismError` carries one or more of them and is the only
exception type the CLI turns into `FILE:LINE:COL: error: …` output (exit 1, no traceback).
A diagnostic without a position reads `FILE: error: …`; one without a file `prism: error: …`.
`Reporter` prints them as the command line asked (`--errfmt`, `--color`): on a terminal with the
source line and a caret under the column, in colour unless NO_COLOR; `json` is one document.
"""
from __future__ import annotations

import os
import sys

from collections.abc import Iterable  # (these two are loaded by the time any `prism` process gets here)
from io import TextIOBase

_FIELDS = ("file", "line", "col", "message", "severity")
EXCERPT_WIDTH = 160  # characters of a source line shown under a diagnostic
NO_FILE = ("", "<command line>")  # diagnostics about the invocation itself: `prism: error: …`
_SGR = {"error": "1;31", "warning": "1;35", "note": "1;36", "where": "1", "caret": "1;32", "gutter": "1;34"}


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

    def where(self, errfmt: str = "gcc") -> str:
        """`FILE:LINE:COL` (msvc: `FILE(LINE,COL)`), `FILE:LINE`, `FILE` or `prism` — no zeros."""
        file = "prism" if self.file in NO_FILE else self.file
        if self.line <= 0:
            return file
        if errfmt == "msvc":
            return f"{file}({self.line},{self.col})" if self.col > 0 else f"{file}({self.line})"
        return f"{file}:{self.line}:{self.col}" if self.col > 0 else f"{file}:{self.line}"

    def format(self, errfmt: str = "gcc", color: bool = False) -> str:
        """Render as `gcc` (FILE:LINE:COL: error: msg), `msvc` (FILE(LINE,COL): error: msg) or `json`;
        `color`: ANSI SGR codes on the position and the severity (as gcc and rustc print them)."""
        if errfmt == "json":
            import json

            return json.dumps(self.as_dict())
        # one line per diagnostic, whatever a library's log holds (tools parse these line by line)
        message = "; ".join(ln.strip() for ln in self.message.splitlines() if ln.strip()) or self.message
        if color:
            return f"{_paint('where', self.where(errfmt) + ':')} {_paint(self.severity, self.severity + ':')} " \
                   f"{_paint('where', message)}"
        return f"{self.where(errfmt)}: {self.severity}: {message}"

    def excerpt(self, color: bool = False) -> list[str]:
        """The source line and a caret under the column (gcc's layout), or [] when the line cannot be
        read (no position, no such file, binary). Tabs before the column are kept so the caret aligns."""
        if self.line <= 0 or self.file in NO_FILE:
            return []
        text = _source_line(self.file, self.line)
        if text is None:
            return []
        # control characters (an escape sequence in a source) are shown, not sent to the terminal
        text = "".join(c if c == "\t" or c.isprintable() else "\ufffd" for c in text)
        col = self.col
        if len(text) > EXCERPT_WIDTH:  # a long line: the part around the column
            start = max(0, min(col - 1 - EXCERPT_WIDTH // 2, len(text) - EXCERPT_WIDTH)) if col > 0 else 0
            shown = text[start:start + EXCERPT_WIDTH]
            text = ("…" if start else "") + shown + ("…" if start + EXCERPT_WIDTH < len(text) else "")
            col = col - start + (1 if start else 0) if col > 0 else 0
        number = str(self.line)
        pad = " " * len(number)
        lines = [f" {_paint('gutter', number + ' |') if color else number + ' |'} {text}"]
        if col > 0:
            lead = "".join(c if c == "\t" else " " for c in text[:col - 1])
            lines.append(f" {_paint('gutter', pad + ' |') if color else pad + ' |'} {lead}"
                         f"{_paint('caret', '^') if color else '^'}")
        return lines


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


class SetupError(PrismError, RuntimeError):
    """Prism cannot run here (its native core is not built): the user's to fix, exit 1 — also a
    RuntimeError, which is what callers that can do without the core catch."""

    def __str__(self) -> str:
        return "; ".join(d.message for d in self.diagnostics)

    def __reduce__(self):
        return (SetupError, (self.diagnostics,))


class TargetRefusal(PrismError):
    """Prism's located refusal: target `target` cannot express what the source means ("target T cannot
    express …"). A result, not a failure of the source: `prism matrix` marks such a cell unsupported."""

    def __init__(self, diagnostics: Diagnostic | Iterable[Diagnostic], target: str):
        self.target = target
        super().__init__(diagnostics)

    def __reduce__(self):
        return (TargetRefusal, (self.diagnostics, self.target))


def cannot_express(file: str, line: int, col: int, target: str, what: str) -> TargetRefusal:
    """Prism's sentence "target TARGET cannot express WHAT", located, as a TargetRefusal."""
    return TargetRefusal(Diagnostic(str(file), line, col, f"target {target} cannot express {what}"), target)


class InternalError(PrismError):
    """A bug in Prism itself (an unexpected exception, possibly in a worker): the CLI exits 70 (EX_SOFTWARE), not 1."""

    def __reduce__(self):
        return (InternalError, (self.diagnostics,))


def _paint(kind: str, text: str) -> str:
    return f"\x1b[{_SGR.get(kind, '1')}m{text}\x1b[0m"


_LINE_CACHE: dict[str, list[str] | None] = {}
MEMORY_SOURCES: dict[str, str] = {}  # sources that are no file ("<stdin>") -> text; front.reading.provide fills it


def _source_line(file: str, line: int) -> str | None:
    if file not in _LINE_CACHE:
        try:
            if file in MEMORY_SOURCES:
                text = MEMORY_SOURCES[file]
            elif not os.path.isfile(file):  # never block on a FIFO or read a device for an excerpt
                text = ""
            else:
                with open(file, "rb") as f:
                    data = f.read(32 << 20)
                text = data.decode("utf-8")
            _LINE_CACHE[file] = None if "\0" in text else text.splitlines()
        except (OSError, UnicodeDecodeError, ValueError):
            _LINE_CACHE[file] = None
    lines = _LINE_CACHE[file]
    return lines[line - 1].rstrip("\r\n") if lines and 0 < line <= len(lines) else None


def color_wanted(choice: str, stream: TextIOBase) -> bool:
    """`--color always|never|auto`: auto is on for a terminal unless NO_COLOR is set (no-color.org)."""
    if choice == "always":
        return True
    if choice == "never":
        return False
    return bool(getattr(stream, "isatty", lambda: False)()) and not os.environ.get("NO_COLOR")


class Reporter:
    """Where a command's diagnostics go. gcc/msvc: one line each as they come (plus, on a terminal or
    with `--color always`, the source line and a caret; colour as `color_wanted` says). json: nothing
    until `close()`, which writes one document `{"diagnostics": [...], "summary": ...}` — so the whole
    stream parses with one `json.loads`."""

    def __init__(self, errfmt: str = "gcc", color: str = "auto", stream: TextIOBase | None = None):
        self.errfmt = errfmt
        self.stream = stream or sys.stderr
        tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.excerpts = errfmt != "json" and (color == "always" or (color == "auto" and tty))
        self.color = errfmt != "json" and color_wanted(color, self.stream)
        self.collected: list[dict] = []
        self.summary_text: str | None = None
        self.handed_off = False

    def add(self, diagnostics: Iterable[Diagnostic]) -> None:
        for d in diagnostics:
            if self.errfmt == "json":
                self.collected.append(d.as_dict())
                continue
            print(d.format(self.errfmt, self.color), file=self.stream)
            if self.excerpts:
                for ln in d.excerpt(self.color):
                    print(ln, file=self.stream)

    def summary(self, text: str, json_only: bool = False) -> None:
        """A command's closing line (json: the document's `summary`); `json_only`: a failure's, which the
        other formats leave to the diagnostics (and which never replaces a summary already given)."""
        if self.errfmt == "json":
            if not (json_only and self.summary_text is not None):
                self.summary_text = text
            return
        if not json_only:
            print(text, file=self.stream)

    def hand_off(self) -> None:
        """Another process reported this command on the same stream (the compile server's fork, on
        this process's stderr): `close()` writes nothing."""
        self.handed_off = True

    def close(self) -> None:
        if self.errfmt == "json" and not self.handed_off:
            import json

            doc: dict = {"diagnostics": self.collected}
            if self.summary_text is not None:
                doc["summary"] = self.summary_text
            print(json.dumps(doc), file=self.stream)
            self.collected, self.summary_text = [], None


def did_you_mean(word: str, known: Iterable[str]) -> str:
    """` (did you mean `wgsl`?)` for the closest known word (difflib), else ''."""
    import difflib

    close = difflib.get_close_matches(word, list(known), n=1, cutoff=0.6)
    return f" (did you mean `{close[0]}`?)" if close else ""


def error(file: str, line: int, col: int, message: str) -> PrismError:
    """Shorthand for a PrismError holding one error diagnostic."""
    return PrismError(Diagnostic(str(file), line, col, message))
