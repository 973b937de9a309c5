"""Render validation: draw a program from every target on every renderer and diff the images.

    artifacts (compiled, with descriptors) + scene
      -> one long-lived worker per renderer, one request per target   (toolchain.render.runner)
      -> golden tier: the same renderer against its golden image      (exact or ±1/255)
      -> cross tier: every cell against the frame's consensus image   (tolerant: FLIP, CTS compare)
      -> cells with status, metrics and timings; heatmaps for failures

Thresholds come from the target profiles (`[thresholds.golden]`, `[thresholds.cross]`), not from code.
"""
from __future__ import annotations

import json
import os
import shutil
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path

from prism_runtime import read_manifest

from ..errors import Diagnostic, PrismError



@dataclass
class Cell:
    """One renderer × target × frame."""

    renderer: str
    target: str
    frame: int
    time: float
    status: str = "pass"  # pass | fail | no-consensus | crash | timeout | unavailable | error
    image: str | None = None
    golden: str | None = None
    golden_metrics: dict | None = None
    cross_metrics: dict | None = None
    cross_reference: str | None = None
    reasons: list[str] = field(default_factory=list)
    heatmap: str | None = None
    device: str = ""
    driver: str = ""
    init_ms: float = 0.0
    pipeline_ms: float = 0.0
    frame_ms: float = 0.0
    start_ms: float = 0.0  # start-up of the worker process that drew it (imports, prepare(): the browser)
    pid: int = 0            # the worker process that drew it

    @property
    def name(self) -> str:
        return f"{self.renderer}/{self.target}/f{self.frame}"


@dataclass
class Report:
    source: str
    program: str
    scene: str
    artifacts: str
    cells: list[Cell]
    golden_dir: str
    updated: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    compile_ms: float = 0.0
    work_dir: str = ""
    temporary: bool = False  # work_dir was made for this run (no out_dir): cleanup() removes it
    not_rendered: dict[str, str] = field(default_factory=dict)  # compiled target -> why no cell draws it

    def cleanup(self) -> None:
        """Remove a temporary work directory (images, heatmaps) once the report has been used."""
        if self.temporary and self.work_dir:
            shutil.rmtree(self.work_dir, ignore_errors=True)

    @property
    def passed(self) -> bool:
        return bool(self.cells) and all(c.status == "pass" for c in self.cells)

    def to_dict(self) -> dict:
        return {"schema": "prism-validate/1", "source": self.source, "program": self.program,
                "scene": self.scene, "artifacts": self.artifacts, "golden_dir": self.golden_dir,
                "passed": self.passed, "compile_ms": self.compile_ms, "warnings": self.warnings,
                "updated": self.updated, "not_rendered": self.not_rendered,
                "cells": [asdict(c) for c in self.cells]}


def _artifacts(source, out_dir: Path, targets) -> tuple[Path, dict, float]:
    import time

    sources = [str(s) for s in source] if isinstance(source, (list, tuple)) else [str(source)]
    src = Path(sources[0])
    if src.is_dir():
        manifest = src / "manifest.json"
        if not manifest.exists():
            raise PrismError(Diagnostic(str(src), 0, 0, "not an artifact directory (no manifest.json)"))
        return src.resolve(), read_manifest(src), 0.0
    from ..build_one import compile_to_dir
    from ..options import CompileOptions

    art = out_dir / "artifacts"
    t = time.perf_counter()
    compile_to_dir(sources, str(art), CompileOptions(targets=targets), isolate=True)
    return art, read_manifest(art), (time.perf_counter() - t) * 1000


def _scene_path(scene: str | None, manifest: dict, source: str) -> str:
    if scene:
        return scene
    origin = Path(manifest.get("source_path") or manifest["source"])
    candidates = [origin.with_suffix(".scene.toml"), Path(source).with_suffix(".scene.toml")]
    # a stage pair (lit.vs + lit.fs, wave_vs.glsl + wave_fs.glsl): the program's scene beside it
    candidates += [origin.parent / f"{p}.scene.toml" for p in manifest.get("programs", {})]
    for c in candidates:
        if c.exists():
            return str(c)
    raise PrismError(Diagnostic(str(manifest["source"]), 0, 0,
                                f"no scene file for this shader (looked for {candidates[0]}): pass --scene"))


def _check_targets(manifest: dict, program: str, art: Path) -> None:
    """Every target the compile was asked for must be in the artifacts: a lost one is an error, not a
    smaller pass count."""
    from ..targets import default_targets

    asked = manifest.get("targets") or (manifest.get("options", {}).get("targets") or default_targets())
    have = manifest["programs"][program]["targets"]
    lost = [t for t in asked if t not in have]
    if lost:
        raise PrismError(Diagnostic(str(art / "manifest.json"), 0, 0,
                                    f"program '{program}' lacks target(s) {', '.join(lost)} that the compile was asked "
                                    f"for (it has {', '.join(sorted(have)) or 'none'}): the artifacts are incomplete"))


def default_golden_dir(manifest: dict, program: str) -> Path:
    """Goldens live beside the source: `<source dir>/golden/<source stem>/<program>/` (by file, not
    @module: several sources may share a module, e.g. scene variants including one shader)."""
    src = Path(manifest.get("source_path") or manifest["source"])
    return src.parent / "golden" / src.name.split(".")[0] / program


def validate(source: str | list[str], *, renderers: list[str] | None = None, scene: str | None = None,
             frames: list[float] | None = None, out_dir: str | None = None, update_golden: bool = False,
             golden_dir: str | None = None, targets: list[str] | None = None, jobs: int = 2,
             timeout: float = 120.0) -> Report:
    """Compile (unless `source` is an artifact directory), render every cell, compare, judge.
    Without `out_dir` the images live in a temporary directory: call `Report.cleanup()` when done."""
    keep = out_dir is not None
    work = Path(out_dir).resolve() if keep else Path(tempfile.mkdtemp(prefix="prism-validate-"))
    work.mkdir(parents=True, exist_ok=True)
    from .runner import RendererPool

    with RendererPool() as pool:
        _prestart(pool, source, renderers, targets)
        try:
            return _validate(source, work, keep, renderers=renderers, scene=scene, frames=frames,
                             update_golden=update_golden, golden_dir=golden_dir, targets=targets, jobs=jobs,
                             timeout=timeout, pool=pool)
        except BaseException:
            if not keep:
                shutil.rmtree(work, ignore_errors=True)
            raise


def _prestart(pool, source: str, renderers, targets) -> None:
    """Worker processes whose renderer has a slow set-up (a backend `prepare()`: the browser launch,
    wgpu's library load), started now so that it overlaps the compile; one per registry `process`.
    Only for renderers that will get a cell: a known name drawing a target this run compiles (or the
    artifacts hold)."""
    from . import registry

    if targets:
        wanted = set(targets)
    elif not isinstance(source, (list, tuple)) and Path(source).is_dir() and \
            (Path(source) / "manifest.json").is_file():
        try:
            progs = json.loads((Path(source) / "manifest.json").read_text()).get("programs", {})
        except ValueError:
            return
        wanted = {t for p in progs.values() for t in p.get("targets", {})}
    else:
        from ..targets import default_targets
        wanted = set(default_targets())
    known = registry.renderers()
    started = set()
    for r in renderers or known:
        info = known.get(r)
        if info is None or info.process in started or not wanted & set(info.targets) or not info.prepares:
            continue
        started.add(info.process)
        pool.prestart(r)


def _validate(source: str, work: Path, keep: bool, *, renderers, scene, frames, update_golden, golden_dir,
              targets, jobs, timeout, pool) -> Report:
    from . import judge, registry
    from .compare import heatmap, read_png
    from .scene import load_scene

    compare = judge.Comparer()

    art, manifest, compile_ms = _artifacts(source, work, targets)
    scene_file = _scene_path(scene, manifest, source[0] if isinstance(source, (list, tuple)) else source)
    sc = load_scene(scene_file)
    program = sc.program or next(iter(manifest["programs"]))
    if program not in manifest["programs"]:
        raise PrismError(Diagnostic(scene_file, 1, 1, f"scene names program '{program}', which the shader "
                                                      f"does not define ({', '.join(manifest['programs'])})"))
    frame_list = list(frames) if frames is not None else list(sc.frames)
    compiled = set(manifest["programs"][program]["targets"])
    _check_targets(manifest, program, art)
    golden = Path(golden_dir) if golden_dir else default_golden_dir(manifest, program)
    images_dir = work / "images"
    images_dir.mkdir(exist_ok=True)
    report = Report(source=" ".join(source) if isinstance(source, (list, tuple)) else str(source), program=program, scene=scene_file, artifacts=str(art), cells=[],
                    golden_dir=str(golden), compile_ms=compile_ms, work_dir=str(work), temporary=not keep)

    jobs_list = []
    known = registry.names()
    for r in renderers or known:
        if r not in known:
            raise PrismError(Diagnostic("<command line>", 0, 0, f"unknown renderer '{r}' "
                                                                f"(known: {', '.join(known)})"))
        for t in registry.targets_for(r):
            if t in compiled:
                jobs_list.append((r, t))
    if not jobs_list:
        raise PrismError(Diagnostic(str(source), 0, 0, "no compiled target is consumed by the chosen renderers"))
    drawn = {t for _r, t in jobs_list}
    report.not_rendered = {t: ("no renderer here draws it" if not registry.renderers_for(t) else
                               f"not drawn by the chosen renderers ({', '.join(renderers or known)})")
                           for t in sorted(compiled - drawn)}

    known_info = registry.renderers()
    by_process: dict[str, list[tuple[str, str]]] = {}
    for r, t in jobs_list:
        by_process.setdefault(known_info[r].process, []).append((r, t))

    def run(proc: str):
        """The cells of the renderers sharing one worker process (usually one renderer; the browser
        renderers share one Chromium), one request per target on one long-lived worker: a crash
        costs its own target's cells, the next target gets a fresh process."""
        out = []
        with pool.process(by_process[proc][0][0]) as worker:
            for r, t in by_process[proc]:
                req = {"op": "draw", "renderer": r, "artifacts": str(art), "program": program, "target": t,
                       "scene": scene_file, "frames": frame_list, "out_dir": str(images_dir)}
                out.append(((r, t), worker.request(req, timeout=timeout)))
        return out

    # The slowest processes first (browser start, wgpu's pipeline compile), so the others fill the
    # second worker meanwhile.
    slow = {info.process for info in known_info.values() if info.prepares}
    order = sorted(by_process, key=lambda p: (p not in slow, p))
    with ThreadPoolExecutor(max(1, jobs)) as ex:
        results = [item for group in ex.map(run, order) for item in group]
    results.sort(key=lambda item: jobs_list.index(item[0]))

    for (r, t), res in results:
        status = res.get("status", "error")
        timings = res.get("timings", {})
        for i, ft in enumerate(frame_list):
            cell = Cell(r, t, i, ft, device=res.get("device", ""), driver=res.get("driver", ""),
                        init_ms=float(timings.get("init_ms", 0.0)), pipeline_ms=float(timings.get("pipeline_ms", 0.0)))
            frames_ms = timings.get("frames_ms") or []
            cell.frame_ms = float(frames_ms[i]) if i < len(frames_ms) else 0.0
            cell.start_ms = _start_ms(res)
            cell.pid = int((res.get("process") or {}).get("pid", 0))
            if status != "ok":
                cell.status = status if status in ("crash", "timeout", "unavailable") else "error"
                cell.reasons.append(res.get("message", status).strip().splitlines()[-1] if res.get("message") else status)
            elif i >= len(res.get("images") or []) or not Path(res["images"][i]).is_file():
                cell.status = "error"
                cell.reasons.append(f"renderer {r} reported no image for frame {i}")
            else:
                cell.image = res["images"][i]
                for w in res.get("warnings", []):
                    if w not in report.warnings:
                        report.warnings.append(w)
            report.cells.append(cell)

    # Content tier: what the scene says a correct image shows (every cell, golden or not).
    for (r, t) in jobs_list:
        group = sorted((c for c in report.cells if (c.renderer, c.target) == (r, t)), key=lambda c: c.frame)
        images = [read_png(c.image) if c.image else None for c in group]
        expect = sc.expect if frame_list == list(sc.frames) else []
        for i, why in judge.content(expect, images).items():
            group[i].status = "fail"
            group[i].reasons += why

    # Golden tier: the same renderer against its own golden.
    for cell in report.cells:
        if cell.image is None:
            continue
        g = golden / Path(cell.image).name
        cell.golden = str(g)
        img = read_png(cell.image)
        if update_golden and any(w.startswith("content: ") for w in cell.reasons):
            report.updated.append(f"refused  {g}: the image breaks the scene's expectations "
                                  f"({next(w for w in cell.reasons if w.startswith('content: '))})")
        elif update_golden:
            if not g.exists():
                report.updated.append(f"new      {g}")
            else:
                m = compare(read_png(str(g)), img, flip=False)
                if m.max_diff:
                    report.updated.append(f"changed  {g} (max diff {m.max_diff}, {m.over_threshold_count} px > 4)")
            g.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(cell.image, g)
        if not g.exists():
            cell.reasons.append("no golden image (bless with --update-golden)")
            continue
        gimg = read_png(str(g))
        ok, cell.golden_metrics, why = judge.golden(img, gimg, cell.target, compare)
        if not ok:
            cell.status = "fail"
            cell.reasons += [f"golden: {w}" for w in why]
            cell.heatmap = str(work / "heatmaps" / f"golden-{Path(cell.image).stem}.png")
            os.makedirs(Path(cell.heatmap).parent, exist_ok=True)
            heatmap(gimg, img, cell.heatmap)

    # Cross tier: against the frame's reference image (toolchain.render.judge: one vote per API family).
    for i in range(len(frame_list)):
        frame_cells = [c for c in report.cells if c.frame == i and c.image]
        images = {c.name: read_png(c.image) for c in frame_cells}
        entries = [judge.Entry(c.name, f"{c.renderer}/{c.target}", c.target,
                               False if any(w.startswith("content: ") for w in c.reasons) else
                               None if c.golden_metrics is None else c.status == "pass") for c in frame_cells]
        verdicts = judge.cross(entries, images, compare)
        by_name = {c.name: c for c in frame_cells}
        for name, v in verdicts.items():
            cell = by_name[name]
            if v.status == "reference":
                continue
            cell.cross_metrics, cell.cross_reference = v.metrics, v.reference
            if v.status in ("fail", "no-consensus"):
                if cell.status == "pass":
                    cell.status = v.status
                cell.reasons += v.reasons
                if v.reference and v.metrics:
                    cell.heatmap = cell.heatmap or str(work / "heatmaps" / f"cross-{Path(cell.image).stem}.png")
                    os.makedirs(Path(cell.heatmap).parent, exist_ok=True)
                    heatmap(images[v.reference], images[name], cell.heatmap)
    if keep:
        (work / "report.json").write_text(json.dumps(report.to_dict(), indent=2) + "\n")
    return report


def _start_ms(res: dict) -> float:
    """The start-up of the worker process that drew a result (spawn to ready: Python, imports, the
    backend's prepare(), e.g. the browser launch), shared by every cell that process drew."""
    return float((res.get("process") or {}).get("start_ms", 0.0))


def format_table(report: Report) -> str:
    """Renderer × target × frame with metrics and times, one line per cell."""
    head = f"{'cell':<24} {'status':<11} {'golden max':>10} {'cross FLIP':>10} {'tolerant':>9} " \
           f"{'init ms':>8} {'pipe ms':>8} {'frame ms':>9}"
    lines = [f"prism validate {report.source} (program {report.program}, scene {report.scene})", head,
             "-" * len(head)]
    for c in report.cells:
        gm = c.golden_metrics["max_diff"] if c.golden_metrics else "-"
        cf = f"{c.cross_metrics['flip_mean']:.4f}" if c.cross_metrics else ("ref" if c.image else "-")
        tol = f"{c.cross_metrics['tolerant_fail_share']:.4f}" if c.cross_metrics else "-"
        lines.append(f"{c.name:<24} {c.status:<11} {gm!s:>10} {cf:>10} {tol:>9} "
                     f"{c.init_ms:8.1f} {c.pipeline_ms:8.1f} {c.frame_ms:9.1f}")
        for why in c.reasons:
            lines.append(f"    {why}")
    for t, why in report.not_rendered.items():
        lines.append(f"{t:<24} compiled, not rendered ({why})")
    n_pass = sum(c.status == "pass" for c in report.cells)
    nr = f"; {', '.join(report.not_rendered)} compiled, not rendered" if report.not_rendered else ""
    nog = "; no golden: cross-renderer agreement and the scene's expectations only" \
        if report.cells and all(c.golden_metrics is None for c in report.cells) else ""
    lines.append(f"{n_pass}/{len(report.cells)} cells pass{nr}{nog}" + ("" if report.passed else "  -> FAILED"))
    return "\n".join(lines)
