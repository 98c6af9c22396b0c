"""The cellular patterns (cells, crackle) and their random numbers, against POV-Ray's values."""
from __future__ import annotations

import numpy as np
import pytest

from compare.metrics import difference_metrics

from test_patterns import POINTS, SCENES, _ours

# points on and near the integer planes, where the cell of a point is decided by POV-Ray's epsilon
GRID_POINTS = [(0, 0, 0), (1, 1, 1), (-1, 2, -3), (2.5, -0.5, 1e-11), (-1e-11, 3, 0.999999999999),
               (0.25, 0.5, 0.75), (-3.3, -4.4, -5.5), (17.1, -9.2, 4.4)]


def test_mersenne_twister_gives_the_standard_outputs():
    """MT19937 from seed 5489: the first output 3499211612 and the 10000th 4123659995 (the C++ standard's check)."""
    from tracer.patterns.cell_random import mt19937
    out = mt19937(5489, 10000)
    assert out[0] == 3499211612 and out[9999] == 4123659995


def test_random_sequence_is_povray_pattern_rands():
    """32768 numbers in [0, 1), each a 32-bit output over 2^32, the same array every time."""
    from tracer.patterns.cell_random import sequence
    s = sequence()
    assert s.shape == (32768,) and s.min() >= 0 and s.max() < 1
    assert s[0] == 3499211612 / 2 ** 32 and sequence() is s and not s.flags.writeable


def test_crackle_searches_81_cubes():
    """The cubes up to 2 away on each axis with at most one axis 2 away: 27 + 6 * 9, x slowest."""
    from tracer.patterns.cellular import CRACKLE_NEIGHBOURS
    n = CRACKLE_NEIGHBOURS
    assert n.shape == (81, 3) and len({tuple(r) for r in n}) == 81
    assert ((np.abs(n) == 2).sum(axis=1) <= 1).all() and (np.abs(n) <= 2).all()
    assert n[0].tolist() == [-2, -1, -1] and n[-1].tolist() == [2, 1, 1]


CELLULAR_BLOCKS = {
    "cells": {},
    "crackle": {},
    "crackle solid": {"solid": True},
    "crackle metric 1 form <1, 0, 0>": {"metric": 1.0, "form": (1, 0, 0)},
    "crackle metric 3 offset 0.2 form <0.5, 0.3, -0.2>": {"metric": 3.0, "offset": 0.2, "form": (0.5, 0.3, -0.2)},
    "crackle offset 0.5 form <0.9, 0.3, -0.9>": {"offset": 0.5, "form": (0.9, 0.3, -0.9)},
}


@pytest.mark.parametrize("block", CELLULAR_BLOCKS)
def test_cellular_values_match_povray(povray_pattern_values, block):
    points = POINTS + GRID_POINTS
    expected = povray_pattern_values(block, points)
    name = block.split()[0]
    pig = _pig(name, **CELLULAR_BLOCKS[block])
    got = pig.colors(np.array(points, dtype=np.float64))[:, 0]
    np.testing.assert_allclose(got, expected, atol=2e-10)
    assert np.ptp(expected) > 0.2


def _pig(name, **params):
    from tracer.patterns import PatternPigment
    pig = PatternPigment(name, [(0, (0, 0, 0)), (1, (1, 1, 1))])
    for k, v in params.items():
        setattr(pig, k, v)
    return pig


def test_crackle_is_zero_on_cell_faces_and_the_modifiers_change_it():
    """The default crackle (d2 - d1) is 0 half-way between two nuclei; solid is constant in a cell."""
    from tracer.patterns.cellular import nuclei
    a, b = nuclei(np.array([[0, 0, 0], [1, 0, 0]]))
    midpoint = (a + b) / 2
    assert _ours("crackle", [midpoint])[0] == pytest.approx(0.0, abs=1e-12)
    rng = np.random.default_rng(7)
    p = rng.uniform(-3, 3, (500, 3))
    base = _pig("crackle").colors(p)[:, 0]
    assert base.min() >= 0 and base.max() <= 1
    for params in ({"metric": 1.0}, {"offset": 0.3}, {"form": (1, 0, 0)}, {"solid": True}):
        assert not np.allclose(_pig("crackle", **params).colors(p)[:, 0], base), params
    # solid: points near one nucleus share its value
    near = a + rng.uniform(-0.01, 0.01, (20, 3))
    assert np.ptp(_pig("crackle", solid=True).colors(near)[:, 0]) == 0


def test_crackle_modifiers_compile_and_belong_to_crackle(tmp_path):
    from sdl import SceneError, parse_text
    scene = parse_text("#version 3.7;\nsphere { 0, 1 pigment { crackle form <1, 2, 3> metric 3 offset 0.5 solid } }",
                       "t.pov")
    pig = scene.objects[0].texture.pigment
    assert (pig.form, pig.metric, pig.offset, pig.solid) == ((1, 2, 3), 3.0, 0.5, True)
    for text, word in [("bozo solid", "solid"), ("onion metric 2", "metric"), ("crackle agate_turb 1", "agate_turb"),
                       ("granite form <1, 0, 0>", "form"), ("wood offset 1", "offset")]:
        with pytest.raises(SceneError, match=f"t.pov:2:.*'{word}' is a modifier of"):
            parse_text(f"#version 3.7;\nsphere {{ 0, 1 pigment {{ {text} }} }}", "t.pov")


def test_crackle_scene_matches_povray(render_both):
    reference, ours = render_both(SCENES / "45_crackle.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
