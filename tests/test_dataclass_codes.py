"""toolchain.dataclass_codes: dataclasses made with the stored code are the same classes."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

PROBE = r"""
import dataclasses, json, sys
from toolchain import dataclass_codes as d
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
    from toolchain import dataclass_codes as d

    monkeypatch.setattr(d, "PATH", str(tmp_path / "__pycache__" / "codes.marshal"))
    monkeypatch.setattr(d, "_codes", {"def __create_fn__():\n def f():\n  return 1\n return f":
                                      compile("def __create_fn__():\n def f():\n  return 1\n return f", "<string>", "exec")})
    assert d.save() == d.PATH
    import marshal

    with open(d.PATH, "rb") as f:
        loaded = marshal.load(f)
    ns: dict = {}
    exec(next(iter(loaded.values())), None, ns)
    assert ns["__create_fn__"]()() == 1


PRIME = r"""
import json, marshal, sys
from toolchain import dataclass_codes
dataclass_codes.PATH = sys.argv[1]
import toolchain
assert toolchain._prime_dataclass_codes() == sys.argv[1]
with open(sys.argv[1], "rb") as f:
    codes = marshal.load(f)
print(json.dumps(sorted(codes)))
"""


def test_bootstrap_primes_the_compile_paths_classes(tmp_path):
    """`toolchain._prime_dataclass_codes` (ci/bootstrap) keeps the code of the compile path's classes, e.g. the
    `CompileOptions` the worker builds and the `Target` profiles the checker reads."""
    path = tmp_path / "codes.marshal"
    r = subprocess.run([sys.executable, "-c", PRIME, str(path)], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=str(ROOT)), timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    texts = json.loads(r.stdout)
    assert len(texts) > 40
    assert any("def __init__(self,targets:" in t for t in texts)  # CompileOptions
    assert any("def __init__(self,name:" in t and "emitter:" in t for t in texts)  # Target
