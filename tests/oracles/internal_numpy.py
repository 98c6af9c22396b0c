"""Test oracle: povc's first numpy versions of 13 internal functions, before each became one formula.

tests/test_internal_functions.py checks that the formulas (POV-Ray's order of operations) give these
values to 1e-12: the single definitions changed no result beyond rounding.
"""
import numpy as np


ORACLES = {}


def internal(number, params, text=None):
    def register(fn):
        ORACLES[fn.__name__] = fn
        return fn
    return register


@internal(61, "P0", "sqrt(x*x + y*y + z*z) - P0")
def f_sphere(x, y, z, radius):
    return np.sqrt(x * x + y * y + z * z) - radius


@internal(70, "P0 P1", "sqrt((sqrt(x*x + z*z) - P0)^2 + y*y) - P1")
def f_torus(x, y, z, major, minor):
    return np.sqrt((np.sqrt(x * x + z * z) - major) ** 2 + y * y) - minor


@internal(60, "P0 P1 P2 P3",
          "sqrt(max(abs(x) - (P1 - P0), 0)^2 + max(abs(y) - (P2 - P0), 0)^2"
          " + max(abs(z) - (P3 - P0), 0)^2) - P0 - 0.000001")
def f_rounded_box(x, y, z, radius, sx, sy, sz):
    qx = np.maximum(np.abs(x) - (sx - radius), 0.0)
    qy = np.maximum(np.abs(y) - (sy - radius), 0.0)
    qz = np.maximum(np.abs(z) - (sz - radius), 0.0)
    return np.sqrt(qx * qx + qy * qy + qz * qz) - radius - 1e-6


@internal(68, "P0 P1", "1 - ((abs(x)^(2/P0) + abs(y)^(2/P0))^(P0/P1) + abs(z)^(2/P1))^(P1/2)")
def f_superellipsoid(x, y, z, e, n):
    """Positive inside (1 at the centre): scenes negate it or use a threshold."""
    xy = np.power(np.power(np.abs(x), 2.0 / e) + np.power(np.abs(y), 2.0 / e), e / n)
    return 1.0 - np.power(xy + np.power(np.abs(z), 2.0 / n), n / 2.0)


@internal(17, "P0 P1 P2", "sqrt(P0*P0*x*x + P1*P1*y*y + P2*P2*z*z)")
def f_ellipsoid(x, y, z, a, b, c):
    return np.sqrt(a * a * x * x + b * b * y * y + c * c * z * z)


@internal(57, "", "sqrt(x*x + y*y + z*z)")
def f_r(x, y, z):
    return np.sqrt(x * x + y * y + z * z)


@internal(69, "")
def f_th(x, y, z):
    return np.arctan2(x, z)


@internal(47, "")
def f_ph(x, y, z):
    return np.arctan2(np.sqrt(x * x + z * z), y)


@internal(45, "P0")
def f_paraboloid(x, y, z, strength):
    return np.clip(strength * (y - x * x - z * z), -10.0, 10.0)


@internal(23, "P0")
def f_heart(x, y, z, strength):
    q = 2 * x * x + y * y + z * z - 1
    return np.clip(strength * -(q ** 3 - 0.1 * x * x * z ** 3 - y * y * z ** 3), -10.0, 10.0)


@internal(10, "P0 P1 P2 P3")
def f_cross_ellipsoids(x, y, z, ecc, inv_size, diameter, threshold):
    e1 = np.exp(-inv_size * (ecc * x * x + ecc * y * y + z * z))
    e2 = np.exp(-inv_size * (ecc * x * x + y * y + ecc * z * z))
    e3 = np.exp(-inv_size * (x * x + ecc * y * y + ecc * z * z))
    return threshold - diameter * np.maximum(np.maximum(e1, e2), e3)


@internal(7, "P0 P1 P2 P3")
def f_blob2(x, y, z, sep, inv_size, strength, threshold):
    return threshold - strength * (np.exp(-inv_size * (x * x + y * y + z * z))
                                   + np.exp(-inv_size * ((x - sep) ** 2 + y * y + z * z)))


@internal(63, "P0 P1 P2 P3")
def f_spikes_2d(x, y, z, height, fx, fz, decay):
    return y - height * np.cos(fx * x) * np.cos(fz * z) * np.exp(-decay * (x * x + z * z))
