"""`prism compile`'s clang check of MSL outputs: each emitted stage, prepared as for the cpu-msl
harness (`source.prepare`), through `clang++ -fsyntax-only` against the Metal-stdlib shim.

Runs when clang is installed (`clang.clang()`), off with `--no-msl-check`. The stages are checked in
parallel processes, and a passing result is remembered by content (text, shim, compiler) under the
cache directory, so an unchanged output costs nothing the next time. A rejected stage is an error at
the source line the emitted line most likely came from (the line of the stage's source sharing the
most identifiers with it; else the stage's first line), naming the emitted file, line and column.
"""
from __future__ import annotations

import re

from . import clang as build

# (subprocess and the harness's `source` load only when clang is there to run)
_DIAG = re.compile(r"^<stdin>:(\d+):(\d+): (?:fatal )?error: (.*)$", re.M)
_IDENT = re.compile(r"[A-Za-z_]\w*")
# words both languages share that say nothing about where a line came from
_COMMON = {"in", "out", "inout", "uniform", "const", "return", "if", "else", "for", "while", "do", "break",
           "continue", "void", "bool", "int", "uint", "float", "true", "false", "layout", "location", "binding",
           "flat", "smooth", "struct", "main", "discard"}


def _key(cxx: str, text: str) -> str:
    h = _checker_key(cxx).copy()
    h.update(text.encode())
    return h.hexdigest()[:32]


_checker_keys: dict = {}


def _checker_key(cxx: str):
    """The digest of what every check by `cxx` shares (the compiler, the shim's files), made once while
    they are unchanged (a long-lived compile server sees an edited shim: its stats are in the memo's key)."""
    shim = build.shim_files()
    memo = (build.compiler_id(cxx), tuple((str(p), p.stat().st_size, p.stat().st_mtime_ns) for p in shim))
    if memo not in _checker_keys:
        from ...identity import sha256

        h = sha256(memo[0] + b"\0check\0")
        for p in shim:
            h.update(p.read_bytes())
        _checker_keys.clear()
        _checker_keys[memo] = h
    return _checker_keys[memo]


def source_line(stage_source, emitted: str) -> tuple[str, int]:
    """(file, line) of the source line sharing the most identifiers with `emitted`."""
    file, first = stage_source.origin(1)
    glsl = getattr(stage_source, "glsl", "") or ""
    words = {w for w in _IDENT.findall(emitted) if len(w) > 1 and w not in _COMMON}
    best, best_n = None, 0
    for i, line in enumerate(glsl.splitlines(), start=1):
        n = len(words & set(_IDENT.findall(line)))
        if n > best_n:
            best, best_n = i, n
    return stage_source.origin(best) if best else (file, first)


def check_bundle(bundle) -> None:
    """Raise a PrismError for the first MSL output clang rejects; nothing when clang is missing."""
    from toolchain.errors import error

    cxx = build.clang()
    if cxx is None:
        return
    from . import source
    items = [(prog, stage, out) for prog, pb in bundle.programs.items()
             for t, stages in pb.outputs.items() if t == "msl" for stage, out in stages.items()]
    done = build.cache_root() / "msl-check"
    procs = []
    for prog, stage, out in items:
        prepared = source.prepare(out.code)
        key = _key(cxx, prepared.text)
        if (done / key).exists():
            continue
        import subprocess

        p = subprocess.Popen([cxx, *build.BASE_FLAGS, "-fsyntax-only", "-ferror-limit=1", "-I", str(build.SHIM), "-"],
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        p.stdin.write(prepared.text)
        p.stdin.close()
        procs.append((prog, stage, out, prepared, key, p))
    first = None
    for prog, stage, out, prepared, key, p in procs:
        stderr = p.stderr.read()
        p.wait()
        if p.returncode == 0:
            done.mkdir(parents=True, exist_ok=True)
            (done / key).write_bytes(b"")
            continue
        if first is not None:
            continue
        m = _DIAG.search(stderr)
        line, col, msg = (int(m.group(1)), int(m.group(2)), m.group(3)) if m else (0, 0, stderr.strip()[:300])
        emitted = out.code.split("\n")[line - 1] if 0 < line <= out.code.count("\n") + 1 else ""
        st = bundle.unit.program(prog).stages.get(stage) if getattr(bundle, "unit", None) else None
        file, src_line = source_line(st, emitted) if st is not None else (bundle.source, 0)
        where = f"{out.file}:{line}:{prepared.column(line, col)}"
        snippet = f" in `{emitted.strip()}`" if emitted.strip() else ""
        first = error(file, src_line, 1, f"target msl ({stage}): clang rejected the emitted MSL at {where}: "
                                         f"{msg}{snippet} (checked against Prism's Metal-stdlib shim; "
                                         f"--no-msl-check skips this)")
    if first is not None:
        raise first
