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

import hashlib
import os
from functools import lru_cache
from pathlib import Path

from .layers import STAGES, rank

PACKAGE = Path(__file__).resolve().parent


def targets_dir() -> Path:
    from .targets import targets_dir as _targets_dir

    return _targets_dir()


def _module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def package_files(upto: str = "cli") -> list[Path]:
    """The package's .py and .json files of stages up to `upto`, in a stable order."""
    limit = STAGES.index(upto)
    out = []
    for d, dirs, files in os.walk(PACKAGE):
        dirs[:] = sorted(x for x in dirs if x != "__pycache__")
        for name in sorted(files):
            p = Path(d) / name
            if p.suffix == ".py":
                mod = _module_name(p)
                if rank(mod) <= limit:
                    out.append(p)
            elif p.suffix in (".json", ".h", ".metal", ".js", ".html") and upto == "cli":
                out.append(p)
    import prism_runtime  # the struct layouts codegen writes and the artifact reader: every stage's input

    runtime = Path(prism_runtime.__file__).resolve().parent
    out += sorted(p for p in runtime.glob("*.py"))
    return out


def toolchain_identity(upto: str = "cli") -> str:
    """A hex digest that changes whenever a file shaping the stages up to `upto` changes."""
    return _identity(upto, str(targets_dir()), _native_stat())


def _native_stat() -> tuple:
    out = []
    for p in sorted(PACKAGE.glob("_native*")):
        if p.suffix in (".so", ".pyd", ".dylib"):
            st = p.stat()
            out.append((p.name, st.st_ino, st.st_size, st.st_mtime_ns, st.st_ctime_ns))
    return tuple(out)


@lru_cache(maxsize=8)
def _identity(upto: str, targets: str, native: tuple) -> str:
    h = hashlib.sha256()
    files = package_files(upto) + sorted(Path(targets).glob("*.toml"))
    for p in files:
        try:
            data = p.read_bytes()
        except OSError:
            continue
        name = p.relative_to(PACKAGE.parent) if p.is_relative_to(PACKAGE.parent) else p.name
        h.update(f"{name}\0{len(data)}\0".encode())
        h.update(data)
    h.update(repr(native).encode())
    return h.hexdigest()
