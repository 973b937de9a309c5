"""Speed against error: run the precision probes at SPIR-V -O0 / -O / -Os on every renderer and print
the table (compile time, render time, pass/fail/undefined, worst ULP error over spec-bounded cells),
then mediump vs highp and the a*b+c contraction counts.

    python bench/precision.py [--renderers lavapipe,osmesa,egl,wgpu] [--probes trig,arith] [-o /tmp/prism-bench-precision]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--renderers", default="lavapipe,osmesa,egl,wgpu")
    ap.add_argument("--probes", default="")
    ap.add_argument("--optimize", default="O0,O,Os")
    ap.add_argument("-o", "--output", default="/tmp/prism-bench-precision")
    a = ap.parse_args()
    from toolchain.precision import report
    from toolchain.precision.run import run

    t0 = time.perf_counter()
    res = run(probes=[p for p in a.probes.split(",") if p] or None, renderers=a.renderers.split(","),
              optimize=tuple(a.optimize.split(",")), out_dir=a.output)
    print(f"{len(res['cells'])} cells in {time.perf_counter() - t0:.1f} s\n")
    hdr = f"{'-O':<3} {'renderer':<9} {'target':<8} {'compile ms':>10} {'render ms':>9} {'pipeline ms':>11} " \
          f"{'pass':>5} {'fail':>5} {'undef':>5} {'max ULP':>10}"
    print(hdr)
    print("-" * len(hdr))
    for r in report.speed_rows(res):
        print(f"{r['optimize']:<3} {r['renderer']:<9} {r['target']:<8} {r['compile_ms']:>10.1f} {r['render_ms']:>9.3f} "
              f"{r['pipeline_ms']:>11.1f} {r['pass']:>5} {r['fail']:>5} {r['undefined']:>5} {r['max_ulp_defined']:>10.3g}")
    print()
    for r in report.option_rows(res):
        if r["option"].startswith("relaxed"):
            print(f"mediump vs highp  {r['optimize']:<3} {r['renderer']:<9} {r['target']:<8} render "
                  f"{r['a_render_ms']} vs {r['b_render_ms']} ms, max abs {r['a_max_abs']:.3g} vs {r['b_max_abs']:.3g}, "
                  f"fp16-device failures {r['fp16_device_fail']}")
        elif r["range"].startswith("cancel"):
            print(f"{r['option']:<36} {r['optimize']:<3} {r['renderer']:<9} {r['target']:<8} {r['status']:<5} "
                  f"fused {r['fused']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
