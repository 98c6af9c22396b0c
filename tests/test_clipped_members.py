"""A clipped object inside an intersection, difference or merge: its inside as POV-Ray's Inside tells
it (the object's and every clip's), not off its crossings, of which the clips dropped some
(``tracer/point_csg.py``; advanced/wineglass's merged glass, a stem on a clipped cone's apex)."""
import numpy as np
import pytest

from sdl import parse_text

CAMERA = "camera { location <0, 0, -5> look_at 0 }\n"
CLIPPED = "object { sphere { 0, 2 } clipped_by { plane { z, 0 } } }"


@pytest.mark.parametrize("kind, crossings", [
    # the small sphere's back is outside the clipped half (z > 0): kept; its front inside: dropped
    ("merge", [3.0, 6.0]),
    # an intersection keeps the small sphere's front only, and the clipped sphere's front is outside it
    ("intersection", [4.0]),
    # a difference: the first sphere's back face (z = 0.5) is outside the clipped half
    ("difference", [2.5, 3.0, 5.5]),
])
def test_a_clipped_members_inside_is_its_objects_and_its_clips(kind, crossings):
    body = {"merge": f"merge {{ sphere {{ 0, 1 }} {CLIPPED} }}",
            "intersection": f"intersection {{ sphere {{ 0, 1 }} {CLIPPED} }}",
            "difference": f"difference {{ sphere {{ <0, 0, -1>, 1.5 }} {CLIPPED} }}"}[kind]
    node = parse_text(CAMERA + body, width=4, height=3).objects[0]
    iv = node.intervals(np.array([[0.0, 0.0, -5.0]]), np.array([[0.0, 0.0, 1.0]]))
    t = iv.t[0][np.isfinite(iv.t[0])]
    np.testing.assert_allclose(t, crossings, atol=1e-9)
