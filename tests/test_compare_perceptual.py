"""FLIP and SSIM beside the absolute metrics."""
import numpy as np
import pytest

from compare.metrics import MetricError, flip, perceptual_metrics, ssim


@pytest.fixture
def image():
    rng = np.random.default_rng(1)
    return rng.integers(0, 256, (48, 64, 3), dtype=np.uint8)


def test_equal_images(image):
    m, flip_map = perceptual_metrics(image, image)
    assert m == {"ssim_mean": 1.0, "ssim_min_8x8": 1.0, "flip_mean": 0.0}
    assert flip_map.shape == image.shape and flip_map.dtype == np.uint8


def test_a_local_defect_shows_in_the_block_minimum(image):
    other = image.copy()
    other[8:16, 16:24] = 0
    s = ssim(image, other)
    assert s["ssim_mean"] > 0.9 and s["ssim_min_8x8"] < 0.5
    mean, flip_map = flip(image, other)
    assert 0 < mean < 0.2
    assert flip_map[12, 20].sum() > flip_map[40, 50].sum()


def test_small_images_get_no_ssim():
    tiny = np.zeros((5, 5, 3), np.uint8)
    assert ssim(tiny, tiny) == {"ssim_mean": None, "ssim_min_8x8": None}


def test_flip_failures_are_metric_errors(monkeypatch, image):
    import flip_evaluator

    def leave(*a, **k):
        raise SystemExit(1)
    monkeypatch.setattr(flip_evaluator, "evaluate", leave)
    with pytest.raises(MetricError):
        flip(image, image)
    m, flip_map = perceptual_metrics(image, image)
    assert m["flip_mean"] is None and flip_map is None and m["ssim_mean"] == 1.0
