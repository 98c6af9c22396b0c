"""Unions and inverted CSG, with surfaces without volume, as POV-Ray's CSG takes them (csg.cpp).

POV-Ray's union lists every member's crossing, also those inside another member; inverting a union
makes it the intersection of its members inverted, inverting an intersection the merge of them; a
triangle, polygon or mesh without inside_vector is never inside, inverted or not.  So a box minus a
union of triangles is nothing; a box cut by a union of a disc and a triangle under it shows the
triangle where the ray passes the disc's plane beyond its rim; a transparent CSG shows its union's
inner surfaces.  The scenes (160 to 164) are compared with POV-Ray by tests/test_scenes.py; here
the rules, on rays straight down, and the compiled kernels' programs against the numpy nodes.
"""
import numpy as np
import pytest

from sdl import load_scene
from tracer import compiled
from tracer.csg import Difference, Intersection, Merge, Union
from tracer.flat import FlatPrimitives, split_flat
from tracer.inside import inside
from tracer.instance import Instance
from tracer.intervals import Intervals, combine
from tracer.point_csg import member_intervals
from tracer.shapes import Box, Disc, Mesh, Sphere
from tracer.shapes.julia import JuliaFractal
from tracer.transform import Transform

DOWN = np.array([0.0, -1.0, 0.0])


def _down_at(x, z):
    """Rays straight down from y = 5 above the points (x, z)."""
    o = np.stack([np.asarray(x, float), np.full(len(x), 5.0), np.asarray(z, float)], axis=1)
    return o, np.tile(DOWN, (len(o), 1))


def _heights(node, x, z):
    """The heights where rays down at (x, z) first meet ``node`` (nan: nowhere)."""
    o, d = _down_at(x, z)
    h = node.hit(o, d, 1e-6, np.inf)
    return np.where(np.isfinite(h.t), 5.0 - h.t, np.nan)


def _flat_triangle(y, size=2.0):
    return Mesh([(-size, y, -size), (size, y, -size), (0, y, size)], [[0, 1, 2]])


def _cube(r=0.8):
    return Box((-r, -r, -r), (r, r, r))


def test_a_union_keeps_its_members_crossings_inside_one_another_twice():
    """keep_inner: the crossings where the union does not change stay, each twice (parity kept)."""
    def single(t0, t1, leaf):
        return Intervals(np.array([[t0, t1]]), np.zeros(1, bool), np.zeros((1, 2, 3)), np.full((1, 2), -1),
                         np.zeros((1, 2, 3)), np.array([[leaf, leaf]]))
    a, b = single(1.0, 3.0, 7), single(2.0, 4.0, 8)
    plain = combine("union", a, b)
    kept = combine("union", a, b, keep_inner=True)
    assert plain.t[0].tolist() == [1.0, 4.0]
    assert kept.t[0].tolist() == [1.0, 2.0, 2.0, 3.0, 3.0, 4.0]
    assert kept.leaf[0].tolist() == [7, 8, 8, 7, 7, 8]
    assert not kept.inside_at_start[0]


def test_a_box_minus_a_union_of_triangles_is_nothing():
    """POV-Ray: the union inverted is the intersection of two triangles (never inside: nothing),
    and the box's crossings are kept only inside it."""
    node = Difference([_cube(), Union([_flat_triangle(0.0), _flat_triangle(0.3)])])
    assert np.isnan(_heights(node, [0.0, 0.3, -0.5], [0.0, 0.2, -0.5])).all()
    assert not inside(node, np.zeros((1, 3)), np.tile(DOWN, (1, 1))).any()


def test_a_box_minus_a_union_of_a_sphere_and_a_triangle_keeps_the_triangle_outside_the_sphere():
    node = Difference([_cube(), Union([Sphere((0.5, 0, 0.5), 0.5), _flat_triangle(0.2)])])
    got = _heights(node, [-0.5, 0.5, 1.2], [-0.5, 0.5, 0.0])
    assert np.allclose(got[0], 0.2) and np.isnan(got[1:]).all()


def test_a_box_minus_an_intersection_of_a_sphere_and_a_triangle_shows_the_triangle_in_the_hole():
    """POV-Ray: the intersection inverted is the merge of the sphere's outside and the triangle
    (its crossings inside the sphere): the box carved by the sphere, the triangle in the hole."""
    node = Difference([_cube(), Intersection([Sphere((0, 0.8, 0), 0.5), _flat_triangle(0.5)])])
    got = _heights(node, [0.0, 0.7, 0.45], [0.0, -0.7, 0.0])
    sphere_bottom = 0.8 - np.sqrt(0.25 - 0.45 ** 2)
    assert np.allclose(got, [0.5, 0.8, sphere_bottom])


def test_beyond_a_discs_rim_a_ray_meets_a_triangle_under_it_in_the_union():
    """intersection { box union { disc triangle } }: past the disc's plane off the annulus the ray
    is inside the union (the disc's half-space) and meets the triangle, which POV-Ray's union keeps."""
    node = Intersection([_cube(), Union([Disc((0, 0.3, 0), (0, 1, 0), 0.5), _flat_triangle(-0.2)])])
    got = _heights(node, [0.0, -0.7, 0.7], [0.0, -0.7, -0.7])
    assert np.allclose(got, [0.3, -0.2, -0.2])
    # without the triangle the ray goes on to the box's bottom, seen from inside
    alone = Intersection([_cube(), Union([Disc((0, 0.3, 0), (0, 1, 0), 0.5)])])
    assert np.allclose(_heights(alone, [0.7], [-0.7]), -0.8)


def test_a_declared_mesh_without_inside_vector_placed_in_csg_is_never_inside():
    tent = Mesh([(-1, 0, -1), (1, 0, -1), (0, 0, 1)], [[0, 1, 2]])
    placed = Instance(tent, transform=Transform.translate((0, 0.2, 0)))
    assert not placed.has_inside
    node = Difference([_cube(), placed])
    assert np.allclose(_heights(node, [0.0, 0.5], [0.0, -0.5]), 0.2)
    assert not inside(node, np.array([[0.0, 0.5, 0.0]]), np.tile(DOWN, (1, 1))).any()


def _tent(scale=1.0):
    """Four triangles of a pyramid without inside_vector (its base open), apex at y = 0.8 * scale."""
    apex = (0, 0.8, 0)
    base = [(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1)]
    return Mesh(np.array(base + [apex]) * scale, [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]])


def test_a_mesh_in_csg_lists_the_crossings_of_povrays_walk_of_its_tree():
    """POV-Ray's walk stops at a box entered beyond the last hit: a ray up through a tent cut by a
    sphere meets the tent's base edge outside the sphere first, and its face inside the sphere is
    never listed; from past that first crossing the face is hit.  (Scene 163's shadow ray, measured
    in POV-Ray by trace(): no hit, and <0.21648, 0.78682, 0.08682> from half a unit on.)"""
    node = Intersection([Sphere((0, 0.3, 0), 0.75), _tent(1.2)])
    o = np.array([[-1.25483, -0.2, 1.48517]])
    d = np.array([[7.45483, 5.0, -7.08517]])
    d /= np.linalg.norm(d)
    every = combine("intersection", node.items[0].intervals(o, d), node.items[1].intervals(o, d))
    assert np.isfinite(every.t).any()               # all crossings: the face inside the sphere is there
    assert not np.isfinite(node.hit(o, d, 1e-6, np.inf).t).any()
    h = node.hit(o + 0.5 * d, d, 1e-6, np.inf)
    assert np.allclose(o[0] + 0.5 * d[0] + h.t[0] * d[0], [0.21648, 0.78682, 0.08682], atol=2e-5)


def test_inverting_member_by_member_keeps_the_inside_of_solids():
    """For solids, POV-Ray's inverting by members and the complement agree (De Morgan)."""
    rng = np.random.default_rng(3)
    p = rng.uniform(-1.2, 1.2, (400, 3))
    d = np.tile([0.3, 0.7, 0.2], (len(p), 1))
    a, b = Sphere((0.3, 0, 0), 0.7), _cube(0.6)
    for node in (Union([a, b]), Merge([a, b]), Intersection([a, b]), Difference([a, b])):
        held = inside(node, p, d)
        node.inverse = True
        assert np.array_equal(inside(node, p, d), ~held)
        outer = Difference([_cube(1.3), node])
        assert np.array_equal(inside(outer, p, d), held)        # subtracting the inverse: the node again
        node.inverse = False


def _thin_trees():
    yield "union of triangles", Difference([_cube(), Union([_flat_triangle(0.0), _flat_triangle(0.3)])])
    yield "sphere and triangle", Difference([_cube(), Union([Sphere((0.5, 0, 0.5), 0.5), _flat_triangle(0.2)])])
    yield "carved", Difference([_cube(), Intersection([Sphere((0, 0.8, 0), 0.5), _flat_triangle(0.5)])])
    yield "inverse intersection", Intersection([_cube(), Intersection([Sphere((0, 0.5, 0), 0.6), _flat_triangle(0.1)],
                                                                      inverse=True)])
    yield "placed mesh", Difference([_cube(), Instance(_flat_triangle(0.0), transform=Transform.translate((0, 0.2, 0)))])


@pytest.mark.parametrize("name", [n for n, _ in _thin_trees()])
def test_the_kernels_invert_by_members_as_the_numpy_nodes(name):
    """The compiled program of each tree (its inverted members asked member by member) answers
    ray for ray as the numpy node does."""
    tree = dict(_thin_trees())[name].transformed(Transform.rotate((20, 30, 10)))
    tree.texture_id = 2
    rows, rest = split_flat([tree])
    assert rest == [] and rows[0].program
    flat = FlatPrimitives(rows, compiled.load())
    rng = np.random.default_rng(7)
    o = rng.normal(size=(4000, 3)) * 3.0
    d = rng.normal(size=(4000, 3)) * 0.5 - o
    d /= np.linalg.norm(d, axis=1)[:, None]
    want, got = tree.hit(o, d, 1e-4, 1e7), flat.hit(o, d, 1e-4, 1e7)
    assert np.array_equal(got.found, want.found)
    assert np.allclose(got.t[want.found], want.t[want.found], rtol=1e-10)
    if name == "union of triangles":
        assert not want.found.any()
    else:
        assert want.found.sum() > 100


def test_a_union_with_a_disc_inside_csg_is_left_to_the_numpy_nodes():
    """The kernels' union drops its members' crossings inside one another, which a ray reaches
    through a disc's plane beyond its rim: such a CSG stays a numpy node; without the disc it is a program."""
    with_disc = Intersection([_cube(), Union([Disc((0, 0.3, 0), (0, 1, 0), 0.5), _flat_triangle(-0.2)])])
    without = Intersection([_cube(), Union([Sphere((0, 0.3, 0), 0.5), _flat_triangle(-0.2)])])
    assert split_flat([with_disc])[1] == [with_disc]
    rows, rest = split_flat([without])
    assert rest == [] and rows[0].program


def test_a_union_in_csg_seen_through_its_textures_is_left_to_the_numpy_nodes():
    """Through a texture that lets light through, a ray meets the union's inner crossings too: a CSG
    holding a plain union whose leaves wear such a texture stays a numpy node; a merge's has none."""
    def tree(kind):
        node = Intersection([kind([Sphere((-0.4, 0, 0), 0.8), Sphere((0.4, 0, 0), 0.8)]), _cube(0.5)])
        node.texture_id = 3
        return node
    assert split_flat([tree(Union)], see_through=frozenset({3}))[1] != []
    assert split_flat([tree(Union)], see_through=frozenset({4}))[1] == []
    assert split_flat([tree(Merge)], see_through=frozenset({3}))[1] == []


def test_a_julia_fractal_in_a_union_in_csg_reports_every_crossing():
    julia = JuliaFractal((-0.083, 0.0, -0.83, -0.025), max_iteration=6, precision=15)
    union = Union([julia, Sphere((0, -3, 0), 0.2)])
    o = np.array([[-3.0, 0.05, 0.02]])
    d = np.array([[1.0, 0.0, 0.0]])
    alone = julia.intervals(o, d)
    listed = member_intervals(union, o, d)
    assert np.isfinite(alone.t).sum() == 1 and np.isfinite(listed.t).sum() >= 2
    assert np.isfinite(member_intervals(julia, o, d).t).sum() == np.isfinite(listed.t).sum()


SCENES = {"160_thin_in_csg_unions.pov", "161_julia_in_csg_unions.pov", "162_parametric_csg_uv.pov",
          "163_declared_mesh_in_csg.pov", "164_transparent_unions_in_csg.pov"}


def test_the_scenes_load():
    from pathlib import Path
    for name in SCENES:
        load_scene(str(Path(__file__).resolve().parent.parent / "scenes" / name), width=16, height=12)
