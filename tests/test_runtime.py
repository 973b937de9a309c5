"""The runtime part (`prism_runtime`, distribution `prism-runtime` from runtime/pyproject.toml): a host
program reads what `prism compile` wrote — manifest, reflection, descriptors — and builds uniform structs,
with numpy as its only dependency (issue #17). The strongest offline check: a clean venv (no system site
packages) holding only numpy (copied from this interpreter's site-packages: no index is reachable in the
test) and the prism-runtime wheel built from runtime/; the compiler's dependencies are not there at all."""
from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
import venv
import zipfile
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import ROOT, SHADERS, prism

HEAVY = ("wgpu", "vulkan", "moderngl", "matplotlib", "flip_evaluator", "PIL", "jsonschema", "rich", "toolchain")


def _compile(tmp_path: Path, name: str = "cube", *extra: str) -> Path:
    shutil.copy(SHADERS / f"{name}.glsl", tmp_path / f"{name}.glsl")
    shutil.copytree(SHADERS / "include", tmp_path / "include", dirs_exist_ok=True)
    r = prism("compile", f"{name}.glsl", "-o", "art", "--targets", "spirv,wgsl,glsl330", "--codegen", "python",
              *extra, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    return tmp_path / "art"


def _generated(art: Path, module: str):
    spec = importlib.util.spec_from_file_location(f"{module}_uniforms", art / f"{module}_uniforms.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("name", ["cube", "lights_array", "multi_block", "two_programs", "instanced"])
def test_runtime_dtypes_equal_the_generated_module(tmp_path, name):
    """One layout: the structs built from reflection at run time are the generated module's, @ctype included."""
    from prism_runtime import Artifacts

    art = Artifacts(_compile(tmp_path, name))
    gen = _generated(art.dir, art.manifest["module"])
    dtypes = art.uniform_dtypes()
    assert set(dtypes) == set(gen.UNIFORM_BLOCKS) and dtypes
    for block, entry in gen.UNIFORM_BLOCKS.items():
        assert dtypes[block] == entry["dtype"], block
        assert dtypes[block].itemsize == entry["size"]


def test_artifacts_reader_and_relative_manifest(tmp_path):
    from prism_runtime import Artifacts, load_descriptor
    from toolchain.pipeline import load

    art_dir = _compile(tmp_path)
    raw = json.loads((art_dir / "manifest.json").read_text())
    assert raw["source_path"] == "../cube.glsl" and raw["dependencies"] == ["../cube.glsl"]
    moved = tmp_path / "elsewhere" / "art"
    moved.parent.mkdir()
    shutil.copytree(art_dir, moved)  # a copied directory reads the same (paths are relative to it)
    art = Artifacts(moved)
    assert art.source_path == tmp_path / "elsewhere" / "cube.glsl"
    assert art.programs == ["cube"]
    assert art.descriptor("webgpu") == load(art_dir, "webgpu") == load_descriptor(moved / "cube.pipeline.webgpu.json",
                                                                                  "webgpu")
    assert art.shader("spirv", "vertex").read_bytes()[:4] == b"\x03\x02\x23\x07"
    assert art.program_reflection()["vertex_inputs"][0]["name"] == "position"
    with pytest.raises(FileNotFoundError, match="has no metal descriptor"):
        art.descriptor("metal")
    with pytest.raises(ValueError, match="no program 'nope'"):
        art.descriptor("webgpu", "nope")
    with pytest.raises(KeyError, match="no uniform block 'Nope'"):
        art.uniforms("Nope")
    with pytest.raises(ValueError, match="unknown API 'vulkam'"):
        load(art_dir, "vulkam")
    u = art.uniforms("Scene")
    u["light_pos"] = (1, 2, 3)
    data = u.tobytes()
    off = art.uniform_dtypes()["Scene"].fields["light_pos"][1]
    assert len(data) == 240 and np.frombuffer(data[off:off + 12], "<f4").tolist() == [1.0, 2.0, 3.0]


def _clean_venv(tmp_path: Path) -> Path:
    """A venv without system site packages, holding numpy (copied from this interpreter) and nothing else."""
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True, system_site_packages=False, clear=True).create(env_dir)
    py = env_dir / "bin" / "python"
    site = Path(subprocess.run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               capture_output=True, text=True, check=True).stdout.strip())
    np_dir = Path(np.__file__).resolve().parent
    for p in np_dir.parent.iterdir():
        if p.name == "numpy" or p.name == "numpy.libs" or (p.name.startswith("numpy-") and p.name.endswith(".dist-info")):
            (shutil.copytree if p.is_dir() else shutil.copy)(p, site / p.name)
    return py


def test_runtime_installs_and_works_in_a_clean_venv(tmp_path):
    art_dir = _compile(tmp_path)
    wheels = tmp_path / "wheels"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_FIND_LINKS")}
    env["PIP_NO_INDEX"] = "1"
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-w", wheels,
                        ROOT / "runtime"], capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    wheel = next(wheels.glob("prism_runtime-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    assert "prism_runtime/artifacts.py" in names and not any(n.startswith("toolchain") for n in names)
    meta = zipfile.ZipFile(wheel).read(next(n for n in names if n.endswith("METADATA"))).decode()
    assert [ln for ln in meta.splitlines() if ln.startswith("Requires-Dist")] == ["Requires-Dist: numpy"]

    py = _clean_venv(tmp_path)
    r = subprocess.run([py, "-m", "pip", "install", "--no-index", wheel], capture_output=True, text=True, env=env,
                       timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr  # numpy, its only dependency, is satisfied; nothing else asked
    host = f"""
import sys, json
for m in {HEAVY!r}:
    try:
        __import__(m)
    except ImportError:
        pass
    else:
        raise SystemExit(f"{{m}} is importable in the clean venv: the test proves nothing")
for m in {HEAVY!r}:
    sys.modules.pop(m, None)
from prism_runtime import Artifacts
art = Artifacts("art")
desc = art.descriptor("webgpu")
refl = art.program_reflection()
u = art.uniforms("Scene")
u["time"] = 2.5
u["model"] = [float(i) for i in range(16)]
data = u.tobytes()
loaded = sorted(m for m in sys.modules if m.split(".")[0] in {HEAVY!r})
print(json.dumps({{"len": len(data), "program": desc["prism"]["program"], "inputs": [v["name"] for v in refl["vertex_inputs"]],
                  "loaded": loaded, "file": __import__("prism_runtime").__file__}}))
"""
    r = subprocess.run([py, "-I", "-c", host], capture_output=True, text=True, env=env, timeout=120, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    out = json.loads(r.stdout)
    assert out["len"] == 240 and out["program"] == "cube" and out["loaded"] == []
    assert out["inputs"][0] == "position" and str(tmp_path / "venv") in out["file"]
    gen = _generated(art_dir, "cube").Scene_dtype
    ref = np.zeros((), gen)
    ref["time"] = 2.5
    ref["model"] = np.arange(16)
    r2 = subprocess.run([py, "-I", "-c", "from prism_runtime import Artifacts; import sys; u = Artifacts('art').uniforms('Scene');"
                         "u['time'] = 2.5; u['model'] = list(range(16)); sys.stdout.buffer.write(u.tobytes())"],
                        capture_output=True, env=env, timeout=120, cwd=tmp_path)
    assert r2.returncode == 0 and r2.stdout == ref.tobytes()  # byte-identical to the generated struct's


def test_compiler_uses_the_runtime_reader():
    """One way: toolchain's descriptor loading and codegen layout are prism_runtime's, not copies."""
    import prism_runtime.artifacts
    import prism_runtime.layout
    import toolchain.codegen as codegen
    import toolchain.pipeline as pipeline

    assert codegen.blocks_of is prism_runtime.layout.blocks_of
    assert "load_descriptor" in pipeline.load.__code__.co_names
    assert not (ROOT / "toolchain/codegen/layout.py").exists() and not (ROOT / "toolchain/hub/shapes.py").exists()
