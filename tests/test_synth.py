"""bench/synth.py, the synthetic corpus of bench/scale.py: N distinct programs that compile, each
with its scene, derived from the bundled shaders (issue 20)."""
from __future__ import annotations

import hashlib
import sys

from tests.conftest import ROOT, SHADERS

sys.path.insert(0, str(ROOT / "bench"))
import synth  # noqa: E402


def test_the_generator_writes_n_distinct_programs_that_compile(tmp_path):
    import toolchain

    bases = synth.bases(SHADERS)
    assert len(bases) >= 10  # the bundled annotated shaders with scenes
    n = len(bases) + 3       # some bases used twice: their variants must differ too
    made = synth.generate(tmp_path / "corpus", n, SHADERS)
    assert len(made) == n == len({p.name for p in made})
    spirv = set()
    for src in made:
        assert src.with_suffix(".scene.toml").is_file()
        bundle = toolchain.compile(str(src), targets=["spirv"])
        frag = b"".join(st.code if isinstance(st.code, bytes) else st.code.encode()
                        for p in bundle.programs.values() for stage, st in p.outputs["spirv"].items()
                        if stage == "fragment")
        spirv.add(hashlib.sha256(frag).hexdigest())
    assert len(spirv) == n  # every program's fragment SPIR-V is its own


def test_a_variant_scales_each_fragment_output_by_its_own_constant():
    text = (SHADERS / "two_programs.glsl").read_text()
    v = synth.variant(text, 7)
    assert v.count("#define PRISM_SYNTH_K 7") == text.count("\n@fs ") == 2
    assert v.count("void prism_synth_main()") == 2 and "@module two_programs_s7" in v
    assert synth.variant(text, 8) != v
