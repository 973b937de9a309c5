"""The shape of a GLSL type as the hub's layouts store it: one parser for every consumer (scene uniform
packing in render/, generated host structs in codegen/), so they cannot drift apart."""
from __future__ import annotations

import re

# scalar -> (numpy dtype, bytes)
SCALARS = {"float": ("<f4", 4), "int": ("<i4", 4), "uint": ("<u4", 4), "bool": ("<u4", 4), "double": ("<f8", 8),
            "half": ("<f2", 2), "float16_t": ("<f2", 2)}
_PREFIX = {"": "float", "i": "int", "u": "uint", "b": "bool", "d": "double", "f16": "half"}


def type_shape(type_name: str, base_type: str | None = None) -> tuple[str, int, int]:
    """GLSL type -> (scalar, columns, rows). vecN -> (s, 1, N); matCxR -> (s, C, R); scalars -> (s, 1, 1)."""
    m = re.fullmatch(r"(i|u|b|d|f16)?vec([234])", type_name)
    if m:
        return _PREFIX[m.group(1) or ""], 1, int(m.group(2))
    m = re.fullmatch(r"(d|f16)?mat([234])(?:x([234]))?", type_name)
    if m:
        c = int(m.group(2))
        return _PREFIX[m.group(1) or ""], c, int(m.group(3) or c)
    if type_name in SCALARS:
        return type_name, 1, 1
    if base_type in SCALARS:
        return base_type, 1, 1
    raise ValueError(f"unsupported uniform type {type_name!r}")


def scalar_size(scalar: str) -> int:
    """Bytes of one scalar (`bool` is 4 bytes in buffer layouts)."""
    return SCALARS.get(scalar, ("", 4))[1]
