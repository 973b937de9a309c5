"""`prism build`: compile a project's shaders from `[tool.prism]` in its pyproject.toml, incrementally."""
from __future__ import annotations

import argparse

from ._diagnostics import add_diagnostic_options


def register(sub) -> None:
    p = sub.add_parser("build", help="compile a project's shaders ([tool.prism] in pyproject.toml), incrementally",
                       description="Read [tool.prism] from the nearest pyproject.toml, compile every source and "
                                   "variant that changed (content-addressed cache in .prism-cache/), write each "
                                   "output directory atomically, print what was done.")
    p.add_argument("project", nargs="?", help="the project's pyproject.toml or directory (default: nearest)")
    p.add_argument("--clean", action="store_true", help="remove the outputs and the cache first (a full rebuild)")
    p.add_argument("-j", "--jobs", type=int, help="worker processes (default: one per core)")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    p.add_argument("-v", "--verbose", action="store_true", help="list each output directory compiled")
    p.add_argument("--no-progress", action="store_true", help="no progress bar even on a terminal")
    add_diagnostic_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    from ..build.run import build

    def log(unit, err):
        args.reporter.add(err.diagnostics)

    res = build(args.project, jobs=args.jobs, clean_first=args.clean,
                progress=False if (args.quiet or args.no_progress or args.errfmt == "json") else None, log=log)
    if args.verbose and not args.quiet:
        for inc in res.config.includes if res.config else ():
            print(f"  include {inc} (included by another source, no @program: not compiled on its own)")
        for k in res.compiled_keys:
            print(f"  compiled {k}")
    if not args.quiet:
        print(res.summary())
    return 0 if res.ok else 1
