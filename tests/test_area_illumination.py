"""area_illumination (tracer/area_illumination.py): POV-Ray's full area lighting, each grid point
a light of its own for diffuse and highlights.

tests/data/area_illumination.pov (an adaptive square light, a circular spotlight with fading, a
backside-lit panel) matches POV-Ray; without area_illumination the same scene differs from it on
half the pixels (54% within 2/255), so the match is the feature's.  tests/data/area_illumination_beams.pov
(oriented parallel, cylinder and fading spotlights) matches it too; without area_illumination it
is 14% within 2/255, without orient 26%, and with the parallel light's grid turned to face each
point (as a point light's is) 97.0%.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import parse_text
from tracer import AreaLight, PointLight, Scene, render
from tracer.shapes import Plane

from jitter_spread import spreads

DATA = Path(__file__).resolve().parent / "data"


@pytest.mark.parametrize("name", ["area_illumination", "area_illumination_oriented", "area_illumination_beams"])
def test_full_area_lighting_matches_povray(render_both, name):
    """(the oriented scene differs from itself without area_illumination on 37% of the pixels)"""
    reference, ours = render_both(DATA / f"{name}.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


# (scene, {text: jittered text}): measured at 160x120 (POV-Ray +WT1 against +WT2 / povc against them,
# FLIP and the share beyond 8/255): oriented point lights 0.0165, 1.29% / 0.0167, 1.52%; the
# oriented parallel light and fading oriented spotlight of the beams scene 0.0145, 0.27% / 0.0152, 0.30%
JITTERED = {
    "area_illumination_oriented": {"adaptive 1 circular orient area_illumination": "adaptive 1 jitter area_illumination",
                                   "4, 4 circular orient area_illumination": "4, 4 jitter circular orient area_illumination"},
    "area_illumination_beams": {"5, 5 adaptive 1 circular orient area_illumination":
                                "5, 5 adaptive 1 jitter circular orient area_illumination"},
}


@pytest.mark.parametrize("name", sorted(JITTERED))
def test_jittered_full_area_lighting_stays_within_povrays_own_spread(povray, tmp_path, name):
    """Jittered lights (random in POV-Ray: its threads' sequences; POV-Ray draws a grid point's
    jitter for its lighting afresh, povc takes its shadow sample's)."""
    text = (DATA / f"{name}.pov").read_text()
    for old, new in JITTERED[name].items():
        assert old in text
        text = text.replace(old, new)
    assert text.count(" jitter ") == 2
    scene = tmp_path / f"{name}_jittered.pov"
    scene.write_text(text)
    s = spreads(scene, 160, 120)
    assert s["povc"][0] <= 1.5 * s["povray"][0] and s["povc"][1] <= 1.5 * s["povray"][1], s


def _floor_light(area_illumination):
    """A floor lit by a wide 3 x 1 area light low over it, straight above x = 0."""
    from tracer import Camera, Finish, Solid, Texture

    camera = Camera(location=np.array([0.0, 10.0, 0.0]), direction=np.array([0.0, -1.0, 0.0]),
                    up=np.array([0.0, 0.0, 4.0]), right=np.array([4.0, 0.0, 0.0]), orthographic=True)
    scene = Scene(camera=camera)
    scene.add(Plane((0, 1, 0), 0.0, texture=Texture(Solid((1, 1, 1)), Finish(ambient=np.zeros(3), diffuse=1.0))))
    light = PointLight((0.0, 0.5, 0.0), (1, 1, 1), area=AreaLight((4.0, 0, 0), (0, 0, 0), 3, 1))
    light.area_illumination = area_illumination
    scene.lights.append(light)
    return scene


def test_each_grid_point_lights_by_its_own_direction():
    """Under the centre the floor is lit by the three points at x = -2, 0, 2 (each a third): the
    centre's alone without area_illumination (cos 1)."""
    whole, _ = render(_floor_light(True), 41, 41)
    plain, _ = render(_floor_light(False), 41, 41)
    side = 0.5 / np.sqrt(0.25 + 4.0)
    assert np.isclose(plain[20, 20, 0], 1.0, atol=1e-9)
    assert np.isclose(whole[20, 20, 0], (1.0 + 2.0 * side) / 3.0, atol=1e-9)


def test_syntax_and_povrays_warning(capsys):
    scene = parse_text("light_source { 0, 1 area_illumination area_light x, z, 2, 2 }\n"
                       "light_source { 0, 1 area_light x, z, 2, 2 area_illumination off }", "t.pov")
    assert [light.area_illumination for light in scene.lights] == [True, False]
    assert "t.pov:1:1: warning: Area_illumination only affects area_light" in capsys.readouterr().err
    # once refused, now lit (tracer/area_illumination.py)
    for text in ("spotlight area_light x, z, 3, 3 circular orient area_illumination",
                 "fade_distance 2 fade_power 1 area_light x, z, 3, 3 jitter area_illumination",
                 "parallel area_light x, z, 3, 3 area_illumination", "cylinder area_light x, z, 3, 3 circular orient"):
        light = parse_text(f"light_source {{ y, 1 {text} }}", "t.pov").lights[0]
        assert light.area is not None
