"""The compile worker pool: forked worker processes, which are also Prism's parallelism.

A C++ abort inside glslang, SPIRV-Tools, SPIRV-Cross or naga kills only the worker that ran it;
the job is reported as "internal error in <library> while compiling <file>" and a fresh worker
takes the remaining jobs. Each library call has a budget: `LIBRARY_SECONDS` of wall time (the parent
kills a worker whose call runs longer: "glslang exceeded 30 s on a.glsl (vertex stage of program 'p')")
and `MEMORY_MB` of address space (RLIMIT_AS in the worker). Workers die with their parent
(PR_SET_PDEATHSIG) and do not hold its stdout, so `prism build | cat` ends when `prism build` does."""
from __future__ import annotations

import os
import time
TYPE_CHECKING = False  # (not typing's: the pool is imported before every one-shot compile's worker forks)

from .forked import Child, channel, wait

if TYPE_CHECKING:
    from typing import Any, Callable, Iterable, Iterator

LIBRARY_SECONDS = float(os.environ.get("PRISM_LIBRARY_TIMEOUT", "30"))
MEMORY_MB = int(os.environ.get("PRISM_WORKER_MEMORY_MB", "4096"))
_PR_SET_PDEATHSIG = 1
_POLL_SECONDS = 0.5


class JobResult:
    """One job's outcome. (A plain class: the pool is on the path of every one-shot `prism compile`
    before its worker forks, and dataclasses would bring `inspect` and its imports there.)"""

    __slots__ = ("key", "status", "value", "where")

    def __init__(self, key: Any, status: str, value: Any = None, where: tuple[str, int, int] | None = None):
        self.key = key
        self.status = status  # ok | error (a PrismError) | crash | internal
        self.value = value  # the function's result, or the PrismError, or a message
        self.where = where  # for a crash: the place in the source, when known

    def __repr__(self) -> str:
        return f"JobResult(key={self.key!r}, status={self.status!r}, value={self.value!r}, where={self.where!r})"

    def __eq__(self, other) -> bool:
        if type(other) is not JobResult:
            return NotImplemented
        return (self.key, self.status, self.value, self.where) == (other.key, other.status, other.value, other.where)

    __hash__ = None  # type: ignore[assignment] - compared by value


class Crumb:
    """Shared memory through which a worker tells its parent which library call it is in, where in
    the source, and since when (`enter`, `leave` in the worker; `read` in the parent). An anonymous
    shared mapping made before the fork (no ctypes, no multiprocessing.sharedctypes): a NUL-ended record."""

    SIZE = 1024

    def __init__(self, ctx=None):  # (`ctx`: unused, kept for callers that pass a multiprocessing context)
        import mmap

        self.buf = mmap.mmap(-1, self.SIZE)  # MAP_SHARED | MAP_ANONYMOUS: the forked worker writes, the parent reads

    def enter(self, library: str, where: tuple[str, int, str], running: bool = True) -> None:
        """Record a call into `library` (`running`: it starts now; False: it returned, the name stays
        so that a crash right after it still names the library)."""
        file, line, desc = where
        t0 = repr(time.monotonic()) if running else "0"
        data = "\x1f".join([library, file, str(line), desc, t0]).encode()
        if len(data) >= self.SIZE:
            data = "\x1f".join([library, "", "0", "", t0]).encode()[:self.SIZE - 1]
        self.buf[:len(data) + 1] = data + b"\0"

    def clear(self) -> None:
        self.buf[:1] = b"\0"

    def read(self) -> tuple[str, str, int, str, float] | None:
        """(library, file, line, description, start time) of the call in progress, or None."""
        raw = self.buf[:self.SIZE]
        end = raw.find(b"\0")
        parts = (raw if end < 0 else raw[:end]).decode("utf-8", "replace").split("\x1f")
        if len(parts) != 5 or not parts[0]:
            return None
        try:
            return parts[0], parts[1], int(parts[2]), parts[3], float(parts[4])
        except ValueError:
            return None


def exit_text(code: int | None) -> str:
    """How a worker ended, in words ("killed by SIGSEGV", "exited with 1")."""
    if code is None:
        return "did not exit"
    if code < 0:
        import signal

        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        extra = f"; the memory budget is {MEMORY_MB} MiB" if -code == signal.SIGABRT else ""
        return f"killed by {name}{extra}"
    return f"exited with {code}"


def crash_report(crumb: tuple | None, what: str, code: int | None) -> tuple[str, tuple[str, int, int] | None]:
    """(message, where) for a worker that died while compiling `what`."""
    library = crumb[0] if crumb else "prism"
    detail = f" ({crumb[3]})" if crumb and crumb[3] else ""
    where = (crumb[1], crumb[2], 1) if crumb and crumb[1] else None
    return f"internal error in {library} while compiling {what}{detail}: the worker was {exit_text(code)}", where


def timeout_report(crumb: tuple, what: str) -> tuple[str, tuple[str, int, int] | None]:
    library, file, line, desc, _ = crumb
    detail = f" ({desc})" if desc else ""
    return (f"{library} exceeded {LIBRARY_SECONDS:g} s on {what}{detail} (Prism's time budget per library call)",
            (file, line, 1) if file else None)


def harden_worker(parent: int) -> None:
    """In a freshly forked worker: die with `parent`, let go of its stdout, cap the address space."""
    import signal

    try:  # the native core (which a worker loads anyway), else ctypes (~4 ms more)
        from . import _native

        _native.set_parent_death_signal(int(signal.SIGKILL))
    except (ImportError, AttributeError):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):
            pass
    if os.getppid() != parent:  # the parent died before prctl took effect
        os._exit(1)
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.close(null)
    except OSError:
        pass
    try:
        import resource

        limit = MEMORY_MB << 20
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        if hard == resource.RLIM_INFINITY or hard > limit:
            resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    except (ImportError, ValueError, OSError):
        pass


def _worker(conn, crumb: Crumb, fn: Callable, parent: int, head_start: Callable[[], None] | None = None) -> None:
    import faulthandler

    harden_worker(parent)
    faulthandler.disable()  # a crash is reported by the parent (with the library), not as a dump
    from . import _native_loader
    from .errors import PrismError

    _native_loader.breadcrumb = crumb.enter
    if head_start is not None:
        try:
            head_start()
        except Exception:  # noqa: BLE001 - only a head start: the job itself reports any failure
            pass
    while True:
        try:
            item = conn.recv()
        except EOFError:
            return
        if item is None:
            return
        key, args = item
        crumb.clear()
        _native_loader.at()
        try:
            conn.send(JobResult(key, "ok", fn(*args)))
        except PrismError as exc:
            conn.send(JobResult(key, "error", exc))
        except Exception as exc:  # noqa: BLE001
            import traceback

            conn.send(JobResult(key, "internal", f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"))


class _Worker:
    def __init__(self, fn, head_start: Callable[[], None] | None = None):
        self.conn, child = channel()
        self.crumb = Crumb()
        self.proc = Child(_worker, (child, self.crumb, fn, os.getpid(), head_start))
        child.close()
        self.job: tuple | None = None

    def stop(self) -> None:
        """Tell a worker no job is coming (it exits); harmless once it has exited."""
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass


def start_worker(fn: Callable, head_start: Callable[[], None] | None = None) -> _Worker:
    """A worker for `run_jobs(fn, …, started=[worker])`, forked now: it runs `head_start()` (imports, a
    native table built ahead) while this process prepares the job. `stop()` it if no job comes."""
    return _Worker(fn, head_start)


def default_jobs() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1)


def run_jobs(fn: Callable, jobs: Iterable[tuple[Any, tuple]], workers: int | None = None,
             describe: Callable[[Any], str] = str, started: Iterable[_Worker] = ()) -> Iterator[JobResult]:
    """Run `fn(*args)` for each (key, args) in worker processes; yield results as they finish.
    `fn` must be a module-level function. A worker that dies, or whose library call runs past
    LIBRARY_SECONDS, yields a `crash` result naming the library it was in (`describe(key)` names the
    file; `where` is the stage's place in the source when known). `started`: workers of `fn` forked
    ahead (`start_worker`), used first."""
    pending = list(jobs)
    pending.reverse()
    started = list(started)
    if not pending:
        for w in started:
            w.stop()
        return
    n = max(1, min(workers or default_jobs(), len(pending)))
    pool = started[:n] + [_Worker(fn) for _ in range(n - len(started[:n]))]
    for w in started[n:]:
        w.stop()

    def feed(w: _Worker) -> None:
        if pending:
            w.job = pending.pop()
            w.conn.send(w.job)
        else:
            w.job = None
        if not pending:  # no job is left for it: it exits once it has answered (its exit overlaps what follows)
            try:
                w.conn.send(None)
            except (BrokenPipeError, OSError):
                pass

    def replace(w: _Worker) -> None:
        idx = pool.index(w)
        pool[idx] = _Worker(fn)
        feed(pool[idx])

    try:
        for w in pool:
            feed(w)
        while any(w.job is not None for w in pool):
            busy = [w for w in pool if w.job is not None]
            now = time.monotonic()
            crumbs = {id(w): w.crumb.read() for w in busy}
            due = [c[4] + LIBRARY_SECONDS - now for c in crumbs.values() if c and c[4]]
            timeout = min([max(0.0, d) + 0.05 for d in due] + [_POLL_SECONDS])  # a call may start any time
            ready = wait([w.conn for w in busy] + [w.proc.sentinel for w in busy], timeout=timeout)
            for w in list(busy):
                if w.conn in ready or w.conn.poll():
                    try:
                        result = w.conn.recv()
                    except (EOFError, OSError):  # a dead worker: EOF, or a reset when it died with our stop unread
                        result = None
                    if result is not None:
                        yield result
                        feed(w)
                        continue
                if w.proc.sentinel in ready:
                    w.proc.join(timeout=1)
                    msg, where = crash_report(w.crumb.read() or crumbs.get(id(w)), describe(w.job[0]),
                                              w.proc.exitcode)
                    yield JobResult(w.job[0], "crash", msg, where)
                    replace(w)
                    continue
                c = w.crumb.read()
                if c and c[4] and time.monotonic() - c[4] > LIBRARY_SECONDS:
                    w.proc.kill()
                    w.proc.join(timeout=5)
                    msg, where = timeout_report(c, describe(w.job[0]))
                    yield JobResult(w.job[0], "crash", msg, where)
                    replace(w)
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
