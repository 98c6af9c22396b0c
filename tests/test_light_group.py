"""light_group (tracer/light_group.py, sdl/compiler/light_groups.py): which lights light which
objects, worked out by hand; the images against POV-Ray are scenes/94_light_group.pov (at
160x120 by test_scenes, at 320x240 here), 118_light_group_placements.pov, 119_light_group_photons.pov
and portfolio/c_colors.pov's frames."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, parse_text
from tracer import photons
from tracer.light_group import LightGroup, light_masks, media_shines
from tracer.prepared_scene import PreparedScene

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "94_light_group.pov"
CAMERA = "camera { location <0, 2, -6> look_at 0 }\nlight_source { <0, 10, -10> rgb 1 }\n"


def scene_of(body):
    return parse_text(CAMERA + body, width=8, height=6)


def test_the_groups_lights_are_not_the_scenes():
    scene = scene_of("light_group { light_source { <1, 2, 3> rgb <1, 0, 0> } sphere { 0, 1 pigment { rgb 1 } } }")
    (group,) = scene.objects
    assert isinstance(group, LightGroup) and not group.global_lights
    assert [tuple(l.location) for l in scene.lights] == [(0.0, 10.0, -10.0)]
    assert [tuple(l.location) for l in group.group_lights] == [(1.0, 2.0, 3.0)]


@pytest.mark.parametrize("mod, on", [("", False), ("global_lights", True), ("global_lights on", True),
                                     ("global_lights off", False), ("global_lights 0.4", False),
                                     ("global_lights 0.6", True)])
def test_global_lights(mod, on):
    (group,) = scene_of(f"light_group {{ sphere {{ 0, 1 }} {mod} }}").objects
    assert group.global_lights is on


def test_each_texture_sees_its_groups_lights_moved_with_the_group():
    scene = scene_of("""
        sphere { <3, 0, 0>, 1 pigment { rgb 1 } }
        light_group { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 pigment { rgb 1 } } translate <0, 5, 0> }
        light_group { light_source { <0, 0, 1> rgb 1 } box { -1, 1 pigment { rgb 1 } } rotate 90*y global_lights }""")
    ps = PreparedScene(scene)
    assert len(ps.lights) == 3
    assert np.allclose(ps.light_positions[1], (1, 5, 0)) and np.allclose(ps.light_positions[2], (1, 0, 0))
    sphere_out = scene.objects[0].texture_id
    sphere_in = scene.objects[1].children()[0].texture_id
    box_in = scene.objects[2].children()[0].texture_id
    assert ps.light_mask[sphere_out].tolist() == [True, False, False]
    assert ps.light_mask[sphere_in].tolist() == [False, True, False]
    assert ps.light_mask[box_in].tolist() == [True, False, True]
    assert ps.light_mask[0].tolist() == [True, False, False]      # the default texture: global lights
    assert ps.path_tables is None                                 # lights per texture: the numpy path


def test_a_member_without_a_texture_gets_its_own_default():
    """POV-Ray copies the default texture into it: its texture id is not the scene's default one."""
    scene = scene_of("light_group { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 } }\nsphere { <3, 0, 0>, 1 }")
    ps = PreparedScene(scene)
    member = scene.objects[0].children()[0]
    assert member.texture_id > 0 and ps.light_mask[member.texture_id].tolist() == [False, True]
    assert ps.light_mask[0].tolist() == [True, False]


def test_the_layers_of_a_layered_texture_see_the_groups_lights():
    scene = scene_of("light_group { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 texture { pigment { rgb 1 } }"
                     " texture { pigment { checker rgbt <0, 0, 1, 0> rgbt 1 } } } }")
    ps = PreparedScene(scene)
    assert ps.composites.owners
    for layer in ps.composites.owners:
        assert ps.light_mask[layer].tolist() == [False, True]


def test_an_interior_texture_sees_its_objects_lights():
    scene = scene_of("light_group { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 pigment { rgb 1 }"
                     " interior_texture { pigment { rgb <0, 1, 0> } } } }")
    ps = PreparedScene(scene)
    sphere = scene.objects[0].children()[0]
    inner = ps.inside_texture[sphere.texture_id]
    assert inner != sphere.texture_id and ps.light_mask[inner].tolist() == [False, True]


def test_nested_groups_light_their_members_with_the_innermost_lights():
    scene = scene_of("""light_group { light_source { <1, 0, 0> rgb 1 }
        light_group { light_source { <2, 0, 0> rgb 1 } sphere { 0, 1 pigment { rgb 1 } } }
        box { -1, 1 pigment { rgb 1 } } }""")
    ps = PreparedScene(scene)
    outer = scene.objects[0]
    inner_sphere = outer.children()[0].children()[0]
    box = outer.children()[1]
    lights = [tuple(p) for p in ps.light_positions]
    assert ps.light_mask[inner_sphere.texture_id].tolist() == [l == (2.0, 0.0, 0.0) for l in lights]
    assert ps.light_mask[box.texture_id].tolist() == [l == (1.0, 0.0, 0.0) for l in lights]


def test_a_union_of_lights_in_a_group_is_global():
    scene = scene_of("light_group { union { light_source { <5, 5, 5> rgb 1 } } sphere { 0, 1 } translate x }")
    assert sorted(tuple(l.location) for l in scene.lights) == [(0.0, 10.0, -10.0), (6.0, 5.0, 5.0)]


def test_media_take_the_lights_of_the_object_a_ray_ends_on():
    """POV-Ray's ComputeMediaLightInterval: the end object's group lights (and the global ones
    unless global_lights is off); a ray ending on nothing, the global lights alone."""
    scene = scene_of("""light_group { light_source { <1, 0, 0> rgb 1 } sphere { 0, 1 pigment { rgb 1 } } }
        light_group { light_source { <2, 0, 0> rgb 1 } box { -1, 1 pigment { rgb 1 } } global_lights on }
        sphere { <3, 0, 0>, 1 pigment { rgb 1 } }""")
    ps = PreparedScene(scene)
    sphere, box = (g.children()[0].texture_id for g in scene.objects[:2])
    plain = scene.objects[2].texture_id
    shines = media_shines(ps, [0, 1, 2], np.array([sphere, box, plain, -1]))
    assert shines.tolist() == [[False, True, False], [True, False, True], [True, False, False],
                               [True, False, False]]
    assert media_shines(ps, [2], np.array([-1, box])).tolist() == [[False], [True]]


def test_each_placement_of_a_declared_group_is_lit_by_its_own_lights():
    """A declared group placed twice (scenes/118_light_group_placements.pov against POV-Ray):
    the second placement is a copy, its sphere a texture id of its own lit by its own light."""
    scene = scene_of("""#declare G = light_group { light_source { <0, 2, 0> rgb 1 } sphere { 0, 1 pigment { rgb 1 } } }
        object { G }
        object { G translate <5, 0, 0> }""")
    ps = PreparedScene(scene)
    first, second = (o.target.children()[0].texture_id for o in scene.objects)
    assert first != second
    assert ps.light_mask[first].tolist() == [False, True, False]
    assert ps.light_mask[second].tolist() == [False, False, True]
    np.testing.assert_allclose([light.location for light in ps.lights[1:]], [[0, 2, 0], [5, 2, 0]])


def test_a_declared_object_in_two_groups_and_outside_is_lit_by_each_placements_lights():
    """The same declared object in two groups and once outside them (scenes/151 against POV-Ray,
    advanced/abyss's mines): each group's placement is a copy, with texture ids of its own."""
    scene = scene_of("""#declare M = sphere { 0, 1 pigment { rgb 1 } }
        light_group { object { M } light_source { <0, 2, 0> rgb 1 } }
        light_group { object { M translate x*3 } light_source { <3, 2, 0> rgb 1 } global_lights }
        object { M translate -x*3 }""")
    ps = PreparedScene(scene)
    first, second = (g.children()[0].target.texture_id for g in scene.objects[:2])
    plain = scene.objects[2].target.texture_id
    assert len({first, second, plain}) == 3
    assert ps.light_mask[first].tolist() == [False, True, False]
    assert ps.light_mask[second].tolist() == [True, False, True]
    assert ps.light_mask[plain].tolist() == [True, False, False]


@pytest.mark.parametrize("body, message", [
    ("light_group { light_source { 1, 1 looks_like { sphere { 0, 0.1 } } } sphere { 0, 1 } }",
     "a light_source with looks_like inside light_group is not supported yet"),
    ("#default { pigment { checker } }\nlight_group { light_source { 1, 1 } sphere { 0, 1 } }",
     "an object without a texture in a light_group, under a patterned #default texture, is not supported yet"),
])
def test_refusals_name_the_feature(body, message):
    with pytest.raises(SceneError) as e:
        parse_text(CAMERA + body, "t.pov", width=8, height=6)
    assert message in str(e.value) and str(e.value).startswith("t.pov:")


def test_a_texture_over_a_group_goes_to_its_objects_without_one():
    """POV-Ray's objects without a texture take their parent's: a placement's pigment, carried into
    the group's space; the declared group's other placements keep the default."""
    scene = scene_of("#declare G = light_group { light_source { 1, 1 } sphere { 0, 1 } box { 0, 1 pigment { rgb y } }"
                     " translate x }\nobject { G pigment { rgb x } translate 2*y }\nobject { G }\n"
                     "union { object { G scale 2 } pigment { rgb z } }")
    first, bare, nested = scene.objects

    def colours(placement):
        sphere, box = placement.target.children()
        return tuple(sphere.texture.pigment.color[:3]), tuple(box.texture.pigment.color[:3])
    default = tuple(scene.default_texture.pigment.color[:3])
    assert colours(first) == ((1, 0, 0), (0, 1, 0))
    assert colours(bare) == (default, (0, 1, 0))
    assert colours(nested.items[0]) == ((0, 0, 1), (0, 1, 0))
    ps = PreparedScene(scene)
    sphere = first.target.children()[0]
    assert ps.light_mask[sphere.texture_id].tolist() == [False, True, False, False]


def test_the_textured_group_scene_matches_povray_at_160x120(render_both):
    """scenes/167_light_group_textured.pov: a declared group given a pigment, a layered texture
    through a union, and bare."""
    reference, ours = render_both(SCENE.parent / "167_light_group_textured.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_light_group_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENE, 320, 240)
    m = difference_metrics(reference, ours)
    print("94_light_group at 320x240:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


def _photons_stored(body):
    """How many photons POV-Ray's rules store in the scene ``body`` (a glass sphere on a floor)."""
    scene = parse_text("camera { location <0, 2, -6> look_at 0 }\n"
                       "global_settings { photons { spacing 0.05 } }\n"
                       "plane { y, -1 pigment { rgb 1 } }\n" + body, width=8, height=6)
    ps = PreparedScene(scene)
    photons.prepare(ps)
    return 0 if ps.photon_map is None else len(ps.photon_map.point)


GLASS = "sphere { 0, 0.5 pigment { rgbf 0.9 } interior { ior 1.5 } photons { target refraction on } }"


def test_photons_come_from_the_global_lights_alone():
    """POV-Ray 3.7 shoots no photons from a group's lights (scenes/119_light_group_photons.pov
    against POV-Ray); a target in a group with global_lights gets the global lights' photons."""
    lamp = "light_source { <0, 5, -2> rgb 1 }\n"
    group_lamp = "light_source { <2, 5, 0> rgb 1 }"
    alone = _photons_stored(lamp + GLASS)
    assert alone > 0
    assert _photons_stored(lamp + f"light_group {{ {group_lamp} {GLASS} global_lights on }}") == alone
    assert _photons_stored(f"light_group {{ {group_lamp} {GLASS} global_lights on }}") == 0


def test_no_photons_at_a_plain_target_in_a_group_without_global_lights():
    """POV-Ray marks the plain objects under such a group (and the group), not a CSG object under it."""
    lamp = "light_source { <0, 5, -2> rgb 1 }\n"
    assert _photons_stored(lamp + f"light_group {{ light_source {{ <2, 5, 0> rgb 1 }} {GLASS} }}") == 0
    csg = GLASS.replace("sphere { 0, 0.5", "intersection { sphere { 0, 0.5 } sphere { 0.1, 0.5 }")
    assert _photons_stored(lamp + f"light_group {{ light_source {{ <2, 5, 0> rgb 1 }} {csg} }}") > 0
