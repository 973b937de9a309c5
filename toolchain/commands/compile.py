"""`prism compile`: sources -> every target, reflection, manifest (and descriptors)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def register(sub) -> None:
    p = sub.add_parser("compile", help="compile a shader source to every target",
                       description="Compile an annotated .glsl, a .wgsl, or Vulkan stage files "
                                   "(.vert/.frag/.comp) to SPIR-V, GLSL, GLSL ES, WGSL and MSL.")
    p.add_argument("sources", nargs="+", help="one source, or a .vert + .frag pair")
    p.add_argument("-o", "--output", help="output directory (default: build/<name>/)")
    p.add_argument("--targets", help="comma-separated targets (default: spirv,glsl330,glsl450,essl300,wgsl,msl)")
    opt = p.add_mutually_exclusive_group()
    opt.add_argument("-O", dest="optimize", action="store_const", const="O", default="O0",
                     help="SPIR-V performance passes")
    opt.add_argument("-Os", dest="optimize", action="store_const", const="Os", help="SPIR-V size passes")
    opt.add_argument("-O0", dest="optimize", action="store_const", const="O0", help="no optimization (default)")
    p.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]")
    p.add_argument("-I", dest="include_dirs", action="append", default=[], metavar="DIR")
    p.add_argument("--spec", action="append", default=[], metavar="NAME=VALUE",
                   help="specialization constant default, by name or constant_id (ID=VALUE); targets that "
                        "cannot take specialization constants (WGSL) get them frozen to these values")
    p.add_argument("--keep-going", action="store_true",
                   help="write every target that compiles, report each that cannot (exit 1); "
                        "manifest.json `missing` lists them")
    p.add_argument("--allow-include-outside", action="store_true",
                   help="let @include read files outside the source's project (the nearest directory with a pyproject.toml or .git) and the -I directories")
    p.add_argument("--errfmt", choices=["gcc", "msvc", "json"], default="gcc")
    p.add_argument("--spirv-version", default="1.3", choices=["1.0", "1.1", "1.2", "1.3", "1.4", "1.5", "1.6"])
    p.add_argument("--vulkan-version", default="1.1", choices=["1.0", "1.1", "1.2", "1.3"])
    p.add_argument("--msl-version", default="2.1")
    p.add_argument("--msl-ios", action="store_true", help="MSL for iOS instead of macOS")
    p.add_argument("--gl-uniforms", choices=["plain", "blocks"], default="plain",
                   help="GL-style sources on GL targets: keep loose uniforms as plain uniforms by name "
                        "(default) or use the generated uniform blocks (as SPIR-V/WGSL/MSL do)")
    p.add_argument("--depfile", help="write a Make-format depfile (for Make, Ninja, CMake DEPFILE)")
    p.add_argument("--codegen", metavar="KINDS",
                   help="uniform-struct code from reflection: python (OUT/MODULE_uniforms.py: numpy dtype + "
                        "ctypes.Structure), c (OUT/MODULE_uniforms.h with static asserts); comma-separated")
    p.add_argument("--no-msl-check", dest="msl_check", action="store_false",
                   help="skip the clang syntax check of MSL outputs against Prism's Metal-stdlib shim")
    p.add_argument("-q", "--quiet", action="store_true")
    p.add_argument("--no-daemon", action="store_true",
                   help="compile in this process only; start no warm compile server (also PRISM_NO_DAEMON=1)")
    p.set_defaults(run=run)


def parse_defines(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        for part in item.split(":") if ":" in item and "=" not in item else [item]:
            name, _, value = part.partition("=")
            out[name.strip()] = value.strip() or "1"
    return out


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


def run(args: argparse.Namespace) -> int:
    import os

    from .. import daemon

    options = dict(targets=args.targets.split(",") if args.targets else None, optimize=args.optimize,
                   defines=parse_defines(args.defines), include_dirs=args.include_dirs,
                   spirv_version=args.spirv_version, vulkan_version=args.vulkan_version,
                   msl_version=args.msl_version, msl_ios=args.msl_ios, msl_check=args.msl_check,
                   gl_uniforms=args.gl_uniforms)
    if args.spec:
        options["spec"] = parse_spec(args.spec)
    if args.keep_going:
        options["keep_going"] = True
    if args.allow_include_outside:
        options["allow_include_outside"] = True
    sources = args.sources
    out = args.output or str(Path("build") / Path(sources[0]).stem)
    codegen = [k.strip() for k in args.codegen.split(",") if k.strip()] if args.codegen else None
    use_daemon = daemon.enabled() and not args.no_daemon
    answer = daemon.request_compile({"sources": sources, "out": out, "options": options, "depfile": args.depfile,
                                     "codegen": codegen, "cwd": os.getcwd(), "umask": daemon.current_umask()}) \
        if use_daemon else None
    if answer is None:  # no warm server: compile here (isolated), then leave one for the next call
        from ..cli import ensure_site

        ensure_site()
        from ..build_one import compile_to_dir
        from ..options import CompileOptions

        summary = compile_to_dir(sources, out, CompileOptions(**options), depfile=args.depfile, isolate=True,
                                 codegen=codegen)
        if use_daemon:
            daemon.spawn()
    elif answer["status"] == "ok":
        summary = answer["summary"]
    else:
        from ..errors import Diagnostic, PrismError

        if answer["status"] == "error":
            raise PrismError([Diagnostic(**d) for d in answer["diagnostics"]])
        file, line, col = answer.get("where") or (sources[0], 0, 0)
        raise PrismError(Diagnostic(file, line, col, answer["message"]))
    if not args.quiet:
        print(summary, file=sys.stderr)
    return 0
