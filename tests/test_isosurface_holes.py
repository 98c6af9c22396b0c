"""A too-low max_gradient: POV-Ray's holes, reproduced; the robust search has none.

Scene 26 sets max_gradient 1.6 for a function whose gradient reaches about
3.5.  Both renderers are run in this test on it and on a copy with a correct
max_gradient (6): POV-Ray's picture must really have holes (over 1% of pixels
differ from the correct one), povc must show the same holes (at least 99% of
pixels within 2/255 of POV-Ray's), and povc's robust search must show none.
"""
from pathlib import Path

from compare.metrics import difference_metrics
from compare.options import RenderOptions
from compare.povc import render_uint8
from compare.povray import render_reference

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "26_iso_max_gradient.pov"


def test_holes_match_povray_and_robust_mode_has_none(povray, tmp_path):
    opts = RenderOptions(width=160, height=120)
    correct = tmp_path / "correct.pov"
    correct.write_text(SCENE.read_text().replace("max_gradient 1.6", "max_gradient 6"))
    robust = tmp_path / "robust.pov"
    robust.write_text(SCENE.read_text().replace("max_gradient 1.6", "max_gradient 1.6 #ifdef (povc) robust #end"))
    holes = render_reference(SCENE, opts).image
    reference = render_reference(correct, opts).image
    assert difference_metrics(holes, reference)["pct_within_2_255"] < 99.0
    ours, stats = render_uint8(SCENE, opts)
    assert difference_metrics(holes, ours)["pct_within_2_255"] >= 99.0
    assert stats["isosurfaces"][0]["gradient_found"] > 1.6
    ours_robust, _ = render_uint8(robust, opts)
    assert difference_metrics(reference, ours_robust)["pct_within_2_255"] >= 99.0
