"""The Metal stand-in as a precompiled header, so that the MSL check parses `shim/metal_stdlib` (and the
C++ standard headers it includes, most of the cost) once per clang and stand-in instead of once per stage.

`ready(cxx, digest)` returns the PCH (`clang -x c++-header shim/metal_stdlib -o KEY.pch`), built on first
use and kept under the cache directory (`msl-pch/KEY.pch`, KEY: the check's digest of clang and the
stand-in's contents, the stand-in's paths and stats, the flags), written atomically; None where it
cannot be built. `usable(text)` says whether a stage can be checked with it: its first code line
includes a stand-in header, so reading the PCH first is what that `#include` does anyway.

The PCH only ever speeds up a pass: check.py trusts clang's exit status 0 with it; any other outcome
(an error in the MSL, a gap of the stand-in, or a PCH clang cannot read: stale, corrupt, missing) is
decided by the plain headers, so a PCH can never make the check refuse or warn where they would not.
A PCH that clang reports unusable (`broken(stderr)`) is deleted and rebuilt on the next check.
"""
from __future__ import annotations

import os
import re
from pathlib import Path

from . import clang as build

# the stand-in's headers an MSL stage includes; each starts by including metal_stdlib
HEADERS = ("metal_stdlib", "simd/simd.h", "metal_atomic")
EXTRA = ("-fpch-instantiate-templates",)  # the stand-in's own template uses, instantiated once, in the PCH
KEEP = 8  # PCHs kept in the cache directory (other checkouts' and clangs'); older ones are deleted
_INCLUDE = re.compile(r'\s*#\s*include\s*<(' + "|".join(map(re.escape, HEADERS)) + r')>\s*(?://.*)?$')
_QUIET = re.compile(r'\s*(?://.*)?$|\s*#\s*pragma\s+clang\s+diagnostic\s+ignored\s+"-W[\w-]+"\s*$')
# what clang 14-16 say about a PCH they cannot use (missing, corrupt, stale, built by another clang or flags)
_BROKEN = re.compile(r"PCH file|precompiled header|AST file|module file")


def usable(text: str) -> bool:
    """Whether `text`'s first line of code includes a stand-in header (before it: blank lines, comments, and
    SPIRV-Cross's `#pragma clang diagnostic ignored "-W…"`, which concern warnings only)."""
    for line in text.split("\n", 64)[:64]:
        if _INCLUDE.match(line):
            return True
        if not _QUIET.match(line):
            return False
    return False


def key(cxx: str, digest: str) -> str:
    """The PCH's name: the check's digest (clang, the stand-in's contents), the stand-in's paths and stats
    (clang records them in the PCH and checks them), the flags."""
    from ...identity import sha256

    h = sha256(digest.encode())
    for p in build.shim_files():
        st = p.stat()
        h.update(f"\0{p}:{st.st_size}:{st.st_mtime_ns}".encode())
    h.update("\0".join((*build.flags(cxx), *EXTRA)).encode())
    return h.hexdigest()[:32]


def ready(cxx: str, digest: str) -> Path | None:
    """The PCH for `cxx` and the stand-in: the cached one, else built now (None: it cannot be built)."""
    name = key(cxx, digest)
    root = build.cache_root() / "msl-pch"
    pch = root / f"{name}.pch"
    if pch.is_file():
        return pch
    if (root / f"{name}.none").is_file():  # this clang cannot build it: asked once
        return None
    return _build(cxx, root, name)


def command(cxx: str, pch: Path | None) -> list[str]:
    """The check's clang command line for one stage on stdin, with `pch` where given."""
    return [cxx, *build.flags(cxx), "-fsyntax-only", "-ferror-limit=50", "-I", str(build.SHIM),
            *(("-include-pch", str(pch)) if pch else ()), "-"]


def broken(stderr: str) -> bool:
    """Whether clang's `stderr` says the PCH it was given is unusable (rather than judging the MSL)."""
    return any(_BROKEN.search(line) for line in stderr.splitlines()
               if line.startswith(("fatal error:", "error:")) or ": fatal error: " in line)


def discard(pch: Path) -> None:
    """Delete an unusable PCH (the next check builds it again)."""
    try:
        pch.unlink()
    except OSError:
        pass


def _build(cxx: str, root: Path, name: str) -> Path | None:
    import subprocess

    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError:
        return None
    tmp = root / f".{name}.{os.getpid()}.tmp"
    header = build.SHIM / "metal_stdlib"
    cmd = [cxx, *build.flags(cxx), *EXTRA, "-I", str(build.SHIM), "-x", "c++-header", str(header), "-o", str(tmp)]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True)
    except OSError:
        return None
    if proc.returncode != 0 or not tmp.is_file():
        try:
            tmp.unlink(missing_ok=True)
            if proc.returncode > 0:  # clang's own refusal (not a signal): remembered, not asked again
                (root / f"{name}.none").write_text(proc.stderr[-2000:])
        except OSError:
            pass
        return None
    pch = root / f"{name}.pch"
    try:
        os.replace(tmp, pch)  # (atomic: a check never reads half a PCH)
    except OSError:
        tmp.unlink(missing_ok=True)
        return None
    _prune(root)
    return pch


def _prune(root: Path) -> None:
    """Keep the KEEP most recently built PCHs."""
    try:
        old = sorted(root.glob("*.pch"), key=lambda p: p.stat().st_mtime_ns, reverse=True)[KEEP:]
    except OSError:
        return
    for p in old:
        try:
            p.unlink()
        except OSError:
            pass
