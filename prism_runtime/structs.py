"""Uniform blocks as numpy structured dtypes, straight from reflection (what `--codegen python` writes into
MODULE_uniforms.py is built from the same shapes, so a loaded struct and a generated one are identical).

    dtypes = uniform_dtypes(reflection)          # {block name: np.dtype}, offsets and itemsize explicit
    u = np.zeros((), dtypes["Scene"]); u["mvp"] = ...; data = u.tobytes()

Matrices are column-major, one row of the numpy shape per column, padded to the matrix stride (a mat3 is
(3, 4)) unless `@ctype` gives a host type (`@ctype mat4 float[16]` is a flat 16-float field)."""
from __future__ import annotations

from .layout import Block, Member, blocks_of

NUMPY_SCALARS = {"float": "<f4", "int": "<i4", "uint": "<u4", "bool": "<u4", "double": "<f8", "u8": "u1",
                 "i8": "i1"}


def element_shape(m: Member) -> tuple[str, list[int]]:
    """(scalar base, shape) of one element, padded to the slot size where the layout pads it."""
    if m.host is not None and m.host.parsed:
        return m.host.base, list(m.host.dims)
    ss = m.scalar_size
    if m.kind == "matrix":
        major = m.rows if m.row_major else m.cols
        return m.base, [major, m.matrix_stride // ss]
    if m.kind == "vector":
        return m.base, [m.comps]
    return m.base, []


def member_shape(m: Member) -> tuple[str, list[int]]:
    """(scalar base, shape) of a non-struct member, array dimensions first."""
    base, shape = element_shape(m)
    if m.array:
        ss = 1 if base in ("u8", "i8") else (8 if base == "double" else 4)
        elem_bytes = ss
        for d in shape:
            elem_bytes *= d
        if m.array_stride > elem_bytes and m.kind in ("scalar", "vector") and m.array_stride % ss == 0:
            shape = [m.array_stride // ss] if not shape or len(shape) == 1 else shape  # pad each element
        shape = list(m.array) + shape
    return base, shape


def _dtype(size: int, members: list[Member]):
    import numpy as np

    formats = []
    for m in members:
        if m.kind == "struct":
            inner = _dtype(m.struct_size, m.fields)
            formats.append((inner, tuple(m.array)) if m.array else inner)
        else:
            base, shape = member_shape(m)
            formats.append((NUMPY_SCALARS[base], tuple(shape)) if shape else NUMPY_SCALARS[base])
    return np.dtype({"names": [m.name for m in members], "formats": formats,
                     "offsets": [m.offset for m in members], "itemsize": size})


def block_dtype(block: Block):
    """The numpy structured dtype of one uniform block (explicit offsets, itemsize = the block size)."""
    return _dtype(block.size, block.members)


def uniform_dtypes(reflection: dict, ctypes: dict | None = None) -> dict:
    """{block name: numpy dtype} for every uniform block of a reflection.json document (blocks of the
    same name and layout in several programs once; another layout gets `_PROGRAM` appended)."""
    return {b.name: block_dtype(b) for b in blocks_of(reflection, ctypes)}
