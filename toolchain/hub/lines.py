"""Where in the user's source a hub-level finding belongs (for located errors)."""
from __future__ import annotations

import re

from ..front.model import StageSource


def first_line(st: StageSource) -> int:
    return st.origin(1)[1]


def declaration_line(st: StageSource, name: str) -> tuple[str, int]:
    pat = re.compile(rf"\b{re.escape(name)}\b")
    for i, text in enumerate(st.glsl.splitlines(), start=1):
        if "uniform" in text or "buffer" in text:
            if pat.search(text):
                return st.origin(i)
    return st.file, first_line(st)
