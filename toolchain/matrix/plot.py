"""speed_vs_error.png: render time (x) against error (y), one point per target × renderer.

x: the mean draw + readback time per frame (ms, log scale) over the cell's drawn frames — the steady
state; context start-up and the first pipeline are paid once per renderer process, by whichever
target it draws first, so they are reported in summary.md, not plotted;
y: the worst FLIP mean of those cells (vs golden or vs the cross-renderer consensus)."""
from __future__ import annotations

from pathlib import Path

from .model import MatrixCell
from .summary import columns

MARKERS = "osD^v<>pXh*"


def points(cells: list[MatrixCell]) -> list[tuple[str, float, float, int]]:
    """(target/renderer, mean frame ms, worst FLIP mean, drawn cells) per column with drawn cells."""
    out = []
    for col in columns(cells):
        drawn = [c for c in cells if c.column == col and c.image]
        if not drawn:
            continue
        x = sum(c.frame_ms for c in drawn) / len(drawn)
        flips = [c.worst_flip() for c in drawn if c.worst_flip() is not None]
        out.append((col, x, max(flips) if flips else 0.0, len(drawn)))
    return out


def write(report: dict, out_dir: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    p = Path(out_dir) / "speed_vs_error.png"
    pts = points(report["cells"])
    fig, ax = plt.subplots(figsize=(8.5, 4.8), dpi=100)
    for k, (label, x, y, n) in enumerate(pts):
        ax.scatter([max(x, 1e-3)], [y], s=55, marker=MARKERS[k % len(MARKERS)], label=f"{label} ({n} cells)",
                   alpha=0.85, zorder=3)
    if pts:
        from matplotlib.ticker import NullFormatter, ScalarFormatter

        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(ScalarFormatter())
        ax.xaxis.set_minor_formatter(ScalarFormatter() if max(x for _l, x, _y, _n in pts) / max(
            min(x for _l, x, _y, _n in pts), 1e-3) < 30 else NullFormatter())
        ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=8, frameon=False)
    else:
        ax.text(0.5, 0.5, "no drawn cells", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("draw + readback per frame, ms (mean over cells, log)")
    ax.set_ylabel("worst FLIP mean (vs golden / consensus)")
    ax.set_title("Prism matrix: speed vs error per target/renderer")
    ymax = max([y for _l, _x, y, _n in pts] + [0.0])
    ax.set_ylim(-max(ymax, 0.01) * 0.05, max(ymax * 1.25, 0.01))
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(p)
    plt.close(fig)
    return p
