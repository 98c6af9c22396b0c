"""min_extent()/max_extent() as POV-Ray 3.7 reports them: each object's box as its parser keeps it
(tracer/parser_boxes.py), checked against POV-Ray's own #debug output for every kind of shape,
turned, scaled, in CSG, bounded, clipped and inverted (tests/data/extents.pov)."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from debug_output import povc_lines, povray_lines, write_scene
from sdl.loader import parse_declarations as declared
from tracer.csg import half_space_box
from tracer.parser_boxes import ParserBox, coordinate_frame
from tracer.shapes import Plane
from tracer.transform import Transform

DATA = Path(__file__).parent / "data"


def test_every_shapes_extents_match_povray_line_by_line(povray, tmp_path):
    """Six decimals of each corner, both from one POV-Ray run: all agree (a text's too, one of
    spaces only: its spaces' header boxes)."""
    scene = write_scene(tmp_path, "extents.pov", (DATA / "extents.pov").read_text())
    expected = povray_lines(povray, scene, f"+L{povray.include_dir}")
    assert len(expected) == 2 * 167
    ours = povc_lines(scene)
    wrong = [(p, o) for p, o in zip(expected, ours) if p != o]
    assert len(ours) == len(expected) and not wrong, wrong


def test_a_box_is_held_in_single_precision_as_povray_holds_it():
    # corner and lengths in float32; the upper corner summed in float32
    box = ParserBox(np.array([0.1, -0.3, 1e-3]), np.array([0.2, 0.6, 3.0]))
    assert box.minimum()[0] == float(np.float32(0.1))
    assert box.maximum()[0] == float(np.float32(0.1) + np.float32(0.2))
    assert box.maximum()[0] != 0.1 + 0.2


def test_a_moved_box_is_its_corners_box_clipped_at_bound_huge():
    turned = ParserBox(np.array([-1.0, -1, -1]), np.array([2.0, 2, 2])).moved(Transform.rotate((0, 45, 0)))
    assert turned.maximum() == pytest.approx([np.sqrt(2), 1, np.sqrt(2)], abs=1e-6)
    far = ParserBox(np.array([0.0, 0, 0]), np.array([1.0, 1, 1])).moved(Transform.scale((1e12, 1, 1)))
    assert far.maximum()[0] == 1e10


def test_povrays_coordinate_frame_takes_z_to_the_axis_scaled():
    axis = np.array([1.0, 3.0, 0.5]) / np.linalg.norm([1.0, 3.0, 0.5])
    frame = coordinate_frame(np.array([1.0, 2, 3]), axis, 0.5, 4.0)
    assert frame @ [0, 0, 1, 1] == pytest.approx([*(np.array([1.0, 2, 3]) + 4 * axis), 1])
    assert np.linalg.norm(frame[:3, 0]) == pytest.approx(0.5)
    assert frame[:3, 0] @ axis == pytest.approx(0, abs=1e-12)


def test_extents_after_object_statements_move_a_csg_box_step_by_step():
    # two rotations of a union's box are looser than the one they make together
    d = declared("#declare A = union { box { -1, 1 } sphere { 2*x, 0.1 } rotate 45*y rotate 45*x }\n"
                 "#declare B = union { box { -1, 1 } sphere { 2*x, 0.1 } rotate <45, 45, 0> }\n"
                 "#declare EA = max_extent(A); #declare EB = max_extent(B);")
    assert d["EA"][1] > d["EB"][1] + 0.1


def test_a_planes_inside_along_minus_x_starts_at_minus_its_distance():
    lo, hi = half_space_box(Plane((-1, 0, 0), 0.5))
    assert lo[0] == -0.5 and np.isinf(hi[0])
    lo, hi = half_space_box(Plane((1, 0, 0), 0.5))
    assert hi[0] == 0.5 and np.isinf(lo[0])


INTERSECTED = """camera { location <0, 0, -5> look_at 0 }
light_source { <-3, 5, -10> rgb 1 }
intersection { box { -1, 1 } plane { -x, 0.5 } pigment { rgb <1, 0.5, 0.2> } }
"""


def test_an_intersection_with_a_minus_x_plane_is_seen_whole(render_both, tmp_path):
    """Its box once began at x = +0.5, hiding the part from -0.5 to 0.5 (91.6% of pixels)."""
    scene = tmp_path / "minus_x.pov"
    scene.write_text(INTERSECTED)
    reference, ours = render_both(scene, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
