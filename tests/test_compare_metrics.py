"""Difference metrics on synthetic images with known answers, and verdicts."""
import math

import numpy as np
import pytest

from compare.images import amplified_difference
from compare.metrics import FAILURE, PASS, WARNING, difference_metrics, verdict


def grey(value, h=10, w=10):
    return np.full((h, w, 3), value, dtype=np.uint8)


def test_identical_images():
    m = difference_metrics(grey(100), grey(100))
    assert m["max_abs"] == 0 and m["mean_abs"] == 0 and m["rmse"] == 0
    assert math.isinf(m["psnr"])
    assert m["pct_over_1_255"] == 0 and m["pct_over_2_255"] == 0
    assert m["pct_within_2_255"] == 100 and m["pixels"] == 100


def test_uniform_offset_in_one_channel():
    a, b = grey(100), grey(100)
    b[..., 1] += 2
    m = difference_metrics(a, b)
    assert m["max_abs"] == 2
    assert m["mean_abs"] == pytest.approx(2 / 3)
    assert m["rmse"] == pytest.approx(math.sqrt(4 / 3))
    assert m["psnr"] == pytest.approx(10 * math.log10(255 ** 2 / (4 / 3)))
    assert m["pct_over_1_255"] == 100      # every pixel differs by 2 > 1
    assert m["pct_over_2_255"] == 0        # ... but none by more than 2
    assert m["pct_within_2_255"] == 100


def test_percentages_count_pixels_not_channels():
    a, b = grey(0), grey(0)
    b[0, 0] = (3, 3, 3)        # one pixel, all channels off by 3
    b[0, 1, 2] = 3             # another pixel, one channel off by 3
    b[0, 2, 0] = 2             # within the bound
    m = difference_metrics(a, b)
    assert m["pct_over_2_255"] == pytest.approx(2.0)
    assert m["pct_over_1_255"] == pytest.approx(3.0)
    assert m["pct_within_2_255"] == pytest.approx(98.0)
    assert m["max_abs"] == 3


def test_differences_do_not_wrap_around():
    m = difference_metrics(grey(0), grey(255))
    assert m["max_abs"] == 255 and m["psnr"] == pytest.approx(0.0)


def test_order_does_not_matter_for_symmetric_metrics():
    rng = np.random.default_rng(1)
    a = rng.integers(0, 256, (7, 5, 3), dtype=np.uint8)
    b = rng.integers(0, 256, (7, 5, 3), dtype=np.uint8)
    assert difference_metrics(a, b) == difference_metrics(b, a)


def test_mismatched_images_are_rejected():
    with pytest.raises(ValueError, match="sizes differ"):
        difference_metrics(grey(0, 4, 4), grey(0, 4, 5))
    with pytest.raises(ValueError, match="uint8"):
        difference_metrics(grey(0).astype(np.float32), grey(0))
    with pytest.raises(ValueError):
        difference_metrics(np.zeros((4, 4), np.uint8), np.zeros((4, 4), np.uint8))


def metrics_with(within, max_abs=3):
    return {"pct_within_2_255": within, "max_abs": max_abs, "psnr": 40.0}


@pytest.mark.parametrize("within, code", [
    (100.0, PASS), (99.9, PASS), (99.89, WARNING), (99.5, WARNING), (99.49, FAILURE), (0, FAILURE),
])
def test_verdict_default_thresholds(within, code):
    got, text = verdict(metrics_with(within))
    assert got == code
    assert text.startswith({PASS: "PASS", WARNING: "WARNING", FAILURE: "FAILURE"}[code])
    assert "\n" not in text


def test_verdict_custom_thresholds():
    assert verdict(metrics_with(95), fail_pct_within=90, warn_pct_within=99)[0] == WARNING
    assert verdict(metrics_with(99.2), fail_pct_within=90, warn_pct_within=99)[0] == PASS


def test_verdict_max_abs_limit():
    assert verdict(metrics_with(100, max_abs=40), fail_max_abs=32)[0] == FAILURE
    assert verdict(metrics_with(100, max_abs=32), fail_max_abs=32)[0] == PASS


def test_verdict_rejects_inverted_thresholds():
    with pytest.raises(ValueError):
        verdict(metrics_with(100), fail_pct_within=99, warn_pct_within=98)


def test_verdict_on_identical_images_mentions_infinite_psnr():
    code, text = verdict(difference_metrics(grey(5), grey(5)))
    assert code == PASS and "inf" in text


def test_amplified_difference_is_clipped():
    a, b = grey(0, 2, 2), grey(0, 2, 2)
    b[0, 0] = (1, 10, 200)
    d = amplified_difference(a, b)
    assert d.dtype == np.uint8
    assert d[0, 0].tolist() == [16, 160, 255] and d[1, 1].tolist() == [0, 0, 0]
