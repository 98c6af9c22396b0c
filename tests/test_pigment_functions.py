"""Pigment functions (function { pigment { ... } }, F(x, y, z).member), pattern functions
(function { pattern { ... } }) and the function pattern."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from sdl.loader import parse_declarations
from sdl.values import Color
from tracer.functions.pigment import PatternFunction, PigmentFunction
from tracer.functions.program import program
from tracer.patterns import AveragePigment, PatternPigment

# a pigment whose five channels all vary: a gradient between two rgbft colours, bozo on top
PIGMENT = ("#declare P = pigment { gradient x color_map { [0 rgbft <0.1, 0.7, 0.3, 0.2, 0.05>] "
           "[1 rgbft <0.9, 0.2, 0.6, 0.4, 0.5>] } scale 2 }\n"
           "#declare F = function { pigment { P } }\n")
POINTS = np.array([[0.1, 0.2, 0.3], [0.7, -0.4, 1.1], [1.3, 2.0, -0.6], [-0.35, 0.05, 0.9]])


def member_values(member):
    d = parse_declarations(PIGMENT + f"#declare G = function {{ F(x, y, z).{member} }}")
    got = d["G"](POINTS[:, 0], POINTS[:, 1], POINTS[:, 2])
    return np.asarray(got), d["P"].colors(POINTS)


@pytest.mark.parametrize("member, channel", [
    ("x", 0), ("u", 0), ("red", 0), ("y", 1), ("v", 1), ("green", 1), ("z", 2), ("blue", 2),
    ("t", 3), ("filter", 3), ("transmit", 4)])
def test_members_are_the_pigments_channels(member, channel):
    """As POV-Ray's VM reads them: x/u red, y/v green, z blue, t filter (the fourth number)."""
    got, colors = member_values(member)
    assert np.allclose(got, colors[:, channel])
    assert np.ptp(got) > 0.05            # the points see different colours


@pytest.mark.parametrize("member", ["gray", "grey"])
def test_gray_is_povrays_weighting(member):
    got, c = member_values(member)
    assert np.allclose(got, 0.297 * c[:, 0] + 0.589 * c[:, 1] + 0.114 * c[:, 2])


def test_hf_is_megapovs_two_byte_height():
    got, c = member_values("hf")
    assert np.allclose(got, (c[:, 0] + c[:, 1] / 255.0) * 0.996093)


def test_pigment_function_values_match_povray():
    """#debug of the same declarations in POV-Ray 3.7.0.10 printed 0.6521 0.6521 1.0366."""
    d = parse_declarations(
        "#declare F = function { pigment { bozo color_map { [0 rgb 0] [1 rgb <1,0.5,0>] } scale 0.3 } }\n"
        "#declare G = function { F(x, y, z).red }\n"
        "#declare H = function { F(x, y, z).gray + F(x, y, z).hf }\n"
        "#declare C = F(0.1, 0.2, 0.3);\n#declare R = C.red; #declare GV = G(0.1, 0.2, 0.3);\n"
        "#declare HV = H(0.1, 0.2, 0.3);")
    assert isinstance(d["F"], PigmentFunction) and d["F"].name == "F"
    assert round(d["R"], 4) == 0.6521 and round(d["GV"], 4) == 0.6521 and round(d["HV"], 4) == 1.0366


def test_a_call_in_an_expression_is_the_colour():
    d = parse_declarations(PIGMENT + "#declare C = F(0.1, 0.2, 0.3);")
    assert isinstance(d["C"], Color)
    assert np.allclose(d["C"], d["P"].colors(POINTS[:1])[0])


def test_calls_through_declared_functions_and_any_arguments():
    d = parse_declarations(PIGMENT + "#declare G = function { F(x * 2, y, z).red }\n"
                           "#declare H = function(a) { G(a, 0, 0) + 1 }")
    want = d["P"].colors(np.array([[0.6, 0.0, 0.0]]))[0, 0] + 1
    assert float(d["H"](np.float64(0.3))) == pytest.approx(want)


def test_a_function_calling_a_pigment_is_numpy_only():
    """The kernels' stack machine has no pigments: program() refuses, the numpy path computes it."""
    d = parse_declarations(PIGMENT + "#declare G = function { F(x, y, z).red - 0.5 }\n"
                           "#declare K = function { x - 0.5 }")
    assert program(d["G"]) is None and program(d["K"]) is not None


def test_functions_inc_eval_pigment_gives_the_colour():
    d = parse_declarations('#include "functions.inc"\n'
                           "#declare C = eval_pigment(pigment { gradient x color_map { [0 rgb 0] "
                           "[1 rgb <1, 0.5, 0.25>] } }, <0.4, 0, 0>);")
    assert np.allclose(d["C"], [0.4, 0.2, 0.1, 0.0, 0.0])


def test_pattern_functions_are_the_patterns_values():
    """POV-Ray 3.7.0.10 printed 0.62135 for B(0.1, 0.2, 0.3) and 0.3 for f_gradientX(0.3, 0, 0)."""
    d = parse_declarations('#include "functions.inc"\n'
                           "#declare B = function { pattern { bozo scale 0.3 turbulence 0.2 } }\n"
                           "#declare V = B(0.1, 0.2, 0.3); #declare W = f_gradientX(0.3, 0, 0);\n"
                           "#declare G = function { B(x, y, z) * 2 + f_agate(x, y, z) }")
    assert isinstance(d["B"], PatternFunction) and isinstance(d["f_agate"], PatternFunction)
    assert round(d["V"], 5) == 0.62135 and d["W"] == pytest.approx(0.3)
    want = 2 * d["B"].pattern.values_and_point(POINTS)[0] + d["f_agate"].pattern.values_and_point(POINTS)[0]
    assert np.allclose(d["G"](POINTS[:, 0], POINTS[:, 1], POINTS[:, 2]), want)
    assert program(d["G"]) is None


def test_a_pattern_function_stands_for_a_float_function():
    scene = parse_text('#include "functions.inc"\n'
                       "isosurface { function { f_spherical(x, y, z) - 0.5 } }\n"
                       "isosurface { f_spherical }\n"
                       "sphere { 0, 1 pigment { function { f_spherical(x, y, z) } } }", "t.pov")
    p = np.array([[0.25, 0.0, 0.0], [0.0, 0.5, 0.0]])
    first, second = scene.objects[0].function, scene.objects[1].function
    assert np.allclose(first(p[:, 0], p[:, 1], p[:, 2]), [0.25, 0.0])
    assert np.allclose(second(p[:, 0], p[:, 1], p[:, 2]), [0.75, 0.5])
    assert np.allclose(scene.objects[2].texture.pigment.values_and_point(p)[0], [0.75, 0.5])


def test_parse_time_patterns_use_the_scenes_noise_generator():
    """POV-Ray 3.7.0.10 printed 0.27267 after noise_generator 1 (0.05462 with the default, 2)."""
    src = ("#declare FP = function { pattern { agate scale 0.8 } }\n"
           "#declare V = FP(-0.4, 0.2, 0);")
    assert round(parse_declarations(src)["V"], 4) == 0.0546
    d = parse_declarations("global_settings { noise_generator 1 }\n" + src)
    assert round(d["V"], 4) == 0.2727


def test_pigment_pattern_is_the_pigments_gray():
    scene = parse_text("#declare P = pigment { gradient x color_map { [0 rgbt <0.2, 0.9, 0.1, 0.5>] "
                       "[1 rgb <1, 0.4, 0.6>] } }\n"
                       "sphere { 0, 1 pigment { pigment_pattern { P scale 2 } color_map { [0 rgb 0] [1 rgb 1] } } }\n"
                       "sphere { 0, 1 texture { pigment_pattern { P } texture_map { [0 pigment { rgb 0 }] "
                       "[1 pigment { rgb 1 }] } } }", "t.pov")
    pigment = scene.objects[0].texture.pigment
    assert pigment.pattern == "pigment_pattern"
    c = parse_declarations("#declare P = pigment { gradient x color_map { [0 rgbt <0.2, 0.9, 0.1, 0.5>] "
                           "[1 rgb <1, 0.4, 0.6>] } }")["P"].colors(POINTS / 2)
    values, _ = pigment.values_and_point(POINTS)
    assert np.allclose(values, c[:, :3] @ [0.297, 0.589, 0.114])
    assert scene.objects[1].texture.pattern.pattern == "pigment_pattern"


def function_pattern(body, prelude=""):
    scene = parse_text(f"{prelude}\nsphere {{ 0, 1 pigment {{ function {{ {body} }} }} }}", "t.pov")
    pigment = scene.objects[0].texture.pigment
    assert isinstance(pigment, PatternPigment) and pigment.pattern == "function"
    return pigment


def test_function_pattern_values_wrap_above_one_as_povray():
    """POV-Ray keeps a value up to 1 as it is and only the fraction of a larger one; negatives
    wrap into [0, 1) with every pattern's frequency handling."""
    pigment = function_pattern("x")
    xs = np.array([0.0, 0.25, 1.0, 1.75, 2.5, -0.25])
    values, _ = pigment.pattern_values(np.stack([xs, 0 * xs, 0 * xs], axis=1))
    assert np.allclose(values, [0.0, 0.25, 1.0, 0.75, 0.5, 0.75])


def test_function_pattern_through_its_colour_map():
    scene = parse_text("#declare K = function { y }\n"
                       "sphere { 0, 1 pigment { function { K(x, y, z) } color_map { [0 rgb 0] [1 rgb <1, 0.5, 0>] } } }",
                       "t.pov")
    colors = scene.objects[0].texture.pigment.colors(np.array([[0.0, 0.4, 0.0], [0.0, 0.8, 0.0]]))
    assert np.allclose(colors[:, :3], [[0.4, 0.2, 0.0], [0.8, 0.4, 0.0]])


def test_function_pattern_of_a_pigment_member_is_the_channel():
    pigment = function_pattern("F(x, y, z).green", PIGMENT)
    values, _ = pigment.values_and_point(POINTS)
    want = parse_declarations(PIGMENT)["P"].colors(POINTS)[:, 1]
    assert np.allclose(values, want)


def test_function_pattern_in_texture_maps_and_pigment_maps():
    scene = parse_text(
        "sphere { 0, 1 texture { function { x } texture_map { [0 pigment { rgb 0 }] [1 pigment { rgb 1 }] } } }\n"
        "sphere { 0, 1 pigment { bozo pigment_map { [0 function { y } color_map { [0 rgb 0] [1 rgb 1] }] [1 rgb 1] } } }",
        "t.pov")
    assert scene.objects[0].texture.pattern.pattern == "function"
    inner = scene.objects[1].texture.pigment.color_map.pigments[0]
    assert inner.pattern == "function"


def test_average_entries_may_leave_out_their_weight():
    """The woods scenes' Correct_Pigment_Gamma: [function {...} color_map {...}] weighs 1."""
    scene = parse_text("sphere { 0, 1 pigment { average pigment_map {\n"
                       "  [function { x } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }]\n"
                       "  [2 function { y } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }] } } }", "t.pov")
    pigment = scene.objects[0].texture.pigment
    assert isinstance(pigment, AveragePigment) and list(pigment.pigment_map.values) == [1.0, 2.0]
    c = pigment.colors(np.array([[0.5, 0.25, 0.0]]))[0]
    assert np.allclose(c[:3], [1.5 / 3, 0.75 * 2 / 3, 0.0])


@pytest.mark.parametrize("src, expected", [
    (PIGMENT + "#declare G = function { F(x, y, z).foo }",
     "t.pov:3:36: '.foo' is not a member of a colour: use .x, .y, .z, .t, .u, .v, .red, .green, .blue, "
     ".filter, .transmit, .gray, .grey, .hf"),
    (PIGMENT + "#declare G = function { F(x, y, z). }",
     "t.pov:3:37: expected a member name after '.' (x, red, gray ...)"),
    ("#declare V = <1, 2, 3>;\n#declare G = function { V.hf }",
     "t.pov:2:27: '.hf' is not a member of a vector or colour: use .x, .y, .z, .t, .u, .v, .red, .green, "
     ".blue, .filter, .transmit, .gray, .grey"),
    (PIGMENT + "#declare G = function { F(x, y, z) + 1 }",
     "t.pov:3:25: pigment function 'F' gives a colour: name the number wanted, as in F(x, y, z).red "
     "(.x, .y, .z, .t, .u, .v, .red, .green, .blue, .filter, .transmit, .gray, .grey, .hf)"),
    ("#declare K = function { x }\n#declare G = function { K(x, y, z).red }",
     "t.pov:2:36: function 'K' gives a float: it has no member '.red'"),
    (PIGMENT + "#declare G = function { F(x, y).red }",
     "t.pov:3:25: function 'F' takes 3 arguments but was given 2"),
    ("#declare F = function(a) { pigment { rgb 1 } }",
     "t.pov:1:14: a pigment function takes no parameter list (it is called with x, y, z)"),
    (PIGMENT + "isosurface { F }",
     "t.pov:3:14: pigment function 'F' gives a colour, not a float: use one number of it, "
     "as in function { F(x, y, z).gray }"),
    ("sphere { 0, 1 pigment { function(a, b) { a } } }",
     "t.pov:1:25: a function pattern needs a function of (x, y, z), but 'function' takes 2 parameters"),
    (PIGMENT + "#declare G = function { F(x, y, z).red }\n"
     "isosurface { G #ifdef (povc) robust #end }",
     "t.pov:4:14: an isosurface whose function evaluates a pigment or pattern cannot be robust "
     "(povc cannot bound or differentiate one)"),
    ('#include "functions.inc"\nisosurface { function { f_agate(x, y, z) - 0.5 } '
     '#ifdef (povc) normal_method "exact" #end }',
     't.pov:2:14: an isosurface whose function evaluates a pigment or pattern cannot be normal_method "exact" '
     "(povc cannot bound or differentiate one)"),
    ("#declare F = function(a) { pattern { bozo } }",
     "t.pov:1:14: a pattern function takes no parameter list (it is called with x, y, z)"),
    ("#declare F = function { pattern { rgb 1 } }",
     "t.pov:1:25: a pattern function needs a pattern (bozo, gradient x, ...)"),
    ("sphere { 0, 1 pigment { bozo pigment_map { [function { x }] [1 rgb 1] } } }",
     "t.pov:1:45: a pigment_map entry needs a value (only an average's may be left out)"),
])
def test_error_messages(src, expected):
    with pytest.raises(SceneError) as e:
        parse_text(src, "t.pov")
    assert str(e.value) == expected
