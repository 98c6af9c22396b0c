"""inf and NaN as POV-Ray's expressions carry them, and the scene model refusing them.

POV-Ray's ``1/0`` is +inf (with "Divide by zero."), ``mod(1, 0)`` C's invalid NaN (printed
``-nan``); #debug, str and vstr print them as C does.  A statement that hands one to the scene
(an object's parameter, a transform, a colour, a camera ...) is refused at its place
(sdl/finite_model.py): POV-Ray renders such scenes, povc never renders them wrongly.
"""
from __future__ import annotations

import math

import pytest

from compare.cli import main
from debug_output import povc_lines, povray_lines, write_scene
from sdl import values
from sdl.errors import SceneError
from sdl.finite_model import FiniteModel
from sdl.loader import load_scene, parse_text

# the #debug lines compared with POV-Ray's, each marked with "|"
ARITHMETIC = r'''
#version 3.7;
#macro P(S) #debug concat("|", S, "\n") #end
#macro F(X) P(str(X, 0, -1)) #end
#declare A = 1/0;
F(A) F(-1/0) F(0/0) F(exp(1000)) F(pow(0, -1)) F(val("inf")) F(val("nan")) F(val("-inf"))
F(mod(1, 0)) F(acosh(0.5)) F(A - A) F(A * 0) F(-val("nan")) F(cosh(1000)) F(sinh(-1000))
P(concat("[", str(A, 10, 2), "][", str(-A, -8, 3), "][", str(mod(1, 0), 6, 0), "]"))
P(vstr(3, <A, A, A>, ",", 0, -1)) P(vstr(3, <1, mod(1, 0), -A>, ",", 0, 1))
P(vstr(3, <1, 2, 3> / 0, " ", 0, 2))
#macro B(C) #if (C) P("true") #else P("false") #end #end
B((0/0 = 0/0)) B(val("nan")) B((val("nan") < 1)) B((val("nan") != 1)) B(!val("nan"))
B((val("nan") <= 1)) B((val("nan") >= 1)) B((A > 1e300)) B((A = A))
F(int(A)) F(floor(A)) F(abs(-A)) F(max(1, A)) F(sin(A)) F(min(-A, 0))
#macro M(X) F(X * 2) #end
M(1/0)
#declare Arr = array[2] {1/0, val("nan")};
F(Arr[0]) F(Arr[1])
#declare W = 0; #while (W < A & W < 3) #declare W = W + 1; #end
F(W)
#local L = <1, 0, 1> / <0, 0, 0>; P(vstr(3, L, ",", 0, 0))
#declare C = rgb 1 / 0; P(vstr(5, C, ",", 0, 0))
F(atanh(1)) F(atanh(-1)) F(atanh(2)) F(pow(-10, 401)) F(pow(10, 400)) F(pow(-8, 1/3)) F(sin(A)) F(tan(A))
F(cos(val("nan"))) F(acos(A)) F(sqrt(A)) F(ln(A)) F(exp(-A)) F(degrees(A)) F(mod(A, 2)) F(div(A, 2))
F(ceil(-A)) F(vlength(<A, 0, 0>)) F(atan2(A, A)) F(asinh(-A)) F(cosh(-1000)) F(A + val("nan"))
F(-(A - A)) F(select(val("nan"), 1, 2, 3)) F(max(val("nan"), 1)) F(min(1, val("nan"))) F(abs(A - A))
'''


def test_inf_and_nan_print_and_compare_as_in_povray(povray, tmp_path):
    scene = write_scene(tmp_path, "nonfinite.pov", ARITHMETIC)
    expected = povray_lines(povray, scene)
    assert len(expected) == 67
    assert povc_lines(scene) == expected


def test_division_by_zero_warns_at_the_divisor(capsys):
    parse_text("#declare A = 2 /\n 0;", "t.pov")
    assert "t.pov:2:2: warning: Divide by zero." in capsys.readouterr().err


@pytest.mark.parametrize("text, message", [
    ("#declare A = sqrt(-1);", "sqrt of negative number -1.000000"),
    ("#declare A = ln(0);", "ln of negative number 0.000000"),
    ("#declare A = log(-1);", "log of negative number -1.000000"),
])
def test_povrays_own_domain_errors_keep_its_wording(text, message):
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert e.value.message == message and (e.value.line, e.value.column) == (1, 14)


def test_c_spellings():
    assert values.format_f(values.C_INVALID, 6, 0) == "  -nan"
    assert values.format_f(math.inf, -8, 3) == "     inf"
    assert values.format_f(math.nan, 0, -1) == "nan"


# each statement puts inf or NaN into a different part of the model: (scene text, line and
# column of the refusal); column 1 is the statement's place (the model scan, sdl/finite_model.py),
# any other the value's (Compiler.num / vec3, which a model's constructor could otherwise replace)
INF = "#declare I = 1/0;\n#declare N = mod(1, 0);\n"
REFUSED = [
    ("sphere { 0, 1/0 }", 1, 13),
    ("sphere { <N, 0, 0>, 1 }", 1, 11),
    ("box { -1, <1, I, 1> }", 1, 12),
    ("cylinder { 0, y, N }", 1, 18),
    ("cone { 0, 1, y, I }", 1, 17),
    ("torus { I, 0.1 }", 1, 9),
    ("plane { y, N }", 1, 12),
    ("superellipsoid { <I, 1> }", 1, 1),
    ("sphere { 0, 1 translate <exp(1000), 0, 0> }", 1, 26),
    ("sphere { 0, 1 scale <1, 1, I> }", 1, 22),
    ("sphere { 0, 1 rotate <N, 0, 0> }", 1, 23),
    ("sphere { 0, 1 matrix <1,0,0, 0,1,0, 0,0,1, I,0,0> }", 1, 44),
    ("sphere { 0, 1 pigment { rgb mod(1, 0) } }", 1, 1),
    ("sphere { 0, 1 pigment { rgb <1, I, 0> } }", 1, 1),
    ("sphere { 0, 1 finish { phong I } }", 1, 1),
    ("sphere { 0, 1 finish { ambient N } }", 1, 1),
    ("sphere { 0, 1 normal { bumps I } }", 1, 30),
    ("sphere { 0, 1 pigment { granite scale N } }", 1, 39),
    ("camera { location <0, 0, I> look_at 0 }", 1, 20),
    ("camera { location <0, 0, -5> right <N, 0, 0> }", 1, 37),
    ("light_source { <I, 1, 1>, 1 }", 1, 17),
    ("light_source { 0, rgb N }", 1, 1),
    ("fog { distance I color rgb 1 }", 1, 1),
    ("background { rgb I }", 1, 1),
    ("sphere { 0, 1 hollow pigment { rgbt 1 } interior { media { absorption I } } }", 1, 1),
    ("isosurface { function { x * x + y * y + z * z - I } }", 1, 1),
    ("isosurface { function { x } accuracy N }", 1, 38),
    ("blob { threshold I sphere { 0, 1, 1 } }", 1, 18),
    ("global_settings { assumed_gamma I }", 1, 33),
    ("global_settings { ambient_light N }", 1, 1),
    ("union { sphere { 0, 1 } sphere { 0, I } }", 1, 37),
    ("#declare S = sphere { 0, I }\nobject { S }", 1, 26),
    ("#declare T = texture { pigment { rgb N } }\nsphere { 0, 1 texture { T } }", 2, 1),
    ("#declare Sp = spline { linear_spline 0, <0, 0, 0> 1, <I, 0, 0> }\nsphere { Sp(1), 1 }", 2, 10),
    ("#default { finish { diffuse I } }", 1, 1),
]


@pytest.mark.parametrize("body, line, column", REFUSED, ids=[r[0] for r in REFUSED])
def test_a_non_finite_value_in_the_model_is_refused_at_its_place(body, line, column):
    with pytest.raises(SceneError) as e:
        parse_text(INF + body + "\n", "t.pov")
    assert (e.value.line, e.value.column) == (line + 2, column), e.value
    assert "non-finite number" in e.value.message, e.value


def test_the_refusal_names_the_value_and_its_field():
    with pytest.raises(SceneError) as e:
        parse_text("sphere { 0, 1 finish { phong exp(1000) } }\nbackground { rgb mod(1, 0) }", "t.pov")
    assert "(inf in Sphere.texture.finish.phong)" in e.value.message, e.value
    with pytest.raises(SceneError) as e:
        parse_text("background { rgb mod(1, 0) }", "t.pov")
    assert "(-nan in background[1][" in e.value.message, e.value


def test_a_finite_scene_passes_and_is_scanned_once():
    check = FiniteModel()
    shared = [1.0, (2.0, 3.0)]
    assert check.finite({"a": shared, "b": [shared]})
    assert check.finite(shared)
    assert not check.finite([shared, [math.inf]])
    assert check.first_non_finite([shared, [math.inf]]) == (math.inf, "[1][0]")
    # large finite floats whose sum overflows are finite
    assert check.finite([1e308] * 10)


def test_the_scan_waits_for_the_first_inf_or_nan_a_parse_makes():
    check = FiniteModel()
    check.check_statement([math.inf], None)        # no value has been non-finite yet: not scanned
    values.binary("div", 1.0, 0.0)                 # the value types count the inf they make
    with pytest.raises(SceneError):
        check.check_statement([math.inf], None)


def test_a_declared_inf_used_much_later_is_refused():
    text = INF + "#declare K = I;\n" + "sphere { 0, 1 }\n" * 3 + "sphere { 0, 1 finish { phong K } }\n"
    with pytest.raises(SceneError) as e:
        parse_text(text, "t.pov")
    assert (e.value.line, e.value.column) == (7, 1) and "(inf in Sphere.texture.finish.phong)" in e.value.message


@pytest.mark.parametrize("body", ["sphere { 0, 1/0 }", "sphere { 0, 1 pigment { rgb mod(1, 0) } }"])
def test_the_cli_stops_with_exit_1_and_writes_nothing(tmp_path, capsys, body):
    scene = tmp_path / "refused.pov"
    scene.write_text("camera { location -5 look_at 0 }\nlight_source { 10, 1 }\n" + body + "\n")
    assert main(["render", str(scene), "+W16", "+H12", "-o", str(tmp_path / "out.png")]) == 1
    err = capsys.readouterr().err
    assert f"{scene}:3:" in err and "non-finite" in err and "Traceback" not in err
    assert not (tmp_path / "out.png").exists()


def test_warnings_in_a_loop_stand_at_their_token_each_round(capsys):
    # a #while's expressions run as programs after the first round (sdl/expression_programs.py)
    parse_text("#declare I = 0;\n#while (I < 3)\n  #declare X = 1 / (I - I) + acos(2 + I);\n"
               "  #declare I = I + 1;\n#end\n", "t.pov")
    err = capsys.readouterr().err.splitlines()
    assert err == ["t.pov:3:21: warning: Divide by zero.", "t.pov:3:30: warning: Domain error in acos."] * 3


# finite numbers whose product or length the model's own (numpy) arithmetic makes inf: no SDL value
# is ever non-finite, so only FiniteModel.watching's count of numpy's errors sends the scan there
MODEL_MADE = [
    ("sphere { 0, 1 scale 1e200 scale 1e200 }", "Sphere.transform.matrix[0, 0]"),
    ("cylinder { -1e200*x, 1e200*x, 1 }", "Cylinder.length"),
    ("cone { -1e200*x, 1, 1e200*x, 2 }", "Cone.length"),
    ("#declare T = transform { scale 1e200 scale 1e200 }\nsphere { 0, 1 transform { T } }", "Sphere.steps[0].matrix"),
]


@pytest.mark.parametrize("body, field", MODEL_MADE, ids=[r[0] for r in MODEL_MADE])
def test_an_inf_the_models_own_arithmetic_makes_is_refused(body, field):
    with pytest.raises(SceneError) as e:
        parse_text(body + "\n", "t.pov")
    assert e.value.line == body.count("\n") + 1 and e.value.column == 1, e.value
    assert f"(inf in {field}" in e.value.message, e.value


@pytest.mark.parametrize("scene", ["scenes/02_primitives.pov", "scenes/03_transforms.pov"])
def test_a_finite_scene_makes_no_numpy_error_so_is_not_scanned(scene):
    made = values.NON_FINITE.made
    load_scene(scene, width=8, height=8)
    assert values.NON_FINITE.made == made


# where POV-Ray converts a float with C's (int), NaN and inf are INT_MIN: its own verdicts, not Python's words
INT_CONVERSIONS = [
    ('#declare A = array[2] {1, 2}\n#declare B = A[val("nan")];', "array 'A': negative array subscript nan"),
    ('#declare A = array[2] {1, 2}\n#declare B = A[1/0];', "array 'A': negative array subscript inf"),
    ('light_source { 0, 1 area_light x, y, val("nan"), 2 }', "Area size must be greater than zero."),
    ('fog { distance 1 color rgb 1 fog_type val("nan") }', "a float fog_type must be finite, got nan"),
    ('fog { distance 1 color rgb 1 octaves val("nan") }', "a float octaves must be finite, got nan"),
    ('global_settings { radiosity { count val("nan") } }', "a float after count must be finite, got nan"),
]


@pytest.mark.parametrize("body, message", INT_CONVERSIONS, ids=[r[1] for r in INT_CONVERSIONS])
def test_a_non_finite_int_is_refused_in_povrays_terms(body, message):
    with pytest.raises(SceneError) as e:
        parse_text(body + "\n", "t.pov")
    assert e.value.message.startswith(message) and "convert" not in e.value.message, e.value


def test_dimension_size_of_a_nan_dimension_is_0_as_in_povray():
    scene = parse_text('#declare A = array[2] {1, 2}\n#declare D = dimension_size(A, val("nan"));\n'
                       'sphere { 0, 1 + D }\n', "t.pov")
    assert scene.objects[0].radius == 1.0


# finite numbers that plain Python float arithmetic in a model constructor turns into inf or NaN
# without a word (numpy's errors never fire): an extreme value (sdl.values.EXTREME) sends the scan there
PYTHON_MADE = [
    ("ovus { 1e200, 1 }", "Ovus.tube_x"),
    ("#declare R = 1e150 * 1e50;\novus { R, 1 }", "Ovus.tube_x"),
]


@pytest.mark.parametrize("body, field", PYTHON_MADE, ids=[r[0] for r in PYTHON_MADE])
def test_a_nan_plain_python_arithmetic_makes_in_a_constructor_is_refused(body, field):
    with pytest.raises(SceneError) as e:
        parse_text(body + "\n", "t.pov")
    assert e.value.line == body.count("\n") + 1 and f"in {field})" in e.value.message, e.value


def test_an_extreme_literal_of_a_file_read_again_still_sends_the_scan(tmp_path):
    """Files are lexed once per process: their extreme literals are counted at each read."""
    scene = tmp_path / "extreme.pov"
    scene.write_text("camera { location -5 look_at 0 }\novus { 1e200, 1 }\n")
    for _ in range(2):
        with pytest.raises(SceneError, match="Ovus.tube_x"):
            load_scene(str(scene), width=8, height=8)


def test_a_float_overflow_in_a_constructor_is_named_as_one():
    with pytest.raises(SceneError) as e:
        parse_text("lemon { 0, 1e200, y, 1, 1e201 }\n", "t.pov")
    assert "overflow a double" in e.value.message and "whole number" not in e.value.message
