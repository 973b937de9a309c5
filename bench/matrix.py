"""Benchmark (not a test): wall time of the whole matrix for shaders/ with --jobs 1 and --jobs 2.

    python bench/matrix.py [--targets LIST] [--renderers LIST] [shaders/]

Runs `prism matrix SHADERS -o TMP --jobs N` in a fresh process for N = 1 and 2 (cold processes,
compiles included, expectations ignored) and prints both wall times side by side, with the cell
counts and the speed-up.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("shaders", nargs="?", default=str(ROOT / "shaders"))
    ap.add_argument("--targets")
    ap.add_argument("--renderers")
    args = ap.parse_args()
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    rows = []
    for jobs in (1, 2):
        with tempfile.TemporaryDirectory(prefix="prism-bench-matrix-") as out:
            cmd = [sys.executable, "-m", "toolchain.cli", "matrix", args.shaders, "-o", out, "--jobs", str(jobs),
                   "--no-expectations", "-q"]
            cmd += ["--targets", args.targets] if args.targets else []
            cmd += ["--renderers", args.renderers] if args.renderers else []
            t = time.perf_counter()
            r = subprocess.run(cmd, env=env, capture_output=True, text=True, cwd=ROOT)
            wall = time.perf_counter() - t
            if not Path(out, "matrix.json").exists():
                print(r.stdout[-2000:], r.stderr[-2000:], file=sys.stderr)
                sys.exit(1)
            totals = json.loads(Path(out, "matrix.json").read_text())["totals"]
            rows.append((jobs, wall, totals, r.returncode))
    print(f"prism matrix {args.shaders} (cold processes, compiles included; {os.cpu_count()} CPUs)")
    print(f"{'':<10}" + "".join(f"{f'--jobs {j}':>14}" for j, *_ in rows))
    print(f"{'wall s':<10}" + "".join(f"{w:14.2f}" for _j, w, *_ in rows))
    print(f"{'cells':<10}" + "".join(f"{t['cells']:14d}" for *_x, t, _rc in rows))
    print(f"{'pass':<10}" + "".join(f"{t['pass']:14d}" for *_x, t, _rc in rows))
    print(f"{'exit':<10}" + "".join(f"{rc:14d}" for *_x, rc in rows))
    print(f"speed-up --jobs 2 over --jobs 1: {rows[0][1] / rows[1][1]:.2f}x")


if __name__ == "__main__":
    main()
