"""A declaration that povc cannot build yet is an error only where it is used.

Include files (textures.inc, stones.inc, ...) declare far more than a scene
uses; an unused declaration must not stop the scene, and a used one must
say what is missing and where it was declared.
"""
import pytest

from sdl import SceneError, parse_text

SCENE = """#version 3.7;
#declare Fancy = union { sphere { 0, 1 } composite { sphere { 0, 1 } } }
#declare Layered = texture { pigment { rgb 1 } } texture { pigment { rgbt <1, 0, 0, 0.5> } }
#declare Plain = pigment { rgb <0.2, 0.4, 0.6> }
"""


def test_unused_unsupported_declarations_do_not_stop_the_scene():
    scene = parse_text(SCENE + "sphere { 0, 1 pigment { Plain } }", "t.pov")
    assert len(scene.objects) == 1


@pytest.mark.parametrize("use, expected", [
    ("object { Fancy }",
     "t.pov:5:10: 'composite' is a POV-Ray keyword povc does not support yet (in 'Fancy', declared at t.pov:2:42)"),
])
def test_using_one_reports_what_is_missing_and_where_it_was_declared(use, expected):
    with pytest.raises(SceneError) as e:
        parse_text(SCENE + use, "t.pov")
    assert str(e.value) == expected


def test_a_declared_layered_texture_is_used_as_one():
    scene = parse_text(SCENE + "sphere { 0, 1 texture { Layered } }", "t.pov")
    assert len(scene.objects[0].texture.layers) == 2


def test_textures_inc_loads_and_its_plain_textures_work():
    scene = parse_text('#version 3.7;\n#include "textures.inc"\nsphere { 0, 1 pigment { Jade } }', "t.pov")
    assert scene.objects[0].texture.pigment.pattern == "marble"


