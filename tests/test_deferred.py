"""toolchain.deferred: standard modules found at once, executed on first use, one module object throughout."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHADERS = ROOT / "shaders"


def _fresh(code: str) -> dict:
    """Run `code` in a fresh interpreter (no site); it prints one JSON line, returned."""
    r = subprocess.run([sys.executable, "-S", "-c", code], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_a_deferred_module_runs_on_first_use_and_stays_one_object():
    got = _fresh("""
import json, sys
from toolchain import deferred
names = deferred.defer()
import inspect, copy
before = [deferred.executed("inspect"), deferred.executed("copy")]
from inspect import signature          # a from-import is a first use
same = sys.modules["inspect"] is inspect and inspect.signature is signature
deep = copy.deepcopy({"a": [1, [2]]})
try:
    inspect.no_such_name
    missing = ""
except AttributeError as exc:
    missing = str(exc)
print(json.dumps({"names": names, "before": before, "after": [deferred.executed("inspect"),
                  deferred.executed("copy")], "same": same, "deep": deep, "missing": missing,
                  "again": deferred.defer()}))
""")
    assert got["names"] == ["inspect", "copy", "ipaddress"]
    assert got["before"] == [False, False] and got["after"] == [True, True]
    assert got["same"] and got["deep"] == {"a": [1, [2]]}
    assert got["missing"] == "module 'inspect' has no attribute 'no_such_name'"
    assert got["again"] == []  # already in sys.modules: nothing deferred twice


def test_dataclasses_give_the_same_classes_with_inspect_deferred():
    """A class with no docstring makes dataclasses call inspect.signature: the deferred module runs then,
    and the class is exactly what it is without the deferral; documented classes never run it."""
    code = """
import json, sys
from toolchain import deferred
if sys.argv[1:] == ["defer"]:
    deferred.defer()
import dataclasses
@dataclasses.dataclass(frozen=True)
class Documented:
    "A docstring."
    x: int
    y: tuple = ()
quiet = deferred.executed("inspect")
@dataclasses.dataclass
class Bare:
    a: int
    b: str = "s"
print(json.dumps({"quiet": quiet, "doc": Bare.__doc__, "repr": repr(Bare(1)), "eq": Documented(1) == Documented(1),
                  "hash": hash(Documented(2, (3,))) == hash(Documented(2, (3,)))}))
"""
    def run(*args: str) -> dict:
        r = subprocess.run([sys.executable, "-S", "-c", code, *args], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                           capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)

    deferred_run, plain = run("defer"), run()
    assert deferred_run["quiet"] is False and plain["quiet"] is True
    for key in ("doc", "repr", "eq", "hash"):
        assert deferred_run[key] == plain[key]
    assert deferred_run["doc"] == "Bare(a: int, b: str = 's')"


def test_a_module_that_fails_while_running_is_not_left_half_made(tmp_path):
    (tmp_path / "brittle_mod.py").write_text("value = 1\nraise RuntimeError('broken at import')\n")
    r = subprocess.run([sys.executable, "-S", "-c", """
import sys
from toolchain import deferred
from importlib.machinery import PathFinder
sys.path.insert(0, sys.argv[1])
print(deferred.defer(("brittle_mod",)))
import brittle_mod
try:
    brittle_mod.value
except RuntimeError as exc:
    print("raised", exc, "brittle_mod" in sys.modules)
""", str(tmp_path)], env=dict(os.environ, PYTHONPATH=str(ROOT)), capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split("\n")[:2] == ["['brittle_mod']", "raised broken at import False"]


# Run in the parent of a one-shot compile: its worker (a fork of it) runs the job with `outputs_job`
# wrapped to record, after the job, which deferred modules it executed (into the file argv[1]).
WORKER_PROBE = """
import json, sys
import toolchain.build_one as bo
from toolchain import deferred
real = bo.outputs_job
def probed(*args):
    out = real(*args)
    with open(sys.argv[1], "w") as f:
        json.dump({n: deferred.executed(n) for n in deferred.UNUSED}, f)
    return out
bo.outputs_job = probed
from toolchain.cli import main
sys.exit(main(sys.argv[2:]))
"""


def test_the_one_shot_worker_never_runs_the_deferred_modules(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT), PRISM_NO_DAEMON="1", PRISM_NO_CACHE="1")
    r = subprocess.run([sys.executable, "-S", "-c", WORKER_PROBE, "seen.json", "compile", str(SHADERS / "cube.glsl"),
                        "-q", "-o", "out"], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "out" / "cube.frag.metal").is_file()
    assert json.loads((tmp_path / "seen.json").read_text()) == {"inspect": False, "copy": False, "ipaddress": False}
