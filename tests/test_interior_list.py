"""POV-Ray's list of the interiors a ray is in (tracer/interior_list.py) and its Inside test
(tracer/inside.py).  The image against POV-Ray is scenes/97_interior_list.pov (nested and
overlapping glass of different iors, the camera inside a glass sphere)."""
import math

import numpy as np
import pytest

from sdl import parse_text
from tracer import render
from tracer.inside import inside
from tracer.interior_list import AIR
from tracer.paths import supports
from tracer.prepared_scene import PreparedScene
from tracer.solids import contains

CAMERA = "camera { location <0, 0, -5> look_at 0 }\nlight_source { <0, 5, -5> rgb 1 }\n"
GLASS = "pigment { rgbf <1, 1, 1, 0.9> }"


def _prepared(body, camera=CAMERA):
    return PreparedScene(parse_text(camera + body, width=4, height=3))


def _owner(ps, k):
    """The owner of top-level object k's own texture."""
    return int(ps.interior_lists.texture_owner[ps.scene.objects[k].texture_id])


def _cross(lists, code, owner_tex):
    beyond, ratio, held = lists.crossing(np.array([code]), np.array([owner_tex]))
    return int(beyond[0]), float(ratio[0]), bool(held[0])


TWO = (f"sphere {{ 0, 2 {GLASS} interior {{ ior 1.5 }} }}\n"
       f"sphere {{ <0.5, 0, 0>, 1 {GLASS} interior {{ ior 2.0 }} }}\n")


def test_nested_objects_count_as_outside_their_container():
    # (A (B B) A): entering B from A bends by A/B, leaving it by B/A, and the ray is back in A
    ps = _prepared(TWO)
    lists = ps.interior_lists
    a, b = (ps.scene.objects[k].texture_id for k in range(2))
    in_a, ratio, held = _cross(lists, AIR, a)
    assert ratio == pytest.approx(1 / 1.5) and not held
    in_ab, ratio, held = _cross(lists, in_a, b)
    assert ratio == pytest.approx(1.5 / 2.0) and not held
    assert lists.lists[in_ab] == (_owner(ps, 0), _owner(ps, 1))
    back, ratio, held = _cross(lists, in_ab, b)
    assert back == in_a and ratio == pytest.approx(2.0 / 1.5) and held
    out, ratio, held = _cross(lists, back, a)
    assert out == AIR and ratio == pytest.approx(1.5) and held


def test_leaving_an_overlap_does_not_bend():
    # (A (B A) B): leaving A inside B counts as having left A on entering B: no bending
    ps = _prepared(TWO)
    lists = ps.interior_lists
    a, b = (ps.scene.objects[k].texture_id for k in range(2))
    in_ab = _cross(lists, _cross(lists, AIR, a)[0], b)[0]
    in_b, ratio, held = _cross(lists, in_ab, a)
    assert ratio == 1.0 and held and lists.lists[in_b] == (_owner(ps, 1),)
    assert lists.innermost(np.array([in_b]))[0] == ps.table.interior[b]


def test_fresnel_ratio_follows_povray_including_its_quirk():
    # ComputeRelativeIOR: leaving the innermost of two interiors gives the innermost over itself
    ps = _prepared(TWO)
    lists = ps.interior_lists
    a, b = (ps.scene.objects[k].texture_id for k in range(2))
    in_a = _cross(lists, AIR, a)[0]
    in_ab = _cross(lists, in_a, b)[0]
    ratios = lists.reflection_ratio(np.array([AIR, in_a, in_a, in_ab]), np.array([a, a, b, b]))
    np.testing.assert_allclose(ratios, [1.5, 1 / 1.5, 2.0 / 1.5, 1.0])


def test_members_of_a_union_share_their_interior():
    # POV-Ray hands a CSG's interior to its members: meeting the second member from inside the
    # first leaves the union's interior
    ps = _prepared(f"union {{ sphere {{ 0, 1 }} sphere {{ <0.5, 0, 0>, 1 }} {GLASS} interior {{ ior 1.5 }} }}")
    lists = ps.interior_lists
    first, second = (m.texture_id for m in ps.scene.objects[0].items)
    in_union = _cross(lists, AIR, first)[0]
    assert _cross(lists, in_union, second)[0] == AIR


def test_camera_rays_start_in_the_objects_holding_the_camera():
    ps = _prepared(TWO, camera="camera { location <0.4, 0, 0> look_at <0, 0, 1> }\n")
    code = ps.interior_lists.starting(ps.scene, np.array([[0.4, 0, 0]]), np.array([[0, 0, 1.0]]))[0]
    assert ps.interior_lists.lists[code] == (_owner(ps, 0), _owner(ps, 1))
    assert not supports(ps)                         # the kernel keeps one medium per ray


def test_the_kernel_keeps_scenes_where_one_medium_per_ray_is_the_list():
    apart = (f"sphere {{ <-1.5, 0, 0>, 1 {GLASS} interior {{ ior 1.5 }} }}\n"
             f"sphere {{ <1.5, 0, 0>, 1 {GLASS} interior {{ ior 2.0 }} }}\n")
    assert supports(_prepared(apart)) == supports(_prepared("sphere { 0, 1 pigment { rgb 1 } }"))
    assert not supports(_prepared(TWO))


def test_a_camera_inside_a_glass_sphere_sees_out_as_a_ray_leaving_it():
    # the ray from <0, 0.5, 0> along +z leaves the sphere (ior 1.5) at 30 degrees to its normal, so
    # it bends away from the normal (48.6 degrees; entering would bend it to 19.5) and meets the
    # wall z = 3 at y = -0.218, where the wall's gradient shows (y + 5) / 10
    scene = parse_text("#version 3.7;\nglobal_settings { assumed_gamma 1 }\n"
                       "camera { location <0, 0.5, 0> look_at <0, 0.5, 1> }\n"
                       "plane { z, 3 pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } scale 10 "
                       "translate -5 * y } finish { ambient 1 diffuse 0 } }\n"
                       "sphere { 0, 1 pigment { rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 } "
                       "interior { ior 1.5 } }", width=1, height=1)
    out = math.radians(30) - math.asin(1.5 * math.sin(math.radians(30)))
    y = 0.5 + (3 - math.cos(math.radians(30))) * math.tan(out)
    image = render(scene, 1, 1, workers=1)[0]
    assert image[0, 0, 0] == pytest.approx((y + 5) / 10, abs=2e-3)


def test_a_clipped_objects_inside_is_its_own_and_its_clips():
    # a cone cut to a slab: the point outside the slab is not inside, whatever the ray (its
    # interval list keeps the cone's crossings inside the slab only)
    scene = parse_text(CAMERA + "quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0"
                       " clipped_by { plane { y, 0 } plane { y, -1 inverse } } }", width=4, height=3)
    cut = scene.objects[0]
    o = np.array([[0.0, 5.0, 3.0], [0.0, -0.5, 0.1], [0.0, -0.5, 3.0]])
    d = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])
    np.testing.assert_array_equal(inside(cut, o, d), [False, True, False])
    np.testing.assert_array_equal(contains(cut, o[:1], d[:1]), [False])


def test_a_csg_member_keeps_an_interior_of_its_own():
    # POV-Ray hands a union's interior only to the members without one
    ps = _prepared(f"union {{ sphere {{ 0, 1 interior {{ ior 2.0 }} }} sphere {{ <3, 0, 0>, 1 {GLASS} }} {GLASS}"
                   " interior { ior 1.5 } }")
    own, handed = (ps.table.textures[m.texture_id].interior.ior for m in ps.scene.objects[0].items)
    assert (own, handed) == (2.0, 1.5)


def test_shadow_rays_leave_what_they_hold_and_enter_the_rest():
    # trace.cpp's ComputeShadowMedia: no ratio, no innermost: a held interior is left wherever it is
    ps = _prepared(TWO)
    lists = ps.interior_lists
    a, b = (ps.scene.objects[k].texture_id for k in range(2))
    in_a, held = lists.shadow_crossing(np.array([AIR]), np.array([a]))
    in_ab, held_b = lists.shadow_crossing(in_a, np.array([b]))
    in_b, held_a = lists.shadow_crossing(in_ab, np.array([a]))
    assert not held[0] and not held_b[0] and held_a[0]
    assert lists.lists[int(in_b[0])] == (_owner(ps, 1),)

