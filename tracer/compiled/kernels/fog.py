"""Fog along a ray: constant and ground fog, with turbulence."""

import math

from ..layout import FOG, GROUND_FOG
from ..jit import kernel
from .noise import turbulence_point


@kernel
def _ground_density(fog, ox, oy, oz, dx, dy, dz, width):
    """The mean density of a ground fog along the ray over ``width``."""
    ux, uy, uz, offset, alt = fog[FOG.UP], fog[FOG.UP + 1], fog[FOG.UP + 2], fog[FOG.OFFSET], fog[FOG.ALT]
    start = ((ox * ux + oy * uy + oz * uz) - offset) / alt
    ex, ey, ez = ox + width * dx, oy + width * dy, oz + width * dz
    end = ((ex * ux + ey * uy + ez * uz) - offset) / alt
    if start <= 0.0:
        return 1.0 if end <= 0.0 else (math.atan(end) - start) / (end - start)
    if end <= 0.0:
        return (math.atan(start) - end) / (start - end)
    delta = start - end
    if abs(delta) > 1e-10:
        return (math.atan(start) - math.atan(end)) / delta
    return 1.0 / (start * start + 1.0)


@kernel
def fog_along(fogs, ox, oy, oz, dx, dy, dz, depth, generator, values, h):
    """(what the ray keeps of what it saw (rgb), the fog colour it gains (rgb)) over ``depth``."""
    k0, k1, k2 = 1.0, 1.0, 1.0
    a0, a1, a2 = 0.0, 0.0, 0.0
    for f in range(fogs.shape[0]):
        fog = fogs[f]
        distance = fog[FOG.DISTANCE]
        width, density = depth, 1.0
        if fog[FOG.TYPE] == GROUND_FOG:
            density = _ground_density(fog, ox, oy, oz, dx, dy, dz, width)
        if fog[FOG.TURBULENT] != 0:
            # turbulence thins the fog at the ray's midpoint
            k = math.exp(-width / distance)
            if k > 0:
                half = width / 2.0
                turb = turbulence_point((ox + half * dx) * fog[FOG.TURBULENCE], (oy + half * dy) * fog[FOG.TURBULENCE + 1],
                                         (oz + half * dz) * fog[FOG.TURBULENCE + 2], int(fog[FOG.OCTAVES]), fog[FOG.OMEGA], fog[FOG.LAMBDA], generator,
                                         values, h)
                width = width * (1.0 - k * min(1.0, turb * fog[FOG.TURB_DEPTH]))
        a = max(math.exp(-width * density / distance), fog[FOG.COLOR + 4])
        r, g, b, filt = fog[FOG.COLOR], fog[FOG.COLOR + 1], fog[FOG.COLOR + 2], fog[FOG.COLOR + 3]
        k0 *= a * ((1.0 - filt) + filt * r)
        k1 *= a * ((1.0 - filt) + filt * g)
        k2 *= a * ((1.0 - filt) + filt * b)
        a0 += (1.0 - a) * r
        a1 += (1.0 - a) * g
        a2 += (1.0 - a) * b
    return k0, k1, k2, a0, a1, a2
