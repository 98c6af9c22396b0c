"""A point light: light from its location, along the line to it, over its length, unattenuated."""
import math

from ..compiled.jit import kernel
from .base import LightType


@kernel(inline=True)
def toward(position, spec, k, px, py, pz):
    """(unit direction from p to light ``k``'s location, the distance to it)."""
    lx, ly, lz = position[k, 0] - px, position[k, 1] - py, position[k, 2] - pz
    depth = math.sqrt(lx * lx + ly * ly + lz * lz)
    if depth > 0:
        lx, ly, lz = lx / depth, ly / depth, lz / depth
    return lx, ly, lz, depth


@kernel(inline=True)
def attenuation(position, spec, k, px, py, pz, lx, ly, lz, depth):
    """All of its light, everywhere."""
    return 1.0


class PointLightType(LightType):
    name = "point"
    attenuates = False
