"""Prism's render harness: scenes, image comparison and isolated renderer processes.

- `toolchain.render.scene`    — scene files (TOML): mesh, camera, model, uniforms, textures;
                                 uniform-block packing against reflection.json.
- `toolchain.render.compare`  — image metrics (max diff, MAE, PSNR, FLIP, CTS position-tolerant
                                 compare), `judge`, heatmaps, PNG I/O.
- `toolchain.render.runner`   — `run_renderer(name, request, timeout)`: one renderer in its own
                                 process (`python -m toolchain.render.worker NAME`), crash/timeout safe.
- `toolchain.render.backends` — one module per renderer (lavapipe, osmesa, egl, wgpu).
"""
