"""Input attachments (`subpassInput`) are read as textures on every API but Vulkan: each keeps its own
HLSL t register, Metal texture index and reflection entry. Their SPIR-V image type has Sampled = 2, as a
storage image's has; counting them as storage images (the last stop's storage-image space) put all three
of a deferred-shading composition pass at register t0 in HLSL (the same texture read three times) and
listed them as read-write storage images."""
from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

from .conftest import ROOT, prism

SOURCE = ROOT / "tests" / "corpus" / "deferred_composition.frag"
NAMES = ["samplerPosition", "samplerNormal", "samplerAlbedo"]  # input_attachment_index 0, 1, 2 at bindings 0-2


def _compile(tmp_path: Path) -> Path:
    shutil.copy(SOURCE, tmp_path / SOURCE.name)
    r = prism("compile", SOURCE.name, "--no-cache", "-o", "out", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    return tmp_path / "out"


def test_each_input_attachment_keeps_its_own_register_and_texture_index(tmp_path):
    out = _compile(tmp_path)
    for target in ("hlsl5", "hlsl6"):
        code = (out / f"deferred_composition.frag.{target}.hlsl").read_text()
        regs = {n: re.search(rf"\b{n}\s*:\s*register\((t\d+)[,)]", code) for n in NAMES}
        assert all(regs.values()), code
        assert [regs[n].group(1) for n in NAMES] == ["t0", "t1", "t2"], code
    metal = (out / "deferred_composition.frag.metal").read_text()
    assert [re.search(rf"\b{n} \[\[texture\((\d+)\)\]\]", metal).group(1) for n in NAMES] == ["0", "1", "2"], metal


def test_input_attachments_are_textures_in_the_reflection_not_storage_images(tmp_path):
    program = json.loads((_compile(tmp_path) / "reflection.json").read_text())["programs"]["deferred_composition"]
    assert [t["name"] for t in program["textures"]] == NAMES, program["textures"]
    assert program["storage_images"] == []
    assert all("access" not in t for t in program["textures"])
