"""The batched quartic solver against numpy's per-polynomial roots."""
import numpy as np

from tracer.roots import quartic_real_roots


def test_quartic_roots_match_numpy():
    """Random quartics with known real roots (and complex pairs) give exactly those roots."""
    rng = np.random.default_rng(4)
    n = 2000
    real = np.sort(rng.uniform(-5, 5, (n, 4)), axis=1)
    two_complex = rng.random(n) < 0.3
    coeffs = []
    expected = []
    for i in range(n):
        if two_complex[i]:
            r = real[i, :2]
            re, im = rng.uniform(-3, 3), rng.uniform(0.5, 2)
            poly = np.poly(np.concatenate([r, [re + 1j * im, re - 1j * im]])).real
            expected.append(np.concatenate([np.sort(r), [np.inf, np.inf]]))
        else:
            poly = np.poly(real[i])
            expected.append(real[i])
        coeffs.append(poly[1:])
    c = np.array(coeffs)
    got = quartic_real_roots(c[:, 0], c[:, 1], c[:, 2], c[:, 3])
    expected = np.array(expected)
    finite = np.isfinite(expected)
    assert np.array_equal(np.isfinite(got), finite)
    np.testing.assert_allclose(got[finite], expected[finite], atol=1e-6)


def test_biquadratic():
    """(s^2 - 1)(s^2 - 4): the resolvent's root is zero, a special case."""
    c = np.array([[0.0, -5.0, 0.0, 4.0]])
    np.testing.assert_allclose(quartic_real_roots(*c.T)[0], [-2, -1, 1, 2], atol=1e-12)
