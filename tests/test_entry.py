"""toolchain.cli.run, the prism program's entry: main()'s status, and everything written is flushed, also
where `prism compile` leaves without the interpreter's teardown."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ENTRY = "from toolchain.cli import run; run()"


def _prism(tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    env.update(PYTHONPATH=str(ROOT), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    return subprocess.run([sys.executable, "-S", "-c", ENTRY, *args], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=120)


def test_a_compile_leaves_with_its_status_and_its_output_flushed(tmp_path):
    (tmp_path / "a.vert").write_text("#version 450\nlayout(location=0) in vec4 p;\nvoid main() { gl_Position = p; }\n")
    (tmp_path / "bad.vert").write_text("#version 450\nvoid main() { gl_Position = q; }\n")
    ok = _prism(tmp_path, "compile", "a.vert", "-o", "out")
    assert ok.returncode == 0 and ok.stderr.startswith("prism: a.vert: ") and ok.stderr.endswith("-> out\n")
    assert (tmp_path / "out" / "a.vert.spv").is_file()
    bad = _prism(tmp_path, "compile", "bad.vert", "-o", "out2", "--errfmt", "json")
    assert bad.returncode == 1 and bad.stderr.rstrip().endswith("}") and '"line": 2' in bad.stderr
    assert not (tmp_path / "out2").exists()


def test_other_commands_exit_as_usual(tmp_path):
    r = _prism(tmp_path, "--version")
    assert r.returncode == 0 and r.stdout.startswith("prism ") and "glslang" in r.stdout
    r = _prism(tmp_path, "no-such-command")
    assert r.returncode == 2 and "invalid choice" in r.stderr
