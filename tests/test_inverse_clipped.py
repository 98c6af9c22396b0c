"""inverse on clipped objects, and the objects a camera ray starts in (tracer/clip.py inverted,
tracer/solids.py contains), as POV-Ray 3.7 has them; scenes/169_inverse_clipped_fog.pov against
POV-Ray (0% before: the camera was taken to be inside the clipped inverse union, and no fog)."""
from pathlib import Path

import numpy as np

from compare.metrics import difference_metrics
from sdl import parse_text
from tracer.clip import Clipped
from tracer.csg import Union
from tracer.parser_boxes import parser_box
from tracer.point_csg import inside as point_inside
from tracer.solids import contains

SCENES = Path(__file__).resolve().parent.parent / "scenes"
CAMERA = "camera { location <0, 0, -5> look_at 0 }\n"
BOXES = "box { <-1.5, -0.5, -0.5>, <0, 1, 0.5> } box { <-0.3, -0.8, -0.8>, <1.2, 0.6, 0.3> }"


def one(body):
    return parse_text(CAMERA + body, "t.pov", width=4, height=3).objects[0]


def test_inverse_turns_the_object_over_never_its_clips():
    # a union clipped member by member is clipped whole again once inverted, its members as written
    for body in (f"union {{ {BOXES} clipped_by {{ sphere {{ 0, 1.3 }} }} inverse }}",
                 f"union {{ {BOXES} inverse clipped_by {{ sphere {{ 0, 1.3 }} }} }}"):
        node = one(body)
        assert type(node) is Clipped and not node.inverse
        assert type(node.target) is Union and node.target.inverse
        assert [type(m).__name__ for m in node.target.items] == ["Box", "Box"]
    node = one("sphere { 0, 1 clipped_by { plane { z, 0.5 } } inverse }")
    assert isinstance(node, Clipped) and not node.inverse and node.target.inverse


def test_a_camera_is_inside_where_the_object_and_its_box_hold_it_its_own_clips_left_out():
    o, d = np.array([[0.0, 5.0, 3.0]]), np.array([[0.0, 0.0, 1.0]])
    cone = "quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, 0 clipped_by { "
    # y < 0 leaves the cone unbounded: the clip is not asked, the cone holds the point
    assert contains(one(cone + "plane { y, 0 } } }"), o, d).tolist() == [True]
    # a slab bounds it (the inverse plane as POV-Ray turns it over): the point is outside its box
    sliced = one(cone + "plane { y, 0 } plane { y, -1 inverse } } }")
    np.testing.assert_allclose(parser_box(sliced).min_max(), [[-1, -1, -1], [1, 0, 1]])   # POV-Ray's min_extent
    assert contains(sliced, o, d).tolist() == [False]
    # an inverse sphere's box is the sphere's: outside it, the camera is in no object
    inverse = one("sphere { 0, 1 inverse }")
    assert contains(inverse, np.array([[0.0, 0, -5], [0.9, 0.9, 0]]), np.tile(d, (2, 1))).tolist() == [False, True]


def test_the_inverse_clipped_scene_matches_povray_at_160x120(render_both):
    reference, ours = render_both(SCENES / "169_inverse_clipped_fog.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_a_declared_clipped_object_placed_holds_the_camera_by_its_shape_alone():
    """object { S } and object { S inverse }: the copy's own clips are left out, as written out."""
    declared = "#declare S = sphere { 0, 2 clipped_by { box { -3, <3, 3, 0.3> } } }\n"
    o, d = np.array([[0.5, 1.0, 1.2], [0.0, 0.0, -2.5]]), np.array([[0.0, 0.0, 1.0]] * 2)
    # the first point: inside the sphere, outside its clip; the second: outside the sphere's box
    placed = parse_text(CAMERA + declared + "object { S }\nobject { S inverse }", "t.pov", width=4, height=3).objects
    assert contains(placed[0], o, d).tolist() == [True, False]
    assert contains(placed[1], o, d).tolist() == [False, False]


def test_the_declared_inverse_clipped_scene_matches_povray_at_160x120(render_both):
    """scenes/178: the camera inside the sphere, outside its clip: fog reaches it (0% before)."""
    reference, ours = render_both(SCENES / "178_inverse_declared_clipped.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_object_declared_inverse_keeps_the_declared_objects_clips_as_they_are():
    """inside() of object { S inverse } as POV-Ray 3.7 prints it (#debug, 3.7.0.10): S written out with
    inverse, not the clipped whole turned over; the declared S itself unchanged."""
    scene = parse_text(CAMERA + "#declare S = sphere { 0, 1 clipped_by { box { -2, <2, 2, 0.3> } } }\n"
                       "object { S inverse }\nobject { S }", "t.pov", width=4, height=3)
    inverse, plain = scene.objects
    points = np.array([[0, 0, 0.5], [0, 0, 2], [0, 2, 0], [0, 0, 0], [0, 0, -3]], float)
    assert point_inside(inverse, points).tolist() == [False, False, True, False, False]
    assert point_inside(plain, points).tolist() == [False, False, False, True, False]
