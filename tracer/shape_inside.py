"""POV-Ray's own inside tests of the shapes whose inside is not the parity of a line's crossings.

POV-Ray's ``inside()`` asks each shape its own question (``Inside`` of each shape), and for
some shapes the answer differs from counting where a line through the point crosses the
surface: a blob is inside where its field exceeds the threshold (whatever a root search
finds), a lathe only between its profile's smallest and largest radius and where the
half-line outwards in its (r, y) plane crosses the profile an odd number of times (an open
profile is no closed surface), a surface of revolution within the radius of the first
segment holding the height, an open lemon within its spindle between its caps' planes, a prism within its heights (the top excluded) where its outline
holds the point (scaled by the height for a conic sweep), a height field below the plane of
the triangle over the point (and anything under its floor), a mesh where an odd number of its
triangles lie ahead along its inside_vector (not the whole line: a mesh need not be closed).  The math is the shapes' own
(``tracer/shapes``); each test here takes points in the shape's space, one at a time, as the
parse-time ``inside()`` asks them (``sdl/compiler/scene_queries.py``).
"""
from __future__ import annotations

import math

import numpy as np

from .shapes import blob as blob_kernels
from .shapes import lemon as lemon_kernels
from .shapes import prism as prism_kernels
from .shapes import sor as sor_kernels
from .shapes.blob import Blob
from .shapes.height_field import HeightField
from .shapes.lemon import Lemon
from .shapes.lathe import Lathe, inside_profile
from .shapes.mesh import Mesh
from .shapes.prism import Prism
from .shapes.sor import Sor

BLOB_INSIDE_TOLERANCE = 1e-6        # POV-Ray's: a field this far below the threshold is inside
EPSILON = 1e-10                     # POV-Ray's
MESH_DEPTH_TOLERANCE = 1e-6         # POV-Ray's: a mesh's triangle nearer than this along the ray is not crossed


def _blob(node: Blob, p, d) -> bool:
    return blob_kernels.field(node.parameter_row(), 0, *p) > node.threshold - BLOB_INSIDE_TOLERANCE


def _lathe(node: Lathe, p, d) -> bool:
    return inside_profile(node.segments, node.profile_box, node.sturm, math.hypot(p[0], p[2]), p[1])


def _sor(node: Sor, p, d) -> bool:
    return bool(sor_kernels.inside(node.parameter_row(), 0, *p))


def _prism(node: Prism, p, d) -> bool:
    row = node.parameter_row()
    x, y, z = p
    if not (row[0, prism_kernels.HEIGHT1] <= y < row[0, prism_kernels.HEIGHT2]):
        return False
    if row[0, prism_kernels.SWEEP] == prism_kernels.CONIC_SWEEP:
        x, z = (x / y, z / y) if abs(y) > EPSILON else (math.inf, math.inf)
    return bool(prism_kernels.in_curve(row, 0, x, z, np.empty(4), np.empty(4)))


def _height_field(node: HeightField, p, d) -> bool:
    """Below the plane of the grid triangle over the point, in grid space (POV-Ray's test)."""
    x, y, z = np.asarray(p, float) * node.scale
    floor = node.ymin                    # the bounding box's floor: the water level or the lowest height
    if x < 0.0 or x >= node.nx - 1.0 or z < 0.0 or z >= node.nz - 1.0 or y >= node.ymax:
        return False
    if y < floor:
        return True

    def height(i, j):
        return max(node.h[j, i], floor)
    if (x - int(x)) + (z - int(z)) < 1.0:
        i, j = int(x), int(z)
        corner = (i, height(i, j), j)
        normal = (corner[1] - height(i + 1, j), 1.0, corner[1] - height(i, j + 1))
    else:
        i, j = math.ceil(x), math.ceil(z)
        corner = (i, height(i, j), j)
        normal = (height(i - 1, j) - corner[1], 1.0, height(i, j - 1) - corner[1])
    return float(np.dot((x, y, z), normal)) < float(np.dot(corner, normal))


def _lemon(node: Lemon, p, d) -> bool:
    """Between its caps' planes and within its circle revolved (an open lemon too, as POV-Ray has it)."""
    return bool(lemon_kernels.inside(node.parameter_row(), 0, *p))


def _mesh(node: Mesh, p, d) -> bool:
    """An odd number of its triangles crossed ahead along ``d`` (its inside_vector, brought into its space)."""
    t, _ = node.crossings(np.array([p]), np.array([d]))[:2]
    return int(np.count_nonzero((t[0] >= MESH_DEPTH_TOLERANCE) & np.isfinite(t[0]))) % 2 == 1


_TESTS = ((Blob, _blob), (Lathe, _lathe), (Sor, _sor), (Prism, _prism), (HeightField, _height_field), (Mesh, _mesh),
          (Lemon, _lemon))


def own_inside(node, points, directions):
    """Whether each point (N, 3; the shape's space) is inside ``node`` by POV-Ray's test of its
    kind (a mesh's along ``directions``), its ``inverse`` applied; None where the shape's
    crossings decide it."""
    test = next((t for kind, t in _TESTS if isinstance(node, kind)), None)
    if test is None:
        return None
    held = np.array([bool(test(node, tuple(float(c) for c in p), np.asarray(d, float)))
                     for p, d in zip(np.asarray(points, float), np.broadcast_to(directions, np.shape(points)))], bool)
    return ~held if node.inverse else held
