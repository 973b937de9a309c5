"""Prism: one shader source -> SPIR-V, GLSL, GLSL ES, WGSL and MSL, plus pipeline descriptors,
proven by rendering.

Public API (heavy modules load on first use, so `import toolchain` stays cheap):

    bundle = toolchain.compile("shaders/cube.glsl", targets=["spirv", "wgsl"])
    bundle.programs["cube"].outputs["wgsl"]["vertex"].code
    bundle.reflection()                 # the reflection.json content
    bundle.write("build/cube/")         # atomic
"""
from __future__ import annotations

from .version import __version__

__all__ = ["compile", "CompileOptions", "PrismError", "__version__"]


def compile(source, targets=None, **options):  # noqa: A001 - the natural name for this API
    """Compile one source (path, or a list of stage-file paths) to a `Bundle` with its pipeline
    descriptors (`bundle.programs[NAME].descriptors[API]`).

    Keyword options are those of `toolchain.compiler.CompileOptions` (optimize, defines,
    include_dirs, spirv_version, vulkan_version, msl_version, msl_ios, gl_uniforms)."""
    from .build_one import compile_bundle
    from .options import CompileOptions

    sources = list(source) if isinstance(source, (list, tuple)) else [str(source)]
    return compile_bundle(sources, CompileOptions(targets=targets, **options))


def __getattr__(name):
    if name == "CompileOptions":
        from .options import CompileOptions

        return CompileOptions
    if name == "PrismError":
        from .errors import PrismError

        return PrismError
    raise AttributeError(name)


def _prime_start_codes() -> str:
    """For ci/bootstrap: write `toolchain.start_codes`' file, with the code of every class and regular
    expression of the compile path (installed before any of them exists; then the command line of a
    one-shot compile parsed, and an in-process compile of the bundled cube, every default target, its
    MSL checked and its files laid out). Returns the file's path ("" where this Python's dataclasses
    differ)."""
    from . import start_codes

    if not start_codes.install():
        return ""
    import os

    from .back.glsl_check import plan
    from .back.msl.check import check_bundle
    from .build_one import compile_bundle, output_files
    from .cli import build_parser
    from .options import CompileOptions
    from .targets import resolve

    cube = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "shaders", "cube.glsl")
    build_parser("compile").parse_args(["compile", cube, "-q", "-o", os.devnull])
    plan(resolve(None))
    bundle = compile_bundle([cube], CompileOptions(msl_check=False))
    check_bundle(bundle)
    output_files(bundle, None, os.devnull)
    return start_codes.save()
