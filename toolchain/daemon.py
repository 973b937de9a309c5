"""The warm compile server behind one-shot `prism compile` calls.

A cold `prism compile` pays for the interpreter, Prism's imports and, above all, glslang building its
built-in symbol tables (Vulkan GLSL 450 for the hub, GL 450/330 and ES 300 for the output re-parse):
~0.3 s for the cube, of which the compile itself is ~30 ms. So after a cold compile, `prism compile`
leaves a server behind (like a build daemon): it has loaded the native core, imported the CLI and warmed
every table, and serves later calls over a per-user Unix socket.

One request form, for both clients (the Python CLI here, the native `prism-compile` in
native/prism-compile/src/server.rs): the client passes its stdin, stdout and stderr (SCM_RIGHTS) and a
JSON request `{"argv": [the arguments after `compile`], "cwd", "umask", "env": {its environment}}`, then
shuts down writing. A FORK of the warm server takes the request (answering `ACCEPTED`, one byte, before
it touches the fds), puts the fds on 0/1/2, takes the client's environment (exactly: `enabled()` is off in
a fork, which never asks or starts a server), working directory and umask, and runs the ordinary CLI,
`toolchain.cli.main(["compile", *argv])` — parsing, the result cache, diagnostics, --errfmt/--color and
exit status are exactly a local compile's — then answers `{"status": "exit", "code": N}`. A C++ abort
kills only that fork; the server answers `{"status": "crash", "message", "where"}` for it (also for a
request over its time budget), which the client reports as a local compile would
(`toolchain.commands.compile.server_failure`).

- The socket name is keyed on the content of Prism's own files (toolchain/*.py, the native library, the
  target profiles) and the interpreter, so a changed checkout never talks to an old server. The native
  client finds it without Python through the address record `native-KEY.json` beside it (`record_path`):
  the socket, the server's pid, its time budget, the environment variables it read at start, and the
  `identity_stats` of the files it runs (trusted only while every stat still matches).
- The socket's directory must be the user's own, mode 0700 (else no server is used or started); the
  server answers only peers of its own uid, and the client talks only to a server of its own uid.
- Requests are served concurrently, each in its fork, at most `MAX_ACTIVE` at once (more wait in the
  listen backlog); each library call has the pool's time budget and each request `REQUEST_SECONDS`.
  A fork always exits: it never returns into the server's loop. The next request's fork is made ahead
  (the spare, forked when the previous request's fork has exited, with its head start `_prefault` when
  no request runs): the fork and its first-touch page faults are off the request's path. The garbage
  collector's generations are frozen before any fork (`gc.freeze`), and each fork parses with the
  parser the server built; answers are one line of JSON.
- A connection waits in the server (not in a fork) until it sends; one that sends nothing within
  `FIRST_BYTE_SECONDS` is dropped, so idle connections never hold a fork or the accepting back.
- A client that gets no `ACCEPTED` (no server, a refused or malformed request) compiles locally: nothing
  was written. After `ACCEPTED` it reports what the server answers; a server that answered nothing (it
  was killed mid-request: its fork dies with it) is `lost`, and the compile is done again locally
  (outputs are written atomically), unless it read standard input.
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

from .native_format import SERVER  # what the native client reads and sends (native_format.json)

PACKAGE = Path(__file__).resolve().parent
IDLE_ENV, OFF_ENV = "PRISM_DAEMON_IDLE", SERVER["off_env"]
REQUEST_SECONDS = float(os.environ.get("PRISM_DAEMON_TIMEOUT", "120"))
MAX_ACTIVE = 8
READ_SECONDS = 5.0  # for a client to send its request
FIRST_BYTE_SECONDS = 1.0  # for a connection's first bytes: one that sends nothing in time is dropped
MAX_PENDING = 64  # connections accepted and not yet sending (they wait in the server, not in a fork)
ACCEPTED = SERVER["accepted"].encode()  # the fork's first byte: it took the request (and the client's fds)
# read once when the server starts: a client whose values differ does not use its address record
RECORD_ENV = ("PRISM_TARGETS_DIR", "PRISM_LIBRARY_TIMEOUT", "PRISM_WORKER_MEMORY_MB", "PRISM_DAEMON_TIMEOUT")
_MAX_REQUEST = 4 << 20
_serving: int | None = None  # in a request's fork: the pipe to the server (see `announce`)
_parser = None  # the server's `prism compile` parser, built once (`_warm`)


def enabled() -> bool:
    """Whether `prism compile` may use (and start) a server: not with PRISM_NO_DAEMON=1, and never in a
    request's fork (which compiles itself: no recursion, no server started from a server)."""
    return _serving is None and os.environ.get(OFF_ENV, "") in ("", "0")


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
    return _runtime_root() / f"{SERVER['user_dir_prefix']}{os.getuid()}"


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


def _line(answer: dict) -> bytes:
    """An answer on the wire: one line of JSON (the client reads up to its newline, not to the
    connection's end, which waits for the fork to exit and the server to close its side)."""
    return json.dumps(answer).encode() + b"\n"


def _recv_line(sock: socket.socket, limit: int) -> bytes:
    """Up to the first newline (without it), or to the end; OSError past `limit` bytes."""
    data = b""
    while b"\n" not in data:
        b = sock.recv(65536)
        if not b:
            return data
        data += b
        if len(data) > limit:
            raise OSError("message too large")
    return data.split(b"\n", 1)[0]


# ---- client ---------------------------------------------------------------------------------------

def valid_answer(answer) -> dict | None:
    """The answer if it has exactly the shape a server sends, else None."""
    if not isinstance(answer, dict):
        return None
    status = answer.get("status")
    if status == "exit" and set(answer) == {"status", "code"} and type(answer["code"]) is int and \
            0 <= answer["code"] <= 255:
        return answer
    if status in ("crash", "internal") and set(answer) <= {"status", "message", "where"} and \
            isinstance(answer.get("message"), str):
        where = answer.get("where")
        if where is not None and not (isinstance(where, list) and len(where) == 3 and isinstance(where[0], str)
                                      and type(where[1]) is int and type(where[2]) is int):
            return None
        return answer
    return None


def parse_answer(data: bytes) -> dict | None:
    """What a client read after `ACCEPTED`, as an answer; None when it is not one (or nothing)."""
    try:
        return valid_answer(json.loads(data)) if data else None
    except (ValueError, UnicodeDecodeError):
        return None


def request(argv: list[str]) -> dict | None:
    """Hand `prism compile ARGV` to a running server, with this process's stdin/stdout/stderr.

    None when no server took it (none runs, not this user's, the request refused): nothing was done,
    compile locally. Else the server's answer (`valid_answer`), or {"status": "lost"} when it took the
    request but answered nothing usable in time (it may have written to stdout/stderr already)."""
    path = socket_path()
    if not _dir_is_safe(path.parent):
        return None
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
        s.settimeout(2.0)
        try:
            s.connect(str(path))
            if _peer_uid(s) != os.getuid():
                return None
            data = json.dumps({"argv": argv, "cwd": os.getcwd(), "umask": current_umask(),
                               "env": dict(os.environ)}).encode("utf-8", "surrogateescape")
            sent = socket.send_fds(s, [data], [0, 1, 2])
            s.sendall(data[sent:])
            s.shutdown(socket.SHUT_WR)
            s.settimeout(REQUEST_SECONDS + 10)
            if s.recv(1) != ACCEPTED:
                return None
        except (OSError, ValueError):
            return None
        try:  # taken: from here on the fork may have written to stdout/stderr
            answer = parse_answer(_recv_line(s, 1 << 20))
        except OSError:
            answer = None
    return answer or {"status": "lost"}


def announce(sources: list[str]) -> None:
    """In a request's fork: tell the server which sources it compiles (named in a crash report)."""
    if _serving is not None:
        what = ", ".join(sources).replace("\n", " ").encode("utf-8", "replace")[:400]
        os.write(_serving, b"S" + what + b"\n")


def serving() -> bool:
    """True in a request's fork: the fork is the compile's isolation (the server reports its crash)."""
    return _serving is not None


def spawn() -> None:
    """Start a server in the background (its own session; output discarded)."""
    import subprocess

    if not _ensure_user_dir():
        return
    env = dict(os.environ)
    env["PYTHONPATH"] = str(PACKAGE.parent) + os.pathsep + env.get("PYTHONPATH", "")
    subprocess.Popen([sys.executable, "-P", "-m", "toolchain.daemon"], env=env, start_new_session=True,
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


def record_path() -> Path:
    """The address record the native client reads: keyed on the package root and the interpreter as
    `./prism` gives them to it ($PRISM_ROOT: the resolved directory holding toolchain/; $PRISM_PY: the
    exact sys.executable — not resolved: a venv's interpreter is a symlink, with other site-packages)."""
    key = hashlib.sha256(f"{PACKAGE.parent}\n{sys.executable}".encode("utf-8", "surrogateescape")).hexdigest()
    return _user_dir() / f"{SERVER['record_prefix']}{key[:SERVER['record_key_digits']]}.json"


def _write_record(record: Path, sock: Path, stats: list) -> None:
    """Atomically (a temporary name, then rename), readable by this user only."""
    doc = {"socket": str(sock), "pid": os.getpid(), "request_seconds": REQUEST_SECONDS,
           "env": {k: os.environ.get(k) for k in RECORD_ENV}, "stats": stats}
    tmp = record.with_name(f"{record.name}.{os.getpid()}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_CLOEXEC, 0o600)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        json.dump(doc, f)
    os.replace(tmp, record)


def _remove_record(record: Path) -> None:
    """Remove the record if it is still this server's (a newer server may have replaced it)."""
    try:
        with open(record, encoding="utf-8") as f:
            doc = json.load(f)
        if isinstance(doc, dict) and doc.get("pid") == os.getpid():
            record.unlink()
    except (OSError, ValueError):
        pass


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
    fork would otherwise import and set up again each time: descriptors, the MSL check, writing), and
    the CLI's modules and its `prism compile` parser (built once: each fork parses with it)."""
    from . import compiler, pipeline  # noqa: F401
    from . import targets as targets_mod
    from ._native_loader import WARM_STAGES, warm_glslang
    from .back import emitter, spirv_cross_glsl

    for stage in WARM_STAGES:  # glslang builds a dialect's tables per stage: each stage a request may have
        warm_glslang(450, vulkan=True, stage=stage)
        warm_glslang(hlsl=True, stage=stage)  # the HLSL targets re-parse their output: else every fork builds it
        for t in targets_mod.all_targets().values():
            emitter(t.emitter)
            if t.emitter == "spirv_cross_glsl":
                warm_glslang(*spirv_cross_glsl.dialect(t), stage=stage)
    from .build_one import compile_to_dir
    from .options import CompileOptions

    with tempfile.TemporaryDirectory(prefix="prism-warm-") as tmp:
        src = Path(tmp) / "warm.glsl"
        src.write_text(_WARM_SOURCE)
        try:
            compile_to_dir([str(src)], str(Path(tmp) / "out"), CompileOptions())
        except Exception:  # noqa: BLE001 - only a warm-up: a request reports its own failures
            pass
    # what each fork's `cli.main(["compile", ...])` imports and builds before it compiles
    from . import cli
    from .build import compile_cache  # noqa: F401

    global _parser
    _parser = cli.build_parser("compile")  # (imports toolchain.commands.compile: no import of ours, no cycle)
    _parser.parse_args(["compile", str(src), "-q"])
    import resource  # noqa: F401 - what `harden_worker` imports in each fork (its prctl is the native core's)


def _prefault() -> None:
    """A spare's head start: compile the warm-up program once (no MSL check: never a clang run here),
    so that the pages a compile writes — shared with the server until then, copy-on-write — are this
    fork's own before its request comes. Measured on the cube: ~5 ms less CPU and wall per request,
    for ~20 ms of CPU between requests."""
    from .build_one import compile_to_dir
    from .options import CompileOptions

    try:
        with tempfile.TemporaryDirectory(prefix="prism-warm-") as tmp:
            src = Path(tmp) / "warm.glsl"
            src.write_text(_WARM_SOURCE)
            compile_to_dir([str(src)], str(Path(tmp) / "out"), CompileOptions(msl_check=False))
    except Exception:  # noqa: BLE001 - only a head start
        pass


def _recv_request(conn: socket.socket) -> tuple[object, list[int]]:
    """(the decoded request, the fds that came with it); the fds are the caller's to close."""
    data, fds, flags, _ = socket.recv_fds(conn, 65536, 3)
    if flags & getattr(socket, "MSG_CTRUNC", 0):
        for fd in fds:
            os.close(fd)
        raise OSError("truncated ancillary data")
    try:
        rest = _recv_all(conn, _MAX_REQUEST) if data else b""
        return json.loads(data + rest), fds
    except BaseException:
        for fd in fds:
            os.close(fd)
        raise


def _well_formed(request) -> bool:
    return isinstance(request, dict) and set(request) == set(SERVER["request_fields"]) and \
        isinstance(request["argv"], list) and all(isinstance(a, str) for a in request["argv"]) and \
        isinstance(request["cwd"], str) and type(request["umask"]) is int and \
        isinstance(request["env"], dict) and all(isinstance(k, str) and isinstance(v, str) and k and "=" not in k
                                                 for k, v in request["env"].items())


def _adopt(fds: list[int], request: dict) -> None:
    """Become the client: its fds as 0/1/2 (and sys.std*), its environment, directory and umask."""
    for target, fd in enumerate(fds):
        if fd != target:
            os.dup2(fd, target)
            os.close(fd)
    sys.stdin, sys.stdout, sys.stderr = (
        open(fd, "r" if fd == 0 else "w", encoding=old.encoding, errors=old.errors, closefd=False,
             buffering=1 if fd == 2 or os.isatty(fd) else -1)
        for fd, old in ((0, sys.stdin), (1, sys.stdout), (2, sys.stderr)))
    os.environ.clear()  # exactly the client's (`enabled()` is off in the fork whatever PRISM_NO_DAEMON says)
    os.environ.update(request["env"])
    tempfile.tempdir = None  # the client's TMPDIR
    os.chdir(request["cwd"])
    os.umask(request["umask"] & 0o777)


def _run_cli(argv: list[str]) -> int:
    from . import cli

    if _parser is not None:  # the parser the server built (a fork's changes to it die with the fork)
        build = cli.build_parser
        cli.build_parser = lambda only=None: _parser if only == "compile" else build(only)
    try:
        code = cli.main(["compile", *argv])
    except SystemExit as exc:  # argparse: usage errors (2), --help (0)
        code = exc.code if isinstance(exc.code, int) or exc.code is None else 1
        if not isinstance(exc.code, (int, type(None))):
            print(exc.code, file=sys.stderr)
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    return (code or 0) & 0xFF


def _child(chan: socket.socket, done_w: int, crumb, server: int, head_start: bool) -> None:
    """A forked child, made before its request comes (the fork is off the request's path): wait for the
    connection the server passes over `chan`, take the request, run the CLI on the client's fds, answer,
    and exit — whatever happens (also when the server goes without passing one)."""
    global _serving
    code = 0
    try:
        import faulthandler

        from . import _native_loader
        from .pool import harden_worker

        harden_worker(server)
        faulthandler.disable()  # a crash is reported by the server (naming the library), not as a dump
        if head_start:
            _prefault()
        os.write(done_w, b"R\n")
        _native_loader.breadcrumb = crumb.enter
        _, passed, _, _ = socket.recv_fds(chan, 1, 1)
        chan.close()
        if not passed:  # the server is done with this spare
            return
        conn = socket.socket(fileno=passed[0])
        conn.settimeout(READ_SECONDS)
        req, fds = _recv_request(conn)
        if not _well_formed(req) or len(fds) != 3:
            for fd in fds:
                os.close(fd)
            conn.sendall(_line({"status": "internal", "message": "malformed compile request"}))
            os.write(done_w, b"D\n")
            return
        try:
            conn.sendall(ACCEPTED)
        except BaseException:
            for fd in fds:
                os.close(fd)
            raise
        _serving = done_w
        _adopt(fds, req)
        try:
            out = {"status": "exit", "code": _run_cli(req["argv"])}
        except Exception as exc:  # noqa: BLE001 - outside the CLI's own handling: a bug in Prism
            out = {"status": "internal", "message": f"internal error in the compile server: "
                                                    f"{type(exc).__name__}: {str(exc)[:200]}"}
        conn.settimeout(REQUEST_SECONDS)
        conn.sendall(_line(out))
        os.write(done_w, b"D\n")
    except BaseException:  # noqa: BLE001 - the parent answers for a child that could not
        code = 1
    finally:
        os._exit(code)


class _Active:
    """A forked child: the spare (waiting for a connection), then the request it serves."""

    def __init__(self, pid: int, chan: socket.socket, done_r: int, slot: int):
        self.pid, self.chan, self.done_r, self.slot = pid, chan, done_r, slot
        self.conn: socket.socket | None = None
        self.started = time.monotonic()
        self.what = "the request"
        self.answered = False
        self.ready = False  # a spare: it has made its head start (`_prefault`) and waits
        self.buf = b""


def _finish(a: _Active, crumb, message: str | None, where) -> None:
    """Close out a request: answer for the child when it could not (crash or time-out)."""
    if message is not None and not a.answered and a.conn is not None:
        try:
            a.conn.settimeout(1.0)
            a.conn.sendall(_line({"status": "crash", "message": message, "where": list(where) if where else None}))
        except OSError:
            pass
    for sock in (a.conn, a.chan):
        try:
            sock.close()
        except (OSError, AttributeError):
            pass
    os.close(a.done_r)
    crumb.clear()


def serve() -> None:
    """Bind the socket (unless a server already answers there) and serve until idle."""
    import gc
    import multiprocessing as mp
    import select
    import signal

    from .identity import identity_stats
    from .pool import LIBRARY_SECONDS, Crumb, crash_report, timeout_report

    import fcntl

    if not _ensure_user_dir():
        return
    stats = identity_stats("cli")  # before the content is hashed: a file changed in between never matches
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
    crumbs = [Crumb(ctx) for _ in range(MAX_ACTIVE + 1)]  # one more for the spare
    tmp = path.with_name(f"{path.name}.{os.getpid()}")
    srv = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    srv.bind(str(tmp))
    os.replace(tmp, path)  # atomic: a racing server's socket is replaced, never half-bound
    mine = path.stat().st_ino
    srv.listen(16)
    record = record_path()
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))  # `kill`: still remove the socket and the record
    idle = float(os.environ.get(IDLE_ENV, "900"))
    me = os.getpid()
    active: dict[int, _Active] = {}  # by done_r
    spare: _Active | None = None
    pending: dict[socket.socket, float] = {}  # accepted, nothing read yet: conn -> when it is dropped

    def fork_spare(head_start: bool = True) -> _Active:
        taken = {a.slot for a in active.values()} | ({spare.slot} if spare is not None else set())
        slot = next(i for i in range(MAX_ACTIVE + 1) if i not in taken)
        crumbs[slot].clear()
        done_r, done_w = os.pipe()
        chan, child_chan = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        pid = os.fork()
        if pid == 0:
            signal.signal(signal.SIGTERM, signal.SIG_DFL)
            srv.close()
            os.close(lock)
            os.close(done_r)
            chan.close()
            for other in [*active.values(), *([spare] if spare is not None else [])]:
                for sock in (other.conn, other.chan):  # else another client's EOF waits for this fork
                    if sock is not None:
                        sock.close()
                os.close(other.done_r)
            for sock in pending:
                sock.close()
            _child(child_chan, done_w, crumbs[slot], me, head_start)  # never returns
        os.close(done_w)
        child_chan.close()
        return _Active(pid, chan, done_r, slot)

    def reap(a: _Active) -> None:
        _, status = os.waitpid(a.pid, 0)
        code = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
        msg, where = crash_report(crumbs[a.slot].read(), a.what, code)
        _finish(a, crumbs[a.slot], msg, where)

    try:
        _write_record(record, path, stats)
        gc.collect()
        gc.freeze()  # the warm heap stays shared with the forks: no collection in them touches (copies) it
        spare = fork_spare()
        last = time.monotonic()
        while True:
            now = time.monotonic()
            waits = [idle - (now - last)] if not active else []
            for a in active.values():
                waits.append(a.started + REQUEST_SECONDS - now)
                c = crumbs[a.slot].read()
                if c and c[4]:
                    waits.append(c[4] + LIBRARY_SECONDS - now)
            waits += [d - now for d in pending.values()]
            timeout = min([max(0.0, w) + 0.02 for w in waits] + ([0.5] if active else []))
            # idle connections wait here, not in a fork: accepting goes on while they do
            rlist = list(active) + ([srv] if len(pending) < MAX_PENDING else []) + ([spare.done_r] if spare else []) \
                + (list(pending) if len(active) < MAX_ACTIVE else [])
            ready, _, _ = select.select(rlist, [], [], timeout)
            if not ready and not active and not pending and time.monotonic() - last >= idle:
                return
            now = time.monotonic()
            for conn, drop_at in list(pending.items()):
                if conn not in ready and now >= drop_at:
                    if select.select([conn], [], [], 0)[0]:  # it sent; no fork free yet: it waits its turn
                        pending[conn] = now + REQUEST_SECONDS
                        continue
                    del pending[conn]  # sent nothing in FIRST_BYTE_SECONDS: no fork is spent on it
                    conn.close()
            for r in ready:
                if isinstance(r, socket.socket) and r in pending:
                    if len(active) >= MAX_ACTIVE:
                        continue
                    del pending[r]
                    conn = r
                    if spare is not None and spare.ready:
                        a, spare = spare, None
                    else:  # none, or still making its head start: a fork of its own, at once
                        a = fork_spare(head_start=False)
                    try:
                        socket.send_fds(a.chan, [b"c"], [conn.fileno()])
                    except OSError:  # it died just now: it answers nothing, the client compiles locally
                        conn.close()
                        reap(a)
                        if spare is None:
                            spare = fork_spare()
                        continue
                    a.conn, a.started = conn, time.monotonic()
                    active[a.done_r] = a
                    continue
                if spare is not None and r == spare.done_r:
                    chunk = os.read(r, 4096)
                    if chunk:
                        spare.ready = spare.ready or b"R\n" in chunk
                        continue
                    reap(spare)  # the spare died: the next request forks anew
                    spare = None
                    continue
                if r is srv:
                    try:
                        conn, _ = srv.accept()
                    except OSError:
                        continue
                    last = time.monotonic()
                    if _peer_uid(conn) != os.getuid():
                        conn.close()
                        continue
                    pending[conn] = last + FIRST_BYTE_SECONDS  # handed to a fork once it sends
                    continue
                if r not in active:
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
                    reap(a)
                    del active[r]
                    last = time.monotonic()
                    if spare is None:  # the next request's fork, made now (forking the server while a
                        # request ran beside it slowed that request, measured); its head start only when
                        # no other request runs (it costs a small compile's CPU)
                        spare = fork_spare(head_start=not active)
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
            if spare is not None:
                spare.chan.close()  # it exits (it also dies with this process)
            srv.close()
            _remove_record(record)
            try:
                if path.stat().st_ino == mine:  # not a newer server's socket
                    path.unlink()
            except OSError:
                pass


if __name__ == "__main__":  # `python -m toolchain.daemon`: serve from the module itself, not from a copy
    from toolchain import daemon  # named __main__ (its fork's `serving()` is the module's)

    daemon.serve()
