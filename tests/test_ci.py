"""The CI set-up (issues 10 and 20): ci/workflow.yml passes actionlint (and a broken copy does not),
the CI shell scripts pass shellcheck (which actionlint also runs on the workflow's steps); the merge job needs no Rust because `prism matrix merge` imports no native code (run with the native
core made unimportable); the native core's cache outside the clone (ci/native-cache), run in a
temporary copy of its layout with a fake native/ and a stand-in `cargo` that only counts builds:
the key follows every input, a cached library is reused without building, a damaged or
non-importing one is rebuilt, half-written entries are never used, old entries are pruned."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from .conftest import ROOT, SHADERS, prism

WORKFLOW = ROOT / "ci" / "workflow.yml"
NATIVE_SO = ROOT / "toolchain" / "_native.abi3.so"
LIB = "_native.abi3.so"


# --- actionlint -------------------------------------------------------------------------------------

def _actionlint() -> str:
    """actionlint as ci/bootstrap installs it (Go's bin directory), else from PATH; skip without Go."""
    go = shutil.which("go")
    if go:
        gobin = subprocess.run([go, "env", "GOBIN"], capture_output=True, text=True).stdout.strip()
        gobin = gobin or os.path.join(subprocess.run([go, "env", "GOPATH"], capture_output=True,
                                                     text=True).stdout.strip(), "bin")
        if os.access(os.path.join(gobin, "actionlint"), os.X_OK):
            return os.path.join(gobin, "actionlint")
    found = shutil.which("actionlint")
    if found:
        return found
    if not go:
        pytest.skip("Go is not installed (ci/bootstrap installs actionlint with `go install`)")
    pytest.fail("Go is installed but actionlint is not: run ci/bootstrap")


def test_workflow_passes_actionlint():
    r = subprocess.run([_actionlint(), str(WORKFLOW)], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout == "", r.stdout + r.stderr


@pytest.mark.parametrize("old, new, message", [
    ("--renderers ${{ matrix.renderer }}", "--renderers ${{ matrix.renderr }}", "renderr"),
    ("needs: render", "needs: rendr", "rendr"),
    ("runs-on: ubuntu-latest", "runs_on: ubuntu-latest", "runs_on"),
])
def test_actionlint_rejects_a_broken_workflow(tmp_path, old, new, message):
    text = WORKFLOW.read_text()
    assert old in text
    broken = tmp_path / "workflow.yml"
    broken.write_text(text.replace(old, new, 1))
    r = subprocess.run([_actionlint(), "workflow.yml"], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 1 and message in r.stdout, r.stdout + r.stderr


CI_SCRIPTS = ("ci/bootstrap", "ci/native-cache", "ci/ready", "ci/test", ".ci/run", "prism")


def test_ci_scripts_pass_shellcheck():
    shellcheck = shutil.which("shellcheck")
    assert shellcheck, "shellcheck is missing: run ci/bootstrap (a Debian package)"
    r = subprocess.run([shellcheck, *CI_SCRIPTS], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stdout + r.stderr


def test_shellcheck_rejects_a_broken_script(tmp_path):
    shellcheck = shutil.which("shellcheck")
    assert shellcheck, "shellcheck is missing: run ci/bootstrap (a Debian package)"
    text = (ROOT / "ci" / "native-cache").read_text()
    old = 'rm -rf "${root:?}/$K"'
    assert old in text
    broken = tmp_path / "native-cache"
    broken.write_text(text.replace(old, "rm -rf $root/$K"))  # unquoted: a space in the path deletes elsewhere
    r = subprocess.run([shellcheck, str(broken)], capture_output=True, text=True)
    assert r.returncode == 1 and "SC2086" in r.stdout, r.stdout + r.stderr


# --- the merge job without Rust ---------------------------------------------------------------------

def _jobs(text: str) -> dict[str, str]:
    """The workflow's jobs, name -> text (the jobs are the two-space-indented keys under `jobs:`)."""
    jobs: dict[str, str] = {}
    name = None
    for line in text.split("jobs:\n", 1)[1].splitlines():
        if line.startswith("  ") and not line.startswith("   ") and line.rstrip().endswith(":"):
            name = line.strip()[:-1]
            jobs[name] = ""
        elif name:
            jobs[name] += line + "\n"
    return jobs


def test_merge_job_installs_no_rust_and_render_jobs_use_the_native_cache():
    jobs = _jobs(WORKFLOW.read_text())
    assert set(jobs) == {"render", "merge"}
    assert "rustup" not in jobs["merge"] and "cargo" not in jobs["merge"]
    assert "ci/bootstrap --no-native" in jobs["merge"] and "prism matrix merge" in jobs["merge"]
    assert "rustup" in jobs["render"] and "ci/native-cache key" in jobs["render"]
    assert "key: prism-native-${{ steps.native.outputs.key }}" in jobs["render"]


BLOCK_NATIVE = '''import sys


class _NoNative:
    """tests/test_ci.py: the native core cannot be imported in this process."""

    def find_spec(self, name, path=None, target=None):
        if name == "toolchain._native":
            sys.stderr.write("BLOCKED toolchain._native\\n")
            raise ImportError("the native core is blocked by tests/test_ci.py")
        return None


sys.meta_path.insert(0, _NoNative())
'''


def test_matrix_merge_imports_no_native_code(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    for f in ("cube.glsl", "cube.scene.toml"):
        shutil.copy(SHADERS / f, src)
    parts = []
    for renderer in ("lavapipe", "osmesa"):
        part = tmp_path / f"part-{renderer}"
        r = prism("matrix", src, "-o", part, "--renderers", renderer, "--targets", "spirv,glsl330", "--frames", "0",
                  "--no-expectations", "--exit-zero", "-q", cwd=tmp_path)
        assert r.returncode == 0, r.stdout + r.stderr
        parts.append(part.name)
    block = tmp_path / "block"
    block.mkdir()
    (block / "sitecustomize.py").write_text(BLOCK_NATIVE)
    env = {"PYTHONPATH": f"{block}{os.pathsep}{ROOT}"}
    # the block works: a compile needs the native core and fails without it
    r = prism("compile", src / "cube.glsl", "--targets", "spirv", "-o", "out", cwd=tmp_path, env=env)
    assert r.returncode == 1 and "BLOCKED toolchain._native" in r.stderr and "native core is not built" in r.stderr
    r = prism("matrix", "merge", *parts, "-o", "merged", "--no-expectations", cwd=tmp_path, env=env)
    assert r.returncode == 0 and "BLOCKED" not in r.stderr, r.stdout + r.stderr
    cells = {c["key"]: c for c in json.loads((tmp_path / "merged" / "matrix.json").read_text())["cells"]}
    assert set(cells) == {"cube.glsl/cube/spirv/lavapipe/f0", "cube.glsl/cube/glsl330/osmesa/f0"}
    # the cross-renderer tier was judged again over both parts (images compared, no native code)
    gl = cells["cube.glsl/cube/glsl330/osmesa/f0"]
    assert gl["status"] == "pass" and gl["cross_status"] == "pass"
    assert gl["cross_reference"] == "cube.glsl/cube/spirv/lavapipe/f0"


# --- the native core's cache --------------------------------------------------------------------------

FAKE_CARGO = """#!/bin/sh
# tests/test_ci.py's cargo: reports a version; a build is logged and "produces" the library given
if [ "$1" = "-V" ]; then echo "cargo 0.0.0 (test stand-in)"; exit 0; fi
echo "$@" >> "$CARGO_LOG"
mkdir -p target/release && cp "$FAKE_BUILD_OUTPUT" target/release/lib_native.so
"""


class Checkout:
    """A temporary copy of the layout ci/native-cache works on: ci/native-cache, a small fake native/,
    toolchain/ as an empty package; its own cache directory; `cargo` is FAKE_CARGO."""

    def __init__(self, tmp: Path):
        self.root = tmp / "clone"
        (self.root / "ci").mkdir(parents=True)
        shutil.copy(ROOT / "ci" / "native-cache", self.root / "ci")
        self.native = self.root / "native"
        (self.native / "src").mkdir(parents=True)
        (self.native / "Cargo.toml").write_text('[package]\nname = "prism-native"\n')
        (self.native / "src" / "lib.rs").write_text("// the native core\n")
        (self.root / "toolchain").mkdir()
        (self.root / "toolchain" / "__init__.py").write_text("")
        self.so = self.root / "toolchain" / LIB
        self.cache = tmp / "cache"
        self.bin = tmp / "bin"
        self.bin.mkdir()
        (self.bin / "cargo").write_text(FAKE_CARGO)
        (self.bin / "cargo").chmod(0o755)
        self.log = tmp / "cargo.log"
        self.build_output = NATIVE_SO  # what the stand-in cargo "builds"
        self.env = {**os.environ, "PATH": f"{self.bin}{os.pathsep}{os.environ['PATH']}",
                    "PRISM_NATIVE_CACHE": str(self.cache), "CARGO_LOG": str(self.log)}
        for v in ("PRISM_NATIVE_SRC", "PRISM_NATIVE_CACHE_KEEP", "PYTHON", "RUSTFLAGS"):
            self.env.pop(v, None)

    def run(self, *args: str, env: dict | None = None) -> subprocess.CompletedProcess:
        return subprocess.run(["bash", str(self.root / "ci" / "native-cache"), *args], capture_output=True,
                              text=True, cwd=self.root,
                              env={**self.env, "FAKE_BUILD_OUTPUT": str(self.build_output), **(env or {})})

    def key(self, **env: str) -> str:
        r = self.run("key", env=env)
        assert r.returncode == 0 and len(r.stdout.strip()) == 64, r.stderr
        return r.stdout.strip()

    def builds(self) -> int:
        return len(self.log.read_text().splitlines()) if self.log.exists() else 0

    def entries(self) -> list[str]:
        return sorted(p.name for p in self.cache.iterdir()) if self.cache.exists() else []


@pytest.fixture
def clone(tmp_path) -> Checkout:
    if not NATIVE_SO.exists():
        pytest.fail(f"{NATIVE_SO} is missing: run ci/bootstrap")
    return Checkout(tmp_path)


def test_cache_key_follows_sources_toolchain_and_python_abi(clone, tmp_path):
    k = clone.key()
    assert clone.key() == k  # deterministic
    (clone.native / "target" / "release").mkdir(parents=True)
    (clone.native / "target" / "release" / "lib_native.so").write_bytes(b"build output")
    assert clone.key() == k  # build outputs are not sources
    seen = {k}

    (clone.native / "src" / "lib.rs").write_text("// the native core, edited\n")
    seen.add(clone.key())
    (clone.native / "src" / "shim.cpp").write_text("int x;\n")  # a new source file
    seen.add(clone.key())
    (clone.native / "src" / "shim.cpp").rename(clone.native / "src" / "shim2.cpp")  # a renamed one
    seen.add(clone.key())
    seen.add(clone.key(RUSTFLAGS="-C target-cpu=native"))
    rustc = clone.bin / "rustc"  # another Rust toolchain
    rustc.write_text("#!/bin/sh\necho 'rustc 0.0.0 (test stand-in)'\n")
    rustc.chmod(0o755)
    seen.add(clone.key())
    rustc.unlink()
    python = tmp_path / "python-other-abi"  # another Python ABI
    python.write_text("#!/bin/sh\necho cpython-399-test-stand-in\n")
    python.chmod(0o755)
    seen.add(clone.key(PYTHON=str(python)))
    assert len(seen) == 7


def test_cache_key_errors_are_one_line(clone, tmp_path):
    r = clone.run("key", env={"PRISM_NATIVE_SRC": str(tmp_path / "missing")})
    assert r.returncode == 1 and "native-cache: cannot compute the cache key" in r.stderr
    r = clone.run("store")
    assert r.returncode == 2 and "usage: ci/native-cache store SO" in r.stderr
    r = clone.run("install", "--loud")
    assert r.returncode == 2 and "usage: ci/native-cache install [--quiet]" in r.stderr
    r = clone.run("frobnicate")
    assert r.returncode == 2 and r.stderr.startswith("usage:")


def test_install_copies_a_cached_core_without_building(clone):
    r = clone.run("store", str(NATIVE_SO))
    assert r.returncode == 0, r.stderr
    key = clone.key()
    assert clone.entries() == [key]
    entry = clone.cache / key
    assert sorted(p.name for p in entry.iterdir()) == [LIB, "key.txt", "sha256"]
    assert "rustc" in (entry / "key.txt").read_text()

    r = clone.run("install")
    assert r.returncode == 0, r.stderr
    assert "copied from the cache" in r.stderr and clone.builds() == 0
    assert clone.so.read_bytes() == NATIVE_SO.read_bytes()
    assert (clone.native / "target" / ".prism-stamp").read_text().strip() == key
    # a second install finds everything current and says nothing
    r = clone.run("install")
    assert r.returncode == 0 and r.stderr == "" and clone.builds() == 0
    # --quiet silences the copy message too
    clone.so.unlink()
    r = clone.run("install", "--quiet")
    assert r.returncode == 0 and r.stderr == "" and clone.so.exists() and clone.builds() == 0


def test_install_builds_and_stores_when_native_changed(clone):
    assert clone.run("store", str(NATIVE_SO)).returncode == 0
    old = clone.key()
    (clone.native / "src" / "lib.rs").write_text("// changed\n")
    new = clone.key()
    r = clone.run("install")
    assert r.returncode == 0, r.stderr
    assert "building the native core" in r.stderr and clone.builds() == 1
    assert clone.log.read_text().split() == ["build", "--release", "--locked", "-q"]
    assert clone.so.read_bytes() == NATIVE_SO.read_bytes()
    assert clone.entries() == sorted([old, new])
    assert (clone.cache / new / LIB).read_bytes() == NATIVE_SO.read_bytes()


def test_a_cached_core_that_does_not_import_is_dropped_and_rebuilt(clone, tmp_path):
    junk = tmp_path / "junk.so"
    junk.write_bytes(b"\x7fELF but not a library")
    assert clone.run("store", str(junk)).returncode == 0  # intact by its checksum, yet not importable
    r = clone.run("install")
    assert r.returncode == 0, r.stderr
    assert "does not import: dropped it, rebuilding" in r.stderr and clone.builds() == 1
    assert clone.so.read_bytes() == NATIVE_SO.read_bytes()
    assert (clone.cache / clone.key() / LIB).read_bytes() == NATIVE_SO.read_bytes()  # replaced


def test_a_damaged_entry_is_a_miss_and_is_removed(clone):
    assert clone.run("store", str(NATIVE_SO)).returncode == 0
    cached = clone.cache / clone.key() / LIB
    cached.write_bytes(cached.read_bytes()[: 1 << 20])  # truncated after it was stored
    r = clone.run("restore", str(clone.so))
    assert r.returncode == 1 and "dropped a damaged cache entry" in r.stderr
    assert not clone.so.exists() and clone.entries() == []
    assert not list((clone.root / "toolchain").glob(".native.tmp.*"))
    r = clone.run("install")
    assert r.returncode == 0 and clone.builds() == 1 and clone.so.read_bytes() == NATIVE_SO.read_bytes()


def test_a_half_written_entry_is_never_used(clone, tmp_path):
    # what a store killed mid-copy leaves: its temporary directory, never the entry's name
    half = clone.cache / ".tmp.interrupted"
    half.mkdir(parents=True)
    (half / LIB).write_bytes(NATIVE_SO.read_bytes()[:4096])
    r = clone.run("restore", str(clone.so))
    assert r.returncode == 1 and not clone.so.exists()
    # a store that fails part-way (here: its input vanishes) leaves neither an entry nor a temporary
    r = clone.run("store", str(tmp_path / "vanished.so"))
    assert r.returncode != 0 and clone.entries() == [".tmp.interrupted"]
    # a completed store prunes temporaries older than an hour
    os.utime(half, (0, 0))
    assert clone.run("store", str(NATIVE_SO)).returncode == 0
    assert clone.entries() == [clone.key()]


def test_old_entries_are_pruned_newest_kept(clone, tmp_path):
    lib = tmp_path / "lib.so"  # only stored and restored here, never imported
    lib.write_bytes(b"a library")
    keys = []
    for i in range(4):
        (clone.native / "src" / "lib.rs").write_text(f"// version {i}\n")
        assert clone.run("store", str(lib), env={"PRISM_NATIVE_CACHE_KEEP": "2"}).returncode == 0
        keys.append(clone.key())
        os.utime(clone.cache / keys[-1], (1000 + i, 1000 + i))  # distinct ages, oldest first
    assert clone.entries() == sorted(keys[2:])
    # a restore counts as use: the restored entry outlives a newer, unused one
    (clone.native / "src" / "lib.rs").write_text("// version 2\n")
    assert clone.run("restore", str(clone.so)).returncode == 0  # version 2, older than 3, is now the newest
    (clone.native / "src" / "lib.rs").write_text("// version 4\n")
    assert clone.run("store", str(lib), env={"PRISM_NATIVE_CACHE_KEEP": "2"}).returncode == 0
    assert clone.entries() == sorted([keys[2], clone.key()])


def test_bootstrap_rejects_unknown_options():
    r = subprocess.run(["bash", str(ROOT / "ci" / "bootstrap"), "--frobnicate"], capture_output=True, text=True)
    assert r.returncode == 2 and "usage: ci/bootstrap [--quiet] [--no-native]" in r.stderr
