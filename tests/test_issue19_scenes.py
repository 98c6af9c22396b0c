"""The issue-19 project scenes 174-176 against POV-Ray 3.7 in the test run: every line they print
with #debug is POV-Ray's, line by line, and their pictures match at 320x240 (the suite checks
them at 80x60 too)."""
from pathlib import Path

import numpy as np
import pytest

from debug_output import povc_lines, povray_lines

SCENES = Path(__file__).parent.parent / "scenes"
PRINTING = ["174_function_values_debug.pov", "175_trace_ellipsoids_cone_caps.pov"]
PICTURES = PRINTING + ["176_lights_placed_grouped.pov"]


@pytest.mark.povray
@pytest.mark.parametrize("name", PRINTING)
def test_every_debug_line_matches_povray(povray, tmp_path, name):
    scene = tmp_path / name                 # parsed in a folder of its own (POV-Ray writes its image there)
    scene.write_text((SCENES / name).read_text())
    extra = [f"+L{povray.include_dir}"] if povray.include_dir else []
    expected = povray_lines(povray, scene, *extra)
    assert len(expected) >= 12
    assert povc_lines(scene) == expected


def test_the_trace_scene_prints_povrays_rounding_residue_and_cap_normals():
    """What scene 175 is for: zeros printed negative on ellipsoids, and the caps' normal on an edge."""
    lines = povc_lines(SCENES / PRINTING[1])
    assert any("-0.000000" in line.split(" ")[0] for line in lines)
    assert sum(line.endswith(" 0.000000,1.000000,-0.000000") for line in lines) == 2


@pytest.mark.povray
@pytest.mark.parametrize("name", PICTURES)
def test_the_picture_matches_povray_at_320x240(render_both, name):
    reference, ours = render_both(SCENES / name, 320, 240)
    within = np.mean(np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=-1)) * 100
    assert within >= 99.5, within
