"""``area_light <axis1>, <axis2>, size1, size2``: a light's grid, whose shadows are averaged.

An area light lights a point as its centre would (direction, attenuation, highlights), whatever its
type; only its shadow is the grid's, sampled by ``tracer/compiled/kernels/area_lights.py``.  Here:
the grid's shape, once.  The grid point (u, v) lies at centre + axis1 (u / (size1 - 1) - 1/2) +
axis2 (v / (size2 - 1) - 1/2); ``jitter`` adds a random number in [-1/2, 1/2) to u and v first,
``circular`` pushes the square grid out onto a disc, ``orient`` turns the axes to face the point.
"""
import math

from ..compiled.jit import kernel
from .base import LIGHT


@kernel(inline=True)
def oriented_axes(spec, k, dx, dy, dz):
    """The axes of an oriented area light seen along the unit direction d from a point to it:
    square to d, both as long as the light's first axis."""
    length = math.sqrt(spec[k, LIGHT.AXIS1] ** 2 + spec[k, LIGHT.AXIS1 + 1] ** 2 + spec[k, LIGHT.AXIS1 + 2] ** 2)
    tx, ty, tz = 0.0, 0.0, 1.0
    if abs(abs(dz) - 1.0) < 0.01:         # too near the z axis: crossed with y instead
        tx, ty, tz = 0.0, 1.0, 0.0
    ax, ay, az = dy * tz - dz * ty, dz * tx - dx * tz, dx * ty - dy * tx
    a = math.sqrt(ax * ax + ay * ay + az * az)
    ax, ay, az = ax / a, ay / a, az / a
    bx, by, bz = dy * az - dz * ay, dz * ax - dx * az, dx * ay - dy * ax
    b = math.sqrt(bx * bx + by * by + bz * bz)
    return ax * length, ay * length, az * length, bx / b * length, by / b * length, bz / b * length


@kernel(inline=True)
def grid_point(spec, k, u, v, axes, a):
    """The offset from the light's centre of grid point (u, v) (jitter already added to them),
    the axes ``axes[a]`` (axis1 then axis2)."""
    n1, n2 = spec[k, LIGHT.SIZE1], spec[k, LIGHT.SIZE2]
    if spec[k, LIGHT.CIRCULAR] != 0:
        fu = u / (n1 - 1) - 0.5 + 0.001
        fv = v / (n2 - 1) - 0.5 + 0.001
        scale = max(abs(fu), abs(fv)) / math.sqrt(fu * fu + fv * fv)
        fu, fv = fu * scale, fv * scale
    else:
        fu = u / (n1 - 1) - 0.5 if n1 > 1 else 0.0
        fv = v / (n2 - 1) - 0.5 if n2 > 1 else 0.0
    ox, oy, oz = axes[a, 0] * fu, axes[a, 1] * fu, axes[a, 2] * fu
    return ox + axes[a, 3] * fv, oy + axes[a, 4] * fv, oz + axes[a, 5] * fv


def fill(light) -> dict:
    """Its fields of the light's row: none for a point (no grid, or a grid of one)."""
    area = light.area
    if area is None or area.size1 * area.size2 <= 1:
        return {}
    return {LIGHT.AREA: 1.0, LIGHT.AXIS1: area.axis1, LIGHT.AXIS2: area.axis2, LIGHT.SIZE1: area.size1,
            LIGHT.SIZE2: area.size2, LIGHT.ADAPTIVE: area.adaptive, LIGHT.JITTER: float(area.jitter),
            LIGHT.CIRCULAR: float(area.circular), LIGHT.ORIENT: float(area.orient)}
