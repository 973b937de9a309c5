"""Run the probe table: compile each probe file per target and optimization level (timed), render
every (probe, target) on every renderer that consumes the target with the draw op's float32
readback (one batch request per renderer), and judge each lane x range against the reference.

    results = run(probes=None, renderers=None, targets=None, optimize=("O0",), out_dir="report/")

returns {"cells": [...], "renders": [...], "compiles": [...], "renderers": {...}}; see report.py.
"""
from __future__ import annotations

import json
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

from toolchain.precision import bounds, probes as probes_mod
from toolchain.precision.reference import FUNCS, reference



def renderer_targets() -> dict[str, tuple[str, ...]]:
    """Renderer -> the default targets it draws, for the renderers that read float32 targets back
    (`FLOAT_READBACK = True` in the backend module; toolchain.render.registry)."""
    from toolchain.render import registry
    from toolchain.targets import default_targets

    defaults = set(default_targets())
    out = {r: tuple(t for t in info.targets if t in defaults) for r, info in registry.renderers().items()
           if info.float_readback}
    return {r: ts for r, ts in out.items() if ts}

FRAMES = [0.0, 0.0, 0.0]       # three identical frames: render time = the fastest


def compile_probe_files(files: list[str], targets: list[str], optimize: list[str], work: Path,
                        defines: dict | None = None) -> tuple[dict, list[dict]]:
    """{(file, target, opt): artifact dir}, [compile records]. Each target compiled on its own (timed)."""
    from toolchain.build_one import compile_to_dir
    from toolchain.options import CompileOptions

    arts, recs = {}, []
    warm = False
    for f in files:
        for o in optimize:
            for t in targets:
                d = work / "art" / f"{Path(f).stem}-{o}-{t}"
                opts = CompileOptions(targets=[t], optimize=o, defines=dict(defines or {}))
                if not warm:   # load the native core once before timing
                    compile_to_dir([str(probes_mod.ROOT / f)], str(d), opts)
                    warm = True
                t0 = time.perf_counter()
                try:
                    compile_to_dir([str(probes_mod.ROOT / f) if not Path(f).is_absolute() else f], str(d), opts)
                    err = None
                except Exception as e:  # noqa: BLE001 - a compile failure is a report row, not a crash
                    err = str(e)
                ms = (time.perf_counter() - t0) * 1000.0
                size = sum(p.stat().st_size for p in d.glob("*") if p.suffix in (".spv", ".glsl", ".wgsl")) \
                    if err is None else 0
                recs.append({"file": f, "target": t, "optimize": o, "compile_ms": round(ms, 3), "error": err,
                             "code_bytes": size})
                if err is None:
                    arts[(f, t, o)] = d
    return arts, recs


def _inputs(p: probes_mod.Probe, work: Path, seed: int):
    table, spans = p.table(seed)
    rows = np.zeros((probes_mod.ROWS, 4), np.float32)
    flat = table.reshape(-1, 4)
    rows[:len(flat)] = flat
    path = work / "inputs" / f"{p.program}.bin"
    path.parent.mkdir(parents=True, exist_ok=True)
    rows.view(np.uint32).tofile(path)
    scene = work / "inputs" / f"{p.program}.scene.toml"
    scene.write_text(f'program = "{p.program}"\nresolution = [{probes_mod.GRID}, {probes_mod.GRID}]\n'
                     f'clear = [0.0, 0.0, 0.0, -1.0]\nframes = {FRAMES}\n\n[mesh]\nprimitive = "fullscreen"\n')
    return table, spans, path, scene


def run(probes=None, renderers=None, targets=None, optimize=("O0",), out_dir="report", timeout: float = 300.0,
        seed: int = 1, log=None) -> dict:
    probes = probes_mod.by_name(probes) if probes is None or (probes and isinstance(probes[0], str)) else list(probes)
    rt = renderer_targets()
    renderers = list(renderers or rt)
    cells_targets = {r: [t for t in rt.get(r, ()) if not targets or t in targets] for r in renderers}
    all_targets = sorted({t for ts in cells_targets.values() for t in ts})
    out = Path(out_dir).resolve()     # renderer workers run in the repository root: absolute paths
    work = out / "work"
    work.mkdir(parents=True, exist_ok=True)
    say = log or (lambda s: None)

    files = sorted({p.file for p in probes})
    say(f"compiling {len(files)} probe file(s) x {len(all_targets)} target(s) x {len(optimize)} optimization level(s)")
    arts, compiles = compile_probe_files(files, all_targets, list(optimize), work)
    ctime = {(c["file"], c["target"], c["optimize"]): c for c in compiles}
    inputs = {p.program: _inputs(p, work, seed) for p in probes}

    # one batch per renderer
    plan: dict[str, list[tuple]] = {}
    for r in renderers:
        for p in probes:
            for t in cells_targets[r]:
                for o in optimize:
                    if (p.file, t, o) in arts:
                        plan.setdefault(r, []).append((p, t, o))

    def render(r):
        reqs = [{"op": "draw", "artifacts": str(arts[(p.file, t, o)]), "program": p.program, "target": t,
                 "scene": str(inputs[p.program][3]), "out_dir": str(work / "frames" / f"{p.program}-{o}"),
                 "readback": "float32", "uniform_files": {"ProbeInputs": str(inputs[p.program][2])}}
                for p, t, o in plan.get(r, [])]
        from toolchain.render.runner import run_renderer
        t0 = time.perf_counter()
        res = run_renderer(r, {"op": "batch", "requests": reqs}, timeout)
        say(f"  {r}: {len(reqs)} probe render(s) in {time.perf_counter() - t0:.1f} s ({res.get('status')})")
        return r, res

    with ThreadPoolExecutor(max_workers=2) as ex:
        batches = dict(ex.map(render, [r for r in renderers if plan.get(r)]))

    cells, renders, infos = [], [], {}
    for r, res in batches.items():
        results = res.get("results") if res.get("status") == "ok" else None
        for k, (p, t, o) in enumerate(plan[r]):
            one = results[k] if results else res
            base = {"probe": p.program, "file": p.file, "target": t, "renderer": r, "optimize": o,
                    "compile_ms": ctime[(p.file, t, o)]["compile_ms"]}
            if one.get("status") != "ok":
                renders.append({**base, "status": one.get("status"), "message": one.get("message", "")})
                for lane in p.lanes:
                    for name, _a, _b in inputs[p.program][1]:
                        cells.append({**base, "lane": lane.name, "func": lane.func, "range": name,
                                      "status": "error", "message": str(one.get("message", ""))[:300]})
                continue
            infos.setdefault(r, {k2: one.get(k2) for k2 in ("device", "driver", "api_version")})
            tm = one.get("timings", {})
            rec = {**base, "status": "ok", "pipeline_ms": tm.get("pipeline_ms"),
                   "render_ms": min(tm.get("frames_ms") or [float("nan")])}
            renders.append(rec)
            got = _ordered(np.load(one["images"][0]), p.pixels())
            cells += judge_probe(p, inputs[p.program][0], inputs[p.program][1], got, {**base, **{
                "pipeline_ms": rec["pipeline_ms"], "render_ms": rec["render_ms"]}})
    return {"cells": cells, "renders": renders, "compiles": compiles, "renderers": infos,
            "probes": [{"program": p.program, "file": p.file, "stride": p.stride, "fp16": p.fp16, "note": p.note,
                        "lanes": [{"name": l.name, "func": l.func, "expr": l.expr} for l in p.lanes],
                        "ranges": [r.name for r in p.ranges]} for p in probes]}


def _ordered(img: np.ndarray, pixels: int) -> np.ndarray:
    """(H, W, 4) readback -> (pixels, 3) results in input order (by the index in channel a)."""
    flat = img.reshape(-1, img.shape[-1])
    idx = np.rint(flat[:, 3]).astype(np.int64)
    out = np.full((pixels, 3), np.nan, np.float64)
    keep = (idx >= 0) & (idx < pixels)
    out[idx[keep]] = flat[keep, :3]
    return out


def judge_probe(p: probes_mod.Probe, table: np.ndarray, spans, got: np.ndarray, base: dict) -> list[dict]:
    cells = []
    for li, lane in enumerate(p.lanes):
        for name, a, b in spans:
            args = [table[a:b, c].astype(np.float64) for c in lane.cols]
            g = got[a:b, li]
            cells.append({**base, "lane": lane.name, "func": lane.func, "range": name,
                          **judge_cell(lane.func, args, g, p.fp16, base.get("target", ""))})
    return cells


def _f(x) -> float | str:
    x = float(x)
    return x if np.isfinite(x) else ("nan" if np.isnan(x) else ("inf" if x > 0 else "-inf"))


def judge_cell(func: str, args: list[np.ndarray], got: np.ndarray, fp16: bool = False, target: str = "") -> dict:
    ref = reference(func, args, fp16)
    tol = bounds.tolerance(func, args, ref, fp16, target)
    j = bounds.judge(got, ref, tol, fp16)
    d = tol.defined
    n_def = int(d.sum())
    if n_def == 0:
        status, sel = "undefined", np.ones(d.shape, bool)
    else:
        status = "pass" if bool(j["ok"][d].all()) else "fail"
        sel = d
    u, a = j["ulp"][sel], j["abs"][sel]
    worst = int(np.argmax(np.where(sel, j["ulp"], -1.0))) if sel.any() else 0
    bad = d & ~j["ok"]
    if bad.any():
        worst = int(np.argmax(np.where(bad, j["ulp"], -1.0)))
    out = {"status": status, "n": int(len(got)), "n_defined": n_def, "n_fail": int(bad.sum()),
           "max_ulp": _f(u.max()) if u.size else 0.0, "max_abs": _f(a.max()) if a.size else 0.0,
           "rule": tol.rule, "spec": bounds.cite(func, target),
           "worst": {"input": [_f(x[worst]) for x in args[:4]], "got": _f(got[worst]), "ref": _f(ref[worst])}}
    und = ~d
    if und.any() and n_def:
        out["undefined"] = {"n": int(und.sum()), "max_ulp": _f(j["ulp"][und].max()), "max_abs": _f(j["abs"][und].max())}
    notes = []
    with np.errstate(all="ignore"):
        g32 = np.asarray(got, np.float64)
        den = (np.abs(ref) > 0) & (np.abs(ref) < 2.0 ** -126)
        if den.any():
            notes.append(f"{int((den & (g32 == 0)).sum())}/{int(den.sum())} denormal results flushed to zero")
        dargs = np.zeros(ref.shape, bool)
        for x in args:
            dargs |= (np.abs(x) > 0) & (np.abs(x) < 2.0 ** -126)
        if dargs.any():
            notes.append(f"{int(dargs.sum())} element(s) with denormal inputs")
        if func in ("muladd", "fma", "muladd_precise"):
            fused = np.float32(FUNCS["fma"](*args)).astype(np.float64)
            unfused = np.float32(FUNCS["muladd"](*args)).astype(np.float64)
            differ = fused != unfused
            if differ.any():
                nf = int((differ & (g32 == fused)).sum())
                out["fused"] = {"n": nf, "of": int(differ.sum())}
                notes.append(f"fused in {nf}/{int(differ.sum())} elements where fused != unfused")
    if fp16:
        ok16, fin, a16, u16 = fp16_device(func, args, ref)
        out["fp16_device"] = {"status": "pass" if bool(ok16[fin].all()) else "fail",
                              "max_ulp16": _f(u16[fin].max()) if fin.any() else 0.0,
                              "max_abs": _f(a16[fin].max()) if fin.any() else 0.0,
                              "n_fail": int((fin & ~ok16).sum())}
    if notes:
        out["notes"] = notes
    return out


def fp16_device(func: str, args: list[np.ndarray], ref16: np.ndarray):
    """How an fp16 device would fare: the fp16-emulating reference `ref16` against the exact result at
    the fp16-rounded inputs (shows range hazards: overflow past 65504 fails). Returns (ok, defined,
    abs error, fp16 ULP error) per element."""
    args16 = [np.asarray(x, np.float64).astype(np.float16).astype(np.float64) for x in args]
    with np.errstate(all="ignore"):
        ref64 = np.where(np.all([np.isfinite(x) for x in args16], axis=0), FUNCS[func](*args16), FUNCS[func](*args))
    tol64 = bounds.tolerance(func, args16, ref64, True)
    a16, u16 = bounds.errors(ref16, ref64, True)
    ok16 = (bounds._within(a16, u16, tol64) & np.isfinite(ref16)) | ~np.isfinite(ref64)   # fp16 overflow fails
    return ok16, np.isfinite(ref64), a16, u16


def write_json(results: dict, path: Path) -> None:
    path.write_text(json.dumps(results, separators=(",", ":"), allow_nan=False, default=str), encoding="utf-8")
