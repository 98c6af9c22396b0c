"""CSG nodes: union keeps inner surfaces, merge removes them; modifiers reach untextured children."""
import numpy as np

from tracer import Solid, Texture
from tracer.csg import Difference, Intersection, Merge, Union
from tracer.shapes import Sphere


def pair():
    return [Sphere((-0.5, 0, 0), 1), Sphere((0.5, 0, 0), 1)]


def test_merge_removes_the_inner_surfaces():
    """From inside the overlap, union's nearest surface is the inner one; merge's is the outer."""
    o = np.array([[0.0, 0, 0]])
    d = np.array([[1.0, 0, 0]])
    assert Union(pair()).hit(o, d, 1e-9, np.inf).t[0] == np.float64(0.5)
    assert Merge(pair()).hit(o, d, 1e-9, np.inf).t[0] == np.float64(1.5)
    # seen from outside, merge has a single interval; union's children keep two
    o2 = np.array([[-5.0, 0, 0]])
    assert len(Merge(pair()).intervals(o2, d).pairs(0)) == 1


def test_shadow_rays_see_merge_as_one_solid():
    """A shadow ray leaving the overlap is blocked once by union's inner wall, never by merge's."""
    o = np.array([[0.0, 0, 0]])
    d = np.array([[1.0, 0, 0]])
    # light just inside the right sphere: union's inner wall (x = 0.5) is in the way, merge's is not
    assert np.isfinite(Union(pair()).hit(o, d, 1e-3, 1.2).t[0])
    assert not np.isfinite(Merge(pair()).hit(o, d, 1e-3, 1.2).t[0])


def test_csg_texture_reaches_children_without_one():
    red, blue = Texture(Solid((1, 0, 0))), Texture(Solid((0, 0, 1)))
    own = Sphere((0.5, 0, 0), 1, texture=blue)
    node = Union([Sphere((-0.5, 0, 0), 1), own], texture=red)
    from tracer.prepared_scene import PreparedScene
    from tracer import Scene
    ps = PreparedScene(Scene(objects=[node]))
    o = np.array([[-5.0, 0, 0], [5.0, 0, 0]])
    d = np.array([[1.0, 0, 0], [-1.0, 0, 0]])
    h = node.hit(o, d, 1e-9, np.inf)
    assert h.texture[0] == node.texture_id and h.texture[1] == own.texture_id


def test_difference_and_intersection_bounds():
    a, b = pair()
    assert np.allclose(Intersection([a, b]).bounds()[0], [-0.5, -1, -1])
    assert np.allclose(Difference([a, b]).bounds()[1], [0.5, 1, 1])
