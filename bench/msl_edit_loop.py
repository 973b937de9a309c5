"""Benchmark (not a test): the edit-compile loop with new MSL — what a user waits for after every edit, with
the clang check of the MSL on (issue 33: "no slower than sokol-shdc's, which checks nothing").

    python bench/msl_edit_loop.py [--samples DIR] [--limit 20] [--repeat 5] [--sokol-shdc PATH] [--against TREE]
                                  [SOURCE ...]

- Sources: SOURCE... (default shaders/cube.glsl) and the first --limit sokol sample files of DIR (*.glsl).
- Every run compiles a freshly edited copy: a local `float prism_edit_N = K.0;` is added to the top of each
  stage's `main`, so every run's MSL is text no run had before. That the check's cache really missed is
  checked, not assumed: each check-on run must add one entry per emitted MSL file to the check's cache
  (a private PRISM_CACHE_DIR, its PCH built by an untimed first run); else the run fails.
- Rows, per target set (`msl`; sokol's `spirv,glsl430,wgsl,msl`), medians per file then over the files
  (a row with any failed run prints `failed (why)`, never a time):
  * cold: `python -S -c ENTRY compile FILE --targets T -q -o OUT`, PRISM_NO_DAEMON=1, a private
    PRISM_COMPILE_CACHE; the MSL check on, and off (`--no-msl-check`: the check's own cost is the difference);
  * warm server: the same command answered by a compile server in a private XDG_RUNTIME_DIR;
  * sokol-shdc (`--sokol-shdc PATH`): `sokol-shdc -i FILE -o OUT.h -l LANGS` on the same edited files
    (metal_macos; spirv_vk:glsl430:wgsl:metal_macos), else "not run: no sokol-shdc built here".
  Wall ms and the CPU ms of the whole process tree (cold: every process waited for or reaped here;
  warm: the client's and the server's, from /proc, its forks and their clang processes included).

--against TREE times another checkout's (or a copy's) Prism in the same rounds, interleaved (rows `[against]`).
Timings on a shared machine are noisy: the load average is printed; read the rows measured in the same run.
"""
from __future__ import annotations

import argparse
import itertools
import json
import os
import re
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
from cold_compile import SERVERS, base_env, reap, stop_server, subreaper  # noqa: E402
from honest import Timed, timed_run  # noqa: E402

ENTRY = "from toolchain.cli import run; run()"
TARGET_SETS = {"msl": ("msl", "metal_macos"), "sokol": ("spirv,glsl430,wgsl,msl", "spirv_vk:glsl430:wgsl:metal_macos")}
_MAIN = re.compile(r"(void\s+main\s*\(\s*(?:void)?\s*\)\s*\{)")
_serial = itertools.count()


def edited(src: Path, work: Path) -> Path:
    """A copy of `src` in `work` (same name, for `@include`s of its neighbours) whose MSL no run had before."""
    n = next(_serial)
    text, count = _MAIN.subn(lambda m: f"{m.group(1)} float prism_edit_{os.getpid()}_{n} = {n}.0;", src.read_text())
    if not count:
        raise SystemExit(f"{src}: no `void main() {{` to edit")
    out = work / src.name
    out.write_text(text)
    return out


def checks_cached(cache: Path) -> int:
    d = cache / "msl-check"
    return len(list(d.iterdir())) if d.is_dir() else 0


def server_cpu(pid: int) -> float:
    """CPU ms of process `pid` and its waited-for descendants (/proc/PID/stat: utime stime cutime cstime)."""
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return sum(int(x) for x in fields[11:15]) * 1000 / os.sysconf("SC_CLK_TCK")


def servers_in(runtime: Path) -> set[int]:
    """The pids of the compile servers whose address records are in `runtime`."""
    pids = set()
    for record in runtime.rglob("native-*.json"):
        try:
            pids.add(int(json.loads(record.read_text())["pid"]))
        except (OSError, ValueError, KeyError):
            pass
    return pids


def prism_run(src: Path, out: Path, env: dict, targets: str, check: bool, cache: Path, server: int | None) -> Timed:
    """One checked compile of an edited `src`; with the check on, each MSL output must be a cache miss."""
    before_n = checks_cached(cache)
    before_cpu = server_cpu(server) if server else 0.0
    shutil.rmtree(out, ignore_errors=True)
    run = timed_run([sys.executable, "-S", "-c", ENTRY, "compile", src.name, "--targets", targets, "-q",
                     *(() if check else ("--no-msl-check",)), "-o", str(out)], cwd=src.parent, env=env, expect=[out])
    t0 = os.times()
    reap()
    t1 = os.times()
    if not run.ok:
        return run
    extra = (t1.children_user - t0.children_user + t1.children_system - t0.children_system) * 1000
    if server:
        time.sleep(0.05)  # (the server reaps its fork)
        extra += server_cpu(server) - before_cpu
        others = servers_in(Path(env["XDG_RUNTIME_DIR"])) - {server}
        if others:  # the client started another server: Prism's files changed (a shared tree), or it died
            SERVERS.update(others)
            return Timed(None, None, "the compile server was replaced during the run", run.result)
    metal = len(list(out.rglob("*.metal")))
    if not metal:
        return Timed(None, None, "no MSL output", run.result)
    if check and checks_cached(cache) - before_n != metal:
        return Timed(None, None, f"the MSL check's cache did not miss ({checks_cached(cache) - before_n} new "
                                 f"entries for {metal} MSL files)", run.result)
    return Timed(run.wall_ms, run.cpu_ms + extra, "", run.result)


def shdc_run(shdc: str, src: Path, out: Path, langs: str) -> Timed:
    t0 = os.times()
    run = timed_run([shdc, "-i", src.name, "-o", str(out), "-l", langs], cwd=src.parent, expect=[out])
    reap()
    t1 = os.times()
    if run.ok:
        extra = (t1.children_user - t0.children_user + t1.children_system - t0.children_system) * 1000
        return Timed(run.wall_ms, run.cpu_ms + extra, "", run.result)
    return run


def start_server(env: dict, src: Path, work: Path, name: str) -> tuple[dict, int, Path]:
    """A compile server in a private runtime directory, up and answering: (its clients' env, its pid, the
    directory)."""
    runtime = work / f"run-{name}"
    runtime.mkdir(mode=0o700)
    env = dict(env, XDG_RUNTIME_DIR=str(runtime), PRISM_NO_CACHE="1", PRISM_DAEMON_IDLE="300")
    env.pop("PRISM_NO_DAEMON", None)
    first = timed_run([sys.executable, "-S", "-c", ENTRY, "compile", src.name, "-q", "-o", str(work / "srv-first")],
                      cwd=src.parent, env=env, expect=[work / "srv-first"])
    if not first.ok:
        raise SystemExit(f"the compile that starts the server failed: {first.failed}")
    deadline = time.monotonic() + 120
    while not list(runtime.rglob("native-*.json")) and time.monotonic() < deadline:
        time.sleep(0.1)
    pids = servers_in(runtime)
    if len(pids) != 1:
        raise SystemExit(f"{len(pids)} compile servers started (one expected, within 120 s)")
    pid, = pids
    SERVERS.add(pid)
    time.sleep(1.0)  # (its spare fork made ahead)
    return env, pid, runtime


class Table:
    """Per row, per file: the runs' (wall, cpu); a row with a failed run is failed."""

    def __init__(self) -> None:
        self.runs: dict[str, dict[str, list[tuple[float, float]]]] = {}
        self.failed: dict[str, str] = {}

    def add(self, row: str, file: str, run: Timed) -> None:
        self.runs.setdefault(row, {}).setdefault(file, [])
        if run.ok:
            self.runs[row][file].append((run.wall_ms, run.cpu_ms))
        else:
            self.failed.setdefault(row, f"{file}: {run.failed}")

    def skip(self, row: str, why: str) -> None:
        self.runs.setdefault(row, {})
        self.failed[row] = why

    def cell(self, row: str) -> str:
        """Per-file medians, then their median over the files: wall and CPU ms."""
        if row in self.failed:
            return self.failed[row] if self.failed[row].startswith("not run") else f"failed ({self.failed[row]})"
        per_file = [(statistics.median(w for w, _ in r), statistics.median(c for _, c in r))
                    for r in self.runs[row].values() if r]
        if not per_file:
            return "failed (no runs)"
        return (f"{statistics.median(w for w, _ in per_file):8.1f} {statistics.median(c for _, c in per_file):8.1f}"
                f"   (mean over files {statistics.fmean(w for w, _ in per_file):.1f} / "
                f"{statistics.fmean(c for _, c in per_file):.1f})")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sources", nargs="*", type=Path, help="annotated .glsl files (default: shaders/cube.glsl)")
    ap.add_argument("--samples", type=Path, help="a directory of sokol sample files (*.glsl)")
    ap.add_argument("--limit", type=int, default=20, help="how many of the samples (sorted by name)")
    ap.add_argument("--repeat", type=int, default=5, help="runs per file and row")
    ap.add_argument("--sokol-shdc", help="a built sokol-shdc to time on the same files")
    ap.add_argument("--sets", default="msl,sokol", help="target sets: msl, sokol")
    ap.add_argument("--against", type=Path, help="another Prism tree (a checkout or a copy) timed in the same rounds")
    args = ap.parse_args()
    files = [p.resolve() for p in (args.sources or [ROOT / "shaders" / "cube.glsl"])]
    if args.samples:
        files += sorted(args.samples.resolve().glob("*.glsl"))[:args.limit]
    sets = [s for s in args.sets.split(",") if s]
    trees = {"": ROOT, **({" [against]": args.against.resolve()} if args.against else {})}
    subreaper()
    cache_base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "prism" / "bench"
    cache_base.mkdir(parents=True, exist_ok=True)
    table = Table()
    with tempfile.TemporaryDirectory(dir=cache_base) as tmp:
        work = Path(tmp)
        check_cache = work / "prism-cache"
        envs = {t: dict(base_env(root), PRISM_CACHE_DIR=str(check_cache)) for t, root in trees.items()}
        colds = {t: dict(e, PRISM_NO_DAEMON="1", PRISM_COMPILE_CACHE=str(work / f"compile-cache{i}"))
                 for i, (t, e) in enumerate(envs.items())}
        dirs = {}
        for f in files:  # each file's neighbours (for @include), in its own directory
            d = work / "src" / f"{len(dirs)}"
            d.mkdir(parents=True)
            for n in f.parent.glob("*.glsl"):
                shutil.copy(n, d / n.name)
            dirs[f] = d
        # untimed, once per file, set and tree: the check's PCH and float16 probe, the page cache; a file that
        # Prism (or the peer) does not compile is left out of every row, and named
        dropped = {}
        for f in files:
            for s in sets:
                for t, cold in colds.items():
                    r = prism_run(edited(f, dirs[f]), work / "o", cold, TARGET_SETS[s][0], True, check_cache, None)
                    if not r.ok:
                        dropped.setdefault(f.name, f"{s}{t}: {r.failed}")
                if args.sokol_shdc:
                    r = shdc_run(args.sokol_shdc, edited(f, dirs[f]), work / "shdc.h", TARGET_SETS[s][1])
                    if not r.ok:
                        dropped.setdefault(f.name, f"{s}: sokol-shdc: {r.failed}")
        files = [f for f in files if f.name not in dropped]
        if not files:
            raise SystemExit(f"no file compiles: {dropped}")
        first = dirs[files[0]] / files[0].name
        servers = {}
        try:
            for i, (t, e) in enumerate(envs.items()):
                servers[t] = start_server(e, first, work, f"s{i}")
            for i in range(args.repeat):
                for f in files:
                    for s in sets:
                        targets, langs = TARGET_SETS[s]
                        for t in (list(trees) if i % 2 == 0 else list(trees)[::-1]):
                            srv_env, srv_pid, _ = servers[t]
                            for check in (True, False):
                                what = "check on" if check else "check off"
                                table.add(f"{s}: cold, {what}{t}", f.name, prism_run(
                                    edited(f, dirs[f]), work / "o", colds[t], targets, check, check_cache, None))
                                table.add(f"{s}: warm server, {what}{t}", f.name, prism_run(
                                    edited(f, dirs[f]), work / "o", srv_env, targets, check, check_cache, srv_pid))
                        if args.sokol_shdc:
                            table.add(f"{s}: sokol-shdc", f.name,
                                      shdc_run(args.sokol_shdc, edited(f, dirs[f]), work / "shdc.h", langs))
                print(f"round {i + 1}/{args.repeat} done", file=sys.stderr)
        finally:
            for _, _, runtime in servers.values():
                stop_server(runtime)
        if not args.sokol_shdc:
            for s in sets:
                table.skip(f"{s}: sokol-shdc", "not run: no sokol-shdc built here (--sokol-shdc PATH)")
    print(f"edit-compile loop, new MSL every run: {len(files)} files ({', '.join(f.name for f in files[:4])}"
          f"{', …' if len(files) > 4 else ''}), {args.repeat} runs each; median over files of per-file medians"
          + (f"; [against]: {args.against}" if args.against else ""))
    print(f"  {'':46s} {'wall ms':>8s} {'CPU ms':>8s}")
    for s in sets:
        for row in sorted((r for r in table.runs if r.startswith(f"{s}:")), key=lambda r: ("sokol-shdc" in r, r)):
            print(f"  {row:46s} {table.cell(row)}")
    for name, why in dropped.items():
        print(f"  left out {name}: {why[:160]}")
    print(f"  load average {' '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} CPUs")
    sys.exit(1 if any(not v.startswith("not run") for v in table.failed.values()) else 0)


if __name__ == "__main__":
    main()
