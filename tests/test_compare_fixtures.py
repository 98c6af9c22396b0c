"""The suite's own fixtures: render_both, and the evidence it leaves on failure."""
from pathlib import Path

import numpy as np

CONFTEST = Path(__file__).with_name("conftest.py")
TINY = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <3, 5, -6> color rgb <1, 1, 1> }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }
"""


def test_render_both_returns_matching_uint8_images(render_both, tmp_path, monkeypatch):
    monkeypatch.setenv("POVC_CACHE", str(tmp_path / "cache"))
    scene = tmp_path / "tiny.pov"
    scene.write_text(TINY)
    reference, ours = render_both(scene, 32, 24)
    assert reference.dtype == ours.dtype == np.uint8
    assert reference.shape == ours.shape == (24, 32, 3)


def test_a_failing_comparison_leaves_its_images_behind(pytester, tmp_path, monkeypatch):
    evidence = tmp_path / "failures"
    monkeypatch.setenv("POVC_TEST_FAILURES", str(evidence))
    monkeypatch.setenv("POVC_CACHE", str(tmp_path / "cache"))
    (tmp_path / "tiny.pov").write_text(TINY)
    pytester.makeconftest(CONFTEST.read_text())
    pytester.makepyfile(test_inner=f"""
        def test_passes(render_both):
            render_both({str(tmp_path / "tiny.pov")!r}, 16, 12)

        def test_fails(render_both):
            render_both({str(tmp_path / "tiny.pov")!r}, 16, 12)
            assert False, "pretend the images differ"
    """)
    result = pytester.runpytest_subprocess("-p", "no:cacheprovider")
    result.assert_outcomes(passed=1, failed=1)
    assert sorted(p.name for p in evidence.iterdir()) == ["test_fails"]
    saved = sorted(p.name for p in (evidence / "test_fails").iterdir())
    assert saved == ["diff.png", "metrics.json", "povc.png", "povray.png"]
