"""`prism scene init`: a starting scene for a user's shader, written from its reflection.

Every vertex input is fed from the built-in mesh (`position`, `normal`, `uv`: by name first, as the
renderers map GL-style names, then by type; the cube when a normal is read, else the quad, a
fullscreen triangle without inputs), a per-instance input gets one instance row; every uniform
member the shader declares is listed with a value that draws something sensible (matrices bound to
`$model`/`$view`/`$projection`/`$mvp`/`$normal_matrix` by name, colours orange, light positions and
directions above and in front, times bound to `$time`, counts 1); every texture is the built-in
checkerboard. The result validates unedited (`prism validate SHADER --scene FILE`): without goldens and
`[[expect]]` entries, the cells are judged by cross-renderer agreement, until the user adds both."""
from __future__ import annotations

import json
import re

from prism_runtime.shapes import type_shape

from .scene import MESH_ATTRIBUTES, mesh_attribute_for

EYE = (2.2, 1.8, 3.0)
LIGHT_POS = (2.0, 4.0, 3.0)
LIGHT_DIR = (0.41, 0.82, 0.41)  # towards the light: above, in front, to the right (unit length)
ORANGE = (1.0, 0.5, 0.2)

_COLOUR = re.compile(r"colou?r|albedo|diffuse|tint|emissi|base|fog|palette|rgb", re.I)
_TIME = re.compile(r"^(?:u_?|i_?)?(?:time|t|seconds|elapsed|globaltime)$|time", re.I)
_COUNT = re.compile(r"count|^n_|^num|number|lights$|^n[A-Z]", re.I)


def _words(name: str) -> str:
    return re.sub(r"[^a-z0-9]", "", name.lower())


def _fmt(v) -> str:
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(round(v, 6))
    if isinstance(v, int):
        return str(v)
    return "[" + ", ".join(_fmt(x) for x in v) + "]"


def matrix_binding(name: str, cols: int, rows: int) -> tuple[object, str]:
    """(value, comment) for a matrix member: a scene binding chosen by name, else an identity."""
    w = _words(name)
    if cols != rows or cols == 2:
        return [[1.0 if r == c else 0.0 for r in range(rows)] for c in range(cols)], "identity (edit)"
    if "normal" in w:
        return "$normal_matrix", ""
    if "mvp" in w or ("model" in w and "view" in w and "proj" in w) or "wvp" in w:
        return "$mvp", ""
    if ("view" in w and "proj" in w) or "viewproj" in w or "vp" == w:
        return "$mvp", "projection * view * model ([model] adds the rotation)"
    if "model" in w or "world" in w or "object" in w:
        return "$model", ""
    if "view" in w or "camera" in w or "eye" in w:
        return "$view", ""
    if "proj" in w or "persp" in w:
        return "$projection", ""
    return ("$mvp", "no binding by this name: the full transform (edit)") if cols == 4 else ("$model", "")


def leaf_value(name: str, type_name: str, base: str | None, resolution) -> tuple[object, str]:
    """(value, comment) for one non-struct uniform member (`name` is its own name, not the path)."""
    scalar, cols, rows = type_shape(type_name, base)
    if cols > 1:
        return matrix_binding(name, cols, rows)
    w = _words(name)
    integer = scalar in ("int", "uint", "bool")
    if rows == 1:
        if scalar == "bool":
            return 1, ""
        if not integer and _TIME.search(name):
            return "$time", ""
        if _COUNT.search(name):
            return 1, "a count"
        if integer:
            return 0, ""
        if any(k in w for k in ("threshold", "cutoff", "alphatest", "mix", "blend", "fade")):
            return 0.5, ""
        if any(k in w for k in ("shin", "power", "exponent", "gloss")):
            return 32.0, ""
        if any(k in w for k in ("offset", "bias", "angle", "phase")):
            return 0.0, ""
        return 1.0, ""
    if integer:
        return [0] * rows, ""
    if rows == 2 and any(k in w for k in ("resolution", "viewport", "screen", "size")):
        return [float(resolution[0]), float(resolution[1])], "the scene's resolution"
    if any(k in w for k in ("dir", "direction")):
        return list(LIGHT_DIR[:rows]) + [0.0] * (rows - 3), "a direction: above, in front, to the right"
    if _COLOUR.search(name) or "ambient" in w or "specular" in w:
        if "ambient" in w:
            rgb = (0.2, 0.2, 0.2)
        elif "specular" in w or "light" in w:
            rgb = (1.0, 1.0, 1.0)
        else:
            rgb = ORANGE
        return (list(rgb) + [1.0])[:rows] if rows >= 3 else [1.0] * rows, "a colour"
    if any(k in w for k in ("eye", "camera", "viewpos", "campos")):
        return list(EYE[:rows]) + [1.0] * (rows - 3), "the scene's camera.eye"
    if "light" in w or "pos" in w:
        return list(LIGHT_POS[:rows]) + [1.0] * (rows - 3), "a light position: above, in front, to the right"
    if any(k in w for k in ("offset", "translate", "bias")):
        return [0.0] * rows, ""
    return [1.0] * rows, ""


def _array_value(value, dims: list[int]):
    for d in reversed(dims):
        value = [value] * d
    return value


def _member_lines(prefix: str, m: dict, resolution, out: list[str]) -> None:
    """Scene lines for one member (recursing into structs; arrays of structs element by element)."""
    dims = [int(d) for d in m.get("array") or []]
    path = f"{prefix}{m['name']}"
    if m.get("members"):
        count = 1
        for d in dims:
            count *= d
        for i in range(count) if dims else [None]:
            sub = f"{path}[{i}]." if i is not None else f"{path}."
            for f in m["members"]:
                _member_lines(sub, f, resolution, out)
        return
    try:
        value, note = leaf_value(m["name"], m.get("type", ""), m.get("base_type"), resolution)
    except ValueError:
        out.append(f"# {json.dumps(path)}: type {m.get('type')} has no scene value: set it by hand")
        return
    if dims:
        value = _array_value(value, dims)
    out.append(f"{json.dumps(path)} = {_fmt(value)}" + (f"   # {note}" if note else ""))


def _vertex_inputs(prog: dict, instance_inputs: set[str]) -> tuple[str, dict[str, str], dict[str, list], list[str]]:
    """(primitive, [mesh.attributes], [mesh.instance_attributes], comments)."""
    inputs = prog.get("vertex_inputs", [])
    if not inputs:
        return "fullscreen", {}, {}, ["no vertex inputs: a fullscreen triangle (3 vertices, no buffer)"]
    attributes: dict[str, str] = {}
    per_instance: dict[str, list] = {}
    notes: list[str] = []
    by_size = {2: "uv", 3: "normal", 4: "normal"}
    for v in inputs:
        name, n = v["name"], int(v.get("components") or type_shape(v["type"], v.get("base_type"))[2])
        if name in instance_inputs:
            w = _words(name)
            if _COLOUR.search(name):
                row = (list(ORANGE) + [1.0])[:n] if n >= 3 else [1.0] * n
            elif "scale" in w:
                row = [1.0] * n
            else:
                row = [0.0] * n
            per_instance[name] = [row]
            continue
        attr = mesh_attribute_for(name)
        if attr is None:
            w = _words(name)
            attr = next((a for a in MESH_ATTRIBUTES if a in w), None) or by_size.get(n, "position")
            notes.append(f"vertex input `{name}` ({v['type']}) has no mesh attribute of its name: fed from "
                         f"the mesh's {attr} (edit [mesh.attributes])")
        attributes[name] = attr
    # lit shaders get the cube; one that reads no normal the flat quad (no faces behind faces: a shader
    # that flattens the geometry, as a billboard does, cannot z-fight with itself)
    return ("cube" if "normal" in attributes.values() else "quad"), attributes, per_instance, notes


def instance_inputs(descriptor: dict | None) -> set[str]:
    """Vertex inputs the pipeline steps per instance (from the program's Vulkan descriptor)."""
    if not descriptor:
        return set()
    state = descriptor.get("vertexInputState", {})
    rate = {b["binding"]: b.get("inputRate", "") for b in state.get("bindings", [])}
    return {a["name"] for a in state.get("attributes", []) if rate.get(a["binding"], "").endswith("INSTANCE")}


def scene_text(program: str, prog: dict, *, source: str, descriptor: dict | None = None,
               resolution=(256, 256)) -> str:
    """The scene TOML for one program of a compiled shader (`prog`: its reflection)."""
    primitive, attributes, per_instance, notes = _vertex_inputs(prog, instance_inputs(descriptor))
    uniforms: list[str] = []
    glstyle = bool(prog.get("glstyle"))
    for block in prog.get("uniform_blocks", []):
        prefix = "" if glstyle else f"{block['name']}."  # GL-style: the loose uniforms by their own names
        for m in block.get("members", []):
            _member_lines(prefix, m, resolution, uniforms)
    if prog.get("push_constants"):
        notes.append("push constants are not set by scenes: the renderers draw them as zero")
    if prog.get("storage_buffers"):
        notes.append("storage buffers are not filled by scenes")
    timed = any('"$time"' in ln for ln in uniforms)
    lines = [f"# A starting scene for {source}, written by `prism scene init` from its reflection.",
             "# Edit the values, then `prism validate --update-golden` blesses the images; add [[expect]]",
             "# entries for what a correct image shows (docs/scenes.md).",
             *[f"# note: {n}" for n in notes],
             f"program = {json.dumps(program)}",
             f"resolution = {_fmt(list(resolution))}",
             "clear = [1.0, 1.0, 0.8, 1.0]",
             f"frames = {'[0.0, 0.5, 1.0]' if timed else '[0.0]'}",
             "",
             "[mesh]",
             f"primitive = {json.dumps(primitive)}"]
    if per_instance:
        lines.append("instances = 1")
    if attributes:
        lines += ["", "[mesh.attributes]         # shader input = mesh attribute (position | normal | uv)"]
        lines += [f"{json.dumps(k)} = {json.dumps(v)}" for k, v in attributes.items()]
    if per_instance:
        lines += ["", "[mesh.instance_attributes]   # per-instance inputs: one row per instance"]
        lines += [f"{json.dumps(k)} = {_fmt(rows)}" for k, rows in per_instance.items()]
    lines += ["", "[camera]", f"eye = {_fmt(list(EYE))}", "target = [0.0, 0.0, 0.0]", "up = [0.0, 1.0, 0.0]",
              "fov = 45.0", "", "[model]", "rotate = [0.0, 1.0, 0.0, 20.0]"]
    if uniforms:
        lines += ["", "[uniforms]"] + uniforms
    for t in prog.get("textures", []):
        lines += ["", f"[textures.{json.dumps(t['name'])}]",
                  "checkerboard = { size = 64, cells = 8, a = [1.0, 1.0, 1.0, 1.0], b = [0.2, 0.2, 0.2, 1.0] }"]
    return "\n".join(lines) + "\n"
