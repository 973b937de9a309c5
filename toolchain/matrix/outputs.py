"""Write all five outputs of a report directory."""
from __future__ import annotations

from pathlib import Path

from . import html, junit, plot, report_json, summary


def write_all(report: dict, out_dir: str | Path) -> dict[str, Path]:
    out = Path(out_dir)
    files = {"matrix.json": report_json.write(report, out)}
    (out / "summary.md").write_text(summary.render(report), encoding="utf-8")
    files["summary.md"] = out / "summary.md"
    files["junit.xml"] = junit.write(report, out)
    files["index.html"] = html.write(report, out)
    files["speed_vs_error.png"] = plot.write(report, out)
    return files
