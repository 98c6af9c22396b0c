"""Small vector helpers on scalar components."""

import math

from ..jit import kernel


@kernel(inline=True)
def local_ray(inv, i, ox, oy, oz, dx, dy, dz):
    lox = inv[i, 0, 0] * ox + inv[i, 0, 1] * oy + inv[i, 0, 2] * oz + inv[i, 0, 3]
    loy = inv[i, 1, 0] * ox + inv[i, 1, 1] * oy + inv[i, 1, 2] * oz + inv[i, 1, 3]
    loz = inv[i, 2, 0] * ox + inv[i, 2, 1] * oy + inv[i, 2, 2] * oz + inv[i, 2, 3]
    ldx = inv[i, 0, 0] * dx + inv[i, 0, 1] * dy + inv[i, 0, 2] * dz
    ldy = inv[i, 1, 0] * dx + inv[i, 1, 1] * dy + inv[i, 1, 2] * dz
    ldz = inv[i, 2, 0] * dx + inv[i, 2, 1] * dy + inv[i, 2, 2] * dz
    return lox, loy, loz, ldx, ldy, ldz


@kernel(inline=True)
def norm2(x, y, z):
    """x^2 + y^2 + z^2 added in the order numpy's einsum adds a row of three (``lighting.dot``), so
    rays and normals normalised here are the numpy path's to the last bit."""
    return (x * x + z * z) + y * y


@kernel(inline=True)
def unit(x, y, z):
    length = math.sqrt(norm2(x, y, z))
    if length > 0:
        return x / length, y / length, z / length
    return x, y, z

