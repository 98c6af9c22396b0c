"""Layered textures, texture maps and averages: how their layers and entries are composited.

The oracle is linearity: a surface's colour is a weighted sum of what its
layers (or a map's entries) give when lit alone, with the weights POV-Ray 3.7
gives them (tracer/layers.py).  Every scene here is opaque and without
highlights, so those sums are exact.
"""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import render
from tracer.layers import entries
from tracer.prepared_scene import PreparedScene

HEAD = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.5, -3> look_at <0, 0.2, 0> angle 40 }
light_source { <3, 5, -4> color rgb 1 }
plane { y, -1 pigment { rgb <0.6, 0.5, 0.4> } }
"""


def image(texture: str, extra: str = "") -> np.ndarray:
    scene = parse_text(HEAD + extra + f"sphere {{ 0, 1 {texture} }}", "t.pov")
    return render(scene, 40, 30, workers=1)[0]


RED = "texture { pigment { rgb <0.9, 0.1, 0.1> } finish { diffuse 0.7 } }"
BLUE = "texture { pigment { rgb <0.1, 0.2, 0.9> } finish { diffuse 0.4 ambient 0.3 } }"


def test_a_transmitting_top_layer_shows_the_one_below_lit_with_its_own_finish():
    """top rgbt <c, 0.25>: 0.75 of the top lit (its finish) + 0.25 of the bottom lit (its finish)."""
    top = "texture { pigment { rgbt <0.1, 0.2, 0.9, 0.25> } finish { diffuse 0.4 ambient 0.3 } }"
    got = image(RED + top)
    want = 0.75 * image(BLUE) + 0.25 * image(RED)
    assert np.allclose(got, want, atol=1e-9)
    assert not np.allclose(got, image(BLUE), atol=1e-3)


def test_filter_passes_the_lower_layer_through_the_top_colour():
    """top rgbf <c, f>: the bottom is seen multiplied by f * c, the top contributes (1 - f) of its light."""
    top = "texture { pigment { rgbf <0.1, 0.2, 0.9, 0.5> } finish { diffuse 0.4 ambient 0.3 } }"
    got = image(RED + top)
    sphere = image(RED) != image("texture { pigment { rgb 0 } finish { ambient 0 diffuse 0 } }")
    want = 0.5 * image(BLUE) + 0.5 * np.array([0.1, 0.2, 0.9]) * image(RED)
    assert np.allclose(got[sphere], want[sphere], atol=1e-9)


def test_an_opaque_top_layer_hides_the_layers_below():
    assert np.allclose(image(RED + BLUE), image(BLUE), atol=1e-9)


def test_a_declared_stack_keeps_its_order_and_object_layers_go_on_top():
    declared = image("texture { Stack }", f"#declare Stack = {RED} texture {{ pigment {{ rgbt <0, 0, 0, 1> }} }}\n")
    assert np.allclose(declared, image(RED), atol=1e-9)
    # a pigment after the layers changes the top one (here: makes it opaque blue)
    changed = image("texture { Stack } pigment { rgb <0.1, 0.2, 0.9> }",
                    f"#declare Stack = {RED} texture {{ pigment {{ rgbt 1 }} finish {{ diffuse 0.4 ambient 0.3 }} }}\n")
    assert np.allclose(changed, image(BLUE), atol=1e-9)


def test_shadows_through_a_layered_blocker_keep_the_product_of_the_layers_filters():
    """A layered shadow caster: the floor under it gets light * (t1) * (t2) (here 0.5 * 0.5)."""
    one = "texture { pigment { rgbt <1, 1, 1, 0.25> } }"
    two = "texture { pigment { rgbt <1, 1, 1, 0.5> } } texture { pigment { rgbt <1, 1, 1, 0.5> } }"
    caster = "sphere {{ <0, 1.8, -0.5>, 0.4 {} }}\n"
    assert np.allclose(image("", caster.format(two)), image("", caster.format(one)), atol=1e-12)


def test_texture_map_blends_whole_lit_textures():
    """gradient x, [0 RED] [1 BLUE]: at each point (1 - x) of RED lit plus x of BLUE lit."""
    mapped = image(f"texture {{ gradient x texture_map {{ [0 {RED[10:-2]}] [1 {BLUE[10:-2]}] }} }}")
    # the same blend as a pigment_map, where the two finishes agree, checks the weights
    red_only = image(RED)
    assert not np.allclose(mapped, red_only, atol=1e-3)
    same_finish = "finish { diffuse 0.7 }"
    by_texture = image(f"texture {{ gradient x texture_map {{ [0 pigment {{ rgb <0.9, 0.1, 0.1> }} {same_finish}] "
                       f"[1 pigment {{ rgb <0.1, 0.2, 0.9> }} {same_finish}] }} }}")
    by_pigment = image(f"texture {{ pigment {{ gradient x pigment_map {{ [0 rgb <0.9, 0.1, 0.1>] "
                       f"[1 rgb <0.1, 0.2, 0.9>] }} }} {same_finish} }}")
    assert np.allclose(by_texture, by_pigment, atol=1e-12)


def test_average_weights_its_textures():
    got = image(f"texture {{ average texture_map {{ [1 {RED[10:-2]}] [3 {BLUE[10:-2]}] }} }}")
    assert np.allclose(got, 0.25 * image(RED) + 0.75 * image(BLUE), atol=1e-12)


def test_average_pigment_weights_its_pigments():
    got = image("pigment { average pigment_map { [1 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }")
    assert np.allclose(got, image("pigment { rgb <0.5, 0, 0.5> }"), atol=1e-12)


@pytest.mark.parametrize("text, message", [
    ("sphere { 0, 1 texture { gradient x texture_map { [0 pigment { rgb 1 }] } } "
     "texture { pigment { rgb 0 } } }", r"t.pov:1:\d+: cannot layer over a patterned texture"),
    ("sphere { 0, 1 texture { pigment { rgb 0 } } texture { gradient x texture_map { [0 pigment { rgb 1 }] } } }",
     r"t.pov:1:\d+: cannot layer a patterned texture \(texture_map, average\) over another"),
    ("sphere { 0, 1 texture { gradient x texture_map { [0 pigment { rgb 1 }] } } pigment { rgb 0 } }",
     r"t.pov:1:\d+: cannot layer over a patterned texture .*: a pigment"),
    ("#default { texture { gradient x texture_map { [0 pigment { rgb 1 }] } } }\nsphere { 0, 1 }",
     "t.pov:1:22: the default texture cannot be layered or patterned"),
    ("sphere { 0, 1 texture { gradient x color_map { [0 rgb 1] } } }", "t.pov:1:25: a patterned texture needs one texture_map"),
])
def test_what_povray_refuses_is_refused_where_it_is_written(text, message):
    with pytest.raises(SceneError, match=message):
        parse_text(text, "t.pov")


def test_an_average_weight_left_out_is_one_and_a_checker_texture_alternates_its_two():
    given = image(f"texture {{ average texture_map {{ [1 {RED[10:-2]}] [1 {BLUE[10:-2]}] }} }}")
    assert np.allclose(image(f"texture {{ average texture_map {{ [{RED[10:-2]}] [{BLUE[10:-2]}] }} }}"), given)
    checker = image(f"texture {{ checker {RED} {BLUE} scale 0.5 }}")
    red, blue = image(RED), image(BLUE)
    either = np.isclose(checker, red, atol=1e-9).all(axis=2) | np.isclose(checker, blue, atol=1e-9).all(axis=2)
    assert either.all() and not np.allclose(checker, red) and not np.allclose(checker, blue)


def test_filter_in_upper_layers_of_a_legacy_scene_is_refused():
    """POV-Ray 3.1 and older turned filter into transmit in upper layers: povc says so instead."""
    text = ("#version 3.1;\nsphere { 0, 1 texture { pigment { rgb 1 } } "
            "texture { pigment { rgbf <1, 0, 0, 0.5> } } }")
    with pytest.raises(SceneError, match="t.pov:2:.*#version 3.1"):
        parse_text(text, "t.pov")
    assert parse_text(text.replace("3.1", "3.5"), "t.pov").objects[0].texture.layers[0].pigment.color[3] == 0.5


def test_tiles_is_a_checker_texture_with_the_first_texture_in_the_ones():
    """texture { tiles { texture { A } tile2 texture { B } } }: POV-Ray's old checker texture, A where
    the checker is 1 (the cube at the origin's +x neighbour), B where it is 0."""
    scene = parse_text("camera { location <0, 0, -5> look_at 0 }\n"
                       "plane { -z, 0 texture { tiles { texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }"
                       " tile2 texture { pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 } } } scale 2 } }",
                       width=4, height=4)
    checker = parse_text("camera { location <0, 0, -5> look_at 0 }\n"
                         "plane { -z, 0 texture { checker texture { pigment { rgb <0, 0, 1> } finish { ambient 1 diffuse 0 } }"
                         " texture { pigment { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } } scale 2 } }",
                         width=4, height=4)
    ours, _ = render(scene, 4, 4, workers=1)
    expected, _ = render(checker, 4, 4, workers=1)
    np.testing.assert_array_equal(ours, expected)
    assert ours[..., 0].max() > 0.9 and ours[..., 2].max() > 0.9       # both tiles seen


def test_entries_come_in_the_hits_order():
    """A map's entries and plain hits interleaved as the hits came (object_pattern's radiosity: the
    samples a hit files are seen by the hits after it, so a map's hits shaded first changed the cache)."""
    scene = parse_text(HEAD + f"sphere {{ 0, 1 texture {{ gradient x texture_map {{ [0 {RED[10:-2]}] "
                              f"[1 {BLUE[10:-2]}] }} }} }}\nsphere {{ 2*x, 1 {RED} }}", "t.pov")
    ps = PreparedScene(scene)
    mapped, plain = scene.objects[1].texture_id, scene.objects[2].texture_id
    tex = np.array([plain, mapped, plain, mapped, plain])
    points = np.array([[0.0, 0, 0], [0.3, 0, 0], [2, 0, 0], [0.6, 0, 0], [2, 0, 0]])
    e = entries(ps, tex, points)
    assert e.row.tolist() == [0, 1, 1, 2, 3, 3, 4]
    # each hit's entries as POV-Ray shades them: the one at or above the value (BLUE, x) first
    np.testing.assert_allclose(e.weight, [1, 0.3, 0.7, 1, 0.6, 0.4, 1])
    assert (e.owner == tex[e.row]).all()
