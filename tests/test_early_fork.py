"""The one-shot compile's worker forked before the command line is parsed (toolchain.build_one.fork_early):
only when no compile server and no result cache can answer, with the same outputs and messages, and
never left behind."""
from __future__ import annotations

import subprocess
from pathlib import Path

from tests.conftest import probe_compile

ROOT = Path(__file__).resolve().parent.parent
SHADERS = ROOT / "shaders"

# Run as the CLI: records what was imported at the first fork and the early worker's pid, then (after
# main returns) whether that worker is gone within 5 s. Prints one JSON line last.
PROBE = """
import json, os, sys, time
seen = {}
real_fork = os.fork
def fork():
    pid = real_fork()
    if pid and "first" not in seen:
        seen["first"] = sorted(m for m in sys.modules if m.startswith("toolchain"))
    return pid
os.fork = fork
import toolchain.build_one as bo
real_early = bo.fork_early
def early(args):
    real_early(args)
    seen["early"] = bo._early[0].proc.pid if bo._early else None
bo.fork_early = early
from toolchain.cli import main
try:
    rc = main(sys.argv[1:])
except SystemExit as exc:
    rc = exc.code
pid = seen.get("early")
if pid:
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline:
        try:
            done, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:
            done = pid
        if done:
            break
        time.sleep(0.01)
    seen["early_gone"] = bool(done)
print(json.dumps(seen))
sys.exit(rc)
"""


def _run(tmp_path: Path, *args: str, **env: str) -> tuple[subprocess.CompletedProcess, dict]:
    return probe_compile(PROBE, tmp_path, *args, **env)


def test_the_worker_forks_before_the_options_are_parsed_and_gives_the_same_outputs(tmp_path):
    (tmp_path / "cube.glsl").write_text((SHADERS / "cube.glsl").read_text())
    r, seen = _run(tmp_path, "cube.glsl", "-q", "-o", "early", PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    assert r.returncode == 0, r.stderr
    assert seen["early"] and seen["early_gone"]
    assert "toolchain.commands.compile" not in seen["first"]  # forked before the compile command's parser
    r2, seen2 = _run(tmp_path, "cube.glsl", "-q", "-o", "late", "--no-daemon")  # the cache may answer: no early fork
    assert r2.returncode == 0, r2.stderr
    assert seen2["early"] is None and "toolchain.commands.compile" in seen2["first"]
    early = sorted(p.relative_to(tmp_path / "early") for p in (tmp_path / "early").rglob("*") if p.is_file())
    late = sorted(p.relative_to(tmp_path / "late") for p in (tmp_path / "late").rglob("*") if p.is_file())
    assert early == late and len(early) > 10
    for rel in early:
        a, b = (tmp_path / "early" / rel).read_bytes(), (tmp_path / "late" / rel).read_bytes()
        assert a == b.replace(b"/late", b"/early").replace(b'"late', b'"early') or a == b, rel


def test_a_flag_turns_it_on_as_the_variables_do(tmp_path):
    (tmp_path / "cube.glsl").write_text((SHADERS / "cube.glsl").read_text())
    r, seen = _run(tmp_path, "cube.glsl", "-q", "--no-daemon", "--no-cache", "-o", "out")
    assert r.returncode == 0, r.stderr
    assert seen["early"] and seen["early_gone"] and (tmp_path / "out" / "cube.vert.spv").is_file()


def test_a_bad_command_line_leaves_no_worker_behind(tmp_path):
    r, seen = _run(tmp_path, "--no-such-flag", "x.glsl", PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    assert r.returncode == 2 and "unrecognized arguments: --no-such-flag" in r.stderr
    assert seen["early"] and seen["early_gone"]


def test_a_shader_error_is_reported_at_the_users_line(tmp_path):
    (tmp_path / "bad.glsl").write_text("@vs vs\nin vec4 position;\nvoid main() { gl_Position = positoin; }\n@end\n"
                                       "@fs fs\nout vec4 frag;\nvoid main() { frag = vec4(1.0); }\n@end\n"
                                       "@program bad vs fs\n")
    r, seen = _run(tmp_path, "bad.glsl", "-o", "out", PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    assert r.returncode == 1, r.stderr
    assert r.stderr.startswith("bad.glsl:3:") and "error:" in r.stderr and "positoin" in r.stderr
    assert "Traceback" not in r.stderr and not (tmp_path / "out").exists()
    assert seen["early"] and seen["early_gone"]


def test_a_single_file_output_takes_the_usual_worker(tmp_path):
    """-o FILE.wgsl (one output file) is not the one-shot directory compile: the early worker is dropped."""
    (tmp_path / "a.vert").write_text("#version 450\nlayout(location=0) in vec4 position;\n"
                                     "void main() { gl_Position = position; }\n")
    r, seen = _run(tmp_path, "a.vert", "-q", "-o", "a.wgsl", PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    assert r.returncode == 0, r.stderr
    assert seen["early"] and seen["early_gone"]
    assert "@vertex" in (tmp_path / "a.wgsl").read_text()
