"""POV-Ray's internal functions (``functions.inc`` declares them as ``internal(N)``).

An internal function is defined once: as a formula (a function tree) where
POV-Ray's code is arithmetic with conditions, which the function compiler
turns into numpy, the stack machine runs and interval arithmetic bounds; or
as a numpy function alone where it loops (f_polytubes, f_ridge, the noise
fractals: the stack machine runs the noise ones itself, and isosurfaces with
f_polytubes or f_ridge take the numpy path).  The formulas themselves are in
``internal_formulas``, with f_pattern (77), which functions.inc does not
declare (:data:`UNDECLARED`).
"""
from __future__ import annotations

import ast
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .. import noise
from .expr import Call, Num, Op, Var
from . import internal_formulas


@dataclass(frozen=True)
class Internal:
    name: str
    number: int
    arity: int
    implementation: object       # the numpy function; None where the formula is the definition
    source: tuple | None = None  # (parameter names, formula text) when the formula is arithmetic

    @cached_property
    def tree(self) -> tuple | None:
        """(parameter names, body) when the formula is arithmetic: read on first use, so that the
        eighty formulas are not parsed at every povc start."""
        if self.source is None:
            return None
        names, text = self.source
        return names, formula(text)

    @property
    def python_name(self) -> str:
        return "_" + self.name


REGISTRY: dict[str, Internal] = {}
UNDECLARED = frozenset({"f_pattern"})      # internal functions functions.inc does not name
BY_NUMBER: dict[int, Internal] = {}


# names a formula may use for POV-Ray's constants (M_PI, TWO_M_PI, M_PI_180)
FORMULA_CONSTANTS = {"pi": math.pi, "two_pi": 2 * math.pi, "deg": math.pi / 180}


def formula(text: str):
    """A function tree from a Python-style formula ("sqrt(x*x + y*y) - P0").

    Lines before the last may name parts (``r = x*x + z*z``): later lines use
    the part's tree in place of its name.  ``a if c else b`` is POV-Ray's
    ``c ? a : b``; comparisons and ``and``/``or`` give 1 or 0 as in POV-Ray."""
    ops = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/", ast.Pow: "^"}
    compare = {ast.Lt: "<", ast.LtE: "<=", ast.Gt: ">", ast.GtE: ">=", ast.Eq: "==", ast.NotEq: "!="}
    parts = {}

    def build(n):
        if isinstance(n, ast.Expression):
            return build(n.body)
        if isinstance(n, ast.BinOp):
            return Op(ops[type(n.op)], (build(n.left), build(n.right)))
        if isinstance(n, ast.UnaryOp) and isinstance(n.op, ast.USub):
            return Op("neg", (build(n.operand),))
        if isinstance(n, ast.Compare) and len(n.ops) == 1:
            return Op(compare[type(n.ops[0])], (build(n.left), build(n.comparators[0])))
        if isinstance(n, ast.BoolOp):
            tree = build(n.values[0])
            for v in n.values[1:]:
                tree = Op("&" if isinstance(n.op, ast.And) else "|", (tree, build(v)))
            return tree
        if isinstance(n, ast.IfExp):
            return Op("?", (build(n.test), build(n.body), build(n.orelse)))
        if isinstance(n, ast.Call):
            return Call(n.func.id, tuple(build(a) for a in n.args))
        if isinstance(n, ast.Name):
            if n.id in parts:
                return parts[n.id]
            if n.id in FORMULA_CONSTANTS:
                return Num(FORMULA_CONSTANTS[n.id])
            return Var(n.id)
        if isinstance(n, ast.Constant):
            return Num(float(n.value))
        raise ValueError(f"unsupported formula element {ast.dump(n)}")

    *named, result = [line.strip() for line in text.replace(";", "\n").splitlines() if line.strip()]
    for line in named:
        name, _, expr = line.partition("=")
        parts[name.strip()] = build(ast.parse(expr.strip().replace("^", "**"), mode="eval"))
    return build(ast.parse(result.replace("^", "**"), mode="eval"))


def internal(number: int, params: str):
    """Register an internal function computed by numpy alone; ``params`` names its extra
    parameters (after x, y, z)."""
    names = ("x", "y", "z") + tuple(params.split())

    def register(fn):
        entry = Internal(fn.__name__, number, len(names), fn)
        REGISTRY[fn.__name__] = entry
        BY_NUMBER[number] = entry
        return fn
    return register


def define(number: int, name: str, params: str, text: str):
    """Register an internal function defined by its formula alone (the compiler makes its numpy)."""
    names = ("x", "y", "z") + tuple(params.split())
    entry = Internal(name, number, len(names), None, (names, text))
    REGISTRY[name] = entry
    BY_NUMBER[number] = entry


def helper(name: str, params: str, text: str):
    """A formula that internal functions' formulas call (computed once per call, as a part
    used several times would not be); not one of functions.inc's."""
    names = tuple(params.split())
    HELPERS[name] = Internal(name, -1, len(names), None, (names, text))


HELPERS: dict[str, Internal] = {}


def lookup(name: str):
    return REGISTRY.get(name) or HELPERS.get(name)


# -- noise-based functions ---------------------------------------------------------

def _scalar(v) -> float:
    """A parameter that must be one number (octave counts, generator numbers)."""
    a = np.asarray(v, dtype=np.float64)
    return float(a.flat[0]) if a.size else 0.0


@internal(76, "")
def f_noise3d(x, y, z):
    return noise.noise(x, y, z, noise.settings.generator)


@internal(78, "P0")
def f_noise_generator(x, y, z, generator):
    return noise.noise(x, y, z, int(_scalar(generator)))


@internal(59, "P0 P1 P2 P3 P4 P5")
def f_ridged_mf(x, y, z, h, lacunarity, octaves, offset, gain, generator):
    return noise.ridged_multifractal(x, y, z, *(_scalar(v) for v in (h, lacunarity, octaves, offset, gain, generator)))


@internal(29, "P0 P1 P2 P3 P4 P5")
def f_hetero_mf(x, y, z, h, lacunarity, octaves, offset, t, generator):
    return noise.hetero_multifractal(x, y, z, *(_scalar(v) for v in (h, lacunarity, octaves, offset, t, generator)))


@internal(52, "P0 P1 P2 P3 P4 P5")
def f_polytubes(x, y, z, count, c0, c1, c2, c3, c4):
    """POV-Ray's loop over its P0 tubes (a count: one number), each at the polynomial radius of y."""
    y2 = y * y
    radius = c0 + c1 * y + c2 * y2 + c3 * y2 * y + c4 * y2 * y2
    tubes = _scalar(count)
    r = np.full(np.broadcast(x, y, z).shape, -10000.0)
    for i in range(int(tubes)):
        dx = x - radius * np.sin(2 * np.pi / tubes * i)
        dz = z - radius * np.cos(2 * np.pi / tubes * i)
        r = np.maximum(r, -np.sqrt(dx * dx + dz * dz))
    return -r


@internal(58, "P0 P1 P2 P3 P4 P5")
def f_ridge(x, y, z, lambda_, octaves, omega, offset, ridge, generator):
    """POV-Ray's ridge noise: octaves of |noise - ridge| scaled, the fraction of the last octave weighed."""
    lam, octs, om, off, rdg = (_scalar(v) for v in (lambda_, octaves, omega, offset, ridge))
    gen = int(_scalar(generator)) & 3
    rscale = 1.0 / max(rdg, 1.0 - rdg)
    scale = 1.0 / max(off, 1.0 - off)
    whole = int(octs)
    resid = octs - whole
    value = np.abs(noise.noise(x, y, z, gen) - rdg) * rscale - off
    total, l, o = 1.0, lam, om
    for _ in range(2, whole + 1):
        v = np.abs(noise.noise(x * l, y * l, z * l, gen) - rdg) * rscale
        value = value + o * (v - off)
        total += o
        l *= lam
        o *= om
    if resid != 0.0:
        v = np.abs(noise.noise(x * l, y * l, z * l, gen) - rdg) * rscale
        value = value + o * (v - off) * resid
        total += o * resid
    return value * scale / total


for _name, _params, _text in internal_formulas.HELPERS:
    helper(_name, _params, _text)
for _number, _name, _params, _text in internal_formulas.FORMULAS:
    define(_number, _name, _params, _text)
