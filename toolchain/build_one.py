"""Compile one source into one artifact directory: the unit of work of `prism compile`, of the worker
pool and of the build step (`toolchain.compiler` is the compile itself; this adds the isolation,
the parallel GLSL re-parse, writing, depfiles and generated structs)."""
from __future__ import annotations

import os
import re
import stat
from pathlib import Path

from .errors import Diagnostic, InternalError, PrismError

_STAGE_IN_MESSAGE = re.compile(r"\b(vertex|fragment|compute|geometry)\b")


def compile_job(sources: list[str], options) -> object:
    """One compile (a picklable job for the worker pool)."""
    from .compiler import compile_source

    return compile_source(sources, options)


_VERSION = re.compile(rb"^[ \t]*#[ \t]*version[ \t]+(\d+)", re.M)


def hub_dialect(sources: list[str]) -> int | None:
    """The GLSL version glslang will parse the hub stages of `sources` at (a guess from the first file:
    annotated and GL-style sources become `#version 450`, a Vulkan stage file keeps a higher version;
    None for WGSL, which naga reads). A wrong guess costs only a table built for nothing."""
    first = sources[0]
    if first.lower().endswith(".wgsl"):
        return None
    try:  # never blocks: a FIFO or a device is not read (the front end refuses it with a located error)
        fd = os.open(first, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except (OSError, ValueError):
        return None
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):
            return None
        m = _VERSION.search(os.read(fd, 1 << 16))
    except OSError:
        return None
    finally:
        os.close(fd)
    return max(450, int(m.group(1))) if m and first.lower().endswith(_STAGE_FILES) else 450


_STAGE_FILES = (".vert", ".frag", ".comp", ".geom")
_STAGE_OF_FILE = {".vert": "vertex", ".vs": "vertex", ".vsh": "vertex",
                  ".frag": "fragment", ".fs": "fragment", ".fsh": "fragment"}
_ANNOTATED_STAGE = re.compile(rb"^[ \t]*(?:#[ \t]*pragma[ \t]+(?:sokol|prism)[ \t]+)?@(vs|fs)\b", re.M)


def hub_stages(sources: list[str]) -> tuple[str, ...]:
    """The stages of `sources` whose glslang tables are worth building ahead (a guess: the vertex and
    fragment stages a stage file's suffix or an annotated source's @vs/@fs blocks name; vertex when
    nothing says). A glslang that builds a dialect's tables per stage builds them on that stage's first
    parse; a wrong guess costs only a table built for nothing."""
    found = {_STAGE_OF_FILE[ext] for ext in (os.path.splitext(s)[1].lower() for s in sources) if ext in _STAGE_OF_FILE}
    if not found and sources and sources[0].lower().endswith(".glsl"):
        try:  # (a regular file only, as hub_dialect reads it)
            fd = os.open(sources[0], os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
        except (OSError, ValueError):
            fd = None
        if fd is not None:
            try:
                if stat.S_ISREG(os.fstat(fd).st_mode):
                    tags = {m.group(1) for m in _ANNOTATED_STAGE.finditer(os.read(fd, 1 << 16))}
                    found = {{b"vs": "vertex", b"fs": "fragment"}[t] for t in tags}
            except OSError:
                pass
            finally:
                os.close(fd)
    return tuple(st for st in ("vertex", "fragment") if st in found) or ("vertex",)


def isolated_compile_job(sources: list[str], options) -> object:
    """`compile_job` in a fresh worker that runs only this job, with glslang's one-shot built-in tables:
    each GLSL parse gets a table of only the built-in functions its shader names, ~1/8 of the set-up of
    the shared table, which pays only over many parses (native/vendor/glslang-sys/PRISM_PATCHES.md,
    patch 4). What is left of that set-up, the dialect's built-in texts, glslang makes on a thread (the
    GIL released) while Python imports the compiler, so the two overlap. The imports wait until the
    thread has loaded the native core and is about to enter glslang (else it waits for the GIL behind
    them)."""
    import threading

    version = hub_dialect(sources)
    if version is not None:
        from ._native_loader import native, warm_glslang

        entering = threading.Event()

        def warm() -> None:
            try:
                native().glslang_one_shot(True)
                entering.set()
                warm_glslang(version, vulkan=True)  # (the texts are the dialect's: one stage makes them)
            except BaseException:  # noqa: BLE001 - only a head start: the compile itself reports any failure
                pass
            finally:
                entering.set()

        threading.Thread(target=warm, daemon=True).start()
        entering.wait()
    try:
        return compile_job(sources, options)
    finally:
        if options.defer_glsl_checks:  # (the checker forked beside this worker has had every output)
            from .back.glsl_check import stream_end
            stream_end()


def compile_bundle(sources: list[str], options, *, isolate: bool = False, beside_check=None):
    """Compile (in a worker process when `isolate`) and return the Bundle. `beside_check(bundle)`: more
    checks of the outputs (the MSL clang check), run while the checker process re-parses the GLSL/HLSL
    outputs; a re-parse error comes first, as it would in line."""
    if not isolate:
        bundle = compile_job(list(sources), options)
        if beside_check is not None:
            beside_check(bundle)
        return bundle
    import dataclasses

    from . import targets as targets_mod
    from .back.glsl_check import Checker
    from .pool import run_jobs

    # The GLSL/HLSL re-parse runs in a second process, its tables built while the compile worker runs.
    checker = Checker(targets_mod.resolve(options.targets), stages=hub_stages(sources))
    deferred = dataclasses.replace(options, defer_glsl_checks=checker.proc is not None)
    checker.stream_from_fork()  # the worker sends its outputs to the checker as it emits them
    jobs = run_jobs(isolated_compile_job, [(tuple(sources), (list(sources), deferred))], workers=1,
                    describe=lambda key: ", ".join(key))
    try:
        result = next(jobs)
        if result.status == "ok":
            checker.send(result.value)
            beside = None
            if beside_check is not None:
                try:
                    beside_check(result.value)
                except PrismError as exc:
                    beside = exc
            checker.answer(result.value, sources[0])
            if beside is not None:
                raise beside
    finally:
        checker.close()
        jobs.close()  # (the worker has exited by now: it was told it had no further job with its one job)
    if result.status == "ok":
        return result.value
    if result.status == "error":
        raise result.value
    if result.status == "crash":
        file, line, col = result.where or (sources[0], 0, 0)
        raise PrismError(Diagnostic(file, line, col, result.value))
    first = result.value.splitlines()[0] if result.value else "unknown"
    raise InternalError(Diagnostic(sources[0], 0, 0, first if "internal error" in first else
                                f"internal error while compiling {sources[0]}: {first}"))


def depfile_escape(p: str) -> str:
    """Escape a path for a Make-format depfile as GNU Make, Ninja and CMake read it."""
    p = p.replace("\\", "/") if os.sep == "\\" else p
    return p.replace(" ", "\\ ").replace("#", "\\#").replace("$", "$$")


def depfile_text(target: str, dependencies) -> str:
    """`TARGET: DEP DEP ...` with one dependency per continued line (what gcc -MD writes)."""
    lines = [f"{depfile_escape(target)}:"] + [f"  {depfile_escape(d)}" for d in dependencies]
    return " \\\n".join(lines) + "\n"


def write_depfile(path: str, out_dir: str, dependencies, *, target: str | None = None) -> None:
    """Make-format depfile: OUT/manifest.json (the target, spelled as `out_dir` was given, which is
    how a build.ninja / CMake OUTPUT names it; `target` for a single output file) depends on the source
    and everything it includes. Dependencies are absolute paths (Ninja, Make and CMake's DEPFILE all
    accept them whatever the working directory of the build tool)."""
    from .atomic import write_file_atomic

    target = target or os.path.join(out_dir, "manifest.json")
    write_file_atomic(path, depfile_text(target, [os.path.abspath(d) for d in dependencies]))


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


def check_outputs(out_dir: str, depfile: str | None, *, single_file: bool = False) -> None:
    """Refuse, before any work, an output Prism may not replace and a depfile that is not a file
    (`single_file`: `out_dir` is the one file `-o FILE` writes)."""
    from .atomic import check_replaceable

    if single_file:
        if os.path.islink(out_dir) or (os.path.lexists(out_dir) and not os.path.isfile(out_dir)):
            raise PrismError(Diagnostic(out_dir, 0, 0, f"output '{out_dir}' exists and is not a regular file"))
        if depfile and os.path.abspath(depfile) == os.path.abspath(out_dir):
            raise PrismError(Diagnostic(depfile, 0, 0, f"the depfile and the output are one file '{out_dir}'"))
    else:
        check_replaceable(out_dir)
    if depfile and single_file:
        if os.path.isdir(depfile) or (os.path.lexists(depfile) and not os.path.isfile(depfile)):
            raise PrismError(Diagnostic(depfile, 0, 0, f"depfile '{depfile}' exists and is not a regular file"))
    elif depfile:
        if os.path.isdir(depfile) or (os.path.lexists(depfile) and not os.path.isfile(depfile)):
            raise PrismError(Diagnostic(depfile, 0, 0, f"depfile '{depfile}' exists and is not a regular file"))
        out_abs, dep_abs = os.path.abspath(out_dir), os.path.abspath(depfile)
        if dep_abs == out_abs or dep_abs.startswith(out_abs.rstrip(os.sep) + os.sep):
            raise PrismError(Diagnostic(depfile, 0, 0, f"depfile '{depfile}' is inside the output directory "
                                                       f"'{out_dir}' (which each compile replaces)"))


def compile_to_dir(sources: list[str], out_dir: str, options, *, depfile: str | None = None,
                   isolate: bool = False, codegen=None, cache: tuple[str, str] | None = None) -> str:
    """Compile and write atomically; returns a one-line summary. `codegen`: kinds of uniform-struct
    code to add ("python" -> OUT/MODULE_uniforms.py, "c" -> OUT/MODULE_uniforms.h). `cache`: (directory,
    input key) of the result cache (`toolchain.build.compile_cache`): the outputs are stored there."""
    from .build.compile_cache import summary_line

    check_outputs(out_dir, depfile)
    bundle = checked_bundle(sources, options, isolate=isolate)
    files = output_files(bundle, codegen, out_dir)
    try:
        write_files(out_dir, files)
        if depfile:
            write_depfile(depfile, out_dir, bundle.dependencies)
    except OSError as exc:
        raise PrismError(Diagnostic(str(out_dir), 0, 0, f"cannot write output: {exc.strerror or exc}")) from None
    if cache and not bundle.missing:  # a partial (--keep-going) output is no result to answer again
        from .build import compile_cache

        compile_cache.store(compile_cache.Cache(Path(cache[0])), cache[1], bundle, files)
    n_files = sum(len(s) for p in bundle.programs.values() for s in p.outputs.values())
    targets = {t for p in bundle.programs.values() for t in p.outputs}
    summary = summary_line(bundle.source, len(bundle.programs), n_files, targets, out_dir, bundle.warnings)
    if bundle.missing:  # --keep-going: written what compiled; exit 1 with each missing target's error
        raise PrismError([Diagnostic(m["file"], m["line"], m["col"], m["message"]) for m in bundle.missing]
                         + [Diagnostic(bundle.source, 0, 0, f"{summary.splitlines()[-1]}; missing: "
                                       f"{', '.join(dict.fromkeys(m['target'] for m in bundle.missing))} "
                                       f"(listed in manifest.json `missing`)", "note")])
    return summary


def compile_to_file(sources: list[str], out_file: str, options, *, depfile: str | None = None,
                    isolate: bool = False) -> str:
    """`prism compile … -o FILE.EXT`: the one stage of the one program, for the one target of `options`,
    written to exactly `out_file` (atomically; no manifest or reflection). More than one program or
    stage is refused (nothing written)."""
    check_outputs(out_file, depfile, single_file=True)
    bundle = compile_bundle(sources, options, isolate=isolate)
    outputs = [o for p in bundle.programs.values() for stages in p.outputs.values() for o in stages.values()]
    if len(outputs) != 1:
        what = ", ".join(f"{p.name}: {'/'.join(next(iter(p.outputs.values()), {}))}" for p in bundle.programs.values())
        raise PrismError(Diagnostic(bundle.source, 0, 0, f"-o {out_file} writes one file, but this source has "
                                                         f"{len(outputs)} stage outputs ({what}): give -o a "
                                                         f"directory, or compile one stage file"))
    if getattr(options, "msl_check", False):
        from .back.msl.check import check_bundle
        check_bundle(bundle)
    from .atomic import write_file_atomic

    out = outputs[0]
    try:
        write_file_atomic(out_file, out.code)
        if depfile:
            write_depfile(depfile, out_file, bundle.dependencies, target=out_file)
    except OSError as exc:
        raise PrismError(Diagnostic(str(out_file), 0, 0, f"cannot write output: {exc.strerror or exc}")) from None
    return f"prism: {bundle.source}: {out.stage} stage ({out.target}, entry point {out.entry}) -> {out_file}"


def checked_bundle(sources: list[str], options, *, isolate: bool = False):
    """Compile with every check Prism runs on the outputs (the GLSL re-parse, the MSL clang check).
    With `options.keep_going`, a compile that fails is retried target by target: the bundle holds the
    targets that pass, complete, and `missing` lists each other one with its first error."""
    import dataclasses

    from . import targets as targets_mod

    def msl_check(bundle) -> None:
        if any("msl" in p.outputs for p in bundle.programs.values()):
            from .back.msl.check import check_bundle
            check_bundle(bundle)

    def one(opts):
        return compile_bundle(sources, opts, isolate=isolate,
                              beside_check=msl_check if getattr(opts, "msl_check", False) else None)

    try:
        return one(options)
    except PrismError:
        if not getattr(options, "keep_going", False):
            raise
    ok, missing, errors = [], [], []
    for t in targets_mod.resolve(options.targets):
        try:
            one(dataclasses.replace(options, targets=[t.name]))
            ok.append(t.name)
        except PrismError as exc:
            errors += exc.diagnostics
            first = next((d for d in exc.diagnostics if d.severity == "error"), exc.diagnostics[0])
            entry = {"target": t.name, "message": first.message, "file": first.file, "line": first.line,
                     "col": first.col}
            stage = _STAGE_IN_MESSAGE.search(first.message)
            if stage:
                entry["stage"] = stage.group(1)
            missing.append(entry)
    if not ok:
        raise PrismError(list(dict.fromkeys(errors)))  # (one error common to every target, once)
    bundle = one(dataclasses.replace(options, targets=ok))
    bundle.missing = missing
    return bundle
