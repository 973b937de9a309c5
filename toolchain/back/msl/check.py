"""The clang check of MSL outputs (`prism compile` and `prism build` alike): each emitted stage, prepared
as for the cpu-msl harness (`source.prepare`), through `clang++ -fsyntax-only` against the Metal-stdlib
shim. What clang says is judged by `verdict`: an error the stand-in can judge refuses the target; a gap
of the stand-in (a name of Metal's library it lacks) keeps the output with a located `msl-not-checked`
warning ("MSL checked except: Prism's Metal stand-in lacks `texture3d`").

Runs when clang is installed (`clang.clang()`), off with `--no-msl-check`. The stages are checked in
parallel processes, against the stand-in as a precompiled header (`pch`: a pass there is a pass; any
other outcome is decided by the plain headers), and a passing result is remembered by content (text,
shim, compiler) under the cache directory, so an unchanged output costs nothing the next time. A
rejected stage is an error at the source line the emitted line most likely came from (the line of the
stage's source sharing the most identifiers with it; else the stage's first line), naming the emitted
file, line and column.
"""
from __future__ import annotations

import re

from . import clang as build

# (subprocess, the harness's `source` and `verdict` load only when clang is there to run)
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


def check_bundle(bundle, programs: list[str] | None = None, targets: list[str] | None = None) -> None:
    """Raise a PrismError for the first MSL output clang rejects for a reason the Metal stand-in can
    judge; where clang's complaint is a gap of the stand-in (`verdict`), keep the output and add the
    located `msl-not-checked` warning to the bundle and its program (`programs`: only those). The targets
    checked are those whose emitter declares `CHECK = "msl"` (`targets`: only those). Nothing when
    clang is missing."""
    import json

    from toolchain.errors import error

    cxx = build.clang()
    if cxx is None:
        return
    from . import source
    from ..checks import bundle_targets_with_check

    checked = set(bundle_targets_with_check(bundle, "msl") if targets is None else targets)
    items = [(prog, stage, out) for prog, pb in bundle.programs.items() if programs is None or prog in programs
             for t, stages in pb.outputs.items() if t in checked for stage, out in stages.items()]
    done = build.cache_root() / "msl-check"
    todo, judged = [], []
    for prog, stage, out in items:
        prepared = source.prepare(out.code)
        key = _key(cxx, prepared.text)
        try:  # a stage checked before: empty (it passed) or the gaps it had, as JSON
            remembered = (done / key).read_text()
        except OSError:
            remembered = None
        if remembered is not None:
            if remembered:
                from . import verdict  # (what clang said is read only where there is something to judge)

                v = json.loads(remembered)
                judged.append((prog, stage, out, prepared, verdict.Verdict(
                    gaps=v["gaps"], first=verdict.Diag("<stdin>", v["line"], v["col"], v["message"]))))
            continue
        todo.append((prog, stage, out, prepared, key))
    first = None
    if todo:
        from . import verdict
    for (prog, stage, out, prepared, key), (returncode, stderr) in zip(todo, _run(cxx, [t[3].text for t in todo])):
        v = verdict.judge(stderr, returncode)
        if v.error is None:
            done.mkdir(parents=True, exist_ok=True)
            (done / key).write_text("" if v.ok else json.dumps(
                {"gaps": v.gaps, "line": v.first.line, "col": v.first.col, "message": v.first.message}))
            if not v.ok:
                judged.append((prog, stage, out, prepared, v))
            continue
        if first is not None:
            continue
        d = v.error
        col = prepared.column(d.line, d.col) if d.line else 0
        file, src_line, emitted = _origin(bundle, prog, stage, out, d.line, col)
        where = f"{out.file}:{d.line}:{col}" if d.line else out.file
        snippet = f" in `{emitted.strip()}`" if emitted.strip() else ""
        inside = f" (in Prism's Metal stand-in, {d.standin})" if d.standin else ""
        first = error(file, src_line, 1, f"target {out.target} ({stage}): clang rejected the emitted MSL at {where}: "
                                         f"{d.message}{inside}{snippet} (checked against Prism's Metal-stdlib "
                                         f"shim; --no-msl-check skips this)")
    if first is not None:
        raise first
    _warn(bundle, judged)


def _run(cxx: str, texts: list[str]) -> list[tuple[int, str]]:
    """clang's (exit status, stderr) for each prepared stage, all in parallel: with the stand-in's PCH where
    one is usable (`pch`), which decides a pass only; a stage that does not pass with it is run again on
    the plain headers, whose outcome then stands (a PCH clang calls unusable is deleted, then rebuilt)."""
    if not texts:
        return []
    import subprocess

    from . import pch

    def start(text, use):
        p = subprocess.Popen(pch.command(cxx, use), stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
        p.stdin.write(text)
        p.stdin.close()
        return p

    made = pch.ready(cxx, _checker_key(cxx).hexdigest())
    uses = [made if made is not None and pch.usable(text) else None for text in texts]
    procs = [start(text, use) for text, use in zip(texts, uses)]
    results = [_finish(p) for p in procs]
    again = {}
    for i, (text, use) in enumerate(zip(texts, uses)):
        if use is not None and results[i][0] != 0:
            if pch.broken(results[i][1]):
                pch.discard(use)
            again[i] = start(text, None)
    for i, p in again.items():
        results[i] = _finish(p)
    return results


def _finish(p) -> tuple[int, str]:
    stderr = p.stderr.read()
    return p.wait(), stderr


def _origin(bundle, prog: str, stage: str, out, line: int, col: int = 0) -> tuple[str, int, str]:
    """(source file, line, emitted line) for line `line` of an emitted stage: the source line sharing the
    most identifiers with the emitted text from column `col` to the end of that parameter or expression,
    else with the whole emitted line."""
    emitted = out.code.split("\n")[line - 1] if 0 < line <= out.code.count("\n") + 1 else ""
    st = bundle.unit.program(prog).stages.get(stage) if getattr(bundle, "unit", None) else None
    if st is None:
        return bundle.source, 0, emitted
    file, src_line = st.origin(1)
    if col > 0:
        file, src_line = source_line(st, re.split(r"[,;)]", emitted[col - 1:], maxsplit=1)[0])
    if col <= 0 or (file, src_line) == st.origin(1):
        file, src_line = source_line(st, emitted)
    return file, src_line, emitted


def _warn(bundle, judged: list) -> None:
    """The `msl-not-checked` warnings of the stages with gaps, under the compile's -W policy."""
    from toolchain.errors import PrismError
    from toolchain.warn import apply_policy, as_error, warning

    from .verdict import sentence

    opts = getattr(bundle, "options", None) or {}
    for prog, stage, out, prepared, v in judged:
        d = v.first
        col = prepared.column(d.line, d.col) if d.line else 0
        file, src_line, _ = _origin(bundle, prog, stage, out, d.line, col)
        where = f"{out.file}:{d.line}:{col}" if d.line else out.file
        w = warning("msl-not-checked", file, src_line, 1 if src_line else 0,
                    f"target {out.target} ({stage}): {sentence(v.gaps)} (clang at {where}: {d.message}); the output is "
                    f"kept, checked up to there")
        kept, errors = apply_policy([w], opts.get("warnings_off", []), opts.get("werror", []))
        if errors:
            raise PrismError([as_error(e) for e in errors])
        for x in kept:
            if x not in bundle.warnings:
                bundle.warnings.append(x)
            pb = bundle.programs.get(prog)
            if pb is not None and x not in pb.warnings:
                pb.warnings.append(x)
