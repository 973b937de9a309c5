"""Hatchling build hook: building a wheel or sdist of a project with `[tool.prism]` compiles its
shaders (incrementally, as `prism build` does) and puts the outputs into the package.

    [build-system]
    requires = ["hatchling", "prism-shaders"]
    build-backend = "hatchling.build"

    [tool.hatch.build.hooks.prism]
    # all optional:
    # pyproject = "pyproject.toml"   # where [tool.prism] is (relative to the project root)
    # wheel-dir = "mygame/shaders"   # where the outputs go in the wheel (default: `out` without a leading src/)
    # sdist-dir = "src/mygame/shaders"  # where they go in the sdist (default: `out`)
    # jobs = 2

Registered through the `hatch` entry point group (`[project.entry-points.hatch] prism = "toolchain.build.hatch_hook"`).
`prism-shaders` (Prism's distribution) and `prism-runtime` (its one dependency) are on no package index:
an isolated build finds them by those names among local wheels, `PIP_FIND_LINKS=/path/to/wheels`
(README, "As a build step"). Manifests in the wheel hold paths relative to their directory."""
from __future__ import annotations

import os
from pathlib import Path

from hatchling.builders.hooks.plugin.interface import BuildHookInterface
from hatchling.plugin import hookimpl


class PrismBuildHook(BuildHookInterface):
    PLUGIN_NAME = "prism"

    def _config(self):
        from .config import load

        return load(Path(self.root) / str(self.config.get("pyproject", "pyproject.toml")))

    def _destination(self, cfg) -> str:
        out_rel = Path(os.path.relpath(cfg.out, cfg.root)).as_posix()
        if self.target_name == "sdist":
            return str(self.config.get("sdist-dir", out_rel)).strip("/")
        default = out_rel[4:] if out_rel.startswith("src/") else out_rel
        return str(self.config.get("wheel-dir", default)).strip("/")

    def initialize(self, version: str, build_data: dict) -> None:
        from .run import build
        from ..errors import PrismError

        cfg = self._config()
        jobs = self.config.get("jobs")
        try:
            res = build(config=cfg, jobs=int(jobs) if jobs else None, progress=False)
        except PrismError as exc:
            raise RuntimeError("prism: " + "; ".join(d.format() for d in exc.diagnostics)) from None
        if not res.ok:
            msgs = [d.format() for _u, e in res.errors for d in e.diagnostics]
            raise RuntimeError("prism build failed:\n" + "\n".join(msgs))
        self.app.display_info(res.summary())
        self._exclude_cache(cfg)
        dest = self._destination(cfg)
        from ..atomic import MARKER

        force = build_data.setdefault("force_include", {})
        for out_dir in res.outputs:
            for dirpath, _dirs, names in os.walk(out_dir):
                for n in names:
                    if n == MARKER:  # Prism's bookkeeping, not part of the package
                        continue
                    src = Path(dirpath) / n
                    rel = src.relative_to(cfg.out).as_posix()
                    force[str(src)] = f"{dest}/{rel}" if dest else rel

    def _exclude_cache(self, cfg) -> None:
        """Keep .prism-cache/ out of the sdist/wheel even when no .gitignore names it."""
        try:
            rel = Path(os.path.relpath(cfg.cache, cfg.root)).as_posix()
        except ValueError:
            return
        if rel.startswith(".."):
            return
        try:
            import pathspec

            bc = self.build_config
            extra = pathspec.GitIgnoreSpec.from_lines([f"/{rel}/"])
            spec = bc.exclude_spec
            bc.__dict__["exclude_spec"] = extra if spec is None else pathspec.GitIgnoreSpec(
                list(spec.patterns) + list(extra.patterns))
        except Exception:  # noqa: BLE001 - best effort: hatchling internals
            pass

    def clean(self, versions: list[str]) -> None:
        from .run import clean

        clean(self._config())


@hookimpl
def hatch_register_build_hook():
    return PrismBuildHook
