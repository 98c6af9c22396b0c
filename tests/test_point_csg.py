"""CSG and clipping with height fields and julia fractals (tracer/point_csg.py).

The height field's point test is checked against the surface height interpolated on its
triangles (an oracle written here); a julia fractal's successive crossings against its iteration
between them; the SDL builds the point-tested nodes.  Pictures: 103_shapes_more (tests/test_scenes.py).
"""
import numpy as np

from sdl import parse_text
from tracer.point_csg import (PointTestedClipped, PointTestedDifference, PointTestedIntersection,
                              height_field_inside, successive)
from tracer.shapes.height_field import HeightField
from tracer.shapes.julia import JuliaFractal

RNG = np.random.default_rng(8)


def _surface_height(hf, gx, gz):
    """The height of the triangle over grid point (gx, gz): (x0, z0)-(x0+1, z0)-(x0, z0+1) below the
    diagonal, (x0+1, z0+1)-(x0, z0+1)-(x0+1, z0) above, heights raised to the water level."""
    x0, z0 = int(np.floor(gx)), int(np.floor(gz))
    fx, fz = gx - x0, gz - z0
    h = lambda x, z: max(hf.h[z, x], hf.ymin)
    if fx + fz < 1.0:
        return h(x0, z0) + fx * (h(x0 + 1, z0) - h(x0, z0)) + fz * (h(x0, z0 + 1) - h(x0, z0))
    return (h(x0 + 1, z0 + 1) + (1 - fx) * (h(x0, z0 + 1) - h(x0 + 1, z0 + 1))
            + (1 - fz) * (h(x0 + 1, z0) - h(x0 + 1, z0 + 1)))


def test_height_field_inside_is_below_its_triangles():
    hf = HeightField(RNG.integers(0, 65535, (9, 12)), water_level=0.2)
    q = np.column_stack([RNG.uniform(-0.1, 1.1, 3000), RNG.uniform(0, 1.1, 3000), RNG.uniform(-0.1, 1.1, 3000)])
    got = height_field_inside(hf, q)
    g = q * hf.scale
    want = np.array([0 <= x < hf.nx - 1 and 0 <= z < hf.nz - 1 and y < hf.ymax and
                     (y < hf.ymin or y < _surface_height(hf, x, z)) for x, y, z in g])
    assert got.sum() > 500 and (~got).sum() > 500
    assert np.mean(got == want) > 0.999          # (points within rounding of a triangle may differ)


def test_julia_crossings_alternate_in_and_out():
    julia = JuliaFractal((-0.5, 0.5, 0.0, -0.4), algebra="quaternion", function="cube", max_iteration=8,
                         precision=50)
    o = np.column_stack([RNG.uniform(-0.6, 0.6, (40, 2)), np.full(40, -3.0)])
    d = np.tile([0.0, 0.0, 1.0], (40, 1))
    iv = successive(julia, o, d, lambda rows, t: np.ones(t.shape, bool), all_of_them=True)
    many = 0
    for r in range(len(o)):
        ts = iv.t[r][np.isfinite(iv.t[r])]
        if len(ts) < 2:
            continue
        many += 1
        mids = (ts[:-1] + ts[1:]) / 2
        state = julia.inside_points(o[r] + mids[:, None] * d[r])
        assert np.all(state[1:] != state[:-1])           # each crossing changes the state
    assert many > 5


def test_csg_and_clips_with_them_are_point_tested():
    scene = parse_text("""#version 3.7;
intersection { julia_fractal { <0.3, 0.2, 0, 0> } box { -1, 1 } }
difference { box { -1, 1 } height_field { function 8, 8 { x * z } } }
sphere { 0, 1 clipped_by { height_field { function 8, 8 { x } } } }
height_field { function 8, 8 { x } clipped_by { sphere { 0, 0.5 } } }
""", "t.pov")
    kinds = [type(o) for o in scene.objects]
    assert kinds == [PointTestedIntersection, PointTestedDifference, PointTestedClipped, PointTestedClipped]
