"""Light sources inside unions and other CSG (POV-Ray's light_source as a CSG member): where each
light ends up, worked out by hand; the image against POV-Ray is scenes/79_lights_in_unions.pov."""
import numpy as np
import pytest

from sdl import SceneError, parse_text

CAMERA = "camera { location <0, 0, -5> look_at 0 }\n"


def lights_of(body):
    return parse_text(CAMERA + body, width=8, height=6).lights


def test_a_union_of_lights_moves_them_together_and_ignores_its_pigment():
    lights = lights_of("union { light_source { <1, 0, 0> rgb 1 } light_source { <0, 2, 0> rgb 0.5 }"
                       " pigment { rgb 1 } rotate 90*z translate <0, 0, 3> }")
    places = sorted(tuple(np.round(l.location, 9)) for l in lights)
    assert places == [(-2.0, 0.0, 3.0), (0.0, 1.0, 3.0)]


def test_a_declared_object_carries_its_light_to_each_placement():
    lights = lights_of("#declare Lamp = union { sphere { 0, 0.1 } light_source { <0, 1, 0> rgb 1 } }\n"
                       "object { Lamp translate 2*x }\nobject { Lamp scale 2 translate -3*x }\n"
                       "union { object { Lamp } rotate 180*x }\n")
    places = sorted(tuple(np.round(l.location, 9)) for l in lights)
    assert places == [(-3.0, 2.0, 0.0), (0.0, -1.0, 0.0), (2.0, 1.0, 0.0)]


def test_a_declared_union_of_lights_is_placed_with_object():
    lights = lights_of("#declare Spots = union { light_source { <1, 0, 0> rgb 1 } light_source { <0, 0, 1> rgb 1 } }\n"
                       "object { Spots translate 10*y }\n")
    assert sorted(tuple(l.location) for l in lights) == [(0.0, 10.0, 1.0), (1.0, 10.0, 0.0)]


def test_a_light_in_an_intersection_leaves_its_shape_alone():
    scene = parse_text(CAMERA + "intersection { sphere { 0, 1 } box { -0.5, 0.5 } light_source { <0, 3, 0> rgb 1 } }",
                       width=8, height=6)
    assert [tuple(l.location) for l in scene.lights] == [(0.0, 3.0, 0.0)]
    assert len(scene.objects[0].items) == 2


def test_looks_like_inside_an_intersection_is_refused_by_name():
    with pytest.raises(SceneError, match="looks_like inside intersection"):
        lights_of("intersection { sphere { 0, 1 } box { -0.5, 0.5 }"
                  " light_source { <0, 3, 0> rgb 1 looks_like { sphere { 0, 0.1 } } } }")
