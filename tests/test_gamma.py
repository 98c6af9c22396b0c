"""POV-Ray's gamma rules, against POV-Ray itself.

A scene with ``#version 3.7`` or an ``assumed_gamma`` is gamma corrected:
its values are light raised to 1/assumed_gamma, and the file gets sRGB. A
scene with neither is rendered as POV-Ray 3.6 did: values go to the file
unchanged.
"""
import pytest

from compare.metrics import difference_metrics

BODY = """camera { location <0, 0, -4> look_at 0 }
light_source { <3, 4, -5> rgb 1 }
background { rgb <0.5, 0.2, 0.01> }
sphere { 0, 1 pigment { rgb <0.8, 0.5, 0.2> } finish { phong 0.5 } }
"""


@pytest.mark.parametrize("header", [
    "",                                                         # legacy: no gamma correction
    "#version 3.7;\n",                                          # 3.7 without assumed_gamma: 1.0
    "#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n",
    "#version 3.6;\nglobal_settings { assumed_gamma 1.8 }\n",
])
def test_gamma_modes_match_povray(render_both, tmp_path, header):
    scene = tmp_path / "gamma.pov"
    scene.write_text(header + BODY)
    reference, ours = render_both(scene, 64, 48)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_the_modes_differ(render_both, tmp_path):
    """The four headers really give different pictures (so the test above is not vacuous)."""
    seen = set()
    for i, header in enumerate(["", "#version 3.7;\n", "#version 3.7;\nglobal_settings { assumed_gamma 2.2 }\n"]):
        scene = tmp_path / f"g{i}.pov"
        scene.write_text(header + BODY)
        _, ours = render_both(scene, 16, 12)
        seen.add(tuple(ours[0, 0]))
    assert len(seen) == 3
