"""The compiled closest-hit kernel answers as the nodes' batch path does.

The flat table's kernel (``tracer/compiled/kernels/closest.py``, built at install time)
and the numpy nodes (whose primitives run the same kernel math over arrays) must agree
ray for ray, through transforms, instances, CSG and the hierarchy: same nearest t, same surface normal
direction, same texture; the shadow query must block exactly the rays the
numpy query finds a hit on.  Whole renders with and without the kernel must
agree to rounding.
"""
import numpy as np
import pytest

from tracer import Camera, Checker, Finish, PointLight, Scene, Solid, Texture, Transform, compiled, render
from tracer.csg import Difference, Intersection, Merge, Union
from tracer.compiled.layout import CSG
from tracer.flat import FlatPrimitives, split_flat
from tracer.instance import Instance
from tracer.clip import Bounded
from tracer.shapes import Box, Cone, Cylinder, Disc, Plane, Quadric, Quartic, Sphere, Torus
from tracer.transform import IDENTITY

from oracles import hierarchy as oracle_hierarchy
from oracles import shapes as oracle_shapes


def on_numpy_alone(monkeypatch, fn, *args, **kwargs):
    """``fn(*args, **kwargs)`` with the compiled kernels switched off (``POVC_KERNELS=numpy``)."""
    monkeypatch.setenv("POVC_KERNELS", "numpy")
    try:
        return fn(*args, **kwargs)
    finally:
        monkeypatch.delenv("POVC_KERNELS")


def test_the_kernel_is_built_and_matches_its_source():
    kernels = compiled.load()
    assert kernels is not None, "run 'make venv' (python -m tracer.compiled.build)"
    assert kernels.__name__.endswith(compiled.module_name())


def _placed(shape, seed):
    rng = np.random.default_rng(seed)
    t = (Transform.scale(rng.uniform(0.5, 2.0, 3))
         .then(Transform.rotate(rng.uniform(-180, 180, 3)))
         .then(Transform.translate(rng.uniform(-0.5, 0.5, 3))))
    return shape.transformed(t)


SHAPES = {
    "sphere": lambda: Sphere((0.2, 0, 0), 0.8),
    "box": lambda: Box((-1, -0.5, -0.2), (0.6, 1, 0.9)),
    "plane": lambda: Plane((0.3, 1, -0.2), 0.1),
    "cone": lambda: Cone((0, -1, 0), 0.9, (0, 1, 0.2), 0.3),
    "open cone": lambda: Cone((0, -1, 0), 0.9, (0, 1, 0), 0.0, open=True),
    "cylinder": lambda: Cylinder((0, -1, 0), (0.3, 1, 0), 0.6),
    "disc": lambda: Disc((0, 0.1, 0), (0.2, 1, 0.1), 1.0, 0.3),
    "quadric": lambda: Quadric((1, -0.5, 0.8), (0.2, 0.1, -0.3), (0.1, 0, 0.2), -0.6),
    "paraboloid": lambda: Quadric((1, 0, 1), (0, 0, 0), (0, -1, 0), 0.0),
    "torus": lambda: Torus(0.9, 0.3),
    "thin torus": lambda: Torus(1.0, 0.02),
    "isosurface": lambda: _isosurface(BUMPY, max_gradient=2.0),
    "isosurface in a sphere": lambda: _isosurface("f_torus(x, y, z, 0.6, 0.25)", container="sphere",
                                                  radius=1.0, threshold=0.05, normal="central"),
    "open isosurface": lambda: _isosurface("y - 0.3 * sin(3*x) * cos(2*z)", corner1=(-1, -0.5, -1),
                                           corner2=(1, 0.5, 1), open=True, max_trace=3, max_gradient=1.5),
    "noise isosurface": lambda: _isosurface("y - 0.5 * f_noise3d(2*x, 0, 2*z)", corner1=(-1, -0.2, -1),
                                            corner2=(1, 0.6, 1), max_gradient=3.0, accuracy=0.002),
    "smooth mesh": lambda: _ball_mesh(),
    "height field": lambda: _height_field(smooth=False),
    "smooth height field": lambda: _height_field(smooth=True, water_level=0.3),
    "julia fractal": lambda: _julia(function="cube"),
    "hypercomplex julia fractal": lambda: _julia(algebra="hypercomplex", slice=(0.2, 0.1, 0.0, 1.0)),
}


def _julia(**options):
    from tracer.shapes.julia import JuliaFractal
    return JuliaFractal((-0.083, 0.0, -0.83, -0.025), max_iteration=8, precision=15, **options)


def _ball_mesh():
    """A sphere of 10 x 16 quads, its vertex normals the radius: smooth triangles over shared vertices."""
    from tracer.shapes.mesh import SinglePrecisionMesh
    theta, phi = np.meshgrid(np.linspace(0, np.pi, 11), np.linspace(0, 2 * np.pi, 16, endpoint=False), indexing="ij")
    v = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta), np.sin(theta) * np.sin(phi)], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(10), np.arange(16), indexing="ij")
    a, b = i * 16 + j, i * 16 + (j + 1) % 16
    faces = np.concatenate([np.stack([a, b, b + 16], -1), np.stack([a, b + 16, a + 16], -1)]).reshape(-1, 3)
    return SinglePrecisionMesh(v, faces, v, faces, inside=(0, 1, 0))


def _height_field(**options):
    from tracer.shapes.height_field import HeightField
    z, x = np.mgrid[0:37, 0:45]
    heights = (np.sin(x / 5.0) * np.cos(z / 4.0) + 1.2) * 25000 + (x * 7 + z * 13) % 900
    shape = HeightField(heights.astype(np.int64), **options)
    return shape.transformed(Transform.translate((-0.5, -0.5, -0.5)).then(Transform.scale((2.0, 1.5, 2.0))))


def _isosurface(text, **options):
    from tracer.functions import Function
    from tracer.functions.internal import formula
    from tracer.shapes import Isosurface
    return Isosurface(Function(("x", "y", "z"), formula(text)), **options)


def _rays(n, seed):
    rng = np.random.default_rng(seed)
    o = rng.normal(size=(n, 3)) * 3.0
    target = rng.normal(size=(n, 3)) * 0.7
    d = target - o
    d /= np.linalg.norm(d, axis=1)[:, None]
    # some rays along the axes, where slabs and caps meet zero components
    d[: n // 10] = np.eye(3)[rng.integers(0, 3, n // 10)] * rng.choice([-1, 1], (n // 10, 1))
    return o, d


@pytest.mark.parametrize("name", sorted(SHAPES))
def test_kernel_hits_equal_numpy_hits(monkeypatch, name):
    shape = _placed(SHAPES[name](), seed=len(name))
    shape.texture_id = 3
    flat = FlatPrimitives(split_flat([shape])[0], compiled.load())
    assert flat.count == 1
    o, d = _rays(4000, seed=7)
    tmin, tmax = 1e-4, 1e7
    want = on_numpy_alone(monkeypatch, shape.hit, o, d, tmin, tmax)
    if "isosurface" in name:
        # the search measures the same steepest slope (POV-Ray's max_gradient warning)
        numpy_slope, shape.gradient_found = shape.gradient_found, 0.0
        got = flat.hit(o, d, tmin, tmax)
        assert numpy_slope > 0 and shape.gradient_found == pytest.approx(numpy_slope, rel=1e-9)
    else:
        got = flat.hit(o, d, tmin, tmax)
    assert want.found.sum() > 50, "the rays should hit the shape often"
    assert np.array_equal(got.found, want.found)
    f = want.found
    assert np.allclose(got.t[f], want.t[f], rtol=1e-10, atol=1e-12)
    gn = got.normal[f] / np.linalg.norm(got.normal[f], axis=1)[:, None]
    wn = want.normal[f] / np.linalg.norm(want.normal[f], axis=1)[:, None]
    assert np.allclose(gn, wn, atol=1e-9)
    assert (got.texture[f] == 3).all() and (got.leaf[f] == shape.leaf_id).all()
    # the shadow query: blocked exactly where something lies between the ends
    limit = np.full(len(o), 4.0)
    blocked = flat.blocked(o, d, np.full(len(o), tmin), limit)
    assert np.array_equal(blocked, shape.hit(o, d, tmin, limit).found)


def test_hierarchy_finds_the_nearest_of_many():
    rng = np.random.default_rng(3)
    spheres = [Sphere(c, r) for c, r in zip(rng.uniform(-5, 5, (300, 3)), rng.uniform(0.1, 0.6, 300))]
    boxes = [Box(c - 0.3, c + 0.3) for c in rng.uniform(-5, 5, (100, 3))]
    group = Union(spheres + boxes)
    flat = FlatPrimitives(split_flat([group])[0], compiled.load())
    assert flat.count == 400 and len(flat.node_lo) > 100
    o, d = _rays(3000, seed=11)
    o *= 3
    want, got = group.hit(o, d, 1e-4, 1e7), flat.hit(o, d, 1e-4, 1e7)
    assert want.found.sum() > 1000
    assert np.array_equal(got.found, want.found)
    assert np.allclose(got.t[want.found], want.t[want.found], rtol=1e-10)
    assert np.array_equal(got.leaf, want.leaf)


def test_the_compiled_hierarchy_is_the_numpy_one():
    """The kernel builds the same bounding hierarchy as the numpy oracle (tests/oracles), node for
    node: the surface area heuristic on a few hundred boxes, the median split above SAH_LIMIT."""
    from tracer import flat as flat_module
    rng = np.random.default_rng(8)
    spheres = [Sphere(c, r) for c, r in zip(rng.uniform(-5, 5, (600, 3)) ** 3, rng.uniform(0.1, 0.6, 600))]
    carved = [Difference([Box(c - 0.5, c + 0.5), Sphere(c, 0.6)]) for c in rng.uniform(-5, 5, (20, 3))]
    rows = split_flat([Union(spheres + carved + [Plane((0, 1, 0), -3)])])[0]
    for limit in (flat_module.SAH_LIMIT, 100):
        flat_module_limit = flat_module.SAH_LIMIT
        flat_module.SAH_LIMIT = limit
        try:
            compiled_tree = FlatPrimitives(rows, compiled.load())
        finally:
            flat_module.SAH_LIMIT = flat_module_limit
        in_tree = np.array([r.in_tree for r in rows])
        bounded = np.setdiff1d(np.nonzero(in_tree)[0], compiled_tree.unbounded)
        alone = compiled_tree.kind[bounded] == CSG
        want = oracle_hierarchy.build_hierarchy(bounded, *(b[bounded] for b in flat_module._world_boxes(rows)), alone,
                                                flat_module.LEAF_SIZE, limit)
        assert len(compiled_tree.node_lo) > 300
        for name, value in want.items():
            assert np.array_equal(getattr(compiled_tree, name), value), name
        # each CSG row sits in a leaf of its own: its box is tested before its crossings are computed
        leaves = compiled_tree.node_count > 0
        for first, count in zip(compiled_tree.node_first[leaves], compiled_tree.node_count[leaves]):
            kinds = compiled_tree.kind[compiled_tree.order[first:first + count]]
            assert count == 1 or not (kinds == CSG).any()
        assert (compiled_tree.kind[compiled_tree.order] == CSG).sum() == 20


def test_only_plain_primitives_are_flattened():
    csg = Difference([Box(), Sphere((0, 0, 0), 1.2)])
    torus = Torus(1, 0.2)
    torus.inverse = True             # an inverse primitive alone stays a numpy node
    torus_csg = Intersection([Torus(1, 0.2), Box()])
    shared = Union([Sphere((0, 0, 0), 1), Box((0, 0, 0), (1, 1, 1))])
    placed = [Instance(shared, transform=Transform.translate((k, 0, 0))) for k in range(3)]
    plain = Union([Sphere(), Plane((0, 1, 0), -1)])
    rows, rest = split_flat([csg, torus, torus_csg, plain, *placed])
    assert rest == [torus]
    # the difference: one program row and its two leaves; the same for the intersection;
    # then the union's two rows and the instances' six
    assert [r.program is not None for r in rows[:6]] == [True, False, False, True, False, False]
    assert [op for op, _, _ in rows[0].program] == [0, 0, 3] and len(rows) == 6 + 2 + 2 * 3
    # each instance's rows carry its own placement into the shared shapes
    assert sorted(r.world.matrix[0, 3] for r in rows if r.shape is shared.items[0]) == [0, 1, 2]


def _csg_trees():
    """CSG of every kind over the plain primitives, nested, inverted, with half-spaces."""
    ball, cube = lambda: Sphere((0, 0, 0), 1.1), lambda: Box((-1, -1, -1), (1, 1, 1))
    rod = lambda axis: Cylinder(-1.5 * np.eye(3)[axis], 1.5 * np.eye(3)[axis], 0.45)
    yield "classic", Difference([Intersection([cube(), ball()]), Union([rod(0), rod(1), rod(2)])])
    yield "merge", Merge([ball(), Box((0, -0.5, -0.5), (1.8, 0.5, 0.5)), Cone((0, 0, 0), 0.8, (0, 2, 0), 0)])
    yield "half-space", Intersection([ball(), Plane((1, 1, 0), 0.2), Quadric((1, 0, 1), (0, 0, 0), (0, 0, 0), -0.5)])
    inv = Sphere((0, 0, 0), 0.7)
    inv.inverse = True
    yield "inverse", Intersection([cube(), inv])
    slabs = [Box((-1, -1, z), (1, 1, z + 0.3)) for z in np.linspace(-1, 0.8, 6)]
    yield "stacked", Difference([Union(slabs), Cylinder((0, 0, -2), (0, 0, 2), 0.5)])
    # coincident faces: the tolerance removes the sliver, in both paths alike
    yield "coincident", Difference([cube(), Box((-1, -0.5, -0.5), (0, 0.5, 0.5))])
    yield "tori", Union([Difference([Torus(1, 0.35), ball()]), Intersection([Torus(0.8, 0.3), cube()])])
    # clipped_by: the crossings inside every clipping solid, no surfaces of the clips
    from tracer.clip import Clipped
    yield "clipped", Clipped(ball(), [Box((-2, -0.4, -2), (2, 2, 2)), Plane((1, 0, 0.4), 0.3)])
    yield "clipped csg", Union([Clipped(Difference([cube(), ball()]), [Sphere((0.5, 0.5, 0), 1.4)]),
                                Clipped(Torus(1.2, 0.2), [inv])])
    yield "csg of clipped", Difference([Clipped(ball(), [Box((-2, -2, -2), (2, 0.5, 2))]), rod(1)])
    # bounded_by: only the rays that meet the bounds (and their box) ahead see the object
    yield "bounded", Bounded(ball(), [Box((-2, -0.3, -2), (2, 0.3, 2)), Sphere((0.3, 0, 0), 1.0)])
    yield "bounded union", Bounded(Union([ball(), Box((0, -0.5, -0.5), (1.8, 0.5, 0.5))]), [Sphere((0.6, 0, 0), 0.9)])
    yield "bounded quartic", Difference([Bounded(Quartic(oracle_shapes.torus_quartic(1.0, 0.35)), [Sphere((0, 0, 0), 1.2)]),
                                         rod(2)])
    # isosurfaces: every root (all_intersections), closed by the container where the ray leaves it
    bumpy = "sqrt(x*x + y*y + z*z) - 0.8 + 0.1 * sin(8*x) * sin(8*y) * sin(8*z)"
    yield "isosurfaces", Union([
        Difference([_isosurface(bumpy, max_gradient=2.0, max_trace=10), Box((0, 0, -2), (2, 2, 0)), rod(0)]),
        Intersection([_isosurface("f_torus(x, y, z, 0.6, 0.25)", container="sphere", radius=0.9, max_trace=4,
                                  normal="central"), Plane((0, 1, 0.3), 0.1)])])


# POV-Ray's closed-form quartic magnifies the last-bit differences between the two paths'
# ray transforms (measured: 2.3e-9 relative at most)
RTOL = {"bounded quartic": 1e-8}


@pytest.mark.parametrize("name", [n for n, _ in _csg_trees()])
def test_kernel_csg_equals_numpy_csg(name):
    tree = _placed(dict(_csg_trees())[name], seed=len(name))
    tree.texture_id = 2
    rows, rest = split_flat([tree])
    assert rest == [] and rows[0].program
    flat = FlatPrimitives(rows, compiled.load())
    o, d = _rays(6000, seed=5)
    want, got = tree.hit(o, d, 1e-4, 1e7), flat.hit(o, d, 1e-4, 1e7)
    assert want.found.sum() > 500
    assert np.array_equal(got.found, want.found)
    f = want.found
    assert np.allclose(got.t[f], want.t[f], rtol=RTOL.get(name, 1e-10), atol=1e-12)
    assert np.array_equal(got.leaf, want.leaf)
    gn = got.normal[f] / np.linalg.norm(got.normal[f], axis=1)[:, None]
    wn = want.normal[f] / np.linalg.norm(want.normal[f], axis=1)[:, None]
    assert np.allclose(gn, wn, atol=1e-9)
    assert (got.texture[f] == 2).all()


def test_nested_textures_take_their_points_in_the_owners_frame():
    inner = Sphere((0, 0, 0), 1)
    group = Union([inner], transform=Transform.translate((2, 0, 0)))
    outer = Union([group], transform=Transform.scale(2))
    group.texture_id = 5
    rows, _ = split_flat([outer])
    flat = FlatPrimitives(rows, compiled.load())
    o = np.array([[4.0, 0.0, -10.0]])
    d = np.array([[0.0, 0.0, 1.0]])
    h = flat.hit(o, d, 1e-4, 1e7)
    # the hit (4, 0, -2) in world space is (2, 0, -1) in the group's parent (outer's) space
    assert h.texture[0] == 5 and np.allclose(h.ppoint[0], (2, 0, -1))
    want = outer.hit(o, d, 1e-4, 1e7)
    assert np.allclose(want.ppoint[0], h.ppoint[0])


def _mixed_scene():
    scene = Scene(camera=Camera.look_at(location=(3, 3, -6), look_at=(0, 0.5, 0), angle=50))
    scene.add(Plane((0, 1, 0), 0, texture=Texture(Checker((1, 1, 1), (0.1, 0.1, 0.1)))))
    scene.add(Difference([Box((-1, 0, -1), (1, 2, 1)), Sphere((0, 1, 0), 1.3)],
                         texture=Texture(Solid((1, 0.4, 0.2)), Finish(phong=0.6, metallic=0.8))))
    ring = Union([Sphere((np.cos(a) * 2.5, 0.5, np.sin(a) * 2.5), 0.4) for a in np.linspace(0, 6, 9)],
                 texture=Texture(Solid((0.2, 0.5, 1)), Finish(reflection=np.full(3, 0.3), specular=0.4)))
    scene.add(ring)
    scene.add(Cylinder((-3, 0, 2), (-3, 2, 2), 0.5, texture=Texture(Checker((1, 0, 0), (0, 1, 0)))
                       .transformed(Transform.scale(0.25))))
    scene.add(Torus(1.5, 0.2).transformed(Transform.translate((0, 2.5, 0))))
    glow = Sphere((0, 3, 0), 0.3)
    glow.inverse = True              # stays a numpy node: both paths meet in one picture
    scene.add(glow)
    scene.lights.append(PointLight((5, 8, -6), (1, 1, 1)))
    scene.lights.append(PointLight((-5, 4, -3), (0.4, 0.4, 0.5)))
    scene.lights.append(PointLight((0, 3, -8), (0.2, 0.1, 0.1), shadowless=True))
    return scene


def test_render_with_and_without_the_kernel_agree(monkeypatch):
    with_kernel, stats = render(_mixed_scene(), 96, 72, workers=1)
    numpy_only, numpy_stats = on_numpy_alone(monkeypatch, render, _mixed_scene(), 96, 72, workers=1)
    assert compiled.load() is not None and stats["compiled_primitives"] == 1 + 3 + 9 + 1 + 1
    assert numpy_stats["compiled_primitives"] == 0
    assert np.abs(with_kernel - numpy_only).max() < 1e-6
    assert with_kernel.std() > 0.05         # a real picture, not a blank one


def _flat_scene():
    """Only flat primitives and point lights: the kernel traces whole ray trees (``tracer/paths.py``)."""
    from tracer import PatternPigment, SkySphere
    scene = _mixed_scene()
    scene.objects.pop()                       # the inverse sphere
    scene.settings.max_trace_level = 4
    scene.add(Sphere((2, 1.5, 1), 0.8, texture=Texture(
        PatternPigment("bozo", [(0, (1, 1, 0)), (1, (0, 0, 1))], transform=Transform.scale(0.3)),
        Finish(reflection=np.array([0.6, 0.7, 0.8]), metallic=0.5, phong=0.5))))
    scene.add(Plane((1, 0, 0), -4, texture=Texture(Solid((0.9, 0.9, 0.9)), Finish(reflection=np.full(3, 0.8)))))
    scene.sky_sphere = SkySphere([PatternPigment("gradient", [(0, (0.2, 0.3, 0.9)), (1, (1, 1, 1))],
                                                 vector=(0, 1, 0))])
    # glass: refracted, totally reflected inside, faded; transparent shadows filtered
    from tracer import Interior
    glass = Interior(ior=1.5, fade_distance=1.0, fade_power=2.0, fade_color=np.array([0.2, 0.6, 0.3]))
    scene.add(Sphere((-1.5, 1.2, -1.5), 0.7, texture=Texture(Solid((1, 1, 1, 0.8, 0.1)), Finish(phong=0.8),
                                                            interior=glass)))
    scene.add(Box((0.5, 0, -2.5), (1.5, 0.6, -1.5), texture=Texture(Solid((0.8, 1, 0.8, 0, 0.6)),
                                                                   interior=Interior(ior=1.33))))
    # a checker letting some light through, with a transform of its own
    scene.add(Box((-3, 0, -3), (-2.2, 1.5, -2.2), texture=Texture(
        Checker((1, 1, 1, 0, 0.5), (0.2, 0.2, 1, 0.4, 0), transform=Transform.scale(0.3)))))
    # every kind of light the kernel attenuates itself
    scene.lights += [PointLight((2, 6, -2), (0.6, 0.5, 0.3), kind="spot", point_at=(0, 0, 0), radius=12,
                                falloff=20, tightness=5),
                     PointLight((-2, 5, 1), (0.3, 0.6, 0.3), kind="cylinder", point_at=(-1, 0, 0), radius=0.8,
                                falloff=1.5, tightness=2),
                     PointLight((1, 4, -4), (0.2, 0.2, 0.3), parallel=True, point_at=(0, 0, 0)),
                     PointLight((0, 2, -3), (0.8, 0.2, 0.2), fade_distance=2.0, fade_power=2.0)]
    return scene


@pytest.mark.parametrize("orthographic", [False, True])
def test_whole_ray_trees_in_the_kernel_equal_the_numpy_stages(monkeypatch, orthographic):
    """Mirrors four deep, glass and filtered shadows, pattern pigments (left to numpy), a sky
    sphere, metallic highlights, shadowless, spot, cylinder, parallel and fading lights: the
    kernel's ray trees give the stage-by-stage pictures."""
    from tracer import paths

    def scene():
        s = _flat_scene()
        if orthographic:
            s.camera.orthographic, s.camera.right, s.camera.up = True, s.camera.right * 8, s.camera.up * 8
        return s

    whole, stats = render(scene(), 96, 72, workers=1)
    assert stats["compiled_paths"]
    monkeypatch.setattr(paths, "supports", lambda ps: False)
    staged, staged_stats = render(scene(), 96, 72, workers=1)
    monkeypatch.undo()
    numpy_only, _ = on_numpy_alone(monkeypatch, render, scene(), 96, 72, workers=1)
    assert not staged_stats["compiled_paths"] and staged_stats["compiled_primitives"] > 0
    assert np.abs(whole - staged).max() < 1e-9
    assert np.abs(whole - numpy_only).max() < 1e-6
    assert stats["rays"] == staged_stats["rays"]
    assert whole.std() > 0.05


def _foggy_bumpy_scene():
    """``_flat_scene`` in two fogs (one a turbulent ground fog), with normal patterns of every kind
    (on a mirror, on glass, scaled and rotated) and a hollow box the fog fills."""
    from tracer.fog import GROUND, Fog
    from tracer.normals import Normal
    scene = _flat_scene()
    scene.fogs = [Fog(distance=9.0, color=(0.7, 0.75, 0.8, 0.3, 0.1)),
                  Fog(distance=3.0, color=(0.9, 0.6, 0.5), type=GROUND, offset=0.3, alt=0.8,
                      turbulence=np.array([0.6, 0.4, 0.5]), turb_depth=0.4, octaves=4)]
    tilted = {0: Normal("bumps", 0.7, transform=Transform.scale(0.2)),                  # the floor
              2: Normal("wrinkles", 0.9, transform=Transform.rotate((20, 40, 0))),      # the ring
              6: Normal("dents", 1.5, transform=Transform.scale((0.3, 0.5, 0.3))),      # the mirror
              7: Normal("bumps", 0.3, transform=Transform.scale(0.1))}                  # the glass
    for index, normal in tilted.items():
        obj = scene.objects[index]
        obj.texture = obj.texture.copy()
        obj.texture.normal = normal
    assert scene.objects[7].texture.interior is not None
    hollow = Box((1.8, 0, -3), (2.6, 0.8, -2.2), texture=Texture(Solid((0.9, 0.9, 1, 0, 0.7))))
    hollow.hollow = True
    scene.add(hollow)
    return scene


def test_fog_and_normal_patterns_in_the_kernel_equal_the_numpy_stages(monkeypatch):
    """Fog (constant and turbulent ground fog, kept out of solid glass, filling a hollow box) and
    bumps, dents and wrinkles tilting normals on mirrors and glass: the kernel's ray trees give
    the stage-by-stage pictures and transmittance."""
    from tracer import paths
    whole, stats = render(_foggy_bumpy_scene(), 96, 72, workers=1)
    assert stats["compiled_paths"]
    monkeypatch.setattr(paths, "supports", lambda ps: False)
    staged, staged_stats = render(_foggy_bumpy_scene(), 96, 72, workers=1)
    monkeypatch.undo()
    plain, _ = render(_flat_scene(), 96, 72, workers=1)
    assert not staged_stats["compiled_paths"]
    assert np.abs(whole - staged).max() < 1e-8
    assert stats["rays"] == staged_stats["rays"]
    # the fog and the normals changed the picture (this is not the plain scene again)
    assert np.abs(whole - plain).max(axis=2).mean() > 0.02


def test_perlin_turbulence_in_a_fog_keeps_a_scene_out_of_the_kernel():
    """Generator 3 (Perlin) noise is numpy's alone: its turbulent fogs are traced in stages."""
    from tracer.fog import Fog
    scene = _flat_scene()
    scene.settings.noise_generator = 3
    scene.fogs = [Fog(distance=5.0, color=(0.5, 0.5, 0.5), turbulence=np.array([1.0, 1.0, 1.0]))]
    _, stats = render(scene, 24, 18, workers=1)
    assert not stats["compiled_paths"] and stats["compiled_primitives"] > 0
    scene.fogs[0].turbulence = None
    _, stats = render(scene, 24, 18, workers=1)
    assert stats["compiled_paths"]


def test_patterns_that_let_light_through_keep_a_scene_out_of_the_kernel():
    """Only constant pigments' filter and transmit are known to the kernel."""
    from tracer import PatternPigment
    scene = _flat_scene()
    scene.add(Sphere((0, 4, 0), 0.5, texture=Texture(PatternPigment("bozo", [(0, (1, 1, 1, 0, 0.5)),
                                                                            (1, (0, 0, 0, 0, 0))]))))
    _, stats = render(scene, 24, 18, workers=1)
    assert not stats["compiled_paths"] and stats["compiled_primitives"] > 0


def test_ray_trees_beyond_the_first_guess_of_records_are_traced_again(monkeypatch):
    """More hits of patterns than the first guess of records holds: traced again, with room for all."""
    from tracer import paths
    enough, _ = render(_flat_scene(), 48, 36, workers=1)
    monkeypatch.setattr(paths, "RECORDS_PER_RAY", 0.01)
    cramped, stats = render(_flat_scene(), 48, 36, workers=1)
    assert stats["compiled_paths"]
    assert np.array_equal(cramped, enough)


BUMPY = "sqrt(x*x + y*y + z*z) - 0.8 + 0.1 * sin(8*x) * sin(8*y) * sin(8*z)"


@pytest.mark.parametrize("options", [dict(max_gradient=2.0), dict(max_gradient=1.0, max_trace=3),
                                     dict(max_gradient=2.0, open=True, max_trace=2)])
def test_compiled_root_search_equals_numpy_search(monkeypatch, options):
    """The isosurface search's bookkeeping, compiled: the same roots, the same steepest slope."""
    from tracer.functions import Function
    from tracer.functions.internal import formula
    from tracer.shapes import Isosurface

    def search():
        iso = Isosurface(Function(("x", "y", "z"), formula(BUMPY)), corner1=(-1, -1, -1),
                         corner2=(1, 1, 1), **options)
        o, d = _rays(3000, seed=9)
        t, start, part = iso.crossings(o, d)
        return t, part, iso.gradient_found

    compiled_t, compiled_part, compiled_slope = search()
    numpy_t, numpy_part, numpy_slope = on_numpy_alone(monkeypatch, search)
    assert np.isfinite(numpy_t).sum() > 1000
    assert np.array_equal(compiled_t, numpy_t) and np.array_equal(compiled_part, numpy_part)
    assert compiled_slope == numpy_slope > 0


