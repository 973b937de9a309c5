"""One format definition for the native front door and the Python side (issue 33): `toolchain/native_format.json`
(docs/formats/direct-cache.md), read by Python at import and compiled into native/prism-compile. Each side
writes and the other reads: Python's compile stores the entry and pack the binary answers from, writing the
tree Python's own restore writes; the tree and depfile the binary writes are Prism's to Python; both compute
one key material; and neither side spells the definition's constants itself."""
from __future__ import annotations

import hashlib
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT
from tests.test_native_compile import NOT_PYTHON, explained, front, project, tree  # noqa: F401 (fixtures)
from toolchain import native_format
from toolchain.native_format import CACHE, DIRECT, SERVER, SPEC

UMASK = 0o027  # not the default: both sides must give the modes the umask gives
ARGS = ("p.glsl", "-o", "out", "--targets", "glsl330,spirv", "-MD")


def _env(cache: Path, **extra: str) -> dict:
    base = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_") and k != "PYTHONPATH"}
    return dict(base, PRISM_COMPILE_CACHE=str(cache), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0", **extra)


def _python(cwd: Path, cache: Path, *args: str) -> subprocess.CompletedProcess:
    """The Python CLI itself, with the result cache on (what the binary falls back to, run directly)."""
    return subprocess.run([sys.executable, "-S", "-c", "from toolchain.cli import run; run()", "compile", *args],
                          cwd=cwd, env=_env(cache, PYTHONPATH=str(ROOT)), capture_output=True, text=True,
                          timeout=300, preexec_fn=lambda: os.umask(UMASK))


def _native(front_bin: Path, cwd: Path, cache: Path, *args, env: dict | None = None) -> subprocess.CompletedProcess:
    """The binary, proven native: its "Python" is /bin/false, so only a direct hit succeeds."""
    full = _env(cache, PRISM_ROOT=str(ROOT), PRISM_PY=NOT_PYTHON, PRISM_COMPILE_EXPLAIN="1", **(env or {}))
    return subprocess.run([str(front_bin), *args], cwd=cwd, env=full, capture_output=True, timeout=60,
                          preexec_fn=lambda: os.umask(UMASK))


def _in(directory: Path, fn):
    """fn() run in `directory` under UMASK (what Python's writers see in a compile there)."""
    old, mask = os.getcwd(), os.umask(UMASK)
    os.chdir(directory)
    try:
        return fn()
    finally:
        os.chdir(old)
        os.umask(mask)


def _mode(p: Path) -> int:
    return p.lstat().st_mode & 0o7777


@pytest.fixture
def stored(project, tmp_path):
    """Python's compile of ARGS stored its pack and direct entry: (project, cache, entry, pack key)."""
    cache = tmp_path / "cache"
    r = _python(project, cache, *ARGS)
    assert r.returncode == 0, r.stderr
    [entry_path] = sorted((cache / DIRECT["dir"]).rglob("*.json"))
    entry = json.loads(entry_path.read_text())
    return project, cache, entry


def test_python_writes_what_the_definition_names(stored):
    """The entry's fields, in order, and the pack's magic and header are the definition's."""
    project, cache, entry = stored
    assert list(entry) == DIRECT["entry_fields"] and entry["format"] == DIRECT["format"]
    assert all(len(s) == len(DIRECT["stat_fields"]) for s in entry["stats"])
    pack = cache / SPEC["pack"]["dir"] / entry["pack"][:2] / f"{entry['pack']}{SPEC['pack']['suffix']}"
    data = pack.read_bytes()
    assert data.startswith(native_format.PACK_MAGIC)
    header = json.loads(data[len(native_format.PACK_MAGIC):data.index(b"\n", len(native_format.PACK_MAGIC))])
    assert list(header) == SPEC["pack"]["header_fields"]
    assert (project / "out" / native_format.MARKER).read_bytes() == native_format.MARKER_TEXT


def test_python_writes_the_binary_reads_the_tree_python_restores(front, stored):
    """(a) The binary answers Python's entry and pack and writes, file for file and mode for mode (the
    marker included), the tree and depfile Python's own restore of that pack writes."""
    from toolchain.build import compile_cache
    from toolchain.build.cache import Cache

    project, cache, entry = stored
    pack = Cache(cache).get(entry["pack"])
    assert pack is not None
    _in(project, lambda: compile_cache.restore(pack, "ref", "ref.d"))  # Python's restore
    hit = _native(front, project, cache, *ARGS)
    assert hit.returncode == 0 and explained(_Text(hit)).startswith("direct: hit"), hit.stderr
    assert tree(project / "out") == tree(project / "ref")
    assert {native_format.MARKER, "manifest.json", "p.vert.spv", "p.frag.glsl330.glsl"} <= set(tree(project / "ref"))
    assert (project / "out" / native_format.MARKER).read_bytes() == native_format.MARKER_TEXT
    assert _mode(project / "out") == _mode(project / "ref") == 0o750
    assert (project / "out.d").read_text() == (project / "ref.d").read_text().replace("ref/manifest.json",
                                                                                     "out/manifest.json")
    assert _mode(project / "out.d") == _mode(project / "ref.d") == 0o640
    assert not [p.name for p in project.iterdir() if p.name.startswith(".out")]  # no temporary left


def test_the_binary_writes_python_accepts(front, stored):
    """(b) The tree and depfile the binary wrote are Prism's to Python: replaceable, its restore and a new
    compile write into them, and the cache the binary read is still Python's to read."""
    from toolchain.artifact_files import check_outputs
    from toolchain.atomic import check_replaceable, is_owned
    from toolchain.build import compile_cache
    from toolchain.build.cache import Cache

    project, cache, entry = stored
    (project / "out.d").unlink()
    hit = _native(front, project, cache, *ARGS)
    assert hit.returncode == 0 and explained(_Text(hit)).startswith("direct: hit"), hit.stderr
    assert is_owned(project / "out")
    _in(project, lambda: (check_replaceable("out"), check_outputs("out", "out.d")))
    pack = Cache(cache).get(entry["pack"])
    assert pack is not None and json.loads(next((cache / DIRECT["dir"]).rglob("*.json")).read_text()) == entry
    assert _in(project, lambda: compile_cache.restore(pack, "out", "out.d")).endswith("-> out")
    r = _python(project, cache, "cube.glsl", "-o", "out", "--targets", "spirv", "-MD")
    assert r.returncode == 0, r.stderr
    assert (project / "out" / "cube.vert.spv").is_file() and not (project / "out" / "p.vert.spv").exists()
    assert "cube.glsl" in (project / "out.d").read_text()


class _Text:
    """A bytes CompletedProcess's stderr as text (for test_native_compile.explained)."""

    def __init__(self, r):
        self.stderr = r.stderr.decode("utf-8", "surrogateescape")


# (argv, environment, working directory below the project): spaces, an empty argument, non-UTF-8 bytes,
# PRISM_* and other variables, an empty and a set PYTHONPATH, no arguments at all, no locale at all (Python
# coerces it: LC_CTYPE=C.UTF-8 appears in its environment only) and LC_CTYPE set by hand
VECTORS = [
    (["cube.glsl", "-o", "out"], {}, "."),
    (["a b.glsl", "", "-DX=\u00e9", "--targets", "spirv"],
     {"PYTHONPATH": "", "LANG": "C.UTF-8", "PRISM_FOO": "1", "UNRELATED": "x", "TERM": "dumb"}, "."),
    ([b"\xff.glsl", "-o", "o u t"], {"PYTHONPATH": "/nowhere:/x", "NO_COLOR": "1", "PRISM_TARGETS_DIR": "/t"},
     "sub dir"),
    ([], {"PRISM_COMPILE_EXPLAIN": "1", "PRISM_PY": "x", "HOME": "/home/else"}, "."),
    (["cube.glsl"], {"LANG": "C", "LC_CTYPE": "C.UTF-8"}, "."),  # as Python's locale coercion sets it
    (["cube.glsl"], {"LC_ALL": "C.UTF-8", "LC_CTYPE": "C.UTF-8"}, "."),  # kept: LC_ALL is set
]


@pytest.mark.parametrize("argv,env,where", VECTORS)
def test_both_sides_compute_one_key_material(front, project, tmp_path, argv, env, where):
    """(c) The material (and so the key) the binary hashes equals `compile_cache.direct_material` in the
    Python it falls back to (PYTHONPATH led by the checkout, as python.rs sets it)."""
    cwd = project / where
    cwd.mkdir(exist_ok=True)
    cache = tmp_path / "empty-cache"
    base = {"PATH": os.environ["PATH"], "HOME": str(tmp_path), "PRISM_COMPILE_CACHE": str(cache),
            "PRISM_NO_DAEMON": "1"}
    rust_env = {**base, **env, "PRISM_ROOT": str(ROOT), "PRISM_PY": NOT_PYTHON, "PRISM_COMPILE_EXPLAIN": "1"}
    r = subprocess.run([str(front), *argv], cwd=cwd, env=rust_env, capture_output=True, timeout=60)
    lines = [ln for ln in r.stderr.decode().splitlines() if ln.startswith("prism-compile: key ")]
    assert len(lines) == 1, r.stderr
    key, material = re.fullmatch(r"prism-compile: key ([0-9a-f]{64}) of material ([0-9a-f]*)", lines[0]).groups()
    probe = "import os, sys; from toolchain.build import compile_cache as c; print(c.direct_material(sys.argv[1:]).hex())"
    user_path = env.get("PYTHONPATH")
    py_env = {**base, **env, "PRISM_ROOT": "ignored", "PRISM_PY": "ignored",
              "PYTHONPATH": str(ROOT) + (f":{user_path}" if user_path is not None else "")}
    py = subprocess.run([sys.executable, "-S", "-c", probe, *argv], cwd=cwd, env=py_env, capture_output=True,
                        timeout=60)
    assert py.returncode == 0, py.stderr
    want = bytes.fromhex(py.stdout.decode().strip())
    assert bytes.fromhex(material) == want and hashlib.sha256(want).hexdigest() == key
    assert want.startswith(DIRECT["format"].encode() + b"\0")


def test_neither_side_spells_the_definition():
    """(d) The definition's constants appear, as literals, in neither side's sources: a change to
    native_format.json changes both (Python reads it at import; cargo rebuilds on an include_str! change,
    and ci/ready counts the file among the facts that rebuild the binary)."""
    literals = [DIRECT["format"], SPEC["pack"]["magic"].strip(), native_format.MARKER,
                SPEC["output"]["marker_text"][:24], SERVER["answer_env"], SERVER["record_prefix"]]
    sources = sorted((ROOT / "native" / "prism-compile" / "src").glob("*.rs")) + sorted(
        p for p in (ROOT / "toolchain").rglob("*.py") if "__pycache__" not in p.parts)
    quoted = re.compile("|".join(rf"""b?["']{re.escape(s)}""" for s in literals))
    found = [f"{p.relative_to(ROOT)}: {m.group(0)}" for p in sources for m in quoted.finditer(p.read_text())]
    assert found == []
    assert "native_format.json" in (ROOT / "native" / "prism-compile" / "src" / "format.rs").read_text()
    assert "toolchain/native_format.json" in (ROOT / "ci" / "ready").read_text()


def test_the_definition_names_what_the_python_side_reads():
    """The switches and the server's record are the ones the CLI and the server use."""
    from toolchain import daemon

    compile_cli = (ROOT / "toolchain" / "commands" / "compile.py").read_text()
    assert f'"{CACHE["off_flag"]}"' in compile_cli and f'"{SERVER["off_flag"]}"' in compile_cli
    assert daemon.OFF_ENV == SERVER["off_env"] and daemon.ACCEPTED == SERVER["accepted"].encode()
    assert daemon.record_path().name.startswith(SERVER["record_prefix"])


def test_the_server_record_has_the_definition_fields(tmp_path):
    from toolchain import daemon

    record = tmp_path / "record.json"
    daemon._write_record(record, tmp_path / "sock", [])
    assert list(json.loads(record.read_text())) == SERVER["record_fields"]
