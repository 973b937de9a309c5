"""`[tool.prism]` sources: the README's `shaders/**/*.glsl` skips the files other sources include, and
`exclude` takes globs out (issue #17). Run from a temporary project directory with relative paths."""
from __future__ import annotations

from pathlib import Path

from tests.conftest import SHADERS, prism

LIGHTS = (SHADERS / "lights_array.glsl").read_text()
LIGHTING = (SHADERS / "include" / "lighting.glsl").read_text()
CUBE = (SHADERS / "cube.glsl").read_text()


def _project(d: Path, extra: str = "") -> Path:
    (d / "shaders/include").mkdir(parents=True)
    (d / "shaders/wip").mkdir()
    (d / "shaders/lights_array.glsl").write_text(LIGHTS)
    (d / "shaders/include/lighting.glsl").write_text(LIGHTING)
    (d / "shaders/cube.glsl").write_text(CUBE)
    (d / "shaders/wip/broken.glsl").write_text("@vs vs\nthis is not glsl\n@end\n@program broken vs vs\n")
    (d / "pyproject.toml").write_text(f"""[project]
name = "demo"
version = "0.1.0"

[tool.prism]
sources = ["shaders/**/*.glsl"]
targets = ["spirv"]
out = "out"
variants = {{ Q = ["1", "2"] }}
{extra}
""")
    return d


def test_globbed_includes_are_skipped_and_exclude_removes(tmp_path):
    d = _project(tmp_path, 'exclude = ["shaders/wip/**"]')
    r = prism("build", "--no-progress", "-v", cwd=d)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no @program" not in r.stderr and r.stderr.strip() == ""
    assert "compiled 4" in r.stdout  # cube + lights_array, two variants each; the include and wip/ are not units
    assert "  include shaders/include/lighting.glsl (included by another source" in r.stdout
    assert sorted(p.parent.relative_to(d / "out").as_posix() for p in (d / "out").rglob("manifest.json")) == \
        ["cube/Q-1", "cube/Q-2", "lights_array/Q-1", "lights_array/Q-2"]
    # without -v the include is silent; a second build is a no-op
    r = prism("build", "--no-progress", cwd=d)
    assert r.returncode == 0 and "include" not in r.stdout and "up to date 4" in r.stdout


def test_without_exclude_the_broken_file_is_a_unit(tmp_path):
    """The exclude key is what keeps wip/ out: without it the broken file is compiled (and fails, once per
    variant) while the include is still skipped — a file is skipped only when another source includes it."""
    d = _project(tmp_path)
    r = prism("build", "--no-progress", cwd=d)
    assert r.returncode == 1
    assert r.stderr.count("shaders/wip/broken.glsl:") >= 2 and "no @program" not in r.stderr
    assert "failed 2" in r.stdout


def test_an_unincluded_file_without_program_still_fails(tmp_path):
    """A file no source includes is not guessed to be an include: its missing @program is reported."""
    d = _project(tmp_path, 'exclude = ["shaders/wip/*.glsl", "shaders/lights_array.glsl"]')
    r = prism("build", "--no-progress", cwd=d)
    assert r.returncode == 1 and "shaders/include/lighting.glsl:" in r.stderr, r.stderr
    assert "no @program" in r.stderr


def test_exclude_must_be_globs(tmp_path):
    d = _project(tmp_path, "exclude = [1]")
    r = prism("build", "--no-progress", cwd=d)
    assert r.returncode == 1 and "pyproject.toml" in r.stderr and "exclude must be a list of globs" in r.stderr
    assert "Traceback" not in r.stderr
