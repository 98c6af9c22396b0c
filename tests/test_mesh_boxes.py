"""A mesh's triangles are tested only inside the single-precision boxes POV-Ray's tree keeps for them
(tracer/shapes/mesh.py ``in_box``, ``triangle_boxes``): a ray straight down along an edge two
triangles share, on a coordinate a float does not hold, misses both, as in POV-Ray; a lone triangle
has no box of its own.  Scene 184 is compared with POV-Ray by tests/test_suite.py."""
import math

import numpy as np

from tracer.shapes import mesh as kernels
from tracer.shapes.base import INF
from tracer.shapes.mesh import Mesh, SinglePrecisionMesh


def _fan(cls, cx=0.025, cz=0.025, r=0.9):
    """Eight triangles about (cx, 0, cz), two of their shared edges along +x and -x."""
    rim = [(cx + r * math.cos(2 * math.pi * k / 8), 0.0, cz + r * math.sin(2 * math.pi * k / 8)) for k in range(8)]
    faces = [(0, 1 + k, 1 + (k + 1) % 8) for k in range(8)]
    return cls([(cx, 0.0, cz), *rim], faces)


def _first(mesh, x, z):
    t, _ = kernels.first(mesh.parameter_row(), 0, x, 5.0, z, 0.0, -1.0, 0.0, 1e-4, INF, np.empty(64))
    return t


def test_the_boxes_are_povrays_floats():
    mesh = _fan(SinglePrecisionMesh)
    table = mesh._table
    corner, length, top = (table[:, kernels.BOX_X + 3 * k:kernels.BOX_X + 3 * k + 3] for k in range(3))
    assert np.array_equal(corner, corner.astype(np.float32)) and np.array_equal(length, length.astype(np.float32))
    assert np.array_equal(top, (corner.astype(np.float32) + length.astype(np.float32)).astype(np.float64))
    # 0.025 rounds up as a float: the boxes starting there begin just past it
    assert (corner[:, 2] > 0.025).sum() == 4


def test_a_ray_along_a_shared_edge_misses_both_triangles_as_in_povray():
    mesh = _fan(SinglePrecisionMesh)
    assert _first(mesh, 0.4, 0.025) == INF                # on the edge along +x, on z = 0.025
    assert _first(mesh, -0.4, 0.025) == INF
    assert np.isclose(_first(mesh, 0.4, 0.026), 5.0)      # beside it: the triangle
    assert np.isclose(_first(mesh, 0.4, 0.3), 5.0)


def test_a_lone_triangle_has_no_box_of_its_own():
    """Just inside the edge x = 0.025, short of its float (0.025000000373), where a box of floats
    would leave the ray out: a lone triangle's hit stands."""
    corners, faces = [(0.025, 0.0, 0.0), (1.0, 0.0, 0.0), (0.025, 0.0, 1.0)], [(0, 1, 2)]
    x = 0.025 + 1e-12
    assert np.isclose(_first(Mesh(corners, faces), x, 0.5), 5.0)
