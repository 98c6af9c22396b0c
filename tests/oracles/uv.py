"""Test oracle: POV-Ray 3.7's UVCoord of sphere, box, torus and mesh triangle, one point at a time,
in the order POV-Ray's shapes compute them (spheres.cpp, boxes.cpp, torus.cpp, mesh.cpp).

tracer/uv_coords.py computes the same for batches of points with numpy.
"""
import math

import numpy as np

EPSILON = 1e-10


def sphere(p):
    """uv of a point (relative to the centre) on a sphere."""
    x, y, z = p
    length = math.sqrt(x * x + y * y + z * z)
    x, y, z = x / length, y / length, z / length
    phi = 0.5 + math.asin(y) / math.pi
    r2 = x * x + z * z
    if r2 > EPSILON:
        r = math.sqrt(r2)
        if z == 0.0:
            theta = 0.0 if x > 0 else math.pi
        else:
            theta = math.acos(x / r)
            if z < 0.0:
                theta = 2 * math.pi - theta
        theta /= 2 * math.pi
    else:
        theta = 0.0
    return theta, phi


def box(p, lo, hi, side):
    """uv of a point on a box's ``side`` ('x0', 'x1', 'y0', ... the low or high face of an axis)."""
    x, y, z = (np.asarray(p, float) - lo) / (np.asarray(hi, float) - lo)
    return {
        "x0": (z / 4.0, 1 / 3 + y / 3),
        "x1": (3 / 4 - z / 4.0, 1 / 3 + y / 3),
        "y0": (1 / 4 + x / 4, z / 3),
        "y1": (1 / 4 + x / 4, 1 - z / 3),
        "z0": (1 - x / 4, 1 / 3 + y / 3),
        "z1": (1 / 4 + x / 4, 1 / 3 + y / 3),
    }[side]


def torus(p, major):
    x, y, z = p
    u = 1.0 - (math.atan2(z, x) + math.pi) / (2 * math.pi)
    v = (math.atan2(y, math.sqrt(x * x + z * z) - major) + math.pi) / (2 * math.pi)
    return u, v


def triangle(p, p1, p2, p3, uv1, uv2, uv3):
    """A point's uv on a mesh triangle: the corners' uv by the point's barycentric weights."""
    p, p1, p2, p3 = (np.asarray(a, float) for a in (p, p1, p2, p3))
    # the weights as the areas of the sub-triangles opposite each corner
    area = np.linalg.norm(np.cross(p2 - p1, p3 - p1))
    w1 = np.linalg.norm(np.cross(p2 - p, p3 - p)) / area
    w2 = np.linalg.norm(np.cross(p3 - p, p1 - p)) / area
    w3 = np.linalg.norm(np.cross(p1 - p, p2 - p)) / area
    return tuple(w1 * np.asarray(uv1) + w2 * np.asarray(uv2) + w3 * np.asarray(uv3))
