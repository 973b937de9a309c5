"""Shared by the examples: find (or build) the cube's outputs, load the generated uniform structs,
the cube mesh and the camera of shaders/cube.scene.toml (plain numpy, GL conventions)."""
from __future__ import annotations

import importlib.util
import json
import math
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))  # the Prism checkout (toolchain), when not installed

SIZE = 256
CLEAR = (1.0, 1.0, 0.8, 1.0)  # cream
EYE, TARGET, UP, FOV = (2.8, 2.6, 3.4), (0.0, 0.4, 0.0), (0.0, 1.0, 0.0), 40.0


def shaders_dir(arg: str | None) -> Path:
    """The cube's artifact directory: `arg`, else examples/build/shaders/cube (built now if needed)."""
    if arg:
        return Path(arg)
    from toolchain.build import build

    res = build(HERE / "pyproject.toml", progress=False)
    if not res.ok:
        sys.exit("prism build failed: " + "; ".join(d.format() for _u, e in res.errors for d in e.diagnostics))
    return HERE / "build" / "shaders" / "cube"


def load_uniforms(art: Path):
    """The generated MODULE_uniforms.py of an artifact directory, as a module."""
    manifest = json.loads((art / "manifest.json").read_text())
    path = art / f"{manifest['module']}_uniforms.py"
    spec = importlib.util.spec_from_file_location(f"{manifest['module']}_uniforms", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def look_at(eye, target, up) -> np.ndarray:
    eye, target, up = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    f = (target - eye) / np.linalg.norm(target - eye)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_deg: float, aspect: float, near: float = 0.1, far: float = 100.0) -> np.ndarray:
    f = 1.0 / math.tan(math.radians(fov_deg) / 2.0)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3], m[3, 2] = (far + near) / (near - far), 2.0 * far * near / (near - far), -1.0
    return m


def rotate_y(deg: float) -> np.ndarray:
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    m = np.eye(4)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, s, -s, c
    return m


def column_major(m: np.ndarray) -> np.ndarray:
    """Math matrix (m[row][col]) -> the 16 floats a GLSL mat4 expects (column after column)."""
    return np.asarray(m, dtype=np.float32).T.reshape(16)


def scene_uniforms(uniforms, time: float = 0.5) -> bytes:
    """The Scene block, filled through the generated numpy dtype."""
    u = np.zeros((), dtype=uniforms.Scene_dtype)
    u["model"] = column_major(rotate_y(10.0)).reshape(u["model"].shape)
    u["view"] = column_major(look_at(EYE, TARGET, UP)).reshape(u["view"].shape)
    u["projection"] = column_major(perspective(FOV, 1.0)).reshape(u["projection"].shape)
    u["light_pos"] = (2.0, 4.0, 3.0)
    u["time"] = time
    u["light_color"] = (1.0, 1.0, 1.0)
    u["object_color"] = (1.0, 0.5, 0.2)
    return u.tobytes()


def cube_mesh() -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Unit cube: position + normal per vertex (24), 36 uint16 indices, CCW seen from outside."""
    faces = [((1, 0, 0), (0, 0, -1), (0, 1, 0)), ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
             ((0, 1, 0), (1, 0, 0), (0, 0, -1)), ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
             ((0, 0, 1), (1, 0, 0), (0, 1, 0)), ((0, 0, -1), (-1, 0, 0), (0, 1, 0))]
    pos, nrm, idx = [], [], []
    for i, (n, u, v) in enumerate(faces):
        n, u, v = (np.array(a, dtype=np.float64) for a in (n, u, v))
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            pos.append(0.5 * n + (s - 0.5) * u + (t - 0.5) * v)
            nrm.append(n)
        idx += [4 * i, 4 * i + 1, 4 * i + 2, 4 * i, 4 * i + 2, 4 * i + 3]
    return ({"position": np.array(pos, np.float32), "normal": np.array(nrm, np.float32)},
            np.array(idx, np.uint16))


def interleave(attrs: dict[str, np.ndarray], layout: list[tuple[str, int]], stride: int) -> bytes:
    """Vertex bytes in a descriptor's layout: [(attribute name, byte offset)], `stride` bytes per vertex."""
    n = len(next(iter(attrs.values())))
    buf = np.zeros((n, stride), dtype=np.uint8)
    for name, off in layout:
        a = np.ascontiguousarray(attrs[name], dtype=np.float32)
        buf[:, off:off + a.shape[1] * 4] = a.view(np.uint8).reshape(n, -1)
    return buf.tobytes()


def save_png(rgba: np.ndarray, path: str) -> None:
    from PIL import Image

    Image.fromarray(np.ascontiguousarray(rgba[:, :, :4]), "RGBA").save(path)
