"""The tilings (brick, hexagon, square, triangular): tile values against POV-Ray, and their colour lists."""
from __future__ import annotations

import numpy as np
import pytest

from compare.metrics import difference_metrics

from test_patterns import POINTS, SCENES

RNG_POINTS = [tuple(p) for p in np.random.default_rng(3).uniform(-12, 12, (60, 3))]


def _raw(name, points, **params):
    """The pattern's own values (tile indices), before any colour map."""
    from tracer.patterns import PATTERNS, PatternPigment
    pig = PatternPigment(name)
    for k, v in params.items():
        setattr(pig, k, v)
    return PATTERNS[name].value(np.array(points, dtype=np.float64), pig, 2)


@pytest.mark.parametrize("block, name, params", [
    ("hexagon", "hexagon", {}),
    ("brick", "brick", {}),
    ("brick brick_size <1.1, 0.6, 0.8> mortar 0.1", "brick", {"brick_size": (1.1, 0.6, 0.8), "mortar": 0.1 - 2e-10}),
])
def test_tile_values_match_povray(povray_pattern_values, block, name, params):
    """POV-Ray's pattern function gives the tile index itself (0, 1 or 2): so must ours."""
    points = POINTS + RNG_POINTS
    expected = povray_pattern_values(block, points)
    np.testing.assert_array_equal(_raw(name, points, **params), expected)
    assert len(set(expected)) == (3 if name == "hexagon" else 2)


def test_square_colours_the_unit_squares_by_parity():
    """0 at even x and z, 1 at odd z, 3 at odd x, 2 at both; the same along y."""
    pts = [(0.5, 0, 0.5), (0.5, 7, 1.5), (1.5, -3, 0.5), (1.5, 0, 1.5), (-0.5, 0, -0.5), (-1.5, 0, 0.5)]
    assert _raw("square", pts).tolist() == [0, 1, 3, 2, 2, 0]


def test_triangular_has_six_colours_and_neighbours_differ():
    """Six values, each 0..5; the three triangles across the edges of one are other colours."""
    rng = np.random.default_rng(5)
    p = rng.uniform(-10, 10, (4000, 3))
    v = _raw("triangular", p)
    assert set(v.tolist()) == {0, 1, 2, 3, 4, 5}
    # the triangle with vertices (0,0), (1,0), (0.5, sqrt3/2): its centre and points just across each edge
    h = np.sqrt(3) / 2
    centre = np.array([0.5, 0.0, h / 3])
    across = [(0.5, 0, -0.05), (0.2, 0, h * 0.4 + 0.1), (0.8, 0, h * 0.4 + 0.1)]
    inside = _raw("triangular", [centre])[0]
    assert all(_raw("triangular", [a])[0] != inside for a in across)


def test_tiling_colour_lists_compile(tmp_path):
    """Given colours fill the tiles from 0; the rest keep POV-Ray's defaults; too many is an error."""
    from sdl import SceneError, parse_text
    scene = parse_text("#version 3.7;\nsphere { 0, 1 pigment { hexagon color rgb 1, color rgb 0.5 scale 2 } }", "t.pov")
    pig = scene.objects[0].texture.pigment
    assert pig.pattern == "hexagon" and pig.frequency == 0.0
    assert pig.color_map.values.tolist() == [0, 1, 2]
    assert pig.color_map.colors[:, 0].tolist() == [1, 0.5, 1] and pig.color_map.colors[2, 1] == 0
    brick = parse_text("#version 3.7;\nsphere { 0, 1 pigment { brick brick_size <1, 2, 3> mortar 0.2 } }", "t.pov")
    pig = brick.objects[0].texture.pigment
    assert pig.brick_size == (1, 2, 3) and pig.mortar == pytest.approx(0.2)
    with pytest.raises(SceneError, match="at most 4 colours"):
        parse_text("#version 3.7;\nsphere { 0, 1 pigment { square rgb 1, rgb 2, rgb 3, rgb 4, rgb 5 } }", "t.pov")
    with pytest.raises(SceneError, match="'mortar' is a modifier of brick only"):
        parse_text("#version 3.7;\nsphere { 0, 1 pigment { hexagon mortar 0.2 } }", "t.pov")


def test_tilings_scene_matches_povray(render_both):
    reference, ours = render_both(SCENES / "47_tilings.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
