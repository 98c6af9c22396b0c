"""Maps written out of order: a colour map gives what POV-Ray's Search_Blend_Map finds in the
entries as written (tracer/patterns/maps.as_searched); pigment, normal, slope and texture maps of
a pattern are refused by name; an average's weights may come in any order."""
import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer.patterns.maps import ColorMap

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


@pytest.mark.parametrize("body, name", [
    ("pigment { bozo pigment_map { [0.8 rgb 1] [0.2 rgb 0] } }", "pigment_map"),
    ("normal { bozo normal_map { [0.8 bumps] [0.2 dents] } }", "normal_map"),
    ("normal { bozo slope_map { [0.8 <1, 0>] [0.2 <0, 1>] } }", "slope_map"),
    ("texture { bozo texture_map { [0.8 pigment { rgb 1 }] [0.2 pigment { rgb 0 }] } }", "texture_map"),
])
def test_other_maps_out_of_order_are_refused_by_name(body, name):
    with pytest.raises(SceneError, match=f"t.pov:2:\\d+: a {name} with entries out of order is not supported yet"):
        parse_text(f"#version 3.7;\nplane {{ z, 0 {body} }}", "t.pov")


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
