"""Every project scene matches POV-Ray, rendered by both in this run (references cached).

Threshold (issue 2): at least 99.5% of pixels within 2/255 at 160x120
without antialiasing, unless a scene's ``// povc: fail-pct=`` header says
otherwise and why (compare/expectations.py); the demo, which mixes every
foundation feature, also at 320x240.
"""
from pathlib import Path

import numpy as np
import pytest

from compare.expectations import read_expectations
from compare.metrics import difference_metrics

from scene_files import SAME_WORKER, writes_files

SCENES = Path(__file__).resolve().parent.parent / "scenes"
PROJECT_SCENES = sorted(p.name for p in SCENES.glob("*.pov"))
WITHIN_2_PCT = 99.5


def test_there_are_enough_scenes():
    assert len(PROJECT_SCENES) >= 9 and "demo.pov" in PROJECT_SCENES


def test_relaxed_thresholds_are_few_and_explained():
    relaxed = {n: read_expectations(SCENES / n) for n in PROJECT_SCENES}
    relaxed = {n: e for n, e in relaxed.items() if e.fail_pct < WITHIN_2_PCT}
    assert len(relaxed) <= 2 and all(e.reason for e in relaxed.values())


@pytest.mark.parametrize("name", [pytest.param(n, marks=[SAME_WORKER] if writes_files(SCENES / n) else [])
                                  for n in PROJECT_SCENES])
def test_scene_matches_povray(render_both, name):
    reference, ours = render_both(SCENES / name, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= read_expectations(SCENES / name).fail_pct, m


def test_mixed_scene_at_320x240(render_both):
    reference, ours = render_both(SCENES / "demo.pov", 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= WITHIN_2_PCT, m
    assert reference.std() > 10   # a real picture, not two blank images
