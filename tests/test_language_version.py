"""What #version changes besides the version value: a scene whose version at the end of its parse
is below 3.5 gets POV-Ray's old noise generator (1) unless global_settings names one; below 3.7 a
transparent layer's own light is dimmed by POV-Ray's older rule (the kernels' ``layer_opacity``)."""
import numpy as np
import pytest

from sdl import parse_text

BOZO = """#version 3.1;
camera { location <0, 0, -3> look_at 0 }
light_source { <2, 5, -3> color rgb 1 }
plane { z, 0 pigment { bozo color_map { [0 rgb <1, 0.2, 0.1>] [1 rgb <0.1, 0.3, 1>] } scale 0.3 }
        finish { ambient 0.4 } }
"""


def test_noise_generator_follows_the_final_version():
    assert parse_text(BOZO).settings.noise_generator == 1
    assert parse_text(BOZO.replace("3.1", "3.5")).settings.noise_generator == 2
    assert parse_text(BOZO + "global_settings { noise_generator 3 }").settings.noise_generator == 3
    assert parse_text(BOZO + "#version 3.7;").settings.noise_generator == 2      # the last #version counts
    assert parse_text(BOZO.replace("#version 3.1;", "")).settings.noise_generator == 2


def test_a_version_3_1_pattern_matches_povray(render_both, tmp_path):
    """bozo in a 3.1 scene (8.6% of pixels agreed with POV-Ray when povc kept generator 2)."""
    scene = tmp_path / "v31.pov"
    scene.write_text(BOZO)
    reference, ours = render_both(scene, 80, 60)
    assert np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) >= 0.995


FILTERED = """#version 3.6;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, 0.01> look_at 0 angle 35 }
light_source { <-500, 300, -500> rgb 1 }
background { rgb <0.2, 0.3, 0.9> }
plane { y, 0 %s }
"""

# POV-Ray dims a transparent layer's own light by 1 - filter - transmit, but in a scene written for
# an older version by 1 - (filter * max(r, g, b) + transmit): stones2.inc's stones in a 3.6 scene
# (portfolio/t_2stones) agreed on 23-72% of pixels before. The cases: a checker the kernels colour
# themselves, a pattern coloured after them, layered textures (composited by numpy).
LAYER_CASES = {
    "checker": "pigment { checker rgbf <1, 0.2, 0.1, 0.6> rgb <0.9, 0.9, 0.5> scale 0.45 }",
    "pattern": "pigment { crackle scale 0.45 color_map { [0 rgb 0] [0.3 rgbf <1, 0, 0, 0.5>] [0.6 rgb <0, 1, 0>] } }",
    "layers": "texture { pigment { rgb <0.85, 0.85, 0.45> } } texture { pigment { crackle scale 0.45 "
              "color_map { [0 rgbf 1] [0.25 rgbt <0.4, 0.4, 0.15, 0.5>] [0.3 rgbf <0.6, 0.2, 0, 0.4>] [0.65 rgbf 1] } } }",
}


@pytest.mark.parametrize("case", sorted(LAYER_CASES))
@pytest.mark.parametrize("version", ["3.6", "3.7"])
def test_a_transparent_layer_is_dimmed_by_the_versions_rule(render_both, tmp_path, case, version):
    scene = tmp_path / f"filtered_{case}.pov"
    scene.write_text(FILTERED.replace("3.6", version) % LAYER_CASES[case])
    reference, ours = render_both(scene, 160, 120)
    assert np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) >= 0.995
