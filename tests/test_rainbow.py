"""Rainbows (tracer/rainbow.py, sdl/compiler/rainbow.py): POV-Ray's rainbow statement.

Without jitter a rainbow is deterministic and matches POV-Ray to the pixel (scenes/105_rainbow.pov,
picked up by test_scenes, and interior/rainbow1.pov with its jitter taken out). With jitter POV-Ray
draws each ray's offset from its render thread's running random sequence, povc from a hash of the
ray's direction: compared on the spread, as issue 18 asks (tests/jitter_spread.py).
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from compare.quality import at_quality
from sdl import SceneError, parse_text

from jitter_spread import spreads

SCENES = Path(__file__).resolve().parent.parent / "scenes"
RAINBOW1 = Path("/usr/share/povray-3.7/scenes/interior/rainbow1.pov")
MAP = "color_map { [0 rgbf <1, 0, 0, 0.5>] [1 rgbf <0, 0, 1, 0.5>] }"


def test_the_project_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENES / "105_rainbow.pov", 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_rainbow1_without_jitter_matches_povray(render_both, tmp_path):
    if not RAINBOW1.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    text = RAINBOW1.read_text()
    assert text.count("jitter 0.01") == 2
    scene = tmp_path / "rainbow1_unjittered.pov"
    scene.write_text(text.replace("jitter 0.01", ""))
    reference, ours = render_both(scene, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_jittered_rainbows_stay_within_povrays_own_spread(povray):
    """interior/rainbow1.pov as distributed (jitter 0.01). Measured at 160x120: POV-Ray +WT1
    against +WT2 FLIP 0.0006-0.0076, beyond 8/255 0.13%-1.5% (+WT2's threads share the first
    blocks' random numbers with +WT1's, so its spread depends on how they share the work); povc
    FLIP 0.0089, beyond 8/255 2.1% (1.45x POV-Ray's spread against +WT4's 1.46%, and POV-Ray
    against itself without jitter: 1.0%). FLIP is held to 1.5x the spread of a run where it
    is that large; below, POV-Ray's runs happened to agree and the absolute bound applies."""
    if not RAINBOW1.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    s = spreads(RAINBOW1, 160, 120)
    assert s["povc"][0] <= 1.5 * max(s["povray"][0], 0.0075), s
    assert s["povc"][1] <= 1.5 * max(s["povray"][1], 0.0146), s


def _rainbow(body):
    return parse_text("#version 3.7;\ncamera { location -5 look_at 0 }\nrainbow { " + body + " }\n", "r.pov")


def test_povrays_vectors_and_angles():
    """The up vector is made square to the direction, right = up x direction; angle is the arc's
    inner edge and arc_angle a half angle, in radians; falloff_angle defaults to arc_angle."""
    (r,) = _rainbow(f"angle 42 width 4 direction <0, 0.5, 2> up <0, 1, 0> arc_angle 90 {MAP}").rainbows
    assert np.allclose(r.antisolar, np.array([0, 0.5, 2]) / np.sqrt(4.25))
    assert abs(r.up @ r.antisolar) < 1e-12 and np.isclose(np.linalg.norm(r.up), 1) and r.up[1] > 0
    assert np.allclose(r.right, np.cross(r.up, r.antisolar))
    assert np.isclose(r.angle, np.radians(40)) and np.isclose(r.width, np.radians(4))
    assert np.isclose(r.arc_angle, np.radians(45)) and r.falloff_angle == r.arc_angle and r.falloff_width == 0


def test_a_ray_at_the_arc_gets_the_maps_colour():
    """A ray 41 degrees from the antisolar direction on a 40-44 degree bow reads the map at 1/4;
    escaped (depth BOUND_HUGE), it shows that colour alone."""
    from tracer import rainbow

    (r,) = _rainbow(f"angle 42 width 4 direction z {MAP}").rainbows
    a = np.radians(41.0)
    d = np.array([[0.0, np.sin(a), np.cos(a)], [0.0, 0.0, -1.0]])
    seen = rainbow.apply([r], d, np.array([np.inf, np.inf]), np.array([[0.2, 0.3, 0.4], [0.2, 0.3, 0.4]]))
    assert np.allclose(seen[0], [0.75, 0.0, 0.25]) and np.allclose(seen[1], [0.2, 0.3, 0.4])


@pytest.mark.parametrize("body, message", [
    ("angle 42 width 5", "Rainbow's direction vector is zero."),
    ("angle 42 width 5 direction y up y", "Rainbow's up and direction vector are co-linear."),
    ("angle 42 width 5 direction z up 0", "Rainbow's up vector is zero."),
    ("angle 42 width 5 direction z arc_angle 400", r"Illegal arc angle in rainbow \(Use value from 0 to 360"),
    ("angle 42 width 5 direction z falloff_angle -1", "Illegal falloff angle in rainbow"),
    ("angle 42 width 5 direction z arc_angle 40 falloff_angle 80", "Arc angle is smaller than falloff angle"),
])
def test_povrays_errors(body, message):
    with pytest.raises(SceneError, match=message) as caught:
        _rainbow(body)
    assert str(caught.value).startswith("r.pov:3:")


def test_quality_8_drops_rainbows():
    scene = _rainbow(f"angle 42 width 4 direction z {MAP}")
    assert len(scene.rainbows) == 1
    assert at_quality(scene, 8).rainbows == []


def test_a_declared_rainbow_is_copied_as_povray_keeps_it():
    """rainbow { R ... } starts from R's numbers after parsing (Parse_Rainbow's copy): given angle and
    width again it is R; without them R's inner edge and width (radians) are read as degrees again."""
    text = (f"#version 3.7;\ncamera {{ location -5 look_at 0 }}\n#declare R = rainbow {{ angle 42 width 4 "
            f"direction <0, 0.2, 1> arc_angle 120 jitter 0.01 {MAP} }}\n"
            "rainbow { R angle 42 width 4 }\nrainbow { R distance 50 }\n")
    again, bare = parse_text(text, "r.pov").rainbows
    (original,) = _rainbow(f"angle 42 width 4 direction <0, 0.2, 1> arc_angle 120 jitter 0.01 {MAP}").rainbows
    for name in ("angle", "width", "distance", "arc_angle", "falloff_angle", "jitter"):
        assert getattr(again, name) == pytest.approx(getattr(original, name), rel=1e-15), name
    np.testing.assert_allclose([again.antisolar, again.up, again.right],
                               [original.antisolar, original.up, original.right], rtol=0, atol=1e-15)
    assert again.color_map is not None
    assert bare.width == pytest.approx(np.radians(original.width))
    assert bare.angle == pytest.approx(np.radians(original.angle - 0.5 * original.width))
    assert bare.distance == 50 and bare.arc_angle == pytest.approx(original.arc_angle)


def test_the_declared_rainbow_scene_matches_povray_at_160x120(render_both):
    """scenes/166_rainbow_declared.pov: three copies of one declared rainbow."""
    reference, ours = render_both(SCENES / "166_rainbow_declared.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
