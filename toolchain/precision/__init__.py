"""Numerical precision probes: float readback from every renderer, judged against a float64 reference
and the Vulkan / WGSL precision bounds (`prism precision`).

- `probes.py`    the probe table: programs in shaders/hard/*.glsl, their output lanes and input ranges
- `reference.py` float64 (and fp16-emulating) references
- `bounds.py`    the spec bounds per builtin and the per-element judge
- `run.py`       compile (per target and optimization level), render (`readback: float32`), judge
- `scenes.py`    scene hard cases (large coordinates, depth, normal-matrix scale): image error vs scale
- `report.py`    precision.json, precision.md, speed_vs_error.png
"""
