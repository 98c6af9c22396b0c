"""Test oracle: the reduced albedo of a diffuse reflectance by plain bisection (tracer/subsurface/dipole.py
tabulates it by POV-Ray's regula falsi)."""
import math


def uniform_reflectance(ior: float, alpha: float) -> float:
    """The paper's diffuse reflectance under uniform light, with POV-Ray's F_dr for ``ior`` >= 1."""
    inv = 1.0 - 1.0 / ior
    f_dr = (inv + 3.0 * inv ** 4.5) / 4.0
    a = (1.0 + f_dr) / (1.0 - f_dr)
    root = math.sqrt(3.0 * (1.0 - alpha))
    return alpha / 2.0 * (1.0 + math.exp(-4.0 / 3.0 * a * root)) * math.exp(-root)


def reduced_albedo_by_bisection(ior: float, reflectance: float) -> float:
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = (lo + hi) / 2
        if uniform_reflectance(ior, mid) < reflectance:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2
