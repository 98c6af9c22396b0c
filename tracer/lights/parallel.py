"""``parallel``: a light whose rays all run along its axis, from location towards point_at.

Whatever its type, it reaches p along that axis, over the distance from p to the plane through its
location across the axis (negative behind it: nothing there shadows p).  A cylinder light is
parallel; a parallel area light's grid points shine along their own axes (``lighting.parallel_grid_rays``).
"""
from ..compiled.jit import kernel
from .base import LIGHT


@kernel(inline=True)
def redirected(spec, k, lx, ly, lz, depth):
    """(direction, distance) towards light ``k`` from its type's (unit l over ``depth``), made parallel
    when the light is."""
    if spec[k, LIGHT.PARALLEL] != 0:
        ax, ay, az = spec[k, LIGHT.DIRECTION], spec[k, LIGHT.DIRECTION + 1], spec[k, LIGHT.DIRECTION + 2]
        depth = depth * -(lx * ax + ly * ay + lz * az)
        lx, ly, lz = -ax, -ay, -az
    return lx, ly, lz, depth


def fill(light) -> dict:
    """Its fields of the light's row."""
    return {LIGHT.PARALLEL: float(light.parallel)}
