"""SPIR-V optimization levels.

`-O` is SPIRV-Tools' performance preset. `-Os` is its size preset WITHOUT
`eliminate-dead-members`: removing unused block members changes the struct that GL and ES targets
declare, which then no longer matches the std140 layout the host fills (SPIRV-Cross refuses it for ES).
"""
from __future__ import annotations

from .._native_loader import native

SIZE_PASSES = [
    "--wrap-opkill", "--eliminate-dead-branches", "--merge-return", "--inline-entry-points-exhaustive",
    "--eliminate-dead-functions", "--private-to-local", "--scalar-replacement=0", "--eliminate-local-multi-store",
    "--ccp", "--loop-unroll", "--eliminate-dead-branches", "--simplify-instructions", "--scalar-replacement=0",
    "--eliminate-local-single-store", "--if-conversion", "--simplify-instructions",
    "--eliminate-dead-code-aggressive", "--eliminate-dead-branches", "--merge-blocks",
    "--convert-local-access-chains", "--eliminate-local-single-block", "--eliminate-dead-code-aggressive",
    "--copy-propagate-arrays", "--vector-dce", "--eliminate-dead-inserts", "--eliminate-local-single-store",
    "--merge-blocks", "--eliminate-local-multi-store", "--redundancy-elimination", "--simplify-instructions",
    "--eliminate-dead-code-aggressive", "--cfg-cleanup",
]
PASSES = {"O": ["-O"], "Os": SIZE_PASSES}


def optimize(spirv: bytes, level: str, env: str) -> bytes:
    """Optimize at `level` ("O0" returns the input)."""
    if level not in PASSES:
        return spirv
    return native().spirv_run_passes(spirv, PASSES[level], env)
