"""Smaller SDL features found by the distribution-scene coverage run.

Expected values and accepted/rejected forms were checked against POV-Ray
3.7.0.10 (#debug output, or whether it parses the scene).
"""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from sdl.loader import parse_declarations as declared


def reflection_of(finish_text):
    scene = parse_text(f"sphere {{ 0, 1 finish {{ {finish_text} }} }}")
    return tuple(scene.objects[0].texture.finish.reflection)


# ------------------------------------------------------------ object flags
def test_hollow_takes_an_optional_boolean():
    scene = parse_text("""
        sphere { 0, 1 hollow }
        sphere { 0, 1 hollow on translate x }
        sphere { 0, 1 hollow off }
        sphere { 0, 1 hollow (1 = 1) }
    """)
    assert len(scene.objects) == 4


@pytest.mark.parametrize("text", ["sphere { 0, 1 no_shadow on }", "sphere { 0, 1 inverse on }",
                                  "cylinder { 0, y, 1 open off }"])
def test_other_flags_take_no_boolean(text):
    with pytest.raises(SceneError):         # POV-Ray: "No matching } in ..., 'on' found instead"
        parse_text(text)


# ------------------------------------------------------------- reflection
def test_reflection_block_forms():
    assert reflection_of("reflection { 0.5 }") == (0.5, 0.5, 0.5)
    assert reflection_of("reflection { rgb <0.1, 0.2, 0.3> }") == (0.1, 0.2, 0.3)
    # min = max, and modifiers that then change nothing
    assert reflection_of("reflection { 0.3, 0.3 falloff 2 metallic 0 fresnel off exponent 1 }") \
        == (0.3, 0.3, 0.3)
    assert reflection_of("metallic reflection 0.25") == (0.25, 0.25, 0.25)


def test_variable_reflection_is_read():
    """Each form is checked in tests/test_finishes.py; the max is the colour facing away."""
    assert reflection_of("reflection { 0.1, 0.5 falloff 2 }") == (0.5, 0.5, 0.5)
    assert reflection_of("reflection { 0.5 fresnel on metallic exponent 0.5 }") == (0.5, 0.5, 0.5)


# ------------------------------------------------------------------ camera
def test_declared_camera():
    scene = parse_text("#declare C = camera { location <0, 1, -5> look_at 0 }\ncamera { C }")
    assert np.allclose(scene.camera.location, (0, 1, -5))


@pytest.mark.parametrize("text, kind", [
    ("camera { cylinder 1 location -z }", "cylinder 1"), ("camera { fisheye }", "fisheye"),
    ("camera { spherical }", "spherical"), ("camera { panoramic }", "panoramic"),
    ("camera { ultra_wide_angle }", "ultra_wide_angle"), ("camera { omnimax }", "omnimax"),
])
def test_other_camera_types(text, kind):
    assert parse_text(text, "t.pov").camera.kind == kind     # tests/test_cameras.py renders them


# -------------------------------------------------------- #default, textures
@pytest.mark.parametrize("text", ["#default { finish { reflection 0.25 } }",
                                  "default { finish { reflection 0.25 } }",      # POV-Ray accepts it
                                  "#default { texture { finish { reflection 0.25 } } }"])
def test_default(text):
    scene = parse_text(text + "\nsphere { 0, 1 }")
    assert tuple(scene.default_texture.finish.reflection) == (0.25, 0.25, 0.25)


def test_lone_texture_statement_is_an_error():
    # POV-Ray: "Expected 'object or directive', texture found instead"
    with pytest.raises(SceneError, match="t.pov:1:1: expected an object"):
        parse_text("texture { pigment { rgb 1 } }", "t.pov")


@pytest.mark.parametrize("text", [
    "#declare T = texture { pigment { rgb 1 } }\ntexture { pigment { rgb 0 } }\nsphere { 0, 1 texture { T } }",
    "sphere { 0, 1 texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }",
])
def test_layered_textures_put_the_last_written_on_top(text):
    """texture { A } texture { B }: B is the top layer (POV-Ray links each new texture on top)."""
    layers = parse_text(text).objects[0].texture.layers
    assert [tuple(t.pigment.color[:3]) for t in layers] == [(0, 0, 0), (1, 1, 1)]


# ---------------------------------------------------------- '#' and tokens
def test_hash_before_a_non_directive_is_ignored():
    # language/image_size.pov ends its camera with '#}'; POV-Ray also accepts '#sphere'
    scene = parse_text("camera { location -z #}\n#sphere { 0, 1 }\nsphere { 0, 2 }")
    assert len(scene.objects) == 2
    with pytest.raises(SceneError, match="unknown directive '#foo'"):
        parse_text("#foo")


def test_deprecated_declarations():
    # glass_old.inc: #declare deprecated once "message" T_Glass1 = texture { ... }
    d = declared("""
        #declare deprecated once "old, use B" A = 1;
        #local deprecated "old" B = 2;
    """)
    assert (d["A"], d["B"]) == (1.0, 2.0)


def test_comparisons_need_parentheses():
    # POV-Ray: outside parentheses '<' ends an expression, so two vectors
    # may follow each other without a comma ...
    scene = parse_text("box { <-1, -1, -1><1, 1, 1> }")
    lo, hi = scene.objects[0].bounds()
    assert np.allclose(lo, -1) and np.allclose(hi, 1)
    # ... and a comparison outside parentheses is an error
    for text in ("#declare A = 1 < 2;", "#declare A = 1 ? 2 : 3;", "#declare A = 1 & 0;"):
        with pytest.raises(SceneError):
            declared(text)
    d = declared("#declare A = (1 < 2 ? 5 : 6); #declare B = -(1 = 1); #declare C = 2 + !0;")
    assert (d["A"], d["B"], d["C"]) == (5.0, -1.0, 3.0)


# ------------------------------------------------------------ random streams
def test_seed_and_rand_match_povray():
    d = declared("""
        #declare S = seed(0);
        #declare A = rand(S); #declare B = rand(S); #declare C = rand(S);
        #declare T = seed(123);
        #declare D = rand(T);
        #declare U = seed(-5.7);
        #declare E = rand(U);
        #declare W = seed(574647);
        #declare F1 = rand(W); #declare F2 = rand(W);
        #declare Copy = W;              // the same stream: they share its state
        #declare G1 = rand(Copy); #declare G2 = rand(W);
    """)
    # POV-Ray 3.7 #debug str(..., 0, 10)
    expected = {"A": 0.0000028743, "B": 0.4665636845, "C": 0.2490702288, "D": 0.9047729822,
                "E": 0.8900528701, "F1": 0.2880360736, "F2": 0.7801350257, "G1": 0.0518494998,
                "G2": 0.6079467692, "W": 3.0}
    for name, value in expected.items():
        assert d[name] == pytest.approx(value, abs=1e-10), name


def test_rand_needs_a_stream():
    with pytest.raises(SceneError, match="rand\\(\\) needs a random stream"):
        declared("#declare X = rand(7);")


# --------------------------------------------------------------- extents
@pytest.mark.parametrize("obj, lo, hi", [              # POV-Ray's min_extent / max_extent
    ("sphere { <1, 2, 3>, 2 }", (-1, 0, 1), (3, 4, 5)),
    ("sphere { 0, 1 scale <2, 1, 1> rotate 45 * z }", (-2.1213, -2.1213, -1), (2.1213, 2.1213, 1)),
    ("box { <-1, 0, 0>, <1, 2, 3> translate x }", (0, 0, 0), (2, 2, 3)),
    ("plane { y, 0 }", (-1e10,) * 3, (1e10,) * 3),
    ("torus { 2, 0.5 }", (-2.5, -0.5, -2.5), (2.5, 0.5, 2.5)),
    ("union { sphere { 0, 1 } box { <2, 2, 2>, <3, 3, 3> } }", (-1, -1, -1), (3, 3, 3)),
    ("intersection { sphere { 0, 1 } box { <0, 0, 0>, <3, 3, 3> } }", (0, 0, 0), (1, 1, 1)),
    ("difference { sphere { 0, 1 } box { <0, 0, 0>, <3, 3, 3> } }", (-1, -1, -1), (1, 1, 1)),
    ("object { S translate 5 * x }", (4, -1, -1), (6, 1, 1)),
])
def test_min_and_max_extent(obj, lo, hi):
    # of a declared object: POV-Ray refuses one written inside the parentheses (tests/test_assigned_values.py)
    d = declared(f"#declare S = sphere {{ 0, 1 }}\n#declare O = {obj}\n#declare A = min_extent(O);\n"
                 f"#declare B = max_extent(O);")
    assert np.allclose(d["A"], lo, atol=1e-4) and np.allclose(d["B"], hi, atol=1e-4)


# ------------------------------------------------------------- constants
def test_animation_constants_of_a_still_image():
    # POV-Ray without animation options: all 0, clock_on 0
    d = declared("""#declare A = frame_number + initial_frame + final_frame + initial_clock
                    + final_clock + clock_delta + clock_on + clock;""")
    assert d["A"] == 0.0


def test_charset_is_accepted():
    scene = parse_text("global_settings { charset utf8 assumed_gamma 1 }\nsphere { 0, 1 }")
    assert len(scene.objects) == 1


# ------------------------------------------------------------ language odds and ends
def test_a_declared_colour_takes_channel_modifiers_without_the_color_keyword():
    # (in a #declare only after the color keyword: POV-Ray 3.5+ reads 'White transmit 0.5' there as an
    # expression followed by a stray keyword, tests/test_assigned_values.py)
    scene = parse_text("#declare White = rgb 1;\nsphere { 0, 1 pigment { White filter 0.25 } }\n"
                       "#declare C = color White transmit 0.5 red 0.2;\nsphere { 0, 1 pigment { C } }")
    assert list(scene.objects[0].texture.pigment.color) == [1, 1, 1, 0.25, 0]
    # a declared colour is held in single precision, as POV-Ray holds it (0.2 is 0.200000003)
    assert list(scene.objects[1].texture.pigment.color) == pytest.approx([0.2, 1, 1, 0, 0.5], abs=1e-7)


def test_an_array_of_textures_holds_layered_ones():
    scene = parse_text("#declare L = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 0, 0, 0.5> } }\n"
                       "#declare A = array[2] { texture { pigment { rgb 0 } }, L }\n"
                       "sphere { 0, 1 texture { A[1] } }")
    assert type(scene.objects[0].texture).__name__ == "Layered"


def test_block_patterns_take_a_pigment_per_block():
    from tracer.patterns import Checker, PatternPigment
    from tracer.patterns.pigments import PigmentChecker
    kind = lambda body: type(parse_text(f"sphere {{ 0, 1 pigment {{ {body} }} }}").objects[0].texture.pigment)
    assert kind("checker pigment { rgb 1 } pigment { rgb 0 }") is Checker      # colours alone: the plain checker
    assert kind("checker pigment { rgb 1 } pigment { bozo }") is PigmentChecker
    assert kind("hexagon pigment { rgb 1 } pigment { bozo } pigment { rgb 0.5 }") is PatternPigment
    pigment = parse_text("sphere { 0, 1 pigment { checker pigment { rgb 1 } pigment { gradient x } } }"
                         ).objects[0].texture.pigment
    colors = pigment.colors(np.array([[0.5, 0.5, 0.5], [1.25, 0.5, 0.5]]))
    assert np.allclose(colors[0, :3], 1.0) and np.allclose(colors[1, :3], 0.25)   # the gradient at x = 1.25
    with pytest.raises(SceneError, match="at most 2 pigments"):
        parse_text("sphere { 0, 1 pigment { checker pigment { bozo } pigment { rgb 0 } pigment { rgb 1 } } }")


def test_an_interior_survives_a_normal_after_a_transform():
    """A normal given after a transform flattens the texture: the interior stays the object's."""
    scene = parse_text("plane { y, 10 interior { ior 1.1 caustics 1 } translate <5, 0, -10> normal { bumps 0.5 } }")
    interior = scene.objects[0].texture.interior
    assert interior is not None and interior.ior == 1.1 and interior.caustics == 45.0


def test_special_patterns_make_normals():
    normal = parse_text("sphere { 0, 1 normal { mandel 50 bump_size 0.5 } }").objects[0].texture.normal
    assert normal.kind == "mandel"
    with pytest.raises(SceneError, match="'aoi' pattern in a normal"):
        parse_text("sphere { 0, 1 normal { aoi } }")


def test_hf_gray_16_in_global_settings_is_ignored_with_povrays_warning(capfd):
    """POV-Ray 3.7 ignores hf_gray_16 as a global setting (grey output is +FNg) and says so."""
    scene = parse_text("global_settings { hf_gray_16 on assumed_gamma 2 }\nsphere { 0, 1 }", width=4, height=3)
    assert scene.settings.assumed_gamma == 2
    assert "1:19: warning: in POV-Ray 3.7 and later 'hf_gray_16' is an option" in capfd.readouterr().err
