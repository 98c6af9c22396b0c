"""Test oracle: POV-Ray's area-light sampling, written as its recursion (trace.cpp's
TraceAreaLightSubsetShadowRay), one point at a time, for shadows of opaque spheres.

The kernel (tracer/compiled/kernels/area_lights.py) samples the same grid level by level
for all points at once; this reads the algorithm the way POV-Ray writes it.
"""
import numpy as np


def sphere_blocks(origin, target, spheres):
    """Whether the segment origin -> target passes through any sphere (centre, radius)."""
    d = target - origin
    length = np.linalg.norm(d)
    d = d / length
    for centre, radius in spheres:
        oc = origin - centre
        b = oc @ d
        c = oc @ oc - radius * radius
        disc = b * b - c
        if disc > 0:
            t = -b - np.sqrt(disc)
            if 1e-6 < t < length:
                return True
    return False


def area_light_fraction(point, centre, axis1, axis2, size1, size2, adaptive, spheres, circular=False):
    """The share of the light reaching ``point`` from the grid (1 = unshadowed)."""
    grid = {}

    def sample(u, v):
        if (u, v) not in grid:
            if circular:
                fu = u / (size1 - 1) - 0.5 + 0.001
                fv = v / (size2 - 1) - 0.5 + 0.001
                scale = max(abs(fu), abs(fv)) / np.hypot(fu, fv)
                fu, fv = fu * scale, fv * scale
            else:
                fu = u / (size1 - 1) - 0.5 if size1 > 1 else 0.0
                fv = v / (size2 - 1) - 0.5 if size2 > 1 else 0.0
            grid[(u, v)] = 0.0 if sphere_blocks(point, centre + axis1 * fu + axis2 * fv, spheres) else 1.0
        return grid[(u, v)]

    def region(u1, v1, u2, v2, level):
        c = [sample(u1, v1), sample(u2, v1), sample(u1, v2), sample(u2, v2)]
        if (u2 - u1 > 1 or v2 - v1 > 1) and (level < adaptive or abs(c[0] - c[1]) > 0.1 or abs(c[1] - c[3]) > 0.1
                                             or abs(c[3] - c[2]) > 0.1 or abs(c[2] - c[0]) > 0.1):
            mu, nu = (u1 + u2) // 2, (u1 + u2 + 1) // 2
            mv, nv = (v1 + v2) // 2, (v1 + v2 + 1) // 2
            c = [region(u1, v1, mu, mv, level + 1), region(nu, v1, u2, mv, level + 1),
                 region(u1, nv, mu, v2, level + 1), region(nu, nv, u2, v2, level + 1)]
        return sum(c) / 4.0

    return region(0, 0, size1 - 1, size2 - 1, 0)
