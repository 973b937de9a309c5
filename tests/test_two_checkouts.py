"""Two checkouts of Prism on one machine, used by one user at the same time (issue 33, "a standard
install"): no cross-talk.

Checkout A is a `git clone` of this checkout's HEAD, B another with one edit, its version
(toolchain/version.py), which every compile writes into manifest.json ("versions": {"prism": …}) and
`prism --version` prints. Each is set up by its own `ci/bootstrap --quiet` (its own .venv, Prism
installed editable into it, the native core from the native cache, the front door built). Then both
compile at once, from working directories of their own with relative paths, through every path a compile
can take — the launcher's front door (a miss, then a direct hit from the result cache), the warm compile
server, the one-shot worker (`--no-daemon`, PRISM_NO_DAEMON=1), .venv's `prism` script, `python -m
toolchain.cli`, the library API (`toolchain.compile`) — and run `prism build` and `prism validate` (one
renderer); then the same command in one directory with A, B, A. The two share the user's caches and
runtime directory, as two checkouts of one user do (a private HOME / XDG_CACHE_HOME / XDG_RUNTIME_DIR for
this test, one for both; the set-up runs in the real environment: cargo's crates, the native cache).
Every output of A must carry A's version and none of B's edit; every output of B carries B's edit; each
checkout has its own server. The set-up is skipped (minutes) where the native cache has no core for HEAD.

Note: the clones are of HEAD, so run from a working copy with uncommitted edits this tests HEAD (CI runs it
in a clean clone, where HEAD is the working tree)."""
from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from .conftest import ROOT, SHADERS

VERSION_FILE = "toolchain/version.py"
EXPLAIN = "prism-compile: "
# the directories below each working directory holding one compile's outputs, by path
CLI_OUTPUTS = ("launcher", "served", "oneshot", "nodaemon", "script", "script-cached", "module", "module-served")
LIBRARY = """import sys, toolchain
toolchain.compile("cube.glsl").write("library")
print(toolchain.__file__)
print(sys.executable)
"""
PROJECT = """[project]
name = "two-checkouts"
version = "0.0.1"

[tool.prism]
sources = ["shaders/*.glsl"]
targets = ["spirv", "wgsl", "msl"]
out = "out"
"""


@dataclass
class Checkout:
    name: str
    root: Path
    work: Path
    version: str = ""
    bootstrap_s: float = 0.0
    cloned_ns: int = 0  # when the clone was made (its front door must be built after)
    runs: dict[str, subprocess.CompletedProcess] = field(default_factory=dict)
    ready_stat: tuple = ()

    @property
    def front(self) -> Path:
        return self.root / "native" / "prism-compile" / "target" / "release" / "prism-compile"

    @property
    def python(self) -> Path:
        return self.root / ".venv" / "bin" / "python"


@dataclass
class Pair:
    a: Checkout
    b: Checkout
    runtime: Path
    cache: Path
    records: dict[str, dict]  # checkout name -> its server's address record
    server_cmdlines: dict[str, list[str]]
    shared: dict[str, subprocess.CompletedProcess]  # the same command in one directory, A then B then A
    shared_versions: list[str]
    seconds: dict[str, float]  # wall time of each phase (clone, bootstrap, paths, same directory)


def _base_env() -> dict[str, str]:
    """The environment of a user's shell: nothing of this test run's Prism (no PRISM_* variables, no
    PYTHONPATH naming this checkout, no .venv of this checkout on PATH)."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("PRISM_") and k not in ("PYTHONPATH", "VIRTUAL_ENV", "PYTHON", "PYTHONHOME")}
    venv_bin = str(ROOT / ".venv" / "bin")
    env["PATH"] = os.pathsep.join(p for p in env.get("PATH", "").split(os.pathsep) if p and p != venv_bin)
    return env


def _version(root: Path) -> str:
    m = re.search(r'^__version__ = "([^"]+)"$', (root / VERSION_FILE).read_text(), re.M)
    assert m, f"{root / VERSION_FILE} has no __version__ line"
    return m.group(1)


def _clone(dest: Path) -> None:
    subprocess.run(["git", "clone", "-q", str(ROOT), str(dest)], check=True, capture_output=True, timeout=120)
    seed = ROOT / "native" / "prism-compile" / "target"
    if seed.is_dir():  # this checkout's build of the front door's crates (libc, serde_json, sha2), without the
        # front door itself: ci/bootstrap's cargo builds that from the clone's sources (~14 s less per clone)
        shutil.copytree(seed, dest / "native" / "prism-compile" / "target", symlinks=True,
                        ignore=shutil.ignore_patterns("prism-compile*", "prism_compile*", "incremental"))


def _bootstrap(co: Checkout) -> subprocess.CompletedProcess:
    t = time.monotonic()
    r = subprocess.run([str(co.root / "ci" / "bootstrap"), "--quiet"], cwd=co.root, env=_base_env(),
                       capture_output=True, text=True, timeout=600)
    co.bootstrap_s = time.monotonic() - t
    return r


def _project(work: Path) -> None:
    work.mkdir()
    for f in ("cube.glsl", "cube.scene.toml"):
        shutil.copy(SHADERS / f, work / f)
    (work / "proj" / "shaders").mkdir(parents=True)
    (work / "proj" / "pyproject.toml").write_text(PROJECT)
    shutil.copy(SHADERS / "cube.glsl", work / "proj" / "shaders" / "cube.glsl")


def _record_of(runtime: Path, root: Path) -> tuple[Path, dict] | None:
    """The address record of the server running `root`'s files (its `stats` name them), if there is one."""
    for p in (runtime / f"prism-{os.getuid()}").glob("native-*.json"):
        try:
            doc = json.loads(p.read_text())
        except (OSError, ValueError):
            continue
        if doc.get("stats") and all(s[0].startswith(f"{root}/") for s in doc["stats"]):
            return p, doc
    return None


def _uses(co: Checkout, env: dict, barrier: threading.Barrier, other: Path) -> None:
    """Every way to compile, then build and validate, in `co`, one after another (the other checkout does
    the same at the same time); and `co`'s launcher run from inside the `other` checkout's root, whose
    `toolchain/` must not be the one run (the launcher's interpreter keeps the working directory off
    sys.path)."""
    x, py = co.root, str(co.python)

    def run(name: str, *argv, cwd: Path = co.work, **extra: str) -> None:
        co.runs[name] = subprocess.run([str(a) for a in argv], cwd=cwd, env={**env, **extra}, capture_output=True,
                                       text=True, timeout=300)

    barrier.wait(timeout=60)  # both first compiles at once: both start a server into one directory
    run("launcher", x / "prism", "compile", "cube.glsl", "-o", "launcher")
    run("launcher again", x / "prism", "compile", "cube.glsl", "-o", "launcher")
    deadline = time.monotonic() + 60
    while _record_of(Path(env["XDG_RUNTIME_DIR"]), x) is None and time.monotonic() < deadline:
        time.sleep(0.1)
    run("served", x / "prism", "compile", "cube.glsl", "-o", "served", "--no-cache")
    run("oneshot", x / "prism", "compile", "--no-daemon", "--no-cache", "cube.glsl", "-o", "oneshot")
    run("nodaemon", x / "prism", "compile", "cube.glsl", "-o", "nodaemon", PRISM_NO_DAEMON="1")
    # .venv's script and `python -m toolchain.cli`: each once to the server, once from the result cache
    run("script", x / ".venv" / "bin" / "prism", "compile", "cube.glsl", "-o", "script", "--no-cache")
    run("script cached", x / ".venv" / "bin" / "prism", "compile", "cube.glsl", "-o", "script-cached")
    run("module", py, "-m", "toolchain.cli", "compile", "cube.glsl", "-o", "module")
    run("module served", py, "-m", "toolchain.cli", "compile", "cube.glsl", "-o", "module-served", "--no-cache")
    run("library", py, "-c", LIBRARY)
    run("version", x / "prism", "--version")
    run("script version", x / ".venv" / "bin" / "prism", "--version")
    run("build", x / "prism", "build", "--no-progress", cwd=co.work / "proj")
    run("validate", x / "prism", "validate", "cube.glsl", "--renderers", "lavapipe", "--targets", "spirv",
        "-o", "val")
    run("inside the other", x / "prism", "compile", "--no-daemon", "--no-cache", co.work / "cube.glsl", "-o",
        co.work / "inside-other", cwd=other)
    run("version inside the other", x / "prism", "--version", cwd=other)


def _our_processes(runtime: Path) -> list[int]:
    """Processes whose environment names this test's runtime directory (its servers and their forks)."""
    mark, pids = f"XDG_RUNTIME_DIR={runtime}\0".encode(), []
    for d in os.listdir("/proc"):
        if d.isdigit() and int(d) != os.getpid():
            try:
                if mark in Path(f"/proc/{d}/environ").read_bytes():
                    pids.append(int(d))
            except OSError:
                pass
    return pids


def _stop(runtime: Path) -> None:
    for sig in (signal.SIGTERM, signal.SIGKILL):
        pids = _our_processes(runtime)
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + 10
        while pids and _our_processes(runtime) and time.monotonic() < deadline:
            time.sleep(0.1)


def _ready_stat(co: Checkout) -> tuple:
    st = (co.root / ".prism-ready").stat()
    return st.st_ino, st.st_mtime_ns


@pytest.fixture(scope="module")
def pair():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout: nothing to clone")
    base = Path(tempfile.mkdtemp(prefix="prism-two-"))
    runtime = Path(tempfile.mkdtemp(prefix="p2c", dir="/tmp"))  # short: AF_UNIX socket paths are limited
    seconds, t = {}, time.monotonic()
    try:
        a = Checkout("A", base / "a", base / "work-a")
        b = Checkout("B", base / "b", base / "work-b")
        for co in (a, b):
            co.cloned_ns = time.time_ns()
            _clone(co.root)
            _project(co.work)
        a.version = _version(a.root)
        edited = f"{a.version}+edited"
        vf = b.root / VERSION_FILE
        vf.write_text(vf.read_text().replace(f'"{a.version}"', f'"{edited}"'))
        b.version = _version(b.root)
        assert b.version == edited
        key = subprocess.run([str(a.root / "ci" / "native-cache"), "key"], cwd=a.root, env=_base_env(),
                             capture_output=True, text=True)
        where = subprocess.run([str(a.root / "ci" / "native-cache"), "root"], cwd=a.root, env=_base_env(),
                               capture_output=True, text=True)
        if not (Path(where.stdout.strip()) / key.stdout.strip() / "_native.abi3.so").is_file():
            pytest.skip("the native cache has no core for HEAD's native/ (ci/bootstrap would build it: minutes)")
        seconds["clone"], t = time.monotonic() - t, time.monotonic()
        with ThreadPoolExecutor(2) as pool:  # both set up at once, as two terminals would
            for co, r in zip((a, b), pool.map(_bootstrap, (a, b))):
                assert r.returncode == 0, f"ci/bootstrap of {co.name}: {r.stdout}{r.stderr}"
        for co in (a, b):
            co.ready_stat = _ready_stat(co)
        seconds["bootstrap"], t = time.monotonic() - t, time.monotonic()

        user = base / "home"
        cache = user / ".cache"
        env = {**_base_env(), "HOME": str(user), "XDG_CACHE_HOME": str(cache), "XDG_RUNTIME_DIR": str(runtime),
               "PRISM_DAEMON_IDLE": "120", "PRISM_COMPILE_EXPLAIN": "1"}
        barrier = threading.Barrier(2)
        with ThreadPoolExecutor(2) as pool:
            for f in [pool.submit(_uses, co, env, barrier, other.root) for co, other in ((a, b), (b, a))]:
                f.result()

        seconds["paths"], t = time.monotonic() - t, time.monotonic()
        # the same command in one directory: A, then B, then A again (the direct entries are per checkout)
        same = base / "same"
        _project(same)
        shared, shared_versions = {}, []
        for name, co in (("A", a), ("A again", a), ("B", b), ("A last", a)):
            shared[name] = subprocess.run([str(co.root / "prism"), "compile", "cube.glsl", "-o", "out"], cwd=same,
                                          env=env, capture_output=True, text=True, timeout=300)
            shared_versions.append(_manifest_version(same / "out"))

        seconds["same directory"] = time.monotonic() - t
        records, cmdlines = {}, {}
        for co in (a, b):
            found = _record_of(runtime, co.root)
            if found:
                records[co.name] = found[1]
                pid = found[1]["pid"]
                try:
                    cmdlines[co.name] = Path(f"/proc/{pid}/cmdline").read_bytes().decode().split("\0")[:-1]
                except OSError:
                    cmdlines[co.name] = []
        records["all"] = sorted(p.name for p in (runtime / f"prism-{os.getuid()}").glob("native-*.json"))
        yield Pair(a, b, runtime, cache / "prism", records, cmdlines, shared, shared_versions, seconds)
    finally:
        _stop(runtime)
        shutil.rmtree(runtime, ignore_errors=True)
        shutil.rmtree(base, ignore_errors=True)


def _path_line(line: str) -> bool:
    """A PRISM_COMPILE_EXPLAIN line naming the path taken (not the one printing the direct key's material)."""
    return line.startswith(EXPLAIN) and not line.startswith(EXPLAIN + "key ")


def _manifest_version(d: Path) -> str:
    return json.loads((d / "manifest.json").read_text())["versions"]["prism"]


def _ok(co: Checkout, name: str) -> subprocess.CompletedProcess:
    r = co.runs[name]
    assert r.returncode == 0, f"{co.name} {name}: {r.args}\n{r.stdout}{r.stderr}"
    return r


def _tree(d: Path) -> dict[str, bytes]:
    """Every output file below `d` but the manifest (it names the version, the options and the source)."""
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*"))
            if p.is_file() and p.name != "manifest.json"}


def assert_own_outputs(work: Path, version: str, foreign: str | None) -> int:
    """Every manifest.json below `work` says `version`, and no file there contains `foreign` (the other
    checkout's version, when given): the number of manifests."""
    manifests = sorted(work.rglob("manifest.json"))
    for m in manifests:
        got = json.loads(m.read_text())["versions"]["prism"]
        assert got == version, f"{m}: versions.prism is {got!r}, not {version!r}"
    for p in work.rglob("*"):
        if foreign is not None and p.is_file():
            assert foreign.encode() not in p.read_bytes(), f"{p} names the other checkout's version {foreign!r}"
    return len(manifests)


def test_both_checkouts_compile_build_and_validate_through_every_path(pair):
    for co in (pair.a, pair.b):
        for name in co.runs:
            _ok(co, name)
        for d in (*CLI_OUTPUTS, "library", "val/artifacts"):
            assert (co.work / d / "manifest.json").is_file(), f"{co.name}: no {d}/manifest.json"
        assert list((co.work / "proj" / "out").rglob("manifest.json")), f"{co.name}: prism build wrote nothing"
        assert "cells pass" in co.runs["validate"].stdout and co.runs["validate"].stdout.count("lavapipe/spirv/") >= 1


def test_every_output_carries_its_own_checkouts_version_only(pair):
    a, b = pair.a, pair.b
    # (A's "0.1.0" is part of B's "0.1.0+edited": B's files are judged by their manifests alone)
    for co, foreign in ((a, b.version), (b, None)):
        n = assert_own_outputs(co.work, co.version, foreign)
        assert n >= len(CLI_OUTPUTS) + 3, f"{co.name}: only {n} manifests"


def test_the_paths_compile_the_same_program(pair):
    """Apart from the manifest, every path writes the same files in both checkouts (the edit is the
    version only): the paths compared are really alike, not each checking something different."""
    ref = _tree(pair.a.work / "launcher")
    assert len(ref) >= 16, sorted(ref)
    for co in (pair.a, pair.b):
        for d in CLI_OUTPUTS:
            assert _tree(co.work / d) == ref, f"{co.name}: {d} differs from A's launcher compile"
        lib = _tree(co.work / "library")
        assert lib and all(ref[k] == v for k, v in lib.items() if k in ref) and set(lib) & set(ref)


def test_the_launchers_front_door_and_server_paths_were_taken(pair):
    """Which path answered each `./prism compile` (the front door's PRISM_COMPILE_EXPLAIN lines): a miss,
    then a direct hit, the checkout's own server, and none where it is switched off."""
    for co in (pair.a, pair.b):
        if not co.front.is_file():
            pytest.skip("no front door (cargo missing): ./prism compile runs the Python CLI")
        assert co.front.stat().st_mtime_ns > co.cloned_ns, "the front door was not built from the clone"
        said = {n: [ln.removeprefix(EXPLAIN) for ln in r.stderr.splitlines() if _path_line(ln)]
                for n, r in co.runs.items()}
        assert said["launcher"][0].startswith("direct: miss (no entry"), said["launcher"]
        assert said["launcher again"][0].startswith("direct: hit"), said["launcher again"]
        sock = pair.records[co.name]["socket"]
        assert f"server ({sock})" in said["served"], said["served"]
        assert "server: off (PRISM_NO_DAEMON or --no-daemon)" in said["oneshot"], said["oneshot"]
        assert "server: off (PRISM_NO_DAEMON or --no-daemon)" in said["nodaemon"], said["nodaemon"]


def test_each_checkout_has_its_own_server(pair):
    a, b = pair.records.get("A"), pair.records.get("B")
    assert a and b, f"records: {pair.records.get('all')}"
    assert len(pair.records["all"]) == 2, pair.records["all"]
    assert a["pid"] != b["pid"] and a["socket"] != b["socket"]
    for co in (pair.a, pair.b):
        rec = pair.records[co.name]  # (its files, `stats`, are all the checkout's: `_record_of`)
        assert pair.server_cmdlines[co.name][:4] == [str(co.python), "-P", "-m", "toolchain.daemon"], \
            pair.server_cmdlines[co.name]
        assert Path(rec["socket"]).parent == pair.runtime / f"prism-{os.getuid()}"  # the one runtime directory


def test_prism_version_and_the_library_are_each_checkouts_own(pair):
    for co in (pair.a, pair.b):
        for name in ("version", "script version", "version inside the other"):
            assert _ok(co, name).stdout.splitlines()[0] == f"prism {co.version}", co.runs[name].stdout
        lib = _ok(co, "library").stdout.split()
        assert lib == [str(co.root / "toolchain" / "__init__.py"), str(co.python)], lib


def test_one_directory_one_command_each_checkout_its_own_answer(pair):
    """The same `prism compile cube.glsl -o out` in one directory: A's, A's again (a direct hit), B's (a miss:
    the entry is A's), A's again (A's entry, not B's)."""
    for name, r in pair.shared.items():
        assert r.returncode == 0, f"{name}: {r.stderr}"
    assert pair.shared_versions == [pair.a.version, pair.a.version, pair.b.version, pair.a.version]
    if pair.a.front.is_file():
        first = {n: next(ln for ln in r.stderr.splitlines() if _path_line(ln)) for n, r in pair.shared.items()}
        assert first["A again"].startswith(EXPLAIN + "direct: hit"), first
        assert first["B"].startswith(EXPLAIN + "direct: miss (no entry"), first
        assert first["A last"].startswith(EXPLAIN + "direct: hit"), first


def test_shared_user_caches_and_no_second_set_up(pair):
    """Both checkouts used the one result cache (its direct entries name each checkout's files), and no
    `./prism` call found its checkout set up differently (ci/bootstrap did not run again: .prism-ready is
    the one the set-up wrote)."""
    entries = [json.loads(p.read_text()) for p in (pair.cache / "compile").rglob("direct/*/*.json")]
    roots = {str(co.root) for co in (pair.a, pair.b)
             if any(any(str(s[0]).startswith(f"{co.root}/") for s in e.get("stats", [])) for e in entries)}
    assert roots == {str(pair.a.root), str(pair.b.root)}, f"{len(entries)} direct entries; roots {roots}"
    for co in (pair.a, pair.b):
        assert _ready_stat(co) == co.ready_stat, f"{co.name}: .prism-ready was rewritten"


def test_the_edit_is_visible_so_the_check_can_fail(pair):
    """The negative control: the two checkouts do differ where the checks look, so the checks above
    cannot pass by comparing two identical checkouts — judged against the other's version, each fails."""
    a, b = pair.a, pair.b
    assert a.version != b.version and b.version == f"{a.version}+edited"
    assert _manifest_version(b.work / "launcher") == b.version != _manifest_version(a.work / "launcher")
    with pytest.raises(AssertionError):
        assert_own_outputs(b.work, a.version, None)
    with pytest.raises(AssertionError):
        assert_own_outputs(b.work, b.version, b.version)  # B's outputs contain B's edit (A's must not)
    assert (b.root / VERSION_FILE).read_text() != (a.root / VERSION_FILE).read_text()
