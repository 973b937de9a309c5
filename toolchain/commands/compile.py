"""`prism compile`: sources -> every target, reflection, manifest (and descriptors)."""
from __future__ import annotations

import argparse

from ._diagnostics import add_diagnostic_options
from ..native_format import SERVER
from ..option_table import MSL_VERSIONS  # noqa: F401 - (defined once, in toolchain.option_table)


STAGES = {"vert": "vertex", "vertex": "vertex", "frag": "fragment", "fragment": "fragment",
          "comp": "compute", "compute": "compute", "geom": "geometry", "geometry": "geometry"}
VULKAN_SPIRV = {"1.0": "1.0", "1.1": "1.3", "1.2": "1.5", "1.3": "1.6"}  # --target-env vulkanX.Y: its newest SPIR-V
_NOT_LEVELS = ("-O1", "-O2", "-O3", "-Og", "-Oz", "-Ofast")


class _RefuseLevel(argparse.Action):
    """`-O3` and friends: glslc/gcc habits that are not Prism's levels, refused by name."""

    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, help=argparse.SUPPRESS)

    def __call__(self, parser, namespace, values, option_string=None):
        parser.error(f"{option_string} is not an optimization level of Prism: use -O (SPIR-V performance "
                     f"passes), -Os (size passes) or -O0 (none, the default)")


class _HelpFormatter(argparse.HelpFormatter):
    """Lists the targets and `--target-env` names from the target profiles when (and only when) help is shown."""

    def _get_help_string(self, action):
        text = action.help or ""
        if action.dest == "targets":
            from .. import targets as targets_mod

            text += f" (default: {', '.join(targets_mod.default_targets())}; known: {', '.join(targets_mod.all_targets())})"
        if action.dest == "target_env":
            from .. import targets as targets_mod

            names = [f"{env} -> {t.name}" for t in targets_mod.all_targets().values() for env in t.target_env]
            text += f"; names: {', '.join(names)}" if names else ""
        return text


def register(sub) -> None:
    p = sub.add_parser("compile", help="compile a shader source to every target", formatter_class=_HelpFormatter,
                       description="Compile an annotated .glsl, a .wgsl, an .hlsl, or Vulkan stage files "
                                   "(.vert/.frag/.comp) to SPIR-V, GLSL, GLSL ES, WGSL and MSL.")
    p.add_argument("sources", nargs="+", help="one source, or a .vert + .frag pair; '-' reads standard input "
                                               "(with -S, or annotated GLSL; errors name it <stdin>)")
    p.add_argument("-o", "--output", help="output directory (default: build/<name>/); a file name ending in a "
                                          "target's extension (out.spv, out.wgsl, out.metal or out.msl, …) "
                                          "writes exactly that file: one target, one stage")
    add_compile_options(p)
    p.add_argument("-S", "-fshader-stage", dest="stage", choices=sorted(STAGES), metavar="STAGE",
                   help="the source is a Vulkan GLSL stage file of this stage whatever its suffix "
                        "(vert|frag|comp|geom, or vertex|fragment|compute|geometry)")
    p.add_argument("--keep-going", action="store_true",
                   help="write every target that compiles, report each that cannot (exit 1); "
                        "manifest.json `missing` lists them")
    add_diagnostic_options(p)
    p.add_argument("--depfile", help="write a Make-format depfile (for Make, Ninja, CMake DEPFILE)")
    p.add_argument("-MD", dest="md", action="store_true",
                   help="as glslc: write a depfile beside the output (OUTPUT.d; the name -MF gives if any)")
    p.add_argument("-MF", dest="mf", metavar="FILE", help="as glslc: the depfile's name (implies -MD; --depfile "
                                                          "is the same thing)")
    p.add_argument("--codegen", metavar="KINDS",
                   help="uniform-struct code from reflection: python (OUT/MODULE_uniforms.py: numpy dtype + "
                        "ctypes.Structure), c (OUT/MODULE_uniforms.h with static asserts), rust "
                        "(OUT/MODULE_uniforms.rs: repr(C) + bytemuck), typescript (OUT/MODULE_uniforms.ts: "
                        "ArrayBuffer packers, WebGPU bind-group layouts); comma-separated")
    p.add_argument("--no-msl-check", dest="msl_check", action="store_false",
                   help="skip the clang syntax check of MSL outputs against Prism's Metal-stdlib shim")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    p.add_argument("--no-daemon", action="store_true",
                   help="compile in this process only; start no warm compile server (also PRISM_NO_DAEMON=1)")
    p.add_argument("--no-cache", action="store_true",
                   help="compile even when the result cache holds this compile's outputs (also PRISM_NO_CACHE=1)")
    p.set_defaults(run=run)


def add_compile_options(p, *, targets: bool = True) -> None:
    """The options that say what a compile makes, defined once for `prism compile`, `prism validate` and
    `prism scene init` (`targets`: add --targets; validate has its own); `compile_options(args)` reads
    them back as CompileOptions fields."""
    if targets:
        p.add_argument("--targets", help="comma-separated targets")
    p.add_argument("--target-env", dest="target_env", action="append", default=[], metavar="ENV",
                   help="glslc-style target environment(s), comma-separated or repeated, added to --targets: "
                        "vulkanX.Y selects spirv with --vulkan-version X.Y and that Vulkan's newest SPIR-V "
                        "(1.0->1.0, 1.1->1.3, 1.2->1.5, 1.3->1.6) unless --spirv-version says otherwise")
    opt = p.add_mutually_exclusive_group()
    opt.add_argument("-O", dest="optimize", action="store_const", const="O", default="O0",
                     help="SPIR-V performance passes")
    opt.add_argument("-Os", dest="optimize", action="store_const", const="Os", help="SPIR-V size passes")
    opt.add_argument("-O0", dest="optimize", action="store_const", const="O0", help="no optimization (default)")
    p.add_argument(*_NOT_LEVELS, action=_RefuseLevel)
    p.add_argument("-E", dest="entries", action="append", default=[], metavar="NAME",
                   help="an HLSL source's entry point (DXC's -E, repeatable; not glslc's preprocess-only -E: "
                        "Prism has none)")
    p.add_argument("-T", dest="profile", metavar="PROFILE", help="an HLSL entry point's profile (vs_6_0, ps_5_0, cs_6_0)")
    p.add_argument("-x", dest="language", choices=["glsl", "hlsl"], help="the source language whatever the "
                                                                          "suffix (hlsl: front.hlsl)")
    p.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]",
                   help="define a preprocessor macro for glslang (VALUE defaults to 1); repeatable")
    p.add_argument("-I", dest="include_dirs", action="append", default=[], metavar="DIR",
                   help="search DIR for @include / #include files (after the including file's directory); "
                        "repeatable")
    p.add_argument("--spec", action="append", default=[], metavar="NAME=VALUE",
                   help="specialization constant default, by name or constant_id (ID=VALUE); targets that "
                        "cannot take specialization constants (WGSL) get them frozen to these values")
    p.add_argument("--allow-include-outside", action="store_true",
                   help="let @include read files outside the source's project (the nearest directory with a pyproject.toml or .git) and the -I directories")
    from ..option_table import cli_kwargs  # (choices, defaults and help: defined once, there)

    # --spirv-version / --vulkan-version default to None: resolve_target_env picks them
    p.add_argument("--spirv-version", **cli_kwargs("spirv_version", default=None))
    p.add_argument("--vulkan-version", **cli_kwargs("vulkan_version", default=None))
    p.add_argument("--msl-version", metavar="X.Y", **cli_kwargs("msl_version"))
    for flag, name in (("--msl-ios", "msl_ios"), ("--msl-math", "msl_math"), ("--msl-entry", "msl_entry"),
                       ("--translator", "translator"), ("--gl-uniforms", "gl_uniforms")):
        p.add_argument(flag, **cli_kwargs(name))
    p.add_argument("-W", dest="warning_flags", action="append", default=[], metavar="no-NAME|error[=NAME]",
                   help="-Wno-NAME silences warning NAME, -Werror makes every warning an error, -Werror=NAME one "
                        "(the names: docs/warnings.md)")


def compile_options(args: argparse.Namespace) -> dict:
    """CompileOptions keyword arguments from the options `add_compile_options` added (targets resolved
    with --target-env; None: the default targets)."""
    targets, vulkan_version, spirv_version = resolve_target_env(args)
    options = dict(targets=targets, optimize=args.optimize,
                   defines=parse_defines(args.defines), include_dirs=args.include_dirs,
                   spirv_version=spirv_version, vulkan_version=vulkan_version,
                   msl_version=args.msl_version, msl_ios=args.msl_ios, msl_check=getattr(args, "msl_check", True),
                   **({"msl_math": args.msl_math} if args.msl_math else {}),
                   **({"msl_entry": args.msl_entry} if getattr(args, "msl_entry", "program") != "program" else {}),
                   gl_uniforms=args.gl_uniforms)
    if args.translator and args.translator != "spirv-cross":
        options["translator"] = args.translator
    if args.spec:
        options["spec"] = parse_spec(args.spec)
    options.update(parse_warning_flags(args.warning_flags))
    if args.allow_include_outside:
        options["allow_include_outside"] = True
    for key in ("entries", "profile"):  # HLSL sources (front.hlsl)
        if getattr(args, key, None):
            options[key] = getattr(args, key)
    if getattr(args, "language", None) == "hlsl":
        options["language"] = "hlsl"
    return options


def parse_defines(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        for part in item.split(":") if ":" in item and "=" not in item else [item]:
            name, _, value = part.partition("=")
            out[name.strip()] = value.strip() or "1"
    return out


def parse_warning_flags(flags: list[str]) -> dict:
    """`-Wno-NAME`, `-Werror`, `-Werror=NAME` as CompileOptions fields (only those given)."""
    from ..warn import WARNINGS, check_names

    off, werror = [], []
    for flag in flags:
        if flag == "error":
            werror.append("*")
        elif flag.startswith("error="):
            werror.append(flag[len("error="):])
        elif flag.startswith("no-"):
            off.append(flag[len("no-"):])
        else:
            raise _bad(f"-W{flag}: Prism takes -Wno-NAME, -Werror and -Werror=NAME")
    unknown = check_names([n for n in off + werror if n != "*"])
    if unknown:
        raise _bad(f"-W: unknown warning name '{unknown[0]}' (Prism's warnings: {', '.join(sorted(WARNINGS))})")
    out: dict = {}
    if off:
        out["warnings_off"] = list(dict.fromkeys(off))
    if werror:
        out["werror"] = list(dict.fromkeys(werror))
    return out


def _name_parts(path: str) -> tuple[str, str]:
    """(stem, suffix) of the last component of `path`."""
    from pathlib import PurePosixPath

    p = PurePosixPath(path)
    return p.stem, p.suffix


def _split(text: str | None) -> list[str]:
    return [x.strip() for x in (text or "").split(",") if x.strip()]


def _bad(message: str):
    from ..errors import Diagnostic, PrismError

    return PrismError(Diagnostic("", 0, 0, message))


def resolve_target_env(args: argparse.Namespace) -> tuple[list[str] | None, str, str]:
    """(targets, vulkan_version, spirv_version) from --targets, --target-env and the version flags."""
    import re

    names = _split(getattr(args, "targets", None))
    vulkan, spirv = args.vulkan_version, args.spirv_version
    envs = [e for item in args.target_env for e in _split(item)]
    if envs:
        from .. import targets as targets_mod

        for env in envs:
            names += [t.name for t in targets_mod.by_target_env(env)]
            m = re.fullmatch(r"vulkan(\d\.\d)", env)
            if m:
                vulkan = vulkan or m.group(1)
                spirv = spirv or VULKAN_SPIRV[m.group(1)]
    return (list(dict.fromkeys(names)) or None), vulkan or "1.1", spirv or "1.3"


def single_file_target(out: str, names: list[str] | None) -> str | None:
    """The one target `-o FILE.EXT` (or `-o -`, standard output) asks for, or None when `out` is a
    directory (no suffix, an existing directory, or a trailing slash). A suffix no target owns and
    ambiguous cases are refused."""
    import os

    if out == "-":  # standard output, as glslc: one target (--targets' one, else spirv, glslc's output)
        from .. import targets as targets_mod

        chosen = targets_mod.resolve(names or ["spirv"])
        if len(chosen) != 1:
            raise _bad(f"-o - writes one file to standard output, so it takes one target, not {len(chosen)} "
                       f"({', '.join(t.name for t in chosen)})")
        return chosen[0].name
    suffix = _name_parts(out)[1].lower().lstrip(".")
    if not suffix or os.path.isdir(out) or out.endswith(("/", os.sep)):
        return None
    from .. import targets as targets_mod

    fits = [t for t in targets_mod.all_targets().values() if suffix in (t.extension, t.name)]
    if not fits:
        known = sorted({t.extension for t in targets_mod.all_targets().values()})
        raise _bad(f"-o {out}: .{suffix} is no target's extension ({', '.join('.' + k for k in known)}): name one "
                   f"output file after its target, or give -o a directory (a name without a suffix, or ending in /)")
    if names:
        chosen = targets_mod.resolve(names)
        if len(chosen) != 1:
            raise _bad(f"-o {out} writes one file, so it takes one target, not {len(chosen)} "
                       f"({', '.join(t.name for t in chosen)}); give -o a directory for several")
        if chosen[0] not in fits:
            raise _bad(f"-o {out}: target {chosen[0].name} writes .{chosen[0].extension} files, not .{suffix}")
        return chosen[0].name
    candidates = [t for t in fits if t.default] or fits
    if len(candidates) > 1:
        raise _bad(f"-o {out}: .{suffix} is the extension of {', '.join(t.name for t in candidates)}: "
                   f"name one with --targets")
    return candidates[0].name


def depfile_path(args: argparse.Namespace, out: str) -> str | None:
    """--depfile FILE, -MF FILE (the same), or -MD alone: OUTPUT.d beside the output."""
    given = list(dict.fromkeys(d for d in (args.depfile, args.mf) if d))
    if len(given) > 1:
        raise _bad(f"--depfile '{given[0]}' and -MF '{given[1]}' name two different depfiles")
    if given:
        return given[0]
    return str(out).rstrip("/\\") + ".d" if args.md else None


def read_stdin() -> str:
    """Standard input as text (undecodable bytes kept, for the front door to locate)."""
    import sys

    from ..front.reading import MAX_SOURCE_BYTES, STDIN, provide

    data = sys.stdin.buffer.read(MAX_SOURCE_BYTES + 1)
    if len(data) > MAX_SOURCE_BYTES:
        raise _bad(f"standard input is more than the {MAX_SOURCE_BYTES >> 20} MiB Prism reads from one source")
    text = data.decode("utf-8", "surrogateescape")
    provide(STDIN, text)
    return text


def parse_spec(items: list[str]) -> dict[str, str]:
    """`--spec NAME=VALUE` items -> {NAME: VALUE} (a located command-line error without `=`)."""
    from ..errors import Diagnostic, PrismError

    out = {}
    for item in items:
        name, eq, value = item.partition("=")
        if not eq or not name.strip() or not value.strip():
            raise PrismError(Diagnostic("<command line>", 0, 0, f"--spec {item}: expected NAME=VALUE or ID=VALUE"))
        out[name.strip()] = value.strip()
    return out


ANSWER_ENV = SERVER["answer_env"]  # set by the native client: report this server answer, compile nothing


def server_failure(answer: dict, sources: list[str]):
    """The error a client reports for a server's answer that is not an exit status: a crash or time-out
    of the request's fork (located when the server knows where: exit 1), an exception outside the CLI
    in the fork, or a request from standard input the server took and never answered (exit 2; any other
    such request is compiled again locally, `_via_server`)."""
    from ..errors import Diagnostic, InternalError, PrismError

    first = "<stdin>" if sources[:1] == ["-"] else (sources[0] if sources else "")
    if answer["status"] == "internal":
        return InternalError(Diagnostic(first, 0, 0, answer["message"]))
    if answer["status"] == "lost":
        return InternalError(Diagnostic(first, 0, 0, "internal error: the warm compile server took this compile "
                                                     "and stopped before answering (PRISM_NO_DAEMON=1 compiles "
                                                     "without it)"))
    file, line, col = answer.get("where") or (first, 0, 0)
    return PrismError(Diagnostic(file, line, col, answer["message"]))


def _via_server(args: argparse.Namespace) -> int | None:
    """This compile answered by the warm compile server (its fork runs this same command line on this
    process's stdin/stdout/stderr): the exit status, or None when no server took it."""
    from .. import daemon

    argv = getattr(args, "argv", None)
    if not argv or argv[0] != "compile":
        return None
    answer = daemon.request(argv[1:])
    if answer is None:
        return None
    if answer["status"] == "exit":
        args.reporter.hand_off()  # the fork reported to the same stderr (json: its own document)
        return answer["code"]
    if answer["status"] == "lost" and "-" not in args.sources:  # the server died mid-request: compile here
        # (outputs are written atomically, so whatever the fork began is replaced)
        return None
    raise server_failure(answer, args.sources)


def _server_module(args: argparse.Namespace):
    """`toolchain.daemon` where it can matter: when this compile may use a warm server, or when it runs
    in a server's request fork (whose server imported it: `daemon.serving()`). None when neither holds
    (PRISM_NO_DAEMON=1 or --no-daemon, outside a server): its sockets and hashing stay unimported."""
    import os
    import sys

    if args.no_daemon or os.environ.get("PRISM_NO_DAEMON", "") not in ("", "0"):  # (daemon.enabled's test)
        return sys.modules.get(f"{__package__.rpartition('.')[0]}.daemon")
    from .. import daemon

    return daemon


def run(args: argparse.Namespace) -> int:
    import os

    reported = os.environ.pop(ANSWER_ENV, None)
    if reported is not None:  # the native client's server took this compile and did not end it well
        from .. import daemon

        answer = daemon.parse_answer(reported.encode("utf-8", "surrogateescape")) or {"status": "lost"}
        if answer["status"] != "lost" or "-" in args.sources:
            raise server_failure(answer, args.sources)
        args.no_daemon = True  # the server died mid-request: compile here, as `_via_server` does
    asked = False  # (a cache hit imports no daemon module: it answers before)
    options = compile_options(args)
    targets = options["targets"]
    if args.keep_going:
        options["keep_going"] = True
    sources = list(args.sources)
    if "-" in sources:
        if len(sources) > 1:
            raise _bad("'-' (standard input) must be the only source")
        daemon = _server_module(args)
        if daemon is not None and daemon.enabled() and not args.no_daemon:  # before this process reads stdin: the fork does
            code = _via_server(args)
            if code is not None:
                return code
            asked = True
        from ..front.reading import STDIN

        options["stdin"], sources = read_stdin(), [STDIN]
    if args.stage:
        if len(sources) > 1:
            raise _bad(f"-S {args.stage} names the stage of one source file, not of {len(sources)}")
        options["stage"] = STAGES[args.stage]
    stem = "stdin" if "stdin" in options else _name_parts(sources[0])[0]
    out = args.output or (f"build/{stem}" if stem else "build")
    single = single_file_target(out, targets) if args.output else None
    if single:
        options["targets"] = [single]
        if args.codegen:
            raise _bad(f"--codegen writes files beside an artifact directory: give -o a directory, not {out}")
    depfile = depfile_path(args, out)
    codegen = [k.strip() for k in args.codegen.split(",") if k.strip()] if args.codegen else None
    cached = None  # (directory, input key) of the result cache
    from ..build import compile_cache  # (light: the cache's own modules load only when it is used)

    # an unchanged compile: its outputs from the cache (not for standard input or a single output file)
    if compile_cache.enabled() and not args.no_cache and not single and "stdin" not in options:
        cached, pack = compile_cache.find(sources, options, codegen)
        if pack is not None:
            summary = compile_cache.restore(pack, out, depfile)
            if not args.quiet:
                args.reporter.summary(summary)
            _remember_direct(args, cached, options, out, depfile, summary)
            return 0
    daemon = _server_module(args)
    use_daemon = daemon is not None and daemon.enabled() and not args.no_daemon
    if use_daemon and not asked:
        code = _via_server(args)
        if code is not None:
            return code
    # no warm server: compile here (in one worker process; in a server's fork, the fork is the isolation)
    from ..build_one import compile_to_dir, compile_to_file
    from ..options import CompileOptions

    if daemon is not None:
        daemon.announce(sources)
    isolate = daemon is None or not daemon.serving()
    if single:
        summary = compile_to_file(sources, out, CompileOptions(**options), depfile=depfile, isolate=isolate)
    else:
        summary = compile_to_dir(sources, out, CompileOptions(**options), depfile=depfile, isolate=isolate,
                                 codegen=codegen, cache=cached)
    if use_daemon:
        daemon.spawn()  # leave one for the next call
    if not args.quiet:
        args.reporter.summary(summary)
    if cached:
        _remember_direct(args, cached, options, out, depfile, summary)
    return 0


def _remember_direct(args: argparse.Namespace, cached: tuple[str, str], options: dict, out: str,
                     depfile: str | None, summary: str) -> None:
    """Record this successful, cached compile for the native front door (`compile_cache.remember_direct`),
    with exactly the text the CLI prints for it: the reporter's, rendered the same way."""
    import io
    import sys

    from ..build import compile_cache
    from ..errors import Reporter

    argv = getattr(args, "argv", None)
    if not argv or argv[0] != "compile":
        return
    text = io.StringIO()
    printed = Reporter(args.errfmt, args.color, stream=text)
    if not args.quiet:
        printed.summary(summary)
    printed.close()
    try:
        stderr = text.getvalue().encode(sys.stderr.encoding or "utf-8", sys.stderr.errors or "strict").decode("utf-8")
    except (UnicodeError, AttributeError, LookupError):
        return
    compile_cache.remember_direct(cached, argv[1:], options, out, depfile, stderr)
