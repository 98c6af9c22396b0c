"""sphere_sweep (tracer/shapes/sphere_sweep.py) against the oracle of its swept spheres
(tests/oracles/sphere_sweep.py), its parser's checks, and POV-Ray 3.7 on scenes 170-173.

The kernel functions are called as they are written (plain Python, or numba's when the kernels were
compiled just in time in this process): crossings of whole lines and first hits for each spline
type, radii going to 0, a ray POV-Ray's merge gets wrong, normals, the tolerance and the box.
"""
from pathlib import Path

import numpy as np
import pytest

from oracles.sphere_sweep import SphereSweepOracle
from sdl import load_scene
from sdl.errors import SceneError
from sdl.loader import parse_text
from tracer.shapes import sphere_sweep as sweep
from tracer.shapes.base import INF, MAX_CROSSINGS
from tracer.shapes.sphere_sweep import SphereSweep

SCENES = Path(__file__).resolve().parent.parent / "scenes"

CASES = {
    # a zig-zag whose radius goes to 0 at its end
    "linear_spline": [((-1, 0, 0), 0.5), ((1, 0.5, 0), 0.3), ((1.5, -1, 0.5), 0.0)],
    "b_spline": [((-2, 0, 0), 0.3), ((-1, 1, 0), 0.4), ((0, -0.5, 0), 0.3), ((1, 1, 0), 0.5), ((2, 0, 0.5), 0.3)],
    # radius 0 at the end of the last segment (the fourth sphere)
    "cubic_spline": [((-2, 0, 0), 0.3), ((-1, 1, 0), 0.4), ((0, -0.5, 0), 0.3), ((1, 1, 0), 0.0),
                     ((2, 0, 0.5), 0.3)],
}


def _rays(oracle, seed, n):
    """Lines from about 5 away through points near the swept centres (some miss)."""
    rng = np.random.default_rng(seed)
    centres = np.concatenate([c for c, _ in oracle.paths])
    target = centres[rng.integers(len(centres), size=n)] + rng.normal(0, 0.25, (n, 3))
    d = np.column_stack([rng.uniform(-0.3, 0.3, n), rng.uniform(-0.3, 0.3, n), np.ones(n)])
    return target - 5 * d, d


def _crossings(node, o, d):
    par = node.parameter_row()
    ts, parts = np.empty(MAX_CROSSINGS), np.empty(MAX_CROSSINGS, np.int64)
    n, start = sweep.crossings(par, 0, *o, *d, ts, parts)
    return ts[:n].copy(), parts[:n].copy(), start


@pytest.mark.parametrize("spline", sorted(CASES))
def test_crossings_and_normals_match_the_oracle(spline):
    """Every crossing of each line is the oracle's (to its march), with the oracle's outward normal."""
    node, oracle = SphereSweep(spline, CASES[spline]), SphereSweepOracle(spline, CASES[spline])
    o, d = _rays(oracle, len(spline), 8)
    hit = 0
    for k in range(len(o)):
        ts, parts, start = _crossings(node, o[k], d[k])
        want = oracle.crossings(o[k], d[k], 0.0, 10.0)
        assert not start and len(ts) == len(want), (k, ts, want)
        assert np.allclose(ts, want, atol=2e-3), (k, ts, want)
        hit += len(ts) > 0
        for t, part in zip(ts, parts):
            p = o[k] + t * d[k]
            n = np.array(sweep.normal(node.parameter_row(), 0, *p, part))
            assert n @ oracle.outward(p[None])[0] / np.linalg.norm(n) > 0.995, (k, t, part)
    assert hit >= 4


@pytest.mark.parametrize("spline", sorted(CASES))
def test_first_is_the_nearest_crossing_ahead(spline):
    node = SphereSweep(spline, CASES[spline])
    par = node.parameter_row()
    o, d = _rays(SphereSweepOracle(spline, CASES[spline], samples=50), 7, 6)
    for k in range(len(o)):
        ts, parts, _ = _crossings(node, o[k], d[k])
        t, part = sweep.first(par, 0, *o[k], *d[k], 1e-4, INF, np.empty(8))
        if len(ts):
            assert t == pytest.approx(ts[0]) and part == parts[0]
            # from inside, the next crossing (the ray as given: its length scales t)
            mid = 0.5 * (ts[0] + ts[1])
            t2, _ = sweep.first(par, 0, *(o[k] + mid * d[k]), *(2 * d[k]), 1e-4, INF, np.empty(8))
            assert t2 == pytest.approx((ts[1] - mid) / 2)
        else:
            assert t == INF


def test_povray_merge_keeps_a_sphere_crossing_inside_csg_does_not():
    """POV-Ray 3.7 takes both crossings of the sphere at each root of a cubic side: here the far one
    lies inside the end sphere, its merge keeps it and loses the true exit; the hit (the first
    crossing) is unharmed, and the crossings for CSG are the oracle's."""
    spline = "b_spline"
    node, oracle = SphereSweep(spline, CASES[spline]), SphereSweepOracle(spline, CASES[spline])
    o = np.array([0.35522697, 0.3612835, -5.0])
    d = np.array([0.14892584, -0.01111011, 0.98878595])
    par = node.parameter_row()
    room = sweep.candidate_room(par, 0)
    ct, cpart, entering = np.empty(room), np.empty(room, np.int64), np.empty(room, np.bool_)
    n, _ = sweep.candidates(par, 0, *o, *d, ct, cpart, entering)
    merged = ct[:sweep.union_boundary(ct, cpart, entering, n)]
    want = oracle.crossings(o, d, 0.0, 10.0)
    assert len(merged) == 3 and len(want) == 2 and abs(merged[1] - want[1]) > 0.03
    ts, _, _ = _crossings(node, o, d)
    assert np.allclose(ts, want, atol=2e-3)
    t, _ = sweep.first(par, 0, *o, *d, 1e-4, INF, np.empty(8))
    assert t == pytest.approx(want[0], abs=2e-3)


def test_inside_matches_the_oracle_joints_included():
    """The inside test is the union's, also inside both end spheres of a short segment (where
    POV-Ray's own test, without the joints' spheres, says outside)."""
    spheres = [((0, 0, 0), 1.0), ((0.5, 0, 0), 1.0), ((2.5, 0.5, 0), 0.4)]
    node, oracle = SphereSweep("linear_spline", spheres), SphereSweepOracle("linear_spline", spheres)
    par = node.parameter_row()
    p = np.random.default_rng(2).uniform(-1.5, 3.0, (400, 3)) * [1, 0.8, 0.8]
    p = p[np.abs(oracle.distance(p)) > 1e-3]
    got = np.array([sweep.inside(par, 0, *q) for q in p])
    assert np.array_equal(got, oracle.inside(p)) and 0.1 < got.mean() < 0.9
    assert sweep.inside(par, 0, 0.25, 0.0, 0.0)


def test_tolerance_is_the_nearest_hit_from_the_origin():
    node = SphereSweep("linear_spline", [((0, 0, 0), 1.0), ((3, 0, 0), 1.0)], tolerance=0.5)
    par = node.parameter_row()
    assert par[0, sweep.TOLERANCE] == 0.5
    # from 0.3 before the surface: that crossing is nearer than the tolerance, the far one is kept
    t, _ = sweep.first(par, 0, 1.5, 0.0, -1.3, 0.0, 0.0, 1.0, 1e-6, INF, np.empty(8))
    assert t == pytest.approx(2.3)
    assert SphereSweep("linear_spline", [((0, 0, 0), 1.0), ((3, 0, 0), 1.0)]).tolerance == 1e-6


def test_segments_and_joints_follow_the_spline():
    """Catmull-Rom runs through its inner spheres; a B-spline from (p0 + 4 p1 + p2) / 6; the joints
    are the segments' ends."""
    spheres = CASES["cubic_spline"]
    node = SphereSweep("cubic_spline", spheres)
    assert len(node.segments) == 2 and len(node.joints) == 3
    for (c, r), k in zip(node.joints, (1, 2, 3)):
        assert np.allclose(c, spheres[k][0]) and r == pytest.approx(spheres[k][1])
    node = SphereSweep("b_spline", CASES["b_spline"])
    p = np.array([c for c, _ in CASES["b_spline"]], float)
    assert np.allclose(node.joints[0][0], (p[0] + 4 * p[1] + p[2]) / 6)
    assert len(SphereSweep("linear_spline", CASES["linear_spline"]).segments) == 2


@pytest.mark.parametrize("spline", ["linear_spline", "b_spline"])
def test_the_box_holds_the_surface(spline):
    node, oracle = SphereSweep(spline, CASES[spline]), SphereSweepOracle(spline, CASES[spline])
    lo, hi = node.local_bounds()
    for c, r in oracle.paths:
        assert np.all(c - r[:, None] >= lo - 1e-9) and np.all(c + r[:, None] <= hi + 1e-9)


def test_cubic_spline_box_is_povray_s_twice_the_radii():
    node = SphereSweep("cubic_spline", CASES["cubic_spline"])
    lo, hi = node.local_bounds()
    assert lo[0] == pytest.approx(-2.6) and hi[0] == pytest.approx(2.6)


@pytest.mark.parametrize("text, message", [
    ("sphere_sweep { 2, <0, 0, 0>, 1, <1, 0, 0>, 1 }", "t.pov:1:16: a sphere_sweep needs its spline type first"),
    ("sphere_sweep { linear_spline 1, <0, 0, 0>, 1 }", "t.pov:1:30: a sphere_sweep with linear_spline needs at "
                                                        "least 2 spheres, not 1"),
    ("sphere_sweep { b_spline 3, <0, 0, 0>, 1, <1, 0, 0>, 1, <2, 0, 0>, 1 }",
     "t.pov:1:25: a sphere_sweep with b_spline needs at least 4 spheres, not 3"),
    ("sphere_sweep { linear_spline 3, <0, 0, 0>, 1, <1, 0, 0>, 1 }", "the sphere_sweep has 3 spheres but 2 are given"),
    ("sphere_sweep { linear_spline 2, <0, 0, 0>, 1, <1, 0, 0>, -0.5 }",
     "t.pov:1:59: povc does not support a sphere_sweep sphere of negative radius"),
])
def test_parse_errors(text, message):
    with pytest.raises(SceneError, match=message.replace("(", r"\(").replace(")", r"\)")):
        parse_text(text, "t.pov")


def test_parse_reads_spheres_tolerance_and_modifiers():
    scene = parse_text("sphere_sweep { cubic_spline 4, 0, 1, <1, 0, 0>, 0.5 <2, 1, 0>, 0.5, <3, 0, 0> 1\n"
                       "  tolerance 0.01 translate x pigment { rgb 1 } }", "t.pov")
    node = scene.objects[0]
    assert isinstance(node, SphereSweep) and node.tolerance == 0.01
    assert np.allclose(node.centres[0], 0) and list(node.radii) == [1, 0.5, 0.5, 1]
    assert np.allclose(node.transform.point(np.zeros(3)), (1, 0, 0))


@pytest.mark.povray
@pytest.mark.parametrize("name", ["170_sphere_sweep_linear", "171_sphere_sweep_b_spline",
                                  "172_sphere_sweep_cubic", "173_sphere_sweep_csg"])
def test_scenes_match_povray(render_both, name):
    reference, ours = render_both(SCENES / f"{name}.pov", 160, 120)
    close = np.all(np.abs(reference.astype(int) - ours.astype(int)) <= 2, axis=2).mean()
    assert close >= 0.995, close
