"""The native front door of `prism compile` (native/prism-compile, issue 20's cache-hit goal): an
unchanged compile is answered from the result cache's direct entries with no Python process, writing the
same tree, depfile and text as the Python CLI; anything it cannot prove (an edited source or @include, a
touched toolchain file, a damaged pack or entry, another environment or directory, an output it may not
replace) falls back to the Python CLI, which compiles or reports as before.

Each run is the real binary in a temporary directory with relative paths, with the environment `./prism`
gives it (PRISM_ROOT, PRISM_PY). A native answer is proven native by PRISM_PY=/bin/false: a hit succeeds
while a miss (which would run that "Python") fails; PRISM_COMPILE_EXPLAIN=1 says which path answered."""
from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT, SHADERS
from tests.test_compile_cache import INCLUDED  # a program with an @include

CRATE = ROOT / "native" / "prism-compile"
FRONT = CRATE / "target" / "release" / "prism-compile"
NOT_PYTHON = "/bin/false"  # as PRISM_PY: any run that reaches "Python" fails


@pytest.fixture(scope="module")
def front() -> Path:
    """The binary, built (incrementally) as ci/bootstrap builds it."""
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("cargo (Rust) is not installed, so native/prism-compile cannot be built here "
                    "(ci/bootstrap builds it wherever cargo is)")
    build = [cargo, "build", "--release", "--locked", "--offline", "-q"]
    r = subprocess.run(build, cwd=CRATE, capture_output=True, text=True, timeout=600)
    if r.returncode != 0:  # the crates not fetched yet (ci/bootstrap does the same)
        subprocess.run([cargo, "fetch", "--locked", "-q"], cwd=CRATE, capture_output=True, timeout=600)
        r = subprocess.run(build, cwd=CRATE, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    return FRONT


@pytest.fixture
def run(front, tmp_path):
    """run(cwd, *args, python=..., env=..., root=...) -> CompletedProcess of `prism-compile ARGS`."""
    cache = tmp_path / "cache"
    base = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}

    def _run(cwd: Path, *args: str, python: str = sys.executable, env: dict | None = None, root: Path = ROOT,
             umask: int | None = None, explain: bool = True, stdin: str | None = None):
        full = dict(base, PRISM_ROOT=str(root), PRISM_PY=python, PRISM_COMPILE_CACHE=str(cache),
                    PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0", **(env or {}))
        if explain:
            full["PRISM_COMPILE_EXPLAIN"] = "1"
        return subprocess.run([str(front), *args], cwd=cwd, env=full, capture_output=True, text=True, timeout=300,
                              input=stdin,
                              preexec_fn=(lambda: os.umask(umask)) if umask is not None else None)

    _run.cache = cache
    return _run


def explained(r) -> str:
    """What the direct path reports (PRISM_COMPILE_EXPLAIN), e.g. 'direct: hit; key …' (the server path
    adds its own line after a miss)."""
    lines = [ln for ln in r.stderr.splitlines() if ln.startswith("prism-compile: direct")]
    assert len(lines) == 1, r.stderr
    return lines[0].removeprefix("prism-compile: ")


def printed(r) -> str:
    """stderr without the EXPLAIN line."""
    return "".join(ln for ln in r.stderr.splitlines(keepends=True) if not ln.startswith("prism-compile: "))


def tree(d: Path) -> dict[str, tuple[bytes, int]]:
    """Every file and directory below `d`: (bytes, permission bits)."""
    return {p.relative_to(d).as_posix(): (p.read_bytes() if p.is_file() else b"", stat.S_IMODE(p.lstat().st_mode))
            for p in sorted(d.rglob("*"))}


@pytest.fixture
def project(tmp_path):
    p = tmp_path / "proj"
    p.mkdir()
    (p / "pyproject.toml").write_text("[project]\nname = 'x'\n")
    shutil.copy(SHADERS / "cube.glsl", p / "cube.glsl")
    shutil.copytree(SHADERS / "include", p / "include")
    (p / "p.glsl").write_text(INCLUDED)
    (p / "tint.glsl").write_text("#define TINT vec4(1.0, 0.0, 0.0, 1.0)\n")
    return p


def python_cli(cwd: Path, *args: str, umask: int | None = None) -> subprocess.CompletedProcess:
    """The Python CLI itself, uncached: the reference a native answer must equal."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    return subprocess.run([sys.executable, "-S", "-c", "import sys; from toolchain.cli import main; sys.exit(main())",
                           "compile", *args], cwd=cwd, env=env, capture_output=True, text=True, timeout=300,
                          preexec_fn=(lambda: os.umask(umask)) if umask is not None else None)


def test_a_hit_is_native_and_writes_what_python_writes(run, project):
    ref = python_cli(project, "cube.glsl", "-o", "ref", umask=0o027)
    assert ref.returncode == 0, ref.stderr
    first = run(project, "cube.glsl", "-o", "out", umask=0o027)
    assert first.returncode == 0 and explained(first).startswith("direct: miss (no entry"), first.stderr
    for _ in range(2):  # a second hit replaces the tree the first one wrote
        hit = run(project, "cube.glsl", "-o", "out", python=NOT_PYTHON, umask=0o027)
        assert hit.returncode == 0 and explained(hit).startswith("direct: hit"), hit.stderr
        assert tree(project / "out") == tree(project / "ref")
        assert printed(hit) == printed(first) == ref.stderr.replace("-> ref", "-> out")
    assert stat.S_IMODE((project / "out").stat().st_mode) == stat.S_IMODE((project / "ref").stat().st_mode) == 0o750
    quiet = run(project, "cube.glsl", "-o", "out", python=NOT_PYTHON, explain=False)  # just what Python prints
    assert quiet.returncode == 0 and quiet.stderr == ref.stderr.replace("-> ref", "-> out") and quiet.stdout == ""
    assert not [p for p in project.iterdir() if p.name.startswith(".out.")]  # no temporary left beside it
    miss = run(project, "cube.glsl", "-o", "other", python=NOT_PYTHON)  # another command line: not native
    assert miss.returncode == 1 and not (project / "other").exists()


def test_quiet_and_json_are_replayed_exactly(run, project):
    for args, want in ((["-q"], ""), (["--errfmt", "json", "-q"], '{"diagnostics": []}\n')):
        assert run(project, "cube.glsl", "-o", "q", "--targets", "spirv", *args).returncode == 0
        hit = run(project, "cube.glsl", "-o", "q", "--targets", "spirv", *args, python=NOT_PYTHON, explain=False)
        assert hit.returncode == 0 and hit.stderr == want and hit.stdout == ""
    ref = python_cli(project, "cube.glsl", "-o", "q", "--targets", "spirv", "--errfmt", "json")
    assert run(project, "cube.glsl", "-o", "q", "--targets", "spirv", "--errfmt", "json").returncode == 0
    hit = run(project, "cube.glsl", "-o", "q", "--targets", "spirv", "--errfmt", "json", python=NOT_PYTHON, explain=False)
    assert hit.returncode == 0 and hit.stderr == ref.stderr and json.loads(hit.stderr)["summary"].endswith("-> q")


def test_the_depfile_is_written_as_python_writes_it(run, project):
    ref = python_cli(project, "p.glsl", "-o", "ref", "--targets", "glsl330", "-MD")
    assert ref.returncode == 0, ref.stderr
    assert run(project, "p.glsl", "-o", "out", "--targets", "glsl330", "-MD").returncode == 0
    (project / "out.d").unlink()
    hit = run(project, "p.glsl", "-o", "out", "--targets", "glsl330", "-MD", python=NOT_PYTHON)
    assert hit.returncode == 0 and explained(hit).startswith("direct: hit"), hit.stderr
    text = (project / "out.d").read_text()
    assert text == (project / "ref.d").read_text().replace("ref/manifest.json", "out/manifest.json")
    assert f"{project}/tint.glsl" in text and f"{project}/p.glsl" in text
    assert tree(project / "out") == tree(project / "ref")


def _entries(cache: Path) -> list[Path]:
    return sorted((cache / "direct").rglob("*.json"))


@pytest.mark.parametrize("change", ["source", "include"])
def test_an_edited_source_or_include_falls_back_and_compiles_anew(run, project, change):
    args = ("p.glsl", "-o", "out", "--targets", "glsl330")
    assert run(project, *args).returncode == 0
    if change == "source":
        (project / "p.glsl").write_text(INCLUDED.replace("frag = TINT;", "frag = TINT * 0.25;"))
        new = "0.25"
    else:
        (project / "tint.glsl").write_text("#define TINT vec4(0.0, 0.5, 0.0, 1.0)\n")
        new = "0.5"
    assert run(project, *args, python=NOT_PYTHON).returncode == 1  # not answered natively
    r = run(project, *args)
    changed = "tint.glsl" if change == "include" else "p.glsl"
    assert r.returncode == 0 and f"{changed} changed" in explained(r), r.stderr
    assert new in (project / "out" / "p.frag.glsl330.glsl").read_text()
    hit = run(project, *args, python=NOT_PYTHON)  # the new compile left a new entry
    assert hit.returncode == 0 and new in (project / "out" / "p.frag.glsl330.glsl").read_text()


def test_a_touched_toolchain_module_falls_back(run, project, tmp_path):
    """An install of its own (a copy of the checkout's package and profiles): touching one module (same
    bytes, new stat) is a miss; Python's result cache, keyed on content, answers and records it anew."""
    inst = tmp_path / "inst"
    for d in ("toolchain", "targets", "prism_runtime"):
        shutil.copytree(ROOT / d, inst / d, ignore=shutil.ignore_patterns("__pycache__"))
    args = ("cube.glsl", "-o", "out", "--targets", "spirv")
    assert run(project, *args).returncode == 0  # the checkout's entry answers no other install
    assert run(project, *args, root=inst, python=NOT_PYTHON).returncode == 1
    assert run(project, *args, root=inst, env={"PYTHONPATH": str(inst)}).returncode == 0
    assert run(project, *args, root=inst, python=NOT_PYTHON, env={"PYTHONPATH": str(inst)}).returncode == 0
    module = inst / "toolchain" / "commands" / "compile.py"
    st = module.stat()
    os.utime(module, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))
    assert run(project, *args, root=inst, python=NOT_PYTHON, env={"PYTHONPATH": str(inst)}).returncode == 1
    r = run(project, *args, root=inst, env={"PYTHONPATH": str(inst)})
    assert r.returncode == 0 and "the toolchain's files changed" in explained(r), r.stderr
    assert run(project, *args, root=inst, python=NOT_PYTHON, env={"PYTHONPATH": str(inst)}).returncode == 0


def test_a_tampered_pack_is_never_served(run, project):
    args = ("cube.glsl", "-o", "out", "--targets", "glsl330")
    assert run(project, *args).returncode == 0
    good = tree(project / "out")
    [pack] = list((run.cache / "objects").rglob("*.pack"))
    data = bytearray(pack.read_bytes())
    i = data.index(b"#version")  # inside a stage file's bytes, not the header
    data[i + 1] ^= 0x20
    pack.write_bytes(bytes(data))
    assert run(project, *args, python=NOT_PYTHON).returncode == 1
    r = run(project, *args)
    assert r.returncode == 0 and "damaged" in explained(r) and tree(project / "out") == good, r.stderr


@pytest.mark.parametrize("damage", ["not json", "wrong shape", "unsafe out", "short hash"])
def test_a_tampered_entry_is_a_miss(run, project, damage):
    args = ("cube.glsl", "-o", "out", "--targets", "glsl330")
    assert run(project, *args).returncode == 0
    good = tree(project / "out")
    [entry] = _entries(run.cache)
    doc = json.loads(entry.read_text())
    if damage == "not json":
        entry.write_text(entry.read_text()[:-5])
    elif damage == "wrong shape":
        entry.write_text(json.dumps(dict(doc, deps="cube.glsl")))
    elif damage == "unsafe out":
        entry.write_text(json.dumps(dict(doc, out="")))
    else:
        entry.write_text(json.dumps(dict(doc, deps=[[doc["deps"][0][0], doc["deps"][0][1][:10]]])))
    assert run(project, *args, python=NOT_PYTHON).returncode == 1
    r = run(project, *args)
    assert r.returncode == 0 and "entry" in explained(r) and tree(project / "out") == good, r.stderr
    assert run(project, *args, python=NOT_PYTHON).returncode == 0  # Python's hit wrote a good entry again


@pytest.mark.parametrize("env", [{"NO_COLOR": "1"}, {"PRISM_TARGETS_DIR": str(ROOT / "targets")}, {"TERM": "dumb"}])
def test_a_changed_relevant_variable_is_another_entry(run, project, env):
    args = ("cube.glsl", "-o", "out", "--targets", "spirv")
    assert run(project, *args).returncode == 0
    assert run(project, *args, python=NOT_PYTHON, env=env).returncode == 1
    r = run(project, *args, env=env)
    assert r.returncode == 0 and explained(r).startswith("direct: miss (no entry"), r.stderr
    assert len(_entries(run.cache)) == 2
    assert run(project, *args, python=NOT_PYTHON, env={"PRISM_COMPILE_EXPLAIN": "0"}, explain=False).returncode == 0


def test_another_working_directory_is_another_entry(run, project, tmp_path):
    args = ("cube.glsl", "-o", "out", "--targets", "spirv")
    assert run(project, *args).returncode == 0
    other = tmp_path / "other"
    shutil.copytree(project, other, ignore=shutil.ignore_patterns("out"))
    assert run(other, *args, python=NOT_PYTHON).returncode == 1
    r = run(other, *args)
    assert r.returncode == 0 and (other / "out" / "manifest.json").is_file(), r.stderr


@pytest.mark.parametrize("block", ["file", "foreign directory", "symlink"])
def test_an_output_prism_may_not_replace_is_reported_by_python(run, project, block):
    args = ("cube.glsl", "-o", "out", "--targets", "spirv")
    assert run(project, *args).returncode == 0
    shutil.rmtree(project / "out")
    if block == "file":
        (project / "out").write_text("mine")
    elif block == "foreign directory":
        (project / "out").mkdir()
        (project / "out" / "notes.txt").write_text("mine")
    else:
        (project / "elsewhere").mkdir()
        (project / "out").symlink_to("elsewhere")
    assert run(project, *args, python=NOT_PYTHON).returncode == 1
    r = run(project, *args)
    ref = python_cli(project, *args)
    assert r.returncode == ref.returncode == 1 and "direct: miss (output" in explained(r), r.stderr
    assert printed(r) == ref.stderr and printed(r).startswith("out: error: output ")
    assert (project / "out").is_symlink() or (project / "out").is_dir() or (project / "out").read_text() == "mine"
    if block == "foreign directory":
        assert (project / "out" / "notes.txt").read_text() == "mine"


def test_stdin_single_file_no_cache_and_failures_leave_no_entry(run, project):
    source = INCLUDED.replace("@include tint.glsl\n", "#define TINT vec4(1.0)\n")
    for _ in range(2):
        r = run(project, "-", "-o", "s", "--targets", "spirv", stdin=source)
        assert r.returncode == 0 and (project / "s" / "manifest.json").is_file(), r.stderr
    (project / "a.vert").write_text("#version 450\nvoid main() { gl_Position = vec4(0.0); }\n")
    assert run(project, "a.vert", "-o", "a.spv").returncode == 0 and (project / "a.spv").is_file()
    assert run(project, "cube.glsl", "-o", "out", "--targets", "spirv", "--no-cache").returncode == 0
    (project / "bad.glsl").write_text(INCLUDED.replace("@include tint.glsl\n", ""))  # TINT undefined
    assert run(project, "bad.glsl", "-o", "bad", "--targets", "spirv").returncode == 1
    assert _entries(run.cache) == []
    r = run(project, "cube.glsl", "-o", "out", "--targets", "spirv", "--no-cache", python=NOT_PYTHON)
    assert r.returncode == 1 and explained(r) == "direct: miss (--no-cache)"


def test_python_and_the_binary_compute_one_key(run, project):
    """compile_cache.direct_key in the Python the binary falls back to (PYTHONPATH led by the checkout, as
    python.rs sets it) names the entry the binary reads."""
    args = ["cube.glsl", "-o", "out", "--targets", "spirv", "-D", "X=a b"]
    r = run(project, *args, env={"PYTHONPATH": "/nowhere"})
    rust_key = explained(r).rsplit("key ", 1)[1].rstrip(")")
    probe = "import sys; from toolchain.build import compile_cache as c; print(c.direct_key(sys.argv[1:]))"
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    env.update(PRISM_COMPILE_CACHE=str(run.cache), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0",
               PYTHONPATH=f"{ROOT}:/nowhere", PRISM_ROOT="ignored", PRISM_PY="ignored")
    py = subprocess.run([sys.executable, "-c", probe, *args], cwd=project, env=env, capture_output=True, text=True)
    assert py.returncode == 0, py.stderr
    assert py.stdout.strip() == rust_key
    assert [p.stem for p in _entries(run.cache)] == [rust_key]


def test_the_launcher_runs_the_binary(front, project, tmp_path):
    ready = subprocess.run(["bash", "-c", '. ci/ready && prism_ready "$PWD"'], cwd=ROOT)
    if ready.returncode != 0:
        pytest.skip("this checkout is not set up (./prism would run ci/bootstrap first): run ci/bootstrap")
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    env.update(PRISM_COMPILE_CACHE=str(tmp_path / "cache"), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0",
               PRISM_COMPILE_EXPLAIN="1")
    runs = [subprocess.run([str(ROOT / "prism"), "compile", "cube.glsl", "-o", "out", "--targets", "spirv"],
                           cwd=project, env=env, capture_output=True, text=True, timeout=300) for _ in range(2)]
    assert [r.returncode for r in runs] == [0, 0], runs[0].stderr
    assert explained(runs[0]).startswith("direct: miss (no entry") and explained(runs[1]).startswith("direct: hit")
    help_ = subprocess.run([str(ROOT / "prism"), "--help"], env=env, capture_output=True, text=True, timeout=120)
    assert help_.returncode == 0 and "prism-compile" not in help_.stderr + help_.stdout


def test_the_launcher_runs_python_when_the_binary_is_missing(project, tmp_path):
    """A checkout without native/prism-compile built (no cargo): `./prism compile` is the Python CLI."""
    co = tmp_path / "checkout"
    (co / "ci").mkdir(parents=True)
    shutil.copy(ROOT / "prism", co / "prism")
    for f in ("ready", "native-cache"):
        shutil.copy(ROOT / "ci" / f, co / "ci" / f)
    (co / "ci" / "bootstrap").write_text("#!/bin/sh\necho 'the set-up was not recorded: ci/bootstrap ran' >&2\nexit 1\n")
    (co / "ci" / "bootstrap").chmod(0o755)
    (co / "native" / "prism-compile").mkdir(parents=True)
    for d in ("toolchain", "targets", "prism_runtime", "pyproject.toml", "native/Cargo.toml", "native/Cargo.lock",
              "native/build.rs", "native/src", "native/prism-compile/Cargo.toml", "native/prism-compile/Cargo.lock",
              "native/prism-compile/src", "native/vendor",
              "native/patches"):  # what ci/ready's facts name, but the binary
        (co / d).symlink_to(ROOT / d)
    write = subprocess.run(["bash", "-c", f'. ci/ready && prism_ready_write "$PWD" {sys.executable}'], cwd=co)
    assert write.returncode == 0
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    env.update(PRISM_COMPILE_CACHE=str(tmp_path / "cache"), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0",
               PRISM_COMPILE_EXPLAIN="1")
    for _ in range(2):  # a compile, then the Python result cache's hit
        r = subprocess.run([str(co / "prism"), "compile", "cube.glsl", "-o", "out", "--targets", "spirv"],
                           cwd=project, env=env, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0 and r.stderr.startswith("prism: cube.glsl: 1 program(s)"), r.stderr
        assert "prism-compile" not in r.stderr and (project / "out" / "manifest.json").is_file()


def _checkout_with_front_door(front: Path, co: Path) -> None:
    """A checkout whose set-up is recorded (ci/ready's facts) with the front door built, ci/bootstrap a stub
    that says it ran and fails; its native/prism-compile/src a copy of its own (a file may be added)."""
    (co / "ci").mkdir(parents=True)
    shutil.copy(ROOT / "prism", co / "prism")
    for f in ("ready", "native-cache"):
        shutil.copy(ROOT / "ci" / f, co / "ci" / f)
    (co / "ci" / "bootstrap").write_text("#!/bin/sh\necho 'the set-up changed: ci/bootstrap ran' >&2\nexit 1\n")
    (co / "ci" / "bootstrap").chmod(0o755)
    (co / "native" / "prism-compile" / "target" / "release").mkdir(parents=True)
    shutil.copy(front, co / "native" / "prism-compile" / "target" / "release" / "prism-compile")
    shutil.copytree(CRATE / "src", co / "native" / "prism-compile" / "src")
    for d in ("toolchain", "targets", "prism_runtime", "pyproject.toml", "native/Cargo.toml", "native/Cargo.lock",
              "native/build.rs", "native/src", "native/prism-compile/Cargo.toml", "native/prism-compile/Cargo.lock",
              "native/vendor", "native/patches"):
        (co / d).symlink_to(ROOT / d)
    write = subprocess.run(["bash", "-c", f'. ci/ready && prism_ready_write "$PWD" {sys.executable}'], cwd=co)
    assert write.returncode == 0


@pytest.mark.parametrize("change", ["touch a fact", "add a file where ci/ready globs"])
def test_the_front_door_checks_the_set_up_and_hands_back_when_it_changed(front, project, tmp_path, change):
    """`./prism compile` goes to the front door at once, which checks ci/ready's facts itself: while they
    hold, no ci/bootstrap; once one differs (a fact's file touched, a file added in a globbed directory),
    ./prism runs again and its own check runs ci/bootstrap."""
    co = tmp_path / "checkout"
    _checkout_with_front_door(front, co)
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    env.update(PRISM_COMPILE_CACHE=str(tmp_path / "cache"), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0",
               PRISM_COMPILE_EXPLAIN="1")
    cmd = [str(co / "prism"), "compile", "cube.glsl", "-o", "out", "--targets", "spirv"]
    r = subprocess.run(cmd, cwd=project, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and "ci/bootstrap ran" not in r.stderr, r.stderr
    assert explained(r).startswith("direct: miss")  # the front door answered (then Python compiled)
    if change == "touch a fact":
        os.utime(co / "ci" / "ready")
    else:
        (co / "native" / "prism-compile" / "src" / "new.rs").write_text("// a new module\n")
    r = subprocess.run(cmd, cwd=project, env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 1 and "the set-up changed: ci/bootstrap ran" in r.stderr, r.stderr
    assert "prism-compile: direct" not in r.stderr  # nothing was served from the unchecked set-up
