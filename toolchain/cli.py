"""`prism` command line. Each subcommand is a module in `toolchain/commands/` exposing
`register(subparsers)` and `run(args) -> int`; heavy modules are imported only inside `run`.

Errors reach the user as `FILE:LINE:COL: error: message` (or msvc / json), exit status 1, no traceback.
An unexpected exception is a bug in Prism, not in the user's shader: exit status 70 (EX_SOFTWARE), one line
saying so, the traceback saved to a file (`PRISM_TRACEBACK=1` prints it instead). Exit statuses: 0 done, 1 an
error in the user's input (located), 2 a usage error (argparse's), 70 a crash of Prism."""
from __future__ import annotations

import argparse
import importlib
import sys

from .site_packages import ensure_site  # noqa: F401 - also `toolchain.cli.ensure_site` for the commands

ONE_SHOT_GC_THRESHOLD = 20_000  # allocations between two young-generation collections (Python's default: 700)
ORDER = ["compile", "check_wgsl", "validate", "matrix", "precision", "build"]


def _command_names() -> list[str]:
    import pkgutil

    from . import commands

    found = {m.name for m in pkgutil.iter_modules(commands.__path__) if not m.name.startswith("_")}
    return [n for n in ORDER if n in found] + sorted(found - set(ORDER))


def _versions() -> str:
    from .version import __version__

    lines = [f"prism {__version__}"]
    try:
        from ._native_loader import native

        v = native().versions()
        lines += [f"  glslang {v['glslang']}", f"  SPIRV-Tools {v['spirv-tools']}",
                  f"  SPIRV-Cross {v['spirv-cross']}", f"  naga {v['naga']}"]
    except RuntimeError as exc:
        lines.append(f"  (native core unavailable: {exc})")
    return "\n".join(lines)


class _VersionAction(argparse.Action):
    def __init__(self, option_strings, dest, **kwargs):
        super().__init__(option_strings, dest, nargs=0, help="show Prism and library versions")

    def __call__(self, parser, namespace, values, option_string=None):
        print(_versions())
        parser.exit(0)


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The whole command line, or (`only`) just one command's parser: `prism compile …` imports no
    other command's module."""
    parser = argparse.ArgumentParser(prog="prism", description="Shader and pipeline cross-compiler, proven by rendering.")
    parser.add_argument("--version", action=_VersionAction)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in [only] if only else _command_names():
        importlib.import_module(f"{__package__}.commands.{name}").register(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    try:
        return _main(argv)
    except BrokenPipeError:  # `prism … | head`: the reader left; no traceback
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


EXIT_INTERNAL = 70  # EX_SOFTWARE: a crash of Prism itself (1: an error in the user's input; 2: a usage error)


def _main(argv: list[str] | None) -> int:
    args_in = sys.argv[1:] if argv is None else list(argv)  # (the one place the command line is read)
    parser = build_parser("compile" if args_in[:1] == ["compile"] else None)
    args = parser.parse_args(args_in)
    if args.command != "compile":
        ensure_site()
    if not args.command:
        parser.print_help()
        return 2
    from .errors import Diagnostic, InternalError, PrismError, Reporter

    reporter = Reporter(getattr(args, "errfmt", "gcc"), getattr(args, "color", "auto"))
    args.reporter = reporter
    args.argv = args_in  # the command line as given (`prism compile` keys its direct cache entries on it)
    try:
        return int(args.run(args) or 0)
    except PrismError as exc:
        if getattr(exc, "traceback_text", None) is not None:  # a bug in a worker: reported as one here
            reporter.add([Diagnostic("", 0, 0, internal_error_message(exc, args.command))])
            return EXIT_INTERNAL
        reporter.add(exc.diagnostics)
        errors = sum(d.severity == "error" for d in exc.diagnostics)
        reporter.summary(f"prism {args.command}: failed with {errors} error{'s' if errors != 1 else ''}"
                         f"{'; nothing written' if args.command == 'compile' else ''}", json_only=True)
        return EXIT_INTERNAL if isinstance(exc, InternalError) else 1
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # noqa: BLE001 - a bug in Prism: say so, keep the traceback, exit 70
        reporter.add([Diagnostic("", 0, 0, internal_error_message(exc, args.command))])
        return EXIT_INTERNAL
    finally:
        reporter.close()


def internal_error_message(exc: BaseException, command: str) -> str:
    """`internal error (a bug in Prism, not in your shader): TYPE: MSG; traceback in FILE` — the
    traceback goes to stderr instead with PRISM_TRACEBACK=1, and to a temporary file otherwise."""
    import os
    import tempfile
    import traceback

    text = getattr(exc, "traceback_text", None) or "".join(traceback.format_exception(exc))  # (a worker's: its own)
    head = f"internal error in 'prism {command}' (a bug in Prism, not in your shader): " \
           f"{getattr(exc, 'type_name', type(exc).__name__)}: {getattr(exc, 'message', str(exc))[:300]}"
    if os.environ.get("PRISM_TRACEBACK") == "1":
        sys.stderr.write(text)
        return head
    try:
        fd, path = tempfile.mkstemp(prefix="prism-traceback-", suffix=".txt")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        where = f"traceback saved to {path}"
    except OSError:
        where = "traceback not saved"
    return f"{head} ({where}; PRISM_TRACEBACK=1 prints it; please report it)"


def run() -> None:
    """The `prism` program (./prism, the native front door's fallback, the installed script): `main()`,
    then exit with its status. `prism compile` leaves once its output is flushed (os._exit): the
    interpreter's teardown (every module, the native core's tables) is only a wait for its caller, and
    a compile has written and closed its files by then. Other commands exit as usual.

    A compile's process (and its worker, forked from it) lives for one compile: the cyclic garbage
    collector runs only every `ONE_SHOT_GC_THRESHOLD` allocations there (about 30 times less often; 4 %
    of a cold compile's CPU, bench/cold_compile.py), still often enough to bound a huge shader's memory."""
    argv = sys.argv[1:]
    if argv[:1] == ["compile"]:
        import gc

        gc.set_threshold(ONE_SHOT_GC_THRESHOLD)
    rc = main(argv)
    if argv[:1] == ["compile"]:
        import os

        try:
            sys.stdout.flush()
            sys.stderr.flush()
        except (OSError, ValueError):  # (a reader that left: the usual exit reports nothing either)
            pass
        else:
            os._exit(rc)
    sys.exit(rc)


if __name__ == "__main__":
    run()
