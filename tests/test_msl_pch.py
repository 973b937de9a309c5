"""Issue 33: the MSL check reads the Metal stand-in as a precompiled header (toolchain/back/msl/pch.py),
built once per clang and stand-in under the cache directory — and a PCH never changes a verdict: a pass
with it is a pass, anything else is decided by the plain headers, and a corrupt, stale or wrong PCH is
never a refusal of valid MSL (clang's complaint about an unusable PCH deletes it; the next check builds
it again).
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

from toolchain.back.msl import check, pch, source, verdict
from toolchain.back.msl import clang as msl_clang

from .conftest import ROOT, prism

pytestmark = pytest.mark.skipif(msl_clang.clang() is None,
                                reason="clang is not installed (ci/bootstrap installs clang-14)")

VALID = """#pragma clang diagnostic ignored "-Wmissing-prototypes"

#include <metal_stdlib>
#include <simd/simd.h>

using namespace metal;

struct main0_out
{
    float4 frag_color [[color(0)]];
};

fragment main0_out main0()
{
    main0_out out = {};
    out.frag_color = float4(0.5, 0.25, 1.0, 1.0);
    return out;
}
"""
BAD = VALID.replace("float4(0.5, 0.25, 1.0, 1.0)", "float3x3(1.0)")  # a type error of the MSL's own
GAP = VALID.replace("using namespace metal;", "using namespace metal;\nstatic metal::imageblock<int> prism_gap;")
TEXTS = {"valid": VALID, "type error": BAD, "gap": GAP}


@pytest.fixture()
def cxx(tmp_path, monkeypatch) -> str:
    """clang and a fresh cache directory."""
    monkeypatch.setenv("PRISM_CACHE_DIR", str(tmp_path / "cache"))
    return msl_clang.clang()


def _pch_path(cxx: str) -> Path:
    return msl_clang.cache_root() / "msl-pch" / f"{pch.key(cxx, check._checker_key(cxx).hexdigest())}.pch"


def _verdict(cxx: str, text: str) -> verdict.Verdict:
    (returncode, stderr), = check._run(cxx, [source.prepare(text).text])
    return verdict.judge(stderr, returncode)


def _plain(cxx: str, text: str) -> tuple[verdict.Verdict, list]:
    r = subprocess.run(pch.command(cxx, None), input=source.prepare(text).text, capture_output=True, text=True)
    return verdict.judge(r.stderr, r.returncode), [(d.line, d.col, d.message) for d in verdict.diagnostics(r.stderr)]


def test_built_once_then_read_by_every_check(cxx, tmp_path):
    log = tmp_path / "clang.log"  # each check's clang command line
    wrapper = tmp_path / "clang-logged"
    wrapper.write_text(f'#!/bin/sh\necho "$@" >> "{log}"\nexec "{cxx}" "$@"\n')
    wrapper.chmod(0o755)
    assert _verdict(str(wrapper), VALID).ok
    made = _pch_path(str(wrapper))
    assert made.is_file() and not list(made.parent.glob(".*.tmp"))  # (written atomically: no temporary left)
    built = made.stat().st_mtime_ns
    log.unlink()
    assert _verdict(str(wrapper), VALID).ok
    assert log.read_text().count("-include-pch") == 1 and f"-include-pch {made}" in log.read_text()
    assert "c++-header" not in log.read_text() and made.stat().st_mtime_ns == built  # (not built again)


@pytest.mark.parametrize("kind", TEXTS)
def test_the_same_verdict_as_the_plain_headers(cxx, kind):
    """A pass, a refusal and a gap, each exactly as the plain headers judge it (the message and place too)."""
    plain, _ = _plain(cxx, TEXTS[kind])
    assert ("pass" if plain.ok else "error" if plain.error else "gaps") == \
        {"valid": "pass", "type error": "error", "gap": "gaps"}[kind]  # (each kind really is that kind)
    assert _verdict(cxx, TEXTS[kind]) == plain


@pytest.mark.parametrize("damage", ["random bytes", "truncated", "empty", "stale"])
def test_an_unusable_pch_is_never_a_refusal(cxx, tmp_path, damage):
    _verdict(cxx, VALID)  # (the good PCH, built)
    made = _pch_path(cxx)
    good = made.read_bytes()
    if damage == "random bytes":
        made.write_bytes(os.urandom(len(good)))
    elif damage == "truncated":
        made.write_bytes(good[:len(good) // 3])
    elif damage == "empty":
        made.write_bytes(b"")
    else:  # built from a copy of the stand-in that has changed since (clang: "has been modified since …")
        header = tmp_path / "metal_stdlib"
        header.write_text((msl_clang.SHIM / "metal_stdlib").read_text())
        subprocess.run([cxx, *msl_clang.flags(cxx), "-x", "c++-header", str(header), "-o", str(made)], check=True)
        header.write_text(header.read_text() + "\n// edited\n")
    assert _verdict(cxx, VALID).ok
    assert not made.exists()  # clang called it unusable: deleted ...
    assert _verdict(cxx, BAD) == _plain(cxx, BAD)[0]
    assert made.read_bytes() != b"" and _verdict(cxx, VALID).ok  # ... and built again by the next check
    r = subprocess.run(pch.command(cxx, made), input=source.prepare(VALID).text, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_a_pch_that_fails_valid_code_is_overruled(cxx, tmp_path):
    """A PCH clang reads without complaint but that is not the stand-in (here: a header that only claims to
    be it, its include guard): only a pass is taken from it, so valid MSL still passes and an error is still
    the plain headers' error."""
    _verdict(cxx, VALID)
    made = _pch_path(cxx)
    empty = tmp_path / "empty.h"
    empty.write_text("#define PRISM_METAL_STDLIB\n")
    subprocess.run([cxx, *msl_clang.flags(cxx), "-x", "c++-header", str(empty), "-o", str(made)], check=True)
    wrong = subprocess.run(pch.command(cxx, made), input=source.prepare(VALID).text, capture_output=True, text=True)
    assert wrong.returncode != 0 and not pch.broken(wrong.stderr)  # (it does fail valid code, and looks fine)
    assert _verdict(cxx, VALID).ok
    assert _verdict(cxx, BAD) == _plain(cxx, BAD)[0]
    assert _verdict(cxx, GAP) == _plain(cxx, GAP)[0]


def test_used_only_where_the_stage_starts_with_the_standin():
    assert pch.usable(source.prepare(VALID).text)
    assert pch.usable("// a comment\n\n#include <simd/simd.h>\nint x;")
    assert not pch.usable("#define constant 1\n#include <metal_stdlib>\n")  # (code before the include)
    assert not pch.usable("int x;\n")
    assert not pch.usable('#pragma clang diagnostic error "-Wfoo"\n#include <metal_stdlib>\n')


def test_prism_compile_with_a_corrupt_pch(tmp_path):
    """The CLI end to end: a corrupt PCH in the cache, the cube's MSL still checked and passed, the PCH rebuilt."""
    env = {"PRISM_CACHE_DIR": str(tmp_path / "cache")}
    (tmp_path / "cube.glsl").write_text((ROOT / "shaders" / "cube.glsl").read_text())
    r = prism("compile", "cube.glsl", "--targets", "msl", "--no-cache", "-o", "out", cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr
    made = list((tmp_path / "cache" / "msl-pch").glob("*.pch"))
    assert len(made) == 1
    made[0].write_bytes(b"not a PCH" * 1000)
    (tmp_path / "cube.glsl").write_text((tmp_path / "cube.glsl").read_text().replace(
        "void main() {", "void main() { float prism_edit = 1.0;"))  # (new MSL: not in the check's cache)
    r = prism("compile", "cube.glsl", "--targets", "msl", "--no-cache", "-o", "out", cwd=tmp_path, env=env)
    assert r.returncode == 0 and "warning" not in r.stderr, r.stderr
    assert "prism_edit" in (tmp_path / "out" / "cube.frag.metal").read_text()
    assert not made[0].exists() or made[0].read_bytes() != b"not a PCH" * 1000
