"""Compile one source into one artifact directory: the unit of work of `prism compile`, of the worker
pool and of the build step (`toolchain.compiler` is the compile itself; this adds the isolation,
the parallel GLSL re-parse, writing, depfiles and generated structs)."""
from __future__ import annotations

import os
from pathlib import Path

from .errors import Diagnostic, PrismError


def compile_job(sources: list[str], options) -> object:
    """One compile (a picklable job for the worker pool)."""
    from .compiler import compile_source

    return compile_source(sources, options)


def compile_bundle(sources: list[str], options, *, isolate: bool = False):
    """Compile (in a worker process when `isolate`) and return the Bundle."""
    if not isolate:
        return compile_job(list(sources), options)
    import dataclasses

    from . import targets as targets_mod
    from .back.glsl_check import Checker
    from .pool import run_jobs

    # The GLSL re-parse runs in a second process, warmed while the compile worker runs.
    checker = Checker(targets_mod.resolve(options.targets))
    try:
        deferred = dataclasses.replace(options, defer_glsl_checks=checker.proc is not None)
        result = next(run_jobs(compile_job, [(tuple(sources), (list(sources), deferred))], workers=1,
                               describe=lambda key: ", ".join(key)))
        if result.status == "ok":
            checker.check(result.value, sources[0])
    finally:
        checker.close()
    if result.status == "ok":
        return result.value
    if result.status == "error":
        raise result.value
    if result.status == "crash":
        file, line, col = result.where or (sources[0], 0, 0)
        raise PrismError(Diagnostic(file, line, col, result.value))
    first = result.value.splitlines()[0] if result.value else "unknown"
    raise PrismError(Diagnostic(sources[0], 0, 0, first if "internal error" in first else
                                f"internal error while compiling {sources[0]}: {first}"))


def depfile_escape(p: str) -> str:
    """Escape a path for a Make-format depfile as GNU Make, Ninja and CMake read it."""
    p = p.replace("\\", "/") if os.sep == "\\" else p
    return p.replace(" ", "\\ ").replace("#", "\\#").replace("$", "$$")


def depfile_text(target: str, dependencies) -> str:
    """`TARGET: DEP DEP ...` with one dependency per continued line (what gcc -MD writes)."""
    lines = [f"{depfile_escape(target)}:"] + [f"  {depfile_escape(d)}" for d in dependencies]
    return " \\\n".join(lines) + "\n"


def write_depfile(path: str, out_dir: str, bundle) -> None:
    """Make-format depfile: OUT/manifest.json (the target, spelled as `out_dir` was given, which is
    how a build.ninja / CMake OUTPUT names it) depends on the source and everything it includes.
    Dependencies are absolute paths (Ninja, Make and CMake's DEPFILE all accept them whatever the
    working directory of the build tool)."""
    from .atomic import write_file_atomic

    target = os.path.join(out_dir, "manifest.json")
    deps = [os.path.abspath(d) for d in bundle.dependencies]
    write_file_atomic(path, depfile_text(target, deps))


def output_files(bundle, codegen=None, out_dir=None) -> dict[str, bytes]:
    """Every file of the artifact directory `out_dir`: the bundle's files plus generated uniform structs."""
    files = bundle.files(out_dir)
    if codegen:
        files.update(codegen_files(bundle, codegen))
    return files


def codegen_files(bundle, kinds) -> dict[str, bytes]:
    from .codegen import CodegenError, generate

    unit = bundle.unit
    try:
        return generate(bundle.reflection(), kinds, ctypes=getattr(unit, "ctypes", None) or {},
                        headers=getattr(unit, "headers", None) or [])
    except (CodegenError, ValueError) as exc:
        raise PrismError(Diagnostic(bundle.source, 0, 0, f"codegen: {exc}")) from None


def write_files(out_dir: str, files: dict[str, bytes]) -> None:
    """Write an artifact directory atomically (a temporary sibling, then rename)."""
    from .atomic import atomic_dir

    with atomic_dir(out_dir) as tmp:
        for rel, data in files.items():
            path = tmp / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)


def check_outputs(out_dir: str, depfile: str | None) -> None:
    """Refuse, before any work, an output Prism may not replace and a depfile that is not a file."""
    from .atomic import check_replaceable

    check_replaceable(out_dir)
    if depfile:
        if os.path.isdir(depfile) or (os.path.lexists(depfile) and not os.path.isfile(depfile)):
            raise PrismError(Diagnostic(depfile, 0, 0, f"depfile '{depfile}' exists and is not a regular file"))
        out_abs, dep_abs = os.path.abspath(out_dir), os.path.abspath(depfile)
        if dep_abs == out_abs or dep_abs.startswith(out_abs.rstrip(os.sep) + os.sep):
            raise PrismError(Diagnostic(depfile, 0, 0, f"depfile '{depfile}' is inside the output directory "
                                                       f"'{out_dir}' (which each compile replaces)"))


def compile_to_dir(sources: list[str], out_dir: str, options, *, depfile: str | None = None,
                   isolate: bool = False, codegen=None) -> str:
    """Compile and write atomically; returns a one-line summary. `codegen`: kinds of uniform-struct
    code to add ("python" -> OUT/MODULE_uniforms.py, "c" -> OUT/MODULE_uniforms.h)."""
    check_outputs(out_dir, depfile)
    bundle = compile_bundle(sources, options, isolate=isolate)
    if getattr(options, "msl_check", False):
        from .back.msl.check import check_bundle
        check_bundle(bundle)
    files = codegen_files(bundle, codegen) if codegen else None
    try:
        if files:
            write_files(out_dir, {**bundle.files(out_dir), **files})
        else:
            bundle.write(out_dir)
        if depfile:
            write_depfile(depfile, out_dir, bundle)
    except OSError as exc:
        raise PrismError(Diagnostic(str(out_dir), 0, 0, f"cannot write output: {exc.strerror or exc}")) from None
    n_files = sum(len(s) for p in bundle.programs.values() for s in p.outputs.values())
    targets = sorted({t for p in bundle.programs.values() for t in p.outputs})
    return f"prism: {bundle.source}: {len(bundle.programs)} program(s), {n_files} stage files " \
           f"({', '.join(targets)}) -> {Path(out_dir)}"
