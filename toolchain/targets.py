"""Target profiles: one TOML file per target in `targets/` (emitter, options, stages, clip space,
renderers, thresholds). Adding a target is a new profile plus, if needed, a new emitter module in
`toolchain/back/`; nothing else changes.
"""
from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from .errors import Diagnostic, PrismError


@dataclass(frozen=True)
class Target:
    """One target profile."""

    name: str
    description: str
    emitter: str
    extension: str
    stages: tuple[str, ...]
    clip_space: dict
    renderers: tuple[str, ...]
    descriptor: str
    default: bool
    order: int = 100
    options: dict = field(default_factory=dict)
    thresholds: dict = field(default_factory=dict)
    sokol_define: str = ""
    # What the hub lowers for this target (`[lowering]` of the profile, docs/features.md):
    # push_constants = "native" | "uniform_block" (the default), spec_constants = "native" (default) | "freeze"
    lowering: dict = field(default_factory=dict)

    def lowers(self, feature: str) -> str:
        """How this target takes `feature` ("push_constants", "spec_constants")."""
        return self.lowering.get(feature, {"push_constants": "uniform_block", "spec_constants": "native"}[feature])

    @property
    def define(self) -> str:
        """The PRISM_<TARGET> macro defined while compiling the hub SPIR-V for this target."""
        return "PRISM_" + self.name.upper().replace("-", "_")


def targets_dir() -> Path:
    """Where the profiles live: $PRISM_TARGETS_DIR, else `targets/` beside the package."""
    env = os.environ.get("PRISM_TARGETS_DIR")
    return Path(env) if env else Path(__file__).resolve().parent.parent / "targets"


@lru_cache(maxsize=4)
def _load(directory: str) -> dict[str, Target]:
    out = {}
    for path in sorted(Path(directory).glob("*.toml")):
        data = tomllib.loads(path.read_text(encoding="utf-8"))
        t = Target(
            name=data["name"], description=data.get("description", ""), emitter=data["emitter"],
            extension=data["extension"], stages=tuple(data.get("stages", ("vertex", "fragment"))),
            clip_space=dict(data.get("clip_space", {})), renderers=tuple(data.get("renderers", ())),
            descriptor=data.get("descriptor", ""), default=bool(data.get("default", True)),
            order=int(data.get("order", 100)),
            options=dict(data.get("options", {})), thresholds=dict(data.get("thresholds", {})),
            sokol_define=data.get("sokol_define", ""), lowering=dict(data.get("lowering", {})),
        )
        out[t.name] = t
    return out


def all_targets() -> dict[str, Target]:
    """Every profile, by name."""
    return _load(str(targets_dir()))


def default_targets() -> list[str]:
    return [n for n, t in all_targets().items() if t.default]


def resolve(names: list[str] | str | None) -> list[Target]:
    """Targets by name (a list, or a comma-separated string); None means the defaults.
    An unknown name is an error that lists the known ones."""
    known = all_targets()
    if names is None:
        names = default_targets()
    elif isinstance(names, str):
        names = [n.strip() for n in names.split(",") if n.strip()]
    bad = [n for n in names if n not in known]
    if bad:
        raise PrismError(Diagnostic("<command line>", 0, 0,
                                    f"unknown target '{bad[0]}' (known: {', '.join(sorted(known))})"))
    return [known[n] for n in dict.fromkeys(names)]
