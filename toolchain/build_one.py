"""Compile one source into one artifact directory: the unit of work of `prism compile`,
of the worker pool and of the build step. Descriptors are emitted when that module is present."""
from __future__ import annotations

import os
from pathlib import Path

from .errors import Diagnostic, PrismError


def _compile_job(sources: list[str], options) -> object:
    from .compiler import compile_source

    bundle = compile_source(sources, options)
    _attach_descriptors(bundle)
    return bundle


def _attach_descriptors(bundle) -> None:
    try:
        from .pipeline import attach_descriptors
    except ImportError:
        return
    attach_descriptors(bundle)


def compile_bundle(sources: list[str], options, *, isolate: bool = False):
    """Compile (in a worker process when `isolate`) and return the Bundle."""
    if not isolate:
        return _compile_job(list(sources), options)
    from .pool import run_jobs

    result = next(run_jobs(_compile_job, [(tuple(sources), (list(sources), options))], workers=1,
                           describe=lambda key: ", ".join(key)))
    if result.status == "ok":
        return result.value
    if result.status == "error":
        raise result.value
    raise PrismError(Diagnostic(sources[0], 0, 0, result.value.splitlines()[0] if result.status == "internal"
                                and "internal error" in result.value else
                                (result.value if result.status == "crash" else
                                 f"internal error while compiling {sources[0]}: {result.value.splitlines()[0]}")))


def write_depfile(path: str, out_dir: str, bundle) -> None:
    """Make-format depfile: every output file depends on the source and everything it includes."""
    from .atomic import write_file_atomic

    def esc(p: str) -> str:
        return p.replace("\\", "\\\\").replace(" ", "\\ ").replace("#", "\\#").replace("$", "$$")

    outs = [os.path.join(out_dir, "manifest.json")]
    deps = [os.path.relpath(d) if not os.path.isabs(bundle.source) else d for d in bundle.dependencies]
    write_file_atomic(path, f"{' '.join(esc(o) for o in outs)}: {' '.join(esc(d) for d in deps)}\n")


def compile_to_dir(sources: list[str], out_dir: str, options, *, depfile: str | None = None,
                   isolate: bool = False) -> str:
    """Compile and write atomically; returns a one-line summary."""
    bundle = compile_bundle(sources, options, isolate=isolate)
    try:
        bundle.write(out_dir)
        if depfile:
            write_depfile(depfile, out_dir, bundle)
    except OSError as exc:
        raise PrismError(Diagnostic(str(out_dir), 0, 0, f"cannot write output: {exc.strerror or exc}")) from None
    n_files = sum(len(s) for p in bundle.programs.values() for s in p.outputs.values())
    targets = sorted({t for p in bundle.programs.values() for t in p.outputs})
    return f"prism: {bundle.source}: {len(bundle.programs)} program(s), {n_files} stage files " \
           f"({', '.join(targets)}) -> {Path(out_dir)}"
