"""The function language: parsing, precedence, captured values, calls, functions.inc, errors."""
import numpy as np
import pytest

from debug_output import povc_lines, povray_lines, write_scene
from sdl import SceneError, parse_text
from sdl.functions import UnsupportedFunction
from sdl.loader import parse_declarations
from tracer.functions import Apply, Call, Function, Num, Var
from tracer.functions.pigment import PatternFunction


def declared(src, name="F"):
    return parse_declarations(src)[name]


def value_at(body, *args, prelude=""):
    fn = declared(f"{prelude}\n#declare F = function {body}")
    return float(fn(*(np.float64(a) for a in args)))


@pytest.mark.parametrize("body, args, expected", [
    ("{ x + y * z }", (1, 2, 3), 7),                 # * before +
    ("{ x - y - z }", (1, 2, 3), -4),                # left to right
    ("{ x / y / z }", (12, 2, 3), 2),
    ("{ x * -y }", (2, 3, 0), -6),                   # a sign after an operator
    ("{ -x * y }", (2, 3, 0), -6),
    ("{ x < y = 1 }", (1, 2, 0), 1),                 # comparisons share one level, left to right
    ("{ 1 = x < y }", (1, 2, 0), 1),
    ("{ x < 2 & y }", (1, 2, 0), 1),                 # & below the comparisons
    ("{ 1 | x & 0 }", (1, 0, 0), 1),                 # | below &
    ("{ 0 & x | 1 }", (1, 0, 0), 1),
    ("{ x + 1 > y * 2 }", (3, 2, 0), 0),             # + - and * / above the comparisons
    ("{ x != 2 }", (2, 0, 0), 0),
    ("{ x >= 2 }", (2, 0, 0), 1),
    ("{ x <= 1 }", (2, 0, 0), 0),
    ("{ u + v * 10 + z * 100 }", (1, 2, 3), 321),    # u, v are x, y
    ("{ pow(x, y) + sqrt(z) }", (2, 3, 4), 10),
    ("{ select(x, 1, 2, 3) }", (0, 0, 0), 2),
    ("{ min(x, y, z) + max(x, y) }", (1, 2, 3), 3),
    ("{ mod(z, y) + int(-1.5) + abs(-x) }", (1, 2, 3), 1),
    ("{ x * pi }", (2, 0, 0), 2 * np.pi),
    ("(a, b) { a - b }", (5, 2), 3),
    ("(x, y, z, P0) { x + P0 }", (1, 2, 3, 4), 5),
])
def test_operators_and_precedence_as_povray(body, args, expected):
    """Values checked against POV-Ray 3.7.0.10 (#debug of F(...))."""
    assert value_at(body, *args) == pytest.approx(expected)


def test_outside_floats_and_vector_components_are_captured_by_value():
    d = parse_declarations("#declare R = 2; #declare V = <1, 5, 3>;\n"
                           "#declare F = function { x * x - R + V.y }\n"
                           "#declare R = 100; #declare V = 0;\n"
                           "#declare N = F(3, 0, 0);")
    assert d["N"] == 12.0
    body = repr(d["F"].body)
    assert "Num(value=2.0)" in body and "Num(value=5.0)" in body and "Var(name='R')" not in body


def test_x_y_z_are_parameters_not_vectors():
    fn = declared("#declare F = function { x }")
    assert isinstance(fn, Function) and fn.params == ("x", "y", "z") and fn.body == Var("x")


def test_declared_function_gets_its_name_and_location():
    fn = declared("#declare F = function { x }")
    assert fn.name == "F" and fn.origin == "<string>:1:14"


def test_local_function_in_macro():
    d = parse_declarations("#macro M(K) #local G = function { x * K } G(2, 0, 0) #end\n#declare A = M(3);")
    assert d["A"] == 6.0


def test_calls_of_declared_functions_inside_functions():
    d = parse_declarations("#declare G = function(a, b) { a - b * 2 }\n"
                           "#declare H = function { G(x, y) + 1 }\n"
                           "#declare A = H(5, 1, 0);")
    assert d["A"] == 4.0
    assert isinstance(d["H"].body.args[0], Apply)


def test_numeric_call_in_an_expression():
    d = parse_declarations("#declare F = function { x + 2 * y }\n#declare V = <F(1, 2, 0), 0, 0>;\n"
                           "#declare W = F(1, 1, 1) * 10;")
    assert d["V"][0] == 5.0 and d["W"] == 30.0


def test_declaring_a_function_from_another_keeps_it():
    d = parse_declarations("#declare F = function { x }\n#declare G = F;")
    assert d["G"] is d["F"]


def test_predefined_povc_identifier():
    d = parse_declarations("#ifdef (povc) #declare A = 1; #else #declare A = 0; #end")
    assert d["A"] == 1.0 and isinstance(d["povc"], float)


# -------------------------------------------------------------- functions.inc
def test_functions_inc_internal_functions():
    d = parse_declarations('#include "functions.inc"\n'
                           "#declare A = f_sphere(1, 0, 0, 0.5);\n"
                           "#declare B = f_torus(1, 0, 0, 1, 0.25);\n"
                           "#declare F = function { f_rounded_box(x, y, z, 0.1, 1, 1, 1) }")
    assert d["A"] == pytest.approx(0.5)
    assert d["B"] == pytest.approx(-0.25)
    f_sphere = d["f_sphere"]
    assert f_sphere.params == ("x", "y", "z", "P0")
    assert f_sphere.body == Call("f_sphere", tuple(Var(n) for n in ("x", "y", "z", "P0")))
    assert float(d["F"](np.float64(2), np.float64(0), np.float64(0))) == pytest.approx(1.0, abs=1e-5)


def test_functions_inc_unsupported_declarations_do_not_break_the_include():
    d = parse_declarations('#include "functions.inc"')
    assert isinstance(d["f_algbr_cyl1"], Function)                  # internal(0)
    assert isinstance(d["f_mandel"], PatternFunction)               # pattern { mandel 25 }
    assert isinstance(d["f_agate"], PatternFunction)                # pattern { agate }
    assert isinstance(d["f_snoise3d"], Function)                    # 2*f_noise3d(x, y, z) - 1


def test_internal_with_declared_parameters():
    fn = declared("#declare F = function(x, y, z, R) { internal(61) }")
    assert fn.params == ("x", "y", "z", "R")
    assert float(fn(np.float64(0), np.float64(3), np.float64(0), np.float64(1))) == pytest.approx(2)


# --------------------------------------------------------------------- errors
ERRORS = [
    ("#declare F = function { q + x }",
     "t.pov:1:25: unknown identifier 'q' in function: not a parameter or a declared float"),
    ("#declare F = function { g(x, y, z) }", "t.pov:1:25: unknown function 'g'"),
    ("#declare F = function { f_sphere(x, y, z, 1) }",
     "t.pov:1:25: unknown function 'f_sphere' (#include \"functions.inc\" declares it)"),
    ("#declare F = function { F(x, y, z) }",
     "t.pov:1:25: function 'F' calls itself (recursion is not allowed)"),
    ("#declare G = function { x }\n#declare F = function { G(x, y) }",
     "t.pov:2:25: function 'G' takes 3 arguments but was given 2"),
    ("#declare G = function { x }\n#declare A = G(1, 2);",
     "t.pov:2:14: function 'G' takes 3 arguments but was given 2"),
    ("#declare F = function { sin(x, y) }", "t.pov:1:25: sin() takes 1 argument but was given 2"),
    ("#declare F = function { vlength(x) }", "t.pov:1:25: 'vlength' cannot be used in a function"),
    ("#declare F = function { x ^ 2 }", "t.pov:1:27: POV-Ray functions have no '^' operator: use pow(a, b)"),
    ("#declare F = function { x ? 1 : 2 }", "t.pov:1:27: POV-Ray functions have no '?:' operator: use select()"),
    ("#declare F = function { x == 1 }", "t.pov:1:27: POV-Ray functions compare with '=', not '=='"),
    ("#declare F = function(a) { a + x }", "t.pov:1:32: 'x' is not a parameter of this function"),
    ("#declare F = function(a, a) { a }", "t.pov:1:26: parameter 'a' appears twice"),
    # POV-Ray has internal functions 0 to 78: its error for another number, where it is declared
    ("#declare F = function { internal(79) }", "t.pov:1:34: Function 'internal(79)' does not exist."),
    ("#declare T = function { transform { scale 2 } }\n#declare F = function { T(x, y, z) }",
     "t.pov:2:25: function 'T' gives a vector: name the number wanted, as in T(x, y, z).x"),
    ('#include "functions.inc"\n#declare F = function { f_algbr_cyl1(x, y, z) }',
     "t.pov:2:25: function 'f_algbr_cyl1' takes 8 arguments but was given 3"),
    ("#declare F = function(a, b) { internal(61) }",
     "t.pov:1:40: internal(61) (f_sphere) takes 4 parameters but the function declares 2"),
    ("#declare F = function { x }\n#declare A = F(1, <1, 2>, 3);",
     "t.pov:2:14: function 'F' takes float arguments but was given a vector"),
]


@pytest.mark.parametrize("src, expected", ERRORS)
def test_error_messages(src, expected):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert str(e.value) == expected


def test_compile_errors_are_reported_at_the_function(monkeypatch):
    """A FunctionError from the tracer's compiler (e.g. recursion) is a SceneError at 'function'."""
    from tracer.functions import FunctionError
    import tracer.functions.compile as fc

    def refuse(fn, _stack=()):
        raise FunctionError(f"function '{fn.name}' calls itself (recursion is not allowed)")
    monkeypatch.setattr(fc, "compile_function", refuse)
    with pytest.raises(SceneError) as e:
        parse_text("#declare A = 1;\n#declare F = function { x }", "t.pov")
    assert str(e.value) == "t.pov:2:14: function 'function' calls itself (recursion is not allowed)"


F_PATTERN = r"""#version 3.7;
#declare P = function { internal(77) }
#declare Q = function(a, b, c) { internal(77) }
#declare R = function { P(x, y, z) + x * 2 }
#debug concat("|", str(P(1, 2, 3), 0, 6), " ", str(Q(-4, 0.5, 7), 0, 6), " ", str(R(1.5, 0, 0), 0, 6), "\n")
sphere { 0, 1 }
"""


def test_f_pattern_written_as_internal_77_is_zero_as_in_povray(povray, tmp_path):
    """internal(77) is POV-Ray's f_pattern, which pattern functions run with their pattern attached;
    called directly it has none and POV-Ray gives 0 (functions.inc does not declare it)."""
    scene = write_scene(tmp_path, "f_pattern.pov", F_PATTERN)
    assert povc_lines(scene) == povray_lines(povray, scene) == ["|0.000000 0.000000 3.000000"]
