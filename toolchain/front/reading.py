"""The front door: reading a source or include file as text (UTF-8, lines as compilers count them).

Everything a front end reads comes through `read_utf8`, which accepts regular files only (a FIFO, a
device or a directory is refused without blocking on it), at most `MAX_SOURCE_BYTES`, UTF-8 without
NUL bytes; each refusal is a located error. `clip` shortens text quoted in an error message so that a
message never carries more than a short piece of the offending line."""
from __future__ import annotations

import os
import stat

from ..errors import MEMORY_SOURCES, error
from ..native_format import MAX_SOURCE_BYTES  # one source or include file (32 MiB; shader sources are kilobytes)

STDIN = "<stdin>"  # the name of the source `prism compile -` reads from standard input
HLSL_EXTENSIONS = (".hlsl", ".hlsli", ".fx")  # HLSL sources (front.hlsl)


def is_hlsl_path(path) -> bool:
    """Whether `path` names an HLSL source (by its suffix)."""
    return os.path.splitext(str(path))[1].lower() in HLSL_EXTENSIONS


def provide(name: str, text: str) -> None:
    """Make `read_utf8(name)` read `text` (standard input; undecodable bytes kept as surrogates, for the
    front door to locate) and diagnostics quote its lines."""
    MEMORY_SOURCES[name] = text


def clip(text: str, limit: int = 60) -> str:
    """`text` for quoting in a message: at most `limit` characters (an ellipsis marks a cut)."""
    text = text.replace("\n", " ")
    return text if len(text) <= limit else text[:limit - 1] + "…"


def not_regular(path: str) -> str:
    """What a path that exists but is no regular file is, for a message: "is a directory", "is not a
    regular file (a FIFO)"."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return "cannot be read"
    if stat.S_ISDIR(mode):
        return "is a directory"
    kind = "a FIFO" if stat.S_ISFIFO(mode) else "a device" if (stat.S_ISCHR(mode) or stat.S_ISBLK(mode)) \
        else "a socket"
    return f"is not a regular file ({kind})"


def _read_bytes(path: str) -> bytes:
    """The file's bytes; OSError for anything but a regular file of at most MAX_SOURCE_BYTES."""
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC | getattr(os, "O_NOCTTY", 0))
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            kind = "a directory" if stat.S_ISDIR(st.st_mode) else \
                "a FIFO" if stat.S_ISFIFO(st.st_mode) else "a device" if \
                (stat.S_ISCHR(st.st_mode) or stat.S_ISBLK(st.st_mode)) else "a socket"
            raise OSError(0, f"not a regular file ({kind})")
        if st.st_size > MAX_SOURCE_BYTES:
            raise OSError(0, f"file is {st.st_size} bytes, more than the {MAX_SOURCE_BYTES >> 20} MiB "
                             f"Prism reads from one source or include file")
        chunks, total = [], 0
        while True:
            b = os.read(fd, 1 << 20)
            if not b:
                break
            total += len(b)
            if total > MAX_SOURCE_BYTES:  # a file that grows while read
                raise OSError(0, f"file is more than the {MAX_SOURCE_BYTES >> 20} MiB Prism reads from one "
                                 f"source or include file")
            chunks.append(b)
        return b"".join(chunks)
    finally:
        os.close(fd)


def _where(data: bytes, pos: int) -> tuple[int, int]:
    line_start = data.rfind(b"\n", 0, pos) + 1
    return data.count(b"\n", 0, pos) + 1, len(data[line_start:pos].decode("utf-8", "replace")) + 1


def read_utf8(path: str, display: str | None = None, *, loc: tuple[str, int, int] | None = None) -> str:
    """Read `path` as UTF-8 text. Errors point at `display` (or `loc`, for a failed open)."""
    display = display or path
    try:
        data = MEMORY_SOURCES[path].encode("utf-8", "surrogateescape") if path in MEMORY_SOURCES \
            else _read_bytes(path)
    except OSError as e:
        if loc is not None:
            raise error(loc[0], loc[1], loc[2], f"cannot read '{clip(display)}': {e.strerror}") from None
        raise error(display, 0, 0, f"cannot read file: {e.strerror}") from None
    nul = data.find(b"\0")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        if 0 <= nul < e.start:
            line, col = _where(data, nul)
            raise error(display, line, col, "NUL byte (source files must be text)") from None
        line, col = _where(data, e.start)
        raise error(display, line, col,
                    f"invalid UTF-8 byte 0x{data[e.start]:02x} (source files must be UTF-8)") from None
    if nul >= 0:
        line, col = _where(data, nul)
        raise error(display, line, col, "NUL byte (source files must be text)")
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
