"""Backside illumination, ``finish { diffuse A, B }``: light from behind the surface diffused with B,
without highlights (tracer/backside.py), against POV-Ray; the SDL's rules for the second value."""
import numpy as np
import pytest

from sdl import parse_text
from tracer import render
from tracer.paths import supports
from tracer.prepared_scene import PreparedScene

SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.5, 0> angle 50 }
light_source { <0, 3, 8> color rgb 1 }
light_source { <-4, 5, -6> color rgb 0.4 }
plane { y, -1 pigment { rgb 0.7 } }
disc { <-1.1, 0.5, 0>, -z, 1 pigment { rgb <0.9, 0.5, 0.2> } finish { diffuse 0.6, BACK } }
disc { <1.1, 0.5, 0>, <0.3, 0, -1>, 1 pigment { rgb <0.3, 0.6, 0.9> } finish { diffuse albedo 0.5, 0.5 brilliance 2 phong 0.5 } }
disc { <0, 2.2, 1>, <0, -0.3, -1>, 0.5 pigment { rgb 1 } finish { diffuse 0.3, 0.6 } }
"""


def finish_of(text):
    return parse_text("#version 3.7;\nsphere { 0, 1 finish { " + text + " } }", "t.pov").objects[0].texture.finish


def test_the_second_diffuse_value_is_the_backside_one_and_a_later_diffuse_resets_it():
    assert finish_of("diffuse 0.6, 0.4").diffuse_back == 0.4
    assert finish_of("diffuse 0.6, 0.4 diffuse 0.5").diffuse_back == 0.0
    albedo = finish_of("diffuse albedo 0.6, 0.4 brilliance 3")
    assert albedo.diffuse == pytest.approx(1.2) and albedo.diffuse_back == pytest.approx(0.8)


def test_irid_tints_the_light_from_behind_as_povray_does(render_both, tmp_path):
    """POV-Ray's film takes the absolute cosines: the back's diffuse light is tinted as the front's."""
    path = tmp_path / "backside_irid.pov"
    path.write_text(SCENE.replace("BACK", "0.5 irid { 0.6 thickness 0.8 turbulence 0.3 }"))
    reference, ours = render_both(path, 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
    plain = parse_text(SCENE.replace("BACK", "0.5"), "b.pov", width=16, height=12)
    tinted = parse_text(SCENE.replace("BACK", "0.5 irid { 0.6 thickness 0.8 turbulence 0.3 }"), "b.pov", width=16,
                        height=12)
    # the left disc's middle: the film changes its colour
    assert np.abs(render(tinted, 16, 12, workers=1)[0][6, 4, :3] - render(plain, 16, 12, workers=1)[0][6, 4, :3]).max() > 0.02


def test_backside_light_reaches_a_disc_lit_from_behind_and_matches_povray(render_both, tmp_path):
    path = tmp_path / "backside.pov"
    path.write_text(SCENE.replace("BACK", "0.4"))
    reference, ours = render_both(path, 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
    scene = parse_text(SCENE.replace("BACK", "0.4"), "b.pov", width=16, height=12)
    assert not supports(PreparedScene(scene))        # the numpy path lights the back
    unlit = parse_text(SCENE.replace("BACK", "0"), "b.pov", width=16, height=12)
    lit_image, _ = render(scene, 16, 12, workers=1)
    unlit_image, _ = render(unlit, 16, 12, workers=1)
    # the left disc's middle: brighter by the light behind it
    assert lit_image[6, 4, :3].sum() > unlit_image[6, 4, :3].sum() + 0.2
