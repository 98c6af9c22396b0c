"""Surfaces without volume in CSG, as POV-Ray's inside tests decide (discs.cpp, triangle.cpp,
polygon.cpp, bezier.cpp, mesh.cpp, csg.cpp).

A disc's inside is the half-space behind it: its plane bounds the solid everywhere, with a surface
on the annulus only (beyond it the ray goes in or out and hits nothing).  A triangle, a polygon, a
bicubic_patch and a mesh without inside_vector are never inside, inverse or not: in an
intersection or difference their crossings inside the other members stay and the others' go.
The scene (scenes/125_surfaces_in_csg.pov) is compared with POV-Ray by tests/test_scenes.py.
"""
from pathlib import Path

import numpy as np
import pytest

from sdl import load_scene
from tracer.csg import Difference, Intersection, Merge
from tracer.inside import inside
from tracer.prepared_scene import PreparedScene
from tracer.shapes import Box, Disc, Mesh, Sphere

SCENE = Path(__file__).resolve().parent.parent / "scenes" / "125_surfaces_in_csg.pov"
DOWN = np.array([0.0, -1.0, 0.0])


def _down_at(x, z):
    """Rays straight down from y = 5 above the points (x, z)."""
    o = np.stack([np.asarray(x, float), np.full(len(x), 5.0), np.asarray(z, float)], axis=1)
    return o, np.tile(DOWN, (len(o), 1))


def test_a_disc_is_inside_behind_its_plane_as_povray_has_it():
    disc = Disc((0, 0, 0), (0, 1, 0), 1.0)
    p = np.array([[0.2, -0.5, 0.1], [3.0, -0.1, 0.0], [0.2, 0.5, 0.1], [3.0, 0.1, 0.0]])
    probe = np.tile([0.3, 0.7, 0.2], (len(p), 1))
    assert inside(disc, p, probe).tolist() == [True, True, False, False]
    disc.inverse = True
    assert inside(disc, p, probe).tolist() == [False, False, True, True]


def test_a_disc_intersected_with_a_box_keeps_its_part_in_the_box_and_the_box_below_it():
    """Down onto intersection { disc { 0, y, 1 } box { -0.8, 0.8 } }: on the annulus the disc is hit
    (y = 0); in the box's corners, beyond the rim, the ray passes the plane and meets the box's
    bottom from inside (y = -0.8); outside the box nothing."""
    node = Intersection([Disc((0, 0, 0), (0, 1, 0), 1.0), Box((-0.8, -0.8, -0.8), (0.8, 0.8, 0.8))])
    o, d = _down_at([0.0, 0.5, 0.75, 0.9], [0.0, 0.5, 0.75, 0.0])
    h = node.hit(o, d, 1e-6, np.inf)
    assert np.allclose(5.0 - h.t[:3], [0.0, 0.0, -0.8]) and np.isinf(h.t[3])
    assert h.normal[0] @ [0, 1, 0] > 0


def test_a_disc_subtracted_from_a_box_keeps_the_box_above_it():
    node = Difference([Box((-0.8, -0.8, -0.8), (0.8, 0.8, 0.8)), Disc((0, 0, 0), (0, 1, 0), 0.5)])
    o, d = _down_at([0.0, 0.7], [0.0, 0.0])
    h = node.hit(o, d, 1e-6, np.inf)
    assert np.allclose(5.0 - h.t, [0.8, 0.8])
    # from below, the box's part under the plane is gone: the disc's back is hit on the annulus,
    # beyond it the ray passes into the solid and meets the box's top from inside
    o[:, 1] = -5.0
    h = node.hit(o, -d, 1e-6, np.inf)
    assert np.allclose(h.t - 5.0, [0.0, 0.8])


TRIANGLE = Mesh([(-2, 0, -2), (2, 0, -2), (0, 0, 2)], [[0, 1, 2]])


@pytest.mark.parametrize("kind", [Intersection, Difference])
def test_a_triangle_in_csg_keeps_its_part_inside_the_solid_and_the_solid_goes(kind):
    """intersection { sphere triangle } and difference { sphere triangle } alike: POV-Ray's triangle
    is never inside, inverse or not, so the sphere's surface goes and the triangle's disc stays."""
    node = kind([Sphere((0, 0, 0), 1.0), TRIANGLE])
    o, d = _down_at([0.0, 0.5, 0.95, 1.5], [0.0, 0.0, 0.0, 0.0])
    h = node.hit(o, d, 1e-6, np.inf)
    assert np.allclose(5.0 - h.t[:3], 0.0) and np.isinf(h.t[3])


def test_merge_keeps_a_triangle_outside_the_solid():
    node = Merge([Sphere((0, 0, 0), 1.0), TRIANGLE])
    o, d = _down_at([0.0, 1.2], [0.0, -1.0])
    h = node.hit(o, d, 1e-6, np.inf)
    assert np.allclose(5.0 - h.t, [1.0, 0.0])


def test_a_triangle_is_never_inside_inverse_or_not():
    triangle = Mesh([(-2, 0, -2), (2, 0, -2), (0, 0, 2)], [[0, 1, 2]])
    p = np.array([[0.0, -0.1, 0.0], [0.0, 0.1, 0.0]])
    probe = np.tile([0.3, 0.7, 0.2], (2, 1))
    assert not inside(triangle, p, probe).any()
    triangle.inverse = True
    assert not inside(triangle, p, probe).any()


def test_the_scene_is_traced_by_the_compiled_kernels_but_the_patch_and_the_mesh():
    """Every CSG of the scene is a program of the kernels but the bicubic_patch's (its 32 crossings
    and the box's are more than a kernel list holds) and the mesh's (in CSG it lists the crossings of
    POV-Ray's walk of its tree, tracer/mesh_walk.py): numpy's nodes trace them, by the same rules."""
    ps = PreparedScene(load_scene(str(SCENE), width=16, height=12))
    assert ps.flat is not None and [type(n.items[0]).__name__ for n in ps.general_root.items] == [
        "SinglePrecisionMesh", "BicubicPatch"]
