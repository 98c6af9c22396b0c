"""Dispersion (``interior { dispersion D dispersion_samples N }``) as POV-Ray 3.7 traces it
(``tracer/dispersion.py``): the hue table transcribed from spectral.cpp, the bands' indices, the
SDL's rules, and a dispersive ball the kernels would otherwise trace, against POV-Ray."""
import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, load_scene, parse_text
from tracer import dispersion, paths
from tracer.prepared_scene import PreparedScene


def test_the_hue_table_is_povrays():
    """74 rows every 5 nm from 375 nm, rising from black to white; spot rows as spectral.cpp has them."""
    table = dispersion.HUE_INTEGRAL
    assert table.shape == (74, 3)
    assert np.all(np.diff(table, axis=0) >= 0)
    assert np.array_equal(table[0], [0, 0, 0]) and np.array_equal(table[-1], [1, 1, 1])
    row = lambda nm: table[int((nm - dispersion.HUE_TABLE_BASE_NM) / dispersion.HUE_TABLE_STEP_NM)]
    assert np.array_equal(row(380), [0.0009, 0.0, 0.0038])
    assert np.array_equal(row(500), [0.0404, 0.0045, 0.7218])
    assert np.array_equal(row(600), [0.1215, 0.6340, 1.0])
    assert np.array_equal(row(730), [0.9947, 1.0, 1.0])


@pytest.mark.parametrize("bands", [2, 3, 7, 12])
def test_the_bands_hues_average_to_the_table_across_the_spectrum(bands):
    """The hues are the table's integral over each band: their mean is its rise from 380 to 730 nm."""
    mean = sum(dispersion.band_hue(b, bands) for b in range(bands)) / bands
    whole = dispersion.hue_integral(730.0) - dispersion.hue_integral(380.0)
    assert np.allclose(mean, whole, atol=1e-6)
    assert np.allclose(dispersion.band_hue(0, 7), 7 * (dispersion.hue_integral(430) - dispersion.hue_integral(380)))


def test_violet_bends_most_and_the_centre_keeps_the_nominal_index():
    """The index of band b is ior * D ** -((wavelength - 555) / 350): sqrt(D) at the violet end."""
    assert dispersion.band_extent(3, 7) == (555.0, 50.0)
    assert np.isclose(dispersion.band_ratio(1.5, 1.3, 3, 7), 1.5)
    violet, red = dispersion.band_ratio(1.5, 1.3, 0, 7), dispersion.band_ratio(1.5, 1.3, 6, 7)
    assert np.isclose(violet, 1.5 * 1.3 ** (150 / 350)) and np.isclose(red, 1.5 * 1.3 ** (-150 / 350))
    # entering from the air the ratios are inverted, the index seen the same
    assert np.isclose(dispersion.band_ratio(1 / 1.5, 1 / 1.3, 0, 7), 1 / violet)


def test_a_split_ray_keeps_its_band():
    """Rays traced under a band are not split again; outside they are."""
    assert dispersion.current_band() is None
    assert dispersion.split_rows(np.array([1.2, 1.0])).tolist() == [True, False]
    with dispersion.monochromatic(0, 5):
        assert dispersion.current_band() == (0, 5)
        assert not dispersion.split_rows(np.array([1.2])).any()
        ratio, dispersive = dispersion.banded_ratio(np.array([1.5, 1.5]), np.array([1.2, 1.0]))
        assert dispersive.tolist() == [True, False] and ratio[1] == 1.5 and ratio[0] > 1.5
    assert dispersion.current_band() is None


def _interior(text):
    scene = parse_text("#declare I = interior { dispersion 1.2 dispersion_samples 4 }\n" + text, "t.pov")
    return scene.objects[0].texture.interior


def test_sdl_keeps_a_dispersion_only_with_an_ior():
    """POV-Ray gives an interior without an ior the air's index and drops its dispersion."""
    assert _interior("sphere { 0, 1 interior { dispersion 1.2 } }").dispersion_ratio == 1.0
    kept = _interior("sphere { 0, 1 interior { I ior 1.5 } }")
    assert (kept.dispersion_ratio, kept.dispersion_samples, kept.ior) == (1.2, 4, 1.5)
    assert _interior("sphere { 0, 1 interior { ior 1.5 dispersion 1.1 } }").dispersion_samples == 7


def test_fewer_than_two_samples_is_povrays_error():
    with pytest.raises(SceneError, match=r"t.pov:1:\d+: Dispersion samples minimum is 2."):
        parse_text("sphere { 0, 1 interior { ior 1.5 dispersion_samples 1.9 } }", "t.pov")


BALL = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at 0 angle 30 }
background { rgb 0 }
plane { z, 3 pigment { gradient x color_map { [0 rgb 0] [0.45 rgb 0] [0.46 rgb 1] [0.54 rgb 1] [0.55 rgb 0] [1 rgb 0] }
        scale 2 translate -x } finish { ambient 1 diffuse 0 } }
sphere { 0, 1.2 pigment { rgbf 1 } finish { ambient 0 diffuse 0 } interior { ior 1.3 dispersion 1.1 } }
"""


def test_a_dispersive_ball_matches_povray(render_both, tmp_path):
    """A scene the kernels would trace whole goes to numpy for its dispersion, and matches POV-Ray
    (the ball is coloured band by band: ignoring the dispersion, 37% of the pixels differ at 160x120)."""
    scene = tmp_path / "dispersive_ball.pov"
    scene.write_text(BALL)
    assert not paths.supports(PreparedScene(load_scene(scene, width=16, height=12)))
    reference, ours = render_both(scene, 80, 60)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


NESTED = """camera { location <0, 0, -5> look_at 0 }
sphere { 0, 2 pigment { rgbf 1 } interior { ior 1.5 dispersion 1.2 dispersion_samples 9 } }
sphere { <0.5, 0, 0>, 1 pigment { rgbf 1 } interior { ior 2.0 dispersion 1.1 dispersion_samples 4 } }
"""


def test_the_lists_of_interiors_decide_the_ratio_of_dispersions_and_the_bands():
    """(A (B B) A): into A 1/Da in A's bands, into B Da/Db in B's, out of B into A Db/Da in the larger
    count of the two, out of A Da; leaving the overlap of (A (B A) B) does not disperse."""
    ps = PreparedScene(parse_text(NESTED, width=4, height=3))
    lists = ps.interior_lists
    a, b = (ps.scene.objects[k].texture_id for k in range(2))
    table = dispersion.interior_dispersions(ps.table.interiors)

    def cross(code, tex):
        beyond, _, _ = lists.crossing(np.array([code]), np.array([tex]))
        ratio, bands = lists.dispersion_crossing(np.array([code]), np.array([tex]), table)
        return int(beyond[0]), float(ratio[0]), int(bands[0])

    in_a, ratio, bands = cross(0, a)
    assert ratio == pytest.approx(1 / 1.2) and bands == 9
    in_ab, ratio, bands = cross(in_a, b)
    assert ratio == pytest.approx(1.2 / 1.1) and bands == 4
    back, ratio, bands = cross(in_ab, b)
    assert back == in_a and ratio == pytest.approx(1.1 / 1.2) and bands == 9
    _, ratio, bands = cross(back, a)
    assert ratio == pytest.approx(1.2) and bands == 9
    _, ratio, _ = cross(in_ab, a)                   # A left while in B: the overlap
    assert ratio == 1.0


def test_one_medium_at_a_time_enters_and_leaves():
    """Without lists of interiors: from the air into interior 0 by 1/D0, out of it by D0, from 1 into 0 by D1/D0."""
    table = (np.array([1.2, 1.1, 1.0]), np.array([5, 3, 7]))
    ratio, bands = dispersion.crossing_dispersion(table, np.array([0, 0, 0]), np.array([-1, 0, 1]))
    assert np.allclose(ratio, [1 / 1.2, 1.2, 1.1 / 1.2]) and bands.tolist() == [5, 5, 5]
