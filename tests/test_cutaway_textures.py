"""cutaway_textures (tracer/cutaway_textures.py): which textures a cut face shows, worked out by hand
on small CSG trees (POV-Ray 3.7's Post_Process and Determine_Textures), and the project scene
(scenes/165_cutaway_textures.pov) against POV-Ray."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, parse_text
from tracer.cutaway_textures import CutawayTextures, bake
from tracer.node import walk

SCENES = Path(__file__).resolve().parent.parent / "scenes"
CAMERA = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 0, -5> rgb 1 }\n"
RED, BLUE, YELLOW = "pigment { rgb <1, 0, 0> }", "pigment { rgb <0, 0, 1> }", "pigment { rgb <1, 1, 0> }"


def baked(body):
    scene = parse_text(CAMERA + body, "t.pov", width=8, height=6)
    bake(scene.objects, scene.default_texture)
    return scene, [n for n in walk(scene.objects) if isinstance(n.texture, CutawayTextures)]


def shares(composite, world_points):
    """Each entry's weight and colour at world points (carried into the composite's space, the bare
    member's parent's: the outermost object's space is the world's here)."""
    w, _ = composite.point_for_entries(composite.frame_from_here.inverse_point(np.asarray(world_points, float)))
    colours = [tuple(t.pigment.color[:3]) for t in composite.entries]
    return w, colours


def test_a_differences_cut_face_shows_its_first_member_where_it_holds_the_point():
    scene, (bare,) = baked(f"difference {{ union {{ sphere {{ <-0.5, 0, 0>, 1 {RED} }} sphere {{ <0.5, 0, 0>, 1 {BLUE} }} }}"
                           f" box {{ <-2, -2, -2>, <2, 2, 0> }} cutaway_textures }}")
    w, colours = shares(bare.texture, [[-1.2, 0, 0], [0, 0, 0], [1.2, 0, 0], [0, 3, 0]])
    assert colours == [(1, 0, 0), (0, 0, 1)]
    # the first member is a union: the textures of its members holding the point, averaged
    np.testing.assert_allclose(w, [[1, 0], [0.5, 0.5], [0, 1], [0, 0]])


def test_an_intersections_cut_face_averages_every_textured_member_holding_it():
    scene, (bare,) = baked(f"intersection {{ sphere {{ <-0.5, 0, 0>, 1 {RED} }} sphere {{ <0.5, 0, 0>, 1 {BLUE} }}"
                           f" cylinder {{ -2*z, 2*z, 0.3 }} cutaway_textures translate <10, 0, 0> }}")
    w, _ = shares(bare.texture, [[10.0, 0, 0], [10.0 + 1.2, 0, 0]])
    np.testing.assert_allclose(w, [[0.5, 0.5], [0, 1]])


def test_weights_are_shared_anew_at_each_level_that_is_not_a_difference():
    # the outer intersection finds three textures (two inside its union member): a third each
    scene, (bare,) = baked(f"intersection {{ union {{ sphere {{ 0, 1 {RED} }} sphere {{ 0, 1.1 {BLUE} }} }}"
                           f" sphere {{ 0, 1.2 {YELLOW} }} box {{ -0.5, 0.5 }} cutaway_textures }}")
    w, _ = shares(bare.texture, [[0, 0, 0]])
    np.testing.assert_allclose(w, [[1 / 3, 1 / 3, 1 / 3]])


def test_only_members_of_a_cutaway_intersection_go_without_the_default():
    # the first member's union is a union: its untextured sphere takes the default, as POV-Ray's does;
    # a subtracted union is inverted into an intersection, its members bare like the box
    scene, bare = baked(f"difference {{ union {{ sphere {{ 0, 1 {RED} }} sphere {{ 2*x, 0.5 }} }}"
                        " union { cone { x, 0.5, 2*x, 0 } cylinder { -x, x, 0.1 } } box { -2, <2, 2, 0> } cutaway_textures }")
    assert sorted(type(n).__name__ for n in bare) == ["Box", "Cone", "Cylinder"]
    # a textured parent: nothing is bare
    scene, bare = baked(f"difference {{ sphere {{ 0, 1 }} box {{ -2, <2, 2, 0> }} cutaway_textures {RED} }}")
    assert bare == []
    # no textured member at all: POV-Ray's object takes the default, and its members with it
    scene, bare = baked("difference { sphere { 0, 1 } box { -2, <2, 2, 0> } cutaway_textures }")
    assert bare == []


def test_an_interior_on_the_object_gives_it_no_texture_and_goes_to_the_bare_members():
    scene, (bare,) = baked(f"difference {{ sphere {{ 0, 1 {RED} }} box {{ -2, <2, 2, 0> }} cutaway_textures"
                           " interior { ior 1.3 } }")
    assert bare.texture.interior.ior == 1.3
    w, colours = shares(bare.texture, [[0, 0, 0]])
    assert colours == [(1, 0, 0)] and w.tolist() == [[1.0]]


def test_a_declared_member_placed_elsewhere_keeps_its_default():
    scene, (bare,) = baked(f"#declare B = box {{ -2, <2, 2, 0> }}\ndifference {{ sphere {{ 0, 1 {RED} }} object {{ B }}"
                           " cutaway_textures }\nobject { B translate 5*x }")
    plain = scene.objects[-1]
    assert all(n.texture is None for n in walk([plain]))
    assert bare is not plain and bare.texture.entries


def test_a_cut_face_shows_a_members_texture_never_its_interior_texture():
    """Determine_Textures takes a member's Texture: its interior_texture stays on its own surface."""
    scene, (bare,) = baked(f"difference {{ sphere {{ 0, 1 {RED} interior_texture {{ {BLUE} }} }}"
                           " box { -2, <2, 2, 0> } cutaway_textures }")
    w, colours = shares(bare.texture, [[0, -0.5, 0.5], [0, 3, 0]])
    assert colours == [(1, 0, 0)]
    np.testing.assert_allclose(w, [[1], [0]])
    sphere = next(n for n in walk(scene.objects) if n.interior_texture is not None)
    assert tuple(sphere.interior_texture.pigment.color[:3]) == (0, 0, 1)


@pytest.mark.parametrize("body", ["sphere { 0, 1 cutaway_textures }",
                                  "merge { sphere { 0, 1 } sphere { x, 1 } cutaway_textures }"])
def test_cutaway_textures_belongs_to_intersection_and_difference(body):
    with pytest.raises(SceneError, match="cutaway_textures can only be used with intersection and difference."):
        parse_text(CAMERA + body, "t.pov")


def test_the_cutaway_scene_matches_povray_at_160x120(render_both):
    reference, ours = render_both(SCENES / "165_cutaway_textures.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_interior_textures_in_a_cutaway_scene_match_povray_at_160x120(render_both):
    """scenes/177: a bowl's inside shows its interior_texture, its cut faces the member's texture."""
    reference, ours = render_both(SCENES / "177_cutaway_interior_texture.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_fog_on_cut_faces_matches_povray_at_160x120(render_both):
    """scenes/180: a camera in a cut tunnel is in no object; the cut faces are fogged over their distance."""
    reference, ours = render_both(SCENES / "180_fog_cut_faces.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
