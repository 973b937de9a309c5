"""The CMake module takes stage-file pairs: `lit.vert` + `lit.frag` (and GL-style `lit.vs` + `lit.fs`) are
one source, compiled by one command with both inputs, rebuilt when either changes (issue #17). Real
CMake + Ninja, configured from a temporary directory with relative source paths."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.conftest import ROOT, SHADERS

pytestmark = pytest.mark.skipif(shutil.which("cmake") is None or shutil.which("ninja") is None,
                                reason="cmake or ninja not installed (ci/bootstrap installs both)")

VERT = ("#version 450\nlayout(location=0) in vec2 p;\nlayout(location=0) out vec2 uv;\n"
        "void main(){ uv = p; gl_Position = vec4(p, 0.0, 1.0); }\n")
FRAG = ("#version 450\nlayout(location=0) in vec2 uv;\nlayout(location=0) out vec4 c;\n"
        "void main(){ c = vec4(uv, 0.0, 1.0); }\n")


def _env() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    env["PRISM_NO_DAEMON"] = "1"
    return env


def _run(args, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(args, cwd=cwd, capture_output=True, text=True, env=_env(), timeout=180)


def test_stage_pairs_are_one_command(tmp_path):
    src = tmp_path / "src"
    (src / "shaders").mkdir(parents=True)
    (src / "shaders/scene.vert").write_text(VERT)
    (src / "shaders/scene.frag").write_text(FRAG)
    for f in ("lit.vs", "lit.fs"):
        shutil.copy(SHADERS / "gl" / f, src / "shaders" / f)
    shutil.copy(SHADERS / "cube.glsl", src / "shaders/cube.glsl")
    (src / "CMakeLists.txt").write_text(f"""cmake_minimum_required(VERSION 3.20)
project(demo NONE)
list(APPEND CMAKE_MODULE_PATH "{ROOT / 'cmake'}")
include(PrismShaders)
prism_add_shaders(TARGET game_shaders ALL
                  SOURCES shaders/scene.vert shaders/scene.frag shaders/lit.vs shaders/lit.fs shaders/cube.glsl
                  TARGETS spirv wgsl)
""")
    cfg = _run(["cmake", "-S", "src", "-B", "b", "-G", "Ninja", f"-DPRISM_COMMAND={sys.executable};-m;toolchain.cli"],
               tmp_path)
    assert cfg.returncode == 0, cfg.stdout + cfg.stderr
    assert "already has a custom rule" not in cfg.stderr

    def cbuild() -> str:
        r = _run(["cmake", "--build", "b"], tmp_path)
        assert r.returncode == 0, r.stdout + r.stderr
        return r.stdout

    out = cbuild()
    assert "compiling shaders/scene.vert + shaders/scene.frag" in out
    assert "compiling shaders/lit.vs + shaders/lit.fs" in out
    assert "compiling shaders/cube.glsl" in out
    for f in ("scene/scene.vert.spv", "scene/scene.frag.wgsl", "lit/manifest.json",
              "cube/cube.vert.wgsl"):
        assert (tmp_path / "b/shaders" / f).is_file(), f
    assert "no work to do" in cbuild()
    time.sleep(0.01)
    os.utime(src / "shaders/scene.frag")  # the second input of the pair is a dependency too
    out = cbuild()
    assert "compiling shaders/scene.vert + shaders/scene.frag" in out and "lit" not in out and "cube" not in out
    assert "no work to do" in cbuild()
