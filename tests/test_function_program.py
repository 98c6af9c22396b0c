"""Functions as stack-machine programs give the values numpy gives.

The compiled isosurface search evaluates functions with the kernels' stack
machine (``tracer/functions/program.py``); numpy's compiled expression
(``tracer/functions/compile.py``) is the reference, point for point,
including nan and inf where the operations make them.
"""
import numpy as np
import pytest

from tracer import compiled
from tracer.functions import Apply, Call, Function, Num, Op, Var
from tracer.functions.internal import formula
from tracer.functions.program import program
from tracer import noise

X, Y, Z = Var("x"), Var("y"), Var("z")


def _points(n=2000, seed=5):
    rng = np.random.default_rng(seed)
    p = rng.uniform(-3, 3, (n, 3))
    p[:20] = np.round(p[:20])           # whole numbers: floor, ceil, comparisons at ties
    p[20:25] = 0.0
    return p


def _machine(function, p):
    prog = program(function)
    assert prog is not None, "the machine should take this function"
    values, table = noise.tables()
    out = np.empty(len(p))
    x, y, z = (np.ascontiguousarray(p[:, k]) for k in range(3))
    compiled.load().evaluate(prog.code, prog.constants, x, y, z, values, table, out)
    return out


def _numpy(function, p):
    return np.asarray(function(p[:, 0], p[:, 1], p[:, 2]), dtype=np.float64)


BODIES = {
    "arithmetic": formula("x*y - z/(x + 0.5) + 2^y - (-x)"),
    "powers": Op("^", (X, Num(1.5))),
    "comparisons": Op("+", (Op("<", (X, Y)), Op("*", (Op(">=", (Y, Z)), Op("==", (Call("floor", (X,)), X)))))),
    "logic": Op("|", (Op("&", (X, Y)), Op("not", (Op("!=", (Z, Num(0))),)))),
    "ternary": Op("?", (Op("<=", (X, Num(0.5))), Call("sin", (Y,)), Call("cos", (Z,)))),
    "select": Op("+", (Call("select", (X, Y, Z)), Call("select", (Y, X, Z, Num(2.0))))),
    "min max": Op("+", (Call("min", (X, Y, Z, Num(0.3))), Call("max", (X, Call("sqrt", (Y,)))))),
    "roots and logs": formula("sqrt(x) + ln(y) + log(z) + exp(x) + pow(abs(y), z)"),
    "trigonometry": formula("sin(x) + cos(y) + tan(z) + asin(x) + acos(y) + atan(z) + atan2(x, y)"),
    "hyperbolic": formula("sinh(x) + cosh(y) + tanh(z) + asinh(x) + acosh(y) + atanh(z)"),
    "rounding": formula("floor(x) + ceil(y) + int(z) + mod(x, y)"),
    "mod by zero": Op("?", (Op(">", (X, Num(0))), Call("mod", (Z, Num(0))), Call("mod", (Y, Num(0.7))))),
    "degrees": formula("radians(x) + degrees(y) + sqr(z)"),
    "internal formulas": formula("f_sphere(x, y, z, 1.2) + f_torus(x, y, z, 1, 0.3)"
                                 " + f_rounded_box(x, y, z, 0.1, 1, 0.5, 0.8)"),
    "noise": formula("f_noise3d(x * 2, y, z) + f_noise_generator(x, y, z, 1)"),
    "ridged multifractal": formula("f_ridged_mf(x, 0, z, 0.6, 2.1, 5, 0.9, 1.1, 2)"),
    "hetero multifractal": formula("f_hetero_mf(x, y, z, 0.5, 2, 4.5, 0.3, 2, 1)"),
}


@pytest.mark.parametrize("name", sorted(BODIES))
def test_the_machine_computes_what_numpy_computes(name):
    function = Function(("x", "y", "z"), BODIES[name])
    p = _points()
    want, got = _numpy(function, p), _machine(function, p)
    assert np.isfinite(want).sum() > 100
    assert np.array_equal(np.isnan(got), np.isnan(want))
    assert np.allclose(got, want, rtol=1e-12, atol=1e-12, equal_nan=True)


def test_declared_functions_are_called_with_their_arguments():
    """A declared function's parameters are bound to the caller's arguments (expressions or numbers)."""
    inner = Function(("a", "b", "c", "r"), formula("a*a + b*b + c*c - r*r + a*b"), name="inner")
    first = Apply(inner, (Op("*", (X, Num(2))), Z, Y, Num(0.7)))
    second = Apply(inner, (Y, Y, X, Call("sin", (Z,))))
    outer = Function(("x", "y", "z"), Op("+", (first, second)))
    p = _points()
    assert np.allclose(_machine(outer, p), _numpy(outer, p), rtol=1e-12)


def test_functions_the_machine_lacks_stay_numpy_s():
    """Perlin noise, noise parameters that vary by point, internal functions without a formula."""
    assert program(Function(("x", "y", "z"), formula("f_noise3d(x, y, z)")), generator=3) is None
    assert program(Function(("x", "y", "z"), formula("f_noise_generator(x, y, z, 3)"))) is None
    assert program(Function(("x", "y", "z"), formula("f_ridged_mf(x, y, z, x, 2, 5, 1, 1, 2)"))) is None
    assert program(Function(("x", "y", "z"), formula("f_polytubes(x, y, z, 3, 1, 0, 0, 0, 0)"))) is None
    assert program(Function(("x", "y", "z"), formula("f_noise3d(x, y, z)")), generator=2) is not None
