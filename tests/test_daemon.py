"""The warm compile server behind `prism compile`: same outputs and errors as a local compile."""
from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

from .conftest import SHADERS, prism

CUBE = SHADERS / "cube.glsl"


def _files(d):
    return {p.relative_to(d): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_server_answers_like_a_local_compile(tmp_path, write, monkeypatch, capfd):
    run = Path(tempfile.mkdtemp(prefix="prt", dir="/tmp"))  # short: AF_UNIX socket paths are limited
    env = {"PRISM_NO_DAEMON": "0", "XDG_RUNTIME_DIR": str(run), "PRISM_DAEMON_IDLE": "20"}
    r = prism("compile", CUBE, "-o", tmp_path / "cold", env=env)  # no server yet: local, then one starts
    assert r.returncode == 0, r.stderr
    sockets = []
    for _ in range(100):
        sockets = list(run.glob("prism-*/compile-*.sock"))
        if sockets:
            break
        time.sleep(0.1)
    assert sockets, "no compile server was started"
    time.sleep(0.5)
    # The server really answers (this is what the client does first): it writes to our stderr.
    from toolchain import daemon
    monkeypatch.setenv("XDG_RUNTIME_DIR", str(run))
    monkeypatch.chdir(tmp_path)
    answer = daemon.request([str(CUBE), "-o", "direct", "--no-cache"])
    assert answer == {"status": "exit", "code": 0}, answer
    assert (tmp_path / "direct" / "manifest.json").exists()
    assert capfd.readouterr().err.startswith(f"prism: {CUBE}: 1 program(s)")
    r = prism("compile", CUBE, "-o", tmp_path / "warm", env=env)
    assert r.returncode == 0, r.stderr
    local = prism("compile", CUBE, "-o", tmp_path / "local", "--no-daemon")
    assert local.returncode == 0
    strip = lambda fs: {k: v for k, v in fs.items() if k.name != "manifest.json"}  # noqa: E731
    assert strip(_files(tmp_path / "warm")) == strip(_files(tmp_path / "local")) != {}
    # Errors come back located, exit 1, nothing written — as locally.
    bad = write("bad.glsl", CUBE.read_text().replace("v_world = world.xyz;", "v_world = nope;"))
    r = prism("compile", bad, "-o", tmp_path / "bad", env=env)
    assert r.returncode == 1 and r.stderr.startswith(f"{bad}:31:") and "nope" in r.stderr
    assert not (tmp_path / "bad").exists()
    # Relative paths resolve against the client's working directory.
    r = prism("compile", "bad.glsl", "-o", "rel", env=env, cwd=tmp_path)
    assert r.returncode == 1 and r.stderr.startswith("bad.glsl:31:")
    ok = write("ok.glsl", CUBE.read_text())
    r = prism("compile", ok.name, "-o", "rel", env=env, cwd=tmp_path)
    assert r.returncode == 0 and (tmp_path / "rel" / "manifest.json").exists()


def test_no_daemon_starts_nothing(tmp_path):
    (tmp_path / "run").mkdir()
    env = {"PRISM_NO_DAEMON": "1", "XDG_RUNTIME_DIR": str(tmp_path / "run")}
    assert prism("compile", CUBE, "-o", tmp_path / "o", env=env).returncode == 0
    time.sleep(1.0)
    assert not list((tmp_path / "run").glob("prism-*/*.sock"))
    assert os.path.exists(tmp_path / "o" / "manifest.json")
