"""Finding clang for the MSL shim, the flags every use shares, the shim's files, and the identity of the MSL
check (clang + shim) that the compile and build caches key on."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

from ...native_format import CACHE

HERE = Path(__file__).resolve().parent
SHIM = HERE / "shim"
CLANG_NAMES = ("clang++-14", "clang++-15", "clang++-16", "clang++")
BASE_FLAGS = ("-std=c++17", "-x", "c++", "-Wno-unknown-attributes")
INSTALL = "install clang (Debian: apt-get install clang-14)"


def flags(cxx: str) -> tuple[str, ...]:
    """BASE_FLAGS, and what the shim's 16-bit `half` needs from this compiler: nothing where clang has
    `_Float16` (clang 15+ on x86-64), else __fp16 arguments and returns allowed (clang 14)."""
    return BASE_FLAGS + (() if has_float16(cxx) else HALF_ARGUMENTS)


HALF_ARGUMENTS = ("-Xclang", "-fallow-half-arguments-and-returns")
_float16: dict[bytes, bool] = {}


def has_float16(cxx: str) -> bool:
    """Whether `cxx` compiles `_Float16` for the host (asked once per compiler, remembered on disk)."""
    ident = compiler_id(cxx)
    if ident in _float16:
        return _float16[ident]
    import hashlib

    memo = cache_root() / "msl-float16" / hashlib.sha256(ident).hexdigest()[:32]
    if memo.is_file():
        _float16[ident] = memo.read_text() == "1"
        return _float16[ident]
    import subprocess

    proc = subprocess.run([cxx, *BASE_FLAGS, "-fsyntax-only", "-"], input="_Float16 f(_Float16 x) { return x; }\n",
                          capture_output=True, text=True)
    _float16[ident] = proc.returncode == 0
    try:
        memo.parent.mkdir(parents=True, exist_ok=True)
        memo.write_text("1" if _float16[ident] else "0")
    except OSError:
        pass
    return _float16[ident]


def clang() -> str | None:
    """The clang++ to use: $PRISM_CLANG, else the first of clang++-14/15/16/clang++ on PATH."""
    env = os.environ.get("PRISM_CLANG")
    if env:
        return shutil.which(env)
    for name in CLANG_NAMES:
        found = shutil.which(name)
        if found:
            return found
    return None


def cache_root() -> Path:
    env = os.environ.get(CACHE["root_env"])  # PRISM_CACHE_DIR
    if env:
        return Path(env)
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "prism"


def shim_files() -> list[Path]:
    return sorted(p for p in SHIM.rglob("*") if p.is_file())


def compiler_id(cxx: str) -> bytes:
    st = os.stat(os.path.realpath(cxx))
    return f"{os.path.realpath(cxx)}:{st.st_size}:{st.st_mtime_ns}".encode()


def checker_identity(options: dict) -> str | None:
    """What the MSL check of a compile with `options` depends on, for cache keys (`prism compile`'s result
    cache and `prism build`'s): the clang it runs and the stand-in's files (path, size, mtime); None when
    it does not run (`msl_check` off, or no clang)."""
    if not options.get("msl_check", True):
        return None
    cxx = clang()
    if cxx is None:
        return None
    parts = [compiler_id(cxx).decode()]
    for p in shim_files():
        st = p.stat()
        parts.append(f"{p.relative_to(SHIM).as_posix()}:{st.st_size}:{st.st_mtime_ns}")
    return "|".join(parts)
