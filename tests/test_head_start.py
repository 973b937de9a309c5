"""toolchain.head_start: the one-shot compile's glslang texts made in the parent while it imports, and the
worker's and checker's one-shot tables built ahead from the source's words."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from tests.conftest import probe_compile

ROOT = Path(__file__).resolve().parent.parent
SHADERS = ROOT / "shaders"

# As the CLI's entry (`python -S -c … compile ARGS`): at the parent's first fork, which glslang warm-ups
# it has made and whether the head start's thread was joined. Prints one JSON line last.
PROBE = """
import json, os, sys
seen = {}
real_fork = os.fork
def fork():
    if "first" not in seen:
        nl = sys.modules.get("toolchain._native_loader")
        hs = sys.modules.get("toolchain.head_start")
        seen["first"] = {"warmed": sorted(list(k[:4]) + [bool(k[4])] for k in nl._warmed) if nl else [],
                         "joined": hs is not None and hs._join is None}
    return real_fork()
os.fork = fork
from toolchain.cli import main
rc = main()
print(json.dumps(seen))
sys.exit(rc)
"""


def _run(tmp_path: Path, *args: str, **env: str) -> tuple[subprocess.CompletedProcess, dict]:
    return probe_compile(PROBE, tmp_path, *args, **env)


def test_the_parent_makes_the_hub_texts_before_it_forks(tmp_path):
    (tmp_path / "cube.glsl").write_text((SHADERS / "cube.glsl").read_text())
    r, seen = _run(tmp_path, "cube.glsl", "-q", "-o", "out", PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    assert r.returncode == 0, r.stderr
    # the hub dialect's texts and its two stages' tables for the source's words, joined before the fork
    assert seen["first"] == {"warmed": [["vulkan", 450, False, "fragment", True], ["vulkan", 450, False, "vertex", True]],
                             "joined": True}
    assert (tmp_path / "out" / "cube.frag.glsl450.glsl").is_file()


def test_no_head_start_where_a_server_or_the_cache_may_answer(tmp_path):
    (tmp_path / "cube.glsl").write_text((SHADERS / "cube.glsl").read_text())
    r, seen = _run(tmp_path, "cube.glsl", "-q", "-o", "out", PRISM_NO_DAEMON="1")  # the cache is on
    assert r.returncode == 0, r.stderr
    assert seen["first"]["warmed"] == []


def test_a_wgsl_source_makes_no_glslang_texts(tmp_path):
    (tmp_path / "a.wgsl").write_text("@vertex fn vs() -> @builtin(position) vec4<f32> { return vec4<f32>(0.0); }\n"
                                     "@fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(1.0); }\n")
    r, seen = _run(tmp_path, "a.wgsl", "-q", "-o", "out", PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    assert r.returncode == 0, r.stderr
    assert seen["first"]["warmed"] == []


def test_hub_words_and_dialect(tmp_path):
    from toolchain.head_start import hub_dialect, hub_words, one_shot_only, source_guess

    (tmp_path / "a.frag").write_text("#version 460\nvoid main() {}\n")
    (tmp_path / "p.glsl").write_text("@vs vs\nvoid main() {}\n@end\n")
    assert hub_words([str(tmp_path / "a.frag")]) == ("#version 460\nvoid main() {}\n", ("fragment",))
    assert hub_words([str(tmp_path / "p.glsl")])[1] == ("vertex", "fragment")
    assert hub_words([str(tmp_path / "missing.vert")]) == ("", ("vertex",))
    assert hub_words([str(tmp_path)]) == ("", ("vertex", "fragment"))  # a directory is not read
    assert hub_dialect([str(tmp_path / "a.frag")]) == 460 and hub_dialect([str(tmp_path / "p.glsl")]) == 450
    assert source_guess(["-o", "out", "-D", "X", str(tmp_path / "p.glsl")]) == [str(tmp_path / "p.glsl")]
    assert source_guess(["-o", "out"]) == ["-"]
    env = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    os_environ = os.environ.copy()
    try:
        os.environ.clear()
        os.environ.update(env)
        assert not one_shot_only(["a.glsl"]) and not one_shot_only(["--no-daemon", "a.glsl"])
        assert one_shot_only(["--no-daemon", "--no-cache", "a.glsl"])
        os.environ.update(PRISM_NO_DAEMON="1", PRISM_NO_CACHE="0")
        assert not one_shot_only(["a.glsl"]) and one_shot_only(["a.glsl", "--no-cache"])
    finally:
        os.environ.clear()
        os.environ.update(os_environ)


def test_a_fork_waits_for_the_head_start_thread():
    """toolchain.forked never forks beside a running glslang thread of the head start: it joins it first."""
    code = """
import json, sys
from toolchain import head_start
from toolchain.forked import Child
head_start._join = head_start.warm_beside(450, "sin cos", ("vertex", "fragment"))
child = Child(lambda: None)
joined = head_start._join is None
child.join(timeout=10)
from toolchain import _native
print(json.dumps({"joined": joined, "code": child.exitcode, "tables": _native.glslang_one_shot(True)}))
"""
    r = subprocess.run([sys.executable, "-S", "-c", code], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout) == {"joined": True, "code": 0, "tables": 2}
