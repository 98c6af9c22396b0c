"""interior_texture: which texture a hit shows, by the side its surface is seen from (the image
against POV-Ray is scenes/81_interior_texture.pov; textures/interior_texture.pov matches too)."""
from pathlib import Path

import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import render
from tracer.paths import supports
from tracer.prepared_scene import PreparedScene
from tracer.textures import is_composite
from tracer.inverted_leaves import hit_keys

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
    ("sphere { 0, 1 interior_texture { pigment { rgb 1 } } }", "Interior texture requires an exterior texture."),
])
def test_unsupported_interior_textures_are_refused_by_name(body, message):
    with pytest.raises(SceneError, match=message):
        parse_text(CAMERA + body, width=4, height=3)


LAYERED_SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3.5, -7> look_at <0, 0.8, 0> angle 52 }
light_source { <-4, 9, -5> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }
plane { y, 0 pigment { checker rgb 0.85 rgb 0.55 } }
#declare Two = texture { pigment { rgb <0.2, 0.4, 0.9> } normal { bumps 0.6 scale 0.1 } }
               texture { pigment { gradient x color_map { [0.5 rgbt 1] [0.5 rgb <1, 0.9, 0.2>] } scale 0.3 } }
sphere { <-2.2, 1.1, 0>, 1.1
  texture { pigment { rgb <0.8, 0.8, 0.85> } finish { specular 0.4 } }
  interior_texture { Two }
  clipped_by { plane { y, 1.3 } }
}
sphere { <0.4, 1.1, 0.3>, 1.1
  texture { pigment { rgb <0.8, 0.8, 0.85> } }
  interior_texture { pigment { rgb <0.3, 0.8, 0.4> } }
  interior_texture { pigment { checker rgbt <1, 0.3, 0.2, 0> rgbt 1 scale 0.25 } finish { phong 0.6 } }
  clipped_by { plane { y, 1.4 } }
}
sphere { <2.6, 1.1, -0.6>, 1
  texture { pigment { rgb <0.9, 0.9, 0.3> } }
  interior_texture { spotted texture_map { [0.4 Two] [0.6 pigment { rgb <0.7, 0.2, 0.7> } finish { reflection 0.2 }] }
                     scale 0.3 }
  clipped_by { plane { -z, 0.3 } }
  rotate -30 * y
}
"""


def test_a_second_interior_texture_goes_on_top_of_the_first():
    scene = parse_text(CAMERA + "sphere { 0, 1 pigment { rgb 1 } interior_texture { pigment { rgb <1, 0, 0> } }"
                       " interior_texture { pigment { rgbt <0, 1, 0, 0.5> } } }", width=4, height=3)
    inner = scene.objects[0].interior_texture
    np.testing.assert_allclose([t.pigment.color[:3] for t in inner.layers], [[0, 1, 0], [1, 0, 0]])


def test_layered_and_patterned_interior_textures_match_povray(render_both, tmp_path):
    """A declared layered texture with a normal, two interior_textures layered, a texture_map inside."""
    path = tmp_path / "layered_inside.pov"
    path.write_text(LAYERED_SCENE)
    reference, ours = render_both(path, 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within


FLAT = "finish { ambient 1 diffuse 0 }"
OUTSIDE = "texture { pigment { rgb <0, 1, 0> } " + FLAT + " }"
INSIDE = "interior_texture { pigment { rgb <1, 0, 0> } " + FLAT + " }"


@pytest.mark.parametrize("body, inside_seen", [
    # the cut face a subtracted box leaves: POV-Ray turns the inverted box's normal over, the outside
    ("difference { sphere { 0, 1 } box { <-2, -2, -2>, <2, 2, -0.5> }", False),
    # a quadric's inversion turns its normal twice: the cavity it leaves in a box shows the inside
    ("difference { box { -1, 1 } quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -0.81 }"
     " box { <-2, -2, -2>, <2, 2, -0.5> }", True),
    # an inverse sphere in an intersection: its dent is seen from its (turned) outside
    ("intersection { box { -1, 1 } sphere { <0, 0, -1>, 0.8 inverse }", False),
])
def test_a_subtracted_or_inverse_shape_shows_the_texture_its_turned_normal_says(body, inside_seen):
    scene = parse_text(CAMERA + body + " " + OUTSIDE + " " + INSIDE + " }", width=9, height=9)
    image, _ = render(scene, 9, 9, workers=1)
    red, green = image[4, 4, 0], image[4, 4, 1]
    assert (red > 0.9 and green < 0.1) if inside_seen else (green > 0.9 and red < 0.1)


def test_the_shapes_whose_normal_is_turned_are_the_inverted_ones_povray_turns():
    scene = parse_text(CAMERA + "difference { sphere { 0, 1 } sphere { 0, 0.5 }"
                       " union { box { -1, 0 } torus { 1, 0.1 inverse } } quadric { <1, 1, 1>, 0, 0, -0.1 }"
                       " triangle { 0, x, y } plane { y, 0 inverse } pigment { rgb 1 }"
                       " interior_texture { pigment { rgb 0 } } }", width=4, height=3)
    outer, inner, union, quadric, triangle, plane = scene.objects[0].items
    box, torus = union.items
    ps = PreparedScene(scene)
    tid = scene.objects[0].texture_id
    keys = lambda *nodes: set(hit_keys([n.leaf_id for n in nodes], [tid] * len(nodes), len(ps.inside_texture)))
    assert set(ps.turned_leaves) == keys(inner, box)
    # (a plane subtracted when inverse is inside again; a torus inverted twice is not turned; a
    # quadric and a triangle never are)


def test_one_shape_placed_subtracted_and_not_is_told_apart_by_its_placements_textures():
    scene = parse_text(CAMERA + "#declare S = sphere { <0, 0, -1>, 0.6 }\n"
                       "difference { box { -1, 1 } object { S } pigment { rgb <1, 0, 0> }"
                       " interior_texture { pigment { rgb <0, 0, 1> } } }\n"
                       "object { S pigment { rgb <0, 1, 0> } translate <1.5, 0, -1> }", width=4, height=3)
    ps = PreparedScene(scene)
    assert len(ps.turned_leaves) == 1


@pytest.mark.parametrize("body", [
    "checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } scale 0.2",
    "uv_mapping checker texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } scale 0.2",
    "tiles { texture { pigment { rgb 1 } } tile2 texture { pigment { rgb 0 } } }",
    "object { sphere { 0, 0.5 } texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }",
    'material_map { png "matmap_index.png" texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }',
    'uv_mapping material_map { png "matmap_index.png" texture { pigment { rgb 1 } } texture { pigment { rgb 0 } } }',
])
def test_interior_texture_takes_every_body_texture_takes(body):
    """POV-Ray reads both with one rule (Parse_Texture): the inside is the patterned texture."""
    scenes = Path(__file__).resolve().parent.parent / "scenes"
    scene = parse_text(CAMERA + "sphere { 0, 1 pigment { rgb 0.5 } interior_texture { " + body + " } }",
                       str(scenes / "t.pov"), width=4, height=3)
    inner = scene.objects[0].interior_texture
    assert is_composite(inner)


def test_a_material_carries_an_interior_texture():
    scene = parse_text(CAMERA + "#declare M = material { texture { pigment { rgb 1 } }"
                       " interior_texture { pigment { rgb <1, 0, 0> } } }\nsphere { 0, 1 material { M } }",
                       width=4, height=3)
    np.testing.assert_allclose(scene.objects[0].interior_texture.pigment.color[:3], [1, 0, 0])


def test_a_declared_shape_placed_subtracted_and_plain_is_two_shapes():
    """A declared sphere with its own texture and interior_texture, subtracted once and placed plain
    once (POV-Ray's object { } copies it each time): each placement carries its own leaf id, turned
    over in the difference only, so each chooses its inside by its own normal."""
    scene = parse_text(CAMERA + f"#declare B = sphere {{ 0, 1 {OUTSIDE} {INSIDE} }}\n"
                       "difference { box { -1, 1 } object { B translate -z } }\nobject { B translate 3*x }",
                       width=4, height=3)
    ps = PreparedScene(scene)
    cut, plain = scene.objects[0].items[1].target, scene.objects[1].target
    assert cut is not plain and cut.leaf_id != plain.leaf_id
    keys = hit_keys([cut.leaf_id, plain.leaf_id], [cut.texture_id, plain.texture_id], len(ps.table.textures))
    assert np.isin(keys, ps.turned_leaves).tolist() == [True, False]


def test_the_twice_placed_scene_matches_povray_at_160x120(render_both):
    """scenes/168_interior_texture_placed_twice.pov."""
    reference, ours = render_both(Path(__file__).resolve().parent.parent / "scenes" /
                                  "168_interior_texture_placed_twice.pov", 160, 120)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
