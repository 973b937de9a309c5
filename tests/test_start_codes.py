"""toolchain.start_codes: dataclasses and regular expressions made with the stored code are the same."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

PROBE = r"""
import dataclasses, json, sys
from toolchain import start_codes as d
if sys.argv[1] == "on":
    assert d.install()
    d._codes.clear()  # only what this process compiles: the stored file is not needed to compare
compiled = []
real_compile = compile
import builtins
def counting(*a, **k):
    compiled.append(a[0][:40])
    return real_compile(*a, **k)
builtins.compile = counting

@dataclasses.dataclass(frozen=True)
class P:
    '''a point'''
    x: int
    y: float = 0.5
    tags: list = dataclasses.field(default_factory=list, compare=False)

after_p = len(compiled)
@dataclasses.dataclass(frozen=True)
class P2:
    '''the same fields as P: the same texts'''
    x: int
    y: float = 0.5
    tags: list = dataclasses.field(default_factory=list, compare=False)

after_p2 = len(compiled)

@dataclasses.dataclass(order=True)
class Q:
    '''ordered'''
    a: int
    b: str = "b"

p = P(1, tags=[1])
try:
    p.x = 2
    frozen = False
except dataclasses.FrozenInstanceError:
    frozen = True
q = dataclasses.replace(Q(1), b="c")
print(json.dumps({"repr": [repr(p), repr(q)], "eq": [p == P(1), p == P(2)], "lt": Q(1) < Q(2), "frozen": frozen,
                  "hash": hash(p) == hash(P(1)), "fields": [f.name for f in dataclasses.fields(P)],
                  "asdict": dataclasses.asdict(q), "compiled": [after_p, after_p2], "P2": repr(P2(3))}))
"""


def _probe(mode: str) -> dict:
    r = subprocess.run([sys.executable, "-c", PROBE, mode], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)), timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


def test_classes_made_with_stored_code_behave_as_plain_dataclasses():
    on, off = _probe("on"), _probe("off")
    assert on["compiled"][0] > 0 and on["compiled"][1] == on["compiled"][0]  # P2's texts are P's: reused
    del on["compiled"], off["compiled"]
    assert on == off
    assert off["frozen"] and off["eq"] == [True, False] and off["lt"]


def test_the_stored_file_round_trips(tmp_path, monkeypatch):
    from toolchain import start_codes as d

    monkeypatch.setattr(d, "PATH", str(tmp_path / "__pycache__" / "codes.marshal"))
    monkeypatch.setattr(d, "_regex", {})
    monkeypatch.setattr(d, "_codes", {"def __create_fn__():\n def f():\n  return 1\n return f":
                                      compile("def __create_fn__():\n def f():\n  return 1\n return f", "<string>", "exec")})
    assert d.save() == d.PATH
    import marshal

    with open(d.PATH, "rb") as f:
        loaded = marshal.load(f)
    ns: dict = {}
    assert loaded["regex"] == {}
    exec(next(iter(loaded["dataclasses"].values())), None, ns)
    assert ns["__create_fn__"]()() == 1


PRIME = r"""
import json, marshal, sys
from toolchain import start_codes
start_codes.PATH = sys.argv[1]
import toolchain
assert toolchain._prime_start_codes() == sys.argv[1]
with open(sys.argv[1], "rb") as f:
    codes = marshal.load(f)
print(json.dumps({"texts": sorted(codes["dataclasses"]),
                  "patterns": sorted(p if isinstance(p, str) else p.decode("latin-1") for p, _ in codes["regex"])}))
"""


def test_bootstrap_primes_the_compile_paths_classes(tmp_path):
    """`toolchain._prime_start_codes` (ci/bootstrap) keeps the code of the compile path's classes, e.g. the
    `CompileOptions` the worker builds and the `Target` profiles the checker reads."""
    path = tmp_path / "codes.marshal"
    r = subprocess.run([sys.executable, "-c", PRIME, str(path)], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)), timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    got = json.loads(r.stdout)
    texts = got["texts"]
    assert len(got["patterns"]) > 40  # the compile path's regular expressions
    assert any("version" in p for p in got["patterns"])  # e.g. the hub dialect's `#version` guess
    assert len(texts) > 40
    assert any("def __init__(self,targets:" in t for t in texts)  # CompileOptions
    assert any("def __init__(self,name:" in t and "emitter:" in t for t in texts)  # Target


REGEX = r"""
import json, re, sys
from toolchain import start_codes
start_codes.PATH = sys.argv[2]
if sys.argv[1] != "off":
    assert start_codes.install()
cases = [(r"(?P<word>[A-Za-z_]\w*)\s*\(", 0), (rb"^[ \t]*#[ \t]*version[ \t]+(\d+)", re.M), (r"a|b|(c)", re.I),
         (r"\bvertex\b", 0), (r"(x)(?:y)(?P<z>z)?", re.S | re.X), (r"[\u00e9-\u00ff]+", 0)]
samples = ["foo (1)", "A b C", "xyz", "vertex stage", "x", "\u00e9t\u00e9", "  #version 450\n"]
out = []
for pattern, flags in cases:
    p = re.compile(pattern, flags)
    texts = [s.encode() for s in samples] if isinstance(pattern, bytes) else samples
    out.append([p.flags, p.groups, sorted(p.groupindex.items()),
                [repr(m.span()) + repr(m.groups()) if (m := p.search(t)) else None for t in texts],
                [p.sub(b"<>" if isinstance(pattern, bytes) else "<>", t) .__repr__() for t in texts]])
if sys.argv[1] == "save":
    start_codes.save()
print(json.dumps({"out": out, "stored": len(start_codes._regex)}))
"""


def test_patterns_from_the_stored_programs_match_as_freshly_compiled_ones(tmp_path):
    path = str(tmp_path / "codes.marshal")

    def run(mode: str) -> dict:
        r = subprocess.run([sys.executable, "-c", REGEX, mode, path], capture_output=True, text=True,
                           env=dict(os.environ, PYTHONPATH=str(ROOT)), timeout=60)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)

    plain, saved, reused = run("off"), run("save"), run("reuse")  # reuse: every program from the file
    assert saved["stored"] >= 6 and reused["stored"] == saved["stored"]
    assert plain["out"] == saved["out"] == reused["out"]
