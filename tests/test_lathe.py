"""lathe (tracer/shapes/lathe.py): POV-Ray's profile segments, crossings and normals.

A rectangular profile is a closed cylinder, crossing for crossing; every spline type against
the lathe's own inside test (the midpoint between two crossings is inside exactly when an odd
number lie before it), and the normals against the ray (entering crossings face the ray).
"""
import math

import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.shapes import Cylinder, Lathe
from tracer.shapes import lathe as lathe_kernels
from tracer.shapes.base import MAX_CROSSINGS
from tracer.shapes.lathe import inside_profile
from tracer.shapes.splines import unpack

SEED = 5      # each test draws its own rays, whichever tests ran before it in this process
LATHES = {
    "linear": dict(points=[(2, 1), (2, -1), (3, -1), (3.4, -2), (4, -1.1), (3.6, -0.9), (2.6, 0), (3.6, 0.9),
                           (4, 1.1), (3.4, 2), (3, 1), (2, 1)]),
    "quadratic": dict(points=[(0, -0.2), (0, 0), (1, 0.2), (1.2, 1), (0.6, 1.8), (0, 2), (0, 2.2)],
                      spline="quadratic_spline"),
    "cubic": dict(points=[(0.5, 0.2), (0.8, 0), (1.2, 0.5), (0.9, 1.2), (0.4, 1.6), (0.3, 0.8), (0.4, 0.3),
                          (0.8, 0), (1.2, 0.5)], spline="cubic_spline"),
    "cubic sturm": dict(points=[(0.5, 0.2), (0.8, 0), (1.2, 0.5), (0.9, 1.2), (0.4, 1.6), (0.3, 0.8),
                                (0.4, 0.3), (0.8, 0), (1.2, 0.5)], spline="cubic_spline", sturm=True),
    "bezier": dict(points=[(0, 0), (0.6, 0.2), (1.6, 0.6), (1.2, 1), (1.2, 1), (1, 1.3), (0.3, 1.2), (0, 1.8)],
                   spline="bezier_spline"),
}


def _rays(n, spread=5.0, scale=(3.0, 1.0, 3.0)):
    rng = np.random.default_rng(SEED)
    o = rng.uniform(-spread, spread, (n, 3))
    target = rng.uniform(-1.0, 1.0, (n, 3)) * scale + [0.0, 0.5, 0.0]
    return o, target - o


def test_a_rectangular_profile_is_a_cylinder():
    lathe = Lathe([(0, 0), (1, 0), (1, 1), (0, 1)])
    cylinder = Cylinder((0, 0, 0), (0, 1, 0), 1.0)
    o, d = _rays(400, scale=(1, 1, 1))
    tl, sl, part = lathe.crossings(o, d)
    tc, _, _ = cylinder.crossings(*cylinder.to_local(o, d))
    count = np.isfinite(tc).sum(1)
    assert np.array_equal(np.isfinite(tl).sum(1), count) and count.max() == 2
    assert np.allclose(np.where(np.isfinite(tc), tc, 0)[:, :2], np.where(np.isfinite(tl), tl, 0)[:, :2])
    assert lathe.closed and not sl.any()


@pytest.mark.parametrize("name", sorted(LATHES))
def test_crossings_bound_the_solid_and_normals_point_out(name):
    lathe = Lathe(**LATHES[name])
    size = max(lathe.profile_box[1], 1.0)
    o, d = _rays(300, spread=3 * size, scale=(size, lathe.profile_box[3], size))
    t, start, part = lathe.crossings(o, d)
    assert not start.any()
    # a segment whose radius dips below 0 (the quadratic profile's top, overshooting the axis) has a
    # surface (x(w)^2 turns its radius about) that POV-Ray's inside test, reading x(w) itself, does not
    # hold: its crossings bound no inside, in POV-Ray too (test_a_segment_below_the_axis...)
    below_axis = {j for j, (_, rect) in enumerate(lathe.segments) if rect[0] < 0}
    checked = 0
    for r in range(len(o)):
        ts = t[r][np.isfinite(t[r])]
        assert np.all(np.diff(ts) >= 0)
        if len(ts) < 2 or below_axis & {unpack(int(p))[0] for p in part[r, :len(ts)]}:
            continue
        mids = o[r] + (0.6 * ts[:-1] + 0.4 * ts[1:])[:, None] * d[r]     # off the vertices' levels
        gaps = np.diff(ts) > 1e-6
        inside = np.array([inside_profile(lathe.segments, lathe.profile_box, lathe.sturm, math.hypot(x, z), y)
                           for x, y, z in mids])
        odd = np.arange(1, len(ts)) % 2 == 1
        if lathe.closed:
            assert np.array_equal(inside[gaps], odd[gaps]), (name, r)
        n = lathe.local_normal(o[r] + ts[:, None] * d[r], part[r, :len(ts)])
        facing = n @ d[r]
        entering = np.arange(len(ts)) % 2 == 0
        if lathe.closed:
            assert np.all((facing < 0)[entering]) and np.all((facing > 0)[~entering]), (name, r)
        checked += 1
    assert checked > 30


def _segments_crossed(lathe, o, d):
    """The segments the kernel's crossings of the line o + t d lie on, in order."""
    ts, parts = np.empty(MAX_CROSSINGS), np.empty(MAX_CROSSINGS, np.int64)
    n, _ = lathe_kernels.crossings(lathe.parameter_row(), 0, *map(float, o), *map(float, d), ts, parts)
    return [unpack(int(p))[0] for p in parts[:n]]


def test_a_segment_below_the_axis_is_met_only_through_its_bounding_ring_s_inner_wall():
    """POV-Ray (lathe.cpp, bcyl.cpp) solves a segment only where the line crosses its bounding ring,
    whose radii it squares: the quadratic profile's last segment, from (0, 2) to (0, 2.2) with its
    radius down to -0.075, has a ring inside out (inner wall of radius 0.075, no outer one), so a ray
    down through both its caps misses that segment's spindle and one through its wall meets it."""
    lathe = Lathe(**LATHES["quadratic"])
    last = len(lathe.segments) - 1
    assert lathe.segments[last][1][:2] == pytest.approx((-0.075, 0.0))
    assert last not in _segments_crossed(lathe, (0.01, 5.0, 0.02), (0.0, -1.0, 0.0))
    assert _segments_crossed(lathe, (-1.0, 2.1, 0.01), (1.0, 0.0, 0.0)) == [last, last]
    assert _segments_crossed(lathe, (-1.0, 2.4, 0.01), (1.0, -0.3, 0.0)).count(last) == 2
    # a segment with its ring the right way out is solved as before: the body's side, the bottom
    assert _segments_crossed(lathe, (-3.0, 0.5, 0.0), (1.0, 0.001, 0.0)) == [1, 1]


def test_open_and_closed_profiles():
    assert Lathe(**LATHES["linear"]).closed and Lathe(**LATHES["bezier"]).closed
    assert not Lathe([(0, 0), (1, 0), (1, 1)]).closed


def _scene(tmp_path, body):
    f = tmp_path / "t.pov"
    f.write_text("camera { location <0, 2, -5> look_at 0 }\n" + body + "\n")
    return load_scene(f)


def test_sdl_reads_spline_points_and_sturm(tmp_path):
    lathe = _scene(tmp_path, "lathe { bezier_spline 8, <0, 0>, <0.6, 0.2>, <1.6, 0.6>, <1.2, 1> "
                             "<1.2, 1>, <1, 1.3>, <0.3, 1.2>, <0, 1.8> sturm }").objects[0]
    assert isinstance(lathe, Lathe) and lathe.sturm and len(lathe.segments) == 2
    assert len(_scene(tmp_path, "lathe { 3, <0, 0>, <1, 0>, <0, 1> }").objects[0].segments) == 2


@pytest.mark.parametrize("body, message", [
    ("lathe { 3, <0, 0>, <1, 0> }", "t.pov:2:13: the lathe has 3 points but 2 are given"),
    ("lathe { cubic_spline 3, <0, 0>, <1, 0>, <1, 1> }", "a lathe with cubic_spline needs at least 4 points"),
    ("lathe { 4, <0, 0>, <-1, 0>, <1, 1>, <0, 1> }", "t.pov:2:22: incorrect point in lathe"),
    ("intersection { lathe { 3, <0, 0>, <1, 0>, <1, 1> } sphere { 0, 1 } }",
     "a lathe whose profile is not closed inside intersection is not supported yet"),
])
def test_sdl_errors(tmp_path, body, message):
    with pytest.raises(SceneError, match=message):
        _scene(tmp_path, body)
