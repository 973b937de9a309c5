"""The content-addressed build cache (`.prism-cache/` beside the pyproject by default).

    objects/KK/KEY.pack     one compiled output set: every file of an output directory, with the sha256
                            of those bytes in its header (a damaged or edited pack is a miss, never served)
    deps/KK/IKEY.json       for an input key, the files the last compile read (source + @includes)
    state.json              per output directory: keys, dependencies and the stat of each file written
                            (the warm path: nothing is read but this, the sources and includes)
    tools.json              tool_versions() per toolchain stamp, the last 8 (so a no-op build never loads the
                            native core)
    lock                    flock'ed while state.json is merged
    CACHEDIR.TAG            marks the directory as Prism's cache (`prism build --clean` removes only such, and
                            only these entries from it)

Keys:
- input key  = sha256(format, tool_versions() incl. glslang/SPIRV-Tools/SPIRV-Cross/naga, the toolchain
               stamp, the source paths, the options, the defines incl. the variant's)
- content key = sha256(input key, every dependency's path and sha256 of its text)
A pack is looked up by content key. Every write is a temporary file + rename, so two builds on one cache
never see half a file; the state is merged under the lock so neither loses the other's entries. The
state is only a hint: an entry is trusted only while every output file still has the recorded stat, and
an entry, dependency list or pack of the wrong shape (a damaged or poisoned file) is ignored."""
from __future__ import annotations

import fcntl
import hashlib
import json
import os
import shutil
from contextlib import contextmanager
from pathlib import Path

from ..native_format import PACK_DIR, PACK_MAGIC as _PACK_MAGIC, PACK_SUFFIX
from .fsutil import TMP_TAG, remove_stale_tmp, safe_relpath, sha256_file, write_file_atomic

FORMAT = "prism-build-cache/1"
TAG = "CACHEDIR.TAG"
TAG_TEXT = b"Signature: 8a477f597d28d172789f06886806bc55\n# This file is a cache directory tag created by Prism.\n"
_STAMPS_KEPT = 8
_OWN_DIRS = (PACK_DIR, "deps")
OWN = (TAG, *_OWN_DIRS, "state.json", "tools.json", "lock")  # every entry Prism writes into a cache directory


def _h(obj) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def toolchain_stamp() -> str:
    """Identity of what shapes the outputs (`toolchain.identity`, stages up to the compile driver):
    front ends, hub, emitters, descriptors, codegen, the target profiles and the native library.
    Renderers, validation and the CLI are not part of it."""
    from ..identity import toolchain_identity

    return toolchain_identity("driver")


def _valid_entry(entry) -> bool:
    """The shape run.py writes: {ik, ck, deps: [str], files: {rel: [size, mtime, ino]}, programs}."""
    if not isinstance(entry, dict) or not isinstance(entry.get("ik"), str) or not isinstance(entry.get("ck"), str):
        return False
    deps, files = entry.get("deps"), entry.get("files")
    if not isinstance(deps, list) or not all(isinstance(d, str) and "\0" not in d for d in deps):
        return False
    if not isinstance(files, dict) or not all(
            safe_relpath(rel) and isinstance(st, list) and len(st) == 3 and all(type(x) is int for x in st)
            for rel, st in files.items()):
        return False
    return type(entry.get("programs", 0)) is int


class Cache:
    def __init__(self, root: Path):
        self.root = Path(root)

    def _ensure(self) -> None:
        """Create the cache directory with its tag (what `remove` checks before deleting anything)."""
        tag = self.root / TAG
        if not tag.exists():
            write_file_atomic(tag, TAG_TEXT)

    def is_tagged(self) -> bool:
        try:
            return not self.root.is_symlink() and (self.root / TAG).read_bytes() == TAG_TEXT
        except OSError:
            return False

    def remove(self) -> bool:
        """Delete what Prism wrote into the cache directory if it is Prism's (tagged): its entries (`OWN`)
        and temporary files, none through a symlink; then the directory itself if that left it empty.
        True when the cache was Prism's."""
        if not self.is_tagged():
            return False
        try:
            names = os.listdir(self.root)
        except OSError:
            return False
        for name in names:
            if name not in OWN and TMP_TAG not in name:
                continue
            p = self.root / name
            try:
                if p.is_dir() and not p.is_symlink():
                    if name in _OWN_DIRS:
                        shutil.rmtree(p, ignore_errors=True)
                elif name != TAG:
                    p.unlink()
            except OSError:
                pass
        try:
            (self.root / TAG).unlink()
            self.root.rmdir()
        except OSError:
            pass
        return True

    # ---- tool versions without the native core ------------------------------------------------
    def tool_versions(self, stamp: str) -> dict:
        """tool_versions() of the toolchain `stamp`; remembered for the last `_STAMPS_KEPT` stamps (a
        checkout switched back and forth keeps its hits)."""
        path = self.root / "tools.json"
        try:
            known = json.loads(path.read_text()).get("stamps")
            if not isinstance(known, dict):
                known = {}
        except (OSError, ValueError, AttributeError):
            known = {}
        if isinstance(known.get(stamp), dict):
            return known[stamp]
        from ..compiler import tool_versions  # loads the native core: only after a toolchain change

        versions = tool_versions()
        self._ensure()
        kept = {k: v for k, v in list(known.items())[-(_STAMPS_KEPT - 1):] if k != stamp}
        write_file_atomic(path, json.dumps({"stamps": {**kept, stamp: versions}}).encode())
        return versions

    # ---- keys ---------------------------------------------------------------------------------
    @staticmethod
    def input_key(**parts) -> str:
        return _h({"format": FORMAT, **parts})

    @staticmethod
    def content_key(input_key: str, dep_hashes: list[tuple[str, str | None]]) -> str:
        return _h([input_key, dep_hashes])

    # ---- dependency records -------------------------------------------------------------------
    def _deps_path(self, ik: str) -> Path:
        return self.root / "deps" / ik[:2] / f"{ik}.json"

    def read_deps(self, ik: str) -> list[str] | None:
        try:
            deps = json.loads(self._deps_path(ik).read_text())["deps"]
        except (OSError, ValueError, KeyError, TypeError):
            return None
        ok = isinstance(deps, list) and all(isinstance(d, str) and "\0" not in d for d in deps)
        return deps if ok else None

    def write_deps(self, ik: str, deps: list[str]) -> None:
        self._ensure()
        write_file_atomic(self._deps_path(ik), json.dumps({"deps": deps}).encode())

    # ---- packs ----------------------------------------------------------------------------------
    def _pack_path(self, ck: str) -> Path:
        return self.root / PACK_DIR / ck[:2] / f"{ck}{PACK_SUFFIX}"

    def has(self, ck: str) -> bool:
        return self._pack_path(ck).is_file()

    def get(self, ck: str) -> dict | None:
        """{"files": {rel: bytes}, "meta": {...}} or None (missing or damaged)."""
        try:
            data = self._pack_path(ck).read_bytes()
        except OSError:
            return None
        if not data.startswith(_PACK_MAGIC):
            return None
        try:
            nl = data.index(b"\n", len(_PACK_MAGIC))
            header = json.loads(data[len(_PACK_MAGIC):nl])
            pos = nl + 1
            files = {}
            for rel, size in header["files"]:
                if not safe_relpath(rel) or type(size) is not int or size < 0:
                    return None
                files[rel] = data[pos:pos + size]
                pos += size
            meta = header.get("meta", {})
            digest = header["sha256"]
        except (ValueError, KeyError, TypeError):
            return None
        if pos != len(data) or not isinstance(meta, dict) or digest != hashlib.sha256(data[nl + 1:]).hexdigest():
            return None
        return {"files": files, "meta": meta}

    def put(self, ck: str, files: dict[str, bytes], meta: dict) -> None:
        digest = hashlib.sha256(b"".join(files.values())).hexdigest()
        header = json.dumps({"files": [[rel, len(b)] for rel, b in files.items()], "meta": meta,
                             "sha256": digest}).encode()
        self._ensure()
        write_file_atomic(self._pack_path(ck), b"".join([_PACK_MAGIC, header, b"\n", *files.values()]))

    # ---- state ------------------------------------------------------------------------------------
    def read_state(self) -> dict:
        try:
            st = json.loads((self.root / "state.json").read_text())
        except (OSError, ValueError):
            st = None
        if not isinstance(st, dict) or st.get("format") != FORMAT or not isinstance(st.get("outputs"), dict):
            return {"format": FORMAT, "outputs": {}}
        st["outputs"] = {k: v for k, v in st["outputs"].items() if safe_relpath(k[1:] if k.startswith("/") else k) and _valid_entry(v)}
        return st

    @contextmanager
    def locked(self):
        self._ensure()
        with open(self.root / "lock", "a+b") as f:
            fcntl.flock(f, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(f, fcntl.LOCK_UN)

    def merge_state(self, updates: dict[str, dict | None]) -> None:
        """Apply {output dir: entry or None (forget)} to state.json under the lock."""
        if not updates:
            return
        with self.locked():
            st = self.read_state()
            for k, v in updates.items():
                if v is None:
                    st["outputs"].pop(k, None)
                else:
                    st["outputs"][k] = v
            write_file_atomic(self.root / "state.json", json.dumps(st, separators=(",", ":")).encode())

    def tidy(self) -> None:
        for sub in ("", *_OWN_DIRS):
            d = self.root / sub
            remove_stale_tmp(d)
            if sub and d.is_dir():
                for kk in os.listdir(d):
                    remove_stale_tmp(d / kk)


def hash_deps(deps: list[str], root: Path, memo: dict) -> list[tuple[str, str | None]]:
    """[(dep as recorded, sha256 of its text or None when missing)]; `memo` caches per run."""
    out = []
    for d in deps:
        h = memo.get(d, "")
        if h == "":
            h = memo[d] = sha256_file(d if os.path.isabs(d) else root / d)
        out.append((d, h))
    return out
