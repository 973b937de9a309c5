"""The two image tiers of `prism validate`, over matrix cells.

- golden tier (per cell, in the run that rendered it): the image against
  `<source dir>/golden/<source stem>/<program>/<renderer>-<target>-f<i>.png`, exact or ±1/255;
- cross tier (per shader × program × frame, over every cell of the report — again after a merge):
  every image against the frame's consensus image (FLIP, CTS position-tolerant compare).

Thresholds and the consensus rule are validate's (`toolchain.validate`), so a cell means the same in
`prism validate` and `prism matrix`.
"""
from __future__ import annotations

import hashlib
import os
import shutil
from pathlib import Path

from .model import MatrixCell, sort_key


class Comparer:
    """compare() memoised on image content (identical pairs are common across drivers)."""

    def __init__(self):
        self.memo: dict = {}

    def __call__(self, a, b, **kw):
        from ..render.compare import compare

        key = (hashlib.sha1(a.tobytes()).digest(), hashlib.sha1(b.tobytes()).digest(), a.shape, b.shape,
               tuple(sorted(kw.items())))
        if key not in self.memo:
            self.memo[key] = compare(a, b, **kw)
        return self.memo[key]


def golden_tier(cell: MatrixCell, golden_file: Path, out_dir: Path, compare: Comparer) -> None:
    """Judge one rendered cell against its golden (if one exists); copies the golden into the report."""
    from ..render.compare import heatmap, judge, read_png
    from ..validate import _thresholds

    cell.golden_status = None
    cell.golden_metrics = None
    cell.reasons["golden"] = []
    if cell.image is None or not golden_file.exists():
        return
    img_path = out_dir / cell.image
    rel = Path(cell.image).parent / "golden" / golden_file.name
    (out_dir / rel).parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(golden_file, out_dir / rel)
    cell.golden = rel.as_posix()
    g, img = read_png(str(golden_file)), read_png(str(img_path))
    m = compare(g, img)
    cell.golden_metrics = m.to_dict()
    ok, why = judge(m, _thresholds(cell.target, "golden"))
    cell.golden_status = "pass" if ok else "fail"
    if not ok:
        cell.reasons["golden"] = list(why)
        hm = Path(cell.image).parent / f"heatmap-golden-{Path(cell.image).stem}.png"
        heatmap(g, img, out_dir / hm)
        cell.golden_heatmap = hm.as_posix()


def cross_tier(cells: list[MatrixCell], out_dir: Path, compare: Comparer | None = None) -> None:
    """Judge every rendered cell against its frame's consensus image; then derive each cell's status."""
    from ..render.compare import heatmap, judge, read_png
    from ..validate import _consensus, _thresholds

    compare = compare or Comparer()
    groups: dict[tuple, list[MatrixCell]] = {}
    for c in sorted(cells, key=sort_key):
        c.cross_status, c.cross_metrics, c.cross_reference = None, None, None
        c.reasons["cross"] = []
        if c.cross_heatmap and (out_dir / c.cross_heatmap).exists():
            os.unlink(out_dir / c.cross_heatmap)
        c.cross_heatmap = None
        if c.image and c.render_status == "ok":
            groups.setdefault((c.shader, c.program, c.frame, c.time), []).append(c)
    for frame_cells in groups.values():
        if len(frame_cells) < 2:
            continue
        images = {c.key: read_png(str(out_dir / c.image)) for c in frame_cells}
        voters = [c for c in frame_cells if c.golden_status != "fail"] or frame_cells
        ref = _consensus([_Named(c) for c in voters], images).cell
        ref.cross_status = "reference"
        for c in frame_cells:
            if c is ref:
                continue
            a, b = images[ref.key], images[c.key]
            if a.shape != b.shape:
                c.cross_status = "fail"
                c.cross_reference = ref.key
                c.reasons["cross"] = [f"vs {ref.renderer}/{ref.target}: image size {b.shape[1]}x{b.shape[0]} "
                                      f"!= {a.shape[1]}x{a.shape[0]}"]
                continue
            m = compare(a, b)
            c.cross_metrics = m.to_dict()
            c.cross_reference = ref.key
            ok, why = judge(m, _thresholds(c.target, "cross"))
            c.cross_status = "pass" if ok else "fail"
            if not ok:
                c.reasons["cross"] = [f"vs {ref.renderer}/{ref.target}: {w}" for w in why]
                hm = Path(c.image).parent / f"heatmap-cross-{Path(c.image).stem}.png"
                heatmap(a, b, out_dir / hm)
                c.cross_heatmap = hm.as_posix()
    for c in cells:
        c.derive()


class _Named:
    """validate._consensus wants `.name` keys into the images dict."""

    def __init__(self, cell: MatrixCell):
        self.cell = cell
        self.name = cell.key
