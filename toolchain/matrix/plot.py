"""speed_vs_error.png: render time (x) against error (y), one labelled point per target × renderer.

x: mean per-cell render time (context/device init + pipeline + one frame, ms) over the drawn cells;
y: the worst FLIP mean of those cells (vs golden or vs the cross-renderer reference)."""
from __future__ import annotations

from pathlib import Path

from .model import MatrixCell
from .summary import columns


def points(cells: list[MatrixCell]) -> list[tuple[str, float, float, int]]:
    out = []
    for col in columns(cells):
        drawn = [c for c in cells if c.column == col and c.image]
        if not drawn:
            continue
        x = sum(c.render_ms() for c in drawn) / len(drawn)
        flips = [c.worst_flip() for c in drawn if c.worst_flip() is not None]
        out.append((col, x, max(flips) if flips else 0.0, len(drawn)))
    return out


def write(report: dict, out_dir: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = Path(out_dir) / "speed_vs_error.png"
    pts = points(report["cells"])
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    for label, x, y, n in pts:
        ax.scatter([x], [y], s=40)
        ax.annotate(f"{label} ({n})", (x, y), textcoords="offset points", xytext=(5, 5), fontsize=8)
    if not pts:
        ax.text(0.5, 0.5, "no drawn cells", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("render time per cell, ms (init + pipeline + frame, mean)")
    ax.set_ylabel("worst FLIP mean (vs golden / consensus)")
    ax.set_title("Prism matrix: speed vs error per target/renderer")
    ymax = max([y for _l, _x, y, _n in pts] + [0.0])
    ax.set_ylim(-0.002 - ymax * 0.05, max(ymax * 1.25, 0.01))
    ax.set_xlim(left=0)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(p)
    plt.close(fig)
    return p
