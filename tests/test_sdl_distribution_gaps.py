"""Syntax POV-Ray's own scenes use that povc refused: each rule as POV-Ray 3.7's parser has it.

animations/float4 (a vector with a trailing comma), gamma/gamma_showcase (``image_height`` in a
function), radiosity/cornell (``light_source { Declared translate … }``), portfolio/o_shapesq
(``sturm`` on a declared quartic that is clipped and copied).  Values checked with #debug in POV-Ray 3.7.
"""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from sdl.loader import parse_declarations
from tracer.node import walk

CAMERA = "camera { location <0, 0, -5> look_at 0 }\n"


@pytest.mark.parametrize("text, expected", [
    ("<0.2, 0.1, 0.5,>", (0.2, 0.1, 0.5)),        # POV-Ray reads a comma after the 2nd-4th term
    ("<1, 2,>", (1.0, 2.0)),
    ("<1, 2, 3, 4,>", (1.0, 2.0, 3.0, 4.0)),
])
def test_a_vector_may_end_with_a_comma(text, expected):
    assert tuple(parse_declarations(f"#declare V = {text};")["V"]) == pytest.approx(expected)


def test_a_vector_still_needs_two_terms():
    with pytest.raises(SceneError):
        parse_declarations("#declare V = <1,>;")


def test_a_function_reads_the_render_size_and_frame_numbers():
    """POV-Ray's front end declares image_width, image_height, clock_delta … as float identifiers."""
    f = parse_declarations("#declare F = function { image_height * 1000 + image_width + clock_delta }\n"
                           "#declare V = F(0, 0, 0);", width=32, height=24)["V"]
    assert f == pytest.approx(24 * 1000 + 32)       # a still: clock_delta 0, as POV-Ray prints


def test_light_source_of_a_declared_light_takes_object_modifiers():
    lights = parse_text(CAMERA + "#declare L = light_source { <1, 2, 3> rgb <1, 0.5, 0> fade_power 2 }\n"
                        "light_source { L translate <10, 0, 0> }\n"
                        "light_source { L }", width=8, height=6).lights
    assert [tuple(light.location) for light in lights] == [(11.0, 2.0, 3.0), (1.0, 2.0, 3.0)]
    assert all(light.fade_power == 2 for light in lights)
    assert tuple(lights[0].color) == (1.0, 0.5, 0.0)


def test_light_source_of_another_object_is_refused_by_name():
    with pytest.raises(SceneError) as e:
        parse_text(CAMERA + "#declare S = sphere { 0, 1 }\nlight_source { S }", width=8, height=6)
    assert "light_source { S } needs a declared light_source, not an object" in str(e.value)
    assert "<string>:3:" in str(e.value)


def quartics(scene):
    return [[node for node in walk([obj]) if type(node).__name__ == "Quartic"][0] for obj in scene.objects]


def test_sturm_reaches_a_clipped_quartic_through_object_copies():
    """shapesq.inc's Helix is a quartic clipped_by, Helix_1 is object { Helix }: POV-Ray keeps the
    quartic's type under both, so sturm applies, to this copy only."""
    scene = parse_text(CAMERA + """
        #declare Helix = quartic { <0,0,0,0,0,0,0,0,0,0, 0,0,0,0,0,0,-0.1666,0,1,0,
                                    0,0,0,0,0,0,0,0.5,0,-1, 0,0,0,0,0>
                                   clipped_by { sphere { 0, 2 } } }
        #declare Helix_1 = object { Helix }
        object { Helix_1 sturm pigment { rgb 1 } }
        object { Helix_1 pigment { rgb 1 } }
        object { Helix sturm pigment { rgb 1 } }""", width=8, height=6)
    assert [q.sturm for q in quartics(scene)] == [True, False, True]


def test_sturm_on_a_clipped_sphere_is_still_refused():
    with pytest.raises(SceneError) as e:
        parse_text(CAMERA + "#declare S = sphere { 0, 1 clipped_by { plane { y, 0 } } }\n"
                   "object { S sturm }", width=8, height=6)
    assert "'sturm' applies only to poly" in str(e.value)
