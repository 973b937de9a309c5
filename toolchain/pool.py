"""The compile worker pool: forked worker processes, which are also Prism's parallelism.

A C++ abort inside glslang, SPIRV-Tools, SPIRV-Cross or naga kills only the worker that ran it;
the job is reported as "internal error in <library> while compiling <file>" and a fresh worker
takes the remaining jobs."""
from __future__ import annotations

import multiprocessing as mp
import os
import traceback
from dataclasses import dataclass
from multiprocessing.connection import wait
from typing import Any, Callable, Iterable, Iterator


@dataclass
class JobResult:
    key: Any
    status: str  # ok | error (a PrismError) | crash | internal
    value: Any = None  # the function's result, or the PrismError, or a message


def _worker(conn, crumb, fn: Callable) -> None:
    import faulthandler

    faulthandler.disable()  # a crash is reported by the parent (with the library), not as a dump
    from . import _native_loader
    from .errors import PrismError

    def breadcrumb(library: str) -> None:
        crumb.value = library.encode()[:63]

    _native_loader.breadcrumb = breadcrumb
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        key, args = item
        crumb.value = b""
        try:
            conn.send(JobResult(key, "ok", fn(*args)))
        except PrismError as exc:
            conn.send(JobResult(key, "error", exc))
        except Exception as exc:  # noqa: BLE001
            conn.send(JobResult(key, "internal", f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"))


class _Worker:
    def __init__(self, ctx, fn):
        self.conn, child = ctx.Pipe()
        self.crumb = ctx.Array("c", 64)
        self.proc = ctx.Process(target=_worker, args=(child, self.crumb, fn), daemon=True)
        self.proc.start()
        child.close()
        self.job: tuple | None = None


def default_jobs() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)


def run_jobs(fn: Callable, jobs: Iterable[tuple[Any, tuple]], workers: int | None = None,
             describe: Callable[[Any], str] = str) -> Iterator[JobResult]:
    """Run `fn(*args)` for each (key, args) in worker processes; yield results as they finish.
    `fn` must be a module-level function. A worker that dies yields a `crash` result naming the
    library it was in (`describe(key)` names the file)."""
    pending = list(jobs)
    pending.reverse()
    if not pending:
        return
    ctx = mp.get_context("fork")
    n = max(1, min(workers or default_jobs(), len(pending)))
    pool = [_Worker(ctx, fn) for _ in range(n)]

    def feed(w: _Worker) -> None:
        if pending:
            w.job = pending.pop()
            w.conn.send(w.job)
        else:
            w.job = None

    try:
        for w in pool:
            feed(w)
        while any(w.job is not None for w in pool):
            busy = [w for w in pool if w.job is not None]
            ready = wait([w.conn for w in busy] + [w.proc.sentinel for w in busy])
            for w in list(busy):
                if w.conn in ready or w.conn.poll():
                    try:
                        result = w.conn.recv()
                    except EOFError:
                        result = None
                    if result is not None:
                        yield result
                        feed(w)
                        continue
                if w.proc.sentinel in ready:
                    w.proc.join(timeout=1)
                    library = w.crumb.value.decode() or "prism"
                    key = w.job[0]
                    code = w.proc.exitcode
                    yield JobResult(key, "crash", f"internal error in {library} while compiling {describe(key)} "
                                                  f"(worker exited with {code})")
                    idx = pool.index(w)
                    pool[idx] = _Worker(ctx, fn)
                    feed(pool[idx])
    finally:
        for w in pool:
            try:
                w.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        for w in pool:
            w.proc.join(timeout=2)
            if w.proc.is_alive():
                w.proc.kill()
