"""Long-lived renderer workers (issue 20): one process per renderer per job slot for a whole run, fed
request after request with its context kept, and still isolated: a request that crashes or hangs its
worker is that cell's "crash" / "timeout", and the next request gets a fresh process. Real renders
(lavapipe, OSMesa); the failing renderer is a throwaway module drawing with lavapipe's code that
breaks on its worker's second request, loaded through PRISM_RENDER_BACKENDS_EXTRA."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from tests.conftest import SHADERS, prism
from toolchain.render.runner import RendererPool, RendererProcess

SHADER_NAMES = ("alpha_blend", "cube", "fullscreen_blur")  # sorted: the matrix draws them in this order

FLAKY_RENDERER = '''
"""A throwaway renderer: lavapipe's draw under another name, breaking its worker on the 2nd request."""
import os
import time
from pathlib import Path

from toolchain.render.backends import lavapipe as _lvp

NAME = "flaky"
TARGETS = ("spirv",)
_SEEN = []


def render(request):
    _SEEN.append(request.get("op"))
    if len(_SEEN) == 2:
        if os.environ["FLAKY_FAULT"] == "abort":
            os.abort()
        time.sleep(600)
    req = dict(request, out_dir=str(Path(request["out_dir"]) / "_flaky"))
    out = _lvp.render(req)
    images = []
    for img in out.get("images", []):
        new = Path(request["out_dir"]) / Path(img).name.replace("lavapipe-", "flaky-")
        Path(img).replace(new)
        images.append(str(new))
    return {**out, "images": images, "renderer": NAME}
'''


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("corpus")
    for name in SHADER_NAMES:
        shutil.copy(SHADERS / f"{name}.glsl", d)
        shutil.copy(SHADERS / f"{name}.scene.toml", d)
    shutil.copytree(SHADERS / "include", d / "include")
    return d


def _cells(out: Path) -> list[dict]:
    return json.loads((out / "matrix.json").read_text())["cells"]


def test_a_worker_serves_several_requests_with_its_context_kept(tmp_path):
    p = RendererProcess("lavapipe")
    try:
        results = [p.request({"op": "clear", "resolution": [8, 4], "clear": [0, 1, 0, 1],
                              "out": str(tmp_path / f"c{i}.png")}, timeout=120) for i in range(3)]
    finally:
        p.close()
    assert [r["status"] for r in results] == ["ok"] * 3, results
    assert p.starts == 1
    assert len({r["process"]["pid"] for r in results}) == 1
    assert [r["process"]["request"] for r in results] == [0, 1, 2]
    assert [r["context_reused"] for r in results] == [False, True, True]
    assert results[0]["process"]["start_ms"] > 0
    assert all((tmp_path / f"c{i}.png").is_file() for i in range(3))


def test_a_pool_lends_one_worker_per_caller_and_reuses_it(tmp_path):
    with RendererPool() as pool:
        with pool.process("osmesa") as a, pool.process("osmesa") as b:
            assert a is not b  # two callers at once: two workers
        with pool.process("osmesa") as c:
            assert c in (a, b)  # later: an idle one again
        res = [pool.run("osmesa", {"op": "probe"}, timeout=120) for _ in range(3)]
        assert pool.starts == {"osmesa": 1}  # only the probes started a process: the same one each time
    assert [r["status"] for r in res] == ["ok"] * 3 and len({r["process"]["pid"] for r in res}) == 1


@pytest.mark.parametrize("fault,status", [("abort", "crash"), ("hang", "timeout")])
def test_a_crash_or_hang_costs_its_cell_and_the_next_request_gets_a_fresh_process(corpus, tmp_path, fault,
                                                                                     status):
    d = tmp_path / "renderers"
    d.mkdir()
    (d / "flaky.py").write_text(FLAKY_RENDERER)
    env = {"PRISM_RENDER_BACKENDS_EXTRA": str(d), "FLAKY_FAULT": fault}
    r = prism("matrix", corpus, "--renderers", "lavapipe,flaky", "--targets", "spirv", "--frames", "0",
              "--jobs", "1", "--timeout", "6", "--no-expectations", "-o", "mx", cwd=tmp_path, env=env, timeout=300)
    assert r.returncode == 1, r.stdout + r.stderr  # the broken cell is an unexpected failure
    cells = {(c["shader"], c["renderer"]): c for c in _cells(tmp_path / "mx")}
    first, second, third = (cells[(f"{n}.glsl", "flaky")] for n in SHADER_NAMES)
    assert first["render_status"] == "ok" and first["status"] == "pass", first["diagnostics"]
    assert second["render_status"] == status and second["status"] == status, second
    assert ("SIGABRT" if fault == "abort" else "timed out after 6 s") in " ".join(second["diagnostics"])
    assert second["render_pid"] == 0
    # the next shader is drawn, by a fresh process that paid its own start-up
    assert third["render_status"] == "ok" and third["status"] == "pass", third["diagnostics"]
    assert third["render_pid"] and third["render_pid"] != first["render_pid"]
    assert third["start_ms"] > 0 and first["start_ms"] > 0
    # lavapipe, beside it, drew all three in one process
    lvp = [cells[(f"{n}.glsl", "lavapipe")] for n in SHADER_NAMES]
    assert all(c["status"] == "pass" for c in lvp) and len({c["render_pid"] for c in lvp}) == 1


@pytest.mark.parametrize("jobs", [1, 2])
def test_a_matrix_run_starts_at_most_one_process_per_renderer_per_job_slot(corpus, tmp_path, jobs):
    r = prism("matrix", corpus, "--renderers", "lavapipe,osmesa", "--targets", "spirv,glsl330,glsl450",
              "--frames", "0", "--jobs", str(jobs), "--no-expectations", "-o", "mx", cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    cells = [c for c in _cells(tmp_path / "mx") if c["renderer"] != "none"]
    assert cells and all(c["status"] == "pass" for c in cells)
    for renderer in ("lavapipe", "osmesa"):
        mine = [c for c in cells if c["renderer"] == renderer]
        pids = {c["render_pid"] for c in mine}
        assert 0 not in pids
        assert {c["shader"] for c in mine} == {f"{n}.glsl" for n in SHADER_NAMES}
        assert len(pids) <= jobs, (renderer, pids)
        # start-up is paid once per process: on its first request only
        assert sum(c["start_ms"] > 0 for c in mine) == len(pids), [(c["key"], c["start_ms"]) for c in mine]


def test_the_summary_reports_process_start_up_apart_from_init_and_compile_per_target(corpus, tmp_path):
    r = prism("matrix", corpus, "--renderers", "lavapipe,osmesa", "--targets", "spirv,glsl330,glsl450",
              "--frames", "0", "--jobs", "1", "--no-expectations", "-o", "mx", cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    cells = _cells(tmp_path / "mx")
    # compile time is each target's own (emission), not the source's total repeated in every column
    for shader in {c["shader"] for c in cells}:
        own = {c["target"]: c["compile_ms"] for c in cells if c["shader"] == shader}
        shared = {c["compile_shared_ms"] for c in cells if c["shader"] == shader}
        assert set(own) == {"spirv", "glsl330", "glsl450"} and all(v > 0 for v in own.values())
        assert len(shared) == 1 and shared.pop() > 0
        assert len(set(own.values())) == 3, own
    md = (tmp_path / "mx" / "summary.md").read_text()
    rows = {ln.split("|")[1].strip(): [x.strip() for x in ln.strip("|").split("|")]
            for ln in md.splitlines() if ln.startswith("| lavapipe |") or ln.startswith("| osmesa |")}
    assert set(rows) == {"lavapipe", "osmesa"}, md
    for r_name, row in rows.items():
        _name, processes, requests, start, first_init, later_init = row
        assert processes == "1" and requests == str(len(SHADER_NAMES) * (1 if r_name == "lavapipe" else 2))
        assert float(start) > 0 and float(first_init) > 0
        assert float(later_init) < float(first_init)  # later scenes reuse the context
    assert "Compile shared by a source's targets" in md


_TYPES_SCRIPT = '''
import json, sys
from toolchain.render.backends import wgpu as backend
if sys.argv[1] == "warm":
    backend._wgpu()
from wgpu.backends.wgpu_native import _ffi
names = json.loads(sys.argv[2]) if len(sys.argv) > 2 else None
ffi = _ffi.ffi
keys = names if names is not None else sorted(k for k in ffi._parsed_types if " " in k or k.startswith("WGPU"))
out = {}
for k in keys:
    t = ffi._typeof(k, consider_function_as_funcptr=True)  # cffi's cache, as ffi.new/ffi.callback read it
    out[k] = [t.cname, t.kind, ffi.sizeof(t) if t.kind in ("primitive", "pointer", "struct", "function") else 0]
print(json.dumps(out))
'''


def test_wgpus_c_types_parsed_in_one_run_equal_cffis_own_parse(tmp_path):
    pytest.importorskip("wgpu")
    import os
    import subprocess
    import sys

    from tests.conftest import ROOT

    env = dict(os.environ, PYTHONPATH=str(ROOT))

    def run(*args):
        r = subprocess.run([sys.executable, "-c", _TYPES_SCRIPT, *args], capture_output=True, text=True, env=env,
                           timeout=120)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout.strip().splitlines()[-1])

    warm = run("warm")
    assert len(warm) >= 100 and "WGPURenderPipelineDescriptor *" in warm  # wgpu-py's struct types, ahead of use
    cold = run("cold", json.dumps(sorted(warm)))  # cffi parsing each string itself, one by one
    assert cold == warm
