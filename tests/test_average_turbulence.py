"""An average texture's own (classic) turbulence, octaves, omega and lambda: POV-Ray keeps them
as one turbulence warp at the end of the average's list of warps and transforms (Check_Turb), so
its entries are evaluated at the point turbulated after every warp, wherever it was written."""
from compare.metrics import difference_metrics
from sdl import parse_text
from tracer.patterns.warps import TurbulenceWarp

AVERAGE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
plane { z, 0 texture { average texture_map { [1 pigment { checker rgb 1 rgb 0 scale 0.3 } finish { ambient 1 diffuse 0 }]
                                           [2 pigment { gradient x color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] } } finish { ambient 1 diffuse 0 }] }
  turbulence 0.5 warp { repeat x * 0.8 flip y } octaves 3 scale 1.5 omega 0.6 lambda 2.5 } }
"""


def test_the_turbulence_settings_make_one_warp_after_the_others():
    average = parse_text(AVERAGE, "t.pov").objects[0].texture
    turbulence = average.classic_turbulence
    assert isinstance(turbulence, TurbulenceWarp)
    assert (turbulence.octaves, turbulence.omega, turbulence.lam) == (3, 0.6, 2.5)
    assert list(turbulence.turbulence) == [0.5, 0.5, 0.5]


def test_an_averages_turbulence_matches_povray(render_both, tmp_path):
    """(Without the turbulence, 97% of the pixels differ from POV-Ray's.)"""
    path = tmp_path / "average_turbulence.pov"
    path.write_text(AVERAGE)
    reference, ours = render_both(path, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
