"""Backside illumination (``finish { diffuse A, B }``), as POV-Ray 3.7 lights it.

Light reaching a surface from behind (its direction at or below the
horizon of the normal facing the ray) is diffused with the second value B
instead of being dropped: the same diffuse term, with |cos| of the angle, and
no highlights.  povc lights the back as the front with the normal turned
around: the lights, shadow rays and photons that the turned normal sees are
those POV-Ray takes as backside, and the lighting kernels (``illuminate``)
are given B for the diffuse and no phong or specular.  Iridescence tints
the back's light as the front's: POV-Ray's film takes the absolute cosines
of the light's and the eye's angles, which the turned normal leaves as they
are.  Radiosity gathers the back's
ambient with both normals turned, as POV-Ray does.
"""
from __future__ import annotations

import numpy as np


def back_finish(table, tex):
    """(the diffuse B (N,), the finish rows (N, FINISH.WIDTH)) of hits with textures ``tex``: what the
    lighting kernels need to light the back."""
    return table.diffuse_back[tex], np.array(table.finish[tex], dtype=np.float64)
