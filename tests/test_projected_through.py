"""projected_through: a light that passes only through an object (which is never drawn), as
POV-Ray 3.7 traces it (trace.cpp): the light reaches a point only if its ray towards the light
meets the object before the light; shadows are sought only short of that crossing, so what lies
between the object and the light casts none (``tracer.lighting.through_projector``)."""
from pathlib import Path

import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, parse_text

SCENE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <2, 3, -10> look_at <-1, 1.5, 0> angle 45 }
plane { y, 0 pigment { rgb 1 } }
plane { z, 2 pigment { rgb <0.3, 0.5, 0.8> } }
#declare Stencil = union {
  torus { 1, 0.15 rotate 90*x }
  box { <-0.3, -0.6, -0.1>, <0.3, 0.6, 0.1> rotate 20*z }
  translate <0, 2, -4>
}
// between the point and the stencil: a shadow; between the stencil and the light: none
sphere { <0.4, 1.2, -1>, 0.3 pigment { rgb <1, 0.2, 0.1> } }
sphere { <0, 2.6, -7>, 0.5 pigment { rgb <0.1, 1, 0.2> } }
light_source { <0, 3, -8>, rgb 1.5 projected_through { Stencil } }
light_source { <0, 0, 0>, rgb <0.6, 0.5, 0.3> shadowless projected_through { Stencil scale 0.7 } translate <-2, 2.5, -8> }
light_source { <3, 6, -9>, rgb 0.25 }
"""


def test_projected_light_matches_povray(render_both, tmp_path):
    scene = tmp_path / "projected.pov"
    scene.write_text(SCENE)
    reference, ours = render_both(scene, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_the_distribution_scene_matches_povray(render_both):
    """lights/projected_through.pov (text and a torus as the stencil; #version 3.6)."""
    scene = Path("/usr/share/povray-3.7/scenes/lights/projected_through.pov")
    if not scene.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    reference, ours = render_both(scene, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5


@pytest.mark.parametrize("area", ["area_light <1.5,0,0>, <0,1.5,0>, 5, 5 adaptive 1 circular",
                                  "area_light <1.5,0,0>, <0,1.5,0>, 4, 4 shadowless"], ids=["area", "shadowless-area"])
def test_an_area_light_projected_through_matches_povray(render_both, tmp_path, area):
    """lights/projected_through.pov with its projected light an area light: each grid point's ray
    must pass through the text (POV-Ray's TracePointLightShadowRay per sample), so the stencil's
    edges blur; a shadowless one makes that test alone. Differs from the point light's image on
    19% of the pixels."""
    source = Path("/usr/share/povray-3.7/scenes/lights/projected_through.pov")
    if not source.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    light = "light_source {<0,4,-10> White*2 projected_through {Object1}}"
    text = source.read_text()
    assert light in text
    scene = tmp_path / "projected_area.pov"
    scene.write_text(text.replace(light, light.replace("White*2", "White*2 " + area)))
    reference, ours = render_both(scene, 80, 60)          # 160x120 took 25-40 s (text in CSG, 25 samples)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5


def test_a_light_needs_one_projector():
    two = "light_source { 0, 1 projected_through { sphere { z, 1 } } projected_through { sphere { z, 1 } } }"
    with pytest.raises(SceneError, match="Only one projected through allowed per light_source."):
        parse_text(two, "t.pov")
