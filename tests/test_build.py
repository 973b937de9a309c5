"""The build step: `prism build` (incremental, cached, concurrent-safe, kill-safe), depfiles consumed by
real Ninja, the hatchling hook, the CMake module, uniform-struct codegen and the examples."""
from __future__ import annotations

import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.conftest import ROOT, SHADERS, prism

CUBE = (SHADERS / "cube.glsl").read_text()
LIGHTS = (SHADERS / "lights_array.glsl").read_text()
LIGHTING = (SHADERS / "include" / "lighting.glsl").read_text()


def make_project(d: Path, *, targets=("spirv", "wgsl"), defines=None, variants=None, codegen=("python",),
                 extra: str = "") -> Path:
    (d / "shaders" / "include").mkdir(parents=True, exist_ok=True)
    (d / "shaders" / "cube.glsl").write_text(CUBE)
    (d / "shaders" / "lights_array.glsl").write_text(LIGHTS)
    (d / "shaders" / "include" / "lighting.glsl").write_text(LIGHTING)
    write_config(d, targets=targets, defines=defines, variants=variants, codegen=codegen, extra=extra)
    return d


def write_config(d: Path, *, targets=("spirv", "wgsl"), defines=None, variants=None, codegen=("python",),
                 extra: str = "") -> None:
    def table(m):
        return "{ " + ", ".join(f"{k} = {json.dumps(v)}" for k, v in (m or {}).items()) + " }"

    (d / "pyproject.toml").write_text(f"""[project]
name = "demo"
version = "0.1.0"

[tool.prism]
sources = ["shaders/*.glsl"]
targets = {json.dumps(list(targets))}
out = "out"
defines = {table(defines)}
variants = {table(variants)}
codegen = {json.dumps(list(codegen))}
{extra}
""")


def build(d: Path, *args: str, check: bool = True):
    r = prism("build", "--no-progress", "-v", *args, cwd=d)
    if check:
        assert r.returncode == 0, r.stdout + r.stderr
    return r


def compiled(r) -> set[str]:
    return {ln.split("compiled ", 1)[1].strip() for ln in r.stdout.splitlines() if ln.startswith("  compiled ")}


def snapshot(*dirs: Path) -> dict[str, tuple[int, int]]:
    out = {}
    for d in dirs:
        for p in d.rglob("*"):
            if p.is_file():
                st = p.stat()
                out[str(p)] = (st.st_mtime_ns, st.st_ino)
    return out


def assert_valid_outputs(out: Path) -> list[dict]:
    """Every output directory is complete: manifest + reflection parse, every listed file exists."""
    manifests = []
    for m in sorted(out.rglob("manifest.json")):
        if ".prism-tmp-" in str(m):
            continue  # an unfinished temporary tree of a killed build: never an output
        d = m.parent
        man = json.loads(m.read_text())
        json.loads((d / "reflection.json").read_text())
        for prog in man["programs"].values():
            for stages in prog["targets"].values():
                for s in stages.values():
                    assert (d / s["file"]).is_file() and (d / s["file"]).stat().st_size > 0, d / s["file"]
            for rel in prog["descriptors"].values():
                json.loads((d / rel).read_text())
        assert (d / f"{man['module']}_uniforms.py").is_file()
        manifests.append(man)
    return manifests


# ---- prism build -----------------------------------------------------------------------------

def test_build_layout_noop_and_include_edit(tmp_path):
    d = make_project(tmp_path, variants={"SHADOWS": ["0", "1"], "LIGHTS": ["1", "4"]}, defines={"QUALITY": "2"})
    r = build(d)
    assert "compiled 8" in r.stdout and "up to date 0" in r.stdout
    keys = compiled(r)
    assert keys == {f"out/{s}/SHADOWS-{a}_LIGHTS-{b}" for s in ("cube", "lights_array")
                    for a in "01" for b in "14"}
    man = json.loads((d / "out/cube/SHADOWS-1_LIGHTS-4/manifest.json").read_text())
    assert man["options"]["defines"] == {"QUALITY": "2", "SHADOWS": "1", "LIGHTS": "4"}
    assert (d / "out/cube/SHADOWS-1_LIGHTS-4/cube.vert.spv").read_bytes()[:4] == b"\x03\x02\x23\x07"
    assert (d / ".prism-cache").is_dir()

    before = snapshot(d / "out", d / ".prism-cache")
    r = build(d)
    assert "compiled 0" in r.stdout and "up to date 8" in r.stdout
    assert snapshot(d / "out", d / ".prism-cache") == before  # nothing rewritten, not even the cache
    probe = ("import sys; from toolchain.cli import main; main(['build', '-q']); "
             "print(sorted(m for m in sys.modules if m in ('toolchain._native', 'toolchain.compiler', 'numpy')))")
    r = subprocess.run([sys.executable, "-c", probe], cwd=d, capture_output=True, text=True, env=_env(), timeout=60)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stdout + r.stderr  # the warm path stays light

    # editing the include rebuilds exactly its dependents (lights_array), cube's files untouched
    inc = d / "shaders/include/lighting.glsl"
    inc.write_text(inc.read_text().replace("@end", "float unused_helper(float x) { return x * 2.0; }\n@end", 1))
    r = build(d)
    assert compiled(r) == {k for k in keys if "lights_array" in k}
    after = snapshot(d / "out")
    assert all(after[p] == v for p, v in before.items() if "/out/cube/" in p)
    # a comment-only edit recompiles the dependents but writes no output whose bytes are unchanged
    snap = snapshot(d / "out")
    inc.write_text(inc.read_text() + "\n// a comment\n")
    r = build(d)
    assert compiled(r) == {k for k in keys if "lights_array" in k}
    assert snapshot(d / "out") == snap
    assert "compiled 0" in build(d).stdout


def test_option_changes_rebuild_what_they_affect(tmp_path):
    d = make_project(tmp_path, variants={"V": ["0", "1"]})
    build(d)
    write_config(d, variants={"V": ["0", "1"]}, defines={"QUALITY": "3"})  # a define: everything
    assert len(compiled(build(d))) == 4
    write_config(d, variants={"V": ["0", "1", "2"]}, defines={"QUALITY": "3"})  # a new value: only it
    assert compiled(build(d)) == {"out/cube/V-2", "out/lights_array/V-2"}
    write_config(d, variants={"V": ["1", "2"]}, defines={"QUALITY": "3"})  # a value dropped: removed
    r = build(d)
    assert compiled(r) == set() and "removed 2 stale" in r.stdout
    assert not (d / "out/cube/V-0").exists() and (d / "out/cube/V-1").is_dir()
    write_config(d, variants={"V": ["1", "2"]}, defines={"QUALITY": "3"}, targets=("spirv", "wgsl", "msl"))
    assert len(compiled(build(d))) == 4
    assert (d / "out/cube/V-1/cube.vert.metal").is_file()
    # back to an earlier configuration: restored from the cache, no compile
    write_config(d, variants={"V": ["1", "2"]}, defines={"QUALITY": "3"})
    r = build(d)
    assert compiled(r) == set() and "from cache 4" in r.stdout
    assert not (d / "out/cube/V-1/cube.vert.metal").exists()
    # --clean: everything again
    r = build(d, "--clean")
    assert "compiled 4" in r.stdout


def test_compile_error_keeps_previous_outputs(tmp_path):
    d = make_project(tmp_path)
    build(d)
    good = (d / "out/cube/manifest.json").read_bytes()
    (d / "shaders/cube.glsl").write_text(CUBE.replace("float diffuse", "flaot diffuse"))
    r = build(d, check=False)
    assert r.returncode == 1 and "cube.glsl:" in r.stderr and "failed 1" in r.stdout
    assert (d / "out/cube/manifest.json").read_bytes() == good
    (d / "shaders/cube.glsl").write_text(CUBE)
    assert "compiled 0" in build(d).stdout  # the previous outputs are still the right ones


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def test_two_concurrent_builds_on_one_cache(tmp_path):
    d = make_project(tmp_path, variants={"A": [str(i) for i in range(6)], "B": ["0", "1"]})
    cmd = [sys.executable, "-m", "toolchain.cli", "build", "--no-progress", "-j", "2"]
    procs = [subprocess.Popen(cmd, cwd=d, env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=120) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    assert len(assert_valid_outputs(d / "out")) == 24
    r = build(d)
    assert "compiled 0" in r.stdout and "up to date 24" in r.stdout
    leftovers = [p for p in d.rglob("*") if ".prism-tmp-" in p.name]
    assert not leftovers


def test_killed_build_leaves_previous_outputs_valid(tmp_path):
    variants = {"A": [str(i) for i in range(20)], "B": ["0", "1", "2"]}
    d = make_project(tmp_path, variants=variants, targets=("spirv", "glsl330", "wgsl", "msl"), defines={"Q": "1"})
    build(d)
    write_config(d, variants=variants, targets=("spirv", "glsl330", "wgsl", "msl"), defines={"Q": "2"})
    p = subprocess.Popen([sys.executable, "-m", "toolchain.cli", "build", "--no-progress", "-j", "2"], cwd=d,
                         env=_env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 60
    out = d / "out"
    dirs = [out / s / f"A-{a}_B-{b}" for s in ("cube", "lights_array") for a in variants["A"] for b in variants["B"]]

    def n_done() -> int:
        n = 0
        for x in dirs:
            try:
                n += '"Q":"2"' in (x / "manifest.json").read_text()
            except OSError:
                pass
        return n

    while time.time() < deadline:  # wait until the rebuild has replaced some outputs, then kill -9
        if n_done() >= 5 or p.poll() is not None:
            break
        time.sleep(0.02)
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    mans = assert_valid_outputs(out)
    assert len(mans) == 120
    qs = [m["options"]["defines"]["Q"] for m in mans]
    assert set(qs) <= {"1", "2"}
    r = build(d)
    assert 0 < len(compiled(r)) <= 120
    mans = assert_valid_outputs(out)
    assert {m["options"]["defines"]["Q"] for m in mans} == {"2"}
    assert not [x for x in d.rglob("*") if ".prism-tmp-" in x.name]
    assert "compiled 0" in build(d).stdout


# ---- depfiles + Ninja ------------------------------------------------------------------------

def _ninja(d: Path):
    return subprocess.run(["ninja"], cwd=d, capture_output=True, text=True, env=_env(), timeout=120)


@pytest.mark.skipif(shutil.which("ninja") is None, reason="ninja-build not installed")
def test_depfile_consumed_by_ninja(tmp_path):
    d = make_project(tmp_path)
    (d / "build.ninja").write_text(f"""rule prism
  command = {sys.executable} -m toolchain.cli compile $in -o $outdir --depfile $depf --targets spirv -q
  depfile = $depf
  deps = gcc
build out/cube/manifest.json: prism shaders/cube.glsl
  outdir = out/cube
  depf = out/cube.d
build out/lights/manifest.json: prism shaders/lights_array.glsl
  outdir = out/lights
  depf = out/lights.d
""")
    r = _ninja(d)
    assert r.returncode == 0 and "[2/2]" in r.stdout, r.stdout + r.stderr
    assert "no work to do" in _ninja(d).stdout
    deps = subprocess.run(["ninja", "-t", "deps"], cwd=d, capture_output=True, text=True).stdout
    assert "lighting.glsl" in deps
    time.sleep(0.01)
    os.utime(d / "shaders/include/lighting.glsl")
    r = _ninja(d)
    assert "[1/1]" in r.stdout and "lights_array.glsl" in r.stdout and "cube.glsl" not in r.stdout, r.stdout
    assert "no work to do" in _ninja(d).stdout
    # (Ninja deletes a deps=gcc depfile once read into .ninja_deps: look at one written directly)
    r = prism("compile", "shaders/lights_array.glsl", "-o", "o2", "--depfile", "o2.d", "--targets", "spirv", cwd=d)
    assert r.returncode == 0, r.stderr
    text = (d / "o2.d").read_text()
    assert text.startswith("o2/manifest.json:") and str(d / "shaders/include/lighting.glsl") in text


def test_depfile_escapes_spaces():
    from toolchain.build_one import depfile_text

    t = depfile_text("out dir/manifest.json", ["/a b/c#d.glsl", "/x$y.glsl"])
    assert t == "out\\ dir/manifest.json: \\\n  /a\\ b/c\\#d.glsl \\\n  /x$$y.glsl\n"


# ---- CMake -----------------------------------------------------------------------------------

@pytest.mark.skipif(shutil.which("cmake") is None or shutil.which("ninja") is None, reason="cmake/ninja missing")
def test_cmake_module(tmp_path):
    src = make_project(tmp_path / "src")
    (src / "CMakeLists.txt").write_text(f"""cmake_minimum_required(VERSION 3.20)
project(demo NONE)
list(APPEND CMAKE_MODULE_PATH "{ROOT / 'cmake'}")
include(PrismShaders)
prism_add_shaders(TARGET game_shaders ALL
                  SOURCES shaders/cube.glsl shaders/lights_array.glsl
                  TARGETS spirv wgsl CODEGEN c)
""")
    b = tmp_path / "b"
    cfg = subprocess.run(["cmake", "-S", str(src), "-B", str(b), "-G", "Ninja",
                          f"-DPRISM_COMMAND={sys.executable};-m;toolchain.cli"],
                         capture_output=True, text=True, env=_env(), timeout=120)
    assert cfg.returncode == 0, cfg.stdout + cfg.stderr

    def cbuild():
        r = subprocess.run(["cmake", "--build", str(b)], capture_output=True, text=True, env=_env(), timeout=120)
        assert r.returncode == 0, r.stdout + r.stderr
        return r.stdout

    out = cbuild()
    assert "compiling shaders/cube.glsl" in out and "compiling shaders/lights_array.glsl" in out
    assert (b / "shaders/cube/cube.vert.spv").is_file()
    assert (b / "shaders/lights_array/lights_array_uniforms.h").is_file()
    assert "no work to do" in cbuild()
    time.sleep(0.01)
    os.utime(src / "shaders/include/lighting.glsl")
    out = cbuild()
    assert "compiling shaders/lights_array.glsl" in out and "cube.glsl" not in out
    assert "no work to do" in cbuild()


# ---- hatchling -------------------------------------------------------------------------------

def test_hatchling_wheel_contains_shaders(tmp_path):
    pytest.importorskip("hatchling")
    import zipfile

    # the hook is found through its entry point, as an installed prism-shaders registers it
    ep = tmp_path / "ep" / "prism_shaders-0.1.0.dist-info"
    ep.mkdir(parents=True)
    (ep / "METADATA").write_text("Metadata-Version: 2.1\nName: prism-shaders\nVersion: 0.1.0\n")
    (ep / "entry_points.txt").write_text("[hatch]\nprism = toolchain.build.hatch_hook\n")
    proj = tmp_path / "proj"
    (proj / "shaders").mkdir(parents=True)
    (proj / "shaders/cube.glsl").write_text(CUBE)
    (proj / "src/mygame").mkdir(parents=True)
    (proj / "src/mygame/__init__.py").write_text("")
    (proj / ".gitignore").write_text("src/mygame/shaders/\n")
    (proj / "pyproject.toml").write_text("""[build-system]
requires = ["hatchling"]
build-backend = "hatchling.build"

[project]
name = "mygame"
version = "0.1.0"

[tool.hatch.build.targets.wheel]
packages = ["src/mygame"]

[tool.hatch.build.hooks.prism]

[tool.prism]
sources = ["shaders/*.glsl"]
targets = ["spirv", "wgsl"]
out = "src/mygame/shaders"
codegen = ["python"]
""")
    env = _env()
    env["PYTHONPATH"] = str(tmp_path / "ep") + os.pathsep + env["PYTHONPATH"]
    r = subprocess.run([sys.executable, "-m", "hatchling", "build"], cwd=proj, capture_output=True, text=True,
                       env=env, timeout=180)
    assert r.returncode == 0, r.stdout + r.stderr
    wheel = next((proj / "dist").glob("*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    for f in ("mygame/shaders/cube/cube.vert.spv", "mygame/shaders/cube/cube.frag.wgsl",
              "mygame/shaders/cube/manifest.json", "mygame/shaders/cube/cube_uniforms.py",
              "mygame/shaders/cube/cube.pipeline.webgpu.json"):
        assert f in names, sorted(names)
    assert not any(".prism-cache" in n for n in names)
    import tarfile

    sdist = next((proj / "dist").glob("*.tar.gz"))
    snames = tarfile.open(sdist).getnames()
    assert "mygame-0.1.0/src/mygame/shaders/cube/cube.vert.spv" in snames
    assert not any(".prism-cache" in n for n in snames)


# ---- codegen ---------------------------------------------------------------------------------

def _compile_codegen(tmp_path, name: str) -> Path:
    out = tmp_path / name
    r = prism("compile", SHADERS / f"{name}.glsl", "-o", out, "--targets", "spirv", "--codegen", "python,c")
    assert r.returncode == 0, r.stderr
    return out


def _load(path: Path):
    import importlib.util

    spec = importlib.util.spec_from_file_location(path.stem, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler")
def test_codegen_c_header_offsets_match_reflection(tmp_path):
    for name in ("cube", "lights_array", "multi_block"):
        out = _compile_codegen(tmp_path, name)
        h = out / f"{name}_uniforms.h"
        for lang in (["-x", "c", "-std=c11"], ["-x", "c++", "-std=c++11"]):
            r = subprocess.run(["cc", *lang, "-Wall", "-Werror", "-fsyntax-only", "-include", str(h), "/dev/null"],
                               capture_output=True, text=True)
            assert r.returncode == 0, r.stderr
        refl = json.loads((out / "reflection.json").read_text())
        expect, lines = [], []
        for prog in refl["programs"].values():
            for blk in prog["uniform_blocks"]:
                t = f"{name}_{blk['name']}_t"
                lines.append(f'printf("%zu\\n", sizeof({t}));')
                expect.append(blk["size"])
                for m in blk["members"]:
                    lines.append(f'printf("%zu\\n", offsetof({t}, {m["name"]}));')
                    expect.append(m["offset"])
                    for sub in m["members"]:
                        st = f"{name}_{blk['name']}_{m['type']}_t"
                        lines.append(f'printf("%zu\\n", offsetof({t}, {m["name"]}[0]) + offsetof({st}, {sub["name"]}));')
                        expect.append(m["offset"] + sub["offset"])
        c = tmp_path / f"{name}.c"
        c.write_text(f'#include <stdio.h>\n#include "{h}"\nint main(void) {{\n' + "\n".join(lines) + "\nreturn 0;\n}\n")
        exe = tmp_path / f"{name}.exe"
        r = subprocess.run(["cc", "-std=c11", "-o", str(exe), str(c)], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        got = [int(x) for x in subprocess.run([str(exe)], capture_output=True, text=True).stdout.split()]
        assert got == expect


def test_codegen_python_fills_cube_scene(tmp_path):
    np = pytest.importorskip("numpy")
    import ctypes

    out = _compile_codegen(tmp_path, "cube")
    mod = _load(out / "cube_uniforms.py")
    assert mod.SCENE_SIZE == 240 and mod.Scene_dtype.itemsize == 240 and ctypes.sizeof(mod.Scene) == 240
    assert mod.Scene_dtype.fields["model"][0].shape == (16,)  # @ctype mat4 float[16]
    model = np.arange(16, dtype=np.float32)
    view = np.arange(16, 32, dtype=np.float32)
    proj = np.arange(32, 48, dtype=np.float32)
    u = np.zeros((), mod.Scene_dtype)
    u["model"], u["view"], u["projection"] = model, view, proj
    u["light_pos"], u["time"] = (1.0, 2.0, 3.0), 0.75
    u["light_color"], u["object_color"] = (0.25, 0.5, 1.0), (1.0, 0.5, 0.2)
    expect = bytearray(240)  # hand packing at the std140 offsets of docs/reflection.md
    struct.pack_into("<16f", expect, 0, *model)
    struct.pack_into("<16f", expect, 64, *view)
    struct.pack_into("<16f", expect, 128, *proj)
    struct.pack_into("<3f", expect, 192, 1.0, 2.0, 3.0)
    struct.pack_into("<f", expect, 204, 0.75)
    struct.pack_into("<3f", expect, 208, 0.25, 0.5, 1.0)
    struct.pack_into("<3f", expect, 224, 1.0, 0.5, 0.2)
    assert u.tobytes() == bytes(expect)
    s = mod.Scene()
    s.model[:], s.view[:], s.projection[:] = model.tolist(), view.tolist(), proj.tolist()
    s.light_pos[:], s.time = [1.0, 2.0, 3.0], 0.75
    s.light_color[:], s.object_color[:] = [0.25, 0.5, 1.0], [1.0, 0.5, 0.2]
    assert bytes(s) == bytes(expect)

    # nested struct arrays and a padded mat3 (lights_array)
    out = _compile_codegen(tmp_path, "lights_array")
    la = _load(out / "lights_array_uniforms.py")
    lt = np.zeros((), la.Lights_dtype)
    lt["lights"][2]["color"] = (1, 2, 3, 4)
    lt["num_lights"] = 3
    raw = lt.tobytes()
    assert struct.unpack_from("<4f", raw, 2 * 32 + 16) == (1, 2, 3, 4) and struct.unpack_from("<i", raw, 156) == (3,)
    assert la.VsParams_dtype.fields["normal_matrix"][0].shape == (3, 4) and la.VSPARAMS_SIZE == 240


def test_codegen_rejects_mismatched_ctype(write):
    src = write("bad.glsl", CUBE.replace("@ctype vec3 float[3]", "@ctype vec3 float[4]"))
    r = prism("compile", src, "-o", src.parent / "o", "--targets", "spirv", "--codegen", "c")
    assert r.returncode == 1 and "@ctype vec3 float[4] is 16 bytes" in r.stderr


# ---- examples --------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def cube_artifacts(tmp_path_factory):
    out = tmp_path_factory.mktemp("cube") / "cube"
    r = prism("compile", SHADERS / "cube.glsl", "-o", out, "--targets", "wgsl,glsl330", "--codegen", "python")
    assert r.returncode == 0, r.stderr
    return out


@pytest.mark.parametrize("example", ["moderngl_cube.py", "wgpu_cube.py"])
def test_examples_render_the_cube(example, cube_artifacts, tmp_path):
    np = pytest.importorskip("numpy")
    from PIL import Image

    png = tmp_path / "cube.png"
    r = subprocess.run([sys.executable, str(ROOT / "examples" / example), "--shaders", str(cube_artifacts),
                        "--out", str(png)], capture_output=True, text=True, env=_env(), timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    assert img.shape == (256, 256, 3)
    for y, x in ((2, 2), (2, 253), (253, 2), (253, 253)):
        assert np.abs(img[y, x] - (255, 255, 204)).max() <= 2, (y, x, img[y, x])  # cream background
    centre = img[100:156, 100:156].reshape(-1, 3)
    cube = (centre[:, 0] > centre[:, 1] + 20) & (centre[:, 1] > centre[:, 2])  # orange, lit or in shade
    lit = cube & (centre[:, 0] > 150)
    assert cube.mean() > 0.95 and lit.mean() > 0.3, (cube.mean(), lit.mean())
    golden = np.asarray(Image.open(SHADERS / "golden/cube/cube/egl-glsl330-f1.png").convert("RGB")).astype(int)
    assert np.abs(img - golden).mean() < 2.0  # t = 0.5 and the scene's camera: the validated image
