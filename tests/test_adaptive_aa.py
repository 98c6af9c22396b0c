"""Antialiasing method 2 (+AM2): against POV-Ray's recursion (tests/oracles/adaptive_aa.py)
and against POV-Ray's own +AM2 renders.

POV-Ray's jitter in method 2 is its deterministic Jitter2d (a hash of the sample point), so
jittered renders are compared pixel for pixel like unjittered ones.
"""
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from compare.metrics import difference_metrics
from compare.options import OptionsError, RenderOptions, parse
from compare.povc import render_uint8
from compare.povray import render_reference
from oracles import adaptive_aa as oracle
from tracer import adaptive_aa
from tracer.antialias import Antialias, colour_distance
from tracer.jitter import jitter2d

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "90_adaptive_aa.pov"


def _picture(x, y):
    """A test picture (N, 4): a disc's hard edge, stripes and a transmittance step."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    disc = (x - 7.3) ** 2 + (y - 5.1) ** 2 < 9.0
    stripes = np.floor(x * 1.7 + y * 0.6) % 2
    out = np.zeros((len(x), 4))
    out[:, 0] = np.where(disc, 0.9, 0.1 + 0.3 * stripes)
    out[:, 1] = 0.5 * stripes
    out[:, 2] = np.where(disc, 0.2, 0.7)
    out[:, 3] = np.where(x > 11.2, 0.5, 0.0)
    return out


@pytest.fixture
def traced(monkeypatch):
    """Method 2 on :func:`_picture` instead of a scene; returns the points it traced."""
    points = []

    def trace_pixels(ps, width, height, px, py):
        points.extend(zip(np.asarray(px).tolist(), np.asarray(py).tolist()))
        return _picture(px, py)

    monkeypatch.setattr(adaptive_aa, "trace_pixels", trace_pixels)
    return points


PS = SimpleNamespace(settings=SimpleNamespace(assumed_gamma=1.0, gamma_correction=False))


@pytest.mark.parametrize("depth", [1, 2, 3, 4])
@pytest.mark.parametrize("jitter", [0.0, 1.0, 0.4])
@pytest.mark.parametrize("threshold", [0.1, 0.3])
def test_method_2_is_povrays_recursion(traced, depth, jitter, threshold):
    """Every pixel equals POV-Ray's per-pixel recursion, and no point is traced twice."""
    rows, cols = np.arange(1, 11), np.arange(2, 15)
    aa = Antialias(threshold, depth, jitter, method=2)
    ours, split = adaptive_aa.adaptive_supersample(PS, 20, 16, rows, cols, aa)
    expected = oracle.image(lambda x, y: _picture([x], [y])[0], colour_distance, rows, cols,
                            depth, threshold, jitter, lambda x, y: (float(jitter2d(x, y)[0]),
                                                                    float(jitter2d(x, y)[1])))
    np.testing.assert_allclose(ours, expected, rtol=0, atol=1e-12)
    assert len(traced) == len(set(traced))
    if depth > 1:
        assert 0 < split < len(rows) * len(cols)
    else:
        assert split == 0 and len(traced) == (len(rows) + 1) * (len(cols) + 1)


def test_long_lists_of_squares_are_settled_in_parts(traced, monkeypatch):
    """Squares split a few at a time (memory bound) give the same pixels."""
    monkeypatch.setattr(adaptive_aa, "MAX_SQUARES", 7)
    rows, cols = np.arange(0, 8), np.arange(3, 14)
    aa = Antialias(0.1, 4, 1.0, method=2)
    ours, _ = adaptive_aa.adaptive_supersample(PS, 20, 16, rows, cols, aa)
    expected = oracle.image(lambda x, y: _picture([x], [y])[0], colour_distance, rows, cols,
                            4, 0.1, 1.0, lambda x, y: (float(jitter2d(x, y)[0]),
                                                       float(jitter2d(x, y)[1])))
    np.testing.assert_allclose(ours, expected, rtol=0, atol=1e-12)


def test_a_flat_picture_is_its_corners(monkeypatch):
    """Where nothing differs only the corners are traced, and a pixel is their mean."""
    calls = []

    def trace_pixels(ps, width, height, px, py):
        calls.append(len(px))
        return np.column_stack([np.asarray(px) * 0 + 0.25, np.zeros((len(px), 3))])

    monkeypatch.setattr(adaptive_aa, "trace_pixels", trace_pixels)
    image, split = adaptive_aa.adaptive_supersample(PS, 8, 6, np.arange(6), np.arange(8),
                                                    Antialias(0.0001, 4, 1.0, method=2))
    assert calls == [7 * 9] and split == 0
    assert np.all(image[..., 0] == 0.25)


def test_antialias_gamma_changes_what_differs():
    """+AG: a dark step is under the threshold at gamma 1 and over it at POV-Ray's 2.5."""
    a, b = np.array([0.01, 0.01, 0.01, 0.0]), np.array([0.05, 0.05, 0.05, 0.0])
    assert colour_distance(a, b, 1.0, 1.0) < 0.3 <= colour_distance(a, b, 1.0, 2.5)
    assert colour_distance(a, b, 1.0, 0.0) == pytest.approx(0.12)
    # POV-Ray 3.7.0.10 draws +AG0 and +AG-2 pixel for pixel as +AG1 (measured)
    assert colour_distance(a, b, 1.0, -2.0) == colour_distance(a, b, 1.0, 1.0)


@pytest.mark.parametrize("args, method, depth, jitter, gamma", [
    (["+A0.3", "+AM2"], 2, 3, 1.0, 2.5),
    (["+A", "+AM2", "+R4", "-J"], 2, 4, 0.0, 2.5),
    (["Antialias=on", "Sampling_Method=2", "Antialias_Depth=2", "Jitter_Amount=0.5"],
     2, 2, 0.5, 2.5),
    (["+A", "+AM9", "+AG1.8"], 2, 3, 1.0, 1.8),          # POV-Ray clips the method to 2
    (["+A", "+AM1", "Antialias_Gamma=2.2"], 1, 3, 1.0, 2.2),
])
def test_sampling_method_options(args, method, depth, jitter, gamma):
    aa = parse(args).antialias_settings()
    assert (aa.method, aa.depth, aa.jitter, aa.gamma) == (method, depth, jitter, gamma)
    assert "+AM" in " ".join(parse(args).povray_args())        # POV-Ray gets the same


def test_sampling_method_0_is_no_antialiasing():
    assert parse(["+A0.3", "+AM0"]).antialias_settings() is None


@pytest.mark.parametrize("args, message", [
    (["+AM"], "+AM needs a whole number"),
    (["Sampling_Method=two"], "Sampling_Method= needs a whole number"),
    (["+AGx"], "+AG needs a number"),
    (["+AGsRGB"], "+AG needs a number"),               # POV-Ray: "Failed to parse"
])
def test_bad_sampling_options(args, message):
    with pytest.raises(OptionsError, match=message.replace("+", r"\+")):
        parse(args)


@pytest.mark.parametrize("threshold", [0.1, 0.3])
@pytest.mark.parametrize("depth", [2, 4])
@pytest.mark.parametrize("jitter", ["-J", "+J"])
def test_method_2_matches_povray(povray, threshold, depth, jitter):
    """scenes/90_adaptive_aa.pov at 320x240 +AM2: >= 99.5% of pixels within 2/255 (measured:
    100% at every setting but +R4 +J, one pixel off by 3/255)."""
    opts = RenderOptions(width=320, height=240, antialias=threshold,
                         extra=("+AM2", f"+R{depth}", jitter))
    reference = render_reference(SCENE, opts).image
    ours, stats = render_uint8(SCENE, opts)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert stats["supersampled_pixels"] > 0


@pytest.mark.parametrize("scene, extra", [
    (SCENE, ("+AM2", "+R3", "+J0.5")),             # Jitter_Amount
    (SCENE, ("+AM2", "+R3", "+AG1.0")),            # Antialias_Gamma: linear comparisons
    (SCENE, ("+AM2", "+R3", "+AG0")),
    (SCENE, ("+AM2", "+R3", "-J", "+AG-2")),       # as +AG1 in POV-Ray (no gamma curve)
    (SCENE, ("+AM1", "+R3", "+AG1.6")),            # method 1 takes +AG too
    (SCENE, ("+AM2", "+R1")),                      # no split: the mean of the corners
    (SCENE.parent / "28_glass.pov", ("+AM2", "+R3")),   # CSG: the numpy path
])
def test_method_2_settings_match_povray(povray, scene, extra):
    """At 160x120 (measured: 100% of pixels within 2/255 but +AM1 +AG1.6, 99.995%)."""
    opts = RenderOptions(width=160, height=120, antialias=0.3, extra=extra)
    m = difference_metrics(render_reference(scene, opts).image, render_uint8(scene, opts)[0])
    assert m["pct_within_2_255"] >= 99.5, m


def test_method_2_is_not_method_1(povray):
    """The two methods differ in POV-Ray, and povc follows each (so the test above is no
    method 1 render passing by chance)."""
    m1 = RenderOptions(width=160, height=120, antialias=0.3, extra=("-J",))
    m2 = RenderOptions(width=160, height=120, antialias=0.3, extra=("+AM2", "-J"))
    ours_1, _ = render_uint8(SCENE, m1)
    ours_2, _ = render_uint8(SCENE, m2)
    assert difference_metrics(ours_1, ours_2)["pct_within_2_255"] < 99
    assert difference_metrics(render_reference(SCENE, m2).image, ours_2)["pct_within_2_255"] >= 99.5


def test_bands_by_method_2_equal_the_whole_render():
    """The cluster's bands of rows, +AM2, put together are the whole render bit for bit."""
    from compare.povc import load
    from tracer.bands import assemble, band_rows, render_band
    from tracer.scheduler import render_image

    opts = parse(["+W40", "+H260", "+A0.1", "+AM2", "+R3"])
    model = load(SCENE, opts)
    aa = opts.antialias_settings()
    whole, stats = render_image(model, 40, 260, workers=1, antialias=aa)
    parts = [render_band(model, 40, 260, a, b, antialias=aa)[0] for a, b in band_rows(260)]
    assert len(parts) == 3 and stats["supersampled_pixels"] > 0
    assert np.array_equal(assemble(model, parts), whole)


def test_an_area_by_method_2_is_those_pixels_of_the_whole_render():
    """A partial render's pixels (+SC +EC +SR +ER) are the whole render's, the rest black."""
    from compare.povc import load
    from tracer.scheduler import render_image

    opts = parse(["+W48", "+H36", "+A0.3", "+AM2", "+R2"])
    model = load(SCENE, opts)
    whole, _ = render_image(model, 48, 36, workers=1, antialias=opts.antialias_settings())
    part, _ = render_image(model, 48, 36, workers=1, antialias=opts.antialias_settings(),
                           area=(5, 30, 7, 41))
    assert np.array_equal(part[5:30, 7:41], whole[5:30, 7:41])
    part[5:30, 7:41] = 0
    assert not part.any()


def test_threads_share_method_2_batches_and_change_nothing(monkeypatch):
    """With two threads sharing each batch (compiled path), the picture and the ray count are
    those of one thread."""
    from compare.povc import load
    from tracer import scheduler

    monkeypatch.setattr(scheduler.PointThreads, "SLICE", 64)
    opts = parse(["+W48", "+H36", "+A0.1", "+AM2", "+R3"])
    model = load(SCENE, opts)
    one, stats_one = scheduler.render_image(model, 48, 36, workers=1,
                                            antialias=opts.antialias_settings())
    two, stats_two = scheduler.render_image(model, 48, 36, workers=2,
                                            antialias=opts.antialias_settings())
    assert stats_two["compiled_paths"]
    assert np.array_equal(one, two) and stats_one["rays"] == stats_two["rays"] > 48 * 36
