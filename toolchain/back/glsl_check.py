"""The glslang re-parse of emitted GLSL/ESSL and HLSL, run in a process of its own beside the compile.

A one-shot `prism compile` forks this checker beside the compile worker. Its GL/ES re-parses use
glslang's one-shot tables (each parse a table of only the built-in functions its source names:
native/vendor/glslang-sys/PRISM_PATCHES.md, patch 4), a few ms each, not the ~80 ms of GL 450's shared
table; it makes those dialects' built-in texts (most of a one-shot table's cost) and the HLSL front
end's tables on the second core while the worker compiles, then re-parses the outputs it is sent. Results are exactly those of the in-line checks (the emitters' own, which a compile
without a checker runs: `CompileOptions.defer_glsl_checks` says the caller runs them here instead).
"""
from __future__ import annotations

import multiprocessing as mp
import os
from multiprocessing.connection import wait

from ..errors import Diagnostic, PrismError, error

GL_EMITTER, HLSL_EMITTER = "spirv_cross_glsl", "spirv_cross_hlsl"


def _checker(conn, dialects: list[tuple[int, bool]], hlsl: bool, stages: tuple[str, ...], parent: int) -> None:
    import faulthandler

    from ..pool import harden_worker

    harden_worker(parent)  # dies with `prism compile`, does not hold its stdout
    faulthandler.disable()
    from .._native_loader import native, warm_glslang

    n = native()
    # the GL/ES re-parses (one per dialect and stage) use glslang's one-shot tables (PRISM_PATCHES.md,
    # patch 4: ~1/8 of a shared table's set-up), the dialects' texts made now; the HLSL front end has
    # none: its tables are built now
    n.glslang_one_shot(True)
    for version, es in dialects:
        warm_glslang(version, es)
    if hlsl:
        for stage in stages:
            warm_glslang(hlsl=True, stage=stage)
    answers = []
    while True:  # batches of items, as they are emitted; None ends them
        try:
            items = conn.recv()
        except EOFError:
            return
        if items is None:
            break
        answers += [(key, _reparse(n, emitter, code, stage, entry)) for key, emitter, code, stage, entry in items]
    conn.send(answers)
    os._exit(0)  # nothing is left to do or flush: exit now, while `prism compile` writes its outputs


# In a compile worker forked beside a Checker that `stream_from_fork` set: where the worker's outputs go.
_streaming: Checker | None = None


def stream(prog: str, target: str, outputs: dict) -> None:
    """In a compile worker forked beside a streaming Checker: send the GLSL/HLSL outputs of `target` for
    program `prog` ({stage: StageOutput}, complete) to the checker now, so that their re-parse overlaps
    the rest of the compile. Nothing elsewhere."""
    checker = _streaming
    if checker is not None and target in checker.emitters:
        emitter = checker.emitters[target]
        checker.conn.send([((prog, target, stage), emitter, out.code, stage, out.entry)
                           for stage, out in outputs.items()])


def stream_end() -> None:
    """In that worker, once the compile is over (done or failed): no more outputs come."""
    if _streaming is not None:
        _streaming.conn.send(None)


def _reparse(n, emitter: str, code: str, stage: str, entry: str) -> str | None:
    """glslang's complaint about one output (None: it parses), as the emitter's in-line check words it."""
    if emitter == GL_EMITTER:
        return n.glsl_check(code, stage)
    try:
        n.hlsl_to_spirv(code, stage, entry)
    except n.NativeError as exc:
        return str(exc)
    return None


class Checker:
    """A forked checker process for the GLSL dialects and HLSL of `targets` (Target profiles); it makes
    the dialects' glslang built-in texts and the HLSL front end's tables for `stages` (of
    `toolchain._native_loader.WARM_STAGES`) ahead."""

    def __init__(self, targets, stages: tuple[str, ...] = ("vertex",)):
        gl = [t for t in targets if t.emitter == GL_EMITTER]
        if gl:  # (the emitter's module only when a GL target is asked for)
            from . import spirv_cross_glsl

            self.dialects = sorted({spirv_cross_glsl.dialect(t) for t in gl})
        else:
            self.dialects = []
        self.hlsl = any(t.emitter == HLSL_EMITTER for t in targets)
        self.emitters = {t.name: t.emitter for t in targets if t.emitter in (GL_EMITTER, HLSL_EMITTER)}
        self.proc = None
        self.sent = self.answered = self.streaming = False
        if self.emitters:
            ctx = mp.get_context("fork")
            self.conn, child = ctx.Pipe()
            self.proc = ctx.Process(target=_checker, args=(child, self.dialects, self.hlsl, tuple(stages), os.getpid()), daemon=True)
            self.proc.start()
            child.close()

    def check(self, bundle, source: str) -> None:
        """Re-parse every GLSL and HLSL output of `bundle`; raise the same error the in-line check would."""
        self.send(bundle)
        self.answer(bundle, source)

    def stream_from_fork(self) -> None:
        """Let the compile worker forked next send its outputs here itself, target by target as it emits
        them (`stream`, `stream_end`: the re-parse overlaps the rest of the compile); `send` then only
        marks them sent. Until `close`."""
        global _streaming
        if self.proc is not None:
            _streaming, self.streaming = self, True

    def send(self, bundle) -> None:
        """Start the re-parse of `bundle`'s GLSL and HLSL outputs (`answer` waits for it)."""
        if self.proc is None:
            return
        if not self.streaming:
            self.conn.send([((prog, t, stage), self.emitters[t], out.code, stage, out.entry)
                            for prog, pb in bundle.programs.items() for t, stages in pb.outputs.items()
                            if t in self.emitters for stage, out in stages.items()])
            self.conn.send(None)
        self.sent = True

    def answer(self, bundle, source: str) -> None:
        """Wait for the re-parse `send` started; raise the same error the in-line check would."""
        if self.proc is None:
            return
        ready = wait([self.conn, self.proc.sentinel])
        if self.conn not in ready and not self.conn.poll():
            raise PrismError(Diagnostic(source, 0, 0, f"internal error in glslang while checking the GLSL/HLSL "
                                                      f"outputs of {source} (checker exited with {self.proc.exitcode})"))
        answers = self.conn.recv()
        self.answered = True
        for (prog, t, stage), problem in answers:
            if problem and stage in bundle.programs[prog].outputs.get(t, {}):  # (streamed: still in the bundle)
                st = bundle.unit.program(prog).stages[stage] if bundle.unit else None
                file, line = (st.file, st.origin(1)[1]) if st else (source, 0)
                raise error(file, line, 1, f"target {t} ({stage}): {self._words(t, stage, problem)}")

    def _words(self, target: str, stage: str, problem: str) -> str:
        if self.emitters[target] == GL_EMITTER:
            from .spirv_cross_glsl import rejected

            return rejected(target, stage, problem)
        from .spirv_cross_hlsl import rejected

        return rejected(target, stage, problem)

    def close(self) -> None:
        global _streaming
        if _streaming is self:
            _streaming = None
        if self.proc is not None:
            self.conn.close()
            if not self.sent:  # it waits for items on a pipe whose other end it inherited itself: no EOF comes
                self.proc.kill()
            if self.answered:  # it is exiting: reaped without a wait (multiprocessing's next start, or at exit)
                return
            self.proc.join(timeout=2)
            if self.proc.is_alive():
                self.proc.kill()
