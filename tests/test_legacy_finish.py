"""The finish's old interior keywords (``finish { ior caustics refraction }``): moved to the object's
interior as POV-Ray 3.7 moves them (scenes/129_finish_ior.pov against POV-Ray)."""
import numpy as np
import pytest

from sdl import parse_text
from tracer import render

CAMERA = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 0, -5> rgb 1 }\n"


def _interior(body):
    return parse_text(CAMERA + body, width=4, height=3).objects[0].texture.interior


def test_a_finish_ior_and_caustics_go_to_the_interior_over_its_own(capsys):
    interior = _interior("sphere { 0, 1 pigment { rgbf 1 } finish { ior 1.4 caustics 0.5 } "
                         "interior { ior 2 caustics 1 dispersion 1.1 } }")
    # the caustics as written (an interior's own are kept 45 times), the dispersion dropped
    assert (interior.ior, interior.caustics, interior.dispersion, interior.refraction) == (1.4, 0.5, 1.0, 1.0)
    err = capsys.readouterr().err
    assert "Index of refraction value should be specified in 'interior{...}' statement." in err
    assert "Caustics value should be specified in 'interior{...}' statement." in err


@pytest.mark.parametrize("body, ior", [
    # a declared finish, and a layered texture's top layer (the last written)
    ("#declare F = finish { ior 1.3 }\nsphere { 0, 1 pigment { rgbf 1 } finish { F } }", 1.3),
    ("sphere { 0, 1 texture { pigment { rgbf 1 } finish { ior 1.2 } } texture { pigment { rgbt 1 } finish { ior 1.7 } } }", 1.7),
    ("sphere { 0, 1 texture { pigment { rgbf 1 } finish { ior 1.2 } } texture { pigment { rgbt 1 } } }", None),
])
def test_the_top_layers_finish_gives_the_ior(body, ior):
    interior = parse_text(CAMERA + body, width=4, height=3).objects[-1].texture.interior
    assert (interior is None or not interior.ior_given) if ior is None else interior.ior == ior


def test_a_patterned_textures_entries_keep_their_ior():
    scene = parse_text(CAMERA + "sphere { 0, 1 texture { gradient x texture_map { [0 pigment { rgbf 1 } finish { ior 1.5 }]"
                       " [1 pigment { rgbf 1 }] } } }", width=4, height=3)
    interior = scene.objects[0].texture.interior
    assert interior is None or not interior.ior_given


def test_refraction_dims_the_light_through_the_surface():
    """A clear pane before a white wall: the light through it dimmed twice (in and out)."""
    def seen(finish):
        scene = parse_text("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
                           "camera { orthographic location <0, 0, -5> look_at 0 }\n"
                           "plane { z, 2 pigment { rgb 1 } finish { ambient 1 diffuse 0 } }\n"
                           "box { <-9, -9, -0.5>, <9, 9, 0.5> pigment { rgbf 1 } finish { ambient 0 diffuse 0 " + finish
                           + " } }", width=3, height=3)
        return render(scene, 3, 3, workers=1)[0][1, 1, :3]
    np.testing.assert_allclose(seen("refraction 0.5"), 0.25 * seen(""), rtol=1e-6)


def test_an_interiors_refraction_counts_only_under_a_patterned_texture():
    plain = _interior("sphere { 0, 1 pigment { rgbf 1 } interior { refraction 0.3 } }")
    mapped = _interior("sphere { 0, 1 texture { gradient x texture_map { [0 pigment { rgbf 1 }] [1 pigment { rgbt 1 }] } }"
                       " interior { refraction 0.3 } }")
    assert (plain.refraction, mapped.refraction) == (1.0, 0.3)
