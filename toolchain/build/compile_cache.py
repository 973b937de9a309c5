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
"""
from __future__ import annotations

import os
from pathlib import Path

from .cache import Cache, hash_deps, toolchain_stamp

OFF_ENV, DIR_ENV = "PRISM_NO_CACHE", "PRISM_COMPILE_CACHE"


def enabled() -> bool:
    return os.environ.get(OFF_ENV, "") in ("", "0")


def cache_dir() -> Path:
    env = os.environ.get(DIR_ENV)
    if env:
        return Path(env)
    from ..back.msl.clang import cache_root

    return cache_root() / "compile"


def _msl_checker(options: dict) -> str | None:
    """The clang the MSL check would run (its identity is part of the key: a pack is only as checked
    as the compile that stored it)."""
    if not options.get("msl_check", True):
        return None
    from ..back.msl import clang

    cxx = clang.clang()
    return clang.compiler_id(cxx).decode() if cxx else None


def input_key(cache: Cache, sources: list[str], options: dict, codegen) -> str:
    """The input key of one `prism compile` request (see the module docstring)."""
    stamp = toolchain_stamp()
    return Cache.input_key(tools=cache.tool_versions(stamp), stamp=stamp, sources=list(sources),
                           paths=[os.path.abspath(s) for s in sources], cwd=os.getcwd(),
                           options=options, codegen=codegen, msl_checker=_msl_checker(options), kind="compile")


def find(sources: list[str], options: dict, codegen) -> tuple[tuple[str, str] | None, dict | None]:
    """((cache directory, input key), the pack when this compile is cached). A cache directory that
    cannot be read or written gives (None, None): the compile runs uncached."""
    cache = Cache(cache_dir().absolute())
    try:
        ik = input_key(cache, sources, options, codegen)
    except OSError:
        return None, None
    return (str(cache.root), ik), lookup(cache, ik)


def summary_line(source: str, programs: int, stage_files: int, targets, out_dir: str, warnings=()) -> str:
    """What `prism compile` prints (the same for a compile and a cache hit): its located warnings (a dropped
    gl_PointSize write, ...), then one line."""
    return "".join(f"{w}\n" for w in warnings) + f"prism: {source}: {programs} program(s), {stage_files} stage files " \
           f"({', '.join(sorted(targets))}) -> {Path(out_dir)}"


def lookup(cache: Cache, ik: str) -> dict | None:
    """The pack ({"files", "meta"}) for `ik` when every recorded dependency is unchanged, else None."""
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
    from ..build_one import check_outputs, write_depfile, write_files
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


def store(cache: Cache, ik: str, bundle, files: dict[str, bytes]) -> None:
    """Remember a successful compile's files under `ik` + the content of what it read."""
    deps = [os.path.abspath(d) for d in bundle.dependencies]
    ck = Cache.content_key(ik, hash_deps(deps, Path("/"), {}))
    n_files = sum(len(s) for p in bundle.programs.values() for s in p.outputs.values())
    targets = sorted({t for p in bundle.programs.values() for t in p.outputs})
    try:
        cache.put(ck, files, {"programs": len(bundle.programs), "deps": deps,
                              "summary": [bundle.source, len(bundle.programs), n_files, targets],
                              "warnings": [str(w) for w in bundle.warnings]})
        cache.write_deps(ik, deps)
    except OSError:
        pass  # a cache that cannot be written only costs the next compile its hit
