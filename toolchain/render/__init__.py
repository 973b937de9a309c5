"""Prism's render harness: scenes, renderers in isolated processes, image comparison and judging.

- `toolchain.render.scene`      — scene files (TOML): mesh, camera, model, uniforms, textures, frames;
  `meshes` (cube, quad, OBJ), `transforms` (matrices), `textures` (checkerboards, PNGs) and
  `uniforms` (uniform-block bytes against reflection.json, and the checks of a scene's values).
- `toolchain.render.registry`   — which renderers exist and which targets each one draws.
- `toolchain.render.runner`     — renderers in long-lived worker processes (`python -m
  toolchain.render.worker NAME`) fed request after request: `RendererPool` for a run (one worker
  per renderer per caller), `run_renderer(name, request, timeout)` for one request; crash/timeout
  safe (a failed request's process is replaced by a fresh one).
- `toolchain.render.backends`   — one module per renderer.
- `toolchain.render.compare`    — image metrics (max diff, MAE, PSNR, FLIP, CTS position-tolerant
  compare), heatmaps, PNG I/O; `toolchain.render.judge` — what "pass" means (golden and cross tiers).
- `toolchain.render.validate`   — `prism validate`: compile, render every cell, judge.
"""
