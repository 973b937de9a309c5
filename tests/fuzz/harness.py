"""Run fuzz cases through the real `prism compile` command line and classify what happened.

Each case is written into a fresh directory (with sentinel files beside it, in a victim directory
outside it and, for every tenth case, inside a pre-filled output directory), then compiled by
`toolchain.cli.main(["compile", ...])` in a process forked from a warm parent (native core loaded,
glslang's tables built), from that directory with relative paths. Classes:

  ok, error (located)           the two good outcomes
  panic                         a Rust panic reached stderr ("panicked at", PanicException)
  traceback                     a Python traceback reached stderr
  byte-dump                     a message carrying a list of decimal bytes, or a line over 2000 chars
  unlocated                     exit 1 with a line that is not FILE:LINE:COL: error|warning|note: ...
  bad-exit                      any exit status other than 0 and 1 (a signal, 70 for an escaped exception)
  hang                          still running `grace` seconds past the library time budget
  sentinel                      a sentinel file changed or vanished

Peak RSS is that of the case's process tree (wait4's rusage: the compile worker included)."""
from __future__ import annotations

import hashlib
import os
import re
import select
import shutil
import signal
import sys
import time
import traceback
from dataclasses import dataclass
from pathlib import Path

from .mutator import Case

# FILE:LINE:COL, FILE:LINE or FILE alone (a whole-file error has no position)
LOCATED = re.compile(r"^(?P<file>[^\n]+?)(?::(?P<line>\d+)(?::(?P<col>\d+))?)?: (error|warning|note): ")
BYTE_DUMP = re.compile(r"\[(?:\d{1,3}, ){16,}")
CLASSES = ("ok", "error", "panic", "traceback", "byte-dump", "unlocated", "bad-exit", "hang", "sentinel")
BAD = CLASSES[2:]
SENTINEL = b"sentinel: Prism must not touch this file\n"


@dataclass
class Outcome:
    name: str
    klass: str
    rc: int | None
    seconds: float
    rss_mb: float
    file_level: bool  # an error about the whole file (FILE: error: …, no position)
    stderr: str


def _write_case(case: Case, d: Path) -> None:
    d.mkdir(parents=True)
    for rel, data in case.files.items():
        p = d / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(data)
    for rel, kind in case.special.items():
        p = d / rel
        if kind == "fifo":
            os.mkfifo(p)
        elif kind.startswith("sparse:"):
            with open(p, "wb") as f:
                f.truncate(int(kind.split(":", 1)[1]))
        elif kind.startswith("link:"):
            os.symlink(kind.split(":", 1)[1], p)
    (d / "sentinel.txt").write_bytes(SENTINEL)


def _sentinels(root: Path) -> dict[str, str]:
    out = {}
    for p in sorted(root.rglob("sentinel*.txt")):
        try:
            out[str(p)] = hashlib.sha256(p.read_bytes()).hexdigest()
        except OSError:
            out[str(p)] = "unreadable"
    return out


def warm() -> None:
    """Load and warm what a compile touches, so that each forked case starts warm."""
    from toolchain import build_one, cli, daemon  # noqa: F401

    daemon._warm()


def _child(case: Case, d: Path, budget: float, prefill: bool) -> None:
    code = 70
    try:
        os.setpgid(0, 0)
        os.chdir(d)
        fd = os.open("stderr.txt", os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        os.dup2(fd, 2)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        sys.stderr = os.fdopen(2, "w", closefd=False)
        from toolchain import cli, pool

        pool.LIBRARY_SECONDS = budget
        out = "out"
        if prefill:
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, "sentinel-out.txt"), "wb") as f:
                f.write(SENTINEL)
        args = ["compile", *case.sources, "-o", out, "--no-daemon"]
        if case.targets:
            args += ["--targets", case.targets]
        try:
            code = cli.main(args)
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
        except BaseException:  # noqa: BLE001 - what `python -m toolchain.cli` would print
            traceback.print_exc()
            code = 70
        sys.stderr.flush()
    finally:
        os._exit(code)


def _classify(case: Case, rc: int | None, stderr: str, hung: bool, sentinels_ok: bool) -> tuple[str, bool]:
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    file_level = any((m := LOCATED.match(ln)) and m.group("line") is None for ln in lines)
    if hung:
        return "hang", file_level
    if not sentinels_ok:
        return "sentinel", file_level
    if "panicked at" in stderr or "PanicException" in stderr:
        return "panic", file_level
    if "Traceback (most recent call last)" in stderr:
        return "traceback", file_level
    if BYTE_DUMP.search(stderr) or any(len(ln) > 2000 for ln in lines):
        return "byte-dump", file_level
    if rc not in (0, 1):
        return "bad-exit", file_level
    if rc == 1:
        if not lines or not all(LOCATED.match(ln) for ln in lines):
            return "unlocated", file_level
        return "error", file_level
    return "ok", file_level


def run(cases: list[Case], workdir: Path, *, jobs: int = 2, budget: float = 10.0, grace: float = 20.0,
        progress=None) -> list[Outcome]:
    """Run every case (`jobs` at a time); `budget` is the library time budget of each compile."""
    workdir.mkdir(parents=True, exist_ok=True)
    victim = workdir / "victim"
    victim.mkdir(exist_ok=True)
    (victim / "sentinel-victim.txt").write_bytes(SENTINEL)
    warm()
    outcomes: list[Outcome] = []
    active: dict[int, tuple] = {}  # pidfd -> (pid, case, dir, start, prefill)
    todo = list(enumerate(cases))
    todo.reverse()
    while todo or active:
        while todo and len(active) < jobs:
            i, case = todo.pop()
            d = workdir / f"case{i:05d}"
            if d.exists():
                shutil.rmtree(d)
            _write_case(case, d)
            prefill = i % 10 == 9
            pid = os.fork()
            if pid == 0:
                _child(case, d, budget, prefill)
            active[os.pidfd_open(pid)] = (pid, case, d, time.monotonic(), prefill)
        ready, _, _ = select.select(list(active), [], [], 0.2)
        now = time.monotonic()
        for fd, (pid, case, d, start, prefill) in list(active.items()):
            hung = False
            if fd not in ready:
                if now - start < budget + grace:
                    continue
                hung = True
                try:
                    os.killpg(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            _, status, usage = os.wait4(pid, 0)
            os.close(fd)
            del active[fd]
            rc = os.waitstatus_to_exitcode(status)
            try:
                stderr = (d / "stderr.txt").read_text(errors="replace")
            except OSError:
                stderr = ""
            sentinels = _sentinels(d) | _sentinels(victim)
            ok = all(h == hashlib.sha256(SENTINEL).hexdigest() for h in sentinels.values()) and \
                len(sentinels) == 2 + prefill
            klass, file_level = _classify(case, rc, stderr, hung, ok)
            outcomes.append(Outcome(case.name, klass, rc, time.monotonic() - start, usage.ru_maxrss / 1024,
                                    file_level, stderr[:2000]))
            if klass not in BAD:
                shutil.rmtree(d, ignore_errors=True)
            if progress:
                progress(outcomes[-1])
    return outcomes


def table(outcomes: list[Outcome]) -> str:
    """The summary: count per class, file-level errors, peak RSS, slowest case."""
    rows = [("class", "count")] + [(k, str(sum(o.klass == k for o in outcomes))) for k in CLASSES]
    rows.append(("(whole-file errors, FILE: error:)", str(sum(o.file_level for o in outcomes))))
    kinds: dict[str, int] = {}
    for o in outcomes:
        if o.file_level:
            first = next((ln for ln in o.stderr.splitlines()
                          if (m := LOCATED.match(ln)) and m.group("line") is None), "")
            words = first.split(": error: ", 1)[-1].split(":")[0].split("(")[0][:40].strip()
            kinds[words] = kinds.get(words, 0) + 1
    for words, n in sorted(kinds.items(), key=lambda kv: -kv[1])[:6]:
        rows.append((f"  '{words}'", str(n)))
    rows.append(("peak RSS per case", f"{max((o.rss_mb for o in outcomes), default=0):.0f} MiB"))
    slow = max(outcomes, key=lambda o: o.seconds, default=None)
    if slow:
        rows.append(("slowest case", f"{slow.seconds:.1f} s ({slow.name})"))
    w = max(len(a) for a, _ in rows)
    return "\n".join(f"{a:<{w}}  {b}" for a, b in rows)
