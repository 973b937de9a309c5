"""Spec precision bounds (Vulkan "Precision and Operation of SPIR-V Instructions", the WGSL floating
point accuracy table; see /shared/reference/validation-facts.md) and the per-element judge.

| builtin | bound (f32) | defined for |
|---|---|---|
| `+ - *` | correctly rounded (0.5 ULP) | normal (or zero) operands and result |
| `/`, `1/x` | 2.5 ULP | 2^-126 <= abs(y) <= 2^126 |
| `exp`, `exp2` | 3 + 2 abs(x) ULP | normal finite result |
| `log`, `log2` | 3 ULP outside [0.5, 2], absolute 2^-21 inside | x > 0 normal |
| `pow` | inherited from exp2(y * log2(x)) | x > 0; normal finite result |
| `inversesqrt` | 2 ULP | x > 0 normal |
| `sqrt` | inherited from 1 / inversesqrt(x): 4.5 ULP | x > 0 normal |
| `sin`, `cos` | absolute 2^-11 | abs(x) <= pi (no bound outside) |
| `tan` | inherited from sin / cos | abs(x) <= pi |
| `atan`, `atan(y, x)` | 4096 ULP | not both zero |
| `asin`, `acos` | absolute 6.77e-5 / 6.81e-5 (WGSL) | abs(x) <= 1 |
| `normalize`, `length` | inherited (dot, sqrt, /): 9 / 6 ULP | dot(v, v) normal finite |
| `min max clamp floor` | exact | finite, non-NaN, normal |
| `fract` | inherited from x - floor(x): 0.5 ULP | finite |
| `mix` | inherited from x*(1-t) + y*t or x + t*(y-x) (either formula's rounding bound) | finite |
| `a*b+c` | inherited: fused or not (both accepted, each exact) | normal |
| `fma()` | inherited (Vulkan: OpFMul then OpFAdd) — fused or not | normal |
| `precise a*b+c` | NoContraction: exactly the unfused result | normal |
| `inverse()` | no bound (reported as undefined with the error relative to the result's magnitude) | — |
| mediump (fp16) | sin abs 2^-7; exp 1 + 2 abs(x) fp16 ULP; + - * correctly rounded fp16, against the fp16-emulating reference (inputs rounded to fp16 allowed) | fp16 normal range |

NaN, Inf and denormal operands or results are undefined by spec (an implementation may flush
denormals and assume no NaN/Inf without SignedZeroInfNanPreserve / DenormPreserve).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from toolchain.precision.reference import F16_MAX, F32_MAX, F32_TINY, FUNCS

F16_TINY = 2.0 ** -14
SLACK = 1e-6      # float64 rounding noise in the reference, in ULP


def ulp32(v) -> np.ndarray:
    """The float32 ULP at magnitude |v| (denormal spacing below 2^-126; inf past FLT_MAX)."""
    a = np.abs(np.asarray(v, dtype=np.float64))
    with np.errstate(all="ignore"):
        e = np.floor(np.log2(np.where(a > 0, a, 1.0)))
        u = np.where(a >= F32_TINY, 2.0 ** (e - 23), 2.0 ** -149)
    return np.where(np.isfinite(a) & (a <= F32_MAX), u, np.inf)


def ulp16(v) -> np.ndarray:
    a = np.abs(np.asarray(v, dtype=np.float64))
    with np.errstate(all="ignore"):
        e = np.floor(np.log2(np.where(a > 0, a, 1.0)))
        u = np.where(a >= F16_TINY, 2.0 ** (e - 10), 2.0 ** -24)
    return np.where(np.isfinite(a) & (a <= F16_MAX), u, np.inf)


@dataclass
class Tol:
    defined: np.ndarray                 # bool per element: the spec bounds it
    ulp: np.ndarray | float | None = None   # allowed error in ULPs
    abs: np.ndarray | float | None = None   # allowed absolute error (either suffices)
    alts: list = field(default_factory=list)   # other acceptable results (same tolerance)
    scale: np.ndarray | None = None     # measure ULPs at this magnitude instead of |ref|
    rule: str = ""


def _ok(x, tiny=F32_TINY, big=F32_MAX) -> np.ndarray:
    """Finite and normal (or zero) in the format."""
    a = np.abs(x)
    return np.isfinite(x) & ((a >= tiny) | (a == 0)) & (a <= big)


def _all_ok(args, ref, tiny=F32_TINY, big=F32_MAX) -> np.ndarray:
    m = _ok(ref, tiny, big)
    for a in args:
        m &= _ok(a, tiny, big)
    return m


def _inherited_mix(x, y, t):
    h = lambda v: 0.5 * ulp32(v)   # noqa: E731
    with np.errstate(all="ignore"):
        r = x * (1 - t) + y * t
        f1 = h(1 - t) * np.abs(x) + h(x * (1 - t)) + h(y * t) + h(r)
        f2 = h(y - x) * np.abs(t) + h(t * (y - x)) + h(r)
    return np.maximum(f1, f2)


def tolerance(func: str, args: list[np.ndarray], ref: np.ndarray, fp16: bool = False, target: str = "") -> Tol:
    """What the spec allows for `func` at these inputs (float64 arrays of float32 values). `target`
    picks the API where they differ (asin/acos: WGSL's absolute bound for wgsl, else Vulkan/GLSL's
    bound inherited from atan2(x, sqrt(1 - x*x)))."""
    if fp16:
        return _tolerance16(func, args, ref)
    std = _all_ok(args, ref)
    x = args[0] if args else None
    with np.errstate(all="ignore"):
        if func in ("sin", "cos"):
            return Tol(std & (np.abs(x) <= np.pi), abs=2.0 ** -11, rule="abs 2^-11 on [-pi, pi]")
        if func == "tan":
            c = np.abs(np.cos(x))
            a = 2.0 ** -11 * (1 + np.abs(ref)) / np.where(c > 0, c, np.nan) + 2.5 * ulp32(ref)
            return Tol(std & (np.abs(x) <= np.pi) & (c > 0), abs=a, rule="inherited sin/cos on [-pi, pi]")
        if func == "atan":
            return Tol(std, ulp=4096.0, rule="4096 ULP")
        if func == "atan2":
            return Tol(std & ~((args[0] == 0) & (args[1] == 0)), ulp=4096.0, rule="4096 ULP; atan(0,0) undefined")
        if func in ("asin", "acos") and target.startswith("wgsl"):
            return Tol(std & (np.abs(x) <= 1), abs=6.77e-5 if func == "asin" else 6.81e-5,
                       rule="WGSL abs 6.77e-5 / 6.81e-5 on [-1, 1]")
        if func in ("asin", "acos"):
            s = np.sqrt(np.maximum(1 - x * x, 0))
            e_s = 4.5 * ulp32(s) + (0.5 * ulp32(x * x) + 0.5 * ulp32(1 - x * x)) / np.where(s > 0, 2 * s, np.nan)
            return Tol(std & (np.abs(x) < 1), abs=4096 * ulp32(ref) + np.abs(x) * e_s,
                       rule="Vulkan/GLSL: inherited from atan2(x, sqrt(1 - x*x)) (WGSL: abs 6.77e-5)")
        if func in ("exp", "exp2"):
            return Tol(std, ulp=3 + 2 * np.abs(x), rule="3 + 2|x| ULP")
        if func in ("log", "log2"):
            inside = (x >= 0.5) & (x <= 2)
            return Tol(std & (x > 0), ulp=np.where(inside, 0.0, 3.0), abs=np.where(inside, 2.0 ** -21, 0.0),
                       rule="3 ULP outside [0.5, 2], abs 2^-21 inside")
        if func == "pow":
            y = args[1]
            lg = np.log2(x)
            inside = (x >= 0.5) & (x <= 2)
            e_l = np.where(inside, 2.0 ** -21, 3 * ulp32(lg))
            t = y * lg
            e_t = np.abs(y) * e_l + 0.5 * ulp32(t)
            a = (3 + 2 * np.abs(t)) * ulp32(ref) + np.abs(ref) * np.log(2) * e_t
            return Tol(std & (x > 0), abs=a, rule="inherited from exp2(y * log2(x)); x <= 0 undefined")
        if func == "inversesqrt":
            return Tol(std & (x > 0), ulp=2.0, rule="2 ULP")
        if func == "sqrt":
            return Tol(std & (x > 0), ulp=4.5, rule="inherited 1/inversesqrt: 4.5 ULP")
        if func in ("div", "recip"):
            y = args[-1]
            return Tol(std & (np.abs(y) >= 2.0 ** -126) & (np.abs(y) <= 2.0 ** 126), ulp=2.5,
                       rule="2.5 ULP for |y| in [2^-126, 2^126]")
        if func in ("add", "mul", "denorm_mul", "denorm_add2"):
            return Tol(std, ulp=0.5, rule="correctly rounded")
        if func in ("normalize.x", "normalize.y", "length"):
            d = args[0] ** 2 + args[1] ** 2 + args[2] ** 2
            dm = np.isfinite(d) & (d >= F32_TINY) & (d <= F32_MAX) & _all_ok(args, ref)
            return Tol(dm, ulp=9.0 if func != "length" else 6.0,
                       rule="inherited (dot, sqrt, div); dot(v,v) overflow/underflow undefined")
        if func in ("min", "max", "clamp", "floor"):
            return Tol(std, ulp=0.0, rule="exact; NaN/Inf/denormal undefined")
        if func == "fract":
            return Tol(std, ulp=0.5, rule="inherited x - floor(x)")
        if func == "mix":
            return Tol(std, abs=_inherited_mix(*args), rule="inherited (either formula)")
        if func in ("muladd", "fma", "muladd_precise"):
            fused = FUNCS["fma"](*args)
            unfused = FUNCS["muladd"](*args)
            alts = [] if func == "muladd_precise" else [fused if func == "muladd" else unfused]
            return Tol(std & _ok(fused) & _ok(unfused), ulp=0.5, alts=alts,
                       rule="NoContraction: unfused only" if func == "muladd_precise" else "fused or unfused")
        if func == "sqdiff":
            z = args[0]
            return Tol(std & _ok(z * z), abs=0.5 * ulp32(z * z) + 0.5 * ulp32(ref), rule="inherited * then -")
        if func.startswith(("inverse4.", "normalmat.")):
            base = func.split(".")[0]
            vec = np.stack([FUNCS[f"{base}.{c}"](*args) for c in "xyz"], axis=1)
            return Tol(np.zeros(ref.shape, bool), scale=np.nanmax(np.abs(vec), axis=1),
                       rule="no spec bound (ULPs of the result vector's magnitude)")
    raise KeyError(f"no bound for {func!r}")


def _tolerance16(func: str, args, ref16) -> Tol:
    """mediump lanes: tolerance around the fp16-emulating reference (and, since RelaxedPrecision lets the
    implementation keep fp32, around the fp32 reference with the same tolerance)."""
    ref64 = FUNCS[func](*args)
    std = _all_ok(args, ref16, F16_TINY, F16_MAX) & _all_ok([], ref64, F16_TINY, F16_MAX)
    x = args[0]
    if func == "sin":
        return Tol(std & (np.abs(x) <= np.pi), abs=2.0 ** -7, alts=[ref64], rule="fp16: abs 2^-7 on [-pi, pi]")
    if func == "exp":
        return Tol(std, ulp=1 + 2 * np.abs(x), alts=[ref64], rule="fp16: 1 + 2|x| ULP")
    if func == "sqdiff":
        z = args[0]
        return Tol(std & _ok(z * z, F16_TINY, F16_MAX), abs=0.5 * ulp16(z * z) + 0.5 * ulp16(ref16), alts=[ref64],
                   rule="fp16: inherited * then -")
    raise KeyError(f"no fp16 bound for {func!r}")


def errors(got: np.ndarray, ref: np.ndarray, fp16: bool = False, scale=None) -> tuple[np.ndarray, np.ndarray]:
    """(abs error, ULP error) per element; equal values (both NaN, same infinity) are 0."""
    got = np.asarray(got, dtype=np.float64)
    with np.errstate(all="ignore"):
        same = (got == ref) | (np.isnan(got) & np.isnan(ref))
        a = np.where(same, 0.0, np.abs(got - ref))
        a = np.where(~same & ~(np.isfinite(got) & np.isfinite(ref)), np.inf, a)
        u = a / (ulp16 if fp16 else ulp32)(ref if scale is None else scale)
    return a, np.where(a == 0, 0.0, u)


def judge(got: np.ndarray, ref: np.ndarray, tol: Tol, fp16: bool = False) -> dict:
    """Per-element pass mask and errors for one lane x range."""
    a, u = errors(got, ref, fp16, tol.scale)
    ok = _within(a, u, tol)
    for alt in tol.alts:     # the error reported is the distance to the nearest acceptable result
        a2, u2 = errors(got, alt, fp16, tol.scale)
        ok |= _within(a2, u2, tol)
        a, u = np.minimum(a, a2), np.minimum(u, u2)
    return {"abs": a, "ulp": u, "ok": ok}


def _within(a, u, tol: Tol) -> np.ndarray:
    ok = np.zeros(a.shape, bool)
    if tol.ulp is not None:
        ok |= u <= np.asarray(tol.ulp) + SLACK
    if tol.abs is not None:
        ok |= a <= np.asarray(tol.abs) * (1 + 1e-9)
    return ok
