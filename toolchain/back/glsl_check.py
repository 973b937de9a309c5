"""The glslang re-parse of emitted GLSL/ESSL, run in a process of its own beside the compile.

glslang builds a built-in symbol table per GLSL dialect on first use (~100 ms for 450, ~20 ms for
330, ~7 ms for 300 es here), and the hub's Vulkan 450 table is another. A one-shot `prism compile`
forks this checker first: it builds the GL tables on the second core while the compile worker builds
the Vulkan one, then re-parses the outputs it is sent. Results are exactly those of the in-line check.
"""
from __future__ import annotations

import multiprocessing as mp
import os
from multiprocessing.connection import wait

from ..errors import Diagnostic, PrismError, error


def _checker(conn, dialects: list[tuple[int, bool]], parent: int) -> None:
    import faulthandler

    from ..pool import harden_worker

    harden_worker(parent)  # dies with `prism compile`, does not hold its stdout
    faulthandler.disable()
    from .._native_loader import native, warm_glslang

    n = native()
    for version, es in dialects:  # warm: build each dialect's built-in symbol table now
        warm_glslang(version, es)
    try:
        items = conn.recv()
    except EOFError:
        return
    conn.send([(key, n.glsl_check(code, stage)) for key, code, stage in items])


class Checker:
    """A forked checker process for the GLSL dialects of `targets` (Target profiles)."""

    def __init__(self, targets):
        gl = [t for t in targets if t.emitter == "spirv_cross_glsl"]
        if gl:  # (the emitter's module only when a GL target is asked for)
            from . import spirv_cross_glsl

            self.dialects = sorted({spirv_cross_glsl.dialect(t) for t in gl})
        else:
            self.dialects = []
        self.proc = None
        self.sent = False
        if self.dialects:
            ctx = mp.get_context("fork")
            self.conn, child = ctx.Pipe()
            self.proc = ctx.Process(target=_checker, args=(child, self.dialects, os.getpid()), daemon=True)
            self.proc.start()
            child.close()

    def check(self, bundle, source: str) -> None:
        """Re-parse every GLSL output of `bundle`; raise the same error the in-line check would."""
        if self.proc is None:
            return
        from .. import targets as targets_mod
        from .spirv_cross_glsl import rejected

        profiles = targets_mod.all_targets()
        items = [((prog, t, stage), out.code, stage)
                 for prog, pb in bundle.programs.items() for t, stages in pb.outputs.items()
                 if profiles[t].emitter == "spirv_cross_glsl" for stage, out in stages.items()]
        self.conn.send(items)
        self.sent = True
        ready = wait([self.conn, self.proc.sentinel])
        if self.conn not in ready and not self.conn.poll():
            raise PrismError(Diagnostic(source, 0, 0, f"internal error in glslang while checking the GLSL "
                                                      f"outputs of {source} (checker exited with {self.proc.exitcode})"))
        for (prog, t, stage), problem in self.conn.recv():
            if problem:
                st = bundle.unit.program(prog).stages[stage] if bundle.unit else None
                file, line = (st.file, st.origin(1)[1]) if st else (source, 0)
                raise error(file, line, 1, f"target {t} ({stage}): {rejected(t, stage, problem)}")

    def close(self) -> None:
        if self.proc is not None:
            self.conn.close()
            if not self.sent:  # it waits for items on a pipe whose other end it inherited itself: no EOF comes
                self.proc.kill()
            self.proc.join(timeout=2)
            if self.proc.is_alive():
                self.proc.kill()
