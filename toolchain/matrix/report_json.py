"""matrix.json: the versioned, machine-readable report (`prism-matrix/1`,
schema in toolchain/schemas/matrix.schema.json)."""
from __future__ import annotations

import json
import math
from pathlib import Path

from .model import SCHEMA, MatrixCell

SCHEMA_FILE = Path(__file__).resolve().parent.parent / "schemas" / "matrix.schema.json"


def to_dict(report: dict) -> dict:
    d = dict(report)
    d["cells"] = [c.to_dict() if isinstance(c, MatrixCell) else c for c in report["cells"]]
    return _clean(d)


def _clean(o):
    """JSON has no infinity or NaN: write them as strings (as compare.Metrics does for psnr)."""
    if isinstance(o, float) and (math.isinf(o) or math.isnan(o)):
        return "inf" if math.isinf(o) else "nan"
    if isinstance(o, dict):
        return {k: _clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_clean(v) for v in o]
    return o


def write(report: dict, out_dir: Path) -> Path:
    p = Path(out_dir) / "matrix.json"
    p.write_text(json.dumps(to_dict(report), indent=1) + "\n", encoding="utf-8")
    return p


def load(path: str | Path) -> dict:
    """A report from matrix.json (or a directory holding one); cells become MatrixCell objects."""
    from ..errors import Diagnostic, PrismError

    p = Path(path)
    if p.is_dir():
        p = p / "matrix.json"
    try:
        d = json.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise PrismError(Diagnostic(str(p), 0, 0, "no matrix.json here (not a `prism matrix` report)")) from None
    if d.get("schema") != SCHEMA:
        raise PrismError(Diagnostic(str(p), 0, 0, f"schema {d.get('schema')!r}, expected {SCHEMA!r}"))
    d["cells"] = [MatrixCell.from_dict(c) for c in d["cells"]]
    return d


def validate(doc: dict) -> None:
    """Raise jsonschema.ValidationError unless `doc` (a loaded matrix.json) matches the schema."""
    import jsonschema

    jsonschema.validate(doc, json.loads(SCHEMA_FILE.read_text()))
