"""interior_texture: which texture a hit shows, by the side its surface is seen from (the image
against POV-Ray is scenes/81_interior_texture.pov; textures/interior_texture.pov matches too)."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import render
from tracer.paths import supports
from tracer.prepared_scene import PreparedScene

CAMERA = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 0, -5> rgb 1 }\n"


def test_the_inside_of_a_cut_open_sphere_shows_the_interior_texture():
    # the camera looks into a sphere whose front is clipped away: the centre pixel sees its back
    # wall from inside (red), the rim its outside (green)
    scene = parse_text(CAMERA + "sphere { 0, 1 pigment { rgb <0, 1, 0> } finish { ambient 1 diffuse 0 }"
                       " interior_texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }"
                       " clipped_by { plane { -z, 0 } } }", width=9, height=9)
    image, _ = render(scene, 9, 9, workers=1)
    assert image[4, 4, 0] > 0.9 and image[4, 4, 1] < 0.1
    assert not supports(PreparedScene(scene))      # the numpy path chooses by side


def test_members_with_textures_of_their_own_take_the_unions_interior_texture():
    scene = parse_text(CAMERA + "union { sphere { 0, 1 pigment { rgb 1 } } pigment { rgb 0.5 }"
                       " interior_texture { pigment { rgb <1, 0, 0> } } }", width=4, height=3)
    ps = PreparedScene(scene)
    sphere = scene.objects[0].items[0]
    inner = ps.inside_texture[sphere.texture_id]
    assert inner != sphere.texture_id
    np.testing.assert_allclose(ps.table.textures[inner].pigment.color[:3], [1, 0, 0])


@pytest.mark.parametrize("body, message", [
    ("sphere { 0, 1 interior_texture { pigment { rgb 1 } } }", "without a texture of its own"),
    ("#declare L = texture { pigment { rgb 1 } } texture { pigment { rgbt 0.5 } }\n"
     "sphere { 0, 1 pigment { rgb 1 } interior_texture { L } }", "a layered or patterned interior_texture"),
])
def test_unsupported_interior_textures_are_refused_by_name(body, message):
    with pytest.raises(SceneError, match=message):
        parse_text(CAMERA + body, width=4, height=3)
