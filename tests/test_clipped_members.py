"""A clipped object inside an intersection, difference or merge: its inside as POV-Ray's Inside tells
it (the object's and every clip's), not off its crossings, of which the clips dropped some
(``tracer/point_csg.py``; advanced/wineglass's merged glass, a stem on a clipped cone's apex)."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import parse_text
from tracer.point_csg import plane_inside

SCENES = Path(__file__).resolve().parent.parent / "scenes"

CAMERA = "camera { location <0, 0, -5> look_at 0 }\n"
CLIPPED = "object { sphere { 0, 2 } clipped_by { plane { z, 0 } } }"


@pytest.mark.parametrize("kind, crossings", [
    # the small sphere's back is outside the clipped half (z > 0): kept; its front inside: dropped
    ("merge", [3.0, 6.0]),
    # an intersection keeps the small sphere's front only, and the clipped sphere's front is outside it
    ("intersection", [4.0]),
    # a difference asks the subtracted member inverted, its clips as they are (POV-Ray's Inside_Object
    # of the inverted member): the first sphere's back face (z = 0.5) is beyond the clip, so it goes
    # (scenes/179 against POV-Ray: the whole box beyond a subtracted sphere's clip goes)
    ("difference", [2.5, 3.0]),
])
def test_a_clipped_members_inside_is_its_objects_and_its_clips(kind, crossings):
    body = {"merge": f"merge {{ sphere {{ 0, 1 }} {CLIPPED} }}",
            "intersection": f"intersection {{ sphere {{ 0, 1 }} {CLIPPED} }}",
            "difference": f"difference {{ sphere {{ <0, 0, -1>, 1.5 }} {CLIPPED} }}"}[kind]
    node = parse_text(CAMERA + body, width=4, height=3).objects[0]
    iv = node.intervals(np.array([[0.0, 0.0, -5.0]]), np.array([[0.0, 0.0, 1.0]]))
    t = iv.t[0][np.isfinite(iv.t[0])]
    np.testing.assert_allclose(t, crossings, atol=1e-9)


def test_a_point_on_a_plane_is_inside_it_and_its_inverse_as_povray_says():
    scene = parse_text(CAMERA + "plane { y, 1 } plane { y, 1 inverse }", width=4, height=3)
    on, above, below = [0.0, 1.0, 0.0], [0.0, 1.0 + 1e-9, 0.0], [0.0, 1.0 - 1e-9, 0.0]
    plane, inverse = scene.objects
    assert list(plane_inside(plane, np.array([on, above, below]))) == [True, False, True]
    assert list(plane_inside(inverse, np.array([on, above, below]))) == [True, True, False]


def test_a_face_on_a_clip_plane_is_inside_the_clipped_member_of_a_merge():
    """POV-Ray's Plane::Inside counts the plane itself in (within EPSILON): the box's top face, on the
    clipped sphere's cut, is removed; its bottom face, outside the cut, kept."""
    node = parse_text(CAMERA + "merge { box { <-1, -1, -1>, <1, 0, 1> }"
                      " object { sphere { 0, 2 } clipped_by { plane { -y, 0 } } } }", width=4, height=3).objects[0]
    iv = node.intervals(np.array([[0.5, 5.0, 0.25]]), np.array([[0.0, -1.0, 0.0]]))
    t = iv.t[0][np.isfinite(iv.t[0])]
    np.testing.assert_allclose(t, [5.0 - np.sqrt(4.0 - 0.3125), 6.0], atol=1e-9)


def test_the_subtracted_clipped_members_scene_matches_povray_at_160x120(render_both):
    """scenes/179: a subtracted clipped sphere takes the box beyond its clip away; CSG holding clipped
    members turned over member by member (95.3% before)."""
    reference, ours = render_both(SCENES / "179_clipped_members_subtracted.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
