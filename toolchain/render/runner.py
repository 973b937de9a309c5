"""Run renderer requests in separate, long-lived processes: a crashing or hanging driver can't take
Prism down, and a renderer's start-up is paid once per run, not once per scene.

    RendererProcess(name).request(request, timeout) -> dict     # one worker, fed request after request
    RendererPool().run(name, request, timeout) -> dict           # a run's workers, reused across scenes
    run_renderer(name, request, timeout) -> dict                 # one request in a fresh process

A worker is `python -m toolchain.render.worker NAME` in its own process group (session): requests go
to its stdin and results come back on its stdout, one JSON line each. Images travel as file paths the
worker writes (into `request["out"]` / `request["out_dir"]`). Every result has `status`:

- "ok"          — the backend's result, merged in (e.g. `device`, `image`)
- "unavailable" — no such renderer, or its library/device is missing (`message` says what to install)
- "not-rendered" — the renderer cannot draw this request, a limit of its own (`message`: "not rendered: why")
- "error"       — the backend raised a Python exception (`message`, `traceback`)
- "crash"       — the process died: a signal (SIGSEGV, SIGABRT…, `signal` set) or an exit without a
                  result; `message` names it and `stderr_tail` holds the last lines of its stderr
- "timeout"     — it ran past `timeout` seconds; the whole process group was killed

plus `returncode` (None while the process lives on), `wall_ms` (this request, from sending it; the
first request of a process also waits for its start) and `process` (`pid`, `request` index,
`start_ms`: spawn to ready, see worker.py). After a crash or a timeout the process is gone and the
next request starts a fresh one, so a failure costs only the request that met it. A worker's stderr
is drained continuously (a chatty driver cannot fill the pipe and stall it); failures carry the tail
written during their request.

`RendererPool` keeps idle workers per process key (the registry's `process`: the browser renderers
share one Chromium) and lends one to each caller at a time: N threads drawing at once (`--jobs N`)
use at most N processes per renderer. `prestart(name)` starts one ahead, so that a slow set-up
(`prepare()`: the browser launch, wgpu's library load) overlaps the caller's compile.
`backend_paths` (or the env var PRISM_RENDER_BACKENDS_EXTRA) adds directories searched for extra
backend modules `NAME.py`.
"""
from __future__ import annotations

import json
import os
import select
import signal
import subprocess
import sys
import threading
import time
from contextlib import contextmanager
from pathlib import Path

from toolchain.render.registry import EXTRA_ENV
from toolchain.render.worker import SPAWNED_ENV

REPO_ROOT = Path(__file__).resolve().parents[2]
STDERR_TAIL = 4000
_STDERR_KEEP = 64 * 1024


def _signal_name(num: int) -> str:
    try:
        return signal.Signals(num).name
    except ValueError:
        return f"signal {num}"


class _StderrTail:
    """Drains a worker's stderr in a thread, keeping the last 64 KiB; `mark()` / `since(mark)` give
    what was written during one request."""

    def __init__(self, pipe):
        self.buf = bytearray()
        self.total = 0
        self.lock = threading.Lock()
        self.thread = threading.Thread(target=self._drain, args=(pipe,), daemon=True)
        self.thread.start()

    def _drain(self, pipe) -> None:
        try:
            while True:
                chunk = pipe.read1(65536) if hasattr(pipe, "read1") else pipe.read(65536)
                if not chunk:
                    break
                with self.lock:
                    self.buf += chunk
                    self.total += len(chunk)
                    if len(self.buf) > _STDERR_KEEP:
                        del self.buf[:len(self.buf) - _STDERR_KEEP]
        except (OSError, ValueError):
            pass

    def mark(self) -> int:
        with self.lock:
            return self.total

    def since(self, mark: int, n: int = STDERR_TAIL, wait: float = 0.0) -> str:
        if wait:
            self.thread.join(wait)  # after a kill: let the last bytes arrive
        with self.lock:
            new = min(self.total - mark, len(self.buf))
            data = bytes(self.buf[len(self.buf) - new:]) if new > 0 else b""
        return data.decode("utf-8", errors="replace")[-n:]


def _env(backend_paths: list[str] | None, env: dict | None) -> dict:
    e = dict(os.environ if env is None else env)
    e["PYTHONPATH"] = os.pathsep.join([str(REPO_ROOT)] + ([e["PYTHONPATH"]] if e.get("PYTHONPATH") else []))
    if backend_paths:
        e[EXTRA_ENV] = os.pathsep.join([str(p) for p in backend_paths] + ([e[EXTRA_ENV]] if e.get(EXTRA_ENV) else []))
    e.setdefault("PYTHONFAULTHANDLER", "1")  # a Python-level stack on SIGSEGV/SIGABRT in stderr_tail
    return e


class RendererProcess:
    """One long-lived worker for renderer `name` (started on the first request, or by `start()`):
    `request(req, timeout)` sends one request and returns its result; after a crash or a timeout the
    process is gone and the next request starts a fresh one. `close()` ends it (end of input: the
    worker exits cleanly, a browser closes), then its process group."""

    def __init__(self, name: str, *, backend_paths: list[str] | None = None, env: dict | None = None):
        self.name = name
        self.env = _env(backend_paths, env)
        self.proc: subprocess.Popen | None = None
        self.starts = 0          # processes started so far
        self._out = b""
        self._err: _StderrTail | None = None
        self._error = ""

    @property
    def alive(self) -> bool:
        return self.proc is not None and self.proc.poll() is None

    def start(self) -> None:
        """Start the worker now (it runs the backend's prepare() while the caller does other work)."""
        if self.alive:
            return
        self._reap()
        from ..lifeline import PARENT_ENV

        env = dict(self.env, **{SPAWNED_ENV: repr(time.monotonic()), PARENT_ENV: str(os.getpid())})
        try:
            # -P: not the working directory's `toolchain/` (say, another checkout's), this process's
            self.proc = subprocess.Popen([sys.executable, "-P", "-m", "toolchain.render.worker", self.name],
                                         stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                         env=env, start_new_session=True)
        except OSError as ex:
            self.proc, self._error = None, str(ex)
            return
        self.starts += 1
        self._out = b""
        self._err = _StderrTail(self.proc.stderr)

    def request(self, request: dict, timeout: float) -> dict:
        t0 = time.perf_counter()
        name = self.name
        self.start()
        proc = self.proc
        if proc is None:
            return {"status": "crash", "renderer": name, "message": f"cannot start the worker: {self._error}",
                    "returncode": None, "wall_ms": 0.0, "stderr_tail": ""}
        mark = self._err.mark()
        try:
            proc.stdin.write(json.dumps(request).encode() + b"\n")
            proc.stdin.flush()
        except (BrokenPipeError, OSError):
            pass  # it died: reading finds the end of its output
        line, timed_out = self._read_line(proc, t0 + timeout)
        base = {"renderer": name, "returncode": None, "wall_ms": _ms(t0)}
        if timed_out:
            _kill_group(proc)
            self._reap()
            return {**base, "status": "timeout", "returncode": proc.returncode,
                    "message": f"renderer {name} timed out after {timeout:g} s (process group killed)",
                    "stderr_tail": self._err.since(mark, wait=2.0)}
        result = _parse(line) if line is not None else None
        if result is not None:
            return {**base, **result}
        # no result: the process died (or wrote garbage) — it is not used again
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        _kill_group(proc)
        rc = proc.returncode
        self._reap()
        base["returncode"] = rc
        tail = self._err.since(mark, wait=2.0)
        if rc is not None and rc < 0:
            sig = _signal_name(-rc)
            return {**base, "status": "crash", "signal": sig, "message": f"renderer {name} crashed with {sig}",
                    "stderr_tail": tail}
        return {**base, "status": "crash", "message": f"renderer {name} exited with code {rc} without a result",
                "stderr_tail": tail}

    def _read_line(self, proc: subprocess.Popen, deadline: float) -> tuple[bytes | None, bool]:
        """(one line of output, timed out); (None, False) at the end of its output."""
        fd = proc.stdout.fileno()
        while b"\n" not in self._out:
            left = deadline - time.perf_counter()
            if left <= 0:
                return None, True
            ready, _, _ = select.select([fd], [], [], left)
            if not ready:
                continue
            chunk = os.read(fd, 1 << 20)
            if not chunk:
                return None, False
            self._out += chunk
        line, _, self._out = self._out.partition(b"\n")
        return line, False

    def close(self, timeout: float = 60.0) -> None:
        """End of input: the worker finishes its request loop and exits; its group is killed after
        `timeout` seconds (or at once if it is already gone)."""
        proc = self.proc
        if proc is None:
            return
        try:
            proc.stdin.close()
        except OSError:
            pass
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            pass
        _kill_group(proc)  # a worker may leave children behind in its group: not past its run
        self._reap()

    def _reap(self) -> None:
        proc, self.proc = self.proc, None
        if proc is None:
            return
        for f in (proc.stdin, proc.stdout):
            try:
                f.close()
            except OSError:
                pass


class RendererPool:
    """The worker processes of one run (a `prism validate`, a `prism matrix`): idle ones are kept per
    process key and lent to one caller at a time, so N concurrent callers use at most N processes per
    renderer, each fed scene after scene. `close()` (or leaving the `with` block) ends them all."""

    def __init__(self, *, backend_paths: list[str] | None = None, env: dict | None = None):
        self.backend_paths, self.env = backend_paths, env
        self._idle: dict[str, list[RendererProcess]] = {}
        self._all: list[RendererProcess] = []
        self._lock = threading.Lock()

    @staticmethod
    def key(name: str) -> str:
        from toolchain.render import registry

        info = registry.renderers().get(name.replace("_", "-"))
        return info.process if info else name

    def prestart(self, name: str) -> None:
        """Start an idle worker for `name` now (its prepare() overlaps the caller's work)."""
        p = self._new(name)
        p.start()
        with self._lock:
            self._idle.setdefault(self.key(name), []).append(p)

    def _new(self, name: str) -> RendererProcess:
        p = RendererProcess(name, backend_paths=self.backend_paths, env=self.env)
        with self._lock:
            self._all.append(p)
        return p

    @contextmanager
    def process(self, name: str):
        """Borrow a worker for `name` (an idle one of its process key, else a new one)."""
        k = self.key(name)
        with self._lock:
            idle = self._idle.setdefault(k, [])
            p = idle.pop() if idle else None
        p = p or self._new(name)
        try:
            yield p
        finally:
            with self._lock:
                self._idle[k].append(p)

    def run(self, name: str, request: dict, timeout: float) -> dict:
        """One request to renderer `name` on a borrowed worker (the request names its renderer, for
        workers shared by several)."""
        with self.process(name) as p:
            return p.request({**request, "renderer": request.get("renderer") or name}, timeout)

    @property
    def starts(self) -> dict[str, int]:
        """Processes started so far per process key."""
        out: dict[str, int] = {}
        for p in self._all:
            k = self.key(p.name)
            out[k] = out.get(k, 0) + p.starts
        return out

    def close(self) -> None:
        """End every worker, at once (browsers close, profiles are removed as the workers exit)."""
        procs = list(self._all)
        threads = [threading.Thread(target=p.close, daemon=True) for p in procs]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    def __enter__(self) -> "RendererPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def run_renderer(name: str, request: dict, timeout: float = 60.0, *, backend_paths: list[str] | None = None,
                 env: dict | None = None) -> dict:
    """One request in a fresh worker process, which then exits (a result that was complete when the
    process then died, e.g. in a driver's atexit, gets `exit_signal`)."""
    p = RendererProcess(name, backend_paths=backend_paths, env=env)
    res = p.request(request, timeout)
    proc = p.proc
    p.close()
    if proc is not None and proc.returncode is not None:
        res["returncode"] = proc.returncode
        if proc.returncode < 0:
            res["exit_signal"] = _signal_name(-proc.returncode)
            res["stderr_tail"] = p._err.since(0, wait=2.0) if p._err else ""
    return res


def _parse(out: bytes) -> dict | None:
    line = (out or b"").decode("utf-8", errors="replace").strip()
    if line.startswith("{"):
        try:
            r = json.loads(line)
        except ValueError:
            return None
        if isinstance(r, dict) and "status" in r:
            return r
    return None


def _kill_group(proc: subprocess.Popen, quiet: bool = False) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    if not quiet:
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass


def _ms(t0: float) -> float:
    return round((time.perf_counter() - t0) * 1000.0, 3)
