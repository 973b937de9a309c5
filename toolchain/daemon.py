"""The warm compile server behind one-shot `prism compile` calls.

A cold `prism compile` pays for the interpreter, Prism's imports and, above all, glslang building its
built-in symbol tables (Vulkan GLSL 450 for the hub, GL 450/330 and ES 300 for the output re-parse):
~0.3 s for the cube, of which the compile itself is ~15 ms. So after a cold compile, `prism compile`
leaves a server behind (like a build daemon): it has loaded the native core and warmed every table,
and serves later calls over a per-user Unix socket. Each request is compiled in a FORK of the warm
server (a C++ abort kills only that fork and is reported as "internal error in <library>"), with the
client's working directory and umask; the answer is the same summary or located diagnostics as a local
compile.

- The socket name is keyed on the content of Prism's own files (toolchain/*.py, the native library, the
  target profiles) and the interpreter, so a changed checkout never talks to an old server.
- The socket's directory must be the user's own, mode 0700 (else no server is used or started); the
  server answers only peers of its own uid, and the client talks only to a server of its own uid.
- Requests are served concurrently, each in its fork, at most `MAX_ACTIVE` at once (more wait in the
  listen backlog); each library call has the pool's time budget and each request `REQUEST_SECONDS`.
  A fork always exits: it never returns into the server's loop.
- Anything unexpected in an answer (or no answer in time) makes the client compile locally.
- The server exits after PRISM_DAEMON_IDLE seconds without a request (default 900).
- PRISM_NO_DAEMON=1 (or `prism compile --no-daemon`) compiles locally and starts nothing.
This module is imported by the client on every call: keep its imports light.
"""
from __future__ import annotations

import hashlib
import json
import os
import socket
import stat
import struct
import sys
import tempfile
import time
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
IDLE_ENV, OFF_ENV = "PRISM_DAEMON_IDLE", "PRISM_NO_DAEMON"
REQUEST_SECONDS = float(os.environ.get("PRISM_DAEMON_TIMEOUT", "120"))
MAX_ACTIVE = 8
READ_SECONDS = 5.0  # for a client to send its request
_MAX_REQUEST = 1 << 20
_DIAGNOSTIC_FIELDS = {"file": str, "line": int, "col": int, "message": str, "severity": str}


def enabled() -> bool:
    return os.environ.get(OFF_ENV, "") in ("", "0")


def current_umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def _runtime_root() -> Path:
    return Path(os.environ.get("XDG_RUNTIME_DIR") or tempfile.gettempdir())


def _dir_is_safe(d: Path) -> bool:
    """The socket directory is a real directory of this user, closed to everyone else."""
    try:
        st = os.lstat(d)
    except OSError:
        return False
    return stat.S_ISDIR(st.st_mode) and st.st_uid == os.getuid() and not st.st_mode & 0o077


def _user_dir() -> Path:
    return _runtime_root() / f"prism-{os.getuid()}"


def socket_path() -> Path:
    """Per user, per Prism build: a changed byte in a file of the package gives a new name
    (`toolchain.identity`: file contents, the native library by inode and ctime)."""
    from .identity import toolchain_identity

    h = hashlib.sha256(sys.executable.encode())
    h.update(toolchain_identity("cli").encode())
    name = f"compile-{h.hexdigest()[:20]}.sock"
    path = _user_dir() / name
    if len(str(path)) > 100:  # AF_UNIX paths are limited to ~107 bytes
        path = Path(tempfile.gettempdir()) / f"prism-{os.getuid()}" / name
    return path


def _peer_uid(sock: socket.socket) -> int | None:
    try:
        creds = sock.getsockopt(socket.SOL_SOCKET, socket.SO_PEERCRED, struct.calcsize("3i"))
        return struct.unpack("3i", creds)[1]
    except (OSError, AttributeError):
        return None


def _recv_all(sock: socket.socket, limit: int | None = None) -> bytes:
    chunks, total = [], 0
    while True:
        b = sock.recv(65536)
        if not b:
            return b"".join(chunks)
        total += len(b)
        if limit is not None and total > limit:
            raise OSError("message too large")
        chunks.append(b)


# ---- client ---------------------------------------------------------------------------------------

def valid_answer(answer) -> dict | None:
    """The answer if it has exactly the shape a server sends, else None (compile locally)."""
    if not isinstance(answer, dict):
        return None
    status = answer.get("status")
    if status == "ok" and set(answer) == {"status", "summary"} and isinstance(answer["summary"], str):
        return answer
    if status == "error" and set(answer) == {"status", "diagnostics"} and isinstance(answer["diagnostics"], list):
        for d in answer["diagnostics"]:
            if not isinstance(d, dict) or set(d) != set(_DIAGNOSTIC_FIELDS) or \
                    not all(type(d[k]) is t for k, t in _DIAGNOSTIC_FIELDS.items()) or \
                    d["severity"] not in ("error", "warning", "note"):
                return None
        return answer if any(d["severity"] == "error" for d in answer["diagnostics"]) else None
    if status in ("crash", "internal") and set(answer) <= {"status", "message", "where"} and \
            isinstance(answer.get("message"), str):
        where = answer.get("where")
        if where is not None and not (isinstance(where, list) and len(where) == 3 and isinstance(where[0], str)
                                      and type(where[1]) is int and type(where[2]) is int):
            return None
        return answer
    return None


def request_compile(request: dict) -> dict | None:
    """Send a compile request to a running server; None when there is none, or when it is not this
    user's, or answers nothing usable in time (then the caller compiles locally)."""
    path = socket_path()
    if not _dir_is_safe(path.parent):
        return None
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.settimeout(2.0)
    try:
        s.connect(str(path))
    except OSError:
        s.close()
        return None
    try:
        if _peer_uid(s) != os.getuid():
            return None
        s.sendall(json.dumps(request).encode())
        s.shutdown(socket.SHUT_WR)
        s.settimeout(REQUEST_SECONDS + 10)
        data = _recv_all(s, 64 << 20)
        answer = json.loads(data) if data else None
    except (OSError, ValueError, UnicodeDecodeError):
        return None
    finally:
        s.close()
    return valid_answer(answer)


def spawn() -> None:
    """Start a server in the background (its own session; output discarded)."""
    import subprocess

    if not _ensure_user_dir():
        return
    env = dict(os.environ)
    env["PYTHONPATH"] = str(PACKAGE.parent) + os.pathsep + env.get("PYTHONPATH", "")
    subprocess.Popen([sys.executable, "-m", "toolchain.daemon"], env=env, start_new_session=True,
                     stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                     cwd="/")


def _ensure_user_dir() -> bool:
    """Create the per-user directory 0700; True when it exists and is safe (ours, closed to others)."""
    d = _user_dir()
    try:
        d.parent.mkdir(parents=True, exist_ok=True)
        os.mkdir(d, 0o700)
    except FileExistsError:
        pass
    except OSError:
        return False
    return _dir_is_safe(d)


# ---- server ---------------------------------------------------------------------------------------

_WARM_SOURCE = """@vs vs
layout(binding=0) uniform vs_params { mat4 mvp; };
in vec4 position;
in vec2 uv0;
out vec2 uv;
void main() { gl_Position = mvp * position; uv = uv0; }
@end
@fs fs
layout(binding=0) uniform texture2D tex;
layout(binding=0) uniform sampler smp;
in vec2 uv;
out vec4 frag;
void main() { frag = texture(sampler2D(tex, smp), uv); }
@end
@program warm vs fs
"""


def _warm() -> None:
    """Load everything a compile touches and build every glslang table a compile needs: the tables
    one by one, then one whole compile of a small program to every default target (what a request's
    fork would otherwise import and set up again each time: descriptors, the MSL check, writing)."""
    from . import compiler, pipeline  # noqa: F401
    from . import targets as targets_mod
    from ._native_loader import warm_glslang
    from .back import emitter, spirv_cross_glsl

    warm_glslang(450, vulkan=True)
    warm_glslang(hlsl=True)  # the HLSL targets re-parse their output: else every request's fork builds it
    for t in targets_mod.all_targets().values():
        emitter(t.emitter)
        if t.emitter == "spirv_cross_glsl":
            warm_glslang(*spirv_cross_glsl.dialect(t))
    from .build_one import compile_to_dir
    from .options import CompileOptions

    with tempfile.TemporaryDirectory(prefix="prism-warm-") as tmp:
        src = Path(tmp) / "warm.glsl"
        src.write_text(_WARM_SOURCE)
        try:
            compile_to_dir([str(src)], str(Path(tmp) / "out"), CompileOptions())
        except Exception:  # noqa: BLE001 - only a warm-up: a request reports its own failures
            pass


def _handle(request: dict) -> dict:
    """Compile one request (in the forked child)."""
    from .build_one import compile_to_dir, compile_to_file
    from .options import CompileOptions
    from .errors import PrismError

    if not isinstance(request, dict) or not isinstance(request.get("sources"), list) or \
            not all(isinstance(s, str) for s in request["sources"]) or not isinstance(request.get("out"), str) or \
            not isinstance(request.get("cwd"), str) or not isinstance(request.get("options"), dict):
        return {"status": "internal", "message": "malformed compile request"}
    if isinstance(request.get("umask"), int):
        os.umask(request["umask"] & 0o777)
    os.chdir(request["cwd"])
    try:
        cache = request.get("cache")  # the client's result cache: (directory, input key)
        ok = isinstance(cache, list) and len(cache) == 2 and all(isinstance(c, str) for c in cache) \
            and os.path.isabs(cache[0]) and cache[1].isalnum()
        if request.get("single_file"):
            summary = compile_to_file(request["sources"], request["out"], CompileOptions(**request["options"]),
                                      depfile=request.get("depfile"))
        else:
            summary = compile_to_dir(request["sources"], request["out"], CompileOptions(**request["options"]),
                                     depfile=request.get("depfile"), codegen=request.get("codegen"),
                                     cache=tuple(cache) if ok else None)
        return {"status": "ok", "summary": summary}
    except PrismError as exc:
        return {"status": "error", "diagnostics": [d.as_dict() for d in exc.diagnostics]}


def _child(conn: socket.socket, done_w: int, crumb, server: int) -> None:
    """The forked child of one request: read it, compile, answer, and exit — whatever happens."""
    code = 0
    try:
        from . import _native_loader
        from .pool import harden_worker

        harden_worker(server)
        _native_loader.breadcrumb = crumb.enter
        conn.settimeout(READ_SECONDS)
        request = json.loads(_recv_all(conn, _MAX_REQUEST))
        sources = request.get("sources") if isinstance(request, dict) else None
        what = ", ".join(sources) if isinstance(sources, list) and all(isinstance(s, str) for s in sources) \
            else "the request"
        os.write(done_w, b"S" + what.replace("\n", " ").encode("utf-8", "replace")[:400] + b"\n")
        try:
            out = _handle(request)
        except Exception as exc:  # noqa: BLE001
            out = {"status": "internal", "message": f"internal error while compiling {what}: "
                                                    f"{type(exc).__name__}: {str(exc)[:200]}"}
        conn.settimeout(REQUEST_SECONDS)
        conn.sendall(json.dumps(out).encode())
        os.write(done_w, b"D\n")
    except BaseException:  # noqa: BLE001 - the parent answers for a child that could not
        code = 1
    finally:
        os._exit(code)


class _Active:
    def __init__(self, pid: int, conn: socket.socket, done_r: int, slot: int):
        self.pid, self.conn, self.done_r, self.slot = pid, conn, done_r, slot
        self.started = time.monotonic()
        self.what = "the request"
        self.answered = False
        self.buf = b""


def _finish(a: _Active, crumb, message: str | None, where) -> None:
    """Close out a request: answer for the child when it could not (crash or time-out)."""
    if message is not None and not a.answered:
        try:
            a.conn.settimeout(1.0)
            a.conn.sendall(json.dumps({"status": "crash", "message": message,
                                       "where": list(where) if where else None}).encode())
        except OSError:
            pass
    try:
        a.conn.close()
    except OSError:
        pass
    os.close(a.done_r)
    crumb.clear()


def serve() -> None:
    """Bind the socket (unless a server already answers there) and serve until idle."""
    import multiprocessing as mp
    import select

    from .pool import LIBRARY_SECONDS, Crumb, crash_report, timeout_report

    import fcntl

    if not _ensure_user_dir():
        return
    path = socket_path()
    lock = os.open(path.with_suffix(".lock"), os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o600)
    try:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)  # one server per socket name, even when spawned twice
    except OSError:
        os.close(lock)
        return
    probe = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        probe.connect(str(path))
        return  # another server is alive
    except OSError:
        pass
    finally:
        probe.close()
    _warm()
    ctx = mp.get_context("fork")
    crumbs = [Crumb(ctx) for _ in range(MAX_ACTIVE)]
    tmp = path.with_name(f"{path.name}.{os.getpid()}")
    srv = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    srv.bind(str(tmp))
    os.replace(tmp, path)  # atomic: a racing server's socket is replaced, never half-bound
    mine = path.stat().st_ino
    srv.listen(16)
    idle = float(os.environ.get(IDLE_ENV, "900"))
    me = os.getpid()
    active: dict[int, _Active] = {}  # by done_r
    last = time.monotonic()
    try:
        while True:
            now = time.monotonic()
            waits = [idle - (now - last)] if not active else []
            for a in active.values():
                waits.append(a.started + REQUEST_SECONDS - now)
                c = crumbs[a.slot].read()
                if c and c[4]:
                    waits.append(c[4] + LIBRARY_SECONDS - now)
            timeout = min([max(0.0, w) + 0.02 for w in waits] + ([0.5] if active else []))
            rlist = list(active) + ([srv] if len(active) < MAX_ACTIVE else [])
            ready, _, _ = select.select(rlist, [], [], timeout)
            if not ready and not active and time.monotonic() - last >= idle:
                return
            for r in ready:
                if r is srv:
                    try:
                        conn, _ = srv.accept()
                    except OSError:
                        continue
                    last = time.monotonic()
                    if _peer_uid(conn) != os.getuid():
                        conn.close()
                        continue
                    slot = next(i for i in range(MAX_ACTIVE) if i not in {a.slot for a in active.values()})
                    crumbs[slot].clear()
                    done_r, done_w = os.pipe()
                    pid = os.fork()
                    if pid == 0:
                        srv.close()
                        os.close(lock)
                        os.close(done_r)
                        for other in active.values():  # else another client's EOF waits for this fork
                            other.conn.close()
                            os.close(other.done_r)
                        _child(conn, done_w, crumbs[slot], me)  # never returns
                    os.close(done_w)
                    active[done_r] = _Active(pid, conn, done_r, slot)
                    continue
                a = active[r]
                chunk = os.read(r, 4096)
                a.buf += chunk
                for line in a.buf.split(b"\n")[:-1]:
                    if line[:1] == b"S":
                        a.what = line[1:].decode("utf-8", "replace")
                    elif line[:1] == b"D":
                        a.answered = True
                a.buf = a.buf.rsplit(b"\n", 1)[-1]
                if not chunk:  # the child exited
                    _, status = os.waitpid(a.pid, 0)
                    code = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
                    msg, where = crash_report(crumbs[a.slot].read(), a.what, code)
                    _finish(a, crumbs[a.slot], msg, where)
                    del active[r]
                    last = time.monotonic()
            now = time.monotonic()
            for r, a in list(active.items()):
                c = crumbs[a.slot].read()
                over_call = bool(c and c[4] and now - c[4] > LIBRARY_SECONDS)
                if over_call or now - a.started > REQUEST_SECONDS:
                    try:
                        os.kill(a.pid, 9)
                    except ProcessLookupError:
                        pass
                    os.waitpid(a.pid, 0)
                    if over_call:
                        msg, where = timeout_report(c, a.what)
                    else:
                        msg, where = f"compiling {a.what} exceeded {REQUEST_SECONDS:g} s (Prism's time budget " \
                                     f"per request)", None
                    _finish(a, crumbs[a.slot], msg, where)
                    del active[r]
    finally:
        if os.getpid() == me:
            srv.close()
            try:
                if path.stat().st_ino == mine:  # not a newer server's socket
                    path.unlink()
            except OSError:
                pass


if __name__ == "__main__":
    serve()
