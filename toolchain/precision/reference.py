"""Float64 references for the probe lanes (numpy; float64 is enough for every function here: the
inputs are float32, so the float64 result of libm is far below 0.5 float32 ULP off), plus the
fp16-emulating reference used for mediump / RelaxedPrecision lanes (numpy float16: inputs rounded to
fp16, each operation evaluated in float64 and rounded to fp16 — what a GPU computing mediump at fp16
would produce at best)."""
from __future__ import annotations

import numpy as np

F32_MAX = float(np.finfo(np.float32).max)
F32_TINY = 2.0 ** -126
F16_MAX = 65504.0


def _f32(x):
    return np.asarray(x, dtype=np.float32).astype(np.float64)


def _f16(x):
    with np.errstate(all="ignore"):
        return np.asarray(x, dtype=np.float64).astype(np.float16).astype(np.float64)


def _mix_exact(x, y, t):
    return x * (1.0 - t) + y * t


def _fract(x):
    with np.errstate(all="ignore"):
        return x - np.floor(x)


def _normalize(i):
    def f(x, y, z):
        with np.errstate(all="ignore"):
            n = np.sqrt(x * x + y * y + z * z)
            return (x, y, z)[i] / n
    return f


def _length(x, y, z):
    with np.errstate(all="ignore"):
        return np.sqrt(x * x + y * y + z * z)


def _clamp(x, lo, hi):
    return np.fmin(np.fmax(x, lo), hi)


def _fused(x, y, z):
    return x * y + z     # x*y is exact in float64; one rounding (to f32) later


def _unfused(x, y, z):
    return _f32(x * y) + z


def _inv4(k):
    def f(*cols):     # 16 floats: 4 columns of 4
        m = np.stack([np.stack(cols[c * 4:c * 4 + 4], axis=-1) for c in range(4)], axis=-1)   # (n, row, col)
        with np.errstate(all="ignore"):
            try:
                inv = np.linalg.inv(m)
            except np.linalg.LinAlgError:
                inv = np.full_like(m, np.nan)
        return (inv @ np.array([1.0, -2.0, 3.0, -4.0]))[:, k]
    return f


def _normalmat(k):
    def f(*cols):     # 12 floats: 3 columns of (xyz model, w normal component)
        m = np.stack([np.stack([cols[c * 4 + r] for r in range(3)], axis=-1) for c in range(3)], axis=-1)
        n = np.stack([cols[c * 4 + 3] for c in range(3)], axis=-1)
        with np.errstate(all="ignore"):
            r = np.einsum("nij,nj->ni", np.transpose(np.linalg.inv(m), (0, 2, 1)), n)
            r = r / np.linalg.norm(r, axis=1, keepdims=True)
        return r[:, k]
    return f


def _atan2(y, x):
    return np.arctan2(y, x)


FUNCS = {
    "sin": np.sin, "cos": np.cos, "tan": np.tan, "atan": np.arctan, "atan2": _atan2,
    "asin": np.arcsin, "acos": np.arccos,
    "exp": np.exp, "exp2": np.exp2, "log": np.log, "log2": np.log2, "pow": np.power,
    "sqrt": np.sqrt, "inversesqrt": lambda x: 1.0 / np.sqrt(x), "recip": lambda x: 1.0 / x,
    "add": np.add, "mul": np.multiply, "div": np.divide,
    "normalize.x": _normalize(0), "normalize.y": _normalize(1), "length": _length,
    "min": np.fmin, "max": np.fmax, "clamp": _clamp, "mix": _mix_exact, "fract": _fract, "floor": np.floor,
    "muladd": _unfused, "fma": _fused, "muladd_precise": _unfused,
    "denorm_mul": np.multiply, "denorm_add2": lambda x: x + x,
    "sqdiff": lambda z, w: z * z - w,
    **{f"inverse4.{'xyz'[k]}": _inv4(k) for k in range(3)},
    **{f"normalmat.{'xyz'[k]}": _normalmat(k) for k in range(3)},
}

# fp16 emulation: inputs rounded to fp16, each operation rounded to fp16
FP16_FUNCS = {
    "sin": lambda x: _f16(np.sin(_f16(x))),
    "exp": lambda x: _f16(np.exp(_f16(x))),
    "sqdiff": lambda z, w: _f16(_f16(_f16(z) * _f16(z)) - _f16(w)),
}


def reference(func: str, args: list[np.ndarray], fp16: bool = False) -> np.ndarray:
    """The reference value of `func` at float32 inputs `args` (float64 arrays)."""
    table = FP16_FUNCS if fp16 else FUNCS
    if func not in table:
        raise KeyError(f"no {'fp16 ' if fp16 else ''}reference for {func!r}")
    with np.errstate(all="ignore"):
        return np.asarray(table[func](*args), dtype=np.float64)
