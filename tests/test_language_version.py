"""What #version changes besides the version value: a scene whose version at the end of its parse
is below 3.5 gets POV-Ray's old noise generator (1) unless global_settings names one."""
import numpy as np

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
