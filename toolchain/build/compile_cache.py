"""`prism compile`'s result cache: an unchanged compile is answered from a pack of the build cache.

The same content-addressed store as `prism build` (`toolchain.build.cache.Cache`: packs with a sha256
of their bytes, dependency records, the tool versions per toolchain stamp), in a directory of its own:
`$PRISM_COMPILE_CACHE`, else `compile/` under Prism's cache directory (`$PRISM_CACHE_DIR`, else
`${XDG_CACHE_HOME:-~/.cache}/prism`), so it serves `prism compile` inside and outside projects alike.
`--no-cache` or `PRISM_NO_CACHE=1` turns it off.

- input key   = the build cache's input key over the tool versions (glslang, SPIRV-Tools, SPIRV-Cross,
                naga, Prism), the toolchain stamp (`toolchain.identity`: every module that shapes
                outputs, the target profiles, the native core), the sources as given and absolute, the
                working directory, the options (MSL check included, with the clang it would run) and
                the codegen kinds;
- content key = input key + the sha256 of every file the last compile read (source and @includes).

A hit reads only the dependency record, the dependencies and the pack: no native core, no compiler
modules. It writes the outputs with the same atomic writer as a compile (byte-identical trees), and the
depfile and summary from the pack's metadata. Only successful compiles are stored; a pack that fails
its checksum, or a dependency whose bytes changed, is a miss (the compile runs and stores a new pack).

Direct entries (`direct/KK/DKEY.json`) let the native front door (`native/prism-compile`, src/direct.rs)
answer an unchanged compile with no Python at all. Each compile this cache stores or answers also
records, under DKEY = sha256(`direct_key_material`: the install root, the command line exactly as given,
the working directory, the environment variables that can change a compile or its printed text, whether
stdout and stderr are terminals), what the native side needs to replay it: the stats of the installed
toolchain's files (`toolchain.identity.identity_stats`, plus the clang the MSL check runs and the PATH
directories it is found in), the sha256 of every file the compile read, the pack's content key, the
output directory, the depfile and its text, and exactly what the CLI printed. The native side trusts an entry only while
every stat and every hash still matches and the pack passes its checksum; anything else is a miss and
the Python CLI runs as before.
"""
from __future__ import annotations

import os
import sys

from pathlib import Path

# `Cache` in the annotations below is toolchain.build.cache.Cache, imported where it is used: with the
# cache off (`--no-cache`) this module loads nothing of it

from ..native_format import CACHE, DIRECT, DIRECT_FORMAT

OFF_ENV, DIR_ENV = CACHE["off_env"], CACHE["dir_env"]


def enabled() -> bool:
    return os.environ.get(OFF_ENV, "") in ("", "0")


def cache_dir() -> Path:
    env = os.environ.get(DIR_ENV)
    if env:
        return Path(env)
    from ..back.msl.clang import cache_root

    return cache_root() / CACHE["subdir"]


def _msl_checker(options: dict) -> str | None:
    """The clang the MSL check would run and the Metal stand-in it checks against (their identity is
    part of the key: a pack is only as checked as the compile that stored it; `prism build` keys alike)."""
    from ..back.msl.clang import checker_identity

    return checker_identity(options)


def input_key(cache: Cache, sources: list[str], options: dict, codegen) -> str:
    """The input key of one `prism compile` request (see the module docstring)."""
    from .cache import Cache, toolchain_stamp

    stamp = toolchain_stamp()
    return Cache.input_key(tools=cache.tool_versions(stamp), stamp=stamp, sources=list(sources),
                           paths=[os.path.abspath(s) for s in sources], cwd=os.getcwd(),
                           options=options, codegen=codegen, msl_checker=_msl_checker(options), kind="compile")


def find(sources: list[str], options: dict, codegen) -> tuple[tuple[str, str] | None, dict | None]:
    """((cache directory, input key), the pack when this compile is cached). A cache directory that
    cannot be read or written gives (None, None): the compile runs uncached."""
    from .cache import Cache

    cache = Cache(cache_dir().absolute())
    try:
        ik = input_key(cache, sources, options, codegen)
    except OSError:
        return None, None
    return (str(cache.root), ik), lookup(cache, ik)


def summary_line(source: str, programs: int, stage_files: int, targets, out_dir: str, warnings=()) -> str:
    """What `prism compile` prints (the same for a compile and a cache hit): its located warnings (a dropped
    gl_PointSize write, ...), then one line."""
    from ..atomic import posix_path  # (str(PurePosixPath(out_dir)))

    return "".join(f"{w}\n" for w in warnings) + f"prism: {source}: {programs} program(s), {stage_files} stage files " \
           f"({', '.join(sorted(targets))}) -> {posix_path(out_dir)}"


def lookup(cache: Cache, ik: str) -> dict | None:
    """The pack ({"files", "meta"}) for `ik` when every recorded dependency is unchanged, else None."""
    from .cache import Cache, hash_deps

    deps = cache.read_deps(ik)
    if deps is None or not all(os.path.isabs(d) for d in deps):
        return None
    pack = cache.get(Cache.content_key(ik, hash_deps(deps, Path("/"), {})))
    if pack is None:
        return None
    meta = pack["meta"]
    summary, deps = meta.get("summary"), meta.get("deps")
    if not (isinstance(summary, list) and len(summary) == 4 and isinstance(summary[0], str)
            and type(summary[1]) is int and type(summary[2]) is int and isinstance(summary[3], list)
            and isinstance(deps, list) and all(isinstance(d, str) for d in deps)):
        return None
    return pack


def restore(pack: dict, out_dir: str, depfile: str | None) -> str:
    """Write a hit's outputs (and depfile); returns the summary line."""
    from ..artifact_files import check_outputs, write_depfile, write_files
    from ..errors import Diagnostic, PrismError

    check_outputs(out_dir, depfile)
    meta = pack["meta"]
    try:
        write_files(out_dir, pack["files"])
        if depfile:
            write_depfile(depfile, out_dir, meta["deps"])
    except OSError as exc:
        raise PrismError(Diagnostic(str(out_dir), 0, 0, f"cannot write output: {exc.strerror or exc}")) from None
    source, programs, stage_files, targets = meta["summary"]
    return summary_line(source, programs, stage_files, targets, out_dir, meta.get("warnings", ()))


def store(cache: Cache, ik: str, summary: tuple, dependencies: list[str], files: dict[str, bytes]) -> None:
    """Remember a successful compile's files under `ik` + the content of what it read. `summary`: (source,
    programs, stage files, targets, warnings) as `toolchain.build_one.summary_of` gives them."""
    from .cache import Cache, hash_deps

    source, programs, n_files, targets, warnings = summary
    deps = [os.path.abspath(d) for d in dependencies]
    ck = Cache.content_key(ik, hash_deps(deps, Path("/"), {}))
    try:
        cache.put(ck, files, {"programs": programs, "deps": deps,
                              "summary": [source, programs, n_files, sorted(targets)],
                              "warnings": [str(w) for w in warnings]})
        cache.write_deps(ik, deps)
    except OSError:
        pass  # a cache that cannot be written only costs the next compile its hit


# ---- direct entries (the native front door's records; their format: toolchain/native_format.json) ----
# DIRECT["key_env"]: the environment variables that can change a compile or what it prints, besides every
# PRISM_* one: the cache's location (HOME, XDG_CACHE_HOME), clang's and the plug-ins' discovery (PATH,
# PYTHONPATH), colour and terminal (errors.color_wanted and friends), Python's text encoding of what is
# printed. DIRECT["key_env_ignored"]: the PRISM_* ones that are not: where the launcher found Prism and its
# Python, and the native side's own debugging line.
_KEY_ENV, _KEY_IGNORED = frozenset(DIRECT["key_env"]), frozenset(DIRECT["key_env_ignored"])
_KEY_PREFIX = DIRECT["key_env_prefix"].encode()


def direct_env_relevant(name: bytes) -> bool:
    """Whether the environment variable `name` is part of a direct entry's key."""
    if name.startswith(_KEY_PREFIX):
        return name.decode("latin-1") not in _KEY_IGNORED
    return name.decode("latin-1") in _KEY_ENV


def direct_key_material(root: bytes, cwd: bytes, argv: list[bytes], env: dict[bytes, bytes],
                        ttys: tuple[bool, bool]) -> bytes:
    """THE byte string a direct entry's key hashes (direct.rs `key_material` builds the same from the same
    `key_parts`), each part followed by NUL:

        FORMAT ROOT CWD ARGC ARG* NAME=VALUE* "tty"OE

    ROOT the real path of the directory holding the `toolchain` package (two checkouts sharing a cache
    never answer each other's compiles), CWD the absolute working directory, ARGC the number of arguments
    after `compile` (decimal), each ARG exactly as given, then each relevant variable
    (`direct_env_relevant`) that is set, sorted by name as bytes, with PYTHONPATH as the user gave it to
    the launcher (an empty one is unset) and LC_CTYPE as Python's locale coercion leaves it
    (`_coerced_lc_ctype`), and O/E `1` when stdout/stderr is a terminal, else `0`."""
    env = {k: v for k, v in env.items() if direct_env_relevant(k) and not _coerced_lc_ctype(k, env)}
    parts = {"format": [DIRECT_FORMAT.encode()], "root": [root], "cwd": [cwd], "argc": [str(len(argv)).encode()],
             "args": argv, "env": [k + b"=" + v for k, v in sorted(env.items())],
             "ttys": [DIRECT["tty_tag"].encode() + b"".join(b"1" if t else b"0" for t in ttys)]}
    return b"".join(p + b"\0" for name in DIRECT["key_parts"] for p in parts[name])


def _coerced_lc_ctype(name: bytes, env: dict[bytes, bytes]) -> bool:
    """Whether `name` is an LC_CTYPE that keys as unset: one of the values Python's locale coercion (PEP 538)
    gives it when started in the C locale (no LC_ALL, LANG unset, C or POSIX), which it sets in its own
    environment, so the binary never sees it. Set by hand or by coercion, Python runs the same."""
    return name == b"LC_CTYPE" and env[name].decode("latin-1") in DIRECT["coerced_lc_ctype"] \
        and not env.get(b"LC_ALL") and env.get(b"LANG", b"").decode("latin-1") in DIRECT["legacy_locales"]


def _install_root() -> bytes:
    """The real path of the directory holding the `toolchain` package this process runs."""
    from ..identity import PACKAGE  # resolved

    return os.fsencode(str(PACKAGE.parent))


def _user_pythonpath(value: bytes) -> bytes:
    """PYTHONPATH without the checkout the launcher (`./prism`, prism-compile's Python fallback) put first."""
    head, _, rest = value.partition(b":")
    if head and os.path.realpath(head) == _install_root():
        return rest
    return value


def direct_key(argv: list[str]) -> str:
    """The key of this process's `prism compile ARGV` (working directory, environment, terminals)."""
    import hashlib

    return hashlib.sha256(direct_material(argv)).hexdigest()


def direct_material(argv: list[str]) -> bytes:
    """`direct_key_material` of this process's `prism compile ARGV`."""
    env = {k: v for k, v in os.environb.items() if direct_env_relevant(k)}
    if b"PYTHONPATH" in env:
        env[b"PYTHONPATH"] = _user_pythonpath(env[b"PYTHONPATH"])
        if not env[b"PYTHONPATH"]:
            del env[b"PYTHONPATH"]
    ttys = (_isatty(sys.stdout), _isatty(sys.stderr))
    return direct_key_material(_install_root(), os.getcwdb(), [os.fsencode(a) for a in argv], env, ttys)


def _isatty(stream) -> bool:
    try:
        return stream is not None and stream.isatty()
    except (OSError, ValueError):
        return False


def direct_path(cache_root: str | os.PathLike, dkey: str) -> Path:
    return Path(cache_root) / DIRECT["dir"] / dkey[:2] / f"{dkey}.json"


def _checker_stats(options: dict) -> list[list]:
    """The stats that pin the MSL check: the clang it would run, every PATH directory (a clang added or
    removed earlier in PATH changes one of them; a PATH directory that does not exist yet is not
    watched) and the Metal stand-in's files (an edited stand-in judges differently)."""
    if not options.get("msl_check", True):
        return []
    from ..back.msl import clang
    from ..identity import stat_records

    paths = [d for d in os.environ.get("PATH", "").split(os.pathsep) if d]
    cxx = clang.clang()
    return stat_records(paths + ([os.path.realpath(cxx)] if cxx else []) + [str(p) for p in clang.shim_files()])


def remember_direct(cached: tuple[str, str], argv: list[str], options: dict, out_dir: str,
                    depfile: str | None, stderr: str) -> None:
    """Write the direct entry of a successful compile this cache stored or answered: `argv` the arguments
    after `compile`, `stderr` exactly what the CLI printed (nothing goes to stdout). Skipped (the next
    call just runs Python) when the pack is not in the cache, a dependency is unreadable, or a path or the
    text is not UTF-8; a cache that cannot be written only costs the native hit."""
    import json
    from ..artifact_files import depfile_text
    from ..identity import identity_stats
    from .cache import Cache, hash_deps
    from .fsutil import write_file_atomic

    cache = Cache(Path(cached[0]))
    deps = cache.read_deps(cached[1])
    if deps is None:
        return
    hashes = hash_deps(deps, Path("/"), {})
    ck = Cache.content_key(cached[1], hashes)
    if any(h is None for _, h in hashes) or not cache.has(ck):
        return
    entry = {"format": DIRECT_FORMAT, "stats": identity_stats("cli") + _checker_stats(options),
             "deps": [[d, h] for d, h in hashes], "pack": ck, "out": out_dir, "depfile": depfile,
             "depfile_text": depfile_text(os.path.join(out_dir, "manifest.json"), deps) if depfile else None,
             "stdout": "", "stderr": stderr}
    try:
        data = json.dumps(entry, ensure_ascii=False).encode("utf-8")
        write_file_atomic(direct_path(cache.root, direct_key(argv)), data)
    except (OSError, UnicodeError):
        pass
