"""A synthetic shader corpus (for bench/scale.py): N programs derived from the bundled shaders.

    python bench/synth.py OUT_DIR N [--from shaders/]

Program k is bundled shader k mod M (the M annotated sources with a scene in the source directory,
sorted), with its module renamed `<module>_s<k>` and a define of its own in every fragment stage:
`#define PRISM_SYNTH_K k`, which scales the colour output by (1 - k * 1e-7) — a different constant in
each program's SPIR-V (so N distinct programs, nothing cached or deduplicated away) and no visible
change (under 1/40 of an 8-bit step at k = 1000), so each keeps its scene's [[expect]] entries. Each
gets its scene (`<name>.scene.toml`, the original's) and the source directory's `include/` is copied
beside them. No goldens: cells are judged by the cross tier and the expectations.
"""
from __future__ import annotations

import argparse
import re
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
_FS_BLOCK = re.compile(r"(?ms)^@fs[ \t]+\S+[ \t]*\n(.*?)^@end")
_OUT_VAR = re.compile(r"(?m)^\s*(?:layout\s*\([^)]*\)\s*)?out\s+(?:highp\s+|mediump\s+)?vec4\s+(\w+)\s*;")
_MAIN = re.compile(r"\bvoid\s+main\s*\(\s*(?:void)?\s*\)")
_MODULE = re.compile(r"(?m)^@module[ \t]+(\w+)")


def bases(source_dir: Path = ROOT / "shaders") -> list[Path]:
    """The annotated sources that have a scene and a vec4 colour output (the first one declared is
    scaled) in every fragment stage."""
    out = []
    for f in sorted(source_dir.glob("*.glsl")):
        text = f.read_text(encoding="utf-8")
        blocks = _FS_BLOCK.findall(text)
        if f.with_suffix(".scene.toml").is_file() and blocks and \
                all(_OUT_VAR.search(b) and len(_MAIN.findall(b)) == 1 for b in blocks):
            out.append(f)
    return out


def variant(text: str, k: int) -> str:
    """Source `text` as synthetic program k (module renamed, each fragment stage's output scaled)."""
    def fs(m: re.Match) -> str:
        body = m.group(1)
        out = _OUT_VAR.search(body).group(1)
        body = _MAIN.sub("void prism_synth_main()", body)
        body += (f"#define PRISM_SYNTH_K {k}\n"
                 f"void main() {{\n    prism_synth_main();\n"
                 f"    {out}.rgb *= 1.0 - float(PRISM_SYNTH_K) * 1.0e-7;\n}}\n")
        return m.group(0)[:m.start(1) - m.start(0)] + body + "@end"

    text = _FS_BLOCK.sub(fs, text)
    if _MODULE.search(text):
        text = _MODULE.sub(lambda m: f"@module {m.group(1)}_s{k}", text, count=1)
    return text


def generate(out_dir: Path, n: int, source_dir: Path = ROOT / "shaders") -> list[Path]:
    """Write N synthetic programs (+ scenes, include/) into `out_dir`; returns the sources."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    src = bases(source_dir)
    if not src:
        raise SystemExit(f"bench/synth.py: no usable annotated sources with scenes in {source_dir}")
    if (source_dir / "include").is_dir() and not (out_dir / "include").exists():
        shutil.copytree(source_dir / "include", out_dir / "include")
    made = []
    for k in range(n):
        base = src[k % len(src)]
        name = f"{base.stem}_s{k:04d}"
        (out_dir / f"{name}.glsl").write_text(variant(base.read_text(encoding="utf-8"), k), encoding="utf-8")
        shutil.copyfile(base.with_suffix(".scene.toml"), out_dir / f"{name}.scene.toml")
        made.append(out_dir / f"{name}.glsl")
    return made


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out_dir")
    ap.add_argument("n", type=int)
    ap.add_argument("--from", dest="source_dir", default=str(ROOT / "shaders"))
    args = ap.parse_args()
    made = generate(Path(args.out_dir), args.n, Path(args.source_dir))
    print(f"bench/synth.py: {len(made)} programs from {len(bases(Path(args.source_dir)))} bundled shaders "
          f"-> {args.out_dir}")


if __name__ == "__main__":
    main()
