"""Shared test helpers: run the real `prism` CLI in a subprocess, write sources into tmp dirs."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# Tests compile for real: `prism compile`'s result cache (toolchain.build.compile_cache) stays off
# unless a test turns it on with a cache directory of its own.
os.environ.setdefault("PRISM_NO_CACHE", "1")
SHADERS = ROOT / "shaders"


def prism(*args: str, cwd: str | Path | None = None, timeout: float = 120, env: dict | None = None):
    """Run `python -m toolchain.cli ARGS` and return the CompletedProcess (text mode)."""
    full_env = dict(os.environ)
    full_env["PYTHONPATH"] = str(ROOT) + os.pathsep + full_env.get("PYTHONPATH", "")
    full_env.setdefault("PRISM_NO_DAEMON", "1")  # tests compile in-process unless they test the server
    if env:
        full_env.update(env)
    return subprocess.run([sys.executable, "-m", "toolchain.cli", *map(str, args)], cwd=cwd or ROOT,
                          capture_output=True, text=True, timeout=timeout, env=full_env)


def probe_compile(probe: str, cwd: Path, *args: str, **env: str):
    """Run `python -S -c PROBE compile ARGS` (a probe around the CLI's entry, which prints one JSON line
    last) from `cwd`, PRISM_* variables cleared but `env` (the result cache, if on, under cwd/cache):
    (the CompletedProcess, that JSON)."""
    import json

    full = {k: v for k, v in os.environ.items() if not k.startswith("PRISM_")}
    full.update(PYTHONPATH=str(ROOT), PRISM_COMPILE_CACHE=str(Path(cwd) / "cache"), **env)
    r = subprocess.run([sys.executable, "-S", "-c", probe, "compile", *args], cwd=cwd, env=full,
                       capture_output=True, text=True, timeout=120)
    return r, json.loads(r.stdout.strip().splitlines()[-1])


@pytest.fixture
def write(tmp_path):
    """write(name, text) -> Path: create a file under tmp_path (parents made)."""

    def _write(name: str, text: str | bytes) -> Path:
        p = tmp_path / name
        p.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_text(text)
        return p

    return _write
