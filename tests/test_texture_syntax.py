"""Texture spellings POV-Ray 3.7 accepts that distribution scenes use: a colour expression with
channel modifiers (``Orange * 0.8 filter 0.6``), a comma between a checker texture's textures, and
the object pattern choosing between two textures (``texture { object { OBJ texture { A }, texture { B } } }``)."""
import pytest
import numpy as np

from sdl import SceneError, parse_text
from tracer.textures import is_composite

HEAD = '#version 3.7;\n#include "colors.inc"\n'
SCENE = HEAD + """global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at 0 angle 50 }
light_source { <-5, 8, -10> color rgb 1 }
#declare Blob = sphere { <0.3, 0.2, -1>, 0.8 }
#declare A = texture { pigment { rgb <1, 0.3, 0.2> } finish { phong 0.6 } }
#declare B = texture { pigment { rgb <0.2, 0.4, 1> } normal { bumps 0.5 scale 0.1 } }
box { -1, 1 texture { object { Blob texture { A }, texture { B } } } rotate <20, 30, 0> translate -1.3 * x }
box { -1, 1 texture { checker texture { A }, texture { B } scale 0.5 } rotate <20, -30, 0> translate 1.3 * x }
sphere { <0, 1.9, 0>, 0.4 pigment { Orange * 0.8 filter 0.6 } }
"""


def test_a_colour_expression_takes_channel_modifiers_after_it():
    scene = parse_text(HEAD + "sphere { 0, 1 pigment { Orange * 0.8 filter 0.6 } }\n"
                       "sphere { 0, 1 pigment { rgb <1, 0.5, 0.25> * 2 transmit 0.3 red 0.1 } }")
    np.testing.assert_allclose(scene.objects[0].texture.pigment.color, [0.8, 0.4, 0, 0.6, 0])
    np.testing.assert_allclose(scene.objects[1].texture.pigment.color, [0.1, 1, 0.5, 0, 0.3])


def test_object_texture_shows_the_second_texture_inside_the_object(render_both, tmp_path):
    path = tmp_path / "object_texture.pov"
    path.write_text(SCENE)
    reference, ours = render_both(path, 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
    # the left box shows both textures: red outside the blob, blue inside it
    left = ours[:, :70].reshape(-1, 3).astype(int)
    assert np.sum(left[:, 2] > left[:, 0] + 40) > 200 and np.sum(left[:, 0] > left[:, 2] + 40) > 200


@pytest.mark.parametrize("entry", [
    "[0.5 checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } scale 0.2]",
    "[0.5 uv_mapping checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } }]",
    "[0.5 tiles { texture { pigment { rgb 1 } } tile2 texture { pigment { rgb 0 } } }]",
    "[0.5 object { sphere { 0, 0.5 } texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }]",
])
def test_a_texture_map_entry_takes_every_body_texture_takes(entry):
    """POV-Ray parses an entry with Parse_Texture (scenes/128_texture_map_bodies.pov against POV-Ray)."""
    scene = parse_text("sphere { 0, 1 texture { gradient x texture_map { [0 pigment { rgb 0.5 }] " + entry + " } } }")
    assert is_composite(scene.objects[0].texture.textures[1])


def test_a_checker_texture_refuses_a_map_at_its_place():
    with pytest.raises(SceneError, match=r"t.pov:1:\d+: a checker texture takes only transforms, warps and pattern modifiers") as e:
        parse_text("sphere { 0, 1 texture { checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } "
                   "color_map { [0 rgb 0] [1 rgb 1] } } }", "t.pov")
    assert ":1:106:" in str(e.value)        # (the map's first entry)
