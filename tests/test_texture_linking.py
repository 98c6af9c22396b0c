"""How an object's texture { } joins the texture its pigment, finish or normal made (POV-Ray's
Link_Textures: on top, as a second layer)."""
from sdl import parse_text
from tracer.prepared_scene import PreparedScene

CAMERA = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\n"


def _prepared(body):
    return PreparedScene(parse_text(CAMERA + body, width=4, height=3))


def test_a_texture_after_a_pigment_goes_on_top_of_it():
    # POV-Ray links texture { } onto the texture a pigment made (glasschess's glass blocks:
    # pigment { rgbf 0.9 } texture { Glass }), as two texture { } blocks layer
    ps = _prepared("box { -1, 1 pigment { rgbf 0.9 } texture { pigment { rgbf <1, 1, 1, 1> } } }")
    layered = _prepared("box { -1, 1 texture { pigment { rgbf 0.9 } } texture { pigment { rgbf <1, 1, 1, 1> } } }")
    assert ps.composites.trees and len(ps.table.textures) == len(layered.table.textures)
