"""Report (not a test): the MSL check's clang run against the stand-in's PCH says exactly what it says against
the plain headers (toolchain/back/msl/pch.py), on every MSL output of the given sources.

    python bench/msl_pch_verdicts.py [DIR_OR_FILE ...]   (default: shaders/ and tests/corpus/)

Each source is compiled with `--targets msl --no-msl-check` (one process, the CLI's `main`); each MSL stage
is then run through clang both ways, as is and in three edited variants (a type error, an overload error,
a gap of the stand-in), and the exit statuses, clang's located errors (file name, line, column, message)
and the verdicts compared. Exit status 1 when any differs.
"""
from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
import tempfile
from collections import Counter
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from toolchain.back.msl import check, clang, pch, source, verdict  # noqa: E402
from toolchain.cli import main as cli_main  # noqa: E402

SUFFIXES = {".glsl", ".vert", ".frag", ".comp", ".wgsl", ".hlsl"}
VARIANTS = {
    "type error": lambda t: t + "\nstatic int prism_bad = float4(1.0f);\n",
    "overload": lambda t: t + "\nstatic float prism_dot = metal::dot(float3(1.0f), float4(1.0f));\n",
    "gap": lambda t: t.replace("using namespace metal;",
                               "using namespace metal;\nstatic metal::imageblock<int> prism_gap;", 1),
}


def msl_files(sources: list[Path], out: Path) -> list[Path]:
    files = []
    for i, src in enumerate(sources):
        d = out / str(i)
        with contextlib.redirect_stderr(io.StringIO()), contextlib.chdir(src.parent):
            try:
                rc = cli_main(["compile", src.name, "--targets", "msl", "--no-msl-check", "--no-cache", "-q",
                               "-o", str(d)])
            except SystemExit as exc:
                rc = exc.code
        if rc == 0:
            files += sorted(d.rglob("*.metal"))
    return files


def outcome(cmd: list[str], text: str) -> tuple:
    r = subprocess.run(cmd, input=text, capture_output=True, text=True)
    diags = [(os.path.basename(d.file), d.line, d.col, d.message, d.standin) for d in verdict.diagnostics(r.stderr)]
    return r.returncode == 0, diags, verdict.judge(r.stderr, r.returncode)


def main() -> int:
    args = [Path(a).resolve() for a in sys.argv[1:]] or [ROOT / "shaders", ROOT / "tests" / "corpus"]
    sources = sorted(p for a in args for p in ([a] if a.is_file() else a.rglob("*")) if p.suffix in SUFFIXES)
    cxx = clang.clang()
    if cxx is None:
        raise SystemExit("no clang")
    made = pch.ready(cxx, check._checker_key(cxx).hexdigest())
    if made is None:
        raise SystemExit("the PCH could not be built")
    with tempfile.TemporaryDirectory() as tmp:
        files = msl_files(sources, Path(tmp))

        def compare(f: Path) -> list[tuple[str, str, str, bool]]:
            text = f.read_text()
            rows = []
            for kind, edit in {"as is": lambda t: t, **VARIANTS}.items():
                prepared = source.prepare(edit(text)).text
                if not pch.usable(prepared):
                    rows.append((f.name, kind, "PCH not usable", True))
                    continue
                plain, with_pch = outcome(pch.command(cxx, None), prepared), outcome(pch.command(cxx, made), prepared)
                v = plain[2]
                rows.append((f.name, kind, "pass" if v.ok else "error" if v.error else "gaps", plain == with_pch))
            return rows

        with ThreadPoolExecutor(os.cpu_count() or 2) as pool:
            rows = [r for rs in pool.map(compare, files) for r in rs]
    counts = Counter((kind, what) for _, kind, what, _ in rows)
    differ = [r for r in rows if not r[3]]
    print(f"{len(sources)} sources, {len(files)} MSL stages; plain headers' verdicts: "
          + ", ".join(f"{k} {w}: {n}" for (k, w), n in sorted(counts.items())))
    print("with the PCH: " + ("the same exit statuses, errors and verdicts everywhere" if not differ
                              else f"{len(differ)} DIFFER"))
    for name, kind, what, _ in differ[:20]:
        print(f"  DIFFERENT {name} ({kind}; plain: {what})")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
