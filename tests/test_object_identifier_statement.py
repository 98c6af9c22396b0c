"""A declared object identifier standing alone as a statement is placed, as POV-Ray's Parse_Object
places a copy of it (a shape, a union, a light); modifiers may not follow it there (POV-Ray:
"Expected 'object or directive'"), only inside ``object { }``."""
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, parse_text

PLACED = """#version 3.7;
camera { location <0, 1, -5> look_at 0 }
light_source { <2, 5, -5>, 1 }
#declare S = sphere { 0, 1 pigment { rgb <1, 0, 0> } }
S
#declare L = light_source { <-5, 5, -5>, rgb <0, 0, 1> }
L
#declare U = union { sphere { -x, 0.5 } sphere { x, 0.5 } pigment { rgb 1 } translate y }
U
"""


def test_a_lone_object_identifier_is_placed_as_in_povray(render_both, tmp_path):
    scene = tmp_path / "placed.pov"
    scene.write_text(PLACED)
    reference, ours = render_both(scene, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    model = parse_text(PLACED, "t.pov")
    assert len(model.objects) == 2 and len(model.lights) == 2


def test_no_modifier_follows_it():
    with pytest.raises(SceneError) as e:
        parse_text("#declare S = sphere { 0, 1 }\nS translate x\n", "t.pov")
    assert (e.value.line, e.value.column) == (2, 3) and "'translate'" in e.value.message
