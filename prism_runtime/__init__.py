"""Prism's runtime part for host programs: read what `prism compile` / `prism build` wrote — the manifest,
reflection and pipeline descriptors of an artifact directory — and build uniform structs from
reflection. Needs numpy only (for the structs); installable on its own (`runtime/pyproject.toml`, the
`prism-runtime` distribution) and used by the compiler itself, so both read artifacts one way.

    from prism_runtime import Artifacts
    art = Artifacts("build/shaders/cube")
    desc = art.descriptor("webgpu")
    u = art.uniforms("Scene"); u["mvp"] = mvp.T; buf = u.tobytes()
"""
from __future__ import annotations

from .artifacts import Artifacts, load_descriptor, read_manifest, source_path

__version__ = "0.1.0"
__all__ = ["Artifacts", "load_descriptor", "read_manifest", "source_path", "uniform_dtypes", "__version__"]


def __getattr__(name):
    if name == "uniform_dtypes":
        from .structs import uniform_dtypes

        return uniform_dtypes
    raise AttributeError(name)
