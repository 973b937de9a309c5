"""`prism precision`: float precision probes (shaders/hard/) on every renderer, judged against a
float64 reference and the Vulkan/WGSL spec bounds; scene hard cases; speed against error."""
from __future__ import annotations

import sys
import time


def register(sub) -> None:
    p = sub.add_parser("precision", help="numerical precision probes and speed against error",
                       description=__doc__)
    p.add_argument("--renderers", default="lavapipe,osmesa,egl,wgpu", help="comma-separated")
    p.add_argument("--targets", default="", help="comma-separated (default: every target each renderer consumes)")
    p.add_argument("--probes", default="", help="comma-separated probe programs (default: all)")
    p.add_argument("--optimize", default="O0,O,Os", help="SPIR-V optimization levels to compare (O0,O,Os)")
    p.add_argument("--no-scenes", action="store_true", help="skip the scene hard cases")
    p.add_argument("-o", "--output", default="report", help="output directory (default: report/)")
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per renderer batch")
    p.set_defaults(run=run)


def _split(s: str) -> list[str]:
    return [x.strip() for x in s.split(",") if x.strip()]


def run(args) -> int:
    from pathlib import Path

    from toolchain.precision import report
    from toolchain.precision.run import run as run_probes
    from toolchain.precision.scenes import run_scenes

    log = lambda s: print(s, file=sys.stderr)   # noqa: E731
    t0 = time.perf_counter()
    renderers, targets = _split(args.renderers), _split(args.targets) or None
    res = run_probes(probes=_split(args.probes) or None, renderers=renderers, targets=targets,
                     optimize=tuple(_split(args.optimize) or ["O0"]), out_dir=args.output, timeout=args.timeout, log=log)
    if not args.no_scenes:
        log("scene hard cases")
        res.update(run_scenes(renderers=renderers, targets=targets, out_dir=args.output, timeout=args.timeout, log=log))
    out = report.write(res, Path(args.output))
    s = out["summary"]
    print(f"prism precision: {s['cells']} cells ({s['builtins']} builtins, {s['lane_ranges']} builtin x range rows, "
          f"{s['renderer_targets']} renderer x target, -{'/'.join(s['optimize'])}): "
          f"{', '.join(f'{k} {v}' for k, v in sorted(s['by_status'].items()))} in {time.perf_counter() - t0:.1f} s "
          f"-> {args.output}/precision.md")
    return 1 if s["by_status"].get("error") else 0
