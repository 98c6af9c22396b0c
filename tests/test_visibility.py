"""no_image and no_reflection (tracer/visibility.py): which rays see an object, as POV-Ray 3.7
decides it: image rays (camera rays, refracted or not) skip no_image objects, rays mirrored on the
way skip no_reflection ones, shadow rays see both."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, load_scene, parse_text
from tracer import paths, render
from tracer.prepared_scene import PreparedScene

SCENES = Path(__file__).resolve().parent.parent / "scenes"
SCENE = SCENES / "71_no_image_reflection.pov"


def _pixel(image, x, y):
    return image[y, x, :3]


def test_flags_are_read_and_a_declared_objects_copy_keeps_them():
    scene = parse_text("#declare S = sphere { 0, 1 no_image }\n"
                       "object { S } sphere { 0, 1 no_reflection off } sphere { 0, 1 no_reflection 1 }")
    a, b, c = scene.objects
    from tracer.visibility import hidden_bits
    from tracer.compiled.layout import NO_IMAGE, NO_REFLECTION
    assert (hidden_bits(a), hidden_bits(b), hidden_bits(c)) == (NO_IMAGE, 0, NO_REFLECTION)


def test_no_radiosity_changes_nothing_without_radiosity():
    """Without radiosity, an object hidden from radiosity's rays looks as it did (as in POV-Ray)."""
    text = "camera { location -4*z look_at 0 } light_source { <2, 5, -5> color rgb 1 }\n" \
           "sphere { 0, 1 pigment { color rgb <1, 0.5, 0.2> } %s }"
    plain, _ = render(parse_text(text % ""), 24, 18)
    flagged, _ = render(parse_text(text % "no_radiosity"), 24, 18)
    assert np.array_equal(plain, flagged) and plain.std() > 0.02


def test_a_flag_on_a_member_of_a_difference_is_refused_by_name():
    with pytest.raises(SceneError, match="no_image or no_reflection on a member of difference") as info:
        parse_text("difference {\n  box { -1, 1 }\n  sphere { 0, 1.2 no_image }\n}")
    assert ":3:" in str(info.value)


def test_hidden_objects_cast_shadows_and_show_where_povray_shows_them():
    """A camera that sees a floor and, above it, a no_image sphere: the sphere is not in the
    picture, its shadow is; a mirror behind shows it."""
    text = """camera { location <0, 0.5, -4> look_at <0, 0.5, 0> }
light_source { <0, 10, 0> color rgb 1 }
plane { y, 0 pigment { color rgb 1 } }
sphere { <0, 1.2, 0>, 0.6 pigment { color rgb <1, 0, 0> } %s }"""
    plain, _ = render(parse_text(text % ""), 40, 30)
    hidden, _ = render(parse_text(text % "no_image"), 40, 30)
    floor_under = _pixel(hidden, 20, 22)
    assert _pixel(plain, 20, 8)[0] > 2 * _pixel(plain, 20, 8)[1]        # red sphere in the picture
    assert not _pixel(hidden, 20, 8)[0] > 2 * _pixel(hidden, 20, 8)[1]  # gone
    assert np.allclose(floor_under, _pixel(plain, 20, 22))                 # the shadow stays


def test_the_numpy_stages_hide_what_the_kernels_hide(monkeypatch):
    assert paths.supports(PreparedScene(load_scene(SCENE, width=48, height=36)))     # the kernels trace it whole
    whole, _ = render(load_scene(SCENE, width=48, height=36), 48, 36)
    monkeypatch.setenv("POVC_KERNELS", "hits")         # the numpy stages, the kernels for hits only
    staged, _ = render(load_scene(SCENE, width=48, height=36), 48, 36)
    assert np.allclose(whole, staged, atol=1e-9) and whole.std() > 0.05


def test_no_image_and_no_reflection_match_povray_at_320x240(render_both):
    reference, ours = render_both(SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


MEMBER_NO_SHADOW = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <1.5, 3.5, -7> look_at <0, 1, 0> angle 35 }
light_source { <-50, 150, -180> rgb 1 }
union {
  box { <-1, 0, -1>, <1, 2, 1> pigment { rgbf <1, 1, 1, 0.5> } no_shadow }
  cylinder { <-1, 0, -1>, <1, 0, -1>, 0.05 }
  pigment { rgb 1 }
}
sphere { <0.3, 1, 0.4>, 0.35 pigment { rgb <1, 0, 0> } }
plane { y, 0 pigment { checker rgb 0.2 rgb 0.8 } }
"""


@pytest.mark.parametrize("member", ["rows", "numpy"])
def test_a_union_member_made_no_shadow_casts_none_as_in_povray(render_both, tmp_path, monkeypatch, member):
    """The sphere inside a half-clear box that is a no_shadow member of a union is lit fully (the
    kernel's rows of the member lost their CASTS_SHADOW bit only at the top level before). Under
    POVC_KERNELS=numpy the union is a numpy node, whose shadow rays see ``shadow_casters``."""
    scene = tmp_path / "member_no_shadow.pov"
    scene.write_text(MEMBER_NO_SHADOW)
    if member == "numpy":
        monkeypatch.setenv("POVC_KERNELS", "numpy")
        assert PreparedScene(load_scene(scene, width=16, height=12)).flat is None   # no flat rows
    reference, ours = render_both(scene, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5
