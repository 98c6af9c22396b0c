"""POV-Ray's adaptive antialiasing (method 1, jitter on), against POV-Ray's own +A renders.

Both renderers run with +A0.3 (+R3 and jitter, POV-Ray's defaults) in this
test; at least 99.5% of pixels must lie within 2/255.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from compare.options import RenderOptions
from compare.povc import render_uint8
from compare.povray import render_reference

SCENES = Path(__file__).resolve().parent.parent / "scenes"


@pytest.mark.parametrize("name, extra", [
    ("04_checker.pov", ()),
    ("11_csg_classic.pov", ()),
    ("05_highlights.pov", ("-J",)),
])
def test_antialiased_render_matches_povray(povray, name, extra):
    opts = RenderOptions(width=160, height=120, antialias=0.3, extra=extra)
    reference = render_reference(SCENES / name, opts).image
    ours, stats = render_uint8(SCENES / name, opts)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert stats["supersampled_pixels"] > 0


def test_antialiasing_changes_edges_only():
    """Refined pixels are the ones at edges: a flat background needs none."""
    import sdl
    import tracer
    from tracer.antialias import Antialias

    scene = sdl.parse_text("#version 3.7; global_settings { assumed_gamma 1 }\n"
                           "camera { location -5*z look_at 0 }\n"
                           "background { rgb <0.2, 0.3, 0.4> }\n"
                           "light_source { <5, 5, -5> rgb 1 }\n"
                           "sphere { 0, 1 pigment { rgb 1 } }\n", width=64, height=48)
    plain, _ = tracer.render(scene, 64, 48, workers=1)
    smooth, stats = tracer.render(scene, 64, 48, workers=1, antialias=Antialias())
    changed = np.any(plain != smooth, axis=2)
    assert 0 < stats["supersampled_pixels"] < 64 * 48 / 3
    corner = changed[:8, :8]
    assert not corner.any()
