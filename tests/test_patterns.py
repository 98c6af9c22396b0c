"""Pattern pigments: bozo & co. with colour maps, turbulence and their SDL, against POV-Ray."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics

SCENES = Path(__file__).resolve().parent.parent / "scenes"

# negative integers (lattice corners), far-away points, and points in between
POINTS = [(-1, -1, -1), (-2, 0, 3), (-3, -7, -11), (0, 0, 0), (1, 2, 3), (-0.5, -0.25, -4.75),
          (0.3, 0.7, 0.1), (4095.5, 1, 2), (-4096.25, 3, 1), (10000.3, -20000.7, 30000.1),
          (-123456.789, 98765.4321, -5555.5), (1e6 + 0.37, -1e6 - 0.61, 2.5), (7.77, -8.88, 9.99)]


def _ours(pattern, points, **kw):
    from tracer.patterns import PatternPigment
    pig = PatternPigment(pattern, [(0, (0, 0, 0)), (1, (1, 1, 1))], **kw)
    return pig.colors(np.array(points, dtype=np.float64))[:, 0]


@pytest.mark.parametrize("pattern", ["bozo", "granite", "wrinkles", "dents", "leopard"])
def test_pattern_values_match_povray(povray_pattern_values, pattern):
    expected = povray_pattern_values(pattern, POINTS)
    np.testing.assert_allclose(_ours(pattern, POINTS), expected, atol=2e-6)


def test_bozo_with_turbulence_matches_povray(povray_pattern_values):
    expected = povray_pattern_values("bozo turbulence <0.6, 0.3, 0.2> octaves 4 omega 0.6 lambda 2.5", POINTS)
    ours = _ours("bozo", POINTS, turbulence=(0.6, 0.3, 0.2), octaves=4, omega=0.6, lam=2.5)
    np.testing.assert_allclose(ours, expected, atol=2e-6)


def test_patterns_scene_matches_povray(render_both):
    reference, ours = render_both(SCENES / "35_patterns.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


def _load(tmp_path, body):
    from sdl.loader import load_scene
    path = tmp_path / "s.pov"
    path.write_text("#version 3.7;\ncamera { location -5 look_at 0 }\n" + body)
    return load_scene(str(path), width=8, height=6)


def test_colour_maps_declared_referenced_and_old_form(tmp_path):
    from tracer.patterns import PatternPigment
    scene = _load(tmp_path, """
        #declare M = colour_map { [0 rgb 0] [0.5, 1 color rgb 0.5 color rgb <1, 0, 0>] }
        #declare M2 = M;
        sphere { 0, 1 pigment { granite color_map { M2 } turbulence 0.5 frequency 2 phase 0.1
                                noise_generator 1 scale 2 } }
    """)
    pig = scene.objects[0].texture.pigment
    assert isinstance(pig, PatternPigment) and pig.pattern == "granite"
    assert pig.color_map.values.tolist() == [0, 0.5, 1]
    assert pig.color_map.colors[2][:3].tolist() == [1, 0, 0]
    assert pig.turbulence.tolist() == [0.5] * 3 and pig.frequency == 2 and pig.phase == pytest.approx(0.1)
    assert pig.noise_generator == 1


def test_gradient_takes_a_vector(tmp_path):
    scene = _load(tmp_path, "plane { y, 0 pigment { gradient <1, 0, 1> color_map { [0 rgb 1] [1 rgb 0] } } }")
    assert scene.objects[0].texture.pigment.vector.tolist() == [1, 0, 1]


def test_compiled_colour_map_equals_numpy():
    """The kernels' map lookup blends as the numpy oracle's does: below, above, at and between the
    entries, across a sharp step (two entries at one value), and for nan; the entries around each
    value (what pigment, normal and texture maps blend) are the oracle's too."""
    from tracer.patterns import ColorMap, blend_entries
    from oracles import maps as oracle_maps
    cmap = ColorMap([(0.2, (1, 0, 0)), (0.5, (0, 1, 0, 0.5)), (0.5, (0, 0, 1)), (0.9, (1, 1, 1, 0, 0.3))])
    value = np.concatenate([np.linspace(-0.5, 1.5, 401), [0.2, 0.5, 0.9, np.nan]])
    got = cmap(value)
    assert np.array_equal(got, oracle_maps.color_map(cmap.values, cmap.colors, value), equal_nan=True)
    assert np.isnan(got[-1]).all() and not np.isnan(got[:-1]).any()
    for keys in (cmap.values, np.array([0.3]), np.array([0.0, 0.0, 1.0])):
        for mine, theirs in zip(blend_entries(keys, value), oracle_maps.blend_entries(keys, value)):
            assert np.array_equal(mine, theirs, equal_nan=True)
    assert blend_entries(cmap.values, value.reshape(5, 81))[2].shape == (5, 81)


def _grammar_words(rule):
    """The keywords of a grammar rule whose alternatives are one keyword each (``pattern_name``)."""
    from sdl.lexer import terminal_text, token_parser
    text = terminal_text()
    words = set()
    for r in token_parser().rules:
        if r.origin.name == rule:
            assert len(r.expansion) == 1 and r.expansion[0].is_term, (rule, r.expansion)
            words.add(text[r.expansion[0].name])
    assert words, f"the grammar has no rule {rule!r}"
    return words


def test_grammar_pattern_names_are_the_registry():
    """The grammar's pattern names are the registered patterns, both ways; those that take a vector
    are exactly ``vector_pattern_name``'s."""
    from sdl.lexer import token_parser
    from tracer.patterns import PATTERNS
    plain = _grammar_words("pattern_name") | _grammar_words("tiling_pattern_name") | _grammar_words("arms_pattern_name")
    # the function pattern is a whole function { ... } (one FUNCTION_LIT token), pigment_pattern a block
    rules = token_parser().rules
    assert any(r.alias == "pigment_function_pattern" and [t.name for t in r.expansion] == ["FUNCTION_LIT"]
               for r in rules)
    assert any(r.origin.name == "pigment_pattern_block" for r in rules)
    plain |= {"function", "pigment_pattern"}
    # the patterns with a syntax of their own (special_pattern: mandel <n>, object { ... }, ...) by their keyword
    special = {r.alias: r.expansion[0].name for r in rules if r.origin.name == "special_pattern"}
    from sdl.lexer import terminal_text
    plain |= {terminal_text()[t] for t in special.values()}
    assert len(special) >= 7
    vector = _grammar_words("vector_pattern_name")
    assert not plain & vector
    assert (plain | vector) - set(PATTERNS) == set(), "named in sdl/grammar.lark but not registered"
    assert set(PATTERNS) - (plain | vector) == set(), "registered but not in sdl/grammar.lark"
    assert vector == {name for name, p in PATTERNS.items() if p.vector}, "vector=True but not vector_pattern_name"


@pytest.fixture
def registered():
    """Patterns registered by a test, removed after it."""
    from tracer.patterns import PATTERNS
    before = dict(PATTERNS)
    yield
    PATTERNS.clear()
    PATTERNS.update(before)


def test_a_registered_function_is_a_pattern(registered):
    """One registered function is a pattern pigment: its default map, wave and params, and the warp."""
    from tracer.patterns import PatternPigment, pattern

    @pattern("povc_test_x", default_map=[(0, (0, 0, 0)), (2, (1, 1, 1))], wave="triangle", params={"k": 0.5})
    def _x(p, pigment, gen):
        return pigment.k * p[:, 0]

    pig = PatternPigment("povc_test_x", frequency=0.0)
    assert pig.k == 0.5 and pig.wave == "triangle"
    got = pig.colors(np.array([[0.2, 0, 0], [0.6, 5, 5]]))
    # values 0.1 and 0.3, through the triangle wave 0.2 and 0.6, half-way along the map from 0 to 2
    assert np.allclose(got[:, 0], [0.1, 0.3])
    warped = PatternPigment("povc_test_x", frequency=0.0, turbulence=0.5).colors(np.array([[0.2, 0, 0]]))
    assert not np.allclose(warped, got[:1])


def test_a_pattern_is_registered_once(registered):
    from tracer.patterns import pattern
    with pytest.raises(ValueError, match="registered twice"):
        pattern("bozo")(lambda p, pigment, gen: p[:, 0])
    with pytest.raises(ValueError, match="turbulence"):
        pattern("povc_test_y", turbulence="sometimes")


def test_an_unknown_pattern_lists_the_known_ones():
    from tracer.patterns import PatternPigment
    with pytest.raises(ValueError, match="unknown pattern 'plaid'.*granite"):
        PatternPigment("plaid")


def test_position_patterns_scene_matches_povray(render_both):
    reference, ours = render_both(SCENES / "46_position_patterns.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


def test_gradient_vector_is_normalised_as_in_povray(povray_pattern_values):
    """POV-Ray normalises gradient's vector when it parses it: <1, 1, 1> is the unit diagonal."""
    expected = povray_pattern_values("gradient <1, 1, 1>", POINTS)
    got = _ours("gradient", POINTS, vector=np.array([1.0, 1.0, 1.0]))
    np.testing.assert_allclose(got, expected, atol=2e-6)


@pytest.mark.parametrize("block, name, settings", [
    ("radial", "radial", {}),
    ("radial frequency 3 phase 0.2", "radial", {"frequency": 3.0, "phase": 0.2}),
    ("planar", "planar", {}), ("spherical", "spherical", {}), ("cylindrical", "cylindrical", {}),
    ("boxed", "boxed", {}),
    ("quilted", "quilted", {}),
    ("quilted control0 0.3 control1 0.8", "quilted", {"control0": 0.3, "control1": 0.8}),
])
def test_position_pattern_values_match_povray(povray_pattern_values, block, name, settings):
    """The position patterns' values, POV-Ray's default frequency (none for quilted) and single-precision
    settings included, at points near the origin (where the density shapes are not 0)."""
    points = [(0.1, 0.2, 0.3), (-0.4, 0.05, 0.6), (0.7, -0.2, -0.1), (0.0005, 0.9, -0.0002), (-0.3, -0.6, 0.2),
              (2.5, -1.25, 3.75), (-2.0, 3.0, -1.0)] + POINTS
    expected = povray_pattern_values(block, points)
    from tracer.patterns import PatternPigment
    pig = PatternPigment(name, [(0, (0, 0, 0)), (1, (1, 1, 1))])
    for k, v in settings.items():
        setattr(pig, k, v)
    got = pig.colors(np.array(points, dtype=np.float64))[:, 0]
    np.testing.assert_allclose(got, expected, atol=2e-10)
    assert np.ptp(expected) > 0.3


@pytest.mark.parametrize("block, name, settings", [
    ("spiral1 3", "spiral1", {"arms": 3}),
    ("spiral2 5", "spiral2", {"arms": 5}),
    ("spiral1 2 turbulence 0.4 octaves 3", "spiral1", {"arms": 2, "turbulence": 0.4, "octaves": 3}),
    ("spiral2 4 turbulence <0.3, 0.1, 0.2>", "spiral2", {"arms": 4, "turbulence": (0.3, 0.1, 0.2)}),
])
def test_spiral_values_match_povray(povray_pattern_values, block, name, settings):
    """The spirals' values, with their default triangle wave and their turbulence taken twice."""
    from tracer.patterns import PatternPigment
    expected = povray_pattern_values(block, POINTS)
    arms = settings.pop("arms")
    pig = PatternPigment(name, [(0, (0, 0, 0)), (1, (1, 1, 1))], **settings)
    pig.arms = arms
    got = pig.colors(np.array(POINTS, dtype=np.float64))[:, 0]
    np.testing.assert_allclose(got, expected, atol=2e-10)
    assert np.ptp(expected) > 0.3


def test_spirals_scene_matches_povray(render_both):
    reference, ours = render_both(SCENES / "48_spirals.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
