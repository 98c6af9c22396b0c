"""POV-Ray's quality levels +Q0 .. +Q11 (compare/quality.py, tracer/quality.py), each against
POV-Ray's own image at the same level."""
from pathlib import Path

import numpy as np
import pytest

import sdl
from compare.metrics import difference_metrics
from compare.options import RenderOptions
from compare.povc import render_uint8
from compare.povray import render_reference
from compare.quality import at_quality
from tracer.quality import QUALITY_FLAGS, QUALITY_LEVELS, flags, has

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "91_quality_levels.pov"


def _render(level):
    opts = RenderOptions(width=160, height=120, extra=(f"+Q{level}",))
    return render_reference(SCENE, opts).image, render_uint8(SCENE, opts)[0]


@pytest.mark.parametrize("level", range(12))
def test_quality_level_matches_povray(povray, level):
    """Reflection, refraction, quick colours, a bump normal, shadows and an area light, each left
    out at the level POV-Ray leaves it out."""
    reference, ours = _render(level)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_the_levels_differ(povray):
    """The test above means something: POV-Ray's picture changes at 8, 6, 5, 4 and 2, and povc's
    full-quality picture is not POV-Ray's at those levels."""
    _, full = _render(9)
    for level in (7, 5, 4, 3, 1):
        reference, _ = _render(level)
        assert difference_metrics(reference, full)["pct_within_2_255"] < 95, level


def test_flag_table_is_povrays():
    """povrayold.h's QUALITY_0..9, built from its Q_ flags as POV-Ray builds them."""
    q = {name: bit for name, bit in QUALITY_FLAGS.items()}
    q0 = q["quick colours"] + q["full ambient"]
    q2 = q0 - q["full ambient"]
    q4 = q2 + q["shadows"]
    q5 = q4 + q["area lights"]
    q6 = q5 - q["quick colours"] + q["refraction"]
    q8 = q6 + q["reflection"] + q["normals"]
    q9 = q8 + q["fog, rainbows and media"] + q["radiosity and photons"] + q["subsurface light transport"]
    assert QUALITY_LEVELS == (q0, q0, q2, q2, q4, q5, q6, q6, q8, q9)
    assert flags(11) == flags(9) == q9 and flags(-3) == q0


def test_model_changes_per_level():
    """What compare.quality changes in the model: normals below 8, quick colours below 6 (pigment
    maps' entries included), area lights below 5, shadows below 4."""
    text = SCENE.read_text() + ("sphere { 0, 1 pigment { gradient y pigment_map { [0 rgb 1 quick_color rgb <0, 1, 0>]"
                                " [1 rgb 0] } quick_color rgb <1, 0, 1> } }\n"
                                "sphere { 0, 1 pigment { gradient y pigment_map { [0 rgb 1 quick_color rgb <0, 1, 0>]"
                                " [1 rgb 0] } } }\n")

    def scene(level):
        return at_quality(sdl.parse_text(text, width=32, height=24), level)

    high, low = scene(8), scene(5)
    assert high.objects[3].texture.normal is not None and scene(7).objects[3].texture.normal is None
    assert type(scene(6).objects[0].texture.pigment).__name__ == "Checker"
    assert np.allclose(low.objects[0].texture.pigment.color[:3], 0.5)
    assert np.allclose(low.objects[4].texture.pigment.color[:3], (1, 0, 1))
    inner = low.objects[5].texture.pigment.color_map.pigments
    assert np.allclose(inner[0].color[:3], (0, 1, 0)) and not hasattr(inner[1], "quick_color")
    assert high.objects[5].texture.pigment.color_map.pigments[0].quick_color is not None
    assert scene(5).lights[0].area is not None and scene(4).lights[0].area is None
    assert not scene(4).objects[0].no_shadow and scene(3).objects[0].no_shadow
    assert has(5, "quick colours") and not has(6, "quick colours")


def test_quick_color_outside_a_pigment_is_an_error():
    """As in POV-Ray, quick_color is a pigment's: a normal's is refused with its place."""
    with pytest.raises(sdl.SceneError, match="quick_color"):
        sdl.parse_text("sphere { 0, 1 normal { bumps 0.5 quick_color rgb 1 } }", width=8, height=6)
