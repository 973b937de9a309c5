"""Benchmark (not a test): this checkout's `prism compile` against another revision's, in one run.

    python bench/cold_compile.py --against REF [--repeat 7] [--source shaders/cube.glsl] [--no-same]

- REF (e.g. the main before a change) is checked out as a git worktree under a temporary directory, with
  this checkout's native core (so only the Python differs) and set up as its ci/bootstrap would (bytecode;
  the start codes a revision that has `toolchain._prime_start_codes` writes). The worktree is removed at the end.
- Rows, each old and new in interleaved rounds, medians (a row with a failed run prints `failed (why)`):
  * cold: `python -S -P -c ENTRY compile SOURCE --no-cache -q -o OUT`, PRISM_NO_DAEMON=1 (-P: each tree's
    own `toolchain` from PYTHONPATH, never the working directory's — this checkout's) — wall time and the
    CPU time of the whole process tree (this process is a child subreaper, so processes that outlive the
    compile, e.g. a checker that exits after its answer, are reaped here and counted);
  * warm server: the same command line answered by that tree's compile server (a private XDG_RUNTIME_DIR,
    the server started by the first compile and waited for): wall time and the client's CPU;
  * cache hit: the result cache on (a private PRISM_COMPILE_CACHE), PRISM_NO_DAEMON=1.
- Outputs: every bundled shader (shaders/: annotated .glsl, stage files, GL-style pairs, .wgsl, .hlsl) and
  every file of the feature corpus (tests/corpus/) compiled by both trees (one batch process per tree, each
  compile through the CLI's `main`, so the one-shot path with its worker): the output trees must be
  byte-identical and the messages and exit statuses equal. Exit status 1 when any differs.

Timings on a shared machine are noisy: read the ratios, measured in the same run.
"""
from __future__ import annotations

import argparse
import ctypes
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
from honest import Rows, Timed, require, timed_run  # noqa: E402

ENTRY = "from toolchain.cli import run; run()"  # what ./prism runs (an older tree without `run`: OLD_ENTRY)
OLD_ENTRY = "import sys; from toolchain.cli import main; sys.exit(main())"
SOURCE_SUFFIXES = {".glsl", ".vert", ".frag", ".comp", ".geom", ".wgsl", ".hlsl", ".vs"}

BATCH = r"""
import contextlib, hashlib, io, json, os, sys
from pathlib import Path
from toolchain.cli import main
jobs, work = json.loads(sys.argv[1]), Path(sys.argv[2])
out = []
for i, sources in enumerate(jobs):
    d = work / str(i)
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        try:
            rc = main(["compile", *sources, "--no-cache", "-o", str(d)])
        except SystemExit as exc:
            rc = exc.code
    files = {p.relative_to(d).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
             for p in sorted(d.rglob("*")) if p.is_file()} if d.is_dir() else {}
    out.append([rc, err.getvalue().replace(str(d), "OUT"), files])
print(json.dumps(out))
"""


def subreaper() -> None:
    """Orphaned descendants are re-parented to this process (reaped by `reap`, their CPU counted)."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER
    except (OSError, AttributeError):
        print("warning: not a child subreaper: the CPU of processes that outlive a compile is not counted")


SERVERS: set[int] = set()  # compile servers this run started (re-parented here: never waited for)


def children() -> set[int]:
    pid = os.getpid()
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            return {int(x) for x in f.read().split()}
    except OSError:
        return set()


def reap(timeout: float = 5.0) -> None:
    """Wait for every child but the servers (what outlived a compile: its CPU then counts), `timeout` at most."""
    deadline = time.monotonic() + timeout
    while True:
        left = children() - SERVERS
        for pid in left:
            try:
                os.waitpid(pid, os.WNOHANG)
            except ChildProcessError:
                pass
        if not (children() - SERVERS) or time.monotonic() > deadline:
            return
        time.sleep(0.002)


def entry(root: Path) -> str:
    return ENTRY if "\ndef run(" in (root / "toolchain" / "cli.py").read_text() else OLD_ENTRY


def worktree(ref: str, into: Path) -> Path:
    """REF checked out at `into` (a git worktree), with this checkout's native core, set up as bootstrapped."""
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(into), ref], check=True)
    shutil.copy(ROOT / "toolchain" / "_native.abi3.so", into / "toolchain" / "_native.abi3.so")
    return into


def set_up(root: Path) -> None:
    """What ci/bootstrap does for a compile: the package's bytecode (and an old tree's start codes)."""
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(root / "toolchain")], capture_output=True)
    if "def _prime_start_codes" in (root / "toolchain" / "__init__.py").read_text():
        subprocess.run([sys.executable, "-c", "import toolchain; toolchain._prime_start_codes()"], cwd=root,
                       env=dict(os.environ, PYTHONPATH=str(root)), capture_output=True)


def base_env(root: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    env["PYTHONPATH"] = str(root)
    return env


def one(root: Path, source: str, out: Path, env: dict, *flags: str) -> Timed:
    """One checked compile by the tree under `root`: wall ms and the CPU ms of its whole process tree."""
    run = timed_run([sys.executable, "-S", "-P", "-c", entry(root), "compile", source, *flags, "-q", "-o", str(out)],
                    cwd=ROOT, env=env, expect=[out])
    before = os.times()
    reap()  # (what outlived the compile; its CPU joins this run's)
    after = os.times()
    if run.ok:
        extra = (after.children_user - before.children_user + after.children_system - before.children_system) * 1000
        run = Timed(run.wall_ms, run.cpu_ms + extra, "", run.result)
    return run


def own_code(root: Path, env: dict) -> None:
    """Stop unless the command line `one` runs imports the `toolchain` of the tree under `root`."""
    r = subprocess.run([sys.executable, "-S", "-P", "-c", "import toolchain; print(toolchain.__file__)"],
                       cwd=ROOT, env=env, capture_output=True, text=True)
    got = Path(r.stdout.strip() or "?").resolve()
    if r.returncode != 0 or root.resolve() not in got.parents:
        raise SystemExit(f"{root}: the compile would run {got}, not this tree's toolchain")


def start_server(root: Path, source: str, work: Path, name: str) -> tuple[dict, Path]:
    """A compile server of the tree under `root` in a private runtime directory, up and answering."""
    runtime = work / f"run-{name}"
    runtime.mkdir(mode=0o700)
    env = dict(base_env(root), XDG_RUNTIME_DIR=str(runtime), PRISM_NO_CACHE="1", PRISM_DAEMON_IDLE="120")
    require(one(root, source, work / f"warm-{name}", env, "--no-cache"), f"{name}: the compile that starts the server")
    deadline = time.monotonic() + 120
    while not list(runtime.rglob("*.sock")) and time.monotonic() < deadline:
        time.sleep(0.1)
    if not list(runtime.rglob("*.sock")):
        raise SystemExit(f"{name}: no compile server started within 120 s")
    for record in runtime.rglob("native-*.json"):
        try:
            SERVERS.add(int(json.loads(record.read_text())["pid"]))
        except (OSError, ValueError, KeyError):
            pass
    time.sleep(1.0)  # (its spare fork made ahead)
    return env, runtime


def stop_server(runtime: Path) -> None:
    for record in runtime.rglob("native-*.json"):
        try:
            os.kill(int(json.loads(record.read_text())["pid"]), 15)
        except (OSError, ValueError, KeyError):
            pass


def timed_rows(trees: dict[str, Path], source: str, repeat: int, work: Path) -> Rows:
    rows = Rows()
    names = list(trees)
    cold = {n: dict(base_env(r), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1") for n, r in trees.items()}
    cached = {n: dict(base_env(r), PRISM_NO_DAEMON="1", PRISM_COMPILE_CACHE=str(work / f"cache-{n}"))
              for n, r in trees.items()}
    for n in names:  # each tree runs its own code (not the working directory's), the page cache primed
        own_code(trees[n], cold[n])
        require(one(trees[n], source, work / f"out-{n}", cold[n], "--no-cache"), f"{n}: prism compile")
        require(one(trees[n], source, work / f"hit-{n}", cached[n]), f"{n}: prism compile (cache)")
    servers = {n: start_server(trees[n], source, work, n) for n in names}
    try:
        for i in range(repeat):
            for n in (names if i % 2 == 0 else names[::-1]):
                rows.add(f"cold {n}", one(trees[n], source, work / f"out-{n}", cold[n], "--no-cache"))
                rows.add(f"warm server {n}", one(trees[n], source, work / f"srv-{n}", servers[n][0], "--no-cache"))
                rows.add(f"cache hit {n}", one(trees[n], source, work / f"hit-{n}", cached[n]))
    finally:
        for _, runtime in servers.values():
            stop_server(runtime)
    return rows


def report(rows: Rows, names: list[str], source: str, repeat: int) -> None:
    old, new = names
    print(f"`prism compile {source}`, {repeat} interleaved rounds, medians (CPU: the whole process tree; "
          f"warm server: the client's only):")
    print(f"  {'':34s} {'wall ms':>8s} {'CPU ms':>8s} {'wall new/old':>13s} {'CPU new/old':>12s}")
    for kind in ("cold", "warm server", "cache hit"):
        for n in names:
            row = f"{kind} {n}"
            wall, cpu = rows.median(row), rows.median(row, cpu=True)
            ratio = ""
            if n == new and wall is not None and rows.median(f"{kind} {old}") is not None:
                ratio = f"{wall / rows.median(f'{kind} {old}'):12.2f}x {cpu / rows.median(f'{kind} {old}', cpu=True):11.2f}x"
            print(f"  {row:34s} {rows.cell(row)} {rows.cell(row, cpu=True)} {ratio}")
    print(f"  load average {' '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} CPUs")


def sources() -> list[list[str]]:
    """Every bundled shader (GL-style .vs/.fs pairs as one compile) and every corpus file, relative to ROOT."""
    out = []
    for d in (ROOT / "shaders", ROOT / "tests" / "corpus"):
        for p in sorted(d.rglob("*")):
            if not p.is_file() or p.suffix not in SOURCE_SUFFIXES:
                continue
            pair = p.with_suffix(".fs")
            out.append([p.relative_to(ROOT).as_posix()] + ([pair.relative_to(ROOT).as_posix()]
                                                           if p.suffix == ".vs" and pair.exists() else []))
        out += [[p.relative_to(ROOT).as_posix()] for p in sorted(d.rglob("*.fs"))
                if p.is_file() and not p.with_suffix(".vs").exists()]
    return out


def same_outputs(trees: dict[str, Path], work: Path) -> bool:
    jobs = sources()
    results = {}
    for n, root in trees.items():
        env = dict(base_env(root), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
        r = subprocess.run([sys.executable, "-S", "-P", "-c", BATCH, json.dumps(jobs), str(work / "same" / n)], cwd=ROOT,
                           env=env, capture_output=True, text=True, timeout=3600)
        if r.returncode != 0:
            raise SystemExit(f"{n}: the batch of compiles failed:\n{r.stderr[-3000:]}")
        results[n] = json.loads(r.stdout.strip().splitlines()[-1])
    old, new = results.values()
    differ = [(j, a, b) for j, a, b in zip(jobs, old, new) if a != b]
    files = sum(len(a[2]) for a in old)
    print(f"outputs of {len(jobs)} compiles (shaders/, tests/corpus/; {files} files, "
          f"{sum(a[0] != 0 for a in old)} refused): {'byte-identical, same messages and exit statuses' if not differ else f'{len(differ)} DIFFER'}")
    for j, a, b in differ:
        what = [k for k in sorted(set(a[2]) | set(b[2])) if a[2].get(k) != b[2].get(k)]
        print(f"  DIFFERENT {' '.join(j)}: exit {a[0]} / {b[0]}; files {what[:6]}"
              + ("" if a[1] == b[1] else f"; messages:\n    old: {a[1].strip()[:300]}\n    new: {b[1].strip()[:300]}"))
    return not differ


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", required=True, help="the git revision to compare with (e.g. the main before a change)")
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--source", default="shaders/cube.glsl", help="the timed source, relative to the repository")
    ap.add_argument("--no-same", action="store_true", help="skip the comparison of every bundled and corpus output")
    args = ap.parse_args()
    subreaper()
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "prism" / "bench"
    cache.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=cache) as tmp:
        work = Path(tmp)
        ref = work / "ref"
        try:
            trees = {args.against: worktree(args.against, ref), "this checkout": ROOT}
            for root in trees.values():
                set_up(root)
            rows = timed_rows(trees, args.source, args.repeat, work)
            report(rows, list(trees), args.source, args.repeat)
            ok = True if args.no_same else same_outputs(trees, work)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(ref)], capture_output=True)
            subprocess.run(["git", "-C", str(ROOT), "worktree", "prune"], capture_output=True)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
