"""One identity of the installed toolchain, from the package's actual files.

`toolchain_identity(upto)` hashes the content of every Python module and JSON schema of the stages
up to `upto` (`toolchain.layers`), the `prism_runtime` package, the target profiles and the native core; a module added to one of
those stages is covered without a list to keep. The compile server keys its socket on the whole
package ("cli"); the build cache keys outputs on what shapes them ("driver": front ends, hub,
emitters, descriptors, codegen and the compile driver; renderers, reports and the CLI are not part
of it). The native library is keyed on its inode, size, mtime and ctime (ctime changes on every
write and cannot be restored by `cp -p` or tar), so a rebuild or reinstall changes the identity
without reading 30 MB per call.
"""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from .layers import STAGES, rank

PACKAGE = Path(__file__).resolve().parent


def sha256(data: bytes = b""):
    """A hashlib-style SHA-256 object: CPython's own `_sha256` where there is one (~0.4 ms to import, where
    `hashlib` loads OpenSSL's libcrypto, ~3 ms, on the path of every one-shot compile), else hashlib's."""
    try:
        from _sha256 import sha256 as make
    except ImportError:  # pragma: no cover - an interpreter built without it
        from hashlib import sha256 as make
    return make(data)


def targets_dir() -> Path:
    """Where the target profiles live: $PRISM_TARGETS_DIR, else `targets/` beside the package (here, so
    that the identity is computed without loading the profiles' parser: `toolchain.targets` re-exports it)."""
    env = os.environ.get("PRISM_TARGETS_DIR")
    return Path(env) if env else PACKAGE.parent / "targets"


def _module_name(rel: str) -> str:
    """`toolchain/build/cache.py` -> `toolchain.build.cache` (a package's `__init__` is the package)."""
    parts = rel[:-3].split(os.sep)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _package_files(upto: str) -> list[tuple[str, str]]:
    """(path, name relative to the package's parent) of the .py/.json... files of stages up to `upto`."""
    limit = STAGES.index(upto)
    top = str(PACKAGE.parent)
    out = []
    for d, dirs, files in os.walk(PACKAGE):
        dirs[:] = sorted(x for x in dirs if x != "__pycache__")
        for name in sorted(files):
            path = os.path.join(d, name)
            rel = os.path.relpath(path, top)
            ext = os.path.splitext(name)[1]
            if ext == ".py":
                if rank(_module_name(rel)) <= limit:
                    out.append((path, rel))
            elif ext in (".json", ".h", ".metal", ".js", ".html") and upto == "cli":
                out.append((path, rel))
    # the struct layouts codegen writes and the artifact reader: every stage's input (found, not imported:
    # importing it would load numpy)
    from importlib.util import find_spec

    spec = find_spec("prism_runtime")
    if spec is not None and spec.origin:
        runtime = os.path.dirname(spec.origin)
        out += [(os.path.join(runtime, n), os.path.join("prism_runtime", n))
                for n in sorted(os.listdir(runtime)) if n.endswith(".py")]
    return out


def package_files(upto: str = "cli") -> list[Path]:
    """The package's .py and .json files of stages up to `upto`, in a stable order."""
    return [Path(p) for p, _ in _package_files(upto)]


def toolchain_identity(upto: str = "cli") -> str:
    """A hex digest that changes whenever a file shaping the stages up to `upto` changes."""
    return _identity(upto, str(targets_dir()), _native_stat())


def identity_stats(upto: str = "cli") -> list[list]:
    """`[path, size, mtime_ns, ctime_ns, inode]` of every file `toolchain_identity(upto)` covers (modules,
    profiles, the native core): what the native `prism-compile` checks, by stat alone, before it trusts a
    record the Python side wrote (a direct cache entry, the compile server's address)."""
    targets = str(targets_dir())
    try:
        profiles = sorted(os.path.join(targets, n) for n in os.listdir(targets) if n.endswith(".toml"))
    except OSError:
        profiles = []
    natives = [os.path.join(PACKAGE, n) for n, *_ in _native_stat()]
    return stat_records([p for p, _ in _package_files(upto)] + profiles + natives)


def stat_records(paths) -> list[list]:
    """`[abs path, size, mtime_ns, ctime_ns, inode]` of each path that exists (symlinks followed): the
    records `install::stats_match` of the native `prism-compile` compares."""
    out = []
    for path in paths:
        try:
            st = os.stat(path)
        except OSError:
            continue
        out.append([os.path.abspath(path), st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino])
    return out


def _native_stat() -> tuple:
    out = []
    for name in sorted(os.listdir(PACKAGE)):
        if name.startswith("_native") and os.path.splitext(name)[1] in (".so", ".pyd", ".dylib"):
            st = os.stat(os.path.join(PACKAGE, name))
            out.append((name, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns))
    return tuple(out)


@lru_cache(maxsize=8)
def _identity(upto: str, targets: str, native: tuple) -> str:
    h = sha256()
    try:
        profiles = sorted(n for n in os.listdir(targets) if n.endswith(".toml"))
    except OSError:
        profiles = []
    for path, name in _package_files(upto) + [(os.path.join(targets, n), n) for n in profiles]:
        try:
            with open(path, "rb") as f:
                data = f.read()
        except OSError:
            continue
        h.update(f"{name}\0{len(data)}\0".encode())
        h.update(data)
    h.update(repr(native).encode())
    return h.hexdigest()
