"""Expressions: precedence, POV-Ray's promotion rules, colours and built-ins.

Expected values were checked against POV-Ray 3.7 with #debug where noted.
"""
import math

import pytest

from sdl import SceneError
from sdl.loader import parse_declarations
from sdl.values import Color, Vector


def value(expr, **kw):
    return parse_declarations(f"#declare V = {expr};", **kw)["V"]


@pytest.mark.parametrize("expr, expected", [
    ("1 + 2 * 3", 7.0), ("(1 + 2) * 3", 9.0), ("10 - 2 - 3", 5.0), ("8 / 2 / 2", 2.0),
    ("-2 * -3 + 10 - 2 - 3", 11.0),                 # POV-Ray: 11
    # comparisons, & | and ?: only inside parentheses, as in POV-Ray
    ("(2 < 3)", 1.0), ("(3 <= 3)", 1.0), ("(2 = 2)", 1.0), ("(2 != 2)", 0.0), ("(3 >= 4)", 0.0),
    ("(3 > 2)", 1.0),
    ("(1 = 1 + 1e-11) + (0.1 + 0.2 = 0.3)", 2.0),    # POV-Ray: equality within 1e-10
    ("(1 < 2 & 3 > 4 | 1)", 1.0), ("(0 | 0)", 0.0), ("!0 + !1 + 2 * !(-3)", 1.0),
    ("(1 ? 2 : 3)", 2.0), ("(0 ? 2 : 3)", 3.0), ("(0 = 0 ? 0 : 1 / 0)", 0.0), ("-(1 = 1)", -1.0),
    ("+5", 5.0), ("pi", math.pi), ("true + yes + on + false + no + off", 3.0),
])
def test_float_expressions(expr, expected):
    assert value(expr) == pytest.approx(expected)


@pytest.mark.parametrize("expr, expected", [
    ("<1, 2, 3> * 2", (2, 4, 6)), ("2 + <1, 1>", (3, 3)), ("<1, 2> + <1, 1, 1>", (2, 3, 1)),
    ("x + 2 * y - z", (1, 2, -1)), ("<1, 2, 3>.y", None), ("-<1, 2, 3>", (-1, -2, -3)),
    ("vcross(x, y)", (0, 0, 1)), ("vnormalize(<3, 0, 4>)", (0.6, 0, 0.8)),
    ("vrotate(x, <0, 0, 90>)", (0, 1, 0)), ("vaxis_rotate(x, z, 90)", (0, 1, 0)),   # POV-Ray: <0,1,0>
    ("<1 2 3>", (1, 2, 3)),
])
def test_vector_expressions(expr, expected):
    v = value(expr)
    if expected is None:
        assert v == 2.0
    else:
        assert isinstance(v, Vector) and v == pytest.approx(expected)


@pytest.mark.parametrize("expr, expected", [
    ("rgb <1, 0, 0> * 0.5 + 0.1", (0.6, 0.1, 0.1, 0, 0)),   # POV-Ray: rgb takes the whole sum
    ("color 0.5", (0.5,) * 5),                               # POV-Ray: a float fills all five
    ("rgb 1", (1, 1, 1, 0, 0)), ("rgbf 1", (1, 1, 1, 1, 0)), ("rgbt <1, 0, 0, 0.5>", (1, 0, 0, 0, 0.5)),
    ("rgbft <1, 2, 3, 4, 5>", (1, 2, 3, 4, 5)),
    ("color red 1 green 0.5 filter 0.2", (1, 0.5, 0, 0.2, 0)),  # POV-Ray: 1,.5,0,.2,0
    ("colour rgb <1, 0, 0> transmit 0.5", (1, 0, 0, 0, 0.5)),
    ("color <1, 0.5, 0>", (1, 0.5, 0, 0, 0)), ("rgb x + y * 0.5", (1, 0.5, 0, 0, 0)),
    # POV-Ray refuses a colour keyword inside the expression (rgb 1 - rgb <0, 1, 0>); a vector is 3 terms,
    # a colour 5, all kept: rgb 1 - <0, 1, 0> is 1,0,1,0,0 and rgb 1 - rgbt 0 (a colour) 1,1,1,1,1 in POV-Ray
    ("rgb 1 - <0, 1, 0>", (1, 0, 1, 0, 0)), ("rgb 1 / 2", (0.5, 0.5, 0.5, 0, 0)),
])
def test_colours(expr, expected):
    c = value(expr)
    assert isinstance(c, Color) and c == pytest.approx(expected)


def test_colour_channels_by_dot():
    d = parse_declarations("#declare C = rgbf <1, 0.5, 0.2, 1>; #declare R = C.red + C.filter;"
                           "#declare G = C.gray; #declare T = C.transmit;")
    assert d["R"] == 2.0 and d["T"] == 0.0
    assert d["G"] == pytest.approx(0.6143)                     # POV-Ray: 0.61430


@pytest.mark.parametrize("expr, expected", [
    ("sin(pi / 2)", 1.0), ("cos(0)", 1.0), ("atan2(1, 1)", math.pi / 4), ("sqrt(16)", 4.0),
    ("pow(2, 10)", 1024.0), ("abs(-3)", 3.0), ("min(3, 1, 2)", 1.0), ("max(3, 1, 2)", 3.0),
    ("mod(-7, 3)", -1.0), ("div(-7, 2)", -3.0), ("int(-2.7)", -2.0),      # POV-Ray: -1, -3, -2
    ("floor(-2.5)", -3.0), ("ceil(2.1)", 3.0), ("radians(180)", math.pi), ("degrees(pi)", 180.0),
    ("exp(0)", 1.0), ("log(100)", 2.0), ("ln(1)", 0.0), ("vlength(<3, 4, 0>)", 5.0),
    ("vdot(<1, 2, 3>, <4, 5, 6>)", 32.0), ("select(-1, 10, 20)", 10.0), ("select(0, 1, 2, 3)", 2.0),
    ("strlen(\"abc\")", 3.0), ("val(\"2.5\")", 2.5), ("asc(\"A\")", 65.0), ("tan(0)", 0.0),
    ("image_width / image_height", 2.0), ("clock", 0.0),
])
def test_builtins(expr, expected):
    assert value(expr, width=320, height=160) == pytest.approx(expected)


@pytest.mark.parametrize("expr, expected", [
    ('str(3.14159, 0, 2)', "3.14"), ('str(5, -4, 0)', "0005"), ('str(1, 0, -1)', "1.000000"),
    ('str(-2.5, 8, 1)', "    -2.5"),                           # POV-Ray: the same four
    ('concat("a", chr(66), "c")', "aBc"), ('substr("hello", 2, 3)', "ell"), ('strupr("ab")', "AB"),
    ('vstr(3, <1, 2, 3>, ",", 0, 1)', "1.0,2.0,3.0"),
])
def test_strings(expr, expected):
    assert value(expr) == expected


def test_version_follows_the_version_directive():
    d = parse_declarations("#version 3.5; #declare A = version; #version 3.7; #declare B = version;")
    assert (d["A"], d["B"]) == (3.5, 3.7)


@pytest.mark.parametrize("expr, message", [
    ("log(-2)", "log of negative number -2.000000"), ("sqrt(-1)", "sqrt of negative number -1.000000"),
    ("<1, 2>.z", "'.z' is out of range for a 2-component vector"),
    ("(x ? 1 : 2)", "a conditional (?:) must evaluate to a float"),
])
def test_expression_errors(expr, message):
    with pytest.raises(SceneError) as e:
        value(expr)
    assert e.value.message == message
