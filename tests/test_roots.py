"""The quartic solver (tracer/roots.py, kernel code) and its numpy oracle against numpy's
per-polynomial roots.  The kernel functions are plain Python too: run here as written, they
are the very code numba compiles."""
import numpy as np

from tracer.roots import quartic_roots

from oracles.shapes import quartic_real_roots


def _one_at_a_time(c3, c2, c1, c0):
    out = np.empty((len(c3), 4))
    for i in range(len(c3)):
        quartic_roots(c3[i], c2[i], c1[i], c0[i], out[i])
    return out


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
    expected = np.array(expected)
    finite = np.isfinite(expected)
    for solve in (quartic_real_roots, _one_at_a_time):
        got = solve(c[:, 0], c[:, 1], c[:, 2], c[:, 3])
        assert np.array_equal(np.isfinite(got), finite), solve.__name__
        np.testing.assert_allclose(got[finite], expected[finite], atol=1e-6)


def test_biquadratic():
    """(s^2 - 1)(s^2 - 4): the resolvent's root is zero, a special case."""
    c = np.array([[0.0, -5.0, 0.0, 4.0]])
    np.testing.assert_allclose(quartic_real_roots(*c.T)[0], [-2, -1, 1, 2], atol=1e-12)
    np.testing.assert_allclose(_one_at_a_time(*c.T)[0], [-2, -1, 1, 2], atol=1e-12)
