"""The probe table. A probe program (shaders/hard/*.glsl) writes up to three results per pixel (r, g,
b; a = the pixel's input index) from a table of float32 inputs (4 columns per uvec4 row, `stride` rows
per pixel). Each `Lane` names the builtin, the reference/bound key and the input columns it reads;
each `Range` fills a slice of pixels. A cell of the report is lane x range x target x renderer.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
HARD = ROOT / "shaders" / "hard"
GRID = 32                     # 32 x 32 pixels
ROWS = 1024                   # uvec4 rows in ProbeInputs
PI32_IN = float(np.nextafter(np.float32(np.pi), np.float32(0)))   # largest float32 <= pi
F32_MIN_DEN = 2.0 ** -149


@dataclass
class Lane:
    name: str                 # the builtin/expression as reported ("sin", "a*b+c (precise)")
    func: str                 # key into reference.FUNCS / bounds.tolerance
    cols: tuple[int, ...]     # input columns (0..4*stride-1) in argument order
    expr: str = ""            # GLSL in the probe


@dataclass
class Range:
    name: str
    gen: Callable[[np.random.Generator, int], np.ndarray]   # -> (n, 4*stride) float64 (rounded to f32)
    n: int = 0                # pixels (0: an equal share)
    note: str = ""


@dataclass
class Probe:
    program: str
    file: str                 # relative to the repository
    lanes: list[Lane]
    ranges: list[Range]
    stride: int = 1
    fp16: bool = False        # mediump: judged against the fp16-emulating reference
    note: str = ""

    def pixels(self) -> int:
        return min(GRID * GRID, ROWS // self.stride)

    def table(self, seed: int = 1) -> tuple[np.ndarray, list[tuple[str, int, int]]]:
        """(pixels, 4*stride) float32 inputs and [(range name, start, stop)]."""
        rng = np.random.default_rng(seed)
        total = self.pixels()
        share = total // len(self.ranges)
        rows, spans, at = [], [], 0
        for r in self.ranges:
            n = r.n or share
            v = np.asarray(r.gen(rng, n), dtype=np.float64)
            assert v.shape == (n, 4 * self.stride), (self.program, r.name, v.shape)
            rows.append(v)
            spans.append((r.name, at, at + n))
            at += n
        t = np.concatenate(rows).astype(np.float32)
        out = np.zeros((total, 4 * self.stride), np.float32)
        out[:len(t)] = t[:total]
        return out, spans


# ----------------------------------------------------------------------------- input generators
def U(lo, hi, edges=()):
    def g(rng, n):
        v = rng.uniform(lo, hi, n)
        e = list(edges)[:n]
        v[:len(e)] = e
        return v
    return g


def L(lo, hi, signed=False, edges=()):
    """log-uniform magnitudes in [lo, hi] (random sign when `signed`)."""
    def g(rng, n):
        v = np.exp(rng.uniform(np.log(lo), np.log(hi), n))
        if signed:
            v *= rng.choice([-1.0, 1.0], n)
        e = list(edges)[:n]
        v[:len(e)] = e
        return v
    return g


def PM(lo, hi, edges=()):
    """uniform in [lo, hi] with a random sign."""
    def g(rng, n):
        v = rng.uniform(lo, hi, n) * rng.choice([-1.0, 1.0], n)
        e = list(edges)[:n]
        v[:len(e)] = e
        return v
    return g


def V(*values):
    """explicit values, cycled."""
    def g(rng, n):
        return np.resize(np.array(values, dtype=np.float64), n)
    return g


def cols(*gens):
    """A range generator from one generator per column (missing columns: 1.0)."""
    def g(rng, n):
        out = [gen(rng, n) for gen in gens]
        return np.stack(out + [np.ones(n)] * (4 - len(out)), axis=1)
    return g


def join(*parts):
    """Split a range's pixels between several column generators."""
    def g(rng, n):
        k = len(parts)
        sizes = [n // k + (1 if i < n % k else 0) for i in range(k)]
        return np.concatenate([p(rng, s) for p, s in zip(parts, sizes)])
    return g


def _cancel(rng, n):
    x = np.float32(rng.uniform(1, 2, n) * rng.choice([-1, 1], n)).astype(np.float64)
    y = np.float32(rng.uniform(1, 2, n)).astype(np.float64)
    z = -np.float32(x * y).astype(np.float64)          # unfused x*y+z == 0; fused == the product's rounding error
    return np.stack([x, y, z, np.ones(n)], axis=1)


def _add_cancel(rng, n):
    x = L(1e-10, 1e10, True)(rng, n)
    y = -np.float32(x).astype(np.float64) * (1 + rng.uniform(-1e-6, 1e-6, n))
    z = U(0.5, 2)(rng, n)
    w = L(2.0 ** -126, 1e-30, True, edges=[2.0 ** -126, -(2.0 ** -126)])(rng, n)
    return np.stack([x, y, z, w], axis=1)


def _pow_extreme(rng, n):
    y = L(2, 1e4)(rng, n)
    target = L(1e-37, 1e37)(rng, n)
    z = np.float32(np.log(target) / np.log(np.float32(y).astype(np.float64))).astype(np.float64)
    return np.stack([L(1e30, 3.4e38, edges=[3.4e38, 2.0 ** -126])(rng, n), y, z, PM(1.5, 1.5708)(rng, n)], axis=1)


def _rot(rng, n, d):
    q, _ = np.linalg.qr(rng.normal(size=(n, d, d)))
    return q


def _matrices(cond):
    def g(rng, n):
        u, v = _rot(rng, n, 4), _rot(rng, n, 4)
        s = np.array([1.0, 1.0 / np.sqrt(cond), 1.0 / np.sqrt(cond), 1.0 / cond]) * rng.uniform(0.5, 2, (n, 1))
        m = np.einsum("nij,nj,nkj->nik", u, s, v)          # (n, row, col)
        return np.transpose(m, (0, 2, 1)).reshape(n, 16)   # columns, as mat4(c0, c1, c2, c3)
    return g


def _normal_mats(scale):
    def g(rng, n):
        r = _rot(rng, n, 3)
        s = np.asarray(scale, dtype=np.float64).reshape(1, -1) * np.ones((n, 3))
        m = r * s[:, None, :]                         # R * S
        nrm = rng.normal(size=(n, 3))
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
        out = np.zeros((n, 12))
        for c in range(3):
            out[:, c * 4:c * 4 + 3] = m[:, :, c]
            out[:, c * 4 + 3] = nrm[:, c]
        return out
    return g


INF, NAN = float("inf"), float("nan")
DEN = L(F32_MIN_DEN, 1e-38, True, edges=[F32_MIN_DEN, 2.0 ** -127])

# ----------------------------------------------------------------------------- the table
PROBES: list[Probe] = [
    Probe("trig", "shaders/hard/trig.glsl",
          [Lane("sin", "sin", (0,), "sin(x)"), Lane("cos", "cos", (0,), "cos(x)"), Lane("atan", "atan", (1,), "atan(y)")],
          [Range("|x| <= pi", cols(U(-PI32_IN, PI32_IN, edges=[0.0, PI32_IN, -PI32_IN, np.pi / 2, 1e-30]),
                                   L(1e-30, 1e30, True))),
           Range("|x| ~ 10", cols(PM(9, 11), U(-10, 10))),
           Range("|x| ~ 1e3", cols(PM(900, 1100), L(1e-3, 1e3, True))),
           Range("|x| ~ 1e5", cols(PM(9e4, 1.1e5), L(1e30, 3e38, True)))]),
    Probe("atrig", "shaders/hard/trig.glsl",
          [Lane("atan(y, x)", "atan2", (0, 1), "atan(y, x)"), Lane("asin", "asin", (2,), "asin(x)"),
           Lane("acos", "acos", (3,), "acos(x)")],
          [Range("general", cols(U(-10, 10), U(-10, 10), U(-1, 1, edges=[1, -1, 0]), U(-1, 1, edges=[1, -1, 0]))),
           Range("near edges", cols(L(1e-30, 1e30, True), L(1e-30, 1e30, True),
                                    lambda r, n: (1 - L(1e-7, 1e-2)(r, n)) * r.choice([-1, 1], n),
                                    lambda r, n: (1 - L(1e-7, 1e-2)(r, n)) * r.choice([-1, 1], n))),
           Range("zeros / outside", cols(V(0.0, -0.0, 0.0, -0.0, 0.0, 1.0, -1.0, 1e-38),
                                         V(0.0, 0.0, -0.0, -0.0, 1.0, 0.0, 0.0, -1e-38),
                                         V(1.0000001, -1.0000001, 2.0, NAN, 1.0, -1.0, INF, 0.0),
                                         V(1.0000001, -1.0000001, 2.0, NAN, 1.0, -1.0, -INF, -0.0)), n=64)]),
    Probe("explog", "shaders/hard/explog.glsl",
          [Lane("exp", "exp", (0,), "exp(x)"), Lane("exp2", "exp2", (1,), "exp2(x)"), Lane("log", "log", (2,), "log(x)")],
          [Range("moderate", cols(U(-10, 10), U(-20, 20), L(1e-3, 1e3))),
           Range("log in [0.5, 2]", cols(U(-1, 1), U(-1, 1), U(0.5, 2, edges=[0.5, 1.0, 2.0, 1.0000001, 0.99999994]))),
           Range("near overflow", cols(U(80, 88.72), U(120, 127.99), L(1e30, 3.4e38))),
           Range("near underflow", cols(U(-87.33, -80), U(-126, -120), L(2.0 ** -126, 1e-30))),
           Range("out of range", cols(U(88.8, 100), U(-149, -127),
                                      join(DEN, V(0.0, -0.0, -1.0, -INF, INF, NAN)))),]),
    Probe("log2pow", "shaders/hard/explog.glsl",
          [Lane("log2", "log2", (0,), "log2(x)"), Lane("pow", "pow", (1, 2), "pow(x, y)"), Lane("tan", "tan", (3,), "tan(x)")],
          [Range("moderate", cols(L(1e-3, 1e3), L(0.1, 10), U(-10, 10), U(-1.5, 1.5))),
           Range("[0.5, 2]", cols(U(0.5, 2, edges=[0.5, 1, 2]), U(0.5, 2), U(-30, 30), U(-np.pi, np.pi))),
           Range("near overflow / underflow", _pow_extreme),
           Range("special", cols(V(0.0, -1.0, 1e-40, -0.0), V(0.0, 0.0, -2.0, -2.0, -2.0, 0.0, 1.0, INF),
                                 V(0.0, 1.0, 2.0, 3.0, 0.5, -1.0, INF, 0.0), PM(900, 1100)))]),
    Probe("arith", "shaders/hard/arith.glsl",
          [Lane("a + b", "add", (0, 1), "a + b"), Lane("a * b", "mul", (0, 1), "a * b"),
           Lane("a / b", "div", (2, 3), "a / b")],
          [Range("normal", cols(L(1e-10, 1e10, True), L(1e-10, 1e10, True), L(1e-10, 1e10, True),
                                L(1e-10, 1e10, True))),
           Range("cancellation / tiny divisor", _add_cancel),
           Range("large / huge divisor", cols(L(1e30, 1.7e38, True), L(1e18, 1.8e19, True), L(1e30, 3e38, True),
                                             L(2.0 ** 126, 3.4e38, True))),
           Range("denormal operands", cols(DEN, DEN, DEN, U(1, 2)))]),
    Probe("roots", "shaders/hard/arith.glsl",
          [Lane("sqrt", "sqrt", (0,), "sqrt(x)"), Lane("inversesqrt", "inversesqrt", (1,), "inversesqrt(x)"),
           Lane("1 / x", "recip", (2,), "1.0 / x")],
          [Range("normal", cols(L(1e-3, 1e3), L(1e-3, 1e3), L(1e-3, 1e3, True))),
           Range("wide", cols(L(2.0 ** -126, 3.4e38), L(2.0 ** -126, 3.4e38), L(2.0 ** -126, 2.0 ** 126, True))),
           Range("denormal / zero / negative", cols(join(DEN, V(0.0, -0.0, -1.0, INF)), join(DEN, V(0.0, -1.0, INF)),
                                                   join(DEN, L(2.0 ** 126, 3.4e38, True), V(0.0, -0.0))))]),
    Probe("geometric", "shaders/hard/vector.glsl",
          [Lane("normalize(v).x", "normalize.x", (0, 1, 2), "normalize(v).x"),
           Lane("normalize(v).y", "normalize.y", (0, 1, 2), "normalize(v).y"),
           Lane("length", "length", (0, 1, 2), "length(v)")],
          [Range("moderate", cols(U(-10, 10), U(-10, 10), U(-10, 10))),
           Range("small |v| ~ 1e-18..1e-10", cols(L(1e-18, 1e-10, True), L(1e-18, 1e-10, True), L(1e-18, 1e-10, True))),
           Range("near-zero |v| < 1e-20", cols(L(1e-30, 1e-20, True), L(1e-30, 1e-20, True), L(1e-30, 1e-20, True))),
           Range("large |v| ~ 1e17..1e19", cols(L(1e17, 1e19, True), L(1e17, 1e19, True), L(1e17, 1e19, True))),
           Range("huge |v| > 1e19", cols(L(2e19, 1e30, True), L(2e19, 1e30, True), L(2e19, 1e30, True)))]),
    Probe("minmax", "shaders/hard/vector.glsl",
          [Lane("min", "min", (0, 1), "min(a, b)"), Lane("max", "max", (0, 1), "max(a, b)"),
           Lane("clamp", "clamp", (0, 2, 3), "clamp(x, lo, hi)")],
          [Range("finite", cols(L(1e-30, 1e30, True), L(1e-30, 1e30, True), U(-10, 0), U(0, 10))),
           Range("Inf", cols(V(INF, -INF, 1.0, -1.0, INF), V(1.0, 2.0, INF, -INF, -INF), U(-10, 0), U(0, 10))),
           Range("NaN", cols(V(NAN, 1.0, NAN, -5.0), V(1.0, NAN, NAN, NAN), U(-10, 0), U(0, 10))),
           Range("signed zero", cols(V(0.0, -0.0), V(-0.0, 0.0), V(-0.0), V(0.0)), n=32)]),
    Probe("mixfract", "shaders/hard/vector.glsl",
          [Lane("mix", "mix", (0, 1, 2), "mix(x, y, t)"), Lane("fract", "fract", (3,), "fract(x)"),
           Lane("floor", "floor", (3,), "floor(x)")],
          [Range("t in [0, 1]", cols(U(-100, 100), U(-100, 100), U(0, 1, edges=[0, 1]), U(-100, 100))),
           Range("t outside [0, 1]", cols(L(1e-3, 1e6, True), L(1e-3, 1e6, True),
                                          join(U(-10, -1), U(2, 10)), L(1e3, 1e6, True))),
           Range("large values", cols(L(1e20, 1e30, True), L(1e20, 1e30, True), U(-2, 3),
                                      L(2.0 ** 23, 1e30, True))),
           Range("NaN / Inf", cols(V(1.0, INF, 1.0, NAN), V(2.0, 1.0, -INF, 1.0), V(INF, 0.5, 0.5, 0.5),
                                   V(INF, -INF, NAN, 1e38)), n=32)]),
    Probe("muladd", "shaders/hard/fma.glsl",
          [Lane("a*b+c", "muladd", (0, 1, 2), "a * b + c"), Lane("fma", "fma", (0, 1, 2), "fma(a, b, c)"),
           Lane("a*b+c (precise)", "muladd_precise", (0, 1, 2), "precise: a * b + c")],
          [Range("cancellation c = -fl(a*b)", _cancel),
           Range("generic", cols(L(1e-3, 1e3, True), L(1e-3, 1e3, True), L(1e-3, 1e3, True)))],
          note="fused and unfused results both pass except for `precise`, which must be unfused"),
    Probe("denorm", "shaders/hard/fma.glsl",
          [Lane("denormal a*b", "denorm_mul", (0, 1), "a * b"), Lane("denormal a*b (input)", "denorm_mul", (2, 3), "a * b"),
           Lane("denormal a+a", "denorm_add2", (2,), "a + a")],
          [Range("denormal results / inputs", cols(L(1e-25, 1e-20), L(1e-25, 1e-20), DEN, U(1, 2))),
           Range("smallest normals", cols(lambda r, n: r.uniform(1, 2, n) * 2.0 ** -63,
                                          lambda r, n: r.uniform(1, 2, n) * 2.0 ** -62,
                                          lambda r, n: r.uniform(1, 2, n) * 2.0 ** -125, U(1, 2)))]),
    Probe("inverse4", "shaders/hard/matrix.glsl",
          [Lane(f"inverse(mat4)*v .{c}", f"inverse4.{c}", tuple(range(16)), "inverse(m) * vec4(1,-2,3,-4)")
           for c in "xyz"],
          [Range("cond ~ 1", _matrices(1.0)), Range("cond 1e3", _matrices(1e3)), Range("cond 1e5", _matrices(1e5)),
           Range("cond 1e7", _matrices(1e7))], stride=4),
    Probe("normalmat", "shaders/hard/matrix.glsl",
          [Lane(f"normal matrix .{c}", f"normalmat.{c}", tuple(range(12)), "normalize(transpose(inverse(m)) * n)")
           for c in "xyz"],
          [Range(f"scale {s}", _normal_mats(s), n=56) for s in ("1", "1e-4", "1e4", "1e-13", "1e13")]
          + [Range("scale (1, 1e-4, 1e4)", _normal_mats((1.0, 1e-4, 1e4)), n=56)], stride=3),
    Probe("mediump", "shaders/hard/mediump.glsl",
          [Lane("mediump sin", "sin", (0,), "mediump sin(x)"), Lane("mediump exp", "exp", (1,), "mediump exp(x)"),
           Lane("mediump z*z-w", "sqdiff", (2, 3), "mediump z * z - w")],
          [Range("moderate", cols(U(-np.pi + 0.01, np.pi - 0.01), U(-5, 5), U(-100, 100), U(-100, 100))),
           Range("fp16 limits", cols(PM(9, 11), U(9, 11.2), PM(256, 1000), U(-100, 100)))], fp16=True,
          note="judged against the fp16-emulating reference; fp16_device = how an fp16 GPU would fare"),
    Probe("highp_twin", "shaders/hard/mediump.glsl",
          [Lane("sin (highp twin)", "sin", (0,), "sin(x)"), Lane("exp (highp twin)", "exp", (1,), "exp(x)"),
           Lane("z*z-w (highp twin)", "sqdiff", (2, 3), "z * z - w")],
          [Range("moderate", cols(U(-np.pi + 0.01, np.pi - 0.01), U(-5, 5), U(-100, 100), U(-100, 100))),
           Range("fp16 limits", cols(PM(9, 11), U(9, 11.2), PM(256, 1000), U(-100, 100)))]),
]


def by_name(names=None) -> list[Probe]:
    if not names:
        return list(PROBES)
    table = {p.program: p for p in PROBES}
    missing = [n for n in names if n not in table]
    if missing:
        raise KeyError(f"unknown probe(s) {', '.join(missing)} (probes: {', '.join(table)})")
    return [table[n] for n in names]
