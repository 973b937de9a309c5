"""The stages of the data flow, in order, and which package folder or module belongs to each.

    base < front < hub < back < pipeline < driver < render < reports < cli

A module may import modules of its own stage or an earlier one, never a later one (checked by
tests/test_architecture.py over every import, lazy ones included). `base` holds what every stage
shares (errors, profiles, options, atomic files, the native loader, the worker pool). docs/architecture.md
says what each folder owns. `toolchain.identity` hashes the files of the stages that shape outputs.
"""
from __future__ import annotations

STAGES = ("base", "front", "hub", "back", "pipeline", "driver", "render", "reports", "cli")

# Module or package (dotted, under `toolchain`) -> stage; the longest matching prefix wins.
LAYER = {
    "toolchain.errors": "base", "toolchain.warn": "base", "toolchain.atomic": "base", "toolchain.targets": "base",
    "toolchain.options": "base", "toolchain.option_table": "base", "toolchain._native_loader": "base", "toolchain.pool": "base",
    "toolchain.forked": "base", "toolchain.profile_toml": "base",
    "toolchain.layers": "base", "toolchain.identity": "base", "toolchain.version": "base",
    "toolchain.site_packages": "base", "toolchain.lifeline": "base", "toolchain.native_format": "base",
    "toolchain.front": "front",
    "toolchain.hub": "hub",
    "toolchain.back": "back",
    "toolchain.pipeline": "pipeline",
    "toolchain.compiler": "driver", "toolchain.bundle": "driver", "toolchain.build_one": "driver",
    "toolchain.artifact_files": "driver",
    "toolchain.keep_going": "driver",
    "toolchain.codegen": "driver", "toolchain.build": "driver",
    "toolchain.render": "render",
    "toolchain.matrix": "reports", "toolchain.precision": "reports",
    # the spec precision tables (numpy only), which compute validation derives its tolerances from
    "toolchain.precision.bounds": "render", "toolchain.precision.reference": "render",
    "toolchain.precision.api_specs": "render", "toolchain.precision.vulkan_wgsl": "render",
    "toolchain.cli": "cli", "toolchain.commands": "cli", "toolchain.daemon": "cli",
    "toolchain": "cli",  # the package's public API (toolchain.compile) sits on top
}


def stage_of(module: str) -> str:
    """The stage of a dotted module name under `toolchain` (KeyError outside the package)."""
    parts = module.split(".")
    for n in range(len(parts), 0, -1):
        prefix = ".".join(parts[:n])
        if prefix in LAYER:
            return LAYER[prefix]
    raise KeyError(module)


def rank(module: str) -> int:
    return STAGES.index(stage_of(module))
