"""Fog along a ray: constant and ground fog, with turbulence."""

import math
from ..layout import GROUND_FOG
from ..jit import kernel
from .noise import turbulence_point


@kernel
def _ground_density(fog, ox, oy, oz, dx, dy, dz, width):
    """The mean density of a ground fog along the ray over ``width``."""
    ux, uy, uz, offset, alt = fog[9], fog[10], fog[11], fog[7], fog[8]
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
        distance = fog[0]
        width, density = depth, 1.0
        if fog[6] == GROUND_FOG:
            density = _ground_density(fog, ox, oy, oz, dx, dy, dz, width)
        if fog[12] != 0:
            # turbulence thins the fog at the ray's midpoint
            k = math.exp(-width / distance)
            if k > 0:
                half = width / 2.0
                turb = turbulence_point((ox + half * dx) * fog[13], (oy + half * dy) * fog[14],
                                         (oz + half * dz) * fog[15], int(fog[17]), fog[18], fog[19], generator,
                                         values, h)
                width = width * (1.0 - k * min(1.0, turb * fog[16]))
        a = max(math.exp(-width * density / distance), fog[5])
        r, g, b, filt = fog[1], fog[2], fog[3], fog[4]
        k0 *= a * ((1.0 - filt) + filt * r)
        k1 *= a * ((1.0 - filt) + filt * g)
        k2 *= a * ((1.0 - filt) + filt * b)
        a0 += (1.0 - a) * r
        a1 += (1.0 - a) * g
        a2 += (1.0 - a) * b
    return k0, k1, k2, a0, a1, a2
