"""The normal a hit's intersection holds as POV-Ray shades it (layers.entries' left_normal): each
perturbation is kept on the intersection, so a slope pattern met after a texture_map entry with
a normal sees that entry's normal, not the surface's (textures/patterns/slopemt_37.pov: 92.8%
of pixels within 2/255 before, 100% after)."""
import numpy as np

from sdl import parse_text
from tracer import render

from compare.metrics import difference_metrics

SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <200, 200, -200> rgb 1.2 }
#declare V = texture { pigment { rgb <0.2, 0.5, 0.1> } normal { bumps 0.5 scale 0.2 } }
#declare S = texture { pigment { rgb <0.7, 0.6, 0.3> } }
#declare VR = texture { slope { -y * 3, 0, 0.5 altitude y, 0.005, 0.4 } texture_map { [0.45 V] [0.55 S] } }
sphere { <-1.5, 0, 0>, 1.2 texture { gradient y scale 10 texture_map { [0 VR] [1 VR] } } }
sphere { <1.5, 0, 0>, 1.2 texture { V } scale 1.5 }
"""


def test_a_slope_after_an_entry_with_a_normal_sees_its_normal():
    """The outer map shades its upper entry first; the lower one's slope then reads V's bumps: the
    blend band differs from what the surface's own normal gives (both entries the same texture)."""
    scene = parse_text(SCENE, width=80, height=60)
    same = parse_text(SCENE.replace("texture_map { [0 VR] [1 VR] }", "texture_map { [0 VR] }"), width=80, height=60)
    image, _ = render(scene, 80, 60, workers=1)
    plain, _ = render(same, 80, 60, workers=1)
    assert np.abs(image - plain).max() > 0.05


def test_slope_in_nested_texture_maps_matches_povray(render_both, tmp_path):
    path = tmp_path / "left_normal.pov"
    path.write_text(SCENE)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


LAYERS = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <200, 200, -200> rgb 1.2 }
sphere { <-1.3, 0, 0>, 1.1
  texture { pigment { slope y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } }
  texture { pigment { rgbt <0.2, 0.9, 0.2, 0.6> } normal { bumps 0.8 scale 0.15 } } }
sphere { <1.3, 0, 0>, 1.1
  texture { gradient x texture_map { [0 pigment { slope y color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } }]
                                     [1 pigment { rgb 1 } normal { bumps 0.8 scale 0.15 }] } translate 1.3 * x } }
"""


def test_a_layers_slope_pigment_sees_the_normal_left_by_the_layer_above_matches_povray(render_both, tmp_path):
    """A layer without a normal pattern shows its pigment the normal the layer above it (or the
    map entry shaded before it) left: 84.2% of pixels within 2/255 with the surface's own normal."""
    path = tmp_path / "left_normal_layers.pov"
    path.write_text(LAYERS)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
