"""A sphere of negative radius, drawn where POV-Ray 3.7 draws it (sdl/compiler/negative_radius.py).

POV-Ray intersects the sphere of radius |r| but turns its box inside out: alone or in a top-level
union it is never reached (nothing, no shadow); in an intersection or a difference it is drawn;
after a non-uniform scale or a matrix it is an ellipsoid with a proper box, drawn everywhere.
povc drew it everywhere (85% of pixels against POV-Ray in a difference), then refused it.
"""
from __future__ import annotations

import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, load_scene, parse_text
from tracer.shapes import Sphere

HEADER = ("#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
          "camera { location <0, 1.5, -5> look_at 0 angle 40 }\n"
          "light_source { <-5, 8, -6> rgb 1 }\n"
          "plane { y, -1 pigment { checker rgb 1 rgb <0.2, 0.3, 0.5> } }\n"
          "sphere { <1.6, -0.6, 0.5>, 0.4 pigment { rgb <0, 0, 1> } }\n")
RED = "pigment { rgb <1, 0, 0> }"

# (case, objects): each must render as POV-Ray renders it
CASES = [
    ("alone", f"sphere {{ 0, -1 {RED} }}"),
    ("moved, rotated and scaled uniformly", f"sphere {{ 0, -1 translate x rotate 30*y scale -1.2 {RED} }}"),
    ("in a union", f"union {{ sphere {{ 0, -1 }} box {{ <-1.8, -1, -0.3>, <-1.2, 0, 0.3> }} {RED} }}"),
    ("in an intersection", f"intersection {{ box {{ -0.8, 0.8 }} sphere {{ 0, -1 }} {RED} }}"),
    ("subtracted", f"difference {{ box {{ -0.8, 0.8 }} sphere {{ <0.5, 0.5, -0.5>, -0.6 }} {RED} }}"),
    ("first of a difference", f"difference {{ sphere {{ 0, -1 }} box {{ <0, 0, -2>, <2, 2, 0> }} {RED} }}"),
    ("clipped", f"sphere {{ 0, -1 clipped_by {{ box {{ -2, 2 }} }} {RED} }}"),
    ("in a subtracted union", f"difference {{ box {{ -0.8, 0.8 }} union {{ sphere {{ <0.5, 0.5, -0.5>, -0.6 }} "
                              f"box {{ -1, -0.5 }} }} {RED} }}"),
    ("scaled unevenly", f"sphere {{ 0, -1 scale <1, 1.001, 1> {RED} }}"),
    ("a declared one placed by a matrix and plainly",
     f"#declare S = sphere {{ 0, -0.7 {RED} }}\nobject {{ S matrix <1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0> }}\n"
     "object { S translate x*0.5 }"),
]


def _scene(tmp_path, name, objects):
    path = tmp_path / f"neg_{name.replace(' ', '_').replace(',', '')}.pov"
    path.write_text(HEADER + objects + "\n")
    return path


@pytest.mark.parametrize("case, objects", CASES, ids=[c for c, _ in CASES])
def test_a_negative_radius_renders_as_povray_renders_it(case, objects, render_both, tmp_path):
    reference, ours = render_both(_scene(tmp_path, case, objects), 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def _spheres(text, tmp_path):
    scene = load_scene(_scene(tmp_path, "count", text), width=8, height=6)
    return [n for n in scene.objects if isinstance(n, Sphere)]


def test_alone_it_is_left_out_and_in_csg_it_has_the_absolute_radius(tmp_path):
    assert len(_spheres("sphere { 0, -1 }", tmp_path)) == 1                     # the header's only
    assert len(_spheres("sphere { 0, -1 scale <1, 2, 1> }", tmp_path)) == 2
    scene = load_scene(_scene(tmp_path, "csg", "intersection { box { -1, 1 } sphere { <0, 0, 0>, -2 } }"),
                       width=8, height=6)
    sphere = scene.objects[-1].items[1]
    assert sphere.bounds()[1] == pytest.approx([2, 2, 2])


@pytest.mark.parametrize("objects", [
    "merge { sphere { 0, -1 } box { 1, 2 } }",
    "union { sphere { 0, -1 } box { 1, 2 } bounded_by { box { -3, 3 } } }",
    "box { -1, 1 clipped_by { sphere { 0, -1 } } }",
    "intersection { union { sphere { 0, -1 } box { 1, 2 } } box { -2, 2 } }",
    "union { sphere { 0, -1 } box { 1, 2 } clipped_by { box { -3, 3 } } }",
])
def test_where_povray_shows_it_through_other_boxes_it_is_refused_at_its_radius(objects):
    with pytest.raises(SceneError) as e:
        parse_text("#version 3.7;\n" + objects, "neg.pov")
    assert str(e.value).startswith("neg.pov:2:") and "negative radius" in str(e.value)
