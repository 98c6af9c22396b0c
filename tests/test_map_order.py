"""Maps written out of order: a colour map gives what POV-Ray's Search_Blend_Map finds in the
entries as written (tracer/patterns/maps.as_searched); pigment, normal, slope and texture maps
keep their entries as written and blend the two POV-Ray's search finds (POV-Ray neither sorts
nor warns); an average's weights may come in any order."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer.patterns.maps import ColorMap, blend_entries

from compare.metrics import difference_metrics


def _searched(entries, x):
    """POV-Ray's search of entries as written (an oracle: its loop, one value at a time)."""
    values = [v for v, _ in entries]
    if x >= values[-1]:
        return np.asarray(entries[-1][1], float)
    i = next(k for k, v in enumerate(values) if x <= v)
    if i == 0:
        return np.asarray(entries[0][1], float)
    t = (x - values[i - 1]) / (values[i] - values[i - 1])
    return (1 - t) * np.asarray(entries[i - 1][1], float) + t * np.asarray(entries[i][1], float)


def test_a_colour_map_out_of_order_is_searched_as_written():
    entries = [(0.3, (1, 0, 0, 0, 0)), (0.7, (0, 0, 1, 0, 0)), (0.5, (0, 1, 0, 0, 0)), (0.6, (1, 1, 1, 0, 0)),
               (0.1, (1, 1, 0, 0, 0)), (0.95, (0, 1, 1, 0, 0)), (0.4, (1, 0, 1, 0, 0))]
    x = np.random.default_rng(5).uniform(-0.2, 1.2, 400)
    ours = ColorMap(entries)(x)
    np.testing.assert_allclose(ours, [_searched(entries, v) for v in x], atol=1e-12)


def test_the_search_finds_povrays_entries_in_any_order():
    """``blend_entries`` (which every map but the colour map uses) on entries as written: the
    entry at or above the value and the one written before it, as Search_Blend_Map's loop."""
    values = np.array([0.3, 0.7, 0.5, 0.6, 0.1, 0.95, 0.4])
    x = np.random.default_rng(7).uniform(-0.2, 1.2, 300)
    prev, cur, frac = blend_entries(values, x)
    for v, p, c, f in zip(x, prev, cur, frac):
        want_c = len(values) - 1 if v >= values[-1] else next(k for k, w in enumerate(values) if v <= w)
        want_p = want_c if (v >= values[-1] or want_c == 0 or v == values[want_c]) else want_c - 1
        assert (p, c) == (want_p, want_c)
        if p != c:
            assert np.isclose(f, (v - values[p]) / (values[c] - values[p]))


MAPS_OUT_OF_ORDER = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -4> look_at 0 }
light_source { <-3, 4, -6> rgb 1 }
#declare P = pigment { gradient x pigment_map { [0.2 rgb <1, 0, 0>] [0.6 checker rgb 1 rgb 0 scale 0.1]
                       [0.4 rgb <0, 1, 0>] [0.9 rgb <0, 0, 1>] } }
#declare N = normal { gradient x normal_map { [0.3 bumps 1 scale 0.1] [0.7 dents 1 scale 0.1] [0.5 ripples 1 scale 0.2] [1 quilted 1 scale 0.1] } }
#declare S = normal { gradient x 2 slope_map { [0.2 <0, 1>] [0.7 <1, 0>] [0.4 <0, 0>] [1 <0.5, -1>] } scale 0.5 }
#declare T = texture { gradient x texture_map {
    [0.25 pigment { rgb <0, 1, 1> } normal { bumps 1 scale 0.05 }] [0.7 pigment { rgb <1, 1, 0> } finish { phong 1 }]
    [0.45 pigment { brick rgb 0 rgb <1, 0.5, 0> scale 0.05 }] [1 pigment { rgb 1 }] } }
box { <-2, 0, 0>, <0, 1.5, 1> pigment { P } finish { ambient 0.2 diffuse 0.8 } }
box { <0, 0, 0>, <2, 1.5, 1> pigment { rgb 0.8 } normal { N } finish { ambient 0.1 diffuse 0.9 } }
box { <-2, -1.5, 0>, <0, 0, 1> pigment { rgb 0.8 } normal { S } finish { ambient 0.1 diffuse 0.9 } }
box { <0, -1.5, 0>, <2, 0, 1> texture { T translate 0.02 * y } }
"""


def test_maps_out_of_order_match_povray(render_both, tmp_path):
    """A pigment_map, normal_map, slope_map and texture_map each written out of order."""
    path = tmp_path / "maps_out_of_order.pov"
    path.write_text(MAPS_OUT_OF_ORDER)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_an_averages_weights_may_come_in_any_order():
    parse_text("#version 3.7;\nplane { z, 0 pigment { average pigment_map { [3 rgb 1] [1 rgb 0] } } }", "t.pov")


def test_a_colour_map_out_of_order_matches_povray(render_both, tmp_path):
    path = tmp_path / "map_order.pov"
    path.write_text("#version 3.7;\nglobal_settings { assumed_gamma 1 }\ncamera { location -3 * z look_at 0 }\n"
                    "plane { z, 0 pigment { gradient x color_map { [0.3 rgb <1, 0, 0>] [0.7 rgb <0, 0, 1>] "
                    "[0.5 rgb <0, 1, 0>] [0.6 rgb 1] [0.1 rgb <1, 1, 0>] [0.95 rgb <0, 1, 1>] [0.4 rgb <1, 0, 1>] } "
                    "scale 2 translate -x } finish { ambient 1 diffuse 0 } }\n")
    reference, ours = render_both(path, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
